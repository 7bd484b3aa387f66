// Copyright (c) 2026 The Advancing_front_meshing project.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s): The Advancing_front_meshing team
//
// Tests of simplify_to_base_mesh() and Progressive_mesh: base meshes of identical connectivity
// equal to the patch table, base vertices at the landmarks, the patch network kept through the
// refinement (every patch a disc bounded by its three paths), the full replay reproducing the
// partition's refined mesh exactly, on generated and real genus-0 pairs; errors; the visitor.
// Usage: test_progressive_mesh <directory of CGAL's demo meshes>

#include <CGAL/Surface_mesh_cross_parameterization/Consistent_partition.h>
#include <CGAL/Surface_mesh_cross_parameterization/Progressive_mesh.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/bbox.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/Euler_operations.h>
#include <CGAL/boost/graph/helpers.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <fstream>
#include <functional>
#include <iostream>
#include <map>
#include <set>
#include <string>
#include <tuple>
#include <vector>

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef K::Point_3 Point;
typedef CGAL::Surface_mesh<Point> Mesh;
typedef Mesh::Vertex_index Vertex;
typedef CGAL::Surface_mesh_cross_parameterization::Consistent_partition<Mesh, K> Partition;
typedef CGAL::Surface_mesh_cross_parameterization::Progressive_mesh<Point> PM;
namespace SMCP = CGAL::Surface_mesh_cross_parameterization;
namespace PMP = CGAL::Polygon_mesh_processing;
static const std::size_t npos = Partition::npos;

#include "smcp_test_support.h"

// -------------------------------------------------------------------------------------------
// meshes with boundaries (as in test_consistent_partition.cpp)
// -------------------------------------------------------------------------------------------

std::size_t boundary_loops(const Mesh& m) {
  std::set<Mesh::Halfedge_index> seen;
  std::size_t b = 0;
  for (auto h : m.halfedges())
    if (m.is_border(h) && !seen.count(h)) {
      ++b;
      auto g = h;
      do {
        seen.insert(g);
        g = m.next(g);
      } while (g != h);
    }
  return b;
}

std::vector<std::pair<Vertex, Vertex>> index_landmarks(const std::vector<int>& ids) {
  std::vector<std::pair<Vertex, Vertex>> lm;
  for (int i : ids)
    lm.emplace_back(Vertex(i), Vertex(i));
  return lm;
}

// -------------------------------------------------------------------------------------------
// the patch network of a current mesh: every patch a disc bounded by its three paths, every
// path a simple chain between its landmarks with its patches on its left and right
// -------------------------------------------------------------------------------------------
typedef std::array<std::size_t, 3> Triple;
Triple canonical(Triple t) {
  while (t[0] > t[1] || t[0] > t[2])
    t = {{t[1], t[2], t[0]}};
  return t;
}

