// Copyright (c) 2026 The Advancing_front_meshing project.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s): The Advancing_front_meshing team
//
// Tests of compute_consistent_partition(): the partition certificate on generated and real
// genus-0 pairs (positive genus: test_genus), the exact predicates on near-degenerate inputs,
// the errors, the parameters.
// Usage: test_consistent_partition <directory of CGAL's demo meshes>

#include <CGAL/surface_mesh_cross_parameterization.h>

#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/bbox.h>
#include <CGAL/Polygon_mesh_processing/locate.h>
#include <CGAL/Polygon_mesh_processing/measure.h>
#include <CGAL/Simple_cartesian.h>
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
#include <vector>

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef K::Point_3 Point;
typedef CGAL::Surface_mesh<Point> Mesh;
typedef Mesh::Vertex_index Vertex;
typedef CGAL::Surface_mesh_cross_parameterization::Consistent_partition<Mesh, K> Partition;
namespace SMCP = CGAL::Surface_mesh_cross_parameterization;
namespace PMP = CGAL::Polygon_mesh_processing;

#include "smcp_test_support.h"

Mesh torus(int n, int k) {
  Mesh m;
  std::vector<Vertex> v;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < k; ++j) {
      const double u = 2 * CGAL_PI * i / n, w = 2 * CGAL_PI * j / k;
      v.push_back(m.add_vertex(
          Point((2 + std::cos(w)) * std::cos(u), (2 + std::cos(w)) * std::sin(u), std::sin(w))));
    }
  auto id = [&](int i, int j) { return v[(i % n) * k + (j % k)]; };
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < k; ++j) {
      m.add_face(id(i, j), id(i + 1, j), id(i + 1, j + 1));
      m.add_face(id(i, j), id(i + 1, j + 1), id(i, j + 1));
    }
  return m;
}

// -------------------------------------------------------------------------------------------
// the certificate of a partition
// -------------------------------------------------------------------------------------------
double area_of(const Mesh& m) { return PMP::area(m); }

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

