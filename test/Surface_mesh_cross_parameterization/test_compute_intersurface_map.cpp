// Copyright (c) 2026 The Advancing_front_meshing project.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s): The Advancing_front_meshing team
//
// End-to-end tests of compute_intersurface_map(): partition, simplification, coarse-to-fine
// optimization and the map on the input meshes (image/preimage, landmarks, certificate,
// distortion), morphing and attribute transfer, errors and parameters.
// Usage: test_compute_intersurface_map <directory of CGAL's demo meshes>

#include <CGAL/Surface_mesh_cross_parameterization/compute_intersurface_map.h>
#include <CGAL/Surface_mesh_cross_parameterization/morph.h>
#include <CGAL/surface_mesh_cross_parameterization.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/bbox.h>
#include <CGAL/Polygon_mesh_processing/locate.h>
#include <CGAL/Polygon_mesh_processing/measure.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/IO/OFF.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <fstream>
#include <functional>
#include <iostream>
#include <map>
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

int main(int argc, char** argv) {
  const std::string data = argc > 1 ? argv[1] : "data/meshes";
  std::cout.precision(4);

  std::cout << "(a) generated pairs" << std::endl;
  const Mesh ico = icosphere(3);
  {
    std::vector<std::pair<Vertex, Vertex>> lm;
    for (int i = 0; i < 12; ++i)
      lm.emplace_back(Vertex(i), Vertex(i));
    const Mesh noisy = transformed(ico, 1, 1, 1, 0.05, 3);
    SMCP::Intersurface_map<Mesh> identity(ico, noisy);
    identity.initialize_identical_connectivity();
    run_pair("icosphere(3) vs noisy copy, 12 landmarks kept", ico, noisy, lm, true,
             identity.stretch_efficiency());
    // an ellipsoid from a rotated icosphere(2): its vertex directions are in general position
    // with respect to those of icosphere(3), as the central projection needs
    Mesh ell = icosphere(2);
    {
      const double a = 0.3, ca = std::cos(a), sa = std::sin(a), n = std::sqrt(14.);
      const double k[3] = {1 / n, 2 / n, 3 / n};
      for (Vertex v : ell.vertices()) {
        const Point& q = ell.point(v);
        const double x = q.x(), y = q.y(), z = q.z(), kq = k[0] * x + k[1] * y + k[2] * z;
        const double X = x * ca + (k[1] * z - k[2] * y) * sa + k[0] * kq * (1 - ca);
        const double Y = y * ca + (k[2] * x - k[0] * z) * sa + k[1] * kq * (1 - ca);
        const double Z = z * ca + (k[0] * y - k[1] * x) * sa + k[2] * kq * (1 - ca);
        ell.point(v) = Point(2 * X, Y, 0.5 * Z);
      }
    }
    SMCP::Intersurface_map<Mesh> projection(ico, ell);
    projection.initialize_by_central_projection();
    run_pair("icosphere(3) vs ellipsoid icosphere(2), 6 landmarks", ico, ell,
             extreme_landmarks(ico, ell, 6), false, projection.stretch_efficiency());
  }

  std::cout << "(b) CGAL demo meshes" << std::endl;
  {
    Mesh a, b;
    // two closed genus-0 meshes of CGAL's data small enough for a unit test (620 and 1197
    // vertices); the larger pairs (cow vs triceratops, bear vs bear_bis) are run by the tool
    if (!read_off(data + "/cactus.off", a) || !read_off(data + "/hand.off", b))
      CHECK(false, "cannot read cactus.off or hand.off in " << data);
    else {
      run_pair("cactus vs hand, 6 landmarks", a, b, extreme_landmarks(a, b, 6), false);
      // regression (keep_landmarks): a vertex split next to a fixed landmark used to place the
      // new vertex within rounding (1e-17) of an edge of the other mesh, and a later split of
      // that star could then not be rebuilt ("the map could not be updated after a vertex split")
      run_pair("cactus vs hand, 6 landmarks kept", a, b, extreme_landmarks(a, b, 6), true);
    }
  }

  std::cout << "(c) errors and parameters" << std::endl;
  {
    const Mesh small = icosphere(1);
    std::vector<std::pair<Vertex, Vertex>> lm;
    for (int i = 0; i < 6; ++i)
      lm.emplace_back(Vertex(i), Vertex(i));
    expect_error("negative number_of_iterations", SMCP::Error_code::INVALID_PARAMETER, [&] {
      SMCP::compute_intersurface_map(small, small, lm,
                                     CGAL::parameters::number_of_iterations(-1));
    });
    Mesh open = small;
    open.remove_face(*open.faces().begin());
    open.collect_garbage();
    expect_error("open mesh", SMCP::Error_code::INVALID_MESH,
                 [&] { SMCP::compute_intersurface_map(open, small, lm); });
    const auto map = SMCP::compute_intersurface_map(small, small, lm);
    CHECK(map.certify().is_valid(), "identical meshes: certificate");
    CHECK(map.statistics().stretch_efficiency > 0.98,
          "identical meshes: efficiency near 1 (got " << map.statistics().stretch_efficiency << ")");
    Mesh out;
    expect_error("morph t out of range", SMCP::Error_code::INVALID_PARAMETER,
                 [&] { SMCP::morph(map, 1.5, out); });
  }

  if (failures) {
    std::cerr << failures << " check(s) failed" << std::endl;
    return 1;
  }
  std::cout << "all checks passed" << std::endl;
  return 0;
}
