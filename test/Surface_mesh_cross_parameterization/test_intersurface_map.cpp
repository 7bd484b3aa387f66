// Copyright (c) 2026 The Advancing_front_meshing project.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s): The Advancing_front_meshing team
//
// Tests of the intersurface map core: the symmetric distortion metrics (identities, scale
// invariance, symmetry, a closed-form affine stretch), the meta-mesh of trivial maps and of a
// central projection between two differently tessellated spheres (certificate, export,
// image/preimage), a certificate that must fail on a corrupted map, and the vertex optimization
// (3.4.1) on identical-connectivity pairs and on the projected pair: sweeps over all vertices of
// both meshes raise the stretch efficiency monotonically and the certificate holds after each.
// Usage: test_intersurface_map <directory of CGAL's demo meshes>

#include <CGAL/Surface_mesh_cross_parameterization/Intersurface_map.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/border.h>
#include <CGAL/Polygon_mesh_processing/measure.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/Euler_operations.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <iostream>
#include <map>
#include <string>
#include <vector>

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef K::Point_3 Point;
typedef CGAL::Surface_mesh<Point> Mesh;
typedef Mesh::Vertex_index Vertex;
namespace SMCP = CGAL::Surface_mesh_cross_parameterization;
namespace PMP = CGAL::Polygon_mesh_processing;
typedef SMCP::Intersurface_map<Mesh> Map;

#include "smcp_test_support.h"

Mesh transformed(const Mesh& in, double sx, double sy, double sz, double bump = 0) {
  Mesh m = in;
  for (Vertex v : m.vertices()) {
    const Point& q = m.point(v);
    const double r = 1 + bump * std::sin(3 * q.x() + 1) * std::sin(2 * q.y() + 0.5) * std::cos(2 * q.z());
    m.point(v) = Point(sx * r * q.x(), sy * r * q.y(), sz * r * q.z());
  }
  return m;
}

Mesh rotated(const Mesh& in, double a) {
  Mesh m = in;
  const double ca = std::cos(a), sa = std::sin(a), c = 1. / std::sqrt(3.);
  for (Vertex v : m.vertices()) {
    const Point& q = m.point(v);
    const double x = q.x(), y = q.y(), z = q.z(), kq = c * (x + y + z);
    m.point(v) = Point(x * ca + c * (z - y) * sa + c * kq * (1 - ca),
                       y * ca + c * (x - z) * sa + c * kq * (1 - ca),
                       z * ca + c * (y - x) * sa + c * kq * (1 - ca));
  }
  return m;
}

// a planar n x n grid of the unit square (open mesh: metric tests only)
Mesh grid(int n, double sx, double sy) {
  Mesh m;
  std::vector<Vertex> v;
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i)
      v.push_back(m.add_vertex(Point(sx * i / n, sy * j / n, 0)));
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      const int a = j * (n + 1) + i, b = a + 1, c = a + n + 1, d = c + 1;
      m.add_face(v[a], v[b], v[d]);
      m.add_face(v[a], v[d], v[c]);
    }
  return m;
}

bool near(double a, double b, double tol) { return std::abs(a - b) <= tol * std::max(1., std::abs(b)); }

void check_certificate(const Map& map, const std::string& what) {
  const SMCP::Certificate_report r = map.certify();
  CHECK(r.is_valid(), what << ": certificate (flipped " << r.flipped_triangles[0] << "/"
                           << r.flipped_triangles[1] << ", non-manifold " << r.non_manifold_edges
                           << ", links " << r.bad_vertex_links << ", angles " << r.bad_angle_sums[0]
                           << "/" << r.bad_angle_sums[1] << ", missing "
                           << r.missing_mesh_vertices[0] << "/" << r.missing_mesh_vertices[1]
                           << ", host faces " << r.bad_host_faces[0] << "/" << r.bad_host_faces[1]
                           << ", area err " << r.area_relative_error[0] << "/"
                           << r.area_relative_error[1] << ")");
}

