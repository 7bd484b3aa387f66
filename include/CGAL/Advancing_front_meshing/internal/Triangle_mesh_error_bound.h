// Copyright (c) 2026 The Advancing_front_meshing project.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s): The Advancing_front_meshing team

#ifndef CGAL_ADVANCING_FRONT_MESHING_INTERNAL_TRIANGLE_MESH_ERROR_BOUND_H
#define CGAL_ADVANCING_FRONT_MESHING_INTERNAL_TRIANGLE_MESH_ERROR_BOUND_H

// The error bound `remesh()` reports for a triangle-mesh input.
//
// The a-priori bound of eq. 4.14 (e xi(rho), or its per-triangle form with max_error) assumes
// that the curvature estimate bounds the curvature of the surface at the scale of the output
// edges. A triangle-mesh input is piecewise linear: at creases (fandisk), thin tips and ridges
// narrower than the jet-fitting ring (armadillo's ears and claws), jagged borders
// (elephant-with-holes) or a coarse polyhedron (eight) its geometry varies below the output
// edge length, the 3-ring jet smooths it, and the two-sided Hausdorff distance exceeds that
// bound (armadillo rho 0.5: 0.393% of the diagonal against 0.211%; the farthest input point,
// on the rim of an ear 0.62% thick, is 0.39% from an output triangle whose longest edge is
// 0.94%: 42% of that edge, as if its edges subtended 1.9 rad on the osculating circle
// instead of rho; the 3-ring jet gives kappa = 30 / diagonal there, the distance needs 176).
//
// `error_bound_for_mesh_input()` therefore certifies the a-priori bound against the input:
// certify_one_sided_distance() proves, both ways, that every point of one mesh is within the
// bound of the other one (upper bounds over each triangle from the nearest triangles of its
// corners, by convexity and by the Lipschitz property of the distance, splitting the triangle
// where they are not enough). The a-priori bound is kept when both proofs succeed. When a
// point farther than the bound is found, the a-priori argument does not hold for this input:
// the limit is raised to that point's distance (plus 1%) and the proof goes on, so the result
// is a certified bound within 1% of the largest distance found.

#include <CGAL/AABB_face_graph_triangle_primitive.h>
#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/Kernel/global_functions.h>
#include <CGAL/Polygon_mesh_processing/distance.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/squared_distance_3.h>

#include <boost/unordered_map.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <memory>
#include <vector>

