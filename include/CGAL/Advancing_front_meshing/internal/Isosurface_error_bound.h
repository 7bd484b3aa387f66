// Copyright (c) 2026 The Advancing_front_meshing project.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s): The Advancing_front_meshing team

#ifndef CGAL_ADVANCING_FRONT_MESHING_INTERNAL_ISOSURFACE_ERROR_BOUND_H
#define CGAL_ADVANCING_FRONT_MESHING_INTERNAL_ISOSURFACE_ERROR_BOUND_H

// Error bounds of a mesh of the level set S = {f = a} of an `IsosurfaceField` (mesh_isosurface()).
//
// 1. The a-priori bound (isosurface_a_priori_error_bound()). Eq. 4.14 of the reference,
//    e_max xi(rho), assumes that every edge subtends at most rho on the osculating circle,
//    e kappa <= 2 sin(rho/2). Where the guidance field is clamped by the minimum edge length this
//    fails: on skull_2.9.inr (minimum edge = one voxel) the level set has radii of curvature of
//    1-2 units against 3.65-unit edges, e kappa reaches 2-6 and the measured distance (0.52% of
//    the diagonal) exceeded e_max xi(rho) (0.25%). So each triangle T (longest edge e, smallest
//    enclosing circle of radius r <= e/sqrt(3)) gets
//      B(e, k) = (1 - sqrt(1 - r^2 k^2)) / k     if r k < 1,     e / sqrt(3) otherwise,
//    with k the largest certified curvature bound of the octree leaves near T (the depth under T
//    of a sphere of radius 1/k through its vertices: at the circumcentre if T is not obtuse, at
//    the midpoint of the longest edge otherwise; for the equilateral triangle this is the text's
//    (1 - sqrt(1 - e^2 k^2 / 3)) / k; the second case is the covering radius of T: every point
//    of T is within e/sqrt(3) of a vertex, which lies on S, whatever the curvature), plus the
//    largest first-order distance |f - a| / |grad f| of its vertices. Near T: leaves meeting the
//    bounding box of T grown by m + the largest first-order distance of its vertices, first with
//    m = e/sqrt(3), then with m = the bound found, until it no longer decreases (the surface
//    within b of T has curvature <= k, whose bound is b). A leaf without a certified curvature
//    bound (uncertified, or certified by the minimum size alone) counts as
//    infinite curvature. The leaves are kept in a bounding-box hierarchy whose nodes hold the
//    largest kappa below them (Octree_leaf_tree). This bound is a model (an osculating sphere
//    through the vertices; it fails e.g. for two parallel sheets closer than the triangle), and
//    the text's e_max xi(rho) is not used at all (it is no bound where e kappa > 2 sin(rho/2)).
//
//    The one-sheet certificate (with `prove`; mesh_isosurface() runs it with
//    certify_error_bound(true)) proves a bound of the mesh-to-surface side where it holds. Let
//    w be the unit normal of T, N the box of T grown by m, k the largest curvature bound of the
//    leaves meeting N, and suppose that interval enclosures of grad f (over the root cells
//    meeting N, then over their parts of the boxes of the four midpoint sub-triangles of T
//    grown by m, whose union contains the prism below) give grad f . w >= D > 0 and
//    |grad f x w| / (grad f . w) <= T. Then:
//    - f is increasing along w in N: each vertex v has a point of S on the line v + t w within
//      |t| <= h_v = |f(v) - a| / D (|f(v) - a| enclosed by intervals), if h_v + s < m (s: the
//      distance of the vertices to the plane through v0 normal to w, a rounding residual);
//    - where the level set in N is a graph t = h(x) along w over the plane of T, |grad h| <= T,
//      and its normal curvature kappa_n = h_uu / (W (1 + (grad h . u)^2)), W = sqrt(1 +
//      |grad h|^2), gives |h_uu| <= K = k (1 + T^2)^(3/2) in every unit direction u;
//    - from v0, where the slope is at most Tv (the same enclosure over the box of radius h_v + s
//      about v0), |h| <= h_v + s + Tv e + K e^2 / 2 along every segment of T from v0 as long as
//      the graph exists; if that is below m the graph cannot leave the prism T x [-m, m] (in N),
//      so by continuity (the root along w is unique in N and depends continuously on x) it exists
//      over all of T (T is star-shaped from v0);
//    - the linear interpolation of h at the vertices then errs by at most K rho^2 / 2 (Taylor's
//      formula with integral remainder summed with the barycentric weights l_i: the error at x is
//      at most K/2 sum_i l_i |v_i - x|^2 = K/2 (sum_i l_i |v_i - q|^2 - |x - q|^2) <= K rho^2 / 2
//      for any q with rho >= max_i |v_i - q|, computed with intervals; f only C^1 across the root
//      cells is enough, h'' being bounded on each piece);
//    so dist(x, S) <= |h(x)| + s <= max h_v + 2 s + K rho^2 / 2 for every x of T. Once the
//    roots of the vertices are proved (first step), max h_v + e / sqrt(3) is a proof too (every
//    point of T is within e / sqrt(3) of a vertex): it is used where it is smaller or where no
//    curvature bound is known near T. Where the
//    model's bound is the covering radius, e / sqrt(3) + the largest certified distance of the
//    vertices (Isosurface_distance_certifier::point_distance(), computed once per vertex) is the
//    proof, without the box N. m starts at the vertex part plus e^2 k and grows to the need found,
//    up to three tries. The proved bound (Isosurface_triangle_bound::proved_bound) is reported
//    next to the model's (which stays `bound`, the one the error target refines against): it is
//    above the model's by the factor (1 + T^2)^(3/2) and the radius about q.
//
// 2. The certified a-posteriori distance (certified_isosurface_distance()): a proved upper bound
//    of max_{x in mesh} dist(x, S) (one-sided: mesh to surface), by interval arithmetic. Each
//    triangle is split in barycentric space (exact dyadic coordinates; pieces are enclosed in
//    interval coordinates, so the pieces cover the triangle exactly). For a piece P:
//    - an enclosure of f - a over P by the Taylor form about a point c: f(c) + grad f(c).(x - c)
//      (affine: its range over the triangle P is the hull of the values at P's vertices) plus
//      (x - c)^T H (x - c) / 2 with H enclosed over a box N containing P (valid for a C^1 field
//      that is piecewise C^2, as the concept requires: the integral form of the remainder);
//      |f - a| <= F on P;
//    - a unit direction u (the gradient at c, with the components along the axes where N would
//      leave the domain removed) and D = min over N of grad f . u > 0, with N the box of the
//      segments x + t u, x in P, |t| <= r. If F / D <= r, then for every x in P the function
//      t -> f(x + t u) - a is increasing at rate >= D on [-r, r] and changes sign within
//      |t| <= F / D, so dist(x, S) <= |u| F / D (the point reached lies in N, inside the domain);
//    - or the covering bound: min over the vertices v of T of (max over P's vertices q of
//      |q - v|) + dist(v, S), with dist(v, S) certified as above for the point v.
//    A max-heap over the pieces of all triangles (branch and bound on the maximum) splits the
//    worst piece into four until it is within 1% of the largest first-order distance
//    |f - a| / |grad f| seen at a piece centre or vertex, or cannot be split further (depth or
//    budget): the result is the bound of the worst piece, a proved upper bound.
//    The surface-to-mesh side is not bounded (a part of S far from every triangle would not be
//    seen); mesh_isosurface()'s topology guarantees (every component seeded, isotopic boundary
//    loops) are what covers it.
//
// Everything in this file except the a-priori bound runs in round-upward mode.

#include <CGAL/Advancing_front_meshing/internal/Certified_sampling.h>
#include <CGAL/Advancing_front_meshing/internal/Interval_bounds.h>

#include <CGAL/Bbox_3.h>
#include <CGAL/FPU.h>
#include <CGAL/Interval_nt.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/properties.h>

#include <boost/container_hash/hash.hpp>
#include <boost/graph/graph_traits.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <limits>
#include <queue>
#include <type_traits>
#include <unordered_map>
#include <utility>
#include <vector>