void certify(const Partition& P, const Mesh& in1, const Mesh& in2, const std::string& name) {
  const Mesh* in[2] = {&in1, &in2};
  const std::size_t L = P.landmarks().size();
  // with b boundary loops carrying B landmarks (and B boundary paths): the closed-up meshes
  // have L + b landmarks, 3(L+b)-6 paths and 2(L+b)-4 patches, B spokes and B hole patches
  // are removed: 3L-6+3b-B paths, 2L-4+2b-B patches, V - E + F = 2 - b
  const std::size_t b = boundary_loops(in1);
  std::size_t B = 0;
  for (const auto& l : P.landmarks())
    B += P.mesh(0).is_border(l.vertices[0]);
  CHECK(P.statistics().boundary_loops == b, name << ": statistics.boundary_loops");
  CHECK(P.paths().size() + B == 3 * L + 3 * b - 6, name << ": 3L-6+3b-B paths");
  CHECK(P.patches().size() + B == 2 * L + 2 * b - 4, name << ": 2L-4+2b-B patches (Euler)");
  CHECK(long(L) - long(P.paths().size()) + long(P.patches().size()) == 2 - long(b),
        name << ": patch layout V - E + F = 2 - b");
  CHECK(P.statistics().paths == P.paths().size(), name << ": statistics.paths");
  K::Orientation_2 orientation;
  for (std::size_t i = 0; i < 2; ++i) {
    const Mesh& m = P.mesh(i);
    const Mesh& im = *in[i];
    const std::string mi = name + " mesh " + std::to_string(i);
    // valid, triangle, genus 0, b boundary loops
    CHECK(CGAL::is_valid_polygon_mesh(m), mi << " valid");
    CHECK(CGAL::is_triangle_mesh(m), mi << " triangle mesh");
    CHECK(boundary_loops(m) == b, mi << " boundary loops");
    CHECK(long(m.number_of_vertices()) - long(m.number_of_edges()) + long(m.number_of_faces()) ==
              2 - long(b),
          mi << " genus 0");
    // same geometry: vertices where their input locations say, input vertices unchanged,
    // every refined face positively oriented inside its input face, same total area
    const CGAL::Bbox_3 bb = PMP::bbox(im);
    const double diag =
        std::sqrt(CGAL::square(bb.xmax() - bb.xmin()) + CGAL::square(bb.ymax() - bb.ymin()) +
                  CGAL::square(bb.zmax() - bb.zmin()));
    std::size_t steiner = 0, on_edges = 0, bad_location = 0;
    for (Vertex v : m.vertices()) {
      const auto loc = P.input_location(i, v);
      const Point q = PMP::construct_point(loc, im);
      if (std::sqrt(CGAL::squared_distance(q, m.point(v))) > 1e-12 * diag)
        ++bad_location;
      const double s = loc.second[0] + loc.second[1] + loc.second[2];
      if (std::abs(s - 1) > 1e-12 || loc.second[0] < 0 || loc.second[1] < 0 || loc.second[2] < 0)
        ++bad_location;
      if (P.is_steiner_vertex(i, v)) {
        ++steiner;
        on_edges += (loc.second[0] == 0 || loc.second[1] == 0 || loc.second[2] == 0);
      } else {
        CHECK(im.point(P.input_vertex(i, v)) == m.point(v), mi << " input vertex moved");
      }
    }
    CHECK(bad_location == 0, mi << ": " << bad_location << " vertices off their input location");
    CHECK(steiner == P.statistics().steiner_vertices[i], mi << " Steiner count");
    CHECK(m.number_of_vertices() == im.number_of_vertices() + steiner, mi << " vertex count");
    std::size_t flipped = 0;
    for (auto f : m.faces()) {
      const auto F = P.input_face(i, f);
      std::array<K::Point_2, 3> t;
      int k = 0;
      for (Vertex v : CGAL::vertices_around_face(m.halfedge(f), m)) {
        auto loc = P.input_location(i, v);
        if (loc.first != F)
          loc = PMP::locate_in_adjacent_face(loc, F, im);
        t[k++] = K::Point_2(loc.second[1], loc.second[2]);
      }
      if (orientation(t[0], t[1], t[2]) != CGAL::POSITIVE)
        ++flipped;
    }
    CHECK(flipped == 0, mi << ": " << flipped << " refined faces not positive in their input face");
    CHECK(std::abs(area_of(m) - area_of(im)) <= 1e-9 * area_of(im), mi << " area");
    std::cout << "    " << mi << ": " << m.number_of_vertices() << " vertices (" << steiner
              << " Steiner, " << on_edges << " on input edges), " << m.number_of_faces() << " faces"
              << std::endl;

    // landmarks
    for (std::size_t l = 0; l < L; ++l)
      CHECK(P.landmark(i, P.landmarks()[l].vertices[i]) == l, mi << " landmark map");
    // paths: chains from source to target, simple, pairwise disjoint except at landmarks
    std::vector<int> vertex_use(m.number_of_vertices(), 0);
    std::vector<int> edge_use(m.number_of_edges(), 0);
    for (std::size_t p = 0; p < P.paths().size(); ++p) {
      const auto& path = P.paths()[p];
      const auto& hs = path.halfedges[i];
      CHECK(!hs.empty(), mi << " empty path");
      if (hs.empty())
        continue;
      CHECK(m.source(hs.front()) == P.landmarks()[path.source].vertices[i], mi << " path start");
      CHECK(m.target(hs.back()) == P.landmarks()[path.target].vertices[i], mi << " path end");
      for (std::size_t j = 0; j < hs.size(); ++j) {
        if (j + 1 < hs.size()) {
          CHECK(m.target(hs[j]) == m.source(hs[j + 1]), mi << " path chain");
          const Vertex v = m.target(hs[j]);
          CHECK(P.landmark(i, v) == Partition::npos, mi << " path through a landmark");
          ++vertex_use[std::size_t(v)];
        }
        ++edge_use[std::size_t(m.edge(hs[j]))];
        CHECK(P.path(i, m.edge(hs[j])) == p, mi << " path map");
      }
    }
    int reused = 0;
    for (int u : vertex_use)
      reused += u > 1;
    for (int u : edge_use)
      reused += u > 1;
    CHECK(reused == 0, mi << ": paths not simple or not disjoint (" << reused << ")");
    std::size_t path_edges = 0;
    for (auto e : m.edges())
      path_edges += P.path(i, e) != Partition::npos;
    std::size_t chain_edges = 0;
    for (const auto& path : P.paths())
      chain_edges += path.halfedges[i].size();
    CHECK(path_edges == chain_edges, mi << " path edges are exactly the chains");

    // boundaries: a boundary path runs along boundary edges only, with the mesh on its left
    // (on both meshes: same paths); an interior path touches a boundary only at its two ends;
    // every boundary edge is on a boundary path (each loop is covered)
    std::size_t boundary_paths = 0, touching = 0;
    for (std::size_t p = 0; p < P.paths().size(); ++p) {
      const auto& hs = P.paths()[p].halfedges[i];
      const bool along = m.is_border(m.opposite(hs.front()));
      boundary_paths += along;
      CHECK(along == P.mesh(0).is_border(P.mesh(0).opposite(P.paths()[p].halfedges[0].front())),
            mi << " path " << p << " is a boundary path on one mesh only");
      for (std::size_t j = 0; j < hs.size(); ++j) {
        if (along) {
          CHECK(m.is_border(m.opposite(hs[j])), mi << " boundary path leaves the boundary");
        } else {
          touching += m.is_border(m.edge(hs[j]));
          if (j > 0)
            touching += m.is_border(m.source(hs[j]));
        }
      }
    }
    CHECK(touching == 0, mi << ": " << touching << " interior path elements on a boundary");
    CHECK(boundary_paths == B,
          mi << ": " << boundary_paths << " boundary paths, " << B << " boundary landmarks");
    std::size_t uncovered = 0;
    for (auto h : m.halfedges())
      if (m.is_border(h)) {
        const std::size_t p = P.path(i, m.edge(h));
        uncovered += p == Partition::npos || !m.is_border(m.opposite(P.paths()[p].halfedges[i][0]));
      }
    CHECK(uncovered == 0, mi << ": " << uncovered << " boundary edges not on a boundary path");

    // patches: every face in one patch; each patch a disk (chi = 1) whose boundary is one loop
    // made of its three paths, visiting its corners in its counterclockwise order
    const std::size_t T = P.patches().size();
    std::vector<long> fc(T, 0);
    for (auto f : m.faces()) {
      const std::size_t t = P.patch(i, f);
      CHECK(t < T, mi << " face without patch");
      if (t < T)
        ++fc[t];
    }
    std::vector<std::set<std::size_t>> pv(T), pe(T);
    std::vector<std::vector<Mesh::Halfedge_index>> boundary(T);
    for (auto f : m.faces()) {
      const std::size_t t = P.patch(i, f);
      if (t >= T)
        continue;
      for (auto h : CGAL::halfedges_around_face(m.halfedge(f), m)) {
        pv[t].insert(std::size_t(m.target(h)));
        pe[t].insert(std::size_t(m.edge(h)));
        if (m.is_border(m.opposite(h)) || P.patch(i, m.face(m.opposite(h))) != t)
          boundary[t].push_back(h);
        else
          CHECK(P.path(i, m.edge(h)) == Partition::npos, mi << " path edge inside a patch");
      }
    }
    for (std::size_t t = 0; t < T; ++t) {
      const auto& patch = P.patches()[t];
      CHECK(long(pv[t].size()) - long(pe[t].size()) + fc[t] == 1, mi << " patch " << t << " chi");
      std::set<std::size_t> paths_seen;
      std::map<Vertex, Mesh::Halfedge_index> next_of;
      for (auto h : boundary[t]) {
        paths_seen.insert(P.path(i, m.edge(h)));
        CHECK(next_of.count(m.source(h)) == 0, mi << " patch boundary not a simple loop");
        next_of[m.source(h)] = h;
      }
      CHECK(paths_seen == std::set<std::size_t>(patch.paths.begin(), patch.paths.end()),
            mi << " patch " << t << " bounded by its three paths");
      // walk the loop from corner 0
      std::vector<std::size_t> corners;
      Vertex v = P.landmarks()[patch.corners[0]].vertices[i];
      std::size_t steps = 0;
      do {
        if (P.landmark(i, v) != Partition::npos)
          corners.push_back(P.landmark(i, v));
        auto it = next_of.find(v);
        if (it == next_of.end())
          break;
        v = m.target(it->second);
      } while (v != P.landmarks()[patch.corners[0]].vertices[i] && ++steps <= boundary[t].size());
      CHECK(steps + 1 == boundary[t].size() || boundary[t].empty(),
            mi << " patch " << t << " boundary is one loop");
      CHECK(corners == std::vector<std::size_t>(patch.corners.begin(), patch.corners.end()),
            mi << " patch " << t << " corners in counterclockwise order");
      for (int k = 0; k < 3; ++k) {
        const auto& path = P.paths()[patch.paths[k]];
        const std::size_t a = patch.forward[k] ? path.source : path.target;
        const std::size_t b = patch.forward[k] ? path.target : path.source;
        CHECK(a == patch.corners[k] && b == patch.corners[(k + 1) % 3],
              mi << " patch " << t << " path " << k << " joins its corners");
      }
    }
  }
  // patch adjacency: across each path, the neighbour has the same path reversed, and each
  // path has its two patches on its two sides (on both meshes)
  for (std::size_t t = 0; t < P.patches().size(); ++t)
    for (int k = 0; k < 3; ++k) {
      const auto& patch = P.patches()[t];
      const std::size_t n = patch.neighbours[k];
      const auto& bpath = P.paths()[patch.paths[k]];
      const bool on_boundary = P.mesh(0).is_border(P.mesh(0).opposite(bpath.halfedges[0][0]));
      if (on_boundary) { // no neighbour across a boundary path; the patch on its left
        CHECK(n == Partition::npos && patch.forward[k] && bpath.patches[0] == t &&
                  bpath.patches[1] == Partition::npos,
              name << " patch across a boundary path");
        continue;
      }
      CHECK(n < P.patches().size() && n != t, name << " patch neighbour");
      if (n >= P.patches().size())
        continue;
      const auto& other = P.patches()[n];
      int j = 0;
      while (j < 3 && other.paths[j] != patch.paths[k])
        ++j;
      CHECK(j < 3 && other.forward[j] != patch.forward[k] && other.neighbours[j] == t,
            name << " patch adjacency symmetric and oppositely oriented");
      const auto& path = P.paths()[patch.paths[k]];
      CHECK(path.patches[patch.forward[k] ? 0 : 1] == t, name << " path's patch");
      for (std::size_t i = 0; i < 2; ++i) {
        const auto h = path.halfedges[i].front();
        CHECK(P.patch(i, P.mesh(i).face(h)) == path.patches[0] &&
                  P.patch(i, P.mesh(i).face(P.mesh(i).opposite(h))) == path.patches[1],
              name << " left/right patches of a path on mesh " << i);
      }
    }
  // every patch non-empty on both meshes
  for (std::size_t t = 0; t < P.patches().size(); ++t) {
    std::array<std::size_t, 2> n{{0, 0}};
    for (std::size_t i = 0; i < 2; ++i)
      for (auto f : P.mesh(i).faces())
        n[i] += P.patch(i, f) == t;
    CHECK(n[0] > 0 && n[1] > 0, name << " patch " << t << " empty on a mesh");
  }
}

