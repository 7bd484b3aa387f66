// Copyright (c) 2026 The Advancing_front_meshing project.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s): The Advancing_front_meshing team
//
// What the command-line tools of Surface_mesh_cross_parameterization share: strict mesh
// reading and the topology checks that run before any long work, extreme-vertex landmarks,
// all-or-nothing output files, the progress visitor and the error handling of main().

#ifndef SMCP_TOOL_SUPPORT_H
#define SMCP_TOOL_SUPPORT_H

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/connected_components.h>
#include <CGAL/Polygon_mesh_processing/bbox.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>
#include <CGAL/boost/graph/helpers.h>

#include <CGAL/Surface_mesh_cross_parameterization/compute_intersurface_map.h>
#include <CGAL/Surface_mesh_cross_parameterization/morph.h>
#include <CGAL/surface_mesh_cross_parameterization.h>

#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include <functional>
#include <utility>

namespace smcp_tool {

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef CGAL::Surface_mesh<K::Point_3> Mesh;
typedef Mesh::Vertex_index Vertex;
namespace SMCP = CGAL::Surface_mesh_cross_parameterization;
namespace PMP = CGAL::Polygon_mesh_processing;

struct Tool_error {
  std::string message;
  int code;
};

struct Topology {
  int genus = 0;
  int boundary_loops = 0;
};

inline Mesh read_mesh(const std::string& path) {
  Mesh m;
  {
    std::ifstream probe(path);
    if (!probe)
      throw Tool_error{"cannot open '" + path + "'", 1};
  }
  // the strict reader: a polygon soup is not repaired (repair would renumber the vertices the
  // landmark file refers to), so non-manifold or inconsistently oriented input is refused here
  if (!CGAL::IO::read_polygon_mesh(path, m) || m.is_empty())
    throw Tool_error{"cannot read '" + path +
                         "' as a manifold, consistently oriented polygon mesh",
                     1};
  if (!CGAL::is_triangle_mesh(m))
    throw Tool_error{"'" + path + "' is not a triangle mesh", 1};
  if (!CGAL::is_valid_polygon_mesh(m))
    throw Tool_error{"'" + path + "' is not a valid manifold mesh", 1};
  for (Vertex v : m.vertices()) {
    const auto& p = m.point(v);
    if (!std::isfinite(p.x()) || !std::isfinite(p.y()) || !std::isfinite(p.z()))
      throw Tool_error{"'" + path + "' has non-finite coordinates", 1};
  }
  return m;
}

inline Topology topology(Mesh& m, const std::string& path) {
  auto fcc = m.add_property_map<Mesh::Face_index, std::size_t>("f:map_meshes_cc").first;
  const std::size_t components = PMP::connected_components(m, fcc);
  m.remove_property_map(fcc);
  if (components != 1)
    throw Tool_error{"'" + path + "' has " + std::to_string(components) +
                         " connected components (a map needs one)",
                     1};
  for (Vertex v : m.vertices())
    if (m.is_isolated(v))
      throw Tool_error{"'" + path + "' has isolated vertices", 1};
  Topology t;
  std::set<Mesh::Halfedge_index> seen;
  for (Mesh::Halfedge_index h : m.halfedges())
    if (m.is_border(h) && !seen.count(h)) {
      ++t.boundary_loops;
      for (Mesh::Halfedge_index g : CGAL::halfedges_around_face(h, m))
        seen.insert(g);
    }
  const long chi = long(m.number_of_vertices()) - long(m.number_of_edges()) +
                   long(m.number_of_faces());
  t.genus = int((2 - chi - t.boundary_loops) / 2);
  return t;
}

// the vertex of m extreme in direction d once m's bounding box is mapped to [-1, 1]^3
inline Vertex extreme_vertex(const Mesh& m, const std::array<double, 3>& d, const std::set<Vertex>& used) {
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
  std::string tool;
  explicit Progress(std::string name) : tool(std::move(name)) {}
  std::chrono::steady_clock::time_point last = std::chrono::steady_clock::now();
  void start_phase(SMCP::Mapping_phase p) {
    static const char* names[] = {"partitioning", "simplifying", "refining and optimizing",
                                  "final optimization", "certifying"};
    std::cerr << tool << ": " << names[int(p)] << "..." << std::endl;
  }
  void end_phase(SMCP::Mapping_phase, double s) {
    std::cerr << tool << ":   done in " << std::fixed << std::setprecision(2) << s
              << " s" << std::defaultfloat << std::endl;
  }
  void refinement_progress(std::size_t done, std::size_t total) {
    const auto now = std::chrono::steady_clock::now();
    if (done == total || std::chrono::duration<double>(now - last).count() > 1.0) {
      last = now;
      std::cerr << tool << ":   " << done << " / " << total << " vertex splits"
                << std::endl;
    }
  }
};

// command-line parsing: the value of the option at argv[i] is argv[i + 1]
struct Arguments {
  int argc;
  char** argv;
  int i;
  std::string value(const std::string& name) {
    if (i + 1 >= argc)
      throw Tool_error{name + " needs a value", 2};
    return argv[++i];
  }
  int integer(const std::string& name, int lo, int hi) {
    const std::string s = value(name);
    char* end = nullptr;
    const long v = std::strtol(s.c_str(), &end, 10);
    if (s.empty() || *end != '\0' || v < lo || v > hi)
      throw Tool_error{name + " must be an integer in [" + std::to_string(lo) + ", " +
                           std::to_string(hi) + "] (got '" + s + "')",
                       2};
    return int(v);
  }
};

// a file of vertex indices, one record per line, '#' starts a comment: calls
// `record(where, line)` for every line that is not blank, `where` being "FILE:LINE: "
inline void read_index_file(
    const std::string& file,
    const std::function<void(const std::string&, std::istringstream&)>& record) {
  std::ifstream is(file);
  if (!is)
    throw Tool_error{"cannot open the landmark file '" + file + "'", 1};
  std::string line;
  int line_no = 0;
  while (std::getline(is, line)) {
    ++line_no;
    const std::size_t hash = line.find('#');
    if (hash != std::string::npos)
      line.erase(hash);
    if (line.find_first_not_of(" \t\r") == std::string::npos)
      continue;
    std::istringstream ls(line);
    record(file + ":" + std::to_string(line_no) + ": ", ls);
  }
}

// main(): runs `run` and turns every error into one line "<tool>: error: ..." and an exit code
inline int main_wrapper(const char* tool, const std::function<int()>& run) {
  try {
    return run();
  } catch (const Tool_error& e) {
    std::cerr << tool << ": error: " << e.message << std::endl;
    return e.code;
  } catch (const SMCP::Cross_parameterization_error& e) {
    std::cerr << tool << ": error: " << e.what() << std::endl;
    return 1;
  } catch (const std::bad_alloc&) {
    std::cerr << tool << ": error: out of memory" << std::endl;
    return 1;
  } catch (const std::exception& e) {
    std::cerr << tool << ": error: " << e.what() << std::endl;
    return 1;
  }
}

} // namespace smcp_tool

#endif // SMCP_TOOL_SUPPORT_H
