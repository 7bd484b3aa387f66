// Copyright (c) 2026 The Advancing_front_meshing project.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s): The Advancing_front_meshing team
//
// Tests of the output controllers (models of AdvancingFrontOutput): Polygon_mesh_output,
// Sma_stream_output (+ read_sma) and Edge_flip_band, driven by synthetic streams that respect
// the concept (vertices before use, consecutive indices, finalization after the last use),
// emitted in a front-like (sweep) order, on good and deliberately bad triangulations.

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>

#include <CGAL/Advancing_front_meshing/Edge_flip_band.h>
#include <CGAL/Advancing_front_meshing/Meshing_error.h>
#include <CGAL/Advancing_front_meshing/Polygon_mesh_output.h>
#include <CGAL/Advancing_front_meshing/Sma_stream_output.h>

#include <CGAL/Polygon_mesh_processing/border.h>
#include <CGAL/Polygon_mesh_processing/compute_normal.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>
#include <CGAL/boost/graph/helpers.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <iostream>
#include <map>
#include <random>
#include <set>
#include <sstream>
#include <string>
#include <vector>

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef K::Point_3 Point;
typedef K::Vector_3 Vector;
typedef CGAL::Surface_mesh<Point> Mesh;
typedef std::array<std::size_t, 3> Tri;
namespace AFM = CGAL::Advancing_front_meshing;

static int failures = 0;
#define CHECK(cond, what)                                                                          \
  do {                                                                                             \
    if (!(cond)) {                                                                                 \
      ++failures;                                                                                  \
      std::cerr << "FAILED [" << current_case << "] " << what << "   (" #cond ", line "            \
                << __LINE__ << ")\n";                                                              \
    }                                                                                              \
  } while (0)
static std::string current_case;

// ------------------------------------------------------------------------------------------------
// Synthetic streams
// ------------------------------------------------------------------------------------------------

struct Event {
  char type; // 'v', 't', 'f'
  std::size_t a, b, c;
  bool operator==(const Event& o) const {
    return type == o.type && a == o.a && (type != 't' || (b == o.b && c == o.c));
  }
};

struct Stream {
  std::vector<Point> points;   // indexed by stream index
  std::vector<Vector> normals; // unit
  std::vector<Tri> triangles;  // in emission order
  std::vector<Event> events;
  std::vector<std::size_t> finalized_after; // triangles sent when each vertex was finalized
  std::size_t max_active = 0;
  std::size_t border_loops = 0; // expected
};

// Renumbers the vertices by first use, emits the triangles in the given order, and finalizes a
// vertex after its last triangle, postponed by 0..delay triangles (pseudo-random).
Stream make_stream(const std::vector<Point>& pts, const std::vector<Vector>& nrm,
                   const std::vector<Tri>& tris, std::size_t delay, unsigned seed,
                   std::size_t border_loops) {
  const std::size_t npos = std::size_t(-1);
  Stream s;
  s.border_loops = border_loops;
  std::vector<std::size_t> idx(pts.size(), npos), last(pts.size(), npos);
  for (std::size_t k = 0; k < tris.size(); ++k)
    for (std::size_t v : tris[k])
      last[v] = k;
  std::mt19937 rng(seed);
  std::multimap<std::size_t, std::size_t> due; // triangle count -> new index
  std::size_t active = 0;
  auto add = [&](std::size_t v) {
    idx[v] = s.points.size();
    s.points.push_back(pts[v]);
    s.normals.push_back(nrm[v]);
    s.events.push_back({'v', idx[v], 0, 0});
    s.finalized_after.push_back(npos);
    s.max_active = std::max(s.max_active, ++active);
  };
  auto finalize_due = [&](std::size_t count, bool all) {
    while (!due.empty() && (all || due.begin()->first <= count)) {
      const std::size_t v = due.begin()->second;
      due.erase(due.begin());
      s.events.push_back({'f', v, 0, 0});
      s.finalized_after[v] = s.triangles.size();
      --active;
    }
  };
  for (std::size_t k = 0; k < tris.size(); ++k) {
    for (std::size_t v : tris[k])
      if (idx[v] == npos)
        add(v);
    Tri t = {idx[tris[k][0]], idx[tris[k][1]], idx[tris[k][2]]};
    s.triangles.push_back(t);
    s.events.push_back({'t', t[0], t[1], t[2]});
    for (std::size_t v : tris[k])
      if (last[v] == k)
        due.insert({k + 1 + (delay ? rng() % (delay + 1) : 0), idx[v]});
    finalize_due(k + 1, false);
  }
  finalize_due(0, true);
  for (std::size_t v = 0; v < pts.size(); ++v) // isolated vertices
    if (idx[v] == npos) {
      add(v);
      s.events.push_back({'f', idx[v], 0, 0});
      s.finalized_after[idx[v]] = s.triangles.size();
      --active;
    }
  return s;
}

template <class Output>
void drive(const Stream& s, Output& out) {
  for (const Event& e : s.events) {
    if (e.type == 'v')
      out.add_vertex(e.a, s.points[e.a], s.normals[e.a]);
    else if (e.type == 't')
      out.add_triangle(e.a, e.b, e.c);
    else
      out.finalize_vertex(e.a);
  }
  out.finish();
}

enum Diagonal { GOOD, BAD, RANDOM };

// Planar grid of nx * ny cells, sheared (x += shear * y), jittered, triangulated with the
// shorter (GOOD), the longer (BAD) or a random diagonal; emitted row by row (front sweeping +y).
Stream grid(std::size_t nx, std::size_t ny, double shear, double jitter, Diagonal diag,
            std::size_t delay, unsigned seed, const Vector& normal = Vector(0, 0, 1)) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-jitter, jitter);
  std::vector<Point> pts;
  std::vector<Vector> nrm;
  for (std::size_t j = 0; j <= ny; ++j)
    for (std::size_t i = 0; i <= nx; ++i) {
      pts.push_back(Point(i + shear * j + u(rng), 0.8 * j + u(rng), 0));
      nrm.push_back(normal);
    }
  auto id = [&](std::size_t i, std::size_t j) { return j * (nx + 1) + i; };
  std::vector<Tri> tris;
  for (std::size_t j = 0; j < ny; ++j)
    for (std::size_t i = 0; i < nx; ++i) {
      std::size_t v00 = id(i, j), v10 = id(i + 1, j), v01 = id(i, j + 1), v11 = id(i + 1, j + 1);
      const double d1 = CGAL::squared_distance(pts[v00], pts[v11]);
      const double d2 = CGAL::squared_distance(pts[v10], pts[v01]);
      bool main_diagonal = (diag == GOOD) ? d1 < d2 : (diag == BAD) ? d1 >= d2 : (rng() & 1);
      if (main_diagonal) {
        tris.push_back({v00, v10, v11});
        tris.push_back({v00, v11, v01});
      } else {
        tris.push_back({v00, v10, v01});
        tris.push_back({v10, v11, v01});
      }
    }
  return make_stream(pts, nrm, tris, delay, seed + 1, 1);
}

