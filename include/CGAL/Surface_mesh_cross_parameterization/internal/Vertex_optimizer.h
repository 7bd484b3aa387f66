// Copyright (c) 2026 The Advancing_front_meshing project.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s): The Advancing_front_meshing team

#ifndef CGAL_SURFACE_MESH_CROSS_PARAMETERIZATION_INTERNAL_VERTEX_OPTIMIZER_H
#define CGAL_SURFACE_MESH_CROSS_PARAMETERIZATION_INTERNAL_VERTEX_OPTIMIZER_H

#include <CGAL/Surface_mesh_cross_parameterization/internal/Local_chart.h>
#include <CGAL/Surface_mesh_cross_parameterization/internal/Meta_mesh.h>
#include <CGAL/Surface_mesh_cross_parameterization/internal/Stretch_metric.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <map>
#include <set>
#include <unordered_map>
#include <utility>
#include <vector>
#ifdef CGAL_SMCP_DEBUG_SPLIT
#include <iostream>
#endif

namespace CGAL {
namespace Surface_mesh_cross_parameterization {
namespace internal {

// The vertex optimization of Section 3.4.1: a vertex v of A = M[s] is moved on B = M[1-s]
// inside its neighbourhood. In the local chart (Local_chart.h) the pieces of B are triangles
// tau on which chart -> B is affine, and the star triangles t_i = (v^, w_i, w_i+1) on which
// chart -> A is affine; the new map on N(v) is their overlay, so its distortion for a candidate
// v^ is exactly sum_{tau, i} |tau n t_i| * L2-density(tau, t_i) (computed by clipping). The
// candidates are searched by line searches inside the kernel of the chart polygon; the best
// one is then rebuilt with exact predicates (which star triangle holds each free vertex of B,
// which tau holds v^, which edges of which tau each spoke crosses), every new meta triangle is
// checked to be strictly positive in its host face on both meshes, the boundary chain and the
// covered areas of the neighbourhood to be unchanged, and the exact distortion to decrease;
// otherwise the whole operation is discarded.
//
// Kinks (3.4.3): a spoke crossing a diagonal of a non-triangular piece gets a KINK vertex (the
// image of the edge of A bends there on B); these break points are always inserted rather than
// only when the straight segment would leave the piece, and are removed by the next
// optimization of a neighbourhood that contains them.
template <class Mesh>
class Vertex_optimizer {
public:
  typedef Meta_mesh<Mesh> MM;
  typedef Local_chart<Mesh> Chart;
  typedef typename MM::vertex_descriptor vertex_descriptor;
  typedef typename MM::halfedge_descriptor halfedge_descriptor;
  typedef typename MM::face_descriptor face_descriptor;
  typedef typename MM::Bary Bary;
  typedef typename MM::Location Location;
  typedef typename MM::Point_3 Point_3;

  struct Options {
    int line_search_rounds = 2;  // each round: two orthogonal line searches
    int golden_iterations = 0; // > 0: golden-section line searches of this many steps, else Brent
    int max_line_evaluations = 16;      // Brent's method: evaluations per line search at most
    double line_search_tolerance = 3e-4; // Brent's method: tolerance, relative to the interval
    bool skip_rebuild_without_gain = true; // no exact rebuild when the chart energy does not improve
    bool remove_unneeded_kinks = true; // remove kink / Steiner points when the polygon around
                                       // them can be triangulated validly on both meshes
    bool try_current_layout = false;   // also try the other mesh's vertices where they are
                                       // (besides their mean-value relaxation)
  };
  struct Statistics {
    std::size_t attempted = 0, accepted = 0, no_gain = 0, folded = 0, degenerate = 0,
                failed_check = 0, unsupported = 0, convex_fallbacks = 0;
    double max_energy_mismatch = 0;
    // reasons of failed local checks (diagnostics)
    mutable std::size_t split_fail[40] = {};
    mutable std::size_t rebuild_fail[10] = {0, 0, 0, 0, 0, 0, 0, 0, 0, 0};
    mutable std::size_t check_outside = 0, check_orientation = 0, check_boundary = 0, check_area = 0; // |chart estimate - exact| / exact at the rebuilt point
    mutable std::size_t energy_evaluations = 0, rebuilds = 0; // work counters
    std::size_t on_path_attempted = 0, on_path_accepted = 0; // vertices inside a kept path
    std::size_t on_path_moved = 0; // distinct vertices inside a kept path moved at least once
    // charts of a vertex inside a kept path with a one-face side (split in two virtual star
    // triangles), and the accepted moves among them
    std::size_t on_path_split_attempted = 0, on_path_split_accepted = 0;
    std::size_t ear_tau_splits = 0; // boundary ear splits whose chord held no vertex of B
    // charts with a flat piece of the other mesh (a face with its three corners on a kept path,
    // see Local_chart::pin_flat_pieces()), and the accepted moves among them
    std::size_t flat_piece_attempted = 0, flat_piece_accepted = 0;
  };

private:
  struct Patch;

public:
  explicit Vertex_optimizer(MM& mm, Options opt = Options()) : mm_(mm), opt_(opt) {}
  const Statistics& statistics() const { return stats_; }