// returns the number of failed checks
int check_network(const Partition& P, std::size_t i, const PM::Refiner& R,
                  const std::string& name) {
  const int before = failures;
  const Mesh& m = R.mesh();
  auto landmark = [&](Vertex v) { return P.landmark(i, Vertex(Mesh::size_type(R.full_index(v)))); };
  const long b = long(boundary_loops(P.mesh(i)));
  CHECK(CGAL::is_valid_polygon_mesh(m) && CGAL::is_triangle_mesh(m) && long(boundary_loops(m)) == b,
        name << ": valid triangle mesh with the boundary loops of mesh(i)");
  CHECK(long(m.number_of_vertices()) - long(m.number_of_edges()) + long(m.number_of_faces()) ==
            2 - b,
        name << ": genus 0");
  const std::size_t T = P.patches().size();
  std::vector<long> fc(T, 0);
  std::vector<std::set<std::size_t>> pv(T), pe(T);
  std::vector<std::vector<Mesh::Halfedge_index>> boundary(T);
  for (auto f : m.faces()) {
    const std::size_t t = R.patch(f);
    CHECK(t < T, name << ": face without patch");
    if (t >= T)
      return failures - before;
    ++fc[t];
    for (auto h : CGAL::halfedges_around_face(m.halfedge(f), m)) {
      pv[t].insert(std::size_t(m.target(h)));
      pe[t].insert(std::size_t(m.edge(h)));
      if (m.is_border(m.opposite(h)) || R.patch(m.face(m.opposite(h))) != t) {
        boundary[t].push_back(h);
        CHECK(R.path(m.edge(h)) != npos, name << ": patch boundary edge not on a path");
      } else
        CHECK(R.path(m.edge(h)) == npos, name << ": path edge inside a patch");
    }
  }
  for (std::size_t t = 0; t < T; ++t) {
    const auto& patch = P.patches()[t];
    CHECK(fc[t] > 0, name << ": patch " << t << " empty");
    CHECK(long(pv[t].size()) - long(pe[t].size()) + fc[t] == 1,
          name << ": patch " << t << " not a disc (chi)");
    std::set<std::size_t> paths_seen;
    std::map<Vertex, Mesh::Halfedge_index> next_of;
    for (auto h : boundary[t]) {
      paths_seen.insert(R.path(m.edge(h)));
      CHECK(next_of.count(m.source(h)) == 0, name << ": patch boundary not simple");
      next_of[m.source(h)] = h;
    }
    CHECK(paths_seen == std::set<std::size_t>(patch.paths.begin(), patch.paths.end()),
          name << ": patch " << t << " not bounded by its three paths");
    // one loop through the corners in counterclockwise order
    std::vector<std::size_t> corners;
    Vertex v = R.vertex(std::size_t(P.landmarks()[patch.corners[0]].vertices[i]));
    std::size_t steps = 0;
    do {
      if (landmark(v) != npos)
        corners.push_back(landmark(v));
      auto it = next_of.find(v);
      if (it == next_of.end())
        break;
      v = m.target(it->second);
    } while (v != R.vertex(std::size_t(P.landmarks()[patch.corners[0]].vertices[i])) &&
             ++steps <= boundary[t].size());
    CHECK(steps + 1 == boundary[t].size(), name << ": patch " << t << " boundary not one loop");
    CHECK(corners == std::vector<std::size_t>(patch.corners.begin(), patch.corners.end()),
          name << ": patch " << t << " corners");
  }
  // paths: walk each chain from source to target
  std::vector<std::size_t> path_edges(P.paths().size(), 0);
  for (auto e : m.edges())
    if (R.path(e) != npos && R.path(e) < path_edges.size())
      ++path_edges[R.path(e)];
  for (std::size_t p = 0; p < P.paths().size(); ++p) {
    const auto& path = P.paths()[p];
    Vertex v = R.vertex(std::size_t(P.landmarks()[path.source].vertices[i]));
    const Vertex end = R.vertex(std::size_t(P.landmarks()[path.target].vertices[i]));
    Vertex prev;
    std::size_t steps = 0;
    bool ok = true;
    while (v != end && ok && steps <= path_edges[p]) {
      Mesh::Halfedge_index next;
      int count = 0;
      for (auto h : CGAL::halfedges_around_source(v, m))
        if (R.path(m.edge(h)) == p && m.target(h) != prev) {
          next = h;
          ++count;
        }
      ok = count == 1 && (steps == 0 || landmark(v) == npos);
      if (!ok)
        break;
      const bool border = m.is_border(m.opposite(next)); // a boundary path: no right patch
      CHECK(R.patch(m.face(next)) == path.patches[0] &&
                (border ? path.patches[1] == npos
                        : R.patch(m.face(m.opposite(next))) == path.patches[1]),
            name << ": path " << p << " left/right patches");
      prev = v;
      v = m.target(next);
      ++steps;
    }
    CHECK(ok && v == end && steps == path_edges[p],
          name << ": path " << p << " not a simple chain from its source to its target");
  }
  return failures - before;
}

