// Copyright (c) 2026 The Advancing_front_meshing project.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s): The Advancing_front_meshing team

#ifndef CGAL_ADVANCING_FRONT_MESHING_INTERNAL_TRIANGLE_MESH_DATA_H
#define CGAL_ADVANCING_FRONT_MESHING_INTERNAL_TRIANGLE_MESH_DATA_H

// The immutable data behind a `Triangle_mesh_surface`: dense per-vertex and per-face arrays,
// a compact bounding-volume hierarchy over the faces (`Triangle_mesh_face_tree`), and point
// location with barycentric interpolation.
//
// Memory (the target is a peak below 3 times the input mesh): per vertex a point, a unit
// normal (both double), kappa_max and the vertex descriptor; per face its three dense vertex
// indices (in the tree's leaf order), and the tree (about 16 bytes per face). No per-face
// geometry is stored: a face's triangle is built from its vertex indices when needed.

#include <CGAL/Advancing_front_meshing/internal/Triangle_mesh_face_tree.h>
#include <CGAL/Bbox_3.h>
#include <CGAL/number_utils.h>

#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <utility>
#include <vector>

namespace CGAL {
namespace Advancing_front_meshing {
namespace internal {

// a point of a face: dense face index, barycentric coordinates (>= 0, sum 1) and the point
template <class GeomTraits>
struct Triangle_mesh_location {
  std::size_t face;
  std::array<double, 3> bary;
  typename GeomTraits::Point_3 point;
};

// barycentric coordinates of the projection of `x` on the plane of the triangle `P`,
// unclamped (Ericson, Real-Time Collision Detection, 3.4)
inline std::array<double, 3> triangle_barycentric(const double P[3][3], const double x[3]) {
  const double e1[3] = {P[1][0] - P[0][0], P[1][1] - P[0][1], P[1][2] - P[0][2]};
  const double e2[3] = {P[2][0] - P[0][0], P[2][1] - P[0][1], P[2][2] - P[0][2]};
  const double dx[3] = {x[0] - P[0][0], x[1] - P[0][1], x[2] - P[0][2]};
  const double d00 = e1[0] * e1[0] + e1[1] * e1[1] + e1[2] * e1[2];
  const double d01 = e1[0] * e2[0] + e1[1] * e2[1] + e1[2] * e2[2];
  const double d11 = e2[0] * e2[0] + e2[1] * e2[1] + e2[2] * e2[2];
  const double d20 = dx[0] * e1[0] + dx[1] * e1[1] + dx[2] * e1[2];
  const double d21 = dx[0] * e2[0] + dx[1] * e2[1] + dx[2] * e2[2];
  const double den = d00 * d11 - d01 * d01;
  if (!(den > 0))
    return {{1. / 3, 1. / 3, 1. / 3}};
  const double b1 = (d11 * d20 - d01 * d21) / den;
  const double b2 = (d00 * d21 - d01 * d20) / den;
  return {{1. - b1 - b2, b1, b2}};
}

// clamps to >= 0 and renormalizes to sum 1
inline std::array<double, 3> clamp_barycentric(std::array<double, 3> b) {
  double s = 0;
  for (double& x : b) {
    x = x > 0 ? x : 0;
    s += x;
  }
  if (!(s > 0))
    return {{1. / 3, 1. / 3, 1. / 3}};
  for (double& x : b)
    x /= s;
  return b;
}

template <class GeomTraits, class VertexDescriptor>
struct Triangle_mesh_data {
  typedef typename GeomTraits::FT FT;
  typedef typename GeomTraits::Point_3 Point_3;
  typedef typename GeomTraits::Vector_3 Vector_3;
  typedef typename GeomTraits::Triangle_3 Triangle_3;
  typedef Triangle_mesh_face_tree Tree;
  typedef Triangle_mesh_location<GeomTraits> Location;

  GeomTraits traits;
  std::size_t ring_size = 3;

  // per vertex, in the order of `vertices(tm)`
  std::vector<VertexDescriptor> vertex_handles;
  std::vector<Point_3> points;
  std::vector<Vector_3> normals; // unit, oriented like the faces
  std::vector<FT> kappa;         // max(|k1|, |k2|)

  // per face, in the order of `faces(tm)` until `build_tree()`, in the tree's order after it;
  // vertex order follows the face's halfedges
  std::vector<std::array<std::uint32_t, 3>> face_vertices;