// Cylinder of radius 1: n cells around, m rows; ring j rotated by j * twist cells, which makes the
// cells parallelograms; emitted ring by ring. Two border loops.
Stream cylinder(std::size_t n, std::size_t m, double twist, Diagonal diag, std::size_t delay,
                unsigned seed) {
  const double two_pi = 2 * CGAL_PI;
  std::vector<Point> pts;
  std::vector<Vector> nrm;
  for (std::size_t j = 0; j <= m; ++j)
    for (std::size_t i = 0; i < n; ++i) {
      const double a = two_pi * (i + twist * j) / n;
      pts.push_back(Point(std::cos(a), std::sin(a), 0.5 * j * two_pi / n));
      nrm.push_back(Vector(std::cos(a), std::sin(a), 0));
    }
  auto id = [&](std::size_t i, std::size_t j) { return j * n + (i % n); };
  std::mt19937 rng(seed);
  std::vector<Tri> tris;
  for (std::size_t j = 0; j < m; ++j)
    for (std::size_t i = 0; i < n; ++i) {
      std::size_t v00 = id(i, j), v10 = id(i + 1, j), v01 = id(i, j + 1), v11 = id(i + 1, j + 1);
      const double d1 = CGAL::squared_distance(pts[v00], pts[v11]);
      const double d2 = CGAL::squared_distance(pts[v10], pts[v01]);
      bool main_diagonal = (diag == GOOD) ? d1 < d2 : (diag == BAD) ? d1 >= d2 : (rng() & 1);
      if (main_diagonal) { // ccw seen from outside (i increases counterclockwise around z)
        tris.push_back({v00, v10, v11});
        tris.push_back({v00, v11, v01});
      } else {
        tris.push_back({v00, v10, v01});
        tris.push_back({v10, v11, v01});
      }
    }
  return make_stream(pts, nrm, tris, delay, seed + 1, 2);
}

// Icosphere (unit sphere, `level` subdivisions), normals radial, triangles emitted in order of
// the height of their centroid (a front sweeping from the south pole to the north pole).
// If `bad_flips` > 0, that many random edge flips that lower the quality are applied first, and
// the vertices are jittered tangentially: a Delaunay-bad triangulation.
Stream icosphere(int level, std::size_t bad_flips, std::size_t delay, unsigned seed) {
  const double t = (1 + std::sqrt(5.0)) / 2;
  std::vector<Point> pts = {{-1, t, 0}, {1, t, 0}, {-1, -t, 0}, {1, -t, 0},
                            {0, -1, t}, {0, 1, t}, {0, -1, -t}, {0, 1, -t},
                            {t, 0, -1}, {t, 0, 1}, {-t, 0, -1}, {-t, 0, 1}};
  std::vector<Tri> tris = {{0, 11, 5}, {0, 5, 1},  {0, 1, 7},   {0, 7, 10}, {0, 10, 11},
                           {1, 5, 9},  {5, 11, 4}, {11, 10, 2}, {10, 7, 6}, {7, 1, 8},
                           {3, 9, 4},  {3, 4, 2},  {3, 2, 6},   {3, 6, 8},  {3, 8, 9},
                           {4, 9, 5},  {2, 4, 11}, {6, 2, 10},  {8, 6, 7},  {9, 8, 1}};
  auto proj = [](const Point& p) {
    Vector v = p - CGAL::ORIGIN;
    return CGAL::ORIGIN + v / std::sqrt(v.squared_length());
  };
  for (Point& p : pts)
    p = proj(p);
  for (int l = 0; l < level; ++l) {
    std::map<std::pair<std::size_t, std::size_t>, std::size_t> mid;
    auto midpoint = [&](std::size_t a, std::size_t b) {
      auto key = std::make_pair(std::min(a, b), std::max(a, b));
      auto it = mid.find(key);
      if (it != mid.end())
        return it->second;
      pts.push_back(proj(CGAL::midpoint(pts[a], pts[b])));
      mid[key] = pts.size() - 1;
      return pts.size() - 1;
    };
    std::vector<Tri> next;
    for (const Tri& f : tris) {
      std::size_t a = midpoint(f[0], f[1]), b = midpoint(f[1], f[2]), c = midpoint(f[2], f[0]);
      next.push_back({f[0], a, c});
      next.push_back({f[1], b, a});
      next.push_back({f[2], c, b});
      next.push_back({a, b, c});
    }
    tris.swap(next);
  }
  std::mt19937 rng(seed);
  if (bad_flips > 0) {
    // tangential jitter
    std::uniform_real_distribution<double> u(-0.25, 0.25);
    const double h = std::sqrt(4 * CGAL_PI / tris.size()); // ~ edge length
    for (Point& p : pts)
      p = proj(p + h * Vector(u(rng), u(rng), u(rng)));
    // random flips that make the triangulation worse but keep it valid and outward
    auto angle_min = [&](const Tri& f) {
      double m = 10;
      for (int c = 0; c < 3; ++c) {
        Vector a = pts[f[(c + 1) % 3]] - pts[f[c]], b = pts[f[(c + 2) % 3]] - pts[f[c]];
        m = std::min(m, std::atan2(std::sqrt(CGAL::cross_product(a, b).squared_length()), a * b));
      }
      return m;
    };
    auto outward = [&](const Tri& f) {
      Vector n = CGAL::cross_product(pts[f[1]] - pts[f[0]], pts[f[2]] - pts[f[0]]);
      Vector c = CGAL::centroid(pts[f[0]], pts[f[1]], pts[f[2]]) - CGAL::ORIGIN;
      return n * c > 0.5 * std::sqrt(n.squared_length() * c.squared_length());
    };
    std::size_t done = 0;
    for (std::size_t attempt = 0; attempt < 50 * bad_flips && done < bad_flips; ++attempt) {
      const std::size_t f1 = rng() % tris.size();
      const int c = int(rng() % 3);
      const std::size_t w = tris[f1][c], x = tris[f1][(c + 1) % 3], a = tris[f1][(c + 2) % 3];
      std::size_t f2 = tris.size(), b = 0;
      std::set<std::size_t> nb_a;
      for (std::size_t g = 0; g < tris.size(); ++g) {
        for (int d = 0; d < 3; ++d) {
          if (tris[g][d] == x && tris[g][(d + 1) % 3] == w) {
            f2 = g;
            b = tris[g][(d + 2) % 3];
          }
          if (tris[g][d] == a) {
            nb_a.insert(tris[g][(d + 1) % 3]);
            nb_a.insert(tris[g][(d + 2) % 3]);
          }
        }
      }
      if (f2 == tris.size() || nb_a.count(b))
        continue;
      Tri n1 = {w, b, a}, n2 = {b, x, a};
      if (!outward(n1) || !outward(n2))
        continue;
      if (std::min(angle_min(n1), angle_min(n2)) >=
          std::min(angle_min(tris[f1]), angle_min(tris[f2])))
        continue;
      tris[f1] = n1;
      tris[f2] = n2;
      ++done;
    }
  }
  std::vector<Vector> nrm;
  for (const Point& p : pts)
    nrm.push_back(p - CGAL::ORIGIN);
  auto cz = [&](const Tri& f) { return pts[f[0]].z() + pts[f[1]].z() + pts[f[2]].z(); };
  std::stable_sort(tris.begin(), tris.end(),
                   [&](const Tri& a, const Tri& b) { return cz(a) < cz(b); });
  return make_stream(pts, nrm, tris, delay, seed + 1, 0);
}

// ------------------------------------------------------------------------------------------------
// Checks
// ------------------------------------------------------------------------------------------------

double min_angle(const Point& p, const Point& q, const Point& r) {
  double m = 10;
  const Point* v[3] = {&p, &q, &r};
  for (int c = 0; c < 3; ++c) {
    Vector a = *v[(c + 1) % 3] - *v[c], b = *v[(c + 2) % 3] - *v[c];
    m = std::min(m, std::atan2(std::sqrt(CGAL::cross_product(a, b).squared_length()), a * b));
  }
  return m;
}

double soup_min_angle(const std::vector<Point>& pts, const std::vector<Tri>& tris) {
  double m = 10;
  for (const Tri& t : tris)
    m = std::min(m, min_angle(pts[t[0]], pts[t[1]], pts[t[2]]));
  return m;
}

std::set<std::pair<std::size_t, std::size_t>> soup_border(const std::vector<Tri>& tris) {
  std::set<std::pair<std::size_t, std::size_t>> directed, border;
  for (const Tri& t : tris)
    for (int c = 0; c < 3; ++c)
      directed.insert({t[c], t[(c + 1) % 3]});
  for (const auto& e : directed)
    if (!directed.count({e.second, e.first}))
      border.insert(e);
  return border;
}

