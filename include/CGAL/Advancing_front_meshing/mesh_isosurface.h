// Copyright (c) 2026 The Advancing_front_meshing project.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s): The Advancing_front_meshing team

#ifndef CGAL_ADVANCING_FRONT_MESHING_MESH_ISOSURFACE_H
#define CGAL_ADVANCING_FRONT_MESHING_MESH_ISOSURFACE_H

#include <CGAL/Advancing_front_meshing/Guidance_field.h>
#include <CGAL/Advancing_front_meshing/Isosurface_surface.h>
#include <CGAL/Advancing_front_meshing/Meshing_statistics.h>
#include <CGAL/Advancing_front_meshing/Polygon_mesh_output.h>
#include <CGAL/Advancing_front_meshing/internal/Isosurface_error_bound.h>
#include <CGAL/Advancing_front_meshing/mesh_surface.h>
#include <CGAL/Advancing_front_meshing/parameters.h>

#include <CGAL/Named_function_parameters.h>
#include <CGAL/boost/graph/helpers.h>

#include <boost/iterator/function_output_iterator.hpp>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstddef>
#include <limits>
#include <memory>
#include <type_traits>
#include <utility>
#include <vector>

namespace CGAL {
namespace Advancing_front_meshing {

/// \ingroup PkgAdvancingFrontMeshingRef
/// \brief What `mesh_isosurface()` did: the statistics of `mesh_surface()` plus those of the
/// isosurface phases.
///
/// `time_curvature` is the time of the whole surface set-up (sampling + boundaries + seeds) and
/// `time_total` includes it.
struct Isosurface_statistics : Meshing_statistics {
  std::size_t cells = 0;             ///< root cells the level set may cross
  std::size_t octree_nodes = 0;      ///< nodes visited by the certified octree
  std::size_t octree_leaves = 0;     ///< leaves of the certified octree (guidance-field samples)
  std::size_t uncertified_nodes = 0; ///< leaves left uncertified at the maximum depth
  std::size_t boundary_loops = 0;    ///< boundary curves on the faces of the domain
  std::size_t seeds = 0;             ///< seeds given to the triangulator
  double time_sampling = 0;          ///< seconds spent in the certified octree
  double time_boundaries = 0;        ///< seconds spent extracting the boundary curves
  double time_seeds = 0;             ///< seconds spent computing the seeds
  /// triangles near an octree leaf whose ideal size is clamped by `minimum_edge_length` (or
  /// that has no certified curvature bound): eq. 4.14 does not hold there and `error_bound` uses
  /// the per-triangle bound with the certified curvature; with `max_error` set, also the
  /// triangles above it that a refinement cannot bring below it (they would need edges shorter
  /// than `minimum_edge_length`, or the distance of their vertices to the level set exceeds
  /// `max_error / 2`); with `max_error` and `minimum_edge_length` both set, the triangles near a
  /// leaf whose ideal size is below the size floor of `mesh_isosurface()` (those decided by
  /// their measured distance)
  std::size_t clamped_faces = 0;
  /// triangles whose part of `error_bound` is the covering radius \f$ e/\sqrt{3} \f$ (longest
  /// edge \f$ e \f$), no curvature bound \f$ \kappa \f$ with \f$ e\kappa < \sqrt{3} \f$ being
  /// known near them
  std::size_t covering_radius_faces = 0;
  /// with `certify_error_bound(true)`: the triangles whose one-sheet certificate holds (see
  /// `mesh_isosurface()`), so that their distance to the level set is at most
  /// `proved_error_bound`
  std::size_t proved_faces = 0;
  /// with `certify_error_bound(true)`: the largest proved a-priori bound of the triangles in
  /// `proved_faces` (a proof for them; 0 if there are none)
  double proved_error_bound = 0;
  /// with `certify_error_bound(true)`: the largest `error_bound` part of the other triangles, a
  /// bound under its model only (0 if all are proved)
  double unproved_error_bound = 0;
  /// eq. 4.14 of the reference, \f$ e_{\max}\,\xi(\rho) \f$ with \f$ e_{\max} \f$ the longest
  /// edge of the output or of the fronts, for comparison: not a bound where the edges subtend
  /// more than \f$ \rho \f$ (e.g. where `minimum_edge_length` clamps the field), and no longer a
  /// cap of `error_bound`
  double text_error_bound = 0;
  /// the largest a-priori bound of the triangles that are not clamped (see `clamped_faces`): with
  /// `max_error` set, at most `max_error` unless `faces_above_max_error` counts unclamped
  /// triangles that `error_target_passes` passes could not bring below it
  double unclamped_error_bound = 0;
  /// with `max_error` set: the triangles above `max_error`, by their a-priori bound (clamped ones
  /// included; a triangle the minimum edge length prevents from shrinking counts as clamped),
  /// except that with `minimum_edge_length` set too the triangles near a clamped leaf count by
  /// their measured distance (`measured_error`): then 0 does not mean that `error_bound` is at
  /// most `max_error`
  std::size_t faces_above_max_error = 0;
  /// with `max_error` set: the meshing passes after the first (each one meshes the surface
  /// again with guidance samples added where the previous output exceeded `max_error`; after a
  /// fallback, see `error_target_fell_back`, it counts the failed pass and the one meshed again)
  std::size_t error_target_passes = 0;
  /// with `max_error` set: whether a refinement pass failed (`Error_code::MESHING_FAILED`, fronts
  /// that could not be closed) and was replaced by the output of the pass before it, meshed
  /// again (then the last pass; `error_target_passes` counts the failed one too)
  bool error_target_fell_back = false;
  /// with `max_error` and `minimum_edge_length` set: the largest first-order distance
  /// \f$ |f - a| / |\nabla f| \f$ sampled on the triangles decided by measurement (those near a
  /// clamped octree leaf, see `mesh_isosurface()`; barycentric grid of step 1/4 and the
  /// centroids): measured, not a bound; 0 if there are none
  double measured_error = 0;
  /// seconds spent in the meshing passes before the last one (included in `time_total`)
  double time_error_target = 0;
  /// pieces of triangles bounded by the certified distance (`certify_error_bound(true)`)
  std::size_t certified_pieces = 0;
  double time_certification =
      0; ///< seconds spent certifying the distance (included in `time_total`)
};

namespace internal {

// With an error target delta (max_error), the guidance field and the octree are given
// delta / error_target_margin: the bound of a triangle grows with the square of its longest edge,
// and the triangulator's edges exceed the ideal size of the leaves under them by up to about 1.6
// (the longest edge over l_delta(kappa), p99.9: 1.5 to 1.7 on the built-in functions at
// max_error 0.3%, rho 2pi/3); with delta itself a quarter of the triangles exceeded delta (up to
// 6 delta), with delta / 2.5 the bound of every triangle of genus2, torus and tangle is below
// delta in one pass (and the few that are not get refined, see mesh_isosurface()).
constexpr double error_target_margin = 2.5;
inline double field_max_error(double max_error) { return max_error / error_target_margin; }

// How mesh_isosurface() meets an error target delta (max_error). The guidance field and the
// octree are built for delta / error_target_margin and the triangles whose a-priori bound exceeds
// delta are refined (error_target_size()). With a minimum edge length lmin > 0 and `measured`
// (the default since session 10), the measured distance decides where the certified field is
// clamped, as a Delaunay mesher's facet distance does: the curvature of the octree's samples is
// capped at the one whose ideal size is the floor F = max(lmin, size_floor x sqrt(3) delta) (the
// certified curvature bounds of a noisy volume are several times its real curvature, e.g. 3-31x
// on skull_2.9.inr's voxels, and bumps lower than delta need no small edges whatever their
// curvature), and every triangle near a leaf whose ideal size is below F ("clamped", the
// a-priori accumulator's flag with min_size F) is measured: its sampled first-order distance d
// (sampled_triangle_distance()) is compared with delta, whatever its a-priori bound (whose model
// is not trusted there). If some triangle is above delta, the measured ones above
// refine_trigger x delta (a margin: meshing again moves other triangles above) get samples that
// shrink the field there by 0.9 sqrt((trigger - d_v) / (d - d_v)) (d_v the distance of its
// vertices), and the surface is meshed again. Without a minimum edge length the certified field
// can be met everywhere and the behaviour is that of session 9 (the same output).
struct Error_target_options {
  bool measured = true;
  double size_floor = 2.0;
  double refine_trigger = 0.5;
  int sample_steps = 4; // barycentric step 1 / sample_steps, plus the centroid
};

// The largest first-order distance |f - a| / |grad f| at the points of the barycentric grid of
// step 1 / steps of the triangle p (corners excluded: `vertex_distance` is theirs) and at its
// centroid (0 where the gradient vanishes: not finite)
template <class Surface>
double sampled_triangle_distance(const Surface& surface, const std::array<std::array<double, 3>, 3>& p,
                                 int steps, double vertex_distance) {
  typedef typename Surface::Point_3 Point_3;
  double worst = vertex_distance;
  auto probe = [&](double u, double v) {
    const double w = 1. - u - v;
    const double d = surface.distance_estimate(
        Point_3(w * p[0][0] + u * p[1][0] + v * p[2][0], w * p[0][1] + u * p[1][1] + v * p[2][1],
                w * p[0][2] + u * p[1][2] + v * p[2][2]));
    if (std::isfinite(d))
      worst = (std::max)(worst, d);
  };
  for (int i = 0; i <= steps; ++i)
    for (int j = 0; i + j <= steps; ++j)
      if (!(i == 0 && j == 0) && i != steps && j != steps)
        probe(double(i) / steps, double(j) / steps);
  probe(1. / 3., 1. / 3.);
  return worst;
}

// Reads the isosurface parameters and builds the surface (the caller times it).
template <class Field, class NamedParameters>
Isosurface_surface<Field> make_isosurface_surface(const Field& f, double isovalue,
                                                  const NamedParameters& np) {
  using CGAL::parameters::choose_parameter;
  using CGAL::parameters::get_parameter;
  const double rho = choose_parameter(get_parameter(np, internal_np::rho_v), 0.5);
  const double lmin = choose_parameter(get_parameter(np, internal_np::minimum_edge_length_v), 0.);
  const double lmax = choose_parameter(get_parameter(np, internal_np::maximum_edge_length_v),
                                       std::numeric_limits<double>::infinity());
  const bool inside = choose_parameter(get_parameter(np, internal_np::positive_inside_v), false);
  const int depth = choose_parameter(get_parameter(np, internal_np::subdivision_depth_v), 10);
  // the error target of the guidance field (mesh_surface() sets it): the leaves are certified
  // against the ideal sizes it gives
  const double max_error = choose_parameter(get_parameter(np, internal_np::max_error_v), 0.);
  return Isosurface_surface<Field>(f, isovalue, inside, rho, lmin, lmax, depth, max_error);
}

// The surface the meshing passes of mesh_isosurface() see: an Isosurface_surface plus the
// guidance samples the error-target passes add (written after the surface's own, as
// Isosurface_surface::add_curvature_sample() would), kept here so that a pass that fails can be
// replaced by the previous one (truncate_extra_samples()). Forwards the rest of the
// AdvancingFrontSurface concept.
template <class Surface>
class Isosurface_refinement_surface {
public:
  typedef typename Surface::Geom_traits Geom_traits;
  typedef typename Geom_traits::FT FT;
  typedef typename Geom_traits::Point_3 Point_3;
  typedef typename Geom_traits::Vector_3 Vector_3;