// export: identical connectivity, areas = mesh areas, every mesh vertex exported at its place
void check_export(const Map& map, const Mesh& m1, const Mesh& m2, const std::string& what) {
  Mesh on1, on2;
  std::vector<SMCP::Meta_vertex_kind> kinds;
  map.export_meta_mesh(on1, on2, &kinds);
  CHECK(on1.number_of_vertices() == on2.number_of_vertices() &&
            on1.number_of_faces() == on2.number_of_faces() &&
            on1.number_of_faces() == map.number_of_meta_triangles(),
        what << ": export sizes");
  bool same = true;
  for (auto f : faces(on1)) {
    auto h1 = halfedge(f, on1);
    auto h2 = halfedge(f, on2);
    for (int j = 0; j < 3; ++j, h1 = next(h1, on1), h2 = next(h2, on2))
      same = same && target(h1, on1) == target(h2, on2);
  }
  CHECK(same, what << ": export connectivity");
  CHECK(CGAL::is_closed(on1) == CGAL::is_closed(m1) && CGAL::is_valid_polygon_mesh(on1),
        what << ": export closed iff the input is");
  if (!CGAL::is_closed(m1)) { // as many boundary loops as the inputs
    std::vector<Mesh::Halfedge_index> loops, in1;
    CGAL::Polygon_mesh_processing::extract_boundary_cycles(on1, std::back_inserter(loops));
    CGAL::Polygon_mesh_processing::extract_boundary_cycles(m1, std::back_inserter(in1));
    CHECK(loops.size() == in1.size(), what << ": export boundary loops");
  }
  const double a1 = PMP::area(on1), a2 = PMP::area(on2);
  CHECK(near(a1, PMP::area(m1), 1e-9) && near(a2, PMP::area(m2), 1e-9),
        what << ": export areas " << a1 << " vs " << PMP::area(m1) << ", " << a2 << " vs "
             << PMP::area(m2));
  std::size_t n1 = 0, n2 = 0;
  for (auto k : kinds) {
    n1 += k == SMCP::Meta_vertex_kind::MESH_1_VERTEX || k == SMCP::Meta_vertex_kind::COINCIDENT;
    n2 += k == SMCP::Meta_vertex_kind::MESH_2_VERTEX || k == SMCP::Meta_vertex_kind::COINCIDENT;
  }
  CHECK(n1 == m1.number_of_vertices() && n2 == m2.number_of_vertices(), what << ": vertex kinds");
}

// image(preimage(x)) == x and preimage(image(y)) == y on random points
void check_round_trip(const Map& map, const Mesh& m1, const Mesh& m2, const std::string& what) {
  Lcg rng{42};
  double worst = 0;
  for (int s = 0; s < 2; ++s) {
    const Mesh& m = s == 0 ? m1 : m2;
    for (int it = 0; it < 300; ++it) {
      Map::Face_location l;
      l.first = Mesh::Face_index(std::size_t(rng.next() * m.number_of_faces()));
      double a = rng.next(), b = rng.next();
      if (a + b > 1) {
        a = 1 - a;
        b = 1 - b;
      }
      l.second = {{1 - a - b, a, b}};
      const Map::Face_location y = s == 0 ? map.image(l) : map.preimage(l);
      const Map::Face_location x = s == 0 ? map.preimage(y) : map.image(y);
      const Point p = PMP::construct_point(l, m), q = PMP::construct_point(x, m);
      worst = std::max(worst, std::sqrt(CGAL::squared_distance(p, q)));
    }
  }
  CHECK(worst < 1e-9, what << ": round trip error " << worst);
}

