// Copyright (c) 2026 The Advancing_front_meshing project.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s): The Advancing_front_meshing team
//
// compute_intersurface_map() end to end on the pairs of CGAL's demo meshes that the issue
// names: bear vs bear_bis (near-isometric, genus 0), cow vs triceratops (genus 0, 6 landmarks),
// knot1 vs knot (genus 1), eight vs joint (genus 2, automatic landmarks added), lion-head vs
// mannequin-devil (one boundary each). Every map gets the full checks of
// smcp_map_test_support.h (bijectivity certificate, inverse image/preimage, meta-mesh areas,
// morph frames, attribute transfer, visitor), the automatic landmarks the genus needs, and a
// regression floor of the efficiency (about 80% of the value measured for that pair).
// Each pair is its own CTest test, so that the CI runs them in parallel.
// Usage: test_demo_pairs <directory of CGAL's demo meshes> <pair>
//   pair: bear | cow-triceratops | knot | eight-joint | lion-mannequin

#include <CGAL/Surface_mesh_cross_parameterization/compute_intersurface_map.h>
#include <CGAL/Surface_mesh_cross_parameterization/morph.h>
#include <CGAL/surface_mesh_cross_parameterization.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/bbox.h>
#include <CGAL/Polygon_mesh_processing/border.h>
#include <CGAL/Polygon_mesh_processing/locate.h>
#include <CGAL/Polygon_mesh_processing/measure.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/IO/OFF.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <functional>
#include <iostream>
#include <set>
#include <string>
#include <vector>

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef K::Point_3 Point;
typedef CGAL::Surface_mesh<Point> Mesh;
typedef Mesh::Vertex_index Vertex;
typedef Mesh::Face_index Face;
namespace SMCP = CGAL::Surface_mesh_cross_parameterization;
namespace PMP = CGAL::Polygon_mesh_processing;
typedef PMP::Face_location<Mesh, double> Location;

#include "smcp_test_support.h"

#include "smcp_map_test_support.h"

namespace {

struct Demo_pair {
  const char* name;
  const char* file1;
  const char* file2;
  std::size_t landmarks; // extreme vertices along the axes (then diagonals), none on a border
  int genus;
  // regression floor of the final stretch efficiency: about 80% of the value measured in
  // session 5 before the optimizer speed-up (bear 0.644, cow-triceratops 0.245, knot 0.667,
  // eight-joint 0.385) and after it (lion-mannequin 0.760)
  double floor;
};

const Demo_pair demo_pairs[] = {
    {"bear", "bear.off", "bear_bis.off", 6, 0, 0.52},
    {"cow-triceratops", "cow.off", "triceratops.off", 6, 0, 0.19},
    {"knot", "knot1.off", "knot.off", 6, 1, 0.53},
    {"eight-joint", "eight.off", "joint.off", 6, 2, 0.30},
    {"lion-mannequin", "lion-head.off", "mannequin-devil.off", 6, 0, 0.60}};

long euler_characteristic(const Mesh& m) {
  return long(m.number_of_vertices()) - long(m.number_of_edges()) + long(m.number_of_faces());
}

} // namespace

int main(int argc, char** argv) {
  if (argc < 3) {
    std::cerr << "usage: test_demo_pairs <directory of CGAL's demo meshes> <pair>" << std::endl;
    return 2;
  }
  const std::string data = argv[1], wanted = argv[2];
  std::cout.precision(4);
  bool found = false;
  for (const Demo_pair& p : demo_pairs) {
    if (wanted != p.name)
      continue;
    found = true;
    Mesh a, b;
    if (!read_off(data + "/" + p.file1, a) || !read_off(data + "/" + p.file2, b)) {
      CHECK(false, "cannot read " << p.file1 << " or " << p.file2 << " in " << data);
      break;
    }
    // the pair has the topology the issue says (closed iff no border; genus)
    std::vector<Mesh::Halfedge_index> cycles;
    PMP::extract_boundary_cycles(a, std::back_inserter(cycles));
    const long loops = long(cycles.size());
    CHECK(2 - 2 * p.genus - loops == euler_characteristic(a) &&
              euler_characteristic(a) == euler_characteristic(b),
          p.name << ": the inputs have genus " << p.genus);
    const auto lm = interior_extreme_landmarks(a, b, p.landmarks);
    const std::string name = std::string(p.file1) + " vs " + p.file2 + ", " +
                             std::to_string(p.landmarks) + " landmarks";
    // the full checks of one map (certificate, inverse, areas, morph, transfer, visitor)
    const Pair_map_result r = run_pair(name, a, b, lm, false);
    // the optimization: not worse than the recorded floor (the base map's efficiency is of the
    // coarse base meshes, not comparable); automatic landmarks only where the genus needs them
    const SMCP::Mapping_statistics& st = r.statistics;
    CHECK(st.stretch_efficiency >= p.floor,
          name << ": efficiency " << st.stretch_efficiency << " below the floor " << p.floor);
    // (base meshes without double edges need at least 7 vertices at genus 1, 10 at genus 2;
    // boundary loops get their own automatic landmarks, Section 3.3.4)
    const std::size_t minimum = p.genus == 0 ? 3 : p.genus == 1 ? 7 : 10;
    CHECK((p.genus > 0 || loops > 0 || r.automatic_landmarks == 0) && r.landmarks >= minimum,
          name << ": " << r.landmarks << " landmarks, " << r.automatic_landmarks << " automatic");
    std::cout << "  " << name << ": efficiency " << st.stretch_efficiency << " (floor " << p.floor
              << "), dirichlet " << st.dirichlet_energy << std::endl;
  }
  CHECK(found, "unknown pair " << wanted);
  if (failures) {
    std::cerr << failures << " check(s) failed" << std::endl;
    return 1;
  }
  std::cout << "all checks passed" << std::endl;
  return 0;
}
