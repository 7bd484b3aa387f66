// Copyright (c) 2026 The Advancing_front_meshing project.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s): The Advancing_front_meshing team
//
// What the tests of Surface_mesh_cross_parameterization share: the CHECK macro, a reproducible
// random generator, generated meshes (icosphere, rotated noisy and scaled copies), the OFF
// reader and landmarks at extreme vertices. Included after the test's typedefs of K, Point,
// Mesh (a CGAL::Surface_mesh<Point>) and Vertex, and after namespace aliases PMP and the
// standard headers it uses (array, cmath, cstdint, fstream, iostream, map, set, string, vector).

#ifndef SMCP_TEST_SUPPORT_H
#define SMCP_TEST_SUPPORT_H

#include <CGAL/Polygon_mesh_processing/bbox.h>
#include <CGAL/boost/graph/IO/OFF.h>

static int failures = 0;
#define CHECK(cond, what)                                                                          \
  do {                                                                                             \
    if (!(cond)) {                                                                                 \
      ++failures;                                                                                  \
      std::cerr << "FAILED: " << what << "  [" #cond "] at line " << __LINE__ << std::endl;        \
    }                                                                                              \
  } while (0)

// -------------------------------------------------------------------------------------------
// generated meshes
// -------------------------------------------------------------------------------------------
struct Lcg { // reproducible noise, independent of the standard library's distributions
  std::uint64_t s;
  double next() {
    s = s * 6364136223846793005ULL + 1442695040888963407ULL;
    return double(s >> 11) / double(1ULL << 53);
  }
};

