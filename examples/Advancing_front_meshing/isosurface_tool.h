// Copyright (c) 2026 The Advancing_front_meshing project.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s): The Advancing_front_meshing team
//
// What the isosurface tools (mesh_implicit, mesh_isosurface) share beyond tool_support.h: their
// options, the run (in memory or streamed, with the distance of the vertices to the level set)
// and the statistics line.

#ifndef AFM_EXAMPLES_ISOSURFACE_TOOL_H
#define AFM_EXAMPLES_ISOSURFACE_TOOL_H

#include "tool_support.h"

#include <CGAL/Advancing_front_meshing/Guidance_field.h>
#include <CGAL/Advancing_front_meshing/Isosurface_surface.h>
#include <CGAL/Advancing_front_meshing/Sma_stream_output.h>
#include <CGAL/Advancing_front_meshing/mesh_isosurface.h>
#include <CGAL/Advancing_front_meshing/mesh_surface.h>
#include <CGAL/Advancing_front_meshing/parameters.h>

namespace afm_tool {

// The options both isosurface tools have beyond the mesher's.
struct Isosurface_options : Mesher_options {
  double max_error = 0; // 0: no absolute error target
  int depth = 10;
};

// Consumes the option `a` if it is one of Isosurface_options'; returns false otherwise.
inline bool parse_isosurface_option(const std::string& a,
                                    const std::function<const char*()>& value,
                                    Isosurface_options& opt) {
  if (parse_mesher_option(a, value, opt))
    return true;
  if (a == "--depth") {
    opt.depth = parse_integer(a, value(), 0, 30, "an integer in [0, 30]");
  } else if (a == "--max-error") {
    const char* text = value();
    opt.max_error = parse_number(a, text);
    if (!(opt.max_error > 0))
      throw Usage_error{"--max-error must be > 0, got '" + std::string(text) + "'"};
  } else
    return false;
  return true;
}

// the named parameters of a run (they hold a copy of `visitor`; copies share its state)
inline auto isosurface_parameters(const Isosurface_options& opt, bool positive_inside,
                                  Progress_visitor& visitor) {
  namespace P = AFM::parameters;
  return P::combine(P::rho(opt.rho), P::eta(opt.eta), P::edge_flips(opt.flips),
                    P::minimum_edge_length(opt.minimum_edge_length()),
                    P::maximum_edge_length(opt.maximum_edge_length()),
                    P::positive_inside(positive_inside), P::subdivision_depth(opt.depth),
                    P::max_error(opt.max_error), P::certify_error_bound(opt.certify),
                    P::visitor(visitor));
}

// ----------------------------------------------------------------------------------------------
// Run
// ----------------------------------------------------------------------------------------------

struct Result {
  AFM::Isosurface_statistics stats;
  AFM::Quality_report quality;
  double max_distance = 0; // absolute
  double seconds = 0;
};

// |f - a| / |grad f| at p
template <class Field>
double distance_to_level_set(const Field& f, double a, const Point_3& p) {
  double v;
  std::array<double, 3> g;
  std::array<double, 6> h;
  f.evaluate({{p.x(), p.y(), p.z()}}, v, g, h);
  const double n = std::sqrt(g[0] * g[0] + g[1] * g[1] + g[2] * g[2]);
  return n > 0 ? std::abs(v - a) / n : std::numeric_limits<double>::infinity();
}

// meshes the level set to the temporary file `output_path` (streamed with --stream, through a
// Surface_mesh otherwise) and measures the result
template <class Options, class Field, class NamedParameters>
Result run(const Options& opt, const Field& field, double isovalue, const NamedParameters& np,
           Progress_visitor& visitor, const std::string& output_path) {
  Result result;
  const auto t0 = std::chrono::steady_clock::now();
  auto distance = [&](const Point_3& p) { return distance_to_level_set(field, isovalue, p); };
  if (opt.stream) {
    std::ofstream os(output_path);
    if (!os)
      throw Run_error{"cannot create the output file next to '" + opt.output + "'"};
    AFM::Sma_stream_output<K> sma(os);
    Quality_tap<AFM::Sma_stream_output<K>> controller(sma);
    controller.distance = distance;
    // the guidance field and the octree get the smaller error target mesh_isosurface() gives
    // them (a stream is meshed once: no refinement passes)
    const double field_error = AFM::internal::field_max_error(opt.max_error);
    const auto np_field = AFM::parameters::max_error(field_error, np);
    visitor.start_phase(AFM::Phase::CURVATURE);
    const AFM::Isosurface_surface<Field> surface =
        AFM::internal::make_isosurface_surface(field, isovalue, np_field);
    AFM::internal::fill_isosurface_statistics(surface, result.stats);
    visitor.end_phase(AFM::Phase::CURVATURE, result.stats.time_curvature);
    // the a-priori bound of mesh_isosurface(), one triangle at a time as they stream
    AFM::internal::Isosurface_a_priori_accumulator<AFM::Isosurface_surface<Field>> bound(
        surface, opt.rho, opt.has_min_edge ? opt.min_edge : 0., field_error);
    controller.on_triangle = [&bound](const Point_3& p, const Point_3& q, const Point_3& r) {
      bound.add_triangle({{p.x(), p.y(), p.z()}}, {{q.x(), q.y(), q.z()}}, {{r.x(), r.y(), r.z()}});
    };
    const AFM::Meshing_statistics ms = AFM::mesh_surface(surface, controller, np_field);
    static_cast<AFM::Meshing_statistics&>(result.stats) = ms;
    AFM::internal::fill_isosurface_statistics(surface, result.stats);
    result.stats.time_total += result.stats.time_curvature;
    result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    result.quality = controller.report();
    result.max_distance = controller.max_distance();
    // as mesh_isosurface() does (internal::finish_statistics()): the longer of the fronts' and
    // the final triangles' e_max, times xi(rho)
    result.stats.max_edge_length =
        (std::max)(result.stats.max_edge_length, result.quality.max_edge);
    const AFM::internal::Isosurface_a_priori_bound ap = bound.result();
    result.stats.text_error_bound =
        result.stats.max_edge_length * CGAL::to_double(AFM::Guidance_field<K>::xi(K::FT(opt.rho)));
    result.stats.error_bound = ap.bound;
    result.stats.clamped_faces = ap.clamped_faces;
    result.stats.covering_radius_faces = ap.covering_radius_faces;
    result.stats.unclamped_error_bound = ap.unclamped_bound;
    // as mesh_isosurface() reports them without certify_error_bound (the streaming run does not
    // certify): no proved triangles, no unproved bound
    result.stats.proved_faces = ap.proved_faces;
    result.stats.proved_error_bound = ap.proved_bound;
    result.stats.unproved_error_bound = 0.;
    os.flush();
    if (!os)
      throw Run_error{"error while writing '" + opt.output + "'"};
    os.close();
  } else {
    Mesh out;
    result.stats = AFM::mesh_isosurface(field, isovalue, out, np);
    result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    if (out.number_of_faces() == 0)
      throw Run_error{"meshing produced no triangles"};
    result.quality = AFM::compute_quality(out);
    for (Mesh::Vertex_index v : out.vertices())
      result.max_distance = (std::max)(result.max_distance, distance(out.point(v)));
    write_mesh(out, output_path, lower_extension(opt.output), opt.output);
  }
  if (result.quality.faces == 0)
    throw Run_error{"meshing produced no triangles"};
  return result;
}

// the final statistics line (the key=value line of remesh, plus the isosurface phases)
inline void print_statistics(const Result& r) {
  const double diagonal = r.quality.bbox_diagonal > 0 ? r.quality.bbox_diagonal : 1.0;
  const AFM::Isosurface_statistics& s = r.stats;
  print_common_statistics(std::cout, r.quality, r.seconds, s, diagonal);
  std::cout << " q_p05=" << r.quality.q_p05 << " cells=" << s.cells
            << " leaves=" << s.octree_leaves << " uncertified=" << s.uncertified_nodes
            << " boundary_loops=" << s.boundary_loops << " seeds=" << s.seeds
            << " time_sampling_s=" << s.time_sampling << " time_boundaries_s=" << s.time_boundaries
            << " time_seeds_s=" << s.time_seeds
            << " time_guidance_field_s=" << s.time_guidance_field
            << " time_trimming_s=" << s.time_trimming
            << " time_triangulation_s=" << s.time_triangulation << " time_flips_s=" << s.time_flips
            << " time_total_s=" << s.time_total << std::scientific << std::setprecision(2)
            << " max_distance=" << r.max_distance / diagonal;
  if (s.certified_error_bound >= 0)
    std::cout << std::fixed << std::setprecision(4)
              << " certified_error_bound_pct=" << s.certified_error_bound / diagonal * 100
              << " proved_faces=" << s.proved_faces
              << " proved_error_bound_pct=" << s.proved_error_bound / diagonal * 100;
  std::cout << std::endl;
}

} // namespace afm_tool

#endif
