// Copyright (c) 2026 The Advancing_front_meshing project.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s): The Advancing_front_meshing team

// Tests of CGAL::Advancing_front_meshing::Triangle_mesh_surface.
// Usage: test_triangle_mesh_surface <CGAL data directory with meshes/*.off>
//   (e.g. /tmp/cgaldata/data/meshes); returns non-zero on failure.

#include <CGAL/Advancing_front_meshing/Triangle_mesh_surface.h>

#include <CGAL/AABB_face_graph_triangle_primitive.h>
#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polyhedron_3.h>
#include <CGAL/Real_timer.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Timer.h>
#include <CGAL/boost/graph/Euler_operations.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <iterator>
#include <limits>
#include <map>
#include <random>
#include <set>
#include <string>
#include <thread>
#include <vector>

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef K::FT FT;
typedef K::Point_3 Point;
typedef K::Vector_3 Vector;
typedef CGAL::Surface_mesh<Point> Mesh;
typedef CGAL::Polyhedron_3<K> Polyhedron;
typedef boost::graph_traits<Mesh>::vertex_descriptor vertex_descriptor;
namespace AFM = CGAL::Advancing_front_meshing;
typedef AFM::Triangle_mesh_surface<Mesh> Surface;
typedef AFM::Triangle_mesh_surface<Polyhedron> Poly_surface;

static int failures = 0;

#define CHECK(cond, msg)                                                                           \
  do {                                                                                             \
    if (!(cond)) {                                                                                 \
      std::cerr << "FAILED (line " << __LINE__ << "): " << msg << "   [" #cond "]" << std::endl;   \
      ++failures;                                                                                  \
    }                                                                                              \
  } while (0)

// ---------------------------------------------------------------------------------------------
// helpers

// distance to a mesh with CGAL's own face-graph AABB tree (independent of the tested class)
template <class TM>
struct Reference_distance {
  typedef CGAL::AABB_face_graph_triangle_primitive<TM> Primitive;
  typedef CGAL::AABB_traits<K, Primitive> Traits;
  typedef CGAL::AABB_tree<Traits> Tree;
  Tree tree;
  explicit Reference_distance(const TM& tm) : tree(faces(tm).first, faces(tm).second, tm) {
    tree.accelerate_distance_queries();
  }
  double operator()(const Point& p) const { return std::sqrt(tree.squared_distance(p)); }
};

double angle_degrees(const Vector& a, const Vector& b) {
  const double c = a * b / std::sqrt(a.squared_length() * b.squared_length());
  return std::acos((std::max)(-1., (std::min)(1., c))) * 180. / CGAL_PI;
}

Vector unit(const Vector& v) { return v / std::sqrt(v.squared_length()); }

// the ring of (p1, p2, d1, d2): center and radius
void ring_of(const Point& p1, const Point& p2, double d1, double d2, Point& c, double& r) {
  const Vector w = p2 - p1;
  const double L = std::sqrt(w.squared_length());
  const double a = (L * L + d1 * d1 - d2 * d2) / (2 * L);
  c = p1 + (a / L) * w;
  r = std::sqrt(d1 * d1 - a * a);
}

// a "front-like" configuration: edge (p1, p2), the tentative apex of an equilateral-ish
// triangle to the left of p1->p2 seen from `n`, lengths d1, d2
Point tentative_point(const Point& p1, const Point& p2, double d1, double d2, const Vector& n) {
  Point c;
  double r;
  ring_of(p1, p2, d1, d2, c, r);
  const Vector left = CGAL::cross_product(n, p2 - p1);
  const Vector w = unit(p2 - p1);
  const Vector side = left - (left * w) * w;
  return c + r * unit(side);
}

struct Ring_check {
  std::size_t calls = 0, found = 0, bad = 0;
  double seconds = 0;
};

// checks a successful ring projection: on the ring (relative 1e-9), on the mesh, on the side
// of t, normal unit and agreeing with the hint
template <class Dist>
bool check_ring_result(const Point& p1, const Point& p2, double d1, double d2, const Point& t,
                       const Vector& hint, const Point& q, const Vector& n, const Dist& dist,
                       double mesh_tolerance, std::string& why) {
  const double e1 = std::abs(std::sqrt(CGAL::squared_distance(q, p1)) - d1) / d1;
  const double e2 = std::abs(std::sqrt(CGAL::squared_distance(q, p2)) - d2) / d2;
  Point c;
  double r;
  ring_of(p1, p2, d1, d2, c, r);
  const double side = (q - c) * (t - c);
  const double dm = dist(q);
  const double nl = std::sqrt(n.squared_length());
  if (e1 > 1e-9 || e2 > 1e-9)
    why = "not on the ring: relative errors " + std::to_string(e1) + ", " + std::to_string(e2);
  else if (dm > mesh_tolerance)
    why = "not on the mesh: distance " + std::to_string(dm);
  else if (side < -1e-12 * r * r)
    why = "more than a quarter turn from t";
  else if (std::abs(nl - 1) > 1e-9 || !(n * hint > 0))
    why = "bad normal";
  else
    return true;
  return false;
}

// ---------------------------------------------------------------------------------------------
// (1) sphere

Mesh make_icosphere(double R, int levels) {
  const double g = (1 + std::sqrt(5.)) / 2;
  std::vector<Vector> v = {{-1, g, 0}, {1, g, 0}, {-1, -g, 0}, {1, -g, 0},
                           {0, -1, g}, {0, 1, g}, {0, -1, -g}, {0, 1, -g},
                           {g, 0, -1}, {g, 0, 1}, {-g, 0, -1}, {-g, 0, 1}};
  for (Vector& x : v)
    x = unit(x);
  std::vector<std::array<int, 3>> f = {{0, 11, 5}, {0, 5, 1},  {0, 1, 7},   {0, 7, 10}, {0, 10, 11},
                                       {1, 5, 9},  {5, 11, 4}, {11, 10, 2}, {10, 7, 6}, {7, 1, 8},
                                       {3, 9, 4},  {3, 4, 2},  {3, 2, 6},   {3, 6, 8},  {3, 8, 9},
                                       {4, 9, 5},  {2, 4, 11}, {6, 2, 10},  {8, 6, 7},  {9, 8, 1}};
  for (int l = 0; l < levels; ++l) {
    std::map<std::pair<int, int>, int> mid;
    auto midpoint = [&](int a, int b) {
      const std::pair<int, int> key(std::min(a, b), std::max(a, b));
      auto it = mid.find(key);
      if (it != mid.end())
        return it->second;
      v.push_back(unit(v[a] + v[b]));
      mid[key] = int(v.size()) - 1;
      return int(v.size()) - 1;
    };
    std::vector<std::array<int, 3>> g2;
    for (const auto& t : f) {
      const int ab = midpoint(t[0], t[1]), bc = midpoint(t[1], t[2]), ca = midpoint(t[2], t[0]);
      g2.push_back({t[0], ab, ca});
      g2.push_back({t[1], bc, ab});
      g2.push_back({t[2], ca, bc});
      g2.push_back({ab, bc, ca});
    }
    f.swap(g2);
  }
  Mesh m;
  std::vector<vertex_descriptor> vd;
  for (const Vector& x : v)
    vd.push_back(m.add_vertex(CGAL::ORIGIN + R * x));
  for (auto t : f) {
    const Vector n = CGAL::cross_product(v[t[1]] - v[t[0]], v[t[2]] - v[t[0]]);
    if (n * (v[t[0]] + v[t[1]] + v[t[2]]) < 0)
      std::swap(t[1], t[2]);
    m.add_face(vd[t[0]], vd[t[1]], vd[t[2]]);
  }
  return m;
}