void report(const std::string& name, const Partition& P) {
  const auto& s = P.statistics();
  std::cout << "  " << name << ": landmarks=" << s.landmarks << " (automatic "
            << s.automatic_landmarks << ") paths=" << s.paths << " patches=" << s.patches
            << " steiner=" << s.steiner_vertices[0] << "+" << s.steiner_vertices[1]
            << " candidates=" << s.candidates_traced << " revalidated=" << s.candidates_revalidated
            << " sector_conflicts=" << s.sector_conflicts << " penalized=" << s.penalized_candidates
            << " reroutes=" << s.reroutes << "/" << s.successful_reroutes
            << " penalized_inserted=" << s.penalized_insertions << " searches=" << s.searches
            << " time=" << s.time_total << "s (setup " << s.time_setup << ", tree "
            << s.time_spanning_tree << ", completion " << s.time_completion << ", patches "
            << s.time_patches << ")" << std::endl;
}

template <class NP = CGAL::parameters::Default_named_parameters>
Partition run_pair(const std::string& name, const Mesh& a, const Mesh& b,
                   const std::vector<std::pair<Vertex, Vertex>>& lm,
                   const NP& np = CGAL::parameters::default_values()) {
  Partition P = SMCP::compute_consistent_partition(a, b, lm, np);
  report(name, P);
  certify(P, a, b, name);
  return P;
}

