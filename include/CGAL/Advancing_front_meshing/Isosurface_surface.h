// Copyright (c) 2026 The Advancing_front_meshing project.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s): The Advancing_front_meshing team

#ifndef CGAL_ADVANCING_FRONT_MESHING_ISOSURFACE_SURFACE_H
#define CGAL_ADVANCING_FRONT_MESHING_ISOSURFACE_SURFACE_H

#include <CGAL/Advancing_front_meshing/Meshing_error.h>
#include <CGAL/Advancing_front_meshing/internal/Certified_sampling.h>
#include <CGAL/Advancing_front_meshing/internal/Isosurface_boundary.h>

#include <CGAL/Bbox_3.h>
#include <CGAL/FPU.h>
#include <CGAL/Interval_nt.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstddef>
#include <limits>
#include <numeric>
#include <sstream>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

namespace CGAL {
namespace Advancing_front_meshing {
namespace internal {

typedef std::array<double, 3> Iso_point;

inline double iso_dot(const Iso_point& a, const Iso_point& b) {
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}
inline double iso_norm(const Iso_point& a) { return std::sqrt(iso_dot(a, a)); }
inline Iso_point iso_cross(const Iso_point& a, const Iso_point& b) {
  return {{a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]}};
}

// the spectral radius of the geometry tensor G = P H P / |g| (eq. 4.2-4.4): the eigenvalues of G
// are 0 (along the normal) and those of the 2x2 restriction of H / |g| to the tangent plane,
// computed in closed form.
inline double geometry_tensor_radius(const Iso_point& g, const std::array<double, 6>& H) {
  const double gn = iso_norm(g);
  if (!(gn > 0) || !std::isfinite(gn))
    return std::numeric_limits<double>::infinity();
  const Iso_point n = {{g[0] / gn, g[1] / gn, g[2] / gn}};
  // tangent basis
  const int k = std::abs(n[0]) < 0.6 ? 0 : (std::abs(n[1]) < 0.6 ? 1 : 2);
  Iso_point e = {{0, 0, 0}};
  e[k] = 1;
  Iso_point t1 = iso_cross(n, e);
  const double l1 = iso_norm(t1);
  t1 = {{t1[0] / l1, t1[1] / l1, t1[2] / l1}};
  const Iso_point t2 = iso_cross(n, t1);
  auto Hv = [&H](const Iso_point& v) -> Iso_point {
    return {{H[0] * v[0] + H[1] * v[1] + H[2] * v[2], H[1] * v[0] + H[3] * v[1] + H[4] * v[2],
             H[2] * v[0] + H[4] * v[1] + H[5] * v[2]}};
  };
  const Iso_point h1 = Hv(t1), h2 = Hv(t2);
  const double a = iso_dot(t1, h1) / gn, b = iso_dot(t1, h2) / gn, c = iso_dot(t2, h2) / gn;
  const double mean = 0.5 * (a + c), half = 0.5 * (a - c);
  return std::abs(mean) + std::sqrt(half * half + b * b);
}

// Brent's method on [a, b] with h(a) h(b) <= 0: inverse quadratic interpolation and secant steps,
// safeguarded by bisection; converges to the precision of double, or stops at the first estimate
// with |h| <= ftol.
template <class Function>
double brent_root(Function&& h, double a, double b, double fa, double fb, double ftol = 0) {
  if (fa == 0)
    return a;
  if (fb == 0)
    return b;
  double c = a, fc = fa, d = b - a, e = d;
  for (int iteration = 0; iteration < 200; ++iteration) {
    if ((fb > 0) == (fc > 0)) { // the root is between a and b: restart c at a
      c = a;
      fc = fa;
      d = e = b - a;
    }
    if (std::abs(fc) < std::abs(fb)) { // b is the best estimate
      a = b;
      b = c;
      c = a;
      fa = fb;
      fb = fc;
      fc = fa;
    }
    const double tol = 2 * std::numeric_limits<double>::epsilon() * std::abs(b) + 1e-300;
    const double m = 0.5 * (c - b);
    if (std::abs(m) <= tol || std::abs(fb) <= ftol)
      return b;
    if (std::abs(e) >= tol && std::abs(fa) > std::abs(fb)) {
      double p, q;
      const double s = fb / fa;
      if (a == c) { // secant
        p = 2 * m * s;
        q = 1 - s;
      } else { // inverse quadratic interpolation
        const double qq = fa / fc, r = fb / fc;
        p = s * (2 * m * qq * (qq - r) - (b - a) * (r - 1));
        q = (qq - 1) * (r - 1) * (s - 1);
      }
      if (p > 0)
        q = -q;
      else
        p = -p;
      if (2 * p < (std::min)(3 * m * q - std::abs(tol * q), std::abs(e * q))) {
        e = d;
        d = p / q;
      } else { // bisection
        d = m;
        e = m;
      }
    } else {
      d = m;
      e = m;
    }
    a = b;
    fa = fb;
    b += std::abs(d) > tol ? d : (m > 0 ? tol : -tol);
    fb = h(b);
    if (!std::isfinite(fb))
      return a;
  }
  return b;
}

// whether a field has the optional member evaluate(p, f, gradient) (value and gradient only)
template <class Field, class = void>
struct Has_gradient_evaluation : std::false_type {};
template <class Field>
struct Has_gradient_evaluation<
    Field, std::void_t<decltype(std::declval<const Field&>().evaluate(
               std::declval<const std::array<double, 3>&>(), std::declval<double&>(),
               std::declval<std::array<double, 3>&>()))>> : std::true_type {};

// disjoint-set forest
class Iso_union_find {
public:
  explicit Iso_union_find(std::size_t n) : parent_(n) {
    std::iota(parent_.begin(), parent_.end(), std::size_t(0));
  }
  std::size_t find(std::size_t i) {
    while (parent_[i] != i) {
      parent_[i] = parent_[parent_[i]];
      i = parent_[i];
    }
    return i;
  }
  void unite(std::size_t i, std::size_t j) {
    i = find(i);
    j = find(j);
    if (i != j)
      parent_[(std::max)(i, j)] = (std::min)(i, j);
  }

private:
  std::vector<std::size_t> parent_;
};

// Calls `pair(i, j)` (i != j) for every pair of the closed boxes `boxes` that intersect (share a
// point), possibly more than once, never for a pair that does not. Spatial median splits: a box
// goes to the side of the splitting plane its closed extent reaches (both if it touches or
// crosses it), so two intersecting boxes, which share a point on one side, meet in a common
// part; parts of at most a few boxes (or that no split shrinks) test all their pairs. About ten
// times faster than CGAL::box_self_intersection_d on the octree leaves of the seeds (same
// pairs, and the seeds depend on the pairs only).
template <class PairFn>
void iso_intersecting_box_pairs(const std::vector<CGAL::Bbox_3>& boxes, PairFn&& pair) {
  auto meet = [&boxes](std::size_t i, std::size_t j) {
    const CGAL::Bbox_3 &a = boxes[i], &b = boxes[j];
    return a.xmin() <= b.xmax() && b.xmin() <= a.xmax() && a.ymin() <= b.ymax() &&
           b.ymin() <= a.ymax() && a.zmin() <= b.zmax() && b.zmin() <= a.zmax();
  };
  struct Part {
    std::vector<std::size_t> items;
    int depth;
  };
  std::vector<Part> stack;
  stack.push_back(Part{std::vector<std::size_t>(boxes.size()), 0});
  std::iota(stack.back().items.begin(), stack.back().items.end(), std::size_t(0));
  std::vector<double> centre;
  while (!stack.empty()) {
    Part part = std::move(stack.back());
    stack.pop_back();
    std::vector<std::size_t>& items = part.items;
    const std::size_t n = items.size();
    bool split = false;
    if (n > 16 && part.depth < 64) {
      // the axis along which the box centres spread most
      double lo[3], hi[3];
      for (int d = 0; d < 3; ++d) {
        lo[d] = std::numeric_limits<double>::infinity();
        hi[d] = -lo[d];
      }
      for (std::size_t i : items)
        for (int d = 0; d < 3; ++d) {
          const double c = 0.5 * (boxes[i].min(d) + boxes[i].max(d));
          lo[d] = (std::min)(lo[d], c);
          hi[d] = (std::max)(hi[d], c);
        }
      int order[3] = {0, 1, 2};
      std::sort(order, order + 3, [&](int a, int b) { return hi[a] - lo[a] > hi[b] - lo[b]; });
      for (int t = 0; t < 3 && !split; ++t) {
        const int d = order[t];
        if (!(hi[d] > lo[d]))
          break;
        centre.resize(n);
        for (std::size_t k = 0; k < n; ++k)
          centre[k] = 0.5 * (boxes[items[k]].min(d) + boxes[items[k]].max(d));
        std::nth_element(centre.begin(), centre.begin() + n / 2, centre.end());
        const double m = centre[n / 2];
        Part left{{}, part.depth + 1}, right{{}, part.depth + 1};
        for (std::size_t i : items) {
          if (boxes[i].min(d) <= m)
            left.items.push_back(i);
          if (boxes[i].max(d) >= m)
            right.items.push_back(i);
        }
        // a split that does not shrink both sides enough is not taken (another axis, or all
        // the pairs of the part)
        if (left.items.size() * 8 > n * 7 || right.items.size() * 8 > n * 7)
          continue;
        stack.push_back(std::move(left));
        stack.push_back(std::move(right));
        split = true;
      }
    }
    if (split)
      continue;
    for (std::size_t a = 0; a < n; ++a)
      for (std::size_t b = a + 1; b < n; ++b)
        if (meet(items[a], items[b]))
          pair(items[a], items[b]);
  }
}

} // namespace internal

/*!
\ingroup PkgAdvancingFrontMeshingRef
\brief The level set \f$ \{x \in D : f(x) = a\} \f$ of a scalar field on a box \f$ D \f$, as a model
of `AdvancingFrontSurface` (Section 4.2.2 of the reference).

At construction, three phases are run once (their times are kept, see `time_sampling()`):
- <b>sampling</b>: the certified octree of Section 4.6.2 (per root cell, interval bounds of
  \f$ |\nabla f| \f$ from below and of \f$ r(H) \f$ from above, eq. 4.18, 4.27) gives the leaves
  the level set may cross, each with an upper bound \f$ \kappa \f$ of the maximum curvature over
  it, small enough for its single sample (centre, \f$ \kappa \f$) to make the guidance field
  sufficient there;
- <b>boundaries</b>: where the level set leaves \f$ D \f$, its boundary curves on the faces of
  \f$ D \f$, with the topology certified by the subdivision criterion of Plantinga and Vegter
  (Section 4.6.3);
- <b>seeds</b>: the centre of each leaf is projected by Newton's method; the projections that stay
  in their leaf are grouped (adjacent leaves whose projections have agreeing normals) and one
  seed is kept per group, so that every closed component gets at least one seed (the
  triangulator skips a seed that lies on a component already meshed).

The normal is \f$ s\,\nabla f/|\nabla f| \f$ with \f$ s = -1 \f$ if `positive_inside` (then
\f$ \{f > a\} \f$ is the inside) and \f$ s = +1 \f$ otherwise; the maximum curvature is the spectral
radius of the geometry tensor \f$ G = P H P / |\nabla f| \f$ (eq. 4.2-4.4). `project()` follows
the gradient with a safeguarded Newton iteration; `project_on_ring()` finds the root of
\f$ f(r(\theta)) - a \f$ on the ring of admissible positions (Section 4.2.2) with Brent's method.

Where the Hessian is not needed (`normal()`, `distance_estimate()`, the normal at a root of
`project_on_ring()`), a field with the optional member
`void evaluate(const std::array<double, 3>& p, double& f, std::array<double, 3>& gradient) const`
(`Implicit_function`, `Regular_grid_volume`, `Builtin_field` have it) is asked for the value and
the gradient only; it must give the values of the full `evaluate()`.

All points are clamped into \f$ D \f$ before the field is evaluated. The field must outlive the
surface (it is referenced, not copied). The object is immutable after construction apart from
`add_curvature_sample()`; all const member functions may be called concurrently if the field's
may.

\tparam Field a model of `IsosurfaceField`

\cgalModels `AdvancingFrontSurface`
*/
template <class Field>
class Isosurface_surface {
public:
  /// \name Types
  /// @{
  /// the geometric traits (those of the field)
  typedef typename Field::Geom_traits Geom_traits;
  /// the number type
  typedef typename Geom_traits::FT FT;
  /// the point type
  typedef typename Geom_traits::Point_3 Point_3;
  /// the vector type
  typedef typename Geom_traits::Vector_3 Vector_3;
  /// @}

