// Copyright (c) 2026 The Advancing_front_meshing project.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s): The Advancing_front_meshing team

#ifndef CGAL_ADVANCING_FRONT_MESHING_INTERNAL_ISOSURFACE_BOUNDARY_H
#define CGAL_ADVANCING_FRONT_MESHING_INTERNAL_ISOSURFACE_BOUNDARY_H

// Isotopic boundary loops of an isosurface on the faces of its domain (Section 4.6.3 of the
// reference): the curves {f = a} on the six faces of the box D, extracted per root-cell face with
// the Plantinga-Vegter subdivision criterion and marching squares, joined across root-cell faces
// and across the edges of D into closed loops.
//
// Method. Let g = f - a restricted to a face of D (a bivariate function of the face coordinates
// u, v). On each root-cell face F (a face of a root cell lying on a face of D):
//  1. a quadtree, each node Q a leaf when
//       C0: 0 is not in the certified enclosure of g over Q (the curve misses Q), or
//       C1: 0 is not in <grad g(Q), grad g(Q)> = [g_u]*[g_u] + [g_v]*[g_v], the interval dot
//           product of the enclosure of the in-face gradient with ITSELF (two independent factors,
//           not exact squares), i.e. <grad g(p), grad g(q)> > 0 for all p, q in Q: the gradients
//           stay within 90 degrees of each other (Plantinga and Vegter, 2004);
//     and max_depth caps it (such nodes are counted as uncertified);
//  2. along each edge E of the root-cell lattice on the boundary of D, a binary subdivision until
//     each piece is C0 or monotone (0 not in the enclosure of the derivative along E): then E is
//     crossed exactly once per monotone piece with a sign change and nowhere else, and its
//     crossing points are computed once per piece (canonical key), so the two faces sharing E
//     (in the same face of D, or on both sides of an edge of D) share them exactly;
//  3. marching squares on the uniform grid of F at the depth D_F = the deepest C1 (or capped)
//     leaf of F, or of the subdivision of its four edges, or the depth requested by max_spacing
//     (each level-D_F cell lies in a quadtree leaf, so it is C0 or C1 itself: both conditions are
//     inherited by subsets). Cells inside C0 nodes are skipped (no contour there).
// Crossing points are located by bracketing (regula falsi with bisection safeguard) on the grid
// edges to full double precision, so they lie on the level set (never at a grid vertex, so the
// points of different edges differ; inside a root-cell face, a grid vertex where g = 0 exactly is
// itself the crossing point of its edges, shared by position). Consecutive points closer than
// 1e-12 of the domain diagonal (the curve passing within rounding of a vertex) are merged.
// Every vertex is classified by the sign of its computed value (g >= 0 is "+"); since every cell
// is processed with the same vertex values and every grid edge of the surface of D is shared by
// exactly two cells, the segments close up into loops.
//
// Why there is no ambiguous (saddle) cell under C1: in a C1 cell all gradients lie in an arc of
// less than 90 degrees; its bisector v makes an angle of at most 45 degrees with one of the four
// edge directions +-e_u, +-e_v, and g strictly increases along every direction within more than
// 45 degrees of v. So g strictly increases along, say, e_u on both edges of the cell parallel to
// e_u: g(c1) > g(c0) and g(c2) > g(c3) (c0 = (0,0), c1 = (1,0), c2 = (1,1), c3 = (0,1)). The saddle
// configuration has alternating signs c0 = c2 != c1 = c3, so one of these two inequalities goes
// from "+" (>= 0) to "-" (< 0): impossible. Ambiguous cells can thus only occur where max_depth
// capped the quadtree (or from rounding right at the curve); they are resolved with the asymptotic
// decider (the sign of the bilinear interpolant at its saddle point) and counted.
//
// Orientation: the surface normal is n = s grad f / |grad f| with s = -1 if positive_inside else
// +1; a loop tangent t at a point of the face of outward normal m satisfies
// dot(cross(n, t), m) < 0, i.e. dot(t, s (grad g x m)) > 0: each segment is oriented with the
// in-face direction from its "-" to its "+" grid vertices standing for grad g.

#include <CGAL/Advancing_front_meshing/Meshing_error.h>
#include <CGAL/Advancing_front_meshing/internal/Certified_sampling.h>
#include <CGAL/Advancing_front_meshing/internal/Interval_bounds.h>

