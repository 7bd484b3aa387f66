// Copyright (c) 2026 The Advancing_front_meshing project.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s): The Advancing_front_meshing team

#ifndef CGAL_SURFACE_MESH_CROSS_PARAMETERIZATION_INTERNAL_INPUT_MESH_H
#define CGAL_SURFACE_MESH_CROSS_PARAMETERIZATION_INTERNAL_INPUT_MESH_H

#include <CGAL/Surface_mesh_cross_parameterization/Cross_parameterization_error.h>

#include <CGAL/Polygon_mesh_processing/manifoldness.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/iterator.h>
#include <CGAL/boost/graph/properties.h>

#include <array>
#include <cmath>
#include <cstddef>
#include <iterator>
#include <numeric>
#include <string>
#include <vector>

namespace CGAL {
namespace Surface_mesh_cross_parameterization {
namespace internal {

// An input triangle mesh read into index form, with its checks (triangles, manifold,
// connected, finite), its number of boundary loops and its genus. The ids are those of the refined
// mesh's bookkeeping (v:smcp_input_vertex, f:smcp_input_face); the descriptors are kept to answer
// queries.
template <class TriangleMesh, class Point_3>
struct Input_mesh {
  typedef boost::graph_traits<TriangleMesh> GTr;
  typedef typename GTr::vertex_descriptor vertex_descriptor;
  typedef typename GTr::face_descriptor face_descriptor;

  std::vector<Point_3> points;
  std::vector<std::array<std::size_t, 3>> triangles;
  std::vector<vertex_descriptor> vertex_of_id;
  std::vector<face_descriptor> face_of_id;
  typename boost::property_map<
      TriangleMesh, CGAL::dynamic_vertex_property_t<std::size_t>>::const_type id_of_vertex;
  int genus = 0;
  int boundary_loops = 0;

  template <class VPM>
  Input_mesh(const TriangleMesh& tm, VPM vpm, const std::string& name)
      : id_of_vertex(get(CGAL::dynamic_vertex_property_t<std::size_t>(), tm)) {
    auto fail = [&](const std::string& what) {
      throw Cross_parameterization_error(Error_code::INVALID_MESH, name + " " + what);
    };
    if (faces_empty(tm))
      fail("is empty");
    if (!CGAL::is_valid_polygon_mesh(tm))
      fail("is not a valid polygon mesh");
    if (!CGAL::is_triangle_mesh(tm))
      fail("is not a triangle mesh");
    std::vector<typename GTr::halfedge_descriptor> nm;
    CGAL::Polygon_mesh_processing::non_manifold_vertices(tm, std::back_inserter(nm));
    if (!nm.empty())
      fail("has non-manifold vertices");

    const std::size_t none = std::size_t(-1);
    for (vertex_descriptor v : vertices(tm))
      put(id_of_vertex, v, none);
    for (face_descriptor f : faces(tm)) {
      // Face_location order: source(halfedge(f)), target(halfedge(f)), target(next(...))
      std::array<std::size_t, 3> t;
      int k = 0;
      const auto h = halfedge(f, tm);
      for (vertex_descriptor v : {source(h, tm), target(h, tm), target(next(h, tm), tm)}) {
        if (get(id_of_vertex, v) == none) {
          const auto& p = get(vpm, v);
          const double x = CGAL::to_double(p.x()), y = CGAL::to_double(p.y()),
                       z = CGAL::to_double(p.z());
          if (!std::isfinite(x) || !std::isfinite(y) || !std::isfinite(z))
            fail("has non-finite coordinates");
          put(id_of_vertex, v, points.size());
          points.emplace_back(x, y, z);
          vertex_of_id.push_back(v);
        }
        t[k++] = get(id_of_vertex, v);
      }
      triangles.push_back(t);
      face_of_id.push_back(f);
    }
    // connectivity (union-find over the face vertices) and Euler characteristic
    std::vector<std::size_t> parent(points.size());
    std::iota(parent.begin(), parent.end(), std::size_t(0));
    auto find = [&](std::size_t i) {
      while (parent[i] != i)
        i = parent[i] = parent[parent[i]];
      return i;
    };
    for (const auto& t : triangles)
      for (int k = 1; k < 3; ++k)
        parent[find(t[k])] = find(t[0]);
    for (std::size_t i = 0; i < points.size(); ++i)
      if (find(i) != find(0))
        fail("is not connected");
    // boundary loops (cycles of border halfedges) and the Euler characteristic
    // V - E + F = 2 - 2 genus - boundary_loops, with E = (3 F + border halfedges) / 2
    auto visited = get(CGAL::dynamic_halfedge_property_t<bool>(), tm);
    for (auto h : halfedges(tm))
      put(visited, h, false);
    long long border_halfedges = 0;
    for (auto h : halfedges(tm)) {
      if (!CGAL::is_border(h, tm) || get(visited, h))
        continue;
      ++boundary_loops;
      auto g = h;
      do {
        put(visited, g, true);
        ++border_halfedges;
        g = next(g, tm);
      } while (g != h);
    }
    const long long chi = (long long)points.size() -
                          (long long)((3 * triangles.size() + border_halfedges) / 2) +
                          (long long)triangles.size();
    genus = int((2 - chi - boundary_loops) / 2);
  }

  bool is_vertex(vertex_descriptor v, const TriangleMesh& tm) const {
    for (vertex_descriptor w : vertices(tm))
      if (w == v)
        return get(id_of_vertex, v) != std::size_t(-1);
    return false;
  }

private:
  static bool faces_empty(const TriangleMesh& tm) { return faces(tm).begin() == faces(tm).end(); }
};

} // namespace internal
} // namespace Surface_mesh_cross_parameterization
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_CROSS_PARAMETERIZATION_INTERNAL_INPUT_MESH_H