// sweeps: efficiency non-decreasing, certificate after every sweep
double run_sweeps(Map& map, int sweeps, const std::string& what, double* before = nullptr) {
  double e = map.stretch_efficiency();
  if (before)
    *before = e;
  std::cout << what << ": efficiency " << e << " dirichlet " << map.dirichlet_energy() << std::endl;
  for (int k = 0; k < sweeps; ++k) {
    const auto t0 = std::chrono::steady_clock::now();
    const std::size_t acc = map.optimize_sweep();
    const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    const double e2 = map.stretch_efficiency();
    std::cout << "  sweep " << k + 1 << ": accepted " << acc << ", efficiency " << e2
              << ", dirichlet " << map.dirichlet_energy() << ", meta vertices "
              << map.number_of_meta_vertices() << ", " << secs << " s" << std::endl;
    {
      std::size_t count[6] = {0, 0, 0, 0, 0, 0};
      const auto& mm = map.meta_mesh();
      for (std::size_t i = 0; i < mm.vertex_capacity(); ++i)
        if (mm.vertex(int(i)).alive)
          ++count[int(mm.kind(int(i)))];
      std::cout << "    kinds: mesh1 " << count[0] << " mesh2 " << count[1] << " coincident "
                << count[2] << " crossing " << count[3] << " kink " << count[4] << " steiner "
                << count[5] << std::endl;
    }
    CHECK(e2 >= e * (1 - 1e-12), what << ": efficiency decreased in sweep " << k + 1);
    check_certificate(map, what + " after sweep " + std::to_string(k + 1));
    e = e2;
  }
  const auto& st = map.optimizer_statistics();
  std::cout << "  ops " << st.attempted << " accepted " << st.accepted << " no_gain " << st.no_gain
            << " folded " << st.folded << " degenerate " << st.degenerate << " failed_check "
            << st.failed_check << " unsupported " << st.unsupported << " convex_fallbacks "
            << st.convex_fallbacks << " max_energy_mismatch " << st.max_energy_mismatch << std::endl;
  std::cout << "  rebuild failures";
  for (auto x : st.rebuild_fail)
    std::cout << " " << x;
  std::cout << "; check failures outside " << st.check_outside << " orientation "
            << st.check_orientation << " boundary " << st.check_boundary << " area "
            << st.check_area << std::endl;
  // the chart estimate and the exact energy of the rebuilt neighbourhood agree (they differ
  // only by the rounding of the stored coordinates, which matters on slivers)
  CHECK(st.max_energy_mismatch < 1e-6, what << ": chart energy differs from the exact one");
  return e;
}