#include <CGAL/Bbox_3.h>
#include <CGAL/FPU.h>
#include <CGAL/Interval_nt.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <map>
#include <string>
#include <unordered_map>
#include <utility>
#include <vector>

namespace CGAL {
namespace Advancing_front_meshing {
namespace internal {

/// counts of isotopic_boundary_loops(): root-cell faces the level set may cross (not rejected by
/// bound_value()), marching-squares cells processed, contour segments, the deepest grid level
/// used; quadtree nodes and edge pieces left neither C0 nor C1/monotone at max_depth
/// (`uncertified`), and ambiguous cells resolved by the asymptotic decider (`ambiguous`).
struct Boundary_statistics {
  std::size_t faces_crossed = 0, quads = 0, segments = 0;
  int max_depth = 0;
  std::size_t uncertified = 0, ambiguous = 0;
};

template <class Field>
class Isotopic_boundary_extractor {
  typedef Interval_nt_advanced Interval;
  typedef std::array<double, 3> Point;

public:
  Isotopic_boundary_extractor(const Field& f, double isovalue, bool positive_inside, int max_depth,
                              double max_spacing)
      : f_(f), a_(isovalue), s_(positive_inside ? -1. : 1.), max_depth_(max_depth),
        max_spacing_(max_spacing), n_(f.root_cells()), b_(root_cell_boundaries(f.domain(), n_)) {}

  std::vector<std::vector<Point>> run(Boundary_statistics& st) {
    st_ = Boundary_statistics();
    for (int w = 0; w < 3; ++w)
      for (int side = 0; side < 2; ++side) {
        const int u = (w + 1) % 3, v = (w + 2) % 3;
        for (std::size_t iv = 0; iv < n_[v]; ++iv)
          for (std::size_t iu = 0; iu < n_[u]; ++iu)
            process_face(w, side, iu, iv);
      }
    std::vector<std::vector<Point>> loops = join();
    st = st_;
    return loops;
  }

private:
  // ------------------------------------------------------------------------ lattice geometry
  // The position of lattice point k / 2^level inside root interval i along `axis` (nearest mode;
  // the end points are the root boundaries exactly, so neighbours compute identical values).
  double coord(int axis, std::size_t i, std::uint64_t k, int level) const {
    const std::uint64_t m = std::uint64_t(1) << level;
    if (k == 0)
      return b_[axis][i];
    if (k == m)
      return b_[axis][i + 1];
    return b_[axis][i] + (b_[axis][i + 1] - b_[axis][i]) * std::ldexp(double(k), -level);
  }

  struct Face {
    int w, side, u, v;
    std::size_t iu, iv;
    std::array<std::size_t, 3> cell;
    double wc; // the coordinate of the face plane
  };

  Face make_face(int w, int side, std::size_t iu, std::size_t iv) const {
    Face F;
    F.w = w;
    F.side = side;
    F.u = (w + 1) % 3;
    F.v = (w + 2) % 3;
    F.iu = iu;
    F.iv = iv;
    F.cell[w] = side ? n_[w] - 1 : 0;
    F.cell[F.u] = iu;
    F.cell[F.v] = iv;
    F.wc = side ? b_[w][n_[w]] : b_[w][0];
    return F;
  }

  Point face_point(const Face& F, std::uint64_t ku, std::uint64_t kv, int level) const {
    Point p;
    p[F.w] = F.wc;
    p[F.u] = coord(F.u, F.iu, ku, level);
    p[F.v] = coord(F.v, F.iv, kv, level);
    return p;
  }

  CGAL::Bbox_3 face_box(const Face& F, std::uint64_t ku, std::uint64_t kv, int level) const {
    const Point p = face_point(F, ku, kv, level), q = face_point(F, ku + 1, kv + 1, level);
    return CGAL::Bbox_3(p[0], p[1], p[2], q[0], q[1], q[2]);
  }

  double g(const Point& p) const { return f_.value(p) - a_; }

  // -------------------------------------------------------------- certified tests (upward mode)
  enum Node_kind { EMPTY, CERTIFIED, OPEN };

  bool bound_value_excludes(const CGAL::Bbox_3& box, const std::array<std::size_t, 3>& cell) const {
    CGAL::Protect_FPU_rounding<true> upward;
    return !interval_contains(f_.bound_value(box, cell), a_);
  }

