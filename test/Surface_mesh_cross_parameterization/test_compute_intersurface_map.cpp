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
#include <queue>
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

// ---------------------------------------------------------------- kept path constraints
typedef std::vector<std::pair<std::vector<Vertex>, std::vector<Vertex>>> Path_constraints;

// the shortest edge path (Dijkstra on edge lengths) from a to b avoiding the vertices `avoid`
std::vector<Vertex> shortest_vertex_path(const Mesh& m, Vertex a, Vertex b,
                                         const std::set<Vertex>& avoid) {
  std::vector<double> d(m.number_of_vertices(), 1e300);
  std::vector<Vertex> parent(m.number_of_vertices(), Vertex());
  typedef std::pair<double, Vertex> Item;
  std::priority_queue<Item, std::vector<Item>, std::greater<Item>> q;
  d[std::size_t(a)] = 0;
  q.push({0., a});
  while (!q.empty()) {
    const Item it = q.top();
    q.pop();
    if (it.first > d[std::size_t(it.second)])
      continue;
    if (it.second == b)
      break;
    for (Vertex w : CGAL::vertices_around_target(m.halfedge(it.second), m)) {
      if (avoid.count(w) && w != b)
        continue;
      const double nd = it.first + std::sqrt(CGAL::squared_distance(m.point(it.second), m.point(w)));
      if (nd < d[std::size_t(w)]) {
        d[std::size_t(w)] = nd;
        parent[std::size_t(w)] = it.second;
        q.push({nd, w});
      }
    }
  }
  std::vector<Vertex> path{b};
  while (path.back() != a)
    path.push_back(parent[std::size_t(path.back())]);
  std::reverse(path.begin(), path.end());
  return path;
}

double distance_to_polyline(const Mesh& m, const std::vector<Vertex>& poly, const Point& p) {
  double best = 1e300;
  for (std::size_t j = 0; j + 1 < poly.size(); ++j)
    best = std::min(best, std::sqrt(CGAL::squared_distance(
                              K::Segment_3(m.point(poly[j]), m.point(poly[j + 1])), p)));
  return best;
}

double bbox_diagonal(const Mesh& m) {
  const CGAL::Bbox_3 b = PMP::bbox(m);
  return std::sqrt(CGAL::squared_distance(Point(b.xmin(), b.ymin(), b.zmin()),
                                          Point(b.xmax(), b.ymax(), b.zmax())));
}

// How far the map sends each constraint's path off its partner: the largest distance (relative to
// the bounding-box diagonal of the target) of image() (preimage()) of points along the path of m1
// (m2) to the path of m2 (m1); and the number of meta edges that lie on a path on one embedding
// but not on the other (the meta-edge chains of a kept path are the same on both).
template <class Map>
std::pair<double, std::size_t> path_drift(const Map& map, const Mesh& m1, const Mesh& m2,
                                          const Path_constraints& cs) {
  double worst = 0;
  for (int s = 0; s < 2; ++s) {
    const Mesh &a = s == 0 ? m1 : m2, &b = s == 0 ? m2 : m1;
    const double diag = bbox_diagonal(b);
    for (const auto& c : cs) {
      const std::vector<Vertex>& pa = s == 0 ? c.first : c.second;
      const std::vector<Vertex>& pb = s == 0 ? c.second : c.first;
      for (std::size_t j = 0; j + 1 < pa.size(); ++j) {
        const auto h = a.halfedge(pa[j], pa[j + 1]);
        const Face f = a.face(h) != Mesh::null_face() ? a.face(h) : a.face(a.opposite(h));
        // (exact coordinates on the edge: locate_in_face() of a point of a needle's edge may be
        // 1e-5 off it)
        const Vertex c[3] = {a.source(a.halfedge(f)), a.target(a.halfedge(f)),
                             a.target(a.next(a.halfedge(f)))};
        for (int q = 0; q <= 8; ++q) {
          const double t = q / 8.;
          Location l(f, {{0., 0., 0.}});
          for (int i = 0; i < 3; ++i)
            l.second[i] = c[i] == pa[j] ? 1 - t : c[i] == pa[j + 1] ? t : 0.;
          const Location im = s == 0 ? map.image(l) : map.preimage(l);
          worst = std::max(worst, distance_to_polyline(b, pb, PMP::construct_point(im, b)) / diag);
        }
      }
    }
  }
  Mesh on1, on2;
  map.export_meta_mesh(on1, on2);
  const double d1 = bbox_diagonal(m1), d2 = bbox_diagonal(m2);
  std::size_t mismatched = 0;
  for (auto e : on1.edges()) {
    const Vertex u = on1.vertex(e, 0), w = on1.vertex(e, 1);
    auto on_path = [&](const Mesh& emb, const Mesh& m, double diag, bool first) {
      for (const auto& c : cs) {
        const std::vector<Vertex>& poly = first ? c.first : c.second;
        const Point pu = emb.point(u), pw = emb.point(w), mid = CGAL::midpoint(pu, pw);
        if (distance_to_polyline(m, poly, pu) <= 1e-9 * diag &&
            distance_to_polyline(m, poly, pw) <= 1e-9 * diag &&
            distance_to_polyline(m, poly, mid) <= 1e-9 * diag)
          return true;
      }
      return false;
    };
    mismatched += on_path(on1, m1, d1, true) != on_path(on2, m2, d2, false);
  }
  return {worst, mismatched};
}

