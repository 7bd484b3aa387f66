// Copyright (c) 2026 The Advancing_front_meshing project.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s): The Advancing_front_meshing team

#ifndef CGAL_SURFACE_MESH_CROSS_PARAMETERIZATION_INTERSURFACE_MAP_H
#define CGAL_SURFACE_MESH_CROSS_PARAMETERIZATION_INTERSURFACE_MAP_H

#include <CGAL/Surface_mesh_cross_parameterization/Cross_parameterization_error.h>
#include <CGAL/Surface_mesh_cross_parameterization/internal/Meta_mesh.h>
#include <CGAL/Surface_mesh_cross_parameterization/internal/Meta_mesh_central_projection.h>
#include <CGAL/Surface_mesh_cross_parameterization/internal/Stretch_metric.h>
#include <CGAL/Surface_mesh_cross_parameterization/internal/Vertex_optimizer.h>

#include <CGAL/Polygon_mesh_processing/locate.h>

#include <cstddef>
#include <functional>
#include <memory>
#include <vector>
#ifdef CGAL_SMCP_DEBUG_SPLIT
#include <iostream>
#include <set>
#endif

namespace CGAL {
namespace Surface_mesh_cross_parameterization {

/// \ingroup PkgSurfaceMeshCrossParameterizationRef
/// \brief A continuous, bijective, piecewise-linear map between two triangle meshes M1 and M2
/// (closed, or with boundaries that the map takes onto each other), represented by their
/// meta-mesh (mutual tessellation, Section 3.2 of Schreiner's dissertation): every vertex of
/// each mesh located on a face of the other (a `Polygon_mesh_processing::Face_location`), the
/// crossings of their edges with the two split ratios, and kink points; the polygons are
/// stored triangulated and the map is linear on each meta triangle.
///
/// \tparam TriangleMesh `CGAL::Surface_mesh<Point_3>` (triangulated, manifold)
///
/// The meshes are referenced, not copied: they must outlive the map and stay unchanged.
template <class TriangleMesh>
class Intersurface_map {
public:
  typedef internal::Meta_mesh<TriangleMesh> Meta_mesh;
  typedef typename Meta_mesh::vertex_descriptor vertex_descriptor;
  typedef CGAL::Polygon_mesh_processing::Face_location<TriangleMesh, double> Face_location;
  typedef typename internal::Vertex_optimizer<TriangleMesh>::Options Optimizer_options;
  typedef typename internal::Vertex_optimizer<TriangleMesh>::Statistics Optimizer_statistics;

  /// an empty map between `m1` and `m2`; call one of the `initialize_*()` functions
  Intersurface_map(const TriangleMesh& m1, const TriangleMesh& m2,
                   Optimizer_options options = Optimizer_options())
      : mm_(new Meta_mesh(m1, m2)), options_(options) {
    fixed_[0].assign(num_vertices(m1), false);
    fixed_[1].assign(num_vertices(m2), false);
  }

  /// the trivial map between two meshes with identical connectivity (same vertex and face
  /// indices): each vertex and triangle to its counterpart. Throws
  /// `Cross_parameterization_error` if the connectivities differ.
  void initialize_identical_connectivity() { mm_->initialize_identical_connectivity(); }
  /// the central projection between two meshes that are star-shaped w.r.t. the origin (each
  /// point to the point of the other mesh on the same ray), e.g. two triangulations of a sphere
  /// in general position. Throws `Cross_parameterization_error` on degenerate input.
  void initialize_by_central_projection() { internal::initialize_by_central_projection(*mm_); }

  /// the image on M2 of a point of M1
  Face_location image(const Face_location& l) const { return mm_->map(0, l); }
  /// the preimage on M1 of a point of M2
  Face_location preimage(const Face_location& l) const { return mm_->map(1, l); }

  /// the meta-mesh embedded on M1 (`on1`) and on M2 (`on2`): identical connectivity, same
  /// vertex order; `kinds` (if given) receives the kind of each vertex
  void export_meta_mesh(TriangleMesh& on1, TriangleMesh& on2,
                        std::vector<Meta_vertex_kind>* kinds = nullptr) const {
    mm_->export_meshes(on1, on2, kinds);
  }
  std::size_t number_of_meta_vertices() const { return mm_->number_of_vertices(); }
  std::size_t number_of_meta_triangles() const { return mm_->number_of_triangles(); }

  /// the bijectivity certificate (exact orientation of every meta triangle in its host faces,
  /// manifold meta-mesh, one turn around every interior meta vertex, covered areas, boundary
  /// meta edges on boundary edges of both meshes)
  Certificate_report certify() const { return mm_->certify(); }

  /// symmetric L2 stretch efficiency 2 / sum_T L2(T)^2 (scale-invariant, symmetric, <= 1,
  /// 1 for a similarity); see internal/Stretch_metric.h for the normalization of eq. 3.2
  double stretch_efficiency() const { return mm_->total_distortion().stretch_efficiency(); }
  /// area-normalized symmetric Dirichlet energy (>= 4, 4 for a similarity)
  double dirichlet_energy() const { return mm_->total_distortion().dirichlet_energy(); }

  /// vertices that are never moved (landmarks): `i` = 0 for M1, 1 for M2
  void set_fixed(int i, vertex_descriptor v, bool fixed = true) { fixed_[i][std::size_t(v)] = fixed; }