  // C0 (EMPTY), C1 in the plane of axes (u, v) if v >= 0, monotone along u if v < 0 (CERTIFIED),
  // or neither (OPEN)
  Node_kind classify(const CGAL::Bbox_3& box, const std::array<std::size_t, 3>& cell, int u,
                     int v) const {
    CGAL::Protect_FPU_rounding<true> upward;
    const Interval Fv = f_.bound_value(box, cell);
    if (!interval_contains(Fv, a_))
      return EMPTY;
    Interval F;
    std::array<Interval, 3> G;
    std::array<Interval, 6> H;
    tightened_bounds(f_, box, cell, Fv, F, G, H);
    if (!interval_contains(F, a_))
      return EMPTY;
    if (v < 0)
      return (G[u].inf() > 0 || G[u].sup() < 0) ? CERTIFIED : OPEN;
    const Interval dot = G[u] * G[u] + G[v] * G[v]; // independent factors: PV's C1
    return dot.inf() > 0 ? CERTIFIED : OPEN;
  }

  // ---------------------------------------------------------------- root edges of the lattice
  // A root edge: along `axis`, from lattice point I (root-cell boundary indices) to I + e_axis.
  static std::uint64_t edge_key(int axis, const std::array<std::size_t, 3>& I) {
    return std::uint64_t(axis) | (std::uint64_t(I[0]) << 2) | (std::uint64_t(I[1]) << 23) |
           (std::uint64_t(I[2]) << 44);
  }

  // the depth at which every piece of the root edge is C0 or monotone (capped by max_depth)
  int edge_depth(int axis, const std::array<std::size_t, 3>& I) {
    const std::uint64_t key = edge_key(axis, I);
    auto it = edge_depth_.find(key);
    if (it != edge_depth_.end())
      return it->second;
    std::array<std::size_t, 3> cell;
    for (int a = 0; a < 3; ++a)
      cell[a] = a == axis ? I[a] : (std::min)(I[a], n_[a] - 1);
    int depth = 0;
    std::vector<std::pair<int, std::uint64_t>> stack{{0, 0}};
    while (!stack.empty()) {
      const auto node = stack.back();
      stack.pop_back();
      Point p, q;
      for (int a = 0; a < 3; ++a)
        p[a] = q[a] = b_[a][I[a]];
      p[axis] = coord(axis, I[axis], node.second, node.first);
      q[axis] = coord(axis, I[axis], node.second + 1, node.first);
      const Node_kind kind =
          classify(CGAL::Bbox_3(p[0], p[1], p[2], q[0], q[1], q[2]), cell, axis, -1);
      if (kind == EMPTY)
        continue;
      if (kind == OPEN && node.first < max_depth_) {
        stack.push_back({node.first + 1, 2 * node.second + 1});
        stack.push_back({node.first + 1, 2 * node.second});
        continue;
      }
      if (kind == OPEN)
        ++st_.uncertified;
      depth = (std::max)(depth, node.first);
    }
    edge_depth_.emplace(key, depth);
    return depth;
  }

  // the root edge holding the boundary edge of face F given by (along-u?, index on the other
  // axis: 0 or 1 for the low or high side of F)
  std::pair<int, std::array<std::size_t, 3>> face_edge(const Face& F, bool along_u,
                                                       int high) const {
    std::array<std::size_t, 3> I;
    I[F.w] = F.side ? n_[F.w] : 0;
    I[F.u] = F.iu + (along_u ? 0 : high);
    I[F.v] = F.iv + (along_u ? high : 0);
    return {along_u ? F.u : F.v, I};
  }

