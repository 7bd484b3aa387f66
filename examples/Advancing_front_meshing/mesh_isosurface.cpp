// Copyright (c) 2026 The Advancing_front_meshing project.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s): The Advancing_front_meshing team
//
// mesh_isosurface VOLUME ISOVALUE OUTPUT [options]: meshes an isosurface of a regular-grid volume
// with the advancing-front mesher.
//
// VOLUME is read with <CGAL/Advancing_front_meshing/read_volume.h> (.inr, .inr.gz, .nrrd, .nhdr,
// or raw with --dims and --type), reconstructed by tensor-product cubic splines
// (CGAL::Advancing_front_meshing::Regular_grid_volume: B-spline or Catmull-Rom), and its level
// set f = ISOVALUE is meshed directly with CGAL::Advancing_front_meshing::mesh_isosurface() (or,
// with --stream, streamed to a .sma file while the triangles are created). Progress goes to
// standard error and the run ends with one line of key=value statistics on standard output. Any
// error gives one line "mesh_isosurface: error: ..." on standard error and a non-zero exit code;
// the output is written to a temporary file renamed only on success.

#include <CGAL/Advancing_front_meshing/Regular_grid_volume.h>
#include <CGAL/Advancing_front_meshing/read_volume.h>

#include "isosurface_tool.h"

typedef CGAL::Advancing_front_meshing::Regular_grid_volume<float, afm_tool::K> Volume;

