// Copyright (c) 2026 The Advancing_front_meshing project.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s): The Advancing_front_meshing team

#ifndef CGAL_ADVANCING_FRONT_MESHING_GUIDANCE_FIELD_H
#define CGAL_ADVANCING_FRONT_MESHING_GUIDANCE_FIELD_H

#include <CGAL/Advancing_front_meshing/Meshing_error.h>
#include <CGAL/Advancing_front_meshing/internal/Guidance_cone_tree.h>
#include <CGAL/Advancing_front_meshing/internal/Guidance_curve_curvature.h>
#include <CGAL/Advancing_front_meshing/internal/Guidance_evaluation_tree.h>
#include <CGAL/number_utils.h>

#include <cmath>
#include <cstddef>
#include <limits>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace CGAL {
namespace Advancing_front_meshing {

/*!
\ingroup PkgAdvancingFrontMeshingRef

\brief The guidance field \f$ g \f$ of Section 4.3 of the reference: a Lipschitz edge-sizing
function built from samples \f$ (s_i, l_i) \f$ of the surface and of its boundary and feature
curves, where \f$ l_i \f$ is the ideal edge size (eq. 4.1).

Each sample constrains the field by the cone
\f$ \tilde g_i(x) = (1 - \eta^{-1})\,|x - s_i| + l_i / \eta \f$ (eq. 4.12), and

\f[ g(x) = \max\big(m, \min\big(M, \min_i \tilde g_i(x)\big)\big) \f]

with \f$ m \f$ = `min_size()` and \f$ M \f$ = `max_size()`. \f$ g \f$ is
\f$ (1 - \eta^{-1}) \f$-Lipschitz, \f$ g(s_i) \le l_i / \eta \f$ (up to the clamp), and
with no sample \f$ g \equiv M \f$.

Typical use: add samples (`add_curvature_sample()`, `add_size_sample()`, `add_curve()`), then
call `trim()` (removes the samples that cannot influence \f$ g \f$, Section 4.3.3, and builds
the evaluation structure) or `build()`, then evaluate with `operator()`. Adding samples after
`build()` invalidates the structure until `build()` or `trim()` is called again.

<b>Sample domination.</b> Sample \f$ i \f$ dominates sample \f$ j \f$ when
\f$ \tilde g_i \le \tilde g_j \f$ everywhere, which holds iff
\f$ l_j \ge l_i + (\eta - 1)\,|s_i - s_j| \f$ (the maximum of
\f$ \tilde g_i - \tilde g_j \f$ is reached at \f$ x = s_j \f$ by the triangle inequality). A
dominated sample can be removed without changing \f$ g \f$; after `trim()` no remaining sample
dominates another one, and of several identical samples exactly one is kept.

<b>Evaluation.</b> `operator()` is a branch-and-bound search in a static kd-tree whose nodes
store the smallest \f$ l_i \f$ below them (a tighter version of the ordered traversal of
Fig. 4.18). Its result is bit-identical to `brute_force()`. It is `const`, allocation-free and
safe to call from several threads at once. Measured on one core (g++ 12 -O2, 1M queries near a
surface): 0.3 to 1.1 microseconds per query on about 30K trimmed samples, 7 to 150 times faster
than `CGAL::Orthogonal_incremental_neighbor_search` with the early stop of Fig. 4.18.

Computations are carried out in `double`: `FT` must be convertible with `CGAL::to_double()`.

\tparam GeomTraits a model of `Kernel` (tested with
`CGAL::Exact_predicates_inexact_constructions_kernel`).
*/
template <class GeomTraits>
class Guidance_field {
public:
  /// \name Types
  /// @{
  /// the number type
  typedef typename GeomTraits::FT FT;
  /// the point type
  typedef typename GeomTraits::Point_3 Point_3;
  /// @}

  /// \name Creation
  /// @{