namespace CGAL {
namespace Advancing_front_meshing {
namespace internal {

// ------------------------------------------------------------------------- a-priori bound

// B(e, k) above: the per-triangle bound for longest edge e, smallest enclosing radius r
// (<= e / sqrt(3)) and curvature bound k (k may be infinite); round-to-nearest mode, with a
// relative margin of a few ulps. The sagitta uses r: a sphere of radius 1/k through the three
// vertices is deepest under the triangle at the centre of its circumcircle (radius r) if the
// triangle is not obtuse, else at the midpoint of the longest edge, a chord of length e = 2r of
// a circle of the sphere; either way the depth is (1 - sqrt(1 - r^2 k^2)) / k, which is the
// text's (1 - sqrt(1 - e^2 k^2 / 3)) / k for the equilateral triangle (r = e / sqrt(3)). Where
// r k >= 1 the covering radius e / sqrt(3) is used.
inline double triangle_sagitta_bound(double e, double r, double k) {
  const double cover = e / std::sqrt(3.);
  if (!(k < std::numeric_limits<double>::infinity()))
    return cover;
  if (!(k > 0))
    return 0.;
  r = (std::min)(r, cover);
  const double a = r * r * k * k;
  if (!(a < 1))
    return cover;
  // 1 - sqrt(1 - a) = a / (1 + sqrt(1 - a)) without cancellation
  return (std::min)(cover, r * r * k / (1. + std::sqrt(1. - a)) * (1 + 1e-12));
}

// the bound above for an equilateral triangle (r = e / sqrt(3))
inline double triangle_sagitta_bound(double e, double k) {
  return triangle_sagitta_bound(e, e / std::sqrt(3.), k);
}

// the radius of the smallest circle enclosing the triangle (p0, p1, p2): half the longest edge if
// the triangle is right or obtuse, else its circumradius; round-to-nearest mode, rounded up by a
// relative 1e-12 (degenerate triangles: half the longest edge)
inline double enclosing_radius(const std::array<double, 3>& p0, const std::array<double, 3>& p1,
                               const std::array<double, 3>& p2) {
  const std::array<double, 3>* p[3] = {&p0, &p1, &p2};
  double l2[3]; // l2[i]: squared length of the edge opposite p[i]
  for (int i = 0; i < 3; ++i) {
    const std::array<double, 3>& a = *p[(i + 1) % 3];
    const std::array<double, 3>& b = *p[(i + 2) % 3];
    l2[i] = 0;
    for (int d = 0; d < 3; ++d)
      l2[i] += (a[d] - b[d]) * (a[d] - b[d]);
  }
  const double m = (std::max)({l2[0], l2[1], l2[2]});
  const double half = 0.5 * std::sqrt(m) * (1 + 1e-12);
  if (m >= l2[0] + l2[1] + l2[2] - m) // right or obtuse (by the law of cosines)
    return half;
  // circumradius R = abc / (4 area), 16 area^2 = 2(a2 b2 + b2 c2 + c2 a2) - (a4 + b4 + c4)
  const double a16 = 2 * (l2[0] * l2[1] + l2[1] * l2[2] + l2[2] * l2[0]) -
                     (l2[0] * l2[0] + l2[1] * l2[1] + l2[2] * l2[2]);
  if (!(a16 > 0))
    return half;
  const double R = std::sqrt(l2[0] * l2[1] * l2[2] / a16) * (1 + 1e-12);
  return (std::max)(half, R);
}

// the centre of the smallest circle enclosing the triangle (p0, p1, p2): its circumcentre if it
// is acute, else the midpoint of its longest edge (also for degenerate triangles); round-to-nearest
// mode, approximate (the one-sheet certificate measures the radius about it with intervals)
inline std::array<double, 3> enclosing_centre(const std::array<double, 3>& p0,
                                              const std::array<double, 3>& p1,
                                              const std::array<double, 3>& p2) {
  const std::array<double, 3>* p[3] = {&p0, &p1, &p2};
  double l2[3]; // l2[i]: squared length of the edge opposite p[i]
  for (int i = 0; i < 3; ++i) {
    l2[i] = 0;
    for (int d = 0; d < 3; ++d)
      l2[i] += ((*p[(i + 1) % 3])[d] - (*p[(i + 2) % 3])[d]) *
               ((*p[(i + 1) % 3])[d] - (*p[(i + 2) % 3])[d]);
  }
  const int i = l2[0] >= l2[1] && l2[0] >= l2[2] ? 0 : l2[1] >= l2[2] ? 1 : 2;
  std::array<double, 3> mid;
  for (int d = 0; d < 3; ++d)
    mid[d] = 0.5 * ((*p[(i + 1) % 3])[d] + (*p[(i + 2) % 3])[d]);
  if (l2[i] >= l2[0] + l2[1] + l2[2] - l2[i]) // right or obtuse
    return mid;
  std::array<double, 3> a, b;
  for (int d = 0; d < 3; ++d) {
    a[d] = p1[d] - p0[d];
    b[d] = p2[d] - p0[d];
  }
  auto cross = [](const std::array<double, 3>& x, const std::array<double, 3>& y) {
    return std::array<double, 3>{
        {x[1] * y[2] - x[2] * y[1], x[2] * y[0] - x[0] * y[2], x[0] * y[1] - x[1] * y[0]}};
  };
  const std::array<double, 3> n = cross(a, b);
  const double n2 = n[0] * n[0] + n[1] * n[1] + n[2] * n[2];
  if (!(n2 > 0))
    return mid;
  const double a2 = a[0] * a[0] + a[1] * a[1] + a[2] * a[2];
  const double b2 = b[0] * b[0] + b[1] * b[1] + b[2] * b[2];
  const std::array<double, 3> u = cross(b, n), v = cross(n, a);
  std::array<double, 3> c;
  for (int d = 0; d < 3; ++d)
    c[d] = p0[d] + (a2 * u[d] + b2 * v[d]) / (2 * n2);
  return c;
}

// The octree leaves (box, kappa, whether kappa is a bound, whether the leaf's ideal size is
// clamped by the minimum size) in a bounding-box hierarchy whose nodes keep the largest kappa
// and the two flags of their subtree, for the box queries of the a-priori bound: a query box that
// contains a node takes the node's summary without visiting its leaves.
class Octree_leaf_tree {
public:
  struct Item {
    CGAL::Bbox_3 box;
    double kappa;
    bool is_bound, is_clamped;
  };
  // the summary of the leaves meeting a box
  struct Summary {
    bool found = false;       // some leaf meets the box
    bool any_unbound = false; // some leaf meeting it has no certified curvature bound
    bool any_clamped = false; // some leaf meeting it is clamped (or has no bound)
    double kappa = 0;         // the largest kappa of those leaves
    void add(double k, bool bound, bool clamped) {
      found = true;
      any_unbound = any_unbound || !bound;
      any_clamped = any_clamped || clamped;
      kappa = (std::max)(kappa, k);
    }
  };

  explicit Octree_leaf_tree(std::vector<Item> items) : items_(std::move(items)) {
    if (!items_.empty()) {
      nodes_.reserve(2 * items_.size() / 4 + 2);
      build(0, items_.size());
    }
  }

