// Copyright (c) 2026 The Advancing_front_meshing project.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s): The Advancing_front_meshing team

#ifndef CGAL_SURFACE_MESH_CROSS_PARAMETERIZATION_INTERNAL_LANDMARK_GEODESICS_H
#define CGAL_SURFACE_MESH_CROSS_PARAMETERIZATION_INTERNAL_LANDMARK_GEODESICS_H

#include <CGAL/Surface_mesh_cross_parameterization/internal/Refined_mesh.h>

#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/graph_traits_Surface_mesh.h>
#include <CGAL/boost/graph/properties_Surface_mesh.h>

#include <boost/graph/dijkstra_shortest_paths.hpp>
#include <boost/property_map/property_map.hpp>

#include <cmath>
#include <functional>
#include <limits>
#include <queue>
#include <utility>
#include <vector>

namespace CGAL {
namespace Surface_mesh_cross_parameterization {
namespace internal {

// Edge weights for the landmark distances: the edge length, or a prohibitive weight for an
// edge incident to a blocked vertex (a boundary center: distances must not cut across holes).
template <class Point>
struct Blocking_edge_weight {
  typedef typename CGAL::Surface_mesh<Point>::Edge_index key_type;
  typedef double value_type;
  typedef double reference;
  typedef boost::readable_property_map_tag category;
  const CGAL::Surface_mesh<Point>* m;
  const std::vector<char>* blocked;
  friend double get(const Blocking_edge_weight& w, key_type e) {
    const auto h = w.m->halfedge(e);
    const auto s = w.m->source(h), t = w.m->target(h);
    if (w.blocked && ((*w.blocked)[std::size_t(s)] || (*w.blocked)[std::size_t(t)]))
      return 1e300;
    return std::sqrt(CGAL::to_double(CGAL::squared_distance(w.m->point(s), w.m->point(t))));
  }
};

// Edge-graph geodesic distances from `source` to all vertices (BGL Dijkstra on the
// Surface_mesh, edge lengths as weights); edges at `blocked` vertices are not used.
template <class Point>
void geodesic_distances(const CGAL::Surface_mesh<Point>& m,
                        typename CGAL::Surface_mesh<Point>::Vertex_index source,
                        std::vector<double>& all, const std::vector<char>* blocked = nullptr) {
  all.assign(m.number_of_vertices(), 0.);
  auto index = get(boost::vertex_index, m);
  boost::dijkstra_shortest_paths(
      m, source,
      boost::distance_map(boost::make_iterator_property_map(all.begin(), index))
          .weight_map(Blocking_edge_weight<Point>{&m, blocked})
          .vertex_index_map(index));
}

// ... read at `targets`
template <class Point>
std::vector<double>
geodesic_distances(const CGAL::Surface_mesh<Point>& m,
                   typename CGAL::Surface_mesh<Point>::Vertex_index source,
                   const std::vector<typename CGAL::Surface_mesh<Point>::Vertex_index>& targets,
                   const std::vector<char>* blocked = nullptr) {
  std::vector<double> all;
  geodesic_distances(m, source, all, blocked);
  std::vector<double> out;
  out.reserve(targets.size());
  for (auto t : targets)
    out.push_back(all[std::size_t(t)]);
  return out;
}

// Edge-graph geodesic distances from the nearest of `sources` to all vertices (Dijkstra);
// edges at `blocked` vertices are not used.
template <class Point>
std::vector<double>
multi_source_distances(const CGAL::Surface_mesh<Point>& m,
                       const std::vector<typename CGAL::Surface_mesh<Point>::Vertex_index>& sources,
                       const std::vector<char>* blocked = nullptr) {
  typedef typename CGAL::Surface_mesh<Point>::Vertex_index Vertex;
  std::vector<double> d(m.number_of_vertices(), std::numeric_limits<double>::infinity());
  typedef std::pair<double, std::size_t> Entry;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> heap;
  for (Vertex s : sources) {
    d[std::size_t(s)] = 0;
    heap.emplace(0., std::size_t(s));
  }
  while (!heap.empty()) {
    const Entry e = heap.top();
    heap.pop();
    if (e.first > d[e.second])
      continue;
    const Vertex u{typename CGAL::Surface_mesh<Point>::size_type(e.second)};
    for (auto g : CGAL::halfedges_around_source(u, m)) {
      const Vertex w = m.target(g);
      if (blocked && ((*blocked)[std::size_t(u)] || (*blocked)[std::size_t(w)]))
        continue;
      const double nd =
          e.first + std::sqrt(CGAL::to_double(CGAL::squared_distance(m.point(u), m.point(w))));
      if (nd < d[std::size_t(w)]) {
        d[std::size_t(w)] = nd;
        heap.emplace(nd, std::size_t(w));
      }
    }
  }
  return d;
}

// The vertex that is not a landmark and maximizes the geodesic distance to the nearest of
// `sources` (farthest-point sampling).
template <class Point, class LandmarkMap>
typename CGAL::Surface_mesh<Point>::Vertex_index
farthest_vertex(const CGAL::Surface_mesh<Point>& m,
                const std::vector<typename CGAL::Surface_mesh<Point>::Vertex_index>& sources,
                const LandmarkMap& landmark) {
  std::vector<double> nearest(m.number_of_vertices(), std::numeric_limits<double>::infinity());
  std::vector<double> d;
  for (auto s : sources) {
    geodesic_distances(m, s, d);
    for (std::size_t i = 0; i < d.size(); ++i)
      nearest[i] = (std::min)(nearest[i], d[i]);
  }
  auto best = *m.vertices().begin();
  double best_d = -1;
  for (auto v : m.vertices())
    if (landmark[v] == npos && nearest[std::size_t(v)] > best_d) {
      best_d = nearest[std::size_t(v)];
      best = v;
    }
  return best;
}

// The center of patch `t` (faces labelled t): the vertex of its interior farthest from its
// boundary (multi-source Dijkstra inside the patch), an input vertex if there is one; the
// null vertex if the patch has no interior vertex.
template <class GT>
typename Refined_mesh<GT>::Vertex
patch_center(const Refined_mesh<GT>& rm, const std::vector<std::size_t>& label, std::size_t t) {
  typedef typename Refined_mesh<GT>::Vertex Vertex;
  typedef typename Refined_mesh<GT>::Halfedge Halfedge;
  const auto& m = rm.mesh;
  const std::size_t nv = m.number_of_vertices();
  std::vector<char> inside(nv, 0);
  for (auto f : m.faces())
    if (label[std::size_t(f)] == t)
      for (Halfedge h : CGAL::halfedges_around_face(m.halfedge(f), m))
        inside[std::size_t(m.target(h))] = 1;
  std::vector<double> d(nv, std::numeric_limits<double>::infinity());
  typedef std::pair<double, std::size_t> Entry;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> heap;
  auto on_boundary = [&](Vertex v) { return rm.v_path[v] != npos || rm.v_landmark[v] != npos; };
  for (auto v : m.vertices())
    if (inside[std::size_t(v)] && on_boundary(v)) {
      d[std::size_t(v)] = 0;
      heap.emplace(0., std::size_t(v));
    }
  while (!heap.empty()) {
    const Entry e = heap.top();
    heap.pop();
    const Vertex u{typename Refined_mesh<GT>::Mesh::size_type(e.second)};
    if (e.first > d[e.second])
      continue;
    for (Halfedge g : CGAL::halfedges_around_source(u, m)) {
      const bool in_patch =
          label[std::size_t(m.face(g))] == t || label[std::size_t(m.face(m.opposite(g)))] == t;
      if (!in_patch)
        continue;
      const Vertex w = m.target(g);
      const double nd =
          e.first + std::sqrt(CGAL::to_double(CGAL::squared_distance(m.point(u), m.point(w))));
      if (nd < d[std::size_t(w)]) {
        d[std::size_t(w)] = nd;
        heap.emplace(nd, std::size_t(w));
      }
    }
  }
  Vertex best = Refined_mesh<GT>::Mesh::null_vertex();
  double best_d = -1;
  for (int pass = 0; pass < 2 && best == Refined_mesh<GT>::Mesh::null_vertex(); ++pass)
    for (auto v : m.vertices())
      if (inside[std::size_t(v)] && !on_boundary(v) && (pass == 1 || rm.v_input[v] != npos) &&
          d[std::size_t(v)] > best_d &&
          d[std::size_t(v)] < std::numeric_limits<double>::infinity()) {
        best_d = d[std::size_t(v)];
        best = v;
      }
  return best;
}

template <class GT>
std::vector<double> patch_areas(const Refined_mesh<GT>& rm, const std::vector<std::size_t>& label,
                                std::size_t count) {
  std::vector<double> a(count, 0.);
  const auto& m = rm.mesh;
  for (auto f : m.faces()) {
    const auto h = m.halfedge(f);
    a[label[std::size_t(f)]] += std::sqrt(CGAL::to_double(CGAL::squared_area(
        m.point(m.source(h)), m.point(m.target(h)), m.point(m.target(m.next(h))))));
  }
  return a;
}

} // namespace internal
} // namespace Surface_mesh_cross_parameterization
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_CROSS_PARAMETERIZATION_INTERNAL_LANDMARK_GEODESICS_H