  // ------------------------------------------------------------------------ one root-cell face
  void process_face(int w, int side, std::size_t iu, std::size_t iv) {
    const Face F = make_face(w, side, iu, iv);
    if (bound_value_excludes(face_box(F, 0, 0, 0), F.cell))
      return;
    ++st_.faces_crossed;
    // 1. Plantinga-Vegter quadtree
    struct Q {
      int level;
      std::uint64_t ku, kv;
    };
    std::vector<Q> leaves, stack{{0, 0, 0}};
    int depth = 0;
    while (!stack.empty()) {
      const Q q = stack.back();
      stack.pop_back();
      const Node_kind kind = classify(face_box(F, q.ku, q.kv, q.level), F.cell, F.u, F.v);
      if (kind == EMPTY)
        continue;
      if (kind == OPEN && q.level < max_depth_) {
        for (int c = 3; c >= 0; --c)
          stack.push_back({q.level + 1, 2 * q.ku + (c & 1), 2 * q.kv + (c >> 1)});
        continue;
      }
      if (kind == OPEN)
        ++st_.uncertified;
      leaves.push_back(q);
      depth = (std::max)(depth, q.level);
    }
    if (leaves.empty())
      return;
    // 2. the edges of the root-cell face
    for (int along_u = 0; along_u < 2; ++along_u)
      for (int high = 0; high < 2; ++high) {
        const auto e = face_edge(F, along_u != 0, high);
        depth = (std::max)(depth, edge_depth(e.first, e.second));
      }
    if (max_spacing_ > 0) {
      const double size = (std::max)(b_[F.u][iu + 1] - b_[F.u][iu], b_[F.v][iv + 1] - b_[F.v][iv]);
      int level = 0;
      while (level < max_depth_ && std::ldexp(size, -level) > max_spacing_)
        ++level;
      depth = (std::max)(depth, level);
    }
    depth = (std::min)(depth, max_depth_);
    st_.max_depth = (std::max)(st_.max_depth, depth);
    // 3. the level-`depth` cells inside the non-empty leaves (empty sub-nodes pruned)
    std::vector<std::pair<std::uint64_t, std::uint64_t>> cells;
    for (const Q& leaf : leaves) {
      std::vector<Q> sub{leaf};
      while (!sub.empty()) {
        const Q q = sub.back();
        sub.pop_back();
        if (q.level == depth) {
          cells.emplace_back(q.ku, q.kv);
          continue;
        }
        if (q.level != leaf.level && bound_value_excludes(face_box(F, q.ku, q.kv, q.level), F.cell))
          continue;
        for (int c = 3; c >= 0; --c)
          sub.push_back({q.level + 1, 2 * q.ku + (c & 1), 2 * q.kv + (c >> 1)});
      }
    }
    march(F, depth, cells);
  }

  // -------------------------------------------------------------------------- marching squares
  struct Vertex {
    Point p;
    double g;
  };

  // the crossing point between grid vertices A and B (signs differ) of face F at `level`, on the
  // edge along `axis` (F.u or F.v) starting at local lattice (ku, kv)
  std::size_t crossing(const Face& F, int level, const Vertex& A, const Vertex& B, int axis,
                       std::uint64_t ku, std::uint64_t kv,
                       std::unordered_map<std::uint64_t, std::size_t>& local) {
    const Vertex& neg = A.g < 0 ? A : B;
    const Vertex& pos = A.g < 0 ? B : A;
    const std::uint64_t m = std::uint64_t(1) << level;
    const bool along_u = axis == F.u;
    const std::uint64_t other = along_u ? kv : ku;
    if (other == 0 || other == m) {
      // On the boundary of the root-cell face: a root edge, whose crossings are canonical (one
      // per monotone piece of its subdivision, whatever the levels of the two faces sharing it).
      const auto e = face_edge(F, along_u, other == m ? 1 : 0);
      const int de = edge_depth(e.first, e.second);
      const std::uint64_t k = (along_u ? ku : kv) >> (level - de);
      const std::pair<std::uint64_t, std::uint64_t> key(edge_key(e.first, e.second),
                                                        (std::uint64_t(de) << 58) | k);
      auto it = edge_points_.find(key);
      if (it != edge_points_.end())
        return it->second;
      Point p0 = neg.p, p1 = neg.p;
      const std::size_t i = along_u ? F.iu : F.iv;
      p0[axis] = coord(axis, i, k, de);
      p1[axis] = coord(axis, i, k + 1, de);
      const Vertex V0{p0, g(p0)}, V1{p1, g(p1)};
      std::size_t id;
      if ((V0.g < 0) != (V1.g < 0))
        id = new_point(V0.g < 0 ? locate(V0, V1, axis) : locate(V1, V0, axis));
      else // only from rounding at the curve itself: fall back to the grid edge
        id = new_point(locate(neg, pos, axis));
      edge_points_.emplace(key, id);
      return id;
    }
    if (pos.g == 0) // a grid vertex on the level set is the crossing of all its edges
      return vertex_point(pos.p);
    const std::uint64_t key = (ku * (m + 1) + kv) * 2 + (along_u ? 0 : 1);
    auto it = local.find(key);
    if (it != local.end())
      return it->second;
    const std::size_t id = new_point(locate(neg, pos, axis));
    local.emplace(key, id);
    return id;
  }

