// Copyright (c) 2026 The Advancing_front_meshing project.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s): The Advancing_front_meshing team

#ifndef CGAL_ADVANCING_FRONT_MESHING_INTERNAL_CERTIFIED_SAMPLING_H
#define CGAL_ADVANCING_FRONT_MESHING_INTERNAL_CERTIFIED_SAMPLING_H

// The certified guidance-field sampling of Sections 4.3.2 and 4.6.2 of the reference: an octree
// in each root cell of an `IsosurfaceField`, refined until a single curvature sample per leaf
// makes the guidance field sufficient on the leaf.
//
// Why one sample (centre c, kappa K) per certified leaf suffices. Let K >= kappa_max(x) for every
// point x of the level set in the leaf (eq. 4.18 with certified interval enclosures), let
// L = l(K) = clamp(2 sin(rho/2) / K, [min_size, max_size]) be the sample's ideal size and let the
// leaf be certified: its half-diagonal d (measured from c) satisfies d <= L. The sample adds the
// cone g~(x) = (1 - 1/eta)|x - c| + L/eta to the guidance field, and for every x of the leaf
// |x - c| <= d <= L, hence
//     g(x) <= g~(x) <= (1 - 1/eta) L + L/eta = L <= l(kappa_max(x)) = l(x),
// because l is non-increasing in kappa and K >= kappa_max(x). So the guidance field is
// sufficient (g <= l) at every surface point of every certified leaf, whatever the other samples
// are (they can only lower g), and the certified leaves cover the level set (a node is dropped
// only when its certified enclosure of f excludes the isovalue). This is stronger than the text's
// informal rule ("a lower bound on l greater than half the node diagonal"): the argument above is
// the proof that this rule is enough, and the sample need not lie on the surface (the cone is
// measured in space). Uncertified leaves (max_depth reached) carry no such guarantee.

#include <CGAL/Advancing_front_meshing/Meshing_error.h>
#include <CGAL/Advancing_front_meshing/internal/Interval_bounds.h>

#include <CGAL/Bbox_3.h>
#include <CGAL/FPU.h>
#include <CGAL/Interval_nt.h>

#ifdef CGAL_LINKED_WITH_TBB
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#endif

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <limits>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