// -------------------------------------------------------------------------------------------
// predicates against exact arithmetic
// -------------------------------------------------------------------------------------------
template <class Kernel>
void test_predicates_with() {
  typedef typename Kernel::Point_2 P2;
  typedef CGAL::Exact_predicates_exact_constructions_kernel EK;
  SMCP::internal::predicates::Exact_predicates<Kernel> pred;
  auto ex = [](const P2& p) { return EK::Point_2(p.x(), p.y()); };
  Lcg rng{12345};
  int mismatches = 0, degenerate = 0, total = 0;
  for (int trial = 0; trial < 20000; ++trial) {
    // a segment pq with dyadic ends, a point m on it (its exact midpoint or quarter point)
    // nudged by -3..3 ulps off it, and a fourth point r: (p,q,m) is collinear or nearly so
    // and the segments pq and mr touch or nearly touch
    auto dyadic = [&] { return std::floor(rng.next() * 1024.) / 1024.; };
    const double x0 = dyadic(), y0 = dyadic(), x1 = dyadic(), y1 = dyadic();
    const double t = 0.25 * double(1 + int(rng.next() * 3));
    double xm = x0 + t * (x1 - x0), ym = y0 + t * (y1 - y0);
    const int ulps = int(rng.next() * 7) - 3;
    for (int u = 0; u < std::abs(ulps); ++u)
      ym = std::nextafter(ym, ulps > 0 ? 2. : -2.);
    const P2 p(x0, y0), q(x1, y1), m(xm, ym), r(rng.next(), rng.next());
    const bool e1 = CGAL::do_intersect(EK::Segment_2(ex(p), ex(q)), EK::Segment_2(ex(m), ex(r)));
    mismatches += pred.segments_intersect(p, q, m, r) != e1;
    const bool e2 = CGAL::orientation(ex(p), ex(q), ex(m)) == CGAL::POSITIVE;
    mismatches += pred.positive_triangle(p, q, m) != e2;
    degenerate += CGAL::orientation(ex(p), ex(q), ex(m)) == CGAL::COLLINEAR;
    total += 2;
  }
  CHECK(mismatches == 0, "predicates: " << mismatches << " of " << total << " disagree with exact");
  CHECK(degenerate > 0, "predicates: the near-degenerate set contains exact degeneracies");
  std::cout << "  predicates (" << (Kernel::Has_filtered_predicates ? "direct" : "filtered")
            << "): " << total << " near-degenerate evaluations, " << degenerate
            << " exactly collinear, all agree with exact arithmetic" << std::endl;
}

// -------------------------------------------------------------------------------------------
// errors and parameters
// -------------------------------------------------------------------------------------------
std::vector<std::pair<Vertex, Vertex>> index_landmarks(const std::vector<int>& ids) {
  std::vector<std::pair<Vertex, Vertex>> lm;
  for (int i : ids)
    lm.emplace_back(Vertex(i), Vertex(i));
  return lm;
}

struct Counting_visitor {
  int starts = 0, ends = 0;
  std::size_t inserted = 0, last_expected = 0;
  void start_phase(SMCP::Phase) { ++starts; }
  void end_phase(SMCP::Phase, double) { ++ends; }
  void path_inserted(std::size_t n, std::size_t expected) {
    inserted = n;
    last_expected = expected;
  }
};

void test_errors(const Mesh& sphere) {
  const auto lm = index_landmarks({0, 1, 2, 3, 4, 5});
  Mesh open = sphere;
  CGAL::Euler::remove_face(open.halfedge(*open.faces().begin()), open);
  open.collect_garbage();
  expect_error("open vs closed mesh", SMCP::Error_code::TOPOLOGY_MISMATCH,
               [&] { SMCP::compute_consistent_partition(open, sphere, lm); });
  Mesh quads;
  {
    std::vector<Vertex> v;
    for (int i = 0; i < 8; ++i)
      v.push_back(quads.add_vertex(Point(i & 1, (i >> 1) & 1, (i >> 2) & 1)));
    quads.add_face(v[0], v[2], v[3], v[1]);
    quads.add_face(v[4], v[5], v[7], v[6]);
    quads.add_face(v[0], v[1], v[5], v[4]);
    quads.add_face(v[2], v[6], v[7], v[3]);
    quads.add_face(v[0], v[4], v[6], v[2]);
    quads.add_face(v[1], v[3], v[7], v[5]);
  }
  expect_error("quad mesh", SMCP::Error_code::INVALID_MESH,
               [&] { SMCP::compute_consistent_partition(sphere, quads, lm); });
  const Mesh t = torus(12, 8);
  expect_error("genus 0 vs genus 1", SMCP::Error_code::TOPOLOGY_MISMATCH,
               [&] { SMCP::compute_consistent_partition(sphere, t, lm); });
  { // genus 1 is supported (test_genus checks it in depth): 3L-6+6g paths, 2L-4+4g patches
    const Partition P = SMCP::compute_consistent_partition(t, t, lm);
    const long L = long(P.landmarks().size());
    CHECK(P.statistics().genus == 1 && P.statistics().nonseparating_cycles == 2 &&
              long(P.paths().size()) == 3 * L && long(P.patches().size()) == 2 * L,
          "genus 1 vs genus 1: counts");
  }
  Mesh two = sphere;
  {
    Mesh other = scaled(sphere, 0.1, 0.1, 0.1);
    std::vector<Vertex> map;
    for (Vertex v : other.vertices())
      map.push_back(two.add_vertex(other.point(v) + K::Vector_3(5, 0, 0)));
    for (auto f : other.faces()) {
      std::vector<Vertex> vs;
      for (Vertex v : CGAL::vertices_around_face(other.halfedge(f), other))
        vs.push_back(map[std::size_t(v)]);
      two.add_face(vs);
    }
  }
  expect_error("two components", SMCP::Error_code::INVALID_MESH,
               [&] { SMCP::compute_consistent_partition(two, sphere, lm); });
  Mesh nan = sphere;
  nan.point(Vertex(7)) = Point(std::nan(""), 0, 0);
  expect_error("NaN coordinate", SMCP::Error_code::INVALID_MESH,
               [&] { SMCP::compute_consistent_partition(sphere, nan, lm); });
  expect_error("duplicate landmark", SMCP::Error_code::INVALID_LANDMARKS, [&] {
    SMCP::compute_consistent_partition(sphere, sphere, index_landmarks({0, 1, 2, 3, 2}));
  });
  {
    auto bad = lm;
    bad[1].second = Vertex(1000000);
    expect_error("landmark out of range", SMCP::Error_code::INVALID_LANDMARKS,
                 [&] { SMCP::compute_consistent_partition(sphere, sphere, bad); });
  }
  expect_error("too few landmarks without automatic ones", SMCP::Error_code::INVALID_LANDMARKS,
               [&] {
                 SMCP::compute_consistent_partition(sphere, sphere, index_landmarks({0, 1}),
                                                    SMCP::parameters::automatic_landmarks(false));
               });
  expect_error("number_of_nearest_candidates(0)", SMCP::Error_code::INVALID_PARAMETER, [&] {
    SMCP::compute_consistent_partition(sphere, sphere, lm,
                                       SMCP::parameters::number_of_nearest_candidates(0));
  });
  expect_error("minimum_number_of_landmarks(2)", SMCP::Error_code::INVALID_PARAMETER, [&] {
    SMCP::compute_consistent_partition(sphere, sphere, lm,
                                       SMCP::parameters::minimum_number_of_landmarks(2));
  });
  expect_error("steiner_penalty(-1)", SMCP::Error_code::INVALID_PARAMETER, [&] {
    SMCP::compute_consistent_partition(sphere, sphere, lm, SMCP::parameters::steiner_penalty(-1.));
  });
}

