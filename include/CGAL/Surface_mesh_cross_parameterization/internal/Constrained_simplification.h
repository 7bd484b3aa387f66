// Copyright (c) 2026 The Advancing_front_meshing project.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s): The Advancing_front_meshing team

#ifndef CGAL_SURFACE_MESH_CROSS_PARAMETERIZATION_INTERNAL_CONSTRAINED_SIMPLIFICATION_H
#define CGAL_SURFACE_MESH_CROSS_PARAMETERIZATION_INTERNAL_CONSTRAINED_SIMPLIFICATION_H

#include <CGAL/Surface_mesh_cross_parameterization/Cross_parameterization_error.h>

#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/Euler_operations.h>
#include <CGAL/boost/graph/iterator.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <functional>
#include <queue>
#include <string>
#include <utility>
#include <vector>

namespace CGAL {
namespace Surface_mesh_cross_parameterization {
namespace internal {

// The constrained simplification of a partitioned mesh down to its base mesh (step 2 of
// Section 3.1 of the reference): a sequence of half-edge collapses v -> t (t keeps its
// position), chosen from a priority queue, that never changes the topology of the patch network
// (the constraints of Sander et al. 2001):
//  - landmarks are never removed;
//  - a vertex interior to a patch (no incident path edge) collapses into any neighbour (which is
//    then in the closure of the same patch);
//  - a vertex on a path collapses only along that path, into one of its two path neighbours;
//  - the link condition holds (the mesh stays a 2-manifold, no double edge; CGAL's test, which
//    also forbids an interior edge joining two boundary vertices);
//  - boundaries: every boundary edge is on a boundary path, so a boundary vertex moves only
//    along its boundary path (a boundary edge collapse: only one face is removed, the missing
//    side's `left` or `right` is npos) and the boundary loops keep their topology;
//  - the two edges merged on each side of the collapsed edge are never both path edges (no two
//    paths merged; the merged edge inherits the path label of the one that is);
//  - strict level only: no new edge joins two vertices of the same path through a patch
//    interior (a shortcut of the path, which would pinch the patch against it).
// With these rules each path stays a simple edge chain between its two landmarks and each patch
// stays a disc bounded by its three paths, so the simplification ends, when every non-landmark
// vertex has been removed, with one triangle per patch.
//
// Geometric validity is checked at four levels; a collapse is only taken at a relaxed level when
// no collapse at all is possible at the strict one, after which the strict level applies again:
//  0: no face normal turns by more than `max_normal_change[0]`, no new face is worse than
//     `min_quality[0]` (unless the star of v had a worse face), no new fold (adjacent normals more
//     than acos(min_dihedral_cos) apart, and more than before), plus the shortcut rule above;
//  1: the same with looser thresholds, shortcut rule off;
//  2: only non-degenerate new faces that do not turn over (normal change < 180 degrees - 1e-3);
//  3: topology only (must succeed whenever a topologically valid collapse exists).
//
// Cost of v -> t: the Garland-Heckbert quadric error at t of the accumulated (area-weighted)
// planes of v and t (with boundaries, plus the planes perpendicular to the boundary faces
// through the boundary edges, weighted by squared length), plus a regularization `length_weight *
// area(star of v) * |vt|^2` (same units, length^4, so the order is invariant under scaling). The
// quadric keeps the coarse meshes close to the input surface (low geometric distortion of each
// level); the length term breaks the ties of flat and uniformly curved regions in favour of short
// edges, which spreads the collapses uniformly and keeps the intermediate triangles well shaped.
// (Measured on cow/triceratops and bear/bear_bis: weight 0.1 raises the mean triangle quality of
// the levels at 10-30 % of the vertices from 0.64 to 0.72 for 1.7x the RMS distance to the input,
// still ~0.2 % of the bounding-box diagonal; weight 1 or 10 gains little quality and adds folds.)
//
// CGAL's Surface_mesh_simplification::edge_collapse() is not used: it collapses undirected edges
// to a placement (here the direction matters for both the cost and the constraints, and the
// kept vertex must keep its identity and position), and its built-in geometric validity test
// cannot be switched off, so it cannot guarantee to reach the base mesh.

struct Simplification_parameters {
  double length_weight = 0.1;
  std::array<double, 2> max_normal_change{{60., 90.}}; // degrees, levels 0 and 1
  std::array<double, 2> min_quality{{0.15, 0.02}};     // 4 sqrt(3) area / sum of squared edges
  bool forbid_shortcuts = true;                        // the shortcut rule at level 0
  // a new face below min_quality is accepted if it is not worse than the worst face of the star
  // (true) or than the face it replaces (false)
  bool quality_relative_to_star = true;
  double min_dihedral_cos = -0.5; // level 0: no new fold sharper than 120 degrees between normals
  bool boundary_quadrics = true;  // add the boundary-edge planes to the quadrics
};

struct Simplification_counts {
  std::size_t collapses = 0;
  std::array<std::size_t, 4> per_level{{0, 0, 0, 0}}; // collapses done at each level
  std::size_t rebuilds = 0;                           // full re-evaluations of the queue
  // for the relaxed collapses: the strict test that rejected them (topology, shortcut, normal,
  // quality, fold, degenerate)
  std::array<std::size_t, 6> relaxed_because{{0, 0, 0, 0, 0, 0}};
};

template <class Point_3>
struct Collapse_record {
  std::size_t vertex, target, left, right; // input (full-mesh) vertex indices (npos: no face)
  Point_3 position;                        // position of `vertex`
  std::array<std::size_t, 2> face_patches; // patches of the faces (v,t,l) and (t,v,r)
  // path labels, before the collapse, of the edges vt, vl, vr, tl, tr
  std::array<std::size_t, 5> edge_paths;
  int level; // geometric level the collapse was accepted at (0 = strict)
};

// The input of the simplifier: a triangle mesh without garbage (closed, or with boundary edges
// all on paths) and its labels, indexed by the element indices of the mesh.
struct Simplification_input_labels {
  std::vector<std::size_t> landmark_of_vertex; // npos if none
  std::vector<std::size_t> path_of_edge;       // npos if none
  std::vector<std::size_t> patch_of_face;
  std::vector<std::array<std::size_t, 2>> path_ends; // landmark indices of each path
};

template <class GeomTraits>
class Constrained_simplifier {
public:
  typedef typename GeomTraits::Point_3 Point_3;
  typedef CGAL::Surface_mesh<Point_3> Mesh;
  typedef typename Mesh::Vertex_index V;
  typedef typename Mesh::Halfedge_index H;
  typedef typename Mesh::Edge_index E;
  typedef typename Mesh::Face_index F;
  typedef Collapse_record<Point_3> Record;
  static constexpr std::size_t npos = std::size_t(-1);

