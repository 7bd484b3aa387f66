// Copyright (c) 2026 The Advancing_front_meshing project.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s): The Advancing_front_meshing team

#ifndef CGAL_ADVANCING_FRONT_MESHING_POLYGON_MESH_OUTPUT_H
#define CGAL_ADVANCING_FRONT_MESHING_POLYGON_MESH_OUTPUT_H

#include <CGAL/Advancing_front_meshing/Meshing_error.h>

#include <CGAL/Default.h>
#include <CGAL/boost/graph/Euler_operations.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/properties.h>

#include <boost/graph/graph_traits.hpp>
#include <boost/property_map/property_map.hpp>

#include <algorithm>
#include <array>
#include <cstddef>
#include <string>
#include <utility>
#include <vector>

namespace CGAL {
namespace Advancing_front_meshing {
namespace internal {

// Checks, in O(n) (plus a sort per vertex of high degree), that a triangle soup is a manifold,
// consistently oriented mesh: no repeated vertex in a triangle, no directed edge used twice
// (which also rejects edges with more than two triangles and inconsistent orientations), and the
// triangles around each vertex form a single fan (no pinched vertex). This is the condition of
// CGAL::Polygon_mesh_processing::is_polygon_soup_a_polygon_mesh(), rewritten because that one
// uses a std::set of all edges and a std::map per vertex: on a 1M-triangle grid it took 3.2 s
// against 0.28 s for this one (g++ 12 -O2, one core). test_output_controllers checks that both
// agree on valid and invalid soups.
// Returns the index of a faulty vertex (or of the triangle's first vertex), or npos if valid.
template <class TriangleRange>
std::size_t find_non_manifold_vertex(std::size_t number_of_vertices,
                                     const TriangleRange& triangles) {
  const std::size_t npos = static_cast<std::size_t>(-1);
  const std::size_t nv = number_of_vertices;
  std::vector<std::size_t> offset(nv + 1, 0);
  for (const auto& t : triangles) {
    for (int c = 0; c < 3; ++c)
      if (t[c] >= nv)
        return t[c];
    if (t[0] == t[1] || t[1] == t[2] || t[2] == t[0])
      return t[0];
    for (int c = 0; c < 3; ++c)
      ++offset[t[c] + 1];
  }
  for (std::size_t v = 0; v < nv; ++v)
    offset[v + 1] += offset[v];
  // link edges (a -> b) of each vertex v, from its triangles (v, a, b)
  std::vector<std::pair<std::size_t, std::size_t>> link(offset[nv]);
  {
    std::vector<std::size_t> fill(offset.begin(), offset.end() - 1);
    for (const auto& t : triangles)
      for (int c = 0; c < 3; ++c)
        link[fill[t[c]]++] = std::make_pair(t[(c + 1) % 3], t[(c + 2) % 3]);
  }
  for (std::size_t v = 0; v < nv; ++v) {
    auto first = link.begin() + static_cast<std::ptrdiff_t>(offset[v]);
    auto last = link.begin() + static_cast<std::ptrdiff_t>(offset[v + 1]);
    const std::size_t deg = static_cast<std::size_t>(last - first);
    if (deg == 0)
      continue;
    std::sort(first, last);
    // directed edge v->a used twice <=> two link edges start at a
    for (auto it = first + 1; it != last; ++it)
      if (it->first == (it - 1)->first)
        return v;
    auto successor = [&](std::size_t a) -> std::size_t {
      auto it = std::lower_bound(first, last, std::make_pair(a, std::size_t(0)));
      return (it != last && it->first == a) ? it->second : npos;
    };
    // ends: directed edge b->v used twice <=> two link edges end at b
    std::vector<std::size_t> ends;
    ends.reserve(deg);
    for (auto it = first; it != last; ++it)
      ends.push_back(it->second);
    std::sort(ends.begin(), ends.end());
    for (std::size_t k = 1; k < deg; ++k)
      if (ends[k] == ends[k - 1])
        return v;
    // the link is a disjoint union of paths and cycles: it must be a single one
    std::size_t start = npos, number_of_path_starts = 0;
    for (auto it = first; it != last; ++it) {
      if (!std::binary_search(ends.begin(), ends.end(), it->first)) {
        start = it->first;
        ++number_of_path_starts;
      }
    }
    if (number_of_path_starts > 1)
      return v;
    if (start == npos)
      start = first->first; // a cycle
    std::size_t walked = 0;
    for (std::size_t a = successor(start); a != npos; a = successor(a)) {
      ++walked;
      if (a == start || walked > deg)
        break;
    }
    if (walked != deg)
      return v;
  }
  return npos;
}

// called from a class with a member named add_vertex, which would hide the free function
template <class PolygonMesh>
typename boost::graph_traits<PolygonMesh>::vertex_descriptor pm_output_add_vertex(PolygonMesh& pm) {
  return add_vertex(pm);
}

} // namespace internal

/*!
\ingroup PkgAdvancingFrontMeshingRef

\brief An output controller, model of `AdvancingFrontOutput`, that builds a polygon mesh from
the streamed vertices and triangles.

While the fronts advance, a vertex can temporarily be non-manifold (two fans that will later
be joined), which a halfedge data structure cannot represent. The triangles are therefore kept
as a soup and the mesh is built in `finish()`, once the soup has been checked to be a manifold,
consistently oriented mesh. The vertices and triangles are added to `pm` (whatever it already
contained is left as is); isolated vertices are added too. The faces are counterclockwise seen
from the normal side, as the triangles are. The normals are not stored.

\tparam PolygonMesh a model of `MutableFaceGraph`
\tparam VertexPointMap a model of `WritablePropertyMap` with
        `boost::graph_traits<PolygonMesh>::%vertex_descriptor` as key type; its value type is
        the point type given to `add_vertex()`. Default:
        `boost::property_map<PolygonMesh, CGAL::vertex_point_t>::%type`.

\cgalModels `AdvancingFrontOutput`

\sa `Sma_stream_output`
\sa `Edge_flip_band`
*/
template <class PolygonMesh, class VertexPointMap = CGAL::Default>
class Polygon_mesh_output {
public:
  /// \name Types
  /// @{
  /// the vertex point map type
  typedef typename CGAL::Default::Get<
      VertexPointMap, typename boost::property_map<PolygonMesh, CGAL::vertex_point_t>::type>::type
      Vertex_point_map;
  /// the point type
  typedef typename boost::property_traits<Vertex_point_map>::value_type Point_3;
  /// the vertex descriptor of the mesh
  typedef typename boost::graph_traits<PolygonMesh>::vertex_descriptor vertex_descriptor;
  /// @}