void test_sphere() {
  const double R = 2.;
  const Mesh m = make_icosphere(R, 5);
  CGAL::Real_timer timer;
  timer.start();
  const Surface s(m);
  timer.stop();
  std::cout << "sphere: " << num_vertices(m) << " vertices, construction " << timer.time() << " s"
            << std::endl;
  CHECK(s.number_of_boundary_loops() == 0, "sphere has no border");
  CHECK(s.number_of_components() == 1 && s.number_of_seeds() == 1, "sphere: one seed");
  CHECK(std::abs(CGAL::to_double(s.area()) - 4 * CGAL_PI * R * R) < 1e-2 * 4 * CGAL_PI * R * R,
        "sphere area");

  double worst_k = 0, worst_n = 0;
  for (std::size_t i = 0; i < s.number_of_vertices(); ++i) {
    worst_k = (std::max)(worst_k, std::abs(CGAL::to_double(s.vertex_max_curvature(i)) * R - 1));
    worst_n =
        (std::max)(worst_n, angle_degrees(s.vertex_normal(i), s.vertex_point(i) - CGAL::ORIGIN));
  }
  std::cout << "  vertex curvature: max relative error " << worst_k
            << ", normal: max angle to radial " << worst_n << " deg" << std::endl;
  CHECK(worst_k < 0.05, "sphere curvature within 5% of 1/R at the vertices");
  CHECK(worst_n < 1., "sphere normals within 1 degree of radial");

  std::vector<std::pair<Point, FT>> samples;
  s.curvature_samples(std::back_inserter(samples));
  CHECK(samples.size() == num_vertices(m), "one curvature sample per vertex");

  std::vector<Point> seeds;
  s.seeds(std::back_inserter(seeds));
  CHECK(seeds.size() == 1 &&
            std::abs(std::sqrt((seeds[0] - CGAL::ORIGIN).squared_length()) - R) < 1e-3 * R,
        "the sphere seed lies on the sphere");

  const Reference_distance<Mesh> dist(m);
  std::mt19937 rng(1);
  std::normal_distribution<double> gauss;
  std::uniform_real_distribution<double> uni(-1, 1);
  double worst_proj = 0, worst_pn = 0, worst_pk = 0;
  for (int i = 0; i < 2000; ++i) {
    const Vector dir = unit(Vector(gauss(rng), gauss(rng), gauss(rng)));
    const Point p = CGAL::ORIGIN + R * (1 + 0.05 * uni(rng)) * dir;
    Point q;
    Vector n;
    CHECK(s.project(p, q, n), "project succeeds");
    worst_proj =
        (std::max)(worst_proj, std::abs(std::sqrt((q - CGAL::ORIGIN).squared_length()) - R));
    worst_pn = (std::max)(worst_pn, angle_degrees(n, q - CGAL::ORIGIN));
    worst_pn = (std::max)(worst_pn, angle_degrees(s.normal(q), q - CGAL::ORIGIN));
    worst_pk = (std::max)(worst_pk, std::abs(CGAL::to_double(s.max_curvature(q)) * R - 1));
    CHECK(dist(q) < 1e-12, "projected point on the mesh");
  }
  std::cout << "  project: max | |q| - R | = " << worst_proj << ", normal max angle " << worst_pn
            << " deg, curvature max rel. error " << worst_pk << std::endl;
  CHECK(worst_proj < 1e-3 * R, "project() lands at distance ~R from the center");
  CHECK(worst_pn < 1., "interpolated normals within 1 degree of radial");
  CHECK(worst_pk < 0.05, "interpolated curvature within 5% of 1/R");

  // ring projections between two points of the sphere
  struct Config {
    Point p1, p2, t;
    Vector n1;
    double d1, d2;
  };
  std::vector<Config> configs;
  for (int i = 0; i < 2000; ++i) {
    const Vector dir = unit(Vector(gauss(rng), gauss(rng), gauss(rng)));
    Config cf;
    Vector n2;
    s.project(CGAL::ORIGIN + R * dir, cf.p1, cf.n1);
    const Vector tangent =
        unit(CGAL::cross_product(cf.n1, Vector(gauss(rng), gauss(rng), gauss(rng))));
    const double e = R * (0.01 + 0.1 * (uni(rng) + 1) / 2);
    s.project(cf.p1 + e * tangent, cf.p2, n2);
    const double L = std::sqrt(CGAL::squared_distance(cf.p1, cf.p2));
    cf.d1 = L * (0.8 + 0.4 * (uni(rng) + 1) / 2);
    cf.d2 = L * (0.8 + 0.4 * (uni(rng) + 1) / 2);
    cf.t = tentative_point(cf.p1, cf.p2, cf.d1, cf.d2, cf.n1);
    configs.push_back(cf);
  }
  std::vector<Point> qs(configs.size());
  std::vector<Vector> ns(configs.size());
  std::vector<char> oks(configs.size());
  Ring_check rc;
  CGAL::Timer cpu;
  cpu.start();
  for (std::size_t i = 0; i < configs.size(); ++i) {
    const Config& cf = configs[i];
    oks[i] = s.project_on_ring(cf.p1, cf.p2, cf.d1, cf.d2, cf.t, cf.n1, qs[i], ns[i]);
  }
  cpu.stop();
  rc.seconds = cpu.time();
  rc.calls = configs.size();
  double worst_exact = 0;
  for (std::size_t i = 0; i < configs.size(); ++i) {
    const Config& cf = configs[i];
    if (!oks[i])
      continue;
    ++rc.found;
    std::string why;
    if (!check_ring_result(cf.p1, cf.p2, cf.d1, cf.d2, cf.t, cf.n1, qs[i], ns[i], dist, 1e-9,
                           why)) {
      if (rc.bad++ < 5)
        std::cerr << "  sphere ring: " << why << std::endl;
    }
    worst_exact =
        (std::max)(worst_exact, std::abs(std::sqrt((qs[i] - CGAL::ORIGIN).squared_length()) - R));
  }
  std::cout << "  project_on_ring: " << rc.found << "/" << rc.calls << " found, "
            << 1e6 * rc.seconds / rc.calls << " us/call (CPU), max | |q| - R | = " << worst_exact
            << std::endl;
  CHECK(rc.bad == 0, "sphere ring projections are on the ring, on the mesh, on the side of t");
  CHECK(rc.found == rc.calls, "sphere ring projections all succeed");

  // concurrency: the same queries from two threads give the same answers
  std::vector<std::array<Point, 3>> cconfigs;
  for (int i = 0; i < 4000; ++i) {
    const Vector dir = unit(Vector(gauss(rng), gauss(rng), gauss(rng)));
    Point p1, p2;
    Vector n1, n2;
    s.project(CGAL::ORIGIN + R * dir, p1, n1);
    s.project(p1 + 0.1 * R * unit(CGAL::cross_product(n1, Vector(1, 2, 3))), p2, n2);
    cconfigs.push_back({p1, p2, tentative_point(p1, p2, 0.1 * R, 0.1 * R, n1)});
  }
  auto run = [&](std::vector<Point>& out) {
    out.assign(cconfigs.size(), CGAL::ORIGIN);
    for (std::size_t i = 0; i < cconfigs.size(); ++i) {
      Vector n = s.normal(cconfigs[i][0]);
      Point q;
      if (s.project_on_ring(cconfigs[i][0], cconfigs[i][1], 0.1 * R, 0.1 * R, cconfigs[i][2], n, q,
                            n))
        out[i] = q;
    }
  };
  std::vector<Point> seq, a, b;
  run(seq);
  std::thread ta([&] { run(a); }), tb([&] { run(b); });
  ta.join();
  tb.join();
  CHECK(a == seq && b == seq, "concurrent queries give the sequential answers");
}

