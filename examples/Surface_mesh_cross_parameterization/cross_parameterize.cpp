// Copyright (c) 2026 The Advancing_front_meshing project.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s): The Advancing_front_meshing team
//
// cross_parameterize MESH1 MESH2 OUTPUT_PREFIX [options]: builds a bijective inter-surface map
// between two closed genus-0 triangle meshes with CGAL::Surface_mesh_cross_parameterization::
// compute_intersurface_map() and writes the meta-mesh embedded on both meshes and, on request,
// the frames of the morph between them.
//
// Landmarks: --landmarks FILE (lines "i j": vertex i of MESH1 corresponds to vertex j of MESH2,
// 0-based, '#' starts a comment) and/or --extremes N (the extreme vertices of both meshes
// along N fixed directions, for meshes in a common pose); missing ones are added automatically.
// Progress goes to standard error, one line of key=value statistics to standard output. Any
// error gives one line "cross_parameterize: error: ..." and a non-zero exit code; outputs are
// written to temporary files renamed only when everything succeeded.

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/IO/polygon_mesh_io.h>
#include <CGAL/Polygon_mesh_processing/bbox.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>
#include <CGAL/boost/graph/helpers.h>

#include <CGAL/Surface_mesh_cross_parameterization/compute_intersurface_map.h>
#include <CGAL/Surface_mesh_cross_parameterization/morph.h>
#include <CGAL/surface_mesh_cross_parameterization.h>

#include <array>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <set>
#include <sstream>
#include <string>
#include <vector>

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef CGAL::Surface_mesh<K::Point_3> Mesh;
typedef Mesh::Vertex_index Vertex;
namespace SMCP = CGAL::Surface_mesh_cross_parameterization;
namespace PMP = CGAL::Polygon_mesh_processing;

