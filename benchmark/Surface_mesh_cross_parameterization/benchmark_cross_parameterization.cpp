// Copyright (c) 2026 The Advancing_front_meshing project.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s): The Advancing_front_meshing team
//
// benchmark_cross_parameterization DATA_DIR [options]
//
// Speed, memory and distortion of CGAL::Surface_mesh_cross_parameterization::
// compute_intersurface_map() on closed genus-0 pairs from ~1K to ~50K faces per mesh, next to a
// composed baseline built from CGAL in the same run: both meshes are mapped to one common
// domain, the (2222) "Parallelogram" orbifold of CGAL::Surface_mesh_parameterization::
// Orbifold_Tutte_parameterizer_3 with the same four landmark vertices as cones, and the two
// parameterizations are composed into a map M1 -> M2. The composed map is measured exactly: the
// two planar embeddings are overlaid in the plane of the orbifold (the tiles of M2's embedding
// under the orbifold's group are clipped against each triangle of M1's embedding); the map is
// linear on each piece of that common triangulation, and the symmetric L2 stretch efficiency and
// the symmetric Dirichlet energy are accumulated with the same code as the package's own metric
// (internal/Stretch_metric.h).
//
// Each (pair, method) runs in a forked child process: the peak resident memory (ru_maxrss of
// the child) is that run's own, not the maximum over the whole benchmark. DATA_DIR is the
// directory of CGAL's demo meshes (<build>/data/meshes). Options: see usage().

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/bbox.h>
#include <CGAL/Polygon_mesh_processing/measure.h>
#include <CGAL/Subdivision_method_3/subdivision_methods_3.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/IO/OFF.h>
#include <CGAL/boost/graph/Seam_mesh.h>
#include <CGAL/boost/graph/helpers.h>

#include <CGAL/Surface_mesh_parameterization/Orbifold_Tutte_parameterizer_3.h>

#include <CGAL/Surface_mesh_cross_parameterization/compute_intersurface_map.h>
#include <CGAL/Surface_mesh_cross_parameterization/internal/Stretch_metric.h>

#include <signal.h>
#include <sys/resource.h>
#include <sys/types.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <functional>
#include <iomanip>
#include <iostream>
#include <limits>
#include <map>
#include <queue>
#include <set>
#include <sstream>
#include <stdexcept>
#include <string>
#include <unordered_map>
#include <utility>
#include <vector>

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef K::Point_2 Point_2;
typedef K::Point_3 Point_3;
typedef CGAL::Surface_mesh<Point_3> Mesh;
typedef Mesh::Vertex_index Vertex;
typedef Mesh::Face_index Face;
typedef Mesh::Halfedge_index Halfedge;
typedef Mesh::Edge_index Edge;
namespace SMCP = CGAL::Surface_mesh_cross_parameterization;
namespace SMP = CGAL::Surface_mesh_parameterization;
namespace PMP = CGAL::Polygon_mesh_processing;