  /// a leaf of the certified octree (see `octree_leaves()`)
  struct Octree_leaf {
    CGAL::Bbox_3 box;             ///< the box of the leaf
    std::array<double, 3> center; ///< its centre, the position of its guidance-field sample
    double kappa;                 ///< the curvature of its sample
    /// whether the leaf passed the test of Section 4.6.2 (its sample makes the guidance field
    /// sufficient on it), rather than reaching the maximum depth
    bool certified;
    /// whether `kappa` is a certified upper bound of the maximum curvature of the level sets of
    /// the field through `box` (false where it is an estimate: an uncertified leaf, or a leaf
    /// certified by the minimum size alone without a finite bound)
    bool kappa_is_bound;
  };

private:
  typedef internal::Iso_point P3;
  typedef Octree_leaf Leaf;

public:
  /// \name Creation
  /// @{
  /*!
  builds the level set \f$ f = a \f$ of `field`, with `a` = `isovalue`, and runs the sampling,
  boundary and seed phases.

  \param field the scalar field
  \param isovalue the level \f$ a \f$
  \param positive_inside whether \f$ \{f > a\} \f$ is the inside (the normal then points
         towards decreasing values)
  \param rho the accuracy parameter of the guidance field (eq. 4.1), which determines when an
         octree leaf needs no further subdivision
  \param min_size the lower clamp of the ideal edge length (>= 0): leaves need not be smaller
  \param max_size the upper clamp of the ideal edge length (> 0, may be infinite)
  \param max_depth the maximum subdivision depth of the octree in each root cell (and of the
         boundary quadtrees), in [0, 30]; leaves at that depth that could not be certified are
         counted in `sampling_statistics().uncertified`
  \param max_error the absolute error target of the guidance field the samples are meant for
         (`Guidance_field::set_max_error()`, >= 0, 0: none): a leaf is certified against the
         smaller ideal size that field then gives

  \throws Meshing_error with `Error_code::INVALID_PARAMETER` if a parameter is out of range
          or not finite (`isovalue`, `rho` in (0, 2pi/3], the sizes, the depth, `max_error`);
          with `Error_code::INVALID_INPUT` if the field's domain or root cells are invalid,
          or if there is no surface at `isovalue` (outside the range of the field on the
          domain, or no part of the level set found).
  */
  Isosurface_surface(const Field& field, double isovalue, bool positive_inside, double rho,
                     double min_size, double max_size, int max_depth, double max_error = 0)
      : field_(&field), a_(isovalue), s_(positive_inside ? -1.0 : 1.0),
        positive_inside_(positive_inside) {
    validate(rho, min_size, max_size, max_depth);
    if (!(max_error >= 0 && max_error < std::numeric_limits<double>::infinity())) {
      std::ostringstream s;
      s << "max_error must be finite and >= 0, got " << max_error;
      throw Meshing_error(Error_code::INVALID_PARAMETER, s.str());
    }
    auto t0 = std::chrono::steady_clock::now();
    sample(rho, min_size, max_size, max_depth, max_error);
    time_sampling_ = seconds_since(t0);
    // the octree evaluated the same enclosures over every root cell: their union can only
    // exclude the isovalue if no root cell was kept
    if (sampling_.root_cells_crossed == 0)
      check_range();
    t0 = std::chrono::steady_clock::now();
    extract_boundaries(max_depth);
    time_boundaries_ = seconds_since(t0);
    t0 = std::chrono::steady_clock::now();
    compute_seeds();
    time_seeds_ = seconds_since(t0);
    if (loops_.empty() && seeds_.empty()) {
      std::ostringstream s;
      s << "no surface at isovalue " << a_ << ": the level set was not found in the domain ("
        << sampling_.leaves << " octree leaves may contain it, none does)";
      throw Meshing_error(Error_code::INVALID_INPUT, s.str());
    }
  }
  /// @}

