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
//    the diagonal) exceeded e_max xi(rho) (0.25%). So each triangle T (longest edge e) gets
//      B(e, k) = (1 - sqrt(1 - e^2 k^2 / 3)) / k     if e k < sqrt(3),     e / sqrt(3) otherwise,
//    with k the largest certified curvature bound of the octree leaves near T (the sagitta of a
//    sphere of radius 1/k over the circumcircle of radius at most e/sqrt(3); the second case is
//    the covering radius of T: every point of T is within e/sqrt(3) of a vertex, which lies on
//    S, whatever the curvature, and B is continuous at e k = sqrt(3)). Where the field is not
//    clamped near T (every leaf near T has a certified bound k whose ideal size is at least the
//    minimum edge), the text's e xi(rho) is used when it is smaller. Near T: leaves meeting the
//    bounding box of T grown by e/sqrt(3) + the largest first-order distance of its vertices.
//    A leaf without a certified curvature bound (uncertified, or certified by the minimum size
//    alone) counts as infinite curvature. The bound is still a model (an osculating sphere) where
//    e k < sqrt(3); the covering-radius case is a proof of the mesh-to-surface side.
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

#include <boost/graph/graph_traits.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <limits>
#include <queue>
#include <unordered_map>
#include <vector>

namespace CGAL {
namespace Advancing_front_meshing {
namespace internal {

// ------------------------------------------------------------------------- a-priori bound

// B(e, k) above: the per-triangle bound for longest edge e and curvature bound k (k may be
// infinite); round-to-nearest mode, with a relative margin of a few ulps
inline double triangle_sagitta_bound(double e, double k) {
  const double cover = e / std::sqrt(3.);
  if (!(k < std::numeric_limits<double>::infinity()))
    return cover;
  if (!(k > 0))
    return 0.;
  const double a = e * e * k * k / 3.;
  if (!(a < 1))
    return cover;
  // 1 - sqrt(1 - a) = a / (1 + sqrt(1 - a)) without cancellation
  return (std::min)(cover, e * e * k / 3. / (1. + std::sqrt(1. - a)) * (1 + 1e-12));
}

// Leaves (box, kappa, kappa_is_bound) binned by root cell, for box queries.
template <class Leaf>
class Octree_leaf_index {
public:
  Octree_leaf_index(const std::vector<Leaf>& leaves, const CGAL::Bbox_3& domain,
                    const std::array<std::size_t, 3>& cells)
      : leaves_(leaves), domain_(domain), n_(cells) {
    for (std::size_t i = 0; i < leaves.size(); ++i) {
      std::array<std::size_t, 3> c;
      for (int a = 0; a < 3; ++a)
        c[a] = cell_of(0.5 * (leaves[i].box.min(a) + leaves[i].box.max(a)), a);
      bins_[key(c)].push_back(i);
    }
  }
  // calls fn(leaf) for every leaf whose box meets `q` (a leaf may be reported once per bin it is
  // stored in: once)
  template <class Fn>
  void for_each(const CGAL::Bbox_3& q, Fn&& fn) const {
    std::array<std::size_t, 3> lo, hi;
    for (int a = 0; a < 3; ++a) {
      // leaves are binned by their centre: widen by one cell for leaves straddling a boundary
      lo[a] = cell_of(q.min(a), a);
      hi[a] = cell_of(q.max(a), a);
      lo[a] = lo[a] > 0 ? lo[a] - 1 : 0;
      hi[a] = (std::min)(n_[a] - 1, hi[a] + 1);
    }
    std::array<std::size_t, 3> c;
    for (c[2] = lo[2]; c[2] <= hi[2]; ++c[2])
      for (c[1] = lo[1]; c[1] <= hi[1]; ++c[1])
        for (c[0] = lo[0]; c[0] <= hi[0]; ++c[0]) {
          const auto it = bins_.find(key(c));
          if (it == bins_.end())
            continue;
          for (std::size_t i : it->second) {
            const Leaf& l = leaves_[i];
            bool meets = true;
            for (int a = 0; a < 3 && meets; ++a)
              meets = l.box.min(a) <= q.max(a) && l.box.max(a) >= q.min(a);
            if (meets)
              fn(l);
          }
        }
  }

private:
  std::size_t cell_of(double x, int a) const {
    const double t = (x - domain_.min(a)) / (domain_.max(a) - domain_.min(a)) * double(n_[a]);
    if (!(t > 0))
      return 0;
    return (std::min)(n_[a] - 1, std::size_t(t));
  }
  std::size_t key(const std::array<std::size_t, 3>& c) const {
    return c[0] + n_[0] * (c[1] + n_[1] * c[2]);
  }
  const std::vector<Leaf>& leaves_;
  CGAL::Bbox_3 domain_;
  std::array<std::size_t, 3> n_;
  std::unordered_map<std::size_t, std::vector<std::size_t>> bins_;
};

/// the result of isosurface_a_priori_error_bound()
struct Isosurface_a_priori_bound {
  double bound = 0;                      // max over the triangles of their bound
  std::size_t clamped_faces = 0;         // triangles near a leaf whose ideal size is clamped
  std::size_t covering_radius_faces = 0; // triangles bounded by e / sqrt(3) (no curvature bound)
};

// The a-priori bound of the top of this file, one triangle at a time (the streaming tools feed it
// as the triangles come). `surface` is an Isosurface_surface; `rho`, `min_size` and `max_error`
// (0: none) are those given to the guidance field. Round-to-nearest mode.
template <class Surface>
class Isosurface_a_priori_accumulator {
public:
  typedef typename Surface::Octree_leaf Leaf;
  Isosurface_a_priori_accumulator(const Surface& surface, double rho, double min_size,
                                  double max_error)
      : surface_(surface),
        index_(surface.octree_leaves(), surface.domain(), surface.field().root_cells()),
        size_factor_(2. * std::sin(rho / 2.)), min_size_(min_size), max_error_(max_error) {}