namespace {

using namespace afm_tool;

const char* usage_text =
    "usage: mesh_isosurface VOLUME ISOVALUE OUTPUT [options]\n"
    "\n"
    "Meshes the isosurface f = ISOVALUE of the regular-grid volume VOLUME (.inr, .inr.gz, .nrrd,\n"
    ".nhdr, or raw with --dims and --type), reconstructed by tensor-product cubic splines,\n"
    "directly with the advancing-front mesher of CGAL::Advancing_front_meshing (certified\n"
    "curvature sampling, isotopic boundaries, edge-length preserving projection) and writes the\n"
    "result to OUTPUT (.off, .obj, .ply; .sma with --stream). Ends with one line of statistics:\n"
    "  faces= vertices= time_s= samples= samples_trimmed= min_angle_deg= q_min= q_median=\n"
    "  error_bound_pct= q_p05= cells= leaves= uncertified= boundary_loops= seeds=\n"
    "  time_sampling_s= time_boundaries_s= time_seeds_s= time_guidance_field_s=\n"
    "  time_trimming_s= time_triangulation_s= time_flips_s= time_total_s= max_distance=\n"
    "(q = 2 inradius/circumradius; error_bound_pct = a-priori Hausdorff bound in percent of the\n"
    "output's bounding-box diagonal; cells = grid cells the surface may cross; leaves and\n"
    "uncertified = leaves of the certified octree; max_distance = largest |f - a| / |grad f|\n"
    "over the output vertices, divided by the bounding-box diagonal), and\n"
    "with --certify-error certified_error_bound_pct= proved_faces= proved_error_bound_pct=\n"
    "(the proved distance bound; the triangles whose a-priori bound the one-sheet certificate\n"
    "proves, and the largest of their bounds).\n"
    "\n"
    "options:\n"
    "  --spline S      reconstruction: bspline (C2, approximating; default) or catmull-rom (C1,\n"
    "                  interpolating)\n"
    "  --rho R         angle subtended by an ideal edge on the osculating circle, in (0, 2pi/3]\n"
    "                  (default 0.5); smaller gives smaller triangles and a smaller error\n"
    "  --eta E         maximum ratio of adjacent edge lengths, in (1, 2) (default 1.2)\n"
    "  --dims X Y Z    read VOLUME as a raw file of X*Y*Z samples (x fastest, little-endian, no\n"
    "                  header); needs --type\n"
    "  --type T        sample type of a raw file: uint8, int16, uint16 or float32 (also int8,\n"
    "                  int32, uint32, float64)\n"
    "  --spacing X Y Z distance between samples along x, y, z (> 0; default: the file's, 1 for\n"
    "                  raw files)\n"
    "  --inside I      which side is the inside: above (values above ISOVALUE, the CT convention;\n"
    "                  default) or below; the normals point outwards\n"
    "  --depth D       maximum depth of the certified octree per grid cell, integer in [0, 30]\n"
    "                  (default 10)\n"
    "  --min-edge L    minimum edge length (>= 0)\n"
    "  --max-edge L    maximum edge length (>= 0)\n"
    "  --max-error E   absolute error target (> 0, in the coordinates of the output): ideal\n"
    "                  edges deviate at most E from the surface, and up to two more passes\n"
    "                  mesh again with smaller edges where the a-priori bound exceeds it (not\n"
    "                  with --stream: a stream is meshed once); with a large --rho (up to\n"
    "                  2.0944) the sizes follow the absolute error only\n"
    "  --no-flips      do not improve the worst triangles by edge flips behind the fronts\n"
    "  --stream        stream the triangles to OUTPUT (.sma, Isenburg-Lindstrom streaming mesh)\n"
    "                  while they are created instead of building the mesh in memory\n"
    "  --certify-error also prove a bound of the distance from OUTPUT to the level set by\n"
    "                  interval arithmetic (certified_error_bound_pct=; one-sided: mesh to\n"
    "                  surface; not with --stream)\n"
    "  --quiet         no progress on standard error\n"
    "  -h, --help      print this help and exit\n"
    "\n"
    "exit codes: 0 success, 1 bad volume, no surface or meshing failure, 2 bad command line\n";

// ----------------------------------------------------------------------------------------------
// Command line
// ----------------------------------------------------------------------------------------------

struct Options : Isosurface_options {
  std::string volume;
  double isovalue = 0;
  AFM::Spline_kind spline = AFM::Spline_kind::B_SPLINE;
  bool positive_inside = true;
  bool has_dims = false, has_type = false, has_spacing = false;
  std::array<std::size_t, 3> dims = {{0, 0, 0}};
  AFM::Volume_sample_type type = AFM::Volume_sample_type::UINT8;
  std::array<double, 3> spacing = {{1, 1, 1}};
};

bool is_volume_file_name(const std::string& path) {
  const std::string p = lower(path);
  for (const char* e : {".inr", ".inr.gz", ".nrrd", ".nhdr"}) {
    const std::string ext = e;
    if (p.size() >= ext.size() && p.compare(p.size() - ext.size(), ext.size(), ext) == 0)
      return true;
  }
  return false;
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
    } else if (a == "--spline") {
      const std::string s = lower(value());
      if (s == "bspline" || s == "b-spline")
        opt.spline = AFM::Spline_kind::B_SPLINE;
      else if (s == "catmull-rom" || s == "catmullrom")
        opt.spline = AFM::Spline_kind::CATMULL_ROM;
      else
        throw Usage_error{"--spline must be bspline or catmull-rom, got '" + s + "'"};
    } else if (parse_isosurface_option(a, value, opt)) {
    } else if (a == "--dims") {
      for (int k = 0; k < 3; ++k) {
        const std::string text = value();
        const double v = parse_number(a, text.c_str());
        if (v != std::floor(v) || v < 2 || v > 1e9)
          throw Usage_error{"--dims expects three integers >= 2, got '" + text + "'"};
        opt.dims[k] = std::size_t(v);
      }
      opt.has_dims = true;
    } else if (a == "--type") {
      const std::string t = value();
      if (!AFM::parse_volume_sample_type(t, opt.type))
        throw Usage_error{"--type must be uint8, int16, uint16 or float32 (or int8, int32, "
                          "uint32, float64), got '" +
                          t + "'"};
      opt.has_type = true;
    } else if (a == "--spacing") {
      for (int k = 0; k < 3; ++k) {
        opt.spacing[k] = parse_number(a, value());
        if (!(opt.spacing[k] > 0))
          throw Usage_error{"--spacing expects three positive numbers"};
      }
      opt.has_spacing = true;
    } else if (a == "--inside") {
      const std::string s = lower(value());
      if (s == "above")
        opt.positive_inside = true;
      else if (s == "below")
        opt.positive_inside = false;
      else
        throw Usage_error{"--inside must be above or below, got '" + s + "'"};
    } else if (a.size() > 1 && a[0] == '-' &&
               !(std::isdigit(static_cast<unsigned char>(a[1])) || a[1] == '.')) {
      throw Usage_error{"unknown option '" + a + "' (see --help)"};
    } else {
      positional.push_back(a); // also a negative ISOVALUE
    }
  }
  if (positional.size() != 3)
    throw Usage_error{"expected VOLUME, ISOVALUE and OUTPUT, got " +
                      std::to_string(positional.size()) + " argument(s) (see --help)"};
  opt.volume = positional[0];
  opt.isovalue = parse_number("ISOVALUE", positional[1].c_str());
  opt.output = positional[2];

  if (opt.has_dims != opt.has_type)
    throw Usage_error{"a raw volume needs both --dims and --type"};
  if (!opt.has_dims && !is_volume_file_name(opt.volume))
    throw Usage_error{"unknown volume format of '" + opt.volume +
                      "' (expected .inr, .inr.gz, .nrrd, .nhdr, or --dims and --type for a raw "
                      "file)"};
  check_mesher_options(opt);
  return true;
}

