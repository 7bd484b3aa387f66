// Copyright (c) 2026 The Advancing_front_meshing project.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s): The Advancing_front_meshing team

#ifndef CGAL_SURFACE_MESH_CROSS_PARAMETERIZATION_CERTIFICATE_REPORT_H
#define CGAL_SURFACE_MESH_CROSS_PARAMETERIZATION_CERTIFICATE_REPORT_H

#include <cstddef>

namespace CGAL {
namespace Surface_mesh_cross_parameterization {

/// \ingroup PkgSurfaceMeshCrossParameterizationRef
/// What a vertex of the meta-mesh is.
enum class Meta_vertex_kind {
  MESH_1_VERTEX,  ///< a vertex of M1 (lying inside a face or on an edge of M2)
  MESH_2_VERTEX,  ///< a vertex of M2 (lying inside a face or on an edge of M1)
  COINCIDENT,     ///< a vertex of both meshes (e.g. a landmark, or any vertex of a trivial map)
  CROSSING,       ///< the crossing of an edge of M1 with an edge of M2
  KINK,           ///< a break point of the image of an edge of one mesh inside a face of the other
  STEINER         ///< an auxiliary point inside a face of each mesh (triangulation of a piece)
};

/// \ingroup PkgSurfaceMeshCrossParameterizationRef
/// The result of the bijectivity certificate of an intersurface map (counts of checked and
/// failed items). `is_valid()` holds iff the piecewise-linear map is a bijection: every meta
/// triangle strictly positive in its host face on both meshes, the meta-mesh manifold, one turn
/// around every interior meta vertex on both meshes (half a turn, or the boundary corner's angle,
/// around a boundary one), the covered areas equal to the areas of the host faces (hence of the
/// meshes), and, on meshes with boundaries, every boundary edge of the meta-mesh on a boundary
/// edge of both meshes (the map takes boundaries to boundaries).
struct Certificate_report {
  std::size_t meta_vertices = 0, meta_triangles = 0, meta_edges = 0;
  std::size_t flipped_triangles[2] = {0, 0};     ///< not strictly positive in the host face
  std::size_t outside_host[2] = {0, 0};          ///< a vertex not in the closure of the host face
  std::size_t non_manifold_edges = 0;            ///< edge not shared by exactly two triangles
                                                 ///< (nor a boundary edge of one triangle)
  std::size_t boundary_meta_edges = 0;           ///< meta edges of one triangle (on boundaries)
  std::size_t off_boundary_edges[2] = {0, 0};    ///< boundary meta edges not on a boundary edge
                                                 ///< of the mesh (with its face on their side)
  std::size_t bad_vertex_links = 0; ///< vertex link not a single cycle (a single path at a
                                    ///< vertex of a boundary meta edge)
  std::size_t bad_angle_sums[2] = {0, 0};        ///< angle sum != cone angle (not one turn)
  std::size_t missing_mesh_vertices[2] = {0, 0}; ///< mesh vertices not exactly one meta vertex
  std::size_t bad_host_faces[2] = {0, 0};        ///< covered area of a host face != its area
  double area_relative_error[2] = {0, 0};        ///< |sum of meta areas - mesh area| / mesh area
  bool is_valid() const {
    return meta_triangles > 0 && flipped_triangles[0] == 0 && flipped_triangles[1] == 0 &&
           outside_host[0] == 0 && outside_host[1] == 0 && non_manifold_edges == 0 &&
           off_boundary_edges[0] == 0 && off_boundary_edges[1] == 0 &&
           bad_vertex_links == 0 && bad_angle_sums[0] == 0 && bad_angle_sums[1] == 0 &&
           missing_mesh_vertices[0] == 0 && missing_mesh_vertices[1] == 0 &&
           bad_host_faces[0] == 0 && bad_host_faces[1] == 0 && area_relative_error[0] < 1e-9 &&
           area_relative_error[1] < 1e-9;
  }
};

} // namespace Surface_mesh_cross_parameterization
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_CROSS_PARAMETERIZATION_CERTIFICATE_REPORT_H
