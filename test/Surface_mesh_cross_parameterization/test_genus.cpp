// Copyright (c) 2026 The Advancing_front_meshing project.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s): The Advancing_front_meshing team
//
// Meshes of positive genus (Section 3.3.2): the consistent partition (spanning tree, 2g
// non-separating cycles, completion, automatic landmarks), the constrained simplification to
// base meshes of the input genus, and the inter-surface map with its certificate, on two
// generated tori (a torus of radii 1 and 0.4 and a rotated, anisotropically scaled, noisy torus
// of another resolution), CGAL's knot1.off vs knot.off (genus 1) and eight.off vs joint.off
// (genus 2).
// The tori are mapped; the demo pairs are partitioned and simplified, and mapped too with
// --map-demo (2-3 minutes each on this machine, too long for the CI).
// Usage: test_genus <directory of CGAL's demo meshes> [--no-map | --map-demo]
//                   [tori|constructed|knot|eight]

#include <CGAL/Surface_mesh_cross_parameterization/Consistent_partition.h>
#include <CGAL/Surface_mesh_cross_parameterization/Progressive_mesh.h>
#include <CGAL/Surface_mesh_cross_parameterization/compute_intersurface_map.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/bbox.h>
#include <CGAL/Polygon_mesh_processing/measure.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/IO/OFF.h>

#include <algorithm>
#include <array>
#include <chrono>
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
namespace SMCP = CGAL::Surface_mesh_cross_parameterization;
namespace PMP = CGAL::Polygon_mesh_processing;
typedef SMCP::Consistent_partition<Mesh, K> Partition;

#include "smcp_test_support.h"

// a torus of radii R, r with n x k vertices (parameters u around the axis, w around the tube)
Mesh genus_test_torus(int n, int k, double R, double r) {
  Mesh m;
  std::vector<Vertex> v;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < k; ++j) {
      const double u = 2 * CGAL_PI * i / n, w = 2 * CGAL_PI * j / k;
      v.push_back(m.add_vertex(
          Point((R + r * std::cos(w)) * std::cos(u), (R + r * std::cos(w)) * std::sin(u),
                r * std::sin(w))));
    }
  auto id = [&](int i, int j) { return v[(i % n) * k + (j % k)]; };
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < k; ++j) {
      m.add_face(id(i, j), id(i + 1, j), id(i + 1, j + 1));
      m.add_face(id(i, j), id(i + 1, j + 1), id(i, j + 1));
    }
  return m;
}

// the worst triangle quality (4 sqrt(3) area / sum of squared edges) of a mesh
double genus_test_min_quality(const Mesh& m) {
  double q = 1;
  for (auto f : m.faces()) {
    const auto h = m.halfedge(f);
    const Point &a = m.point(m.source(h)), &b = m.point(m.target(h)), &c = m.point(m.target(m.next(h)));
    const double e = CGAL::squared_distance(a, b) + CGAL::squared_distance(b, c) +
                     CGAL::squared_distance(c, a);
    q = (std::min)(q, e > 0 ? 4 * std::sqrt(3.) * std::sqrt(CGAL::squared_area(a, b, c)) / e : 0.);
  }
  return q;
}

// Euler characteristic of a mesh without garbage
long genus_test_chi(const Mesh& m) {
  return long(m.number_of_vertices()) - long(m.number_of_edges()) + long(m.number_of_faces());
}

struct Pair_result {
  std::size_t landmarks = 0, automatic = 0, paths = 0, patches = 0;
  double time_partition = 0, time_simplification = 0;
};

