// Copyright (c) 2026 The Advancing_front_meshing project.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s): The Advancing_front_meshing team

#ifndef CGAL_ADVANCING_FRONT_MESHING_INTERNAL_TRIANGLE_MESH_BUILDER_H
#define CGAL_ADVANCING_FRONT_MESHING_INTERNAL_TRIANGLE_MESH_BUILDER_H

// Construction of a `Triangle_mesh_surface`, one method per phase: input validation, dense
// indexing, vertex normals, curvature, boundary loops, components and seeds, face tree. Each
// phase frees its temporaries before the next one starts (the peak memory of the set-up is
// what the "below 3 times the input" target measures on large inputs).

#include <CGAL/Advancing_front_meshing/Meshing_error.h>
#include <CGAL/Advancing_front_meshing/internal/Triangle_mesh_curvature.h>
#include <CGAL/Advancing_front_meshing/internal/Triangle_mesh_data.h>

#include <CGAL/Polygon_mesh_processing/border.h>
#include <CGAL/Polygon_mesh_processing/compute_normal.h>
#include <CGAL/Polygon_mesh_processing/connected_components.h>
#include <CGAL/Polygon_mesh_processing/manifoldness.h>
#include <CGAL/Polygon_mesh_processing/shape_predicates.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/iterator.h>

#ifdef CGAL_AFM_TRIANGLE_MESH_SURFACE_VERBOSE
#include <CGAL/Real_timer.h>
#include <iostream>
#endif

#ifdef CGAL_LINKED_WITH_TBB
#include <tbb/blocked_range.h>
#include <tbb/enumerable_thread_specific.h>
#include <tbb/parallel_for.h>
#endif

#include <boost/graph/graph_traits.hpp>
#include <boost/property_map/property_map.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <iterator>
#include <limits>
#include <string>
#include <unordered_set>
#include <vector>

namespace CGAL {
namespace Advancing_front_meshing {
namespace internal {

// read-write property map: descriptor -> index map -> dense index -> value in a vector
template <class Key, class Value, class IndexMap>
struct Triangle_mesh_dense_pmap {
  typedef Key key_type;
  typedef Value value_type;
  typedef Value& reference;
  typedef boost::read_write_property_map_tag category;
  IndexMap index;
  const std::vector<std::uint32_t>* dense;
  std::vector<Value>* values;
  friend reference get(const Triangle_mesh_dense_pmap& m, const Key& k) {
    return (*m.values)[(*m.dense)[get(m.index, k)]];
  }
  friend void put(const Triangle_mesh_dense_pmap& m, const Key& k, const Value& v) {
    (*m.values)[(*m.dense)[get(m.index, k)]] = v;
  }
};

template <class TriangleMesh, class GeomTraits, class VertexPointMap, class VertexIndexMap,
          class FaceIndexMap>
class Triangle_mesh_surface_builder {
  typedef boost::graph_traits<TriangleMesh> Graph_traits;
  typedef typename Graph_traits::vertex_descriptor vertex_descriptor;
  typedef typename Graph_traits::halfedge_descriptor halfedge_descriptor;
  typedef typename Graph_traits::face_descriptor face_descriptor;
  typedef typename GeomTraits::FT FT;
  typedef typename GeomTraits::Point_3 Point_3;
  typedef typename GeomTraits::Vector_3 Vector_3;

public:
  typedef Triangle_mesh_data<GeomTraits, vertex_descriptor> Data;

  Triangle_mesh_surface_builder(const TriangleMesh& tm, VertexPointMap vpm, VertexIndexMap vim,
                                FaceIndexMap fim, Data& data)
      : tm_(tm), vpm_(vpm), vim_(vim), fim_(fim), data_(data) {}

