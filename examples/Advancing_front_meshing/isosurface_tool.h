// Copyright (c) 2026 The Advancing_front_meshing project.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s): The Advancing_front_meshing team
//
// What the isosurface tools (mesh_implicit, mesh_isosurface) share: errors, the temporary
// output file, the progress line, the quality tap on the output stream, the result and the
// mesh writer. Each tool defines `afm_isosurface_tool::tool`, its name in messages.

#ifndef AFM_EXAMPLES_ISOSURFACE_TOOL_H
#define AFM_EXAMPLES_ISOSURFACE_TOOL_H

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>

#include <CGAL/Advancing_front_meshing/Guidance_field.h>
#include <CGAL/Advancing_front_meshing/Isosurface_surface.h>
#include <CGAL/Advancing_front_meshing/Mesh_quality.h>
#include <CGAL/Advancing_front_meshing/Meshing_statistics.h>
#include <CGAL/Advancing_front_meshing/Sma_stream_output.h>
#include <CGAL/Advancing_front_meshing/mesh_isosurface.h>
#include <CGAL/Advancing_front_meshing/mesh_surface.h>

#include <algorithm>
#include <array>
#include <cctype>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <functional>
#include <iomanip>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#if defined(_WIN32)
#include <io.h>
#include <process.h>
#define AFM_ISATTY(fd) _isatty(fd)
#define AFM_GETPID() _getpid()
#else
#include <unistd.h>
#define AFM_ISATTY(fd) isatty(fd)
#define AFM_GETPID() getpid()
#endif

namespace afm_isosurface_tool {

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef K::Point_3 Point_3;
typedef CGAL::Surface_mesh<Point_3> Mesh;
namespace AFM = CGAL::Advancing_front_meshing;

// the tool's name, for messages and temporary file names (defined by each tool)
extern const char* const tool;

// An error of the caller: bad option or parameter (exit code 2).
struct Usage_error {
  std::string message;
};
// Any other error: bad input, no surface, failed meshing, I/O (exit code 1).
struct Run_error {
  std::string message;
};

// the extension of `path`, in lower case ("" if none)
inline std::string lower_extension(const std::string& path) {
  const std::size_t slash = path.find_last_of("/\\");
  const std::size_t dot = path.find_last_of('.');
  if (dot == std::string::npos || (slash != std::string::npos && dot < slash))
    return "";
  std::string ext = path.substr(dot);
  for (char& c : ext)
    c = char(std::tolower(static_cast<unsigned char>(c)));
  return ext;
}

inline std::string one_line(std::string s) {
  for (char& c : s)
    if (c == '\n' || c == '\r' || c == '\t')
      c = ' ';
  std::string out;
  for (char c : s)
    if (!(c == ' ' && !out.empty() && out.back() == ' '))
      out += c;
  while (!out.empty() && out.back() == ' ')
    out.pop_back();
  return out;
}

// ----------------------------------------------------------------------------------------------
// Temporary output file: written next to OUTPUT, renamed on success, removed otherwise
// (also on SIGINT/SIGTERM).
// ----------------------------------------------------------------------------------------------

char g_temporary_path[4096] = {0};

extern "C" void remove_temporary_and_exit(int sig) {
  if (g_temporary_path[0] != '\0')
    std::remove(g_temporary_path);
  std::_Exit(128 + sig);
}

class Temporary_output {
public:
  explicit Temporary_output(const std::string& final_path) : final_(final_path) {
    // same directory and extension as the final file (the writers choose the format by it)
    const std::size_t slash = final_path.find_last_of("/\\");
    const std::string dir = slash == std::string::npos ? "" : final_path.substr(0, slash + 1);
    const std::string name = slash == std::string::npos ? final_path : final_path.substr(slash + 1);
    const std::size_t dot = name.find_last_of('.');
    const std::string stem = name.substr(0, dot), ext = name.substr(dot);
    path_ = dir + "." + stem + "." + tool + "-tmp-" + std::to_string(long(AFM_GETPID())) + ext;
    if (path_.size() < sizeof(g_temporary_path)) {
      std::strcpy(g_temporary_path, path_.c_str());
      std::signal(SIGINT, remove_temporary_and_exit);
      std::signal(SIGTERM, remove_temporary_and_exit);
    }
    // fail now, not after meshing, if the directory is missing or not writable
    std::ofstream probe(path_, std::ios::binary | std::ios::trunc);
    if (!probe)
      throw Run_error{"cannot create the output file '" + final_ + "' (" + std::strerror(errno) +
                      ")"};
  }
  ~Temporary_output() {
    if (!committed_)
      std::remove(path_.c_str());
    g_temporary_path[0] = '\0';
  }
  Temporary_output(const Temporary_output&) = delete;
  Temporary_output& operator=(const Temporary_output&) = delete;

  const std::string& path() const { return path_; }