// Records what an output controller receives and checks the AdvancingFrontOutput contract.
struct Contract_checker {
  std::vector<Event> events;
  std::vector<Point> points;
  std::vector<Vector> normals;
  std::vector<Tri> triangles;
  std::vector<char> state; // 0 active, 1 finalized
  std::vector<std::string> errors;
  bool finished = false;

  void add_vertex(std::size_t i, const Point& p, const Vector& n) {
    if (i != points.size())
      errors.push_back("non-consecutive vertex index");
    events.push_back({'v', i, 0, 0});
    points.push_back(p);
    normals.push_back(n);
    state.push_back(0);
  }
  void add_triangle(std::size_t i, std::size_t j, std::size_t k) {
    for (std::size_t v : {i, j, k})
      if (v >= state.size() || state[v] != 0)
        errors.push_back("triangle uses an unknown or finalized vertex");
    if (i == j || j == k || k == i)
      errors.push_back("degenerate triangle");
    events.push_back({'t', i, j, k});
    triangles.push_back({i, j, k});
  }
  void finalize_vertex(std::size_t i) {
    if (i >= state.size() || state[i] != 0)
      errors.push_back("finalize of an unknown or finalized vertex");
    else
      state[i] = 1;
    events.push_back({'f', i, 0, 0});
  }
  void finish() {
    for (char s : state)
      if (s != 1) {
        errors.push_back("finish() before every vertex was finalized");
        break;
      }
    if (finished)
      errors.push_back("finish() twice");
    finished = true;
  }
};

// Tee: forwards to two outputs.
template <class A, class B>
struct Tee {
  A& a;
  B& b;
  void add_vertex(std::size_t i, const Point& p, const Vector& n) {
    a.add_vertex(i, p, n);
    b.add_vertex(i, p, n);
  }
  void add_triangle(std::size_t i, std::size_t j, std::size_t k) {
    a.add_triangle(i, j, k);
    b.add_triangle(i, j, k);
  }
  void finalize_vertex(std::size_t i) {
    a.finalize_vertex(i);
    b.finalize_vertex(i);
  }
  void finish() {
    a.finish();
    b.finish();
  }
};

// Checks that `mesh`, built by `out` from the triangles `tris` on `pts` (stream numbering), is
// a valid mesh with exactly these faces, the expected border loops and Euler characteristic.
void check_mesh(const Mesh& mesh, const AFM::Polygon_mesh_output<Mesh>& out,
                const std::vector<Point>& pts, const std::vector<Tri>& tris,
                std::size_t border_loops, int euler) {
  bool has_isolated = false;
  for (auto v : mesh.vertices())
    has_isolated = has_isolated || mesh.is_isolated(v);
  // the BGL validity check rejects isolated vertices, which a Surface_mesh may have
  CHECK(has_isolated ? mesh.is_valid(false) : CGAL::is_valid_polygon_mesh(mesh),
        "invalid polygon mesh");
  CHECK(mesh.number_of_vertices() == pts.size(),
        "vertex count " << mesh.number_of_vertices() << " != " << pts.size());
  CHECK(mesh.number_of_faces() == tris.size(),
        "face count " << mesh.number_of_faces() << " != " << tris.size());
  CHECK(out.vertices().size() == pts.size(), "vertex map size");
  std::map<Mesh::Vertex_index, std::size_t> index;
  for (std::size_t i = 0; i < out.vertices().size(); ++i) {
    index[out.vertex(i)] = i;
    CHECK(mesh.point(out.vertex(i)) == pts[i], "position of vertex " << i);
  }
  // same faces, same cyclic order
  std::multiset<Tri> expected, got;
  auto canonical = [](Tri t) {
    std::rotate(t.begin(), std::min_element(t.begin(), t.end()), t.end());
    return t;
  };
  for (const Tri& t : tris)
    expected.insert(canonical(t));
  for (auto f : mesh.faces()) {
    Tri t;
    int c = 0;
    for (auto v : CGAL::vertices_around_face(mesh.halfedge(f), mesh))
      if (c < 3)
        t[c++] = index[v];
    CHECK(c == 3, "non-triangle face");
    got.insert(canonical(t));
  }
  CHECK(expected == got, "faces differ from the streamed triangles");
  std::vector<Mesh::Halfedge_index> borders;
  CGAL::Polygon_mesh_processing::extract_boundary_cycles(mesh, std::back_inserter(borders));
  CHECK(borders.size() == border_loops,
        "border loops " << borders.size() << " != " << border_loops);
  const int chi =
      int(mesh.number_of_vertices()) - int(mesh.number_of_edges()) + int(mesh.number_of_faces());
  CHECK(chi == euler, "Euler characteristic " << chi << " != " << euler);
}

int soup_euler(std::size_t nv, const std::vector<Tri>& tris) {
  std::set<std::pair<std::size_t, std::size_t>> edges;
  for (const Tri& t : tris)
    for (int c = 0; c < 3; ++c)
      edges.insert({std::min(t[c], t[(c + 1) % 3]), std::max(t[c], t[(c + 1) % 3])});
  return int(nv) - int(edges.size()) + int(tris.size());
}

// ------------------------------------------------------------------------------------------------
// Tests
// ------------------------------------------------------------------------------------------------

void test_polygon_mesh_output(const Stream& s) {
  Mesh mesh;
  AFM::Polygon_mesh_output<Mesh> out(mesh);
  drive(s, out);
  CHECK(out.is_finished(), "not finished");
  check_mesh(mesh, out, s.points, s.triangles, s.border_loops,
             soup_euler(s.points.size(), s.triangles));
}

// Polygon_mesh_output with a vertex point map of its own, into a mesh that is not empty.
void test_polygon_mesh_output_options() {
  current_case = "polygon mesh output options";
  Stream s = grid(4, 3, 0.2, 0.05, RANDOM, 1, 21);
  Mesh mesh;
  Mesh::Vertex_index u0 = mesh.add_vertex(Point(9, 9, 9)), u1 = mesh.add_vertex(Point(10, 9, 9)),
                     u2 = mesh.add_vertex(Point(9, 10, 9));
  mesh.add_face(u0, u1, u2);
  typedef Mesh::Property_map<Mesh::Vertex_index, Point> Map;
  Map other = mesh.add_property_map<Mesh::Vertex_index, Point>("v:other", Point(0, 0, 0)).first;
  AFM::Polygon_mesh_output<Mesh, Map> out(mesh, other);
  drive(s, out);
  CHECK(mesh.number_of_vertices() == s.points.size() + 3, "vertices not appended");
  CHECK(mesh.number_of_faces() == s.triangles.size() + 1, "faces not appended");
  bool ok = true;
  for (std::size_t i = 0; i < s.points.size(); ++i)
    ok = ok && other[out.vertex(i)] == s.points[i];
  CHECK(ok, "points not written to the given vertex point map");
  CHECK(CGAL::is_valid_polygon_mesh(mesh), "invalid mesh");
  // a stream that violates the concept
  Mesh m2;
  AFM::Polygon_mesh_output<Mesh> out2(m2);
  int thrown = 0;
  try {
    out2.add_vertex(1, Point(0, 0, 0), Vector(0, 0, 1));
  } catch (const AFM::Meshing_error& e) {
    thrown += e.code() == AFM::Error_code::INVALID_INPUT;
  }
  out2.add_vertex(0, Point(0, 0, 0), Vector(0, 0, 1));
  try {
    out2.add_triangle(0, 1, 2);
  } catch (const AFM::Meshing_error& e) {
    thrown += e.code() == AFM::Error_code::INVALID_INPUT;
  }
  CHECK(thrown == 2, "contract violations not rejected");
}