  /// optimizes the image of the vertex `v` of M[s]; true if the map was changed
  bool optimize(int s, vertex_descriptor v) {
    ++stats_.attempted;
    old_cache_valid_ = false;
    Chart C(mm_, s);
    if (!C.build(v)) {
      ++stats_.unsupported;
      return false;
    }
    stats_.on_path_attempted += C.on_path;
    stats_.on_path_split_attempted += C.virt >= 0;
    stats_.flat_piece_attempted += C.pinned > 0;
    double e_old = 0;
    for (int t : C.old_tris)
      e_old += mm_.l2_squared(t);
    // two layouts of the vertices of the other mesh inside the neighbourhood: their current
    // positions (when these give a valid chart) and the mean-value relaxation of 3.4.1
    Patch best;
    double e_best = std::numeric_limits<double>::infinity();
    int reason = 0; // why no candidate: 1 folded, 2 degenerate, 3 check, 4 no gain in the chart
    for (int mode = opt_.try_current_layout ? 0 : 1; mode < 2; ++mode) {
      bool ok = false;
      C.set_chart(false);
      if (mode == 0)
        ok = C.star_is_valid() && C.place_free_at_current() && C.triangulate_pieces();
      else {
        ok = C.star_is_valid() && C.relax() && C.triangulate_pieces();
        if (!ok) {
          ++stats_.convex_fallbacks;
          C.set_chart(true);
          ok = C.star_is_valid() && C.relax() && C.triangulate_pieces();
        }
      }
      if (!ok) {
        reason = std::max(reason, 1);
        continue;
      }
      Patch P;
      double e_new = 0;
      const int r = candidate(C, e_old, P, e_new);
      if (r != 0) {
        reason = std::max(reason, r);
        continue;
      }
      if (e_new < e_best) {
        e_best = e_new;
        best = std::move(P);
      }
    }
    if (!std::isfinite(e_best)) {
      if (reason == 4)
        ++stats_.no_gain;
      else if (reason == 1)
        ++stats_.folded;
      else if (reason == 2)
        ++stats_.degenerate;
      else
        ++stats_.failed_check;
      return false;
    }
    if (!(e_best < e_old * (1 - 1e-12))) {
      ++stats_.no_gain;
      return false;
    }
    commit(C, best);
    ++stats_.accepted;
    stats_.on_path_accepted += C.on_path;
    stats_.on_path_split_accepted += C.virt >= 0;
    stats_.flat_piece_accepted += C.pinned > 0;
    if (C.on_path) {
      std::vector<char>& moved = path_moved_[s];
      if (moved.size() <= std::size_t(v))
        moved.resize(std::size_t(v) + 1, 0);
      stats_.on_path_moved += !moved[std::size_t(v)];
      moved[std::size_t(v)] = 1;
    }
    return true;
  }

private:
  // line search and exact rebuild on the current layout of chart C; 0 on success
  int candidate(const Chart& C, double e_old, Patch& P, double& e_new) {
    prepare(C);
    double e_est = 0;
    Pt p = search(C, e_est);
    // the chart energy at the best point is the distortion of the rebuilt map (up to rounding and
    // the kink removal below): when it does not improve on the current map, stop here
    if (opt_.skip_rebuild_without_gain && !(e_est < e_old * (1 - 1e-12) * (1 + 1e-6)))
      return 4;
    // a degenerate or sliver-producing optimum: retry closer to the start point
    bool built = rebuild(C, p, P);
    for (double f : {0.999, 0.99, 0.9, 0.5}) {
      if (built)
        break;
      const Pt q{p.x * f, p.y * f};
      P = Patch();
      built = rebuild(C, q, P);
      if (built)
        e_est = energy(C, q);
    }
    if (!built)
      return 2;
    if (!check_and_evaluate(C, P, e_new))
      return 3;
    if (std::isfinite(e_est) && e_new > 0)
      stats_.max_energy_mismatch =
          std::max(stats_.max_energy_mismatch, std::abs(e_est - e_new) / e_new);
    // kinks only where needed: remove every kink / Steiner point whose star can be
    // re-triangulated validly without it, unless that loses the improvement
    if (opt_.remove_unneeded_kinks) {
      Patch Q = P;
      double e_q = 0;
      if (remove_kinks(C, Q) && check_and_evaluate(C, Q, e_q) &&
          (e_q < e_old * (1 - 1e-12) || e_q <= e_new)) {
        P = std::move(Q);
        e_new = e_q;
      }
    }
    return 0;
  }

public:
  /// Updates the map after the vertex split of M[s] that created `v` next to `t` (the mesh has
  /// already been refined in place: the faces around t and v replace the star of t, whose
  /// corners the meta-mesh still has in its cache). The old star of t and the new star of the
  /// edge (t, v) are both laid out in one convex chart (the old 1-ring unfolded on a circle,
  /// t and v placed by Tutte's barycentric embedding, which is valid for a convex boundary);
  /// the old meta triangles (each affine to M[1-s]) are overlaid with the new faces (each affine
  /// to M[s]) with exact predicates, then the vertices that are no longer needed (kinks,
  /// points of old edges) are removed. The boundary of the region is unchanged, so the map
  /// stays a bijection; every new meta triangle is checked strictly positive on both meshes.
  /// (`t_is_fixed`: t is a landmark whose image must not move)
  bool split_vertex(int s, vertex_descriptor t, vertex_descriptor v, bool t_is_fixed = false) {
    split_t_fixed_ = t_is_fixed;
    // first keep the image of t (only v is placed), then, unless t is fixed, place both
    // 0: geometric chart (1-ring unfolding), v where it lies in space; 1-4: convex chart, v at
    // the mean of its neighbours (perturbed); 5-8: convex chart, Tutte placement of t and v
    auto run = [&](int attempt, bool dry) {
      const int a = attempt % 9;
      split_strict_ = attempt < 9;
      split_dry_run_ = dry;
      const bool ok = split_vertex(s, t, v, a == 0 ? 0 : (a - 1) % 4, t_is_fixed || a < 5, a == 0);
      split_strict_ = true;
      split_dry_run_ = false;
      return ok;
    };
    // A split at a kept path (t on one): every placement is tried without being committed and
    // the valid one of least distortion (sum of L2^2 over the new meta triangles) is made, the
    // strict ones first. The first valid one may be a sliver that no later optimization
    // repairs: a path ear (v split off along the path, its face (t, wb, v) on the path) bends
    // the path of the other mesh by less than the distance of the nearest node to it, measured
    // on zigzag paths at 1e-3 .. 1e-17 of the chord, with single meta triangles of L2^2 up to
    // 6e11 right after the split. (Only maps with kept paths: the others are unchanged.) Else,
    // the first valid placement.
    if (mm_.has_kept_paths() && !mm_.kept_neighbours(s, t).empty()) {
      for (int phase = 0; phase < 2; ++phase) {
        int best_attempt = -1;
        double best = std::numeric_limits<double>::infinity();
        for (int attempt = 9 * phase; attempt < 9 * phase + 9; ++attempt)
          if (run(attempt, true) && split_dry_energy_ < best) {
            best = split_dry_energy_;
            best_attempt = attempt;
          }
        if (best_attempt >= 0) {
          if (run(best_attempt, false))
            return true;
          break; // (cannot happen: the same placement again; then the first valid one below)
        }
      }
    }
    {
      for (int attempt = 0; attempt < 18; ++attempt) {
#ifdef CGAL_SMCP_DEBUG_SPLIT
        std::size_t before[40];
        std::copy(stats_.split_fail, stats_.split_fail + 40, before);
#endif
        if (run(attempt, false))
          return true;
#ifdef CGAL_SMCP_DEBUG_SPLIT
        for (int q = 0; q < 40; ++q)
          if (stats_.split_fail[q] != before[q])
            std::cerr << "  attempt " << attempt << " fails " << q << std::endl;
#endif
      }
    }
#ifdef CGAL_SMCP_DEBUG_SPLIT
    std::cerr << "split failed:";
    for (int q = 0; q < 40; ++q)
      if (stats_.split_fail[q])
        std::cerr << " " << q << ":" << stats_.split_fail[q];
    std::cerr << std::endl;
#endif
    return false;
  }

private:
  bool split_vertex(int s, vertex_descriptor t, vertex_descriptor v, int attempt, bool keep_t,
                    bool geometric);

  // ------------------------------------------------------------------ energy in the chart
  struct Form {
    double a, b, c; // symmetric 2x2
  };
  struct Tau_data {
    Pt c[3];
    Form G; // chart -> B
    double u[3], w[3]; // sqrt(det G) G and G / det G (see energy())
    bool valid;        // det G > 0
    int m[3];    // corners in tau_nodes_
    double area; // of the triangle in the chart
  };
  std::vector<Pt> tau_nodes_;              // the chart nodes that are corners of a tau
  mutable std::vector<double> node_d_;     // per tau node and spoke j: cross2(p, W_j, node)
  mutable std::vector<int> node_wedge_;    // per tau node: the star triangle holding it, or -1
  mutable std::vector<double> acc_;        // per star triangle: U[3], V[3]
  std::vector<Tau_data> td_;
  std::vector<Form> FA_; // per star triangle: Gram matrix of the A edge vectors (w_i - v, w_i+1 - v)