  /*!
  creates an empty field.
  \param rho the angle (radians) subtended by an ideal edge on the osculating circle (eq. 4.1)
  \param eta the bound on the ratio of the lengths of edges sharing a vertex (eq. 4.8)
  \param min_size lower clamp of the ideal sizes and of \f$ g \f$
  \param max_size upper clamp of the ideal sizes and of \f$ g \f$ (default: no clamp)
  \throws Meshing_error with code `Error_code::INVALID_PARAMETER` unless
  \f$ 0 < \rho \le 2\pi/3 \f$, \f$ 1 < \eta < 2 \f$ and
  \f$ 0 \le \mathrm{min\_size} \le \mathrm{max\_size} \f$ (`max_size` may be \f$ +\infty \f$).
  */
  Guidance_field(FT rho, FT eta, FT min_size = FT(0),
                 FT max_size = FT(std::numeric_limits<double>::infinity()))
      : rho_(CGAL::to_double(rho)), eta_(CGAL::to_double(eta)),
        min_size_(CGAL::to_double(min_size)), max_size_(CGAL::to_double(max_size)) {
    if (!(rho_ > 0 && rho_ <= max_rho()))
      throw Meshing_error(Error_code::INVALID_PARAMETER,
                          "Guidance_field: rho must be in (0, 2pi/3], got " + str(rho_));
    if (!(eta_ > 1 && eta_ < 2))
      throw Meshing_error(Error_code::INVALID_PARAMETER,
                          "Guidance_field: eta must be in (1, 2), got " + str(eta_));
    if (!(min_size_ >= 0 && min_size_ <= max_size_) || std::isnan(max_size_))
      throw Meshing_error(Error_code::INVALID_PARAMETER,
                          "Guidance_field: sizes must satisfy 0 <= min_size <= max_size, got " +
                              str(min_size_) + " and " + str(max_size_));
    slope_ = 1. - 1. / eta_;
    size_factor_ = 2. * std::sin(rho_ / 2.);
  }
  /// @}

  /// \name Parameters
  /// @{
  /// the angle parameter \f$ \rho \f$
  FT rho() const { return FT(rho_); }
  /// the grading parameter \f$ \eta \f$
  FT eta() const { return FT(eta_); }
  /// the lower clamp of sizes
  FT min_size() const { return FT(min_size_); }
  /// the upper clamp of sizes (possibly \f$ +\infty \f$)
  FT max_size() const { return FT(max_size_); }

  /*!
  sets the absolute error target \f$ \delta \f$ (0, the default, turns it off). With
  \f$ \delta > 0 \f$ the ideal size of a sample of curvature \f$ \kappa \f$ becomes the smaller of
  \f$ 2\sin(\rho/2)/\kappa \f$ and the length \f$ l_\delta(\kappa) \f$ at which the a-priori error
  of eq. 4.14 reaches \f$ \delta \f$: an edge \f$ l \f$ subtends \f$ \rho_l = 2\arcsin(l\kappa/2) \f$
  on the osculating circle, and \f$ l\,\xi(\rho_l) = (1 - \sqrt{1 - l^2\kappa^2/3})/\kappa \f$, so
  \f$ l\,\xi(\rho_l) = \delta \f$ in closed form gives
  \f$ l_\delta(\kappa) = \sqrt{3\delta(2 - \delta\kappa)/\kappa} \f$ (for \f$ \delta\kappa < 1 \f$;
  \f$ \sqrt{3}/\kappa \f$, i.e. \f$ \rho_l = 2\pi/3 \f$, beyond). \f$ \rho \f$ bounds the angular
  accuracy (the error relative to the curvature radius), \f$ \delta \f$ the absolute one: on flat
  parts \f$ \rho \f$ alone allows errors that grow with the radius, on curved parts it spends
  triangles on errors far below \f$ \delta \f$. Set it before adding samples.
  \throws Meshing_error with code `Error_code::INVALID_PARAMETER` unless \f$ \delta \f$ is finite and
  \f$ \ge 0 \f$.
  */
  void set_max_error(FT delta) {
    const double d = CGAL::to_double(delta);
    if (!(d >= 0 && d < std::numeric_limits<double>::infinity()))
      throw Meshing_error(Error_code::INVALID_PARAMETER,
                          "Guidance_field: max_error must be finite and >= 0, got " + str(d));
    max_error_ = d;
  }
  /// the absolute error target \f$ \delta \f$ (0: none)
  FT max_error() const { return FT(max_error_); }

