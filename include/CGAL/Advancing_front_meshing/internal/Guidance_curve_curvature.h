// Copyright (c) 2026 The Advancing_front_meshing project.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s): The Advancing_front_meshing team

#ifndef CGAL_ADVANCING_FRONT_MESHING_INTERNAL_GUIDANCE_CURVE_CURVATURE_H
#define CGAL_ADVANCING_FRONT_MESHING_INTERNAL_GUIDANCE_CURVE_CURVATURE_H

#include <CGAL/number_utils.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <vector>

namespace CGAL {
namespace Advancing_front_meshing {
namespace internal {

// Curvature of a polyline at each vertex, by the parametric quadratic least-squares fit of
// Section 4.3.1 (eqs. 4.6 and 4.7 of the reference): around vertex i, the window of the
// `k` nearest polyline neighbours on each side is parameterised by signed arc length t from
// vertex i; each coordinate is fitted with a + b t + c t^2 in the least-squares sense, and
//   kappa = |f'(0) x f''(0)| / |f'(0)|^3 = |b x 2c| / |b|^3.
// On an open polyline the window is shifted near the ends so that it keeps
// min(2k+1, n) vertices (one-sided fit); on a closed one it wraps around and holds at most n
// vertices. With fewer than 3 vertices in the window, or no arc length, the curvature is 0.
// The error of the fit is O(h^2 k^2) for spacing h (for a uniformly sampled circle of radius R
// and k = 3 it is about 1.54 (h/R)^2 relative).
//
// `P` has x(), y(), z() convertible to double.
template <class P>
std::vector<double> polyline_curvatures(const std::vector<P>& poly, bool closed, int k) {
  typedef std::array<double, 3> V;
  const std::ptrdiff_t n = static_cast<std::ptrdiff_t>(poly.size());
  std::vector<double> kappa(poly.size(), 0.);
  if (n < 3)
    return kappa;
  std::vector<V> pts(poly.size());
  for (std::ptrdiff_t i = 0; i < n; ++i)
    pts[i] = V{
        {CGAL::to_double(poly[i].x()), CGAL::to_double(poly[i].y()), CGAL::to_double(poly[i].z())}};
  auto dist = [&pts](std::ptrdiff_t a, std::ptrdiff_t b) {
    const double dx = pts[a][0] - pts[b][0], dy = pts[a][1] - pts[b][1], dz = pts[a][2] - pts[b][2];
    return std::sqrt(dx * dx + dy * dy + dz * dz);
  };
  // segment lengths: seg[i] = |p_{i+1} - p_i| (index mod n for closed curves)
  std::vector<double> seg(poly.size());
  for (std::ptrdiff_t i = 0; i < n; ++i)
    seg[i] = (closed || i + 1 < n) ? dist(i, (i + 1) % n) : 0.;

  const std::ptrdiff_t m = (std::min)(std::ptrdiff_t(2) * k + 1, n); // window size
  std::vector<double> ts;
  std::vector<std::ptrdiff_t> ids;
  for (std::ptrdiff_t i = 0; i < n; ++i) {
    std::ptrdiff_t before, after; // vertices taken before / after i
    if (closed) {
      before = (m - 1) / 2;
      after = (m - 1) - before;
    } else {
      before = (std::min)(std::ptrdiff_t(k), i);
      after = (std::min)(std::ptrdiff_t(k), n - 1 - i);
      const std::ptrdiff_t missing = m - 1 - before - after;
      if (missing > 0) {
        if (before < k)
          after += missing;
        else
          before += missing;
      }
    }
    ts.clear();
    ids.clear();
    ts.push_back(0.);
    ids.push_back(i);
    double t = 0;
    for (std::ptrdiff_t j = 1; j <= after; ++j) {
      const std::ptrdiff_t prev = ((i + j - 1) % n + n) % n;
      t += seg[prev];
      ts.push_back(t);
      ids.push_back(((i + j) % n + n) % n);
    }
    t = 0;
    for (std::ptrdiff_t j = 1; j <= before; ++j) {
      const std::ptrdiff_t cur = ((i - j) % n + n) % n;
      t -= seg[cur];
      ts.push_back(t);
      ids.push_back(cur);
    }
    double scale = 0;
    for (double v : ts)
      scale = (std::max)(scale, std::abs(v));
    if (!(scale > 0))
      continue;
    // normal equations of the fit in tau = t / scale, coordinates relative to vertex i
    double S[5] = {0, 0, 0, 0, 0};
    double R[3][3] = {{0, 0, 0}, {0, 0, 0}, {0, 0, 0}}; // R[power][coordinate]
    for (std::size_t j = 0; j < ts.size(); ++j) {
      const double tau = ts[j] / scale;
      double pw = 1;
      for (int e = 0; e < 5; ++e) {
        S[e] += pw;
        pw *= tau;
      }
      const V& q = pts[ids[j]];
      for (int c = 0; c < 3; ++c) {
        const double d = q[c] - pts[i][c];
        R[0][c] += d;
        R[1][c] += d * tau;
        R[2][c] += d * tau * tau;
      }
    }
    // Solve [S0 S1 S2; S1 S2 S3; S2 S3 S4] (a b c)^T = R by Cramer's rule (3x3, well scaled).
    const double M[3][3] = {{S[0], S[1], S[2]}, {S[1], S[2], S[3]}, {S[2], S[3], S[4]}};
    auto det3 = [](const double A[3][3]) {
      return A[0][0] * (A[1][1] * A[2][2] - A[1][2] * A[2][1]) -
             A[0][1] * (A[1][0] * A[2][2] - A[1][2] * A[2][0]) +
             A[0][2] * (A[1][0] * A[2][1] - A[1][1] * A[2][0]);
    };
    const double det = det3(M);
    if (!(std::abs(det) > 1e-14 * S[0] * S[0] * S[0]))
      continue; // fewer than three distinct parameter values
    double b[3], c2[3];
    for (int c = 0; c < 3; ++c) {
      double Mb[3][3], Mc[3][3];
      for (int r = 0; r < 3; ++r)
        for (int s = 0; s < 3; ++s)
          Mb[r][s] = Mc[r][s] = M[r][s];
      for (int r = 0; r < 3; ++r) {
        Mb[r][1] = R[r][c];
        Mc[r][2] = R[r][c];
      }
      b[c] = det3(Mb) / det;
      c2[c] = 2 * det3(Mc) / det;
    }
    const double cx = b[1] * c2[2] - b[2] * c2[1], cy = b[2] * c2[0] - b[0] * c2[2],
                 cz = b[0] * c2[1] - b[1] * c2[0];
    const double nb = std::sqrt(b[0] * b[0] + b[1] * b[1] + b[2] * b[2]);
    if (!(nb > 0))
      continue;
    const double kv = std::sqrt(cx * cx + cy * cy + cz * cz) / (nb * nb * nb);
    kappa[i] = std::isfinite(kv) ? kv : 0.;
  }
  return kappa;
}

} // namespace internal
} // namespace Advancing_front_meshing
} // namespace CGAL

#endif // CGAL_ADVANCING_FRONT_MESHING_INTERNAL_GUIDANCE_CURVE_CURVATURE_H