// ---------------------------------------------------------------------------------------------
// (2) planar grid with a border

Mesh make_grid(int n) {
  Mesh m;
  std::vector<vertex_descriptor> v;
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i)
      v.push_back(m.add_vertex(Point(double(i) / n, double(j) / n, 0)));
  auto id = [n](int i, int j) { return j * (n + 1) + i; };
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) { // counterclockwise seen from +z
      m.add_face(v[id(i, j)], v[id(i + 1, j)], v[id(i + 1, j + 1)]);
      m.add_face(v[id(i, j)], v[id(i + 1, j + 1)], v[id(i, j + 1)]);
    }
  return m;
}

void test_grid() {
  const int N = 10;
  const Mesh m = make_grid(N);
  const Surface s(m);
  CHECK(s.number_of_boundary_loops() == 1, "grid: one boundary loop");
  CHECK(s.number_of_seeds() == 0 && s.number_of_components() == 1, "grid: no seed");
  CHECK(std::abs(CGAL::to_double(s.area()) - 1) < 1e-12, "grid area");
  std::vector<std::vector<Point>> loops;
  s.boundary_loops(std::back_inserter(loops));
  CHECK(loops.size() == 1 && loops[0].size() == std::size_t(4 * N), "grid loop has 4N points");
  if (loops.size() == 1) {
    double a2 = 0; // twice the signed area seen from +z
    for (std::size_t i = 0; i < loops[0].size(); ++i) {
      const Point& p = loops[0][i];
      const Point& q = loops[0][(i + 1) % loops[0].size()];
      a2 += p.x() * q.y() - q.x() * p.y();
    }
    CHECK(std::abs(a2 / 2 - 1) < 1e-12,
          "grid loop counterclockwise seen from +z (signed area " << a2 / 2 << ")");
  }
  double kmax = 0, nmax = 0;
  for (std::size_t i = 0; i < s.number_of_vertices(); ++i) {
    kmax = (std::max)(kmax, CGAL::to_double(s.vertex_max_curvature(i)));
    nmax = (std::max)(nmax, angle_degrees(s.vertex_normal(i), Vector(0, 0, 1)));
  }
  CHECK(kmax < 1e-8, "grid curvature ~0 (max " << kmax << ")");
  CHECK(nmax < 1e-8, "grid normals +z");

  Point q;
  Vector n;
  CHECK(s.project(Point(0.33, 0.71, 0.5), q, n) &&
            CGAL::squared_distance(q, Point(0.33, 0.71, 0)) < 1e-24 &&
            angle_degrees(n, Vector(0, 0, 1)) < 1e-8,
        "grid projection");

  // generic ring: compare with the analytic circle-plane intersection
  {
    const Point p1(0.43, 0.51, 0), p2(0.58, 0.47, 0.02);
    const double d1 = 0.12, d2 = 0.1;
    Point c;
    double r;
    ring_of(p1, p2, d1, d2, c, r);
    // ring: c + r (cos a u + sin a v); intersection with z = 0
    const Vector w = unit(p2 - p1);
    const Vector u0 = unit(CGAL::cross_product(w, Vector(0, 0, 1)));
    const Vector v0 = CGAL::cross_product(w, u0);
    // c.z + r (cos a u0.z + sin a v0.z) = 0, u0.z = 0
    const double sa = -c.z() / (r * v0.z());
    const double ca = std::sqrt(1 - sa * sa);
    const Point expected_plus = c + r * (ca * u0 + sa * v0);
    const Point expected_minus = c + r * (-ca * u0 + sa * v0);
    const Point t = c + r * u0 + Vector(0, 0, 0.05);
    CHECK(s.project_on_ring(p1, p2, d1, d2, t, Vector(0, 0, 1), q, n), "grid ring found");
    CHECK(CGAL::squared_distance(q, expected_plus) < 1e-24,
          "grid ring matches the analytic intersection: " << q << " vs " << expected_plus);
    CHECK(angle_degrees(n, Vector(0, 0, 1)) < 1e-8, "grid ring normal");
    const Point t2 = c - r * u0 + Vector(0, 0, 0.05);
    CHECK(s.project_on_ring(p1, p2, d1, d2, t2, Vector(0, 0, 1), q, n) &&
              CGAL::squared_distance(q, expected_minus) < 1e-24,
          "grid ring, other side");
    CHECK(!s.project_on_ring(p1, p2, d1, d2, t, Vector(0, 0, -1), q, n),
          "grid ring: no point with a normal agreeing with -z");
    CHECK(!s.project_on_ring(p1, p2, 0.01, 0.01, t, Vector(0, 0, 1), q, n),
          "grid ring: spheres do not meet");
    CHECK(!s.project_on_ring(p1, p1, 0.1, 0.1, t, Vector(0, 0, 1), q, n), "grid ring: p1 = p2");
  }
  // ring through a grid vertex (the intersection is on edges shared by six faces)
  {
    const Point p1(0.4, 0.5, 0), p2(0.6, 0.5, 0);
    const double d = std::sqrt(0.02);
    CHECK(s.project_on_ring(p1, p2, d, d, Point(0.5, 0.6, 0.3), Vector(0, 0, 1), q, n) &&
              CGAL::squared_distance(q, Point(0.5, 0.6, 0)) < 1e-20,
          "grid ring through a vertex: " << q);
  }
  // ring in the plane of the mesh: the point in the direction of t
  {
    const Point p1(0.5, 0.5, -0.1), p2(0.5, 0.5, 0.1);
    const double d = std::sqrt(0.01 + 0.04);
    CHECK(s.project_on_ring(p1, p2, d, d, Point(0.73, 0.5, 0.0), Vector(0, 0, 1), q, n) &&
              CGAL::squared_distance(q, Point(0.7, 0.5, 0)) < 1e-20,
          "grid ring coplanar with the mesh: " << q);
    // t outside the mesh: the closest point of the arc inside the mesh, on the border x = 1
    const Point p3(0.9, 0.5, -0.1), p4(0.9, 0.5, 0.1);
    CHECK(s.project_on_ring(p3, p4, d, d, Point(1.3, 0.5, 0.0), Vector(0, 0, 1), q, n) &&
              std::abs(q.x() - 1) < 1e-12 &&
              std::abs(std::sqrt(CGAL::squared_distance(q, Point(0.9, 0.5, 0))) - 0.2) < 1e-12,
          "grid ring coplanar, crossing the border: " << q);
  }
  // ring that misses the mesh
  CHECK(!s.project_on_ring(Point(2, 0.5, 0), Point(2.2, 0.5, 0), 0.15, 0.15, Point(2.1, 0.6, 0.3),
                           Vector(0, 0, 1), q, n),
        "grid ring away from the mesh");
}