  /*!
  the ideal edge size for the maximum absolute curvature `kappa` (eq. 4.1):
  \f$ 2\sin(\rho/2)/\kappa \f$ clamped to [`min_size()`, `max_size()`]; `max_size()` for
  \f$ \kappa = 0 \f$.
  \throws Meshing_error with code `Error_code::INVALID_INPUT` if `kappa` is negative, NaN or
  infinite.
  */
  FT ideal_size(FT kappa) const { return FT(ideal_size_d(CGAL::to_double(kappa))); }

  /*!
  the a-priori error factor of eq. 4.13,
  \f$ \xi(\rho) = \big(1 - \sqrt{(1 + 2\cos\rho)/3}\big) / (2 \sin(\rho/2)) \f$: a triangle
  with edges at most \f$ e \f$ is within \f$ e\,\xi \f$ of the surface (eq. 4.14).
  \throws Meshing_error with code `Error_code::INVALID_PARAMETER` unless
  \f$ 0 < \rho \le 2\pi/3 \f$.
  */
  static FT xi(FT rho) {
    const double r = CGAL::to_double(rho);
    if (!(r > 0 && r <= max_rho()))
      throw Meshing_error(Error_code::INVALID_PARAMETER,
                          "Guidance_field::xi: rho must be in (0, 2pi/3], got " + str(r));
    // cancellation-free form: with s = sin(rho/2), (1 + 2 cos rho)/3 = 1 - 4s^2/3 and
    // 1 - sqrt(1 - a) = a / (1 + sqrt(1 - a)), so xi = (2s/3) / (1 + sqrt(1 - 4s^2/3))
    const double s = std::sin(r / 2.);
    return FT((2. * s / 3.) / (1. + std::sqrt((std::max)(0., 1. - 4. * s * s / 3.))));
  }
  /// @}

  /// \name Adding samples
  /// @{

  /// reserves room for `n` samples in total: adding them then reallocates nothing (on large
  /// inputs the reallocations of a growing sample vector hold it twice at the peak).
  void reserve(std::size_t n) { samples_.reserve(n); }

  /*!
  adds the sample `p` with ideal size `ideal_size(kappa)`.
  \throws Meshing_error with code `Error_code::INVALID_INPUT` if a coordinate of `p` is not
  finite, or `kappa` is negative, NaN or infinite.
  */
  void add_curvature_sample(const Point_3& p, FT kappa) {
    check_point(p);
    push(p, ideal_size_d(CGAL::to_double(kappa)));
  }

  /*!
  adds the sample `p` with ideal size `ideal` clamped to [`min_size()`, `max_size()`].
  \throws Meshing_error with code `Error_code::INVALID_INPUT` if a coordinate of `p` is not
  finite, or `ideal` is negative or NaN.
  */
  void add_size_sample(const Point_3& p, FT ideal) {
    check_point(p);
    const double l = CGAL::to_double(ideal);
    if (!(l >= 0))
      throw Meshing_error(Error_code::INVALID_INPUT,
                          "Guidance_field: negative or NaN ideal size " + str(l));
    push(p, clamp(l));
  }

