// Copyright (c) 2026 The Advancing_front_meshing project.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s): The Advancing_front_meshing team

#ifndef CGAL_SURFACE_MESH_CROSS_PARAMETERIZATION_MORPH_H
#define CGAL_SURFACE_MESH_CROSS_PARAMETERIZATION_MORPH_H

#include <CGAL/Surface_mesh_cross_parameterization/Cross_parameterization_error.h>

#include <CGAL/Polygon_mesh_processing/locate.h>
#include <CGAL/boost/graph/iterator.h>
#include <CGAL/property_map.h>

#include <array>
#include <cmath>
#include <cstddef>
#include <string>
#include <vector>

namespace CGAL {
namespace Surface_mesh_cross_parameterization {

/// \ingroup PkgSurfaceMeshCrossParameterizationRef
/// \brief Morphing between the two meshes of an inter-surface map (Section 3.5.1 of the
/// reference): the meta-mesh, whose vertex `k` lies at \f$p^1_k\f$ on the first mesh and at
/// \f$p^2_k\f$ on the second, is exported once; `frame(t)` is the meta-mesh with vertex `k` at
/// \f$(1-t)\,p^1_k + t\,p^2_k\f$. Frame 0 is exactly the first mesh, frame 1 exactly the second
/// (as point sets; the meta-mesh refines both).
///
/// \tparam OutputMesh a `CGAL::Surface_mesh` (or any model of `MutableFaceGraph` with an
/// internal point property map)
template <class OutputMesh>
class Morph {
public:
  typedef typename boost::graph_traits<OutputMesh>::vertex_descriptor vertex_descriptor;

  /// exports the meta-mesh of `map` (a `Cross_parameterization` or an `Intersurface_map`)
  template <class Map>
  explicit Morph(const Map& map) {
    map.export_meta_mesh(on_[0], on_[1]);
    if (num_vertices(on_[0]) != num_vertices(on_[1]) || num_faces(on_[0]) != num_faces(on_[1]))
      throw Cross_parameterization_error(Error_code::MAPPING_FAILED,
                                         "Morph: the two meta-mesh embeddings differ");
  }

  /// the meta-mesh embedded on mesh `i` (0 or 1)
  const OutputMesh& embedding(std::size_t i) const { return on_[i]; }

  /// writes the frame at time `t` (in [0, 1]) into `out` (cleared first)
  /// \throws Cross_parameterization_error (`Error_code::INVALID_PARAMETER`) if `t` is not in
  /// [0, 1]
  void frame(double t, OutputMesh& out) const {
    if (!(t >= 0. && t <= 1.))
      throw Cross_parameterization_error(Error_code::INVALID_PARAMETER,
                                         "morph: t must be in [0, 1] (got " + std::to_string(t) +
                                             ")");
    out = on_[0];
    auto p0 = get(CGAL::vertex_point, on_[0]);
    auto p1 = get(CGAL::vertex_point, on_[1]);
    auto po = get(CGAL::vertex_point, out);
    auto v1 = vertices(on_[1]).first;
    auto vo = vertices(out).first;
    for (vertex_descriptor v0 : vertices(on_[0])) {
      const auto& a = get(p0, v0);
      const auto& b = get(p1, *v1);
      typedef typename boost::property_traits<decltype(po)>::value_type Point;
      put(po, *vo,
          Point((1. - t) * a.x() + t * b.x(), (1. - t) * a.y() + t * b.y(),
                (1. - t) * a.z() + t * b.z()));
      ++v1;
      ++vo;
    }
  }

private:
  std::array<OutputMesh, 2> on_;
};

/// \ingroup PkgSurfaceMeshCrossParameterizationRef
/// \brief Writes into `out` the frame at time `t` of the morph from the first mesh of `map`
/// (t = 0) to the second (t = 1); see `Morph` to produce several frames.
template <class Map, class OutputMesh>
void morph(const Map& map, double t, OutputMesh& out) {
  Morph<OutputMesh>(map).frame(t, out);
}

/// \ingroup PkgSurfaceMeshCrossParameterizationRef
/// \brief Attribute transfer through an inter-surface map (Section 3.5.1 of the reference):
/// for every vertex `v` of the target mesh, `put(out, v, x)` where `x` is the value of the
/// source mesh's per-vertex attribute `in` interpolated linearly at the point of the source
/// mesh that `map` maps to `v`.
///
/// With `from_first = true` the source is the first mesh of `map` (`tm1`) and the target the
/// second (`tm2`); the points are found with `map.preimage()`. With `from_first = false` the
/// roles are swapped and `map.image()` is used. Values can be of any type `V` with
/// `double * V` and `V + V` (numbers, `CGAL::Vector_2` texture coordinates, `CGAL::Vector_3`
/// colors or normals, Eigen vectors).
template <class Map, class TriangleMesh, class SourceMap, class TargetMap>
void transfer_vertex_attribute(const Map& map, const TriangleMesh& source_mesh,
                               const SourceMap& in, const TriangleMesh& target_mesh,
                               TargetMap out, bool from_first = true) {
  namespace PMP = CGAL::Polygon_mesh_processing;
  typedef typename boost::graph_traits<TriangleMesh>::vertex_descriptor vertex_descriptor;
  typedef typename boost::graph_traits<TriangleMesh>::halfedge_descriptor halfedge_descriptor;
  for (vertex_descriptor v : vertices(target_mesh)) {
    const PMP::Face_location<TriangleMesh, double> at = PMP::locate_vertex<double>(v, target_mesh);
    const PMP::Face_location<TriangleMesh, double> src =
        from_first ? map.preimage(at) : map.image(at);
    const halfedge_descriptor h = halfedge(src.first, source_mesh);
    const vertex_descriptor c[3] = {source(h, source_mesh), target(h, source_mesh),
                                    target(next(h, source_mesh), source_mesh)};
    put(out, v,
        src.second[0] * get(in, c[0]) + src.second[1] * get(in, c[1]) +
            src.second[2] * get(in, c[2]));
  }
}

} // namespace Surface_mesh_cross_parameterization
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_CROSS_PARAMETERIZATION_MORPH_H
