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
#include <boost/unordered_set.hpp>
#include <CGAL/boost/graph/Euler_operations.h>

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

// The a-posteriori deviation of an output of `remesh()` from its input (`max_error` passes),
// sampled both ways:
//  - output to input: 10 points of each triangle (centroid, edge midpoints, and the points at
//    barycentric (2/3, 1/6, 1/6) and (1/6, 5/12, 5/12) and their rotations) projected onto the
//    input with `surface.project()`;
//  - input to output: every input vertex (the base guidance samples of `surface`, which are
//    the input's vertices) to its nearest output triangle, which gets that distance too (tips
//    and ridges the output cuts off).
// Each triangle keeps its deviation and the point of the input that sets it (its witness).
// `update()` measures again after local changes of the output (`insert_at_deviations()`):
// the changed triangles both ways, and the input vertices whose nearest triangle changed
// against the changed triangles (an upper bound of their distance; the others keep theirs,
// which their unchanged nearest triangle still bounds).
template <class GeomTraits, class Surface, class TriangleMesh>
class Output_deviation {
public:
  typedef typename boost::graph_traits<TriangleMesh>::face_descriptor face_descriptor;
  typedef typename boost::graph_traits<TriangleMesh>::vertex_descriptor vertex_descriptor;
  typedef typename GeomTraits::Point_3 Point_3;
  typedef typename GeomTraits::Vector_3 Vector_3;
  typedef typename GeomTraits::Triangle_3 Triangle_3;

  Output_deviation(const Surface& surface, const TriangleMesh& out)
      : surface_(surface), out_(out) {
    for (face_descriptor f : faces(out_))
      measure_face(f);
    if (is_empty(out_))
      return;
    typedef CGAL::AABB_face_graph_triangle_primitive<TriangleMesh> Primitive;
    typedef CGAL::AABB_tree<CGAL::AABB_traits<GeomTraits, Primitive>> Tree;
    Tree tree(faces(out_).first, faces(out_).second, out_);
    tree.accelerate_distance_queries();
    surface_.base_samples([&](std::size_t, const Point_3& p, double) {
      const auto cp = tree.closest_point_and_primitive(p);
      samples_.push_back(
          Sample{p, cp.second, std::sqrt(CGAL::to_double(CGAL::squared_distance(p, cp.first)))});
    });
    for (const Sample& s : samples_)
      attribute(s);
  }

  double max_deviation() const {
    double m = 0;
    for (const auto& fd : face_)
      m = (std::max)(m, fd.second.d);
    return m;
  }
  // the triangles deviating by more than `delta`, with their witnesses, the worst first
  std::vector<std::pair<face_descriptor, Point_3>> above(double delta) const {
    std::vector<std::pair<double, std::pair<face_descriptor, Point_3>>> v;
    for (const auto& fd : face_)
      if (fd.second.d > delta)
        v.push_back({fd.second.d, {fd.first, fd.second.w}});
    std::sort(v.begin(), v.end(), [](const auto& x, const auto& y) { return x.first > y.first; });
    std::vector<std::pair<face_descriptor, Point_3>> r;
    for (const auto& x : v)
      r.push_back(x.second);
    return r;
  }
  double deviation(face_descriptor f) const {
    const auto it = face_.find(f);
    return it == face_.end() ? 0. : it->second.d;
  }
  // the input vertices farther than `delta` from the output: (point, nearest face, distance)
  template <class F>
  void for_each_far_sample(double delta, F&& f) const {
    for (const Sample& s : samples_)
      if (s.d > delta)
        f(s.p, s.f, s.d);
  }
  // calls f(i, D) for every input vertex i with D the largest deviation of the triangles
  // around its nearest output triangle (those sharing a corner with it)
  template <class F>
  void for_each_local_deviation(F&& f) const {
    boost::unordered_map<vertex_descriptor, double> around;
    around.reserve(num_vertices(out_));
    for (const auto& fd : face_)
      for (auto v : vertices_around_face(halfedge(fd.first, out_), out_)) {
        double& a = around[v];
        a = (std::max)(a, fd.second.d);
      }
    for (std::size_t i = 0; i < samples_.size(); ++i) {
      double D = 0;
      for (auto v : vertices_around_face(halfedge(samples_[i].f, out_), out_))
        D = (std::max)(D, around[v]);
      f(i, D);
    }
  }
  std::array<Point_3, 3> corners(face_descriptor f) const {
    const auto h = halfedge(f, out_);
    // (the map is looked up each time: restoring a copy of the output replaces its arrays)
    const auto vpm = get(CGAL::vertex_point, out_);
    return std::array<Point_3, 3>{{get(vpm, source(h, out_)), get(vpm, target(h, out_)),
                                   get(vpm, target(next(h, out_), out_))}};
  }

