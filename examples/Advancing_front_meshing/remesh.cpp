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

#include <CGAL/IO/polygon_soup_io.h>
#include <CGAL/Polygon_mesh_processing/orient_polygon_soup.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>

#include <CGAL/Advancing_front_meshing/Guidance_field.h>
#include <CGAL/Advancing_front_meshing/Sma_stream_output.h>
#include <CGAL/Advancing_front_meshing/Triangle_mesh_surface.h>
#include <CGAL/Advancing_front_meshing/mesh_surface.h>
#include <CGAL/Advancing_front_meshing/parameters.h>
#include <CGAL/Advancing_front_meshing/remesh.h>

#include "tool_support.h"

namespace P = CGAL::Advancing_front_meshing::parameters;
namespace PMP = CGAL::Polygon_mesh_processing;

namespace {

using namespace afm_tool;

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

struct Options : Mesher_options {
  std::string input;
  bool has_ring = false;
  double max_error_pct = 0; // 0: no absolute error target
  int ring = 3;
};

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
    } else if (parse_mesher_option(a, value, opt)) {
    } else if (a == "--max-error-pct") {
      opt.max_error_pct = parse_number(a, value());
      if (!(opt.max_error_pct > 0))
        throw Usage_error{"--max-error-pct must be > 0, got '" + std::string(argv[i]) + "'"};
    } else if (a == "--ring") {
      opt.ring = parse_integer(a, value(), 1, 1000, "an integer >= 1");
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

  check_mesher_options(opt);
  const std::string in_ext = lower_extension(opt.input);
  if (in_ext != ".off" && in_ext != ".obj" && in_ext != ".ply" && in_ext != ".stl")
    throw Usage_error{"unsupported input format '" + in_ext +
                      "' (expected .off, .obj, .ply or .stl)"};
  return true;
}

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
// Run
// ----------------------------------------------------------------------------------------------

struct Result {
  AFM::Meshing_statistics stats;
  AFM::Quality_report quality;
  double seconds = 0;
};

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

  Progress_visitor visitor = make_progress_visitor(opt.quiet);

  // Parameters not given on the command line keep the library's defaults.
  auto np = P::combine(P::rho(opt.rho), P::eta(opt.eta), P::edge_flips(opt.flips),
                       P::minimum_edge_length(opt.minimum_edge_length()),
                       P::maximum_edge_length(opt.maximum_edge_length()),
                       P::curvature_ring_size(opt.ring),
                       P::max_error(opt.max_error_pct / 100. * diagonal),
                       P::certify_error_bound(opt.certify), P::visitor(visitor));

  Temporary_output tmp(opt.output);
  Result r = run(opt, in, np, visitor, tmp.path());
  visitor.close_line();
  tmp.commit();

  if (!opt.quiet)
    std::cerr << "remesh: wrote " << opt.output << std::endl;
  print_common_statistics(std::cout, r.quality, r.seconds, r.stats, diagonal);
  if (opt.certify)
    std::cout << " certified_error_bound_pct=" << r.stats.certified_error_bound / diagonal * 100;
  std::cout << std::endl;
  return 0;
}

} // namespace

int main(int argc, char** argv) { return afm_tool::guarded_main(remesh_main, argc, argv); }

namespace afm_tool {
const char* const tool = "remesh";
}