  /// \name Guidance-field input
  /// @{
  /// writes `std::pair<Point_3, FT>(c, k)` for every leaf of the certified octree: its centre and
  /// the upper bound of the maximum curvature over it; then the samples added by
  /// `add_curvature_sample()`.
  template <class OutputIterator>
  OutputIterator curvature_samples(OutputIterator out) const {
    for (const Leaf& l : leaves_)
      *out++ = std::pair<Point_3, FT>(point(l.center), FT(l.kappa));
    for (const auto& s : extra_samples_)
      *out++ = std::pair<Point_3, FT>(point(s.first), FT(s.second));
    return out;
  }
  /// adds the guidance-field sample (`p`, `kappa`) to those `curvature_samples()` writes after the
  /// leaves' ones: the guidance field of a later meshing is then at most the ideal size of
  /// `kappa` at `p` (for callers that refine a meshing themselves; `mesh_isosurface()` keeps the
  /// samples of its error-target passes beside the surface, which it does not modify).
  /// \throws Meshing_error with `Error_code::INVALID_INPUT` (as
  /// `Guidance_field::add_curvature_sample()`) if `p` is not finite or `kappa` is negative or not
  /// finite.
  void add_curvature_sample(const Point_3& p, FT kappa) {
    const P3 c = coordinates(p);
    const double k = CGAL::to_double(kappa);
    if (!(std::isfinite(c[0]) && std::isfinite(c[1]) && std::isfinite(c[2]) && k >= 0 &&
          std::isfinite(k)))
      throw Meshing_error(Error_code::INVALID_INPUT,
                          "add_curvature_sample: the point and the curvature must be finite and "
                          "the curvature >= 0");
    extra_samples_.emplace_back(c, k);
  }
  /// the number of samples added by `add_curvature_sample()`
  std::size_t number_of_added_samples() const { return extra_samples_.size(); }
  /// @}