namespace CGAL {
namespace Advancing_front_meshing {
namespace internal {

/// a leaf of the certified octree: `box` lies in root cell `cell` (i, j, k). If `certified`,
/// `kappa` is a certified upper bound of kappa_max over the level set in `box` and the
/// half-diagonal of `box` is at most l(kappa) (see the comment at the top of this file), so the
/// sample (centre of `box`, `kappa`) makes the guidance field sufficient on `box`. Otherwise the
/// octree reached its maximum depth and `kappa` is an estimate (see certified_octree()).
/// `kappa_is_bound`: whether `kappa` is a certified upper bound of the maximum curvature of every
/// level set of f through `box` (false for an uncertified leaf whose estimate is below the
/// certified bounds of the node and its ancestors, and for a leaf certified by its size alone,
/// `d <= min_size`, where no finite bound was found: `kappa` is then the curvature whose ideal
/// size is `min_size`).
struct Certified_leaf {
  CGAL::Bbox_3 box;
  std::array<std::size_t, 3> cell;
  double kappa;
  bool certified;
  bool kappa_is_bound;
};

/// counts of certified_octree(): root cells not rejected by the value enclosures
/// (bound_value(), then bound_value_sharp() if the field has it), octree nodes examined
/// (rejected ones included), leaves reported, uncertified leaves among them, the deepest leaf and
/// the largest leaf curvature.
struct Certified_sampling_statistics {
  std::size_t root_cells_crossed = 0, nodes = 0, leaves = 0, uncertified = 0;
  int max_depth = 0;
  double kappa_max = 0;
};

/// the boundaries of the root cells along each axis: `n[a] + 1` values from `domain.min(a)` to
/// `domain.max(a)` (both exact), lo + (hi - lo) i / n in between. Call in round-to-nearest mode;
/// the octree and the boundary extraction both use these values.
inline std::array<std::vector<double>, 3>
root_cell_boundaries(const CGAL::Bbox_3& domain, const std::array<std::size_t, 3>& n) {
  std::array<std::vector<double>, 3> b;
  for (int a = 0; a < 3; ++a) {
    const double lo = domain.min(a), hi = domain.max(a);
    b[a].resize(n[a] + 1);
    for (std::size_t i = 0; i <= n[a]; ++i)
      b[a][i] = i == 0 ? lo : i == n[a] ? hi : lo + (hi - lo) * (double(i) / double(n[a]));
  }
  return b;
}

/// the maximum absolute principal curvature of the level set through a point with gradient `g`
/// and Hessian `h` (xx, xy, xz, yy, yz, zz), from the mean curvature
/// (g^T H g - |g|^2 tr H) / (2|g|^3) and the Gaussian curvature g^T adj(H) g / |g|^4 of the level
/// set; -1 if the gradient vanishes. Round-to-nearest mode.
inline double point_max_curvature(const std::array<double, 3>& g, const std::array<double, 6>& h) {
  const double n2 = g[0] * g[0] + g[1] * g[1] + g[2] * g[2];
  if (!(n2 > 0) || !std::isfinite(n2))
    return -1;
  const double n = std::sqrt(n2);
  const double hxx = h[0], hxy = h[1], hxz = h[2], hyy = h[3], hyz = h[4], hzz = h[5];
  const double gHg = g[0] * (hxx * g[0] + hxy * g[1] + hxz * g[2]) +
                     g[1] * (hxy * g[0] + hyy * g[1] + hyz * g[2]) +
                     g[2] * (hxz * g[0] + hyz * g[1] + hzz * g[2]);
  const double a00 = hyy * hzz - hyz * hyz, a11 = hxx * hzz - hxz * hxz,
               a22 = hxx * hyy - hxy * hxy, a01 = hxz * hyz - hxy * hzz,
               a02 = hxy * hyz - hxz * hyy, a12 = hxy * hxz - hxx * hyz;
  const double gAg = a00 * g[0] * g[0] + a11 * g[1] * g[1] + a22 * g[2] * g[2] +
                     2 * (a01 * g[0] * g[1] + a02 * g[0] * g[2] + a12 * g[1] * g[2]);
  const double mean = (gHg - n2 * (hxx + hyy + hzz)) / (2 * n2 * n);
  const double gauss = gAg / (n2 * n2);
  return std::abs(mean) + std::sqrt((std::max)(0., mean * mean - gauss));
}

template <class Field, class = void>
struct Has_bound_value_sharp : std::false_type {};
template <class Field>
struct Has_bound_value_sharp<
    Field,
    std::void_t<decltype(std::declval<const Field&>().bound_value_sharp(
        std::declval<const CGAL::Bbox_3&>(), std::declval<const std::array<std::size_t, 3>&>()))>>
    : std::true_type {};

/// `Fv` (an enclosure of f over `box`, from `f.bound_value()`) intersected with the field's
/// sharper and costlier value enclosure `f.bound_value_sharp()` if it has one (e.g. the Bernstein
/// hull of `Regular_grid_volume`); round-upward mode
template <class Field>
Interval_nt_advanced sharpened_value_bound(const Field& f, const CGAL::Bbox_3& box,
                                           const std::array<std::size_t, 3>& cell,
                                           const Interval_nt_advanced& Fv) {
  if constexpr (Has_bound_value_sharp<Field>::value)
    return interval_intersection(Fv, Interval_nt_advanced(f.bound_value_sharp(box, cell)));
  else {
    (void)f;
    (void)box;
    (void)cell;
    return Fv;
  }
}

/// Certified enclosures of f, its gradient and its Hessian over `box` (round-upward mode):
/// `f.bound()` intersected with `f.bound_value()` (`Fv`, already computed by the caller) and with
/// the mean-value form f(c) + G . (X - c), c the centre of `box` (valid since f is C^1 in a root
/// cell and the box is convex); the latter is second-order tight where f is smooth.
template <class Field>
void tightened_bounds(const Field& f, const CGAL::Bbox_3& box,
                      const std::array<std::size_t, 3>& cell, const Interval_nt_advanced& Fv,
                      Interval_nt_advanced& F, std::array<Interval_nt_advanced, 3>& G,
                      std::array<Interval_nt_advanced, 6>& H) {
  f.bound(box, cell, F, G, H);
  F = interval_intersection(F, Fv);
  double c[3];
  bool is_point = true;
  for (int a = 0; a < 3; ++a) {
    c[a] = box.min(a) + (box.max(a) - box.min(a)) * 0.5;
    c[a] = (std::min)((std::max)(c[a], box.min(a)), box.max(a));
    is_point = is_point && box.min(a) == box.max(a);
  }
  if (is_point)
    return;
  const Interval_nt_advanced Fc =
      f.bound_value(CGAL::Bbox_3(c[0], c[1], c[2], c[0], c[1], c[2]), cell);
  Interval_nt_advanced mv = Fc;
  for (int a = 0; a < 3; ++a)
    if (box.min(a) < box.max(a))
      mv += G[a] * (Interval_nt_advanced(box.min(a), box.max(a)) - c[a]);
  F = interval_intersection(F, mv);
}

/// The octree of one root cell at a time; `process_root_cell()` is const and thread-safe if the
/// field's const member functions are.
template <class Field>
class Certified_octree_builder {
public:
  typedef Interval_nt_advanced Interval;