  // `progress(done, total)` is called after every collapse
  Constrained_simplifier(const Mesh& mesh, const Simplification_input_labels& labels,
                         const Simplification_parameters& param, std::size_t mesh_id,
                         std::function<void(std::size_t, std::size_t)> progress)
      : w_(mesh), labels_(labels), param_(param), mesh_id_(mesh_id),
        progress_(std::move(progress)) {
    for (int k = 0; k < 2; ++k)
      cos_max_[k] = std::cos(param_.max_normal_change[k] * CGAL_PI / 180.);
    cos_max_[2] = std::cos((180. - 1e-3) * CGAL_PI / 180.);
    const std::size_t nv = w_.number_of_vertices();
    full_.resize(nv);
    lm_.resize(nv);
    for (std::size_t k = 0; k < nv; ++k) {
      full_[k] = k;
      lm_[k] = labels_.landmark_of_vertex[k];
    }
    epath_ = labels_.path_of_edge;
    for (const auto& e : labels_.path_ends)
      landmark_pairs_.emplace_back((std::min)(e[0], e[1]), (std::max)(e[0], e[1]));
    std::sort(landmark_pairs_.begin(), landmark_pairs_.end());
    fpatch_ = labels_.patch_of_face;
    stamp_.assign(nv, 0);
    init_quadrics();
    remaining_ = 0;
    for (V v : w_.vertices())
      remaining_ += lm_[std::size_t(v)] == npos;
    total_ = remaining_;
  }