namespace {

struct Tool_error {
  std::string message;
  int code;
};

void usage(std::ostream& os) {
  os << "usage: cross_parameterize MESH1 MESH2 OUTPUT_PREFIX [options]\n\n"
        "Builds a continuous bijective piecewise-linear map between two closed genus-0 triangle\n"
        "meshes (consistent partitioning, constrained simplification, coarse-to-fine symmetric\n"
        "stretch optimization) and writes OUTPUT_PREFIX_on1.off and OUTPUT_PREFIX_on2.off, the\n"
        "meta-mesh embedded on each mesh (same connectivity: vertex k of one maps to vertex k of\n"
        "the other). Ends with one line of statistics:\n"
        "  landmarks= automatic_landmarks= meta_vertices= meta_triangles= stretch_efficiency=\n"
        "  dirichlet_energy= base_stretch_efficiency= splits= accepted_moves= certificate=\n"
        "  time_partition_s= time_simplification_s= time_refinement_s=\n"
        "  time_final_optimization_s= time_certification_s= time_total_s=\n\n"
        "options:\n"
        "  --landmarks FILE  corresponding vertices, one pair \"i j\" per line (0-based)\n"
        "  --extremes N      add the extreme vertices along N (<= 14) fixed directions\n"
        "                    (meshes in a common pose); default 6 if no --landmarks\n"
        "  --keep-landmarks  keep the landmarks fixed during the whole optimization\n"
        "  --iterations N    final optimization sweeps (default 3)\n"
        "  --frames K        also write K morph frames OUTPUT_PREFIX_morph_<k>.off (K >= 2)\n"
        "  -h, --help        this text\n";
}

Mesh read_mesh(const std::string& path) {
  Mesh m;
  {
    std::ifstream probe(path);
    if (!probe)
      throw Tool_error{"cannot open '" + path + "'", 1};
  }
  if (!PMP::IO::read_polygon_mesh(path, m) || m.is_empty())
    throw Tool_error{"cannot read a polygon mesh from '" + path + "'", 1};
  if (!CGAL::is_triangle_mesh(m))
    throw Tool_error{"'" + path + "' is not a triangle mesh", 1};
  return m;
}

// the vertex of m extreme in direction d once m's bounding box is mapped to [-1, 1]^3
Vertex extreme_vertex(const Mesh& m, const std::array<double, 3>& d, const std::set<Vertex>& used) {
  const CGAL::Bbox_3 b = PMP::bbox(m);
  auto unit = [](double x, double lo, double hi) { return hi > lo ? 2 * (x - lo) / (hi - lo) - 1 : 0.; };
  Vertex best;
  double best_s = -1e300;
  for (Vertex v : m.vertices()) {
    if (used.count(v))
      continue;
    const auto& p = m.point(v);
    const double s = unit(p.x(), b.xmin(), b.xmax()) * d[0] + unit(p.y(), b.ymin(), b.ymax()) * d[1] +
                     unit(p.z(), b.zmin(), b.zmax()) * d[2];
    if (s > best_s) {
      best_s = s;
      best = v;
    }
  }
  return best;
}

// all outputs are written to temporaries, renamed together on success
struct Outputs {
  std::vector<std::pair<std::string, std::string>> files; // (temporary, final)
  ~Outputs() {
    if (!committed)
      for (auto& f : files)
        std::remove(f.first.c_str());
  }
  void write(const Mesh& m, const std::string& path) {
    const std::string tmp = path + ".tmp";
    files.emplace_back(tmp, path);
    std::ofstream os(tmp);
    if (!os || !CGAL::IO::write_OFF(os, m, CGAL::parameters::stream_precision(17)) || !os.good())
      throw Tool_error{"cannot write '" + path + "'", 1};
  }
  void commit() {
    for (auto& f : files)
      if (std::rename(f.first.c_str(), f.second.c_str()) != 0)
        throw Tool_error{"cannot rename the temporary output to '" + f.second + "'", 1};
    committed = true;
  }
  bool committed = false;
};

struct Progress {
  std::chrono::steady_clock::time_point last = std::chrono::steady_clock::now();
  void start_phase(SMCP::Mapping_phase p) {
    static const char* names[] = {"partitioning", "simplifying", "refining and optimizing",
                                  "final optimization", "certifying"};
    std::cerr << "cross_parameterize: " << names[int(p)] << "..." << std::endl;
  }
  void end_phase(SMCP::Mapping_phase, double s) {
    std::cerr << "cross_parameterize:   done in " << std::fixed << std::setprecision(2) << s
              << " s" << std::defaultfloat << std::endl;
  }
  void refinement_progress(std::size_t done, std::size_t total) {
    const auto now = std::chrono::steady_clock::now();
    if (done == total || std::chrono::duration<double>(now - last).count() > 1.0) {
      last = now;
      std::cerr << "cross_parameterize:   " << done << " / " << total << " vertex splits"
                << std::endl;
    }
  }
};

int run(int argc, char** argv) {
  std::vector<std::string> pos;
  std::string landmark_file;
  int extremes = -1, iterations = 3, frames = 0;
  bool keep = false;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto value = [&](const std::string& name) -> std::string {
      if (i + 1 >= argc)
        throw Tool_error{name + " needs a value", 2};
      return argv[++i];
    };
    auto integer = [&](const std::string& name, int lo, int hi) {
      const std::string s = value(name);
      char* end = nullptr;
      const long v = std::strtol(s.c_str(), &end, 10);
      if (s.empty() || *end != '\0' || v < lo || v > hi)
        throw Tool_error{name + " must be an integer in [" + std::to_string(lo) + ", " +
                             std::to_string(hi) + "] (got '" + s + "')",
                         2};
      return int(v);
    };
    if (a == "-h" || a == "--help") {
      usage(std::cout);
      return 0;
    } else if (a == "--landmarks")
      landmark_file = value(a);
    else if (a == "--extremes")
      extremes = integer(a, 0, 14);
    else if (a == "--keep-landmarks")
      keep = true;
    else if (a == "--iterations")
      iterations = integer(a, 0, 1000);
    else if (a == "--frames") {
      frames = integer(a, 0, 10000);
      if (frames == 1)
        throw Tool_error{"--frames must be 0 or at least 2", 2};
    } else if (!a.empty() && a[0] == '-')
      throw Tool_error{"unknown option '" + a + "' (see --help)", 2};
    else
      pos.push_back(a);
  }
  if (pos.size() != 3)
    throw Tool_error{"expected MESH1 MESH2 OUTPUT_PREFIX (see --help)", 2};