  Summary query(const CGAL::Bbox_3& q) const {
    Summary s;
    if (nodes_.empty())
      return s;
    std::size_t stack[128];
    std::size_t top = 0;
    stack[top++] = 0;
    while (top > 0) {
      const Node& n = nodes_[stack[--top]];
      if (!meets(n.box, q))
        continue;
      if (contains(q, n.box)) {
        s.found = true;
        s.any_unbound = s.any_unbound || n.any_unbound;
        s.any_clamped = s.any_clamped || n.any_clamped;
        s.kappa = (std::max)(s.kappa, n.kappa);
      } else if (n.left == npos) {
        for (std::size_t i = n.begin; i < n.end; ++i)
          if (meets(items_[i].box, q))
            s.add(items_[i].kappa, items_[i].is_bound, items_[i].is_clamped);
      } else {
        CGAL_assertion(top + 2 <= 128);
        stack[top++] = n.left;
        stack[top++] = n.right;
      }
      if (s.any_unbound) // the curvature is then unknown whatever the other leaves are
        break;
    }
    return s;
  }

private:
  static constexpr std::size_t npos = std::size_t(-1);
  struct Node {
    CGAL::Bbox_3 box;
    double kappa;
    bool any_unbound, any_clamped;
    std::size_t left, right, begin, end;
  };
  static bool meets(const CGAL::Bbox_3& a, const CGAL::Bbox_3& b) {
    for (int d = 0; d < 3; ++d)
      if (a.min(d) > b.max(d) || a.max(d) < b.min(d))
        return false;
    return true;
  }
  static bool contains(const CGAL::Bbox_3& outer, const CGAL::Bbox_3& inner) {
    for (int d = 0; d < 3; ++d)
      if (inner.min(d) < outer.min(d) || inner.max(d) > outer.max(d))
        return false;
    return true;
  }
  // the node of items [b, e) (depth <= ~log2(n): median splits)
  std::size_t build(std::size_t b, std::size_t e) {
    const std::size_t id = nodes_.size();
    nodes_.push_back(Node{items_[b].box, 0., false, false, npos, npos, b, e});
    CGAL::Bbox_3 box = items_[b].box;
    double k = 0;
    bool ub = false, cl = false;
    double clo[3] = {std::numeric_limits<double>::max(), std::numeric_limits<double>::max(),
                     std::numeric_limits<double>::max()};
    double chi[3] = {-clo[0], -clo[1], -clo[2]};
    for (std::size_t i = b; i < e; ++i) {
      box += items_[i].box;
      k = (std::max)(k, items_[i].kappa);
      ub = ub || !items_[i].is_bound;
      cl = cl || items_[i].is_clamped;
      for (int d = 0; d < 3; ++d) {
        const double c = 0.5 * (items_[i].box.min(d) + items_[i].box.max(d));
        clo[d] = (std::min)(clo[d], c);
        chi[d] = (std::max)(chi[d], c);
      }
    }
    nodes_[id].box = box;
    nodes_[id].kappa = k;
    nodes_[id].any_unbound = ub;
    nodes_[id].any_clamped = cl;
    if (e - b <= 4)
      return id;
    int axis = 0;
    for (int d = 1; d < 3; ++d)
      if (chi[d] - clo[d] > chi[axis] - clo[axis])
        axis = d;
    const std::size_t mid = b + (e - b) / 2;
    std::nth_element(items_.begin() + b, items_.begin() + mid, items_.begin() + e,
                     [axis](const Item& x, const Item& y) {
                       return x.box.min(axis) + x.box.max(axis) < y.box.min(axis) + y.box.max(axis);
                     });
    const std::size_t l = build(b, mid);
    const std::size_t r = build(mid, e);
    nodes_[id].left = l;
    nodes_[id].right = r;
    return id;
  }
  std::vector<Item> items_;
  std::vector<Node> nodes_;
};

template <class Field>
class Isosurface_distance_certifier;

/// the result of isosurface_a_priori_error_bound()
struct Isosurface_a_priori_bound {
  double bound = 0;                      // max over the triangles of their bound
  std::size_t clamped_faces = 0;         // triangles near a leaf whose ideal size is clamped
  std::size_t covering_radius_faces = 0; // triangles bounded by e / sqrt(3) (no curvature bound)
  double unclamped_bound = 0;            // max over the triangles that are not clamped
  std::size_t proved_faces = 0;          // triangles whose one-sheet certificate held
  double proved_bound = 0;               // max over those of their proved bound
  double unproved_bound = 0;             // max over the others of their bound (0: none)
};

// proved facts about a vertex p of a mesh (Isosurface_a_priori_accumulator::vertex_proof()):
// upper bounds of |f(p) - a| and of dist(p, S) (infinite: unknown)
struct Isosurface_vertex_proof {
  double value = std::numeric_limits<double>::infinity();
  double distance = std::numeric_limits<double>::infinity();
};

// the bound of one triangle (Isosurface_a_priori_accumulator::add_triangle())
struct Isosurface_triangle_bound {
  double bound = 0;         // the a-priori bound of the triangle (curvature part + vertex part)
  double kappa = 0;         // the curvature bound it uses (infinite: none)
  double edge = 0;          // its longest edge
  double radius = 0;        // the radius of its smallest enclosing circle
  double offset = 0;        // the vertex part of `bound` (the first-order distance of the vertices)
  bool clamped = false;     // near a leaf whose ideal size is clamped (or without a bound)
  bool covering = false;    // bounded by the covering radius
  bool proved = false;      // the one-sheet certificate held (see the top of the file)
  double proved_bound = -1; // then: a proved bound of the distance from the triangle to S
};

// The a-priori bound of the top of this file, one triangle at a time (the streaming tools feed it
// as the triangles come). `surface` is an Isosurface_surface; `rho`, `min_size` and `max_error`
// (0: none) are those given to the guidance field; `prove`: run the one-sheet certificate on
// every triangle. Round-to-nearest mode.
template <class Surface>
class Isosurface_a_priori_accumulator {
public:
  typedef typename Surface::Octree_leaf Leaf;
  typedef std::decay_t<decltype(std::declval<const Surface&>().field())> Field;
  Isosurface_a_priori_accumulator(const Surface& surface, double rho, double min_size,
                                  double max_error, bool prove = false)
      : surface_(surface), size_factor_(2. * std::sin(rho / 2.)), min_size_(min_size),
        max_error_(max_error), prove_(prove), tree_(items(surface.octree_leaves())),
        cert_(surface.field(), surface.isovalue()) {}

