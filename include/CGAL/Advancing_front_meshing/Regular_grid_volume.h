// Copyright (c) 2026 The Advancing_front_meshing project.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s): The Advancing_front_meshing team

#ifndef CGAL_ADVANCING_FRONT_MESHING_REGULAR_GRID_VOLUME_H
#define CGAL_ADVANCING_FRONT_MESHING_REGULAR_GRID_VOLUME_H

#include <CGAL/Advancing_front_meshing/Meshing_error.h>
#include <CGAL/Advancing_front_meshing/internal/Volume_spline.h>

#include <CGAL/Bbox_3.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/FPU.h>
#include <CGAL/Interval_nt.h>

#include <algorithm>
#include <array>
#include <atomic>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <sstream>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

namespace CGAL {
namespace Advancing_front_meshing {

/// \ingroup PkgAdvancingFrontMeshingRef
/// The reconstruction of a `Regular_grid_volume` from its samples (Section 4.2.2.1).
enum class Spline_kind {
  /// uniform cubic B-spline (eq. 4.23): \f$ C^2 \f$, approximating (it does not go through the
  /// samples; it reproduces linear functions and smooths noise)
  B_SPLINE,
  /// cardinal spline of tension \f$ \tau \f$ (eq. 4.24; Catmull-Rom for \f$ \tau = 1/2 \f$):
  /// \f$ C^1 \f$, interpolating (it goes through the samples; Catmull-Rom reproduces quadratic
  /// functions)
  CATMULL_ROM
};

/// \ingroup PkgAdvancingFrontMeshingRef
/// \brief A scalar field given by samples on a regular grid, reconstructed by tensor-product
/// cubic splines; a model of `IsosurfaceField`.
///
/// The samples \f$ p_{ijk} \f$, \f$ 0 \le i < n_x \f$, ..., lie at the points
/// \f$ o + (i s_x, j s_y, k s_z) \f$ (origin \f$ o \f$, spacing \f$ s \f$). In each grid cell
/// the field is the tricubic polynomial \f$ f = \sum p_{abc} b_a(u) b_b(v) b_c(w) \f$
/// (eq. 4.21) of the 4x4x4 samples around the cell, with \f$ u, v, w \in [0,1] \f$ the local
/// coordinates in the cell and \f$ b \f$ the basis of a uniform cubic B-spline or of a cardinal
/// spline (`Spline_kind`).
///
/// <b>Domain and borders.</b> The domain \f$ D \f$ is the box spanned by the sample positions,
/// \f$ [o, o + ((n_x-1) s_x, (n_y-1) s_y, (n_z-1) s_z)] \f$, and the root cells are the grid
/// cells (\f$ (n_x-1) \times (n_y-1) \times (n_z-1) \f$ of them). The samples a cell at the
/// border of the grid needs outside the grid are those of the nearest border sample (clamping,
/// i.e. replicating the border samples). Hence at the faces of \f$ D \f$ a B-spline has zero
/// second derivative across the face only approximately, a Catmull-Rom spline has the one-sided
/// difference of the border samples as tangent, and the polynomial reproduction properties
/// (linear functions for B-splines, quadratics for Catmull-Rom) hold in the cells whose 4x4x4
/// samples lie inside the grid (all but the outermost layer of cells).
///
/// <b>Derivatives</b> are exact derivatives of the spline, by the derivative basis matrices,
/// with the chain rule for the spacing (\f$ \partial_x = s_x^{-1} \partial_u \f$).
///
/// <b>Enclosures.</b> `bound_value()` is meant to be cheap. For B-splines it is the convex hull
/// of the 64 samples of the cell (the basis functions are nonnegative and sum to 1). For
/// cardinal splines it is \f$ c \pm R \prod_{axes} (1 + 2 \tau \max u(1-u)) \f$, with
/// \f$ c \f$ the middle and \f$ R \f$ the half-width of the range of the 64 samples, and the
/// maximum taken over the box: the basis functions sum to 1 and, for \f$ 0 \le \tau \le 2 \f$,
/// \f$ b_0 = -\tau u (1-u)^2 \le 0 \f$, \f$ b_3 = -\tau u^2 (1-u) \le 0 \f$ and
/// \f$ b_1 = (1-u)((\tau-2)u^2 + u + 1) \ge 0 \f$, \f$ b_2(u) = b_1(1-u) \ge 0 \f$ on
/// [0,1], so \f$ \sum_a |b_a(u)| = 1 - 2(b_0 + b_3) = 1 + 2 \tau u(1-u) \f$ and
/// \f$ |f - c| \le R \prod_{axes} \sum_a |b_a| \f$. For a point or a tiny box, `bound_value()`
/// is the interval evaluation of the spline instead (tight).
///
/// `bound()` writes the polynomial of the cell in the power form (eq. 4.25) about the lower
/// corner of the box, scales it to \f$ [0,1]^3 \f$ and converts it to the tensor-product
/// Bernstein basis of the box, all in interval arithmetic (the basis matrices included). The
/// range of the polynomial over the box lies in the hull of its 64 Bernstein coefficients, and
/// the Bernstein coefficients of its partial derivatives are scaled differences of them. The
/// enclosures are then tightened by monotonicity from the next derivative order
/// (Section 4.6.2.2): third derivatives bound the Hessian, the Hessian the gradient and the
/// gradient f; when a partial derivative of \f$ g \f$ along an axis has a certified sign, the
/// minimum and the maximum of \f$ g \f$ lie on opposite faces of the box, and the hull is taken
/// over the Bernstein coefficients of these faces only (a corner: a point value, when the three
/// partials have signs). (A sign certified by the Bernstein coefficients of the derivative
/// means that the coefficients of \f$ g \f$ are monotone along that axis, so their hull already
/// has its extremes on those faces: in our measurements this step never narrowed an
/// enclosure; it can when the sign comes from an enclosure narrowed itself.) Along an axis where
/// the box is thinner than 1/16384 of a cell (faces, edges and points of cells) the Taylor form
/// about the lower end replaces the Bernstein form, so that derivatives across the box are not
/// divided by a tiny width. The enclosures contain all the values of the exact spline of the
/// samples (converted to `double`) over the box, rounding errors included; measured on
/// `skull_2.9.inr`, the curvature bound of eq. 4.18 they give is within 0.5% of the bound given by
/// the exact ranges in 90% of the leaves of the certified octree. The spline basis form (eq. 4.21)
/// is also available, in `bound_derivatives()` with `details`: it never tightened the Bernstein
/// enclosures in our measurements, so `bound()` does not compute it.
///
/// A box given with a cell is intersected with the cell (the root-cell boundaries a caller
/// computes may differ from the grid planes by rounding). All member functions are `const`,
/// reentrant and thread-safe (`set_spline()` excepted). The enclosures keep, per thread, the
/// samples of the last cell and the set-up of the last box of `bound_value_sharp()`, which
/// `bound()` reuses on the same box (the certified octree asks for both on each node, and for all
/// the nodes of a grid cell in a row); this changes no result. Point evaluations read the samples
/// in place.
///
/// \tparam Value the sample type: an arithmetic type (`unsigned char`, `short`,
/// `unsigned short`, `int`, `float`, `double`, ...). Samples are converted to `double`
/// (exactly for all integer types of up to 32 bits, `float` and `double`).
/// \tparam GeomTraits a model of `Kernel` (only its name is used, as `Geom_traits`)
///
/// \cgalModels `IsosurfaceField`
template <class Value, class GeomTraits = CGAL::Exact_predicates_inexact_constructions_kernel>
class Regular_grid_volume {
  static_assert(std::is_arithmetic<Value>::value, "Regular_grid_volume: Value must be arithmetic");

public:
  /// \name Types
  /// @{
  typedef GeomTraits Geom_traits;
  typedef CGAL::Interval_nt_advanced Interval;
  typedef Value Sample;
  /// @}