  // max_error: the absolute error target of Guidance_field::set_max_error() (0: none)
  Certified_octree_builder(const Field& f, double isovalue, double rho, double min_size,
                           double max_size, int max_depth, double max_error = 0)
      : f_(f), a_(isovalue), min_size_(min_size), max_size_(max_size), max_error_(max_error),
        max_depth_(max_depth),
        size_factor_(2. * std::sin(rho / 2.)), // as Guidance_field computes it (nearest mode)
        bounds_(root_cell_boundaries(f.domain(), f.root_cells())) {}

  const std::array<std::vector<double>, 3>& bounds() const { return bounds_; }

  // Appends the leaves of root cell `c` to `out` in depth-first order (children in the order
  // x, then y, then z bit). Round-upward mode (the caller holds a Protect_FPU_rounding<true>).
  void process_root_cell(const std::array<std::size_t, 3>& c, std::vector<Certified_leaf>& out,
                         Certified_sampling_statistics& st) const {
    CGAL_assertion(CGAL::FPU_get_cw() == CGAL_FE_UPWARD);
    const double inf = std::numeric_limits<double>::infinity();
    // one stack per thread, reused by every root cell (most root cells are rejected at once:
    // an allocation per cell cost as much as their rejection)
    static thread_local std::vector<Node> stack;
    stack.clear();
    stack.push_back(
        Node{CGAL::Bbox_3(bounds_[0][c[0]], bounds_[1][c[1]], bounds_[2][c[2]],
                          bounds_[0][c[0] + 1], bounds_[1][c[1] + 1], bounds_[2][c[2] + 1]),
             0, inf});
    while (!stack.empty()) {
      const Node node = stack.back();
      stack.pop_back();
      ++st.nodes;
      Interval Fv = f_.bound_value(node.box, c);
      if (!interval_contains(Fv, a_))
        continue;
      Fv = sharpened_value_bound(f_, node.box, c, Fv);
      if (!interval_contains(Fv, a_))
        continue;
      if (node.depth == 0)
        ++st.root_cells_crossed;
      Interval F;
      std::array<Interval, 3> G;
      std::array<Interval, 6> H;
      tightened_bounds(f_, node.box, c, Fv, F, G, H);
      if (!interval_contains(F, a_))
        continue;
      const double K = max_curvature_upper_bound(G, H);
      const double d = certified_half_diagonal(node.box);
      if (d <= lower_ideal_size(K)) {
        // an ancestor's bound holds on this subset as well: the smaller one is kept
        const double kb = (std::min)(node.ancestor_kappa, K);
        emit(out, st,
             Certified_leaf{node.box, c, kb < inf ? kb : kappa_of_min_size(), true, kb < inf},
             node.depth);
        continue;
      }
      if (node.depth >= max_depth_) {
        // The finest resolution the octree may use is reached. The sample asks for edges no
        // longer than the leaf's half-diagonal (the finest resolved scale) nor than the ideal
        // size of twice the largest curvature measured on the level set in the leaf; but never
        // for a curvature above a certified bound of the leaf (its own, or an ancestor's: a
        // superset), which is used when it is smaller. (The certified bound alone can be
        // useless: near a critical point of f the lower bound of |grad f| tends to 0 and K to
        // 1e17.)
        const double kb = (std::min)(K, node.ancestor_kappa);
        const double est = estimated_kappa(node.box, d);
        ++st.uncertified;
        emit(out, st, Certified_leaf{node.box, c, (std::min)(est, kb), false, kb <= est},
             node.depth);
        continue;
      }
      const double ak = (std::min)(node.ancestor_kappa, K);
      double mid[3];
      for (int a = 0; a < 3; ++a) {
        mid[a] = node.box.min(a) + (node.box.max(a) - node.box.min(a)) * 0.5;
        mid[a] = (std::min)((std::max)(mid[a], node.box.min(a)), node.box.max(a));
      }
      for (int k = 7; k >= 0; --k) { // pushed in reverse: child 0 is processed first
        double lo[3], hi[3];
        for (int a = 0; a < 3; ++a) {
          const bool upper = (k >> a) & 1;
          lo[a] = upper ? mid[a] : node.box.min(a);
          hi[a] = upper ? node.box.max(a) : mid[a];
        }
        stack.push_back(
            Node{CGAL::Bbox_3(lo[0], lo[1], lo[2], hi[0], hi[1], hi[2]), node.depth + 1, ak});
      }
    }
  }

private:
  struct Node {
    CGAL::Bbox_3 box;
    int depth;
    double ancestor_kappa; // the smallest finite bound of an ancestor (a superset), or inf
  };