void test_sma(const Stream& s) {
  std::stringstream ss;
  AFM::Sma_stream_output<K> out(ss);
  std::size_t max_active = 0;
  for (const Event& e : s.events) { // drive by hand to watch the memory held
    if (e.type == 'v')
      out.add_vertex(e.a, s.points[e.a], s.normals[e.a]);
    else if (e.type == 't')
      out.add_triangle(e.a, e.b, e.c);
    else
      out.finalize_vertex(e.a);
    max_active = std::max(max_active, out.number_of_active_vertices());
  }
  out.finish();
  CHECK(max_active == s.max_active,
        "writer holds " << max_active << " vertices, stream width " << s.max_active);
  const std::string text = ss.str();
  std::istringstream is(text);
  std::vector<Point> pts;
  std::vector<Tri> tris;
  AFM::Sma_read_info info;
  const bool ok = AFM::read_sma(is, pts, tris, &info);
  CHECK(ok, "read_sma failed at line " << info.error_line << ": " << info.error);
  CHECK(pts == s.points, "positions differ after the round trip");
  CHECK(tris == s.triangles, "triangles differ after the round trip");
  CHECK(info.finalized_vertices == s.points.size(),
        "finalized " << info.finalized_vertices << " of " << s.points.size());
  CHECK(info.finalized_after_triangles == s.finalized_after, "finalization at the wrong place");
  CHECK(info.maximum_active_vertices == s.max_active,
        "front width " << info.maximum_active_vertices << " != " << s.max_active);
  // finalizations folded into triangles (negative relative indices) must appear
  std::size_t negative = 0, x_lines = 0;
  std::istringstream lines(text);
  std::string line;
  while (std::getline(lines, line)) {
    if (line[0] == 'f' && line.find('-') != std::string::npos)
      ++negative;
    if (line[0] == 'x')
      ++x_lines;
  }
  if (!s.triangles.empty())
    CHECK(negative > 0, "no finalization by negative index");
  CHECK(negative + x_lines <= s.points.size(), "too many finalization lines");
}

void test_sma_format() {
  current_case = "sma format";
  // a hand-written file in the format of the reference (Isenburg's smwriter_sma): negative
  // indices are relative to the number of vertices read so far.
  {
    std::istringstream is("# nverts 4\n# nfaces 2\nv 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n"
                          "v 1 1 0\nx 1\nf 2 -1 -2\nx -3\n");
    std::vector<Point> pts;
    std::vector<Tri> tris;
    AFM::Sma_read_info info;
    CHECK(AFM::read_sma(is, pts, tris, &info), "valid file rejected: " << info.error);
    CHECK(pts.size() == 4 && tris.size() == 2, "counts");
    CHECK(tris.size() == 2 && tris[1] == (Tri{1, 3, 2}), "relative negative indices");
    CHECK(info.finalized_vertices == 4, "finalization count " << info.finalized_vertices);
    CHECK(info.maximum_active_vertices == 4, "front width");
    CHECK(info.finalized_after_triangles == (std::vector<std::size_t>{1, 2, 2, 2}),
          "finalization positions");
  }
  // invalid streams
  const char* bad[] = {
      "v 0 0 0\nv 1 0 0\nf 1 2 3\n",                    // vertex not read yet
      "v 0 0 0\nv 1 0 0\nv 0 1 0\nx 1\nf 1 2 3\n",      // use after finalization
      "v 0 0 0\nv 1 0 0\nv 0 1 0\nf -3 2 3\nf 1 2 3\n", // use after finalization (relative)
      "v 0 0 0\nx 1\nx 1\n",                            // finalized twice
      "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 1 3\n",           // repeated vertex
      "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 0 1 2\n",           // index 0 does not exist
      "v 0 0\n",                                        // malformed vertex
      "v 0 0 0\nq 1\n",                                 // unknown element
      "v 0 0 0 7\n",                                    // trailing characters
  };
  for (const char* text : bad) {
    std::istringstream is(text);
    std::vector<Point> pts;
    std::vector<Tri> tris;
    AFM::Sma_read_info info;
    CHECK(!AFM::read_sma(is, pts, tris, &info), "invalid stream accepted: " << text);
    CHECK(info.error_line > 0 && !info.error.empty(), "no error reported for: " << text);
  }
  // full double precision
  {
    std::stringstream ss;
    AFM::Sma_stream_output<K> out(ss);
    const Point p(0.1, 1.0 / 3.0, -2.718281828459045e-300), q(1e300, std::nextafter(1.0, 2.0), 0);
    out.add_vertex(0, p, Vector(0, 0, 1));
    out.add_vertex(1, q, Vector(0, 0, 1));
    out.finalize_vertex(0);
    out.finalize_vertex(1);
    out.finish();
    std::vector<Point> pts;
    std::vector<Tri> tris;
    CHECK(AFM::read_sma(ss, pts, tris), "read back");
    CHECK(pts.size() == 2 && pts[0] == p && pts[1] == q, "coordinates not exact");
  }
  // the writer rejects streams that violate AdvancingFrontOutput
  {
    std::stringstream ss;
    AFM::Sma_stream_output<K> out(ss);
    int thrown = 0;
    try {
      out.add_vertex(1, Point(0, 0, 0), Vector(0, 0, 1));
    } catch (const AFM::Meshing_error&) {
      ++thrown;
    }
    out.add_vertex(0, Point(0, 0, 0), Vector(0, 0, 1));
    out.add_vertex(1, Point(1, 0, 0), Vector(0, 0, 1));
    out.add_vertex(2, Point(0, 1, 0), Vector(0, 0, 1));
    try {
      out.add_triangle(0, 1, 3);
    } catch (const AFM::Meshing_error&) {
      ++thrown;
    }
    out.finalize_vertex(2);
    try {
      out.add_triangle(0, 1, 2);
    } catch (const AFM::Meshing_error&) {
      ++thrown;
    }
    try {
      out.finalize_vertex(2);
    } catch (const AFM::Meshing_error&) {
      ++thrown;
    }
    CHECK(thrown == 4, "contract violations not all rejected: " << thrown);
  }
}

struct Flip_result {
  std::size_t flips = 0;
  double min_before = 0, min_after = 0;
};