  static Form gram(const Point_3& p0, const Point_3& p1, const Point_3& p2) {
    const double ux = p1.x() - p0.x(), uy = p1.y() - p0.y(), uz = p1.z() - p0.z();
    const double vx = p2.x() - p0.x(), vy = p2.y() - p0.y(), vz = p2.z() - p0.z();
    return Form{ux * ux + uy * uy + uz * uz, ux * vx + uy * vy + uz * vz, vx * vx + vy * vy + vz * vz};
  }
  // pull back F (Gram matrix in the basis of the chart edge vectors u, v) to chart coordinates
  static bool pull_back(const Pt& o, const Pt& u1, const Pt& v1, const Form& F, Form& G) {
    const double ux = u1.x - o.x, uy = u1.y - o.y, vx = v1.x - o.x, vy = v1.y - o.y;
    const double det = ux * vy - vx * uy;
    if (!(det > 0))
      return false;
    // inverse of E = [[ux, vx], [uy, vy]]
    const double i00 = vy / det, i01 = -vx / det, i10 = -uy / det, i11 = ux / det;
    // G = inv^T F inv
    const double f00 = F.a, f01 = F.b, f11 = F.c;
    const double m00 = f00 * i00 + f01 * i10, m01 = f00 * i01 + f01 * i11;
    const double m10 = f01 * i00 + f11 * i10, m11 = f01 * i01 + f11 * i11;
    G.a = i00 * m00 + i10 * m10;
    G.b = i00 * m01 + i10 * m11;
    G.c = i01 * m01 + i11 * m11;
    return true;
  }

  void prepare(const Chart& C) {
    td_.clear();
    tau_nodes_.clear();
    std::vector<int> compact(C.nodes.size(), -1);
    for (const auto& T : C.taus) {
      Tau_data d;
      Point_3 q[3];
      for (int j = 0; j < 3; ++j) {
        d.c[j] = C.nodes[T.n[j]].c;
        if (compact[T.n[j]] < 0) {
          compact[T.n[j]] = int(tau_nodes_.size());
          tau_nodes_.push_back(d.c[j]);
        }
        d.m[j] = compact[T.n[j]];
        q[j] = mm_.position(C.o, Location(C.pieces[T.piece].g, T.bb[j]));
      }
      d.G = Form{0, 0, 0};
      pull_back(d.c[0], d.c[1], d.c[2], gram(q[0], q[1], q[2]), d.G);
      const double det = d.G.a * d.G.c - d.G.b * d.G.b;
      d.valid = det > 0;
      const double sq = d.valid ? std::sqrt(det) : 0, id = d.valid ? 1 / det : 0;
      d.u[0] = sq * d.G.a;
      d.u[1] = sq * d.G.b;
      d.u[2] = sq * d.G.c;
      d.w[0] = id * d.G.a;
      d.w[1] = id * d.G.b;
      d.w[2] = id * d.G.c;
      d.area = cross2(d.c[0], d.c[1], d.c[2]) / 2;
      td_.push_back(d);
    }
    FA_.clear();
    const Point_3& pv = mm_.point(C.s, C.v);
    for (int i = 0; i < C.k; ++i)
      FA_.push_back(gram(pv, C.link_point(i), C.link_point(C.next_w(i))));
  }

  // tri n wedge(p; w0, w1) = {x: cross2(p, w0, x) >= 0, cross2(p, w1, x) <= 0} (an angle < pi),
  // with d0 / d1 the values of these two at tri's corners
  static double clip_wedge(const Pt* tri, const double* d0, const double* d1, const Pt& p,
                           const Pt& w1) {
    if (d0[0] <= 0 && d0[1] <= 0 && d0[2] <= 0)
      return 0;
    if (d1[0] >= 0 && d1[1] >= 0 && d1[2] >= 0)
      return 0;
    const bool in0 = d0[0] >= 0 && d0[1] >= 0 && d0[2] >= 0;
    const bool in1 = d1[0] <= 0 && d1[1] <= 0 && d1[2] <= 0;
    if (in0 && in1)
      return cross2(tri[0], tri[1], tri[2]) / 2;
    Pt buf[2][8];
    double dist[8];
    int n = 3, cur = 0;
    for (int j = 0; j < 3; ++j)
      buf[0][j] = tri[j];
    auto clip = [&]() {
      int m = 0;
      for (int j = 0; j < n; ++j) {
        const int jn = j + 1 == n ? 0 : j + 1;
        const Pt &P = buf[cur][j], &Q = buf[cur][jn];
        const double dp = dist[j], dq = dist[jn];
        if (dp >= 0)
          buf[1 - cur][m++] = P;
        if ((dp >= 0) != (dq >= 0)) {
          const double t = dp / (dp - dq);
          buf[1 - cur][m++] = Pt{P.x + t * (Q.x - P.x), P.y + t * (Q.y - P.y)};
        }
      }
      n = m;
      cur = 1 - cur;
    };
    if (!in0) {
      for (int j = 0; j < 3; ++j)
        dist[j] = d0[j];
      clip();
    }
    if (!in1 && n > 0) {
      if (in0)
        for (int j = 0; j < 3; ++j)
          dist[j] = -d1[j];
      else
        for (int j = 0; j < n; ++j)
          dist[j] = -cross2(p, w1, buf[cur][j]);
      clip();
    }
    double area = 0;
    for (int j = 1; j + 1 < n; ++j)
      area += cross2(buf[cur][0], buf[cur][j], buf[cur][j + 1]);
    return area / 2;
  }

  // energy() by wedges: for v^ = p strictly inside the kernel, every ray from p leaves the chart
  // polygon once, so tau n t_i = tau n wedge_i (the taus tile the polygon); a tau whose three
  // corners lie in one wedge (the usual case) is inside it, the others are clipped by the two
  // spokes of each wedge they meet
  //
  // The energy of the neighbourhood for v^ = p. For a star triangle t_i (form GA of chart -> A)
  // and a piece tau (form Gt of chart -> B) overlapping on an area a, the term of eq. 3.2 is
  // a n / 2 (sqrt(det Gt) / det GA KA + sqrt(det GA) / det Gt Kt), n = n(GA, Gt) the bilinear
  // form det1 tr(G1^-1 G2); n is linear in Gt, so each star triangle needs only the sums of
  // a sqrt(det Gt) Gt and of a Gt / det Gt over its pieces (KA, Kt: the mesh-area factors).
  double energy(const Chart& C, const Pt& p) const {
    ++stats_.energy_evaluations;
    const double inf = std::numeric_limits<double>::infinity();
    const double A1 = mm_.mesh_area(0), A2 = mm_.mesh_area(1);
    const double K12 = A1 / (A2 * A2), K21 = A2 / (A1 * A1);
    const double KA = C.s == 0 ? K12 : K21, Kt = C.s == 0 ? K21 : K12;
    const int k = C.k, nw = C.nw;
    const std::size_t nn = tau_nodes_.size();
    node_d_.resize(nn * nw);
    node_wedge_.resize(nn);
    for (std::size_t u = 0; u < nn; ++u) {
      const Pt& c = tau_nodes_[u];
      double* D = &node_d_[u * nw];
      for (int j = 0; j < nw; ++j)
        D[j] = (C.W[j].x - p.x) * (c.y - p.y) - (C.W[j].y - p.y) * (c.x - p.x);
      int wi = -1;
      for (int i = 0; i < k; ++i)
        if (D[i] >= 0 && D[C.next_w(i)] < 0) {
          wi = i;
          break;
        }
      node_wedge_[u] = wi;
    }
    acc_.assign(6 * k, 0.);
    auto add = [&](int i, const Tau_data& d, double a) {
      double* U = &acc_[6 * i];
      U[0] += a * d.u[0];
      U[1] += a * d.u[1];
      U[2] += a * d.u[2];
      U[3] += a * d.w[0];
      U[4] += a * d.w[1];
      U[5] += a * d.w[2];
    };
    for (const Tau_data& d : td_) {
      const int w0 = node_wedge_[d.m[0]];
      if (w0 >= 0 && w0 == node_wedge_[d.m[1]] && w0 == node_wedge_[d.m[2]]) {
        if (!(d.area > 0))
          continue;
        if (!d.valid)
          return inf;
        add(w0, d, d.area);
        continue;
      }
      for (int i = 0; i < k; ++i) {
        const int i1 = C.next_w(i);
        const double d0[3] = {node_d_[d.m[0] * nw + i], node_d_[d.m[1] * nw + i],
                              node_d_[d.m[2] * nw + i]};
        const double d1[3] = {node_d_[d.m[0] * nw + i1], node_d_[d.m[1] * nw + i1],
                              node_d_[d.m[2] * nw + i1]};
        const double a = clip_wedge(d.c, d0, d1, p, C.W[i1]);
        if (!(a > 0))
          continue;
        if (!d.valid)
          return inf;
        add(i, d, a);
      }
    }
    double e = 0;
    for (int i = 0; i < k; ++i) {
      Form GA;
      if (!pull_back(p, C.W[i], C.W[C.next_w(i)], FA_[i], GA))
        return inf;
      const double detA = GA.a * GA.c - GA.b * GA.b;
      if (!(detA > 0))
        return inf;
      const double* U = &acc_[6 * i];
      auto n = [&](const double* G) { return GA.a * G[2] + GA.c * G[0] - 2 * GA.b * G[1]; };
      e += (n(U) / detA * KA + std::sqrt(detA) * n(U + 3) * Kt) / 2;
    }
    return e;
  }