void test_metrics() {
  // identity
  Mesh s = icosphere(2);
  {
    Map map(s, s);
    map.initialize_identical_connectivity();
    CHECK(near(map.stretch_efficiency(), 1, 1e-12), "identity efficiency " << map.stretch_efficiency());
    CHECK(near(map.dirichlet_energy(), 4, 1e-12), "identity dirichlet " << map.dirichlet_energy());
    check_certificate(map, "identity");
  }
  // scaling a mesh (uniformly: still an isometry up to scale; and an ellipsoid pair)
  Mesh big = transformed(s, 3, 3, 3);
  {
    Map map(s, big);
    map.initialize_identical_connectivity();
    CHECK(near(map.stretch_efficiency(), 1, 1e-12), "similarity efficiency");
    CHECK(near(map.dirichlet_energy(), 4, 1e-12), "similarity dirichlet");
  }
  Mesh ell = transformed(s, 1.4, 1, 0.7);
  Mesh ell_big = transformed(s, 1.4 * 2.5, 2.5, 0.7 * 2.5);
  Mesh s_small = transformed(s, 0.3, 0.3, 0.3);
  Map m12(s, ell), m21(ell, s), m12b(s, ell_big), m12c(s_small, ell);
  for (Map* m : {&m12, &m21, &m12b, &m12c})
    m->initialize_identical_connectivity();
  const double e = m12.stretch_efficiency(), d = m12.dirichlet_energy();
  std::cout << "sphere-ellipsoid trivial map: efficiency " << e << " dirichlet " << d << std::endl;
  CHECK(e < 1 && d > 4, "ellipsoid map is not an isometry");
  CHECK(near(m21.stretch_efficiency(), e, 1e-12) && near(m21.dirichlet_energy(), d, 1e-12),
        "swap symmetry " << m21.stretch_efficiency() << " " << m21.dirichlet_energy());
  CHECK(near(m12b.stretch_efficiency(), e, 1e-12) && near(m12b.dirichlet_energy(), d, 1e-12),
        "scale invariance (M2)");
  CHECK(near(m12c.stretch_efficiency(), e, 1e-12) && near(m12c.dirichlet_energy(), d, 1e-12),
        "scale invariance (M1)");
  // closed form: the affine stretch (x, y) -> (a x, b y) of the unit square
  const double a = 2.0, b = 0.5;
  Mesh g1 = grid(4, 1, 1), g2 = grid(4, a, b);
  SMCP::internal::Meta_mesh<Mesh> mm(g1, g2);
  mm.initialize_identical_connectivity();
  const auto acc = mm.total_distortion();
  CHECK(near(acc.stretch_efficiency(), 2 * a * b / (a * a + b * b), 1e-12),
        "affine efficiency " << acc.stretch_efficiency() << " expected " << 2 * a * b / (a * a + b * b));
  CHECK(near(acc.dirichlet_energy(), 2 * (a / b + b / a), 1e-12),
        "affine dirichlet " << acc.dirichlet_energy() << " expected " << 2 * (a / b + b / a));
  CHECK(near(acc.l2_stretch_12(), std::sqrt((a / b + b / a) / 2), 1e-12), "affine L2 stretch");
  const auto sv = SMCP::internal::singular_values(mm.distortion(0));
  CHECK(near(sv.first, a, 1e-12) && near(sv.second, b, 1e-12),
        "singular values " << sv.first << " " << sv.second);
}

void test_certificate_can_fail() {
  Mesh s1 = icosphere(1), s2 = rotated(icosphere(2), 0.37);
  Map map(s1, s2);
  map.initialize_by_central_projection();
  check_certificate(map, "central projection (before corruption)");
  // move an M2 vertex far inside its M1 face: triangles around it flip or leave their hosts
  auto& mm = map.meta_mesh();
  for (std::size_t i = 0; i < mm.vertex_capacity(); ++i)
    if (mm.vertex(int(i)).alive && mm.kind(int(i)) == SMCP::Meta_vertex_kind::MESH_2_VERTEX) {
      auto& l = mm.vertex(int(i)).loc[0].second;
      l = {{1e-3, 1e-3, 1 - 2e-3}};
      break;
    }
  const SMCP::Certificate_report r = map.certify();
  CHECK(!r.is_valid(), "certificate accepted a corrupted map");
}