  explicit Isosurface_refinement_surface(const Surface& s) : s_(s) {}

  // the surface's samples (their curvature capped, see set_curvature_cap()), then the added ones
  template <class OutputIterator>
  OutputIterator curvature_samples(OutputIterator out) const {
    if (!(cap_above_ < std::numeric_limits<double>::infinity()))
      return write_extra(s_.curvature_samples(out));
    const double above = cap_above_, cap = cap_;
    OutputIterator it = out; // (copied, not assigned: the iterator may hold a lambda)
    s_.curvature_samples(
        boost::make_function_output_iterator([&it, above, cap](const std::pair<Point_3, FT>& e) {
          *it++ = CGAL::to_double(e.second) > above ? std::pair<Point_3, FT>(e.first, FT(cap)) : e;
        }));
    return write_extra(it);
  }
  // the sample (p, kappa), validated as Isosurface_surface::add_curvature_sample() does
  void add_curvature_sample(const Point_3& p, FT kappa) {
    const double k = CGAL::to_double(kappa);
    if (!(std::isfinite(CGAL::to_double(p.x())) && std::isfinite(CGAL::to_double(p.y())) &&
          std::isfinite(CGAL::to_double(p.z())) && k >= 0 && std::isfinite(k)))
      throw Meshing_error(Error_code::INVALID_INPUT,
                          "add_curvature_sample: the point and the curvature must be finite and "
                          "the curvature >= 0");
    extra_.emplace_back(p, k);
  }
  std::size_t number_of_extra_samples() const { return extra_.size(); }
  // the surface's own samples (not the added ones) of curvature above `above` get the curvature
  // `k` instead
  void set_curvature_cap(double above, double k) {
    cap_above_ = above;
    cap_ = k;
  }
  // removes the samples added after the first `n`
  void truncate_extra_samples(std::size_t n) {
    if (n < extra_.size())
      extra_.resize(n);
  }