  std::size_t new_point(const Point& p) {
    points_.push_back(p);
    return points_.size() - 1;
  }

  std::size_t vertex_point(const Point& p) {
    auto it = vertex_points_.find(p);
    if (it != vertex_points_.end())
      return it->second;
    const std::size_t id = new_point(p);
    vertex_points_.emplace(p, id);
    return id;
  }

  // The point of the level set on the segment [neg, pos] (axis-aligned along `axis`), with
  // g(neg) < 0 < g(pos): regula falsi (Illinois variant) safeguarded by bisection, until the
  // bracket is two adjacent doubles; returns the end with the smaller |g| that is not one of the
  // given vertices (grid vertices are never returned, so points of different edges differ).
  Point locate(const Vertex& neg, const Vertex& pos, int axis) const {
    Point p = neg.p;
    double lo = neg.p[axis], hi = pos.p[axis], glo = neg.g, ghi = pos.g;
    double wlo = glo, whi = ghi; // weighted values of the false position
    int retained = 0;            // which end was kept by the last step: -1 lo, +1 hi
    bool bisect = false;
    for (int it = 0; it < 400; ++it) {
      const double mid = lo + (hi - lo) / 2;
      if (mid == lo || mid == hi)
        break;
      double x = mid;
      if (!bisect) {
        x = lo - wlo * (hi - lo) / (whi - wlo);
        if (!((x - lo) * (x - hi) < 0))
          x = mid;
      }
      p[axis] = x;
      const double gx = g(p);
      if (gx == 0)
        return p;
      const double width = std::abs(hi - lo);
      if (gx < 0) {
        lo = x;
        glo = wlo = gx;
        if (retained == 1)
          whi /= 2;
        retained = 1;
      } else {
        hi = x;
        ghi = whi = gx;
        if (retained == -1)
          wlo /= 2;
        retained = -1;
      }
      bisect = std::abs(hi - lo) > 0.5 * width; // slow progress: bisect next time
    }
    const bool lo_is_vertex = lo == neg.p[axis], hi_is_vertex = hi == pos.p[axis];
    const bool take_lo = hi_is_vertex || (!lo_is_vertex && std::abs(glo) < std::abs(ghi));
    p[axis] = take_lo ? lo : hi;
    return p;
  }