// small and composite inputs
void test_small_and_composite() {
  // one triangle: one loop of three points, curvature 0 (fewer than 6 points), ring works
  {
    Mesh m;
    const auto a = m.add_vertex(Point(0, 0, 0)), b = m.add_vertex(Point(1, 0, 0)),
               c = m.add_vertex(Point(0, 1, 0));
    m.add_face(a, b, c);
    const Surface s(m);
    std::vector<std::vector<Point>> loops;
    s.boundary_loops(std::back_inserter(loops));
    CHECK(loops.size() == 1 && loops[0].size() == 3, "triangle: one loop of 3 points");
    if (loops.size() == 1 && loops[0].size() == 3)
      CHECK(CGAL::orientation(Point(loops[0][0].x(), loops[0][0].y(), 0),
                              Point(loops[0][1].x(), loops[0][1].y(), 0),
                              Point(loops[0][2].x(), loops[0][2].y(), 0),
                              Point(0, 0, 1)) == CGAL::POSITIVE,
            "triangle: loop counterclockwise seen from +z");
    CHECK(s.number_of_seeds() == 0 && s.vertex_max_curvature(0) == 0, "triangle: no seed, kappa 0");
    Point q;
    Vector n;
    CHECK(s.project_on_ring(Point(0.1, 0.1, 0), Point(0.3, 0.1, 0), 0.2, 0.2, Point(0.2, 0.3, 0.1),
                            Vector(0, 0, 1), q, n) &&
              std::abs(q.z()) < 1e-15 && std::abs(q.x() - 0.2) < 1e-12,
          "triangle: ring projection (a single primitive in the tree)");
    const double nan = std::numeric_limits<double>::quiet_NaN();
    CHECK(!s.project(Point(nan, 0, 0), q, n) && s.normal(Point(nan, 0, 0)) == CGAL::NULL_VECTOR,
          "non-finite query points are rejected");
  }
  // two spheres and a grid: three components, two seeds (one per sphere), one loop
  {
    Mesh m = make_icosphere(1, 2);
    Mesh other = make_icosphere(0.5, 2);
    for (vertex_descriptor v : vertices(other))
      other.point(v) = other.point(v) + Vector(5, 0, 0);
    m += other;
    m += make_grid(3);
    const Surface s(m);
    CHECK(s.number_of_components() == 3, "composite: 3 components");
    CHECK(s.number_of_boundary_loops() == 1, "composite: 1 loop");
    std::vector<Point> seeds;
    s.seeds(std::back_inserter(seeds));
    CHECK(seeds.size() == 2, "composite: 2 seeds");
    std::size_t near_first = 0, near_second = 0;
    for (const Point& p : seeds) {
      near_first += std::abs(std::sqrt((p - CGAL::ORIGIN).squared_length()) - 1) < 0.05;
      near_second += std::abs(std::sqrt(CGAL::squared_distance(p, Point(5, 0, 0))) - 0.5) < 0.05;
    }
    CHECK(near_first == 1 && near_second == 1, "composite: one seed on each sphere");
  }
}

// ---------------------------------------------------------------------------------------------
// (3) real data

template <class TM>
bool read_mesh(const std::string& file, TM& tm) {
  if (!CGAL::IO::read_polygon_mesh(file, tm) || faces(tm).empty()) {
    std::cerr << "FAILED: cannot read " << file << std::endl;
    ++failures;
    return false;
  }
  return true;
}

// loops follow the face halfedges along the border; every border halfedge is used once
template <class TM, class S>
void check_loops(const TM& tm, const S& s, const std::string& name) {
  typedef typename boost::graph_traits<TM>::halfedge_descriptor halfedge_descriptor;
  std::set<std::pair<Point, Point>> face_border_edges; // (source, target) of face halfedges
  std::size_t border_halfedges = 0;
  for (halfedge_descriptor h : halfedges(tm))
    if (is_border(h, tm)) {
      ++border_halfedges;
      const halfedge_descriptor o = opposite(h, tm);
      face_border_edges.insert(std::make_pair(get(CGAL::vertex_point, tm, source(o, tm)),
                                              get(CGAL::vertex_point, tm, target(o, tm))));
    }
  std::vector<std::vector<Point>> loops;
  s.boundary_loops(std::back_inserter(loops));
  std::size_t total = 0, wrong = 0;
  for (const auto& loop : loops) {
    total += loop.size();
    for (std::size_t i = 0; i < loop.size(); ++i)
      wrong += face_border_edges.count(std::make_pair(loop[i], loop[(i + 1) % loop.size()])) == 0;
  }
  CHECK(total == border_halfedges, name << ": the loops cover the border");
  CHECK(wrong == 0, name << ": loops follow the face halfedges (" << wrong << " reversed)");
}