  // the triangle (p0, p1, p2), its vertices' distances and values computed
  Isosurface_triangle_bound add_triangle(const std::array<double, 3>& p0,
                                         const std::array<double, 3>& p1,
                                         const std::array<double, 3>& p2) {
    const std::array<Isosurface_vertex_proof, 3> vp = {
        {vertex_proof(p0), vertex_proof(p1), vertex_proof(p2)}};
    const Isosurface_triangle_bound t =
        triangle_bound(p0, p1, p2, distance(p0), distance(p1), distance(p2), &vp);
    add(t);
    return t;
  }
  // the bound of the triangle (p0, p1, p2), not accumulated, with the first-order distances d0,
  // d1, d2 of its vertices to the level set (distance() of each) and, for the one-sheet
  // certificate, the vertices' proofs (vertex_proof() of each; none: no proof is attempted); a
  // mesh shares them between its triangles
  Isosurface_triangle_bound
  triangle_bound(const std::array<double, 3>& p0, const std::array<double, 3>& p1,
                 const std::array<double, 3>& p2, double d0, double d1, double d2,
                 const std::array<Isosurface_vertex_proof, 3>* vp = nullptr) const {
    const std::array<double, 3>* p[3] = {&p0, &p1, &p2};
    double e2 = 0;
    for (int i = 0; i < 3; ++i) {
      double s = 0;
      for (int a = 0; a < 3; ++a)
        s += ((*p[i])[a] - (*p[(i + 1) % 3])[a]) * ((*p[i])[a] - (*p[(i + 1) % 3])[a]);
      e2 = (std::max)(e2, s);
    }
    const double dv = (std::max)({0., d0, d1, d2});
    const double e = std::sqrt(e2);
    const double r = enclosing_radius(p0, p1, p2);
    const double cover = e / std::sqrt(3.);
    // the curvature bound of the leaves meeting the box of the triangle grown by m: first by
    // the covering radius (no part of S farther from the triangle can matter), then by the bound
    // found, until it no longer decreases (the greatest fixed point below the covering radius:
    // the surface within b of the triangle has curvature <= k(b + dv), whose bound is b)
    bool clamped = false;
    double b = (std::numeric_limits<double>::max)(), kb = 0;
    for (int pass = 0; pass < 8; ++pass) {
      const double m = (pass == 0 ? cover : b) + dv;
      const Octree_leaf_tree::Summary s = tree_.query(grown_box(p, m));
      const double k = !s.found || s.any_unbound ? inf() : s.kappa;
      const double bk = triangle_sagitta_bound(e, r, k);
      if (!(bk < b))
        break;
      b = bk;
      kb = k;
      clamped = s.any_clamped;
    }
    Isosurface_triangle_bound t;
    t.bound = b + dv;
    t.offset = dv;
    t.kappa = kb;
    t.edge = e;
    t.radius = r;
    t.clamped = clamped;
    t.covering = !(b < cover);
    if (prove_ && vp != nullptr)
      prove(p, *vp, e, kb, t);
    return t;
  }
  // accumulates the bound of one triangle (from triangle_bound(), `clamped` possibly set by the
  // caller)
  void add(const Isosurface_triangle_bound& t) {
    if (t.covering)
      ++r_.covering_radius_faces;
    if (t.clamped) {
      ++r_.clamped_faces;
      clamped_bound_ = (std::max)(clamped_bound_, t.bound);
    } else {
      free_bound_ = (std::max)(free_bound_, t.bound);
    }
    if (t.proved) {
      ++r_.proved_faces;
      r_.proved_bound = (std::max)(r_.proved_bound, t.proved_bound);
    } else {
      r_.unproved_bound = (std::max)(r_.unproved_bound, t.bound);
    }
  }
  // the first-order distance |f - a| / |grad f| of p to the level set (0 where not finite)
  double distance(const std::array<double, 3>& p) const {
    const double d = surface_.distance_estimate(typename Surface::Point_3(p[0], p[1], p[2]));
    return std::isfinite(d) ? d : 0.;
  }
  // proved upper bounds of |f(p) - a| and of dist(p, S) (infinite outside the domain, where the
  // enclosures fail, or without `prove`)
  Isosurface_vertex_proof vertex_proof(const std::array<double, 3>& p) const {
    Isosurface_vertex_proof r;
    if (!prove_)
      return r;
    const CGAL::Bbox_3& dom = surface_.domain();
    for (int a = 0; a < 3; ++a)
      if (!(p[a] >= dom.min(a) && p[a] <= dom.max(a)))
        return r;
    CGAL::Protect_FPU_rounding<true> upward;
    r.value = cert_.value_magnitude(p);
    r.distance = cert_.point_distance(p);
    return r;
  }
  // the result: the largest bound of the triangles (the text's e_max xi(rho), eq. 4.14, is not
  // used: it is no bound where its premise e kappa <= 2 sin(rho/2) fails, see the top of the file)
  Isosurface_a_priori_bound result() const {
    Isosurface_a_priori_bound r = r_;
    r.unclamped_bound = free_bound_;
    r.bound = (std::max)(clamped_bound_, free_bound_);
    return r;
  }

private:
  static double inf() { return std::numeric_limits<double>::infinity(); }
  // the box of the triangle p grown by m (and by a relative 1e-12, so that the rounding of the
  // bounds never shrinks it); round-to-nearest mode
  static CGAL::Bbox_3 grown_box(const std::array<double, 3>* const p[3], double m) {
    double lo[3], hi[3];
    for (int a = 0; a < 3; ++a) {
      lo[a] = (std::min)({(*p[0])[a], (*p[1])[a], (*p[2])[a]});
      hi[a] = (std::max)({(*p[0])[a], (*p[1])[a], (*p[2])[a]});
      const double g = m * (1 + 1e-12) + 1e-12 * (std::max)(std::abs(lo[a]), std::abs(hi[a]));
      lo[a] -= g;
      hi[a] += g;
    }
    return CGAL::Bbox_3(lo[0], lo[1], lo[2], hi[0], hi[1], hi[2]);
  }

  // cert_.slope_bounds() with the sharper enclosures over the union of the boxes of the four
  // triangles of the midpoint subdivision of p, each grown by m: it contains the prism of the
  // triangle and of its points within m along any unit vector, and its boxes are smaller than
  // the box of the triangle (the enclosures of the gradient are then tighter). Round-upward mode.
  bool split_slope_bounds(const std::array<double, 3>* const p[3], double m,
                          const std::array<double, 3>& u, double& D, double& T) const {
    std::array<double, 3> mid[3];
    for (int i = 0; i < 3; ++i)
      for (int a = 0; a < 3; ++a)
        mid[i][a] = 0.5 * ((*p[i])[a] + (*p[(i + 1) % 3])[a]); // within an ulp (upward mode)
    const std::array<double, 3>* sub[4][3] = {{p[0], &mid[0], &mid[2]},
                                              {&mid[0], p[1], &mid[1]},
                                              {&mid[2], &mid[1], p[2]},
                                              {&mid[0], &mid[1], &mid[2]}};
    D = inf();
    T = 0;
    for (int j = 0; j < 4; ++j) {
      double lo[3], hi[3];
      for (int a = 0; a < 3; ++a) {
        const double smin = (std::min)({(*sub[j][0])[a], (*sub[j][1])[a], (*sub[j][2])[a]});
        const double smax = (std::max)({(*sub[j][0])[a], (*sub[j][1])[a], (*sub[j][2])[a]});
        // grown by m plus a relative margin, as grown_box(): the rounded midpoints make the
        // four triangles cover T only up to an ulp of the coordinates
        const double g = m * (1 + 1e-12) + 1e-12 * (std::max)(std::abs(smin), std::abs(smax));
        lo[a] = -(-smin + g);
        hi[a] = smax + g;
      }
      double d, t;
      if (!cert_.slope_bounds(CGAL::Bbox_3(lo[0], lo[1], lo[2], hi[0], hi[1], hi[2]), u, d, t,
                              true))
        return false;
      D = (std::min)(D, d);
      T = (std::max)(T, t);
    }
    return true;
  }

