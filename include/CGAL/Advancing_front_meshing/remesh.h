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

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <string>
#include <utility>
#include <vector>

namespace CGAL {
namespace Advancing_front_meshing {
namespace internal {

// `Triangle_mesh_surface` with extra guidance samples: the refinement passes of `remesh()`
// with `max_error` add samples where the previous output deviated from the input by more than
// `max_error`. `mesh_surface()` reads the samples as (point, curvature) pairs, so an extra
// sample of ideal size L reports the curvature whose ideal size (eq. 4.1 and the error length
// of `Guidance_field::set_max_error()`) is L.
template <class Base>
class Refined_triangle_mesh_surface : public Base {
public:
  typedef typename Base::FT FT;
  typedef typename Base::Point_3 Point_3;

  template <class TriangleMesh, class NamedParameters>
  Refined_triangle_mesh_surface(const TriangleMesh& tm, const NamedParameters& np, double rho,
                                double max_error)
      : Base(tm, np), size_factor_(2. * std::sin(rho / 2.)), delta_(max_error) {}

  // the vertex samples of the base, then the extra ones
  template <class OutputIterator>
  OutputIterator curvature_samples(OutputIterator out) const {
    OutputIterator it = Base::curvature_samples(out); // (not assignable: a lambda's)
    for (const auto& s : extra_)
      *it++ = std::pair<Point_3, FT>(s.first, FT(s.second));
    return it;
  }

  // adds a sample at `p` of ideal size `L` > 0: the curvature k with
  // min(2 sin(rho/2) / k, l_delta(k)) = L, both terms decreasing in k: the smaller inverse
  void add_size_sample(const Point_3& p, double L) {
    const double d = delta_, L2 = L * L;
    const double k_delta = L2 >= 3. * d * d ? 6. * d / (L2 + 3. * d * d) : 3. * d / L2;
    extra_.emplace_back(p, (std::min)(size_factor_ / L, k_delta));
  }
  std::size_t number_of_extra_samples() const { return extra_.size(); }
  // removes the extra samples added after the first `n`
  void truncate_extra_samples(std::size_t n) {
    if (n < extra_.size())
      extra_.resize(n);
  }

private:
  double size_factor_, delta_;
  std::vector<std::pair<Point_3, double>> extra_;
};

} // namespace internal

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
///   \cgalParamNBegin{error_target_passes}
///     \cgalParamDescription{with `max_error` set: how many times the input may be meshed again
///       after a pass whose output deviates from it by more than 0.95 `max_error` somewhere
///       (sampled two-sided deviation: 10 points of every output triangle projected onto the
///       input, and every input vertex to its nearest output triangle); each such triangle gets
///       guidance samples at its corners and centroid that shrink the edges there by
///       \f$0.9\sqrt{0.95\,\delta/d}\f$ (\f$d\f$ its deviation, relative to its shortest edge), an
///       input vertex that far also one at itself. 0 meshes once (the behaviour before session
///       9); the passes stop early when no triangle exceeds the target, and a pass whose fronts
///       cannot be closed is replaced by the output of the pass before.}
///     \cgalParamType{int in [0, 20]}
///     \cgalParamDefault{2}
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
/// \returns the statistics of the (last) run, its `time_total` including the earlier passes
///   and the curvature set-up; `error_bound` is e_max * xi(rho) with e_max the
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
  const double max_error = CGAL::parameters::choose_parameter(
      CGAL::parameters::get_parameter(np, internal_np::max_error_v), 0.);
  if (!(max_error >= 0 && max_error < std::numeric_limits<double>::infinity()))
    throw Meshing_error(Error_code::INVALID_PARAMETER, "max_error must be finite and >= 0");
  const int passes_parameter = internal::error_target_passes_parameter(np);
  const int max_passes = max_error > 0 ? passes_parameter : 0;
  // the refinement passes shrink the field where a triangle deviates by more than
  // refine_target x max_error (the sampled deviation, a lower estimate of the distance)
  const double refine_target = 0.95;
  internal::Refined_triangle_mesh_surface<Surface> surface(in, np, rho, max_error);
  const double t_curv = internal::seconds_since(t0);
  visitor.end_phase(Phase::CURVATURE, t_curv);

  const auto vpm_in = CGAL::parameters::choose_parameter(
      CGAL::parameters::get_parameter(np, CGAL::internal_np::vertex_point),
      get_const_property_map(CGAL::vertex_point, in));
  Meshing_statistics stats;
  double earlier_passes = 0; // seconds of the passes whose output was refined
  std::size_t kept_samples = 0; // extra samples of the last pass that succeeded
  bool fell_back = false;
  for (int pass = 0;; ++pass) {
    const auto t1 = std::chrono::steady_clock::now();
    clear(out);
    Polygon_mesh_output<TriangleMesh> output(out);
    std::chrono::steady_clock::time_point t2;
    try {
      stats = mesh_surface(surface, output, np);
      t2 = std::chrono::steady_clock::now();
    } catch (const Meshing_error& e) {
      // a refinement pass that fails (fronts that cannot be closed) must not lose the output
      // of the pass before: mesh again with that pass's samples (deterministic) and stop
      if (pass == 0 || fell_back || e.code() != Error_code::MESHING_FAILED)
        throw;
      fell_back = true;
      surface.truncate_extra_samples(kept_samples);
      earlier_passes += internal::seconds_since(t1);
      pass = max_passes - 1;
      continue;
    }
    if (pass >= max_passes || fell_back)
      break;
    kept_samples = surface.number_of_extra_samples();
    // a posteriori: the sampled two-sided deviation of each output triangle from the input
    // (internal/Triangle_mesh_error_bound.h); where it exceeds max_error, samples at the
    // triangle's corners and centroid ask for edges shrunk by sqrt(max_error / deviation)
    // (times 0.9, and eta for the field's l / eta at a sample), and the input is meshed again
    const std::size_t added = internal::refine_where_deviating<K>(
        surface, in, vpm_in, out, refine_target * max_error, eta,
        [&surface](const typename K::Point_3& p, double L) { surface.add_size_sample(p, L); });
    if (added == 0) {
      // this pass's output is kept: its meshing time is in stats.time_total already, only the
      // deviation check is added
      earlier_passes += internal::seconds_since(t2);
      break;
    }
    earlier_passes += internal::seconds_since(t1);
  }
  stats.time_curvature = t_curv;
  stats.time_total += t_curv + earlier_passes;

  internal::finish_statistics<K>(stats, out, rho);
  internal::tighten_error_bound(stats, surface, out, max_error);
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
