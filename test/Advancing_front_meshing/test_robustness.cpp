// Copyright (c) 2026 The Advancing_front_meshing project.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s): The Advancing_front_meshing team

// Robustness of the triangulator against the degenerate cases a real mesher meets (issue 2):
// - the tangent-plane crossing guard (internal/Front_crossing.h): its decision equals the exact
//   one on near-degenerate and exactly degenerate configurations;
// - skull_2.9.inr at isovalue 2.9, eta 1.25, the minimum edge at one voxel, rho 1.0 to 1.3: a
//   front ringing a spike thinner than the minimum edge had no fold-free closing (rho 1.1: one
//   face against the gradient); the band removes a corner of such a fold
//   (Edge_flip_band::number_of_fold_removals()). No face may be oriented against -grad f and the
//   mesh must not self-intersect;
// - mannequin-devil.off (1643 self-intersecting pairs of faces), rho 1.2, eta 1.25 (and 0.4):
//   a connection at a vertex the fronts passed twice joined the wrong front element and left a
//   front edge open behind its triangle; the next triangle there made a third triangle on the
//   edge and remesh() threw (Polygon_mesh_output: not a manifold). The output must be valid.
// argv[1] is <build>/data/meshes; the skull is argv[1]/../images/skull_2.9.inr.

#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>

#include <CGAL/Advancing_front_meshing/internal/Front_crossing.h>
#include <CGAL/Advancing_front_meshing/mesh_isosurface.h>
#include <CGAL/Advancing_front_meshing/parameters.h>
#include <CGAL/Advancing_front_meshing/read_volume.h>
#include <CGAL/Advancing_front_meshing/remesh.h>

#include <CGAL/Polygon_mesh_processing/self_intersections.h>
#include <CGAL/boost/graph/helpers.h>

#include <array>
#include <cmath>
#include <fstream>
#include <iostream>
#include <random>
#include <string>

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef CGAL::Exact_predicates_exact_constructions_kernel EK;
typedef K::Point_3 Point;
typedef K::Vector_3 Vector;
typedef CGAL::Surface_mesh<Point> Mesh;
namespace AFM = CGAL::Advancing_front_meshing;
namespace P = AFM::parameters;
namespace PMP = CGAL::Polygon_mesh_processing;

static int failures = 0;
#define CHECK(cond, what)                                                                          \
  do {                                                                                             \
    if (!(cond)) {                                                                                 \
      ++failures;                                                                                  \
      std::cerr << "FAIL " << what << "   (" #cond ", line " << __LINE__ << ")\n";                 \
    }                                                                                              \
  } while (0)

// The guard against the exact predicate (exact constructions: no filter involved) on
// configurations built on an integer lattice shifted along the axis (exact degeneracies in the
// projection: collinear points, shared projected endpoints, overlapping collinear segments) and
// on the same configurations perturbed by a few units in the last place (the filters' limits).
static void test_crossing_predicate() {
  std::mt19937 rng(7);
  std::uniform_int_distribution<int> coord(-3, 3), shift(-4, 4), pick(0, 3);
  const Vector axes[] = {Vector(0, 0, 1), Vector(1, 2, 3), Vector(-2, 1, 1)};
  AFM::internal::Projected_segments_meet<EK> exact;
  std::size_t tested = 0, meeting = 0, degenerate = 0, disagreements = 0;
  for (const Vector& axis : axes) {
    AFM::internal::Front_crossing_guard<K> guard;
    guard.set_axis(axis);
    const Vector n = axis / std::sqrt(axis.squared_length());
    for (int trial = 0; trial < 20000; ++trial) {
      // four lattice points, each shifted by an integer multiple of the axis
      Point q[4];
      for (Point& x : q) {
        const Point base(coord(rng), coord(rng), 0);
        x = base + shift(rng) * axis;
      }
      // perturb some coordinates by one or a few ulps
      const int mode = pick(rng);
      if (mode >= 2) {
        Point& x = q[pick(rng)];
        double cx = x.x(), cz = x.z();
        for (int k = 0; k < (mode == 2 ? 1 : 4); ++k) {
          cx = std::nextafter(cx, 1e9);
          cz = std::nextafter(cz, -1e9);
        }
        x = Point(cx, x.y(), cz);
      }
      if (q[0] == q[1] || q[2] == q[3] || q[0] == q[2] || q[0] == q[3] || q[1] == q[2] ||
          q[1] == q[3])
        continue;
      auto e = [](const Point& x) { return EK::Point_3(x.x(), x.y(), x.z()); };
      const bool truth = exact(e(q[0]), e(q[1]), e(q[2]), e(q[3]),
                               EK::Vector_3(axis.x(), axis.y(), axis.z()));
      // vertex normals along the axis, no height limit: the guard's answer is the predicate's
      const bool answer = guard.crosses(q[0], q[1], q[2], q[3], n, n, 1e300);
      ++tested;
      meeting += truth;
      const EK::Vector_3 ea(axis.x(), axis.y(), axis.z());
      if (CGAL::orientation(e(q[0]), e(q[1]), e(q[2]), e(q[0]) + ea) == CGAL::ZERO)
        ++degenerate;
      if (answer != truth)
        ++disagreements;
    }
  }
  CHECK(disagreements == 0, "crossing guard: " << disagreements << " decisions of " << tested
                                               << " differ from the exact predicate");
  CHECK(meeting > tested / 10 && degenerate > tested / 20,
        "crossing guard: too few meeting (" << meeting << ") or degenerate (" << degenerate
                                            << ") cases of " << tested);
  // the selection: normals off the axis, or segments far apart along it, are not tested
  {
    AFM::internal::Front_crossing_guard<K> guard;
    guard.set_axis(Vector(0, 0, 2));
    const Point p(0, 0, 0), q(2, 0, 0), u(1, -1, 0.5), w(1, 1, 0.5);
    const Vector up(0, 0, 1), tilted(std::sqrt(0.5), 0, std::sqrt(0.5)), side(1, 0, 0);
    CHECK(guard.crosses(p, q, u, w, up, tilted, 0.6), "crossing guard: a crossing 0.5 apart");
    CHECK(!guard.crosses(p, q, u, w, up, tilted, 0.4), "crossing guard: height limit");
    CHECK(!guard.crosses(p, q, u, w, up, side, 0.6), "crossing guard: normal limit");
    CHECK(!guard.crosses(p, q, Point(3, -1, 0), Point(3, 1, 0), up, up, 0.6),
          "crossing guard: disjoint segments");
  }
  std::cout << "crossing guard: " << tested << " configurations (" << meeting << " meeting, "
            << degenerate << " degenerate), " << disagreements << " disagreements\n";
}

