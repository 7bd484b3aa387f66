// Copyright (c) 2026 The Advancing_front_meshing project.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s): The Advancing_front_meshing team

#ifndef CGAL_ADVANCING_FRONT_MESHING_INTERNAL_FRONT_CROSSING_H
#define CGAL_ADVANCING_FRONT_MESHING_INTERNAL_FRONT_CROSSING_H

// The tangent-plane crossing guard of the triangulator.
//
// The fences of Section 4.4.3 stand fence_height() above and below each front edge. They are
// tall enough where the surface is smooth at the scale of the guidance field (eq. 4.14), but a
// piecewise-linear input can rise more than that over a long front edge: on
// elephant-with-holes (rho 0.5) a late, tilted free triangle passed 0.00097 from a front edge
// of length 0.0095 whose fence was 0.00042 tall, the front stopped being simple in its tangent
// plane, and the forced closing that followed overlapped older triangles (3 self-intersecting
// pairs). Raising every fence would block legitimate triangles on other sheets of the surface.
//
// The guard therefore adds a second, projected test for the front edges of the same sheet: a
// new edge of a candidate triangle must not cross a nearby front edge in the projection along
// the candidate's normal. "Same sheet" is decided by heuristics that only select which edges
// are tested (both vertex normals of the front edge within 60 degrees of the axis, and the two
// segments less than `height` apart along the axis where they cross); whether the projected
// segments meet is decided exactly: a semi-static floating-point filter, then
// CGAL::Filtered_predicate (interval arithmetic, then exact arithmetic).

#include <CGAL/Advancing_front_meshing/predicates.h>
#include <CGAL/determinant.h>
#include <CGAL/enum.h>

#include <algorithm>
#include <cmath>

namespace CGAL {
namespace Advancing_front_meshing {
namespace internal {

// Do the closed segments (p, q) and (c, d) meet in the projection along the direction n (onto
// a plane orthogonal to n)? n must not be zero.
template <class K>
struct Projected_segments_meet {
  typedef bool result_type;
  typedef typename K::Point_3 Point_3;
  typedef typename K::Vector_3 Vector_3;
  typedef typename K::FT FT;

  static CGAL::Sign side(const Point_3& a, const Point_3& b, const Point_3& x,
                         const Vector_3& n) {
    const Vector_3 u = b - a, v = x - a;
    return CGAL::sign(CGAL::determinant(u.x(), u.y(), u.z(), v.x(), v.y(), v.z(), n.x(), n.y(),
                                        n.z()));
  }
  // position of x along (a, b) in the projection, times |n|^2
  static FT along(const Point_3& a, const Point_3& b, const Point_3& x, const Vector_3& n) {
    const Vector_3 e = b - a, v = x - a;
    return (v * e) * (n * n) - (v * n) * (e * n);
  }

  bool operator()(const Point_3& p, const Point_3& q, const Point_3& c, const Point_3& d,
                  const Vector_3& n) const {
    const CGAL::Sign c1 = side(p, q, c, n), c2 = side(p, q, d, n);
    if (c1 != CGAL::ZERO && c1 == c2)
      return false;
    const CGAL::Sign p1 = side(c, d, p, n), p2 = side(c, d, q, n);
    if (p1 != CGAL::ZERO && p1 == p2)
      return false;
    if (c1 != CGAL::ZERO || c2 != CGAL::ZERO || p1 != CGAL::ZERO || p2 != CGAL::ZERO)
      return true; // the endpoints of each segment are on both sides of the other one's line
    // all four on one line of the projection: do the intervals overlap?
    const FT sq = along(p, q, q, n), sc = along(p, q, c, n), sd = along(p, q, d, n);
    const FT lo = (std::min)(sc, sd), hi = (std::max)(sc, sd);
    if (sq > FT(0))
      return !(hi < FT(0) || lo > sq);
    // p and q coincide in the projection
    return !(hi < FT(0) || lo > FT(0));
  }
};

// The guard (see the comment at the top of the file).
template <class K>
class Front_crossing_guard {
  typedef typename K::Point_3 Point_3;
  typedef typename K::Vector_3 Vector_3;

public:
  // Cosine of the largest angle between the axis and the normals at the ends of a front edge
  // for the edge to count as the same sheet.
  static constexpr double min_cosine = 0.5;
  // Largest separation along the axis, in units of the candidate's target edge length, of a
  // front edge that counts as the same sheet.
  static constexpr double height_factor = 1.0;

  // Sets the projection axis of the next tests (the candidate triangle's orientation
  // reference, not necessarily of unit length; a zero axis disables them).
  void set_axis(const Vector_3& axis) {
    axis_ = axis;
    const double a[3] = {to_double(axis.x()), to_double(axis.y()), to_double(axis.z())};
    const double al = std::sqrt(a[0] * a[0] + a[1] * a[1] + a[2] * a[2]);
    enabled_ = al > 0 && std::isfinite(al);
    for (int i = 0; i < 3; ++i) {
      a_[i] = a[i];
      n_[i] = enabled_ ? a[i] / al : 0.;
    }
  }