  /// \name Initial fronts
  /// @{
  /// writes the boundary curves of the level set on the faces of the domain (closed polylines,
  /// last point not repeated), the surface on their left seen from the normal side.
  template <class OutputIterator>
  OutputIterator boundary_loops(OutputIterator out) const {
    for (const auto& loop : loops_) {
      std::vector<Point_3> l;
      l.reserve(loop.size());
      for (const P3& p : loop)
        l.push_back(point(p));
      *out++ = l;
    }
    return out;
  }
  /// writes the seeds: points of the surface, at least one per closed component.
  template <class OutputIterator>
  OutputIterator seeds(OutputIterator out) const {
    for (const P3& p : seeds_)
      *out++ = point(p);
    return out;
  }
  /// an estimate of the area: the sum over the leaves that contain a point of the surface of
  /// the mean area of their plane sections (volume over mean width).
  FT area() const { return FT(area_); }
  /// @}

  /// \name Differential geometry
  /// @{
  /// the unit normal \f$ s\,\nabla f/|\nabla f| \f$ at `p`; the null vector where the gradient
  /// vanishes.
  Vector_3 normal(const Point_3& p) const {
    double f;
    P3 g;
    evaluate(coordinates(p), f, g);
    const P3 n = unit_normal(g);
    return Vector_3(FT(n[0]), FT(n[1]), FT(n[2]));
  }
  /// the spectral radius of the geometry tensor at `p` (eq. 4.2-4.4); infinite where the
  /// gradient vanishes.
  FT max_curvature(const Point_3& p) const {
    double f;
    P3 g;
    std::array<double, 6> H;
    evaluate(coordinates(p), f, g, H);
    return FT(internal::geometry_tensor_radius(g, H));
  }
  /// @}

  /// \name Projections
  /// @{
  /// Newton projection of `p` along the gradient: each step moves by
  /// \f$ -(f - a)\nabla f/|\nabla f|^2 \f$, limited to half the distance over which the linear
  /// model is trusted (\f$ |\nabla f| / \|H\|_F \f$), halved until \f$ |f - a| \f$ decreases, and
  /// clamped into the domain. Returns `false` if the iteration does not converge to
  /// \f$ |f - a|/|\nabla f| \le 10^{-10} \f$ times the domain diagonal, e.g. where the gradient
  /// vanishes.
  bool project(const Point_3& p, Point_3& q, Vector_3& n) const {
    P3 x, g;
    if (!newton(coordinates(p), x, g))
      return false;
    const P3 m = unit_normal(g);
    q = point(x);
    n = Vector_3(FT(m[0]), FT(m[1]), FT(m[2]));
    return true;
  }

  /*!
  edge-length-preserving projection (Section 4.2.2). The ring
  \f$ \{x : |x - p_1| = d_1, |x - p_2| = d_2\} \f$ is parameterized by the angle \f$ \theta \f$
  from the tentative point `t` (\f$ \theta = 0 \f$). The sign of \f$ f(r(\theta)) - a \f$ is
  sampled outwards in both directions up to a quarter turn, with steps of at most
  \f$ \pi/32 \f$ and at most a fifth of the local feature size \f$ 1/\kappa \f$ at `t` along the
  ring, stopping where the ring leaves the domain; the first direction is that of the Newton
  step at `t`, whose first sample lies just beyond the predicted root, and the other direction
  is sampled only up to the angle of a root found in the first one. Each sign change is refined
  with Brent's method (until \f$ |f - a| \le 10^{-15} \f$ times the domain diagonal times
  \f$ |\nabla f(t)| \f$); the root nearest to `t` whose normal has a positive dot product
  with `n_hint` is returned. Returns `false` if there is none (the triangulator then calls
  `project()`).
  */
  bool project_on_ring(const Point_3& p1, const Point_3& p2, FT d1, FT d2, const Point_3& t,
                       const Vector_3& n_hint, Point_3& q, Vector_3& n) const {
    const P3 a = coordinates(p1), b = coordinates(p2), tp = coordinates(t);
    const P3 nh = {
        {CGAL::to_double(n_hint.x()), CGAL::to_double(n_hint.y()), CGAL::to_double(n_hint.z())}};
    P3 x, g;
    if (!ring_root(a, b, CGAL::to_double(d1), CGAL::to_double(d2), tp, nh, x, g))
      return false;
    const P3 m = unit_normal(g);
    q = point(x);
    n = Vector_3(FT(m[0]), FT(m[1]), FT(m[2]));
    return true;
  }
  /// @}