  // after local changes: `changed` holds every face that is new or whose corners changed
  template <class FaceRange>
  void update(const FaceRange& changed) {
    boost::unordered_set<face_descriptor> set;
    std::vector<Triangle_3> tri;
    std::vector<face_descriptor> fs;
    for (face_descriptor f : changed)
      if (set.insert(f).second) {
        measure_face(f);
        fs.push_back(f);
        const auto c = corners(f);
        tri.emplace_back(c[0], c[1], c[2]);
      }
    if (fs.empty())
      return;
    for (Sample& s : samples_)
      if (set.count(s.f)) {
        double best = std::numeric_limits<double>::infinity();
        for (std::size_t k = 0; k < fs.size(); ++k) {
          const double d2 = CGAL::to_double(CGAL::squared_distance(s.p, tri[k]));
          if (d2 < best) {
            best = d2;
            s.f = fs[k];
          }
        }
        s.d = std::sqrt(best);
      }
    for (const Sample& s : samples_)
      if (set.count(s.f))
        attribute(s);
  }

  // keeps / restores the measurements (with a copy of the output, to undo local changes)
  void save() {
    saved_face_ = face_;
    saved_samples_ = samples_;
  }
  void restore() {
    face_ = saved_face_;
    samples_ = saved_samples_;
  }

private:
  struct Entry {
    double d = 0;
    Point_3 w;
  };
  struct Sample {
    Point_3 p;
    face_descriptor f;
    double d;
  };
  void measure_face(face_descriptor f) {
    static const double bary[10][3] = {{1. / 3, 1. / 3, 1. / 3}, {0.5, 0.5, 0},
                                       {0, 0.5, 0.5},             {0.5, 0, 0.5},
                                       {2. / 3, 1. / 6, 1. / 6},  {1. / 6, 2. / 3, 1. / 6},
                                       {1. / 6, 1. / 6, 2. / 3},  {1. / 6, 5. / 12, 5. / 12},
                                       {5. / 12, 1. / 6, 5. / 12}, {5. / 12, 5. / 12, 1. / 6}};
    const std::array<Point_3, 3> c = corners(f);
    Entry e;
    e.w = c[0];
    for (const auto& b : bary) {
      const Point_3 p(b[0] * c[0].x() + b[1] * c[1].x() + b[2] * c[2].x(),
                      b[0] * c[0].y() + b[1] * c[1].y() + b[2] * c[2].y(),
                      b[0] * c[0].z() + b[1] * c[1].z() + b[2] * c[2].z());
      Point_3 q;
      Vector_3 n;
      if (surface_.project(p, q, n)) {
        const double dq = std::sqrt(CGAL::to_double(CGAL::squared_distance(p, q)));
        if (dq > e.d) {
          e.d = dq;
          e.w = q;
        }
      }
    }
    face_[f] = e;
  }
  void attribute(const Sample& s) {
    Entry& e = face_[s.f];
    if (s.d > e.d) {
      e.d = s.d;
      e.w = s.p;
    }
  }