// mesh_isosurface on the skull: faces against -grad f, self-intersections
static void test_skull(const std::string& path) {
  std::ifstream probe(path);
  if (!probe) {
    ++failures;
    std::cerr << "FAIL cannot read " << path << "\n";
    return;
  }
  const auto v = AFM::read_volume(path);
  const double voxel = (std::min)({v.spacing()[0], v.spacing()[1], v.spacing()[2]});
  for (double rho : {1.0, 1.1, 1.2, 1.3}) {
    const std::string tag = "skull rho " + std::to_string(rho) + " eta 1.25 min edge voxel";
    Mesh m;
    AFM::Isosurface_statistics st;
    try {
      st = AFM::mesh_isosurface(v, 2.9, m,
                                P::combine(P::rho(rho), P::eta(1.25), P::positive_inside(true),
                                           P::minimum_edge_length(voxel)));
    } catch (const std::exception& e) {
      ++failures;
      std::cerr << "FAIL " << tag << ": " << e.what() << "\n";
      continue;
    }
    CHECK(CGAL::is_valid_polygon_mesh(m) && CGAL::is_closed(m), tag << ": valid and closed");
    std::size_t against = 0;
    for (auto fd : faces(m)) {
      const auto h = halfedge(fd, m);
      const Point &p0 = m.point(source(h, m)), &p1 = m.point(target(h, m)),
                  &p2 = m.point(target(next(h, m), m));
      const Point c = CGAL::centroid(p0, p1, p2);
      double f;
      std::array<double, 3> g;
      std::array<double, 6> hh;
      v.evaluate({{c.x(), c.y(), c.z()}}, f, g, hh);
      if (!(CGAL::cross_product(p1 - p0, p2 - p0) * Vector(g[0], g[1], g[2]) < 0))
        ++against;
    }
    CHECK(against == 0, tag << ": " << against << " faces oriented against -grad f");
    CHECK(!PMP::does_self_intersect(m), tag << ": self-intersections");
    std::cout << tag << " (" << voxel << "): " << num_faces(m) << " faces, forced fronts "
              << st.forced_fronts << ", faces against -grad f " << against << "\n";
  }
}

// remesh() of a badly self-intersecting input: no exception, a valid mesh
static void test_mannequin(const std::string& path) {
  Mesh in, out;
  if (!CGAL::IO::read_polygon_mesh(path, in)) {
    ++failures;
    std::cerr << "FAIL cannot read " << path << "\n";
    return;
  }
  try {
    const AFM::Meshing_statistics st =
        AFM::remesh(in, out, P::combine(P::rho(1.2), P::eta(1.25)));
    CHECK(CGAL::is_valid_polygon_mesh(out) && CGAL::is_triangle_mesh(out) && num_faces(out) > 0,
          "mannequin-devil rho 1.2: valid");
    std::cout << "mannequin-devil rho 1.2 eta 1.25: " << num_faces(out) << " faces, forced fronts "
              << st.forced_fronts << "\n";
  } catch (const std::exception& e) {
    ++failures;
    std::cerr << "FAIL mannequin-devil rho 1.2: " << e.what() << "\n";
  }
}

int main(int argc, char** argv) {
  test_crossing_predicate();
  if (argc > 1) {
    test_skull(std::string(argv[1]) + "/../images/skull_2.9.inr");
    test_mannequin(std::string(argv[1]) + "/mannequin-devil.off");
  } else
    std::cout << "no data directory: the skull cases are skipped\n";
  if (failures) {
    std::cerr << failures << " check(s) failed\n";
    return 1;
  }
  std::cout << "all robustness checks passed\n";
  return 0;
}