// Reference for project_on_ring, independent of the tested code: every face is intersected
// with the ring through CGAL's plane-plane intersection, then the best candidate is chosen by
// the same rule (|angle| <= 90 degrees, interpolated normal . hint > 0, smallest |angle|).
template <class TM, class S>
bool brute_force_ring(const TM& tm, const S& s, const std::map<Point, std::size_t>& index,
                      const Point& p1, const Point& p2, double d1, double d2, const Point& t,
                      const Vector& hint, Point& best) {
  typedef typename boost::graph_traits<TM>::face_descriptor fd;
  Point c;
  double r;
  ring_of(p1, p2, d1, d2, c, r);
  const Vector w = unit(p2 - p1);
  Vector u = t - c;
  u = unit(u - (u * w) * w);
  const K::Plane_3 ring_plane(c, w);
  double best_cos = -1;
  bool found = false;
  for (fd f : faces(tm)) {
    std::array<Point, 3> P;
    std::array<std::size_t, 3> id;
    int k = 0;
    for (auto h : CGAL::halfedges_around_face(halfedge(f, tm), tm)) {
      P[k] = get(CGAL::vertex_point, tm, target(h, tm));
      id[k] = index.at(P[k]);
      ++k;
    }
    const double s0 = (P[0] - c) * w, s1 = (P[1] - c) * w, s2 = (P[2] - c) * w;
    if ((s0 > 1e-12 && s1 > 1e-12 && s2 > 1e-12) || (s0 < -1e-12 && s1 < -1e-12 && s2 < -1e-12))
      continue;
    const K::Plane_3 face_plane(P[0], P[1], P[2]);
    const auto inter = CGAL::intersection(ring_plane, face_plane);
    if (!inter)
      continue;
    const K::Line_3* line = boost::get<K::Line_3>(&*inter);
    if (!line)
      continue; // coplanar: does not happen on these models
    const Point o = line->point(0);
    const Vector dv = line->to_vector();
    // |o + x dv - c|^2 = r^2
    const double A = dv.squared_length(), B = 2 * (dv * (o - c)),
                 C = (o - c).squared_length() - r * r;
    const double disc = B * B - 4 * A * C;
    if (disc < 0)
      continue;
    const Vector nf = CGAL::cross_product(P[1] - P[0], P[2] - P[0]);
    for (double x : {(-B - std::sqrt(disc)) / (2 * A), (-B + std::sqrt(disc)) / (2 * A)}) {
      const Point q = o + x * dv;
      std::array<double, 3> bary;
      for (int j = 0; j < 3; ++j)
        bary[j] =
            CGAL::cross_product(P[(j + 1) % 3] - q, P[(j + 2) % 3] - q) * nf / nf.squared_length();
      if (bary[0] < -1e-9 || bary[1] < -1e-9 || bary[2] < -1e-9)
        continue;
      const double cs = (q - c) * u / r;
      if (cs < 0 || cs <= best_cos)
        continue;
      Vector n = CGAL::NULL_VECTOR;
      for (int j = 0; j < 3; ++j)
        n = n + (std::max)(0., bary[j]) * s.vertex_normal(id[j]);
      if (!(n * hint > 0))
        continue;
      best_cos = cs;
      best = q;
      found = true;
    }
  }
  return found;
}

// random front-like configurations: p1p2 a face halfedge (the face lies on its left, like the
// unmeshed side of a front edge), d1 = d2 = e = |p1p2|, t the apex of the equilateral triangle
// in the tangent plane of p1, the hint the normal at p1. Checks every result, compares the
// first `brute_force` ones with the reference, and requires a success rate of `min_success`
// on configurations whose face has no vertex on the border.
template <class TM, class S>
Ring_check ring_consistency(const TM& tm, const S& s, const std::string& name, int count,
                            double min_success, int brute_force,
                            std::vector<std::pair<Point, bool>>* results = nullptr) {
  typedef typename boost::graph_traits<TM>::halfedge_descriptor hd;
  std::vector<hd> hs;
  for (hd h : halfedges(tm))
    if (!is_border(h, tm))
      hs.push_back(h);
  std::vector<std::array<Point, 3>> configs;
  std::vector<Vector> hints;
  std::vector<double> lengths;
  std::vector<char> interior; // no vertex of the face on the border
  std::mt19937 rng(7);
  std::map<Point, std::size_t> index; // point -> vertex number of the surface
  for (std::size_t i = 0; i < s.number_of_vertices(); ++i)
    index[s.vertex_point(i)] = i;
  for (int i = 0; i < count; ++i) {
    const hd h = hs[rng() % hs.size()];
    const Point p1 = get(CGAL::vertex_point, tm, source(h, tm));
    const Point p2 = get(CGAL::vertex_point, tm, target(h, tm));
    const Vector n1 = s.vertex_normal(index[p1]);
    const double e = std::sqrt(CGAL::squared_distance(p1, p2));
    interior.push_back(!is_border(source(h, tm), tm) && !is_border(target(h, tm), tm) &&
                       !is_border(target(next(h, tm), tm), tm));
    configs.push_back({p1, p2, tentative_point(p1, p2, e, e, n1)});
    hints.push_back(n1);
    lengths.push_back(e);
  }
  const Reference_distance<TM> dist(tm);
  const double tol = 1e-9 * CGAL::to_double(s.bbox_diagonal());
  Ring_check rc;
  std::vector<Point> qs(configs.size());
  std::vector<Vector> ns(configs.size());
  std::vector<char> ok(configs.size());
  CGAL::Timer timer; // CPU time: the machine may be shared
  timer.start();
  for (std::size_t i = 0; i < configs.size(); ++i)
    ok[i] = s.project_on_ring(configs[i][0], configs[i][1], lengths[i], lengths[i], configs[i][2],
                              hints[i], qs[i], ns[i]);
  timer.stop();
  rc.seconds = timer.time();
  rc.calls = configs.size();
  std::size_t interior_calls = 0, interior_found = 0, mismatches = 0, compared = 0;
  for (std::size_t i = 0; i < configs.size(); ++i) {
    if (results)
      results->push_back(std::make_pair(qs[i], bool(ok[i])));
    interior_calls += interior[i];
    interior_found += interior[i] && ok[i];
    if (int(i) < brute_force) {
      Point ref;
      const bool ref_ok = brute_force_ring(tm, s, index, configs[i][0], configs[i][1], lengths[i],
                                           lengths[i], configs[i][2], hints[i], ref);
      ++compared;
      if (ref_ok != bool(ok[i]) ||
          (ref_ok && CGAL::squared_distance(ref, qs[i]) > CGAL::square(1e-7 * lengths[i]))) {
        if (mismatches++ < 5)
          std::cerr << "  " << name << " ring " << i << ": tested " << bool(ok[i]) << " " << qs[i]
                    << ", reference " << ref_ok << " " << ref << std::endl;
      }
    }
    if (!ok[i])
      continue;
    ++rc.found;
    std::string why;
    if (!check_ring_result(configs[i][0], configs[i][1], lengths[i], lengths[i], configs[i][2],
                           hints[i], qs[i], ns[i], dist, tol, why) &&
        rc.bad++ < 5)
      std::cerr << "  " << name << " ring: " << why << std::endl;
  }
  std::cout << "  " << name << " project_on_ring (p1p2 a mesh edge, d1 = d2 = |p1p2|): " << rc.found
            << "/" << rc.calls << " found (" << interior_found << "/" << interior_calls
            << " away from the border), " << 1e6 * rc.seconds / rc.calls << " us/call (CPU); "
            << mismatches << "/" << compared << " differ from the brute-force reference"
            << std::endl;
  CHECK(rc.bad == 0, name << ": ring projections on the ring and on the mesh");
  CHECK(mismatches == 0, name << ": ring projections agree with the brute-force reference");
  // On coarse models an edge may be long compared to the radius of curvature: the ring then
  // meets only the far side of a thin part (rejected by the normal test) and the triangulator
  // falls back to project(). Near borders the ring may leave the mesh.
  CHECK(interior_found >= min_success * interior_calls,
        name << ": front-like ring projections succeed away from the border");
  return rc;
}