  void commit() {
    if (std::rename(path_.c_str(), final_.c_str()) != 0)
      throw Run_error{"cannot rename the temporary output to '" + final_ +
                      "': " + std::strerror(errno)};
    committed_ = true;
    g_temporary_path[0] = '\0';
  }

private:
  std::string final_, path_;
  bool committed_ = false;
};

// ----------------------------------------------------------------------------------------------
// Progress on standard error
// ----------------------------------------------------------------------------------------------

const char* phase_name(AFM::Phase p) {
  switch (p) {
  case AFM::Phase::CURVATURE:
    return "sampling, boundaries and seeds";
  case AFM::Phase::GUIDANCE_FIELD:
    return "guidance field";
  case AFM::Phase::TRIMMING:
    return "trimming";
  case AFM::Phase::TRIANGULATION:
    return "triangulation";
  case AFM::Phase::FLIPS:
    return "edge flips";
  }
  return "phase";
}

struct Progress_state {
  bool enabled = true;
  bool tty = false;
  bool line_open = false; // a \r-updated line is on the terminal
  int last_decile = -1;
  std::chrono::steady_clock::time_point last_print;
};

Progress_state g_progress;

// A model of the visitor of Meshing_statistics.h. Copies share the state.
class Progress_visitor {
public:
  explicit Progress_visitor(Progress_state* s) : s_(s) {}

  void start_phase(AFM::Phase p) {
    if (!s_->enabled)
      return;
    if (p == AFM::Phase::TRIANGULATION)
      s_->last_decile = -1;
    if (s_->tty) {
      close_line();
      std::cerr << tool << ": " << phase_name(p) << "..." << std::flush;
      s_->line_open = true;
    }
  }
  void end_phase(AFM::Phase p, double seconds) {
    if (!s_->enabled)
      return;
    if (s_->tty)
      std::cerr << "\r\033[K";
    s_->line_open = false;
    std::cerr << tool << ": " << phase_name(p) << " done in " << std::fixed << std::setprecision(3)
              << seconds << " s" << std::defaultfloat << std::endl;
  }
  void progress(std::size_t triangles, double fraction) {
    if (!s_->enabled)
      return;
    if (s_->tty) {
      const auto now = std::chrono::steady_clock::now();
      if (s_->line_open && now - s_->last_print < std::chrono::milliseconds(100))
        return;
      s_->last_print = now;
      std::cerr << "\r\033[K" << tool << ": triangulation: " << triangles << " triangles";
      if (fraction >= 0)
        std::cerr << " (~" << int(std::min(fraction, 1.0) * 100) << "%)";
      std::cerr << std::flush;
      s_->line_open = true;
    } else if (fraction >= 0) {
      const int decile = int(std::min(fraction, 1.0) * 10);
      if (decile > s_->last_decile) {
        s_->last_decile = decile;
        std::cerr << tool << ": triangulation: ~" << decile * 10 << "% (" << triangles
                  << " triangles)" << std::endl;
      }
    }
  }
  void close_line() {
    if (s_->line_open) {
      std::cerr << "\n";
      s_->line_open = false;
    }
  }

private:
  Progress_state* s_;
};

// ----------------------------------------------------------------------------------------------
// Streaming: forwards everything to the .sma writer and accumulates the triangle quality and the
// distance of the vertices to the level set while the vertices are alive.
// ----------------------------------------------------------------------------------------------

template <class Next, class Distance>
class Quality_tap {
public:
  Quality_tap(Next& next, const Distance& distance) : next_(next), distance_(distance) {}

  template <class Point, class Vector>
  void add_vertex(std::size_t i, const Point& p, const Vector& n) {
    const std::array<double, 3> a = {
        {CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z())}};
    live_[i] = a;
    quality_.add_vertex(Point_3(a[0], a[1], a[2]));
    max_distance_ = (std::max)(max_distance_, distance_(Point_3(a[0], a[1], a[2])));
    next_.add_vertex(i, p, n);
  }
  void add_triangle(std::size_t i, std::size_t j, std::size_t k) {
    const Point_3 p = position(i), q = position(j), r = position(k);
    if (on_triangle)
      on_triangle(p, q, r);
    quality_.add_triangle(p, q, r);
    quality_.add_edge(std::sqrt(CGAL::squared_distance(p, q)));
    quality_.add_edge(std::sqrt(CGAL::squared_distance(q, r)));
    quality_.add_edge(std::sqrt(CGAL::squared_distance(r, p)));
    next_.add_triangle(i, j, k);
  }
  void finalize_vertex(std::size_t i) {
    next_.finalize_vertex(i);
    live_.erase(i);
  }
  void finish() { next_.finish(); }

