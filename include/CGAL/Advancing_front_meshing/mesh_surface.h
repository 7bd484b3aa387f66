// Copyright (c) 2026 The Advancing_front_meshing project.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s): The Advancing_front_meshing team

#ifndef CGAL_ADVANCING_FRONT_MESHING_MESH_SURFACE_H
#define CGAL_ADVANCING_FRONT_MESHING_MESH_SURFACE_H

#include <CGAL/Advancing_front_meshing/Edge_flip_band.h>
#include <CGAL/Advancing_front_meshing/Guidance_field.h>
#include <CGAL/Advancing_front_meshing/Meshing_error.h>
#include <CGAL/Advancing_front_meshing/Meshing_statistics.h>
#include <CGAL/Advancing_front_meshing/internal/Triangulator.h>
#include <CGAL/Advancing_front_meshing/parameters.h>

#include <boost/iterator/function_output_iterator.hpp>
#include <boost/unordered_map.hpp>

#include <CGAL/Named_function_parameters.h>

#include <array>
#include <chrono>
#include <cmath>
#include <functional>
#include <iterator>
#include <limits>
#include <memory>
#include <sstream>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

namespace CGAL {
namespace Advancing_front_meshing {
namespace internal {

inline double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

// Visitor adapter: calls the member functions the user's visitor has, ignores the others;
// accepts std::reference_wrapper.
template <class V>
V& unwrap(V& v) {
  return v;
}
template <class V>
V& unwrap(std::reference_wrapper<V>& v) {
  return v.get();
}
template <class V>
auto call_start(V& v, Phase p, int) -> decltype(v.start_phase(p), void()) {
  v.start_phase(p);
}
template <class V>
void call_start(V&, Phase, long) {}
template <class V>
auto call_end(V& v, Phase p, double s, int) -> decltype(v.end_phase(p, s), void()) {
  v.end_phase(p, s);
}
template <class V>
void call_end(V&, Phase, double, long) {}

template <class V>
struct Visitor_ref {
  V& v;
  void start_phase(Phase p) { call_start(v, p, 0); }
  void end_phase(Phase p, double s) { call_end(v, p, s, 0); }
  void progress(std::size_t n, double f) { call_progress(v, n, f, 0); }
};

// Forwards to the flip band and measures the time spent in it.
template <class Band>
struct Timed_output {
  Band& band;
  double seconds = 0;
  template <class P, class N>
  void add_vertex(std::size_t i, const P& p, const N& n) {
    band.add_vertex(i, p, n);
  }
  void add_triangle(std::size_t i, std::size_t j, std::size_t k) {
    const auto t0 = std::chrono::steady_clock::now();
    band.add_triangle(i, j, k);
    seconds += seconds_since(t0);
  }
  void finalize_vertex(std::size_t i) {
    const auto t0 = std::chrono::steady_clock::now();
    band.finalize_vertex(i);
    seconds += seconds_since(t0);
  }
  void finish() {
    const auto t0 = std::chrono::steady_clock::now();
    band.finish();
    seconds += seconds_since(t0);
  }
};

// The a-priori bound of eq. 4.14 for a finished mesh `out`: e_max is the longest edge built by
// the fronts (already in `stats`) or left in `out` by the band (flips and relocations may
// lengthen or shorten edges), whichever is larger. Also sets the vertex and face counts.
template <class GeomTraits, class PolygonMesh>
void finish_statistics(Meshing_statistics& stats, const PolygonMesh& out, double rho) {
  auto vpm = get(CGAL::vertex_point, out);
  double emax = stats.max_edge_length;
  for (auto e : edges(out)) {
    const auto h = halfedge(e, out);
    emax = (std::max)(emax, std::sqrt(CGAL::to_double(CGAL::squared_distance(
                                get(vpm, source(h, out)), get(vpm, target(h, out))))));
  }
  stats.max_edge_length = emax;
  stats.error_bound =
      emax * CGAL::to_double(Guidance_field<GeomTraits>::xi(typename GeomTraits::FT(rho)));
  stats.vertices = num_vertices(out);
  stats.faces = num_faces(out);
}

// The a-priori error of eq. 4.14 applied per triangle with the curvature estimate of the
// surface: a triangle whose longest edge e subtends the angle 2 asin(e kappa / 2) on the
// osculating circle deviates at most e xi(that angle) = (1 - sqrt(1 - e^2 kappa^2 / 3)) / kappa;
// beyond e kappa = sqrt(3) (angle 2 pi / 3) the bound e xi(2 pi / 3) of the largest rho is used.
template <class Surface, class TriangleMesh>
double local_error_bound(const Surface& surface, const TriangleMesh& out) {
  typedef typename Surface::Geom_traits K;
  auto vpm = get(CGAL::vertex_point, out);
  const double xi_max = CGAL::to_double(Guidance_field<K>::xi(typename K::FT(2. * CGAL_PI / 3.)));
  // the curvature at each output vertex once (a vertex has about six triangles)
  typedef typename boost::graph_traits<TriangleMesh>::vertex_descriptor vertex_descriptor;
  boost::unordered_map<vertex_descriptor, double> vertex_kappa;
  for (vertex_descriptor v : vertices(out))
    vertex_kappa[v] = CGAL::to_double(surface.max_curvature(get(vpm, v)));
  double bound = 0;
  for (auto f : faces(out)) {
    const auto h = halfedge(f, out);
    const vertex_descriptor c[3] = {source(h, out), target(h, out), target(next(h, out), out)};
    const typename K::Point_3 p[3] = {get(vpm, c[0]), get(vpm, c[1]), get(vpm, c[2])};
    double e2 = 0, kappa = 0;
    for (int i = 0; i < 3; ++i) {
      e2 = (std::max)(e2, CGAL::to_double(CGAL::squared_distance(p[i], p[(i + 1) % 3])));
      kappa = (std::max)(kappa, vertex_kappa[c[i]]);
    }
    kappa = (std::max)(kappa, CGAL::to_double(surface.max_curvature(CGAL::centroid(p[0], p[1], p[2]))));
    const double a = e2 * kappa * kappa / 3.;
    // 1 - sqrt(1 - a) = a / (1 + sqrt(1 - a)) without cancellation
    const double b = a < 1 && kappa > 0 ? e2 * kappa / 3. / (1. + std::sqrt(1. - a))
                                        : std::sqrt(e2) * xi_max;
    bound = (std::max)(bound, b);
  }
  return bound;
}

// With an absolute error target, the smaller of the text's bound and the per-triangle one.
template <class Surface, class TriangleMesh>
void tighten_error_bound(Meshing_statistics& stats, const Surface& surface,
                         const TriangleMesh& out, double max_error) {
  if (max_error > 0)
    stats.error_bound = (std::min)(stats.error_bound, local_error_bound(surface, out));
}

inline void check_parameters(double rho, double eta, double lmin, double lmax, int fit) {
  auto fail = [](const std::string& m) { throw Meshing_error(Error_code::INVALID_PARAMETER, m); };
  const double pi = 3.14159265358979323846;
  if (!(rho > 0 && rho <= 2 * pi / 3 + 1e-12)) {
    std::ostringstream s;
    s << "rho must be in (0, 2pi/3], got " << rho;
    fail(s.str());
  }
  if (!(eta > 1 && eta < 2)) {
    std::ostringstream s;
    s << "eta must be in (1, 2), got " << eta;
    fail(s.str());
  }
  if (!(lmin >= 0) || std::isnan(lmax) || !(lmax > 0) || lmin > lmax) {
    std::ostringstream s;
    s << "edge length clamps must satisfy 0 <= minimum <= maximum, maximum > 0; got [" << lmin
      << ", " << lmax << "]";
    fail(s.str());
  }
  if (fit < 1)
    fail("boundary_fit_size must be >= 1");
}

// the named parameter error_target_passes of remesh() and mesh_isosurface(): an integer in
// [0, 20] (default 2), whatever arithmetic type the caller passes (no silent narrowing)
template <class NamedParameters>
int error_target_passes_parameter(const NamedParameters& np) {
  const auto value = CGAL::parameters::choose_parameter(
      CGAL::parameters::get_parameter(np, internal_np::error_target_passes_v), 2);
  static_assert(std::is_arithmetic<std::decay_t<decltype(value)>>::value,
                "error_target_passes must be a number");
  const long double x = static_cast<long double>(value);
  if (!(x >= 0 && x <= 20 && x == std::floor(x))) {
    std::ostringstream s;
    s << "error_target_passes must be an integer in [0, 20], got " << x;
    throw Meshing_error(Error_code::INVALID_PARAMETER, s.str());
  }
  return static_cast<int>(x);
}

} // namespace internal

/// \ingroup PkgAdvancingFrontMeshingRef
/// \brief meshes the surface `surface` with the guidance-field advancing front of
/// Schreiner's dissertation, chapter 4, streaming the result to `output`.
///
/// Phases: guidance field from the surface's curvature samples and from the curvature of its
/// boundary curves (eq. 4.6-4.7); trimming (Section 4.3.3); boundary resampling and seed
/// triangles; advancing fronts with exact fence tests (Section 4.4); edge-flip band (Section
/// 4.5) unless disabled.
///
/// \tparam Surface a model of `AdvancingFrontSurface`
/// \tparam OutputController a model of `AdvancingFrontOutput`
/// \tparam NamedParameters a sequence of named parameters
///
/// \param surface the surface to mesh
/// \param output receives the vertices and triangles
/// \param np optional named parameters among:
/// \cgalNamedParamsBegin
///   \cgalParamNBegin{rho}
///     \cgalParamDescription{accuracy: the angle (radians) an ideal edge subtends on the
///       osculating circle of maximum curvature (eq. 4.1)}
///     \cgalParamType{double in (0, 2pi/3]}
///     \cgalParamDefault{0.5}
///   \cgalParamNEnd
///   \cgalParamNBegin{eta}
///     \cgalParamDescription{gradation: largest ratio of two edges at a vertex; the guidance
///       field has Lipschitz constant 1 - 1/eta (eq. 4.12)}
///     \cgalParamType{double in (1, 2)}
///     \cgalParamDefault{1.2}
///   \cgalParamNEnd
///   \cgalParamNBegin{minimum_edge_length}
///     \cgalParamDescription{lower clamp of the ideal edge size}
///     \cgalParamType{double >= 0}
///     \cgalParamDefault{0}
///   \cgalParamNEnd
///   \cgalParamNBegin{maximum_edge_length}
///     \cgalParamDescription{upper clamp of the ideal edge size}
///     \cgalParamType{double > 0}
///     \cgalParamDefault{infinity}
///   \cgalParamNEnd
///   \cgalParamNBegin{max_error}
///     \cgalParamDescription{absolute error target \f$\delta\f$ (same unit as the surface): the
///       ideal size of a sample of curvature \f$\kappa\f$ is also at most
///       \f$\sqrt{3\delta(2 - \delta\kappa)/\kappa}\f$, the length at which the a-priori error
///       of eq. 4.14 of an ideal edge reaches \f$\delta\f$ (see
///       `Guidance_field::set_max_error()`); combine it with a large `rho` (up to
///       \f$2\pi/3\f$) to size by absolute error, as a Delaunay mesher's facet distance does.
///       0 turns it off.}
///     \cgalParamType{double >= 0}
///     \cgalParamDefault{0}
///   \cgalParamNEnd
///   \cgalParamNBegin{edge_flips}
///     \cgalParamDescription{whether the edge-flip band improves the triangles behind the
///       fronts (`Edge_flip_band` with the normal guard \f$\max(45^\circ, \rho)\f$)}
///     \cgalParamType{bool}
///     \cgalParamDefault{true}
///   \cgalParamNEnd
///   \cgalParamNBegin{vertex_relocation}
///     \cgalParamDescription{whether the band also moves the interior vertices of poor
///       umbrellas (smallest angle below 30 degrees) towards the centroid of their neighbors,
///       projected back onto the surface with `project()`, when that raises the smallest angle
///       (see `Edge_flip_band`); only with `edge_flips`}
///     \cgalParamType{bool}
///     \cgalParamDefault{true}
///   \cgalParamNEnd
///   \cgalParamNBegin{trim_guidance_field}
///     \cgalParamDescription{whether dominated guidance-field samples are removed (this never
///       changes the field, only its cost)}
///     \cgalParamType{bool}
///     \cgalParamDefault{true}
///   \cgalParamNEnd
///   \cgalParamNBegin{boundary_fit_size}
///     \cgalParamDescription{number of polyline neighbours on each side used by the quadratic
///       fit of the boundary-curve curvature}
///     \cgalParamType{int >= 1}
///     \cgalParamDefault{3}
///   \cgalParamNEnd
///   \cgalParamNBegin{working_area}
///     \cgalParamDescription{radius, in units of the guidance field, of the working areas of
///       Section 4.8.1: all triangles (free and connection) are built inside one area before
///       the triangulation moves on, which keeps the fronts (and the memory) small. 0 turns
///       them off: then connections wait until no free triangle is possible anywhere. Off by
///       default in this version: on noisy inputs the different order still meets stuck
///       configurations more often (see the manual).}
///     \cgalParamType{double, 0 or >= 2}
///     \cgalParamDefault{0}
///   \cgalParamNEnd
///   \cgalParamNBegin{visitor}
///     \cgalParamDescription{receives `start_phase(Phase)`, `end_phase(Phase, double seconds)`
///       and `progress(std::size_t triangles, double area_fraction)`, each optional; the
///       visitor is copied, pass `std::ref(v)` to keep your own object}
///     \cgalParamType{a class}
///     \cgalParamDefault{`Default_visitor`}
///   \cgalParamNEnd
/// \cgalNamedParamsEnd
///
/// \returns the statistics of the run
/// \throws Meshing_error with `Error_code::INVALID_PARAMETER` for parameters out of range,
///   `Error_code::MESHING_FAILED` if some fronts could not be closed.
template <class Surface, class OutputController,
          class NamedParameters = CGAL::parameters::Default_named_parameters>
Meshing_statistics mesh_surface(const Surface& surface, OutputController& output,
                                const NamedParameters& np = CGAL::parameters::default_values());

namespace internal {

// mesh_surface() that also hands back the guidance field it built and meshed with (trimmed or
// built, ready for evaluation) through `field_out` (if not null; left untouched if the meshing
// throws), so that a caller that needs the field after the meshing (mesh_isosurface()'s
// error-target passes) does not build it again. The same output as mesh_surface().
template <class Surface, class OutputController, class NamedParameters>
Meshing_statistics
mesh_surface_keeping_field(const Surface& surface, OutputController& output,
                           const NamedParameters& np,
                           std::unique_ptr<Guidance_field<typename Surface::Geom_traits>>* field_out) {
  using CGAL::parameters::choose_parameter;
  using CGAL::parameters::get_parameter;
  typedef typename Surface::Geom_traits K;
  typedef typename K::Point_3 Point_3;
  typedef typename K::FT FT;

  const auto t_start = std::chrono::steady_clock::now();
  const double rho = choose_parameter(get_parameter(np, internal_np::rho_v), 0.5);
  const double eta = choose_parameter(get_parameter(np, internal_np::eta_v), 1.2);
  const double lmin = choose_parameter(get_parameter(np, internal_np::minimum_edge_length_v), 0.);
  const double lmax = choose_parameter(get_parameter(np, internal_np::maximum_edge_length_v),
                                       std::numeric_limits<double>::infinity());
  const bool flips = choose_parameter(get_parameter(np, internal_np::edge_flips_v), true);
  const bool relocation =
      choose_parameter(get_parameter(np, internal_np::vertex_relocation_v), true);
  const bool trim = choose_parameter(get_parameter(np, internal_np::trim_guidance_field_v), true);
  const int fit = choose_parameter(get_parameter(np, internal_np::boundary_fit_size_v), 3);
  const double area = choose_parameter(get_parameter(np, internal_np::working_area_v), 0.);
  internal::check_parameters(rho, eta, lmin, lmax, fit);
  if (!(area == 0 || area >= 2))
    throw Meshing_error(Error_code::INVALID_PARAMETER,
                        "working_area must be 0 (off) or at least 2 (in units of g)");
  auto user_visitor =
      choose_parameter(get_parameter(np, internal_np::visitor_v), Default_visitor());
  internal::Visitor_ref<std::remove_reference_t<decltype(internal::unwrap(user_visitor))>> visitor{
      internal::unwrap(user_visitor)};

  Meshing_statistics stats;

  // guidance field
  visitor.start_phase(Phase::GUIDANCE_FIELD);
  auto t0 = std::chrono::steady_clock::now();
  auto field_ptr = std::make_unique<Guidance_field<K>>(FT(rho), FT(eta), FT(lmin), FT(lmax));
  Guidance_field<K>& field = *field_ptr;
  field.set_max_error(FT(choose_parameter(get_parameter(np, internal_np::max_error_v), 0.)));
  std::array<double, 6> bbox{
      {std::numeric_limits<double>::max(), std::numeric_limits<double>::max(),
       std::numeric_limits<double>::max(), -std::numeric_limits<double>::max(),
       -std::numeric_limits<double>::max(), -std::numeric_limits<double>::max()}};
  auto extend = [&bbox](const Point_3& p) {
    const double x[3] = {CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z())};
    for (int d = 0; d < 3; ++d) {
      bbox[d] = (std::min)(bbox[d], x[d]);
      bbox[d + 3] = (std::max)(bbox[d + 3], x[d]);
    }
  };
  // streamed into the field: no temporary copy of the samples (the peak memory of large inputs)
  surface.curvature_samples(boost::make_function_output_iterator(
      [&field, &extend](const std::pair<Point_3, FT>& s) {
        field.add_curvature_sample(s.first, s.second);
        extend(s.first);
      }));
  std::vector<std::vector<Point_3>> loops;
  surface.boundary_loops(std::back_inserter(loops));
  for (const auto& loop : loops) {
    for (const Point_3& p : loop)
      extend(p);
    if (loop.size() >= 3)
      field.add_curve(loop, true, fit);
  }
  std::vector<Point_3> seeds;
  surface.seeds(std::back_inserter(seeds));
  for (const Point_3& p : seeds)
    extend(p);
  stats.samples = field.number_of_samples_before_trimming();
  stats.time_guidance_field = internal::seconds_since(t0);
  visitor.end_phase(Phase::GUIDANCE_FIELD, stats.time_guidance_field);
  if (stats.samples == 0 && loops.empty() && seeds.empty())
    throw Meshing_error(Error_code::INVALID_INPUT, "the surface is empty");

