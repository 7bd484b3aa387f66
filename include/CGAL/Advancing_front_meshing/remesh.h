// Copyright (c) 2026 The Advancing_front_meshing project.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s): The Advancing_front_meshing team

#ifndef CGAL_ADVANCING_FRONT_MESHING_REMESH_H
#define CGAL_ADVANCING_FRONT_MESHING_REMESH_H

#include <CGAL/Advancing_front_meshing/Polygon_mesh_output.h>
#include <CGAL/Advancing_front_meshing/Triangle_mesh_surface.h>
#include <CGAL/Advancing_front_meshing/internal/Triangle_mesh_error_bound.h>
#include <CGAL/Advancing_front_meshing/mesh_surface.h>

#include <CGAL/Named_function_parameters.h>
#include <CGAL/boost/graph/helpers.h>

#include <chrono>
#include <cmath>

namespace CGAL {
namespace Advancing_front_meshing {

/// \ingroup PkgAdvancingFrontMeshingRef
/// \brief remeshes the triangle mesh `in` into `out` with the guidance-field advancing front.
///
/// `in` is read through `Triangle_mesh_surface` (jet-fitted curvature on the
/// `curvature_ring_size`-ring, exact ring/mesh intersection projection); the result is built by
/// `Polygon_mesh_output`. `out` is cleared first and must not be `in`.
///
/// \tparam TriangleMesh a model of `FaceListGraph` and `MutableFaceGraph` (e.g.
///   `CGAL::Surface_mesh`, `CGAL::Polyhedron_3`)
/// \tparam NamedParameters a sequence of named parameters
///
/// \param in the input triangle mesh (manifold, possibly with boundaries)
/// \param out the output mesh
/// \param np optional named parameters: all those of `mesh_surface()`, plus
/// \cgalNamedParamsBegin
///   \cgalParamNBegin{curvature_ring_size}
///     \cgalParamDescription{size k of the k-ring used to fit the curvature jets}
///     \cgalParamType{int >= 1}
///     \cgalParamDefault{3}
///   \cgalParamNEnd
///   \cgalParamNBegin{vertex_point_map}
///     \cgalParamDescription{a property map associating points to the vertices of `in`}
///     \cgalParamType{a model of `ReadablePropertyMap`}
///     \cgalParamDefault{`boost::get(CGAL::vertex_point, in)`}
///   \cgalParamNEnd
///   \cgalParamNBegin{geom_traits}
///     \cgalParamDescription{an instance of a geometric traits class}
///     \cgalParamType{a model of `Kernel`}
///     \cgalParamDefault{the kernel of the vertex point map's value type}
///   \cgalParamNEnd
///   \cgalParamNBegin{certify_error_bound}
///     \cgalParamDescription{if `true`, also computes `certified_error_bound`: a proved bound of
///       the two-sided Hausdorff distance between `in` and `out` (adds about 4-18% to the run
///       time on CGAL's demo meshes)}
///     \cgalParamType{bool}
///     \cgalParamDefault{false}
///   \cgalParamNEnd
/// \cgalNamedParamsEnd
///
/// \returns the statistics of the run; `error_bound` is e_max * xi(rho) with e_max the
///   longest edge built by the fronts or of `out` (eq. 4.13-4.14). With a `max_error`, it is
///   the smaller of that and the largest per-triangle bound
///   \f$ (1 - \sqrt{1 - e_T^2\kappa_T^2/3})/\kappa_T \f$ (eq. 4.14 with the angle
///   \f$ 2\arcsin(e_T\kappa_T/2) \f$ that the triangle's longest edge \f$ e_T \f$ subtends,
///   \f$ \kappa_T \f$ the largest curvature estimate at its corners and centroid; capped at
///   \f$ e_T\,\xi(2\pi/3) \f$ when \f$ e_T\kappa_T > \sqrt 3 \f$), which the absolute-error
///   sizing makes much tighter: the same a-priori argument, applied per triangle.
///   That argument assumes that the curvature estimate bounds the curvature at the scale of
///   the output edges; a piecewise-linear input can vary below that scale (creases, tips and
///   ridges thinner than the jet-fitting ring, jagged borders, coarse polyhedra), and there
///   the distance exceeds `error_bound` (on CGAL's demo meshes at rho 0.5 / 1.0: armadillo
///   0.39% of the diagonal against 0.21% at rho 0.5, eight, elephant-with-holes and fandisk at
///   both). With `certify_error_bound(true)`, `certified_error_bound` is `error_bound` when
///   the distance is proved to be below it both ways (upper bounds over each triangle from the
///   nearest triangles of its corners, by convexity and the Lipschitz property of the
///   distance, splitting the triangle where they are not enough), and otherwise a proved
///   bound at most 1% above the largest distance found.
/// \throws Meshing_error on invalid input or parameters, or if meshing fails.
template <class TriangleMesh, class NamedParameters = CGAL::parameters::Default_named_parameters>
Meshing_statistics remesh(const TriangleMesh& in, TriangleMesh& out,
                          const NamedParameters& np = CGAL::parameters::default_values()) {
  typedef Triangle_mesh_surface<TriangleMesh> Surface;
  typedef typename Surface::Geom_traits K;
  if (static_cast<const void*>(&in) == static_cast<const void*>(&out))
    throw Meshing_error(Error_code::INVALID_PARAMETER, "remesh: the output must not be the input");
  const double rho = CGAL::parameters::choose_parameter(
      CGAL::parameters::get_parameter(np, internal_np::rho_v), 0.5);
  const double eta = CGAL::parameters::choose_parameter(
      CGAL::parameters::get_parameter(np, internal_np::eta_v), 1.2);
  // validate the parameters before the (long) surface set-up
  internal::check_parameters(
      rho, eta,
      CGAL::parameters::choose_parameter(
          CGAL::parameters::get_parameter(np, internal_np::minimum_edge_length_v), 0.),
      CGAL::parameters::choose_parameter(
          CGAL::parameters::get_parameter(np, internal_np::maximum_edge_length_v),
          std::numeric_limits<double>::infinity()),
      CGAL::parameters::choose_parameter(
          CGAL::parameters::get_parameter(np, internal_np::boundary_fit_size_v), 3));

  auto user_visitor = CGAL::parameters::choose_parameter(
      CGAL::parameters::get_parameter(np, internal_np::visitor_v), Default_visitor());
  internal::Visitor_ref<std::remove_reference_t<decltype(internal::unwrap(user_visitor))>> visitor{
      internal::unwrap(user_visitor)};
  visitor.start_phase(Phase::CURVATURE);
  const auto t0 = std::chrono::steady_clock::now();
  Surface surface(in, np);
  const double t_curv = internal::seconds_since(t0);
  visitor.end_phase(Phase::CURVATURE, t_curv);

  clear(out);
  Polygon_mesh_output<TriangleMesh> output(out);
  Meshing_statistics stats = mesh_surface(surface, output, np);
  stats.time_curvature = t_curv;
  stats.time_total += t_curv;

  internal::finish_statistics<K>(stats, out, rho);
  internal::tighten_error_bound(stats, surface, out,
                                CGAL::parameters::choose_parameter(
                                    CGAL::parameters::get_parameter(np, internal_np::max_error_v), 0.));
  if (CGAL::parameters::choose_parameter(
          CGAL::parameters::get_parameter(np, internal_np::certify_error_bound_v), false)) {
    const auto t1 = std::chrono::steady_clock::now();
    const auto vpm = CGAL::parameters::choose_parameter(
        CGAL::parameters::get_parameter(np, CGAL::internal_np::vertex_point),
        get_const_property_map(CGAL::vertex_point, in));
    stats.certified_error_bound =
        internal::error_bound_for_mesh_input<K>(in, vpm, out, stats.error_bound);
    stats.time_total += internal::seconds_since(t1);
  }
  return stats;
}

} // namespace Advancing_front_meshing
} // namespace CGAL

#endif