// the minimum and 5th percentile of the triangle quality 4 sqrt(3) A / sum l^2
std::pair<double, double> quality(const Mesh& m) {
  std::vector<double> q;
  for (auto f : m.faces()) {
    auto h = m.halfedge(f);
    const Point &a = m.point(m.source(h)), &b = m.point(m.target(h)),
                &c = m.point(m.target(m.next(h)));
    const double s =
        CGAL::squared_distance(a, b) + CGAL::squared_distance(b, c) + CGAL::squared_distance(c, a);
    q.push_back(4 * std::sqrt(3.) * std::sqrt(CGAL::squared_area(a, b, c)) / s);
  }
  std::sort(q.begin(), q.end());
  return {q.front(), q[q.size() / 20]};
}

// -------------------------------------------------------------------------------------------
// one pair
// -------------------------------------------------------------------------------------------
struct Counting_visitor {
  std::size_t calls = 0, last_done = 0, last_total = 0;
  void collapse_done(std::size_t d, std::size_t t) {
    ++calls;
    last_done = d;
    last_total = t;
  }
};

// the network is checked after every `stride`-th split (and at fixed checkpoints)
void check_progressive_mesh(const Partition& P, std::size_t i, const PM& pm,
                            const std::string& name, std::size_t stride) {
  const Mesh& full = P.mesh(i);
  const std::size_t L = P.landmarks().size();
  const Mesh& base = pm.base_mesh();
  // the base mesh: the landmarks at their positions, one face per patch with its corners
  CHECK(base.number_of_vertices() == L && base.number_of_faces() == P.patches().size(),
        name << ": base size");
  CHECK(CGAL::is_valid_polygon_mesh(base) && boundary_loops(base) == boundary_loops(full),
        name << ": base valid, with the boundary loops of mesh(i)");
  // the base boundary edges are the boundary paths
  for (auto e : base.edges()) {
    const auto& path = P.paths()[pm.base_path(e)];
    CHECK(base.is_border(e) == full.is_border(full.edge(path.halfedges[i].front())),
          name << ": base boundary edge <=> boundary path");
  }
  for (std::size_t k = 0; k < L; ++k) {
    const Vertex lv = P.landmarks()[k].vertices[i];
    CHECK(base.point(Vertex(Mesh::size_type(k))) == full.point(lv), name << ": base vertex " << k);
    CHECK(pm.base_full_index(k) == std::size_t(lv), name << ": base full index");
  }
  std::size_t j = 0;
  for (auto f : base.faces()) {
    Triple t;
    int c = 0;
    for (Vertex v : CGAL::vertices_around_face(base.halfedge(f), base))
      t[c++] = std::size_t(v);
    CHECK(t == P.patches()[j].corners, name << ": base face " << j << " = patch corners");
    CHECK(pm.base_patch(f) == j, name << ": base patch");
    ++j;
  }
  for (std::size_t t = 0; t < P.patches().size(); ++t)
    for (int k = 0; k < 3; ++k) {
      const auto& patch = P.patches()[t];
      const auto h = base.halfedge(Vertex(Mesh::size_type(patch.corners[k])),
                                   Vertex(Mesh::size_type(patch.corners[(k + 1) % 3])));
      CHECK(h != Mesh::null_halfedge() && pm.base_path(base.edge(h)) == patch.paths[k],
            name << ": base edge path");
    }
  CHECK(pm.splits().size() == full.number_of_vertices() - L, name << ": one split per vertex");
  CHECK(pm.statistics().collapses == pm.splits().size(), name << ": statistics.collapses");

  // replay: the network after every split (or at checkpoints), then the full mesh exactly
  PM::Refiner R(pm);
  CHECK(check_network(P, i, R, name + " base") == 0, name << ": network of the base mesh");
  const std::size_t n = pm.splits().size();
  std::set<std::size_t> checkpoints = {1, 2, 5, 10, 50, n / 100, n / 8, n / 4, n / 2, 3 * n / 4};
  std::size_t checked = 1;
  int network_failures = 0;
  std::cout << "      quality (min, 5%):";
  while (R.split_next()) {
    const std::size_t k = R.number_of_splits_done();
    const bool check = k % stride == 0 || checkpoints.count(k) || k == n;
    if (check) {
      network_failures += check_network(P, i, R, name + " after " + std::to_string(k) + " splits");
      ++checked;
      if (network_failures > 5)
        break;
    }
    if (k == L || k == n / 100 || k == n / 8 || k == n / 2) {
      const auto q = quality(R.mesh());
      std::cout << " [" << R.mesh().number_of_vertices() << " v: " << q.first << ", " << q.second
                << "]";
    }
  }
  const auto qf = quality(full);
  std::cout << " [full " << full.number_of_vertices() << " v: " << qf.first << ", " << qf.second
            << "]" << std::endl;
  std::cout << "      network checked at " << checked << " levels" << std::endl;
  CHECK(network_failures == 0, name << ": patch network broken during refinement");
  CHECK(R.is_fully_refined(), name << ": all splits applied");
  const Mesh& m = R.mesh();
  CHECK(m.number_of_vertices() == full.number_of_vertices() &&
            m.number_of_faces() == full.number_of_faces(),
        name << ": fully refined size");
  std::size_t moved = 0;
  for (Vertex v : m.vertices())
    moved += m.point(v) != full.point(Vertex(Mesh::size_type(R.full_index(v))));
  CHECK(moved == 0, name << ": " << moved << " vertices not at their full-mesh position");
  std::map<Triple, std::size_t> faces_full, faces_replay;
  for (auto f : full.faces()) {
    Triple t;
    int c = 0;
    for (Vertex v : CGAL::vertices_around_face(full.halfedge(f), full))
      t[c++] = std::size_t(v);
    faces_full[canonical(t)] = P.patch(i, f);
  }
  for (auto f : m.faces()) {
    Triple t;
    int c = 0;
    for (Vertex v : CGAL::vertices_around_face(m.halfedge(f), m))
      t[c++] = R.full_index(v);
    faces_replay[canonical(t)] = R.patch(f);
  }
  CHECK(faces_full == faces_replay, name << ": replay gives the faces and patches of mesh(i)");
  std::size_t bad_paths = 0;
  for (auto e : m.edges()) {
    const auto h = m.halfedge(e);
    const auto hf = full.halfedge(Vertex(Mesh::size_type(R.full_index(m.source(h)))),
                                  Vertex(Mesh::size_type(R.full_index(m.target(h)))));
    bad_paths += hf == Mesh::null_halfedge() || P.path(i, full.edge(hf)) != R.path(e);
  }
  CHECK(bad_paths == 0, name << ": " << bad_paths << " edges with a wrong path after replay");
  // refined_mesh(k)
  std::vector<std::size_t> ids;
  const Mesh half = pm.refined_mesh(n / 2, ids);
  CHECK(half.number_of_vertices() == L + n / 2 && ids.size() == L + n / 2 &&
            ids[L] == pm.splits()[0].vertex,
        name << ": refined_mesh(n/2)");
}