  void run() {
#ifdef CGAL_AFM_TRIANGLE_MESH_SURFACE_VERBOSE
    CGAL::Real_timer timer;
    timer.start();
    auto phase = [&timer](const char* name) {
      std::cerr << "Triangle_mesh_surface: " << name << " " << timer.time() << " s\n";
      timer.reset();
    };
#elif defined(CGAL_AFM_SURFACE_PHASE_HOOK)
    // a measurement hook (e.g. the resident set per phase): CGAL_AFM_SURFACE_PHASE_HOOK(name)
    // is called after each phase
    auto phase = [](const char* name) { CGAL_AFM_SURFACE_PHASE_HOOK(name); };
#else
    auto phase = [](const char*) {};
#endif
    index();
    phase("indexing");
    compute_normals();
    phase("normals");
    compute_curvatures();
    phase("curvature");
    extract_boundary_loops();
    phase("boundary loops");
    find_components_and_seeds();
    phase("components and seeds");
    // the dense maps are no longer needed; the tree reorders the faces (after the phases that
    // use the input's face order)
    std::vector<std::uint32_t>().swap(dense_vertex_);
    std::vector<std::uint32_t>().swap(dense_face_);
    data_.build_tree();
    phase("face tree");
  }

private:
  static void fail(const std::string& what) {
    throw Meshing_error(Error_code::INVALID_INPUT, "Triangle_mesh_surface: " + what);
  }

public:
  // Phase 1, run before the index maps are requested (CGAL asserts that they are valid): the
  // input must be a non-empty, valid, manifold triangle mesh without isolated vertices or
  // garbage, with finite coordinates and no zero-area face.
  static void validate(const TriangleMesh& tm, VertexPointMap vpm, const GeomTraits& traits) {
    if (faces(tm).empty())
      fail("the input mesh is empty (no faces)");
    if (has_garbage(tm, 0))
      fail("the input mesh has removed elements (call collect_garbage())");
    if (num_vertices(tm) >= (std::numeric_limits<std::uint32_t>::max)() ||
        num_faces(tm) >= (std::uint32_t(1) << 31)) // (the face tree marks with the high bit)
      fail("the input mesh has too many elements");
    std::size_t isolated = 0;
    for (vertex_descriptor v : vertices(tm))
      if (halfedge(v, tm) == Graph_traits::null_halfedge())
        ++isolated;
    if (isolated != 0)
      fail(std::to_string(isolated) +
           " isolated vertex(ices) (remove them with Polygon_mesh_processing::"
           "remove_isolated_vertices())");
    if (!CGAL::is_valid_polygon_mesh(tm))
      fail("the input mesh has an invalid halfedge structure");
    std::size_t non_triangles = 0;
    for (face_descriptor f : faces(tm))
      if (!CGAL::is_triangle(halfedge(f, tm), tm))
        ++non_triangles;
    if (non_triangles != 0)
      fail(std::to_string(non_triangles) + " face(s) are not triangles");
    std::size_t non_finite = 0;
    for (vertex_descriptor v : vertices(tm)) {
      const Point_3 p = get(vpm, v);
      if (!std::isfinite(CGAL::to_double(p.x())) || !std::isfinite(CGAL::to_double(p.y())) ||
          !std::isfinite(CGAL::to_double(p.z())))
        ++non_finite;
    }
    if (non_finite != 0)
      fail(std::to_string(non_finite) + " vertex(ices) have non-finite coordinates");
    std::vector<halfedge_descriptor> umbrellas;
    CGAL::Polygon_mesh_processing::non_manifold_vertices(tm, std::back_inserter(umbrellas));
    if (!umbrellas.empty()) {
      std::unordered_set<vertex_descriptor> nm;
      for (halfedge_descriptor h : umbrellas)
        nm.insert(target(h, tm));
      fail(std::to_string(nm.size()) + " non-manifold vertex(ices)");
    }
    std::size_t degenerate = 0;
    for (face_descriptor f : faces(tm))
      if (CGAL::Polygon_mesh_processing::is_degenerate_triangle_face(
              f, tm, CGAL::parameters::vertex_point_map(vpm).geom_traits(traits)))
        ++degenerate;
    if (degenerate != 0)
      fail(std::to_string(degenerate) + " degenerate (zero-area) face(s)");
  }

private:
  // meshes with lazy deletion (Surface_mesh) must have been garbage-collected
  template <class TM>
  static auto has_garbage(const TM& tm, int) -> decltype(tm.has_garbage()) {
    return tm.has_garbage();
  }
  template <class TM>
  static bool has_garbage(const TM&, long) {
    return false;
  }

  // builds the dense numbering (iteration order) behind an index map, which must be a
  // bijection onto [0, n)
  template <class Range, class IndexMap>
  static void make_dense(const Range& range, std::size_t n, IndexMap im,
                         std::vector<std::uint32_t>& dense, const char* what) {
    dense.assign(n, (std::numeric_limits<std::uint32_t>::max)());
    std::uint32_t i = 0;
    for (auto d : range) {
      const std::size_t k = static_cast<std::size_t>(get(im, d));
      if (k >= n || dense[k] != (std::numeric_limits<std::uint32_t>::max)())
        fail(std::string("the ") + what +
             " index map is not a bijection onto [0, n) (collect the garbage of the mesh)");
      dense[k] = i++;
    }
  }