  static void emit(std::vector<Certified_leaf>& out, Certified_sampling_statistics& st,
                   const Certified_leaf& leaf, int depth) {
    out.push_back(leaf);
    ++st.leaves;
    st.max_depth = (std::max)(st.max_depth, depth);
    st.kappa_max = (std::max)(st.kappa_max, leaf.kappa);
  }

  // an upper bound of the distance from the centre of `box`, as a consumer computes it in
  // round-to-nearest mode ((min + max) / 2), to any point of `box`: the half-diagonal rounded
  // up plus a few ulps of the coordinates for the rounding of that centre. Round-upward mode.
  static double certified_half_diagonal(const CGAL::Bbox_3& box) {
    double s = 0, m = 0;
    for (int a = 0; a < 3; ++a) {
      const double h = (box.max(a) - box.min(a)) * 0.5;
      s += h * h;
      m = (std::max)({m, std::abs(box.min(a)), std::abs(box.max(a))});
    }
    return sqrt_up(s) + 4 * std::numeric_limits<double>::epsilon() * m;
  }

  // a lower bound of l(K) = clamp(2 sin(rho/2) / K), or with an error target delta of
  // clamp(min(2 sin(rho/2) / K, sqrt(3 delta (2 - min(1, delta K)) / K))), the ideal size the
  // guidance field gives a sample of curvature K (round-upward mode; both terms decrease with K)
  double lower_ideal_size(double K) const {
    if (K == 0)
      return max_size_;
    if (!(K < std::numeric_limits<double>::infinity()))
      return min_size_;
    double q = (Interval(size_factor_) / Interval(K)).inf();
    if (max_error_ > 0) {
      const Interval d(max_error_), k(K);
      const double dk = (std::min)(1., (d * k).sup());
      const double r = (3 * d * (2 - Interval(dk)) / k).inf();
      // the field computes the same expression rounded to nearest: a few ulps of margin
      const double l =
          r > 0 ? CGAL::sqrt(Interval(r)).inf() * (1 - 8 * std::numeric_limits<double>::epsilon())
                : 0.;
      q = (std::min)(q, l);
    }
    return (std::max)(min_size_, (std::min)(q, max_size_));
  }

  // the curvature whose ideal size is min_size (a leaf certified by d <= min_size alone, where
  // no finite curvature bound was found): 2 sin(rho/2) / min_size, rounded up
  double kappa_of_min_size() const {
    return (Interval(size_factor_) / Interval(min_size_)).sup() *
           (1 + 4 * std::numeric_limits<double>::epsilon());
  }