  /// \name Creation
  /// @{

  /// builds the volume of `dimensions[0] x dimensions[1] x dimensions[2]` samples; `samples`
  /// is indexed by \f$ i + n_x (j + n_y k) \f$ (x fastest).
  /// \throws Meshing_error `INVALID_INPUT` if a dimension is below 2, if `samples` does not
  /// have the size of the grid or holds a non-finite value; `INVALID_PARAMETER` if a spacing
  /// is not positive and finite, an origin coordinate is not finite, or the tension of a
  /// cardinal spline is not in (0, 1].
  Regular_grid_volume(const std::array<std::size_t, 3>& dimensions, std::vector<Value> samples,
                      const std::array<double, 3>& spacing = {{1, 1, 1}},
                      const std::array<double, 3>& origin = {{0, 0, 0}},
                      Spline_kind kind = Spline_kind::B_SPLINE, double tension = 0.5)
      : n_(dimensions), s_(spacing), o_(origin), data_(std::move(samples)) {
    for (int i = 0; i < 3; ++i) {
      if (n_[i] < 2)
        throw Meshing_error(Error_code::INVALID_INPUT, "volume: dimension " + std::to_string(i) +
                                                           " is " + std::to_string(n_[i]) +
                                                           ", at least 2 samples per axis needed");
      if (!(std::isfinite(s_[i]) && s_[i] > 0))
        throw Meshing_error(Error_code::INVALID_PARAMETER,
                            "volume: spacing " + number(s_[i]) + " is not positive and finite");
      if (!std::isfinite(o_[i]))
        throw Meshing_error(Error_code::INVALID_PARAMETER, "volume: origin is not finite");
      if (!std::isfinite(o_[i] + (double(n_[i]) - 1) * s_[i]))
        throw Meshing_error(Error_code::INVALID_PARAMETER, "volume: the domain is not finite");
    }
    const double total = double(n_[0]) * double(n_[1]) * double(n_[2]);
    if (total != double(data_.size()) || n_[0] * n_[1] * n_[2] != data_.size())
      throw Meshing_error(Error_code::INVALID_INPUT,
                          "volume: " + std::to_string(data_.size()) + " samples for a grid of " +
                              std::to_string(n_[0]) + "x" + std::to_string(n_[1]) + "x" +
                              std::to_string(n_[2]));
    bool first = true;
    for (std::size_t i = 0; i < data_.size(); ++i) {
      const double v = static_cast<double>(data_[i]);
      if (!std::isfinite(v))
        throw Meshing_error(Error_code::INVALID_INPUT,
                            "volume: sample " + std::to_string(i) + " is not finite");
      if (first || v < min_)
        min_ = v;
      if (first || v > max_)
        max_ = v;
      first = false;
    }
    set_spline(kind, tension);
  }