  /// \name Access
  /// @{
  /// the field
  const Field& field() const { return *field_; }
  /// the isovalue
  double isovalue() const { return a_; }
  /// whether \f$ \{f > a\} \f$ is the inside
  bool positive_inside() const { return positive_inside_; }
  /// the domain of the field
  const CGAL::Bbox_3& domain() const { return domain_; }
  /// the length of the diagonal of the domain
  double domain_diagonal() const { return diag_; }
  /// \f$ |f(p) - a| / |\nabla f(p)| \f$, the first-order distance of `p` to the level set
  /// (infinite where the gradient vanishes)
  double distance_estimate(const Point_3& p) const {
    double f;
    P3 g;
    evaluate(coordinates(p), f, g);
    const double gn = internal::iso_norm(g);
    return gn > 0 ? std::abs(f - a_) / gn : std::numeric_limits<double>::infinity();
  }
  /// the statistics of the certified octree
  const internal::Certified_sampling_statistics& sampling_statistics() const { return sampling_; }
  /// the statistics of the boundary extraction
  const internal::Boundary_statistics& boundary_statistics() const { return boundary_; }
  /// the number of guidance-field samples (octree leaves)
  std::size_t number_of_samples() const { return leaves_.size(); }
  /// the leaves of the certified octree (one guidance-field sample each)
  const std::vector<Octree_leaf>& octree_leaves() const { return leaves_; }
  /// the number of boundary loops
  std::size_t number_of_boundary_loops() const { return loops_.size(); }
  /// the number of seeds
  std::size_t number_of_seeds() const { return seeds_.size(); }
  /// seconds spent in the certified octree
  double time_sampling() const { return time_sampling_; }
  /// seconds spent extracting the boundary loops
  double time_boundaries() const { return time_boundaries_; }
  /// seconds spent computing the seeds
  double time_seeds() const { return time_seeds_; }
  /// @}

private:
  static double seconds_since(std::chrono::steady_clock::time_point t0) {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  }
  static P3 coordinates(const Point_3& p) {
    return {{CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z())}};
  }
  static Point_3 point(const P3& p) { return Point_3(FT(p[0]), FT(p[1]), FT(p[2])); }

  P3 clamp(const P3& p) const {
    P3 c;
    for (int d = 0; d < 3; ++d)
      c[d] = (std::min)(domain_.max(d), (std::max)(domain_.min(d), p[d]));
    return c;
  }
  bool in_domain(const P3& p, double slack) const {
    for (int d = 0; d < 3; ++d)
      if (!(p[d] >= domain_.min(d) - slack && p[d] <= domain_.max(d) + slack))
        return false;
    return true;
  }
  void evaluate(const P3& p, double& f, P3& g, std::array<double, 6>& H) const {
    field_->evaluate(clamp(p), f, g, H);
  }
  // f and the gradient only: the field's evaluate(p, f, g) if it has one (same values, no
  // Hessian), else the full evaluation
  void evaluate(const P3& p, double& f, P3& g) const {
    if constexpr (internal::Has_gradient_evaluation<Field>::value) {
      field_->evaluate(clamp(p), f, g);
    } else {
      std::array<double, 6> H;
      field_->evaluate(clamp(p), f, g, H);
    }
  }
  double value(const P3& p) const { return field_->value(clamp(p)) - a_; }
  P3 unit_normal(const P3& g) const {
    const double l = internal::iso_norm(g);
    if (!(l > 0) || !std::isfinite(l))
      return {{0, 0, 0}};
    return {{s_ * g[0] / l, s_ * g[1] / l, s_ * g[2] / l}};
  }

  // ------------------------------------------------------------------ construction phases
  void validate(double rho, double min_size, double max_size, int max_depth) {
    auto fail = [](Error_code c, const std::string& m) { throw Meshing_error(c, m); };
    const double pi = 3.14159265358979323846;
    std::ostringstream s;
    if (!std::isfinite(a_)) {
      s << "the isovalue must be finite, got " << a_;
      fail(Error_code::INVALID_PARAMETER, s.str());
    }
    if (!(rho > 0 && rho <= 2 * pi / 3 + 1e-12)) {
      s << "rho must be in (0, 2pi/3], got " << rho;
      fail(Error_code::INVALID_PARAMETER, s.str());
    }
    if (!(min_size >= 0) || std::isnan(max_size) || !(max_size > 0) || min_size > max_size ||
        !std::isfinite(min_size)) {
      s << "edge length clamps must satisfy 0 <= minimum <= maximum, maximum > 0; got [" << min_size
        << ", " << max_size << "]";
      fail(Error_code::INVALID_PARAMETER, s.str());
    }
    if (!(max_depth >= 0 && max_depth <= 30)) {
      s << "subdivision_depth must be in [0, 30], got " << max_depth;
      fail(Error_code::INVALID_PARAMETER, s.str());
    }
    domain_ = field_->domain();
    cells_ = field_->root_cells();
    double d2 = 0;
    for (int d = 0; d < 3; ++d) {
      if (!(std::isfinite(domain_.min(d)) && std::isfinite(domain_.max(d)) &&
            domain_.min(d) < domain_.max(d)))
        fail(Error_code::INVALID_INPUT, "the domain of the field is not a non-empty finite box");
      if (cells_[d] < 1)
        fail(Error_code::INVALID_INPUT, "the field has no root cell along some axis");
      d2 += (domain_.max(d) - domain_.min(d)) * (domain_.max(d) - domain_.min(d));
    }
    diag_ = std::sqrt(d2);
  }

  // The union of the enclosures of f over the root cells must contain the isovalue.
  void check_range() {
    double lo = std::numeric_limits<double>::infinity(), hi = -lo;
    {
      CGAL::Protect_FPU_rounding<true> upward;
      std::array<std::size_t, 3> c;
      for (c[0] = 0; c[0] < cells_[0]; ++c[0])
        for (c[1] = 0; c[1] < cells_[1]; ++c[1])
          for (c[2] = 0; c[2] < cells_[2]; ++c[2]) {
            const typename Field::Interval v = field_->bound_value(root_cell(c), c);
            lo = (std::min)(lo, v.inf());
            hi = (std::max)(hi, v.sup());
          }
    }
    if (!(a_ >= lo && a_ <= hi)) {
      std::ostringstream s;
      s << "no surface at isovalue " << a_ << ": the field lies within [" << lo << ", " << hi
        << "] on the domain";
      throw Meshing_error(Error_code::INVALID_INPUT, s.str());
    }
  }

  CGAL::Bbox_3 root_cell(const std::array<std::size_t, 3>& c) const {
    double lo[3], hi[3];
    for (int d = 0; d < 3; ++d) {
      const double w = (domain_.max(d) - domain_.min(d)) / double(cells_[d]);
      lo[d] = domain_.min(d) + w * double(c[d]);
      hi[d] = c[d] + 1 == cells_[d] ? domain_.max(d) : domain_.min(d) + w * double(c[d] + 1);
    }
    return CGAL::Bbox_3(lo[0], lo[1], lo[2], hi[0], hi[1], hi[2]);
  }