  // The curvature estimate of an uncertified leaf: the larger of twice the largest curvature at
  // the points of the level set reached by Newton steps from the centre and the 8 corners (those
  // that converge inside the leaf; round-to-nearest evaluation; the factor 2 is a safety margin
  // for the variation inside the leaf; not a bound) and of the curvature whose ideal size is the
  // half-diagonal d of the leaf. (The corners themselves lie on other level sets, whose curvature
  // can be arbitrarily large near a critical point of f.)
  double estimated_kappa(const CGAL::Bbox_3& box, double d) const {
    CGAL::Protect_FPU_rounding<true> nearest(CGAL_FE_TONEAREST);
    double kmax = -1;
    for (int k = 0; k < 9; ++k) {
      std::array<double, 3> p;
      for (int a = 0; a < 3; ++a)
        p[a] = k == 8 ? (box.min(a) + box.max(a)) / 2 : ((k >> a) & 1) ? box.max(a) : box.min(a);
      double fv;
      std::array<double, 3> g;
      std::array<double, 6> h;
      bool converged = false;
      for (int it = 0; it < 16 && !converged; ++it) {
        f_.evaluate(p, fv, g, h);
        const double g2 = g[0] * g[0] + g[1] * g[1] + g[2] * g[2];
        if (!(g2 > 0) || !std::isfinite(g2))
          break;
        const double t = (fv - a_) / g2;
        converged = std::abs(t) * std::sqrt(g2) <= 1e-9 * d;
        if (!converged)
          for (int a = 0; a < 3; ++a)
            p[a] -= t * g[a];
      }
      bool inside = converged;
      for (int a = 0; a < 3; ++a)
        inside = inside && box.min(a) <= p[a] && p[a] <= box.max(a);
      if (!inside)
        continue;
      const double kp = point_max_curvature(g, h);
      if (std::isfinite(kp))
        kmax = (std::max)(kmax, kp);
    }
    return (std::max)(2 * kmax, d > 0 ? size_factor_ / d : 0.);
  }