  /// sets the reconstruction. Not to be called while another thread uses the volume.
  /// \throws Meshing_error `INVALID_PARAMETER` if `kind` is `CATMULL_ROM` and `tension` is not
  /// in (0, 1] (1/2 gives Catmull-Rom splines; smaller values give flatter tangents)
  void set_spline(Spline_kind kind, double tension = 0.5) {
    if (kind == Spline_kind::CATMULL_ROM) {
      if (!(tension > 0 && tension <= 1))
        throw Meshing_error(Error_code::INVALID_PARAMETER, "volume: cardinal spline tension " +
                                                               number(tension) +
                                                               " is not in (0, 1]");
      basis_ = internal::Spline_basis::cardinal(tension);
    } else {
      basis_ = internal::Spline_basis::b_spline();
    }
    kind_ = kind;
    tension_ = tension;
    id_ = new_id(); // other results: not those cached under the old number
  }
  /// @}

  /// \name Access
  /// @{
  /// number of samples along x, y and z
  const std::array<std::size_t, 3>& dimensions() const { return n_; }
  /// distance between adjacent samples along x, y and z
  const std::array<double, 3>& spacing() const { return s_; }
  /// position of the sample (0, 0, 0)
  const std::array<double, 3>& origin() const { return o_; }
  Spline_kind spline_kind() const { return kind_; }
  /// tension of the cardinal spline (meaningful for `CATMULL_ROM` only)
  double tension() const { return tension_; }
  /// the sample of index (i, j, k)
  Value sample(std::size_t i, std::size_t j, std::size_t k) const {
    return data_[i + n_[0] * (j + n_[1] * k)];
  }
  /// all samples, x fastest
  const std::vector<Value>& samples() const { return data_; }
  /// smallest sample
  double min_sample() const { return min_; }
  /// largest sample
  double max_sample() const { return max_; }
  /// @}