// the path p with every other edge (x, y) replaced by x, z, y (z the third corner of the face
// left of x -> y, when z is unused): the detours make vertices whose one side of the path is a
// single face (the two path neighbours joined by an edge)
std::vector<Vertex> zigzag_path(const Mesh& m, const std::vector<Vertex>& p, std::set<Vertex>& used) {
  std::vector<Vertex> out{p[0]};
  for (std::size_t i = 0; i + 1 < p.size(); ++i) {
    if (i % 2 == 0) {
      const Vertex z = m.target(m.next(m.halfedge(p[i], p[i + 1])));
      if (!used.count(z) && std::find(p.begin(), p.end(), z) == p.end() && !m.is_border(z)) {
        out.push_back(z);
        used.insert(z);
      }
    }
    out.push_back(p[i + 1]);
  }
  return out;
}

// Path constraints between the landmark pairs `ends` (shortest edge paths on each mesh,
// disjoint; with `zigzag`, made zigzags by zigzag_path()), each run of `runs` = {keep_path_constraints, keep_landmarks}: kept, the map sends
// each path onto its partner exactly, the ends of the pieces (all landmarks when they are kept
// too) map exactly, and the vertices inside the paths are optimized (moved along the path: at
// least `min_moved` of them, on both meshes together); dropped (the default), they drift
void test_kept_path_constraints(const std::string& pair, const Mesh& a, const Mesh& b,
                                const std::vector<std::pair<Vertex, Vertex>>& lm,
                                const std::vector<std::array<int, 2>>& ends,
                                const std::vector<std::array<bool, 2>>& runs,
                                double min_moved, bool zigzag = false) {
  std::set<Vertex> used_a, used_b;
  for (const auto& l : lm) {
    used_a.insert(l.first);
    used_b.insert(l.second);
  }
  Path_constraints cs;
  std::size_t inner = 0, one_face = 0; // vertices inside the paths (with a one-face side)
  for (const auto& e : ends) {
    std::vector<Vertex> pa = shortest_vertex_path(a, lm[e[0]].first, lm[e[1]].first, used_a);
    std::vector<Vertex> pb = shortest_vertex_path(b, lm[e[0]].second, lm[e[1]].second, used_b);
    if (zigzag) {
      pa = zigzag_path(a, pa, used_a);
      pb = zigzag_path(b, pb, used_b);
    }
    for (std::size_t i = 1; i + 1 < pa.size(); ++i)
      one_face += a.halfedge(pa[i - 1], pa[i + 1]) != Mesh::null_halfedge();
    for (std::size_t i = 1; i + 1 < pb.size(); ++i)
      one_face += b.halfedge(pb[i - 1], pb[i + 1]) != Mesh::null_halfedge();
    used_a.insert(pa.begin(), pa.end());
    used_b.insert(pb.begin(), pb.end());
    for (Vertex v : pa) // (the next path avoids this one and its neighbours)
      for (Vertex w : CGAL::vertices_around_target(a.halfedge(v), a))
        used_a.insert(w);
    for (Vertex v : pb)
      for (Vertex w : CGAL::vertices_around_target(b.halfedge(v), b))
        used_b.insert(w);
    inner += pa.size() - 2 + pb.size() - 2;
    cs.emplace_back(pa, pb);
  }
  double efficiency[2] = {-1, -1}, seconds[2] = {0, 0};
  for (const auto& run : runs) {
    const bool keep = run[0], keep_lm = run[1];
    const std::string name = pair + ", " + std::to_string(cs.size()) + " path constraints " +
                             (keep ? "kept" : "dropped") + (keep_lm ? ", landmarks kept" : "");
    try {
      const auto map = SMCP::compute_intersurface_map(
          a, b, lm,
          SMCP::parameters::keep_landmarks(
              keep_lm, SMCP::parameters::keep_path_constraints(
                           keep, SMCP::parameters::path_constraints(cs))));
      const auto& st = map.statistics();
      const auto& os = map.refined_map().optimizer_statistics();
      const auto d = path_drift(map, a, b, cs);
      if (!keep_lm) {
        efficiency[keep] = st.stretch_efficiency;
        seconds[keep] = st.time_total;
      }
      std::cout << "  " << name << ": landmarks=" << map.landmarks().size()
                << " efficiency=" << st.stretch_efficiency << " dirichlet=" << st.dirichlet_energy
                << " time=" << st.time_total << " s, path drift " << d.first
                << " of the diagonal, meta edges on one path only: " << d.second
                << ", path vertices moved " << os.on_path_moved << " of " << inner
                << " (moves accepted " << os.on_path_accepted << " of " << os.on_path_attempted
                << "; " << one_face << " with a one-face side, their moves accepted "
                << os.on_path_split_accepted << " of " << os.on_path_split_attempted << ")"
                << std::endl;
      CHECK(map.certify().is_valid(), name << ": certificate");
      // the share of the largest term of sum L2^2 (one meta triangle): a sliver left by a split
      // at a kept path dominates it
      double l2_sum = 0, l2_max = 0;
      {
        const auto& mm = map.refined_map().meta_mesh();
        for (std::size_t t = 0; t < mm.triangle_capacity(); ++t)
          if (mm.triangle(int(t)).alive) {
            const double l2 = mm.l2_squared(int(t));
            l2_sum += l2;
            l2_max = std::max(l2_max, l2);
          }
      }
      std::cout << "    largest meta triangle: " << l2_max / l2_sum
                << " of sum L2^2; charts with a flat piece of the other mesh: "
                << os.flat_piece_accepted << " moves accepted of " << os.flat_piece_attempted
                << std::endl;
      if (zigzag)
        // (measured cactus vs hand: kept 0.027, dropped 0.0017; 0.52 when the splits at the
        // paths took their first valid placement and the charts with a flat piece were refused)
        CHECK(l2_max <= 0.1 * l2_sum,
              name << ": one meta triangle holds " << l2_max / l2_sum << " of sum L2^2");
      if (keep) {
        CHECK(d.first <= 1e-9, name << ": the paths map onto each other (drift " << d.first << ")");
        CHECK(d.second == 0, name << ": " << d.second << " meta edges on one path only");
        // the ends of the pieces stay fixed (all landmarks when they are kept too)
        double lw = 0;
        for (const auto& pr : map.landmarks()) {
          bool end = keep_lm;
          for (const auto& c : cs)
            end = end || pr.first == c.first.front() || pr.first == c.first.back();
          if (end)
            lw = std::max(lw, dist(PMP::construct_point(
                                       map.image(PMP::locate_vertex<double>(pr.first, a)), b),
                                   b.point(pr.second)));
        }
        CHECK(lw <= 1e-9 * bbox_diagonal(b),
              name << ": " << (keep_lm ? "landmarks" : "path ends") << " fixed (worst " << lw << ")");
        // the vertices inside the paths are optimized along them, not frozen where the splits
        // put them (this fails if the moves on a path are all rejected)
        CHECK(double(os.on_path_moved) >= min_moved * double(inner),
              name << ": only " << os.on_path_moved << " of " << inner
                   << " path vertices moved (at least " << min_moved << " required)");
        // vertices with a one-face side move too (their side is laid out as two virtual
        // triangles; laid out as one face it is flat and every move was rejected)
        CHECK(2 * os.on_path_split_accepted >= one_face,
              name << ": only " << os.on_path_split_accepted << " moves of the " << one_face
                   << " path vertices with a one-face side accepted");
        // faces of one mesh with their three corners on a kept path (a zigzag's teeth) lie
        // along the other mesh's path, flat in the charts of the vertices there: these charts
        // keep the points of the face's third edge (Local_chart::pin_flat_pieces()) and move
        if (zigzag)
          CHECK(os.flat_piece_accepted > 0,
                name << ": no move accepted of the " << os.flat_piece_attempted
                     << " charts with a flat piece");
      } else
        CHECK(d.first > 1e-6, name << ": the paths drift (" << d.first << "), the test cannot fail");
    } catch (const std::exception& e) {
      CHECK(false, name << ": threw: " << e.what());
    }
  }
  if (efficiency[0] >= 0 && efficiency[1] >= 0) {
    std::cout << "  keeping the paths: efficiency " << efficiency[0] << " -> " << efficiency[1]
              << ", time " << seconds[0] << " -> " << seconds[1] << " s" << std::endl;
    // zigzag paths (measured cactus vs hand: kept 0.135, dropped 0.341; kept 0.0021 when the
    // splits at the paths took their first valid placement and the charts with a flat piece
    // were refused, 3.8e-5 when the vertices with a one-face side could not move either)
    if (zigzag)
      CHECK(efficiency[1] >= 0.2 * efficiency[0],
            pair << ": zigzag paths kept: efficiency " << efficiency[1] << " against "
                 << efficiency[0] << " dropped");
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
    // kept paths together with kept landmarks (measured: 28 of the 32 vertices inside the paths
    // moved; at least half are required)
    test_kept_path_constraints("icosphere(3) vs ellipsoid icosphere(2), 6 landmarks", ico, ell,
                               extreme_landmarks(ico, ell, 6), {{{0, 2}}, {{1, 3}}},
                               {{{true, true}}}, 0.5);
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
      // 6 landmarks, path constraints between landmarks 0-2 and 1-3: kept, then dropped (kept:
      // 78 of the 103 vertices inside the paths moved; at least half are required)
      test_kept_path_constraints("cactus vs hand", a, b, extreme_landmarks(a, b, 6),
                                 {{{0, 2}}, {{1, 3}}}, {{{true, false}}, {{false, false}}},
                                 0.5);
      // the same with zigzag paths: 69 of the 157 vertices inside them have a one-face side
      test_kept_path_constraints("cactus vs hand, zigzag paths", a, b,
                                 extreme_landmarks(a, b, 6), {{{0, 2}}, {{1, 3}}},
                                 {{{true, false}}, {{false, false}}}, 0.5, true);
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