namespace CGAL {
namespace Advancing_front_meshing {
namespace internal {

// A certified upper bound of the one-sided Hausdorff distance from `a` to `b`, `tau` if it holds.
// Every face of `a` is checked with two upper bounds of the distance to `b` over the face,
// from the nearest faces of `b` to its corners (`nearest_b(p)` returns the face of `b`
// nearest to `p`; it is called only for the first corner of each connected component of `a`
// and where a walk over `b` from a neighbour's face ends above `tau`):
//  - convexity: the distance to one triangle of `b` is convex, so over the face it is at
//    most the largest distance of the corners to that triangle (tried for the nearest
//    triangle of each corner);
//  - Lipschitz: the distance is 1-Lipschitz, so over the face it is at most the distance at
//    a corner plus the largest distance from that corner to the others;
// faces where neither is at most the current limit are split into four, down to `max_depth`
// levels. The limit starts at `tau`; a corner or split point farther than it (an exact
// distance, so a lower bound of the one-sided distance) raises it to that distance times
// 1 + `raise`, and the faces already accepted stay accepted. Returns the final limit, an upper
// bound of the one-sided distance within a factor 1 + `raise` of the largest distance found
// when it is above `tau` (exactly `tau` when that is certified), or infinity when the depth
// was not enough. Distances are computed in double with a relative margin of 1e-9.
template <class GeomTraits, class MeshA, class VpmA, class MeshB, class VpmB, class NearestB>
double certify_one_sided_distance(const MeshA& a, VpmA vpm_a, const MeshB& b, VpmB vpm_b,
                                  NearestB&& nearest_b, double tau, double raise = 0.01,
                                  int max_depth = 20) {
  typedef typename GeomTraits::Point_3 Point_3;
  typedef typename GeomTraits::Triangle_3 Triangle_3;
  typedef typename boost::graph_traits<MeshB>::face_descriptor face_b;
  typedef typename boost::graph_traits<MeshA>::vertex_descriptor vertex_a;
  struct Corner {
    Point_3 p;
    face_b f;
    double d; // distance to b
  };
  auto triangle = [&](face_b f) {
    const auto h = halfedge(f, b);
    return Triangle_3(get(vpm_b, source(h, b)), get(vpm_b, target(h, b)),
                      get(vpm_b, target(next(h, b), b)));
  };
  auto nearest = [&](const Point_3& p) {
    const face_b f = nearest_b(p);
    return Corner{p, f, std::sqrt(CGAL::to_double(CGAL::squared_distance(p, triangle(f))))};
  };
  double bound = tau, limit = tau * (1 - 1e-9);
  auto raise_to = [&](const Corner& c) {
    if (c.d > limit) {
      bound = c.d * (1 + raise);
      limit = bound * (1 - 1e-9);
    }
  };
  // Any face of b gives an upper bound of the distance, which is all the certificate needs:
  // a greedy walk from a nearby face over the faces sharing a vertex finds a close one
  // cheaply; the AABB tree answers when the walk ends above `limit` (a violation must be real).
  auto locate = [&](const Point_3& p, face_b hint) {
    Corner c{p, hint, std::sqrt(CGAL::to_double(CGAL::squared_distance(p, triangle(hint))))};
    // faces sharing an edge first; those sharing only a vertex when that is stuck
    for (int step = 0; step < 64 && c.d > 1e-3 * limit; ++step) {
      face_b best = c.f;
      double best_d = c.d;
      for (auto hv : halfedges_around_face(halfedge(c.f, b), b)) {
        const face_b g = face(opposite(hv, b), b);
        if (g == boost::graph_traits<MeshB>::null_face())
          continue;
        const double d = std::sqrt(CGAL::to_double(CGAL::squared_distance(p, triangle(g))));
        if (d < best_d) {
          best_d = d;
          best = g;
        }
      }
      if (best == c.f && c.d > 0.25 * limit)
        for (auto hv : halfedges_around_face(halfedge(c.f, b), b))
          for (auto g : faces_around_target(hv, b)) {
            if (g == boost::graph_traits<MeshB>::null_face() || g == c.f)
              continue;
            const double d = std::sqrt(CGAL::to_double(CGAL::squared_distance(p, triangle(g))));
            if (d < best_d) {
              best_d = d;
              best = g;
            }
          }
      if (best == c.f)
        break;
      c.f = best;
      c.d = best_d;
    }
    if (c.d <= limit)
      return c;
    const Corner e = nearest(p);
    raise_to(e);
    return e;
  };
  // the corners, in breadth-first order over a so that a neighbour's face is the hint
  boost::unordered_map<vertex_a, Corner> corner_of;
  std::vector<vertex_a> queue;
  for (vertex_a root : vertices(a)) {
    if (corner_of.count(root))
      continue;
    const Corner c0 = nearest(get(vpm_a, root));
    raise_to(c0);
    corner_of.emplace(root, c0);
    queue.assign(1, root);
    for (std::size_t k = 0; k < queue.size(); ++k) {
      const vertex_a u = queue[k];
      const face_b hint = corner_of.at(u).f;
      for (auto hv : halfedges_around_target(halfedge(u, a), a)) {
        const vertex_a w = source(hv, a);
        if (corner_of.count(w))
          continue;
        corner_of.emplace(w, locate(get(vpm_a, w), hint));
        queue.push_back(w);
      }
    }
  }
  struct Piece {
    std::array<Corner, 3> c;
    int depth;
  };
  std::vector<Piece> stack;
  bool deep = false;
  for (auto f : faces(a)) {
    const auto h = halfedge(f, a);
    stack.push_back(Piece{{{corner_of.at(source(h, a)), corner_of.at(target(h, a)),
                            corner_of.at(target(next(h, a), a))}},
                          0});
    while (!stack.empty()) {
      const Piece s = stack.back();
      stack.pop_back();
      bool ok = false;
      for (int i = 0; i < 3 && !ok; ++i) {
        double lip = s.c[i].d;
        for (int j = 0; j < 3; ++j)
          if (j != i)
            lip = (std::max)(lip, s.c[i].d + std::sqrt(CGAL::to_double(
                                                 CGAL::squared_distance(s.c[i].p, s.c[j].p))));
        if (lip <= limit) {
          ok = true;
          break;
        }
        bool same = false; // the same triangle was already tried for an earlier corner
        for (int j = 0; j < i; ++j)
          same = same || s.c[j].f == s.c[i].f;
        if (same)
          continue;
        const Triangle_3 t = triangle(s.c[i].f);
        double u = 0;
        for (int j = 0; j < 3 && u <= limit; ++j)
          u = (std::max)(u, j == i ? s.c[i].d
                                   : std::sqrt(CGAL::to_double(
                                         CGAL::squared_distance(s.c[j].p, t))));
        ok = u <= limit;
      }
      if (ok)
        continue;
      if (s.depth >= max_depth) {
        deep = true;
        continue;
      }
      Corner m[3];
      for (int i = 0; i < 3; ++i) {
        m[i] = locate(CGAL::midpoint(s.c[i].p, s.c[(i + 1) % 3].p), s.c[i].f);
      }
      stack.push_back(Piece{{{s.c[0], m[0], m[2]}}, s.depth + 1});
      stack.push_back(Piece{{{m[0], s.c[1], m[1]}}, s.depth + 1});
      stack.push_back(Piece{{{m[2], m[1], s.c[2]}}, s.depth + 1});
      stack.push_back(Piece{{{m[0], m[1], m[2]}}, s.depth + 1});
    }
  }
  return deep ? std::numeric_limits<double>::infinity() : bound;
}

// The bound reported for the remeshing of `in` into `out`: `a_priori` when the two-sided
// Hausdorff distance is certified to be at most `a_priori` (certify_one_sided_distance() both
// ways), else the certified bound those return, at most 1 + `relative_tolerance` times the
// largest distance they found (or, if their splitting is not deep enough somewhere, CGAL's
// bounded-error two-sided Hausdorff distance plus its tolerance, `relative_tolerance` times
// `a_priori`).
template <class GeomTraits, class TriangleMesh, class VertexPointMap>
double error_bound_for_mesh_input(const TriangleMesh& in, VertexPointMap vpm_in,
                                  const TriangleMesh& out, double a_priori,
                                  double relative_tolerance = 0.01) {
  if (is_empty(out) || is_empty(in) || !(a_priori > 0))
    return a_priori;
  typedef typename boost::graph_traits<TriangleMesh>::face_descriptor face_descriptor;
  typedef typename GeomTraits::Point_3 Point_3;
  typedef typename GeomTraits::Triangle_3 Triangle_3;
  auto vpm_out = get(CGAL::vertex_point, out);
  // The nearest face of `m` to a point: a linear scan until it has been needed twice, then an
  // AABB tree (the walks of certify_one_sided_distance() rarely need either).
  auto certify = [a_priori, relative_tolerance](const TriangleMesh& ma, auto vpm_a,
                                                const TriangleMesh& mb, auto vpm_b) {
    typedef CGAL::AABB_face_graph_triangle_primitive<TriangleMesh, decltype(vpm_b)> Primitive;
    typedef CGAL::AABB_tree<CGAL::AABB_traits<GeomTraits, Primitive>> Tree;
    std::unique_ptr<Tree> tree;
    int calls = 0;
    auto nearest = [&](const Point_3& p) {
      if (++calls > 1) {
        if (!tree) {
          tree.reset(new Tree(faces(mb).first, faces(mb).second, mb, vpm_b));
          tree->accelerate_distance_queries();
        }
        return tree->closest_point_and_primitive(p).second;
      }
      face_descriptor best = *faces(mb).first;
      double d2 = std::numeric_limits<double>::infinity();
      for (face_descriptor f : faces(mb)) {
        const auto h = halfedge(f, mb);
        const double d = CGAL::to_double(CGAL::squared_distance(
            p, Triangle_3(get(vpm_b, source(h, mb)), get(vpm_b, target(h, mb)),
                          get(vpm_b, target(next(h, mb), mb)))));
        if (d < d2) {
          d2 = d;
          best = f;
        }
      }
      return best;
    };
    return certify_one_sided_distance<GeomTraits>(ma, vpm_a, mb, vpm_b, nearest, a_priori,
                                                  relative_tolerance);
  };
  const double bound =
      (std::max)(certify(in, vpm_in, out, vpm_out), certify(out, vpm_out, in, vpm_in));
  if (bound < std::numeric_limits<double>::infinity())
    return bound;
  // (the splitting was not deep enough somewhere: CGAL's bounded-error distance instead)
  const double tolerance = relative_tolerance * a_priori;
  namespace PMP = CGAL::Polygon_mesh_processing;
  const double h = PMP::bounded_error_symmetric_Hausdorff_distance<CGAL::Sequential_tag>(
      out, in, tolerance, CGAL::parameters::default_values(),
      CGAL::parameters::vertex_point_map(vpm_in));
  return (std::max)(a_priori, h + tolerance);
}

// The refinement step of `remesh()` with `max_error` = delta (a posteriori, after a meshing
// pass): the two-sided deviation of each output triangle from the input, sampled
//  - output to input: 10 points of the triangle (centroid, edge midpoints, and the points at
//    barycentric (2/3, 1/6, 1/6) and (1/6, 5/12, 5/12) and their rotations) projected onto the
//    input with `surface.project()`;
//  - input to output: every input vertex to its nearest output triangle (AABB tree), which
//    gets that distance too (tips and ridges the output cuts off);
// and, for every triangle deviating by d > delta, samples of ideal size
// eta * 0.9 * e * sqrt(delta / d) (e its shortest edge; the field is l / eta at a sample) at its
// corners and centroid, passed to `add(point, size)`; an input vertex farther than delta gets
// one at itself too. Returns the number of triangles above delta (0: nothing to refine).
template <class GeomTraits, class Surface, class TriangleMesh, class VpmIn, class Add>
std::size_t refine_where_deviating(const Surface& surface, const TriangleMesh& in, VpmIn vpm_in,
                                   const TriangleMesh& out, double delta, double eta, Add&& add) {
  typedef typename boost::graph_traits<TriangleMesh>::face_descriptor face_descriptor;
  typedef typename GeomTraits::Point_3 Point_3;
  typedef typename GeomTraits::Vector_3 Vector_3;
  if (is_empty(out) || !(delta > 0))
    return 0;
  auto vpm = get(CGAL::vertex_point, out);
  boost::unordered_map<face_descriptor, double> deviation;
  auto corners = [&](face_descriptor f) {
    const auto h = halfedge(f, out);
    return std::array<Point_3, 3>{
        {get(vpm, source(h, out)), get(vpm, target(h, out)), get(vpm, target(next(h, out), out))}};
  };
  static const double bary[10][3] = {{1. / 3, 1. / 3, 1. / 3}, {0.5, 0.5, 0},
                                     {0, 0.5, 0.5},             {0.5, 0, 0.5},
                                     {2. / 3, 1. / 6, 1. / 6},  {1. / 6, 2. / 3, 1. / 6},
                                     {1. / 6, 1. / 6, 2. / 3},  {1. / 6, 5. / 12, 5. / 12},
                                     {5. / 12, 1. / 6, 5. / 12}, {5. / 12, 5. / 12, 1. / 6}};
  for (face_descriptor f : faces(out)) {
    const std::array<Point_3, 3> c = corners(f);
    double d = 0;
    for (const auto& b : bary) {
      const Point_3 p(b[0] * c[0].x() + b[1] * c[1].x() + b[2] * c[2].x(),
                      b[0] * c[0].y() + b[1] * c[1].y() + b[2] * c[2].y(),
                      b[0] * c[0].z() + b[1] * c[1].z() + b[2] * c[2].z());
      Point_3 q;
      Vector_3 n;
      if (surface.project(p, q, n))
        d = (std::max)(d, std::sqrt(CGAL::to_double(CGAL::squared_distance(p, q))));
    }
    if (d > delta)
      deviation[f] = d;
  }
  typedef CGAL::AABB_face_graph_triangle_primitive<TriangleMesh> Primitive;
  typedef CGAL::AABB_tree<CGAL::AABB_traits<GeomTraits, Primitive>> Tree;
  Tree tree(faces(out).first, faces(out).second, out);
  tree.accelerate_distance_queries();
  // the field where the triangle is: about its shortest edge (its longest one exceeds the
  // field by up to 1.6 in fills and closings, which are the triangles that deviate most)
  auto shortest_edge = [](const std::array<Point_3, 3>& c) {
    double e2 = std::numeric_limits<double>::infinity();
    for (int i = 0; i < 3; ++i)
      e2 = (std::min)(e2, CGAL::to_double(CGAL::squared_distance(c[i], c[(i + 1) % 3])));
    return std::sqrt(e2);
  };
  for (auto v : vertices(in)) {
    const Point_3 p = get(vpm_in, v);
    const auto cp = tree.closest_point_and_primitive(p);
    const double d = std::sqrt(CGAL::to_double(CGAL::squared_distance(p, cp.first)));
    if (!(d > delta))
      continue;
    double& dv = deviation[cp.second];
    dv = (std::max)(dv, d);
    add(p, eta * 0.9 * shortest_edge(corners(cp.second)) * std::sqrt(delta / d));
  }
  for (const auto& fd : deviation) {
    const std::array<Point_3, 3> c = corners(fd.first);
    const double L = eta * 0.9 * shortest_edge(c) * std::sqrt(delta / fd.second);
    for (const Point_3& p : c)
      add(p, L);
    add(CGAL::centroid(c[0], c[1], c[2]), L);
  }
  return deviation.size();
}

} // namespace internal
} // namespace Advancing_front_meshing
} // namespace CGAL

#endif // CGAL_ADVANCING_FRONT_MESHING_INTERNAL_TRIANGLE_MESH_ERROR_BOUND_H
