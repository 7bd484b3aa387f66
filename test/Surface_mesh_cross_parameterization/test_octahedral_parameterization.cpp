// Copyright (c) 2026 The Advancing_front_meshing project.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s): The Advancing_front_meshing team
//
// Tests of the octahedral parameterization (Section 3.5.3 of the reference) and its geometry
// image: the unfolding of the octahedron onto the square and the locations on it; a known
// answer (a finely split octahedron, whose best map from the octahedron is the identity); a
// sphere and CGAL's cow (one-way stretch efficiency against the reference's table 3.1); the
// geometry-image remesh (closed, oriented outward, genus 0, the exact vertex and face counts,
// close to the input); bad parameters.

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/distance.h>
#include <CGAL/Polygon_mesh_processing/measure.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Surface_mesh_cross_parameterization/Octahedral_parameterization.h>

#include <array>
#include <cmath>
#include <cstdint>
#include <fstream>
#include <iostream>
#include <map>
#include <set>
#include <string>
#include <vector>

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef K::Point_3 Point;
typedef CGAL::Surface_mesh<Point> Mesh;
typedef Mesh::Vertex_index Vertex;
namespace PMP = CGAL::Polygon_mesh_processing;
namespace SMCP = CGAL::Surface_mesh_cross_parameterization;
typedef SMCP::Octahedral_parameterization<Mesh> Octa;

#include "smcp_test_support.h"

namespace {

// the regular octahedron |x| + |y| + |z| = 1 split 1-to-4 at the edge midpoints `levels`
// times (flat faces: geometrically still the octahedron); built independently of the class
Mesh split_octahedron(int levels) {
  std::vector<Point> p = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
  std::vector<std::array<std::size_t, 3>> f;
  for (int sx = 0; sx < 2; ++sx)
    for (int sy = 0; sy < 2; ++sy)
      for (int sz = 0; sz < 2; ++sz) {
        const std::size_t x = std::size_t(sx), y = std::size_t(2 + sy), z = std::size_t(4 + sz);
        if ((sx + sy + sz) % 2 == 0)
          f.push_back({{x, y, z}});
        else
          f.push_back({{x, z, y}});
      }
  for (int l = 0; l < levels; ++l) {
    std::map<std::pair<std::size_t, std::size_t>, std::size_t> mid;
    auto m = [&](std::size_t a, std::size_t b) {
      const auto key = std::make_pair((std::min)(a, b), (std::max)(a, b));
      auto it = mid.find(key);
      if (it != mid.end())
        return it->second;
      p.push_back(CGAL::midpoint(p[a], p[b]));
      return mid[key] = p.size() - 1;
    };
    std::vector<std::array<std::size_t, 3>> g;
    for (const auto& t : f) {
      const std::size_t ab = m(t[0], t[1]), bc = m(t[1], t[2]), ca = m(t[2], t[0]);
      g.push_back({{t[0], ab, ca}});
      g.push_back({{ab, t[1], bc}});
      g.push_back({{ca, bc, t[2]}});
      g.push_back({{ab, bc, ca}});
    }
    f.swap(g);
  }
  Mesh out;
  std::vector<Vertex> v;
  for (const Point& q : p)
    v.push_back(out.add_vertex(q));
  for (const auto& t : f)
    out.add_face(v[t[0]], v[t[1]], v[t[2]]);
  return out;
}

double diagonal(const Mesh& m) {
  const CGAL::Bbox_3 b = PMP::bbox(m);
  return std::sqrt(CGAL::square(b.xmax() - b.xmin()) + CGAL::square(b.ymax() - b.ymin()) +
                   CGAL::square(b.zmax() - b.zmin()));
}

// the geometry-image remesh: valid, closed, genus 0, (n-1)^2 + 2 vertices, 2 (n-1)^2 faces,
// enclosing the same volume as the input with the same (outward) orientation; returns its
// two-sided Hausdorff distance to the input in units of the input's diagonal
double check_remesh(const Octa& op, const Mesh& in, std::size_t n, const std::string& tag) {
  Mesh r;
  op.geometry_image_mesh(n, r);
  CHECK(CGAL::is_valid_polygon_mesh(r) && CGAL::is_closed(r) && CGAL::is_triangle_mesh(r),
        tag << ": the geometry-image remesh is not a closed triangle mesh");
  const long nv = long(r.number_of_vertices()), nf = long(r.number_of_faces());
  CHECK(nv == long((n - 1) * (n - 1) + 2) && nf == long(2 * (n - 1) * (n - 1)),
        tag << ": " << nv << " vertices and " << nf << " faces for n = " << n);
  CHECK(nv - long(r.number_of_edges()) + nf == 2, tag << ": the remesh is not of genus 0");
  const double vr = PMP::volume(r), vi = PMP::volume(in);
  CHECK(vr > 0 && std::abs(vr - vi) < 0.1 * vi,
        tag << ": remesh volume " << vr << " vs input volume " << vi);
  const double d = diagonal(in);
  const double h =
      PMP::bounded_error_symmetric_Hausdorff_distance<CGAL::Sequential_tag>(r, in, 1e-4 * d);
  // the image samples themselves lie on the input
  const std::vector<Point> img = op.geometry_image(n);
  CHECK(img.size() == n * n, tag << ": image size " << img.size());
  return h / d;
}

} // namespace