  template <class OutputIterator>
  OutputIterator boundary_loops(OutputIterator out) const {
    return s_.boundary_loops(out);
  }
  template <class OutputIterator>
  OutputIterator seeds(OutputIterator out) const {
    return s_.seeds(out);
  }
  FT area() const { return s_.area(); }
  Vector_3 normal(const Point_3& p) const { return s_.normal(p); }
  FT max_curvature(const Point_3& p) const { return s_.max_curvature(p); }
  bool project(const Point_3& p, Point_3& q, Vector_3& n) const { return s_.project(p, q, n); }
  bool project_on_ring(const Point_3& p1, const Point_3& p2, FT d1, FT d2, const Point_3& t,
                       const Vector_3& n_hint, Point_3& q, Vector_3& n) const {
    return s_.project_on_ring(p1, p2, d1, d2, t, n_hint, q, n);
  }
  const Surface& base() const { return s_; }

private:
  template <class OutputIterator>
  OutputIterator write_extra(OutputIterator it) const {
    for (const auto& e : extra_)
      *it++ = std::pair<Point_3, FT>(e.first, FT(e.second));
    return it;
  }
  const Surface& s_;
  std::vector<std::pair<Point_3, double>> extra_;
  double cap_above_ = std::numeric_limits<double>::infinity(), cap_ = 0;
};

template <class Field>
void fill_isosurface_statistics(const Isosurface_surface<Field>& s, Isosurface_statistics& st) {
  st.cells = s.sampling_statistics().root_cells_crossed;
  st.octree_nodes = s.sampling_statistics().nodes;
  st.octree_leaves = s.sampling_statistics().leaves;
  st.uncertified_nodes = s.sampling_statistics().uncertified;
  st.boundary_loops = s.number_of_boundary_loops();
  st.seeds = s.number_of_seeds();
  st.time_sampling = s.time_sampling();
  st.time_boundaries = s.time_boundaries();
  st.time_seeds = s.time_seeds();
  st.time_curvature = st.time_sampling + st.time_boundaries + st.time_seeds;
}

} // namespace internal

/*!
\ingroup PkgAdvancingFrontMeshingRef
\brief meshes the level set \f$ \{f = a\} \f$ of the field `f` on its domain into `out`, with
`a` = `isovalue`.

The surface is an `Isosurface_surface` (certified guidance-field samples from an interval
octree, isotopic boundary curves on the faces of the domain, seeds on the closed components),
meshed by `mesh_surface()` and built by `Polygon_mesh_output`. `out` is cleared first.

\tparam Field a model of `IsosurfaceField` (e.g. `Implicit_function`, `Regular_grid_volume`)
\tparam TriangleMesh a model of `MutableFaceGraph` (e.g. `CGAL::Surface_mesh`)
\tparam NamedParameters a sequence of named parameters

\param f the field
\param isovalue the level
\param out the output mesh
\param np optional named parameters: all those of `mesh_surface()`, plus
\cgalNamedParamsBegin
  \cgalParamNBegin{positive_inside}
    \cgalParamDescription{whether \f$ \{f > a\} \f$ is the inside: the normals (and the
      orientation of the triangles) then point towards decreasing values}
    \cgalParamType{bool}
    \cgalParamDefault{false (\f$ \{f < a\} \f$ is the inside, the normal is along
      \f$ \nabla f \f$)}
  \cgalParamNEnd
  \cgalParamNBegin{subdivision_depth}
    \cgalParamDescription{the maximum depth of the certified octree in each root cell of the
      field (and of the boundary quadtrees); leaves that reach it uncertified are counted in
      `uncertified_nodes`}
    \cgalParamType{int in [0, 30]}
    \cgalParamDefault{10}
  \cgalParamNEnd
  \cgalParamNBegin{error_target_passes}
    \cgalParamDescription{with `max_error` set: how many times the surface may be meshed again
      with guidance samples added where triangles exceed `max_error` (see below); 0 meshes once.
      A pass whose fronts cannot be closed (`Error_code::MESHING_FAILED`) is replaced by the
      output of the pass before (meshed again with its samples) and the passes stop
      (`error_target_fell_back`).}
    \cgalParamType{int in [0, 20]}
    \cgalParamDefault{2}
  \cgalParamNEnd
  \cgalParamNBegin{certify_error_bound}
    \cgalParamDescription{whether to compute `certified_error_bound`, a proved upper bound of
      the distance from the output to the level set, and to run the one-sheet certificate of the
      a-priori bound on every triangle (`proved_faces`, `proved_error_bound`; see below); costs
      about as much as the meshing on a volume}
    \cgalParamType{bool}
    \cgalParamDefault{false}
  \cgalParamNEnd
\cgalNamedParamsEnd
`minimum_edge_length` and `maximum_edge_length` also bound the size of the octree leaves.

\returns the statistics of the run. `error_bound` is the largest per-triangle a-priori bound:
  for a triangle with longest edge \f$ e \f$, smallest enclosing circle of radius
  \f$ r \le e/\sqrt{3} \f$ and the largest certified curvature bound \f$ \kappa \f$ of the
  octree leaves near it, \f$ (1 - \sqrt{1 - r^2\kappa^2})/\kappa \f$ if \f$ r\kappa < 1 \f$
  (the text's \f$ (1 - \sqrt{1 - e^2\kappa^2/3})/\kappa \f$ for the equilateral triangle),
  else the covering radius \f$ e/\sqrt{3} \f$ (every point of the triangle is that close to a
  vertex, whatever the curvature; also used where no certified bound is known, see
  `covering_radius_faces`), plus the largest first-order distance of its vertices to the level
  set. With `max_error` set, the triangles whose bound exceeds it get new guidance samples
  (kept by `mesh_isosurface()` beside the surface) at their corners and centroid, of the size
  that brings the bound below `max_error` divided by the ratio of the triangle's longest edge to
  the guidance field at its centroid (the fronts' overshoot there; the field the pass was meshed
  with, handed back by the meshing), and the surface is meshed again, until no such triangle is left or
  `error_target_passes` passes are done: then every triangle that is not clamped
  (`clamped_faces`: near a leaf whose ideal size the minimum edge length clamps, or needing
  edges below it) has a bound at most `max_error` unless `faces_above_max_error` is
  larger than the clamped ones above it (`unclamped_error_bound` is the largest bound of the
  unclamped triangles). Eq. 4.14, \f$ e_{\max}\,\xi(\rho) \f$, is reported separately
  (`text_error_bound`) and does not cap `error_bound`: it is not a bound where the edges
  subtend more than \f$ \rho \f$ (e.g. where the minimum edge length clamps the field).
  With `max_error` and `minimum_edge_length` both set, the certified curvature does not decide
  where the field is clamped (the a-priori bound cannot be met there anyway): the sizes the
  octree's samples ask for are floored at \f$ F = \max(\mathrm{minimum\_edge\_length},
  2\sqrt{3}\,\mathrm{max\_error}) \f$, and every triangle near a leaf whose ideal size is below
  \f$ F \f$ (counted in `clamped_faces`) is measured instead, as a Delaunay mesher's facet
  distance does: its largest first-order distance \f$ |f - a| / |\nabla f| \f$ at the points
  of the barycentric grid of step 1/4 and at its centroid (`measured_error`, a measurement, not
  a bound); if a triangle exceeds `max_error`, the measured ones above 0.5 `max_error` get
  guidance samples that shrink the field there by \f$ 0.9\sqrt{(0.5\,\delta - d_v)/(d - d_v)} \f$
  (\f$ d \f$ the measured distance, \f$ d_v \f$ that of its vertices) and the surface is meshed
  again (same passes); `faces_above_max_error` then counts the measured triangles above it, and
  `error_bound` stays the a-priori bound (it may exceed `max_error` there).
  The per-triangle bound above is a bound under the model it comes from: it assumes that the
  level set near each triangle is one sheet joining its corners inside the leaves whose
  curvature bound it uses (two sheets or components closer than the triangle's size, e.g. two
  parallel planes with one triangle spanning them, break it), and the vertex distance it adds
  is the first-order estimate \f$ |f - a| / |\nabla f| \f$. With `certify_error_bound(true)`,
  the one-sheet certificate proves a bound per triangle where it holds (`proved_faces`,
  `proved_error_bound`; `unproved_error_bound` is the largest bound of the other triangles):
  with \f$ w \f$ the unit normal of the triangle and \f$ N \f$ its bounding box grown by a
  margin \f$ m \f$, interval enclosures of \f$ \nabla f \f$ give
  \f$ \nabla f \cdot w \ge D > 0 \f$ and a slope bound
  \f$ |\nabla f \times w| / (\nabla f \cdot w) \le T \f$ over \f$ N \f$; the level set over
  the triangle is then one graph along \f$ w \f$ (if, from a vertex, the slope and the
  curvature keep it inside \f$ N \f$), each vertex is within \f$ h_v = |f(v) - a| / D \f$ of
  it, its second derivatives are at most \f$ K = \kappa (1 + T^2)^{3/2} \f$, and the triangle
  is within \f$ \max h_v + K \rho^2 / 2 \f$ of the level set (\f$ \rho \ge r \f$ the radius of a
  ball enclosing the triangle, plus a rounding residual; \f$ \max h_v + e/\sqrt{3} \f$ where
  the bound above is the covering radius). With `max_error` set, the guidance field and the
  octree are built for `max_error / 2.5` (the fronts' edges exceed the field by up to about 1.6
  and the bound grows with the square of the edge), and each pass after the first reports its
  phases to the visitor again. With `certify_error_bound(true)`, `certified_error_bound` is a
  proved upper bound of the distance from every point of `out` to
  the level set (one-sided: mesh to surface), by interval arithmetic on the field (Taylor
  enclosures of \f$ f - a \f$ over pieces of the triangles and a lower bound of a directional
  derivative around them, see `Isosurface_statistics::certified_pieces`); the surface-to-mesh
  side is not bounded.
\throws Meshing_error with `Error_code::INVALID_PARAMETER` for parameters out of range,
  `Error_code::INVALID_INPUT` if there is no surface at `isovalue` or the field is invalid,
  `Error_code::MESHING_FAILED` if the triangulation of the first pass could not be completed
  (a refinement pass that fails is replaced by the pass before it, see `error_target_passes`).
*/
template <class Field, class TriangleMesh,
          class NamedParameters = CGAL::parameters::Default_named_parameters>
Isosurface_statistics
mesh_isosurface(const Field& f, double isovalue, TriangleMesh& out,
                const NamedParameters& np = CGAL::parameters::default_values());

namespace internal {

// mesh_isosurface() with the error-target strategy `eto` (Error_target_options)
template <class Field, class TriangleMesh, class NamedParameters>
Isosurface_statistics mesh_isosurface_impl(const Field& f, double isovalue, TriangleMesh& out,
                                           const NamedParameters& np,
                                           const Error_target_options& eto) {
  using CGAL::parameters::choose_parameter;
  using CGAL::parameters::get_parameter;
  typedef typename Field::Geom_traits K;
  typedef typename K::FT FT;
  typedef typename K::Point_3 Point_3;

  // validate the parameters before the (long) surface set-up
  const double rho = choose_parameter(get_parameter(np, internal_np::rho_v), 0.5);
  const double eta = choose_parameter(get_parameter(np, internal_np::eta_v), 1.2);
  internal::check_parameters(
      rho, eta, choose_parameter(get_parameter(np, internal_np::minimum_edge_length_v), 0.),
      choose_parameter(get_parameter(np, internal_np::maximum_edge_length_v),
                       std::numeric_limits<double>::infinity()),
      choose_parameter(get_parameter(np, internal_np::boundary_fit_size_v), 3));

  auto user_visitor =
      choose_parameter(get_parameter(np, internal_np::visitor_v), Default_visitor());
  internal::Visitor_ref<std::remove_reference_t<decltype(internal::unwrap(user_visitor))>> visitor{
      internal::unwrap(user_visitor)};
  // the user's error target, and the one the guidance field and the octree are built for
  const double max_error = choose_parameter(get_parameter(np, internal_np::max_error_v), 0.);
  if (!(max_error >= 0 && max_error < std::numeric_limits<double>::infinity()))
    throw Meshing_error(Error_code::INVALID_PARAMETER, "max_error must be finite and >= 0");
  const bool measured = max_error > 0 && eto.measured;
  const double field_error = internal::field_max_error(max_error);
  const auto np_field = parameters::max_error(field_error, np);

  visitor.start_phase(Phase::CURVATURE);
  Isosurface_surface<Field> surface = internal::make_isosurface_surface(f, isovalue, np_field);
  Isosurface_statistics stats;
  internal::fill_isosurface_statistics(surface, stats);
  visitor.end_phase(Phase::CURVATURE, stats.time_curvature);

  const double lmin = choose_parameter(get_parameter(np, internal_np::minimum_edge_length_v), 0.);
  // validated even without max_error (where it has no effect)
  const int passes_parameter = internal::error_target_passes_parameter(np);
  const int max_passes = max_error > 0 ? passes_parameter : 0;
  const bool certify =
      choose_parameter(get_parameter(np, internal_np::certify_error_bound_v), false);
  const double size_factor = 2. * std::sin(rho / 2.);
  double earlier_passes = 0; // seconds of the passes whose output was refined (or failed)
  // the surface with the samples of the error-target passes; a pass that fails (fronts that
  // cannot be closed) is replaced by the output of the pass before, as in remesh()
  internal::Isosurface_refinement_surface<Isosurface_surface<Field>> refined(surface);
  // the floor of the sizes the certified curvature may ask for, where the measured distance
  // decides instead (Error_target_options)
  // (only with a minimum edge length: without, the certified field can be met everywhere and the
  // a-priori bound decides alone, as before session 10)
  const double size_floor =
      measured && lmin > 0 ? (std::max)(lmin, eto.size_floor * std::sqrt(3.) * max_error) : 0.;
  if (size_floor > 0) {
    const double k = internal::curvature_of_size(size_floor, size_factor, field_error);
    refined.set_curvature_cap(k, k);
  }
  std::size_t kept_samples = 0; // extra samples of the last pass that succeeded
  bool fell_back = false;
  auto point = [](const std::array<double, 3>& c) {
    return Point_3(FT(c[0]), FT(c[1]), FT(c[2]));
  };
  // four samples of ideal size L at the corners and the centroid of p
  auto add_samples = [&](const std::array<std::array<double, 3>, 3>& p, double L) {
    const double k = internal::curvature_of_size(L, size_factor, field_error);
    for (int i = 0; i < 4; ++i) {
      std::array<double, 3> c;
      for (int a = 0; a < 3; ++a)
        c[a] = i < 3 ? p[i][a] : (p[0][a] + p[1][a] + p[2][a]) / 3.;
      refined.add_curvature_sample(point(c), FT(k));
    }
  };
  auto centroid = [](const std::array<std::array<double, 3>, 3>& p) {
    std::array<double, 3> c;
    for (int a = 0; a < 3; ++a)
      c[a] = (p[0][a] + p[1][a] + p[2][a]) / 3.;
    return c;
  };
  for (int pass = 0;; ++pass) {
    const auto t0 = std::chrono::steady_clock::now();
    clear(out);
    Polygon_mesh_output<TriangleMesh> output(out);
    const bool refine = pass < max_passes && !fell_back;
    // the guidance field of this pass, as mesh_surface() built it, for the triangulator's
    // overshoot at each triangle above the target
    std::unique_ptr<Guidance_field<K>> gf;
    Meshing_statistics ms;
    try {
      ms = internal::mesh_surface_keeping_field(refined, output, np_field,
                                                (refine || size_floor > 0) ? &gf : nullptr);
    } catch (const Meshing_error& e) {
      // mesh again with the samples of the pass before (deterministic: the same output) and stop
      if (pass == 0 || fell_back || e.code() != Error_code::MESHING_FAILED)
        throw;
      fell_back = true;
      refined.truncate_extra_samples(kept_samples);
      earlier_passes += seconds_since(t0);
      continue;
    }
    kept_samples = refined.number_of_extra_samples();
    static_cast<Meshing_statistics&>(stats) = ms;
    internal::finish_statistics<K>(stats, out, rho);
    const double text_bound = stats.error_bound; // e_max xi(rho) (finish_statistics())
    stats.error_target_passes = std::size_t(pass);
    stats.error_target_fell_back = fell_back;
    // the a-priori bound per triangle, with the certified curvature bounds of the octree where
    // the minimum edge length clamps the field (see internal/Isosurface_error_bound.h); with an
    // error target, triangles above it that the field can shrink get new guidance samples
    // (their vertices and centroid, at the size error_target_size()), the clamped ones are
    // measured (Error_target_options), and the surface is meshed again, up to
    // `error_target_passes` times
    std::size_t above = 0, refined_faces = 0, refinable_above = 0;
    double measured_max = 0;
    // the measured triangles above refine_trigger x max_error (refined if some triangle is above
    // max_error)
    struct Candidate {
      std::array<std::array<double, 3>, 3> p;
      double d, dv;
    };
    std::vector<Candidate> candidates;
    const double trigger = eto.refine_trigger * max_error;
    const internal::Isosurface_a_priori_bound ap = internal::isosurface_a_priori_error_bound(
        surface, out, rho, (std::max)(lmin, size_floor), field_error, certify,
        [&](const auto&, internal::Isosurface_triangle_bound& t,
            const std::array<std::array<double, 3>, 3>& p) {
          if (t.clamped && size_floor > 0) {
            // decided by the measured distance, whatever the a-priori bound (its model, one
            // sheet of bounded curvature below the triangle, is not trusted near a clamped
            // leaf); not refinable where the field is at the minimum edge length already or
            // the vertices' distance exceeds max_error / 2 (a refinement does not lower it)
            const double dv = t.offset;
            const double d = internal::sampled_triangle_distance(surface, p, eto.sample_steps, dv);
            measured_max = (std::max)(measured_max, d);
            if (!(d > trigger))
              return;
            const double g = CGAL::to_double((*gf)(point(centroid(p))));
            const bool refinable = dv <= max_error / 2 && g > lmin * (1 + 1e-9);
            if (refinable)
              candidates.push_back(Candidate{p, d, dv});
            if (d > max_error) {
              ++above;
              if (refinable)
                ++refinable_above;
            }
            return;
          }
          if (!(max_error > 0 && t.bound > max_error))
            return;
          ++above;
          if (t.clamped)
            return;
          const double g = gf ? CGAL::to_double((*gf)(point(centroid(p)))) : 0.;
          const double L = internal::error_target_size(t, max_error, g);
          // not refinable: the minimum edge length clamps it, or its vertex part exceeds
          // max_error / 2 (error_target_size() is then 0: refining does not lower that part)
          if (!(L >= lmin) || !(L > 0)) {
            t.clamped = true;
            return;
          }
          if (!refine || !std::isfinite(L))
            return;
          ++refinable_above;
          ++refined_faces;
          add_samples(p, L);
        });
    if (refine && refinable_above > 0)
      for (const Candidate& c : candidates) {
        // the field there shrunk by the square root of the excess of the sampled part over the
        // trigger, with a margin of 0.9, as the ideal size of a sample (its field is L / eta)
        const double g = CGAL::to_double((*gf)(point(centroid(c.p))));
        const double L = 0.9 * eta * g * std::sqrt((std::max)(0., trigger - c.dv) / (c.d - c.dv));
        if (L > 0) {
          ++refined_faces;
          add_samples(c.p, L);
        }
      }
    stats.measured_error = measured_max;
    stats.error_bound = ap.bound;
    stats.clamped_faces = ap.clamped_faces;
    stats.covering_radius_faces = ap.covering_radius_faces;
    stats.unclamped_error_bound = ap.unclamped_bound;
    stats.proved_faces = ap.proved_faces;
    stats.proved_error_bound = ap.proved_bound;
    stats.unproved_error_bound = certify ? ap.unproved_bound : 0.;
    stats.text_error_bound = text_bound;
    stats.faces_above_max_error = above;
    if (refined_faces == 0)
      break;
    earlier_passes += seconds_since(t0);
  }
  internal::fill_isosurface_statistics(surface, stats);
  stats.time_error_target = earlier_passes;
  stats.time_total += stats.time_curvature + earlier_passes;

  if (certify) {
    const auto t0 = std::chrono::steady_clock::now();
    const internal::Isosurface_certified_distance cd =
        internal::certified_isosurface_distance(f, isovalue, out);
    stats.certified_error_bound = cd.bound;
    stats.certified_pieces = cd.pieces;
    stats.time_certification = seconds_since(t0);
    stats.time_total += stats.time_certification;
  }
  return stats;
}

} // namespace internal

template <class Field, class TriangleMesh, class NamedParameters>
Isosurface_statistics mesh_isosurface(const Field& f, double isovalue, TriangleMesh& out,
                                      const NamedParameters& np) {
  return internal::mesh_isosurface_impl(f, isovalue, out, np, internal::Error_target_options());
}

} // namespace Advancing_front_meshing
} // namespace CGAL

#endif // CGAL_ADVANCING_FRONT_MESHING_MESH_ISOSURFACE_H