std::array<PM, 2> run_pair(const std::string& name, const Mesh& a, const Mesh& b,
                           const std::vector<std::pair<Vertex, Vertex>>& lm, std::size_t stride) {
  auto t0 = std::chrono::steady_clock::now();
  const Partition P = SMCP::compute_consistent_partition(a, b, lm);
  const double tp = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::cout << "  " << name << ": " << P.landmarks().size() << " landmarks, " << P.patches().size()
            << " patches, partition " << tp << " s" << std::endl;
  std::array<PM, 2> pm;
  for (std::size_t i = 0; i < 2; ++i) {
    Counting_visitor visitor;
    pm[i] = SMCP::simplify_to_base_mesh(P, i, SMCP::parameters::visitor(std::ref(visitor)));
    const auto& s = pm[i].statistics();
    std::cout << "    mesh " << i << ": " << P.mesh(i).number_of_vertices() << " vertices, "
              << s.collapses << " collapses, relaxed " << s.relaxed_collapses << " (levels "
              << s.collapses_per_level[0] << "/" << s.collapses_per_level[1] << "/"
              << s.collapses_per_level[2] << "/" << s.collapses_per_level[3]
              << "; strict test failed: shortcut " << s.relaxed_because[0] << ", normal "
              << s.relaxed_because[1] << ", quality " << s.relaxed_because[2] << ", fold "
              << s.relaxed_because[3] << ", degenerate " << s.relaxed_because[4] << "), "
              << s.queue_rebuilds << " queue rebuilds, " << s.time << " s" << std::endl;
    CHECK(s.relaxed_collapses ==
                  s.collapses_per_level[1] + s.collapses_per_level[2] + s.collapses_per_level[3] &&
              s.relaxed_collapses == s.relaxed_because[0] + s.relaxed_because[1] +
                                         s.relaxed_because[2] + s.relaxed_because[3] +
                                         s.relaxed_because[4],
          name << ": relaxed collapse counts");
    std::size_t relaxed_splits = 0;
    for (const auto& sp : pm[i].splits())
      relaxed_splits += sp.relaxation_level != 0;
    CHECK(relaxed_splits == s.relaxed_collapses, name << ": relaxation levels of the splits");
    CHECK(visitor.calls == s.collapses && visitor.last_done == s.collapses &&
              visitor.last_total == s.collapses,
          name << ": visitor");
    t0 = std::chrono::steady_clock::now();
    check_progressive_mesh(P, i, pm[i], name + " mesh " + std::to_string(i), stride);
    std::cout << "      checks "
              << std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count()
              << " s" << std::endl;
  }
  CHECK(SMCP::have_identical_base_connectivity(pm[0], pm[1]),
        name << ": base meshes of identical connectivity");
  return pm;
}

