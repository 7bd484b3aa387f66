// Copyright (c) 2026 The Advancing_front_meshing project.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s): The Advancing_front_meshing team
//
// mesh_implicit FUNCTION OUTPUT [options]: meshes a built-in implicit function with the
// advancing-front mesher.
//
// FUNCTION is one of the functions of <CGAL/Advancing_front_meshing/implicit_functions.h>
// (--list prints them). The level set is meshed directly with
// CGAL::Advancing_front_meshing::mesh_isosurface() (or, with --stream, streamed to a .sma file
// while the triangles are created); progress goes to standard error and the run ends with one
// line of key=value statistics on standard output. Any error gives one line
// "mesh_implicit: error: ..." on standard error and a non-zero exit code; the output is written
// to a temporary file renamed only on success.

#include <CGAL/Advancing_front_meshing/implicit_functions.h>

#include "isosurface_tool.h"

namespace IF = CGAL::Advancing_front_meshing::implicit_functions;

namespace {

using namespace afm_tool;

const char* usage_text =
    "usage: mesh_implicit FUNCTION OUTPUT [options]\n"
    "       mesh_implicit --list\n"
    "\n"
    "Meshes the level set of the built-in implicit function FUNCTION (see --list) directly\n"
    "with the advancing-front mesher of CGAL::Advancing_front_meshing (certified curvature\n"
    "sampling, isotopic boundaries, edge-length preserving projection) and writes the result to\n"
    "OUTPUT (.off, .obj, .ply; .sma with --stream). Ends with one line of statistics:\n"
    "  faces= vertices= time_s= samples= samples_trimmed= min_angle_deg= q_min= q_median=\n"
    "  error_bound_pct= q_p05= cells= leaves= uncertified= boundary_loops= seeds=\n"
    "  time_sampling_s= time_boundaries_s= time_seeds_s= time_guidance_field_s=\n"
    "  time_trimming_s= time_triangulation_s= time_flips_s= time_total_s= max_distance=\n"
    "(q = 2 inradius/circumradius; error_bound_pct = a-priori Hausdorff bound in percent of the\n"
    "output's bounding-box diagonal; cells = root cells the surface may cross; leaves and\n"
    "uncertified = leaves of the certified octree; max_distance = largest |f - a| / |grad f|\n"
    "over the output vertices, divided by the bounding-box diagonal), and\n"
    "with --certify-error certified_error_bound_pct= proved_faces= proved_error_bound_pct=\n"
    "(the proved distance bound; the triangles whose a-priori bound the one-sheet certificate\n"
    "proves, and the largest of their bounds).\n"
    "\n"
    "options:\n"
    "  --list          list the built-in functions (name, expected topology, description)\n"
    "  --rho R         angle subtended by an ideal edge on the osculating circle, in (0, 2pi/3]\n"
    "                  (default 0.5); smaller gives smaller triangles and a smaller error\n"
    "  --eta E         maximum ratio of adjacent edge lengths, in (1, 2) (default 1.2)\n"
    "  --isovalue A    mesh the level set f = A instead of the function's own isovalue\n"
    "  --depth D       maximum depth of the certified octree per root cell, integer in [0, 30]\n"
    "                  (default 10)\n"
    "  --no-flips      do not improve the worst triangles by edge flips behind the fronts\n"
    "  --stream        stream the triangles to OUTPUT (.sma, Isenburg-Lindstrom streaming mesh)\n"
    "                  while they are created instead of building the mesh in memory\n"
    "  --min-edge L    minimum edge length (>= 0)\n"
    "  --max-edge L    maximum edge length (>= 0)\n"
    "  --max-error E   absolute error target (> 0, in the coordinates of the output): ideal\n"
    "                  edges deviate at most E from the surface, and up to two more passes\n"
    "                  mesh again with smaller edges where the a-priori bound exceeds it (not\n"
    "                  with --stream: a stream is meshed once); with a large --rho (up to\n"
    "                  2.0944) the sizes follow the absolute error only\n"
    "  --certify-error also prove a bound of the distance from OUTPUT to the level set by\n"
    "                  interval arithmetic (certified_error_bound_pct=; one-sided: mesh to\n"
    "                  surface; not with --stream)\n"
    "  --quiet         no progress on standard error\n"
    "  -h, --help      print this help and exit\n"
    "\n"
    "exit codes: 0 success, 1 no surface or meshing failure, 2 bad command line\n";

// ----------------------------------------------------------------------------------------------
// Command line
// ----------------------------------------------------------------------------------------------

struct Options : Isosurface_options {
  std::string function;
  bool list = false;
  bool has_isovalue = false;
  double isovalue = 0;
};

std::string function_names() {
  std::string s;
  IF::for_each_function([&s](const auto& f) {
    if (!s.empty())
      s += ", ";
    s += f.name();
  });
  return s;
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
    } else if (parse_isosurface_option(a, value, opt)) {
    } else if (a == "--list") {
      opt.list = true;
    } else if (a == "--isovalue") {
      opt.isovalue = parse_number(a, value());
      opt.has_isovalue = true;
    } else if (a.size() > 1 && a[0] == '-') {
      throw Usage_error{"unknown option '" + a + "' (see --help)"};
    } else {
      positional.push_back(a);
    }
  }
  if (opt.list) {
    if (!positional.empty())
      throw Usage_error{"--list takes no file argument"};
    return true;
  }
  if (positional.size() != 2)
    throw Usage_error{"expected FUNCTION and OUTPUT, got " + std::to_string(positional.size()) +
                      " argument(s) (see --help)"};
  opt.function = positional[0];
  opt.output = positional[1];

  bool known = false;
  IF::for_each_function([&](const auto& f) { known = known || opt.function == f.name(); });
  if (!known)
    throw Usage_error{"unknown function '" + opt.function + "' (one of: " + function_names() + ")"};

  check_mesher_options(opt);
  return true;
}

void list_functions() {
  IF::for_each_function([](const auto& f) {
    const IF::Expected_topology t = f.topology();
    std::cout << std::left << std::setw(16) << f.name() << " components=" << t.components
              << " genus=" << t.genus << " boundary_loops=" << t.boundary_loops << "  "
              << f.description() << "\n";
  });
}

int tool_main(int argc, char** argv) {
  Options opt;
  if (!parse_command_line(argc, argv, opt)) {
    std::cout << usage_text;
    return 0;
  }
  if (opt.list) {
    list_functions();
    return 0;
  }

  Progress_visitor visitor = make_progress_visitor(opt.quiet);
  progress_state().first_phase = "sampling, boundaries and seeds";

  // one field type for all the built-in functions (the mesher is compiled once)
  const IF::Builtin_field<K> field(opt.function);
  const double isovalue = opt.has_isovalue ? opt.isovalue : field.isovalue();

  auto np = isosurface_parameters(opt, field.positive_inside(), visitor);

  Temporary_output tmp(opt.output);
  const Result r = run(opt, field, isovalue, np, visitor, tmp.path());
  visitor.close_line();
  tmp.commit();

  const AFM::Isosurface_statistics& s = r.stats;
  if (!opt.quiet)
    std::cerr << tool << ": " << s.octree_leaves << " octree leaves (" << s.uncertified_nodes
              << " uncertified) in " << s.cells << " root cells, " << s.boundary_loops
              << " boundary loop(s), " << s.seeds << " seed(s); wrote " << opt.output << std::endl;
  print_statistics(r);
  return 0;
}

} // namespace

int main(int argc, char** argv) { return afm_tool::guarded_main(tool_main, argc, argv); }

namespace afm_tool {
const char* const tool = "mesh_implicit";
}
