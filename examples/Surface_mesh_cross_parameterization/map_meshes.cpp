// Copyright (c) 2026 The Advancing_front_meshing project.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s): The Advancing_front_meshing team
//
// map_meshes M1 M2 --out PREFIX [options]: builds a continuous, bijective, piecewise-linear
// inter-surface map between two triangle meshes of the same topology with
// CGAL::Surface_mesh_cross_parameterization::compute_intersurface_map() and writes the meta-mesh
// embedded on both meshes (PREFIX_meta_on_1.off, PREFIX_meta_on_2.off: same vertex order, same
// faces) and the halfway morph PREFIX_morph_050.off.
//
// Landmarks: --landmarks FILE (lines "i j": vertex i of M1 corresponds to vertex j of M2,
// 0-based, '#' starts a comment) and/or --extremes N (the extreme vertices of both meshes
// along N fixed directions, for meshes in a common pose); missing ones are added automatically.
// All input checks (readable, manifold, triangle, connected, same genus and number of boundary
// loops, landmark indices in range and not repeated) run before any long work. Progress goes to
// standard error, one line of key=value statistics to standard output. Any error gives one line
// "map_meshes: error: ..." and a non-zero exit code; outputs are written to temporary files
// renamed only when everything succeeded.

#include "smcp_tool_support.h"

using namespace smcp_tool;

namespace {

void usage(std::ostream& os) {
  os << "usage: map_meshes M1 M2 --out PREFIX [options]\n\n"
        "Builds a continuous bijective piecewise-linear map between two triangle meshes of the\n"
        "same topology (consistent partitioning, constrained simplification, coarse-to-fine\n"
        "symmetric stretch optimization) and writes PREFIX_meta_on_1.off and\n"
        "PREFIX_meta_on_2.off, the meta-mesh embedded on each mesh (same vertex order, same\n"
        "faces: vertex k of one maps to vertex k of the other), and PREFIX_morph_050.off, the\n"
        "halfway morph. Ends with one line of statistics:\n"
        "  meta_vertices= meta_faces= time_s= stretch_efficiency= dirichlet= added_landmarks=\n"
        "  landmarks= base_stretch_efficiency= splits= accepted_moves= certificate=\n"
        "  time_partition_s= time_simplification_s= time_refinement_s=\n"
        "  time_final_optimization_s= time_certification_s=\n\n"
        "options:\n"
        "  --out PREFIX      output prefix (required)\n"
        "  --landmarks FILE  corresponding vertices, one pair \"i j\" per line (0-based vertex\n"
        "                    indices of M1 and M2; '#' starts a comment)\n"
        "  --extremes N      add the extreme vertices along N (<= 14) fixed directions\n"
        "                    (meshes in a common pose); default 6 without --landmarks\n"
        "  --keep-landmarks  keep the landmarks fixed during the whole optimization\n"
        "                    (default: they only initialize the map)\n"
        "  --iterations N    final optimization sweeps (default 3)\n"
        "  --frames K        write K morph frames PREFIX_morph_<100t>.off at t = k/(K-1)\n"
        "                    (2 <= K <= 101) instead of the halfway one only\n"
        "  -h, --help        this text\n";
}

int run(int argc, char** argv) {
  std::vector<std::string> pos;
  std::string landmark_file, prefix;
  int extremes = -1, iterations = 3, frames = 0;
  bool keep = false;
  Arguments args{argc, argv, 0};
  for (args.i = 1; args.i < argc; ++args.i) {
    const std::string a = argv[args.i];
    if (a == "-h" || a == "--help") {
      usage(std::cout);
      return 0;
    } else if (a == "--out") {
      prefix = args.value(a);
      if (prefix.empty())
        throw Tool_error{"--out needs a non-empty prefix", 2};
    } else if (a == "--landmarks")
      landmark_file = args.value(a);
    else if (a == "--extremes")
      extremes = args.integer(a, 0, 14);
    else if (a == "--keep-landmarks")
      keep = true;
    else if (a == "--iterations")
      iterations = args.integer(a, 0, 1000);
    else if (a == "--frames")
      frames = args.integer(a, 2, 101);
    else if (!a.empty() && a[0] == '-')
      throw Tool_error{"unknown option '" + a + "' (see --help)", 2};
    else
      pos.push_back(a);
  }
  if (pos.size() != 2)
    throw Tool_error{"expected two meshes M1 M2 (see --help)", 2};
  if (prefix.empty())
    throw Tool_error{"--out PREFIX is required (see --help)", 2};

  // every check before the long work
  Mesh m1 = read_mesh(pos[0]), m2 = read_mesh(pos[1]);
  const Topology t1 = topology(m1, pos[0]), t2 = topology(m2, pos[1]);
  if (t1.genus != t2.genus || t1.boundary_loops != t2.boundary_loops)
    throw Tool_error{"the meshes have different topology (genus " + std::to_string(t1.genus) +
                         " with " + std::to_string(t1.boundary_loops) +
                         " boundary loops vs genus " + std::to_string(t2.genus) + " with " +
                         std::to_string(t2.boundary_loops) + ")",
                     1};
  std::vector<std::pair<Vertex, Vertex>> landmarks;
  std::set<Vertex> used1, used2;
  if (!landmark_file.empty())
    read_index_file(landmark_file, [&](const std::string& where, std::istringstream& ls) {
      long i, j;
      std::string rest;
      if (!(ls >> i) || !(ls >> j) || (ls >> rest))
        throw Tool_error{where + "expected \"i j\"", 1};
      if (i < 0 || j < 0 || std::size_t(i) >= m1.number_of_vertices() ||
          std::size_t(j) >= m2.number_of_vertices())
        throw Tool_error{where + "vertex index out of range", 1};
      const Vertex a{Mesh::size_type(i)}, b{Mesh::size_type(j)};
      if (used1.count(a) || used2.count(b))
        throw Tool_error{where + "vertex " + std::to_string(used1.count(a) ? i : j) + " of M" +
                             (used1.count(a) ? "1" : "2") + " is already a landmark",
                         1};
      landmarks.emplace_back(a, b);
      used1.insert(a);
      used2.insert(b);
    });
  if (extremes < 0)
    extremes = landmark_file.empty() ? 6 : 0;
  static const std::array<std::array<double, 3>, 14> dirs = {
      {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}, {1, 1, 1},
       {-1, -1, 1}, {1, -1, -1}, {-1, 1, -1}, {1, 1, -1}, {-1, -1, -1}, {1, -1, 1}, {-1, 1, 1}}};
  for (int k = 0; k < extremes; ++k) {
    const Vertex a = extreme_vertex(m1, dirs[k], used1), b = extreme_vertex(m2, dirs[k], used2);
    used1.insert(a);
    used2.insert(b);
    landmarks.emplace_back(a, b);
  }