  void march(const Face& F, int level,
             const std::vector<std::pair<std::uint64_t, std::uint64_t>>& cells) {
    const std::uint64_t m = std::uint64_t(1) << level;
    std::unordered_map<std::uint64_t, double> values;
    std::unordered_map<std::uint64_t, std::size_t> local;
    auto vertex = [&](std::uint64_t ku, std::uint64_t kv) {
      const Point p = face_point(F, ku, kv, level);
      const std::uint64_t key = ku * (m + 1) + kv;
      auto it = values.find(key);
      if (it == values.end())
        it = values.emplace(key, g(p)).first;
      return Vertex{p, it->second};
    };
    Point normal{{0, 0, 0}};
    normal[F.w] = F.side ? 1. : -1.;
    for (const auto& c : cells) {
      ++st_.quads;
      const std::uint64_t ku = c.first, kv = c.second;
      // corners c0 (0,0), c1 (1,0), c2 (1,1), c3 (0,1); edges e0 = c0c1, e1 = c1c2, e2 = c3c2,
      // e3 = c0c3 (e0, e2 along u; e1, e3 along v)
      const Vertex V[4] = {vertex(ku, kv), vertex(ku + 1, kv), vertex(ku + 1, kv + 1),
                           vertex(ku, kv + 1)};
      static const int E[4][2] = {{0, 1}, {1, 2}, {3, 2}, {0, 3}};
      const std::uint64_t EK[4][2] = {{ku, kv}, {ku + 1, kv}, {ku, kv + 1}, {ku, kv}};
      const int EA[4] = {F.u, F.v, F.u, F.v};
      bool plus[4];
      for (int i = 0; i < 4; ++i)
        plus[i] = V[i].g >= 0;
      int crossed[4], nc = 0;
      for (int e = 0; e < 4; ++e)
        if (plus[E[e][0]] != plus[E[e][1]])
          crossed[nc++] = e;
      if (nc == 0)
        continue;
      auto point_of = [&](int e) {
        return crossing(F, level, V[E[e][0]], V[E[e][1]], EA[e], EK[e][0], EK[e][1], local);
      };
      std::pair<int, int> segs[2];
      int ns = 0;
      if (nc == 2) {
        segs[ns++] = {crossed[0], crossed[1]};
      } else { // 4 crossings: the saddle configuration, asymptotic decider
        ++st_.ambiguous;
        const double saddle =
            (V[0].g * V[2].g - V[1].g * V[3].g) / (V[0].g + V[2].g - V[1].g - V[3].g);
        // cut off the corners whose sign differs from the saddle's: corner i is between the
        // edges {e0, e3}, {e0, e1}, {e1, e2}, {e2, e3} for i = 0..3
        static const int corner_edges[4][2] = {{0, 3}, {0, 1}, {1, 2}, {2, 3}};
        for (int i = 0; i < 4; ++i)
          if (plus[i] != (saddle >= 0))
            segs[ns++] = {corner_edges[i][0], corner_edges[i][1]};
      }
      for (int k = 0; k < ns; ++k) {
        const int e1 = segs[k].first, e2 = segs[k].second;
        std::size_t P = point_of(e1), Qp = point_of(e2);
        if (P == Qp)
          continue;
        // in-face direction of grad g: from the "-" ends to the "+" ends of the two edges
        Point dir{{0, 0, 0}};
        for (int e : {e1, e2})
          for (int j = 0; j < 2; ++j) {
            const Vertex& X = V[E[e][j]];
            const double sg = plus[E[e][j]] ? 1. : -1.;
            for (int a = 0; a < 3; ++a)
              dir[a] += sg * X.p[a];
          }
        const Point& p = points_[P];
        const Point& q = points_[Qp];
        const Point t{{q[0] - p[0], q[1] - p[1], q[2] - p[2]}};
        const Point cr{{dir[1] * normal[2] - dir[2] * normal[1],
                        dir[2] * normal[0] - dir[0] * normal[2],
                        dir[0] * normal[1] - dir[1] * normal[0]}};
        if (s_ * (t[0] * cr[0] + t[1] * cr[1] + t[2] * cr[2]) < 0)
          std::swap(P, Qp);
        segments_.emplace_back(P, Qp);
        ++st_.segments;
      }
    }
  }

  // --------------------------------------------------------------------------------- joining
  std::vector<std::vector<Point>> join() const {
    const std::size_t none = std::numeric_limits<std::size_t>::max();
    std::vector<std::size_t> next(points_.size(), none);
    std::vector<int> in(points_.size(), 0);
    for (const auto& s : segments_) {
      if (next[s.first] != none || in[s.second] != 0)
        throw Meshing_error(Error_code::MESHING_FAILED,
                            "isotopic_boundary_loops: inconsistent contour at a singular point");
      next[s.first] = s.second;
      ++in[s.second];
    }
    std::vector<std::vector<Point>> loops;
    std::vector<char> done(points_.size(), 0);
    for (std::size_t start = 0; start < points_.size(); ++start) {
      if (done[start] || next[start] == none)
        continue;
      std::vector<Point> loop;
      std::size_t i = start;
      while (!done[i]) {
        done[i] = 1;
        loop.push_back(points_[i]);
        i = next[i];
        if (i == none)
          throw Meshing_error(Error_code::MESHING_FAILED,
                              "isotopic_boundary_loops: open contour (inconsistent enclosures)");
      }
      if (i != start)
        throw Meshing_error(Error_code::MESHING_FAILED,
                            "isotopic_boundary_loops: contours do not close up");
      loop = without_near_duplicates(loop);
      // Fewer than 3 points left: the contour collapsed onto (or within 1e-12 of the domain
      // diagonal around) a grid vertex where g = 0, i.e. the level set only touches the face
      // there (a tangency) or encloses less than the rounding of the crossing points: a loop
      // without extent, which is dropped.
      if (loop.size() >= 3)
        loops.push_back(std::move(loop));
    }
    return loops;
  }

  // the number of planes of the faces of the domain that contain p (1 on a face, 2 on an edge)
  int plane_count(const Point& p) const {
    int c = 0;
    for (int a = 0; a < 3; ++a)
      c += (p[a] == b_[a].front()) + (p[a] == b_[a].back());
    return c;
  }

