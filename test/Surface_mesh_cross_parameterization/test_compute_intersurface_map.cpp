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

Mesh transformed(const Mesh& in, double sx, double sy, double sz, double noise,
                 std::uint64_t seed) {
  Mesh m = in;
  Lcg rng{seed};
  for (Vertex v : m.vertices()) {
    const Point& q = m.point(v);
    const double r = 1. + noise * (2. * rng.next() - 1.);
    m.point(v) = Point(sx * r * q.x() + 1., sy * r * q.y() - 2., sz * r * q.z() + 0.5);
  }
  return m;
}

double dist(const Point& a, const Point& b) { return std::sqrt(CGAL::squared_distance(a, b)); }

struct Counting_visitor {
  std::size_t phases = 0, progress_calls = 0, last_done = 0, total = 0;
  bool monotone = true;
  void start_phase(SMCP::Mapping_phase) { ++phases; }
  void refinement_progress(std::size_t done, std::size_t t) {
    ++progress_calls;
    monotone = monotone && done >= last_done;
    last_done = done;
    total = t;
  }
};

// the end-to-end checks on one pair
void run_pair(const std::string& name, const Mesh& m1, const Mesh& m2,
              const std::vector<std::pair<Vertex, Vertex>>& lm, bool keep_landmarks,
              double reference_efficiency = 0) {
  Counting_visitor visitor;
  const auto map = SMCP::compute_intersurface_map(
      m1, m2, lm,
      SMCP::parameters::keep_landmarks(keep_landmarks,
                                       SMCP::parameters::visitor(std::ref(visitor))));
  const SMCP::Mapping_statistics& st = map.statistics();
  std::cout << "  " << name << ": landmarks=" << map.landmarks().size() << " (automatic "
            << map.automatic_landmarks().size() << ") splits=" << st.splits[0] << "+"
            << st.splits[1] << " meta_triangles=" << st.meta_triangles
            << " efficiency base=" << st.base_stretch_efficiency
            << " final=" << st.stretch_efficiency << " dirichlet=" << st.dirichlet_energy
            << " accepted=" << st.accepted_moves << " time=" << st.time_total << " s (partition "
            << st.time_partition << ", simplification " << st.time_simplification
            << ", refinement " << st.time_refinement << ", final " << st.time_final_optimization
            << ")" << std::endl;

  // certificate, metrics
  CHECK(map.certify().is_valid(), name << ": certificate");
  // every non-landmark vertex of each refined copy came back by exactly one split
  for (std::size_t i = 0; i < 2; ++i)
    CHECK(st.splits[i] + map.landmarks().size() == map.refined_mesh(i).number_of_vertices() &&
              st.splits[i] == st.simplification[i].collapses,
          name << ": splits of mesh " << i + 1);
  CHECK(st.stretch_efficiency > 0 && st.stretch_efficiency <= 1 + 1e-12,
        name << ": efficiency in (0, 1]");
  CHECK(st.dirichlet_energy >= 4 - 1e-9, name << ": Dirichlet energy >= 4");
  // a reference map when one is known (the identity between meshes of identical connectivity,
  // the central projection between star-shaped meshes): the optimized map must be about as good
  if (reference_efficiency > 0)
    CHECK(st.stretch_efficiency >= 0.97 * reference_efficiency,
          name << ": efficiency " << st.stretch_efficiency << " vs reference "
               << reference_efficiency);
  CHECK(map.refined_mesh(0).number_of_vertices() >= m1.number_of_vertices() &&
            map.refined_mesh(1).number_of_vertices() >= m2.number_of_vertices(),
        name << ": fully refined");
  CHECK(visitor.phases == 5 && visitor.monotone && visitor.last_done == visitor.total &&
            visitor.total == st.splits[0] + st.splits[1],
        name << ": visitor");

  // image/preimage are inverse to each other, on random points and on vertices
  Lcg rng{7};
  std::vector<Face> f1(m1.faces().begin(), m1.faces().end());
  double worst = 0;
  for (int k = 0; k < 2000; ++k) {
    double u = rng.next(), v = rng.next();
    if (u + v > 1) {
      u = 1 - u;
      v = 1 - v;
    }
    const Location l(f1[std::size_t(rng.next() * f1.size()) % f1.size()], {{1 - u - v, u, v}});
    const Location back = map.preimage(map.image(l));
    worst = std::max(worst, dist(PMP::construct_point(l, m1), PMP::construct_point(back, m1)));
  }
  const double diag1 = std::sqrt(CGAL::squared_distance(Point(PMP::bbox(m1).xmin(),
                                                              PMP::bbox(m1).ymin(),
                                                              PMP::bbox(m1).zmin()),
                                                        Point(PMP::bbox(m1).xmax(),
                                                              PMP::bbox(m1).ymax(),
                                                              PMP::bbox(m1).zmax())));
  CHECK(worst <= 1e-9 * diag1, name << ": preimage(image(x)) == x (worst " << worst << ")");

  // landmarks: the image of a landmark of m1 is its partner on m2 when they are kept
  if (keep_landmarks) {
    double lw = 0;
    for (const auto& pr : map.landmarks()) {
      const Location l = PMP::locate_vertex<double>(pr.first, m1);
      lw = std::max(lw, dist(PMP::construct_point(map.image(l), m2), m2.point(pr.second)));
    }
    CHECK(lw <= 1e-9 * diag1, name << ": landmarks map to their partners (worst " << lw << ")");
  }

  // the meta-mesh: identical connectivity, areas of both meshes
  Mesh on1, on2;
  map.export_meta_mesh(on1, on2);
  CHECK(on1.number_of_vertices() == on2.number_of_vertices() &&
            on1.number_of_faces() == on2.number_of_faces() && on1.number_of_faces() > 0,
        name << ": meta-mesh embeddings have the same size");
  CHECK(std::abs(PMP::area(on1) - PMP::area(m1)) <= 1e-9 * PMP::area(m1) &&
            std::abs(PMP::area(on2) - PMP::area(m2)) <= 1e-9 * PMP::area(m2),
        name << ": meta-mesh areas equal the mesh areas");

  // morph: frame 0 and 1 are the two embeddings
  SMCP::Morph<Mesh> morph(map);
  Mesh a, b, c;
  morph.frame(0., a);
  morph.frame(1., b);
  morph.frame(0.5, c);
  double e0 = 0, e1 = 0, eh = 0;
  auto ia = a.vertices().begin(), ib = b.vertices().begin(), ic = c.vertices().begin();
  auto j1 = morph.embedding(0).vertices().begin(), j2 = morph.embedding(1).vertices().begin();
  for (; ia != a.vertices().end(); ++ia, ++ib, ++ic, ++j1, ++j2) {
    const Point &p1 = morph.embedding(0).point(*j1), &p2 = morph.embedding(1).point(*j2);
    e0 = std::max(e0, dist(a.point(*ia), p1));
    e1 = std::max(e1, dist(b.point(*ib), p2));
    eh = std::max(eh, dist(c.point(*ic), CGAL::midpoint(p1, p2)));
  }
  CHECK(e0 == 0 && e1 < 1e-12 * (1 + diag1) && eh < 1e-12 * (1 + diag1), name << ": morph frames");

  // attribute transfer: carrying m1's coordinates onto m2 gives the preimages of m2's vertices
  auto carried = const_cast<Mesh&>(m2).add_property_map<Vertex, K::Vector_3>("v:carried").first;
  auto coords = const_cast<Mesh&>(m1).add_property_map<Vertex, K::Vector_3>("v:coords").first;
  for (Vertex v : m1.vertices())
    coords[v] = m1.point(v) - CGAL::ORIGIN;
  SMCP::transfer_vertex_attribute(map, m1, coords, m2, carried);
  double te = 0;
  for (Vertex v : m2.vertices()) {
    const Point pre = PMP::construct_point(map.preimage(PMP::locate_vertex<double>(v, m2)), m1);
    te = std::max(te, dist(CGAL::ORIGIN + carried[v], pre));
  }
  CHECK(te <= 1e-9 * diag1, name << ": attribute transfer (worst " << te << ")");
  const_cast<Mesh&>(m2).remove_property_map(carried);
  const_cast<Mesh&>(m1).remove_property_map(coords);
}

template <class F>
void expect_error(const std::string& what, SMCP::Error_code code, F&& f) {
  try {
    f();
    CHECK(false, what << ": no error");
  } catch (const SMCP::Cross_parameterization_error& e) {
    CHECK(e.code() == code, what << ": wrong code (" << e.what() << ")");
    CHECK(std::string(e.what()).find('\n') == std::string::npos, what << ": one-line message");
  }
}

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
    else
      run_pair("cactus vs hand, 6 landmarks", a, b, extreme_landmarks(a, b, 6), false);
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