  Progress progress("map_meshes");
  const auto map = SMCP::compute_intersurface_map(
      m1, m2, landmarks,
      SMCP::parameters::keep_landmarks(keep, SMCP::parameters::visitor(
                                                 std::ref(progress),
                                                 CGAL::parameters::number_of_iterations(
                                                     iterations))));
  const SMCP::Mapping_statistics& st = map.statistics();
  const bool certified = map.certify().is_valid();
  if (!certified)
    throw Tool_error{"the bijectivity certificate of the map failed", 1};

  Outputs out;
  Mesh on1, on2;
  map.export_meta_mesh(on1, on2);
  out.write(on1, prefix + "_meta_on_1.off");
  out.write(on2, prefix + "_meta_on_2.off");
  SMCP::Morph<Mesh> morph(map);
  std::vector<int> percents;
  if (frames >= 2)
    for (int k = 0; k < frames; ++k)
      percents.push_back(int(std::lround(100.0 * k / (frames - 1))));
  else
    percents.push_back(50);
  for (int pc : percents) {
    Mesh f;
    morph.frame(pc / 100.0, f);
    std::ostringstream name;
    name << prefix << "_morph_" << std::setw(3) << std::setfill('0') << pc << ".off";
    out.write(f, name.str());
  }
  out.commit();
  std::cerr << "map_meshes: wrote " << prefix << "_meta_on_1.off, " << prefix
            << "_meta_on_2.off and " << percents.size() << " morph frame(s)" << std::endl;

  std::cout << std::setprecision(6) << "meta_vertices=" << st.meta_vertices
            << " meta_faces=" << st.meta_triangles << " time_s=" << st.time_total
            << " stretch_efficiency=" << st.stretch_efficiency
            << " dirichlet=" << st.dirichlet_energy
            << " added_landmarks=" << map.automatic_landmarks().size()
            << " landmarks=" << map.landmarks().size()
            << " base_stretch_efficiency=" << st.base_stretch_efficiency
            << " splits=" << st.splits[0] + st.splits[1] << " accepted_moves=" << st.accepted_moves
            << " certificate=" << (certified ? "ok" : "FAILED")
            << " time_partition_s=" << st.time_partition
            << " time_simplification_s=" << st.time_simplification
            << " time_refinement_s=" << st.time_refinement
            << " time_final_optimization_s=" << st.time_final_optimization
            << " time_certification_s=" << st.time_certification << std::endl;
  return 0;
}
} // namespace

int main(int argc, char** argv) {
  return main_wrapper("map_meshes", [&] { return run(argc, argv); });
}