  // The one-sheet certificate (see the top of the file): on success t.proved is set and
  // t.proved_bound is the proved bound. w: proved bounds of |f - a| at the vertices; kb: the
  // curvature bound of the model.
  void prove(const std::array<double, 3>* const p[3],
             const std::array<Isosurface_vertex_proof, 3>& vp, double e, double kb,
             Isosurface_triangle_bound& t) const {
    typedef Interval_nt_advanced I;
    if (t.covering) {
      // the model's bound is the covering radius: every point of T is within e / sqrt(3) of a
      // vertex, and each vertex within its proved distance of S
      const double dmax = (std::max)({vp[0].distance, vp[1].distance, vp[2].distance});
      if (!(dmax < inf()))
        return;
      CGAL::Protect_FPU_rounding<true> upward;
      double el = 0;
      for (int i = 0; i < 3; ++i) {
        I s2(0);
        for (int a = 0; a < 3; ++a)
          s2 += CGAL::square(I((*p[i])[a]) - (*p[(i + 1) % 3])[a]);
        el = (std::max)(el, CGAL::sqrt(s2).sup());
      }
      t.proved_bound = (I(el) / CGAL::sqrt(I(3)) + dmax).sup();
      t.proved = true;
      return;
    }
    const std::array<double, 3> w = {{vp[0].value, vp[1].value, vp[2].value}};
    if (!((std::max)({w[0], w[1], w[2]}) < inf()))
      return;
    // the unit normal u of the triangle and the centre q of a ball enclosing it (any q is valid:
    // the radius about q is computed with intervals); round-to-nearest mode
    std::array<double, 3> d1, d2, u;
    for (int a = 0; a < 3; ++a) {
      d1[a] = (*p[1])[a] - (*p[0])[a];
      d2[a] = (*p[2])[a] - (*p[0])[a];
    }
    u = {{d1[1] * d2[2] - d1[2] * d2[1], d1[2] * d2[0] - d1[0] * d2[2],
          d1[0] * d2[1] - d1[1] * d2[0]}};
    const double un = std::sqrt(u[0] * u[0] + u[1] * u[1] + u[2] * u[2]);
    if (!(un > 0) || !std::isfinite(un))
      return;
    // (oriented along grad f: the output's normals point towards decreasing f where
    // {f > a} is the inside)
    const double su = surface_.positive_inside() ? -1. : 1.;
    for (int a = 0; a < 3; ++a)
      u[a] *= su / un;
    const std::array<double, 3> q = enclosing_centre(*p[0], *p[1], *p[2]);
    // the first box: the vertex part plus the tilt over the triangle the curvature suggests
    double m = 1.25 * (t.offset + e * (std::min)(1., kb < inf() ? e * kb : 1.)) + 1e-9 * e;
    for (int attempt = 0; attempt < 3 && m < inf(); ++attempt) {
      const CGAL::Bbox_3 N = grown_box(p, m);
      const Octree_leaf_tree::Summary s = tree_.query(N);
      const double k = !s.found || s.any_unbound ? inf() : s.kappa;
      CGAL::Protect_FPU_rounding<true> upward;
      const I n_u = CGAL::sqrt(I(u[0]) * u[0] + I(u[1]) * u[1] + I(u[2]) * u[2]);
      // the distance of the vertices to the plane through p0 normal to w = u / |u|
      double sm = 0;
      for (int i = 1; i < 3; ++i) {
        I sp(0);
        for (int a = 0; a < 3; ++a)
          sp += (I((*p[i])[a]) - (*p[0])[a]) * u[a];
        sm = (std::max)(sm, interval_magnitude(sp / n_u));
      }
      // the longest edge and the radius about q, upward
      double el = 0, rho2 = 0;
      for (int i = 0; i < 3; ++i) {
        I s2(0), q2(0);
        for (int a = 0; a < 3; ++a) {
          s2 += CGAL::square(I((*p[i])[a]) - (*p[(i + 1) % 3])[a]);
          q2 += CGAL::square(I((*p[i])[a]) - q[a]);
        }
        el = (std::max)(el, CGAL::sqrt(s2).sup());
        rho2 = (std::max)(rho2, q2.sup());
      }
      const double cover = (I(el) / CGAL::sqrt(I(3))).sup();
      // the enclosures over whole root cells first (cached), then over their parts of N
      double need = inf();
      for (int exact = 0; exact < 2; ++exact) {
        double D, T;
        if (exact == 0) {
          if (!cert_.slope_bounds(N, u, D, T, false))
            continue; // f may not be monotone along u over N: two sheets or a critical point
        } else if (!split_slope_bounds(p, m, u, D, T))
          continue;
        const double Dw = (I(D) / n_u).inf(); // the slope along the unit vector w
        if (!(Dw > 0))
          continue;
        // the heights of the vertices: the root along w within |f - a| / D
        double hv = 0;
        for (int i = 0; i < 3; ++i)
          hv = (std::max)(hv, (I(w[i]) / I(Dw)).sup());
        if (!(hv + sm < m)) {
          need = (std::min)(need, 1.01 * (hv + sm)); // a larger box may hold the roots
          continue; // a vertex's root may leave N
        }
        // the covering bound through these roots: every point of T is within e / sqrt(3) of a
        // vertex, whose root along w is within hv; a proof already, used when the graph's
        // bound is not better (or there is no curvature bound)
        const double cb = (I(hv) + cover).sup();
        if (!(k < inf())) {
          t.proved_bound = cb;
          t.proved = true;
          return;
        }
        // the graph h along w: |grad h| <= T in N, so |h''| <= k (1 + T^2)^(3/2) = K there;
        // from the vertex p0, whose point of S lies in the box Bv and where the slope is Tv,
        // |h| <= hv + sm + Tv e + K e^2 / 2 along every segment of the triangle, so the graph
        // stays in N (and exists over the whole triangle) if that is below m
        const I K =
            I(k) * CGAL::square(I(1) + CGAL::square(I(T))) / CGAL::sqrt(I(1) + CGAL::square(I(T)));
        double Tv = T;
        {
          const double r0 = (I(hv) + sm).sup();
          const CGAL::Bbox_3 Bv((I((*p[0])[0]) - r0).inf(), (I((*p[0])[1]) - r0).inf(),
                                (I((*p[0])[2]) - r0).inf(), (I((*p[0])[0]) + r0).sup(),
                                (I((*p[0])[1]) + r0).sup(), (I((*p[0])[2]) + r0).sup());
          double Dv, T0;
          if (cert_.slope_bounds(Bv, u, Dv, T0, true))
            Tv = (std::min)(Tv, T0);
        }
        // (+ 2 sm: the prism is measured from the plane through p0, the box from the triangle)
        const double nd = (I(hv) + 3 * I(sm) + I(Tv) * el + K * CGAL::square(I(el)) / 2).sup();
        need = (std::min)(need, nd);
        if (!(nd < m))
          continue;
        // |h - (linear interpolation)| <= K rho^2 / 2; + the vertex heights + 2 sm
        const double graph = (I(hv) + 2 * I(sm) + K * I(rho2) / 2).sup();
        t.proved_bound = (std::min)(graph, cb);
        t.proved = true;
        return;
      }
      if (!(k < inf()) || !(need < inf()))
        break; // no curvature bound near the triangle, or no cone: a larger box cannot help
      m = 1.25 * need;
    }
  }

  // the ideal size (before the minimum clamp) of a sample of curvature k
  double unclamped_size(double k) const {
    double l = size_factor_ / k;
    if (max_error_ > 0) {
      const double dk = (std::min)(1., max_error_ * k);
      l = (std::min)(l, std::sqrt(3. * max_error_ * (2. - dk) / k));
    }
    return l;
  }
  std::vector<Octree_leaf_tree::Item> items(const std::vector<Leaf>& leaves) const {
    std::vector<Octree_leaf_tree::Item> it;
    it.reserve(leaves.size());
    for (const Leaf& l : leaves) {
      const bool clamped =
          !l.kappa_is_bound || (l.kappa > 0 && unclamped_size(l.kappa) < min_size_ * (1 + 1e-9));
      it.push_back(Octree_leaf_tree::Item{l.box, l.kappa, l.kappa_is_bound, clamped});
    }
    return it;
  }
  const Surface& surface_;
  double size_factor_, min_size_, max_error_;
  bool prove_;
  Octree_leaf_tree tree_;
  Isosurface_distance_certifier<Field> cert_;
  double clamped_bound_ = 0, free_bound_ = 0;
  Isosurface_a_priori_bound r_;
};

// the a-priori bound of the mesh `out` of `surface` (see Isosurface_a_priori_accumulator); the
// vertices' distances to the level set (and their proved values) are computed once each.
// `on_face(f, t, p)` is called for every face f with its bound t (which it may change, e.g. set
// t.clamped) and its corners p before t is accumulated.
template <class Surface, class TriangleMesh, class OnFace>
Isosurface_a_priori_bound
isosurface_a_priori_error_bound(const Surface& surface, const TriangleMesh& out, double rho,
                                double min_size, double max_error, bool prove, OnFace&& on_face) {
  typedef typename boost::graph_traits<TriangleMesh>::vertex_descriptor vertex_descriptor;
  Isosurface_a_priori_accumulator<Surface> acc(surface, rho, min_size, max_error, prove);
  auto vpm = get(CGAL::vertex_point, out);
  struct Vertex_data {
    std::array<double, 3> p;
    double distance;
    Isosurface_vertex_proof proof;
  };
  std::unordered_map<vertex_descriptor, Vertex_data, boost::hash<vertex_descriptor>> vd;
  vd.reserve(num_vertices(out));
  for (auto v : vertices(out)) {
    const auto& q = get(vpm, v);
    const std::array<double, 3> p{
        {CGAL::to_double(q.x()), CGAL::to_double(q.y()), CGAL::to_double(q.z())}};
    vd.emplace(v, Vertex_data{p, acc.distance(p), acc.vertex_proof(p)});
  }
  for (auto f : faces(out)) {
    const auto h = halfedge(f, out);
    const Vertex_data& a = vd.at(source(h, out));
    const Vertex_data& b = vd.at(target(h, out));
    const Vertex_data& c = vd.at(target(next(h, out), out));
    const std::array<Isosurface_vertex_proof, 3> vp = {{a.proof, b.proof, c.proof}};
    Isosurface_triangle_bound t = acc.triangle_bound(a.p, b.p, c.p, a.distance, b.distance,
                                                     c.distance, prove ? &vp : nullptr);
    const std::array<std::array<double, 3>, 3> p{{a.p, b.p, c.p}};
    on_face(f, t, p);
    acc.add(t);
  }
  return acc.result();
}

// the same without a per-face callback
template <class Surface, class TriangleMesh>
Isosurface_a_priori_bound
isosurface_a_priori_error_bound(const Surface& surface, const TriangleMesh& out, double rho,
                                double min_size, double max_error, bool prove = false) {
  return isosurface_a_priori_error_bound(
      surface, out, rho, min_size, max_error, prove,
      [](const auto&, Isosurface_triangle_bound&, const std::array<std::array<double, 3>, 3>&) {});
}

// With an error target delta: the ideal size a new guidance sample near the triangle t (bound
// t.bound > delta) should ask for so that the triangles meshed there next get a bound <= delta.
// e* is the longest edge of an equilateral triangle whose bound with t's curvature bound and
// vertex part t.offset is delta. The triangulator builds edges longer than the guidance field
// (overshoot o = t.edge / g with g the field at the triangle, `field_size`; it is assumed to do
// so by the same factor again), so the size is e* / o = e* g / t.edge (at most e*), times 0.9.
// Without the field's value (field_size <= 0) the field is assumed to have been e*, i.e. the
// size is e* (e* / t.edge). 0 (not refinable) if the vertex part exceeds delta / 2: it is the
// distance of the vertices to the level set, which a refinement does not lower, and the size
// asked for would tend to 0 as it approaches delta.
inline double error_target_size(const Isosurface_triangle_bound& t, double delta,
                                double field_size = 0) {
  const double dv = (std::max)(0., t.offset);
  if (!(dv <= delta / 2))
    return 0.;
  const double d = delta - dv;
  double es; // equilateral: r = e / sqrt(3)
  if (!(t.kappa < std::numeric_limits<double>::infinity()))
    es = std::sqrt(3.) * d; // covering radius e / sqrt(3) <= d
  else if (!(t.kappa > 0))
    return std::numeric_limits<double>::infinity();
  else if (d * t.kappa < 1)
    es = std::sqrt(3. * d * (2. / t.kappa - d)); // (1 - sqrt(1 - r^2 k^2)) / k = d
  else
    es = (std::max)(std::sqrt(3.) * d, std::sqrt(3.) / t.kappa);
  const double g = field_size > 0 ? field_size : es;
  return 0.9 * es * (std::min)(1., g / t.edge);
}

// the smallest curvature whose ideal size in a guidance field (2 sin(rho/2) = size_factor, error
// target delta >= 0) is at most L: the ideal size is the smaller of size_factor / k and
// sqrt(3 delta (2 - min(1, delta k)) / k), both decreasing in k, so it is at most L from the
// smaller of their inverses, size_factor / L and 6 delta / (L^2 + 3 delta^2) (if that is
// < 1 / delta, else 3 delta / L^2); with a relative margin
inline double curvature_of_size(double L, double size_factor, double delta) {
  double k = size_factor / L;
  if (delta > 0) {
    const double L2 = L * L;
    k = (std::min)(k,
                   L2 > 3 * delta * delta ? 6 * delta / (L2 + 3 * delta * delta) : 3 * delta / L2);
  }
  return k * (1 + 1e-9);
}

// ------------------------------------------------------------------ certified distance

/// the statistics of certified_isosurface_distance()
struct Isosurface_certified_distance {
  double bound = -1;               // proved upper bound of max_{x in mesh} dist(x, S); inf if none
  double largest_estimate = 0;     // largest first-order distance seen (not a bound)
  std::size_t pieces = 0;          // pieces bounded
  std::size_t covering_pieces = 0; // pieces whose bound came from the covering bound
};

template <class Field>
class Isosurface_distance_certifier {
public:
  typedef Interval_nt_advanced I;
  typedef std::array<I, 3> IP;