bool same_splits(const PM& a, const PM& b) {
  if (a.splits().size() != b.splits().size())
    return false;
  for (std::size_t k = 0; k < a.splits().size(); ++k) {
    const auto &x = a.splits()[k], &y = b.splits()[k];
    if (x.vertex != y.vertex || x.target != y.target || x.left != y.left || x.right != y.right)
      return false;
  }
  return true;
}

int main(int argc, char** argv) {
  const std::string data = argc > 1 ? argv[1] : "data/meshes";
  std::cout.precision(4);
  const auto start = std::chrono::steady_clock::now();

  std::cout << "(a) icosphere(2) with the 12 icosahedron vertices as landmarks" << std::endl;
  {
    const Mesh ico2 = icosphere(2);
    std::vector<int> ids;
    for (int k = 0; k < 12; ++k)
      ids.push_back(k);
    run_pair("icosphere(2) vs icosphere(2), 12 landmarks", ico2, scaled(ico2, 1.5, 1., 0.7),
             index_landmarks(ids), 1);
  }

  std::cout << "(b) icosphere(3) vs rotated noisy icosphere(3), 22 landmarks" << std::endl;
  {
    const Mesh ico3 = icosphere(3);
    std::vector<int> ids;
    for (int k = 0; k < 12; ++k)
      ids.push_back(k);
    for (int k = 12; k < 42; k += 3)
      ids.push_back(k);
    run_pair("icosphere(3) vs noisy icosphere(3), 22 landmarks", ico3,
             rotated_noisy(ico3, 0.05, 42), index_landmarks(ids), 1);
  }

  std::cout << "(c) sphere vs ellipsoid" << std::endl;
  {
    const Mesh sphere = icosphere(3);
    const Mesh ellipsoid = scaled(icosphere(4), 2., 1., 0.5);
    const auto pm = run_pair("sphere(642 v) vs ellipsoid(2562 v), 6 landmarks", sphere, ellipsoid,
                             extreme_landmarks(sphere, ellipsoid, 6), 1);
    run_pair("sphere vs ellipsoid, 14 landmarks", sphere, ellipsoid,
             extreme_landmarks(sphere, ellipsoid, 14), 3);
    // deterministic, and invariant under scaling (by 4: exact in floating point, so the
    // partition is the same and so must be every cost comparison)
    const Partition P = SMCP::compute_consistent_partition(sphere, ellipsoid,
                                                           extreme_landmarks(sphere, ellipsoid, 6));
    const PM again = SMCP::simplify_to_base_mesh(P, 1);
    CHECK(same_splits(again, pm[1]), "two runs give the same progressive mesh");
    const Partition Q =
        SMCP::compute_consistent_partition(scaled(sphere, 4, 4, 4), scaled(ellipsoid, 4, 4, 4),
                                           extreme_landmarks(sphere, ellipsoid, 6));
    CHECK(same_splits(SMCP::simplify_to_base_mesh(Q, 0), pm[0]) &&
              same_splits(SMCP::simplify_to_base_mesh(Q, 1), pm[1]),
          "scaling the meshes by 4 gives the same collapse sequence");
  }

  std::cout << "errors" << std::endl;
  {
    const Mesh sphere = icosphere(2);
    const Partition P =
        SMCP::compute_consistent_partition(sphere, sphere, index_landmarks({0, 3, 5}),
                                           SMCP::parameters::minimum_number_of_landmarks(3));
    expect_error("3 landmarks", SMCP::Error_code::INVALID_LANDMARKS,
                 [&] { SMCP::simplify_to_base_mesh(P, 0); });
    const Partition Q =
        SMCP::compute_consistent_partition(sphere, sphere, index_landmarks({0, 3, 5, 7}));
    expect_error("mesh index 2", SMCP::Error_code::INVALID_PARAMETER,
                 [&] { SMCP::simplify_to_base_mesh(Q, 2); });
    // the engine itself on a labelling that cannot be simplified: a "path" that is a closed
    // loop around one face, away from the landmarks (its three vertices can never be removed)
    {
      SMCP::internal::Simplification_input_labels labels;
      labels.landmark_of_vertex.assign(sphere.number_of_vertices(), npos);
      for (std::size_t k = 0; k < 4; ++k)
        labels.landmark_of_vertex[k] = k;
      labels.path_of_edge.assign(sphere.number_of_edges(), npos);
      labels.patch_of_face.assign(sphere.number_of_faces(), 0);
      labels.path_ends.push_back({{0, 1}});
      for (auto f : sphere.faces()) {
        bool away = true;
        for (Vertex v : CGAL::vertices_around_face(sphere.halfedge(f), sphere))
          away = away && std::size_t(v) >= 12;
        if (!away)
          continue;
        for (auto h : CGAL::halfedges_around_face(sphere.halfedge(f), sphere))
          labels.path_of_edge[std::size_t(sphere.edge(h))] = 0;
        break;
      }
      SMCP::internal::Constrained_simplifier<K> engine(
          sphere, labels, SMCP::internal::Simplification_parameters(), 0, {});
      expect_error("a path that is a closed loop", SMCP::Error_code::PARTITION_FAILED,
                   [&] { engine.run(); });
      CHECK(engine.counts().collapses + 4 + 3 == sphere.number_of_vertices(),
            "everything else removed before getting stuck");
    }
    // CGAL's visitor tag, and simplify_to_base_meshes()
    Counting_visitor v;
    auto both = SMCP::simplify_to_base_meshes(Q, CGAL::parameters::visitor(std::ref(v)));
    CHECK(v.calls == both[0].statistics().collapses + both[1].statistics().collapses,
          "CGAL's visitor tag");
    CHECK(SMCP::have_identical_base_connectivity(both[0], both[1]), "simplify_to_base_meshes");
  }

  std::cout << "(e) boundaries" << std::endl;
  {
    const std::vector<std::array<double, 3>> holes = {{{1, 0, 0}}, {{0, 1, 0}}, {{0, 0, 1}}};
    const std::vector<std::array<double, 3>> away = {{{-1, 0, 0}},  {{0, -1, 0}},  {{0, 0, -1}},
                                                     {{1, -1, -1}}, {{-1, 1, -1}}, {{-1, -1, 1}}};
    const std::array<double, 3> sell{{2., 1., 0.5}};
    const Mesh sphere = icosphere(3), fine = icosphere(4);
    for (std::size_t nh = 1; nh <= 3; ++nh) {
      const std::vector<std::array<double, 3>> hs(holes.begin(), holes.begin() + nh);
      const Mesh a = with_holes(sphere, hs, 30.);
      const Mesh b = scaled(with_holes(fine, hs, 30.), sell[0], sell[1], sell[2]);
      const std::string base = "icosphere(3) with " + std::to_string(nh) +
                               " holes vs ellipsoid(icosphere(4)) with the same holes";
      run_pair(base + ", 6 interior landmarks", a, b, direction_landmarks(a, b, away, sell),
               nh == 1 ? 4 : 10);
      if (nh == 1) // the disc-like base: one triangle per patch of 3 automatic landmarks
        run_pair(base + ", no landmark", a, b, {}, 10);
    }
    for (const std::string file : {"mesh_with_border.off", "holes.off"}) {
      Mesh a;
      if (!read_off(data + "/" + file, a)) {
        CHECK(false, "cannot read " << file << " in " << data);
        continue;
      }
      std::set<Vertex> border;
      for (Vertex v : a.vertices())
        if (a.is_border(v))
          border.insert(v);
      std::vector<std::pair<Vertex, Vertex>> lm;
      for (int k = 0; k < 6; ++k) {
        std::array<double, 3> d{{0., 0., 0.}};
        d[k / 2] = k % 2 ? -1. : 1.;
        const Vertex v = extreme_vertex(a, d, border);
        border.insert(v);
        lm.emplace_back(v, v);
      }
      run_pair(file + " vs bent copy, 6 interior landmarks", a, bent(a), lm,
               file == "holes.off" ? 50 : 1);
    }
    // the pair with one boundary each, 6 interior landmarks at the extremities
    Mesh a, b;
    if (!read_off(data + "/lion-head.off", a) || !read_off(data + "/mannequin-devil.off", b)) {
      CHECK(false, "cannot read lion-head.off or mannequin-devil.off in " << data);
    } else {
      const std::vector<std::pair<Vertex, Vertex>> lm = interior_extreme_landmarks(a, b, 6);
      run_pair("lion-head.off vs mannequin-devil.off, 6 interior landmarks", a, b, lm, 2000);
    }
  }

  std::cout << "(d) CGAL demo meshes" << std::endl;
  // (mesh pair, number of landmarks, network check stride)
  const std::vector<std::tuple<std::array<std::string, 2>, std::size_t, std::size_t>> pairs = {
      {{{"cow.off", "triceratops.off"}}, 6, 1},
      {{{"cow.off", "triceratops.off"}}, 14, 10},
      {{{"bear.off", "bear_bis.off"}}, 10, 50}};
  for (const auto& [files, n, stride] : pairs) {
    Mesh a, b;
    if (!read_off(data + "/" + files[0], a) || !read_off(data + "/" + files[1], b)) {
      CHECK(false, "cannot read " << files[0] << " or " << files[1] << " in " << data);
      continue;
    }
    run_pair(files[0] + " vs " + files[1] + ", " + std::to_string(n) + " landmarks", a, b,
             extreme_landmarks(a, b, n), stride);
  }

  std::cout << "total "
            << std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count()
            << " s" << std::endl;
  if (failures) {
    std::cerr << failures << " check(s) failed" << std::endl;
    return EXIT_FAILURE;
  }
  std::cout << "all checks passed" << std::endl;
  return EXIT_SUCCESS;
}
