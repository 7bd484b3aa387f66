// Copyright (c) 2026 The Advancing_front_meshing project.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s): The Advancing_front_meshing team

#ifndef CGAL_SURFACE_MESH_CROSS_PARAMETERIZATION_INTERNAL_INPUT_LOCATOR_H
#define CGAL_SURFACE_MESH_CROSS_PARAMETERIZATION_INTERNAL_INPUT_LOCATOR_H

#include <CGAL/Surface_mesh_cross_parameterization/Cross_parameterization_error.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/locate.h>
#include <CGAL/boost/graph/iterator.h>

#include <boost/functional/hash.hpp>

#include <algorithm>
#include <array>
#include <cstddef>
#include <unordered_map>
#include <vector>

namespace CGAL {
namespace Surface_mesh_cross_parameterization {
namespace internal {

// Translates locations between a user's input mesh and a mesh that refines it (the final,
// fully refined mesh of a progressive mesh built on a `Consistent_partition`): every face of
// the refined mesh lies inside one input face, and its corners are located in (or on the
// boundary of) that face. Locations are PMP Face_locations (barycentric coordinates w.r.t.
// source(halfedge(f)), target(halfedge(f)), target(next(halfedge(f)))) on both sides.
//
// A point of input face H is located among the refined faces inside H in the barycentric plane
// of H (coordinates (b1, b2)), with the exact orientation predicate of Epick on those doubles;
// a point on a refined edge is assigned to one of the faces sharing it.
template <class InputMesh, class RefinedMesh>
class Input_locator {
public:
  typedef typename boost::graph_traits<InputMesh>::face_descriptor Input_face;
  typedef typename boost::graph_traits<InputMesh>::vertex_descriptor Input_vertex;
  typedef typename boost::graph_traits<InputMesh>::halfedge_descriptor Input_halfedge;
  typedef typename RefinedMesh::Face_index Refined_face;
  typedef typename RefinedMesh::Vertex_index Refined_vertex;
  typedef std::array<double, 3> Coords;
  typedef CGAL::Polygon_mesh_processing::Face_location<InputMesh, double> Input_location;
  typedef std::pair<Refined_face, Coords> Refined_location;

  // `partition` gives, for its refined mesh i, the input location of each refined vertex
  // (`input_location(i, v)`, v indexed like the partition's refined mesh); `full_index(w)` is
  // the partition vertex of the vertex w of `refined` (identity if `refined` is the partition's
  // own refined mesh).
  template <class Partition, class FullIndex>
  Input_locator(const InputMesh& tm, const Partition& partition, std::size_t i,
                const RefinedMesh& refined, const FullIndex& full_index)
      : tm_(&tm), refined_(&refined) {
    typedef typename Partition::vertex_descriptor Partition_vertex;
    std::size_t id = 0;
    for (Input_face f : faces(tm)) {
      face_id_.emplace(f, id++);
      input_faces_.push_back(f);
    }
    in_face_.assign(input_faces_.size(), {});
    corner_coords_.resize(refined.number_of_faces() + refined.number_of_removed_faces());
    host_.assign(corner_coords_.size(), std::size_t(-1));
    for (Refined_face g : refined.faces()) {
      std::array<Input_location, 3> loc;
      int k = 0;
      for (Refined_vertex w : corners(g))
        loc[k++] = partition.input_location(i, Partition_vertex(full_index(w)));
      // the host: the input face holding all three corners (each corner lies in the host or
      // on its boundary, so one of the three location faces is the host unless all three
      // corners are on its boundary; then any face containing all three vertices' supports)
      std::size_t H = std::size_t(-1);
      std::array<Coords, 3> c;
      for (int a = 0; a < 3 && H == std::size_t(-1); ++a) {
        bool ok = true;
        for (int b = 0; b < 3 && ok; ++b)
          ok = express_in(loc[b], loc[a].first, c[b]);
        if (ok && positive(c[0], c[1], c[2]))
          H = face_id_.at(loc[a].first);
      }
      if (H == std::size_t(-1)) {
        // all corners on the boundary of their host: search the faces around the corners
        for (int a = 0; a < 3 && H == std::size_t(-1); ++a)
          for (Input_face f : candidate_faces(loc[a])) {
            bool ok = true;
            for (int b = 0; b < 3 && ok; ++b)
              ok = express_in(loc[b], f, c[b]);
            if (ok && positive(c[0], c[1], c[2])) {
              H = face_id_.at(f);
              break;
            }
          }
      }
      if (H == std::size_t(-1))
        throw Cross_parameterization_error(
            Error_code::MAPPING_FAILED,
            "Input_locator: a refined face lies in no input face (inconsistent refinement)");
      host_[std::size_t(g)] = H;
      corner_coords_[std::size_t(g)] = c;
      in_face_[H].push_back(g);
    }
  }