  void add_triangle(const std::array<double, 3>& p0, const std::array<double, 3>& p1,
                    const std::array<double, 3>& p2) {
    const std::array<double, 3>* p[3] = {&p0, &p1, &p2};
    double e2 = 0, dv = 0;
    for (int i = 0; i < 3; ++i) {
      double s = 0;
      for (int a = 0; a < 3; ++a)
        s += ((*p[i])[a] - (*p[(i + 1) % 3])[a]) * ((*p[i])[a] - (*p[(i + 1) % 3])[a]);
      e2 = (std::max)(e2, s);
      const double d =
          surface_.distance_estimate(typename Surface::Point_3((*p[i])[0], (*p[i])[1], (*p[i])[2]));
      dv = (std::max)(dv, std::isfinite(d) ? d : 0.);
    }
    const double e = std::sqrt(e2);
    // the curvature bound of the leaves meeting the box of the triangle grown by m: first by
    // the covering radius (no part of S nearer to the triangle can matter), then by the bound
    // found (a fixed point: the surface within b of the triangle has curvature <= k(b + dv))
    bool clamped = false;
    double b = (std::numeric_limits<double>::max)();
    for (int pass = 0; pass < 2; ++pass) {
      const double m = (pass == 0 ? e / std::sqrt(3.) : b) + dv;
      double lo[3], hi[3];
      for (int a = 0; a < 3; ++a) {
        lo[a] = (std::min)({p0[a], p1[a], p2[a]}) - m;
        hi[a] = (std::max)({p0[a], p1[a], p2[a]}) + m;
      }
      double k = 0;
      bool found = false, certain = true;
      clamped = false;
      index_.for_each(CGAL::Bbox_3(lo[0], lo[1], lo[2], hi[0], hi[1], hi[2]), [&](const Leaf& l) {
        found = true;
        if (!l.kappa_is_bound) {
          certain = false;
          clamped = true;
          return;
        }
        k = (std::max)(k, l.kappa);
        if (l.kappa > 0 && unclamped_size(l.kappa) < min_size_ * (1 + 1e-9))
          clamped = true;
      });
      if (!found || !certain)
        k = std::numeric_limits<double>::infinity();
      const double bk = triangle_sagitta_bound(e, k);
      if (pass == 0 && !(e * k < std::sqrt(3.)))
        ++r_.covering_radius_faces;
      if (!(bk < b))
        break;
      b = bk;
    }
    if (clamped) {
      ++r_.clamped_faces;
      clamped_bound_ = (std::max)(clamped_bound_, b + dv);
    } else {
      free_bound_ = (std::max)(free_bound_, b + dv);
    }
  }
  // the result, with emax_xi = e_max xi(rho) (eq. 4.14, e_max the longest edge of the mesh or
  // of the fronts), which bounds the triangles where the field is not clamped when smaller:
  // max over those of min(b, emax_xi) = min(max b, emax_xi)
  Isosurface_a_priori_bound result(double emax_xi) const {
    Isosurface_a_priori_bound r = r_;
    r.bound = (std::max)(clamped_bound_, (std::min)(free_bound_, emax_xi));
    return r;
  }

private:
  // the ideal size (before the minimum clamp) of a sample of curvature k
  double unclamped_size(double k) const {
    double l = size_factor_ / k;
    if (max_error_ > 0) {
      const double dk = (std::min)(1., max_error_ * k);
      l = (std::min)(l, std::sqrt(3. * max_error_ * (2. - dk) / k));
    }
    return l;
  }
  const Surface& surface_;
  Octree_leaf_index<Leaf> index_;
  double size_factor_, min_size_, max_error_;
  double clamped_bound_ = 0, free_bound_ = 0;
  Isosurface_a_priori_bound r_;
};

// the a-priori bound of the mesh `out` of `surface` (see Isosurface_a_priori_accumulator)
template <class Surface, class TriangleMesh>
Isosurface_a_priori_bound
isosurface_a_priori_error_bound(const Surface& surface, const TriangleMesh& out, double rho,
                                double min_size, double max_error, double emax_xi) {
  Isosurface_a_priori_accumulator<Surface> acc(surface, rho, min_size, max_error);
  auto vpm = get(CGAL::vertex_point, out);
  for (auto f : faces(out)) {
    const auto h = halfedge(f, out);
    std::array<std::array<double, 3>, 3> p;
    const auto c0 = source(h, out), c1 = target(h, out), c2 = target(next(h, out), out);
    const decltype(c0) c[3] = {c0, c1, c2};
    for (int i = 0; i < 3; ++i) {
      const auto& q = get(vpm, c[i]);
      p[i] = {{CGAL::to_double(q.x()), CGAL::to_double(q.y()), CGAL::to_double(q.z())}};
    }
    acc.add_triangle(p[0], p[1], p[2]);
  }
  return acc.result(emax_xi);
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