  /// \name Creation
  /// @{
  /// builds into `pm` with its internal vertex point map.
  explicit Polygon_mesh_output(PolygonMesh& pm) : pm_(pm), vpm_(get(CGAL::vertex_point, pm)) {}
  /// builds into `pm` with the vertex point map `vpm`.
  Polygon_mesh_output(PolygonMesh& pm, Vertex_point_map vpm) : pm_(pm), vpm_(vpm) {}
  /// @}

  /// \name Output controller
  /// @{
  /// stores the vertex `i` at `p` (the normal is not stored).
  /// \throws Meshing_error (`Error_code::INVALID_INPUT`) if `i` is not the number of vertices
  /// received so far.
  template <class Vector_3>
  void add_vertex(std::size_t i, const Point_3& p, const Vector_3& /* n */) {
    if (i != points_.size())
      throw Meshing_error(Error_code::INVALID_INPUT,
                          "Polygon_mesh_output: vertex indices must be consecutive from 0");
    points_.push_back(p);
  }
  /// stores the triangle `(i, j, k)`.
  /// \throws Meshing_error (`Error_code::INVALID_INPUT`) if an index is not a vertex received
  /// so far.
  void add_triangle(std::size_t i, std::size_t j, std::size_t k) {
    const std::size_t n = points_.size();
    if (i >= n || j >= n || k >= n)
      throw Meshing_error(Error_code::INVALID_INPUT,
                          "Polygon_mesh_output: a triangle uses a vertex not received yet");
    triangles_.push_back({i, j, k});
  }
  /// does nothing: the mesh is built in `finish()`.
  void finalize_vertex(std::size_t /* i */) {}
  /// checks the triangles and adds the vertices and the triangles to the mesh.
  /// \throws Meshing_error (`Error_code::MESHING_FAILED`) if the triangles do not form a
  /// manifold, consistently oriented mesh (a non-manifold vertex or edge, a triangle with a
  /// repeated vertex, two triangles with the same oriented edge); the mesh is then unchanged.
  void finish() {
    const std::size_t bad = internal::find_non_manifold_vertex(points_.size(), triangles_);
    if (bad != static_cast<std::size_t>(-1))
      throw Meshing_error(Error_code::MESHING_FAILED,
                          "Polygon_mesh_output: the triangles do not form a manifold, "
                          "consistently oriented mesh (at output vertex " +
                              std::to_string(bad) + ")");
    reserve(pm_,
            static_cast<typename boost::graph_traits<PolygonMesh>::vertices_size_type>(
                num_vertices(pm_) + points_.size()),
            static_cast<typename boost::graph_traits<PolygonMesh>::edges_size_type>(
                num_edges(pm_) + (3 * triangles_.size() + 1) / 2 + 1),
            static_cast<typename boost::graph_traits<PolygonMesh>::faces_size_type>(
                num_faces(pm_) + triangles_.size()));
    vertices_.clear();
    vertices_.reserve(points_.size());
    for (const Point_3& p : points_) {
      vertex_descriptor v = internal::pm_output_add_vertex(pm_);
      put(vpm_, v, p);
      vertices_.push_back(v);
    }
    std::array<vertex_descriptor, 3> face;
    for (const auto& t : triangles_) {
      for (int c = 0; c < 3; ++c)
        face[c] = vertices_[t[c]];
      if (CGAL::Euler::add_face(face, pm_) == boost::graph_traits<PolygonMesh>::null_face())
        throw Meshing_error(Error_code::MESHING_FAILED,
                            "Polygon_mesh_output: a face could not be added to the mesh");
    }
    number_of_triangles_ = triangles_.size();
    std::vector<Point_3>().swap(points_);
    std::vector<std::array<std::size_t, 3>>().swap(triangles_);
    finished_ = true;
  }
  /// @}