Flip_result test_flip_band(const Stream& s, bool expect_improvement,
                           double max_normal_angle = 0.25 * CGAL_PI) {
  Flip_result r;
  Mesh mesh;
  AFM::Polygon_mesh_output<Mesh> pmo(mesh);
  Contract_checker checker;
  Tee<Contract_checker, AFM::Polygon_mesh_output<Mesh>> tee{checker, pmo};
  AFM::Edge_flip_band<decltype(tee), K> band(tee, true, max_normal_angle);
  try {
    drive(s, band);
  } catch (const std::exception& e) {
    CHECK(false, "exception: " << e.what());
    return r;
  }
  r.flips = band.number_of_flips();
  for (const std::string& e : checker.errors) {
    CHECK(false, "downstream contract: " << e);
    break;
  }
  CHECK(band.band_size() == 0, "band not empty after finish");
  CHECK(checker.points == s.points && checker.normals == s.normals, "vertices changed");
  CHECK(checker.triangles.size() == s.triangles.size(),
        "emitted " << checker.triangles.size() << " triangles, got " << s.triangles.size());
  {
    std::set<Tri> unique;
    for (Tri t : checker.triangles) {
      std::sort(t.begin(), t.end());
      unique.insert(t);
    }
    CHECK(unique.size() == checker.triangles.size(), "a triangle was emitted twice");
  }
  // vertices finalized downstream only after their last triangle
  {
    std::vector<std::size_t> last(s.points.size(), 0);
    for (std::size_t k = 0; k < checker.events.size(); ++k)
      if (checker.events[k].type == 't')
        for (std::size_t v : {checker.events[k].a, checker.events[k].b, checker.events[k].c})
          last[v] = k;
    bool ok = true;
    for (std::size_t k = 0; k < checker.events.size(); ++k)
      if (checker.events[k].type == 'f' && last[checker.events[k].a] > k)
        ok = false;
    CHECK(ok, "a vertex was finalized before its last triangle");
  }
  check_mesh(mesh, pmo, s.points, checker.triangles, s.border_loops,
             soup_euler(s.points.size(), s.triangles));
  CHECK(soup_border(checker.triangles) == soup_border(s.triangles), "border changed");
  // orientation: every face agrees with the given vertex normals (on real meshes with sharp
  // features the input itself may not: then the flips must not add disagreeing corners)
  auto misoriented = [&](const std::vector<Tri>& tris) {
    std::size_t count = 0;
    for (const Tri& t : tris) {
      Vector n =
          CGAL::cross_product(s.points[t[1]] - s.points[t[0]], s.points[t[2]] - s.points[t[0]]);
      for (std::size_t v : t)
        if (n * s.normals[v] <= 0)
          ++count;
    }
    return count;
  };
  const std::size_t mis_in = misoriented(s.triangles), mis_out = misoriented(checker.triangles);
  CHECK(mis_out <= mis_in,
        mis_out << " face corners disagree with the vertex normals, " << mis_in << " in the input");
  r.min_before = soup_min_angle(s.points, s.triangles);
  r.min_after = soup_min_angle(s.points, checker.triangles);
  CHECK(r.min_after >= r.min_before,
        "min angle decreased: " << r.min_before << " -> " << r.min_after);
  if (expect_improvement) {
    CHECK(r.flips > 0, "no flip on a bad triangulation");
    CHECK(r.min_after > r.min_before + 1e-3,
          "min angle not improved: " << r.min_before << " -> " << r.min_after);
  }
  std::cout << "  " << current_case << ": " << s.points.size() << " vertices, "
            << s.triangles.size() << " triangles, " << r.flips << " flips, min angle "
            << r.min_before * 180 / CGAL_PI << " -> " << r.min_after * 180 / CGAL_PI
            << " deg, max band " << band.maximum_band_size() << " triangles\n";
  return r;
}

void test_disabled_band(const Stream& s) {
  Contract_checker checker;
  AFM::Edge_flip_band<Contract_checker, K> band(checker, false);
  drive(s, band);
  CHECK(checker.events == s.events, "disabled band is not the identity");
  CHECK(band.number_of_flips() == 0, "disabled band flipped");
  CHECK(checker.points == s.points && checker.normals == s.normals, "vertices changed");
}

void test_band_to_sma(const Stream& s) {
  std::stringstream ss;
  AFM::Sma_stream_output<K> sma(ss);
  AFM::Edge_flip_band<AFM::Sma_stream_output<K>, K> band(sma);
  drive(s, band);
  std::vector<Point> pts;
  std::vector<Tri> tris;
  AFM::Sma_read_info info;
  CHECK(AFM::read_sma(ss, pts, tris, &info), "band -> sma unreadable: " << info.error);
  CHECK(pts == s.points && tris.size() == s.triangles.size(), "band -> sma counts");
  CHECK(info.finalized_vertices == s.points.size(), "band -> sma finalization");
}

// The band with vertex relocation, on a sphere (projection: radial). The vertices are passed
// on renumbered in processing order: compare through the positions.
void test_relocation(const std::string& name, const Stream& s, bool expect_moves) {
  current_case = name + " (relocation)";
  Contract_checker checker;
  typedef AFM::Edge_flip_band<Contract_checker, K> Band;
  Band band(checker, Band::Projection([](const std::array<double, 3>& p,
                                         std::array<double, 3>& q, std::array<double, 3>& n) {
              const double l = std::sqrt(p[0] * p[0] + p[1] * p[1] + p[2] * p[2]);
              if (!(l > 0))
                return false;
              q = {p[0] / l, p[1] / l, p[2] / l};
              n = q;
              return true;
            }));
  drive(s, band);
  for (const std::string& e : checker.errors) {
    CHECK(false, "downstream contract: " << e);
    break;
  }
  CHECK(checker.finished, "finish() not forwarded");
  CHECK(band.band_size() == 0, "band not empty after finish");
  CHECK(checker.points.size() == s.points.size(), "vertex count changed");
  CHECK(checker.triangles.size() == s.triangles.size(), "triangle count changed");
  double off = 0;
  for (const Point& p : checker.points)
    off = std::max(off, std::abs(std::sqrt((p - CGAL::ORIGIN).squared_length()) - 1.0));
  CHECK(off < 1e-12, "a vertex left the sphere by " << off);
  // every stream vertex not moved is passed on unchanged; the moved ones are counted
  std::set<std::array<double, 3>> in;
  for (const Point& p : s.points)
    in.insert({p.x(), p.y(), p.z()});
  std::size_t moved = 0;
  for (const Point& p : checker.points)
    moved += in.count({p.x(), p.y(), p.z()}) ? 0 : 1;
  CHECK(moved == band.number_of_relocations(),
        moved << " vertices moved, " << band.number_of_relocations() << " relocations counted");
  std::map<std::pair<std::size_t, std::size_t>, int> directed;
  for (const Tri& t : checker.triangles)
    for (int c = 0; c < 3; ++c)
      ++directed[{t[c], t[(c + 1) % 3]}];
  bool closed = true;
  for (const auto& e : directed)
    closed = closed && e.second == 1 && directed.count({e.first.second, e.first.first}) == 1;
  CHECK(closed, "the output is not a closed, consistently oriented manifold");
  std::size_t misoriented = 0;
  for (const Tri& t : checker.triangles) {
    const Vector n = CGAL::cross_product(checker.points[t[1]] - checker.points[t[0]],
                                         checker.points[t[2]] - checker.points[t[0]]);
    if (n * (checker.points[t[0]] - CGAL::ORIGIN) <= 0)
      ++misoriented;
  }
  CHECK(misoriented == 0, misoriented << " triangles face inwards");
  const double before = soup_min_angle(s.points, s.triangles);
  const double after = soup_min_angle(checker.points, checker.triangles);
  CHECK(after >= before, "min angle decreased: " << before << " -> " << after);
  if (expect_moves) {
    CHECK(band.number_of_relocations() > 0, "no vertex moved on a jittered sphere");
    CHECK(after > before + 1e-3, "min angle not improved: " << before << " -> " << after);
  }
  std::cout << "  " << current_case << ": " << band.number_of_flips() << " flips, "
            << band.number_of_relocations() << " relocations, min angle "
            << before * 180 / CGAL_PI << " -> " << after * 180 / CGAL_PI << " deg\n";
}