Mesh icosphere(int subdivisions) {
  const double t = (1. + std::sqrt(5.)) / 2.;
  std::vector<Point> p = {{-1, t, 0}, {1, t, 0}, {-1, -t, 0}, {1, -t, 0},
                          {0, -1, t}, {0, 1, t}, {0, -1, -t}, {0, 1, -t},
                          {t, 0, -1}, {t, 0, 1}, {-t, 0, -1}, {-t, 0, 1}};
  std::vector<std::array<int, 3>> f = {{0, 11, 5}, {0, 5, 1},  {0, 1, 7},   {0, 7, 10}, {0, 10, 11},
                                       {1, 5, 9},  {5, 11, 4}, {11, 10, 2}, {10, 7, 6}, {7, 1, 8},
                                       {3, 9, 4},  {3, 4, 2},  {3, 2, 6},   {3, 6, 8},  {3, 8, 9},
                                       {4, 9, 5},  {2, 4, 11}, {6, 2, 10},  {8, 6, 7},  {9, 8, 1}};
  auto normalize = [](const Point& q) {
    const double n = std::sqrt(q.x() * q.x() + q.y() * q.y() + q.z() * q.z());
    return Point(q.x() / n, q.y() / n, q.z() / n);
  };
  for (auto& q : p)
    q = normalize(q);
  for (int s = 0; s < subdivisions; ++s) {
    std::map<std::pair<int, int>, int> mid;
    auto midpoint = [&](int a, int b) {
      const auto key = std::make_pair((std::min)(a, b), (std::max)(a, b));
      auto it = mid.find(key);
      if (it != mid.end())
        return it->second;
      p.push_back(normalize(CGAL::midpoint(p[a], p[b])));
      mid[key] = int(p.size()) - 1;
      return int(p.size()) - 1;
    };
    std::vector<std::array<int, 3>> g;
    for (const auto& t3 : f) {
      const int a = midpoint(t3[0], t3[1]), b = midpoint(t3[1], t3[2]), c = midpoint(t3[2], t3[0]);
      g.push_back({{t3[0], a, c}});
      g.push_back({{t3[1], b, a}});
      g.push_back({{t3[2], c, b}});
      g.push_back({{a, b, c}});
    }
    f.swap(g);
  }
  Mesh m;
  std::vector<Vertex> v;
  for (const auto& q : p)
    v.push_back(m.add_vertex(q));
  for (const auto& t3 : f)
    m.add_face(v[t3[0]], v[t3[1]], v[t3[2]]);
  return m;
}
// rotation about an axis, plus radial noise of relative amplitude `noise`
Mesh rotated_noisy(const Mesh& in, double noise, std::uint64_t seed) {
  Mesh m = in;
  Lcg rng{seed};
  const double a = 0.7, ca = std::cos(a), sa = std::sin(a);
  for (Vertex v : m.vertices()) {
    const Point& q = m.point(v);
    const double r = 1. + noise * (2. * rng.next() - 1.);
    // rotation about k = (1,1,1)/sqrt(3) (Rodrigues): q cos + (k x q) sin + k (k.q)(1 - cos)
    const double c = 1. / std::sqrt(3.);
    const double x = q.x(), y = q.y(), z = q.z();
    const double kq = c * (x + y + z);
    const double X = x * ca + c * (z - y) * sa + c * kq * (1 - ca);
    const double Y = y * ca + c * (x - z) * sa + c * kq * (1 - ca);
    const double Z = z * ca + c * (y - x) * sa + c * kq * (1 - ca);
    m.point(v) = Point(r * X + 3., r * Y - 1., r * Z + 2.);
  }
  return m;
}
Mesh scaled(const Mesh& in, double sx, double sy, double sz) {
  Mesh m = in;
  for (Vertex v : m.vertices()) {
    const Point& q = m.point(v);
    m.point(v) = Point(sx * q.x(), sy * q.y(), sz * q.z());
  }
  return m;
}
bool read_off(const std::string& file, Mesh& m) {
  std::ifstream in(file);
  return in && CGAL::IO::read_OFF(in, m) && !m.is_empty();
}
// the vertex of m extreme in direction d after mapping m's bounding box to [-1,1]^3
Vertex extreme_vertex(const Mesh& m, const std::array<double, 3>& d, const std::set<Vertex>& used) {
  CGAL::Bbox_3 b = PMP::bbox(m);
  Vertex best;
  double best_v = -1e300;
  for (Vertex v : m.vertices()) {
    if (used.count(v))
      continue;
    const Point& q = m.point(v);
    const double x = 2 * (q.x() - b.xmin()) / (b.xmax() - b.xmin()) - 1;
    const double y = 2 * (q.y() - b.ymin()) / (b.ymax() - b.ymin()) - 1;
    const double z = 2 * (q.z() - b.zmin()) / (b.zmax() - b.zmin()) - 1;
    const double val = x * d[0] + y * d[1] + z * d[2];
    if (val > best_v) {
      best_v = val;
      best = v;
    }
  }
  return best;
}
// `count` landmarks at the extremities of both meshes along the axes (bounding boxes mapped to
// [-1, 1]^3: +x, -x, +y, -y, +z, -z, then again), never on a border (a border vertex would be a
// boundary landmark)
std::vector<std::pair<Vertex, Vertex>> interior_extreme_landmarks(const Mesh& a, const Mesh& b,
                                                                  std::size_t count) {
  std::set<Vertex> ua, ub;
  for (Vertex v : a.vertices())
    if (a.is_border(v))
      ua.insert(v);
  for (Vertex v : b.vertices())
    if (b.is_border(v))
      ub.insert(v);
  std::vector<std::pair<Vertex, Vertex>> lm;
  for (std::size_t k = 0; k < count; ++k) {
    std::array<double, 3> d{{0., 0., 0.}};
    d[(k / 2) % 3] = k % 2 ? -1. : 1.;
    lm.emplace_back(extreme_vertex(a, d, ua), extreme_vertex(b, d, ub));
    ua.insert(lm.back().first);
    ub.insert(lm.back().second);
  }
  return lm;
}
std::vector<std::pair<Vertex, Vertex>> extreme_landmarks(const Mesh& m1, const Mesh& m2,
                                                         std::size_t count) {
  const std::vector<std::array<double, 3>> dirs = {
      {1, 0, 0},   {-1, 0, 0},  {0, 1, 0},   {0, -1, 0}, {0, 0, 1},    {0, 0, -1}, {1, 1, 1},
      {-1, -1, 1}, {1, -1, -1}, {-1, 1, -1}, {1, 1, -1}, {-1, -1, -1}, {1, -1, 1}, {-1, 1, 1}};
  std::vector<std::pair<Vertex, Vertex>> lm;
  std::set<Vertex> u1, u2;
  for (std::size_t i = 0; i < count && i < dirs.size(); ++i) {
    const Vertex a = extreme_vertex(m1, dirs[i], u1), b = extreme_vertex(m2, dirs[i], u2);
    u1.insert(a);
    u2.insert(b);
    lm.emplace_back(a, b);
  }
  return lm;
}