  // golden-section search on [a, b] (iterations + 2 evaluations); x, fx: the best point found if
  // it improves on the given fx
  template <class F>
  static void golden_section(double lo, double hi, double& x, double& fx, int iterations,
                             const F& f) {
    const double golden = (std::sqrt(5.) - 1) / 2;
    double x1 = hi - golden * (hi - lo), x2 = lo + golden * (hi - lo);
    double f1 = f(x1), f2 = f(x2);
    for (int it = 0; it < iterations; ++it) {
      if (f1 < f2) {
        hi = x2;
        x2 = x1;
        f2 = f1;
        x1 = hi - golden * (hi - lo);
        f1 = f(x1);
      } else {
        lo = x1;
        x1 = x2;
        f1 = f2;
        x2 = lo + golden * (hi - lo);
        f2 = f(x2);
      }
    }
    const double tb = f1 < f2 ? x1 : x2, fb = std::min(f1, f2);
    if (fb < fx) {
      fx = fb;
      x = tb;
    }
  }
  // Brent's minimization of f on [a, b] from the point x (value fx, a < x < b): parabolic steps
  // through the three best points when they stay inside the bracket and shrink it, golden-section
  // steps otherwise; stops when the bracket is below ~4 tol or after max_evals evaluations. x and
  // fx return the best point found (never worse than the start).
  template <class F>
  static void brent(double a, double b, double& x, double& fx, double tol, int max_evals,
                    const F& f) {
    const double cg = 0.3819660112501051;
    double w = x, v = x, fw = fx, fv = fx, d = 0, e = 0;
    for (int it = 0; it < max_evals; ++it) {
      const double xm = (a + b) / 2, tol2 = 2 * tol;
      if (std::abs(x - xm) <= tol2 - (b - a) / 2)
        break;
      bool golden_step = true;
      if (std::abs(e) > tol && std::isfinite(fw) && std::isfinite(fv)) {
        const double r = (x - w) * (fx - fv);
        double q = (x - v) * (fx - fw);
        double pp = (x - v) * q - (x - w) * r;
        q = 2 * (q - r);
        if (q > 0)
          pp = -pp;
        q = std::abs(q);
        const double etemp = e;
        if (!(std::abs(pp) >= std::abs(0.5 * q * etemp) || pp <= q * (a - x) || pp >= q * (b - x))) {
          e = d;
          d = pp / q;
          const double u = x + d;
          if (u - a < tol2 || b - u < tol2)
            d = xm >= x ? tol : -tol;
          golden_step = false;
        }
      }
      if (golden_step) {
        e = x >= xm ? a - x : b - x;
        d = cg * e;
      }
      const double u = std::abs(d) >= tol ? x + d : x + (d >= 0 ? tol : -tol);
      const double fu = f(u);
      if (fu <= fx) {
        if (u >= x)
          a = x;
        else
          b = x;
        v = w;
        fv = fw;
        w = x;
        fw = fx;
        x = u;
        fx = fu;
      } else {
        if (u < x)
          a = u;
        else
          b = u;
        if (fu <= fw || w == x) {
          v = w;
          fv = fw;
          w = u;
          fw = fu;
        } else if (fu <= fv || v == x || v == w) {
          v = u;
          fv = fu;
        }
      }
    }
  }

  // line searches from the current position p = 0 inside the kernel; returns the best point and
  // its energy e_p
  Pt search(const Chart& C, double& e_p) const {
    Pt p{0, 0};
    double ep = energy(C, p);
    // v on a boundary (a kept path) of A: one line search along that line (Section 3.4.2)
    const int rounds = C.line ? 1 : opt_.line_search_rounds, dirs = C.line ? 1 : 2;
    for (int r = 0; r < rounds; ++r)
      for (int q = 0; q < dirs; ++q) {
        const double ang = 0.3 + 2.399963 * r + q * CGAL_PI / 2;
        const Pt d = C.line ? Pt{1., 0.} : Pt{std::cos(ang), std::sin(ang)};
        double lo = -std::numeric_limits<double>::infinity(), hi = -lo;
        for (int i = 0; i < C.k; ++i) {
          const Pt &a = C.W[i], &b = C.W[C.next_w(i)];
          const double g0 = cross2(a, b, p);
          const double sl = (b.x - a.x) * d.y - (b.y - a.y) * d.x;
          if (sl > 0)
            lo = std::max(lo, -g0 / sl);
          else if (sl < 0)
            hi = std::min(hi, -g0 / sl);
        }
        if (!(lo < 0 && hi > 0))
          continue;
        lo *= 0.98;
        hi *= 0.98;
        auto at = [&](double t) { return Pt{p.x + t * d.x, p.y + t * d.y}; };
        double tb = 0, fb = ep;
        if (opt_.golden_iterations > 0)
          golden_section(lo, hi, tb, fb, opt_.golden_iterations,
                         [&](double t) { return energy(C, at(t)); });
        else
          brent(lo, hi, tb, fb, opt_.line_search_tolerance * (hi - lo), opt_.max_line_evaluations,
                [&](double t) { return energy(C, at(t)); });
        if (fb < ep) {
          ep = fb;
          p = at(tb);
        }
      }
    e_p = ep;
    return p;
  }

  // ------------------------------------------------------------------ exact rebuild
  // references to vertices of the patch: >= 0 a meta vertex, < 0 the new vertex -1-r
  struct Patch {
    std::vector<typename MM::Vertex> added;  // added[0] = v^
    std::vector<std::pair<int, Location>> moved; // meta vertex (free vertex of B) -> A-location
    std::vector<std::pair<int, int>> unset;      // (meta vertex, s): no longer a vertex of M[s]
    std::vector<std::array<int, 3>> tris;
    std::vector<std::array<face_descriptor, 2>> hosts; // host[0] on M1, host[1] on M2
  };

  // the A-location on spoke j (v, w_j) at parameter lam from v
  Location spoke_location(const Chart& C, int j, double lam) const {
    if (j < C.k)
      return a_location(C, j, 1 - lam, lam, 0);
    return a_location(C, C.k - 1, 1 - lam, 0, lam); // w_k of an open star
  }
  Location a_location(const Chart& C, int i, double cv, double cw0, double cw1) const {
    Bary b = {0, 0, 0};
    C.from_virtual(i, cw0, cw1);
    b[C.cidx[i][0]] = cv;
    b[C.cidx[i][1]] = cw0;
    b[C.cidx[i][2]] = cw1;
    return Location(C.f[i], b);
  }
  static Bary combine(const std::array<Bary, 3>& bb, double l0, double l1, double l2) {
    Bary r;
    for (int j = 0; j < 3; ++j)
      r[j] = l0 * bb[0][j] + l1 * bb[1][j] + l2 * bb[2][j];
    return r;
  }

