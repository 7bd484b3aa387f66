// Copyright (c) 2026 The Advancing_front_meshing project.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s): The Advancing_front_meshing team

#ifndef CGAL_ADVANCING_FRONT_MESHING_INTERNAL_INTERVAL_BOUNDS_H
#define CGAL_ADVANCING_FRONT_MESHING_INTERNAL_INTERVAL_BOUNDS_H

// Certified interval utilities for the curvature bounds of Section 4.6.2 of the reference
// (Schreiner's dissertation): exact squares (4.6.2.1), a lower bound of |grad f|, upper bounds
// of the spectral radius r(H) of a symmetric 3x3 interval matrix (eq. 4.26-4.27 and more), the
// curvature bound kappa_max <= r(H)/|grad f| (eq. 4.18) with a tighter projected variant, and the
// range of a univariate cubic by splitting at the roots of its derivative (eq. 4.19-4.20).
//
// Every function here works on `CGAL::Interval_nt_advanced` and MUST be called with the FPU
// rounding mode set upward, i.e. inside a `CGAL::Protect_FPU_rounding<true>` held by the caller
// (as `Interval_nt_advanced` itself requires). The plain `double` arithmetic below relies on it:
// sums and products of non-negative doubles are then rounded up, so they are upper bounds.
// Symmetric 3x3 matrices are stored as 6 entries (xx, xy, xz, yy, yz, zz), as the Hessians of
// the `IsosurfaceField` concept.

#include <CGAL/FPU.h>
#include <CGAL/Interval_nt.h>
#include <CGAL/assertions.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