  // Does the new edge (p, q) of a candidate triangle cross the front edge (u, w) (unit vertex
  // normals nu, nw) in the projection along the axis, less than `height` apart along the axis
  // where they cross? The two segments must not share an endpoint.
  bool crosses(const Point_3& p, const Point_3& q, const Point_3& u, const Point_3& w,
               const Vector_3& nu, const Vector_3& nw, double height) const {
    if (!enabled_ || !(dot(n_, nu) > min_cosine && dot(n_, nw) > min_cosine))
      return false;
    const double P[3] = {to_double(p.x()), to_double(p.y()), to_double(p.z())};
    const double Q[3] = {to_double(q.x()), to_double(q.y()), to_double(q.z())};
    const double U[3] = {to_double(u.x()), to_double(u.y()), to_double(u.z())};
    const double W[3] = {to_double(w.x()), to_double(w.y()), to_double(w.z())};
    // exact: a semi-static filter on the four orientations, then the filtered predicate
    const int s0 = fast_side(P, Q, U, a_), s1 = fast_side(P, Q, W, a_);
    if (s0 != 2 && s0 == s1)
      return false;
    const int s2 = fast_side(U, W, P, a_), s3 = fast_side(U, W, Q, a_);
    if (s2 != 2 && s2 == s3)
      return false;
    const bool certain = s0 != 2 && s1 != 2 && s2 != 2 && s3 != 2; // then s0 = -s1, s2 = -s3
    if (!certain && !exact_(p, q, u, w, axis_))
      return false;
    // segments that cross farther apart than `height` along the axis are on other sheets
    return vertical_gap(P, Q, U, W, n_) < height;
  }

private:
  static double to_double(const typename K::FT& x) { return CGAL::to_double(x); }
  static double dot(const double* n, const Vector_3& v) {
    return n[0] * to_double(v.x()) + n[1] * to_double(v.y()) + n[2] * to_double(v.z());
  }
  // sign of det(b - a, x - a, n) (1 or -1) when the floating-point value certifies it, 2
  // otherwise
  static int fast_side(const double* A, const double* B, const double* X, const double* n) {
    const double u0 = B[0] - A[0], u1 = B[1] - A[1], u2 = B[2] - A[2];
    const double v0 = X[0] - A[0], v1 = X[1] - A[1], v2 = X[2] - A[2];
    const double t0 = u1 * v2 - u2 * v1, t1 = u2 * v0 - u0 * v2, t2 = u0 * v1 - u1 * v0;
    const double det = t0 * n[0] + t1 * n[1] + t2 * n[2];
    const double perm = (std::abs(u1 * v2) + std::abs(u2 * v1)) * std::abs(n[0]) +
                        (std::abs(u2 * v0) + std::abs(u0 * v2)) * std::abs(n[1]) +
                        (std::abs(u0 * v1) + std::abs(u1 * v0)) * std::abs(n[2]);
    // the differences, the products and the sums each add at most a few ulps relative to the
    // permanent: 1e-14 (about 90 ulps) is a safe bound
    const double err = 1e-14 * perm;
    if (!(perm > 1e-250)) // (near underflow the bound does not hold)
      return 2;
    if (det > err)
      return 1;
    if (det < -err)
      return -1;
    return 2;
  }
  // separation along the unit axis n of the segments (P, Q) and (U, W) at the point where
  // their projections come closest (floating point: it only selects the edges to test)
  static double vertical_gap(const double* P, const double* Q, const double* U, const double* W,
                             const double* n) {
    double e[3], f[3], r[3];
    for (int i = 0; i < 3; ++i) {
      e[i] = Q[i] - P[i];
      f[i] = W[i] - U[i];
      r[i] = P[i] - U[i];
    }
    auto flat = [&](double* v) {
      const double t = v[0] * n[0] + v[1] * n[1] + v[2] * n[2];
      for (int i = 0; i < 3; ++i)
        v[i] -= t * n[i];
      return t;
    };
    const double he = flat(e), hf = flat(f), hr = flat(r);
    // closest points of the projected segments: P + s e and U + t f
    auto d = [](const double* x, const double* y) { return x[0] * y[0] + x[1] * y[1] + x[2] * y[2]; };
    const double A = d(e, e), B = d(e, f), C = d(f, f), D = d(e, r), E = d(f, r);
    const double den = A * C - B * B;
    double s = 0, t = 0;
    if (den > 1e-12 * A * C && den > 0) {
      s = std::min(1.0, std::max(0.0, (B * E - C * D) / den));
    }
    t = C > 0 ? std::min(1.0, std::max(0.0, (B * s + E) / C)) : 0.0;
    s = A > 0 ? std::min(1.0, std::max(0.0, (B * t - D) / A)) : 0.0;
    return std::abs(hr + s * he - t * hf);
  }

  typename predicates::internal::Filtered<K, Projected_segments_meet>::type exact_;
  Vector_3 axis_ = Vector_3(0, 0, 0);
  double a_[3] = {0, 0, 0}, n_[3] = {0, 0, 0};
  bool enabled_ = false;
};

} // namespace internal
} // namespace Advancing_front_meshing
} // namespace CGAL

#endif