// partition + simplification, with the checks of the issue
// (`constructed`: the least number of constructed cycles expected)
Pair_result check_partition(const std::string& name, const Mesh& m1, const Mesh& m2,
                            const std::vector<std::pair<Vertex, Vertex>>& lm, int genus,
                            int constructed = 0) {
  Pair_result out;
  const auto t0 = std::chrono::steady_clock::now();
  Partition P;
  try {
    P = SMCP::compute_consistent_partition(m1, m2, lm);
  } catch (const std::exception& e) {
    CHECK(false, name << ": partition threw: " << e.what());
    return out;
  }
  out.time_partition = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const auto& st = P.statistics();
  const std::size_t L = P.landmarks().size();
  out.landmarks = L;
  out.automatic = st.automatic_landmarks;
  out.paths = P.paths().size();
  out.patches = P.patches().size();
  std::cout << "  " << name << ": " << L << " landmarks (" << lm.size() << " given, "
            << st.automatic_landmarks << " automatic: " << st.constructed_cycles
            << " for constructed cycles, " << st.region_landmarks << " in regions), "
            << P.paths().size() << " paths, " << P.patches().size() << " patches, "
            << st.nonseparating_cycles << " non-separating cycles, " << st.separation_tests
            << " separation tests, Steiner " << st.steiner_vertices[0] << "+"
            << st.steiner_vertices[1] << ", " << out.time_partition << " s (cycles "
            << st.time_nonseparating_cycles << " s)" << std::endl;
  // counts of a triangulation of a closed surface of genus g
  const long g = genus;
  CHECK(st.genus == std::size_t(genus), name << ": statistics.genus");
  CHECK(st.nonseparating_cycles == std::size_t(2 * genus), name << ": 2g non-separating cycles");
  CHECK(st.constructed_cycles >= std::size_t(constructed),
        name << ": " << st.constructed_cycles << " constructed cycles, expected at least "
             << constructed);
  CHECK(long(P.paths().size()) == 3 * long(L) - 6 + 6 * g, name << ": 3L-6+6g paths");
  CHECK(long(P.patches().size()) == 2 * long(L) - 4 + 4 * g, name << ": 2L-4+4g patches");
  std::size_t automatic = 0;
  for (const auto& l : P.landmarks())
    automatic += l.is_automatic;
  CHECK(automatic == st.automatic_landmarks && L == lm.size() + automatic,
        name << ": automatic landmarks flagged");
  // given landmarks kept in order
  for (std::size_t i = 0; i < lm.size() && i < L; ++i)
    CHECK(P.landmarks()[i].input_vertices[0] == lm[i].first &&
              P.landmarks()[i].input_vertices[1] == lm[i].second,
          name << ": given landmark " << i);
  // patches: disks bounded by three distinct paths with three distinct corners, the same
  // adjacency on both meshes (one patch table), each patch one connected set of faces of the
  // patch label on each mesh, with Euler characteristic 1
  std::set<std::pair<std::size_t, std::size_t>> corner_pairs;
  for (const auto& path : P.paths()) {
    CHECK(path.source != path.target, name << ": a path is a loop");
    CHECK(corner_pairs
              .insert(std::make_pair((std::min)(path.source, path.target),
                                     (std::max)(path.source, path.target)))
              .second,
          name << ": two paths join the same landmarks");
    CHECK(path.patches[0] != Partition::npos && path.patches[1] != Partition::npos &&
              path.patches[0] != path.patches[1],
          name << ": a path separates two different patches");
  }
  for (std::size_t t = 0; t < P.patches().size(); ++t) {
    const auto& patch = P.patches()[t];
    CHECK(patch.corners[0] != patch.corners[1] && patch.corners[1] != patch.corners[2] &&
              patch.corners[0] != patch.corners[2],
          name << ": patch " << t << " corners");
    for (int j = 0; j < 3; ++j) {
      const auto& path = P.paths()[patch.paths[j]];
      const std::size_t s = patch.forward[j] ? path.source : path.target;
      const std::size_t e = patch.forward[j] ? path.target : path.source;
      CHECK(s == patch.corners[j] && e == patch.corners[(j + 1) % 3],
            name << ": patch " << t << " side " << j);
      CHECK(path.patches[patch.forward[j] ? 0 : 1] == t &&
                patch.neighbours[j] == path.patches[patch.forward[j] ? 1 : 0],
            name << ": patch " << t << " neighbour " << j);
    }
  }
  for (std::size_t i = 0; i < 2; ++i) {
    const Mesh& m = P.mesh(i);
    CHECK(CGAL::is_valid_polygon_mesh(m) && CGAL::is_closed(m), name << ": refined mesh " << i);
    CHECK(genus_test_chi(m) == 2 - 2 * g, name << ": refined mesh " << i << " genus");
    // per patch: faces, their vertices and edges (closure), and whether they are connected
    std::vector<long> fcount(P.patches().size(), 0);
    for (auto f : m.faces())
      ++fcount[P.patch(i, f)];
    for (std::size_t t = 0; t < P.patches().size(); ++t) {
      std::set<Vertex> vs;
      std::set<Mesh::Edge_index> es;
      std::vector<Mesh::Face_index> faces;
      for (auto f : m.faces())
        if (P.patch(i, f) == t) {
          faces.push_back(f);
          for (auto h : CGAL::halfedges_around_face(m.halfedge(f), m)) {
            vs.insert(m.target(h));
            es.insert(m.edge(h));
          }
        }
      const long chi = long(vs.size()) - long(es.size()) + long(faces.size());
      CHECK(chi == 1, name << ": patch " << t << " of mesh " << i << " is not a disk (chi " << chi
                           << ")");
      // connected across non-path edges
      std::set<Mesh::Face_index> seen{faces.empty() ? Mesh::null_face() : faces[0]};
      std::vector<Mesh::Face_index> stack{faces.empty() ? Mesh::null_face() : faces[0]};
      while (!faces.empty() && !stack.empty()) {
        const auto f = stack.back();
        stack.pop_back();
        for (auto h : CGAL::halfedges_around_face(m.halfedge(f), m)) {
          if (P.path(i, m.edge(h)) != Partition::npos)
            continue;
          const auto g2 = m.face(m.opposite(h));
          if (P.patch(i, g2) == t && seen.insert(g2).second)
            stack.push_back(g2);
        }
      }
      CHECK(!faces.empty() && seen.size() == faces.size(),
            name << ": patch " << t << " of mesh " << i << " is not connected");
    }
    // the patch on each side of every path edge is the path's
    for (std::size_t p = 0; p < P.paths().size(); ++p)
      for (auto h : P.paths()[p].halfedges[i])
        CHECK(P.patch(i, m.face(h)) == P.paths()[p].patches[0] &&
                  P.patch(i, m.face(m.opposite(h))) == P.paths()[p].patches[1],
              name << ": sides of path " << p << " on mesh " << i);
  }

  // the base meshes: genus g, identical connectivity, one face per patch
  const auto t1 = std::chrono::steady_clock::now();
  try {
    const auto pm = SMCP::simplify_to_base_meshes(P);
    out.time_simplification =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t1).count();
    CHECK(SMCP::have_identical_base_connectivity(pm[0], pm[1]), name << ": base connectivity");
    for (std::size_t i = 0; i < 2; ++i) {
      const auto& base = pm[i].base_mesh();
      CHECK(CGAL::is_valid_polygon_mesh(base) && CGAL::is_closed(base),
            name << ": base mesh " << i << " valid and closed");
      CHECK(genus_test_chi(base) == 2 - 2 * g, name << ": base mesh " << i << " has genus " << g);
      CHECK(base.number_of_vertices() == L && base.number_of_faces() == P.patches().size(),
            name << ": base mesh " << i << " size");
      // no patch with (nearly) collinear corners: a degenerate base triangle cannot be mapped
      CHECK(genus_test_min_quality(base) >= 1e-6, name << ": base mesh " << i << " degenerate");
      CHECK(pm[i].splits().size() + L == P.mesh(i).number_of_vertices(),
            name << ": splits of mesh " << i);
      // replaying the splits gives the refined mesh back
      std::vector<std::size_t> full;
      const Mesh fine = pm[i].refined_mesh(pm[i].splits().size(), full);
      CHECK(fine.number_of_faces() == P.mesh(i).number_of_faces() && genus_test_chi(fine) == 2 - 2 * g,
            name << ": refined back mesh " << i);
    }
    std::cout << "    base meshes: " << L << " vertices, " << P.patches().size()
              << " faces, V-E+F = " << genus_test_chi(pm[0].base_mesh()) << "; collapses "
              << pm[0].statistics().collapses << "+" << pm[1].statistics().collapses
              << " (relaxed " << pm[0].statistics().relaxed_collapses << "+"
              << pm[1].statistics().relaxed_collapses << "), " << out.time_simplification << " s"
              << std::endl;
  } catch (const std::exception& e) {
    CHECK(false, name << ": simplification threw: " << e.what());
  }
  return out;
}