  // Triangulation of one cell (the corners `items` of a piece of the overlay inside one face of
  // each mesh, sorted around their centroid), shared by rebuild() and split_vertex():
  // fan_from_a_corner() appends the fan from the first corner whose triangles are all
  // `positive` and returns true (nothing is appended otherwise); has_positive_triple() tells
  // whether some three corners are not collinear on mesh s (else the cell is empty);
  // fan_around() appends the fan around a Steiner item, false if a triangle is not `positive`.
  template <class Item, class Positive>
  static bool fan_from_a_corner(const std::vector<Item>& items, const Positive& positive,
                                const face_descriptor (&host)[2], Patch& P) {
    const std::size_t n = items.size();
    for (std::size_t a = 0; a < n; ++a) {
      bool ok = true;
      for (std::size_t q = 1; q + 1 < n && ok; ++q)
        ok = positive(items[a], items[(a + q) % n], items[(a + q + 1) % n]);
      if (!ok)
        continue;
      for (std::size_t q = 1; q + 1 < n; ++q) {
        P.tris.push_back({items[a].ref, items[(a + q) % n].ref, items[(a + q + 1) % n].ref});
        P.hosts.push_back({host[0], host[1]});
      }
      return true;
    }
    return false;
  }
  template <class Item>
  static bool has_positive_triple(const std::vector<Item>& items, int s) {
    const std::size_t n = items.size();
    for (std::size_t q = 0; q + 2 < n; ++q)
      for (std::size_t r = q + 1; r + 1 < n; ++r)
        for (std::size_t u = r + 1; u < n; ++u)
          if (MM::positive(items[q].b[s], items[r].b[s], items[u].b[s]))
            return true;
    return false;
  }
  template <class Item, class Positive>
  static bool fan_around(const Item& st, const std::vector<Item>& items, const Positive& positive,
                         const face_descriptor (&host)[2], Patch& P) {
    const std::size_t n = items.size();
    for (std::size_t q = 0; q < n; ++q) {
      if (!positive(st, items[q], items[(q + 1) % n]))
        return false;
      P.tris.push_back({st.ref, items[q].ref, items[(q + 1) % n].ref});
      P.hosts.push_back({host[0], host[1]});
    }
    return true;
  }

