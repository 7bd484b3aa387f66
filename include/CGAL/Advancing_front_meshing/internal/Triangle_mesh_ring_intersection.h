// Copyright (c) 2026 The Advancing_front_meshing project.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s): The Advancing_front_meshing team

#ifndef CGAL_ADVANCING_FRONT_MESHING_INTERNAL_TRIANGLE_MESH_RING_INTERSECTION_H
#define CGAL_ADVANCING_FRONT_MESHING_INTERNAL_TRIANGLE_MESH_RING_INTERSECTION_H

// Edge-length-preserving projection on a triangle mesh (Section 4.2.1 of the reference): the
// exact intersection of the ring {x : |x-p1| = d1, |x-p2| = d2} with the mesh, found by a
// traversal of the face tree whose node test keeps the boxes that may meet the half ring around
// the tentative point, and an analytic circle-triangle intersection at the leaves.
//
// The ring is c + r (cos(a) u + sin(a) v), with w the unit axis p1p2, u the unit direction of
// the tentative point seen from c in the ring plane and v = w x u; only |a| <= 90 degrees is
// searched. Everything is computed in double precision, with no allocation.

#include <CGAL/Advancing_front_meshing/internal/Triangle_mesh_data.h>
#include <CGAL/Bbox_3.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>

namespace CGAL {
namespace Advancing_front_meshing {
namespace internal {

struct Triangle_mesh_ring_query {
  double c[3], w[3], u[3], v[3], r;
  double p1[3], p2[3], d1, d2;
  double nh[3];        // normal hint
  double lo[3], hi[3]; // bounding box of the searched arc (padded)
  double pad;          // absolute tolerance of the face tests
  double prune_pad;    // absolute tolerance of the box tests (>= pad)
  double cos_prune;    // boxes are searched for the arc cos(a) >= cos_prune (0: the half ring)
  double cos_accept;   // intersections with cos(a) < cos_accept are ignored (-1e-12: the half ring)
  static constexpr double bary_tolerance = 1e-10;

  static double dot(const double a[3], const double b[3]) {
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
  }

  // sets up the ring; false if it does not exist or the tentative point is on its axis
  bool set(const double P1[3], const double P2[3], double D1, double D2, const double T[3],
           const double N[3]) {
    double axis[3] = {P2[0] - P1[0], P2[1] - P1[1], P2[2] - P1[2]};
    const double L = std::sqrt(dot(axis, axis));
    if (!(L > 0) || !std::isfinite(L) || !(D1 > 0) || !(D2 > 0) || !std::isfinite(D1) ||
        !std::isfinite(D2))
      return false;
    for (int i = 0; i < 3; ++i) {
      w[i] = axis[i] / L;
      p1[i] = P1[i];
      p2[i] = P2[i];
      nh[i] = N[i];
    }
    d1 = D1;
    d2 = D2;
    const double a = (L * L + D1 * D1 - D2 * D2) / (2 * L);
    const double r2 = D1 * D1 - a * a;
    if (!(r2 > 0))
      return false;
    r = std::sqrt(r2);
    for (int i = 0; i < 3; ++i)
      c[i] = P1[i] + a * w[i];
    double tc[3] = {T[0] - c[0], T[1] - c[1], T[2] - c[2]};
    const double tw = dot(tc, w);
    for (int i = 0; i < 3; ++i)
      tc[i] -= tw * w[i];
    const double tl = std::sqrt(dot(tc, tc));
    if (!(tl > 1e-12 * r))
      return false;
    for (int i = 0; i < 3; ++i)
      u[i] = tc[i] / tl;
    v[0] = w[1] * u[2] - w[2] * u[1];
    v[1] = w[2] * u[0] - w[0] * u[2];
    v[2] = w[0] * u[1] - w[1] * u[0];
    const double cmax = (std::max)({std::abs(c[0]), std::abs(c[1]), std::abs(c[2]), r});
    pad = 1e-9 * r + 1e-12 * cmax;
    prune_pad = pad;
    cos_prune = 0;
    cos_accept = -1e-12;
    // bounding box of c + r(cos a u + sin a v), |a| <= pi/2 (cos a >= 0): the extremes are the
    // end points c +- r v and, when the stationary point lies in the half, c +- r |(u_i, v_i)|
    for (int i = 0; i < 3; ++i) {
      const double m = r * std::sqrt(u[i] * u[i] + v[i] * v[i]);
      const double e = r * std::abs(v[i]);
      hi[i] = c[i] + (u[i] >= 0 ? m : e) + pad;
      lo[i] = c[i] - (u[i] <= 0 ? m : e) - pad;
    }
    return true;
  }

