// Copyright (c) 2026 The Advancing_front_meshing project.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s): The Advancing_front_meshing team
//
// compute_intersurface_map() on meshes with boundaries (Section 3.4.2 of the reference: the
// boundaries are path constraints of the optimization): generated pairs with a known answer
// (the identity between a mesh with holes and a rotated noisy copy, a CGAL mesh with a border
// and a bent copy), boundary landmarks kept, and the topology errors.
// Usage: test_map_with_boundaries <directory of CGAL's demo meshes>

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

// the efficiency of the identity between two meshes of identical connectivity
double identity_efficiency(const Mesh& a, const Mesh& b) {
  SMCP::Intersurface_map<Mesh> id(a, b);
  id.initialize_identical_connectivity();
  CHECK(id.certify().is_valid(), "identity map with boundaries: certificate");
  return id.stretch_efficiency();
}

// `n` landmarks at the extremities of a along the axes, none on a boundary, the same vertices
// on b (identical connectivity)
std::vector<std::pair<Vertex, Vertex>> interior_landmarks(const Mesh& a, int n) {
  std::set<Vertex> used;
  for (Vertex v : a.vertices())
    if (a.is_border(v))
      used.insert(v);
  std::vector<std::pair<Vertex, Vertex>> lm;
  for (int k = 0; k < n; ++k) {
    std::array<double, 3> d{{0., 0., 0.}};
    d[k / 2 % 3] = k % 2 ? -1. : 1.;
    const Vertex v = extreme_vertex(a, d, used);
    used.insert(v);
    lm.emplace_back(v, v);
  }
  return lm;
}

// three landmarks on every boundary loop of a (a third of the loop apart), the same vertices on
// b (identical connectivity): the loops are matched without automatic boundary landmarks
std::vector<std::pair<Vertex, Vertex>> loop_landmarks(const Mesh& a) {
  std::vector<Mesh::Halfedge_index> cycles;
  PMP::extract_boundary_cycles(a, std::back_inserter(cycles));
  std::vector<std::pair<Vertex, Vertex>> lm;
  for (Mesh::Halfedge_index h : cycles) {
    std::vector<Vertex> loop;
    for (Mesh::Halfedge_index g : CGAL::halfedges_around_face(h, a))
      loop.push_back(a.target(g));
    for (std::size_t j = 0; j < 3; ++j)
      lm.emplace_back(loop[j * loop.size() / 3], loop[j * loop.size() / 3]);
  }
  return lm;
}

int main(int argc, char** argv) {
  const std::string data = argc > 1 ? argv[1] : "data/meshes";
  std::cout.precision(4);
  const std::vector<std::array<double, 3>> holes = {{{1, 0, 0}}, {{0, 1, 0}}, {{0, 0, 1}}};

  std::cout << "(a) spheres with holes vs rotated noisy copies (reference: the identity)"
            << std::endl;
  {
    const Mesh a = with_holes(icosphere(3), {holes[0]}, 30.);
    const Mesh b = rotated_noisy(a, 0.05, 3);
    run_pair("icosphere(3) with 1 hole vs rotated noisy copy, 6 landmarks", a, b,
             interior_landmarks(a, 6), false, identity_efficiency(a, b));
  }
  {
    // the loops' landmarks given (the automatic ones of the two noisy copies differ and twist
    // the loops: the base map is then far from the identity, efficiency 0.03 -> 0.94)
    const Mesh a = with_holes(icosphere(3), holes, 30.);
    const Mesh b = rotated_noisy(a, 0.05, 5);
    std::vector<std::pair<Vertex, Vertex>> lm = interior_landmarks(a, 6), bl = loop_landmarks(a);
    lm.insert(lm.end(), bl.begin(), bl.end());
    run_pair("icosphere(3) with 3 holes vs rotated noisy copy, 6 + 9 boundary landmarks", a, b, lm,
             false, identity_efficiency(a, b));
  }
  {
    // landmarks on the boundary (3 on the loop) and inside, kept during the optimization
    const Mesh a = with_holes(icosphere(2), {holes[1]}, 35.);
    const Mesh b = rotated_noisy(a, 0.03, 7);
    std::vector<std::pair<Vertex, Vertex>> lm = interior_landmarks(a, 3);
    const std::vector<std::array<double, 3>> around = {{{1, 1, 0}}, {{-1, 1, 1}}, {{0, 1, -1}}};
    for (const auto& d : around) {
      const Vertex v = direction_vertex(a, d, {{1, 1, 1}}, true);
      lm.emplace_back(v, v);
    }
    run_pair("icosphere(2) with 1 hole, 3 boundary + 3 interior landmarks kept", a, b, lm, true,
             identity_efficiency(a, b));
  }

  std::cout << "(b) CGAL demo mesh with a border vs a bent copy (reference: the identity)"
            << std::endl;
  {
    Mesh a;
    if (!read_off(data + "/mesh_with_border.off", a))
      CHECK(false, "cannot read mesh_with_border.off in " << data);
    else {
      const Mesh b = bent(a);
      run_pair("mesh_with_border vs bent copy, 6 landmarks", a, b, interior_landmarks(a, 6),
               false, identity_efficiency(a, b));
    }
  }

  std::cout << "(c) a hole at two resolutions (boundary ears of one mesh inside one boundary edge "
               "of the other)" << std::endl;
  {
    // A split of the fine mesh that adds an ear (a face with three corners on the boundary) where
    // the old boundary edge lies inside one boundary edge of the coarse mesh: before the fix the
    // ear's face had its three corners on one edge of the other mesh (flat), every attempt
    // failed and compute_intersurface_map threw "could not be updated after a vertex split"
    // (the same cause as lion-head vs mannequin-devil with 9 interior landmarks)
    const Mesh fine = with_holes(icosphere(4), {holes[0]}, 30.);
    const Mesh coarse = rotated_noisy(with_holes(icosphere(2), {holes[0]}, 30.), 0.03, 1);
    for (int swap = 0; swap < 2; ++swap) {
      const Mesh &a = swap ? coarse : fine, &b = swap ? fine : coarse;
      const std::string name = swap ? "icosphere(2) vs icosphere(4), one hole each, 6 landmarks"
                                    : "icosphere(4) vs icosphere(2), one hole each, 6 landmarks";
      try {
        const Pair_map_result r = run_pair(name, a, b, interior_extreme_landmarks(a, b, 6), false);
        std::cout << "    ear splits whose chord held no vertex of the other mesh: "
                  << r.ear_tau_splits << std::endl;
        CHECK(r.ear_tau_splits > 0, name << ": the case of the test did not occur");
      } catch (const std::exception& e) {
        CHECK(false, name << ": threw " << e.what());
      }
    }
  }

  std::cout << "(d) errors" << std::endl;
  {
    const Mesh one = with_holes(icosphere(2), {holes[0]}, 30.);
    const Mesh two = with_holes(icosphere(2), {holes[0], holes[1]}, 30.);
    expect_error("different numbers of boundary loops", SMCP::Error_code::TOPOLOGY_MISMATCH,
                 [&] { SMCP::compute_intersurface_map(one, two, std::vector<std::pair<Vertex, Vertex>>()); });
  }

  if (failures) {
    std::cerr << failures << " check(s) failed" << std::endl;
    return 1;
  }
  std::cout << "all checks passed" << std::endl;
  return 0;
}