  bool rebuild(const Chart& C, const Pt& p, Patch& P) const {
    ++stats_.rebuilds;
    auto fail = [&](int r) {
      ++stats_.rebuild_fail[std::min(r, 9)];
      return false;
    };
    const int k = C.k, nw = C.nw;
    for (int i = 0; i < k; ++i)
      if (orient2(p, C.W[i], C.W[C.next_w(i)]) != CGAL::POSITIVE)
        return fail(1);
    // star triangle of every free vertex of B (tri_of2: the second one of a node on the line
    // of a kept path, which has star triangles on both sides)
    std::unordered_map<int, int> tri_of, tri_of2;
    for (int u : C.free_nodes) {
      const Pt& X = C.nodes[u].c;
      int found = -1;
      for (int i = 0; i < k; ++i) {
        const auto o1 = orient2(p, C.W[i], X);
        const double dw = std::sqrt((C.W[i].x - p.x) * (C.W[i].x - p.x) + (C.W[i].y - p.y) * (C.W[i].y - p.y));
        if (o1 == CGAL::ZERO || std::abs(cross2(p, C.W[i], X)) < 1e-10 * dw * std::sqrt(C.scale2()))
          return fail(2);
        if (o1 == CGAL::POSITIVE && orient2(p, C.W[C.next_w(i)], X) == CGAL::NEGATIVE)
          found = i;
      }
      if (found < 0 || orient2(C.W[found], C.W[C.next_w(found)], X) != CGAL::POSITIVE)
        return fail(3);
      { // nor nearly on the link: a later chart of the star would round it onto the link edge
        const Pt &wa = C.W[found], &wb = C.W[C.next_w(found)];
        const double dl = std::sqrt((wb.x - wa.x) * (wb.x - wa.x) + (wb.y - wa.y) * (wb.y - wa.y));
        if (cross2(wa, wb, X) < 1e-10 * dl * std::sqrt(C.scale2()))
          return fail(3);
      }
      tri_of[u] = found;
    }
    // vertices of B on the line of an open star (a kept path): on the spoke (v^, w_0) or
    // (v^, w_jb)
    std::vector<std::pair<int, Location>> line_moves;
    if (C.line)
      for (std::size_t u = 0; u < C.nodes.size(); ++u) {
        const auto& nd = C.nodes[u];
        if (!nd.on_line || !nd.structural)
          continue;
        if (nd.c.x == p.x)
          return fail(2);
        const int j = nd.c.x > p.x ? 0 : C.jb;
        const double lam = (nd.c.x - p.x) / (C.W[j].x - p.x);
        if (!(lam > 0 && lam < 1))
          return fail(3);
        tri_of[int(u)] = j < k ? j : k - 1;
        if (C.on_path)
          tri_of2[int(u)] = (j + k - 1) % k;
        line_moves.push_back({nd.meta, spoke_location(C, j, lam)});
      }
    // tau holding v^ (on an open star: on the boundary edge of a tau along the line; on a kept
    // path: on the edge along the line of a tau on each side, tp and tp2)
    int tp = -1, zero_edge = -1, tp2 = -1, zero_edge2 = -1;
    for (std::size_t t = 0; t < C.taus.size() && (tp < 0 || (C.on_path && tp2 < 0)); ++t) {
      const auto& T = C.taus[t];
      bool in = true;
      int ze = -1;
      for (int j = 0; j < 3 && in; ++j) {
        const auto& na = C.nodes[T.n[j]];
        const auto& nb = C.nodes[T.n[(j + 1) % 3]];
        const auto ori = orient2(na.c, nb.c, p);
        if (C.line && ori == CGAL::ZERO && (T.on_bnd[j] || C.on_path) && na.c.y == 0 &&
            nb.c.y == 0 && ze < 0)
          ze = j;
        else
          in = ori == CGAL::POSITIVE;
      }
      if (in && C.line != (ze < 0)) {
        if (tp < 0) {
          tp = int(t);
          zero_edge = ze;
        } else {
          tp2 = int(t);
          zero_edge2 = ze;
        }
      }
    }
    if (tp < 0 || (C.on_path && tp2 < 0))
      return fail(4);
    // v^ not within rounding of an edge of its tau (a later chart would put it on the edge);
    // on a kept path, of either tau (v^ is a corner of a cell of each, below)
    for (int side = 0; side < (tp2 >= 0 ? 2 : 1); ++side) {
      const auto& T = C.taus[side == 0 ? tp : tp2];
      const int ze = side == 0 ? zero_edge : zero_edge2;
      for (int j = 0; j < 3; ++j) {
        if (j == ze)
          continue;
        const Pt &a = C.nodes[T.n[j]].c, &b = C.nodes[T.n[(j + 1) % 3]].c;
        const double l = std::sqrt((b.x - a.x) * (b.x - a.x) + (b.y - a.y) * (b.y - a.y));
        if (cross2(a, b, p) < 1e-10 * l * std::sqrt(C.scale2()))
          return fail(4);
      }
    }
    P.added.clear();
    {
      typename MM::Vertex nv;
      nv.loc[C.s] = mm_.vertex_location(C.s, C.v);
      const auto& T = C.taus[tp];
      const Pt &c0 = C.nodes[T.n[0]].c, &c1 = C.nodes[T.n[1]].c, &c2 = C.nodes[T.n[2]].c;
      const double D = cross2(c0, c1, c2);
      // the weight of corner j is 0 exactly on the opposite edge (j+1, j+2)
      nv.loc[C.o] = Location(C.pieces[T.piece].g,
                             combine(T.bb, zero_edge == 1 ? 0. : cross2(p, c1, c2) / D,
                                     zero_edge == 2 ? 0. : cross2(c0, p, c2) / D,
                                     zero_edge == 0 ? 0. : cross2(c0, c1, p) / D));
      nv.mesh_vertex[C.s] = int(C.v);
      P.added.push_back(nv);
    }
    const int p_ref = -1;
    // spoke crossings
    struct Cross {
      int ref;
      Pt c;
    };
    std::map<std::array<int, 3>, Cross> crossings; // (spoke, a, b), a < b
    auto on_axis = [&](int n) {
      return C.nodes[n].c.y == 0 && (C.nodes[n].on_line || n == C.wnode[0] || n == C.wnode[C.jb]);
    };
    std::set<std::pair<int, int>> done_edges;
    for (std::size_t t = 0; t < C.taus.size(); ++t) {
      const auto& T = C.taus[t];
      for (int e = 0; e < 3; ++e) {
        if (T.on_bnd[e])
          continue;
        const int a = T.n[e], b = T.n[(e + 1) % 3];
        if (!done_edges.insert({std::min(a, b), std::max(a, b)}).second)
          continue;
        // (on a kept path: an edge along the line lies on the spokes (v^, w_0), (v^, w_jb))
        if (C.on_path && on_axis(a) && on_axis(b))
          continue;
        const Pt &pa = C.nodes[a].c, &pb = C.nodes[b].c;
        for (int j = 0; j < nw; ++j) {
          const Pt& wj = C.W[j];
          const int wn = C.wnode[j];
          if (a == wn || b == wn) {
            if (orient2(p, wj, a == wn ? pb : pa) == CGAL::ZERO)
              return fail(5);
            continue;
          }
          const auto oa = orient2(p, wj, pa), ob = orient2(p, wj, pb);
          if (oa == CGAL::ZERO || ob == CGAL::ZERO || oa == ob)
            continue;
          const auto op = orient2(pa, pb, p), ow = orient2(pa, pb, wj);
          if (op == CGAL::ZERO || ow == CGAL::ZERO)
            return fail(6);
          if (op == ow)
            continue;
          const double da = cross2(p, wj, pa), db = cross2(p, wj, pb);
          const double tt = da / (da - db);
          const Pt dvec{wj.x - p.x, wj.y - p.y};
          const double den = (pb.x - pa.x) * dvec.y - (pb.y - pa.y) * dvec.x;
          const double lam = ((pb.x - pa.x) * (pa.y - p.y) - (pb.y - pa.y) * (pa.x - p.x)) / den;
          // keep clear of near-coincidences (they would only produce slivers)
          if (!(tt > 1e-9 && tt < 1 - 1e-9 && lam > 1e-9 && lam < 1 - 1e-9))
            return fail(7);
          typename MM::Vertex nv;
          nv.loc[C.s] = spoke_location(C, j, lam);
          Bary bb;
          for (int q = 0; q < 3; ++q)
            bb[q] = (1 - tt) * T.bb[e][q] + tt * T.bb[(e + 1) % 3][q];
          nv.loc[C.o] = Location(C.pieces[T.piece].g, bb);
          P.added.push_back(nv);
          crossings[{j, std::min(a, b), std::max(a, b)}] =
              Cross{-int(P.added.size()), Pt{pa.x + tt * (pb.x - pa.x), pa.y + tt * (pb.y - pa.y)}};
        }
      }
    }
    // free vertices of B: new A-locations
    P.moved.clear();
    for (int u : C.free_nodes) {
      const int i = tri_of[u];
      const Pt &X = C.nodes[u].c, &wa = C.W[i], &wb = C.W[C.next_w(i)];
      const double D = cross2(p, wa, wb);
      P.moved.push_back({C.nodes[u].meta, a_location(C, i, cross2(X, wa, wb) / D,
                                                     cross2(p, X, wb) / D, cross2(p, wa, X) / D)});
    }
    P.moved.insert(P.moved.end(), line_moves.begin(), line_moves.end());
    // cells tau n t_i; every item carries its coordinates in both host faces, and the fans are
    // validated with the exact orientation of the stored coordinates (the certificate's test)
    P.tris.clear();
    P.hosts.clear();
    std::unordered_map<int, int> moved_index;
    for (std::size_t j = 0; j < P.moved.size(); ++j)
      moved_index[P.moved[j].first] = int(j);
    struct Item {
      int ref;
      Pt c;
      double ang;
      Bary b[2];
    };
    const double scale2 = C.scale2();
    for (std::size_t t = 0; t < C.taus.size(); ++t) {
      const auto& T = C.taus[t];
      const face_descriptor g = C.pieces[T.piece].g;
      for (int i = 0; i < k; ++i) {
        face_descriptor host[2];
        host[C.s] = C.f[i];
        host[C.o] = g;
        std::vector<Item> items;
        auto push = [&](int ref, const Pt& c) {
          Item it;
          it.ref = ref;
          it.c = c;
          it.ang = 0;
          for (int side = 0; side < 2; ++side)
            if (!mm_.to_face(side, location(P, moved_index, ref, side, C.s), host[side], it.b[side]))
              return false;
          items.push_back(it);
          return true;
        };
        for (int j = 0; j < 3; ++j) {
          const auto& nd = C.nodes[T.n[j]];
          bool in;
          if (nd.boundary)
            in = nd.tri[0] == i || nd.tri[1] == i;
          else {
            in = tri_of[T.n[j]] == i;
            if (!in && C.on_path) {
              auto it2 = tri_of2.find(T.n[j]);
              in = it2 != tri_of2.end() && it2->second == i;
            }
          }
          if (in && !push(nd.meta, nd.c))
            return fail(9);
        }
        if ((int(t) == tp || int(t) == tp2) && !push(p_ref, p))
          return fail(9);
        for (int sp : {i, C.next_w(i)})
          for (int e = 0; e < 3; ++e) {
            const int a = T.n[e], b = T.n[(e + 1) % 3];
            auto it = crossings.find({sp, std::min(a, b), std::max(a, b)});
            if (it != crossings.end() && !push(it->second.ref, it->second.c))
              return fail(9);
          }
        if (items.size() < 3)
          continue;
        const Pt m = sort_around_centroid(items);
        // positive on both meshes (exact), and no edge shorter than 1e-7 times the chart size
        // at a vertex placed by this operation (keeps the meta-mesh free of slivers whose
        // coordinates would be dominated by rounding)
        auto is_new = [&](const Item& x) { return x.ref < 0 || moved_index.count(x.ref) != 0; };
        auto short_edge = [&](const Item& x, const Item& y) {
          if (!is_new(x) && !is_new(y))
            return false;
          const double dx = x.c.x - y.c.x, dy = x.c.y - y.c.y;
          return dx * dx + dy * dy < 1e-14 * scale2;
        };
        auto positive = [&](const Item& a, const Item& b, const Item& c) {
          return MM::positive(a.b[0], b.b[0], c.b[0]) && MM::positive(a.b[1], b.b[1], c.b[1]) &&
                 !short_edge(a, b) && !short_edge(b, c) && !short_edge(c, a);
        };
        if (fan_from_a_corner(items, positive, host, P))
          continue;
        // no positive fan from a corner: an empty (flat) cell, or a Steiner point at the center
        if (!has_positive_triple(items, C.s))
          continue; // all points on one line of the host face of A: the cell is empty
        const Pt &wa = C.W[i], &wb = C.W[C.next_w(i)];
        const double D = cross2(p, wa, wb);
        typename MM::Vertex nv;
        nv.loc[C.s] = a_location(C, i, cross2(m, wa, wb) / D, cross2(p, m, wb) / D,
                                 cross2(p, wa, m) / D);
        const Pt &c0 = C.nodes[T.n[0]].c, &c1 = C.nodes[T.n[1]].c, &c2 = C.nodes[T.n[2]].c;
        const double E = cross2(c0, c1, c2);
        nv.loc[C.o] = Location(g, combine(T.bb, cross2(m, c1, c2) / E, cross2(c0, m, c2) / E,
                                          cross2(c0, c1, m) / E));
        P.added.push_back(nv);
        Item st;
        st.ref = -int(P.added.size());
        for (int side = 0; side < 2; ++side)
          mm_.to_face(side, nv.loc[side], host[side], st.b[side]);
        if (!fan_around(st, items, positive, host, P))
          return fail(8);
      }
    }
    return !P.tris.empty();
  }