  std::vector<std::vector<Point_3>> boundary_loops;
  std::vector<Point_3> seeds;
  std::size_t number_of_components = 0;
  FT area = FT(0);
  CGAL::Bbox_3 bbox;
  double diagonal = 0;

  Tree tree;

  Triangle_mesh_data() = default;
  Triangle_mesh_data(const Triangle_mesh_data&) = delete;
  Triangle_mesh_data& operator=(const Triangle_mesh_data&) = delete;

  // builds the tree over the faces, which it reorders (the face indices change)
  void build_tree() { tree.build(points, face_vertices); }

  Triangle_3 triangle(std::size_t f) const {
    const std::array<std::uint32_t, 3>& fv = face_vertices[f];
    return Triangle_3(points[fv[0]], points[fv[1]], points[fv[2]]);
  }

  void face_points(std::size_t f, double P[3][3]) const {
    const std::array<std::uint32_t, 3>& fv = face_vertices[f];
    for (int i = 0; i < 3; ++i) {
      const Point_3& p = points[fv[i]];
      P[i][0] = CGAL::to_double(p.x());
      P[i][1] = CGAL::to_double(p.y());
      P[i][2] = CGAL::to_double(p.z());
    }
  }

  // closest point of the mesh to `p`, with its face and barycentric coordinates; the closest
  // point of a face is the kernel's `Construct_projected_point_3` (as in CGAL::AABB_traits)
  Location locate(const Point_3& p) const {
    const double q[3] = {CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z())};
    auto project = traits.construct_projected_point_3_object();
    auto squared_distance = traits.compute_squared_distance_3_object();
    Location loc;
    loc.face = 0;
    loc.point = points[face_vertices[0][0]];
    double best = std::numeric_limits<double>::infinity();
    tree.nearest(q, [&](std::uint32_t f) {
      const Point_3 c = project(triangle(f), p);
      const double d2 = CGAL::to_double(squared_distance(p, c));
      if (d2 < best) {
        best = d2;
        loc.face = f;
        loc.point = c;
      }
      return best;
    });
    double P[3][3];
    face_points(loc.face, P);
    const double x[3] = {CGAL::to_double(loc.point.x()), CGAL::to_double(loc.point.y()),
                         CGAL::to_double(loc.point.z())};
    loc.bary = clamp_barycentric(triangle_barycentric(P, x));
    return loc;
  }

  // unit normal interpolated from the vertex normals (barycentric weights `b` >= 0, sum 1);
  // falls back to the face normal if the interpolation vanishes
  void interpolate_normal(std::size_t f, const std::array<double, 3>& b, double n[3]) const {
    n[0] = n[1] = n[2] = 0;
    for (int i = 0; i < 3; ++i) {
      const Vector_3& ni = normals[face_vertices[f][i]];
      n[0] += b[i] * CGAL::to_double(ni.x());
      n[1] += b[i] * CGAL::to_double(ni.y());
      n[2] += b[i] * CGAL::to_double(ni.z());
    }
    double len = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
    if (!(len > 1e-12)) {
      double P[3][3];
      face_points(f, P);
      const double e1[3] = {P[1][0] - P[0][0], P[1][1] - P[0][1], P[1][2] - P[0][2]};
      const double e2[3] = {P[2][0] - P[0][0], P[2][1] - P[0][1], P[2][2] - P[0][2]};
      n[0] = e1[1] * e2[2] - e1[2] * e2[1];
      n[1] = e1[2] * e2[0] - e1[0] * e2[2];
      n[2] = e1[0] * e2[1] - e1[1] * e2[0];
      len = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
      if (!(len > 0))
        return;
    }
    n[0] /= len;
    n[1] /= len;
    n[2] /= len;
  }

  Vector_3 normal_at(const Location& loc) const {
    double n[3];
    interpolate_normal(loc.face, loc.bary, n);
    return Vector_3(FT(n[0]), FT(n[1]), FT(n[2]));
  }

  FT kappa_at(const Location& loc) const {
    double k = 0;
    for (int i = 0; i < 3; ++i)
      k += loc.bary[i] * CGAL::to_double(kappa[face_vertices[loc.face][i]]);
    return FT(k);
  }
};

} // namespace internal
} // namespace Advancing_front_meshing
} // namespace CGAL

#endif // CGAL_ADVANCING_FRONT_MESHING_INTERNAL_TRIANGLE_MESH_DATA_H