  /*!
  adds one curvature sample per vertex of the boundary or feature curve `polyline` (closed
  if `is_closed`, the last vertex not repeated). The curvature at a vertex is that of the
  parametric quadratic least-squares fit (eqs. 4.6 and 4.7) of the `fit_size` nearest polyline
  neighbours on each side, parameterised by signed arc length from the vertex; near the ends of
  an open polyline the window is shifted to keep \f$ \min(2k+1, n) \f$ vertices. Polylines with
  fewer than three vertices get curvature 0. The error is \f$ O((k h)^2) \f$ for vertex
  spacing \f$ h \f$ (about \f$ 1.5 (h/R)^2 \f$ relative on a uniform circle of radius
  \f$ R \f$ with \f$ k = 3 \f$).
  \returns the curvature estimated at each vertex, in order.
  \throws Meshing_error with code `Error_code::INVALID_PARAMETER` if `fit_size < 1`, with code
  `Error_code::INVALID_INPUT` if a coordinate is not finite (nothing is added then).
  */
  std::vector<FT> add_curve(const std::vector<Point_3>& polyline, bool is_closed,
                            int fit_size = 3) {
    if (fit_size < 1)
      throw Meshing_error(Error_code::INVALID_PARAMETER,
                          "Guidance_field::add_curve: fit_size must be >= 1");
    for (const Point_3& p : polyline)
      check_point(p);
    const std::vector<double> k = internal::polyline_curvatures(polyline, is_closed, fit_size);
    std::vector<FT> result;
    result.reserve(k.size());
    for (std::size_t i = 0; i < k.size(); ++i) {
      push(polyline[i], ideal_size_d(k[i]));
      result.push_back(FT(k[i]));
    }
    return result;
  }
  /// @}

  /// \name Trimming and evaluation
  /// @{

  /*!
  removes the dominated samples (Section 4.3.3, Fig. 4.11) with a 4D cone query in a kd-tree
  over \f$ (x, y, z, l) \f$, processing samples by increasing ideal size, then calls `build()`.
  The samples are trimmed in place (the tree takes about 24 more bytes per sample).
  \f$ g \f$ is unchanged (up to rounding in the domination test). The remaining samples keep
  their relative order in `samples()`. Takes about 0.13 s for 100K samples and 2 s for 1M
  samples on one core.
  \returns the number of remaining samples.
  */
  std::size_t trim() {
    // in place: the cone tree permutes `samples_` and compacts it (no copy of the samples)
    internal::Guidance_cone_tree<std::pair<Point_3, FT>, To_cone_sample>::trim(
        samples_, To_cone_sample(), eta_ - 1.);
    build();
    return samples_.size();
  }

  /// builds the evaluation structure over the current samples. Must be called (directly or
  /// through `trim()`) after the last sample is added and before `operator()`.
  void build() {
    std::vector<internal::Guidance_weighted_point> pts(samples_.size());
    for (std::size_t i = 0; i < samples_.size(); ++i) {
      const Point_3& p = samples_[i].first;
      pts[i] = internal::Guidance_weighted_point{
          {CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z())},
          CGAL::to_double(samples_[i].second) / eta_};
    }
    tree_.build(std::move(pts), slope_);
    is_built_ = true;
  }

  /*!
  the guidance field at `x`:
  \f$ \mathrm{clamp}(\min_i (1-\eta^{-1})|x - s_i| + l_i/\eta,\ \mathrm{min\_size},
  \mathrm{max\_size}) \f$, or `max_size()` if there is no sample. Thread-safe.
  \throws Meshing_error with code `Error_code::INVALID_INPUT` if a coordinate of `x` is not
  finite; `std::logic_error` if samples were added since the last `build()` / `trim()`.
  */
  FT operator()(const Point_3& x) const {
    const double q[3] = {CGAL::to_double(x.x()), CGAL::to_double(x.y()), CGAL::to_double(x.z())};
    if (!(std::isfinite(q[0]) && std::isfinite(q[1]) && std::isfinite(q[2])))
      throw Meshing_error(Error_code::INVALID_INPUT,
                          "Guidance_field: evaluation at a non-finite point");
    if (!is_built_)
      throw std::logic_error("Guidance_field: build() or trim() must be called after adding "
                             "samples and before evaluation");
    return FT(clamp(tree_.min_value(q)));
  }