  const Field& f_;
  double a_, min_size_, max_size_, max_error_;
  int max_depth_;
  double size_factor_;
  std::array<std::vector<double>, 3> bounds_;
};

/*
Calls `leaf(const Certified_leaf&)` for every leaf of the certified octree of the level set
{f = isovalue} of the `IsosurfaceField` `f`: each root cell (`f.root_cells()` equal boxes splitting
`f.domain()`) is rejected when `f.bound_value()` excludes the isovalue (or, for a field with the
optional member `bound_value_sharp(box, cell)`, that sharper enclosure, asked for only when
`bound_value()` does not reject), else subdivided recursively; a node
 - is dropped (no leaf) when the certified enclosure of f excludes the isovalue,
 - is a certified leaf when its half-diagonal d <= max(min_size, min(2 sin(rho/2)/K, max_size)),
   K = r(H)_upper / |grad f|_lower (eq. 4.18, 4.27, tightened by the projected bound of
   max_curvature_upper_bound()); with an error target max_error = delta > 0 (the
   Guidance_field::set_max_error() of the field the samples go to), 2 sin(rho/2)/K is replaced
   by its minimum with sqrt(3 delta (2 - min(1, delta K)) / K), the ideal size that field gives,
   so that the proof at the top of this file holds unchanged; its `kappa` is the smaller of K
   and the bounds of its ancestors (supersets),
 - is an uncertified leaf at depth `max_depth` (root cells have depth 0): `kappa` is then an
   estimate, the larger of twice the largest curvature at the points of the level set reached by
   Newton steps from its centre and corners and of 2 sin(rho/2)/d (the curvature whose ideal
   size is the leaf's half-diagonal), but at most the node's own bound K or an ancestor's
   (certified bounds over supersets) when these are smaller.
Every certified leaf's sample makes the guidance field sufficient on the leaf (see the top of
this file). The leaves are reported serially, in round-to-nearest mode, ordered by root cell
(x fastest, then y, then z) and depth-first inside a root cell (children in x, y, z bit order),
whatever the number of threads: with TBB (CGAL_LINKED_WITH_TBB) blocks of root cells are processed
in parallel, each task under its own Protect_FPU_rounding<true>, and their leaves are then
reported in block order. The field's const member functions must then be thread-safe.
Throws Meshing_error (INVALID_PARAMETER) for rho outside (0, 2 pi/3], sizes not satisfying
0 <= min_size <= max_size (max_size may be +infinity), max_depth outside [0, 40] or a non-finite
isovalue.
*/
template <class Field, class LeafFn>
Certified_sampling_statistics certified_octree(const Field& f, double isovalue, double rho,
                                               double min_size, double max_size, int max_depth,
                                               double max_error, LeafFn&& leaf) {
  if (!(rho > 0 && rho <= 2. * std::acos(-1.) / 3.))
    throw Meshing_error(Error_code::INVALID_PARAMETER,
                        "certified_octree: rho must be in (0, 2 pi/3], got " + std::to_string(rho));
  if (!(min_size >= 0 && min_size <= max_size))
    throw Meshing_error(Error_code::INVALID_PARAMETER,
                        "certified_octree: sizes must satisfy 0 <= min_size <= max_size");
  if (max_depth < 0 || max_depth > 40)
    throw Meshing_error(Error_code::INVALID_PARAMETER,
                        "certified_octree: max_depth must be in [0, 40], got " +
                            std::to_string(max_depth));
  if (!std::isfinite(isovalue))
    throw Meshing_error(Error_code::INVALID_PARAMETER,
                        "certified_octree: the isovalue must be finite");
  if (!(max_error >= 0 && max_error < std::numeric_limits<double>::infinity()))
    throw Meshing_error(Error_code::INVALID_PARAMETER,
                        "certified_octree: max_error must be finite and >= 0");
  const std::array<std::size_t, 3> n = f.root_cells();
  if (n[0] < 1 || n[1] < 1 || n[2] < 1)
    throw Meshing_error(Error_code::INVALID_INPUT, "certified_octree: no root cell");

  const Certified_octree_builder<Field> builder(f, isovalue, rho, min_size, max_size, max_depth,
                                                max_error);
  const std::size_t total = n[0] * n[1] * n[2];
  // Blocks of root cells are the parallel tasks. Their size depends on the number of root cells
  // only (small blocks balance the load: few root cells meet the surface), so the order of the
  // leaves does not depend on the number of threads.
  const std::size_t block = total < 1024 ? 1 : total < 32768 ? total / 512 : 64;
  const std::size_t blocks_per_batch = 1024;
  const std::size_t n_blocks = (total + block - 1) / block;
  Certified_sampling_statistics st;
  std::vector<std::vector<Certified_leaf>> leaves;
  std::vector<Certified_sampling_statistics> stats;
  for (std::size_t b0 = 0; b0 < n_blocks; b0 += blocks_per_batch) {
    const std::size_t b1 = (std::min)(n_blocks, b0 + blocks_per_batch);
    leaves.assign(b1 - b0, std::vector<Certified_leaf>());
    stats.assign(b1 - b0, Certified_sampling_statistics());
    auto run_block = [&](std::size_t k) {
      CGAL::Protect_FPU_rounding<true> upward; // per task: the rounding mode is per thread
      const std::size_t l1 = (std::min)(total, (b0 + k + 1) * block);
      for (std::size_t l = (b0 + k) * block; l < l1; ++l) {
        const std::array<std::size_t, 3> c{{l % n[0], (l / n[0]) % n[1], l / (n[0] * n[1])}};
        builder.process_root_cell(c, leaves[k], stats[k]);
      }
    };
#ifdef CGAL_LINKED_WITH_TBB
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, b1 - b0),
                      [&](const tbb::blocked_range<std::size_t>& r) {
                        for (std::size_t k = r.begin(); k != r.end(); ++k)
                          run_block(k);
                      });
#else
    for (std::size_t k = 0; k < b1 - b0; ++k)
      run_block(k);
#endif
    for (std::size_t k = 0; k < b1 - b0; ++k) {
      st.root_cells_crossed += stats[k].root_cells_crossed;
      st.nodes += stats[k].nodes;
      st.leaves += stats[k].leaves;
      st.uncertified += stats[k].uncertified;
      st.max_depth = (std::max)(st.max_depth, stats[k].max_depth);
      st.kappa_max = (std::max)(st.kappa_max, stats[k].kappa_max);
      for (const Certified_leaf& l : leaves[k])
        leaf(l);
      std::vector<Certified_leaf>().swap(leaves[k]);
    }
  }
  return st;
}

/// certified_octree() without an error target (max_error 0)
template <class Field, class LeafFn>
Certified_sampling_statistics certified_octree(const Field& f, double isovalue, double rho,
                                               double min_size, double max_size, int max_depth,
                                               LeafFn&& leaf) {
  return certified_octree(f, isovalue, rho, min_size, max_size, max_depth, 0.,
                          std::forward<LeafFn>(leaf));
}

} // namespace internal
} // namespace Advancing_front_meshing
} // namespace CGAL

#endif // CGAL_ADVANCING_FRONT_MESHING_INTERNAL_CERTIFIED_SAMPLING_H
