// Copyright (c) 2026 The Advancing_front_meshing project.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s): The Advancing_front_meshing team

#ifndef CGAL_ADVANCING_FRONT_MESHING_INTERNAL_VOLUME_SPLINE_H
#define CGAL_ADVANCING_FRONT_MESHING_INTERNAL_VOLUME_SPLINE_H

// Tensor-product cubic splines on one grid cell (Section 4.6.2.2 of the reference): point
// evaluation of f, its gradient and its Hessian, and certified enclosures of f and of its
// partial derivatives up to order 3 over an axis-aligned sub-box of the cell.
//
// Coordinates. In a cell, u, v, w in [0, 1] are the local coordinates along x, y, z
// (x = x0 + s_x u). The spline is f = sum_abc p_abc b_a(u) b_b(v) b_c(w) (eq. 4.21) over the
// 4x4x4 samples around the cell, with b_a(u) = sum_k P[k][a] u^k (P is the transposed basis
// matrix M of eq. 4.22 with the rows reordered by increasing power).
//
// Enclosures. Everything is computed with Interval_nt_advanced (the caller holds a
// Protect_FPU_rounding<true>), the basis coefficients included, so all rounding errors are
// accounted for. Two forms of the polynomial can be bounded and intersected (the second one only
// on request: it never narrowed the first in the measurements of test_volume):
//  - the power form (eq. 4.25), re-expanded about the box (Taylor shift to the lower corner,
//    scaling to [0,1]^3) and converted to the Bernstein basis of the box: the range of a
//    polynomial lies in the hull of its Bernstein coefficients; partial derivatives are
//    differences of these coefficients; restricting to a face, an edge or a corner of the box
//    is taking a sub-block of them (exact: they are the Bernstein coefficients of the
//    restriction);
//  - the spline basis form (eq. 4.21) with the derivative basis functions: with c the middle of
//    the sample range, f = c + sum (p - c) b_a b_b b_c (the basis is a partition of unity) and
//    each factor replaced by its range over the box.
// Monotonicity (4.6.2.2): the third derivatives bound the range of the Hessian entries, the
// Hessian the gradient and the gradient f: if a partial derivative of g in x has a constant
// sign over the box, the minimum and the maximum of g are taken on opposite x-faces, and the
// enclosure of g is the hull of the Bernstein coefficients of those faces (of corners if all
// three partials have a sign).
//
// Boxes of width below `volume_thin_width` along an axis (faces, edges, points, very small boxes)
// use the Taylor form about the lower end along that axis instead of the Bernstein form, so that
// derivatives across the box stay available and are not divided by a tiny width.

#include <CGAL/Advancing_front_meshing/Meshing_error.h>

#include <CGAL/FPU.h>
#include <CGAL/Interval_nt.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <limits>

namespace CGAL {
namespace Advancing_front_meshing {
namespace internal {

typedef CGAL::Interval_nt_advanced Volume_interval;

// The four basis functions of a uniform cubic spline in the power basis: b_a(u) = sum_k
// P[k][a] u^k. `P` rounded to nearest (point evaluation), `PI` certified enclosures (bounds).
struct Spline_basis {
  std::array<std::array<double, 4>, 4> P;
  std::array<std::array<Volume_interval, 4>, 4> PI;
  bool nonnegative = true; // all b_a >= 0 on [0,1] (B-spline: convex-hull property)
  double tension = 0;      // cardinal splines: tau

  // uniform cubic B-spline, M of eq. 4.23
  static Spline_basis b_spline() {
    Spline_basis s;
    // M rows (u^3, u^2, u, 1) times 6
    const double M6[4][4] = {{-1, 3, -3, 1}, {3, -6, 3, 0}, {-3, 0, 3, 0}, {1, 4, 1, 0}};
    {
      CGAL::Protect_FPU_rounding<true> guard;
      for (int k = 0; k < 4; ++k)
        for (int a = 0; a < 4; ++a)
          s.PI[k][a] = Volume_interval(M6[3 - k][a]) / 6;
    }
    for (int k = 0; k < 4; ++k)
      for (int a = 0; a < 4; ++a)
        s.P[k][a] = M6[3 - k][a] / 6.0;
    s.nonnegative = true;
    s.tension = 0;
    return s;
  }