  Isosurface_distance_certifier(const Field& f, double isovalue)
      : f_(f), a_(isovalue), dom_(f.domain()),
        bounds_(root_cell_boundaries(f.domain(), f.root_cells())) {}

  // A proved bound of max_{x in P} dist(x, S), P the triangle (or point) with the enclosed
  // vertices q[0..2] (see the top of the file); infinite if the argument fails. `estimate`
  // receives the first-order distance at the centre (or -1). The enclosures of the derivatives
  // are those over whole root cells (cached), and with `exact` also those over the part of the
  // box in each cell (costlier, tighter), intersected.
  double piece_bound(const std::array<IP, 3>& q, double& estimate, bool exact) const {
    const double inf = std::numeric_limits<double>::infinity();
    estimate = -1;
    double B[3][2];
    for (int a = 0; a < 3; ++a) {
      B[a][0] = (std::min)({q[0][a].inf(), q[1][a].inf(), q[2][a].inf()});
      B[a][1] = (std::max)({q[0][a].sup(), q[1][a].sup(), q[2][a].sup()});
      B[a][0] = (std::min)((std::max)(B[a][0], dom_.min(a)), dom_.max(a));
      B[a][1] = (std::min)((std::max)(B[a][1], dom_.min(a)), dom_.max(a));
    }
    // the Taylor centre: (about) the centroid of P, inside B
    std::array<double, 3> c;
    for (int a = 0; a < 3; ++a) {
      const double m = ((q[0][a].inf() + q[0][a].sup()) + (q[1][a].inf() + q[1][a].sup()) +
                        (q[2][a].inf() + q[2][a].sup())) /
                       6;
      c[a] = (std::min)((std::max)(m, B[a][0]), B[a][1]);
    }
    I Fc;
    IP Gc;
    if (!point_bound(c, Fc, Gc))
      return inf;
    // the direction: the gradient at c
    std::array<double, 3> u;
    double un = 0;
    for (int a = 0; a < 3; ++a) {
      u[a] = 0.5 * (Gc[a].inf() + Gc[a].sup());
      un += u[a] * u[a];
    }
    if (!(un > 0) || !std::isfinite(un))
      return inf;
    {
      CGAL::Protect_FPU_rounding<true> nearest(CGAL_FE_TONEAREST);
      un = std::sqrt(un);
      estimate = (std::max)(-Fc.inf(), Fc.sup()) / un;
    }
    for (int a = 0; a < 3; ++a)
      u[a] /= un;
    // the linear part over the vertices (for each gradient in Gc, the affine function takes its
    // extremes at the vertices of P)
    I lin;
    for (int i = 0; i < 3; ++i) {
      I s(0);
      for (int a = 0; a < 3; ++a)
        s += Gc[a] * (q[i][a] - c[a]);
      lin = i == 0 ? s : interval_hull(lin, s);
    }
    // the quadratic remainder (x - c)^T H (x - c) / 2 over B (the segment [c, x] lies in B),
    // H the hull over the cells meeting B: whole cells first, the parts of B if too wide
    IP dx;
    for (int a = 0; a < 3; ++a)
      dx[a] = I(B[a][0], B[a][1]) - c[a];
    auto remainder = [&](const std::array<I, 6>& H) {
      return (H[0] * CGAL::square(dx[0]) + H[3] * CGAL::square(dx[1]) + H[5] * CGAL::square(dx[2]) +
              2 * (H[1] * dx[0] * dx[1] + H[2] * dx[0] * dx[2] + H[4] * dx[1] * dx[2])) /
             2;
    };
    const CGAL::Bbox_3 box_B(B[0][0], B[1][0], B[2][0], B[0][1], B[1][1], B[2][1]);
    const I lin_part = Fc + lin;
    std::array<I, 6> H;
    bool first = true, ok = true;
    for_each_cell(box_B, [&](const std::array<std::size_t, 3>& cell, const CGAL::Bbox_3& part) {
      const Cell_bound& whole = cell_bound(cell);
      std::array<I, 6> h = whole.H;
      bool fin = whole.finite;
      if (exact) {
        const Cell_bound& b = exact_bound(cell, part);
        if (b.finite) {
          for (int k = 0; k < 6; ++k)
            h[k] = fin ? interval_intersection(h[k], b.H[k]) : b.H[k];
          fin = true;
        }
      }
      ok = ok && fin;
      for (int k = 0; k < 6; ++k)
        H[k] = first ? h[k] : interval_hull(H[k], h[k]);
      first = false;
    });
    if (!ok)
      return inf;
    const I Fi = lin_part + remainder(H);
    const double F = interval_magnitude(Fi);
    if (!(F < inf))
      return inf;
    // where f - a has one sign on P, the root lies on one side only: t in [-r, 0] if f > a (the
    // slope along w is positive), [0, r] if f < a, else [-r, r]
    const double t_lo = Fi.sup() < 0 ? 0. : -1., t_hi = Fi.inf() > 0 ? 0. : 1.;
    // the directional slope at c gives the first guess of r
    I slope_c(0);
    for (int a = 0; a < 3; ++a)
      slope_c += Gc[a] * u[a];
    if (!(slope_c.inf() > 0))
      return inf;
    double r = (I(F) / slope_c).sup() * 1.25;
    for (int attempt = 0; attempt < 4; ++attempt) {
      // N: the box of the segments x + t w, t in r [t_lo, t_hi], x in B; the axes where it would
      // leave the domain lose their component of u
      double N[3][2];
      std::array<double, 3> w = u;
      for (int a = 0; a < 3; ++a) {
        // r |w_a| and the sums are rounded upward; N_lo = -(-B_lo + down) rounds downward
        const double ext = r * std::abs(w[a]);
        const bool forward = w[a] >= 0;
        const double down = (forward ? t_lo < 0 : t_hi > 0) ? ext : 0.;
        const double up = (forward ? t_hi > 0 : t_lo < 0) ? ext : 0.;
        N[a][0] = -(-B[a][0] + down);
        N[a][1] = B[a][1] + up;
        if (N[a][0] < dom_.min(a) || N[a][1] > dom_.max(a)) {
          w[a] = 0;
          N[a][0] = B[a][0];
          N[a][1] = B[a][1];
        }
      }
      I wn2(0);
      for (int a = 0; a < 3; ++a)
        wn2 += I(w[a]) * I(w[a]);
      if (!(wn2.sup() > 0))
        return inf;
      // D = min over the cells meeting N of the lower bound of grad f . w (with `exact`, the
      // better of the bounds over the whole cell and over its part of N)
      double D = inf;
      for_each_cell(CGAL::Bbox_3(N[0][0], N[1][0], N[2][0], N[0][1], N[1][1], N[2][1]),
                    [&](const std::array<std::size_t, 3>& cell, const CGAL::Bbox_3& part) {
                      if (!(D > 0))
                        return;
                      double d = directional_lower_bound(cell_bound(cell), w);
                      if (exact)
                        d = (std::max)(d, directional_lower_bound(exact_bound(cell, part), w));
                      D = (std::min)(D, d);
                    });
      if (!(D > 0))
        return inf;
      const double need = (I(F) / I(D)).sup();
      if (need <= r)
        return (I(need) * CGAL::sqrt(I(wn2.sup()))).sup();
      r = need * 1.25;
    }
    return inf;
  }