  /// \name IsosurfaceField
  /// @{
  CGAL::Bbox_3 domain() const {
    return CGAL::Bbox_3(o_[0], o_[1], o_[2], corner(0), corner(1), corner(2));
  }
  std::array<std::size_t, 3> root_cells() const { return {{n_[0] - 1, n_[1] - 1, n_[2] - 1}}; }

  /// f(p). Outside the domain, the polynomial of the nearest border cell is continued.
  double value(const std::array<double, 3>& p) const {
    std::array<std::size_t, 3> cell;
    std::array<double, 3> uvw;
    locate(p, cell, uvw);
    return internal::value_samples(basis_, grid_samples(cell), uvw);
  }

  void evaluate(const std::array<double, 3>& p, double& f, std::array<double, 3>& gradient,
                std::array<double, 6>& hessian) const {
    std::array<std::size_t, 3> cell;
    std::array<double, 3> uvw;
    locate(p, cell, uvw);
    evaluate_local(cell, uvw, f, gradient, hessian);
  }

  /// f(p) and its gradient only: the values `evaluate()` gives, without the Hessian
  void evaluate(const std::array<double, 3>& p, double& f, std::array<double, 3>& gradient) const {
    std::array<std::size_t, 3> cell;
    std::array<double, 3> uvw;
    locate(p, cell, uvw);
    internal::evaluate_samples(basis_, grid_samples(cell), uvw, f, gradient);
    gradient[0] *= 1 / s_[0];
    gradient[1] *= 1 / s_[1];
    gradient[2] *= 1 / s_[2];
  }

  /// An enclosure of f over `box` (in the cell `cell`), from the samples only (see the class
  /// documentation). Requires the rounding mode upward.
  Interval bound_value(const CGAL::Bbox_3& box, const std::array<std::size_t, 3>& cell) const {
    check_rounding();
    const double lo[3] = {box.xmin(), box.ymin(), box.zmin()};
    const double hi[3] = {box.xmax(), box.ymax(), box.zmax()};
    double u0[3], u1[3];
    bool small = true;
    for (int j = 0; j < 3; ++j) {
      internal::volume_local_range(lo[j], hi[j], o_[j], s_[j], cell[j], u0[j], u1[j]);
      small = small && u1[j] - u0[j] <= internal::volume_small_width;
    }
    if (small) // a point or a tiny box (as the mean-value form of a sampler asks for)
      return internal::small_box_value(basis_, cached_stencil(cell), u0, u1);
    // the range of the samples only (most root cells are rejected here: no stencil is copied)
    double min_value, max_value;
    cached_range(cell, min_value, max_value);
    if (basis_.nonnegative)
      return Interval(min_value, max_value);
    const Interval c = (Interval(min_value) + Interval(max_value)) / 2;
    const double R = (std::max)((Interval(max_value) - c).sup(), (c - min_value).sup());
    Interval K(1);
    const Interval tau(tension_);
    for (int j = 0; j < 3; ++j) {
      // max of u(1-u) over [u0, u1] within [0, 1]
      Interval m;
      if (u0[j] <= 0.5 && u1[j] >= 0.5)
        m = Interval(0.25);
      else {
        const double e = u1[j] < 0.5 ? u1[j] : u0[j]; // the end nearest to 1/2
        m = Interval(e) * (1 - Interval(e));
      }
      K *= 1 + 2 * tau * m;
    }
    const double r = (R * K).sup();
    return c + Interval(-r, r);
  }