  // Phase 2: dense per-vertex and per-face arrays, bounding box, area.
  void index() {
    const std::size_t nv = vertices(tm_).size(), nf = faces(tm_).size();
    make_dense(vertices(tm_), nv, vim_, dense_vertex_, "vertex");
    make_dense(faces(tm_), nf, fim_, dense_face_, "face");
    data_.vertex_handles.reserve(nv);
    data_.points.reserve(nv);
    data_.bbox = CGAL::Bbox_3();
    for (vertex_descriptor v : vertices(tm_)) {
      data_.vertex_handles.push_back(v);
      data_.points.push_back(get(vpm_, v));
      data_.bbox += data_.points.back().bbox();
    }
    data_.diagonal = std::sqrt(CGAL::square(data_.bbox.xmax() - data_.bbox.xmin()) +
                               CGAL::square(data_.bbox.ymax() - data_.bbox.ymin()) +
                               CGAL::square(data_.bbox.zmax() - data_.bbox.zmin()));
    data_.face_vertices.reserve(nf);
    double area = 0;
    for (face_descriptor f : faces(tm_)) {
      std::array<std::uint32_t, 3> fv;
      halfedge_descriptor h = halfedge(f, tm_);
      for (int i = 0; i < 3; ++i, h = next(h, tm_))
        fv[i] = vertex_index(target(h, tm_));
      data_.face_vertices.push_back(fv);
      area += std::sqrt(CGAL::to_double(data_.triangle(data_.face_vertices.size() - 1).squared_area()));
    }
    data_.area = FT(area);
  }

  std::uint32_t vertex_index(vertex_descriptor v) const {
    return dense_vertex_[static_cast<std::size_t>(get(vim_, v))];
  }

  // the normals of the faces around one vertex, as a face normal map for
  // PMP::compute_vertex_normal() (linear search: a vertex has few faces)
  struct Local_face_normals {
    typedef face_descriptor key_type;
    typedef Vector_3 value_type;
    typedef const Vector_3& reference;
    typedef boost::read_write_property_map_tag category;
    std::vector<std::pair<face_descriptor, Vector_3>>* normals;
    friend reference get(const Local_face_normals& m, face_descriptor f) {
      for (const auto& fn : *m.normals)
        if (fn.first == f)
          return fn.second;
      CGAL_assertion(false);
      return m.normals->front().second;
    }
    // (compiled, not called: compute_vertex_normal() writes only when it computes the normals)
    friend void put(const Local_face_normals& m, face_descriptor f, const Vector_3& n) {
      for (auto& fn : *m.normals)
        if (fn.first == f) {
          fn.second = n;
          return;
        }
      m.normals->emplace_back(f, n);
    }
  };

  // Phase 3: unit vertex normals oriented like the faces: the normals of
  // PMP::compute_vertex_normals(), computed vertex by vertex with the face normals of each
  // umbrella (compute_vertex_normals() would store a normal per face: 24 bytes per face at the
  // peak of the set-up).
  // In parallel with TBB (CGAL_LINKED_WITH_TBB); the result does not depend on it.
  void compute_normals() {
    const std::size_t nv = data_.points.size();
    data_.normals.assign(nv, CGAL::NULL_VECTOR);
    typedef std::vector<std::pair<face_descriptor, Vector_3>> Umbrella;
    auto normal = [this](std::size_t i, Umbrella& umbrella) {
      const auto np = CGAL::parameters::vertex_point_map(vpm_).geom_traits(data_.traits);
      const vertex_descriptor v = data_.vertex_handles[i];
      umbrella.clear();
      for (face_descriptor f : CGAL::faces_around_target(halfedge(v, tm_), tm_))
        if (f != Graph_traits::null_face())
          umbrella.emplace_back(f, CGAL::Polygon_mesh_processing::compute_face_normal(f, tm_, np));
      const Local_face_normals map{&umbrella};
      data_.normals[i] =
          CGAL::Polygon_mesh_processing::compute_vertex_normal(v, tm_, np.face_normal_map(map));
    };
#ifdef CGAL_LINKED_WITH_TBB
    if (nv > 4096) {
      tbb::enumerable_thread_specific<Umbrella> umbrellas;
      tbb::parallel_for(tbb::blocked_range<std::size_t>(0, nv, 1024),
                        [&](const tbb::blocked_range<std::size_t>& range) {
                          Umbrella& umbrella = umbrellas.local();
                          for (std::size_t i = range.begin(); i != range.end(); ++i)
                            normal(i, umbrella);
                        });
      return;
    }
#endif
    Umbrella umbrella;
    for (std::size_t i = 0; i < nv; ++i)
      normal(i, umbrella);
  }

