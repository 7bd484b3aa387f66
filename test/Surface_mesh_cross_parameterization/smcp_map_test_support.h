// Copyright (c) 2026 The Advancing_front_meshing project.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s): The Advancing_front_meshing team
//
// The end-to-end checks of compute_intersurface_map() on one pair of meshes, shared by
// test_compute_intersurface_map.cpp and test_map_with_boundaries.cpp (include after
// smcp_test_support.h, with the typedefs Mesh, Vertex, Face, Point, K, Location, SMCP, PMP).

#ifndef SMCP_MAP_TEST_SUPPORT_H
#define SMCP_MAP_TEST_SUPPORT_H

Mesh transformed(const Mesh& in, double sx, double sy, double sz, double noise,
                 std::uint64_t seed) {
  Mesh m = in;
  Lcg rng{seed};
  for (Vertex v : m.vertices()) {
    const Point& q = m.point(v);
    const double r = 1. + noise * (2. * rng.next() - 1.);
    m.point(v) = Point(sx * r * q.x() + 1., sy * r * q.y() - 2., sz * r * q.z() + 0.5);
  }
  return m;
}

double dist(const Point& a, const Point& b) { return std::sqrt(CGAL::squared_distance(a, b)); }

struct Counting_visitor {
  std::size_t phases = 0, progress_calls = 0, last_done = 0, total = 0;
  bool monotone = true;
  void start_phase(SMCP::Mapping_phase) { ++phases; }
  void refinement_progress(std::size_t done, std::size_t t) {
    ++progress_calls;
    monotone = monotone && done >= last_done;
    last_done = done;
    total = t;
  }
};

// does the location lie on a boundary edge (or boundary vertex) of m? (coordinates below
// 1e-12 count as zero: the conversion to input locations rounds)
bool location_on_border(const Mesh& m, const Location& l) {
  const auto h0 = m.halfedge(l.first);
  const Mesh::Halfedge_index e[3] = {m.next(h0), m.prev(h0), h0}; // opposite to corner j
  for (int j = 0; j < 3; ++j)
    if (std::abs(l.second[j]) < 1e-12 && m.is_border(m.opposite(e[j])))
      return true;
  const Vertex c[3] = {m.source(h0), m.target(h0), m.target(m.next(h0))};
  for (int j = 0; j < 3; ++j)
    if (l.second[j] > 1 - 1e-12 && m.is_border(c[j]))
      return true;
  return false;
}

// what run_pair() measured on the map it built
struct Pair_map_result {
  SMCP::Mapping_statistics statistics;
  std::size_t landmarks = 0, automatic_landmarks = 0;
  std::size_t ear_tau_splits = 0; // boundary ear splits whose chord held no vertex of the other mesh
};