void test_parameters(const Mesh& sphere, const Mesh& other) {
  const auto lm = index_landmarks({0, 1, 2, 3, 4, 5, 6, 7});
  // automatic landmarks: none given, two given, 3 given with a minimum of 6
  {
    Partition P = run_pair("no landmark (4 automatic)", sphere, other, {});
    CHECK(P.landmarks().size() == 4 && P.statistics().automatic_landmarks == 4, "4 automatic");
    for (const auto& l : P.landmarks())
      CHECK(l.is_automatic, "flagged automatic");
  }
  {
    Partition P = run_pair("2 landmarks (+2 automatic)", sphere, other, index_landmarks({0, 3}));
    CHECK(P.landmarks().size() == 4 && P.statistics().automatic_landmarks == 2, "2 automatic");
    CHECK(!P.landmarks()[0].is_automatic && P.landmarks()[3].is_automatic, "flags");
    CHECK(P.landmarks()[0].input_vertices[0] == Vertex(0) &&
              P.landmarks()[1].input_vertices[1] == Vertex(3),
          "given landmarks first");
  }
  {
    Partition P = run_pair("3 landmarks, minimum 6", sphere, other, index_landmarks({0, 3, 5}),
                           SMCP::parameters::minimum_number_of_landmarks(6));
    CHECK(P.landmarks().size() == 6, "topped up to 6");
  }
  {
    Partition P = run_pair("3 landmarks, minimum 3", sphere, other, index_landmarks({0, 3, 5}),
                           SMCP::parameters::minimum_number_of_landmarks(3));
    CHECK(P.landmarks().size() == 3 && P.patches().size() == 2, "3 landmarks, 2 patches");
  }
  // visitor (this package's tag and CGAL's), through a reference wrapper
  {
    Counting_visitor v;
    Partition P = run_pair("visitor", sphere, other, lm, SMCP::parameters::visitor(std::ref(v)));
    CHECK(v.starts == 5 && v.ends == 5, "visitor phases");
    CHECK(v.inserted == P.paths().size() && v.last_expected == P.paths().size(),
          "visitor path_inserted");
    Counting_visitor w;
    SMCP::compute_consistent_partition(sphere, other, lm, CGAL::parameters::visitor(std::ref(w)));
    CHECK(w.inserted == P.paths().size(), "CGAL's visitor tag");
  }
  // geom_traits, number_of_nearest_candidates, steiner_penalty, avoid_swirls, combine()
  {
    Partition P =
        run_pair("geom_traits + 3 nearest candidates", sphere, other, lm,
                 SMCP::parameters::combine(CGAL::parameters::geom_traits(K()),
                                           SMCP::parameters::number_of_nearest_candidates(3)));
    Partition Q = SMCP::compute_consistent_partition(sphere, other, lm);
    CHECK(P.statistics().candidates_traced < Q.statistics().candidates_traced,
          "fewer nearest candidates trace fewer pairs");
  }
  {
    Partition P =
        run_pair("steiner_penalty 0", sphere, other, lm,
                 SMCP::parameters::avoid_swirls(false, SMCP::parameters::steiner_penalty(0.)));
    Partition Q =
        run_pair("steiner_penalty 4", sphere, other, lm, SMCP::parameters::steiner_penalty(4.));
    CHECK(P.statistics().steiner_vertices[0] + P.statistics().steiner_vertices[1] >
              Q.statistics().steiner_vertices[0] + Q.statistics().steiner_vertices[1],
          "a higher Steiner penalty gives fewer Steiner vertices");
    CHECK(P.statistics().penalized_candidates == 0, "avoid_swirls(false): no side test");
  }
  // vertex point maps: a scaled copy of the points as vertex_point_map_2 gives the same
  // partition as the scaled mesh (the costs are scale-invariant); CGAL's vertex_point_map
  // applies to both meshes
  {
    Mesh o2 = other;
    auto pm = o2.add_property_map<Vertex, Point>("v:scaled").first;
    for (Vertex v : o2.vertices())
      pm[v] = Point(7 * o2.point(v).x(), 7 * o2.point(v).y(), 7 * o2.point(v).z());
    Partition A = SMCP::compute_consistent_partition(sphere, o2, lm,
                                                     SMCP::parameters::vertex_point_map_2(pm));
    Partition B = SMCP::compute_consistent_partition(sphere, other, lm);
    certify(A, sphere, scaled(other, 7, 7, 7), "vertex_point_map_2");
    bool same = A.paths().size() == B.paths().size();
    for (std::size_t p = 0; same && p < A.paths().size(); ++p)
      same = A.paths()[p].halfedges[1].size() == B.paths()[p].halfedges[1].size() &&
             A.paths()[p].source == B.paths()[p].source;
    CHECK(same, "vertex_point_map_2 (scaled x7): same paths as unscaled");
    // deterministic: a second run gives the same paths
    Partition B2 = SMCP::compute_consistent_partition(sphere, other, lm);
    bool identical = B2.paths().size() == B.paths().size();
    for (std::size_t p = 0; identical && p < B.paths().size(); ++p)
      identical = B2.paths()[p].halfedges[0] == B.paths()[p].halfedges[0] &&
                  B2.paths()[p].halfedges[1] == B.paths()[p].halfedges[1];
    CHECK(identical, "two runs give the same partition");
    Mesh s2 = sphere;
    auto pm1 = s2.add_property_map<Vertex, Point>("v:scaled").first;
    for (Vertex v : s2.vertices())
      pm1[v] = Point(7 * s2.point(v).x(), 7 * s2.point(v).y(), 7 * s2.point(v).z());
    Partition C = SMCP::compute_consistent_partition(
        s2, o2, lm,
        SMCP::parameters::vertex_point_map_2(pm, SMCP::parameters::vertex_point_map_1(pm1)));
    certify(C, scaled(sphere, 7, 7, 7), scaled(other, 7, 7, 7), "vertex_point_map_1 and _2");
    Partition D =
        SMCP::compute_consistent_partition(s2, s2, lm, CGAL::parameters::vertex_point_map(pm1));
    certify(D, scaled(sphere, 7, 7, 7), scaled(sphere, 7, 7, 7), "CGAL vertex_point_map");
  }
}

