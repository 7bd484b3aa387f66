// Copyright (c) 2026 The Advancing_front_meshing project.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s): The Advancing_front_meshing team
//
// remesh INPUT OUTPUT [options]: remeshes a triangle mesh with the advancing-front mesher.
//
// Reads .off/.obj/.ply/.stl, checks the input (non-empty, triangles only, finite coordinates,
// manifold and orientable), remeshes it with CGAL::Advancing_front_meshing::remesh() (or, with
// --stream, streams the triangles to a .sma file while they are created), prints progress on
// standard error and ends with one line of key=value statistics on standard output.
// Any error gives one line "remesh: error: ..." on standard error and a non-zero exit code;
// the output is written to a temporary file renamed only on success.

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>

#include <CGAL/IO/polygon_soup_io.h>
#include <CGAL/Polygon_mesh_processing/orient_polygon_soup.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>

#include <CGAL/Advancing_front_meshing/Guidance_field.h>
#include <CGAL/Advancing_front_meshing/Mesh_quality.h>
#include <CGAL/Advancing_front_meshing/Meshing_error.h>
#include <CGAL/Advancing_front_meshing/Meshing_statistics.h>
#include <CGAL/Advancing_front_meshing/Sma_stream_output.h>
#include <CGAL/Advancing_front_meshing/Triangle_mesh_surface.h>
#include <CGAL/Advancing_front_meshing/mesh_surface.h>
#include <CGAL/Advancing_front_meshing/parameters.h>
#include <CGAL/Advancing_front_meshing/remesh.h>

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
#include <iomanip>
#include <iostream>
#include <limits>
#include <sstream>
#include <string>
#include <unordered_map>
#include <vector>

#ifdef _WIN32
#include <io.h>
#include <process.h>
#define AFM_ISATTY(fd) _isatty(fd)
#define AFM_GETPID() _getpid()
#else
#include <unistd.h>
#define AFM_ISATTY(fd) isatty(fd)
#define AFM_GETPID() getpid()
#endif

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef K::Point_3 Point_3;
typedef CGAL::Surface_mesh<Point_3> Mesh;

namespace AFM = CGAL::Advancing_front_meshing;
namespace P = CGAL::Advancing_front_meshing::parameters;
namespace PMP = CGAL::Polygon_mesh_processing;