  // Over the box N (which must lie in the domain: false otherwise), a lower bound D of
  // grad f . u and an upper bound T of the tangent of the angle between grad f and u,
  // |grad f x u| / (grad f . u), from the enclosures of the gradient over the whole root cells
  // meeting N (cached) and, with `exact`, also over their parts of N (intersected); false if
  // some enclosure is not finite or D <= 0. (Each component of grad f x u and grad f . u is
  // linear in the gradient, so its interval over a gradient box is exact.) Round-upward mode.
  bool slope_bounds(const CGAL::Bbox_3& N, const std::array<double, 3>& u, double& D, double& T,
                    bool exact) const {
    for (int a = 0; a < 3; ++a)
      if (N.min(a) < dom_.min(a) || N.max(a) > dom_.max(a))
        return false;
    D = std::numeric_limits<double>::infinity();
    T = 0;
    bool ok = true;
    for_each_cell(N, [&](const std::array<std::size_t, 3>& cell, const CGAL::Bbox_3& part) {
      if (!ok)
        return;
      IP G = cell_bound(cell).G;
      bool fin = cell_bound(cell).finite;
      if (exact) {
        const Cell_bound& b = exact_bound(cell, part);
        if (b.finite) {
          for (int k = 0; k < 3; ++k)
            G[k] = fin ? interval_intersection(G[k], b.G[k]) : b.G[k];
          fin = true;
        }
      }
      if (!fin) {
        ok = false;
        return;
      }
      I d(0);
      for (int a = 0; a < 3; ++a)
        d += G[a] * u[a];
      if (!(d.inf() > 0)) {
        ok = false;
        return;
      }
      double x2 = 0; // an upper bound of |G x u|^2 (sums of non-negative terms, rounded up)
      for (int a = 0; a < 3; ++a) {
        const int b = (a + 1) % 3, c = (a + 2) % 3;
        const double m = interval_magnitude(G[b] * u[c] - G[c] * u[b]);
        x2 += m * m;
      }
      D = (std::min)(D, d.inf());
      T = (std::max)(T, (CGAL::sqrt(I(x2)) / I(d.inf())).sup());
    });
    return ok && D > 0 && T < std::numeric_limits<double>::infinity();
  }

  // a proved upper bound of dist(p, S) for the point p of the domain (the certified distance of a
  // vertex: the better of the whole-cell and the sharper enclosures). Round-upward mode.
  double point_distance(const std::array<double, 3>& p) const {
    const IP q = {{I(p[0]), I(p[1]), I(p[2])}};
    double est;
    return (std::min)(piece_bound({{q, q, q}}, est, false), piece_bound({{q, q, q}}, est, true));
  }

  // an upper bound of |f(p) - a| at the point p of the domain (infinite if the enclosure is not
  // finite). Round-upward mode.
  double value_magnitude(const std::array<double, 3>& p) const {
    I F;
    IP G;
    if (!point_bound(p, F, G))
      return std::numeric_limits<double>::infinity();
    return interval_magnitude(F);
  }

private:
  struct Cell_bound {
    IP G;
    std::array<I, 6> H;
    bool finite;
  };

  // the lower bound of grad f . w over the box of `b` (-inf if not finite)
  static double directional_lower_bound(const Cell_bound& b, const std::array<double, 3>& w) {
    if (!b.finite)
      return -std::numeric_limits<double>::infinity();
    I d(0);
    for (int a = 0; a < 3; ++a)
      d += b.G[a] * w[a];
    return d.inf();
  }

  // calls fn(cell, part) for every root cell meeting `box` (within the domain), with the part
  // of `box` in the cell
  template <class Fn>
  void for_each_cell(const CGAL::Bbox_3& box, Fn&& fn) const {
    std::array<std::size_t, 3> lo, hi;
    for (int a = 0; a < 3; ++a) {
      const std::vector<double>& b = bounds_[a];
      const std::size_t n = b.size() - 1;
      // the cells [b[i], b[i+1]] that meet [box.min, box.max]
      std::size_t i0 = std::size_t(std::upper_bound(b.begin(), b.end(), box.min(a)) - b.begin());
      i0 = i0 > 0 ? i0 - 1 : 0;
      i0 = (std::min)(i0, n - 1);
      std::size_t i1 = std::size_t(std::lower_bound(b.begin(), b.end(), box.max(a)) - b.begin());
      i1 = i1 > 0 ? i1 - 1 : 0;
      i1 = (std::max)(i0, (std::min)(i1, n - 1));
      lo[a] = i0;
      hi[a] = i1;
    }
    std::array<std::size_t, 3> c;
    for (c[0] = lo[0]; c[0] <= hi[0]; ++c[0])
      for (c[1] = lo[1]; c[1] <= hi[1]; ++c[1])
        for (c[2] = lo[2]; c[2] <= hi[2]; ++c[2]) {
          double l[3], u[3];
          for (int a = 0; a < 3; ++a) {
            l[a] = (std::max)(box.min(a), bounds_[a][c[a]]);
            u[a] = (std::min)(box.max(a), bounds_[a][c[a] + 1]);
            if (l[a] > u[a])
              l[a] = u[a];
          }
          fn(c, CGAL::Bbox_3(l[0], l[1], l[2], u[0], u[1], u[2]));
        }
  }

  // f - a and the gradient at the point p (inside the domain), enclosed
  bool point_bound(const std::array<double, 3>& p, I& F, IP& G) const {
    std::array<std::size_t, 3> c;
    for (int a = 0; a < 3; ++a) {
      const std::vector<double>& b = bounds_[a];
      std::size_t i = std::size_t(std::upper_bound(b.begin(), b.end(), p[a]) - b.begin());
      i = i > 0 ? i - 1 : 0;
      c[a] = (std::min)(i, b.size() - 2);
    }
    std::array<I, 6> h;
    f_.bound(CGAL::Bbox_3(p[0], p[1], p[2], p[0], p[1], p[2]), c, F, G, h);
    F -= a_;
    for (int k = 0; k < 3; ++k)
      if (!finite(G[k]))
        return false;
    return finite(F);
  }