void test_model(const std::string& dir, const std::string& file, long loops, long seeds,
                double min_success, Mesh* keep = nullptr) {
  Mesh m;
  if (!read_mesh(dir + "/" + file, m))
    return;
  CGAL::Real_timer timer;
  timer.start();
  const Surface s(m);
  timer.stop();
  std::vector<std::pair<Point, FT>> samples;
  s.curvature_samples(std::back_inserter(samples));
  std::vector<double> k;
  for (const auto& x : samples)
    k.push_back(CGAL::to_double(x.second));
  std::sort(k.begin(), k.end());
  std::cout << file << ": " << num_vertices(m) << " vertices, construction " << timer.time()
            << " s, " << s.number_of_boundary_loops() << " loops, " << s.number_of_seeds()
            << " seeds, " << s.number_of_components() << " components; kappa * diagonal: "
            << "median " << k[k.size() / 2] * CGAL::to_double(s.bbox_diagonal()) << ", max "
            << k.back() * CGAL::to_double(s.bbox_diagonal()) << std::endl;
  CHECK(std::all_of(k.begin(), k.end(), [](double x) { return std::isfinite(x) && x >= 0; }),
        file << ": curvatures finite and non-negative");
  if (loops >= 0)
    CHECK(long(s.number_of_boundary_loops()) == loops, file << ": " << loops << " boundary loops");
  if (seeds >= 0)
    CHECK(long(s.number_of_seeds()) == seeds, file << ": " << seeds << " seeds");
  check_loops(m, s, file);
  const Reference_distance<Mesh> dist(m);
  std::vector<Point> sp;
  s.seeds(std::back_inserter(sp));
  for (const Point& p : sp)
    CHECK(dist(p) < 1e-12 * CGAL::to_double(s.bbox_diagonal()), file << ": seed on the mesh");
  ring_consistency(m, s, file, 20000, min_success, 500);

  // project / normal timings
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> uni(0, 1);
  const CGAL::Bbox_3 b = s.bbox();
  std::vector<Point> pts;
  for (int i = 0; i < 20000; ++i)
    pts.emplace_back(b.xmin() + uni(rng) * (b.xmax() - b.xmin()),
                     b.ymin() + uni(rng) * (b.ymax() - b.ymin()),
                     b.zmin() + uni(rng) * (b.zmax() - b.zmin()));
  // and points near the surface: vertices moved by 1% of the diagonal
  std::vector<Point> near;
  std::normal_distribution<double> gauss;
  const double sd = 0.01 * CGAL::to_double(s.bbox_diagonal());
  for (int i = 0; i < 20000; ++i)
    near.push_back(s.vertex_point(rng() % s.number_of_vertices()) +
                   sd * Vector(gauss(rng), gauss(rng), gauss(rng)));
  double sum = 0;
  for (const std::vector<Point>* set : {&pts, &near}) {
    CGAL::Timer cpu;
    cpu.start();
    for (const Point& p : *set) {
      Point q = CGAL::ORIGIN;
      Vector n;
      s.project(p, q, n);
      sum += q.x();
    }
    cpu.stop();
    std::cout << "  " << file << " project ("
              << (set == &pts ? "random points in the bbox" : "points near the surface")
              << "): " << 1e6 * cpu.time() / set->size() << " us/call (CPU)"
              << (sum == 1e300 ? " " : "") << std::endl;
  }
  if (keep)
    *keep = m;
}

// sequential vs parallel curvature on one model (the internal phase, timed)
void time_curvature(const std::string& file) {
  Mesh m;
  if (!read_mesh(file, m))
    return;
  AFM::internal::Triangle_mesh_vertex_adjacency adj;
  std::vector<Point> pts;
  for (vertex_descriptor v : vertices(m))
    pts.push_back(m.point(v));
  adj.offsets.push_back(0);
  for (vertex_descriptor v : vertices(m)) {
    for (auto h : CGAL::halfedges_around_target(v, m))
      adj.neighbors.push_back(std::uint32_t(source(h, m)));
    adj.offsets.push_back(adj.neighbors.size());
  }
  AFM::internal::Triangle_mesh_curvature_estimator<K> estimator(pts, adj, 3);
  std::vector<FT> k_seq, k_par;
  CGAL::Real_timer timer;
  timer.start();
  estimator.run(k_seq, false);
  timer.stop();
  const double t_seq = timer.time();
  timer.reset();
  timer.start();
  estimator.run(k_par, true);
  timer.stop();
  std::cout << "curvature (3-ring jets) on " << file << ": " << pts.size() << " vertices, "
            << "sequential " << t_seq << " s (" << 1e6 * t_seq / pts.size() << " us/vertex), "
#ifdef CGAL_LINKED_WITH_TBB
            << "TBB " << timer.time() << " s with " << std::thread::hardware_concurrency()
            << " hardware threads"
#else
            << "(no TBB)"
#endif
            << std::endl;
  CHECK(k_seq == k_par, "parallel and sequential curvature agree");
}