  // the refined face holding the input location `l`, and the coordinates there
  Refined_location to_refined(const Input_location& l) const {
    const std::size_t H = face_id_.at(l.first);
    const Coords& p = l.second;
    Refined_face best = Refined_face();
    Coords best_c{{0., 0., 0.}};
    double best_min = -1e300;
    for (Refined_face g : in_face_[H]) {
      const std::array<Coords, 3>& c = corner_coords_[std::size_t(g)];
      // exact inside test in the (b1, b2) plane
      bool inside = true;
      for (int k = 0; k < 3 && inside; ++k)
        inside = orientation(c[k], c[(k + 1) % 3], p) != CGAL::NEGATIVE;
      Coords w = solve(c, p);
      const double m = (std::min)({w[0], w[1], w[2]});
      if (inside) {
        clamp(w);
        return Refined_location(g, w);
      }
      if (m > best_min) { // only for round-off: the point is outside every face by a hair
        best_min = m;
        best = g;
        best_c = w;
      }
    }
    clamp(best_c);
    return Refined_location(best, best_c);
  }

  // the input location of the point `l` of the refined mesh
  Input_location to_input(const Refined_location& l) const {
    const std::size_t g = std::size_t(l.first);
    const std::array<Coords, 3>& c = corner_coords_[g];
    Coords r{{0., 0., 0.}};
    for (int k = 0; k < 3; ++k)
      for (int j = 0; j < 3; ++j)
        r[j] += l.second[k] * c[k][j];
    clamp(r);
    return Input_location(input_faces_[host_[g]], r);
  }

  // the input face holding the refined face g, and its corners' coordinates there
  Input_face host(Refined_face g) const { return input_faces_[host_[std::size_t(g)]]; }
  const std::array<Coords, 3>& corner_coordinates(Refined_face g) const {
    return corner_coords_[std::size_t(g)];
  }

private:
  typedef CGAL::Exact_predicates_inexact_constructions_kernel EPICK;

  std::array<Refined_vertex, 3> corners(Refined_face g) const {
    const auto h = refined_->halfedge(g);
    return {{refined_->source(h), refined_->target(h), refined_->target(refined_->next(h))}};
  }
  std::array<Input_vertex, 3> input_corners(Input_face f) const {
    const Input_halfedge h = halfedge(f, *tm_);
    return {{source(h, *tm_), target(h, *tm_), target(next(h, *tm_), *tm_)}};
  }
  // expresses the location l in the face f, if l lies in the closure of f
  bool express_in(const Input_location& l, Input_face f, Coords& out) const {
    if (l.first == f) {
      out = l.second;
      return true;
    }
    const std::array<Input_vertex, 3> from = input_corners(l.first), to = input_corners(f);
    out = Coords{{0., 0., 0.}};
    for (int a = 0; a < 3; ++a) {
      if (l.second[a] == 0.)
        continue;
      int b = 0;
      while (b < 3 && to[b] != from[a])
        ++b;
      if (b == 3)
        return false;
      out[b] = l.second[a];
    }
    return true;
  }
  // the faces around the vertices of the support of l
  std::vector<Input_face> candidate_faces(const Input_location& l) const {
    std::vector<Input_face> r;
    const std::array<Input_vertex, 3> v = input_corners(l.first);
    for (int a = 0; a < 3; ++a) {
      if (l.second[a] == 0.)
        continue;
      for (Input_face f : faces_around_target(halfedge(v[a], *tm_), *tm_))
        if (f != boost::graph_traits<InputMesh>::null_face() &&
            std::find(r.begin(), r.end(), f) == r.end())
          r.push_back(f);
    }
    return r;
  }
  static EPICK::Point_2 plane(const Coords& c) { return EPICK::Point_2(c[1], c[2]); }
  static CGAL::Orientation orientation(const Coords& a, const Coords& b, const Coords& c) {
    return CGAL::orientation(plane(a), plane(b), plane(c));
  }
  static bool positive(const Coords& a, const Coords& b, const Coords& c) {
    return orientation(a, b, c) == CGAL::POSITIVE;
  }
  // barycentric coordinates of p w.r.t. the triangle c (in the (b1, b2) plane)
  static Coords solve(const std::array<Coords, 3>& c, const Coords& p) {
    auto area = [](const Coords& a, const Coords& b, const Coords& d) {
      return (b[1] - a[1]) * (d[2] - a[2]) - (b[2] - a[2]) * (d[1] - a[1]);
    };
    const double A = area(c[0], c[1], c[2]);
    Coords w{{area(p, c[1], c[2]) / A, area(c[0], p, c[2]) / A, 0.}};
    w[2] = 1. - w[0] - w[1];
    return w;
  }
  static void clamp(Coords& w) {
    double s = 0;
    for (double& x : w) {
      x = (std::max)(0., x);
      s += x;
    }
    if (s > 0)
      for (double& x : w)
        x /= s;
  }

  const InputMesh* tm_;
  const RefinedMesh* refined_;
  std::unordered_map<Input_face, std::size_t, boost::hash<Input_face>> face_id_;
  std::vector<Input_face> input_faces_;
  std::vector<std::vector<Refined_face>> in_face_;
  std::vector<std::array<Coords, 3>> corner_coords_;
  std::vector<std::size_t> host_;
};

} // namespace internal
} // namespace Surface_mesh_cross_parameterization
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_CROSS_PARAMETERIZATION_INTERNAL_INPUT_LOCATOR_H