// the end-to-end checks on one pair
Pair_map_result run_pair(const std::string& name, const Mesh& m1, const Mesh& m2,
              const std::vector<std::pair<Vertex, Vertex>>& lm, bool keep_landmarks,
              double reference_efficiency = 0) {
  Counting_visitor visitor;
  const auto map = SMCP::compute_intersurface_map(
      m1, m2, lm,
      SMCP::parameters::keep_landmarks(keep_landmarks,
                                       SMCP::parameters::visitor(std::ref(visitor))));
  const SMCP::Mapping_statistics& st = map.statistics();
  std::cout << "  " << name << ": landmarks=" << map.landmarks().size() << " (automatic "
            << map.automatic_landmarks().size() << ") splits=" << st.splits[0] << "+"
            << st.splits[1] << " meta_triangles=" << st.meta_triangles
            << " efficiency base=" << st.base_stretch_efficiency
            << " final=" << st.stretch_efficiency << " dirichlet=" << st.dirichlet_energy
            << " accepted=" << st.accepted_moves << " time=" << st.time_total << " s (partition "
            << st.time_partition << ", simplification " << st.time_simplification
            << ", refinement " << st.time_refinement << ", final " << st.time_final_optimization
            << ")" << std::endl;

  // certificate, metrics
  const SMCP::Certificate_report cert = map.certify();
  CHECK(cert.is_valid(), name << ": certificate");
  // boundaries: boundary meta edges exist iff the inputs have boundaries, and the image of
  // every boundary vertex of m1 (preimage of every one of m2) lies on the other's boundary
  CHECK((cert.boundary_meta_edges > 0) == !CGAL::is_closed(m1),
        name << ": boundary meta edges " << cert.boundary_meta_edges);
  if (!CGAL::is_closed(m1)) {
    std::size_t off = 0;
    for (int s = 0; s < 2; ++s) {
      const Mesh &a = s == 0 ? m1 : m2, &b = s == 0 ? m2 : m1;
      for (Vertex v : a.vertices())
        if (a.is_border(v)) {
          const Location l = PMP::locate_vertex<double>(v, a);
          off += !location_on_border(b, s == 0 ? map.image(l) : map.preimage(l));
        }
    }
    CHECK(off == 0, name << ": " << off << " boundary vertices not mapped onto the boundary");
  }
  // every non-landmark vertex of each refined copy came back by exactly one split
  for (std::size_t i = 0; i < 2; ++i)
    CHECK(st.splits[i] + map.landmarks().size() == map.refined_mesh(i).number_of_vertices() &&
              st.splits[i] == st.simplification[i].collapses,
          name << ": splits of mesh " << i + 1);
  CHECK(st.stretch_efficiency > 0 && st.stretch_efficiency <= 1 + 1e-12,
        name << ": efficiency in (0, 1]");
  CHECK(st.dirichlet_energy >= 4 - 1e-9, name << ": Dirichlet energy >= 4");
  // a reference map when one is known (the identity between meshes of identical connectivity,
  // the central projection between star-shaped meshes): the optimized map must be about as good
  if (reference_efficiency > 0)
    CHECK(st.stretch_efficiency >= 0.97 * reference_efficiency,
          name << ": efficiency " << st.stretch_efficiency << " vs reference "
               << reference_efficiency);
  CHECK(map.refined_mesh(0).number_of_vertices() >= m1.number_of_vertices() &&
            map.refined_mesh(1).number_of_vertices() >= m2.number_of_vertices(),
        name << ": fully refined");
  CHECK(visitor.phases == 5 && visitor.monotone && visitor.last_done == visitor.total &&
            visitor.total == st.splits[0] + st.splits[1],
        name << ": visitor");

  // image/preimage are inverse to each other, on random points and on vertices
  Lcg rng{7};
  std::vector<Face> f1(m1.faces().begin(), m1.faces().end());
  double worst = 0;
  for (int k = 0; k < 2000; ++k) {
    double u = rng.next(), v = rng.next();
    if (u + v > 1) {
      u = 1 - u;
      v = 1 - v;
    }
    const Location l(f1[std::size_t(rng.next() * f1.size()) % f1.size()], {{1 - u - v, u, v}});
    const Location back = map.preimage(map.image(l));
    worst = std::max(worst, dist(PMP::construct_point(l, m1), PMP::construct_point(back, m1)));
  }
  const double diag1 = std::sqrt(CGAL::squared_distance(Point(PMP::bbox(m1).xmin(),
                                                              PMP::bbox(m1).ymin(),
                                                              PMP::bbox(m1).zmin()),
                                                        Point(PMP::bbox(m1).xmax(),
                                                              PMP::bbox(m1).ymax(),
                                                              PMP::bbox(m1).zmax())));
  CHECK(worst <= 1e-9 * diag1, name << ": preimage(image(x)) == x (worst " << worst << ")");

  // landmarks: the image of a landmark of m1 is its partner on m2 when they are kept
  if (keep_landmarks) {
    double lw = 0;
    for (const auto& pr : map.landmarks()) {
      const Location l = PMP::locate_vertex<double>(pr.first, m1);
      lw = std::max(lw, dist(PMP::construct_point(map.image(l), m2), m2.point(pr.second)));
    }
    CHECK(lw <= 1e-9 * diag1, name << ": landmarks map to their partners (worst " << lw << ")");
  }

  // the meta-mesh: identical connectivity, areas of both meshes
  Mesh on1, on2;
  map.export_meta_mesh(on1, on2);
  CHECK(on1.number_of_vertices() == on2.number_of_vertices() &&
            on1.number_of_faces() == on2.number_of_faces() && on1.number_of_faces() > 0,
        name << ": meta-mesh embeddings have the same size");
  CHECK(std::abs(PMP::area(on1) - PMP::area(m1)) <= 1e-9 * PMP::area(m1) &&
            std::abs(PMP::area(on2) - PMP::area(m2)) <= 1e-9 * PMP::area(m2),
        name << ": meta-mesh areas equal the mesh areas");

  // morph: frame 0 and 1 are the two embeddings
  SMCP::Morph<Mesh> morph(map);
  Mesh a, b, c;
  morph.frame(0., a);
  morph.frame(1., b);
  morph.frame(0.5, c);
  double e0 = 0, e1 = 0, eh = 0;
  auto ia = a.vertices().begin(), ib = b.vertices().begin(), ic = c.vertices().begin();
  auto j1 = morph.embedding(0).vertices().begin(), j2 = morph.embedding(1).vertices().begin();
  for (; ia != a.vertices().end(); ++ia, ++ib, ++ic, ++j1, ++j2) {
    const Point &p1 = morph.embedding(0).point(*j1), &p2 = morph.embedding(1).point(*j2);
    e0 = std::max(e0, dist(a.point(*ia), p1));
    e1 = std::max(e1, dist(b.point(*ib), p2));
    eh = std::max(eh, dist(c.point(*ic), CGAL::midpoint(p1, p2)));
  }
  CHECK(e0 == 0 && e1 < 1e-12 * (1 + diag1) && eh < 1e-12 * (1 + diag1), name << ": morph frames");

  // attribute transfer: carrying m1's coordinates onto m2 gives the preimages of m2's vertices
  auto carried = const_cast<Mesh&>(m2).add_property_map<Vertex, K::Vector_3>("v:carried").first;
  auto coords = const_cast<Mesh&>(m1).add_property_map<Vertex, K::Vector_3>("v:coords").first;
  for (Vertex v : m1.vertices())
    coords[v] = m1.point(v) - CGAL::ORIGIN;
  SMCP::transfer_vertex_attribute(map, m1, coords, m2, carried);
  double te = 0;
  for (Vertex v : m2.vertices()) {
    const Point pre = PMP::construct_point(map.preimage(PMP::locate_vertex<double>(v, m2)), m1);
    te = std::max(te, dist(CGAL::ORIGIN + carried[v], pre));
  }
  CHECK(te <= 1e-9 * diag1, name << ": attribute transfer (worst " << te << ")");
  const_cast<Mesh&>(m2).remove_property_map(carried);
  const_cast<Mesh&>(m1).remove_property_map(coords);
  Pair_map_result result;
  result.statistics = st;
  result.landmarks = map.landmarks().size();
  result.automatic_landmarks = map.automatic_landmarks().size();
  result.ear_tau_splits = map.refined_map().optimizer_statistics().ear_tau_splits;
  return result;
}

#endif // SMCP_MAP_TEST_SUPPORT_H