// removes the faces whose centroid direction is within `angle_deg` of one of `dirs` (caps)
Mesh with_holes(const Mesh& in, const std::vector<std::array<double, 3>>& dirs, double angle_deg) {
  Mesh m = in;
  const double c = std::cos(angle_deg * CGAL_PI / 180.);
  std::vector<Mesh::Face_index> doomed;
  for (auto f : m.faces()) {
    double x = 0, y = 0, z = 0;
    for (Vertex v : CGAL::vertices_around_face(m.halfedge(f), m)) {
      x += m.point(v).x();
      y += m.point(v).y();
      z += m.point(v).z();
    }
    const double n = std::sqrt(x * x + y * y + z * z);
    for (const auto& d : dirs) {
      const double dn = std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
      if ((x * d[0] + y * d[1] + z * d[2]) / (n * dn) > c) {
        doomed.push_back(f);
        break;
      }
    }
  }
  for (auto f : doomed)
    CGAL::Euler::remove_face(m.halfedge(f), m);
  m.collect_garbage();
  return m;
}

// the vertex of m whose direction, after dividing the coordinates by s, is nearest to d
Vertex direction_vertex(const Mesh& m, const std::array<double, 3>& d,
                        const std::array<double, 3>& s, bool on_border = false) {
  Vertex best;
  double best_v = -1e300;
  const double dn = std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
  for (Vertex v : m.vertices()) {
    if (on_border && !m.is_border(v))
      continue;
    const double x = m.point(v).x() / s[0], y = m.point(v).y() / s[1], z = m.point(v).z() / s[2];
    const double val = (x * d[0] + y * d[1] + z * d[2]) / (dn * std::sqrt(x * x + y * y + z * z));
    if (val > best_v) {
      best_v = val;
      best = v;
    }
  }
  return best;
}

std::vector<std::pair<Vertex, Vertex>>
direction_landmarks(const Mesh& a, const Mesh& b, const std::vector<std::array<double, 3>>& dirs,
                    const std::array<double, 3>& sb, bool on_border = false) {
  std::vector<std::pair<Vertex, Vertex>> lm;
  for (const auto& d : dirs)
    lm.emplace_back(direction_vertex(a, d, {{1, 1, 1}}, on_border),
                    direction_vertex(b, d, sb, on_border));
  return lm;
}

// a smooth non-affine deformation (keeps the connectivity)
Mesh bent(const Mesh& in) {
  Mesh m = in;
  const CGAL::Bbox_3 bb = PMP::bbox(m);
  const double sx = bb.xmax() - bb.xmin(), sy = bb.ymax() - bb.ymin(), sz = bb.zmax() - bb.zmin();
  const double s = (std::max)(sx, (std::max)(sy, sz));
  for (Vertex v : m.vertices()) {
    const Point& q = m.point(v);
    const double u = (q.x() - bb.xmin()) / s, w = (q.y() - bb.ymin()) / s;
    m.point(v) = Point(1.3 * q.x() + 0.1 * s * std::sin(3 * w), 0.8 * q.y() + 0.05 * s * u * u,
                       1.1 * q.z() + 0.15 * s * std::sin(2 * u + w));
  }
  return m;
}

// the call must throw the package's error with `code` and a one-line message
template <class F>
void expect_error(const std::string& what, SMCP::Error_code code, F&& f) {
  try {
    f();
    CHECK(false, what << ": no exception");
  } catch (const SMCP::Cross_parameterization_error& e) {
    CHECK(e.code() == code, what << ": wrong code (" << e.what() << ")");
    const std::string msg = e.what();
    CHECK(!msg.empty() && msg.find('\n') == std::string::npos, what << ": one-line message");
    std::cout << "  " << what << " -> \"" << msg << "\"" << std::endl;
  }
}

#endif // SMCP_TEST_SUPPORT_H