// -------------------------------------------------------------------------------------------
// meshes with boundaries (Section 3.3.4)
// -------------------------------------------------------------------------------------------

void test_boundaries(const std::string& data) {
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
    {
      Partition P = run_pair(base + ", no landmark", a, b, {});
      CHECK(P.landmarks().size() == 3 * nh && P.statistics().automatic_landmarks == 3 * nh,
            base << ": 3 automatic landmarks per loop");
      for (const auto& l : P.landmarks())
        CHECK(l.is_automatic && a.is_border(l.input_vertices[0]) &&
                  b.is_border(l.input_vertices[1]),
              base << ": automatic boundary landmarks are input boundary vertices");
      // deterministic
      Partition Q =
          SMCP::compute_consistent_partition(a, b, std::vector<std::pair<Vertex, Vertex>>());
      bool identical = Q.paths().size() == P.paths().size();
      for (std::size_t p = 0; identical && p < P.paths().size(); ++p)
        identical = Q.paths()[p].halfedges[0] == P.paths()[p].halfedges[0] &&
                    Q.paths()[p].halfedges[1] == P.paths()[p].halfedges[1];
      CHECK(identical, base << ": two runs give the same partition");
      // scale invariance (by 4, exact in floating point): the same partition
      Partition S = SMCP::compute_consistent_partition(scaled(a, 4, 4, 4), scaled(b, 4, 4, 4),
                                                       std::vector<std::pair<Vertex, Vertex>>());
      bool same = S.paths().size() == P.paths().size();
      for (std::size_t p = 0; same && p < P.paths().size(); ++p)
        same = S.paths()[p].halfedges[0] == P.paths()[p].halfedges[0] &&
               S.paths()[p].halfedges[1] == P.paths()[p].halfedges[1];
      CHECK(same, base << ": scaling both meshes by 4 gives the same partition");
    }
    run_pair(base + ", 6 interior landmarks", a, b, direction_landmarks(a, b, away, sell));
  }
  // given boundary landmarks: 1 on the loop (2 added), 4 on the loop (none added)
  {
    const Mesh a = with_holes(sphere, {holes[0]}, 30.);
    const Mesh b = scaled(with_holes(fine, {holes[0]}, 30.), sell[0], sell[1], sell[2]);
    auto lm = direction_landmarks(a, b, away, sell);
    auto one = lm;
    one.push_back(direction_landmarks(a, b, {{{1, 1, 0}}}, sell, true)[0]);
    Partition P = run_pair("1 hole, 6 interior + 1 boundary landmark", a, b, one);
    CHECK(P.landmarks().size() == 9 && P.statistics().automatic_landmarks == 2,
          "1 boundary landmark: 2 added on its loop");
    auto four = lm;
    for (const auto& p : direction_landmarks(
             a, b, {{{1, 1, 0}}, {{1, 0, 1}}, {{1, -1, 0}}, {{1, 0, -1}}}, sell, true))
      four.push_back(p);
    Partition Q = run_pair("1 hole, 6 interior + 4 boundary landmarks", a, b, four);
    CHECK(Q.landmarks().size() == 10 && Q.statistics().automatic_landmarks == 0,
          "4 boundary landmarks: none added");
    // errors
    auto reversed = lm;
    const auto bl = direction_landmarks(a, b, {{{1, 1, 0}}, {{1, 0, 1}}, {{1, -1, 0}}}, sell, true);
    reversed.emplace_back(bl[0].first, bl[0].second);
    reversed.emplace_back(bl[1].first, bl[2].second);
    reversed.emplace_back(bl[2].first, bl[1].second);
    expect_error("boundary landmarks in opposite orders", SMCP::Error_code::INVALID_LANDMARKS,
                 [&] { SMCP::compute_consistent_partition(a, b, reversed); });
    auto half = lm;
    half.emplace_back(bl[0].first, direction_vertex(b, {{0.6, 0.8, 0}}, sell));
    expect_error("landmark on a boundary of one mesh only", SMCP::Error_code::INVALID_LANDMARKS,
                 [&] { SMCP::compute_consistent_partition(a, b, half); });
    expect_error("boundary loop without landmarks, automatic_landmarks(false)",
                 SMCP::Error_code::INVALID_LANDMARKS, [&] {
                   SMCP::compute_consistent_partition(a, b, lm,
                                                      SMCP::parameters::automatic_landmarks(false));
                 });
    const Mesh two = with_holes(fine, {holes[0], holes[1]}, 30.);
    expect_error("1 vs 2 boundary loops", SMCP::Error_code::TOPOLOGY_MISMATCH,
                 [&] { SMCP::compute_consistent_partition(a, two, lm); });
    Mesh t = torus(24, 12);
    { // a hole: the star of a vertex
      std::vector<Mesh::Face_index> star;
      for (auto f : CGAL::faces_around_target(t.halfedge(Vertex(0)), t))
        star.push_back(f);
      for (auto f : star)
        CGAL::Euler::remove_face(t.halfedge(f), t);
      t.collect_garbage();
    }
    { // genus 1 with a boundary: 3L-6+6g+3b-B paths, 2L-4+4g+2b-B patches (b = 1)
      const Partition P = SMCP::compute_consistent_partition(t, t, index_landmarks({0, 1, 2, 3}));
      const long L = long(P.landmarks().size());
      long B = 0;
      for (const auto& l : P.landmarks())
        B += P.mesh(0).is_border(l.vertices[0]);
      CHECK(P.statistics().genus == 1 && P.statistics().boundary_loops == 1 && B >= 3 &&
                long(P.paths().size()) == 3 * L + 3 - B &&
                long(P.patches().size()) == 2 * L + 2 - B,
            "genus 1 with a boundary: counts");
    }
  }
  // the pair with one boundary each: automatic landmarks only (one patch), and 6
  // interior landmarks at the extremities (bounding boxes mapped to [-1,1]^3)
  {
    Mesh a, b;
    if (!read_off(data + "/lion-head.off", a) || !read_off(data + "/mannequin-devil.off", b)) {
      CHECK(false, "cannot read lion-head.off or mannequin-devil.off in " << data);
    } else {
      run_pair("lion-head.off vs mannequin-devil.off, no landmark", a, b, {});
      const std::vector<std::pair<Vertex, Vertex>> lm = interior_extreme_landmarks(a, b, 6);
      run_pair("lion-head.off vs mannequin-devil.off, 6 interior landmarks", a, b, lm);
    }
  }
  // CGAL demo meshes: a disc and a sphere with 7 holes, against bent copies
  for (const std::string file : {"mesh_with_border.off", "holes.off"}) {
    Mesh a;
    if (!read_off(data + "/" + file, a)) {
      CHECK(false, "cannot read " << file << " in " << data);
      continue;
    }
    const Mesh b = bent(a);
    run_pair(file + " vs bent copy, no landmark", a, b, {});
    // the extreme vertices of a (those not on a boundary) and the same vertices of b
    std::set<Vertex> border;
    for (Vertex v : a.vertices())
      if (a.is_border(v))
        border.insert(v);
    std::vector<std::pair<Vertex, Vertex>> lm;
    for (int k = 0; k < 6; ++k) {
      const std::array<double, 3> d{{k == 0   ? 1.
                                     : k == 1 ? -1.
                                              : 0.,
                                     k == 2   ? 1.
                                     : k == 3 ? -1.
                                              : 0.,
                                     k == 4   ? 1.
                                     : k == 5 ? -1.
                                              : 0.}};
      const Vertex v = extreme_vertex(a, d, border);
      border.insert(v);
      lm.emplace_back(v, v);
    }
    run_pair(file + " vs bent copy, 6 interior landmarks", a, b, lm);
    // and 6 boundary landmarks when there are boundary vertices extreme in those directions
    std::vector<std::pair<Vertex, Vertex>> bl;
    for (int k = 0; k < 6; ++k) {
      const std::array<double, 3> d{{k == 0   ? 1.
                                     : k == 1 ? -1.
                                              : 0.,
                                     k == 2   ? 1.
                                     : k == 3 ? -1.
                                              : 0.,
                                     k == 4   ? 1.
                                     : k == 5 ? -1.
                                              : 0.}};
      const Vertex v = extreme_vertex(a, d, {});
      if (a.is_border(v) && std::find(bl.begin(), bl.end(), std::make_pair(v, v)) == bl.end())
        bl.emplace_back(v, v);
    }
    run_pair(file + " vs bent copy, " + std::to_string(bl.size()) + " extreme landmarks", a, b, bl);
  }
}