// meshes with boundaries (Section 3.4.2): boundary meta edges must lie on boundary edges of
// both meshes; boundary vertices are optimized along the boundary (half-disk charts) and the
// vertices of the other mesh on that boundary stay on it
void test_boundaries() {
  // a square grid and a bent, non-uniformly stretched copy (same connectivity)
  const Mesh g = grid(8, 1, 1);
  Mesh h = g;
  for (Vertex v : h.vertices()) {
    const Point& q = h.point(v);
    h.point(v) = Point(q.x() + 0.6 * q.x() * q.x(), q.y() * (1 + 0.8 * q.x()), 0.3 * q.x() * q.y());
  }
  // a sphere with a hole and an ellipsoid with the same hole
  const Mesh holed = with_holes(icosphere(2), {{{1, 0, 0}}, {{0, 0, 1}}}, 30.);
  const Mesh holed_ell = transformed(holed, 1.5, 1, 0.6, 0.1);
  const std::vector<std::pair<const Mesh*, const Mesh*>> pairs = {{&g, &h}, {&holed, &holed_ell}};
  const char* names[2] = {"grid vs bent grid", "sphere with 2 holes vs ellipsoid"};
  for (std::size_t c = 0; c < pairs.size(); ++c) {
    const Mesh &m1 = *pairs[c].first, &m2 = *pairs[c].second;
    const std::string what = names[c];
    std::size_t border_edges = 0;
    for (auto e : m1.edges())
      border_edges += m1.is_border(e);
    Map map(m1, m2);
    map.initialize_identical_connectivity();
    check_certificate(map, what + " trivial");
    CHECK(map.certify().boundary_meta_edges == border_edges,
          what << ": boundary meta edges " << map.certify().boundary_meta_edges << " != "
               << border_edges);
    // boundary vertices alone first: they move along the boundary
    std::size_t moved = 0;
    for (int s = 0; s < 2; ++s)
      for (Vertex v : (s == 0 ? m1 : m2).vertices())
        if ((s == 0 ? m1 : m2).is_border(v))
          moved += map.optimize_vertex(s, v);
    CHECK(moved > 0, what << ": no boundary vertex moved");
    check_certificate(map, what + " after moving boundary vertices");
    double e0;
    const double e = run_sweeps(map, 3, what, &e0);
    CHECK(e > e0 + 1e-3, what << ": optimization did not improve (" << e0 << " -> " << e << ")");
    CHECK(map.certify().boundary_meta_edges > border_edges,
          what << ": boundary vertices of the two meshes should interleave");
    check_export(map, m1, m2, what);
    check_round_trip(map, m1, m2, what);
    // corruption: a vertex of M2 on a boundary edge of M1 moved slightly inside its face
    auto& mm = map.meta_mesh();
    bool corrupted = false;
    for (std::size_t i = 0; i < mm.vertex_capacity() && !corrupted; ++i) {
      if (!mm.vertex(int(i)).alive || mm.kind(int(i)) != SMCP::Meta_vertex_kind::MESH_2_VERTEX)
        continue;
      auto& b = mm.vertex(int(i)).loc[0].second;
      const auto h0 = m1.halfedge(mm.vertex(int(i)).loc[0].first);
      for (int j = 0; j < 3 && !corrupted; ++j)
        if (b[j] == 0 && b[(j + 1) % 3] > 0 && b[(j + 2) % 3] > 0 &&
            m1.is_border(m1.opposite(j == 0 ? m1.next(h0) : j == 1 ? m1.prev(h0) : h0))) {
          b[j] = 1e-3;
          corrupted = true;
        }
    }
    CHECK(corrupted, what << ": no vertex of M2 on a boundary edge of M1 to corrupt");
    const SMCP::Certificate_report r = map.certify();
    CHECK(!r.is_valid() && r.off_boundary_edges[0] > 0,
          what << ": certificate accepted a vertex moved off the boundary");
  }
}

// the vertex split of Progressive_mesh::Refiner::split_next(): the faces around t
// counterclockwise from l to r move to the new vertex, placed at `pos`
Vertex split(Mesh& m, Vertex t, Vertex l, Vertex r, const Point& pos) {
  const auto h1 = m.halfedge(r, t), h2 = m.halfedge(l, t);
  const auto hnew = CGAL::Euler::split_vertex(h1, h2, m);
  const Vertex v = m.source(hnew);
  m.point(v) = pos;
  CGAL::Euler::split_face(m.prev(h1), m.opposite(hnew), m);
  CGAL::Euler::split_face(m.prev(h2), hnew, m);
  return v;
}