  AFM::Quality_report report() const { return quality_.report(); }
  double max_distance() const { return max_distance_; }
  // called with the corners of every triangle (if set)
  std::function<void(const Point_3&, const Point_3&, const Point_3&)> on_triangle;

private:
  Point_3 position(std::size_t i) const {
    const auto it = live_.find(i);
    if (it == live_.end())
      throw AFM::Meshing_error(AFM::Error_code::MESHING_FAILED,
                               "output stream: a triangle uses vertex " + std::to_string(i) +
                                   ", which is unknown or already finalized");
    return Point_3(it->second[0], it->second[1], it->second[2]);
  }

  Next& next_;
  const Distance& distance_;
  std::unordered_map<std::size_t, std::array<double, 3>> live_;
  AFM::Quality_accumulator quality_;
  double max_distance_ = 0;
};

// ----------------------------------------------------------------------------------------------
// Run
// ----------------------------------------------------------------------------------------------

struct Result {
  AFM::Isosurface_statistics stats;
  AFM::Quality_report quality;
  double max_distance = 0; // absolute
  double seconds = 0;
};

void write_mesh(const Mesh& mesh, const std::string& path, const std::string& ext,
                const std::string& shown_name) {
  const bool binary = ext == ".ply";
  std::ofstream os(path, binary ? std::ios::out | std::ios::binary : std::ios::out);
  if (!os)
    throw Run_error{"cannot create the output file '" + shown_name + "'"};
  CGAL::IO::set_mode(os, binary ? CGAL::IO::BINARY : CGAL::IO::ASCII);
  bool ok = false;
  if (ext == ".off")
    ok = CGAL::IO::write_OFF(os, mesh, CGAL::parameters::stream_precision(17));
  else if (ext == ".obj")
    ok = CGAL::IO::write_OBJ(os, mesh, CGAL::parameters::stream_precision(17));
  else if (ext == ".ply")
    ok = CGAL::IO::write_PLY(os, mesh, CGAL::parameters::use_binary_mode(true));
  os.flush();
  if (!ok || !os)
    throw Run_error{"error while writing '" + shown_name + "'"};
}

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
    Quality_tap<AFM::Sma_stream_output<K>, decltype(distance)> controller(sma, distance);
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
  std::cout << "faces=" << r.quality.faces << " vertices=" << r.quality.vertices << std::fixed
            << std::setprecision(3) << " time_s=" << r.seconds << " samples=" << s.samples
            << " samples_trimmed=" << s.samples_trimmed << std::setprecision(2)
            << " min_angle_deg=" << r.quality.min_angle_deg << std::setprecision(4)
            << " q_min=" << r.quality.q_min << " q_median=" << r.quality.q_median
            << " error_bound_pct=" << s.error_bound / diagonal * 100 << " q_p05=" << r.quality.q_p05
            << " cells=" << s.cells << " leaves=" << s.octree_leaves
            << " uncertified=" << s.uncertified_nodes << " boundary_loops=" << s.boundary_loops
            << " seeds=" << s.seeds << " time_sampling_s=" << s.time_sampling
            << " time_boundaries_s=" << s.time_boundaries << " time_seeds_s=" << s.time_seeds
            << " time_guidance_field_s=" << s.time_guidance_field
            << " time_trimming_s=" << s.time_trimming
            << " time_triangulation_s=" << s.time_triangulation << " time_flips_s=" << s.time_flips
            << " time_total_s=" << s.time_total << std::scientific << std::setprecision(2)
            << " max_distance=" << r.max_distance / diagonal;
  if (s.certified_error_bound >= 0)
    std::cout << std::fixed << std::setprecision(4)
              << " certified_error_bound_pct=" << s.certified_error_bound / diagonal * 100;
  std::cout << std::endl;
}

inline void end_progress_line() {
  if (g_progress.line_open) {
    std::cerr << "\n";
    g_progress.line_open = false;
  }
}

// runs the tool's main and turns every error into one line and an exit code (2: usage,
// 1: anything else)
inline int guarded_main(int (*tool_main)(int, char**), int argc, char** argv) {
  try {
    return tool_main(argc, argv);
  } catch (const Usage_error& e) {
    std::cerr << tool << ": error: " << one_line(e.message) << std::endl;
    return 2;
  } catch (const Run_error& e) {
    end_progress_line();
    std::cerr << tool << ": error: " << one_line(e.message) << std::endl;
  } catch (const AFM::Meshing_error& e) {
    end_progress_line();
    std::cerr << tool << ": error: " << one_line(e.what()) << std::endl;
    if (e.code() == AFM::Error_code::INVALID_PARAMETER)
      return 2;
  } catch (const std::bad_alloc&) {
    end_progress_line();
    std::cerr << tool << ": error: out of memory" << std::endl;
  } catch (const std::exception& e) {
    end_progress_line();
    std::cerr << tool << ": error: " << one_line(e.what()) << std::endl;
  } catch (...) {
    end_progress_line();
    std::cerr << tool << ": error: unknown exception" << std::endl;
  }
  return 1;
}

} // namespace afm_isosurface_tool

#endif