  /// A tighter enclosure of f over `box` (in the cell `cell`) than `bound_value()`, at about a
  /// tenth of the cost of `bound()`: the hull of the 64 Bernstein coefficients of the cell's
  /// polynomial over the box (the value enclosure of `bound()`). The certified octree calls it
  /// (when a field has it) on the nodes that `bound_value()` does not reject, before bounding
  /// the derivatives: on `skull_2.9.inr` (Catmull-Rom) `bound_value()` keeps 63K of the 250K
  /// root cells and this enclosure rejects 44K of them. Requires the rounding mode upward.
  Interval bound_value_sharp(const CGAL::Bbox_3& box,
                             const std::array<std::size_t, 3>& cell) const {
    check_rounding();
    Enclosure_cache& c = cache();
    const internal::Spline_stencil& st = cached_stencil(cell);
    setup_axes(box, cell, c.ax);
    internal::volume_value_tensor(st, c.ax, c.value);
    c.has_box = true;
    c.box = box;
    return internal::volume_value_enclosure(c.value, c.ax);
  }

  /// Enclosures of f, its gradient and its Hessian over `box` (in the cell `cell`). Requires
  /// the rounding mode upward.
  void bound(const CGAL::Bbox_3& box, const std::array<std::size_t, 3>& cell, Interval& F,
             std::array<Interval, 3>& G, std::array<Interval, 6>& H) const {
    std::array<Interval, 20> E;
    bound_derivatives(box, cell, E);
    F = E[0];
    G = {{E[1], E[2], E[3]}};
    H = {{E[4], E[5], E[6], E[7], E[8], E[9]}};
  }
  /// @}

  /// \name Advanced
  /// @{
  /// f, gradient and Hessian at `p` of the polynomial of the cell `cell` (which need not
  /// contain `p`). A Catmull-Rom spline is only \f$ C^1 \f$: on a face between two cells its
  /// Hessian depends on the cell.
  void evaluate(const std::array<double, 3>& p, const std::array<std::size_t, 3>& cell, double& f,
                std::array<double, 3>& gradient, std::array<double, 6>& hessian) const {
    std::array<double, 3> uvw;
    for (int j = 0; j < 3; ++j)
      uvw[j] = (p[j] - o_[j]) / s_[j] - double(cell[j]);
    evaluate_local(cell, uvw, f, gradient, hessian);
  }

  /// f, gradient and Hessian at the local coordinates `uvw` of the cell `cell`
  void evaluate_local(const std::array<std::size_t, 3>& cell, const std::array<double, 3>& uvw,
                      double& f, std::array<double, 3>& gradient,
                      std::array<double, 6>& hessian) const {
    internal::evaluate_samples(basis_, grid_samples(cell), uvw, f, gradient, hessian);
    const double ix = 1 / s_[0], iy = 1 / s_[1], iz = 1 / s_[2];
    gradient[0] *= ix;
    gradient[1] *= iy;
    gradient[2] *= iz;
    hessian[0] *= ix * ix;
    hessian[1] *= ix * iy;
    hessian[2] *= ix * iz;
    hessian[3] *= iy * iy;
    hessian[4] *= iy * iz;
    hessian[5] *= iz * iz;
  }

  /// Enclosures over `box` of all the partial derivatives of order at most 3, in the order f;
  /// x, y, z; xx, xy, xz, yy, yz, zz; xxx, xxy, xxz, xyy, xyz, xzz, yyy, yyz, yzz, zzz.
  /// If `details` is not null, the spline basis form (eq. 4.21) is evaluated too and
  /// intersected with the Bernstein form, and `details` receives both forms before
  /// intersection and the result. Requires the rounding mode upward.
  void bound_derivatives(const CGAL::Bbox_3& box, const std::array<std::size_t, 3>& cell,
                         std::array<Interval, 20>& E,
                         internal::Volume_bound_details* details = nullptr) const {
    check_rounding();
    Enclosure_cache& c = cache();
    const internal::Spline_stencil& st = cached_stencil(cell);
    if (c.has_box && c.box == box) { // the set-up of bound_value_sharp() on the same box
      internal::volume_enclosures(basis_, st, c.ax, details != nullptr, E, details, &c.value);
      return;
    }
    internal::Volume_axis ax[3];
    setup_axes(box, cell, ax);
    internal::volume_enclosures(basis_, st, ax, details != nullptr, E, details);
  }