// -------------------------------------------------------------------------------------------
// path constraints (Section 3.3.4)
// -------------------------------------------------------------------------------------------
// a shortest edge path (BFS) from a to b
std::vector<Vertex> bfs_path(const Mesh& m, Vertex a, Vertex b) {
  std::map<Vertex, Vertex> parent{{a, a}};
  std::vector<Vertex> queue{a};
  for (std::size_t i = 0; i < queue.size() && !parent.count(b); ++i)
    for (Vertex w : CGAL::vertices_around_target(m.halfedge(queue[i]), m))
      if (parent.emplace(w, queue[i]).second)
        queue.push_back(w);
  std::vector<Vertex> path{b};
  while (path.back() != a)
    path.push_back(parent[path.back()]);
  std::reverse(path.begin(), path.end());
  return path;
}

void test_path_constraints(const Mesh& a, const Mesh& b) {
  typedef std::vector<std::pair<std::vector<Vertex>, std::vector<Vertex>>> Constraints;
  const auto lm = index_landmarks({0, 1, 2, 3, 4, 5});
  // (same connectivity: the same vertex sequences on both meshes) an open path between
  // landmarks 0 and 3, and the closed 1-ring of vertex 6 (no landmark: 3 automatic ones)
  const std::vector<Vertex> open = bfs_path(a, Vertex(0), Vertex(3));
  std::vector<Vertex> ring;
  for (Vertex w : CGAL::vertices_around_target(a.halfedge(Vertex(6)), a))
    ring.push_back(w);
  ring.push_back(ring.front());
  const Constraints cs = {{open, open}, {ring, ring}};
  Partition P = run_pair("icosphere, 2 path constraints", a, b, lm,
                         SMCP::parameters::path_constraints(cs));
  std::array<std::size_t, 2> pieces{{0, 0}};
  for (const auto& path : P.paths()) {
    if (path.constraint == Partition::npos)
      continue;
    CHECK(path.constraint < 2, "path constraints: index");
    ++pieces[path.constraint];
    // the path runs along the constraint's vertices on both meshes
    const std::vector<Vertex>& c = path.constraint == 0 ? open : ring;
    for (std::size_t i = 0; i < 2; ++i)
      for (auto h : path.halfedges[i]) {
        const Vertex s = P.input_vertex(i, P.mesh(i).source(h)),
                     t = P.input_vertex(i, P.mesh(i).target(h));
        bool found = false;
        for (std::size_t j = 0; j + 1 < c.size(); ++j)
          found = found || (c[j] == s && c[j + 1] == t) || (c[j] == t && c[j + 1] == s);
        CHECK(found, "path constraints: a constrained path leaves its constraint");
      }
  }
  CHECK(pieces[0] == 1 && pieces[1] == 3,
        "path constraints: pieces " << pieces[0] << " and " << pieces[1] << ", expected 1 and 3");
  CHECK(P.statistics().automatic_landmarks >= 3, "path constraints: automatic landmarks");
  const auto pm = SMCP::simplify_to_base_meshes(P);
  CHECK(SMCP::have_identical_base_connectivity(pm[0], pm[1]),
        "path constraints: base meshes have identical connectivity");
  // errors
  std::vector<Vertex> gap = open;
  gap.erase(gap.begin() + 1);
  expect_error("path constraint with a gap", SMCP::Error_code::INVALID_PARAMETER, [&] {
    SMCP::compute_consistent_partition(a, b, lm,
                                       SMCP::parameters::path_constraints(Constraints{{gap, gap}}));
  });
  std::vector<Vertex> half_ring(ring.begin(), ring.end() - 1);
  expect_error("path constraint closed on one mesh only", SMCP::Error_code::INVALID_PARAMETER,
               [&] {
                 SMCP::compute_consistent_partition(
                     a, b, lm, SMCP::parameters::path_constraints(Constraints{{ring, half_ring}}));
               });
  // a second constraint starting at an inner vertex of the first
  const std::vector<Vertex> touching = bfs_path(a, open[1], Vertex(7));
  expect_error("path constraints touching", SMCP::Error_code::INVALID_PARAMETER, [&] {
    SMCP::compute_consistent_partition(
        a, b, lm,
        SMCP::parameters::path_constraints(Constraints{{open, open}, {touching, touching}}));
  });
}

