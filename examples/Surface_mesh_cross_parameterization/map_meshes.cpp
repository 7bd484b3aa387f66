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
// Path constraints: --paths FILE (one constraint per line, see --help: "landmarks a b ..." joins
// the landmarks a, b, ... by shortest edge paths on each mesh, "vertices i0 i1 ... | j0 j1 ..."
// gives the two vertex paths); --keep-paths keeps them mapped onto each other during the whole
// optimization (default: they only shape the initial map).
// All input checks (readable, manifold, triangle, connected, same genus and number of boundary
// loops, landmark indices in range and not repeated, path constraints well formed) run before any
// long work. Progress goes to
// standard error, one line of key=value statistics to standard output. Any error gives one line
// "map_meshes: error: ..." and a non-zero exit code; outputs are written to temporary files
// renamed only when everything succeeded.

#include "smcp_tool_support.h"

#include <algorithm>
#include <limits>
#include <queue>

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
        "  --paths FILE      path constraints, one per line ('#' starts a comment):\n"
        "                      landmarks a b [c ...]\n"
        "                        the landmarks a, b, ... (0-based indices in the landmark list:\n"
        "                        the --landmarks file in its order, then the --extremes) joined\n"
        "                        in this order by shortest edge paths on each mesh (avoiding the\n"
        "                        boundaries, the other landmarks and the earlier constraints)\n"
        "                      vertices i0 i1 ... | j0 j1 ...\n"
        "                        the vertex path i0 i1 ... of M1 and its partner j0 j1 ... of M2\n"
        "                        (0-based; consecutive vertices joined by an edge)\n"
        "                    the paths become paths of the partition; a constraint is split at\n"
        "                    the landmarks it passes through, and landmarks are added at its ends\n"
        "  --keep-paths      keep the path constraints mapped onto each other during the whole\n"
        "                    optimization, their ends fixed (default: they only initialize the\n"
        "                    map); needs --paths\n"
        "  --iterations N    final optimization sweeps (default 3)\n"
        "  --frames K        write K morph frames PREFIX_morph_<100t>.off at t = k/(K-1)\n"
        "                    (2 <= K <= 101) instead of the halfway one only\n"
        "  -h, --help        this text\n";
}

typedef std::vector<std::pair<std::vector<Vertex>, std::vector<Vertex>>> Path_constraints;

// the shortest edge path of m from a to b (Dijkstra on edge lengths) whose inner vertices are not
// in `avoid` and not on a boundary, and with no boundary edge; empty if there is none
std::vector<Vertex> shortest_edge_path(const Mesh& m, Vertex a, Vertex b,
                                       const std::set<Vertex>& avoid) {
  const std::size_t n = m.number_of_vertices();
  std::vector<double> d(n, std::numeric_limits<double>::infinity());
  std::vector<Vertex> parent(n);
  typedef std::pair<double, Vertex> Item;
  std::priority_queue<Item, std::vector<Item>, std::greater<Item>> q;
  d[std::size_t(a)] = 0;
  q.push({0., a});
  while (!q.empty()) {
    const Item it = q.top();
    q.pop();
    if (it.first > d[std::size_t(it.second)])
      continue;
    if (it.second == b)
      break;
    if (it.second != a && (avoid.count(it.second) || m.is_border(it.second)))
      continue; // (an inner vertex must not be one of these)
    for (Mesh::Halfedge_index h : CGAL::halfedges_around_source(it.second, m)) {
      if (m.is_border(h) || m.is_border(m.opposite(h)))
        continue;
      const Vertex w = m.target(h);
      const double nd =
          it.first + std::sqrt(CGAL::to_double(CGAL::squared_distance(m.point(it.second), m.point(w))));
      if (nd < d[std::size_t(w)]) {
        d[std::size_t(w)] = nd;
        parent[std::size_t(w)] = it.second;
        q.push({nd, w});
      }
    }
  }
  if (d[std::size_t(b)] == std::numeric_limits<double>::infinity())
    return {};
  std::vector<Vertex> path{b};
  while (path.back() != a)
    path.push_back(parent[std::size_t(path.back())]);
  std::reverse(path.begin(), path.end());
  return path;
}