// The merge of the apexes of a cap pair (set_vertex_removal(), Edge_flip_band::merge_apexes()):
// a vertex V of an equilateral lattice (edge 1) is split into C = V + (0, e) and D = V - (0, e),
// joined by the caps (C, A, B) and (D, B, A) over the long edge AB of its left and right
// neighbors (smallest angle atan(e) = 2.9 degrees). The flips of AB only make needles, so the
// repair is to merge C and D into one vertex at the projection of their midpoint: V again, and
// the lattice is restored exactly (two triangles and one vertex less, smallest angle 60
// degrees). Projection: onto the plane z = 0. The order of the stream (rows, the lattice
// triangles first) makes the band process C or D before A and B.
void test_apex_merge(double e, unsigned delay) {
  current_case = "apex merge, e = " + std::to_string(e) + ", delay " + std::to_string(delay);
  const int ni = 9, nj = 7, vi = 4, vj = 3;
  const double h = std::sqrt(3.) / 2;
  std::vector<Point> pts;
  auto id = [&](int i, int j) { return std::size_t(j * ni + i); };
  for (int j = 0; j < nj; ++j)
    for (int i = 0; i < ni; ++i)
      pts.push_back(Point(i + 0.5 * (j % 2), j * h, 0));
  std::vector<Tri> lattice;
  for (int j = 0; j + 1 < nj; ++j)
    for (int i = 0; i + 1 < ni; ++i) {
      if (j % 2 == 0) {
        lattice.push_back({id(i, j), id(i + 1, j), id(i, j + 1)});
        lattice.push_back({id(i + 1, j), id(i + 1, j + 1), id(i, j + 1)});
      } else {
        lattice.push_back({id(i, j), id(i + 1, j + 1), id(i, j + 1)});
        lattice.push_back({id(i, j), id(i + 1, j), id(i + 1, j + 1)});
      }
    }
  const std::size_t V = id(vi, vj), A = id(vi - 1, vj), B = id(vi + 1, vj);
  const std::size_t C = V, D = pts.size(); // C takes V's index
  const Point pv = pts[V];
  pts[C] = Point(pv.x(), pv.y() + e, 0);
  pts.push_back(Point(pv.x(), pv.y() - e, 0));
  std::vector<Tri> tris, around;
  for (Tri t : lattice) {
    if (t[0] != V && t[1] != V && t[2] != V) {
      tris.push_back(t);
      continue;
    }
    const double cy = (pts[t[0]].y() + pts[t[1]].y() + pts[t[2]].y()) / 3;
    for (std::size_t& x : t)
      if (x == V && cy < pv.y())
        x = D;
    around.push_back(t);
  }
  tris.insert(tris.end(), around.begin(), around.end());
  tris.push_back({C, A, B});
  tris.push_back({D, B, A});
  // the vertex normals at C and D disagree with the plane (as across a thin fold): no flip or
  // relocation may create a triangle at C or D, the merge must rely on the surface normal
  std::vector<Vector> nrm(pts.size(), Vector(0, 0, 1));
  nrm[C] = Vector(0, 0.6, -0.8);
  nrm[D] = Vector(0, -0.6, -0.8);
  const Stream s = make_stream(pts, nrm, tris, delay, 11, 1);
  Contract_checker checker;
  typedef AFM::Edge_flip_band<Contract_checker, K> Band;
  Band band(checker, Band::Projection([](const std::array<double, 3>& p, std::array<double, 3>& q,
                                         std::array<double, 3>& n) {
              q = {p[0], p[1], 0.};
              n = {0., 0., 1.};
              return true;
            }));
  band.set_vertex_removal(true);
  drive(s, band);
  for (const std::string& err : checker.errors) {
    CHECK(false, "downstream contract: " << err);
    break;
  }
  CHECK(checker.finished && band.band_size() == 0, "not finished or band not empty");
  CHECK(band.number_of_merges() == 1, band.number_of_merges() << " merges");
  CHECK(checker.points.size() == s.points.size() - 1,
        checker.points.size() << " vertices passed on, " << s.points.size() - 1 << " expected");
  CHECK(checker.triangles.size() == s.triangles.size() - 2,
        checker.triangles.size() << " triangles passed on, " << s.triangles.size() - 2
                                 << " expected");
  // the lattice again: every triangle counterclockwise, the vertex V back (to rounding)
  std::size_t cw = 0;
  for (const Tri& t : checker.triangles) {
    const Vector n = CGAL::cross_product(checker.points[t[1]] - checker.points[t[0]],
                                         checker.points[t[2]] - checker.points[t[0]]);
    cw += n.z() > 0 ? 0 : 1;
  }
  CHECK(cw == 0, cw << " triangles clockwise");
  double dv = 1e9;
  for (const Point& p : checker.points)
    dv = std::min(dv, std::sqrt(CGAL::squared_distance(p, pv)));
  CHECK(dv < 1e-12, "no vertex at V (closest at " << dv << ")");
  const double before = soup_min_angle(s.points, s.triangles) * 180 / CGAL_PI;
  const double after = soup_min_angle(checker.points, checker.triangles) * 180 / CGAL_PI;
  CHECK(after > 60 - 1e-6, "min angle " << before << " -> " << after << " deg, 60 expected");
  std::cout << "  " << current_case << ": " << band.number_of_merges() << " merge, "
            << band.number_of_flips() << " flips, " << band.number_of_relocations()
            << " relocations, " << band.number_of_collapses() << " collapses, min angle " << before
            << " -> " << after << " deg\n";
}

// A repair flip of a flat cap pair whose vertex normal at B disagrees with both old triangles
// (as at a claw tip): with a projection the flip is done (the new normals are those of the old
// triangles, the surface agrees), without it the vertex-normal test refuses it.
void test_flat_repair_flip() {
  current_case = "flat repair flip";
  const std::vector<Point> pts = {{-1, 0, 0}, {1, 0, 0}, {0, 0.2, 0}, {0, -1.5, 0}}; // A B C D
  std::vector<Vector> nrm(4, Vector(0, 0, 1));
  nrm[1] = Vector(1, 0, -0.2) / std::sqrt(1.04);
  const Stream s = make_stream(pts, nrm, {{0, 1, 2}, {1, 0, 3}}, 0, 1, 1);
  for (int with_projection = 0; with_projection < 2; ++with_projection) {
    Contract_checker checker;
    typedef AFM::Edge_flip_band<Contract_checker, K> Band;
    Band band = with_projection
                    ? Band(checker, Band::Projection([](const std::array<double, 3>& p,
                                                        std::array<double, 3>& q,
                                                        std::array<double, 3>& n) {
                             q = {p[0], p[1], 0.};
                             n = {0., 0., 1.};
                             return true;
                           }))
                    : Band(checker);
    drive(s, band);
    CHECK(checker.errors.empty() && checker.finished, "downstream contract");
    CHECK(band.number_of_flips() == std::size_t(with_projection),
          band.number_of_flips() << " flips with_projection=" << with_projection);
    const double after = soup_min_angle(checker.points, checker.triangles) * 180 / CGAL_PI;
    const double expected = with_projection ? std::atan(1 / 1.5) * 180 / CGAL_PI - 1e-9
                                            : std::atan(0.2) * 180 / CGAL_PI - 1e-9;
    CHECK(after >= expected && after < expected + 1e-6,
          "min angle " << after << " expected " << expected);
    std::cout << "  " << current_case << (with_projection ? " (projection)" : " (none)") << ": "
              << band.number_of_flips() << " flips, min angle " << after << " deg\n";
  }
}