  // runs to the base mesh; throws if the network does not allow it
  void run() {
    level_ = 0;
    rebuild();
    bool just_rebuilt = true;
    while (remaining_ > 0) {
      if (step()) {
        just_rebuilt = false;
        continue;
      }
      if (!just_rebuilt) { // some strict collapses may have become legal far from the updates
        rebuild();
        just_rebuilt = true;
        continue;
      }
      bool done = false;
      for (int k = 1; k <= 3 && !done; ++k) {
        level_ = k;
        rebuild();
        done = step();
      }
      level_ = 0;
      clear_queue();
      if (!done)
        throw Cross_parameterization_error(
            Error_code::PARTITION_FAILED,
            "constrained simplification of mesh " + std::to_string(mesh_id_) +
                " is stuck: " + std::to_string(remaining_) +
                " non-landmark vertices cannot be removed without changing the patch network");
      update_star(last_);
      just_rebuilt = false;
    }
  }

  const std::vector<Record>& records() const { return records_; }
  const Simplification_counts& counts() const { return counts_; }
  // the simplified mesh (with garbage) and its labels
  const Mesh& mesh() const { return w_; }
  std::size_t full_index(V v) const { return full_[std::size_t(v)]; }
  std::size_t landmark(V v) const { return lm_[std::size_t(v)]; }
  std::size_t path(E e) const { return epath_[std::size_t(e)]; }
  std::size_t patch(F f) const { return fpatch_[std::size_t(f)]; }

private:
  typedef std::array<double, 3> Vec;
  typedef std::array<double, 10> Quadric; // a2 ab ac ad b2 bc bd c2 cd d2

  struct Entry {
    double cost;
    std::size_t v, t;
    unsigned stamp;
    bool operator>(const Entry& o) const {
      return cost > o.cost || (cost == o.cost && (v > o.v || (v == o.v && t > o.t)));
    }
  };