// the --paths file (format in usage()); every error names the file and line
Path_constraints read_path_constraints(const std::string& file, const Mesh& m1, const Mesh& m2,
                                       const std::vector<std::pair<Vertex, Vertex>>& landmarks) {
  std::ifstream is(file);
  if (!is)
    throw Tool_error{"cannot open the path file '" + file + "'", 1};
  Path_constraints cs;
  std::set<Vertex> avoid[2], used[2]; // landmarks; vertices of the earlier constraints
  for (const auto& l : landmarks) {
    avoid[0].insert(l.first);
    avoid[1].insert(l.second);
  }
  std::string line;
  int line_no = 0;
  while (std::getline(is, line)) {
    ++line_no;
    const std::string where = file + ":" + std::to_string(line_no) + ": ";
    const std::size_t hash = line.find('#');
    if (hash != std::string::npos)
      line.erase(hash);
    std::istringstream ls(line);
    std::string kind;
    if (!(ls >> kind))
      continue;
    std::vector<Vertex> path[2];
    const Mesh* mesh[2] = {&m1, &m2};
    if (kind == "landmarks") {
      std::vector<long> ids;
      std::string tok;
      while (ls >> tok) {
        char* end = nullptr;
        const long id = std::strtol(tok.c_str(), &end, 10);
        if (tok.empty() || *end != '\0')
          throw Tool_error{where + "expected landmark indices after 'landmarks', got '" + tok + "'", 1};
        if (id < 0 || std::size_t(id) >= landmarks.size())
          throw Tool_error{where + "unknown landmark " + tok + " (there are " +
                               std::to_string(landmarks.size()) + ", 0-based)", 1};
        if (!ids.empty() && ids.back() == id)
          throw Tool_error{where + "landmark " + tok + " repeated", 1};
        ids.push_back(id);
      }
      if (ids.size() < 2)
        throw Tool_error{where + "expected at least two landmark indices", 1};
      for (int s = 0; s < 2; ++s) {
        std::set<Vertex> blocked = used[s];
        blocked.insert(avoid[s].begin(), avoid[s].end());
        for (std::size_t q = 0; q + 1 < ids.size(); ++q) {
          const auto& la = landmarks[std::size_t(ids[q])];
          const auto& lb = landmarks[std::size_t(ids[q + 1])];
          const Vertex a = s == 0 ? la.first : la.second, b = s == 0 ? lb.first : lb.second;
          const std::vector<Vertex> piece = shortest_edge_path(*mesh[s], a, b, blocked);
          if (piece.empty())
            throw Tool_error{where + "no edge path of M" + std::to_string(s + 1) +
                                 " joins landmarks " + std::to_string(ids[q]) + " and " +
                                 std::to_string(ids[q + 1]) +
                                 " away from the boundaries, the other landmarks and the earlier "
                                 "constraints", 1};
          path[s].insert(path[s].end(), piece.begin() + (path[s].empty() ? 0 : 1), piece.end());
          blocked.insert(piece.begin(), piece.end());
        }
      }
    } else if (kind == "vertices") {
      int s = 0;
      std::string tok;
      while (ls >> tok) {
        if (tok == "|") {
          if (++s > 1)
            throw Tool_error{where + "expected one '|' between the two vertex paths", 1};
          continue;
        }
        char* end = nullptr;
        const long id = std::strtol(tok.c_str(), &end, 10);
        if (tok.empty() || *end != '\0')
          throw Tool_error{where + "expected vertex indices, got '" + tok + "'", 1};
        if (id < 0 || std::size_t(id) >= mesh[s]->number_of_vertices())
          throw Tool_error{where + "vertex index " + tok + " of M" + std::to_string(s + 1) +
                               " out of range", 1};
        const Vertex x{Mesh::size_type(id)};
        if (!path[s].empty() && !CGAL::halfedge(path[s].back(), x, *mesh[s]).second)
          throw Tool_error{where + "vertices " + std::to_string(std::size_t(path[s].back())) +
                               " and " + tok + " of M" + std::to_string(s + 1) +
                               " are not joined by an edge", 1};
        path[s].push_back(x);
      }
      if (s != 1 || path[0].size() < 2 || path[1].size() < 2)
        throw Tool_error{where + "expected \"vertices i0 i1 ... | j0 j1 ...\" (two vertex paths of "
                                 "at least two vertices)", 1};
    } else
      throw Tool_error{where + "expected 'landmarks' or 'vertices', got '" + kind + "'", 1};
    // (the next constraints avoid this one and the neighbours of its inner vertices: they may
    // share its end landmarks only)
    for (int s = 0; s < 2; ++s)
      for (std::size_t q = 0; q < path[s].size(); ++q) {
        const Vertex x = path[s][q];
        used[s].insert(x);
        if (q > 0 && q + 1 < path[s].size())
          for (const Vertex y : CGAL::vertices_around_target(mesh[s]->halfedge(x), *mesh[s]))
            used[s].insert(y);
      }
    cs.emplace_back(path[0], path[1]);
  }
  return cs;
}

int run(int argc, char** argv) {
  std::vector<std::string> pos;
  std::string landmark_file, path_file, prefix;
  int extremes = -1, iterations = 3, frames = 0;
  bool keep = false, keep_paths = false;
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
    else if (a == "--paths")
      path_file = args.value(a);
    else if (a == "--keep-paths")
      keep_paths = true;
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
  if (keep_paths && path_file.empty())
    throw Tool_error{"--keep-paths needs --paths FILE (see --help)", 2};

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

  const Path_constraints constraints =
      path_file.empty() ? Path_constraints() : read_path_constraints(path_file, m1, m2, landmarks);

  Progress progress("map_meshes");
  const auto map = SMCP::compute_intersurface_map(
      m1, m2, landmarks,
      SMCP::parameters::keep_landmarks(
          keep, SMCP::parameters::keep_path_constraints(
                    keep_paths,
                    SMCP::parameters::path_constraints(
                        constraints,
                        SMCP::parameters::visitor(
                            std::ref(progress),
                            CGAL::parameters::number_of_iterations(iterations))))));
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
            << " path_constraints=" << constraints.size()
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