  // Consecutive points closer than 1e-12 of the domain diagonal are merged (keeping the one on
  // an edge of the domain, if any). They arise where the curve passes within rounding distance of
  // a grid vertex: the crossings of the edges around that vertex are then a few ulps apart.
  std::vector<Point> without_near_duplicates(const std::vector<Point>& loop) const {
    double diag2 = 0;
    for (int a = 0; a < 3; ++a)
      diag2 += (b_[a].back() - b_[a].front()) * (b_[a].back() - b_[a].front());
    const double tol2 = 1e-24 * diag2;
    auto close = [tol2](const Point& p, const Point& q) {
      const double dx = p[0] - q[0], dy = p[1] - q[1], dz = p[2] - q[2];
      return dx * dx + dy * dy + dz * dz <= tol2;
    };
    std::vector<Point> out;
    for (const Point& p : loop) {
      if (!out.empty() && close(out.back(), p)) {
        if (plane_count(p) > plane_count(out.back()))
          out.back() = p;
        continue;
      }
      out.push_back(p);
    }
    while (out.size() > 1 && close(out.back(), out.front())) {
      if (plane_count(out.back()) > plane_count(out.front()))
        out.front() = out.back();
      out.pop_back();
    }
    return out;
  }

  const Field& f_;
  double a_, s_;
  int max_depth_;
  double max_spacing_;
  std::array<std::size_t, 3> n_;
  std::array<std::vector<double>, 3> b_;
  Boundary_statistics st_;
  std::unordered_map<std::uint64_t, int> edge_depth_;
  std::map<std::pair<std::uint64_t, std::uint64_t>, std::size_t> edge_points_;
  std::map<Point, std::size_t> vertex_points_;
  std::vector<Point> points_;
  std::vector<std::pair<std::size_t, std::size_t>> segments_;
};

/*
The boundary loops of the level set {f = isovalue} of the `IsosurfaceField` `f` on the faces of
`f.domain()`, isotopic to the true curves (see the top of this file): closed polylines (last point
not repeated) whose points lie on the level set (to full double precision) and on the faces of the
domain, oriented so that the surface lies on the left seen from the normal
n = s grad f / |grad f|, s = (positive_inside ? -1 : +1): dot(cross(n, t), m) < 0 for a tangent t
at a point of the face of outward normal m. `max_depth` caps the quadtrees (0: marching squares on
the root-cell faces). `max_spacing` > 0 (an extension, default none) refines the extraction grid of
each crossed root-cell face until its cells are at most that wide (still capped by `max_depth`),
giving denser loops. Call in round-to-nearest mode. Throws Meshing_error: INVALID_PARAMETER for
max_depth outside [0, 30] or a non-finite isovalue; MESHING_FAILED if the contour does not close
up (only possible at a singular point of the restricted function, where grad f = 0 on the curve).
*/
template <class Field>
std::vector<std::vector<std::array<double, 3>>>
isotopic_boundary_loops(const Field& f, double isovalue, bool positive_inside, int max_depth,
                        Boundary_statistics* st = nullptr, double max_spacing = 0) {
  if (max_depth < 0 || max_depth > 30)
    throw Meshing_error(Error_code::INVALID_PARAMETER,
                        "isotopic_boundary_loops: max_depth must be in [0, 30], got " +
                            std::to_string(max_depth));
  if (!std::isfinite(isovalue))
    throw Meshing_error(Error_code::INVALID_PARAMETER,
                        "isotopic_boundary_loops: the isovalue must be finite");
  const std::array<std::size_t, 3> n = f.root_cells();
  if (n[0] < 1 || n[1] < 1 || n[2] < 1 || n[0] >= (1u << 21) || n[1] >= (1u << 21) ||
      n[2] >= (1u << 21))
    throw Meshing_error(Error_code::INVALID_INPUT,
                        "isotopic_boundary_loops: between 1 and 2^21 - 1 root cells per axis");
  Isotopic_boundary_extractor<Field> ex(f, isovalue, positive_inside, max_depth, max_spacing);
  Boundary_statistics local;
  std::vector<std::vector<std::array<double, 3>>> loops = ex.run(local);
  if (st)
    *st = local;
  return loops;
}

} // namespace internal
} // namespace Advancing_front_meshing
} // namespace CGAL

#endif // CGAL_ADVANCING_FRONT_MESHING_INTERNAL_ISOSURFACE_BOUNDARY_H