int main(int argc, char** argv) {
  const std::string data = argc > 1 ? argv[1] : "data/meshes";
  std::cout.precision(4);

  std::cout << "predicates" << std::endl;
  test_predicates_with<K>();
  test_predicates_with<CGAL::Simple_cartesian<double>>();

  const Mesh ico3 = icosphere(3);
  std::cout << "errors" << std::endl;
  test_errors(ico3);

  std::cout << "(a) icosphere vs rotated noisy icosphere" << std::endl;
  const Mesh noisy = rotated_noisy(ico3, 0.05, 42);
  {
    std::vector<int> ids;
    for (int i = 0; i < 12; ++i)
      ids.push_back(i); // the icosahedron's vertices
    run_pair("icosphere(3), 12 landmarks", ico3, noisy, index_landmarks(ids));
    std::vector<int> more = ids;
    for (int i = 12; i < 42; i += 3)
      more.push_back(i); // first-level midpoints
    run_pair("icosphere(3), 22 landmarks", ico3, noisy, index_landmarks(more));
  }
  test_path_constraints(ico3, noisy);

  std::cout << "(b) sphere vs ellipsoid" << std::endl;
  {
    const Mesh sphere = icosphere(3);
    const Mesh ellipsoid = scaled(rotated_noisy(icosphere(4), 0., 1), 2., 1., 0.5);
    run_pair("sphere(642 v) vs ellipsoid(2562 v), 6 landmarks", sphere, ellipsoid,
             extreme_landmarks(sphere, ellipsoid, 6));
    run_pair("sphere vs ellipsoid, 14 landmarks", sphere, ellipsoid,
             extreme_landmarks(sphere, ellipsoid, 14));
  }

  std::cout << "parameters" << std::endl;
  test_parameters(ico3, noisy);

  std::cout << "(d) boundaries" << std::endl;
  test_boundaries(data);

  std::cout << "(c) CGAL demo meshes" << std::endl;
  const std::vector<std::array<std::string, 2>> pairs = {{{"cow.off", "triceratops.off"}},
                                                         {{"bear.off", "bear_bis.off"}}};
  for (const auto& pr : pairs) {
    Mesh a, b;
    if (!read_off(data + "/" + pr[0], a) || !read_off(data + "/" + pr[1], b)) {
      CHECK(false, "cannot read " << pr[0] << " or " << pr[1] << " in " << data);
      continue;
    }
    for (std::size_t n : {6u, 10u}) {
      const auto lm = extreme_landmarks(a, b, n);
      run_pair(pr[0] + " vs " + pr[1] + ", " + std::to_string(n) + " landmarks", a, b, lm);
    }
  }

  if (failures) {
    std::cerr << failures << " check(s) failed" << std::endl;
    return EXIT_FAILURE;
  }
  std::cout << "all checks passed" << std::endl;
  return EXIT_SUCCESS;
}