  // ---------------------------------------------------------------------------------------
  // geometry helpers
  // ---------------------------------------------------------------------------------------
  Vec pos(V v) const {
    const Point_3& p = w_.point(v);
    return {{CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z())}};
  }
  static Vec sub(const Vec& a, const Vec& b) { return {{a[0] - b[0], a[1] - b[1], a[2] - b[2]}}; }
  static Vec cross(const Vec& a, const Vec& b) {
    return {{a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]}};
  }
  static double dot(const Vec& a, const Vec& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
  static double norm(const Vec& a) { return std::sqrt(dot(a, a)); }
  // area vector (twice the area, along the normal)
  static Vec normal(const Vec& a, const Vec& b, const Vec& c) {
    return cross(sub(b, a), sub(c, a));
  }
  static double quality(const Vec& a, const Vec& b, const Vec& c) {
    const double s =
        dot(sub(b, a), sub(b, a)) + dot(sub(c, b), sub(c, b)) + dot(sub(a, c), sub(a, c));
    return s > 0 ? 2. * std::sqrt(3.) * norm(normal(a, b, c)) / s : 0.;
  }

  void init_quadrics() {
    q_.assign(w_.number_of_vertices(), Quadric{});
    for (F f : w_.faces()) {
      H h = w_.halfedge(f);
      const V a = w_.source(h), b = w_.target(h), c = w_.target(w_.next(h));
      const Vec pa = pos(a), pb = pos(b), pc = pos(c);
      Vec n = normal(pa, pb, pc);
      const double len = norm(n);
      if (!(len > 0))
        continue;
      const double area = 0.5 * len;
      n = {{n[0] / len, n[1] / len, n[2] / len}};
      const double d = -dot(n, pa);
      const Quadric qf = {{n[0] * n[0], n[0] * n[1], n[0] * n[2], n[0] * d, n[1] * n[1],
                           n[1] * n[2], n[1] * d, n[2] * n[2], n[2] * d, d * d}};
      for (V v : {a, b, c}) {
        Quadric& q = q_[std::size_t(v)];
        for (int k = 0; k < 10; ++k)
          q[k] += area * qf[k];
      }
    }
    // boundaries (Garland and Heckbert): for each boundary edge, the plane through it
    // perpendicular to its face, weighted by the squared edge length (the units of the face
    // terms), so that collapses along a boundary keep the boundary curve
    for (H h : w_.halfedges()) {
      if (!param_.boundary_quadrics || !w_.is_border(w_.opposite(h)) || w_.is_border(h))
        continue;
      const V a = w_.source(h), b = w_.target(h), c = w_.target(w_.next(h));
      const Vec pa = pos(a), pb = pos(b), e = sub(pb, pa);
      const Vec nf = normal(pa, pb, pos(c));
      Vec m = cross(e, nf);
      const double lm = norm(m), le2 = dot(e, e);
      if (!(lm > 0))
        continue;
      m = {{m[0] / lm, m[1] / lm, m[2] / lm}};
      const double d = -dot(m, pa);
      const Quadric qb = {{m[0] * m[0], m[0] * m[1], m[0] * m[2], m[0] * d, m[1] * m[1],
                           m[1] * m[2], m[1] * d, m[2] * m[2], m[2] * d, d * d}};
      for (V v : {a, b}) {
        Quadric& q = q_[std::size_t(v)];
        for (int k = 0; k < 10; ++k)
          q[k] += le2 * qb[k];
      }
    }
  }
  static double eval(const Quadric& q, const Vec& p) {
    const double x = p[0], y = p[1], z = p[2];
    return q[0] * x * x + 2 * q[1] * x * y + 2 * q[2] * x * z + 2 * q[3] * x + q[4] * y * y +
           2 * q[5] * y * z + 2 * q[6] * y + q[7] * z * z + 2 * q[8] * z + q[9];
  }

  // ---------------------------------------------------------------------------------------
  // labels
  // ---------------------------------------------------------------------------------------
  // the path a non-landmark vertex lies on (npos if interior); `ok` false if the labelling
  // around it is not that of a path vertex (one path, two path edges) or an interior vertex
  std::size_t vertex_path(V v, bool& ok) const {
    std::size_t count = 0, p = npos;
    ok = true;
    for (H h : CGAL::halfedges_around_source(v, w_)) {
      const std::size_t l = epath_[std::size_t(w_.edge(h))];
      if (l == npos)
        continue;
      if (p != npos && l != p)
        ok = false;
      p = l;
      ++count;
    }
    if (count != 0 && count != 2)
      ok = false;
    return p;
  }
  // is `x` on path `p` (as an inner vertex or as one of its landmarks)?
  bool on_path(V x, std::size_t p) const {
    const std::size_t l = lm_[std::size_t(x)];
    if (l != npos)
      return labels_.path_ends[p][0] == l || labels_.path_ends[p][1] == l;
    bool ok;
    return vertex_path(x, ok) == p;
  }

  // are `a` and `b` on one path (inner vertices or its landmarks)?
  bool on_a_common_path(V a, V b) const {
    const std::size_t la = lm_[std::size_t(a)], lb = lm_[std::size_t(b)];
    bool ok;
    if (la == npos) {
      const std::size_t p = vertex_path(a, ok);
      return p != npos && on_path(b, p);
    }
    if (lb == npos) {
      const std::size_t p = vertex_path(b, ok);
      return p != npos && on_path(a, p);
    }
    return std::binary_search(landmark_pairs_.begin(), landmark_pairs_.end(),
                              std::make_pair((std::min)(la, lb), (std::max)(la, lb)));
  }

  // ---------------------------------------------------------------------------------------
  // legality and cost of the collapse v -> t at the current level
  // ---------------------------------------------------------------------------------------
  enum Reason { TOPOLOGY, SHORTCUT, NORMAL, QUALITY, FOLD, DEGENERATE };
  // `reason` (if given) receives the first test that failed
  bool legal(V v, V t, double& cost, Reason* reason = nullptr) const {
    auto reject = [reason](Reason r) {
      if (reason)
        *reason = r;
      return false;
    };
    if (lm_[std::size_t(v)] != npos)
      return reject(TOPOLOGY);
    const H h = w_.halfedge(v, t);
    if (h == Mesh::null_halfedge())
      return reject(TOPOLOGY);
    bool ok;
    const std::size_t p = vertex_path(v, ok);
    if (!ok)
      return reject(TOPOLOGY);
    if (p != npos && epath_[std::size_t(w_.edge(h))] != p)
      return reject(TOPOLOGY); // a path vertex moves only along its path
    if (!CGAL::Euler::does_satisfy_link_condition(w_.edge(h), w_))
      return reject(TOPOLOGY);
    const H ho = w_.opposite(h);
    const bool top = !w_.is_border(h), bottom = !w_.is_border(ho);
    // merged edges on each side with a face: never two path edges
    if (top && epath_[std::size_t(w_.edge(w_.prev(h)))] != npos &&
        epath_[std::size_t(w_.edge(w_.next(h)))] != npos)
      return reject(TOPOLOGY);
    if (bottom && epath_[std::size_t(w_.edge(w_.next(ho)))] != npos &&
        epath_[std::size_t(w_.edge(w_.prev(ho)))] != npos)
      return reject(TOPOLOGY);
    const V l = top ? w_.target(w_.next(h)) : Mesh::null_vertex();
    const V r = bottom ? w_.target(w_.next(ho)) : Mesh::null_vertex();

    // strict level: no shortcut of a path through a patch interior
    if (level_ == 0 && param_.forbid_shortcuts) {
      for (H g : CGAL::halfedges_around_source(v, w_)) {
        const V x = w_.target(g);
        if (x == t || x == l || x == r || epath_[std::size_t(w_.edge(g))] != npos)
          continue; // not a new edge, or a path edge that moves to t
        if (on_a_common_path(t, x))
          return reject(SHORTCUT);
      }
    }

    // geometry of the faces around v that survive (v replaced by t)
    const Vec pv = pos(v), pt = pos(t);
    double star_area = 0;
    // unit normals, old and new, of the surviving faces in ring order (zero for the removed ones)
    std::array<Vec, 2> previous{};
    bool has_previous = false;
    auto unit = [](const Vec& n) {
      const double l = norm(n);
      return l > 0 ? Vec{{n[0] / l, n[1] / l, n[2] / l}} : Vec{{0, 0, 0}};
    };
    // is the dihedral fold between two faces made worse beyond the strict threshold?
    auto folds = [&](const std::array<Vec, 2>& x, const std::array<Vec, 2>& y) {
      const double dn = dot(x[1], y[1]);
      return dn < param_.min_dihedral_cos && dn < dot(x[0], y[0]);
    };
    double star_quality = 1.;
    if (param_.quality_relative_to_star)
      for (H g : CGAL::halfedges_around_target(v, w_))
        if (!w_.is_border(g))
          star_quality =
              (std::min)(star_quality, quality(pos(w_.source(g)), pv, pos(w_.target(w_.next(g)))));
    // (starting at the removed face (t, v, r), so that consecutive surviving faces are
    // consecutive in the iteration)
    for (H g : CGAL::halfedges_around_target(ho, w_)) {
      if (w_.is_border(g)) { // the boundary side of a boundary vertex: no face
        has_previous = false;
        continue;
      }
      const V a = w_.source(g), b = w_.target(w_.next(g));
      const Vec pa = pos(a), pb = pos(b);
      const Vec n_old = normal(pa, pv, pb);
      star_area += 0.5 * norm(n_old);
      if (a == t || b == t || level_ == 3) {
        has_previous = false;
        continue;
      }
      const Vec n_new = normal(pa, pt, pb);
      const double lo = norm(n_old), ln = norm(n_new);
      if (!(ln > 0))
        return reject(DEGENERATE); // degenerate new face
      if (lo > 0 && dot(n_old, n_new) < cos_max_[std::min(level_, 2)] * lo * ln)
        return reject(NORMAL);
      if (level_ <= 1) {
        const double qn = quality(pa, pt, pb);
        if (qn < param_.min_quality[level_] &&
            qn < (param_.quality_relative_to_star ? star_quality : quality(pa, pv, pb)))
          return reject(QUALITY);
      } else if (ln <= 1e-12 * (dot(sub(pa, pt), sub(pa, pt)) + dot(sub(pb, pt), sub(pb, pt))) ||
                 collinear_(w_.point(a), w_.point(t), w_.point(b)))
        return reject(DEGENERATE); // degenerate (relative to its size, or exactly collinear)
      if (level_ == 0) {
        // no new fold with the fixed face across the outer edge (b, a), nor between
        // consecutive new faces
        const std::array<Vec, 2> n = {{unit(n_old), unit(n_new)}};
        const H outer = w_.opposite(w_.next(w_.next(g))); // a -> b
        const V c = w_.target(w_.next(outer));
        if (!w_.is_border(outer) && c != v && c != t) {
          const Vec no = unit(normal(pa, pb, pos(c)));
          if (folds({{no, no}}, n))
            return reject(FOLD);
        }
        if (has_previous && folds(previous, n))
          return reject(FOLD);
        previous = n;
        has_previous = true;
      }
    }
    Quadric q = q_[std::size_t(v)];
    const Quadric& qt = q_[std::size_t(t)];
    for (int k = 0; k < 10; ++k)
      q[k] += qt[k];
    const Vec d = sub(pv, pt);
    cost = (std::max)(0., eval(q, pt)) + param_.length_weight * star_area * dot(d, d);
    return true;
  }

  // ---------------------------------------------------------------------------------------
  // queue
  // ---------------------------------------------------------------------------------------
  void update(V v) {
    const std::size_t iv = std::size_t(v);
    ++stamp_[iv];
    if (w_.is_removed(v) || lm_[iv] != npos)
      return;
    double best = 0;
    V best_t;
    bool found = false;
    for (H g : CGAL::halfedges_around_source(v, w_)) {
      const V t = w_.target(g);
      double c;
      if (legal(v, t, c) && (!found || c < best)) {
        best = c;
        best_t = t;
        found = true;
      }
    }
    if (found)
      queue_.push(Entry{best, iv, std::size_t(best_t), stamp_[iv]});
  }
  void update_star(V s) {
    update(s);
    for (H g : CGAL::halfedges_around_source(s, w_))
      update(w_.target(g));
  }
  void clear_queue() { queue_ = decltype(queue_)(); }
  void rebuild() {
    ++counts_.rebuilds;
    clear_queue();
    for (V v : w_.vertices())
      update(v);
  }

  // pops entries until one collapse is done (true) or the queue is empty (false)
  bool step() {
    while (!queue_.empty()) {
      const Entry e = queue_.top();
      queue_.pop();
      const V v(static_cast<typename V::size_type>(e.v)),
          t(static_cast<typename V::size_type>(e.t));
      if (w_.is_removed(v) || e.stamp != stamp_[e.v])
        continue;
      double c;
      if (w_.is_removed(t) || !legal(v, t, c)) {
        update(v);
        continue;
      }
      collapse(v, t);
      return true;
    }
    return false;
  }

  void collapse(V v, V t) {
    if (level_ > 0) {
      const int level = level_;
      level_ = 0;
      Reason reason = TOPOLOGY;
      double c;
      legal(v, t, c, &reason);
      ++counts_.relaxed_because[reason];
      level_ = level;
    }
    const H h = w_.halfedge(v, t), ho = w_.opposite(h);
    const bool top = !w_.is_border(h), bottom = !w_.is_border(ho);
    const V l = top ? w_.target(w_.next(h)) : Mesh::null_vertex();
    const V r = bottom ? w_.target(w_.next(ho)) : Mesh::null_vertex();
    Record rec;
    rec.vertex = full_[std::size_t(v)];
    rec.target = full_[std::size_t(t)];
    rec.left = top ? full_[std::size_t(l)] : npos;
    rec.right = bottom ? full_[std::size_t(r)] : npos;
    rec.position = w_.point(v);
    rec.face_patches = {{top ? fpatch_[std::size_t(w_.face(h))] : npos,
                         bottom ? fpatch_[std::size_t(w_.face(ho))] : npos}};
    // (on a boundary side the two boundary edges are not merged: they keep their labels)
    const std::size_t vt = epath_[std::size_t(w_.edge(h))];
    const std::size_t vl = top ? epath_[std::size_t(w_.edge(w_.prev(h)))] : npos;
    const std::size_t tl = top ? epath_[std::size_t(w_.edge(w_.next(h)))] : npos;
    const std::size_t vr = bottom ? epath_[std::size_t(w_.edge(w_.next(ho)))] : npos;
    const std::size_t tr = bottom ? epath_[std::size_t(w_.edge(w_.prev(ho)))] : npos;
    rec.edge_paths = {{vt, vl, vr, tl, tr}};
    rec.level = level_;
    records_.push_back(rec);

    const Point_3 pt = w_.point(t);
    Quadric q = q_[std::size_t(v)];
    for (int k = 0; k < 10; ++k)
      q[k] += q_[std::size_t(t)][k];
    const std::size_t full_t = full_[std::size_t(t)], lm_t = lm_[std::size_t(t)];

    const V s = CGAL::Euler::collapse_edge(w_.edge(h), w_);
    // the surviving element takes the identity and the position of t
    w_.point(s) = pt;
    full_[std::size_t(s)] = full_t;
    lm_[std::size_t(s)] = lm_t;
    q_[std::size_t(s)] = q;
    if (top) {
      const H sl = w_.halfedge(s, l);
      CGAL_assertion(sl != Mesh::null_halfedge());
      epath_[std::size_t(w_.edge(sl))] = vl != npos ? vl : tl;
    }
    if (bottom) {
      const H sr = w_.halfedge(s, r);
      CGAL_assertion(sr != Mesh::null_halfedge());
      epath_[std::size_t(w_.edge(sr))] = vr != npos ? vr : tr;
    }

    --remaining_;
    ++counts_.collapses;
    ++counts_.per_level[level_];
    last_ = s;
    if (progress_)
      progress_(counts_.collapses, total_);
    update_star(s);
  }

  Mesh w_;
  const Simplification_input_labels& labels_;
  Simplification_parameters param_;
  std::size_t mesh_id_;
  std::function<void(std::size_t, std::size_t)> progress_;
  std::array<double, 3> cos_max_;
  typename GeomTraits::Collinear_3 collinear_ = GeomTraits().collinear_3_object();
  std::vector<std::size_t> full_, lm_, epath_, fpatch_;
  std::vector<Quadric> q_;
  std::vector<std::pair<std::size_t, std::size_t>> landmark_pairs_;
  std::vector<unsigned> stamp_;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> queue_;
  std::vector<Record> records_;
  Simplification_counts counts_;
  std::size_t remaining_ = 0, total_ = 0;
  int level_ = 0;
  V last_;
};

} // namespace internal
} // namespace Surface_mesh_cross_parameterization
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_CROSS_PARAMETERIZATION_INTERNAL_CONSTRAINED_SIMPLIFICATION_H