  void sample(double rho, double min_size, double max_size, int max_depth, double max_error) {
    std::vector<Leaf> leaves;
    sampling_ = internal::certified_octree(
        *field_, a_, rho, min_size, max_size, max_depth, max_error, [&leaves](const auto& leaf) {
          Leaf l;
          l.box = leaf.box;
          for (int d = 0; d < 3; ++d)
            l.center[d] = 0.5 * (leaf.box.min(d) + leaf.box.max(d));
          l.kappa = leaf.kappa;
          l.certified = leaf.certified;
          l.kappa_is_bound = leaf.kappa_is_bound;
          leaves.push_back(l);
        });
    // A leaf that could not be certified may carry an infinite bound (the gradient may vanish
    // in it): its sample gets the curvature measured at the projection of its centre instead,
    // or the largest finite bound if the projection fails, so that the guidance field stays
    // positive.
    double kmax = 0;
    for (const Leaf& l : leaves)
      if (std::isfinite(l.kappa))
        kmax = (std::max)(kmax, l.kappa);
    for (Leaf& l : leaves) {
      if (std::isfinite(l.kappa) && l.kappa >= 0)
        continue;
      P3 x, g;
      double k = kmax;
      if (newton(l.center, x, g)) {
        double f;
        std::array<double, 6> H;
        evaluate(x, f, g, H);
        const double kk = internal::geometry_tensor_radius(g, H);
        if (std::isfinite(kk))
          k = (std::max)(k, kk);
      }
      l.kappa = k;
      l.kappa_is_bound = false;
    }
    leaves_ = std::move(leaves);
  }

  void extract_boundaries(int max_depth) {
    const auto loops =
        internal::isotopic_boundary_loops(*field_, a_, positive_inside_, max_depth, &boundary_);
    loops_.clear();
    for (const auto& loop : loops) {
      if (loop.size() < 3)
        continue;
      std::vector<P3> l;
      l.reserve(loop.size());
      for (std::size_t i = 0; i < loop.size(); ++i) {
        const P3 a = {{double(loop[i][0]), double(loop[i][1]), double(loop[i][2])}};
        const auto& nb = loop[(i + 1) % loop.size()];
        const P3 b = {{double(nb[0]), double(nb[1]), double(nb[2])}};
        l.push_back(a);
        refine_boundary_segment(a, b, 0, l);
      }
      loops_.push_back(std::move(l));
    }
  }

  // The triangulator places the boundary vertices on the chords of the loops: the loops are
  // refined until no chord is farther than 4e-7 times the domain diagonal from the curve
  // (midpoint projected in the plane of the face, recursively), so that the boundary vertices
  // are as close to the level set. The curvature of the curve then also comes out right. Every
  // loop vertex becomes a guidance-field sample that trimming keeps (equal sizes along a
  // circle), so the tolerance sets the cost of the trimming on surfaces with boundaries: 1e-7
  // gave 25K samples on clipped_sphere and twice its CPU time (0.105 s against 0.052 s).
  void refine_boundary_segment(const P3& a, const P3& b, int depth, std::vector<P3>& out) const {
    const double tol = 4e-7 * diag_;
    if (depth > 24)
      return;
    int face = -1;
    for (int d = 0; d < 3 && face < 0; ++d)
      for (double w : {domain_.min(d), domain_.max(d)})
        if (a[d] == w && b[d] == w)
          face = d;
    if (face < 0)
      return;
    const P3 m = {{0.5 * (a[0] + b[0]), 0.5 * (a[1] + b[1]), 0.5 * (a[2] + b[2])}};
    const double len = std::sqrt((a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) +
                                 (a[2] - b[2]) * (a[2] - b[2]));
    if (!(len > 1e-9 * diag_))
      return;
    // The curve point on the perpendicular bisector of the chord, in the plane of the face: the
    // sign change of f - a nearest to the midpoint within one chord length on either side,
    // then bisection to full precision (robust where the curve wiggles, unlike Newton).
    const int u = (face + 1) % 3, v = (face + 2) % 3;
    P3 perp = {{0, 0, 0}};
    perp[u] = -(b[v] - a[v]) / len;
    perp[v] = (b[u] - a[u]) / len;
    auto phi = [&](double t, bool& ok) {
      P3 y = {{m[0] + t * perp[0], m[1] + t * perp[1], m[2] + t * perp[2]}};
      y[face] = m[face];
      ok = in_domain(y, 0);
      return ok ? field_->value(y) - a_ : 0.0;
    };
    bool ok0;
    const double f0 = phi(0, ok0);
    if (!ok0 || !std::isfinite(f0))
      return;
    double lo = 0, hi = 0, flo = f0;
    bool bracketed = f0 == 0;
    const int steps = 16;
    for (int k = 1; k <= steps && !bracketed; ++k) {
      for (double sgn : {1.0, -1.0}) {
        const double t = sgn * len * k / steps;
        bool ok;
        const double ft = phi(t, ok);
        if (!ok || !std::isfinite(ft))
          continue;
        if ((ft > 0) != (f0 > 0) || ft == 0) {
          const double tp = sgn * len * (k - 1) / steps;
          bool okp;
          lo = tp;
          flo = phi(tp, okp);
          hi = t;
          bracketed = true;
          break;
        }
      }
    }
    if (!bracketed)
      return;
    for (int it = 0; it < 200 && lo != hi; ++it) {
      const double mid = 0.5 * (lo + hi);
      if (mid == lo || mid == hi)
        break;
      bool ok;
      const double fm = phi(mid, ok);
      if (!ok)
        return;
      if (fm == 0) {
        lo = hi = mid;
        break;
      }
      if ((fm > 0) == (flo > 0)) {
        lo = mid;
        flo = fm;
      } else {
        hi = mid;
      }
    }
    P3 x = {{m[0] + lo * perp[0], m[1] + lo * perp[1], m[2] + lo * perp[2]}};
    x[face] = m[face];
    const double dev = std::sqrt((x[0] - m[0]) * (x[0] - m[0]) + (x[1] - m[1]) * (x[1] - m[1]) +
                                 (x[2] - m[2]) * (x[2] - m[2]));
    if (dev > len)
      return; // not the same piece of the curve
    if (dev <= tol)
      return;
    refine_boundary_segment(a, x, depth + 1, out);
    out.push_back(x);
    refine_boundary_segment(x, b, depth + 1, out);
  }