  const Surface& surface_;
  const TriangleMesh& out_;
  boost::unordered_map<face_descriptor, Entry> face_, saved_face_;
  std::vector<Sample> samples_, saved_samples_;
};

// the smallest angle (in degrees) of the faces `fs` of `tm`, 180 for none
template <class GeomTraits, class TriangleMesh, class FaceRange>
double smallest_angle_deg(const TriangleMesh& tm, const FaceRange& fs) {
  auto vpm = get(CGAL::vertex_point, tm);
  double m = -1; // the largest cosine
  for (auto f : fs) {
    const auto h = halfedge(f, tm);
    const typename GeomTraits::Point_3 p[3] = {get(vpm, source(h, tm)), get(vpm, target(h, tm)),
                                               get(vpm, target(next(h, tm), tm))};
    for (int i = 0; i < 3; ++i) {
      const auto u = p[(i + 1) % 3] - p[i], v = p[(i + 2) % 3] - p[i];
      const double l = std::sqrt(CGAL::to_double(u.squared_length() * v.squared_length()));
      m = (std::max)(m, l > 0 ? CGAL::to_double(u * v) / l : 1.);
    }
  }
  return m < -0.5 ? 180. : std::acos((std::min)(1., m)) * 180. / CGAL_PI;
}

// The refinement step of `remesh()` with `max_error` = delta after a meshing pass, from the
// measured deviation `dev` of its output: for every triangle deviating by d > delta, samples
// of ideal size eta * 0.9 * e * sqrt(delta / d) (e its shortest edge; the field is l / eta at a
// sample) at its corners and centroid, passed to `add(point, size)`; an input vertex farther
// than delta gets one at itself too. Returns the number of triangles above delta.
template <class Deviation, class Add>
std::size_t shrink_where_deviating(const Deviation& dev, double delta, double eta, Add&& add) {
  typedef typename Deviation::Point_3 Point_3;
  // the field where the triangle is: about its shortest edge (its longest one exceeds the
  // field by up to 1.6 in fills and closings, which are the triangles that deviate most)
  auto shortest_edge = [](const std::array<Point_3, 3>& c) {
    double e2 = std::numeric_limits<double>::infinity();
    for (int i = 0; i < 3; ++i)
      e2 = (std::min)(e2, CGAL::to_double(CGAL::squared_distance(c[i], c[(i + 1) % 3])));
    return std::sqrt(e2);
  };
  dev.for_each_far_sample(delta, [&](const Point_3& p, auto f, double d) {
    add(p, eta * 0.9 * shortest_edge(dev.corners(f)) * std::sqrt(delta / d));
  });
  const auto worst = dev.above(delta);
  for (const auto& fw : worst) {
    const std::array<Point_3, 3> c = dev.corners(fw.first);
    const double L = eta * 0.9 * shortest_edge(c) * std::sqrt(delta / dev.deviation(fw.first));
    for (const Point_3& p : c)
      add(p, L);
    add(CGAL::centroid(c[0], c[1], c[2]), L);
  }
  return worst.size();
}