// refinement by vertex splits of both meshes (as in the coarse-to-fine driver): the map is
// updated after each split, then the new vertex, its parent and their neighbours are optimized
void test_vertex_splits() {
  Mesh m1 = icosphere(1), m2 = transformed(icosphere(1), 1.5, 1, 0.6);
  const double scale[2][3] = {{1, 1, 1}, {1.5, 1, 0.6}};
  Map map(m1, m2);
  map.initialize_identical_connectivity();
  Lcg rng{7};
  std::size_t failed = 0, done = 0;
  for (int round = 0; round < 4; ++round)
    for (int side : {1, 0}) {
      Mesh& m = side == 0 ? m1 : m2;
      for (int it = 0; it < 25; ++it) {
        const Vertex t = Vertex(Mesh::size_type(rng.next() * m.number_of_vertices()));
        std::vector<Vertex> ring;
        const auto h0 = m.opposite(m.halfedge(t));
        auto h = h0;
        do {
          ring.push_back(m.target(h));
          h = m.opposite(m.prev(h));
        } while (h != h0);
        const std::size_t k = ring.size();
        const Vertex l = ring[0], r = ring[k / 2];
        double c[3] = {0, 0, 0};
        for (std::size_t j = 0; j <= k / 2; ++j) {
          c[0] += m.point(ring[j]).x() / (k / 2 + 1);
          c[1] += m.point(ring[j]).y() / (k / 2 + 1);
          c[2] += m.point(ring[j]).z() / (k / 2 + 1);
        }
        const Point& pt = m.point(t);
        double q[3] = {pt.x() + 0.35 * (c[0] - pt.x()), pt.y() + 0.35 * (c[1] - pt.y()),
                       pt.z() + 0.35 * (c[2] - pt.z())};
        // back onto the sphere / ellipsoid
        double n = 0;
        for (int j = 0; j < 3; ++j)
          n += (q[j] / scale[side][j]) * (q[j] / scale[side][j]);
        n = std::sqrt(n);
        const Vertex v = split(m, t, l, r, Point(q[0] / n, q[1] / n, q[2] / n));
        ++done;
        if (!map.split_vertex(side, t, v)) {
          ++failed;
          continue;
        }
        std::vector<Vertex> local{t, v};
        for (Vertex w : vertices_around_target(m.halfedge(v), m))
          local.push_back(w);
        for (Vertex w : local)
          map.optimize_vertex(side, w);
      }
      check_certificate(map, "vertex splits, round " + std::to_string(round) + " side " +
                                 std::to_string(side));
    }
  CHECK(failed == 0, "vertex splits: " << failed << " of " << done << " map updates failed");
  double e0;
  run_sweeps(map, 2, "after vertex splits", &e0);
  check_export(map, m1, m2, "after vertex splits");
  check_round_trip(map, m1, m2, "after vertex splits");
  std::cout << "vertex splits: " << done << " splits, meshes " << m1.number_of_vertices() << " / "
            << m2.number_of_vertices() << " vertices" << std::endl;
}

// the optimizer options, and fixed vertices (landmarks) whose images never move
void test_options_and_fixed() {
  Mesh s = icosphere(2), ell = transformed(s, 1.5, 1, 0.6);
  for (int variant = 0; variant < 2; ++variant) {
    Map::Optimizer_options opt;
    opt.try_current_layout = variant == 0;
    opt.remove_unneeded_kinks = variant == 1;
    opt.line_search_rounds = 1 + variant;
    Map map(s, ell, opt);
    map.initialize_identical_connectivity();
    std::vector<Vertex> fixed = {Vertex(0), Vertex(5), Vertex(11), Vertex(40)};
    for (Vertex v : fixed) {
      map.set_fixed(0, v);
      map.set_fixed(1, v);
    }
    const double e0 = map.stretch_efficiency();
    map.optimize_sweep();
    map.optimize_sweep();
    const double e1 = map.stretch_efficiency();
    CHECK(e1 > e0, "options variant " << variant << ": no improvement");
    check_certificate(map, "options variant " + std::to_string(variant));
    // the fixed pairs are still coincident: image of the vertex is the vertex
    for (Vertex v : fixed) {
      const auto& mm = map.meta_mesh();
      const int m = mm.meta_vertex_of(0, v);
      CHECK(m >= 0 && mm.meta_vertex_of(1, v) == m &&
                mm.kind(m) == SMCP::Meta_vertex_kind::COINCIDENT,
            "fixed vertex " << v << " moved (variant " << variant << ")");
    }
    std::size_t kinks = 0;
    const auto& mm = map.meta_mesh();
    for (std::size_t i = 0; i < mm.vertex_capacity(); ++i)
      kinks += mm.vertex(int(i)).alive && mm.kind(int(i)) == SMCP::Meta_vertex_kind::KINK;
    std::cout << "options variant " << variant << ": efficiency " << e0 << " -> " << e1
              << ", kinks " << kinks << std::endl;
  }
}