  // One seed per group of adjacent leaves whose centres project into themselves with agreeing
  // normals (two components facing each other across a gap have opposite normals, so they are
  // never grouped; one component may give several groups, which is harmless).
  void compute_seeds() {
    struct Candidate {
      P3 point, normal;
      std::size_t leaf;
    };
    std::vector<Candidate> cands;
    area_ = 0;
    const double slack = 1e-9 * diag_;
    for (std::size_t i = 0; i < leaves_.size(); ++i) {
      const Leaf& l = leaves_[i];
      P3 x, g;
      if (!newton(l.center, x, g))
        continue;
      bool inside = true;
      for (int d = 0; d < 3; ++d)
        if (!(x[d] >= l.box.min(d) - slack && x[d] <= l.box.max(d) + slack))
          inside = false;
      if (!inside)
        continue;
      cands.push_back({x, unit_normal(g), i});
      const double a = l.box.xmax() - l.box.xmin(), b = l.box.ymax() - l.box.ymin(),
                   c = l.box.zmax() - l.box.zmin();
      if (a + b + c > 0)
        area_ += 2 * a * b * c / (a + b + c);
    }
    std::vector<CGAL::Bbox_3> boxes;
    boxes.reserve(cands.size());
    for (std::size_t i = 0; i < cands.size(); ++i) {
      const CGAL::Bbox_3& b = leaves_[cands[i].leaf].box;
      boxes.push_back(CGAL::Bbox_3(b.xmin() - slack, b.ymin() - slack, b.zmin() - slack,
                                   b.xmax() + slack, b.ymax() + slack, b.zmax() + slack));
    }
    // the groups depend on the set of pairs only (the root of a group is its smallest index)
    internal::Iso_union_find groups(cands.size());
    internal::iso_intersecting_box_pairs(boxes, [&](std::size_t i, std::size_t j) {
      if (internal::iso_dot(cands[i].normal, cands[j].normal) > 0)
        groups.unite(i, j);
    });
    // per group, the candidate of the flattest leaf (the seed triangle is best there)
    std::vector<std::size_t> best(cands.size(), std::size_t(-1));
    for (std::size_t i = 0; i < cands.size(); ++i) {
      const std::size_t r = groups.find(i);
      if (best[r] == std::size_t(-1) ||
          leaves_[cands[i].leaf].kappa < leaves_[cands[best[r]].leaf].kappa)
        best[r] = i;
    }
    seeds_.clear();
    for (std::size_t r = 0; r < cands.size(); ++r)
      if (best[r] != std::size_t(-1))
        seeds_.push_back(cands[best[r]].point);
  }

  // ------------------------------------------------------------------ projections
  bool newton(const P3& p, P3& x, P3& g) const {
    x = clamp(p);
    double f;
    std::array<double, 6> H;
    evaluate(x, f, g, H);
    double r = f - a_;
    const double tol_x =
        1e-15 * (diag_ + (std::max)({std::abs(x[0]), std::abs(x[1]), std::abs(x[2])}));
    for (int iteration = 0; iteration < 100; ++iteration) {
      if (!std::isfinite(r))
        return false;
      const double gg = internal::iso_dot(g, g);
      if (!(gg > 0) || !std::isfinite(gg))
        return false;
      if (r == 0)
        break;
      const double gn = std::sqrt(gg);
      double step = -r / gg; // along g
      double len = std::abs(step) * gn;
      // trust region of the linear model
      double hf = 0;
      for (int i = 0; i < 6; ++i)
        hf += (i == 1 || i == 2 || i == 4 ? 2 : 1) * H[i] * H[i];
      hf = std::sqrt(hf);
      double cap = 0.25 * diag_;
      if (hf > 0)
        cap = (std::min)(cap, 0.5 * gn / hf);
      if (len > cap) {
        step *= cap / len;
        len = cap;
      }
      // halve until |f - a| decreases
      bool moved = false;
      for (int k = 0; k < 40; ++k) {
        const P3 y = clamp({{x[0] + step * g[0], x[1] + step * g[1], x[2] + step * g[2]}});
        double fy;
        P3 gy;
        std::array<double, 6> Hy;
        evaluate(y, fy, gy, Hy);
        const double ry = fy - a_;
        if (std::isfinite(ry) && std::abs(ry) < std::abs(r)) {
          const double moved_by =
              std::sqrt((y[0] - x[0]) * (y[0] - x[0]) + (y[1] - x[1]) * (y[1] - x[1]) +
                        (y[2] - x[2]) * (y[2] - x[2]));
          x = y;
          g = gy;
          H = Hy;
          r = ry;
          moved = true;
          if (moved_by <= tol_x)
            len = 0;
          break;
        }
        step *= 0.5;
        len *= 0.5;
        if (len <= tol_x)
          break;
      }
      if (!moved || len <= tol_x)
        break;
    }
    const double gn = internal::iso_norm(g);
    return gn > 0 && std::isfinite(r) && std::abs(r) <= 1e-10 * diag_ * gn;
  }