// The tail repair of `remesh()` with `max_error`: for each (face, point of the input
// farthest from it) of `worst`, in that order, inserts the point into `out` as a vertex (in the
// face when its projection onto the face's plane is well inside, else on the face's edge
// nearest to it), then flips the edges around it (Lawson) where that raises the smaller angle
// of the two triangles and keeps their normals within 30 degrees of the pair's. An insertion
// whose new triangles would turn more than 60 degrees away from the face's normal is skipped,
// and a face touched by an earlier insertion of the same call is skipped too. Returns the
// number of vertices inserted.
template <class GeomTraits, class TriangleMesh, class Project>
std::size_t insert_at_deviations(
    TriangleMesh& out,
    const std::vector<std::pair<typename boost::graph_traits<TriangleMesh>::face_descriptor,
                                typename GeomTraits::Point_3>>& worst,
    Project&& project,
    std::vector<typename boost::graph_traits<TriangleMesh>::face_descriptor>& changed) {
  typedef boost::graph_traits<TriangleMesh> GT;
  typedef typename GT::face_descriptor face_descriptor;
  typedef typename GT::halfedge_descriptor halfedge_descriptor;
  typedef typename GT::vertex_descriptor vertex_descriptor;
  typedef typename GeomTraits::Point_3 Point_3;
  typedef typename GeomTraits::Vector_3 Vector_3;
  auto vpm = get(CGAL::vertex_point, out);
  auto P = [&](vertex_descriptor v) { return get(vpm, v); };
  auto unit_normal = [](const Point_3& a, const Point_3& b, const Point_3& c) {
    const Vector_3 n = CGAL::cross_product(b - a, c - a);
    const double l = std::sqrt(CGAL::to_double(n.squared_length()));
    return l > 0 ? n / l : Vector_3(0, 0, 0);
  };
  auto min_angle_cos = [](const Point_3& a, const Point_3& b, const Point_3& c) {
    // the largest cosine of the three angles (the smallest angle)
    const Point_3 p[3] = {a, b, c};
    double m = -1;
    for (int i = 0; i < 3; ++i) {
      const Vector_3 u = p[(i + 1) % 3] - p[i], v = p[(i + 2) % 3] - p[i];
      const double l = std::sqrt(CGAL::to_double(u.squared_length() * v.squared_length()));
      m = (std::max)(m, l > 0 ? CGAL::to_double(u * v) / l : 1.);
    }
    return m;
  };
  boost::unordered_set<face_descriptor> touched;
  const double cos60 = 0.5, cos30 = std::sqrt(3.) / 2, cos20 = std::cos(CGAL_PI / 9);
  // Lawson flips around the new vertex v: the halfedges opposite v in its faces
  auto flip_around = [&](vertex_descriptor v) {
    std::vector<halfedge_descriptor> stack;
    for (halfedge_descriptor h : halfedges_around_target(halfedge(v, out), out))
      if (!is_border(h, out))
        stack.push_back(next(h, out)); // the edge of face(h) opposite v
    for (int steps = 0; !stack.empty() && steps < 64; ++steps) {
      const halfedge_descriptor h = stack.back(); // a -> b, face (a, b, v)
      stack.pop_back();
      const halfedge_descriptor o = opposite(h, out);
      if (is_border(h, out) || is_border(o, out) || target(next(h, out), out) != v)
        continue;
      const vertex_descriptor a = source(h, out), b = target(h, out),
                              x = target(next(o, out), out);
      if (x == v || halfedge(v, x, out).second)
        continue;
      const Point_3 pa = P(a), pb = P(b), pv = P(v), px = P(x);
      const Vector_3 n1 = unit_normal(pa, pb, pv), n2 = unit_normal(pb, pa, px);
      const Vector_3 m1 = unit_normal(pv, pa, px), m2 = unit_normal(pv, px, pb);
      Vector_3 n = n1 + n2;
      const double nl = std::sqrt(CGAL::to_double(n.squared_length()));
      if (!(nl > 0))
        continue;
      n = n / nl;
      if (!(CGAL::to_double(m1 * n) > cos30 && CGAL::to_double(m2 * n) > cos30))
        continue;
      const double before = (std::max)(min_angle_cos(pa, pb, pv), min_angle_cos(pb, pa, px));
      const double after = (std::max)(min_angle_cos(pv, pa, px), min_angle_cos(pv, px, pb));
      if (!(after < before - 1e-9))
        continue;
      touched.insert(face(o, out));
      const halfedge_descriptor ax = next(o, out), xb = next(ax, out);
      CGAL::Euler::flip_edge(h, out);
      // the new faces (v, a, x) and (v, x, b): their edges opposite v
      stack.push_back(ax);
      stack.push_back(xb);
    }
  };
  // moves v to the projection onto the input of the centroid of its neighbours when that
  // raises the smallest angle around it and turns no face by more than 30 degrees
  auto relax = [&](vertex_descriptor v) {
    for (int iter = 0; iter < 3; ++iter) {
      double sx = 0, sy = 0, sz = 0;
      int k = 0;
      bool border = false;
      for (halfedge_descriptor h : halfedges_around_target(halfedge(v, out), out)) {
        const Point_3 q = P(source(h, out));
        sx += CGAL::to_double(q.x());
        sy += CGAL::to_double(q.y());
        sz += CGAL::to_double(q.z());
        ++k;
        border = border || is_border(h, out) || is_border(opposite(h, out), out);
      }
      if (border || k < 3)
        return;
      Point_3 q;
      Vector_3 nq;
      if (!project(Point_3(sx / k, sy / k, sz / k), q, nq))
        return;
      const Point_3 p = P(v);
      double before = -1, after = -1; // largest cosine: the smallest angle
      bool ok = true;
      for (halfedge_descriptor h : halfedges_around_target(halfedge(v, out), out)) {
        const Point_3 a = P(source(h, out)), b = P(target(next(h, out), out));
        // face (a, v, b)
        before = (std::max)(before, min_angle_cos(a, p, b));
        after = (std::max)(after, min_angle_cos(a, q, b));
        ok = ok && CGAL::to_double(unit_normal(a, q, b) * unit_normal(a, p, b)) > cos30;
      }
      if (!ok || !(after < before - 1e-9))
        return;
      put(vpm, v, q);
      flip_around(v);
    }
  };
  std::size_t inserted = 0;
  for (const auto& fw : worst) {
    const face_descriptor f = fw.first;
    if (touched.count(f))
      continue;
    const Point_3& w = fw.second;
    const halfedge_descriptor h0 = halfedge(f, out);
    const halfedge_descriptor hs[3] = {h0, next(h0, out), next(next(h0, out), out)};
    // corners c[i] = target(hs[i]); the edge opposite c[i] is hs[(i + 2) % 3]... (source
    // of hs[i+1] is c[i]); barycentric coordinates of w's projection onto the plane
    const Point_3 c[3] = {P(target(hs[0], out)), P(target(hs[1], out)), P(target(hs[2], out))};
    const Vector_3 nf = CGAL::cross_product(c[1] - c[0], c[2] - c[0]);
    const double a2 = CGAL::to_double(nf.squared_length());
    if (!(a2 > 0))
      continue;
    double u[3];
    for (int i = 0; i < 3; ++i)
      u[i] = CGAL::to_double(CGAL::cross_product(c[(i + 2) % 3] - c[(i + 1) % 3], w - c[(i + 1) % 3]) * nf) / a2;
    const Vector_3 n = nf / std::sqrt(a2);
    int imin = 0;
    for (int i = 1; i < 3; ++i)
      if (u[i] < u[imin])
        imin = i;
    vertex_descriptor v;
    int imax = 0;
    for (int i = 1; i < 3; ++i)
      if (u[i] > u[imax])
        imax = i;
    // near a corner (or on an edge, near its end): the corner is moved to w instead, where
    // that turns no face around it by more than 30 degrees and leaves its smallest angle at
    // least min(20 degrees, what it was)
    bool near_corner = u[imax] > 0.75;
    if (!near_corner && !(u[imin] > 0.1)) {
      const halfedge_descriptor e = hs[(imin + 2) % 3];
      const Point_3 ea = P(source(e, out)), eb = P(target(e, out));
      const Vector_3 ab = eb - ea;
      const double t = CGAL::to_double((w - ea) * ab) / CGAL::to_double(ab.squared_length());
      if (t < 0.2 || t > 0.8) {
        near_corner = true;
        imax = t < 0.2 ? (imin + 1) % 3 : (imin + 2) % 3;
      }
    }
    if (near_corner) {
      v = target(hs[imax], out);
      bool border = false, ok = true, skip = false;
      double before = -1, after = -1;
      for (halfedge_descriptor h : halfedges_around_target(halfedge(v, out), out)) {
        border = border || is_border(h, out) || is_border(opposite(h, out), out);
        if (is_border(h, out))
          continue;
        skip = skip || (face(h, out) != f && touched.count(face(h, out)));
        const Point_3 a = P(source(h, out)), b = P(target(next(h, out), out)), p = P(v);
        before = (std::max)(before, min_angle_cos(a, p, b));
        after = (std::max)(after, min_angle_cos(a, w, b));
        ok = ok && CGAL::to_double(unit_normal(a, w, b) * unit_normal(a, p, b)) > cos30;
      }
      if (border || skip || !ok || after > (std::max)(before, cos20))
        continue;
      put(vpm, v, w);
      ++inserted; // (moved)
      touched.insert(f);
      flip_around(v);
      for (face_descriptor g : faces_around_target(halfedge(v, out), out))
        if (g != GT::null_face())
          touched.insert(g);
      continue;
    }
    if (u[imin] > 0.1) {
      bool ok = true;
      for (int i = 0; i < 3 && ok; ++i)
        ok = CGAL::to_double(unit_normal(c[i], c[(i + 1) % 3], w) * n) > cos60;
      if (!ok)
        continue;
      const halfedge_descriptor hn = CGAL::Euler::add_center_vertex(h0, out);
      v = target(hn, out);
      put(vpm, v, w);
    } else {
      // the edge opposite corner imin: from c[imin + 1] to c[imin + 2], halfedge hs[imin + 2]
      const halfedge_descriptor e = hs[(imin + 2) % 3];
      const halfedge_descriptor eo = opposite(e, out);
      // a border edge is not split: the new vertex would leave the input's border (corner
      // moves, flips and the relaxation keep off the border too)
      if (is_border(eo, out))
        continue;
      const Point_3 ea = P(source(e, out)), eb = P(target(e, out)), ec = c[imin];
      bool ok = CGAL::to_double(unit_normal(ea, w, ec) * n) > cos60 &&
                CGAL::to_double(unit_normal(w, eb, ec) * n) > cos60;
      if (ok && !is_border(eo, out)) {
        if (touched.count(face(eo, out)))
          continue;
        const Point_3 ex = P(target(next(eo, out), out));
        const Vector_3 ng = unit_normal(eb, ea, ex);
        ok = CGAL::to_double(unit_normal(eb, w, ex) * ng) > cos60 &&
             CGAL::to_double(unit_normal(w, ea, ex) * ng) > cos60;
      }
      if (!ok)
        continue;
      const face_descriptor g = is_border(eo, out) ? GT::null_face() : face(eo, out);
      // split_edge(e): a new vertex between source(e) and target(e), the returned halfedge
      // (in f's boundary) points to it
      const halfedge_descriptor hm = CGAL::Euler::split_edge(e, out);
      v = target(hm, out);
      put(vpm, v, w);
      // f is now a quad a -> v -> b -> c -> a: connect v and c
      CGAL::Euler::split_face(hm, next(next(hm, out), out), out);
      if (g != GT::null_face()) {
        // g is a quad b -> v -> a -> x (through opposite(hm)): connect v and x
        const halfedge_descriptor hg = prev(opposite(hm, out), out); // b -> v
        CGAL::Euler::split_face(hg, next(next(hg, out), out), out);
        touched.insert(g);
      }
    }
    touched.insert(f);
    for (face_descriptor g : faces_around_target(halfedge(v, out), out))
      if (g != GT::null_face())
        touched.insert(g);
    ++inserted;
    flip_around(v);
    relax(v);
    for (face_descriptor g : faces_around_target(halfedge(v, out), out))
      if (g != GT::null_face())
        touched.insert(g);
  }
  changed.assign(touched.begin(), touched.end());
  return inserted;
}

} // namespace internal
} // namespace Advancing_front_meshing
} // namespace CGAL

#endif // CGAL_ADVANCING_FRONT_MESHING_INTERNAL_TRIANGLE_MESH_ERROR_BOUND_H