namespace {

typedef std::chrono::steady_clock Clock;
double seconds_since(Clock::time_point t) {
  return std::chrono::duration<double>(Clock::now() - t).count();
}
double peak_rss_mb_self() {
  struct rusage ru;
  getrusage(RUSAGE_SELF, &ru);
  return double(ru.ru_maxrss) / 1024.; // Linux: kilobytes
}

// -------------------------------------------------------------------------------------------
// The pairs
// -------------------------------------------------------------------------------------------
Mesh icosphere(int subdivisions) {
  const double t = (1. + std::sqrt(5.)) / 2.;
  std::vector<Point_3> p = {{-1, t, 0}, {1, t, 0}, {-1, -t, 0}, {1, -t, 0},
                            {0, -1, t}, {0, 1, t}, {0, -1, -t}, {0, 1, -t},
                            {t, 0, -1}, {t, 0, 1}, {-t, 0, -1}, {-t, 0, 1}};
  std::vector<std::array<int, 3>> f = {{0, 11, 5}, {0, 5, 1},  {0, 1, 7},   {0, 7, 10}, {0, 10, 11},
                                       {1, 5, 9},  {5, 11, 4}, {11, 10, 2}, {10, 7, 6}, {7, 1, 8},
                                       {3, 9, 4},  {3, 4, 2},  {3, 2, 6},   {3, 6, 8},  {3, 8, 9},
                                       {4, 9, 5},  {2, 4, 11}, {6, 2, 10},  {8, 6, 7},  {9, 8, 1}};
  auto normalize = [](const Point_3& q) {
    const double n = std::sqrt(q.x() * q.x() + q.y() * q.y() + q.z() * q.z());
    return Point_3(q.x() / n, q.y() / n, q.z() / n);
  };
  for (auto& q : p)
    q = normalize(q);
  for (int s = 0; s < subdivisions; ++s) {
    std::map<std::pair<int, int>, int> mid;
    auto midpoint = [&](int a, int b) {
      const auto key = std::make_pair((std::min)(a, b), (std::max)(a, b));
      const auto it = mid.find(key);
      if (it != mid.end())
        return it->second;
      p.push_back(normalize(CGAL::midpoint(p[a], p[b])));
      return mid[key] = int(p.size()) - 1;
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

// an ellipsoid (semi-axes 2, 1, 0.5) from an icosphere rotated by 0.3 rad about (1,2,3)/sqrt(14)
// before scaling: the tessellation is not aligned with the axes, so that the extreme vertices
// of the sphere and of the ellipsoid are different vertices of the common connectivity
Mesh ellipsoid(int subdivisions) {
  Mesh m = icosphere(subdivisions);
  const double a = 0.3, ca = std::cos(a), sa = std::sin(a), n = std::sqrt(14.);
  const double k[3] = {1 / n, 2 / n, 3 / n};
  for (Vertex v : m.vertices()) {
    const Point_3& q = m.point(v);
    const double x = q.x(), y = q.y(), z = q.z(), kq = k[0] * x + k[1] * y + k[2] * z;
    const double X = x * ca + (k[1] * z - k[2] * y) * sa + k[0] * kq * (1 - ca);
    const double Y = y * ca + (k[2] * x - k[0] * z) * sa + k[1] * kq * (1 - ca);
    const double Z = z * ca + (k[0] * y - k[1] * x) * sa + k[2] * kq * (1 - ca);
    m.point(v) = Point_3(2 * X, Y, 0.5 * Z);
  }
  return m;
}

struct Pair_spec {
  std::string name, description;
  bool big; // skipped by --quick
};
const std::vector<Pair_spec>& pair_specs() {
  static const std::vector<Pair_spec> specs = {
      {"sphere-ellipsoid", "icosphere(3) vs ellipsoid (2,1,0.5) of a rotated icosphere(3)", false},
      {"cow-triceratops", "cow.off vs triceratops.off", false},
      {"bear-bear_bis", "bear.off vs bear_bis.off", true},
      {"cow-triceratops-sqrt3x2", "cow.off vs triceratops.off, both Sqrt3-subdivided twice", true}};
  return specs;
}

struct Pair_meshes {
  Mesh m1, m2;
};

void read_off_or_throw(const std::string& file, Mesh& m) {
  std::ifstream in(file);
  if (!in || !CGAL::IO::read_OFF(in, m) || m.is_empty() || !CGAL::is_triangle_mesh(m))
    throw std::runtime_error("cannot read a triangle mesh from '" + file + "'");
}

Pair_meshes make_pair_meshes(const std::string& name, const std::string& data) {
  Pair_meshes p;
  if (name == "sphere-ellipsoid") {
    p.m1 = icosphere(3);
    p.m2 = ellipsoid(3);
  } else if (name == "cow-triceratops" || name == "cow-triceratops-sqrt3x2") {
    read_off_or_throw(data + "/cow.off", p.m1);
    read_off_or_throw(data + "/triceratops.off", p.m2);
    if (name == "cow-triceratops-sqrt3x2") {
      CGAL::Subdivision_method_3::Sqrt3_subdivision(p.m1,
                                                    CGAL::parameters::number_of_iterations(2));
      CGAL::Subdivision_method_3::Sqrt3_subdivision(p.m2,
                                                    CGAL::parameters::number_of_iterations(2));
    }
  } else if (name == "bear-bear_bis") {
    read_off_or_throw(data + "/bear.off", p.m1);
    read_off_or_throw(data + "/bear_bis.off", p.m2);
  } else
    throw std::runtime_error("unknown pair '" + name + "'");
  return p;
}

// the landmarks: the extreme vertices of both meshes along fixed directions, after mapping each
// mesh's bounding box to [-1,1]^3 (as the map_meshes tool's --extremes and the tests do); the
// first four (+x, -x, +y, -y) are the cones of the baseline
const std::array<std::array<double, 3>, 14> directions = {{{1, 0, 0},
                                                           {-1, 0, 0},
                                                           {0, 1, 0},
                                                           {0, -1, 0},
                                                           {0, 0, 1},
                                                           {0, 0, -1},
                                                           {1, 1, 1},
                                                           {-1, -1, 1},
                                                           {1, -1, -1},
                                                           {-1, 1, -1},
                                                           {1, 1, -1},
                                                           {-1, -1, -1},
                                                           {1, -1, 1},
                                                           {-1, 1, 1}}};

Vertex extreme_vertex(const Mesh& m, const std::array<double, 3>& d, const std::set<Vertex>& used) {
  const CGAL::Bbox_3 b = PMP::bbox(m);
  auto unit = [](double x, double lo, double hi) {
    return hi > lo ? 2 * (x - lo) / (hi - lo) - 1 : 0.;
  };
  Vertex best;
  double best_s = -std::numeric_limits<double>::infinity();
  for (Vertex v : m.vertices()) {
    if (used.count(v))
      continue;
    const Point_3& q = m.point(v);
    const double s = unit(q.x(), b.xmin(), b.xmax()) * d[0] +
                     unit(q.y(), b.ymin(), b.ymax()) * d[1] +
                     unit(q.z(), b.zmin(), b.zmax()) * d[2];
    if (s > best_s) {
      best_s = s;
      best = v;
    }
  }
  return best;
}

std::vector<std::pair<Vertex, Vertex>> extreme_landmarks(const Mesh& m1, const Mesh& m2,
                                                         std::size_t count) {
  std::vector<std::pair<Vertex, Vertex>> lm;
  std::set<Vertex> u1, u2;
  for (std::size_t i = 0; i < count && i < directions.size(); ++i) {
    const Vertex a = extreme_vertex(m1, directions[i], u1),
                 b = extreme_vertex(m2, directions[i], u2);
    u1.insert(a);
    u2.insert(b);
    lm.emplace_back(a, b);
  }
  return lm;
}

double mesh_area(const Mesh& m) { return PMP::area(m); }

// -------------------------------------------------------------------------------------------
// Results (a child writes "key=value" lines to a pipe, the parent reads them)
// -------------------------------------------------------------------------------------------
typedef std::map<std::string, std::string> Record;
std::string get(const Record& r, const std::string& key, const std::string& missing = "-") {
  const auto it = r.find(key);
  return it == r.end() ? missing : it->second;
}

std::string fmt(double x, int precision = 4) {
  std::ostringstream os;
  os << std::setprecision(precision) << x;
  return os.str();
}
std::string fixed(double x, int digits) {
  std::ostringstream os;
  os << std::fixed << std::setprecision(digits) << x;
  return os.str();
}

// -------------------------------------------------------------------------------------------
// Our method
// -------------------------------------------------------------------------------------------
struct Options {
  std::size_t landmarks = 4;
  int iterations = 3;
  bool keep_landmarks = false;
  double timeout = 1800;
  bool fork_children = true;
  bool quick = false;
  bool run_ours = true, run_baseline = true, check = false;
  std::vector<std::string> pairs;
};

// progress of long runs on standard error (a line per phase, refinement every 30 s)
struct Progress {
  std::string pair;
  Clock::time_point start = Clock::now(), last = Clock::now();
  void start_phase(SMCP::Mapping_phase p) {
    static const char* names[] = {"partition", "simplification", "refinement", "final optimization",
                                  "certification"};
    std::cerr << "    " << pair << ": " << names[int(p)] << " (at "
              << fixed(seconds_since(start), 0) << " s)" << std::endl;
  }
  void refinement_progress(std::size_t done, std::size_t total) {
    if (seconds_since(last) > 30) {
      last = Clock::now();
      std::cerr << "    " << pair << ":   " << done << " / " << total << " splits (at "
                << fixed(seconds_since(start), 0) << " s)" << std::endl;
    }
  }
};

Record run_ours(const std::string& pair, const std::string& data, const Options& o) {
  Record r;
  Progress progress;
  progress.pair = pair;
  const Pair_meshes p = make_pair_meshes(pair, data);
  const auto lm = extreme_landmarks(p.m1, p.m2, o.landmarks);
  r["input_mb"] = fmt(peak_rss_mb_self());
  const auto t0 = Clock::now();
  const auto map = SMCP::compute_intersurface_map(
      p.m1, p.m2, lm,
      SMCP::parameters::keep_landmarks(
          o.keep_landmarks,
          SMCP::parameters::visitor(std::ref(progress),
                                    CGAL::parameters::number_of_iterations(o.iterations))));
  const double wall = seconds_since(t0);
  r["peak_mb"] = fmt(peak_rss_mb_self());
  const SMCP::Mapping_statistics& st = map.statistics();
  r["t_partition"] = fmt(st.time_partition);
  r["t_simplification"] = fmt(st.time_simplification);
  r["t_refinement"] = fmt(st.time_refinement);
  r["t_final"] = fmt(st.time_final_optimization);
  r["t_certification"] = fmt(st.time_certification);
  r["t_total"] = fmt(wall);
  r["meta_vertices"] = std::to_string(st.meta_vertices);
  r["meta_triangles"] = std::to_string(st.meta_triangles);
  r["efficiency"] = fmt(map.stretch_efficiency(), 6);
  r["dirichlet"] = fmt(map.dirichlet_energy(), 6);
  r["automatic_landmarks"] = std::to_string(map.automatic_landmarks().size());
  // compute_intersurface_map() throws if its certificate fails; re-run it to report it here
  const SMCP::Certificate_report cert = map.certify();
  r["certificate"] = cert.is_valid() ? "ok" : "FAILED";
  r["flipped"] = std::to_string(cert.flipped_triangles[0] + cert.flipped_triangles[1]);
  return r;
}

// -------------------------------------------------------------------------------------------
// The composed baseline: Orbifold Tutte (Parallelogram orbifold, 4 cones) of both meshes
// -------------------------------------------------------------------------------------------
typedef Mesh::Property_map<Edge, bool> Seam_edge_pmap;
typedef Mesh::Property_map<Vertex, bool> Seam_vertex_pmap;
typedef CGAL::Seam_mesh<Mesh, Seam_edge_pmap, Seam_vertex_pmap> Seam_mesh;
typedef boost::graph_traits<Seam_mesh>::vertex_descriptor Seam_vertex;
typedef boost::graph_traits<Seam_mesh>::halfedge_descriptor Seam_halfedge;
typedef boost::graph_traits<Seam_mesh>::face_descriptor Seam_face;
typedef Mesh::Property_map<Halfedge, Point_2> UV_pmap;

// a shortest path (Dijkstra on the edge graph, Euclidean lengths) from s to t avoiding the
// vertices marked `forbidden`; returns the vertices s, ..., t
std::vector<Vertex> shortest_path(const Mesh& m, Vertex s, Vertex t,
                                  const std::vector<char>& forbidden) {
  const std::size_t n = m.number_of_vertices();
  std::vector<double> dist(n, std::numeric_limits<double>::infinity());
  std::vector<Vertex> pred(n, Vertex());
  typedef std::pair<double, std::uint32_t> Item;
  std::priority_queue<Item, std::vector<Item>, std::greater<Item>> q;
  dist[std::size_t(s)] = 0;
  q.emplace(0., std::uint32_t(s));
  while (!q.empty()) {
    const Item it = q.top();
    q.pop();
    const Vertex u(it.second);
    if (it.first > dist[std::size_t(u)])
      continue;
    if (u == t)
      break;
    for (Halfedge h : CGAL::halfedges_around_target(m.halfedge(u), m)) {
      const Vertex w = m.source(h);
      if (forbidden[std::size_t(w)] && w != t)
        continue;
      const double d = it.first + std::sqrt(CGAL::squared_distance(m.point(u), m.point(w)));
      if (d < dist[std::size_t(w)]) {
        dist[std::size_t(w)] = d;
        pred[std::size_t(w)] = u;
        q.emplace(d, std::uint32_t(w));
      }
    }
  }
  if (!std::isfinite(dist[std::size_t(t)]))
    throw std::runtime_error("baseline: no seam path between two cones");
  std::vector<Vertex> path{t};
  while (path.back() != s)
    path.push_back(pred[std::size_t(path.back())]);
  std::reverse(path.begin(), path.end());
  return path;
}

// One mesh parameterized on the orbifold: for every face the uv of its three corners (in the
// order of the face's halfedges in the underlying mesh) and the 3D points.
struct Orbifold_embedding {
  std::vector<std::array<Point_2, 3>> uv;
  std::vector<std::array<Point_3, 3>> xyz;
  std::array<Point_2, 4> cone_uv;                  // cone images: c0, one copy of c1 and of c2, c3
  std::array<std::vector<Point_2>, 4> cone_copies; // all images (c1 and c2 appear twice)
  std::size_t flipped = 0; // faces with a non-positive uv orientation (exact)
  std::size_t seam_edges = 0;
  double t_seam = 0, t_solve = 0;
};

Orbifold_embedding orbifold_embedding(Mesh m, const std::array<Vertex, 4>& cones,
                                      SMP::Weight_type weights) {
  Orbifold_embedding e;
  const auto t0 = Clock::now();
  // the seam: shortest paths c0 -> c1 -> c2 -> c3, each avoiding the previous paths and the
  // other cones (so that the seam is a simple path, as the orbifold embedding requires)
  std::vector<char> forbidden(m.number_of_vertices(), 0);
  for (Vertex c : cones)
    forbidden[std::size_t(c)] = 1;
  std::vector<std::pair<Vertex, Vertex>> seam;
  for (int i = 0; i < 3; ++i) {
    forbidden[std::size_t(cones[i + 1])] = 0;
    const std::vector<Vertex> path = shortest_path(m, cones[i], cones[i + 1], forbidden);
    for (std::size_t k = 0; k + 1 < path.size(); ++k) {
      seam.emplace_back(path[k], path[k + 1]);
      forbidden[std::size_t(path[k])] = 1;
    }
    forbidden[std::size_t(cones[i + 1])] = 1;
  }
  Seam_edge_pmap seam_edges = m.add_property_map<Edge, bool>("e:on_seam", false).first;
  Seam_vertex_pmap seam_vertices = m.add_property_map<Vertex, bool>("v:on_seam", false).first;
  Seam_mesh sm(m, seam_edges, seam_vertices);
  for (const auto& s : seam)
    if (!sm.add_seam(s.first, s.second))
      throw std::runtime_error("baseline: could not add a seam edge");
  e.seam_edges = sm.number_of_seam_edges();
  e.t_seam = seconds_since(t0);

  const auto t1 = Clock::now();
  std::unordered_map<Seam_vertex, int> index;
  int counter = 0;
  for (Seam_vertex v : vertices(sm))
    index[v] = counter++;
  boost::associative_property_map<std::unordered_map<Seam_vertex, int>> vimap(index);
  std::unordered_map<Seam_vertex, SMP::Cone_type> cmap;
  if (!SMP::locate_cones(sm, cones.begin(), cones.end(), cmap))
    throw std::runtime_error("baseline: the cones could not be located on the seam mesh");
  UV_pmap uvmap = m.add_property_map<Halfedge, Point_2>("h:uv").first;
  const Seam_halfedge bhd = PMP::longest_border(sm).first;
  SMP::Orbifold_Tutte_parameterizer_3<Seam_mesh> parameterizer(SMP::Parallelogram, weights);
  if (parameterizer.parameterize(sm, bhd, cmap, uvmap, vimap) != SMP::OK)
    throw std::runtime_error("baseline: Orbifold_Tutte_parameterizer_3 failed");
  e.t_solve = seconds_since(t1);

  // cone images: c0 and c3 are unique, c1 and c2 appear twice on the cut
  const auto seam_points = get(boost::vertex_point, sm);
  std::array<bool, 4> seen{{false, false, false, false}};
  for (const auto& c : cmap) {
    const Point_3& q = get(seam_points, c.first);
    for (int i = 0; i < 4; ++i)
      if (q == m.point(cones[i])) {
        e.cone_copies[i].push_back(get(uvmap, c.first));
        if (!seen[i])
          e.cone_uv[i] = get(uvmap, c.first);
        seen[i] = true;
      }
  }
  e.uv.reserve(m.number_of_faces());
  e.xyz.reserve(m.number_of_faces());
  for (Face f : m.faces()) {
    std::array<Point_2, 3> u;
    std::array<Point_3, 3> x;
    int k = 0;
    for (Seam_halfedge h : CGAL::halfedges_around_face(halfedge(f, sm), sm)) {
      const Seam_vertex v = target(h, sm);
      u[k] = get(uvmap, v);
      x[k] = get(seam_points, v);
      ++k;
    }
    if (CGAL::orientation(u[0], u[1], u[2]) != CGAL::LEFT_TURN)
      ++e.flipped;
    e.uv.push_back(u);
    e.xyz.push_back(x);
  }
  return e;
}

// The first fundamental form (a, b, c, det) of the affine map uv -> R^3 of one face.
struct Form {
  double a = 0, b = 0, c = 0, det = 0;
};
Form face_form(const std::array<Point_2, 3>& u, const std::array<Point_3, 3>& x) {
  // J = E U^-1 with U = [u1-u0, u2-u0] (2x2), E = [x1-x0, x2-x0] (3x2); G = U^-T (E^T E) U^-1
  const double u00 = u[1].x() - u[0].x(), u10 = u[1].y() - u[0].y();
  const double u01 = u[2].x() - u[0].x(), u11 = u[2].y() - u[0].y();
  const double du = u00 * u11 - u01 * u10;
  Form g;
  if (du == 0)
    return g;
  const double i00 = u11 / du, i01 = -u01 / du, i10 = -u10 / du, i11 = u00 / du;
  const K::Vector_3 e1 = x[1] - x[0], e2 = x[2] - x[0];
  const double m00 = e1 * e1, m01 = e1 * e2, m11 = e2 * e2;
  // G = Ui^T M Ui
  const double t00 = m00 * i00 + m01 * i10, t01 = m00 * i01 + m01 * i11;
  const double t10 = m01 * i00 + m11 * i10, t11 = m01 * i01 + m11 * i11;
  g.a = i00 * t00 + i10 * t10;
  g.b = i00 * t01 + i10 * t11;
  g.c = i01 * t01 + i11 * t11;
  const CGAL::Vector_3<K> n = CGAL::cross_product(e1, e2);
  g.det = (n * n) / (du * du);
  return g;
}

// Sutherland-Hodgman clipping of a convex polygon by a counterclockwise triangle.
typedef std::vector<std::array<double, 2>> Polygon_2;
void clip(Polygon_2& poly, const std::array<std::array<double, 2>, 3>& t, Polygon_2& tmp) {
  for (int k = 0; k < 3 && !poly.empty(); ++k) {
    const auto& a = t[k];
    const auto& b = t[(k + 1) % 3];
    auto side = [&](const std::array<double, 2>& p) {
      return (b[0] - a[0]) * (p[1] - a[1]) - (b[1] - a[1]) * (p[0] - a[0]);
    };
    tmp.clear();
    for (std::size_t i = 0; i < poly.size(); ++i) {
      const auto& p = poly[i];
      const auto& q = poly[(i + 1) % poly.size()];
      const double sp = side(p), sq = side(q);
      if (sp >= 0)
        tmp.push_back(p);
      if ((sp >= 0) != (sq >= 0)) {
        const double s = sp / (sp - sq);
        tmp.push_back({{p[0] + s * (q[0] - p[0]), p[1] + s * (q[1] - p[1])}});
      }
    }
    poly.swap(tmp);
  }
}
double polygon_area(const Polygon_2& p) {
  double a = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const auto& u = p[i];
    const auto& v = p[(i + 1) % p.size()];
    a += u[0] * v[1] - u[1] * v[0];
  }
  return a / 2;
}

struct Overlay_result {
  SMCP::internal::Stretch_accumulator acc{1, 1};
  std::size_t pieces = 0, piece_triangles = 0, tiles = 0;
  double covered_uv_error = 0;   // |sum of piece areas - area of M1's domain| / that area
  double area_error[2] = {0, 0}; // |sum of piece areas on M_i - area(M_i)| / area(M_i)
  double cone_mismatch = 0;      // max distance between the cone images of the two embeddings
};

// The exact distortion of the composed map M1 -> orbifold -> M2.
Overlay_result overlay(const Orbifold_embedding& e1, const Orbifold_embedding& e2, double A1,
                       double A2) {
  Overlay_result r;
  r.acc = SMCP::internal::Stretch_accumulator(A1, A2);
  // the cone images of both embeddings must coincide (CGAL fixes c0, c3 and one copy of c1)
  for (int i = 0; i < 4; ++i) {
    double d = std::numeric_limits<double>::infinity();
    for (const Point_2& a : e1.cone_copies[i])
      for (const Point_2& b : e2.cone_copies[i])
        d = (std::min)(d, std::sqrt(CGAL::squared_distance(a, b)));
    r.cone_mismatch = (std::max)(r.cone_mismatch, d);
  }
  // the orbifold group: the half-turns about the cone images; its translations are the
  // lattice spanned by 2(p1 - p0) and 2(p3 - p0); g(x) = +-x + offset
  const Point_2 p0 = e1.cone_uv[0], p1 = e1.cone_uv[1], p3 = e1.cone_uv[3];
  const double ax = 2 * (p1.x() - p0.x()), ay = 2 * (p1.y() - p0.y());
  const double bx = 2 * (p3.x() - p0.x()), by = 2 * (p3.y() - p0.y());
  auto bbox_of = [](const Orbifold_embedding& e) {
    CGAL::Bbox_2 b;
    for (const auto& u : e.uv)
      for (const auto& p : u)
        b += p.bbox();
    return b;
  };
  const CGAL::Bbox_2 b1 = bbox_of(e1), b2 = bbox_of(e2);
  struct Tile {
    double sign, ox, oy; // x -> sign * x + (ox, oy)
  };
  std::vector<Tile> tiles;
  const int R = 6;
  for (int s = 0; s < 2; ++s)
    for (int i = -R; i <= R; ++i)
      for (int j = -R; j <= R; ++j) {
        const double sign = s == 0 ? 1. : -1.;
        const double ox = (s == 0 ? 0. : 2 * p0.x()) + i * ax + j * bx;
        const double oy = (s == 0 ? 0. : 2 * p0.y()) + i * ay + j * by;
        double xmin = sign * b2.xmin() + ox, xmax = sign * b2.xmax() + ox;
        double ymin = sign * b2.ymin() + oy, ymax = sign * b2.ymax() + oy;
        if (xmin > xmax)
          std::swap(xmin, xmax);
        if (ymin > ymax)
          std::swap(ymin, ymax);
        if (xmax >= b1.xmin() && xmin <= b1.xmax() && ymax >= b1.ymin() && ymin <= b1.ymax())
          tiles.push_back({sign, ox, oy});
      }
  r.tiles = tiles.size();

  // a uniform grid over M1's domain holding the tiled triangles of M2
  const std::size_t n1 = e1.uv.size(), n2 = e2.uv.size();
  const double W = b1.xmax() - b1.xmin(), H = b1.ymax() - b1.ymin();
  const double cell = std::sqrt(W * H / double(n1)) * 1.5;
  const int nx = (std::max)(1, int(std::ceil(W / cell))),
            ny = (std::max)(1, int(std::ceil(H / cell)));
  auto cx = [&](double x) {
    return (std::min)(nx - 1, (std::max)(0, int((x - b1.xmin()) / cell)));
  };
  auto cy = [&](double y) {
    return (std::min)(ny - 1, (std::max)(0, int((y - b1.ymin()) / cell)));
  };
  std::vector<std::vector<std::uint32_t>> grid(std::size_t(nx) * ny);
  std::vector<std::array<std::array<double, 2>, 3>> tri2; // tiled triangles of M2, CCW
  std::vector<std::uint32_t> face2;
  for (std::size_t t = 0; t < tiles.size(); ++t)
    for (std::size_t f = 0; f < n2; ++f) {
      std::array<std::array<double, 2>, 3> q;
      double xmin = 1e300, xmax = -1e300, ymin = 1e300, ymax = -1e300;
      for (int k = 0; k < 3; ++k) {
        q[k] = {{tiles[t].sign * e2.uv[f][k].x() + tiles[t].ox,
                 tiles[t].sign * e2.uv[f][k].y() + tiles[t].oy}};
        xmin = (std::min)(xmin, q[k][0]);
        xmax = (std::max)(xmax, q[k][0]);
        ymin = (std::min)(ymin, q[k][1]);
        ymax = (std::max)(ymax, q[k][1]);
      }
      if (xmax < b1.xmin() || xmin > b1.xmax() || ymax < b1.ymin() || ymin > b1.ymax())
        continue;
      // a half-turn keeps the orientation; a flipped face is clipped as its reverse
      if ((q[1][0] - q[0][0]) * (q[2][1] - q[0][1]) - (q[1][1] - q[0][1]) * (q[2][0] - q[0][0]) < 0)
        std::swap(q[1], q[2]);
      const std::uint32_t id = std::uint32_t(tri2.size());
      tri2.push_back(q);
      face2.push_back(std::uint32_t(f));
      for (int i = cx(xmin); i <= cx(xmax); ++i)
        for (int j = cy(ymin); j <= cy(ymax); ++j)
          grid[std::size_t(j) * nx + i].push_back(id);
    }

  std::vector<Form> form2(n2);
  for (std::size_t f = 0; f < n2; ++f)
    form2[f] = face_form(e2.uv[f], e2.xyz[f]);
  std::vector<std::uint32_t> stamp(tri2.size(), std::uint32_t(-1));
  Polygon_2 poly, tmp;
  double covered = 0, domain = 0, on1 = 0, on2 = 0;
  for (std::size_t f = 0; f < n1; ++f) {
    const Form g1 = face_form(e1.uv[f], e1.xyz[f]);
    std::array<std::array<double, 2>, 3> t1;
    double xmin = 1e300, xmax = -1e300, ymin = 1e300, ymax = -1e300;
    for (int k = 0; k < 3; ++k) {
      t1[k] = {{e1.uv[f][k].x(), e1.uv[f][k].y()}};
      xmin = (std::min)(xmin, t1[k][0]);
      xmax = (std::max)(xmax, t1[k][0]);
      ymin = (std::min)(ymin, t1[k][1]);
      ymax = (std::max)(ymax, t1[k][1]);
    }
    Polygon_2 subject(t1.begin(), t1.end());
    if (polygon_area(subject) < 0)
      std::reverse(subject.begin(), subject.end());
    domain += polygon_area(subject);
    for (int i = cx(xmin); i <= cx(xmax); ++i)
      for (int j = cy(ymin); j <= cy(ymax); ++j)
        for (std::uint32_t id : grid[std::size_t(j) * nx + i]) {
          if (stamp[id] == std::uint32_t(f))
            continue;
          stamp[id] = std::uint32_t(f);
          poly = subject;
          clip(poly, tri2[id], tmp);
          if (poly.size() < 3)
            continue;
          const double a = polygon_area(poly);
          if (!(a > 0))
            continue;
          covered += a;
          ++r.pieces;
          r.piece_triangles += poly.size() - 2;
          const Form& g2 = form2[face2[id]];
          // the map is linear on the piece: M1 <- uv -> M2 share the parameter domain
          r.acc.add(SMCP::internal::distortion_from_forms(g1.a, g1.b, g1.c, g1.det, g2.a, g2.b,
                                                          g2.c, g2.det, a));
          on1 += a * std::sqrt((std::max)(0., g1.det));
          on2 += a * std::sqrt((std::max)(0., g2.det));
        }
  }
  r.covered_uv_error = std::abs(covered - domain) / domain;
  r.area_error[0] = std::abs(on1 - A1) / A1;
  r.area_error[1] = std::abs(on2 - A2) / A2;
  return r;
}

Record baseline_on(const Mesh& m1, const Mesh& m2, SMP::Weight_type weights) {
  Record r;
  const auto lm = extreme_landmarks(m1, m2, 4);
  r["input_mb"] = fmt(peak_rss_mb_self());
  // the seam visits the cones around the z axis: +x, +y, -x, -y
  const std::array<Vertex, 4> c1{{lm[0].first, lm[2].first, lm[1].first, lm[3].first}};
  const std::array<Vertex, 4> c2{{lm[0].second, lm[2].second, lm[1].second, lm[3].second}};
  const auto t0 = Clock::now();
  const Orbifold_embedding e1 = orbifold_embedding(m1, c1, weights);
  const Orbifold_embedding e2 = orbifold_embedding(m2, c2, weights);
  const double t_param = seconds_since(t0);
  r["peak_mb"] = fmt(peak_rss_mb_self());
  const auto t1 = Clock::now();
  const Overlay_result ov = overlay(e1, e2, mesh_area(m1), mesh_area(m2));
  r["t_overlay"] = fmt(seconds_since(t1));
  r["peak_overlay_mb"] = fmt(peak_rss_mb_self());
  r["t_seam"] = fmt(e1.t_seam + e2.t_seam);
  r["t_solve"] = fmt(e1.t_solve + e2.t_solve);
  r["t_total"] = fmt(t_param);
  r["flipped"] = std::to_string(e1.flipped + e2.flipped);
  r["flipped_1"] = std::to_string(e1.flipped);
  r["flipped_2"] = std::to_string(e2.flipped);
  r["seam_edges"] = std::to_string(e1.seam_edges) + "/" + std::to_string(e2.seam_edges);
  r["efficiency"] = fmt(ov.acc.stretch_efficiency(), 6);
  r["dirichlet"] = fmt(ov.acc.dirichlet_energy(), 6);
  r["l2_12"] = fmt(ov.acc.l2_stretch_12(), 6);
  r["l2_21"] = fmt(ov.acc.l2_stretch_21(), 6);
  r["pieces"] = std::to_string(ov.pieces);
  r["meta_triangles"] = std::to_string(ov.piece_triangles);
  r["meta_vertices"] = std::to_string(ov.piece_triangles / 2 + 2); // closed: F = 2V - 4
  r["tiles"] = std::to_string(ov.tiles);
  r["uv_cover_error"] = fmt(ov.covered_uv_error, 3);
  r["area_error_1"] = fmt(ov.area_error[0], 3);
  r["area_error_2"] = fmt(ov.area_error[1], 3);
  r["cone_mismatch"] = fmt(ov.cone_mismatch, 3);
  // bijective iff both embeddings are flip-free and the overlay covers both meshes once
  const bool bijective = e1.flipped == 0 && e2.flipped == 0 && ov.area_error[0] < 1e-6 &&
                         ov.area_error[1] < 1e-6 && ov.covered_uv_error < 1e-6 &&
                         ov.cone_mismatch < 1e-9;
  r["certificate"] = bijective ? "ok" : "FAILED";
  return r;
}

// the baseline's metric on maps with known answers
void check_baseline(const std::string& pair, const std::string& data) {
  const Pair_meshes p = make_pair_meshes(pair, data);
  Mesh big = p.m1;
  for (Vertex v : big.vertices()) {
    const Point_3& q = big.point(v);
    big.point(v) = Point_3(3 * q.x() + 1, 3 * q.y() - 2, 3 * q.z() + 0.5);
  }
  std::cout << "\n### check of the baseline's overlay metric (" << pair << ", MVC)\n\n"
            << "| map | expected | efficiency | Dirichlet | L2 1->2 | L2 2->1 | area err M1/M2 | "
               "bijective |\n|---|---|---|---|---|---|---|---|\n";
  auto row = [&](const std::string& what, const std::string& expected, const Mesh& a,
                 const Mesh& b) {
    const Record r = baseline_on(a, b, SMP::Mean_value);
    std::cout << "| " << what << " | " << expected << " | " << get(r, "efficiency") << " | "
              << get(r, "dirichlet") << " | " << get(r, "l2_12") << " | " << get(r, "l2_21")
              << " | " << get(r, "area_error_1") << "/" << get(r, "area_error_2") << " | "
              << get(r, "certificate") << " |\n";
  };
  row("M1 -> M1", "1, 4 (identity)", p.m1, p.m1);
  row("M1 -> 3 M1 + t", "1, 4 (similarity)", p.m1, big);
  row("M1 -> M2", "-", p.m1, p.m2);
  row("M2 -> M1", "same as M1 -> M2 (symmetry)", p.m2, p.m1);
}

Record run_sizes(const std::string& pair, const std::string& data) {
  Record r;
  const Pair_meshes p = make_pair_meshes(pair, data);
  r["V1"] = std::to_string(p.m1.number_of_vertices());
  r["F1"] = std::to_string(p.m1.number_of_faces());
  r["V2"] = std::to_string(p.m2.number_of_vertices());
  r["F2"] = std::to_string(p.m2.number_of_faces());
  r["input_mb"] = fmt(peak_rss_mb_self());
  if (pair == "sphere-ellipsoid") {
    // the known answer: vertex k of the sphere to vertex k of the ellipsoid, i.e. the linear map
    // (rotation, then diag(2, 1, 0.5)) interpolated on the sphere's triangles
    SMCP::Intersurface_map<Mesh> reference(p.m1, p.m2);
    reference.initialize_identical_connectivity();
    r["reference_efficiency"] = fmt(reference.stretch_efficiency(), 6);
    r["reference_dirichlet"] = fmt(reference.dirichlet_energy(), 6);
  }
  return r;
}

// Runs `job` in a forked child (its own peak memory, a time limit); the child sends its record
// through a pipe. Without fork, runs it here (the peak memory then accumulates).
Record run_job(const std::function<Record()>& job, const Options& o) {
  auto safe = [&job]() {
    try {
      return job();
    } catch (const std::exception& e) {
      Record r;
      std::string w = e.what();
      std::replace(w.begin(), w.end(), '\n', ' ');
      r["error"] = w;
      return r;
    }
  };
  if (!o.fork_children)
    return safe();
  int fd[2];
  if (pipe(fd) != 0)
    throw std::runtime_error("pipe() failed");
  std::cout.flush();
  std::cerr.flush();
  const pid_t pid = fork();
  if (pid < 0)
    throw std::runtime_error("fork() failed");
  if (pid == 0) {
    close(fd[0]);
    const Record r = safe();
    std::string text;
    for (const auto& kv : r)
      text += kv.first + "=" + kv.second + "\n";
    std::size_t done = 0;
    while (done < text.size()) {
      const ssize_t w = write(fd[1], text.data() + done, text.size() - done);
      if (w <= 0)
        break;
      done += std::size_t(w);
    }
    close(fd[1]);
    std::cout.flush();
    std::cerr.flush();
    _exit(0);
  }
  close(fd[1]);
  const auto t0 = Clock::now();
  int status = 0;
  struct rusage ru;
  std::memset(&ru, 0, sizeof(ru));
  bool timed_out = false;
  // the record is small (a few hundred bytes): it fits in the pipe's buffer until we read it
  while (true) {
    const pid_t w = wait4(pid, &status, WNOHANG, &ru);
    if (w == pid)
      break;
    if (w < 0)
      throw std::runtime_error("wait4() failed");
    if (seconds_since(t0) > o.timeout) {
      kill(pid, SIGKILL);
      wait4(pid, &status, 0, &ru);
      timed_out = true;
      break;
    }
    usleep(100000);
  }
  std::string text;
  char buf[4096];
  ssize_t n;
  while ((n = read(fd[0], buf, sizeof(buf))) > 0)
    text.append(buf, std::size_t(n));
  close(fd[0]);
  Record r;
  std::istringstream is(text);
  std::string line;
  while (std::getline(is, line)) {
    const std::size_t eq = line.find('=');
    if (eq != std::string::npos)
      r[line.substr(0, eq)] = line.substr(eq + 1);
  }
  r["child_peak_mb"] = fmt(double(ru.ru_maxrss) / 1024.);
  r["child_cpu_s"] = fmt(double(ru.ru_utime.tv_sec) + 1e-6 * double(ru.ru_utime.tv_usec) +
                         double(ru.ru_stime.tv_sec) + 1e-6 * double(ru.ru_stime.tv_usec));
  if (timed_out)
    r["error"] = "timeout after " + fmt(o.timeout) + " s";
  else if (!WIFEXITED(status) || WEXITSTATUS(status) != 0)
    r["error"] = WIFSIGNALED(status) ? "killed by signal " + std::to_string(WTERMSIG(status))
                                     : "exit status " + std::to_string(WEXITSTATUS(status));
  return r;
}

double num(const Record& r, const std::string& key) {
  const auto it = r.find(key);
  return it == r.end() ? std::numeric_limits<double>::quiet_NaN() : std::atof(it->second.c_str());
}
std::string cell(double x, int digits) { return std::isnan(x) ? "-" : fixed(x, digits); }
std::string ratio(double x) { return std::isnan(x) ? "-" : fmt(x, 4); }

std::string load_average() {
  double l[1] = {0};
  return getloadavg(l, 1) == 1 ? fixed(l[0], 2) : std::string("?");
}
std::string machine_description() {
  std::ifstream in("/proc/cpuinfo");
  std::string line, model = "unknown CPU";
  while (std::getline(in, line))
    if (line.compare(0, 10, "model name") == 0) {
      model = line.substr(line.find(':') + 2);
      break;
    }
  return model + ", " + std::to_string(sysconf(_SC_NPROCESSORS_ONLN)) + " hardware threads";
}

void usage(std::ostream& os) {
  os << "usage: benchmark_cross_parameterization DATA_DIR [options]\n\n"
        "Times compute_intersurface_map() on closed genus-0 pairs (1K to 50K faces per mesh) and\n"
        "compares it with a composed CGAL baseline (Orbifold Tutte embeddings of both meshes on\n"
        "the same 4-cone orbifold, composed; distortion measured exactly on their overlay).\n"
        "DATA_DIR: CGAL's demo meshes (<build>/data/meshes).\n\n"
        "options:\n"
        "  --quick            skip the big pairs (bear-bear_bis, cow-triceratops-sqrt3x2)\n"
        "  --pair NAME        run only this pair (repeatable); names:\n";
  for (const auto& s : pair_specs())
    os << "                       " << s.name << " (" << s.description << ")\n";
  os << "  --landmarks N      landmarks of our method (4..14 extreme vertices; default 4); the\n"
        "                     baseline always uses the first 4 (+x, -x, +y, -y) as its cones\n"
        "  --keep-landmarks   keep our landmarks fixed during the whole optimization\n"
        "  --iterations N     our final optimization sweeps (default 3)\n"
        "  --timeout S        time limit per run in seconds (default 1800)\n"
        "  --no-fork          run in this process (peak memory then accumulates)\n"
        "  --method M         ours, baseline or both (default both)\n"
        "  --check-baseline   checks the baseline's overlay metric first: M1 against itself\n"
        "                     (identity: efficiency 1, Dirichlet 4), against a scaled copy\n"
        "                     (similarity: 1 and 4) and swapped (same values)\n"
        "  -h, --help         this text\n";
}

} // namespace

int main(int argc, char** argv) {
  Options o;
  std::string data;
  try {
    for (int i = 1; i < argc; ++i) {
      const std::string a = argv[i];
      auto value = [&]() -> std::string {
        if (i + 1 >= argc)
          throw std::runtime_error(a + " needs a value");
        return argv[++i];
      };
      if (a == "-h" || a == "--help") {
        usage(std::cout);
        return 0;
      } else if (a == "--quick")
        o.quick = true;
      else if (a == "--pair")
        o.pairs.push_back(value());
      else if (a == "--landmarks") {
        o.landmarks = std::size_t(std::atoi(value().c_str()));
        if (o.landmarks < 4 || o.landmarks > 14)
          throw std::runtime_error("--landmarks must be in [4, 14]");
      } else if (a == "--keep-landmarks")
        o.keep_landmarks = true;
      else if (a == "--iterations")
        o.iterations = std::atoi(value().c_str());
      else if (a == "--timeout")
        o.timeout = std::atof(value().c_str());
      else if (a == "--no-fork")
        o.fork_children = false;
      else if (a == "--method") {
        const std::string w = value();
        o.run_ours = w == "ours" || w == "both";
        o.run_baseline = w == "baseline" || w == "both";
        if (!o.run_ours && !o.run_baseline)
          throw std::runtime_error("--method must be ours, baseline or both");
      } else if (a == "--check-baseline")
        o.check = true;
      else if (!a.empty() && a[0] == '-')
        throw std::runtime_error("unknown option '" + a + "' (see --help)");
      else if (data.empty())
        data = a;
      else
        throw std::runtime_error("more than one DATA_DIR");
    }
    if (data.empty())
      throw std::runtime_error("missing DATA_DIR (see --help)");
    for (const char* f : {"cow.off", "triceratops.off", "bear.off", "bear_bis.off"})
      if (!std::ifstream(data + "/" + f))
        throw std::runtime_error("cannot open '" + data + "/" + f +
                                 "' (DATA_DIR must hold CGAL's demo meshes)");
    for (const auto& n : o.pairs) {
      bool known = false;
      for (const auto& s : pair_specs())
        known = known || s.name == n;
      if (!known)
        throw std::runtime_error("unknown pair '" + n + "' (see --help)");
    }
  } catch (const std::exception& e) {
    std::cerr << "benchmark_cross_parameterization: error: " << e.what() << std::endl;
    return 2;
  }

  if (o.check) // in a child too, so that this process stays small
    run_job(
        [&]() {
          check_baseline(o.pairs.empty() ? std::string("cow-triceratops") : o.pairs.front(), data);
          return Record();
        },
        o);

  struct Row {
    Pair_spec spec;
    Record sizes, ours;
    std::array<Record, 2> base; // mean-value, cotangent weights
  };
  const std::array<SMP::Weight_type, 2> weight_types{{SMP::Mean_value, SMP::Cotangent}};
  const std::array<std::string, 2> base_names{{"Orbifold Tutte MVC", "Orbifold Tutte cot"}};
  std::vector<Row> rows;
  const auto t_all = Clock::now();
  const std::string load_at_start = load_average();
  auto log = [&](const std::string& what) {
    std::cerr << "[" << fixed(seconds_since(t_all), 0) << " s] " << what << std::endl;
  };
  for (const auto& s : pair_specs()) {
    if (!o.pairs.empty() && std::find(o.pairs.begin(), o.pairs.end(), s.name) == o.pairs.end())
      continue;
    if (o.pairs.empty() && o.quick && s.big)
      continue;
    Row row;
    row.spec = s;
    log(s.name + ": sizes");
    row.sizes = run_job([&]() { return run_sizes(s.name, data); }, o);
    for (int w = 0; w < 2 && o.run_baseline; ++w) {
      log(s.name + ": baseline " + base_names[w]);
      row.base[w] = run_job(
          [&]() {
            const Pair_meshes p = make_pair_meshes(s.name, data);
            return baseline_on(p.m1, p.m2, weight_types[w]);
          },
          o);
    }
    if (o.run_ours) {
      log(s.name + ": compute_intersurface_map");
      row.ours = run_job([&]() { return run_ours(s.name, data, o); }, o);
    }
    for (const Record* r : {&row.sizes, &row.base[0], &row.base[1], &row.ours})
      if (r->count("error"))
        std::cerr << "  error: " << r->at("error") << std::endl;
    rows.push_back(row);
  }

  std::cout << "\n## compute_intersurface_map vs. composed Orbifold Tutte baseline\n\n"
            << "- machine: " << machine_description() << "; load average " << load_at_start
            << " at the start, " << load_average() << " at the end; total "
            << fixed(seconds_since(t_all), 0) << " s\n"
            << "- landmarks: ours " << o.landmarks << " extreme vertices"
            << (o.keep_landmarks ? " (kept fixed)" : " (free after the base map)")
            << ", final sweeps " << o.iterations << "; baseline: the first 4 (+x, -x, +y, -y) as "
            << "the cones of CGAL's Parallelogram orbifold (Orbifold_Tutte_parameterizer_3), "
               "mean-value (MVC) or cotangent (cot) weights, composed M1 -> orbifold -> M2\n"
            << "- time: wall seconds (2-core machine shared with other jobs); baseline time = "
               "seams + the two Orbifold Tutte solves (the overlay that measures it is not "
               "counted)\n"
            << "- peak: ru_maxrss of the child process of that run, MB (input: after "
               "reading/generating the pair, before the method)\n"
            << "- meta V / input V: meta vertices / (V1 + V2); the baseline's meta-mesh is the "
               "exact overlay of the two embeddings (pieces fan-triangulated, V = F/2 + 2)\n"
            << "- efficiency: symmetric L2 stretch efficiency (<= 1, 1 for a similarity); "
               "Dirichlet: area-normalized symmetric Dirichlet energy (>= 4); both EXACT, on the "
               "meta-mesh (ours) or on the exact overlay (baseline), same formulas "
               "(internal/Stretch_metric.h)\n"
            << "- flipped: ours, meta triangles not positive in a host face (certificate); "
               "baseline, faces of M1 and M2 with a non-positive orientation in the plane\n"
            << "- bijective: ours, the certificate; baseline, no flip and the overlay covers both "
               "meshes exactly once (area errors < 1e-6)\n\n";
  std::cout << "| pair | V1/V2 | F1/F2 | method | time s (child CPU s) | peak MB (input) | "
               "meta V | meta F | meta V / input V | efficiency | Dirichlet | flipped | "
               "bijective |\n"
            << "|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  for (const Row& row : rows) {
    const double nv = num(row.sizes, "V1") + num(row.sizes, "V2");
    for (int m = 0; m < 3; ++m) {
      if ((m == 0 && !o.run_ours) || (m > 0 && !o.run_baseline))
        continue;
      const Record& r = m == 0 ? row.ours : row.base[m - 1];
      const bool first = m == 0 || (m == 1 && !o.run_ours);
      std::cout << "| " << (first ? row.spec.name : "") << " | "
                << (first ? get(row.sizes, "V1") + "/" + get(row.sizes, "V2") : "") << " | "
                << (first ? get(row.sizes, "F1") + "/" + get(row.sizes, "F2") : "") << " | "
                << (m == 0 ? std::string("ours") : base_names[m - 1]) << " | ";
      if (r.count("error")) {
        std::cout << "error: " << r.at("error") << " | " << cell(num(r, "child_peak_mb"), 0)
                  << " | | | | | | | |\n";
        continue;
      }
      std::cout << cell(num(r, "t_total"), 1) << " (" << cell(num(r, "child_cpu_s"), 1) << ") | "
                << cell(num(r, "child_peak_mb"), 0) << " (" << cell(num(r, "input_mb"), 0) << ") | "
                << get(r, "meta_vertices") << " | " << get(r, "meta_triangles") << " | "
                << cell(num(r, "meta_vertices") / nv, 2) << " | " << ratio(num(r, "efficiency"))
                << " | " << ratio(num(r, "dirichlet")) << " | " << get(r, "flipped") << " | "
                << get(r, "certificate") << " |\n";
    }
  }

  for (const Row& row : rows)
    if (row.sizes.count("reference_efficiency"))
      std::cout << "\nknown answer for " << row.spec.name
                << " (the linear map rotation + diag(2, 1, 0.5), interpolated on the sphere's "
                   "triangles): efficiency "
                << get(row.sizes, "reference_efficiency") << ", Dirichlet "
                << get(row.sizes, "reference_dirichlet") << "\n";

  if (o.run_ours) {
    std::cout << "\n### ours: time per phase (s)\n\n"
              << "| pair | partition | simplification | refinement | final optimization | "
                 "certification | total | automatic landmarks | peak / input-only peak | "
                 "(peak - input) KB per input vertex |\n"
              << "|---|---|---|---|---|---|---|---|---|---|\n";
    for (const Row& row : rows) {
      const Record& r = row.ours;
      std::cout << "| " << row.spec.name << " | " << cell(num(r, "t_partition"), 2) << " | "
                << cell(num(r, "t_simplification"), 2) << " | " << cell(num(r, "t_refinement"), 2)
                << " | " << cell(num(r, "t_final"), 2) << " | "
                << cell(num(r, "t_certification"), 2) << " | " << cell(num(r, "t_total"), 2)
                << " | " << get(r, "automatic_landmarks") << " | "
                << cell(num(r, "child_peak_mb") / num(row.sizes, "child_peak_mb"), 2) << " | "
                << cell(1024 * (num(r, "child_peak_mb") - num(r, "input_mb")) /
                            (num(row.sizes, "V1") + num(row.sizes, "V2")),
                        2)
                << " |\n";
    }
  }

  if (o.run_baseline) {
    std::cout << "\n### baseline: time per phase (s) and overlay checks\n\n"
              << "| pair | weights | seams | Orbifold Tutte solves | total | overlay (metric) | "
                 "peak MB before / with overlay | seam edges M1/M2 | flipped M1/M2 | tiles | "
                 "pieces | uv cover err | area err M1/M2 | cone mismatch |\n"
              << "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
    for (const Row& row : rows)
      for (int w = 0; w < 2; ++w) {
        const Record& r = row.base[w];
        std::cout << "| " << (w == 0 ? row.spec.name : "") << " | " << (w == 0 ? "MVC" : "cot")
                  << " | " << cell(num(r, "t_seam"), 2) << " | " << cell(num(r, "t_solve"), 2)
                  << " | " << cell(num(r, "t_total"), 2) << " | " << cell(num(r, "t_overlay"), 2)
                  << " | " << cell(num(r, "peak_mb"), 0) << " / "
                  << cell(num(r, "peak_overlay_mb"), 0) << " | " << get(r, "seam_edges") << " | "
                  << get(r, "flipped_1") << "/" << get(r, "flipped_2") << " | " << get(r, "tiles")
                  << " | " << get(r, "pieces") << " | " << get(r, "uv_cover_error") << " | "
                  << get(r, "area_error_1") << "/" << get(r, "area_error_2") << " | "
                  << get(r, "cone_mismatch") << " |\n";
      }
  }

  if (o.run_ours && o.run_baseline) {
    std::cout << "\n### ratios: ours / the better baseline (higher efficiency)\n\n"
              << "| pair | better baseline | time | peak memory | efficiency | Dirichlet |\n"
              << "|---|---|---|---|---|---|\n";
    for (const Row& row : rows) {
      const int b = num(row.base[1], "efficiency") > num(row.base[0], "efficiency") ? 1 : 0;
      const Record& base = row.base[b];
      std::cout << "| " << row.spec.name << " | " << base_names[b] << " | "
                << cell(num(row.ours, "t_total") / num(base, "t_total"), 1) << " | "
                << cell(num(row.ours, "child_peak_mb") / num(base, "child_peak_mb"), 2) << " | "
                << ratio(num(row.ours, "efficiency") / num(base, "efficiency")) << " | "
                << ratio(num(row.ours, "dirichlet") / num(base, "dirichlet")) << " |\n";
    }
  }
  std::cout << "\ntotal benchmark time " << fixed(seconds_since(t_all), 0) << " s" << std::endl;
  for (const Row& row : rows)
    for (const Record* r : {&row.sizes, &row.base[0], &row.base[1], &row.ours})
      if (r->count("error"))
        return 1;
  return 0;
}