int main(int argc, char** argv) {
  (void)argc;
  (void)argv;
  const auto t0 = std::chrono::steady_clock::now();
  test_metrics();
  test_certificate_can_fail();
  test_boundaries();
  test_vertex_splits();
  test_options_and_fixed();

  // identical-connectivity pairs: trivial map, then sweeps
  Mesh s = icosphere(2);
  Mesh ell = transformed(s, 1.5, 1, 0.6);
  Mesh bumpy = transformed(s, 1, 1, 1, 0.25);
  {
    Map map(s, ell);
    map.initialize_identical_connectivity();
    check_certificate(map, "sphere-ellipsoid trivial");
    double e0;
    const double e = run_sweeps(map, 3, "sphere-ellipsoid", &e0);
    CHECK(e > e0 + 1e-4, "sphere-ellipsoid: optimization did not improve (" << e0 << " -> " << e << ")");
    check_export(map, s, ell, "sphere-ellipsoid");
    check_round_trip(map, s, ell, "sphere-ellipsoid");
  }
  {
    Map map(s, bumpy);
    map.initialize_identical_connectivity();
    double e0;
    const double e = run_sweeps(map, 3, "sphere-bumpy", &e0);
    CHECK(e > e0 + 1e-4, "sphere-bumpy: optimization did not improve (" << e0 << " -> " << e << ")");
    check_export(map, s, bumpy, "sphere-bumpy");
    check_round_trip(map, s, bumpy, "sphere-bumpy");
  }
  // different connectivity: central projection between two tessellations of the sphere
  {
    Mesh s1 = icosphere(2);
    Mesh s2_sphere = rotated(icosphere(3), 0.37);
    Map proj(s1, s2_sphere);
    proj.initialize_by_central_projection();
    check_certificate(proj, "central projection");
    check_export(proj, s1, s2_sphere, "central projection");
    check_round_trip(proj, s1, s2_sphere, "central projection");
    std::cout << "central projection: meta vertices " << proj.number_of_meta_vertices()
              << " meta triangles " << proj.number_of_meta_triangles() << " efficiency "
              << proj.stretch_efficiency() << std::endl;
    double e0;
    const double e = run_sweeps(proj, 2, "projected spheres", &e0);
    CHECK(e >= e0, "projected spheres: efficiency decreased");
    check_export(proj, s1, s2_sphere, "projected spheres optimized");
    check_round_trip(proj, s1, s2_sphere, "projected spheres optimized");
  }
  // different connectivity and a real distortion: sphere -> ellipsoid of another tessellation,
  // initialized by central projection
  {
    Mesh s1 = icosphere(2);
    Mesh s2 = transformed(rotated(icosphere(3), 0.37), 1.5, 1, 0.6);
    Map map(s1, s2);
    map.initialize_by_central_projection();
    check_certificate(map, "sphere-ellipsoid projection");
    double e0;
    const double e = run_sweeps(map, 3, "sphere-ellipsoid (different connectivity)", &e0);
    CHECK(e > e0 + 1e-3, "sphere-ellipsoid (different connectivity): no improvement");
    check_export(map, s1, s2, "sphere-ellipsoid (different connectivity)");
    check_round_trip(map, s1, s2, "sphere-ellipsoid (different connectivity)");
  }
  const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::cout << "total " << secs << " s" << std::endl;
  if (failures)
    std::cerr << failures << " failure(s)" << std::endl;
  else
    std::cout << "all tests passed" << std::endl;
  return failures ? 1 : 0;
}