  // Removes the kink and Steiner vertices of the patch whose star can be re-triangulated
  // without them, validly on both meshes (the triangles on each side of the edge of A that
  // holds a kink are re-triangulated separately, so that edge stays an edge). Returns true if
  // any vertex was removed.
  bool remove_kinks(const Chart& C, Patch& P) const {
    std::vector<int> cand;
    for (std::size_t a = 1; a < P.added.size(); ++a)
      cand.push_back(-1 - int(a));
    return remove_vertices(C.s, cand, P);
  }

  // mesh vertex indices of a patch reference
  std::array<int, 2> mesh_vertices(const Patch& P, int ref) const {
    if (ref < 0)
      return {P.added[-1 - ref].mesh_vertex[0], P.added[-1 - ref].mesh_vertex[1]};
    std::array<int, 2> r = {mm_.vertex(ref).mesh_vertex[0], mm_.vertex(ref).mesh_vertex[1]};
    for (const auto& u : P.unset)
      if (u.first == ref)
        r[u.second] = -1;
    return r;
  }

  // Removes the given vertices of the patch that are neither a mesh vertex nor the crossing of
  // an edge of each mesh (kinks, Steiner points, points of one mesh's edge inside a face of the
  // other) whenever their star can be re-triangulated without them validly on both meshes; the
  // triangles are grouped by host-face pair (at most two groups: the vertex lies on at most one
  // edge), each group's link is re-triangulated by ear clipping (exact on both meshes).
  bool remove_vertices(int s, const std::vector<int>& candidates, Patch& P) const {
    const int o = 1 - s;
    std::unordered_map<int, int> moved_index;
    for (std::size_t j = 0; j < P.moved.size(); ++j)
      moved_index[P.moved[j].first] = int(j);
    bool removed_any = false;
    for (int ref : candidates) {
      const auto mv = mesh_vertices(P, ref);
      if (mv[0] >= 0 || mv[1] >= 0)
        continue;
      const int sa = MM::support_size(location(P, moved_index, ref, s, s).second);
      const int sb = MM::support_size(location(P, moved_index, ref, o, s).second);
      if (sa < 2 || sb < 2 || (sa == 2 && sb == 2))
        continue;
      std::vector<std::size_t> star;
      for (std::size_t t = 0; t < P.tris.size(); ++t)
        if (P.tris[t][0] == ref || P.tris[t][1] == ref || P.tris[t][2] == ref)
          star.push_back(t);
      if (star.size() < 3)
        continue;
      std::vector<std::array<face_descriptor, 2>> groups;
      bool ok = true;
      for (std::size_t t : star)
        if (std::find(groups.begin(), groups.end(), P.hosts[t]) == groups.end())
          groups.push_back(P.hosts[t]);
      if (groups.size() > 2)
        continue;
      std::vector<std::array<int, 3>> new_tris;
      std::vector<std::array<face_descriptor, 2>> new_hosts;
      for (const auto& grp : groups) {
        // link path of the triangles of this group
        std::unordered_map<int, int> nxt;
        std::unordered_set<int> targets;
        for (std::size_t t : star) {
          if (P.hosts[t] != grp)
            continue;
          auto tr = P.tris[t];
          while (tr[0] != ref)
            std::rotate(tr.begin(), tr.begin() + 1, tr.end());
          nxt[tr[1]] = tr[2];
          targets.insert(tr[2]);
        }
        int start = nxt.begin()->first;
        for (const auto& e : nxt)
          if (!targets.count(e.first))
            start = e.first;
        std::vector<int> poly;
        int x = start;
        while (true) {
          poly.push_back(x);
          auto it = nxt.find(x);
          if (it == nxt.end() || poly.size() > nxt.size() + 1)
            break;
          x = it->second;
          if (x == start)
            break;
        }
        const bool closed = x == start;
        if ((closed && groups.size() != 1) || (!closed && poly.size() != nxt.size() + 1)) {
          ok = false;
          break;
        }
        if (poly.size() < 3) {
          ok = false;
          break;
        }
        const face_descriptor host[2] = {grp[0], grp[1]};
        std::vector<std::array<Bary, 2>> b(poly.size());
        for (std::size_t j = 0; j < poly.size() && ok; ++j)
          for (int side = 0; side < 2 && ok; ++side)
            ok = mm_.to_face(side, location(P, moved_index, poly[j], side, s), host[side],
                             b[j][side]);
        if (!ok)
          break;
        std::vector<int> idx(poly.size());
        for (std::size_t j = 0; j < idx.size(); ++j)
          idx[j] = int(j);
        auto pos = [&](int i, int j, int k) {
          return MM::positive(b[i][0], b[j][0], b[k][0]) && MM::positive(b[i][1], b[j][1], b[k][1]);
        };
        auto inside = [&](int i, int j, int k, int q) {
          for (int side = 0; side < 2; ++side)
            if (!MM::positive(b[j][side], b[i][side], b[q][side]) &&
                !MM::positive(b[k][side], b[j][side], b[q][side]) &&
                !MM::positive(b[i][side], b[k][side], b[q][side]))
              return true;
          return false;
        };
        while (idx.size() > 3 && ok) {
          const std::size_t n = idx.size();
          std::size_t ear = n;
          for (std::size_t j = 0; j < n && ear == n; ++j) {
            const int i0 = idx[(j + n - 1) % n], i1 = idx[j], i2 = idx[(j + 1) % n];
            if (!pos(i0, i1, i2))
              continue;
            bool empty = true;
            for (std::size_t q = 0; q < n && empty; ++q)
              if (idx[q] != i0 && idx[q] != i1 && idx[q] != i2 && inside(i0, i1, i2, idx[q]))
                empty = false;
            if (empty)
              ear = j;
          }
          if (ear == n) {
            ok = false;
            break;
          }
          const int i0 = idx[(ear + n - 1) % n], i1 = idx[ear], i2 = idx[(ear + 1) % n];
          new_tris.push_back({poly[i0], poly[i1], poly[i2]});
          new_hosts.push_back({host[0], host[1]});
          idx.erase(idx.begin() + ear);
        }
        if (!ok)
          break;
        if (!pos(idx[0], idx[1], idx[2])) {
          ok = false;
          break;
        }
        new_tris.push_back({poly[idx[0]], poly[idx[1]], poly[idx[2]]});
        new_hosts.push_back({host[0], host[1]});
      }
      if (!ok)
        continue;
      // replace the star
      std::vector<std::array<int, 3>> tris;
      std::vector<std::array<face_descriptor, 2>> hosts;
      std::size_t q = 0;
      for (std::size_t t = 0; t < P.tris.size(); ++t) {
        if (q < star.size() && star[q] == t) {
          ++q;
          continue;
        }
        tris.push_back(P.tris[t]);
        hosts.push_back(P.hosts[t]);
      }
      tris.insert(tris.end(), new_tris.begin(), new_tris.end());
      hosts.insert(hosts.end(), new_hosts.begin(), new_hosts.end());
      P.tris.swap(tris);
      P.hosts.swap(hosts);
      removed_any = true;
    }
    return removed_any;
  }