  // Restricts the search to the arc |a| <= alpha_accept around the tentative direction:
  // intersections outside it are ignored, boxes are pruned against the wider arc
  // |a| <= alpha_prune (cos_prune < cos_accept) with the tolerance grown by `extra_pad`. The face
  // tests (and so the intersections found and their order) are those of the half ring: the best
  // intersection of the restricted search, when there is one, is the best of the half ring (a
  // better one lies in the narrow arc too, within its face's box by the barycentric tolerance,
  // so its face is not pruned: the wider pruning arc and `extra_pad` keep a margin of about
  // r (cos(alpha_accept) - cos(alpha_prune)) for the tolerance).
  void restrict_arc(double cos_p, double sin_p, double cos_a, double extra_pad) {
    cos_prune = cos_p;
    cos_accept = cos_a;
    prune_pad = pad + extra_pad;
    // bounding box of c + r (cos(a) u + sin(a) v), |a| <= alpha_prune: the end points, and the
    // extreme r |(u_i, v_i)| of coordinate i where its stationary angle lies in the arc
    for (int i = 0; i < 3; ++i) {
      const double m = r * std::sqrt(u[i] * u[i] + v[i] * v[i]);
      const double e0 = r * (cos_p * u[i] + sin_p * v[i]), e1 = r * (cos_p * u[i] - sin_p * v[i]);
      const double mx = r * u[i] >= m * cos_p ? m : (std::max)(e0, e1);
      const double mn = -r * u[i] >= m * cos_p ? -m : (std::min)(e0, e1);
      hi[i] = c[i] + mx + prune_pad;
      lo[i] = c[i] + mn - prune_pad;
    }
  }

  // may the box contain a point of the searched arc?
  bool may_meet(const CGAL::Bbox_3& b) const {
    const double blo[3] = {b.xmin(), b.ymin(), b.zmin()};
    const double bhi[3] = {b.xmax(), b.ymax(), b.zmax()};
    return may_meet(blo, bhi);
  }

  bool may_meet(const double blo[3], const double bhi[3]) const {
    for (int i = 0; i < 3; ++i)
      if (bhi[i] < lo[i] || blo[i] > hi[i])
        return false;
    double m[3], h[3];
    for (int i = 0; i < 3; ++i) {
      m[i] = 0.5 * (blo[i] + bhi[i]) - c[i];
      h[i] = 0.5 * (bhi[i] - blo[i]);
    }
    // the ring plane crosses the box
    const double wh = std::abs(w[0]) * h[0] + std::abs(w[1]) * h[1] + std::abs(w[2]) * h[2];
    if (std::abs(dot(w, m)) > wh + prune_pad)
      return false;
    // the half space (x - c).u >= r cos_prune meets the box
    const double uh = std::abs(u[0]) * h[0] + std::abs(u[1]) * h[1] + std::abs(u[2]) * h[2];
    if (dot(u, m) + uh < r * cos_prune - prune_pad)
      return false;
    // the box meets both spheres |x - p1| = d1 and |x - p2| = d2
    return meets_sphere(blo, bhi, p1, d1) && meets_sphere(blo, bhi, p2, d2);
  }

  bool meets_sphere(const double blo[3], const double bhi[3], const double p[3], double d) const {
    double dmin = 0, dmax = 0;
    for (int i = 0; i < 3; ++i) {
      const double a = blo[i] - p[i], b = p[i] - bhi[i];
      const double e = a > 0 ? a : (b > 0 ? b : 0);
      dmin += e * e;
      const double f = (std::max)(std::abs(a), std::abs(b));
      dmax += f * f;
    }
    const double dp = d + prune_pad, dm = d - prune_pad;
    return dmin <= dp * dp && (dm <= 0 || dmax >= dm * dm);
  }
};

// The ring search: `run()` traverses the face tree of the data, visiting every box the half
// ring may meet, and keeps, among the ring-face intersections whose interpolated normal agrees
// with the hint, the one closest in angle to the tentative point. `Data` is a
// `Triangle_mesh_data`.
template <class Data>
class Triangle_mesh_ring_search {
  typedef Triangle_mesh_ring_query Query;

public:
  Triangle_mesh_ring_search(const Query& q, const Data& data) : q_(q), data_(data) {}

  void run() {
    data_.tree.traverse([this](const double lo[3], const double hi[3]) { return q_.may_meet(lo, hi); },
                        [this](std::uint32_t f) { test_face(f); });
  }

  bool found() const { return found_; }
  std::size_t face() const { return face_; }
  const double* point() const { return x_; }
  const double* normal() const { return n_; }
  double cosine() const { return best_cos_; }

private:
  static double dot(const double a[3], const double b[3]) { return Query::dot(a, b); }