// The fast degree-2 jet fit (Degree2_jet_fitter: normal equations, one refinement step) against
// CGAL::Monge_via_jet_fitting on every vertex: kappa_max must agree to 1e-9 relative (floor:
// 1/diagonal, for the flat vertices). Real models, the same with random vertex noise (up to
// one mean edge length), and a random point cloud on a torus triangulated by its grid.
void check_jet_fitting_against_monge(const std::string& name, const Mesh& m, std::size_t ring) {
  AFM::internal::Triangle_mesh_vertex_adjacency adj;
  std::vector<Point> pts;
  CGAL::Bbox_3 bb;
  for (vertex_descriptor v : vertices(m)) {
    pts.push_back(m.point(v));
    bb += m.point(v).bbox();
  }
  const double diag = std::sqrt(CGAL::square(bb.xmax() - bb.xmin()) +
                                CGAL::square(bb.ymax() - bb.ymin()) +
                                CGAL::square(bb.zmax() - bb.zmin()));
  adj.offsets.push_back(0);
  for (vertex_descriptor v : vertices(m)) {
    for (auto h : CGAL::halfedges_around_target(v, m))
      adj.neighbors.push_back(std::uint32_t(source(h, m)));
    adj.offsets.push_back(adj.neighbors.size());
  }
  AFM::internal::Triangle_mesh_curvature_estimator<K> estimator(pts, adj, ring);
  std::vector<FT> fast, reference;
  CGAL::Real_timer t_fast, t_ref;
  t_fast.start();
  estimator.run(fast, false);
  t_fast.stop();
  estimator.set_use_monge_only(true);
  t_ref.start();
  estimator.run(reference, false);
  t_ref.stop();
  double worst = 0;
  std::size_t bad = 0;
  for (std::size_t i = 0; i < pts.size(); ++i) {
    const double a = CGAL::to_double(fast[i]), b = CGAL::to_double(reference[i]);
    const double d = std::abs(a - b) / (std::max)(std::abs(b), 1. / diag);
    worst = (std::max)(worst, d);
    if (!(d <= 1e-9))
      ++bad;
  }
  std::cout << "  jet fit vs Monge_via_jet_fitting, " << name << " (" << pts.size()
            << " vertices, ring " << ring << "): max relative difference " << worst << ", "
            << t_ref.time() / t_fast.time() << " times faster" << std::endl;
  CHECK(bad == 0, name << ": " << bad << " vertices where the jet fit differs from "
                       << "Monge_via_jet_fitting by more than 1e-9 (max " << worst << ")");
}

void test_jet_fitting(const std::string& dir) {
  std::mt19937 rng(7);
  for (const char* file : {"bunny00.off", "fandisk.off", "mesh_with_border.off"}) {
    Mesh m;
    if (!read_mesh(dir + "/" + file, m))
      continue;
    check_jet_fitting_against_monge(file, m, 3);
    if (std::string(file) == "fandisk.off")
      check_jet_fitting_against_monge(std::string(file) + " 1-ring", m, 1);
    double mean = 0;
    for (auto e : edges(m))
      mean += std::sqrt(CGAL::to_double(
          CGAL::squared_distance(m.point(source(halfedge(e, m), m)), m.point(target(halfedge(e, m), m)))));
    mean /= double(num_edges(m));
    for (double amplitude : {0.1, 1.0}) {
      Mesh noisy = m;
      std::uniform_real_distribution<double> u(-amplitude * mean, amplitude * mean);
      for (vertex_descriptor v : vertices(noisy))
        noisy.point(v) = noisy.point(v) + Vector(u(rng), u(rng), u(rng));
      check_jet_fitting_against_monge(std::string(file) + " with noise " + std::to_string(amplitude),
                                      noisy, 3);
    }
  }
  // a torus grid with random radii and random vertex jitter
  Mesh torus;
  const int nu = 60, nv = 25;
  std::uniform_real_distribution<double> jitter(-0.3, 0.3);
  std::vector<vertex_descriptor> grid(nu * nv);
  for (int i = 0; i < nu; ++i)
    for (int j = 0; j < nv; ++j) {
      const double a = 2 * CGAL_PI * (i + jitter(rng)) / nu, b = 2 * CGAL_PI * (j + jitter(rng)) / nv;
      const double r = 1 + 0.05 * jitter(rng);
      grid[i * nv + j] = torus.add_vertex(
          Point((3 + r * std::cos(b)) * std::cos(a), (3 + r * std::cos(b)) * std::sin(a), r * std::sin(b)));
    }
  for (int i = 0; i < nu; ++i)
    for (int j = 0; j < nv; ++j) {
      const vertex_descriptor a = grid[i * nv + j], b = grid[((i + 1) % nu) * nv + j],
                              c = grid[((i + 1) % nu) * nv + (j + 1) % nv],
                              d = grid[i * nv + (j + 1) % nv];
      torus.add_face(a, b, c);
      torus.add_face(a, c, d);
    }
  check_jet_fitting_against_monge("random torus", torus, 3);
}

// ---------------------------------------------------------------------------------------------
// (4) Polyhedron_3

void test_polyhedron(const std::string& dir, const Mesh& sm) {
  Polyhedron p;
  if (!read_mesh(dir + "/elephant-with-holes.off", p))
    return;
  const Poly_surface ps(p);
  const Surface ss(sm);
  CHECK(ps.number_of_boundary_loops() == ss.number_of_boundary_loops(), "Polyhedron: loops");
  CHECK(ps.number_of_seeds() == ss.number_of_seeds(), "Polyhedron: seeds");
  CHECK(ps.number_of_components() == ss.number_of_components(), "Polyhedron: components");
  CHECK(std::abs(CGAL::to_double(ps.area() - ss.area())) < 1e-12 * CGAL::to_double(ss.area()),
        "Polyhedron: area");
  std::vector<std::pair<Point, FT>> a, b;
  ps.curvature_samples(std::back_inserter(a));
  ss.curvature_samples(std::back_inserter(b));
  bool same = a.size() == b.size();
  for (std::size_t i = 0; same && i < a.size(); ++i)
    same = a[i].first == b[i].first && std::abs(CGAL::to_double(a[i].second - b[i].second)) <=
                                           1e-9 * (1 + CGAL::to_double(b[i].second));
  CHECK(same, "Polyhedron: same curvature samples as Surface_mesh");
  check_loops(p, ps, "Polyhedron elephant-with-holes");
  std::vector<std::pair<Point, bool>> ra, rb;
  ring_consistency(p, ps, "Polyhedron elephant-with-holes", 5000, 0.9, 200, &ra);
  ring_consistency(sm, ss, "Surface_mesh elephant-with-holes", 5000, 0.9, 0, &rb);
  // the two meshes have the same halfedge order, hence the same configurations
  std::size_t differ = 0;
  for (std::size_t i = 0; i < ra.size() && i < rb.size(); ++i)
    differ += ra[i].second != rb[i].second ||
              (ra[i].second && CGAL::squared_distance(ra[i].first, rb[i].first) > 1e-20);
  std::cout << "  Polyhedron vs Surface_mesh ring results differing: " << differ << "/" << ra.size()
            << std::endl;
  Point q1, q2;
  Vector n1, n2;
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> uni(0, 1);
  bool proj_same = true;
  for (int i = 0; i < 1000; ++i) {
    const CGAL::Bbox_3 bb = ss.bbox();
    const Point x(bb.xmin() + uni(rng) * (bb.xmax() - bb.xmin()),
                  bb.ymin() + uni(rng) * (bb.ymax() - bb.ymin()),
                  bb.zmin() + uni(rng) * (bb.zmax() - bb.zmin()));
    ps.project(x, q1, n1);
    ss.project(x, q2, n2);
    proj_same = proj_same && std::abs(std::sqrt(CGAL::squared_distance(x, q1)) -
                                      std::sqrt(CGAL::squared_distance(x, q2))) < 1e-12;
  }
  CHECK(proj_same, "Polyhedron: same projection distances as Surface_mesh");
}

// ---------------------------------------------------------------------------------------------
// (5) bad inputs and named parameters