namespace CGAL {
namespace Advancing_front_meshing {
namespace internal {

// ------------------------------------------------------------------------------------- basics

// [x]^2 with the exact range of 4.6.2.1: [x0^2, x1^2] if x0 >= 0, [x1^2, x0^2] if x1 <= 0,
// [0, max(x0^2, x1^2)] if 0 is in [x]. `CGAL::square` implements exactly these three cases with
// directed rounding (unlike [x]*[x], which gives [x0 x1, ...] < 0 when 0 is in [x]).
inline Interval_nt_advanced interval_square(const Interval_nt_advanced& x) {
  return CGAL::square(x);
}

// max |t| over t in [x]
inline double interval_magnitude(const Interval_nt_advanced& x) {
  return (std::max)(-x.inf(), x.sup());
}

// v in [x]; true as well if [x] has a NaN bound (an enclosure that failed contains everything)
inline bool interval_contains(const Interval_nt_advanced& x, double v) {
  return !(x.inf() > v) && !(x.sup() < v);
}

// true if both bounds are numbers (possibly infinite)
inline bool interval_is_valid(const Interval_nt_advanced& x) {
  return x.inf() == x.inf() && x.sup() == x.sup();
}

inline Interval_nt_advanced interval_hull(const Interval_nt_advanced& a,
                                          const Interval_nt_advanced& b) {
  return Interval_nt_advanced((std::min)(a.inf(), b.inf()), (std::max)(a.sup(), b.sup()));
}

// [a] intersected with [b]: both enclose the same quantity, so the intersection does too. If they
// are disjoint (an enclosure was wrong, or a NaN crept in) `a` is returned unchanged.
inline Interval_nt_advanced interval_intersection(const Interval_nt_advanced& a,
                                                  const Interval_nt_advanced& b) {
  const double lo = (std::max)(a.inf(), b.inf()), hi = (std::min)(a.sup(), b.sup());
  if (!(lo <= hi))
    return a;
  return Interval_nt_advanced(lo, hi);
}

// a certified upper bound of sqrt(v) for v >= 0 (+infinity for +infinity or NaN)
inline double sqrt_up(double v) {
  if (!(v < std::numeric_limits<double>::infinity()))
    return std::numeric_limits<double>::infinity();
  return CGAL::sqrt(Interval_nt_advanced((std::max)(v, 0.))).sup();
}

// ------------------------------------------------------------------------------------ |grad f|

// a lower bound of |g| over all g in the box G (0 if the box contains the origin): the minimum
// of |g| over a box is attained componentwise at the mignitudes, which the exact squares give.
inline double gradient_norm_lower_bound(const std::array<Interval_nt_advanced, 3>& G) {
  CGAL_assertion(CGAL::FPU_get_cw() == CGAL_FE_UPWARD);
  for (const Interval_nt_advanced& g : G)
    if (!interval_is_valid(g))
      return 0;
  const Interval_nt_advanced s =
      interval_square(G[0]) + interval_square(G[1]) + interval_square(G[2]);
  if (!(s.inf() > 0))
    return 0;
  return CGAL::sqrt(s).inf();
}

// ------------------------------------------------------------------------- spectral radius r(H)

// Approximate eigenvalues of a symmetric 3x3 double matrix by cyclic Jacobi rotations (no
// transcendental functions, so it behaves in any rounding mode). Only used as a candidate that
// is then certified; its accuracy does not matter for correctness.
inline std::array<double, 3> approximate_symmetric_eigenvalues(const std::array<double, 6>& m) {
  double a[3][3] = {{m[0], m[1], m[2]}, {m[1], m[3], m[4]}, {m[2], m[4], m[5]}};
  static const int P[3] = {0, 0, 1}, Q[3] = {1, 2, 2};
  for (int sweep = 0; sweep < 12; ++sweep) {
    const double off = a[0][1] * a[0][1] + a[0][2] * a[0][2] + a[1][2] * a[1][2];
    const double diag = a[0][0] * a[0][0] + a[1][1] * a[1][1] + a[2][2] * a[2][2];
    if (!(off > 1e-36 * diag))
      break;
    for (int r = 0; r < 3; ++r) {
      const int p = P[r], q = Q[r];
      const double apq = a[p][q];
      if (apq == 0)
        continue;
      const double theta = (a[q][q] - a[p][p]) / (2 * apq);
      double t;
      if (std::abs(theta) > 1e150)
        t = 0.5 / theta;
      else
        t = (theta >= 0 ? 1. : -1.) / (std::abs(theta) + std::sqrt(theta * theta + 1));
      const double c = 1 / std::sqrt(t * t + 1), s = t * c;
      a[p][p] -= t * apq;
      a[q][q] += t * apq;
      a[p][q] = a[q][p] = 0;
      const int k = 3 - p - q;
      const double akp = a[k][p], akq = a[k][q];
      a[k][p] = a[p][k] = c * akp - s * akq;
      a[k][q] = a[q][k] = s * akp + c * akq;
    }
  }
  return {{a[0][0], a[1][1], a[2][2]}};
}

// true if every symmetric matrix of the interval matrix `m` is positive definite, certified by an
// interval LDL^T factorisation: its pivots enclose the pivots of every matrix of the box, and a
// symmetric matrix is positive definite iff all its pivots are positive.
inline bool is_certainly_positive_definite(const std::array<Interval_nt_advanced, 6>& m) {
  const Interval_nt_advanced& d1 = m[0];
  if (!(d1.inf() > 0))
    return false;
  const Interval_nt_advanced l1 = m[1] / d1, l2 = m[2] / d1;
  const Interval_nt_advanced d2 = m[3] - l1 * m[1];
  if (!(d2.inf() > 0))
    return false;
  const Interval_nt_advanced e = m[4] - l2 * m[1];
  const Interval_nt_advanced d3 = m[5] - l2 * m[2] - interval_square(e) / d2;
  return d3.inf() > 0;
}

// a certified upper bound of r(C) for a symmetric double matrix C: mu slightly above the
// approximate max |eigenvalue|, certified by checking that mu I - C and mu I + C are positive
// definite (then every eigenvalue lies in (-mu, mu)). +infinity if no candidate is certified.
inline double certified_spectral_radius_of_point_matrix(const std::array<double, 6>& c) {
  double scale = 0;
  for (double v : c)
    scale = (std::max)(scale, std::abs(v));
  if (scale == 0)
    return 0;
  if (!(scale < std::numeric_limits<double>::infinity()))
    return std::numeric_limits<double>::infinity();
  const std::array<double, 3> ev = approximate_symmetric_eigenvalues(c);
  const double r0 = (std::max)({std::abs(ev[0]), std::abs(ev[1]), std::abs(ev[2]), scale});
  // the margin must dominate the rounding errors of the interval LDL^T (a few ulps of `scale`)
  for (double margin : {1e-12, 1e-9, 1e-6, 1e-3}) {
    const double mu = r0 + margin * scale;
    std::array<Interval_nt_advanced, 6> mp, mm;
    for (int k = 0; k < 6; ++k) {
      const bool is_diagonal = (k == 0 || k == 3 || k == 5);
      const Interval_nt_advanced ck(c[k]);
      mp[k] = is_diagonal ? Interval_nt_advanced(mu) - ck : -ck;
      mm[k] = is_diagonal ? Interval_nt_advanced(mu) + ck : ck;
    }
    if (is_certainly_positive_definite(mp) && is_certainly_positive_definite(mm))
      return mu;
  }
  return std::numeric_limits<double>::infinity();
}

// A certified lower bound of r(C) for a symmetric double matrix C (round-upward mode): for a
// symmetric matrix ||C w|| <= r(C) ||w||, and the ratios of two power steps from the column of C
// of largest norm, enclosed by interval arithmetic, only increase towards r(C). Used to skip the
// eigenvalue certification of bound 5 below where that bound cannot win.
inline double spectral_radius_lower_bound(const std::array<double, 6>& c) {
  typedef Interval_nt_advanced I;
  static const int idx[3][3] = {{0, 1, 2}, {1, 3, 4}, {2, 4, 5}};
  int k = 0;
  double best_norm = -1;
  for (int j = 0; j < 3; ++j) {
    const double n = c[idx[0][j]] * c[idx[0][j]] + c[idx[1][j]] * c[idx[1][j]] +
                     c[idx[2][j]] * c[idx[2][j]];
    if (n > best_norm) {
      best_norm = n;
      k = j;
    }
  }
  double w[3] = {c[idx[0][k]], c[idx[1][k]], c[idx[2][k]]};
  double lower = 0;
  for (int step = 0; step < 2; ++step) {
    I z[3];
    for (int i = 0; i < 3; ++i)
      z[i] = I(c[idx[i][0]]) * w[0] + I(c[idx[i][1]]) * w[1] + I(c[idx[i][2]]) * w[2];
    const I zz = interval_square(z[0]) + interval_square(z[1]) + interval_square(z[2]);
    const I ww = interval_square(I(w[0])) + interval_square(I(w[1])) + interval_square(I(w[2]));
    if (!(ww.sup() > 0 && ww.sup() < std::numeric_limits<double>::infinity() &&
          zz.inf() >= 0))
      break;
    const double ratio = CGAL::sqrt(I(zz.inf()) / I(ww.sup())).inf();
    if (ratio >= 0 && ratio < std::numeric_limits<double>::infinity())
      lower = (std::max)(lower, ratio);
    for (int i = 0; i < 3; ++i) {
      w[i] = z[i].inf() + (z[i].sup() - z[i].inf()) * 0.5;
      if (!(std::abs(w[i]) < std::numeric_limits<double>::infinity()))
        return lower;
    }
  }
  return lower;
}

// An upper bound of the spectral radius r(H) = max |lambda(H)| over every symmetric matrix H of
// the interval matrix `H` (6 entries xx, xy, xz, yy, yz, zz): the minimum of five valid bounds.
//
// 1. ||H||_F <= || |H| ||_F and 2. ||H||_inf <= || |H| ||_inf, with |H| the matrix of entry
//    magnitudes (any consistent norm bounds r). For a symmetric matrix Gershgorin's discs give
//    |lambda| <= max_i (|h_ii| + sum_{j != i} |h_ij|), which is this same row-sum bound, so it is
//    not computed twice.
// 3. and 4. eq. 4.27, r(H) <= min(||H^2||_F^(1/2), ||H^2||_inf^(1/2)) (eq. 4.26 with k = 2). NOTE:
//    the reference writes ||A||_F = sum_ij a_ij^2, which is the SQUARED Frobenius norm; the norm
//    is ||A||_F = sqrt(sum_ij a_ij^2), and that is what is used here, i.e. the bound is
//    (sum_ij (H^2)_ij^2)^(1/4). (The text's version is not just looser: for ||H^2|| < 1 it is
//    smaller than r(H), e.g. H = 0.1 I gives 0.017 < 0.1; the test catches it.) H^2 is enclosed
//    with the dependency-reducing forms (H^2)_ii = h_ii^2 + h_ij^2 + h_ik^2 (exact squares) and
//    (H^2)_ij = h_ij (h_ii + h_jj) + h_ik h_jk ({i, j, k} = {0, 1, 2}).
// 5. Weyl's inequality around the midpoint matrix C with radius matrix R (|H - C| <= R
//    entrywise): r(H) <= r(C) + ||H - C||_2 <= r(C) + min(||R||_F, ||R||_inf), with r(C)
//    certified by certified_spectral_radius_of_point_matrix(). This one is nearly exact on thin
//    boxes, where the norm bounds can overestimate by up to sqrt(3).
inline double spectral_radius_upper_bound(const std::array<Interval_nt_advanced, 6>& H) {
  CGAL_assertion(CGAL::FPU_get_cw() == CGAL_FE_UPWARD);
  const double inf = std::numeric_limits<double>::infinity();
  for (const Interval_nt_advanced& h : H)
    if (!interval_is_valid(h))
      return inf;
  // 0 xx, 1 xy, 2 xz, 3 yy, 4 yz, 5 zz ; idx[i][j] gives the storage index of entry (i, j)
  static const int idx[3][3] = {{0, 1, 2}, {1, 3, 4}, {2, 4, 5}};
  std::array<double, 6> a;
  for (int k = 0; k < 6; ++k)
    a[k] = interval_magnitude(H[k]);
  // 1. and 2.
  const double frob2 =
      a[0] * a[0] + a[3] * a[3] + a[5] * a[5] + 2 * (a[1] * a[1] + a[2] * a[2] + a[4] * a[4]);
  double best = sqrt_up(frob2);
  double row_max = 0;
  for (int i = 0; i < 3; ++i)
    row_max = (std::max)(row_max, a[idx[i][0]] + a[idx[i][1]] + a[idx[i][2]]);
  best = (std::min)(best, row_max);

  // 3. and 4.: H^2
  std::array<Interval_nt_advanced, 6> S;
  for (int i = 0; i < 3; ++i) {
    const int j = (i + 1) % 3, k = (i + 2) % 3;
    S[idx[i][i]] = interval_square(H[idx[i][i]]) + interval_square(H[idx[i][j]]) +
                   interval_square(H[idx[i][k]]);
  }
  for (int i = 0; i < 3; ++i)
    for (int j = i + 1; j < 3; ++j) {
      const int k = 3 - i - j;
      S[idx[i][j]] = H[idx[i][j]] * (H[idx[i][i]] + H[idx[j][j]]) + H[idx[i][k]] * H[idx[j][k]];
    }
  std::array<double, 6> s;
  for (int k = 0; k < 6; ++k)
    s[k] = interval_magnitude(S[k]);
  const double frob2_s =
      s[0] * s[0] + s[3] * s[3] + s[5] * s[5] + 2 * (s[1] * s[1] + s[2] * s[2] + s[4] * s[4]);
  best = (std::min)(best, sqrt_up(sqrt_up(frob2_s)));
  double row_max_s = 0;
  for (int i = 0; i < 3; ++i)
    row_max_s = (std::max)(row_max_s, s[idx[i][0]] + s[idx[i][1]] + s[idx[i][2]]);
  best = (std::min)(best, sqrt_up(row_max_s));

  // 5. midpoint + Weyl
  std::array<double, 6> c, r;
  bool finite = true;
  for (int k = 0; k < 6; ++k) {
    if (!(std::abs(H[k].inf()) < inf && std::abs(H[k].sup()) < inf)) {
      finite = false;
      break;
    }
    c[k] = H[k].inf() + (H[k].sup() - H[k].inf()) * 0.5; // any point of the interval will do
    c[k] = (std::min)((std::max)(c[k], H[k].inf()), H[k].sup());
    r[k] = (std::max)(H[k].sup() - c[k], c[k] - H[k].inf()); // rounded up
  }
  if (finite) {
    const double r_frob = sqrt_up(r[0] * r[0] + r[3] * r[3] + r[5] * r[5] +
                                  2 * (r[1] * r[1] + r[2] * r[2] + r[4] * r[4]));
    double r_row = 0;
    for (int i = 0; i < 3; ++i)
      r_row = (std::max)(r_row, r[idx[i][0]] + r[idx[i][1]] + r[idx[i][2]]);
    const double radius = (std::min)(r_frob, r_row);
    // The certified r(C) is at least spectral_radius_lower_bound(C), and the sum below is rounded
    // up (monotone): where that lower bound already gives at least `best`, bound 5 cannot lower
    // it and its (costly) eigenvalue certification is skipped (same result).
    if (!(spectral_radius_lower_bound(c) + radius >= best)) {
      const double rc = certified_spectral_radius_of_point_matrix(c);
      if (rc < inf)
        best = (std::min)(best, rc + radius);
    }
  }
  return best;
}

// --------------------------------------------------------------------------- curvature bound

// An upper bound of the maximum absolute principal curvature kappa_max = r(G) of the level sets,
// G = P H P / |g| (eq. 4.2-4.4), over every point whose gradient lies in the box `G` and Hessian
// in `H`; +infinity if the box of gradients contains 0. The minimum of two valid bounds:
//  - eq. 4.18: kappa_max <= r(H) / |g|;
//  - the projected bound (an improvement over the text): with Q = |g|^2 I - g g^T = |g|^2 P,
//    Q H Q = |g|^4 P H P, so kappa_max = r(Q H Q) / |g|^5. Q is polynomial in g
//    (Q_ii = g_j^2 + g_k^2 with exact squares, Q_ij = -g_i g_j) and the normal-normal part of H,
//    which dominates eq. 4.18 for anisotropic fields (an ellipsoid's poles, a volume's steep
//    transition across the surface), drops out. The gradient is first scaled by a power of two
//    (exact) so that |g|^5 neither overflows nor underflows.
inline double max_curvature_upper_bound(const std::array<Interval_nt_advanced, 3>& G,
                                        const std::array<Interval_nt_advanced, 6>& H) {
  const double inf = std::numeric_limits<double>::infinity();
  const double g_low = gradient_norm_lower_bound(G);
  if (!(g_low > 0))
    return inf;
  double best = spectral_radius_upper_bound(H) / g_low; // rounded up
  if (!(best >= 0))
    best = inf;

  // projected bound, with g scaled by 2^-e (|g| ~ 1 after scaling): kappa = r(Q H Q) / (|g|^5 2^e)
  double gmax = 0;
  for (int i = 0; i < 3; ++i)
    gmax = (std::max)(gmax, interval_magnitude(G[i]));
  if (!(gmax < inf))
    return best;
  int e = 0;
  std::frexp(gmax, &e);
  if (e > 1000 || e < -1000)
    return best;
  const Interval_nt_advanced down(std::ldexp(1., -e)); // exact powers of two
  std::array<Interval_nt_advanced, 3> g;
  for (int i = 0; i < 3; ++i)
    g[i] = G[i] * down;
  static const int idx[3][3] = {{0, 1, 2}, {1, 3, 4}, {2, 4, 5}};
  Interval_nt_advanced q[3][3];
  for (int i = 0; i < 3; ++i) {
    const int j = (i + 1) % 3, k = (i + 2) % 3;
    q[i][i] = interval_square(g[j]) + interval_square(g[k]);
  }
  for (int i = 0; i < 3; ++i)
    for (int j = i + 1; j < 3; ++j)
      q[i][j] = q[j][i] = -(g[i] * g[j]);
  Interval_nt_advanced hq[3][3]; // H Q
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      hq[i][j] = H[idx[i][0]] * q[0][j] + H[idx[i][1]] * q[1][j] + H[idx[i][2]] * q[2][j];
  std::array<Interval_nt_advanced, 6> qhq;
  for (int i = 0; i < 3; ++i)
    for (int j = i; j < 3; ++j)
      qhq[idx[i][j]] = q[i][0] * hq[0][j] + q[i][1] * hq[1][j] + q[i][2] * hq[2][j];
  const double rq = spectral_radius_upper_bound(qhq);
  const Interval_nt_advanced n2 =
      interval_square(g[0]) + interval_square(g[1]) + interval_square(g[2]);
  if (!(n2.inf() > 0) || !(rq < inf))
    return best;
  const Interval_nt_advanced s(n2.inf());
  const double g5 = (s * s * CGAL::sqrt(s)).inf(); // a lower bound of |g / 2^e|^5
  if (!(g5 > 0))
    return best;
  // (rq / g5) 2^-e, rounded up
  const double kappa = (Interval_nt_advanced(rq) / Interval_nt_advanced(g5) * down).sup();
  if (kappa >= 0)
    best = (std::min)(best, kappa);
  return best;
}

// ---------------------------------------------------------------------------- cubic enclosure

// p(x) = c0 + c1 x + c2 x^2 + c3 x^3 by Horner's scheme (an enclosure, with dependency)
inline Interval_nt_advanced cubic_horner(const std::array<Interval_nt_advanced, 4>& c,
                                         const Interval_nt_advanced& x) {
  return c[0] + x * (c[1] + x * (c[2] + x * c[3]));
}

// p'(x) = c1 + 2 c2 x + 3 c3 x^2 by Horner's scheme
inline Interval_nt_advanced cubic_derivative_horner(const std::array<Interval_nt_advanced, 4>& c,
                                                    const Interval_nt_advanced& x) {
  return c[1] + x * (2 * c[2] + x * (3 * c[3]));
}

// the range of p over the (small) interval y, by the mean-value form p(m) + p'(y)(y - m)
// intersected with Horner's form; tight around a critical point, where p'(y) is small.
inline Interval_nt_advanced cubic_mean_value(const std::array<Interval_nt_advanced, 4>& c,
                                             const Interval_nt_advanced& y) {
  double m = y.inf() + (y.sup() - y.inf()) * 0.5;
  m = (std::min)((std::max)(m, y.inf()), y.sup());
  const Interval_nt_advanced mv =
      cubic_horner(c, Interval_nt_advanced(m)) + cubic_derivative_horner(c, y) * (y - m);
  return interval_intersection(cubic_horner(c, y), mv);
}

// An enclosure of { p(x) : x in [x] } for the cubic p(x) = c0 + c1 x + c2 x^2 + c3 x^3 whose
// coefficients are intervals (point coefficients convert implicitly), following eq. 4.19-4.20:
// between the roots of p' the cubic is monotone, so its extrema over [x] are attained at the two
// endpoints or at a real root of p' inside [x]. Certified under rounding because the roots of p'
// are not computed as doubles but enclosed: with A = 3 c3, B = 2 c2, C = c1 and the discriminant
// D = B^2 - 4AC, every real root lies in (-B -+ sqrt(D+)) / (2A) (interval evaluation) and, when
// 0 is not in [B], also in the cancellation-free q/A and C/q with q = -(B + sign(B) sqrt(D+))/2;
// the range is the hull of p at the endpoints and of p over each root enclosure (intersected with
// [x]), the latter by the mean-value form. If [A] contains 0 (a nearly quadratic p) the critical
// points cannot be separated that way, and the mean-value/Horner enclosure of [x] is returned.
inline Interval_nt_advanced cubic_range(const std::array<Interval_nt_advanced, 4>& c,
                                        const Interval_nt_advanced& x) {
  CGAL_assertion(CGAL::FPU_get_cw() == CGAL_FE_UPWARD);
  if (!interval_is_valid(x) || !interval_is_valid(c[0]) || !interval_is_valid(c[1]) ||
      !interval_is_valid(c[2]) || !interval_is_valid(c[3]))
    return Interval_nt_advanced::largest();
  Interval_nt_advanced r = interval_hull(cubic_horner(c, Interval_nt_advanced(x.inf())),
                                         cubic_horner(c, Interval_nt_advanced(x.sup())));
  if (x.inf() == x.sup())
    return r;
  const Interval_nt_advanced A = 3 * c[3], B = 2 * c[2], C = c[1];
  auto add_critical = [&](const Interval_nt_advanced& root) {
    const double lo = (std::max)(root.inf(), x.inf()), hi = (std::min)(root.sup(), x.sup());
    if (lo <= hi)
      r = interval_hull(r, cubic_mean_value(c, Interval_nt_advanced(lo, hi)));
  };
  if (A.inf() == 0 && A.sup() == 0) { // p' is linear: C + B x
    if (B.inf() > 0 || B.sup() < 0)
      add_critical(-C / B);
    else if (!(C.inf() > 0 || C.sup() < 0))
      return interval_hull(r, cubic_mean_value(c, x));
    return r; // p' = C != 0: monotone
  }
  if (!(A.inf() > 0 || A.sup() < 0))
    return interval_hull(r, cubic_mean_value(c, x));
  const Interval_nt_advanced D = interval_square(B) - 4 * A * C;
  if (D.sup() < 0)
    return r; // p' has no real root: p is monotone on [x]
  const Interval_nt_advanced sq =
      CGAL::sqrt(Interval_nt_advanced((std::max)(D.inf(), 0.), D.sup()));
  Interval_nt_advanced minus = (-B - sq) / (2 * A), plus = (-B + sq) / (2 * A);
  if (B.inf() > 0 || B.sup() < 0) {
    const bool positive = B.inf() > 0;
    const Interval_nt_advanced q = positive ? -(B + sq) / 2 : (sq - B) / 2;
    // positive B: q/A is the "minus" root, C/q the "plus" one; negative B: the other way round
    const Interval_nt_advanced qa = q / A, cq = C / q;
    minus = interval_intersection(minus, positive ? qa : cq);
    plus = interval_intersection(plus, positive ? cq : qa);
  }
  add_critical(minus);
  add_critical(plus);
  return r;
}

} // namespace internal
} // namespace Advancing_front_meshing
} // namespace CGAL

#endif // CGAL_ADVANCING_FRONT_MESHING_INTERNAL_INTERVAL_BOUNDS_H