// A fold left by a forced closing (skull_2.9.inr at rho 1.1 with the minimum edge at one voxel:
// a front ringing a spike thinner than the minimum edge had no fold-free closing). A vertex V of
// a planar lattice is pushed across the edge AB of its link: its triangle (V, A, B) is
// clockwise, it overlaps the triangle on the other side of AB, and neither flips (the normal
// tests) nor the relocation (the new triangles would oppose the old ones) may repair it. The
// band removes V and triangulates its link again: every triangle counterclockwise, one vertex
// and two triangles fewer, no triangle meeting another one.
void test_fold_removal(unsigned delay) {
  current_case = "fold removal, delay " + std::to_string(delay);
  const int ni = 9, nj = 7, vi = 4, vj = 3;
  const double h = std::sqrt(3.) / 2;
  std::vector<Point> pts;
  auto id = [&](int i, int j) { return std::size_t(j * ni + i); };
  for (int j = 0; j < nj; ++j)
    for (int i = 0; i < ni; ++i)
      pts.push_back(Point(i + 0.5 * (j % 2), j * h, 0));
  std::vector<Tri> tris;
  for (int j = 0; j + 1 < nj; ++j)
    for (int i = 0; i + 1 < ni; ++i) {
      if (j % 2 == 0) {
        tris.push_back({id(i, j), id(i + 1, j), id(i, j + 1)});
        tris.push_back({id(i + 1, j), id(i + 1, j + 1), id(i, j + 1)});
      } else {
        tris.push_back({id(i, j), id(i + 1, j + 1), id(i, j + 1)});
        tris.push_back({id(i, j), id(i + 1, j), id(i + 1, j + 1)});
      }
    }
  // V's neighbours A = (vi + 1, vj) and B = (vi + 1, vj + 1) (row vj is odd, shifted by half a
  // cell: B is at +60 degrees, (V, A, B) is a lattice triangle)
  const std::size_t V = id(vi, vj);
  const Point pa = pts[id(vi + 1, vj)], pb = pts[id(vi + 1, vj + 1)];
  const Point pv = pts[V];
  // across the midpoint of AB, 0.3 beyond it
  const Point m = CGAL::midpoint(pa, pb);
  const Vector out = (m - pv) / std::sqrt(CGAL::squared_distance(m, pv));
  pts[V] = m + 0.3 * out;
  const std::vector<Vector> nrm(pts.size(), Vector(0, 0, 1));
  std::size_t cw_in = 0;
  for (const Tri& t : tris)
    cw_in += CGAL::cross_product(pts[t[1]] - pts[t[0]], pts[t[2]] - pts[t[0]]).z() > 0 ? 0 : 1;
  const Stream s = make_stream(pts, nrm, tris, delay, 13, 1);
  Contract_checker checker;
  typedef AFM::Edge_flip_band<Contract_checker, K> Band;
  Band band(checker, Band::Projection([](const std::array<double, 3>& p, std::array<double, 3>& q,
                                         std::array<double, 3>& n) {
              q = {p[0], p[1], 0.};
              n = {0., 0., 1.};
              return true;
            }));
  band.set_vertex_removal(true);
  drive(s, band);
  for (const std::string& err : checker.errors) {
    CHECK(false, "downstream contract: " << err);
    break;
  }
  CHECK(checker.finished && band.band_size() == 0, "not finished or band not empty");
  CHECK(cw_in >= 1, "the input has no fold");
  std::size_t cw = 0;
  for (const Tri& t : checker.triangles) {
    const Vector n = CGAL::cross_product(checker.points[t[1]] - checker.points[t[0]],
                                         checker.points[t[2]] - checker.points[t[0]]);
    cw += n.z() > 0 ? 0 : 1;
  }
  CHECK(cw == 0, cw << " triangles clockwise (" << cw_in << " in the input)");
  CHECK(band.number_of_fold_removals() == 1, band.number_of_fold_removals() << " fold removals");
  CHECK(checker.points.size() == s.points.size() - 1 &&
            checker.triangles.size() == s.triangles.size() - 2,
        checker.points.size() << " vertices, " << checker.triangles.size() << " triangles");
  // no two triangles overlap (planar: their unsigned areas add up to the lattice's)
  double area = 0, area_lattice = 0;
  for (const Tri& t : checker.triangles)
    area += 0.5 * std::abs(CGAL::cross_product(checker.points[t[1]] - checker.points[t[0]],
                                               checker.points[t[2]] - checker.points[t[0]]).z());
  for (const Tri& t : tris) {
    Point q[3];
    for (int c = 0; c < 3; ++c)
      q[c] = t[c] == V ? pv : pts[t[c]];
    area_lattice += 0.5 * CGAL::cross_product(q[1] - q[0], q[2] - q[0]).z();
  }
  CHECK(std::abs(area - area_lattice) < 1e-9, "area " << area << " vs " << area_lattice);
  std::cout << "  " << current_case << ": " << band.number_of_fold_removals() << " removal, "
            << band.number_of_flips() << " flips, clockwise " << cw_in << " -> " << cw
            << ", min angle " << soup_min_angle(checker.points, checker.triangles) * 180 / CGAL_PI
            << " deg\n";
}

void test_non_manifold() {
  current_case = "non-manifold";
  // a bowtie: two triangles sharing only a vertex
  {
    std::vector<Point> pts = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {-1, 0, 0}, {-1, -1, 0}};
    std::vector<Vector> nrm(pts.size(), Vector(0, 0, 1));
    Stream s = make_stream(pts, nrm, {{0, 1, 2}, {0, 3, 4}}, 0, 1, 2);
    Mesh mesh;
    AFM::Polygon_mesh_output<Mesh> out(mesh);
    bool thrown = false;
    try {
      drive(s, out);
    } catch (const AFM::Meshing_error& e) {
      thrown = e.code() == AFM::Error_code::MESHING_FAILED;
    }
    CHECK(thrown, "bowtie accepted");
    CHECK(mesh.number_of_vertices() == 0 && mesh.number_of_faces() == 0, "mesh modified");
  }
  // soups: our check agrees with CGAL::Polygon_mesh_processing::is_polygon_soup_a_polygon_mesh
  std::vector<std::vector<Tri>> soups = {
      {{0, 1, 2}, {0, 2, 3}},                       // valid
      {{0, 1, 2}, {0, 3, 4}},                       // pinched vertex
      {{0, 1, 2}, {0, 1, 3}},                       // same oriented edge
      {{0, 1, 2}, {1, 0, 3}, {0, 1, 4}},            // non-manifold edge
      {{0, 1, 2}, {2, 1, 0}},                       // pillow (valid closed)
      {{0, 1, 2}, {0, 2, 3}, {0, 3, 1}},            // closed fan at 0 (valid, border 1-2-3)
      {{0, 1, 2}, {0, 2, 3}, {0, 3, 4}, {0, 5, 6}}, // fan plus separate fan at 0
      {{0, 0, 2}},                                  // repeated vertex
  };
  for (int k = 0; k < 4; ++k) {
    Stream g = grid(3 + k, 2 + k, 0.3 * k, 0.05, RANDOM, k, 10 + k);
    soups.push_back(g.triangles);
    std::vector<Tri> pinched = g.triangles; // drop a triangle in the middle: still manifold
    pinched.erase(pinched.begin() + pinched.size() / 2);
    soups.push_back(pinched);
  }
  {
    Stream ico = icosphere(1, 0, 0, 3);
    soups.push_back(ico.triangles);
    std::vector<Tri> two_holes = ico.triangles; // remove two triangles sharing a vertex only
    const std::size_t v = two_holes[0][0];
    std::vector<std::size_t> at_v;
    for (std::size_t k = 0; k < two_holes.size(); ++k)
      if (std::count(two_holes[k].begin(), two_holes[k].end(), v))
        at_v.push_back(k);
    // remove two triangles of the umbrella of v that share only v: v becomes pinched
    std::size_t ri = 0, rj = 0;
    for (std::size_t i = 0; i < at_v.size() && rj == 0; ++i)
      for (std::size_t j = i + 1; j < at_v.size() && rj == 0; ++j) {
        const Tri &a = two_holes[at_v[i]], &b = two_holes[at_v[j]];
        int shared = 0;
        for (std::size_t x : a)
          shared += int(std::count(b.begin(), b.end(), x));
        if (shared == 1) {
          ri = at_v[i];
          rj = at_v[j];
        }
      }
    two_holes.erase(two_holes.begin() + std::ptrdiff_t(rj));
    two_holes.erase(two_holes.begin() + std::ptrdiff_t(ri));
    soups.push_back(two_holes); // v is pinched: invalid
  }
  for (std::size_t k = 0; k < soups.size(); ++k) {
    std::size_t nv = 0;
    for (const Tri& t : soups[k])
      for (std::size_t v : t)
        nv = std::max(nv, v + 1);
    const bool ours = AFM::internal::find_non_manifold_vertex(nv, soups[k]) == std::size_t(-1);
    const bool pmp = CGAL::Polygon_mesh_processing::is_polygon_soup_a_polygon_mesh(soups[k]);
    CHECK(ours == pmp, "soup " << k << ": our check says " << ours << ", PMP says " << pmp);
  }
}