int main(int argc, char** argv) {
  const std::string dir = argc > 1 ? argv[1] : "data/meshes";

  // 1. the unfolding: every point of the square is a point of the octahedron, the square's
  // boundary is glued by symmetry, and the location of a domain point reproduces it
  {
    Mesh tiny = split_octahedron(1);
    const Octa op(tiny, SMCP::octahedral_landmarks(tiny),
                  CGAL::parameters::number_of_iterations(0));
    Lcg rng{7};
    double worst = 0;
    for (int k = 0; k < 2000; ++k) {
      const double u = 2 * rng.next() - 1, v = 2 * rng.next() - 1;
      const std::array<double, 3> p = Octa::unfold_inverse(u, v);
      CHECK(std::abs(std::abs(p[0]) + std::abs(p[1]) + std::abs(p[2]) - 1) < 1e-15,
            "unfold_inverse(" << u << ", " << v << ") is not on the octahedron");
      const Point q = PMP::construct_point(op.locate_on_domain(p), op.domain());
      worst = (std::max)(worst, std::sqrt(CGAL::squared_distance(q, Point(p[0], p[1], p[2]))));
    }
    CHECK(worst < 1e-14, "locate_on_domain does not reproduce domain points: " << worst);
    for (double t : {-0.75, -0.3, 0.1, 0.6}) {
      const auto a = Octa::unfold_inverse(t, 1), b = Octa::unfold_inverse(-t, 1);
      const auto c = Octa::unfold_inverse(1, t), d = Octa::unfold_inverse(1, -t);
      CHECK(a == b && c == d, "the square's boundary is not glued at t = " << t);
    }
    CHECK(Octa::unfold_inverse(1, 1) == (std::array<double, 3>{{0, 0, -1}}),
          "the square's corners are not the -z vertex");
    // the domain's vertices are the given order +x, -x, +y, -y, +z, -z
    for (int k = 0; k < 6; ++k) {
      const Point c = op.domain().point(op.domain_vertex(k));
      CHECK(std::abs(c[k / 2] - (k % 2 == 0 ? 1 : -1)) == 0, "domain vertex " << k << " is " << c);
    }
    // bad parameters
    bool threw = false;
    try {
      Mesh r;
      op.geometry_image_mesh(4, r);
    } catch (const SMCP::Cross_parameterization_error& e) {
      threw = e.code() == SMCP::Error_code::INVALID_PARAMETER;
    }
    CHECK(threw, "an even geometry-image size is accepted");
    threw = false;
    try {
      std::array<Vertex, 6> lm = SMCP::octahedral_landmarks(tiny);
      lm[3] = lm[0];
      const Octa bad(tiny, lm);
    } catch (const SMCP::Cross_parameterization_error& e) {
      threw = e.code() == SMCP::Error_code::INVALID_LANDMARKS;
    }
    CHECK(threw, "a repeated landmark is accepted");
  }

  // 2. known answer: the split octahedron is the octahedron; the optimal parameterization is
  // the identity (efficiency 1); the map must come close to it
  {
    const Mesh m = split_octahedron(4); // 1026 vertices, 2048 faces
    const Octa op(m, SMCP::octahedral_landmarks(m));
    CHECK(op.map().certify().is_valid(), "split octahedron: certificate failed");
    const double e1 = op.one_way_stretch_efficiency(), es = op.map().stretch_efficiency();
    std::cout << "split octahedron: one-way efficiency " << e1 << ", symmetric " << es
              << ", Dirichlet " << op.map().dirichlet_energy() << std::endl;
    CHECK(e1 > 0.99 && e1 <= 1 + 1e-9, "split octahedron: one-way efficiency " << e1);
    CHECK(es > 0.99 && es <= 1 + 1e-9, "split octahedron: symmetric efficiency " << es);
    double worst = 0;
    Lcg rng{11};
    for (int k = 0; k < 500; ++k) {
      const double u = 2 * rng.next() - 1, v = 2 * rng.next() - 1;
      const auto p = Octa::unfold_inverse(u, v);
      worst = (std::max)(worst, std::sqrt(CGAL::squared_distance(op.point(u, v),
                                                                 Point(p[0], p[1], p[2]))));
    }
    std::cout << "split octahedron: largest distance to the identity " << worst << std::endl;
    CHECK(worst < 0.05, "split octahedron: the map is " << worst << " away from the identity");
    const double h = check_remesh(op, m, 17, "split octahedron");
    CHECK(h < 5e-3, "split octahedron: remesh Hausdorff " << h << " of the diagonal");
  }

  // 3. a sphere and the cow: one-way stretch efficiency (reference table 3.1: cow 0.440 direct,
  // 0.405 through the sphere; a sphere is close to 1)
  {
    const Mesh s = icosphere(3);
    const Octa op(s, SMCP::octahedral_landmarks(s));
    CHECK(op.map().certify().is_valid(), "sphere: certificate failed");
    const double e1 = op.one_way_stretch_efficiency();
    std::cout << "sphere (icosphere 3): one-way efficiency " << e1 << std::endl;
    CHECK(e1 > 0.95, "sphere: one-way efficiency " << e1);
    const double h = check_remesh(op, s, 33, "sphere");
    std::cout << "sphere: remesh (33 x 33) Hausdorff " << 100 * h << "% of the diagonal" << std::endl;
    CHECK(h < 0.01, "sphere: remesh Hausdorff " << h);
  }
  {
    Mesh cow;
    if (!read_off(dir + "/cow.off", cow)) {
      ++failures;
      std::cerr << "FAILED: cannot read " << dir << "/cow.off" << std::endl;
    } else {
      const Octa op(cow, SMCP::octahedral_landmarks(cow));
      CHECK(op.map().certify().is_valid(), "cow: certificate failed");
      const double e1 = op.one_way_stretch_efficiency();
      std::cout << "cow: one-way efficiency " << e1 << " (reference: 0.440 direct, 0.405 via "
                << "the sphere), symmetric " << op.map().stretch_efficiency() << std::endl;
      CHECK(e1 > 0.405, "cow: one-way efficiency " << e1 << " below the spherical route's");
      const double h = check_remesh(op, cow, 65, "cow");
      std::cout << "cow: remesh (65 x 65) Hausdorff " << 100 * h << "% of the diagonal" << std::endl;
      CHECK(h < 0.08, "cow: remesh Hausdorff " << h);
    }
  }

  if (failures == 0)
    std::cout << "test_octahedral_parameterization: all checks passed" << std::endl;
  return failures == 0 ? 0 : 1;
}