void check_map(const std::string& name, const Mesh& m1, const Mesh& m2,
               const std::vector<std::pair<Vertex, Vertex>>& lm) {
  try {
    const auto map = SMCP::compute_intersurface_map(m1, m2, lm);
    const SMCP::Mapping_statistics& st = map.statistics();
    const SMCP::Certificate_report cert = map.certify();
    std::cout << "    map: landmarks " << map.landmarks().size() << " (automatic "
              << map.automatic_landmarks().size() << "), meta triangles " << st.meta_triangles
              << ", efficiency base " << st.base_stretch_efficiency << " final "
              << st.stretch_efficiency << ", dirichlet " << st.dirichlet_energy << ", "
              << st.time_total << " s (partition " << st.time_partition << ", simplification "
              << st.time_simplification << ", refinement " << st.time_refinement << ", final "
              << st.time_final_optimization << ")" << std::endl;
    CHECK(cert.is_valid(), name << ": certificate");
    CHECK(st.stretch_efficiency > 0 && st.stretch_efficiency <= 1 + 1e-12,
          name << ": efficiency in (0, 1]");
    Mesh on1, on2;
    map.export_meta_mesh(on1, on2);
    CHECK(on1.number_of_vertices() == on2.number_of_vertices() &&
              on1.number_of_faces() == on2.number_of_faces() && on1.number_of_faces() > 0,
          name << ": meta-mesh embeddings have the same size");
    CHECK(std::abs(PMP::area(on1) - PMP::area(m1)) <= 1e-9 * PMP::area(m1) &&
              std::abs(PMP::area(on2) - PMP::area(m2)) <= 1e-9 * PMP::area(m2),
          name << ": meta-mesh areas equal the mesh areas");
  } catch (const std::exception& e) {
    CHECK(false, name << ": compute_intersurface_map threw: " << e.what());
  }
}