namespace {

const double pi = 3.14159265358979323846;

// ----------------------------------------------------------------------------------------------
// Errors
// ----------------------------------------------------------------------------------------------

// An error of the caller: bad option or parameter (exit code 2).
struct Usage_error {
  std::string message;
};
// Any other error: bad input, failed meshing, I/O (exit code 1).
struct Run_error {
  std::string message;
};

// Messages must fit on one line (CGAL's own exceptions span several).
std::string one_line(std::string s) {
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

const char* usage_text =
    "usage: remesh INPUT OUTPUT [options]\n"
    "\n"
    "Remeshes the triangle mesh INPUT (.off, .obj, .ply, .stl) with the advancing-front mesher\n"
    "of CGAL::Advancing_front_meshing and writes the result to OUTPUT (.off, .obj, .ply; .sma\n"
    "with --stream). Ends with one line of statistics:\n"
    "  faces= vertices= time_s= samples= samples_trimmed= min_angle_deg= q_min= q_median=\n"
    "  error_bound_pct=\n"
    "(q = 2 inradius/circumradius; error_bound_pct = a-priori Hausdorff bound in percent of the\n"
    "input's bounding-box diagonal), and certified_error_bound_pct= with --certify-error.\n"
    "\n"
    "options:\n"
    "  --rho R         angle subtended by an ideal edge on the osculating circle, in (0, 2pi/3]\n"
    "                  (default 0.5; 2.0944 is taken as 2pi/3); smaller gives smaller triangles\n"
    "                  and a smaller error\n"
    "  --eta E         maximum ratio of adjacent edge lengths, in (1, 2) (default 1.2)\n"
    "  --no-flips      do not improve the worst triangles by edge flips behind the fronts\n"
    "  --stream        stream the triangles to OUTPUT (.sma, Isenburg-Lindstrom streaming mesh)\n"
    "                  while they are created instead of building the mesh in memory\n"
    "  --min-edge L    minimum edge length (>= 0)\n"
    "  --max-edge L    maximum edge length (>= 0)\n"
    "  --max-error-pct P  absolute error target in percent of the input's bounding-box diagonal\n"
    "                  (> 0): ideal edges deviate at most that much from the surface, and up\n"
    "                  to two more passes mesh again with smaller edges where the output's\n"
    "                  sampled two-sided deviation exceeds it (not with --stream); with a\n"
    "                  large --rho (up to 2.0944) the sizes follow the absolute error only\n"
    "  --ring K        ring size of the curvature estimation by jet fitting (integer >= 1)\n"
    "  --certify-error also prove a bound of the two-sided Hausdorff distance between INPUT and\n"
    "                  OUTPUT (certified_error_bound_pct=; the a-priori bound assumes that the\n"
    "                  input's curvature estimate holds at the scale of the output's edges,\n"
    "                  creases and thin tips of a polyhedral input can exceed it)\n"
    "  --quiet         no progress on standard error\n"
    "  -h, --help      print this help and exit\n"
    "\n"
    "exit codes: 0 success, 1 bad input or meshing failure, 2 bad command line\n";

// ----------------------------------------------------------------------------------------------
// Command line
// ----------------------------------------------------------------------------------------------

struct Options {
  std::string input, output;
  double rho = 0.5;
  double eta = 1.2;
  bool flips = true;
  bool stream = false;
  bool quiet = false;
  bool certify = false;
  bool has_min_edge = false, has_max_edge = false, has_ring = false;
  double min_edge = 0, max_edge = 0;
  double max_error_pct = 0; // 0: no absolute error target
  int ring = 3;
};

double parse_number(const std::string& option, const char* text) {
  errno = 0;
  char* end = nullptr;
  const double v = std::strtod(text, &end);
  if (end == text || *end != '\0' || errno == ERANGE || !std::isfinite(v))
    throw Usage_error{option + " expects a finite number, got '" + text + "'"};
  return v;
}

std::string lower_extension(const std::string& path) {
  const std::size_t slash = path.find_last_of("/\\");
  const std::size_t dot = path.find_last_of('.');
  if (dot == std::string::npos || (slash != std::string::npos && dot < slash))
    return "";
  std::string ext = path.substr(dot);
  for (char& c : ext)
    c = char(std::tolower(static_cast<unsigned char>(c)));
  return ext;
}

// Returns false if --help was asked for.
bool parse_command_line(int argc, char** argv, Options& opt) {
  std::vector<std::string> positional;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto value = [&]() -> const char* {
      if (i + 1 >= argc)
        throw Usage_error{a + " expects a value"};
      return argv[++i];
    };
    if (a == "-h" || a == "--help") {
      return false;
    } else if (a == "--rho") {
      opt.rho = parse_number(a, value());
    } else if (a == "--eta") {
      opt.eta = parse_number(a, value());
    } else if (a == "--no-flips") {
      opt.flips = false;
    } else if (a == "--stream") {
      opt.stream = true;
    } else if (a == "--quiet") {
      opt.quiet = true;
    } else if (a == "--certify-error") {
      opt.certify = true;
    } else if (a == "--min-edge") {
      opt.min_edge = parse_number(a, value());
      opt.has_min_edge = true;
    } else if (a == "--max-edge") {
      opt.max_edge = parse_number(a, value());
      opt.has_max_edge = true;
    } else if (a == "--max-error-pct") {
      opt.max_error_pct = parse_number(a, value());
      if (!(opt.max_error_pct > 0))
        throw Usage_error{"--max-error-pct must be > 0, got '" + std::string(argv[i]) + "'"};
    } else if (a == "--ring") {
      const std::string text = value();
      const double v = parse_number(a, text.c_str());
      if (v != std::floor(v) || v < 1 || v > 1000)
        throw Usage_error{"--ring must be an integer >= 1, got '" + text + "'"};
      opt.ring = int(v);
      opt.has_ring = true;
    } else if (a.size() > 1 && a[0] == '-') {
      throw Usage_error{"unknown option '" + a + "' (see --help)"};
    } else {
      positional.push_back(a);
    }
  }
  if (positional.size() != 2)
    throw Usage_error{"expected INPUT and OUTPUT, got " + std::to_string(positional.size()) +
                      " file argument(s) (see --help)"};
  opt.input = positional[0];
  opt.output = positional[1];

  // Parameter ranges (the library checks them too; checking here gives usage errors).
  auto str = [](double v) {
    std::ostringstream s;
    s << v;
    return s.str();
  };
  // 2.0944 is 2pi/3 rounded as the usage shows it: values up to it mean 2pi/3
  if (opt.rho > 2 * pi / 3 && opt.rho <= 2.0944)
    opt.rho = 2 * pi / 3;
  if (!(opt.rho > 0 && opt.rho <= 2 * pi / 3 + 1e-12))
    throw Usage_error{"--rho must be in (0, 2pi/3] = (0, 2.0944], got " + str(opt.rho)};
  if (!(opt.eta > 1 && opt.eta < 2))
    throw Usage_error{"--eta must be in (1, 2), got " + str(opt.eta)};
  if (opt.has_min_edge && !(opt.min_edge >= 0))
    throw Usage_error{"--min-edge must be >= 0, got " + str(opt.min_edge)};
  if (opt.has_max_edge && !(opt.max_edge >= 0))
    throw Usage_error{"--max-edge must be >= 0, got " + str(opt.max_edge)};
  if (opt.has_min_edge && opt.has_max_edge && opt.max_edge > 0 && opt.min_edge > opt.max_edge)
    throw Usage_error{"--min-edge must not exceed --max-edge"};

  const std::string in_ext = lower_extension(opt.input);
  if (in_ext != ".off" && in_ext != ".obj" && in_ext != ".ply" && in_ext != ".stl")
    throw Usage_error{"unsupported input format '" + in_ext +
                      "' (expected .off, .obj, .ply or .stl)"};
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
  return true;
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
    path_ = dir + "." + stem + ".remesh-tmp-" + std::to_string(long(AFM_GETPID())) + ext;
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
// Input
// ----------------------------------------------------------------------------------------------

// What an ASCII OFF file announces and what it holds, scanned line by line, to report truncated
// or malformed files precisely (CGAL's reader only says that it failed) and to detect files
// that CGAL's reader accepts although they hold fewer elements than their header announces.
struct Off_scan {
  bool checked = false; // false for variants this scan does not understand (binary, nOFF, 4OFF)
  std::size_t header_vertices = 0, header_faces = 0;
  std::string problem; // empty if the file is consistent with its header
};

Off_scan scan_off(const std::string& path) {
  Off_scan scan;
  std::ifstream in(path);
  if (!in)
    return scan;
  std::string line;
  std::size_t line_number = 0;
  auto next_line = [&](std::istringstream& ls) -> bool {
    while (std::getline(in, line)) {
      ++line_number;
      const std::size_t hash = line.find('#');
      if (hash != std::string::npos)
        line.erase(hash);
      if (line.find_first_not_of(" \t\r") == std::string::npos)
        continue;
      ls.clear();
      ls.str(line);
      return true;
    }
    return false;
  };
  std::istringstream ls;
  if (!next_line(ls))
    return scan;
  std::string keyword;
  ls >> keyword;
  if (keyword.size() < 3 || keyword.compare(keyword.size() - 3, 3, "OFF") != 0)
    return scan; // no header keyword: not checked
  if (keyword.find('n') != std::string::npos || keyword.find('4') != std::string::npos)
    return scan;
  std::string token;
  if (ls >> token && token == "BINARY")
    return scan;
  std::vector<std::string> counts;
  if (!token.empty())
    counts.push_back(token);
  while (counts.size() < 3) {
    while (counts.size() < 3 && ls >> token)
      counts.push_back(token);
    if (counts.size() < 3 && !next_line(ls))
      break;
  }
  if (counts.size() < 2) {
    scan.checked = true;
    scan.problem = "OFF header without vertex and face counts";
    return scan;
  }
  char* end = nullptr;
  const unsigned long long nv = std::strtoull(counts[0].c_str(), &end, 10);
  const bool nv_ok = end != counts[0].c_str() && *end == '\0';
  const unsigned long long nf = std::strtoull(counts[1].c_str(), &end, 10);
  const bool nf_ok = end != counts[1].c_str() && *end == '\0';
  scan.checked = true;
  if (!nv_ok || !nf_ok) {
    scan.problem = "OFF header has invalid vertex/face counts";
    return scan;
  }
  scan.header_vertices = std::size_t(nv);
  scan.header_faces = std::size_t(nf);
  for (std::size_t i = 0; i < scan.header_vertices; ++i) {
    if (!next_line(ls)) {
      scan.problem = "truncated OFF file: the header announces " + std::to_string(nv) +
                     " vertices, the file holds " + std::to_string(i);
      return scan;
    }
    for (int c = 0; c < 3; ++c) {
      if (!(ls >> token)) {
        scan.problem = "vertex " + std::to_string(i) + " (line " + std::to_string(line_number) +
                       ") has fewer than 3 coordinates";
        return scan;
      }
      const double x = std::strtod(token.c_str(), &end);
      if (end == token.c_str() || *end != '\0') {
        scan.problem = "vertex " + std::to_string(i) + " (line " + std::to_string(line_number) +
                       ") has a non-numeric coordinate '" + token + "'";
        return scan;
      }
      if (!std::isfinite(x)) {
        scan.problem = "vertex " + std::to_string(i) + " (line " + std::to_string(line_number) +
                       ") has a non-finite coordinate '" + token + "'";
        return scan;
      }
    }
  }
  for (std::size_t f = 0; f < scan.header_faces; ++f) {
    if (!next_line(ls)) {
      scan.problem = "truncated OFF file: the header announces " + std::to_string(nf) +
                     " faces, the file holds " + std::to_string(f);
      return scan;
    }
    long long k = -1;
    if (!(ls >> k) || k < 0) {
      scan.problem = "face " + std::to_string(f) + " (line " + std::to_string(line_number) +
                     ") does not start with a vertex count";
      return scan;
    }
    for (long long j = 0; j < k; ++j) {
      long long idx = -1;
      if (!(ls >> idx)) {
        scan.problem = "face " + std::to_string(f) + " (line " + std::to_string(line_number) +
                       ") has fewer vertex indices than announced";
        return scan;
      }
      if (idx < 0 || static_cast<unsigned long long>(idx) >= nv) {
        scan.problem = "face " + std::to_string(f) + " (line " + std::to_string(line_number) +
                       ") refers to vertex " + std::to_string(idx) + ", which does not exist";
        return scan;
      }
    }
  }
  return scan;
}

// Reads and checks the input; throws Run_error with a one-line reason.
void read_input(const std::string& path, Mesh& mesh) {
  {
    std::ifstream probe(path, std::ios::binary);
    if (!probe)
      throw Run_error{"cannot open input file '" + path + "'"};
  }
  const std::string ext = lower_extension(path);

  std::vector<Point_3> points;
  std::vector<std::vector<std::size_t>> polygons;
  bool read_ok = false;
  try {
    read_ok = CGAL::IO::read_polygon_soup(path, points, polygons, CGAL::parameters::verbose(false));
  } catch (const std::exception& e) {
    throw Run_error{"cannot read '" + path + "': " + e.what()};
  }
  if (ext == ".off") {
    const Off_scan scan = scan_off(path);
    if (scan.checked && !scan.problem.empty())
      throw Run_error{"cannot read '" + path + "': " + scan.problem};
    if (read_ok && scan.checked &&
        (points.size() != scan.header_vertices || polygons.size() != scan.header_faces))
      throw Run_error{"cannot read '" + path + "': the OFF header announces " +
                      std::to_string(scan.header_vertices) + " vertices and " +
                      std::to_string(scan.header_faces) + " faces, " +
                      std::to_string(points.size()) + " and " + std::to_string(polygons.size()) +
                      " were read"};
  }
  if (!read_ok)
    throw Run_error{"cannot read '" + path + "': malformed or truncated " + ext.substr(1) +
                    " file"};

  if (points.empty() || polygons.empty())
    throw Run_error{"empty mesh in '" + path + "' (" + std::to_string(points.size()) +
                    " vertices, " + std::to_string(polygons.size()) + " faces)"};
  for (std::size_t i = 0; i < points.size(); ++i) {
    const Point_3& p = points[i];
    if (!std::isfinite(p.x()) || !std::isfinite(p.y()) || !std::isfinite(p.z()))
      throw Run_error{"vertex " + std::to_string(i) +
                      " has a non-finite (NaN or infinite) coordinate"};
  }
  for (std::size_t f = 0; f < polygons.size(); ++f) {
    const std::vector<std::size_t>& poly = polygons[f];
    if (poly.size() != 3)
      throw Run_error{"non-triangle face: face " + std::to_string(f) + " has " +
                      std::to_string(poly.size()) + " vertices (triangulate the input first)"};
    for (std::size_t idx : poly)
      if (idx >= points.size())
        throw Run_error{"face " + std::to_string(f) + " refers to vertex " + std::to_string(idx) +
                        ", which does not exist"};
    if (poly[0] == poly[1] || poly[1] == poly[2] || poly[2] == poly[0])
      throw Run_error{"degenerate face: face " + std::to_string(f) + " uses a vertex twice"};
  }

  if (!PMP::is_polygon_soup_a_polygon_mesh(polygons)) {
    // An orientable manifold soup with inconsistently oriented faces is fixed by reorienting;
    // anything that needs duplicated vertices (edges with more than two faces, pinched
    // vertices, non-orientable surfaces) is rejected.
    const bool oriented = PMP::orient_polygon_soup(points, polygons);
    if (!oriented || !PMP::is_polygon_soup_a_polygon_mesh(polygons))
      throw Run_error{"non-manifold input: an edge has more than two faces, a vertex is "
                      "pinched, or the surface is not orientable"};
  }
  PMP::polygon_soup_to_polygon_mesh(points, polygons, mesh);
  if (mesh.number_of_faces() == 0)
    throw Run_error{"empty mesh in '" + path + "'"};
}

double bbox_diagonal(const Mesh& mesh) {
  CGAL::Bbox_3 box;
  for (Mesh::Vertex_index v : mesh.vertices())
    box += mesh.point(v).bbox();
  const double dx = box.xmax() - box.xmin(), dy = box.ymax() - box.ymin(),
               dz = box.zmax() - box.zmin();
  return std::sqrt(dx * dx + dy * dy + dz * dz);
}

// ----------------------------------------------------------------------------------------------
// Progress on standard error
// ----------------------------------------------------------------------------------------------

const char* phase_name(AFM::Phase p) {
  switch (p) {
  case AFM::Phase::CURVATURE:
    return "curvature";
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

// One progress display per process; main() closes an open progress line before an error.
Progress_state g_progress;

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
      std::cerr << "remesh: " << phase_name(p) << "..." << std::flush;
      s_->line_open = true;
    }
  }
  void end_phase(AFM::Phase p, double seconds) {
    if (!s_->enabled)
      return;
    if (s_->tty)
      std::cerr << "\r\033[K";
    s_->line_open = false;
    std::cerr << "remesh: " << phase_name(p) << " done in " << std::fixed << std::setprecision(3)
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
      std::cerr << "\r\033[Kremesh: triangulation: " << triangles << " triangles";
      if (fraction >= 0)
        std::cerr << " (" << int(std::min(fraction, 1.0) * 100) << "%)";
      std::cerr << std::flush;
      s_->line_open = true;
    } else if (fraction >= 0) {
      const int decile = int(std::min(fraction, 1.0) * 10);
      if (decile > s_->last_decile) {
        s_->last_decile = decile;
        std::cerr << "remesh: triangulation: " << decile * 10 << "% (" << triangles << " triangles)"
                  << std::endl;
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
// Streaming: a model of AdvancingFrontOutput that forwards everything to another controller (the
// .sma writer) and accumulates the triangle quality from the positions of the vertices that are
// still alive (a vertex is forgotten when it is finalized).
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
    quality_.add_vertex(Point_3(a[0], a[1], a[2]));
    next_.add_vertex(i, p, n);
  }
  void add_triangle(std::size_t i, std::size_t j, std::size_t k) {
    const Point_3 p = position(i), q = position(j), r = position(k);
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
};

// ----------------------------------------------------------------------------------------------
// Run
// ----------------------------------------------------------------------------------------------

struct Result {
  AFM::Meshing_statistics stats;
  AFM::Quality_report quality;
  double seconds = 0;
};

// Writes `mesh` to `path` in the format given by `ext` (.off, .obj, ASCII; .ply, binary).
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

template <class NamedParameters>
Result run(const Options& opt, const Mesh& in, const NamedParameters& np, Progress_visitor& visitor,
           const std::string& output_path) {
  Result result;
  const auto t0 = std::chrono::steady_clock::now();
  if (opt.stream) {
    std::ofstream os(output_path);
    if (!os)
      throw Run_error{"cannot create the output file next to '" + opt.output + "'"};
    AFM::Sma_stream_output<K> sma(os);
    Quality_tap<AFM::Sma_stream_output<K>> controller(sma);
    visitor.start_phase(AFM::Phase::CURVATURE);
    const auto tc = std::chrono::steady_clock::now();
    AFM::Triangle_mesh_surface<Mesh, K> surface(in, np);
    visitor.end_phase(AFM::Phase::CURVATURE,
                      std::chrono::duration<double>(std::chrono::steady_clock::now() - tc).count());
    result.stats = AFM::mesh_surface(surface, controller, np);
    result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    result.quality = controller.report();
    // as remesh() does: e_max of the final triangles (after the flips), times xi(rho)
    result.stats.error_bound =
        result.quality.max_edge * CGAL::to_double(AFM::Guidance_field<K>::xi(K::FT(opt.rho)));
    os.flush();
    if (!os)
      throw Run_error{"error while writing '" + opt.output + "'"};
    os.close();
  } else {
    Mesh out;
    result.stats = AFM::remesh(in, out, np);
    result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    if (out.number_of_faces() == 0)
      throw Run_error{"meshing produced no triangles"};
    result.quality = AFM::compute_quality(out);
    write_mesh(out, output_path, lower_extension(opt.output), opt.output);
  }
  if (result.quality.faces == 0)
    throw Run_error{"meshing produced no triangles"};
  return result;
}

int remesh_main(int argc, char** argv) {
  Options opt;
  if (!parse_command_line(argc, argv, opt)) {
    std::cout << usage_text;
    return 0;
  }

  Mesh in;
  read_input(opt.input, in);
  const double diagonal = bbox_diagonal(in);
  if (!(diagonal > 0))
    throw Run_error{"degenerate input: all vertices coincide"};

  g_progress.enabled = !opt.quiet;
  g_progress.tty = AFM_ISATTY(2) != 0;
  Progress_visitor visitor(&g_progress);

  // Parameters not given on the command line keep the library's defaults.
  const double min_edge = opt.has_min_edge ? opt.min_edge : 0.;
  const double max_edge =
      opt.has_max_edge && opt.max_edge > 0 ? opt.max_edge : std::numeric_limits<double>::infinity();
  auto np = P::combine(P::rho(opt.rho), P::eta(opt.eta), P::edge_flips(opt.flips),
                       P::minimum_edge_length(min_edge), P::maximum_edge_length(max_edge),
                       P::curvature_ring_size(opt.ring),
                       P::max_error(opt.max_error_pct / 100. * diagonal),
                       P::certify_error_bound(opt.certify), P::visitor(visitor));

  Temporary_output tmp(opt.output);
  Result r = run(opt, in, np, visitor, tmp.path());
  visitor.close_line();
  tmp.commit();

  const double error_bound_pct = r.stats.error_bound / diagonal * 100;
  if (!opt.quiet)
    std::cerr << "remesh: wrote " << opt.output << std::endl;
  std::cout << "faces=" << r.quality.faces << " vertices=" << r.quality.vertices << std::fixed
            << std::setprecision(3) << " time_s=" << r.seconds << " samples=" << r.stats.samples
            << " samples_trimmed=" << r.stats.samples_trimmed << std::setprecision(2)
            << " min_angle_deg=" << r.quality.min_angle_deg << std::setprecision(4)
            << " q_min=" << r.quality.q_min << " q_median=" << r.quality.q_median
            << " error_bound_pct=" << error_bound_pct;
  if (opt.certify)
    std::cout << " certified_error_bound_pct=" << r.stats.certified_error_bound / diagonal * 100;
  std::cout << std::endl;
  return 0;
}

// Ends a \r-updated progress line so that an error message starts on a line of its own.
void end_progress_line() {
  if (g_progress.line_open) {
    std::cerr << "\n";
    g_progress.line_open = false;
  }
}

} // namespace

int main(int argc, char** argv) {
  try {
    return remesh_main(argc, argv);
  } catch (const Usage_error& e) {
    std::cerr << "remesh: error: " << one_line(e.message) << std::endl;
    return 2;
  } catch (const Run_error& e) {
    end_progress_line();
    std::cerr << "remesh: error: " << one_line(e.message) << std::endl;
  } catch (const AFM::Meshing_error& e) {
    end_progress_line();
    std::cerr << "remesh: error: " << one_line(e.what()) << std::endl;
    if (e.code() == AFM::Error_code::INVALID_PARAMETER)
      return 2;
  } catch (const std::bad_alloc&) {
    end_progress_line();
    std::cerr << "remesh: error: out of memory" << std::endl;
  } catch (const std::exception& e) {
    end_progress_line();
    std::cerr << "remesh: error: " << one_line(e.what()) << std::endl;
  } catch (...) {
    end_progress_line();
    std::cerr << "remesh: error: unknown exception" << std::endl;
  }
  return 1;
}