  // cardinal spline of tension tau, M of eq. 4.24 (Catmull-Rom: tau = 1/2)
  static Spline_basis cardinal(double tau) {
    Spline_basis s;
    {
      CGAL::Protect_FPU_rounding<true> guard;
      const Volume_interval t(tau);
      const Volume_interval M[4][4] = {
          {-t, 2 - t, t - 2, t},
          {2 * t, t - 3, 3 - 2 * t, -t},
          {-t, Volume_interval(0), t, Volume_interval(0)},
          {Volume_interval(0), Volume_interval(1), Volume_interval(0), Volume_interval(0)}};
      for (int k = 0; k < 4; ++k)
        for (int a = 0; a < 4; ++a)
          s.PI[k][a] = M[3 - k][a];
    }
    const double M[4][4] = {{-tau, 2 - tau, tau - 2, tau},
                            {2 * tau, tau - 3, 3 - 2 * tau, -tau},
                            {-tau, 0, tau, 0},
                            {0, 1, 0, 0}};
    for (int k = 0; k < 4; ++k)
      for (int a = 0; a < 4; ++a)
        s.P[k][a] = M[3 - k][a];
    s.nonnegative = false;
    s.tension = tau;
    return s;
  }
};

// Values, first and second derivatives of the four basis functions at u (round to nearest).
inline void basis_weights(const Spline_basis& s, double u, double w0[4], double w1[4],
                          double w2[4]) {
  for (int a = 0; a < 4; ++a) {
    const double c0 = s.P[0][a], c1 = s.P[1][a], c2 = s.P[2][a], c3 = s.P[3][a];
    w0[a] = c0 + u * (c1 + u * (c2 + u * c3));
    w1[a] = c1 + u * (2 * c2 + u * 3 * c3);
    w2[a] = 2 * c2 + u * 6 * c3;
  }
}

inline void basis_values(const Spline_basis& s, double u, double w0[4]) {
  for (int a = 0; a < 4; ++a)
    w0[a] = s.P[0][a] + u * (s.P[1][a] + u * (s.P[2][a] + u * s.P[3][a]));
}

// The 4x4x4 samples around a cell, p[a][b][c] with a along x.
struct Spline_stencil {
  double p[4][4][4];
  double min_value, max_value;
};

// The point evaluations below read the 4x4x4 samples through `sample(a, b, c)` (a along x), so
// that a volume can evaluate straight from its grid (no copy into a Spline_stencil); the
// arithmetic, and so the result, does not depend on where the samples come from.

// The contraction of the 4x4x4 samples with the basis weights along x and y, for the
// derivatives of total order at most Order along x and y: Y[dx][dy][c] (dx + dy <= Order), and
// the weights along z (wz[d]: derivative d). Shared by both evaluate_samples(), so that they
// give the same values by the same sums.
template <int Order, class Samples>
inline void contract_samples(const Spline_basis& s, const Samples& sample,
                             const std::array<double, 3>& uvw, double (&Y)[Order + 1][Order + 1][4],
                             double (&wz)[3][4]) {
  double wx[3][4], wy[3][4];
  basis_weights(s, uvw[0], wx[0], wx[1], wx[2]);
  basis_weights(s, uvw[1], wy[0], wy[1], wy[2]);
  basis_weights(s, uvw[2], wz[0], wz[1], wz[2]);
  // contract along x: X[d][b][c]
  double X[Order + 1][4][4];
  for (int b = 0; b < 4; ++b)
    for (int c = 0; c < 4; ++c) {
      const double p[4] = {sample(0, b, c), sample(1, b, c), sample(2, b, c), sample(3, b, c)};
      for (int d = 0; d <= Order; ++d) {
        double acc = 0;
        for (int a = 0; a < 4; ++a)
          acc += p[a] * wx[d][a];
        X[d][b][c] = acc;
      }
    }
  // along y
  for (int dx = 0; dx <= Order; ++dx)
    for (int dy = 0; dx + dy <= Order; ++dy)
      for (int c = 0; c < 4; ++c) {
        double acc = 0;
        for (int b = 0; b < 4; ++b)
          acc += X[dx][b][c] * wy[dy][b];
        Y[dx][dy][c] = acc;
      }
}

// the contraction along z of contract_samples()'s Y for the derivative (dx, dy, dz)
template <int Order>
inline double contract_z(const double (&Y)[Order + 1][Order + 1][4], const double (&wz)[3][4],
                         int dx, int dy, int dz) {
  double acc = 0;
  for (int c = 0; c < 4; ++c)
    acc += Y[dx][dy][c] * wz[dz][c];
  return acc;
}

// f, gradient and Hessian (xx, xy, xz, yy, yz, zz) in local units (per unit of u, v, w).
template <class Samples>
inline void evaluate_samples(const Spline_basis& s, const Samples& sample,
                             const std::array<double, 3>& uvw, double& f, std::array<double, 3>& g,
                             std::array<double, 6>& h) {
  double Y[3][3][4], wz[3][4];
  contract_samples<2>(s, sample, uvw, Y, wz);
  auto Z = [&](int dx, int dy, int dz) { return contract_z<2>(Y, wz, dx, dy, dz); };
  f = Z(0, 0, 0);
  g = {{Z(1, 0, 0), Z(0, 1, 0), Z(0, 0, 1)}};
  h = {{Z(2, 0, 0), Z(1, 1, 0), Z(1, 0, 1), Z(0, 2, 0), Z(0, 1, 1), Z(0, 0, 2)}};
}

// f and gradient only, by the same sums as evaluate_samples() (so the same values), without the
// second derivatives.
template <class Samples>
inline void evaluate_samples(const Spline_basis& s, const Samples& sample,
                             const std::array<double, 3>& uvw, double& f,
                             std::array<double, 3>& g) {
  double Y[2][2][4], wz[3][4];
  contract_samples<1>(s, sample, uvw, Y, wz);
  auto Z = [&](int dx, int dy, int dz) { return contract_z<1>(Y, wz, dx, dy, dz); };
  f = Z(0, 0, 0);
  g = {{Z(1, 0, 0), Z(0, 1, 0), Z(0, 0, 1)}};
}

template <class Samples>
inline double value_samples(const Spline_basis& s, const Samples& sample,
                            const std::array<double, 3>& uvw) {
  double wx[4], wy[4], wz[4];
  basis_values(s, uvw[0], wx);
  basis_values(s, uvw[1], wy);
  basis_values(s, uvw[2], wz);
  double f = 0;
  for (int c = 0; c < 4; ++c) {
    double fy = 0;
    for (int b = 0; b < 4; ++b) {
      double fx = 0;
      for (int a = 0; a < 4; ++a)
        fx += sample(a, b, c) * wx[a];
      fy += fx * wy[b];
    }
    f += fy * wz[c];
  }
  return f;
}

// the samples of a Spline_stencil
struct Stencil_samples {
  const Spline_stencil& st;
  double operator()(int a, int b, int c) const { return st.p[a][b][c]; }
};

inline void evaluate_stencil(const Spline_basis& s, const Spline_stencil& st,
                             const std::array<double, 3>& uvw, double& f, std::array<double, 3>& g,
                             std::array<double, 6>& h) {
  evaluate_samples(s, Stencil_samples{st}, uvw, f, g, h);
}

inline double value_stencil(const Spline_basis& s, const Spline_stencil& st,
                            const std::array<double, 3>& uvw) {
  return value_samples(s, Stencil_samples{st}, uvw);
}

// ----------------------------------------------------------------------------------------------
// Certified enclosures
// ----------------------------------------------------------------------------------------------

// The multi-indices of the partial derivatives of order <= 3, in this order:
//  0: f; 1-3: x, y, z; 4-9: xx, xy, xz, yy, yz, zz; 10-19: xxx, xxy, xxz, xyy, xyz, xzz, yyy,
//  yyz, yzz, zzz.
constexpr int volume_derivative_count = 20;
inline const std::array<std::array<int, 3>, 20>& volume_derivatives() {
  static const std::array<std::array<int, 3>, 20> d = {
      {{{0, 0, 0}}, {{1, 0, 0}}, {{0, 1, 0}}, {{0, 0, 1}}, {{2, 0, 0}}, {{1, 1, 0}}, {{1, 0, 1}},
       {{0, 2, 0}}, {{0, 1, 1}}, {{0, 0, 2}}, {{3, 0, 0}}, {{2, 1, 0}}, {{2, 0, 1}}, {{1, 2, 0}},
       {{1, 1, 1}}, {{1, 0, 2}}, {{0, 3, 0}}, {{0, 2, 1}}, {{0, 1, 2}}, {{0, 0, 3}}}};
  return d;
}
// index in the list above of the derivative of multi-index (i, j, k), i + j + k <= 3
inline int volume_derivative_index(int i, int j, int k) {
  static const int table[4][4][4] = {
      {{0, 3, 9, 19}, {2, 8, 18, -1}, {7, 17, -1, -1}, {16, -1, -1, -1}},
      {{1, 6, 15, -1}, {5, 14, -1, -1}, {13, -1, -1, -1}, {-1, -1, -1, -1}},
      {{4, 12, -1, -1}, {11, -1, -1, -1}, {-1, -1, -1, -1}, {-1, -1, -1, -1}},
      {{10, -1, -1, -1}, {-1, -1, -1, -1}, {-1, -1, -1, -1}, {-1, -1, -1, -1}}};
  return table[i][j][k];
}

// What the enclosure computation found, for tests and statistics: enclosures (in physical
// units, indices as in volume_derivatives()) by the Bernstein form of the power form alone
// (without monotonicity), by the spline basis form alone, and the final ones.
struct Volume_bound_details {
  std::array<Volume_interval, 20> power_form;
  std::array<Volume_interval, 20> basis_form;
  std::array<Volume_interval, 20> result;
  int restricted_axes = 0; // number of (derivative, axis) pairs restricted by monotonicity
};

// Smallest width (in cell units) below which an axis of a box uses the Taylor form.
constexpr double volume_thin_width = 1.0 / 16384;

struct Volume_axis {
  double u0 = 0, u1 = 0;   // local range (certified: contains the box)
  bool thin = false;       // Taylor form about u0 instead of the Bernstein form
  Volume_interval Z[4][4]; // Z[k][a]: Bernstein (or Taylor) coefficient k of b_a
  Volume_interval D;       // thin: [0, width]
  Volume_interval S[4];    // scale of the derivative of order d (to physical units)
};

inline Volume_interval volume_hull(const Volume_interval& a, const Volume_interval& b) {
  return Volume_interval((std::min)(a.inf(), b.inf()), (std::max)(a.sup(), b.sup()));
}

// Intersection of two enclosures of the same quantity. Both are valid, so the intersection is
// never empty; if it is (it would be a bug), the hull is returned, which is still valid.
inline Volume_interval volume_intersect(const Volume_interval& a, const Volume_interval& b) {
  const double lo = (std::max)(a.inf(), b.inf()), hi = (std::min)(a.sup(), b.sup());
  CGAL_assertion(lo <= hi);
  if (!(lo <= hi))
    return volume_hull(a, b);
  return Volume_interval(lo, hi);
}

// Sets up one axis: u0 <= u1 the local range, s the spacing.
inline void setup_volume_axis(const Spline_basis& basis, double u0, double u1, double s,
                              Volume_axis& ax) {
  typedef Volume_interval I;
  ax.u0 = u0;
  ax.u1 = u1;
  const I H = I(u1) - I(u0);
  ax.thin = !(H.inf() >= volume_thin_width);
  const I U0(u0);
  const I inv_s = I(1) / I(s);
  for (int a = 0; a < 4; ++a) {
    const I& c0 = basis.PI[0][a];
    const I& c1 = basis.PI[1][a];
    const I& c2 = basis.PI[2][a];
    const I& c3 = basis.PI[3][a];
    // Taylor coefficients at u0
    const I t3 = c3;
    const I t2 = c2 + 3 * (U0 * c3);
    const I t1 = c1 + U0 * (2 * c2 + 3 * (U0 * c3));
    const I t0 = c0 + U0 * (c1 + U0 * (c2 + U0 * c3));
    if (ax.thin) {
      ax.Z[0][a] = t0;
      ax.Z[1][a] = t1;
      ax.Z[2][a] = t2;
      ax.Z[3][a] = t3;
    } else {
      // scale to [0,1] and convert to the Bernstein basis
      const I e0 = t0, e1 = H * t1, e2 = (H * H) * t2, e3 = (H * H * H) * t3;
      ax.Z[0][a] = e0;
      ax.Z[1][a] = e0 + e1 / 3;
      ax.Z[2][a] = e0 + (2 * e1 + e2) / 3;
      ax.Z[3][a] = e0 + e1 + e2 + e3;
    }
  }
  if (ax.thin) {
    ax.D = I(0, (std::max)(H.sup(), 0.0));
    ax.S[0] = I(1);
    ax.S[1] = inv_s;
    ax.S[2] = inv_s * inv_s;
    ax.S[3] = inv_s * inv_s * inv_s;
  } else {
    ax.D = I(0);
    const I q = inv_s / H; // per unit of the Bernstein parameter, to physical units
    ax.S[0] = I(1);
    ax.S[1] = 3 * q;
    ax.S[2] = 6 * (q * q);
    ax.S[3] = 6 * (q * q * q);
  }
}

// A tensor of coefficients with sizes n[0] x n[1] x n[2] (each <= 4).
struct Volume_tensor {
  Volume_interval v[4][4][4];
  int n[3];
};

// One more derivative along `axis`: forward differences of the Bernstein coefficients (the
// factor 3, 2, 1 and the width are in Volume_axis::S) or, along a thin axis, t'_k = (k+1)
// t_{k+1} for the Taylor coefficients.
inline void derive_volume_tensor(const Volume_tensor& in, int axis, bool thin, Volume_tensor& out) {
  out.n[0] = in.n[0];
  out.n[1] = in.n[1];
  out.n[2] = in.n[2];
  out.n[axis] = in.n[axis] - 1;
  const int dx = axis == 0, dy = axis == 1, dz = axis == 2;
  for (int a = 0; a < out.n[0]; ++a)
    for (int b = 0; b < out.n[1]; ++b)
      for (int c = 0; c < out.n[2]; ++c) {
        const Volume_interval& next = in.v[a + dx][b + dy][c + dz];
        if (thin) {
          const int k = axis == 0 ? a : axis == 1 ? b : c;
          out.v[a][b][c] = (k + 1) * next;
        } else {
          out.v[a][b][c] = next - in.v[a][b][c];
        }
      }
}

// Replaces the Taylor coefficients along a thin axis by the range of the polynomial over
// [0, width] (Horner in interval arithmetic), leaving one coefficient along that axis.
inline void reduce_thin_axis(Volume_tensor& t, int axis, const Volume_interval& D) {
  const int m = t.n[axis];
  int idx[3];
  int lim[3] = {t.n[0], t.n[1], t.n[2]};
  lim[axis] = 1;
  for (idx[0] = 0; idx[0] < lim[0]; ++idx[0])
    for (idx[1] = 0; idx[1] < lim[1]; ++idx[1])
      for (idx[2] = 0; idx[2] < lim[2]; ++idx[2]) {
        int j[3] = {idx[0], idx[1], idx[2]};
        j[axis] = m - 1;
        Volume_interval acc = t.v[j[0]][j[1]][j[2]];
        for (int k = m - 2; k >= 0; --k) {
          j[axis] = k;
          acc = t.v[j[0]][j[1]][j[2]] + D * acc;
        }
        t.v[idx[0]][idx[1]][idx[2]] = acc;
      }
  t.n[axis] = 1;
}

// Hull of the coefficients of `t` over the index block lo[i] <= k_i <= hi[i].
inline Volume_interval volume_tensor_hull(const Volume_tensor& t, const int lo[3],
                                          const int hi[3]) {
  double mn = t.v[lo[0]][lo[1]][lo[2]].inf(), mx = t.v[lo[0]][lo[1]][lo[2]].sup();
  for (int a = lo[0]; a <= hi[0]; ++a)
    for (int b = lo[1]; b <= hi[1]; ++b)
      for (int c = lo[2]; c <= hi[2]; ++c) {
        mn = (std::min)(mn, t.v[a][b][c].inf());
        mx = (std::max)(mx, t.v[a][b][c].sup());
      }
  return Volume_interval(mn, mx);
}

// The coefficients of f in the tensor-product Bernstein (or, along thin axes, Taylor) basis of
// the box ax[0] x ax[1] x ax[2]: t = Zx (x) Zy (x) Zz . p. Requires the rounding mode upward.
inline void volume_value_tensor(const Spline_stencil& st, const Volume_axis ax[3],
                                Volume_tensor& t) {
  typedef Volume_interval I;
  I X1[4][4][4]; // [k][b][c]
  for (int k = 0; k < 4; ++k)
    for (int b = 0; b < 4; ++b)
      for (int c = 0; c < 4; ++c) {
        I acc = ax[0].Z[k][0] * st.p[0][b][c];
        for (int a = 1; a < 4; ++a)
          acc += ax[0].Z[k][a] * st.p[a][b][c];
        X1[k][b][c] = acc;
      }
  I X2[4][4][4]; // [k][l][c]
  for (int k = 0; k < 4; ++k)
    for (int l = 0; l < 4; ++l)
      for (int c = 0; c < 4; ++c) {
        I acc = ax[1].Z[l][0] * X1[k][0][c];
        for (int b = 1; b < 4; ++b)
          acc += ax[1].Z[l][b] * X1[k][b][c];
        X2[k][l][c] = acc;
      }
  for (int k = 0; k < 4; ++k)
    for (int l = 0; l < 4; ++l)
      for (int m = 0; m < 4; ++m) {
        I acc = ax[2].Z[m][0] * X2[k][l][0];
        for (int c = 1; c < 4; ++c)
          acc += ax[2].Z[m][c] * X2[k][l][c];
        t.v[k][l][m] = acc;
      }
  t.n[0] = t.n[1] = t.n[2] = 4;
}

// An enclosure of f alone over the box ax[0] x ax[1] x ax[2]: the hull of its 64 Bernstein
// coefficients (Taylor ranges along thin axes), i.e. the value enclosure of
// volume_enclosures() without the derivatives (about a tenth of its cost). Rounding mode upward.
inline Volume_interval volume_value_enclosure(const Volume_tensor& value_tensor,
                                              const Volume_axis ax[3]) {
  Volume_tensor t = value_tensor;
  for (int j = 0; j < 3; ++j)
    if (ax[j].thin)
      reduce_thin_axis(t, j, ax[j].D);
  const int lo[3] = {0, 0, 0}, hi[3] = {t.n[0] - 1, t.n[1] - 1, t.n[2] - 1};
  return volume_tensor_hull(t, lo, hi);
}

// Boxes narrower than this (in cell units) along all axes get a point-like enclosure of f in
// bound_value().
constexpr double volume_small_width = 1.0 / 1024;

// An enclosure of f over a small box [u0, u1] (local coordinates): the ranges of the basis
// functions along each axis by their Taylor expansion about u0, combined in interval arithmetic
// (the spline basis form 4.21 around the middle c of the samples). Tight for points.
inline Volume_interval small_box_value(const Spline_basis& basis, const Spline_stencil& st,
                                       const double u0[3], const double u1[3]) {
  typedef Volume_interval I;
  I w[3][4];
  for (int j = 0; j < 3; ++j) {
    const I U0(u0[j]);
    const I D(0, (I(u1[j]) - U0).sup());
    for (int a = 0; a < 4; ++a) {
      const I& c0 = basis.PI[0][a];
      const I& c1 = basis.PI[1][a];
      const I& c2 = basis.PI[2][a];
      const I& c3 = basis.PI[3][a];
      const I t2 = c2 + 3 * (U0 * c3);
      const I t1 = c1 + U0 * (2 * c2 + 3 * (U0 * c3));
      const I t0 = c0 + U0 * (c1 + U0 * (c2 + U0 * c3));
      w[j][a] = D.sup() == 0 ? t0 : t0 + D * (t1 + D * (t2 + D * c3));
    }
  }
  const double c_mid = 0.5 * st.min_value + 0.5 * st.max_value;
  I f(0);
  for (int c = 0; c < 4; ++c) {
    I fy(0);
    for (int b = 0; b < 4; ++b) {
      I fx(0);
      for (int a = 0; a < 4; ++a)
        fx += w[0][a] * (I(st.p[a][b][c]) - c_mid);
      fy += w[1][b] * fx;
    }
    f += w[2][c] * fy;
  }
  f += c_mid;
  if (basis.nonnegative)
    f = volume_intersect(f, I(st.min_value, st.max_value));
  return f;
}

// Local range [u0, u1] within [0, 1] of the physical range [x0, x1] in a cell starting at
// origin + cell * s (certified: contains the true range of the part of the box in the cell).
inline void volume_local_range(double x0, double x1, double origin, double s, std::size_t cell,
                               double& u0, double& u1) {
  typedef Volume_interval I;
  const I c(static_cast<double>(cell));
  const I inv = I(1) / I(s);
  const double lo = ((I(x0) - I(origin)) * inv - c).inf();
  const double hi = ((I(x1) - I(origin)) * inv - c).sup();
  u0 = (std::min)((std::max)(lo, 0.0), 1.0);
  u1 = (std::min)((std::max)(hi, 0.0), 1.0);
  if (u1 < u0)
    u1 = u0;
}

// Enclosures of all partial derivatives of order <= 3 (physical units, indices as in
// volume_derivatives()) over the box ax[0] x ax[1] x ax[2] of the cell with samples `st`.
// Requires the rounding mode upward.
// `value_tensor`, if not null, is volume_value_tensor(st, ax) computed before (by
// bound_value_sharp() on the same box).
inline void volume_enclosures(const Spline_basis& basis, const Spline_stencil& st,
                              const Volume_axis ax[3], bool with_basis_form,
                              std::array<Volume_interval, 20>& E,
                              Volume_bound_details* details = nullptr,
                              const Volume_tensor* value_tensor = nullptr) {
  typedef Volume_interval I;
  const auto& DER = volume_derivatives();
  const bool any_thin = ax[0].thin || ax[1].thin || ax[2].thin;

  // --- power form in the Bernstein basis of the box: T[0] = Zx (x) Zy (x) Zz . p
  Volume_tensor T[20];
  if (value_tensor)
    T[0] = *value_tensor;
  else
    volume_value_tensor(st, ax, T[0]);
  // derivatives, each from a derivative of one order less
  I scale[20];
  scale[0] = I(1);
  for (int i = 1; i < 20; ++i) {
    const std::array<int, 3>& al = DER[i];
    const int j = al[2] > 0 ? 2 : al[1] > 0 ? 1 : 0;
    int parent[3] = {al[0], al[1], al[2]};
    --parent[j];
    derive_volume_tensor(T[volume_derivative_index(parent[0], parent[1], parent[2])], j, ax[j].thin,
                         T[i]);
    scale[i] = ax[0].S[al[0]] * ax[1].S[al[1]] * ax[2].S[al[2]];
  }
  // along thin axes, the Taylor coefficients are replaced by their range over the box
  Volume_tensor Rt_storage[20];
  const Volume_tensor* Tf[20];
  for (int i = 0; i < 20; ++i) {
    if (!any_thin) {
      Tf[i] = &T[i];
      continue;
    }
    Rt_storage[i] = T[i];
    for (int j = 0; j < 3; ++j)
      if (ax[j].thin)
        reduce_thin_axis(Rt_storage[i], j, ax[j].D);
    Tf[i] = &Rt_storage[i];
  }

  // --- spline basis form: ranges R[axis][d][a] of the derivatives of the basis functions
  I A[20];
  if (with_basis_form) {
    I R[3][4][4];
    for (int j = 0; j < 3; ++j)
      for (int a = 0; a < 4; ++a) {
        Volume_tensor col[4]; // 4 x 1 x 1, then its derivatives
        col[0].n[0] = 4;
        col[0].n[1] = col[0].n[2] = 1;
        for (int k = 0; k < 4; ++k)
          col[0].v[k][0][0] = ax[j].Z[k][a];
        for (int d = 1; d < 4; ++d)
          derive_volume_tensor(col[d - 1], 0, ax[j].thin, col[d]);
        for (int d = 0; d < 4; ++d) {
          if (ax[j].thin)
            reduce_thin_axis(col[d], 0, ax[j].D);
          const int lo[3] = {0, 0, 0}, hi[3] = {col[d].n[0] - 1, 0, 0};
          R[j][d][a] = ax[j].S[d] * volume_tensor_hull(col[d], lo, hi);
        }
      }
    const double c_mid = 0.5 * st.min_value + 0.5 * st.max_value;
    {
      I q[4][4][4];
      for (int a = 0; a < 4; ++a)
        for (int b = 0; b < 4; ++b)
          for (int c = 0; c < 4; ++c)
            q[a][b][c] = I(st.p[a][b][c]) - c_mid;
      I Ax[4][4][4]; // [d][b][c]
      for (int d = 0; d < 4; ++d)
        for (int b = 0; b < 4; ++b)
          for (int c = 0; c < 4; ++c) {
            I acc = R[0][d][0] * q[0][b][c];
            for (int a = 1; a < 4; ++a)
              acc += R[0][d][a] * q[a][b][c];
            Ax[d][b][c] = acc;
          }
      I Ay[4][4][4]; // [dx][dy][c]
      for (int dx = 0; dx < 4; ++dx)
        for (int dy = 0; dx + dy < 4; ++dy)
          for (int c = 0; c < 4; ++c) {
            I acc = R[1][dy][0] * Ax[dx][0][c];
            for (int b = 1; b < 4; ++b)
              acc += R[1][dy][b] * Ax[dx][b][c];
            Ay[dx][dy][c] = acc;
          }
      for (int i = 0; i < 20; ++i) {
        I acc = R[2][DER[i][2]][0] * Ay[DER[i][0]][DER[i][1]][0];
        for (int c = 1; c < 4; ++c)
          acc += R[2][DER[i][2]][c] * Ay[DER[i][0]][DER[i][1]][c];
        A[i] = acc;
      }
      A[0] += c_mid;
    }
  } else {
    for (int i = 0; i < 20; ++i)
      A[i] = I(-std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity());
  }

  // --- full-box Bernstein enclosures
  I P[20];
  for (int i = 0; i < 20; ++i) {
    const Volume_tensor& t = *Tf[i];
    const int lo[3] = {0, 0, 0}, hi[3] = {t.n[0] - 1, t.n[1] - 1, t.n[2] - 1};
    P[i] = scale[i] * volume_tensor_hull(t, lo, hi);
  }
  if (details) {
    for (int i = 0; i < 20; ++i) {
      details->power_form[i] = P[i];
      details->basis_form[i] = A[i];
    }
    details->restricted_axes = 0;
  }

  // --- third derivatives: intersection of the two forms
  for (int i = 10; i < 20; ++i)
    E[i] = volume_intersect(P[i], A[i]);
  // --- orders 2, 1, 0: monotonicity from the next order, then intersection
  for (int i = 9; i >= 0; --i) { // decreasing order: the next order is known
    const std::array<int, 3>& al = DER[i];
    const Volume_tensor& t = *Tf[i];
    int lo_min[3], hi_min[3], lo_max[3], hi_max[3];
    int restricted = 0;
    for (int j = 0; j < 3; ++j) {
      const int n = t.n[j];
      lo_min[j] = lo_max[j] = 0;
      hi_min[j] = hi_max[j] = n - 1;
      if (n == 1)
        continue;
      int next[3] = {al[0], al[1], al[2]};
      ++next[j];
      const I& dj = E[volume_derivative_index(next[0], next[1], next[2])];
      if (dj.inf() > 0) { // increasing along j: min on the lower face, max on the upper one
        hi_min[j] = 0;
        lo_max[j] = n - 1;
        ++restricted;
      } else if (dj.sup() < 0) {
        lo_min[j] = n - 1;
        hi_max[j] = 0;
        ++restricted;
      }
    }
    I bern = P[i];
    if (restricted) {
      const double lo = (scale[i] * volume_tensor_hull(t, lo_min, hi_min)).inf();
      const double hi = (scale[i] * volume_tensor_hull(t, lo_max, hi_max)).sup();
      bern = volume_intersect(bern, I(lo, (std::max)(lo, hi)));
      if (details)
        details->restricted_axes += restricted;
    }
    E[i] = volume_intersect(bern, A[i]);
  }
  if (basis.nonnegative)
    E[0] = volume_intersect(E[0], I(st.min_value, st.max_value));
  if (details)
    for (int i = 0; i < 20; ++i)
      details->result[i] = E[i];
}

} // namespace internal
} // namespace Advancing_front_meshing
} // namespace CGAL

#endif // CGAL_ADVANCING_FRONT_MESHING_INTERNAL_VOLUME_SPLINE_H