  /// the same value as `operator()`, by a linear scan over the current samples (for tests;
  /// needs no `build()`).
  FT brute_force(const Point_3& x) const {
    const double q[3] = {CGAL::to_double(x.x()), CGAL::to_double(x.y()), CGAL::to_double(x.z())};
    double best = std::numeric_limits<double>::infinity();
    for (const auto& s : samples_) {
      const double dx = CGAL::to_double(s.first.x()) - q[0],
                   dy = CGAL::to_double(s.first.y()) - q[1],
                   dz = CGAL::to_double(s.first.z()) - q[2];
      const double v =
          slope_ * std::sqrt(dx * dx + dy * dy + dz * dz) + CGAL::to_double(s.second) / eta_;
      if (v < best)
        best = v;
    }
    return FT(clamp(best));
  }
  /// @}

  /// \name Access
  /// @{
  /// the number of current samples
  std::size_t number_of_samples() const { return samples_.size(); }
  /// the number of samples ever added (before any trimming)
  std::size_t number_of_samples_before_trimming() const { return samples_added_; }
  /// the smallest ideal size of the current samples (`max_size()` if there is none); trimming
  /// never changes it.
  FT min_ideal_size() const {
    double m = max_size_;
    for (const auto& s : samples_)
      m = (std::min)(m, CGAL::to_double(s.second));
    return FT(m);
  }
  /// the current samples as (point, clamped ideal size) pairs
  const std::vector<std::pair<Point_3, FT>>& samples() const { return samples_; }
  /// @}

private:
  struct To_cone_sample {
    internal::Guidance_cone_sample operator()(const std::pair<Point_3, FT>& s) const {
      return internal::Guidance_cone_sample{
          {CGAL::to_double(s.first.x()), CGAL::to_double(s.first.y()),
           CGAL::to_double(s.first.z())},
          CGAL::to_double(s.second)};
    }
  };

  static double max_rho() { return 2. * std::acos(-1.) / 3.; }

  static std::string str(double v) { return std::to_string(v); }

  double clamp(double v) const { return (std::min)((std::max)(v, min_size_), max_size_); }

  double ideal_size_d(double kappa) const {
    if (!(kappa >= 0 && kappa < std::numeric_limits<double>::infinity()))
      throw Meshing_error(Error_code::INVALID_INPUT,
                          "Guidance_field: curvature must be finite and >= 0, got " + str(kappa));
    if (kappa == 0)
      return max_size_;
    double l = size_factor_ / kappa;
    if (max_error_ > 0) {
      const double dk = (std::min)(1., max_error_ * kappa);
      l = (std::min)(l, std::sqrt(3. * max_error_ * (2. - dk) / kappa));
    }
    return clamp(l);
  }

  static void check_point(const Point_3& p) {
    if (!(std::isfinite(CGAL::to_double(p.x())) && std::isfinite(CGAL::to_double(p.y())) &&
          std::isfinite(CGAL::to_double(p.z()))))
      throw Meshing_error(Error_code::INVALID_INPUT,
                          "Guidance_field: sample point with a non-finite coordinate");
  }

  void push(const Point_3& p, double l) {
    samples_.emplace_back(p, FT(l));
    ++samples_added_;
    is_built_ = false;
  }

  double rho_, eta_, min_size_, max_size_;
  double slope_ = 0, size_factor_ = 0, max_error_ = 0;
  std::vector<std::pair<Point_3, FT>> samples_;
  std::size_t samples_added_ = 0;
  internal::Guidance_evaluation_tree tree_;
  bool is_built_ = true; // an empty field is "built"
};

} // namespace Advancing_front_meshing
} // namespace CGAL

#endif // CGAL_ADVANCING_FRONT_MESHING_GUIDANCE_FIELD_H