  const Cell_bound& exact_bound(const std::array<std::size_t, 3>& c,
                                const CGAL::Bbox_3& part) const {
    I F;
    f_.bound(part, c, F, scratch_.G, scratch_.H);
    scratch_.finite = all_finite(scratch_);
    return scratch_;
  }

  // the enclosures over the whole root cell c (cached)
  const Cell_bound& cell_bound(const std::array<std::size_t, 3>& c) const {
    const std::size_t n0 = bounds_[0].size() - 1, n1 = bounds_[1].size() - 1;
    const std::size_t key = c[0] + n0 * (c[1] + n1 * c[2]);
    auto it = cache_.find(key);
    if (it == cache_.end()) {
      Cell_bound b;
      I F;
      f_.bound(CGAL::Bbox_3(bounds_[0][c[0]], bounds_[1][c[1]], bounds_[2][c[2]],
                            bounds_[0][c[0] + 1], bounds_[1][c[1] + 1], bounds_[2][c[2] + 1]),
               c, F, b.G, b.H);
      b.finite = all_finite(b);
      it = cache_.emplace(key, b).first;
    }
    return it->second;
  }
  static bool all_finite(const Cell_bound& b) {
    for (int k = 0; k < 3; ++k)
      if (!finite(b.G[k]))
        return false;
    for (int k = 0; k < 6; ++k)
      if (!finite(b.H[k]))
        return false;
    return true;
  }
  static bool finite(const I& x) { return std::isfinite(x.inf()) && std::isfinite(x.sup()); }
  const Field& f_;
  double a_;
  CGAL::Bbox_3 dom_;
  std::array<std::vector<double>, 3> bounds_;
  mutable std::unordered_map<std::size_t, Cell_bound> cache_;
  mutable Cell_bound scratch_;
};

// The certified one-sided distance of the top of this file for the mesh `out` of the level set
// {f = a}; `max_depth` bounds the barycentric subdivision of a triangle, `budget` the number of
// pieces (beyond the first one of each triangle). Call in round-to-nearest mode.
template <class Field, class TriangleMesh>
Isosurface_certified_distance
certified_isosurface_distance(const Field& field, double isovalue, const TriangleMesh& out,
                              int max_depth = 8, std::size_t budget = 0) {
  typedef Interval_nt_advanced I;
  typedef std::array<I, 3> IP;
  typedef typename boost::graph_traits<TriangleMesh>::vertex_descriptor vertex_descriptor;
  Isosurface_certified_distance res;
  if (budget == 0)
    budget = 16 * num_faces(out) + 100000;
  auto vpm = get(CGAL::vertex_point, out);
  CGAL::Protect_FPU_rounding<true> upward;
  const Isosurface_distance_certifier<Field> cert(field, isovalue);
  const double inf = std::numeric_limits<double>::infinity();

  // the certified distance of every vertex
  std::unordered_map<vertex_descriptor, double> vd;
  std::unordered_map<vertex_descriptor, std::array<double, 3>> vp;
  for (vertex_descriptor v : vertices(out)) {
    const auto& p = get(vpm, v);
    const std::array<double, 3> x = {
        {CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z())}};
    vp[v] = x;
    const IP q = {{I(x[0]), I(x[1]), I(x[2])}};
    double est;
    // (the vertex bounds enter every covering bound and the result: the sharper enclosures)
    vd[v] = (std::min)(cert.piece_bound({{q, q, q}}, est, false),
                       cert.piece_bound({{q, q, q}}, est, true));
    res.largest_estimate = (std::max)(res.largest_estimate, est);
  }

  struct Piece {
    double bound;
    std::size_t tri;
    std::array<std::array<double, 2>, 3> uv; // barycentric (u, v) of the corners, dyadic
    int depth;
    bool exact; // bounded with the enclosures over the piece (else over whole root cells)
    bool operator<(const Piece& o) const { return bound < o.bound; }
  };
  struct Tri {
    std::array<std::array<double, 3>, 3> p;
    std::array<double, 3> vdist;
  };
  std::vector<Tri> tris;
  tris.reserve(num_faces(out));
  for (auto f : faces(out)) {
    const auto h = halfedge(f, out);
    const vertex_descriptor c[3] = {source(h, out), target(h, out), target(next(h, out), out)};
    Tri t;
    for (int i = 0; i < 3; ++i) {
      t.p[i] = vp[c[i]];
      t.vdist[i] = vd[c[i]];
    }
    tris.push_back(t);
  }
  // the enclosed corners of a piece: p0 + u (p1 - p0) + v (p2 - p0)
  auto corners = [&](const Tri& t, const std::array<std::array<double, 2>, 3>& uv) {
    std::array<IP, 3> q;
    for (int i = 0; i < 3; ++i)
      for (int a = 0; a < 3; ++a)
        q[i][a] = I(t.p[0][a]) + I(uv[i][0]) * (I(t.p[1][a]) - t.p[0][a]) +
                  I(uv[i][1]) * (I(t.p[2][a]) - t.p[0][a]);
    return q;
  };
  auto bound_of = [&](const Tri& t, const std::array<std::array<double, 2>, 3>& uv, bool exact) {
    const std::array<IP, 3> q = corners(t, uv);
    double est;
    double b = cert.piece_bound(q, est, exact);
    res.largest_estimate = (std::max)(res.largest_estimate, est);
    ++res.pieces;
    // the covering bound through the triangle's vertices
    double cover = inf;
    for (int k = 0; k < 3; ++k) {
      double far = 0;
      for (int i = 0; i < 3; ++i) {
        I s(0);
        for (int a = 0; a < 3; ++a)
          s += CGAL::square(q[i][a] - t.p[k][a]);
        far = (std::max)(far, CGAL::sqrt(s).sup());
      }
      cover = (std::min)(cover, far + t.vdist[k]);
    }
    if (cover < b) {
      b = cover;
      ++res.covering_pieces;
    }
    return b;
  };
  std::priority_queue<Piece> heap;
  for (std::size_t i = 0; i < tris.size(); ++i) {
    const std::array<std::array<double, 2>, 3> uv = {{{{0., 0.}}, {{1., 0.}}, {{0., 1.}}}};
    heap.push(Piece{bound_of(tris[i], uv, false), i, uv, 0, false});
  }
  double result = 0;
  for (vertex_descriptor v : vertices(out))
    result = (std::max)(result, vd[v]);
  std::size_t spent = 0;
  while (!heap.empty()) {
    const Piece top = heap.top();
    if (!(top.bound > result))
      break; // every remaining piece is within the bound already proved
    const bool close = top.bound <= 1.01 * res.largest_estimate;
    if (close || (top.exact && top.depth >= max_depth) || spent >= budget) {
      result = top.bound; // the worst piece: every other is at most as far
      break;
    }
    heap.pop();
    if (!top.exact) { // the worst piece: bound it again with the sharper enclosures
      heap.push(Piece{(std::min)(top.bound, bound_of(tris[top.tri], top.uv, true)), top.tri, top.uv,
                      top.depth, true});
      ++spent;
      continue;
    }
    // four children: the corners and the midpoints of the sides (exact in binary)
    const auto& w = top.uv;
    std::array<std::array<double, 2>, 3> m;
    for (int i = 0; i < 3; ++i)
      for (int k = 0; k < 2; ++k)
        m[i][k] = 0.5 * (w[i][k] + w[(i + 1) % 3][k]);
    const std::array<std::array<std::array<double, 2>, 3>, 4> kids = {
        {{{w[0], m[0], m[2]}}, {{m[0], w[1], m[1]}}, {{m[2], m[1], w[2]}}, {{m[0], m[1], m[2]}}}};
    for (const auto& k : kids) {
      heap.push(Piece{bound_of(tris[top.tri], k, false), top.tri, k, top.depth + 1, false});
      ++spent;
    }
  }
  res.bound = result;
  return res;
}

} // namespace internal
} // namespace Advancing_front_meshing
} // namespace CGAL

#endif // CGAL_ADVANCING_FRONT_MESHING_INTERNAL_ISOSURFACE_ERROR_BOUND_H