  /// the edges of M_{i+1} on path constraints kept by the optimization and the vertex splits:
  /// `kept(e)` is true for an edge on one (it is called on the current mesh, which may grow by
  /// `split_vertex()`). The kept paths of M1 and M2 must be mapped onto each other by the
  /// current map (e.g. the paths of identical base meshes) and their end vertices must be fixed;
  /// the map then keeps them so: a vertex inside a kept path moves only along the corresponding
  /// path of the other mesh (its chart is two half-disks, one on each side of the path, and it
  /// moves by one line search along the path), the other vertices never cross a path, and a
  /// split along a path places the new vertex on the other mesh's path. A vertex on two kept
  /// paths, or on a kept path and a boundary, is not moved.
  void set_kept_path_edges(int i, std::function<bool(typename Meta_mesh::edge_descriptor)> kept) {
    mm_->set_kept_path_edges(i, std::move(kept));
  }

  /// optimizes the image of vertex `v` of M_{i+1} on the other mesh (Section 3.4.1); returns
  /// true if the map changed (the distortion strictly decreased and the local certificate held)
  bool optimize_vertex(int i, vertex_descriptor v) {
    if (fixed_[i][std::size_t(v)])
      return false;
    // an attempt that changed nothing is not repeated until the meta triangles of the
    // neighbourhood change (the chart, hence the result, would be the same)
    auto& last = tried_[i];
    if (last.size() <= std::size_t(v))
      last.resize(num_vertices(mm_->mesh(i)), 0);
    if (last[std::size_t(v)] != 0 && !neighbourhood_changed_since(i, v, last[std::size_t(v)])) {
      ++skipped_;
      return false;
    }
    const bool moved = optimizer().optimize(i, v);
    last[std::size_t(v)] = moved ? 0 : mm_->change_clock() + 1;
#ifdef CGAL_SMCP_DEBUG_SPLIT
    if (moved)
      debug_scan("optimize", i, v);
#endif
    return moved;
  }
  /// optimizations skipped because the neighbourhood did not change since the last attempt
  std::size_t skipped_optimizations() const { return skipped_; }
  /// one sweep over all vertices of M2, then of M1; returns the number of accepted moves
  std::size_t optimize_sweep() {
    std::size_t n = 0;
    for (int i : {1, 0})
      for (vertex_descriptor v : vertices(mm_->mesh(i)))
        n += optimize_vertex(i, v);
    return n;
  }
  const Optimizer_statistics& optimizer_statistics() const { return optimizer().statistics(); }

  /// updates the map after M_{i+1} was refined in place by a vertex split (as done by
  /// `Progressive_mesh::Refiner::split_next()`): `new_vertex` was split off `target` (the
  /// halfedge `new_vertex -> target` is `last_split_halfedge()`); the mesh must be the one
  /// given to the constructor. Returns false (map unchanged, but then inconsistent with the
  /// refined mesh) if the region could not be rebuilt; the new vertex is then not optimized.
  bool split_vertex(int i, vertex_descriptor target, vertex_descriptor new_vertex) {
    fixed_[i].resize(num_vertices(mm_->mesh(i)), false);
#ifdef CGAL_SMCP_DEBUG_SPLIT
    const bool ok = optimizer().split_vertex(i, target, new_vertex, fixed_[i][std::size_t(target)]);
    debug_scan("split", i, new_vertex);
    return ok;
#else
    return optimizer().split_vertex(i, target, new_vertex, fixed_[i][std::size_t(target)]);
#endif
  }
#ifdef CGAL_SMCP_DEBUG_SPLIT
  void debug_scan(const char* what, int i, vertex_descriptor v) const {
    static std::set<std::pair<int, int>> seen;
    for (std::size_t m = 0; m < mm_->vertex_capacity(); ++m) {
      const auto& V = mm_->vertex(int(m));
      if (!V.alive)
        continue;
      for (int s = 0; s < 2; ++s)
        for (int j = 0; j < 3; ++j) {
          const double c = V.loc[s].second[j];
          if (c != 0 && std::abs(c) < 1e-12 && seen.insert({int(m), s}).second)
            std::cerr << "NEAR-DEGENERATE after " << what << " of mesh " << i << " vertex " << int(v)
                      << ": meta " << m << " kind " << int(mm_->kind(int(m))) << " on mesh " << s
                      << " coef " << c << std::endl;
        }
    }
  }
#endif

  /// the internal representation
  const Meta_mesh& meta_mesh() const { return *mm_; }
  Meta_mesh& meta_mesh() { return *mm_; }

private:
  internal::Vertex_optimizer<TriangleMesh>& optimizer() const {
    if (!opt_)
      opt_.reset(new internal::Vertex_optimizer<TriangleMesh>(*mm_, options_));
    return *opt_;
  }
  bool neighbourhood_changed_since(int i, vertex_descriptor v, unsigned long long t) const {
    const TriangleMesh& m = mm_->mesh(i);
    for (auto f : faces_around_target(halfedge(v, m), m))
      if (f != boost::graph_traits<TriangleMesh>::null_face() && mm_->face_stamp(i, f) >= t)
        return true;
    return false;
  }

  std::unique_ptr<Meta_mesh> mm_;
  std::vector<unsigned long long> tried_[2];
  std::size_t skipped_ = 0;
  Optimizer_options options_;
  mutable std::unique_ptr<internal::Vertex_optimizer<TriangleMesh>> opt_;
  std::vector<bool> fixed_[2];
};

} // namespace Surface_mesh_cross_parameterization
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_CROSS_PARAMETERIZATION_INTERSURFACE_MAP_H