template <class F>
void expect_error(F f, AFM::Error_code code, const std::string& what,
                  const std::string& message_part = "") {
  try {
    f();
    std::cerr << "FAILED: no exception for " << what << std::endl;
    ++failures;
  } catch (const AFM::Meshing_error& e) {
    std::cout << "  " << what << ": \"" << e.what() << "\"" << std::endl;
    CHECK(e.code() == code, what << ": error code");
    CHECK(std::string(e.what()).find('\n') == std::string::npos, what << ": one-line message");
    CHECK(message_part.empty() || std::string(e.what()).find(message_part) != std::string::npos,
          what << ": message mentions '" << message_part << "'");
  } catch (const std::exception& e) {
    std::cerr << "FAILED: wrong exception for " << what << ": " << e.what() << std::endl;
    ++failures;
  }
}

void test_bad_inputs() {
  std::cout << "bad inputs:" << std::endl;
  expect_error(
      [] {
        Mesh m;
        Surface s(m);
      },
      AFM::Error_code::INVALID_INPUT, "empty mesh");
  expect_error(
      [] {
        Mesh m;
        auto a = m.add_vertex(Point(0, 0, 0)), b = m.add_vertex(Point(1, 0, 0)),
             c = m.add_vertex(Point(1, 1, 0)), d = m.add_vertex(Point(0, 1, 0));
        m.add_face(a, b, c, d);
        Surface s(m);
      },
      AFM::Error_code::INVALID_INPUT, "quad face", "not triangles");
  expect_error(
      [] {
        Mesh m;
        auto a = m.add_vertex(Point(0, 0, 0)), b = m.add_vertex(Point(1, 0, 0)),
             c = m.add_vertex(Point(std::numeric_limits<double>::quiet_NaN(), 1, 0));
        m.add_face(a, b, c);
        Surface s(m);
      },
      AFM::Error_code::INVALID_INPUT, "NaN coordinate", "non-finite");
  expect_error(
      [] {
        Mesh m = make_grid(3);
        auto a = m.add_vertex(Point(5, 0, 0)), b = m.add_vertex(Point(6, 0, 0)),
             c = m.add_vertex(Point(7, 0, 0));
        m.add_face(a, b, c);
        Surface s(m);
      },
      AFM::Error_code::INVALID_INPUT, "degenerate face", "1 degenerate");
  expect_error(
      [] {
        Mesh m;
        auto o = m.add_vertex(Point(0, 0, 0));
        auto a = m.add_vertex(Point(1, 0, 0)), b = m.add_vertex(Point(0, 1, 0));
        auto c = m.add_vertex(Point(-1, 0, 0)), d = m.add_vertex(Point(0, -1, 0.5));
        m.add_face(o, a, b);
        m.add_face(o, c, d);
        Surface s(m);
      },
      AFM::Error_code::INVALID_INPUT, "non-manifold vertex", "non-manifold");
  expect_error(
      [] {
        Mesh m = make_grid(3);
        CGAL::Euler::remove_face(halfedge(*faces(m).begin(), m), m);
        Surface s(m);
      },
      AFM::Error_code::INVALID_INPUT, "Surface_mesh with garbage", "garbage");
  expect_error(
      [] {
        Mesh m = make_grid(2);
        const auto h = halfedge(*faces(m).begin(), m);
        m.set_next(h, m.prev(h)); // a face cycle of two halfedges
        Surface s(m);
      },
      AFM::Error_code::INVALID_INPUT, "broken halfedge structure", "halfedge structure");
  expect_error(
      [] {
        Mesh m = make_grid(3);
        m.add_vertex(Point(3, 3, 3));
        Surface s(m);
      },
      AFM::Error_code::INVALID_INPUT, "isolated vertex", "isolated");
  expect_error(
      [] {
        Mesh m = make_grid(3);
        Surface s(m, AFM::parameters::curvature_ring_size(0));
      },
      AFM::Error_code::INVALID_PARAMETER, "curvature_ring_size(0)", "curvature_ring_size");
}

void test_named_parameters() {
  Mesh m = make_grid(6);
  {
    const Surface s(m, AFM::parameters::curvature_ring_size(1, CGAL::parameters::geom_traits(K())));
    CHECK(s.curvature_ring_size() == 1, "curvature_ring_size(1, geom_traits(k))");
    const Surface s2(m, AFM::parameters::combine(CGAL::parameters::geom_traits(K()),
                                                 AFM::parameters::curvature_ring_size(2)));
    CHECK(s2.curvature_ring_size() == 2, "combine(geom_traits, curvature_ring_size(2))");
    const Surface s3(m);
    CHECK(s3.curvature_ring_size() == 3, "default curvature_ring_size is 3");
  }
  // a vertex point map other than the internal one: the grid scaled by 2
  auto scaled = m.add_property_map<vertex_descriptor, Point>("v:scaled").first;
  for (vertex_descriptor v : vertices(m))
    scaled[v] = CGAL::ORIGIN + 2 * (m.point(v) - CGAL::ORIGIN);
  typedef decltype(scaled) Scaled_map;
  const AFM::Triangle_mesh_surface<Mesh, K, Scaled_map> s(
      m, CGAL::parameters::vertex_point_map(scaled));
  CHECK(std::abs(CGAL::to_double(s.area()) - 4) < 1e-12, "vertex_point_map is used (area 4)");
  const AFM::Triangle_mesh_surface s2(m, CGAL::parameters::vertex_point_map(scaled));
  CHECK(std::abs(CGAL::to_double(s2.area()) - 4) < 1e-12,
        "class template argument deduction from vertex_point_map");
  CHECK(&s2.mesh() == &m, "mesh()");
  const Surface original(m);
  const Surface copy = original; // copies share the data
  CHECK(copy.area() == original.area() &&
            copy.number_of_vertices() == original.number_of_vertices(),
        "copies");
}

int main(int argc, char** argv) {
  if (argc < 2) {
    std::cerr << "usage: " << argv[0] << " <data directory with the .off meshes>" << std::endl;
    return 2;
  }
  const std::string dir = argv[1];
  test_grid();
  test_sphere();
  test_small_and_composite();
  test_bad_inputs();
  test_named_parameters();
  Mesh elephant;
  test_model(dir, "bunny00.off", -1, -1, 0.99);
  test_model(dir, "eight.off", 0, 1, 0.85);
  test_model(dir, "mesh_with_border.off", 1, 0, 0.99);
  test_model(dir, "elephant-with-holes.off", 106, -1, 0.9, &elephant);
  if (!faces(elephant).empty())
    test_polyhedron(dir, elephant);
  time_curvature(dir + "/bunny00.off");
  test_jet_fitting(dir);
  if (failures != 0) {
    std::cerr << failures << " check(s) failed" << std::endl;
    return 1;
  }
  std::cout << "all tests passed" << std::endl;
  return 0;
}