  // The scan starts in the direction of the Newton step of h(theta) = f(r(theta)) - a at the
  // tentative point (h'(0) from the gradient there), with a first step just beyond the predicted
  // root, so that the usual case (t close to the surface) brackets the nearest root with one
  // evaluation; the other direction is then only scanned up to that root's angle (its end
  // included), since a farther root is never taken. Otherwise the steps are those described in
  // project_on_ring().
  bool ring_root(const P3& p1, const P3& p2, double d1, double d2, const P3& t, const P3& nh, P3& x,
                 P3& g) const {
    const P3 ax = {{p2[0] - p1[0], p2[1] - p1[1], p2[2] - p1[2]}};
    const double L = internal::iso_norm(ax);
    if (!(L > 0) || !(d1 > 0) || !(d2 > 0))
      return false;
    const P3 u = {{ax[0] / L, ax[1] / L, ax[2] / L}};
    const double xa = (L * L + d1 * d1 - d2 * d2) / (2 * L), r2 = d1 * d1 - xa * xa;
    if (!(r2 > 0))
      return false;
    const double R = std::sqrt(r2);
    const P3 c = {{p1[0] + xa * u[0], p1[1] + xa * u[1], p1[2] + xa * u[2]}};
    P3 e1 = {{t[0] - c[0], t[1] - c[1], t[2] - c[2]}};
    const double along = internal::iso_dot(e1, u);
    for (int d = 0; d < 3; ++d)
      e1[d] -= along * u[d];
    const double le = internal::iso_norm(e1);
    if (!(le > 1e-12 * R))
      return false;
    for (int d = 0; d < 3; ++d)
      e1[d] /= le;
    const P3 e2 = internal::iso_cross(u, e1);
    auto ring = [&](double th) -> P3 {
      const double co = std::cos(th), si = std::sin(th);
      return {{c[0] + R * (co * e1[0] + si * e2[0]), c[1] + R * (co * e1[1] + si * e2[1]),
               c[2] + R * (co * e1[2] + si * e2[2])}};
    };
    const double slack = 1e-12 * diag_;
    auto h = [&](double th) { return value(ring(th)); };

    // step: at most pi/32, and a fifth of the local feature size at the tentative point
    const double pi = 3.14159265358979323846;
    double dth = pi / 32;
    const P3 x0 = ring(0);
    double f0;
    P3 g0;
    std::array<double, 6> H0;
    evaluate(x0, f0, g0, H0);
    {
      const double k = internal::geometry_tensor_radius(g0, H0);
      if (std::isfinite(k) && k > 0)
        dth = (std::min)(dth, 0.2 / (k * R));
      dth = (std::max)(dth, (pi / 2) / 512);
    }
    const double h0 = f0 - a_;
    if (!std::isfinite(h0))
      return false;
    if (h0 == 0 && in_domain(x0, slack)) {
      x = x0;
      g = g0;
      if (internal::iso_dot(unit_normal(g), nh) > 0)
        return true;
    }
    // The Newton step on h at 0: h'(0) = R grad f . e2
    int first_dir = 1;
    double first_step = dth;
    {
      const double hp = R * internal::iso_dot(g0, e2);
      const double tn = hp != 0 ? -h0 / hp : 0.;
      if (std::isfinite(tn) && tn != 0) {
        first_dir = tn > 0 ? 1 : -1;
        first_step = (std::min)(dth, 1.25 * std::abs(tn) + 1e-9 * dth);
      }
    }
    // Brent stops once |h| is far below what the distance tolerances of the surface need
    const double ftol = 1e-15 * diag_ * internal::iso_norm(g0);
    double best = std::numeric_limits<double>::infinity();
    P3 best_x{}, best_g{};
    for (int dir : {first_dir, -first_dir}) {
      double prev_th = 0, prev_h = h0;
      // the angles k dth (k = 1, 2, ...), preceded by first_step in the first direction
      const bool shifted = dir == first_dir && first_step < dth;
      for (int k = shifted ? 0 : 1;; ++k) {
        double th = k == 0 ? first_step : k * dth;
        th = (std::min)(th, pi / 2);
        if (th >= best) {
          if (prev_th >= best)
            break;   // the other direction has a nearer root
          th = best; // the last angle that may hold a nearer root
        }
        P3 y = ring(dir * th);
        bool outside = !in_domain(y, slack);
        if (outside) {
          // the last angle inside the domain, by bisection
          double lo = prev_th, hi = th;
          for (int it = 0; it < 60; ++it) {
            const double mid = 0.5 * (lo + hi);
            (in_domain(ring(dir * mid), slack) ? lo : hi) = mid;
          }
          th = lo;
          if (!(th > prev_th))
            break;
          y = ring(dir * th);
        }
        const double hk = value(y);
        if (!std::isfinite(hk))
          break;
        if ((prev_h <= 0) != (hk <= 0) || hk == 0) {
          const double root = internal::brent_root([&](double s) { return h(dir * s); }, prev_th,
                                                   th, prev_h, hk, ftol);
          const P3 z = ring(dir * root);
          double f;
          P3 gz;
          evaluate(z, f, gz);
          if (internal::iso_dot(unit_normal(gz), nh) > 0 && in_domain(z, slack)) {
            if (root < best) {
              best = root;
              best_x = z;
              best_g = gz;
            }
            break;
          }
        }
        if (outside || th >= pi / 2 || th >= best)
          break;
        prev_th = th;
        prev_h = hk;
      }
    }
    if (!std::isfinite(best))
      return false;
    x = clamp(best_x);
    g = best_g;
    return true;
  }

  const Field* field_;
  double a_, s_;
  bool positive_inside_;
  CGAL::Bbox_3 domain_;
  std::array<std::size_t, 3> cells_{{1, 1, 1}};
  double diag_ = 0;
  std::vector<Leaf> leaves_;
  std::vector<std::pair<P3, double>> extra_samples_; // add_curvature_sample()
  std::vector<std::vector<P3>> loops_;
  std::vector<P3> seeds_;
  double area_ = 0;
  internal::Certified_sampling_statistics sampling_;
  internal::Boundary_statistics boundary_;
  double time_sampling_ = 0, time_boundaries_ = 0, time_seeds_ = 0;
};

} // namespace Advancing_front_meshing
} // namespace CGAL

#endif // CGAL_ADVANCING_FRONT_MESHING_ISOSURFACE_SURFACE_H