  void test_face(std::size_t f) {
    double P[3][3];
    data_.face_points(f, P);
    // reject faces entirely on one side of the ring plane, or outside the half ring's box
    int above = 0, below = 0;
    for (int k = 0; k < 3; ++k) {
      const double d[3] = {P[k][0] - q_.c[0], P[k][1] - q_.c[1], P[k][2] - q_.c[2]};
      const double s = dot(q_.w, d);
      above += s > q_.pad;
      below += s < -q_.pad;
    }
    if (above == 3 || below == 3)
      return;
    for (int i = 0; i < 3; ++i) {
      const double mn = (std::min)({P[0][i], P[1][i], P[2][i]});
      const double mx = (std::max)({P[0][i], P[1][i], P[2][i]});
      if (mx < q_.lo[i] || mn > q_.hi[i])
        return;
    }
    const double e1[3] = {P[1][0] - P[0][0], P[1][1] - P[0][1], P[1][2] - P[0][2]};
    const double e2[3] = {P[2][0] - P[0][0], P[2][1] - P[0][1], P[2][2] - P[0][2]};
    double nt[3] = {e1[1] * e2[2] - e1[2] * e2[1], e1[2] * e2[0] - e1[0] * e2[2],
                    e1[0] * e2[1] - e1[1] * e2[0]};
    const double len = std::sqrt(dot(nt, nt));
    if (!(len > 0))
      return;
    for (double& x : nt)
      x /= len;
    // plane of the face: nt.(x - P0) = 0; on the ring: C + A cos(a) + B sin(a) = 0
    const double cp0[3] = {q_.c[0] - P[0][0], q_.c[1] - P[0][1], q_.c[2] - P[0][2]};
    const double C = dot(nt, cp0);
    const double A = q_.r * dot(nt, q_.u);
    const double B = q_.r * dot(nt, q_.v);
    const double R = std::sqrt(A * A + B * B);
    if (!(R > 1e-12 * q_.r)) { // ring plane parallel to the face
      if (std::abs(C) <= q_.pad)
        coplanar(f, P);
      return;
    }
    double rho = -C / R; // cos(a - phi) = rho, with (cos phi, sin phi) = (A, B) / R
    if (rho > 1 + 1e-12 || rho < -1 - 1e-12)
      return;
    rho = rho > 1 ? 1 : (rho < -1 ? -1 : rho);
    const double sa = std::sqrt((std::max)(0., 1 - rho * rho));
    const double cph = A / R, sph = B / R;
    candidate(f, P, cph * rho - sph * sa, sph * rho + cph * sa);
    if (sa > 0)
      candidate(f, P, cph * rho + sph * sa, sph * rho - cph * sa);
  }

  // the ring lies in the plane of the face: the best point of the arc inside the face is the
  // tentative direction itself or a crossing of the ring with an edge
  void coplanar(std::size_t f, const double P[3][3]) {
    candidate(f, P, 1, 0);
    for (int k = 0; k < 3; ++k) {
      const double* a = P[k];
      const double* b = P[(k + 1) % 3];
      const double e[3] = {b[0] - a[0], b[1] - a[1], b[2] - a[2]};
      const double m[3] = {a[0] - q_.c[0], a[1] - q_.c[1], a[2] - q_.c[2]};
      const double ee = dot(e, e), em = dot(e, m), mm = dot(m, m) - q_.r * q_.r;
      const double disc = em * em - ee * mm;
      if (!(ee > 0) || disc < 0)
        continue;
      const double sq = std::sqrt(disc);
      for (double s : {(-em - sq) / ee, (-em + sq) / ee}) {
        if (s < -1e-12 || s > 1 + 1e-12)
          continue;
        const double d[3] = {m[0] + s * e[0], m[1] + s * e[1], m[2] + s * e[2]};
        candidate(f, P, dot(d, q_.u), dot(d, q_.v));
      }
    }
  }

  // the ring point at angle (cs, sn) (not necessarily normalized), if it is in face f
  void candidate(std::size_t f, const double P[3][3], double cs, double sn) {
    const double l = std::sqrt(cs * cs + sn * sn);
    if (!(l > 0))
      return;
    cs /= l;
    sn /= l;
    if (cs < q_.cos_accept || (found_ && cs <= best_cos_))
      return;
    double x[3];
    for (int i = 0; i < 3; ++i)
      x[i] = q_.c[i] + q_.r * (cs * q_.u[i] + sn * q_.v[i]);
    const std::array<double, 3> b = triangle_barycentric(P, x);
    if (b[0] < -Query::bary_tolerance || b[1] < -Query::bary_tolerance ||
        b[2] < -Query::bary_tolerance)
      return;
    double n[3];
    data_.interpolate_normal(f, clamp_barycentric(b), n);
    if (!(dot(n, q_.nh) > 0))
      return;
    found_ = true;
    best_cos_ = cs;
    face_ = f;
    for (int i = 0; i < 3; ++i) {
      x_[i] = x[i];
      n_[i] = n[i];
    }
  }

  const Query& q_;
  const Data& data_;
  bool found_ = false;
  double best_cos_ = -std::numeric_limits<double>::infinity();
  std::size_t face_ = 0;
  double x_[3] = {0, 0, 0};
  double n_[3] = {0, 0, 0};
};

} // namespace internal
} // namespace Advancing_front_meshing
} // namespace CGAL

#endif // CGAL_ADVANCING_FRONT_MESHING_INTERNAL_TRIANGLE_MESH_RING_INTERSECTION_H