  /// the cell containing `p` (the nearest one if `p` is outside the domain) and the local
  /// coordinates of `p` in it (in [0,1] inside the domain)
  void locate(const std::array<double, 3>& p, std::array<std::size_t, 3>& cell,
              std::array<double, 3>& uvw) const {
    for (int j = 0; j < 3; ++j) {
      const double t = (p[j] - o_[j]) / s_[j];
      const double last = double(n_[j] - 2);
      double c = std::floor(t);
      if (!(c >= 0))
        c = 0; // also for NaN
      if (c > last)
        c = last;
      cell[j] = static_cast<std::size_t>(c);
      uvw[j] = t - c;
    }
  }
  /// @}

private:
  static std::string number(double v) {
    std::ostringstream s;
    s << v;
    return s.str();
  }
  double corner(int j) const { return o_[j] + double(n_[j] - 1) * s_[j]; }

  static void check_rounding() { CGAL_assertion(CGAL::FPU_get_cw() == CGAL_FE_UPWARD); }

  // the 4x4x4 samples of the cell (clamped at the borders)
  // the per-axis basis ranges of `box` (clipped to `cell`) for the enclosures
  void setup_axes(const CGAL::Bbox_3& box, const std::array<std::size_t, 3>& cell,
                  internal::Volume_axis ax[3]) const {
    const double lo[3] = {box.xmin(), box.ymin(), box.zmin()};
    const double hi[3] = {box.xmax(), box.ymax(), box.zmax()};
    Enclosure_cache& c = cache();
    if (c.axes_owner != id_) {
      for (int j = 0; j < 3; ++j)
        c.axis_count[j] = c.axis_next[j] = 0;
      c.axes_owner = id_;
    }
    for (int j = 0; j < 3; ++j) {
      double u0, u1;
      internal::volume_local_range(lo[j], hi[j], o_[j], s_[j], cell[j], u0, u1);
      // the set-up depends on the local range only (and on the basis and the spacing: the
      // volume): sibling octree nodes share it
      bool found = false;
      for (int e = 0; e < c.axis_count[j] && !found; ++e)
        if (c.axis[j][e].u0 == u0 && c.axis[j][e].u1 == u1) {
          ax[j] = c.axis[j][e];
          found = true;
        }
      if (found)
        continue;
      internal::setup_volume_axis(basis_, u0, u1, s_[j], ax[j]);
      const int e = c.axis_next[j];
      c.axis[j][e] = ax[j];
      c.axis_next[j] = (e + 1) % Enclosure_cache::axis_entries;
      c.axis_count[j] = (std::max)(c.axis_count[j], e + 1);
    }
  }

  // the 4x4x4 samples around a cell, read in place (clamped at the borders)
  struct Grid_samples {
    const Value* data;
    std::size_t ix[4], iy[4], iz[4]; // offsets along x, y, z
    double operator()(int a, int b, int c) const {
      return static_cast<double>(data[ix[a] + iy[b] + iz[c]]);
    }
  };
  Grid_samples grid_samples(const std::array<std::size_t, 3>& cell) const {
    Grid_samples g;
    g.data = data_.data();
    const std::size_t sy = n_[0], sz = n_[0] * n_[1];
    for (int a = 0; a < 4; ++a) {
      g.ix[a] = clamp_index(cell[0], a, n_[0]);
      g.iy[a] = sy * clamp_index(cell[1], a, n_[1]);
      g.iz[a] = sz * clamp_index(cell[2], a, n_[2]);
    }
    return g;
  }

