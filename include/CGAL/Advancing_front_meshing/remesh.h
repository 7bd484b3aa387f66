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
#include <CGAL/Polygon_mesh_processing/self_intersections.h>
#include <CGAL/boost/graph/helpers.h>

#include <boost/iterator/function_output_iterator.hpp>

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

  // the vertex samples of the base (their sizes scaled by set_scale()), then the extra ones
  template <class OutputIterator>
  OutputIterator curvature_samples(OutputIterator out) const {
    if (scale_.empty()) {
      OutputIterator it = Base::curvature_samples(out); // (not assignable: a lambda's)
      for (const auto& s : extra_)
        *it++ = std::pair<Point_3, FT>(s.first, FT(s.second));
      return it;
    }
    std::size_t i = 0;
    Base::curvature_samples(boost::make_function_output_iterator(
        [&](const std::pair<Point_3, FT>& s) {
          const double k = CGAL::to_double(s.second);
          const double c = i < scale_.size() ? scale_[i] : 1.;
          ++i;
          *out++ = std::pair<Point_3, FT>(s.first, c == 1. || !(k > 0) ? s.second
                                                                        : FT(scaled(k, c)));
        }));
    for (const auto& s : extra_)
      *out++ = std::pair<Point_3, FT>(s.first, FT(s.second));
    return out;
  }

  // calls f(i, point, curvature) for the i-th vertex sample of the base (unscaled)
  template <class F>
  void base_samples(F&& f) const {
    std::size_t i = 0;
    Base::curvature_samples(boost::make_function_output_iterator(
        [&](const std::pair<Point_3, FT>& s) {
          f(i, s.first, CGAL::to_double(s.second));
          ++i;
        }));
  }

  // adds a sample at `p` of ideal size `L` > 0: the curvature k with
  // min(2 sin(rho/2) / k, l_delta(k)) = L, both terms decreasing in k: the smaller inverse
  void add_size_sample(const Point_3& p, double L) { extra_.emplace_back(p, curvature_of(L)); }
  // the ideal size of the i-th base sample is multiplied by `c` >= 1 (but kept within
  // sqrt(3) / kappa, the size of rho = 2pi/3)
  void set_scale(std::size_t i, double c) {
    if (scale_.size() <= i)
      scale_.resize(i + 1, 1.);
    scale_[i] = c;
  }
  double scale(std::size_t i) const { return i < scale_.size() ? scale_[i] : 1.; }