int main(int argc, char** argv) {
  const std::string data = argc > 1 ? argv[1] : "data/meshes";
  bool map = true, map_demo = false;
  std::string only;
  for (int i = 2; i < argc; ++i) {
    if (std::string(argv[i]) == "--no-map")
      map = false;
    else if (std::string(argv[i]) == "--map-demo")
      map_demo = true;
    else
      only = argv[i];
  }
  auto wanted = [&](const std::string& what) { return only.empty() || only == what; };
  std::cout.precision(4);

  std::cout << "(a) two generated tori" << std::endl;
  if (wanted("tori")) {
    const int n1 = 32, k1 = 12, n2 = 26, k2 = 11;
    const Mesh a = genus_test_torus(n1, k1, 1., 0.4);
    // another resolution, rotated, scaled anisotropically, with radial noise
    Mesh b = genus_test_torus(n2, k2, 1., 0.4);
    b = rotated_noisy(scaled(b, 1.4, 0.8, 1.1), 0.01, 11);
    // landmarks at corresponding parameters (u, w) of both grids
    auto at = [](int n, int k, double u, double w) {
      const int i = int(std::lround(u * n)) % n, j = int(std::lround(w * k)) % k;
      return Vertex(i * k + j);
    };
    const std::vector<std::array<double, 2>> params = {
        {0.0, 0.0}, {0.25, 0.5}, {0.5, 0.0}, {0.75, 0.5}};
    std::vector<std::pair<Vertex, Vertex>> lm;
    for (const auto& q : params)
      lm.emplace_back(at(n1, k1, q[0], q[1]), at(n2, k2, q[0], q[1]));
    const Pair_result r = check_partition("tori, 4 landmarks", a, b, lm, 1);
    // a torus needs at least 7 vertices in a triangulation without double edges
    CHECK(r.automatic > 0 && r.landmarks >= 7, "tori: automatic landmarks added");
    if (map)
      check_map("tori, 4 landmarks", a, b, lm);
  }

  std::cout << "(b) constructed non-separating cycles (no traced path is non-separating)"
            << std::endl;
  if (wanted("constructed")) {
    const Mesh a = genus_test_torus(40, 16, 1., 0.4);
    const Mesh b = rotated_noisy(scaled(genus_test_torus(34, 14, 1., 0.4), 1.2, 0.9, 1.), 0.01, 5);
    auto at = [](int n, int k, double u, double w) {
      const int i = int(std::lround(u * n)) % n, j = int(std::lround(w * k)) % k;
      return Vertex(i * k + j);
    };
    // three landmarks close together: the cycle of the three is separating and the tree joins
    // all pairs but one, so the first cycle is built through an automatic landmark (on a
    // non-separating loop of the region of genus 1)
    {
      std::vector<std::pair<Vertex, Vertex>> lm;
      for (const auto& q : std::vector<std::array<double, 2>>{{0., 0.}, {0.05, 0.}, {0.025, 0.1}})
        lm.emplace_back(at(40, 16, q[0], q[1]), at(34, 14, q[0], q[1]));
      check_partition("tori, 3 clustered landmarks", a, b, lm, 1, 1);
    }
    // three landmarks around the outer equator: a non-separating cycle joins them, the second
    // one must be built (an annulus whose boundary walks have all their corner pairs joined)
    {
      std::vector<std::pair<Vertex, Vertex>> lm;
      for (const auto& q : std::vector<std::array<double, 2>>{{0., 0.}, {1. / 3, 0.}, {2. / 3, 0.}})
        lm.emplace_back(at(40, 16, q[0], q[1]), at(34, 14, q[0], q[1]));
      check_partition("tori, 3 landmarks on the equator", a, b, lm, 1, 1);
    }
    // genus 1 with a boundary (the star of a vertex removed): V - E + F = 2 - 2g - b on the
    // partition's patch layout and on the base meshes
    {
      auto holed = [](Mesh m) {
        std::vector<Mesh::Face_index> star;
        for (auto f : CGAL::faces_around_target(m.halfedge(Vertex(0)), m))
          star.push_back(f);
        for (auto f : star)
          CGAL::Euler::remove_face(m.halfedge(f), m);
        m.collect_garbage();
        return m;
      };
      const Mesh ha = holed(a), hb = holed(b);
      std::vector<std::pair<Vertex, Vertex>> lm;
      for (const auto& q : std::vector<std::array<double, 2>>{{0.3, 0.}, {0.5, 0.5}, {0.8, 0.2}})
        lm.emplace_back(at(40, 16, q[0], q[1]), at(34, 14, q[0], q[1]));
      try {
        const Partition P = SMCP::compute_consistent_partition(ha, hb, lm);
        const long L = long(P.landmarks().size());
        std::cout << "  holed tori, 3 landmarks: " << L << " landmarks, " << P.paths().size()
                  << " paths, " << P.patches().size() << " patches, "
                  << P.statistics().nonseparating_cycles << " non-separating cycles" << std::endl;
        CHECK(P.statistics().genus == 1 && P.statistics().boundary_loops == 1 &&
                  P.statistics().nonseparating_cycles == 2,
              "holed tori: statistics");
        CHECK(L - long(P.paths().size()) + long(P.patches().size()) == -1,
              "holed tori: patch layout V - E + F = -1");
        const auto pm = SMCP::simplify_to_base_meshes(P);
        CHECK(SMCP::have_identical_base_connectivity(pm[0], pm[1]),
              "holed tori: base connectivity");
        for (std::size_t i = 0; i < 2; ++i)
          CHECK(genus_test_chi(pm[i].base_mesh()) == -1 &&
                    CGAL::is_valid_polygon_mesh(pm[i].base_mesh()),
                "holed tori: base mesh " << i << " genus 1 with one boundary");
      } catch (const std::exception& e) {
        CHECK(false, "holed tori: threw: " << e.what());
      }
    }
    // path constraints at genus 1: a meridian is a non-separating cycle (one fewer to close),
    // the 1-ring of a vertex a separating one (the two still needed)
    {
      typedef std::vector<std::pair<std::vector<Vertex>, std::vector<Vertex>>> Constraints;
      std::vector<Vertex> ma, mb;
      for (int j = 0; j <= 16; ++j)
        ma.push_back(at(40, 16, 0.5, j / 16.));
      for (int j = 0; j <= 14; ++j)
        mb.push_back(at(34, 14, 0.5, j / 14.));
      std::vector<Vertex> ra, rb;
      for (Vertex w : CGAL::vertices_around_target(a.halfedge(at(40, 16, 0.25, 0.5)), a))
        ra.push_back(w);
      for (Vertex w : CGAL::vertices_around_target(b.halfedge(at(34, 14, 0.25, 0.5)), b))
        rb.push_back(w);
      ra.push_back(ra.front());
      rb.push_back(rb.front());
      std::vector<std::pair<Vertex, Vertex>> lm;
      for (const auto& q : std::vector<std::array<double, 2>>{{0., 0.}, {0.75, 0.5}, {0.9, 0.}})
        lm.emplace_back(at(40, 16, q[0], q[1]), at(34, 14, q[0], q[1]));
      for (int variant = 0; variant < 2; ++variant) {
        const std::string name = variant == 0 ? "tori, a meridian constraint"
                                              : "tori, a meridian and a ring constraint";
        Constraints cs = {{ma, mb}};
        if (variant == 1)
          cs.emplace_back(ra, rb);
        try {
          const Partition P = SMCP::compute_consistent_partition(
              a, b, lm, SMCP::parameters::path_constraints(cs));
          const long L = long(P.landmarks().size());
          std::size_t pieces = 0;
          for (const auto& path : P.paths())
            pieces += path.constraint != Partition::npos;
          std::cout << "  " << name << ": " << L << " landmarks, " << P.paths().size() << " paths ("
                    << pieces << " constrained), " << P.statistics().nonseparating_cycles
                    << " non-separating cycles" << std::endl;
          CHECK(P.statistics().nonseparating_cycles == 1, name << ": one cycle to close");
          CHECK(long(P.paths().size()) == 3 * L && long(P.patches().size()) == 2 * L,
                name << ": 3L-6+6g paths, 2L-4+4g patches");
          CHECK(pieces == std::size_t(variant == 0 ? 3 : 6), name << ": constrained pieces");
          const auto pm = SMCP::simplify_to_base_meshes(P);
          CHECK(SMCP::have_identical_base_connectivity(pm[0], pm[1]) &&
                    genus_test_chi(pm[0].base_mesh()) == 0,
                name << ": base meshes");
          // (landmark (0, 0) and the meridian's cuts at w = 0 and 1/2 are collinear: no patch
          // may have them as corners)
          CHECK(genus_test_min_quality(pm[0].base_mesh()) >= 1e-6 &&
                    genus_test_min_quality(pm[1].base_mesh()) >= 1e-6,
                name << ": degenerate base triangle");
        } catch (const std::exception& e) {
          CHECK(false, name << ": threw: " << e.what());
        }
      }
    }
    // errors: no automatic landmark allowed, different genus
    {
      std::vector<std::pair<Vertex, Vertex>> lm;
      for (const auto& q : std::vector<std::array<double, 2>>{{0., 0.}, {0.05, 0.}, {0.025, 0.1}})
        lm.emplace_back(at(40, 16, q[0], q[1]), at(34, 14, q[0], q[1]));
      expect_error("tori, automatic_landmarks(false)",
                              SMCP::Error_code::INVALID_LANDMARKS, [&] {
                                SMCP::compute_consistent_partition(
                                    a, b, lm,
                                    SMCP::parameters::automatic_landmarks(
                                        false, SMCP::parameters::minimum_number_of_landmarks(3)));
                              });
      const Mesh s = icosphere(2);
      expect_error("sphere vs torus", SMCP::Error_code::TOPOLOGY_MISMATCH, [&] {
        SMCP::compute_consistent_partition(s, a, std::vector<std::pair<Vertex, Vertex>>());
      });
    }
  }

  std::cout << "(c) CGAL demo meshes" << std::endl;
  if (wanted("knot")) {
    Mesh a, b;
    if (!read_off(data + "/knot1.off", a) || !read_off(data + "/knot.off", b)) {
      CHECK(false, "cannot read knot1.off or knot.off in " << data);
    } else {
      const auto lm = extreme_landmarks(a, b, 6);
      check_partition("knot1 vs knot, 6 landmarks", a, b, lm, 1);
      if (map && map_demo)
        check_map("knot1 vs knot, 6 landmarks", a, b, lm);
    }
  }
  if (wanted("eight")) {
    Mesh a, b;
    if (!read_off(data + "/eight.off", a) || !read_off(data + "/joint.off", b)) {
      CHECK(false, "cannot read eight.off or joint.off in " << data);
    } else {
      const auto lm = extreme_landmarks(a, b, 6);
      // genus 2 needs at least 10 vertices without double edges: 6 are too few
      const Pair_result r = check_partition("eight vs joint, 6 landmarks", a, b, lm, 2);
      CHECK(r.automatic > 0 && r.landmarks >= 10, "eight vs joint: automatic landmarks added");
      // no landmark at all: the four cycles need constructed ones (and, on the coarse joint.off,
      // Steiner vertices in the handles to find a loop of free vertices)
      check_partition("eight vs joint, no landmark", a, b, {}, 2, 1);
      if (map && map_demo)
        check_map("eight vs joint, 6 landmarks", a, b, lm);
    }
  }

  if (failures) {
    std::cerr << failures << " check(s) failed" << std::endl;
    return 1;
  }
  std::cout << "all checks passed" << std::endl;
  return 0;
}