  visitor.start_phase(Phase::TRIMMING);
  t0 = std::chrono::steady_clock::now();
  if (trim)
    field.trim();
  else
    field.build();
  stats.samples_trimmed = field.number_of_samples();
  stats.time_trimming = internal::seconds_since(t0);
  visitor.end_phase(Phase::TRIMMING, stats.time_trimming);

  // triangulation (the flip band runs inside it, its time is separated out)
  visitor.start_phase(Phase::TRIANGULATION);
  t0 = std::chrono::steady_clock::now();
  typedef Edge_flip_band<OutputController, K> Band;
  // The band's normal guard: 45 degrees, or rho where the ideal edges subtend more (a triangle
  // of edges subtending rho deviates by up to about rho from the normals at its corners once
  // flipped across a quadrilateral)
  const double normal_guard = (std::min)(0.5 * CGAL_PI, (std::max)(0.25 * CGAL_PI, rho));
  Band band = (flips && relocation)
                  ? Band(output,
                         [&surface](const std::array<double, 3>& p, std::array<double, 3>& q,
                                    std::array<double, 3>& n) {
                           typename K::Point_3 pq;
                           typename K::Vector_3 pn;
                           if (!surface.project(typename K::Point_3(p[0], p[1], p[2]), pq, pn))
                             return false;
                           q = {CGAL::to_double(pq.x()), CGAL::to_double(pq.y()),
                                CGAL::to_double(pq.z())};
                           n = {CGAL::to_double(pn.x()), CGAL::to_double(pn.y()),
                                CGAL::to_double(pn.z())};
                           return true;
                         },
                         normal_guard)
                  : Band(output, flips, normal_guard);
  // the band's repair of the umbrellas flips cannot fix (valence-3 vertices, caps at sharp
  // tips; helper L's measurements: elephant-with-holes rho 1 min angle 11.7 -> 19.8)
  band.set_vertex_removal(true);
  internal::Timed_output<Band> timed{band};
  internal::Triangulator_options opt;
  opt.rho = rho;
  opt.eta = eta;
  opt.area_factor = area;
  internal::Triangulator<Surface, Guidance_field<K>, internal::Timed_output<Band>,
                         decltype(visitor)>
      triangulator(surface, field, timed, visitor, opt);
  triangulator.run(loops, seeds, bbox);
  timed.finish();
  const double t_tri = internal::seconds_since(t0);
  const Meshing_statistics& ts = triangulator.statistics();
  stats.vertices = ts.vertices;
  stats.faces = ts.faces;
  stats.free_triangles = ts.free_triangles;
  stats.connection_triangles = ts.connection_triangles;
  stats.polygon_fill_triangles = ts.polygon_fill_triangles;
  stats.seed_triangles = ts.seed_triangles;
  stats.seeds_skipped = ts.seeds_skipped;
  stats.rescued_fronts = ts.rescued_fronts;
  stats.forced_fronts = ts.forced_fronts;
  stats.forced_triangles = ts.forced_triangles;
  stats.fronts_created = ts.fronts_created;
  stats.max_front_size = ts.max_front_size;
  stats.max_free_edge_ratio = ts.max_free_edge_ratio;
  stats.max_edge_length = ts.max_edge_length;
  stats.flips = band.number_of_flips();
  stats.relocations = band.number_of_relocations();
  stats.time_flips = timed.seconds;
  stats.time_triangulation = t_tri - timed.seconds;
  visitor.end_phase(Phase::TRIANGULATION, stats.time_triangulation);
  visitor.end_phase(Phase::FLIPS, stats.time_flips);
  stats.error_bound = stats.max_edge_length * CGAL::to_double(Guidance_field<K>::xi(FT(rho)));
  stats.time_total = internal::seconds_since(t_start);
  if (triangulator.number_of_open_fronts() > 0) {
    std::ostringstream s;
    s << "advancing front failed to close " << triangulator.number_of_open_fronts() << " front(s)";
    throw Meshing_error(Error_code::MESHING_FAILED, s.str());
  }
  if (field_out != nullptr)
    *field_out = std::move(field_ptr);
  return stats;
}

} // namespace internal

template <class Surface, class OutputController, class NamedParameters>
Meshing_statistics mesh_surface(const Surface& surface, OutputController& output,
                                const NamedParameters& np) {
  return internal::mesh_surface_keeping_field(surface, output, np, nullptr);
}

} // namespace Advancing_front_meshing
} // namespace CGAL

#endif