  /// \name Access
  /// @{
  /// the mesh vertex of the stream vertex `i`.
  /// \pre `finish()` was called and `i` is less than the number of vertices received.
  vertex_descriptor vertex(std::size_t i) const {
    CGAL_precondition(finished_ && i < vertices_.size());
    return vertices_[i];
  }
  /// the mesh vertices, indexed by stream vertex index (empty before `finish()`).
  const std::vector<vertex_descriptor>& vertices() const { return vertices_; }
  /// number of vertices received
  std::size_t number_of_vertices() const { return finished_ ? vertices_.size() : points_.size(); }
  /// number of triangles received
  std::size_t number_of_triangles() const {
    return finished_ ? number_of_triangles_ : triangles_.size();
  }
  /// whether `finish()` built the mesh
  bool is_finished() const { return finished_; }
  /// @}

private:
  PolygonMesh& pm_;
  Vertex_point_map vpm_;
  std::vector<Point_3> points_;
  std::vector<std::array<std::size_t, 3>> triangles_;
  std::vector<vertex_descriptor> vertices_;
  std::size_t number_of_triangles_ = 0;
  bool finished_ = false;
};

} // namespace Advancing_front_meshing
} // namespace CGAL

#endif // CGAL_ADVANCING_FRONT_MESHING_POLYGON_MESH_OUTPUT_H