  // Per thread, the samples (with their range) of the last cell whose enclosures were asked for,
  // and the per-axis set-up and value tensor of the last box of bound_value_sharp(): the
  // certified octree asks for bound_value(), bound_value_sharp() and bound() on each node in
  // turn, and for all the nodes of a root cell (a grid cell) in a row. A volume is identified by
  // a number unique to its data and reconstruction (copies share it: same results).
  struct Enclosure_cache {
    std::uint64_t owner = 0; // 0: empty
    std::array<std::size_t, 3> cell{{0, 0, 0}};
    internal::Spline_stencil st; // its samples if has_stencil, its range in any case
    bool has_stencil = false;
    bool has_box = false;
    CGAL::Bbox_3 box;
    internal::Volume_axis ax[3];
    internal::Volume_tensor value;
    // the last per-axis set-ups (by local range) of the volume `axes_owner`
    static constexpr int axis_entries = 16;
    std::uint64_t axes_owner = 0;
    internal::Volume_axis axis[3][axis_entries];
    int axis_count[3] = {0, 0, 0}, axis_next[3] = {0, 0, 0};
  };
  static Enclosure_cache& cache() {
    static thread_local Enclosure_cache c;
    return c;
  }
  const internal::Spline_stencil& cached_stencil(const std::array<std::size_t, 3>& cell) const {
    Enclosure_cache& c = cache();
    if (c.owner != id_ || c.cell != cell || !c.has_stencil) {
      fetch(cell, c.st, true);
      if (c.owner != id_ || c.cell != cell)
        c.has_box = false;
      c.owner = id_;
      c.cell = cell;
      c.has_stencil = true;
    }
    return c.st;
  }
  // the smallest and the largest of the 4x4x4 samples of `cell` (those of its stencil)
  void cached_range(const std::array<std::size_t, 3>& cell, double& mn, double& mx) const {
    Enclosure_cache& c = cache();
    if (c.owner != id_ || c.cell != cell) {
      const Grid_samples g = grid_samples(cell);
      Value lo = g.data[g.ix[0] + g.iy[0] + g.iz[0]], hi = lo;
      for (int k = 0; k < 4; ++k)
        for (int b = 0; b < 4; ++b) {
          const Value* row = g.data + g.iy[b] + g.iz[k];
          for (int a = 0; a < 4; ++a) {
            const Value v = row[g.ix[a]];
            lo = v < lo ? v : lo;
            hi = v > hi ? v : hi;
          }
        }
      // the conversion to double is monotone: the range of the converted samples
      c.st.min_value = static_cast<double>(lo);
      c.st.max_value = static_cast<double>(hi);
      c.owner = id_;
      c.cell = cell;
      c.has_stencil = false;
      c.has_box = false;
    }
    mn = c.st.min_value;
    mx = c.st.max_value;
  }
  static std::uint64_t new_id() {
    static std::atomic<std::uint64_t> next(1);
    return next.fetch_add(1);
  }

  void fetch(const std::array<std::size_t, 3>& cell, internal::Spline_stencil& st,
             bool with_range) const {
    std::size_t ix[4], iy[4], iz[4];
    for (int a = 0; a < 4; ++a) {
      ix[a] = clamp_index(cell[0], a, n_[0]);
      iy[a] = clamp_index(cell[1], a, n_[1]);
      iz[a] = clamp_index(cell[2], a, n_[2]);
    }
    double mn = std::numeric_limits<double>::infinity(), mx = -mn;
    for (int c = 0; c < 4; ++c)
      for (int b = 0; b < 4; ++b) {
        const std::size_t row = n_[0] * (iy[b] + n_[1] * iz[c]);
        for (int a = 0; a < 4; ++a) {
          const double v = static_cast<double>(data_[ix[a] + row]);
          st.p[a][b][c] = v;
          if (with_range) {
            mn = v < mn ? v : mn;
            mx = v > mx ? v : mx;
          }
        }
      }
    st.min_value = mn;
    st.max_value = mx;
  }
  static std::size_t clamp_index(std::size_t cell, int a, std::size_t n) {
    // sample index cell - 1 + a, clamped to [0, n - 1]
    if (a == 0)
      return cell == 0 ? 0 : cell - 1;
    const std::size_t i = cell + std::size_t(a - 1);
    return i < n ? i : n - 1;
  }

  std::array<std::size_t, 3> n_;
  std::array<double, 3> s_, o_;
  std::vector<Value> data_;
  double min_ = 0, max_ = 0;
  Spline_kind kind_ = Spline_kind::B_SPLINE;
  double tension_ = 0.5;
  internal::Spline_basis basis_;
  std::uint64_t id_ = 0;
};

} // namespace Advancing_front_meshing
} // namespace CGAL

#endif // CGAL_ADVANCING_FRONT_MESHING_REGULAR_GRID_VOLUME_H
