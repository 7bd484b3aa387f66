// Copyright (c) 2026 The Advancing_front_meshing project.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s): The Advancing_front_meshing team
//
// What the command-line tools (remesh, mesh_implicit, mesh_isosurface) share: the two kinds of
// errors and the one-line messages, the options of the mesher and their checks, the temporary
// output file, the progress line, the quality tap on the output stream, the mesh writer, the
// start of the statistics line and the guarded main. Each tool defines `afm_tool::tool`, its
// name in messages and temporary file names.

#ifndef AFM_EXAMPLES_TOOL_SUPPORT_H
#define AFM_EXAMPLES_TOOL_SUPPORT_H

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>

#include <CGAL/Advancing_front_meshing/Mesh_quality.h>
#include <CGAL/Advancing_front_meshing/Meshing_error.h>
#include <CGAL/Advancing_front_meshing/Meshing_statistics.h>

#include <algorithm>
#include <array>
#include <cctype>
#include <cerrno>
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
#include <limits>
#include <sstream>
#include <string>
#include <unordered_map>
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

namespace afm_tool {

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef K::Point_3 Point_3;
typedef CGAL::Surface_mesh<Point_3> Mesh;
namespace AFM = CGAL::Advancing_front_meshing;

const double pi = 3.14159265358979323846;

// the tool's name, for messages and temporary file names (defined by each tool)
extern const char* const tool;

// ----------------------------------------------------------------------------------------------
// Errors
// ----------------------------------------------------------------------------------------------

// An error of the caller: bad option or parameter (exit code 2).
struct Usage_error {
  std::string message;
};
// Any other error: bad input, no surface, failed meshing, I/O (exit code 1).
struct Run_error {
  std::string message;
};

// Messages must fit on one line (CGAL's own exceptions span several).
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

inline std::string lower(std::string s) {
  for (char& c : s)
    c = char(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

// the extension of `path`, in lower case ("" if none)
inline std::string lower_extension(const std::string& path) {
  const std::size_t slash = path.find_last_of("/\\");
  const std::size_t dot = path.find_last_of('.');
  if (dot == std::string::npos || (slash != std::string::npos && dot < slash))
    return "";
  return lower(path.substr(dot));
}

// ----------------------------------------------------------------------------------------------
// Command line
// ----------------------------------------------------------------------------------------------

inline double parse_number(const std::string& option, const char* text) {
  errno = 0;
  char* end = nullptr;
  const double v = std::strtod(text, &end);
  if (end == text || *end != '\0' || errno == ERANGE || !std::isfinite(v))
    throw Usage_error{option + " expects a finite number, got '" + text + "'"};
  return v;
}

// an integer option in [lo, hi]; `what` completes "<option> must be ..."
inline int parse_integer(const std::string& option, const char* text, double lo, double hi,
                         const std::string& what) {
  const double v = parse_number(option, text);
  if (v != std::floor(v) || v < lo || v > hi)
    throw Usage_error{option + " must be " + what + ", got '" + text + "'"};
  return int(v);
}

inline std::string number_text(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

// The options every tool passes to the mesher.
struct Mesher_options {
  std::string output;
  double rho = 0.5;
  double eta = 1.2;
  bool flips = true;
  bool stream = false;
  bool quiet = false;
  bool certify = false;
  bool has_min_edge = false, has_max_edge = false;
  double min_edge = 0, max_edge = 0;

  // the named-parameter values of the edge-length clamps (unset: the library's defaults)
  double minimum_edge_length() const { return has_min_edge ? min_edge : 0.; }
  double maximum_edge_length() const {
    return has_max_edge && max_edge > 0 ? max_edge : std::numeric_limits<double>::infinity();
  }
};

// Consumes the option `a` if it is one of Mesher_options' (`value` returns the next argument
// or throws); returns false for any other option.
inline bool parse_mesher_option(const std::string& a, const std::function<const char*()>& value,
                                Mesher_options& opt) {
  if (a == "--rho")
    opt.rho = parse_number(a, value());
  else if (a == "--eta")
    opt.eta = parse_number(a, value());
  else if (a == "--no-flips")
    opt.flips = false;
  else if (a == "--stream")
    opt.stream = true;
  else if (a == "--quiet")
    opt.quiet = true;
  else if (a == "--certify-error")
    opt.certify = true;
  else if (a == "--min-edge") {
    opt.min_edge = parse_number(a, value());
    opt.has_min_edge = true;
  } else if (a == "--max-edge") {
    opt.max_edge = parse_number(a, value());
    opt.has_max_edge = true;
  } else
    return false;
  return true;
}

// Checks the ranges of the mesher's options (the library checks them too; checking here gives
// usage errors) and the output format.
inline void check_mesher_options(Mesher_options& opt) {
  // 2.0944 is 2pi/3 rounded as the usage shows it: values up to it mean 2pi/3
  if (opt.rho > 2 * pi / 3 && opt.rho <= 2.0944)
    opt.rho = 2 * pi / 3;
  if (!(opt.rho > 0 && opt.rho <= 2 * pi / 3 + 1e-12))
    throw Usage_error{"--rho must be in (0, 2pi/3] = (0, 2.0944], got " + number_text(opt.rho)};
  if (!(opt.eta > 1 && opt.eta < 2))
    throw Usage_error{"--eta must be in (1, 2), got " + number_text(opt.eta)};
  if (opt.has_min_edge && !(opt.min_edge >= 0))
    throw Usage_error{"--min-edge must be >= 0, got " + number_text(opt.min_edge)};
  if (opt.has_max_edge && !(opt.max_edge >= 0))
    throw Usage_error{"--max-edge must be >= 0, got " + number_text(opt.max_edge)};
  if (opt.has_min_edge && opt.has_max_edge && opt.max_edge > 0 && opt.min_edge > opt.max_edge)
    throw Usage_error{"--min-edge must not exceed --max-edge"};

  const std::string out_ext = lower_extension(opt.output);
  if (opt.stream) {
    if (out_ext != ".sma")
      throw Usage_error{"--stream writes the .sma streaming format: OUTPUT must end in .sma"};
    if (opt.certify)
      throw Usage_error{"--certify-error needs the output mesh in memory: not with --stream"};
  } else if (out_ext == ".sma") {
    throw Usage_error{".sma output needs --stream"};
  } else if (out_ext != ".off" && out_ext != ".obj" && out_ext != ".ply") {
    throw Usage_error{"unsupported output format '" + out_ext +
                      "' (expected .off, .obj, .ply, or .sma with --stream)"};
  }
}

// ----------------------------------------------------------------------------------------------
// Temporary output file: written next to OUTPUT, renamed on success, removed otherwise
// (also on SIGINT/SIGTERM).
// ----------------------------------------------------------------------------------------------

inline char* temporary_path_buffer() {
  static char path[4096] = {0};
  return path;
}
constexpr std::size_t temporary_path_capacity = 4096;

extern "C" inline void afm_tool_remove_temporary_and_exit(int sig) {
  char* path = temporary_path_buffer();
  if (path[0] != '\0')
    std::remove(path);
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
    if (path_.size() < temporary_path_capacity) {
      std::strcpy(temporary_path_buffer(), path_.c_str());
      std::signal(SIGINT, afm_tool_remove_temporary_and_exit);
      std::signal(SIGTERM, afm_tool_remove_temporary_and_exit);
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
    temporary_path_buffer()[0] = '\0';
  }
  Temporary_output(const Temporary_output&) = delete;
  Temporary_output& operator=(const Temporary_output&) = delete;

  const std::string& path() const { return path_; }

  void commit() {
    if (std::rename(path_.c_str(), final_.c_str()) != 0)
      throw Run_error{"cannot rename the temporary output to '" + final_ +
                      "': " + std::strerror(errno)};
    committed_ = true;
    temporary_path_buffer()[0] = '\0';
  }

private:
  std::string final_, path_;
  bool committed_ = false;
};

// ----------------------------------------------------------------------------------------------
// Progress on standard error
// ----------------------------------------------------------------------------------------------

struct Progress_state {
  bool enabled = true;
  bool tty = false;
  bool line_open = false; // a \r-updated line is on the terminal
  int last_decile = -1;
  std::chrono::steady_clock::time_point last_print;
  // what the tool's first phase (Phase::CURVATURE) does
  const char* first_phase = "curvature";
};

// One progress display per process; guarded_main() closes an open progress line before an error.
inline Progress_state& progress_state() {
  static Progress_state s;
  return s;
}

inline const char* phase_name(const Progress_state& s, AFM::Phase p) {
  switch (p) {
  case AFM::Phase::CURVATURE:
    return s.first_phase;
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

// A model of the visitor of Meshing_statistics.h. Copies share the state, so the visitor may be
// passed by value.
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
      std::cerr << tool << ": " << phase_name(*s_, p) << "..." << std::flush;
      s_->line_open = true;
    }
  }
  void end_phase(AFM::Phase p, double seconds) {
    if (!s_->enabled)
      return;
    if (s_->tty)
      std::cerr << "\r\033[K";
    s_->line_open = false;
    std::cerr << tool << ": " << phase_name(*s_, p) << " done in " << std::fixed
              << std::setprecision(3) << seconds << " s" << std::defaultfloat << std::endl;
  }
  // `fraction` is an estimate (of the area covered), negative when unknown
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

// the progress visitor of a run: on standard error unless `quiet`
inline Progress_visitor make_progress_visitor(bool quiet) {
  Progress_state& s = progress_state();
  s.enabled = !quiet;
  s.tty = AFM_ISATTY(2) != 0;
  return Progress_visitor(&s);
}

// Ends a \r-updated progress line so that an error message starts on a line of its own.
inline void end_progress_line() {
  Progress_state& s = progress_state();
  if (s.line_open) {
    std::cerr << "\n";
    s.line_open = false;
  }
}

// ----------------------------------------------------------------------------------------------
// Streaming: a model of AdvancingFrontOutput that forwards everything to another controller (the
// .sma writer) and accumulates the triangle quality (and, if `distance` is set, the largest
// distance of the vertices to the surface) from the positions of the vertices that are still
// alive (a vertex is forgotten when it is finalized).
// ----------------------------------------------------------------------------------------------

template <class Next>
class Quality_tap {
public:
  explicit Quality_tap(Next& next) : next_(next) {}

  template <class Point, class Vector>
  void add_vertex(std::size_t i, const Point& p, const Vector& n) {
    const std::array<double, 3> a = {
        {CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z())}};
    live_[i] = a;
    const Point_3 q(a[0], a[1], a[2]);
    quality_.add_vertex(q);
    if (distance)
      max_distance_ = (std::max)(max_distance_, distance(q));
    next_.add_vertex(i, p, n);
  }
  void add_triangle(std::size_t i, std::size_t j, std::size_t k) {
    const Point_3 p = position(i), q = position(j), r = position(k);
    if (on_triangle)
      on_triangle(p, q, r);
    quality_.add_triangle(p, q, r);
    // every halfedge: min/max edge lengths are exact, the mean counts interior edges twice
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

  // distance of a vertex to the surface (if set)
  std::function<double(const Point_3&)> distance;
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
  std::unordered_map<std::size_t, std::array<double, 3>> live_;
  AFM::Quality_accumulator quality_;
  double max_distance_ = 0;
};

// ----------------------------------------------------------------------------------------------
// Output
// ----------------------------------------------------------------------------------------------

// Writes `mesh` to `path` in the format given by `ext` (.off, .obj, ASCII; .ply, binary).
inline void write_mesh(const Mesh& mesh, const std::string& path, const std::string& ext,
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

// The start of every tool's statistics line, "faces= vertices= time_s= samples=
// samples_trimmed= min_angle_deg= q_min= q_median= error_bound_pct=", without a line end.
inline void print_common_statistics(std::ostream& os, const AFM::Quality_report& q,
                                    double seconds, const AFM::Meshing_statistics& s,
                                    double diagonal) {
  os << "faces=" << q.faces << " vertices=" << q.vertices << std::fixed << std::setprecision(3)
     << " time_s=" << seconds << " samples=" << s.samples << " samples_trimmed=" << s.samples_trimmed
     << std::setprecision(2) << " min_angle_deg=" << q.min_angle_deg << std::setprecision(4)
     << " q_min=" << q.q_min << " q_median=" << q.q_median
     << " error_bound_pct=" << s.error_bound / diagonal * 100;
}

// ----------------------------------------------------------------------------------------------
// Main
// ----------------------------------------------------------------------------------------------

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

} // namespace afm_tool

#endif