void test_temporarily_pinched() {
  current_case = "temporarily pinched";
  // Two fronts sweeping towards each other from both ends of a grid: the vertices of the middle
  // row are pinched (two fans) until the fronts meet. Polygon_mesh_output must cope.
  Stream g = grid(8, 8, 0.2, 0.05, RANDOM, 0, 7);
  std::vector<Tri> tris;
  const std::size_t n = g.triangles.size();
  for (std::size_t k = 0; k < n / 2; ++k) {
    tris.push_back(g.triangles[k]);
    tris.push_back(g.triangles[n - 1 - k]);
  }
  // a middle-row vertex with triangles from both sides and a gap between them must appear
  Stream s = make_stream(g.points, g.normals, tris, 0, 1, 1);
  test_polygon_mesh_output(s);
  test_sma(s);
  test_flip_band(s, false);
}

void test_normal_guard() {
  current_case = "normal guard";
  // a bad planar triangulation whose vertex normals are tilted by 30 degrees: the flips are
  // allowed with max_normal_angle = 45 degrees and all refused with 20 degrees.
  const double a = 30 * CGAL_PI / 180;
  Stream s = grid(10, 6, 0.75, 0.0, BAD, 2, 5, Vector(0, std::sin(a), std::cos(a)));
  Flip_result r45 = test_flip_band(s, true, 45 * CGAL_PI / 180);
  Flip_result r20 = test_flip_band(s, false, 20 * CGAL_PI / 180);
  CHECK(r45.flips > 0 && r20.flips == 0, "guard: " << r45.flips << " / " << r20.flips);
  int thrown = 0;
  Contract_checker c;
  try {
    AFM::Edge_flip_band<Contract_checker, K> b(c, true, 0.0);
  } catch (const AFM::Meshing_error& e) {
    thrown += e.code() == AFM::Error_code::INVALID_PARAMETER;
  }
  try {
    AFM::Edge_flip_band<Contract_checker, K> b(c, true, 2.0);
  } catch (const AFM::Meshing_error& e) {
    thrown += e.code() == AFM::Error_code::INVALID_PARAMETER;
  }
  CHECK(thrown == 2, "invalid max_normal_angle accepted");
}

void test_band_memory() {
  current_case = "band memory";
  // a long strip swept along its length: the band must stay a few rows wide
  const std::size_t nx = 20, ny = 300;
  Stream s = grid(nx, ny, 0.6, 0.1, BAD, 3, 11);
  Mesh mesh;
  AFM::Polygon_mesh_output<Mesh> out(mesh);
  AFM::Edge_flip_band<AFM::Polygon_mesh_output<Mesh>, K> band(out);
  drive(s, band);
  CHECK(band.maximum_band_size() <= 8 * 2 * nx,
        "band of " << band.maximum_band_size() << " triangles for rows of " << 2 * nx);
  CHECK(band.number_of_flips() > 0, "no flips");
  CHECK(mesh.number_of_faces() == s.triangles.size(), "face count");
}

void run_all(const std::string& name, const Stream& s, bool bad, bool synthetic = true) {
  current_case = name;
  for (const Tri& t : s.triangles) { // the synthetic input itself must respect the concept
    Vector n =
        CGAL::cross_product(s.points[t[1]] - s.points[t[0]], s.points[t[2]] - s.points[t[0]]);
    bool ok = true;
    for (std::size_t v : t)
      ok = ok && n * s.normals[v] > 0;
    if (synthetic && !ok) {
      CHECK(false, "generator made a triangle that disagrees with the normals");
      return;
    }
  }
  test_polygon_mesh_output(s);
  test_sma(s);
  test_flip_band(s, bad);
  test_disabled_band(s);
  test_band_to_sma(s);
}

// A real mesh of CGAL's data, streamed in a sweep order along x (a front crossing the model).
void test_real_mesh(const std::string& path) {
  current_case = path;
  Mesh mesh;
  if (!CGAL::IO::read_polygon_mesh(path, mesh) || !CGAL::is_triangle_mesh(mesh) ||
      mesh.is_empty()) {
    CHECK(false, "cannot read a triangle mesh from " << path);
    return;
  }
  auto vnormals = mesh.add_property_map<Mesh::Vertex_index, Vector>("v:n", Vector(0, 0, 0)).first;
  CGAL::Polygon_mesh_processing::compute_vertex_normals(mesh, vnormals);
  std::vector<Point> pts;
  std::vector<Vector> nrm;
  std::map<Mesh::Vertex_index, std::size_t> id;
  for (auto v : mesh.vertices()) {
    id[v] = pts.size();
    pts.push_back(mesh.point(v));
    nrm.push_back(vnormals[v]);
  }
  std::vector<Tri> tris;
  for (auto f : mesh.faces()) {
    Tri t;
    int c = 0;
    for (auto v : CGAL::vertices_around_face(mesh.halfedge(f), mesh))
      t[c++] = id[v];
    tris.push_back(t);
  }
  auto cx = [&](const Tri& t) { return pts[t[0]].x() + pts[t[1]].x() + pts[t[2]].x(); };
  std::stable_sort(tris.begin(), tris.end(),
                   [&](const Tri& a, const Tri& b) { return cx(a) < cx(b); });
  std::vector<Mesh::Halfedge_index> borders;
  CGAL::Polygon_mesh_processing::extract_boundary_cycles(mesh, std::back_inserter(borders));
  run_all(path, make_stream(pts, nrm, tris, 2, 3, borders.size()), false, false);
}

int main(int argc, char** argv) {
  std::cout << "flip band results:\n";
  run_all("plane good", grid(12, 9, 0.0, 0.0, GOOD, 0, 1), false);
  run_all("plane good, delayed finalization", grid(12, 9, 0.3, 0.1, GOOD, 5, 2), false);
  run_all("plane sheared, worse diagonal", grid(15, 10, 0.7, 0.0, BAD, 0, 3), true);
  run_all("plane sheared, worse diagonal, delayed", grid(15, 10, 0.8, 0.05, BAD, 7, 4), true);
  run_all("plane perturbed, random diagonal", grid(20, 15, 0.4, 0.15, RANDOM, 3, 5), true);
  run_all("cylinder twisted, worse diagonal", cylinder(24, 10, 0.45, BAD, 2, 6), true);
  run_all("icosphere", icosphere(3, 0, 0, 7), false);
  run_all("icosphere, delayed", icosphere(2, 0, 9, 8), false);
  run_all("icosphere jittered, bad flips", icosphere(3, 200, 4, 9), true);
  run_all("single triangle",
          make_stream({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {5, 5, 5}},
                      std::vector<Vector>(4, Vector(0, 0, 1)), {{0, 1, 2}}, 0, 1, 1),
          false);
  run_all("empty", make_stream({}, {}, {}, 0, 1, 0), false);
  test_polygon_mesh_output_options();
  test_sma_format();
  test_non_manifold();
  test_temporarily_pinched();
  test_normal_guard();
  test_band_memory();
  test_relocation("icosphere", icosphere(3, 0, 0, 7), false);
  test_relocation("icosphere jittered, bad flips", icosphere(3, 200, 4, 9), true);
  test_apex_merge(0.05, 0);
  test_apex_merge(0.1, 0); // (at e = 0.2 the flip of AB lifts the pair to 22.6 degrees first)
  test_apex_merge(0.05, 4); // finalizations postponed: an apex may wait for the other
  test_apex_merge(0.05, 9);
  test_flat_repair_flip();
  test_fold_removal(0);
  test_fold_removal(6);
  if (argc > 1) { // the directory of CGAL's meshes (data/meshes)
    const std::string dir = argv[1];
    for (const char* name :
         {"elephant.off", "bunny00.off", "fandisk.off", "elephant-with-holes.off"})
      test_real_mesh(dir + "/" + name);
  }
  if (failures) {
    std::cerr << failures << " check(s) failed\n";
    return 1;
  }
  std::cout << "all output controller tests passed\n";
  return 0;
}