Volume read_input(const Options& opt, AFM::Volume_file_info& info) {
  AFM::Raw_volume_layout layout;
  if (opt.has_dims) {
    layout.dimensions = opt.dims;
    layout.type = opt.type;
    layout.spacing = opt.spacing;
  }
  Volume v = AFM::read_volume<float, K>(opt.volume, opt.has_dims ? &layout : nullptr, &info);
  if (opt.has_spacing && !opt.has_dims) // override the file's spacing
    v = Volume(v.dimensions(), v.samples(), opt.spacing, v.origin());
  v.set_spline(opt.spline);
  return v;
}

// "inr volume 64x64x64 of float32, spacing ..., values in [...]"
std::string describe(const Volume& v, const AFM::Volume_file_info& info) {
  std::ostringstream s;
  s << info.format << " volume " << v.dimensions()[0] << "x" << v.dimensions()[1] << "x"
    << v.dimensions()[2] << " of " << AFM::volume_sample_type_name(info.type) << ", spacing "
    << v.spacing()[0] << " " << v.spacing()[1] << " " << v.spacing()[2] << ", values in ["
    << v.min_sample() << ", " << v.max_sample() << "]";
  return s.str();
}

int tool_main(int argc, char** argv) {
  Options opt;
  if (!parse_command_line(argc, argv, opt)) {
    std::cout << usage_text;
    return 0;
  }
  Progress_visitor visitor = make_progress_visitor(opt.quiet);
  progress_state().first_phase = "sampling, boundaries and seeds";

  AFM::Volume_file_info info;
  const Volume field = read_input(opt, info);
  if (!(opt.isovalue > field.min_sample() && opt.isovalue < field.max_sample())) {
    std::ostringstream s;
    s << "isovalue " << opt.isovalue << " is outside the data range (" << field.min_sample() << ", "
      << field.max_sample() << ") of '" << opt.volume << "': no surface";
    throw Run_error{s.str()};
  }

  auto np = isosurface_parameters(opt, opt.positive_inside, visitor);

  Temporary_output tmp(opt.output);
  const Result r = run(opt, field, opt.isovalue, np, visitor, tmp.path());
  visitor.close_line();
  tmp.commit();

  const AFM::Isosurface_statistics& s = r.stats;
  if (!opt.quiet)
    std::cerr << tool << ": " << describe(field, info) << "; " << s.octree_leaves
              << " octree leaves (" << s.uncertified_nodes << " uncertified) in " << s.cells
              << " grid cells, " << s.boundary_loops << " boundary loop(s), " << s.seeds
              << " seed(s); wrote " << opt.output << std::endl;
  print_statistics(r);
  return 0;
}

} // namespace

int main(int argc, char** argv) { return afm_tool::guarded_main(tool_main, argc, argv); }

namespace afm_tool {
const char* const tool = "mesh_isosurface";
}