private:
  // the size of the field for curvature k (Guidance_field::ideal_size_d() before the clamps)
  double size_of(double k) const {
    const double d = delta_;
    double l = size_factor_ / k;
    if (d > 0) {
      const double dk = (std::min)(1., d * k);
      l = (std::min)(l, std::sqrt(3. * d * (2. - dk) / k));
    }
    return l;
  }
  double curvature_of(double L) const {
    const double d = delta_, L2 = L * L;
    if (!(d > 0))
      return size_factor_ / L;
    const double k_delta = L2 >= 3. * d * d ? 6. * d / (L2 + 3. * d * d) : 3. * d / L2;
    return (std::min)(size_factor_ / L, k_delta);
  }
  double scaled(double k, double c) const {
    const double L = (std::min)(c * size_of(k), max_size_factor_ / k);
    return L > size_of(k) ? curvature_of(L) : k;
  }

  std::vector<double> scale_;
  double max_size_factor_ = std::sqrt(3.); // 2 sin(rho / 2) for rho = 2pi/3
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
///       after a pass, sizing by its measured deviation both ways (sampled two-sided
///       deviation: 10 points of every output triangle projected onto the input, and every
///       input vertex to its nearest output triangle). A triangle deviating by more than
///       0.95 `max_error` gets guidance samples at its corners and centroid that shrink the
///       edges there by \f$0.9\sqrt{0.95\,\delta/d}\f$ (\f$d\f$ its deviation, relative to its
///       shortest edge), an input vertex that far also one at itself; after the first pass, the
///       ideal size at every input vertex is also grown by
///       \f$\min(1.5, \sqrt{0.7\,\delta/D})\f$ where the triangles around it deviate by at most
///       \f$D < 0.7\,\delta\f$ (at most 3 times in all, and not beyond the size of
///       \f$\rho = 2\pi/3\f$). After every pass, when at most 0.75% of the triangles exceed
///       0.95 `max_error` (a thin tail), the input point farthest from each of them is inserted
///       into the output (in the triangle or on its nearest edge, or a corner moved there),
///       followed by edge flips and a relaxation of the new vertex; a round of insertions that
///       lowers the smallest angle below min(15 degrees, the output's) or the deviation by less
///       than 2% is undone. The result is the pass with the fewest faces among those within
///       `max_error` (sampled), else the one with the smallest deviation. 0 meshes once (the
///       behaviour before session 9); the passes stop when no triangle exceeds the target or
///       a pass meets it after the growth, and a pass whose fronts cannot be closed is
///       replaced by the best pass before it.}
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

  Meshing_statistics stats;
  double earlier_passes = 0; // seconds of the passes whose output was not kept
  // Two-way a-posteriori sizing (session 10). After the first pass, the ideal size of every
  // input vertex is scaled by min(1.5, sqrt(0.7 max_error / D)) (at least 1, at most 3 in all,
  // and within the size of rho = 2pi/3), D the largest sampled deviation of the output
  // triangles around it: the bulk of a first pass sits at about max_error / eta^2 (edges at
  // the samples are l / eta), so it grows towards 0.7 max_error, while the triangles above
  // 0.95 max_error get the shrinking samples as before.
  const double grow_target = 0.7, grow_cap = 1.5, grow_max = 3.0;
  const int grow_passes = 1;
  // The tail repair: up to 4 rounds of insertions (insert_at_deviations()) while the sampled
  // deviation exceeds 0.95 max_error at no more than 0.75% of the triangles (a thin tail:
  // fills and closings longer than the field, tips; not a crease missed along its length).
  const int repair_rounds = 4;
  const double repair_target = refine_target, repair_fraction = 0.0075;
  // the best output so far (with max_error): the fewest faces among the passes whose sampled
  // deviation is within max_error, else the smallest deviation
  TriangleMesh best;
  Meshing_statistics best_stats;
  bool have_best = false, best_valid = false, best_is_out = false;
  double best_deviation = 0;
  for (int pass = 0;; ++pass) {
    const auto t1 = std::chrono::steady_clock::now();
    clear(out);
    Polygon_mesh_output<TriangleMesh> output(out);
    try {
      stats = mesh_surface(surface, output, np);
    } catch (const Meshing_error& e) {
      // a refinement pass that fails (fronts that cannot be closed) must not lose the output
      // of the passes before: the best of them is returned
      if (pass == 0 || e.code() != Error_code::MESHING_FAILED)
        throw;
      earlier_passes += internal::seconds_since(t1);
      best_is_out = false;
      break;
    }
    if (max_passes == 0)
      break;
    // a posteriori: the sampled two-sided deviation of each output triangle from the input
    // (internal/Triangle_mesh_error_bound.h); where it exceeds max_error, samples at the
    // triangle's corners and centroid ask for edges shrunk by sqrt(max_error / deviation)
    // (times 0.9, and eta for the field's l / eta at a sample), and the input is meshed again
    const bool last = pass >= max_passes;
    std::size_t grown = 0;
    internal::Output_deviation<K, decltype(surface), TriangleMesh> deviation(surface, out);
    std::size_t above0 = 0;
    if (!last) {
      above0 = internal::shrink_where_deviating(
          deviation, refine_target * max_error, eta,
          [&surface](const typename K::Point_3& p, double L) { surface.add_size_sample(p, L); });
      if (pass < grow_passes)
        deviation.for_each_local_deviation([&](std::size_t i, double D) {
          const double f = D > 0 ? (std::min)(grow_cap, std::sqrt(grow_target * max_error / D))
                                 : grow_cap;
          const double c0 = surface.scale(i);
          const double c = (std::min)(grow_max, (std::max)(1., c0 * f));
          if (c != c0) {
            surface.set_scale(i, c);
            if (c > c0 * 1.02)
              ++grown;
          }
        });
    }
    std::vector<typename boost::graph_traits<TriangleMesh>::face_descriptor> changed;
    // the tail repair, for a thin tail only (not a crease or ridge the output misses along
    // its length, fandisk): the farthest input point of each triangle above the target is
    // inserted; a round that leaves a smaller angle than min(15 degrees, the output's
    // smallest) among the triangles it changed is undone and ends the repair
    const std::size_t n_above = deviation.above(repair_target * max_error).size();
    // (the repair's local tests do not see the rest of the output: a round that makes the
    // output self-intersect is undone, and an output that already does is not repaired)
    if (n_above > 0 && double(n_above) <= repair_fraction * double(num_faces(out)) &&
        !Polygon_mesh_processing::does_self_intersect(out)) {
      const double angle_floor =
          (std::min)(15., internal::smallest_angle_deg<K>(out, faces(out)));
      TriangleMesh backup;
      for (int r = 0; r < repair_rounds && deviation.max_deviation() > repair_target * max_error;
           ++r) {
        backup = out;
        deviation.save();
        const std::size_t n = internal::insert_at_deviations<K>(
            out, deviation.above(repair_target * max_error),
            [&surface](const typename K::Point_3& p, typename K::Point_3& q,
                       typename K::Vector_3& n) { return surface.project(p, q, n); },
            changed);
        if (n == 0)
          break;
        const double before = deviation.max_deviation();
        bool undo = internal::smallest_angle_deg<K>(out, changed) < angle_floor ||
                    Polygon_mesh_processing::does_self_intersect(out);
        if (!undo) {
          deviation.update(changed);
          undo = !(deviation.max_deviation() < 0.98 * before); // (no gain: not worth its faces)
        }
        if (undo) {
          out = backup;
          deviation.restore();
          break;
        }
      }
    }
    const double max_deviation = deviation.max_deviation();
    const bool valid = max_deviation <= max_error;
    const std::size_t faces_now = num_faces(out);
    const bool better =
        !have_best || (valid != best_valid ? valid
                                           : valid ? faces_now < num_faces(best)
                                                   : max_deviation < best_deviation);
    if (better) {
      stats.time_total = 0; // (the times of all passes are added below)
      best_stats = stats;
      best_valid = valid;
      best_deviation = max_deviation;
      have_best = true;
      best_is_out = true;
    }
    earlier_passes += internal::seconds_since(t1);
    // stop when nothing is left to shrink or grow, or when this pass meets max_error and will
    // not be grown further
    if (last || (above0 == 0 && grown == 0) || (valid && grown == 0))
      break;
    if (best_is_out) {
      best = out; // kept: the passes after this one may be worse
      best_is_out = false;
    }
  }
  if (have_best) {
    if (!best_is_out)
      out = best;
    stats = best_stats;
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