  Location location(const Patch& P, const std::unordered_map<int, int>& moved_index, int ref,
                    int side, int s) const {
    if (ref < 0)
      return P.added[-1 - ref].loc[side];
    if (side == s) {
      auto it = moved_index.find(ref);
      if (it != moved_index.end())
        return P.moved[it->second].second;
    }
    return mm_.vertex(ref).loc[side];
  }

  bool check_and_evaluate(const Chart& C, const Patch& P, double& e_new) const {
    std::unordered_map<int, int> moved_index;
    for (std::size_t j = 0; j < P.moved.size(); ++j)
      moved_index[P.moved[j].first] = int(j);
    const double A1 = mm_.mesh_area(0), A2 = mm_.mesh_area(1);
    double area_new[2] = {0, 0}, area_old[2] = {0, 0};
    e_new = 0;
    std::vector<std::pair<int, int>> new_edges, old_edges;
    for (std::size_t t = 0; t < P.tris.size(); ++t) {
      std::array<Bary, 3> b[2];
      face_descriptor h[2] = {P.hosts[t][0], P.hosts[t][1]};
      for (int side = 0; side < 2; ++side) {
        for (int j = 0; j < 3; ++j) {
          const Location l = location(P, moved_index, P.tris[t][j], side, C.s);
          if (!mm_.to_face(side, l, h[side], b[side][j])) {
            ++stats_.check_outside;
            return false;
          }
        }
        if (!MM::positive(b[side][0], b[side][1], b[side][2])) {
          ++stats_.check_orientation;
          return false;
        }
      }
      const Triangle_distortion d = mm_.distortion(b, h);
      if (d.degenerate) {
        ++stats_.check_orientation;
        return false;
      }
      e_new += symmetric_l2_squared(d, A1, A2);
      area_new[0] += d.area1;
      area_new[1] += d.area2;
      for (int j = 0; j < 3; ++j)
        new_edges.push_back({P.tris[t][j], P.tris[t][(j + 1) % 3]});
    }
    // (the old side is the same for every candidate of one optimization: computed once)
    const bool cached = old_cache_valid_;
    if (cached) {
      area_old[0] = old_area_[0];
      area_old[1] = old_area_[1];
    } else
      for (int t : C.old_tris) {
        const Triangle_distortion d = mm_.distortion(t);
        area_old[0] += d.area1;
        area_old[1] += d.area2;
        const auto& v = mm_.triangle(t).v;
        for (int j = 0; j < 3; ++j)
          old_edges.push_back({v[j], v[(j + 1) % 3]});
      }
    // the directed edges without a twin (the boundary chain); a duplicated edge never matches.
    // On an open star the chain along the boundary line changes (v^ moves along it): those
    // edges are left out (the covered areas below check that the line is still covered)
    std::unordered_set<int> on_line;
    if (C.open) {
      on_line.insert(-1);
      for (const auto& nd : C.nodes)
        if (nd.c.y == 0)
          on_line.insert(nd.meta);
    }
    auto unmatched = [&](std::vector<std::pair<int, int>> es) {
      std::sort(es.begin(), es.end());
      std::vector<std::pair<int, int>> u;
      for (std::size_t j = 0; j < es.size(); ++j) {
        if ((j > 0 && es[j - 1] == es[j]) || (j + 1 < es.size() && es[j + 1] == es[j]))
          u.push_back({-1000000, -1000000});
        else if (!std::binary_search(es.begin(), es.end(), std::make_pair(es[j].second, es[j].first)) &&
                 !(on_line.count(es[j].first) && on_line.count(es[j].second)))
          u.push_back(es[j]);
      }
      return u;
    };
    if (!cached) {
      old_chain_ = unmatched(old_edges);
      old_area_[0] = area_old[0];
      old_area_[1] = area_old[1];
      old_cache_valid_ = true;
    }
    if (unmatched(new_edges) != old_chain_) {
      ++stats_.check_boundary;
      return false;
    }
    for (int side = 0; side < 2; ++side)
      if (!(std::abs(area_new[side] - area_old[side]) <= 1e-9 * area_old[side])) {
        ++stats_.check_area;
        return false;
      }
    return true;
  }

  void commit(const Chart& C, const Patch& P) {
    for (int t : C.old_tris)
      mm_.remove_triangle(t);
    for (std::size_t n = 0; n < C.nodes.size(); ++n) {
      const auto& nd = C.nodes[n];
      if (!nd.boundary && !nd.is_free && !(nd.on_line && nd.structural))
        mm_.remove_vertex(nd.meta);
      else if (int(n) == C.vnode)
        mm_.set_mesh_vertex(nd.meta, C.s, -1);
    }
    for (const auto& mvd : P.moved)
      mm_.vertex(mvd.first).loc[C.s] = mvd.second;
    std::vector<char> used(P.added.size(), 0);
    used[0] = 1; // v^
    for (const auto& t : P.tris)
      for (int r : t)
        if (r < 0)
          used[-1 - r] = 1;
    std::vector<int> id(P.added.size(), -1);
    for (std::size_t j = 0; j < P.added.size(); ++j)
      if (used[j])
        id[j] = mm_.add_vertex(P.added[j]);
    for (std::size_t t = 0; t < P.tris.size(); ++t) {
      std::array<int, 3> v;
      for (int j = 0; j < 3; ++j)
        v[j] = P.tris[t][j] >= 0 ? P.tris[t][j] : id[-1 - P.tris[t][j]];
      mm_.add_triangle(v, P.hosts[t][0], P.hosts[t][1]);
    }
  }

  MM& mm_;
  Options opt_;
  // the boundary chain and covered areas of the neighbourhood before the operation (per optimize)
  mutable bool old_cache_valid_ = false;
  mutable std::vector<std::pair<int, int>> old_chain_;
  mutable double old_area_[2] = {0, 0};
  bool split_strict_ = true;
  bool split_dry_run_ = false;  // split_vertex(..., attempt, ...): check the patch, do not commit
  double split_dry_energy_ = 0; // the distortion of the patch of the last dry run
  bool split_t_fixed_ = false;
  Statistics stats_;
  std::vector<char> path_moved_[2]; // per mesh vertex: inside a kept path and moved
};

} // namespace internal
} // namespace Surface_mesh_cross_parameterization
} // namespace CGAL

#include <CGAL/Surface_mesh_cross_parameterization/internal/Vertex_optimizer_split.h>

#endif // CGAL_SURFACE_MESH_CROSS_PARAMETERIZATION_INTERNAL_VERTEX_OPTIMIZER_H