  // Phase 4: kappa_max per vertex by jet fitting on k-rings.
  void compute_curvatures() {
    Triangle_mesh_vertex_adjacency adjacency;
    const std::size_t nv = data_.points.size();
    adjacency.offsets.assign(nv + 1, 0);
    adjacency.neighbors.reserve(3 * data_.face_vertices.size() + nv); // sum of the valences
    std::size_t i = 0;
    for (vertex_descriptor v : vertices(tm_)) {
      for (halfedge_descriptor h : CGAL::halfedges_around_target(v, tm_))
        adjacency.neighbors.push_back(vertex_index(source(h, tm_)));
      adjacency.offsets[++i] = adjacency.neighbors.size();
    }
    Triangle_mesh_curvature_estimator<GeomTraits> estimator(data_.points, adjacency,
                                                            data_.ring_size);
    estimator.run(data_.kappa);
  }

  // Phase 6: border cycles, reversed so that they follow the face halfedges (surface on
  // the left seen from the normal side).
  void extract_boundary_loops() {
    std::vector<halfedge_descriptor> cycles;
    CGAL::Polygon_mesh_processing::extract_boundary_cycles(tm_, std::back_inserter(cycles));
    data_.boundary_loops.reserve(cycles.size());
    for (halfedge_descriptor hb : cycles) {
      std::vector<Point_3> loop;
      for (halfedge_descriptor h : CGAL::halfedges_around_face(hb, tm_))
        loop.push_back(data_.points[vertex_index(target(h, tm_))]);
      std::reverse(loop.begin(), loop.end());
      data_.boundary_loops.push_back(std::move(loop));
    }
  }

  // Phase 7: connected components; a seed in each closed one, at the centroid of the face
  // whose largest vertex curvature is the smallest of the component.
  void find_components_and_seeds() {
    std::vector<std::size_t> component(data_.face_vertices.size(), 0);
    Triangle_mesh_dense_pmap<face_descriptor, std::size_t, FaceIndexMap> component_map{
        fim_, &dense_face_, &component};
    data_.number_of_components = CGAL::Polygon_mesh_processing::connected_components(
        tm_, component_map, CGAL::parameters::face_index_map(fim_));
    const std::size_t nc = data_.number_of_components;
    std::vector<bool> has_border(nc, false);
    for (halfedge_descriptor h : halfedges(tm_))
      if (is_border(h, tm_))
        has_border[get(component_map, face(opposite(h, tm_), tm_))] = true;
    const double inf = std::numeric_limits<double>::infinity();
    std::vector<double> best_kappa(nc, inf);
    std::vector<std::size_t> best_face(nc, 0);
    for (std::size_t f = 0; f < component.size(); ++f) {
      const std::size_t c = component[f];
      if (has_border[c])
        continue;
      double k = 0;
      for (std::uint32_t v : data_.face_vertices[f])
        k = (std::max)(k, CGAL::to_double(data_.kappa[v]));
      if (k < best_kappa[c]) {
        best_kappa[c] = k;
        best_face[c] = f;
      }
    }
    for (std::size_t c = 0; c < nc; ++c)
      if (!has_border[c] && best_kappa[c] < inf) {
        const std::array<std::uint32_t, 3>& fv = data_.face_vertices[best_face[c]];
        data_.seeds.push_back(
            CGAL::centroid(data_.points[fv[0]], data_.points[fv[1]], data_.points[fv[2]]));
      }
  }

  const TriangleMesh& tm_;
  VertexPointMap vpm_;
  VertexIndexMap vim_;
  FaceIndexMap fim_;
  Data& data_;
  std::vector<std::uint32_t> dense_vertex_; // index map value -> dense index
  std::vector<std::uint32_t> dense_face_;
};

} // namespace internal
} // namespace Advancing_front_meshing
} // namespace CGAL

#endif // CGAL_ADVANCING_FRONT_MESHING_INTERNAL_TRIANGLE_MESH_BUILDER_H