  const Mesh m1 = read_mesh(pos[0]), m2 = read_mesh(pos[1]);
  std::vector<std::pair<Vertex, Vertex>> landmarks;
  std::set<Vertex> used1, used2;
  if (!landmark_file.empty()) {
    std::ifstream is(landmark_file);
    if (!is)
      throw Tool_error{"cannot open the landmark file '" + landmark_file + "'", 1};
    std::string line;
    int line_no = 0;
    while (std::getline(is, line)) {
      ++line_no;
      const std::size_t hash = line.find('#');
      if (hash != std::string::npos)
        line.erase(hash);
      std::istringstream ls(line);
      long i, j;
      std::string rest;
      if (!(ls >> i)) {
        if (line.find_first_not_of(" \t\r") == std::string::npos)
          continue;
        throw Tool_error{landmark_file + ":" + std::to_string(line_no) + ": expected \"i j\"", 1};
      }
      if (!(ls >> j) || (ls >> rest))
        throw Tool_error{landmark_file + ":" + std::to_string(line_no) + ": expected \"i j\"", 1};
      if (i < 0 || j < 0 || std::size_t(i) >= m1.number_of_vertices() ||
          std::size_t(j) >= m2.number_of_vertices())
        throw Tool_error{landmark_file + ":" + std::to_string(line_no) +
                             ": vertex index out of range",
                         1};
      landmarks.emplace_back(Vertex(Mesh::size_type(i)), Vertex(Mesh::size_type(j)));
      used1.insert(landmarks.back().first);
      used2.insert(landmarks.back().second);
    }
  }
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

  Progress progress;
  const auto map = SMCP::compute_intersurface_map(
      m1, m2, landmarks,
      SMCP::parameters::keep_landmarks(keep, SMCP::parameters::visitor(
                                                 std::ref(progress),
                                                 CGAL::parameters::number_of_iterations(
                                                     iterations))));
  const SMCP::Mapping_statistics& st = map.statistics();

  Outputs out;
  Mesh on1, on2;
  map.export_meta_mesh(on1, on2);
  out.write(on1, pos[2] + "_on1.off");
  out.write(on2, pos[2] + "_on2.off");
  if (frames >= 2) {
    SMCP::Morph<Mesh> morph(map);
    for (int k = 0; k < frames; ++k) {
      Mesh f;
      morph.frame(double(k) / double(frames - 1), f);
      out.write(f, pos[2] + "_morph_" + std::to_string(k) + ".off");
    }
  }
  out.commit();
  std::cerr << "cross_parameterize: wrote " << pos[2] << "_on1.off, " << pos[2] << "_on2.off"
            << (frames >= 2 ? " and " + std::to_string(frames) + " morph frames" : "")
            << std::endl;

  std::cout << std::setprecision(6) << "landmarks=" << map.landmarks().size()
            << " automatic_landmarks=" << map.automatic_landmarks().size()
            << " meta_vertices=" << st.meta_vertices << " meta_triangles=" << st.meta_triangles
            << " stretch_efficiency=" << st.stretch_efficiency
            << " dirichlet_energy=" << st.dirichlet_energy
            << " base_stretch_efficiency=" << st.base_stretch_efficiency
            << " splits=" << st.splits[0] + st.splits[1] << " accepted_moves=" << st.accepted_moves
            << " certificate=" << (map.certify().is_valid() ? "ok" : "FAILED")
            << " time_partition_s=" << st.time_partition
            << " time_simplification_s=" << st.time_simplification
            << " time_refinement_s=" << st.time_refinement
            << " time_final_optimization_s=" << st.time_final_optimization
            << " time_certification_s=" << st.time_certification
            << " time_total_s=" << st.time_total << std::endl;
  return 0;
}

} // namespace

int main(int argc, char** argv) {
  try {
    return run(argc, argv);
  } catch (const Tool_error& e) {
    std::cerr << "cross_parameterize: error: " << e.message << std::endl;
    return e.code;
  } catch (const SMCP::Cross_parameterization_error& e) {
    std::cerr << "cross_parameterize: error: " << e.what() << std::endl;
    return 1;
  } catch (const std::bad_alloc&) {
    std::cerr << "cross_parameterize: error: out of memory" << std::endl;
    return 1;
  } catch (const std::exception& e) {
    std::cerr << "cross_parameterize: error: " << e.what() << std::endl;
    return 1;
  }
}
