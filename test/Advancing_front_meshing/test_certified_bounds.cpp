// Copyright (c) 2026 The Advancing_front_meshing project.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s): The Advancing_front_meshing team
//
// Tests of the certified bounds of the isosurface models (internal/Interval_bounds.h,
// internal/Certified_sampling.h, internal/Isosurface_boundary.h) on small analytic fields that
// model IsosurfaceField (sphere, torus, cylinder, flat ellipsoid, two nearby spheres):
//  (a) the interval utilities enclose (random boxes and points, Eigen's eigenvalues as reference),
//      the cubic enclosure contains a dense sampling and is tighter than Horner's;
//  (b) the octree: certified leaves bound the true curvature of the surface points they contain,
//      satisfy the half-diagonal condition, cover the surface; the sphere's bound is tight;
//  (c) boundary loops: counts, orientation, points on the level set and on the domain faces,
//      simplicity;
//  (d) the leaves do not depend on the number of threads (with TBB).
// argv[1] (the data directory) is not used. Timings are printed, never asserted.

#include <CGAL/Advancing_front_meshing/Guidance_field.h>
#include <CGAL/Advancing_front_meshing/Regular_grid_volume.h>
#include <CGAL/Advancing_front_meshing/internal/Certified_sampling.h>
#include <CGAL/Advancing_front_meshing/internal/Interval_bounds.h>
#include <CGAL/Advancing_front_meshing/internal/Isosurface_boundary.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include <Eigen/Dense>

#ifdef CGAL_LINKED_WITH_TBB
#include <tbb/task_arena.h>
#endif

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <functional>
#include <limits>
#include <random>
#include <string>
#include <vector>

namespace AFM = CGAL::Advancing_front_meshing;
namespace AI = CGAL::Advancing_front_meshing::internal;
typedef CGAL::Interval_nt_advanced Interval;
typedef std::array<double, 3> P3;

namespace {

int failures = 0;
const double PI = std::acos(-1.);

void check(bool ok, const std::string& what) {
  if (!ok) {
    ++failures;
    std::printf("FAILED: %s\n", what.c_str());
  }
}

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

double sq(double x) { return x * x; }
Interval sq(const Interval& x) { return CGAL::square(x); }

// ------------------------------------------------------------------------------ test fields
// A shape gives f, its gradient and Hessian for T = double (point evaluation) and T = Interval
// (naive interval arithmetic over a box: the enclosures of the concept).

struct Sphere {
  double cx, cy, cz, r;
  template <class T>
  void eval(const T& x, const T& y, const T& z, T& F, std::array<T, 3>& G,
            std::array<T, 6>& H) const {
    const T dx = x - cx, dy = y - cy, dz = z - cz;
    F = sq(dx) + sq(dy) + sq(dz) - T(r) * T(r);
    G = {{2 * dx, 2 * dy, 2 * dz}};
    H = {{T(2), T(0), T(0), T(2), T(0), T(2)}};
  }
};

struct Torus { // (|x|^2 + R^2 - r^2)^2 - 4 R^2 (x^2 + y^2), axis z
  double R, r;
  template <class T>
  void eval(const T& x, const T& y, const T& z, T& F, std::array<T, 3>& G,
            std::array<T, 6>& H) const {
    const T R2 = T(R) * T(R);
    const T q = sq(x) + sq(y) + sq(z) + R2 - T(r) * T(r);
    const T a = q - 2 * R2;
    F = sq(q) - 4 * R2 * (sq(x) + sq(y));
    G = {{4 * x * a, 4 * y * a, 4 * z * q}};
    H = {
        {4 * a + 8 * sq(x), 8 * x * y, 8 * x * z, 4 * a + 8 * sq(y), 8 * y * z, 4 * q + 8 * sq(z)}};
  }
};

struct Cylinder { // axis z through (cx, cy), squared radius r2
  double cx, cy, r2;
  template <class T>
  void eval(const T& x, const T& y, const T&, T& F, std::array<T, 3>& G,
            std::array<T, 6>& H) const {
    const T dx = x - cx, dy = y - cy;
    F = sq(dx) + sq(dy) - r2;
    G = {{2 * dx, 2 * dy, T(0)}};
    H = {{T(2), T(0), T(0), T(2), T(0), T(0)}};
  }
};

struct Flat_ellipsoid { // axes 1, 1, 0.1: x^2 + y^2 + 100 z^2 - 1
  template <class T>
  void eval(const T& x, const T& y, const T& z, T& F, std::array<T, 3>& G,
            std::array<T, 6>& H) const {
    F = sq(x) + sq(y) + 100 * sq(z) - 1;
    G = {{2 * x, 2 * y, 200 * z}};
    H = {{T(2), T(0), T(0), T(2), T(0), T(200)}};
  }
};

struct Two_spheres { // (|x - p1|^2 - r^2)(|x - p2|^2 - r^2)
  Sphere s1, s2;
  template <class T>
  void eval(const T& x, const T& y, const T& z, T& F, std::array<T, 3>& G,
            std::array<T, 6>& H) const {
    T A, B;
    std::array<T, 3> gA, gB;
    std::array<T, 6> hA, hB;
    s1.eval(x, y, z, A, gA, hA);
    s2.eval(x, y, z, B, gB, hB);
    F = A * B;
    for (int i = 0; i < 3; ++i)
      G[i] = A * gB[i] + B * gA[i];
    static const int I[6] = {0, 0, 0, 1, 1, 2}, J[6] = {0, 1, 2, 1, 2, 2};
    for (int k = 0; k < 6; ++k)
      H[k] = A * hB[k] + B * hA[k] + gA[I[k]] * gB[J[k]] + gB[I[k]] * gA[J[k]];
  }
};

struct Saddle { // x y - c: a hyperbolic cylinder (two sheets), axis z
  double c;
  template <class T>
  void eval(const T& x, const T& y, const T&, T& F, std::array<T, 3>& G,
            std::array<T, 6>& H) const {
    F = x * y - c;
    G = {{y, x, T(0)}};
    H = {{T(0), T(1), T(0), T(0), T(0), T(0)}};
  }
};

template <class Shape>
class Analytic_field {
public:
  typedef CGAL::Exact_predicates_inexact_constructions_kernel Geom_traits;
  typedef CGAL::Interval_nt_advanced Interval;

  Analytic_field(const Shape& s, const CGAL::Bbox_3& domain, std::array<std::size_t, 3> cells)
      : s_(s), domain_(domain), cells_(cells) {}

  CGAL::Bbox_3 domain() const { return domain_; }
  std::array<std::size_t, 3> root_cells() const { return cells_; }

  double value(const std::array<double, 3>& p) const {
    double F;
    std::array<double, 3> G;
    std::array<double, 6> H;
    s_.eval(p[0], p[1], p[2], F, G, H);
    return F;
  }
  void evaluate(const std::array<double, 3>& p, double& f, std::array<double, 3>& gradient,
                std::array<double, 6>& hessian) const {
    s_.eval(p[0], p[1], p[2], f, gradient, hessian);
  }
  Interval bound_value(const CGAL::Bbox_3& box, const std::array<std::size_t, 3>& cell) const {
    Interval F;
    std::array<Interval, 3> G;
    std::array<Interval, 6> H;
    bound(box, cell, F, G, H);
    return F;
  }
  void bound(const CGAL::Bbox_3& box, const std::array<std::size_t, 3>&, Interval& F,
             std::array<Interval, 3>& G, std::array<Interval, 6>& H) const {
    s_.eval(Interval(box.xmin(), box.xmax()), Interval(box.ymin(), box.ymax()),
            Interval(box.zmin(), box.zmax()), F, G, H);
  }
  const Shape& shape() const { return s_; }

private:
  Shape s_;
  CGAL::Bbox_3 domain_;
  std::array<std::size_t, 3> cells_;
};

template <class Shape>
Analytic_field<Shape> make_field(const Shape& s, const CGAL::Bbox_3& d,
                                 std::array<std::size_t, 3> n) {
  return Analytic_field<Shape>(s, d, n);
}

// ---------------------------------------------------------------- reference computations
Eigen::Matrix3d to_matrix(const std::array<double, 6>& h) {
  Eigen::Matrix3d M;
  M << h[0], h[1], h[2], h[1], h[3], h[4], h[2], h[4], h[5];
  return M;
}

double spectral_radius(const Eigen::Matrix3d& M) {
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(M, Eigen::EigenvaluesOnly);
  return es.eigenvalues().cwiseAbs().maxCoeff();
}

// kappa_max = r(P H P / |g|) by Eigen (the definition, eq. 4.2-4.4)
double true_kappa(const std::array<double, 3>& g, const std::array<double, 6>& h) {
  Eigen::Vector3d n(g[0], g[1], g[2]);
  const double len = n.norm();
  n /= len;
  const Eigen::Matrix3d P = Eigen::Matrix3d::Identity() - n * n.transpose();
  return spectral_radius(P * to_matrix(h) * P / len);
}

template <class Field>
bool newton_project(const Field& f, double a, P3& x) {
  for (int it = 0; it < 60; ++it) {
    double v;
    std::array<double, 3> g;
    std::array<double, 6> h;
    f.evaluate(x, v, g, h);
    const double g2 = g[0] * g[0] + g[1] * g[1] + g[2] * g[2];
    if (!(g2 > 0))
      return false;
    const double t = (v - a) / g2;
    for (int k = 0; k < 3; ++k)
      x[k] -= t * g[k];
    if (std::abs(v - a) / std::sqrt(g2) < 1e-14)
      return true;
  }
  return false;
}

bool in_box(const CGAL::Bbox_3& b, const P3& p, double tol = 0) {
  for (int a = 0; a < 3; ++a)
    if (p[a] < b.min(a) - tol || p[a] > b.max(a) + tol)
      return false;
  return true;
}

double interval_rand(std::mt19937_64& rng, double lo, double hi) {
  return std::uniform_real_distribution<double>(lo, hi)(rng);
}

// ======================================================================= (a) interval utilities
void test_interval_utilities() {
  std::mt19937_64 rng(12345);
  std::uniform_real_distribution<double> U(-1, 1);
  int n_checks = 0, bad_square = 0, bad_grad = 0, bad_r = 0, bad_kappa = 0, loose_point_r = 0,
      loose_point_kappa = 0;
  double ratio_r = 0, ratio_427 = 0;
  int n_ratio = 0;
  for (int trial = 0; trial < 3000; ++trial) {
    // exact square
    const double lo = 3 * U(rng), hi = lo + std::abs(3 * U(rng)) * (trial % 3 == 0 ? 0 : 1);
    Interval s;
    {
      CGAL::Protect_FPU_rounding<true> up;
      s = AI::interval_square(Interval(lo, hi));
    }
    const double emin = (lo <= 0 && hi >= 0) ? 0 : (std::min)(lo * lo, hi * hi);
    const double emax = (std::max)(lo * lo, hi * hi);
    for (int k = 0; k < 5; ++k) {
      const double x = lo + (hi - lo) * (k / 4.);
      if (!(s.inf() <= x * x && x * x <= s.sup()))
        ++bad_square;
    }
    if (!(s.inf() >= emin * (1 - 1e-15) && s.sup() <= emax * (1 + 1e-15)))
      ++bad_square; // exact range (up to the last bit)

    // |grad| lower bound and r(H), kappa bounds on random boxes
    std::array<double, 3> g0, gr;
    std::array<double, 6> h0, hr;
    const double scale = std::pow(10., 4 * U(rng));
    for (int i = 0; i < 3; ++i) {
      g0[i] = scale * U(rng);
      gr[i] = (trial % 4 == 0) ? 0 : std::abs(U(rng)) * scale * 0.3;
    }
    for (int i = 0; i < 6; ++i) {
      h0[i] = scale * U(rng);
      hr[i] = (trial % 4 == 0) ? 0 : std::abs(U(rng)) * scale * 0.2;
    }
    std::array<Interval, 3> G;
    std::array<Interval, 6> H;
    double glow, rup, r427, kup;
    {
      CGAL::Protect_FPU_rounding<true> up;
      for (int i = 0; i < 3; ++i)
        G[i] = Interval(g0[i] - gr[i], g0[i] + gr[i]);
      for (int i = 0; i < 6; ++i)
        H[i] = Interval(h0[i] - hr[i], h0[i] + hr[i]);
      glow = AI::gradient_norm_lower_bound(G);
      rup = AI::spectral_radius_upper_bound(H);
      kup = AI::max_curvature_upper_bound(G, H);
      // eq. 4.27 alone, for the comparison printed below (H^2 by plain interval products)
      std::array<Interval, 6> S;
      const int idx[3][3] = {{0, 1, 2}, {1, 3, 4}, {2, 4, 5}};
      for (int i = 0; i < 3; ++i)
        for (int j = i; j < 3; ++j)
          S[idx[i][j]] = H[idx[i][0]] * H[idx[0][j]] + H[idx[i][1]] * H[idx[1][j]] +
                         H[idx[i][2]] * H[idx[2][j]];
      double f2 = 0, rmax = 0;
      for (int i = 0; i < 3; ++i) {
        double row = 0;
        for (int j = 0; j < 3; ++j) {
          const double m = AI::interval_magnitude(S[idx[i][j]]);
          f2 += m * m;
          row += m;
        }
        rmax = (std::max)(rmax, row);
      }
      r427 = (std::min)(std::sqrt(std::sqrt(f2)), std::sqrt(rmax));
    }
    // exact minimum of |g| over the box
    double mig2 = 0;
    for (int i = 0; i < 3; ++i) {
      const double l = g0[i] - gr[i], h = g0[i] + gr[i];
      const double m = (l <= 0 && h >= 0) ? 0 : (std::min)(std::abs(l), std::abs(h));
      mig2 += m * m;
    }
    if (!(glow <= std::sqrt(mig2) * (1 + 1e-12) && glow >= std::sqrt(mig2) * (1 - 1e-12)))
      ++bad_grad;
    double rmax_sampled = 0;
    for (int k = 0; k < 30; ++k) {
      std::array<double, 3> g;
      std::array<double, 6> h;
      for (int i = 0; i < 3; ++i)
        g[i] = g0[i] + gr[i] * (k == 0 ? 0 : (k % 2 ? 1 : -1) * std::abs(U(rng)));
      for (int i = 0; i < 6; ++i)
        h[i] = h0[i] + hr[i] * (k < 2 ? (k == 0 ? 0 : 1) : U(rng));
      const double gn = std::sqrt(g[0] * g[0] + g[1] * g[1] + g[2] * g[2]);
      if (!(gn >= glow))
        ++bad_grad;
      const double r = spectral_radius(to_matrix(h));
      rmax_sampled = (std::max)(rmax_sampled, r);
      if (!(r <= rup * (1 + 1e-14)))
        ++bad_r;
      if (gn > 0) {
        const double kt = true_kappa(g, h);
        if (!(kt <= kup * (1 + 1e-12)))
          ++bad_kappa;
      }
      ++n_checks;
    }
    if (trial % 4 == 0) { // point boxes: the bounds are (nearly) exact
      const double r = spectral_radius(to_matrix(h0));
      if (!(rup <= r * (1 + 1e-6) + 1e-300))
        ++loose_point_r;
      const double gn = std::sqrt(g0[0] * g0[0] + g0[1] * g0[1] + g0[2] * g0[2]);
      if (gn > 0 && !(kup <= true_kappa(g0, h0) * (1 + 1e-6) + 1e-12 * r / gn))
        ++loose_point_kappa;
    } else if (rmax_sampled > 0) {
      ratio_r += rup / rmax_sampled;
      ratio_427 += r427 / rmax_sampled;
      ++n_ratio;
    }
  }
  check(bad_square == 0, "interval_square encloses x^2 with the exact range");
  check(bad_grad == 0, "gradient_norm_lower_bound is a (tight) lower bound of |g|");
  check(bad_r == 0, "spectral_radius_upper_bound bounds r(H) of random matrices of the box");
  check(bad_kappa == 0, "max_curvature_upper_bound bounds kappa_max of random (g, H) of the box");
  check(loose_point_r == 0, "r(H) bound within 1e-6 of r(H) on point matrices");
  check(loose_point_kappa == 0, "kappa bound within 1e-6 of kappa_max on point boxes");
  std::printf("(a) %d random (g, H) checks; r(H) bound / sampled max: %.3f (eq. 4.27 alone: "
              "%.3f)\n",
              n_checks, ratio_r / n_ratio, ratio_427 / n_ratio);

  // cubic enclosure
  int bad_cubic = 0, not_tighter = 0, tighter = 0, loose = 0;
  double width_ratio = 0;
  for (int trial = 0; trial < 3000; ++trial) {
    std::array<double, 4> c;
    for (double& v : c)
      v = 5 * U(rng);
    if (trial % 10 == 0)
      c[3] = 0; // quadratic
    const double x0 = 2 * U(rng), x1 = x0 + 2 * std::abs(U(rng));
    const double cr = (trial % 3 == 0) ? 0.01 : 0; // interval coefficients in a third
    std::array<Interval, 4> C;
    Interval R, N;
    {
      CGAL::Protect_FPU_rounding<true> up;
      for (int i = 0; i < 4; ++i)
        C[i] = Interval(c[i] - cr, c[i] + cr);
      R = AI::cubic_range(C, Interval(x0, x1));
      N = AI::cubic_horner(C, Interval(x0, x1));
    }
    double tmin = std::numeric_limits<double>::infinity(), tmax = -tmin;
    for (int k = 0; k <= 2000; ++k) {
      const double x = x0 + (x1 - x0) * (k / 2000.);
      for (int s = 0; s < (cr > 0 ? 4 : 1); ++s) {
        std::array<double, 4> cc = c;
        if (cr > 0)
          for (double& v : cc)
            v += cr * U(rng);
        const double p = cc[0] + x * (cc[1] + x * (cc[2] + x * cc[3]));
        tmin = (std::min)(tmin, p);
        tmax = (std::max)(tmax, p);
        if (!(R.inf() <= p && p <= R.sup()))
          ++bad_cubic;
      }
    }
    // critical points of the point cubic
    const double A = 3 * c[3], B = 2 * c[2], D = B * B - 4 * A * c[1];
    if (A != 0 && D >= 0)
      for (double sgn : {-1., 1.}) {
        const double x = (-B + sgn * std::sqrt(D)) / (2 * A);
        if (x >= x0 && x <= x1) {
          const double p = c[0] + x * (c[1] + x * (c[2] + x * c[3]));
          if (!(R.inf() <= p && p <= R.sup()))
            ++bad_cubic;
          if (cr == 0) {
            tmin = (std::min)(tmin, p);
            tmax = (std::max)(tmax, p);
          }
        }
      }
    const double w = R.sup() - R.inf(), wn = N.sup() - N.inf();
    if (w > wn * (1 + 1e-12) + 1e-12)
      ++not_tighter;
    if (w < 0.999 * wn)
      ++tighter;
    if (cr == 0) {
      if (!(w <= (tmax - tmin) * (1 + 1e-6) + 1e-9))
        ++loose;
      if (wn > 0)
        width_ratio += w / wn;
    }
  }
  check(bad_cubic == 0, "cubic_range contains the dense sampling and the critical values");
  check(not_tighter == 0, "cubic_range is never wider than Horner's enclosure");
  check(tighter > 1500, "cubic_range is strictly tighter than Horner's in most cases");
  check(loose == 0, "cubic_range is the exact range (1e-6) for point coefficients");
  std::printf("    cubic_range: tighter than Horner in %d/3000, mean width ratio %.3f\n", tighter,
              width_ratio / 2000);
}

// ========================================================================== (b) the octree
template <class Field>
struct Octree_result {
  std::vector<AI::Certified_leaf> leaves;
  AI::Certified_sampling_statistics st;
  double seconds = 0;
};

template <class Field>
Octree_result<Field> run_octree(const Field& f, double rho, double min_size, double max_size,
                                int depth, double max_error = 0) {
  Octree_result<Field> r;
  const auto t0 = std::chrono::steady_clock::now();
  r.st = AI::certified_octree(f, 0., rho, min_size, max_size, depth, max_error,
                              [&r](const AI::Certified_leaf& l) { r.leaves.push_back(l); });
  r.seconds = seconds_since(t0);
  return r;
}

double half_diagonal(const CGAL::Bbox_3& b) {
  return 0.5 *
         std::sqrt(sq(b.xmax() - b.xmin()) + sq(b.ymax() - b.ymin()) + sq(b.zmax() - b.zmin()));
}

// buckets of leaves for point location
struct Leaf_grid {
  CGAL::Bbox_3 dom;
  int n = 48;
  std::vector<std::vector<std::size_t>> cells;
  const std::vector<AI::Certified_leaf>* leaves;
  int index(int a, double x) const {
    const double t = (x - dom.min(a)) / (dom.max(a) - dom.min(a)) * n;
    return (std::max)(0, (std::min)(n - 1, int(std::floor(t))));
  }
  Leaf_grid(const CGAL::Bbox_3& d, const std::vector<AI::Certified_leaf>& l)
      : dom(d), cells(n * n * n), leaves(&l) {
    for (std::size_t k = 0; k < l.size(); ++k) {
      int lo[3], hi[3];
      for (int a = 0; a < 3; ++a) {
        lo[a] = index(a, l[k].box.min(a) - 1e-12);
        hi[a] = index(a, l[k].box.max(a) + 1e-12);
      }
      for (int i = lo[0]; i <= hi[0]; ++i)
        for (int j = lo[1]; j <= hi[1]; ++j)
          for (int m = lo[2]; m <= hi[2]; ++m)
            cells[(m * n + j) * n + i].push_back(k);
    }
  }
  bool covered(const P3& p) const {
    for (std::size_t k : cells[(index(2, p[2]) * n + index(1, p[1])) * n + index(0, p[0])])
      if (in_box((*leaves)[k].box, p, 1e-12))
        return true;
    return false;
  }
};

template <class Field>
void check_octree(const std::string& name, const Field& f, const Octree_result<Field>& r,
                  double rho, double min_size, double max_size,
                  const std::vector<P3>& surface_points) {
  std::mt19937_64 rng(7);
  const double sf = 2 * std::sin(rho / 2);
  int bad_size = 0, bad_kappa = 0, bad_finite = 0, checked = 0;
  std::size_t n_cert = 0;
  const std::size_t stride = std::max<std::size_t>(1, r.leaves.size() / 6000);
  for (std::size_t k = 0; k < r.leaves.size(); ++k) {
    const AI::Certified_leaf& l = r.leaves[k];
    if (!(l.kappa >= 0 && std::isfinite(l.kappa)))
      ++bad_finite;
    if (!l.certified)
      continue;
    ++n_cert;
    const double ideal =
        l.kappa == 0 ? max_size : (std::max)(min_size, (std::min)(sf / l.kappa, max_size));
    if (!(half_diagonal(l.box) <= ideal * (1 + 1e-12)))
      ++bad_size;
    if (k % stride != 0)
      continue;
    for (int s = 0; s < 4; ++s) {
      P3 x;
      for (int a = 0; a < 3; ++a)
        x[a] = interval_rand(rng, l.box.min(a), l.box.max(a));
      if (!newton_project(f, 0., x) || !in_box(l.box, x))
        continue;
      double v;
      std::array<double, 3> g;
      std::array<double, 6> h;
      f.evaluate(x, v, g, h);
      ++checked;
      if (!(true_kappa(g, h) <= l.kappa * (1 + 1e-12)))
        ++bad_kappa;
    }
  }
  check(bad_finite == 0, name + ": leaf curvatures are finite and >= 0");
  check(bad_size == 0, name + ": certified leaves satisfy d <= l(kappa)");
  check(bad_kappa == 0, name + ": true kappa_max <= leaf kappa at projected points");
  check(n_cert == 0 || checked > 100, name + ": enough projected points checked");
  const Leaf_grid grid(f.domain(), r.leaves);
  int missed = 0;
  for (const P3& p : surface_points)
    if (!grid.covered(p))
      ++missed;
  check(missed == 0,
        name + ": every surface sample lies in a leaf (" + std::to_string(missed) + " missed)");
  double kappa_mean = 0;
  for (const auto& l : r.leaves)
    kappa_mean += l.kappa / r.leaves.size();
  std::printf("(b) %-10s leaves %6zu (uncertified %zu) nodes %6zu depth %d kappa max %.4g mean "
              "%.4g, %.3f s; %d projected points checked, %zu surface samples\n",
              name.c_str(), r.st.leaves, r.st.uncertified, r.st.nodes, r.st.max_depth,
              r.st.kappa_max, kappa_mean, r.seconds, checked, surface_points.size());
  check(r.st.leaves == r.leaves.size(), name + ": statistics count the leaves");
}

std::vector<P3> in_domain(const std::vector<P3>& pts, const CGAL::Bbox_3& d) {
  std::vector<P3> out;
  for (const P3& p : pts)
    if (in_box(d, p))
      out.push_back(p);
  return out;
}

void test_octree() {
  // sphere: radius 0.7, 2 x 2 x 2 root cells
  {
    const CGAL::Bbox_3 dom(-1, -1, -1, 1, 1, 1);
    const double r = 0.7;
    const auto f = make_field(Sphere{0.05, -0.03, 0.02, r}, dom, {{2, 2, 2}});
    std::vector<P3> pts;
    for (int i = 0; i <= 150; ++i)
      for (int j = 0; j < 300; ++j) {
        const double t = PI * i / 150, p = 2 * PI * j / 300;
        pts.push_back({{0.05 + r * std::sin(t) * std::cos(p), -0.03 + r * std::sin(t) * std::sin(p),
                        0.02 + r * std::cos(t)}});
      }
    const double inf = std::numeric_limits<double>::infinity();
    const auto res = run_octree(f, 0.5, 0, inf, 10);
    check_octree("sphere", f, res, 0.5, 0, inf, pts);
    check(res.st.uncertified == 0, "sphere: all leaves certified");
    // tightness on small leaves (rho = 0.05): K = 1 / min |x - c| over the leaf (exact), and a
    // leaf of half-diagonal d meeting the sphere has r - 2d <= min |x - c| <= r, so
    // 1 <= K r <= 1 / (1 - 2d/r)
    const auto fine = run_octree(f, 0.05, 0, inf, 10);
    int bad = 0;
    double worst = 0, dmax = 0;
    for (const auto& l : fine.leaves) {
      const double d = half_diagonal(l.box);
      dmax = (std::max)(dmax, d / r);
      const double kr = l.kappa * r;
      worst = (std::max)(worst, kr);
      if (!(kr >= 1 - 1e-9 && kr <= (1 + 1e-9) / (1 - 2 * d / r)))
        ++bad;
    }
    check(bad == 0 && dmax < 0.05, "sphere: kappa bound within the exact range 1/|x - c| on "
                                   "small leaves");
    std::printf("(b) sphere rho 0.05: %zu leaves, max kappa r %.4f (d/r <= %.4f), %.3f s\n",
                fine.leaves.size(), worst, dmax, fine.seconds);
  }
  // a sampled sphere (Catmull-Rom volume, 24^3 samples of |x - c| - r): the octree asks for
  // Regular_grid_volume::bound_value_sharp() on the root cells bound_value() keeps; no surface
  // point may be lost by that rejection, and the leaf bounds hold
  {
    const std::size_t n = 24;
    const double sp = 2.0 / double(n - 1), r = 0.63;
    const P3 c = {{0.031, -0.017, 0.023}};
    std::vector<float> data(n * n * n);
    for (std::size_t k = 0; k < n; ++k)
      for (std::size_t j = 0; j < n; ++j)
        for (std::size_t i = 0; i < n; ++i) {
          const double x = -1 + sp * double(i) - c[0], y = -1 + sp * double(j) - c[1],
                       z = -1 + sp * double(k) - c[2];
          data[i + n * (j + n * k)] = float(std::sqrt(x * x + y * y + z * z) - r);
        }
    const AFM::Regular_grid_volume<float> v({{n, n, n}}, std::move(data), {{sp, sp, sp}},
                                            {{-1., -1., -1.}}, AFM::Spline_kind::CATMULL_ROM);
    // surface samples: points of the exact sphere projected onto the spline's level set
    std::vector<P3> pts;
    for (int i = 1; i < 60; ++i)
      for (int j = 0; j < 120; ++j) {
        const double t = PI * i / 60, p = 2 * PI * j / 120;
        P3 x = {{c[0] + r * std::sin(t) * std::cos(p), c[1] + r * std::sin(t) * std::sin(p),
                 c[2] + r * std::cos(t)}};
        if (newton_project(v, 0., x) && in_box(v.domain(), x))
          pts.push_back(x);
      }
    const double inf = std::numeric_limits<double>::infinity();
    const auto res = run_octree(v, 0.5, 0, inf, 6);
    check_octree("volume", v, res, 0.5, 0, inf, pts);
    // how many root cells bound_value() alone keeps: bound_value_sharp() must reject some
    std::size_t kept = 0;
    {
      CGAL::Protect_FPU_rounding<true> up;
      const auto b = AI::root_cell_boundaries(v.domain(), v.root_cells());
      for (std::size_t k = 0; k + 1 < n; ++k)
        for (std::size_t j = 0; j + 1 < n; ++j)
          for (std::size_t i = 0; i + 1 < n; ++i) {
            const auto bv = v.bound_value(
                CGAL::Bbox_3(b[0][i], b[1][j], b[2][k], b[0][i + 1], b[1][j + 1], b[2][k + 1]),
                {{i, j, k}});
            kept += AI::interval_contains(bv, 0.);
          }
    }
    check(pts.size() > 5000, "volume: surface samples projected");
    check(res.st.root_cells_crossed < kept,
          "volume: bound_value_sharp() rejects root cells bound_value() keeps (" +
              std::to_string(res.st.root_cells_crossed) + " of " + std::to_string(kept) + ")");
  }
  // torus R 0.6, r 0.25 on 3 x 3 x 3 root cells (non-dyadic root boundaries)
  {
    const CGAL::Bbox_3 dom(-1, -1, -0.5, 1, 1, 0.5);
    const double R = 0.6, r = 0.25;
    const auto f = make_field(Torus{R, r}, dom, {{3, 3, 3}});
    std::vector<P3> pts;
    for (int i = 0; i < 400; ++i)
      for (int j = 0; j < 160; ++j) {
        const double u = 2 * PI * i / 400, v = 2 * PI * j / 160;
        pts.push_back({{(R + r * std::cos(v)) * std::cos(u), (R + r * std::cos(v)) * std::sin(u),
                        r * std::sin(v)}});
      }
    const double inf = std::numeric_limits<double>::infinity();
    const auto res = run_octree(f, 0.5, 0, inf, 10);
    check_octree("torus", f, res, 0.5, 0, inf, pts);
    check(res.st.uncertified == 0, "torus: all leaves certified");
    check(res.st.kappa_max >= 1 / r, "torus: kappa_max >= 1/r");
    // a capped depth leaves uncertified leaves, counted, with finite curvatures
    const auto capped = run_octree(f, 0.5, 0, inf, 1);
    check(capped.st.uncertified > 0 && capped.st.max_depth <= 1,
          "torus depth 1: uncertified leaves counted");
    std::size_t n_unc = 0;
    for (const auto& l : capped.leaves)
      n_unc += !l.certified;
    check(n_unc == capped.st.uncertified, "torus depth 1: uncertified count matches the flags");
    check_octree("torus/d1", f, capped, 0.5, 0, inf, pts);
    // clamps: min_size certifies early, max_size caps the leaves
    const auto clamped = run_octree(f, 0.5, 0.05, 0.2, 10);
    check_octree("torus/clmp", f, clamped, 0.5, 0.05, 0.2, pts);
    // an absolute error target: every certified leaf's half-diagonal is at most the (smaller)
    // ideal size the guidance field with set_max_error() gives its sample, at rho 0.5 and at a
    // large rho (where the error target decides everywhere)
    for (const double rho_e : {0.5, 2.0}) {
      const double delta = 4e-3;
      const auto err = run_octree(f, rho_e, 0, inf, 10, delta);
      check_octree("torus/err", f, err, rho_e, 0, inf, pts);
      CGAL::Advancing_front_meshing::Guidance_field<CGAL::Epick> gf(rho_e, 1.25);
      gf.set_max_error(delta);
      int bad_err = 0;
      for (const auto& l : err.leaves)
        if (l.certified && !(half_diagonal(l.box) <= gf.ideal_size(l.kappa)))
          ++bad_err;
      check(bad_err == 0, "torus/err: certified leaves satisfy d <= l(kappa) with max_error (" +
                              std::to_string(bad_err) + " do not)");
      const auto plain = run_octree(f, rho_e, 0, inf, 10);
      check(err.st.leaves > plain.st.leaves, "torus/err: the error target refines the octree (" +
                                                 std::to_string(err.st.leaves) + " vs " +
                                                 std::to_string(plain.st.leaves) + " leaves)");
      bool threw = false;
      try {
        run_octree(f, rho_e, 0, inf, 10, -1.);
      } catch (const CGAL::Advancing_front_meshing::Meshing_error&) {
        threw = true;
      }
      check(threw, "octree: a negative max_error throws");
    }
  }
  // flat ellipsoid, axes 1, 1, 0.1 (kappa_max 100 at the rim, 0.1 at the poles)
  {
    const CGAL::Bbox_3 dom(-1.25, -1.25, -0.125, 1.25, 1.25, 0.125);
    const auto f = make_field(Flat_ellipsoid{}, dom, {{4, 4, 1}});
    std::vector<P3> pts;
    for (int i = 0; i <= 400; ++i)
      for (int j = 0; j < 400; ++j) {
        const double t = PI * i / 400, p = 2 * PI * j / 400;
        pts.push_back({{std::sin(t) * std::cos(p), std::sin(t) * std::sin(p), 0.1 * std::cos(t)}});
      }
    const double inf = std::numeric_limits<double>::infinity();
    const auto res = run_octree(f, 0.5, 0, inf, 12);
    check_octree("ellipsoid", f, res, 0.5, 0, inf, pts);
    check(res.st.uncertified == 0, "ellipsoid: all leaves certified");
    check(res.st.kappa_max >= 100, "ellipsoid: kappa_max >= 100 (rim)");
    // the projected bound: on the leaves at the poles (true kappa 0.1) the leaf kappa is well
    // below eq. 4.18's r(H) / |grad f| over the same box (the normal-normal part of H, 200,
    // dominates eq. 4.18 there)
    double pole_kappa = 0, pole_418 = 0;
    for (const auto& l : res.leaves)
      if (in_box(l.box, {{0, 0, 0.1}}) || in_box(l.box, {{0, 0, -0.1}})) {
        CGAL::Protect_FPU_rounding<true> up;
        Interval F;
        std::array<Interval, 3> G;
        std::array<Interval, 6> H;
        f.bound(l.box, l.cell, F, G, H);
        const double k418 = AI::spectral_radius_upper_bound(H) / AI::gradient_norm_lower_bound(G);
        pole_kappa = (std::max)(pole_kappa, l.kappa);
        pole_418 = (std::max)(pole_418, k418);
        check(l.kappa < 0.25 * k418, "ellipsoid: projected bound < eq. 4.18 / 4 at the poles");
      }
    check(pole_kappa > 0, "ellipsoid: leaves at the poles");
    std::printf(
        "    ellipsoid: leaf kappa at the poles %.3f (eq. 4.18 on the same boxes: %.3f, true "
        "0.1)\n",
        pole_kappa, pole_418);
  }
  // cylinder crossing the box through two faces
  {
    const CGAL::Bbox_3 dom(-1, -1, -1, 1, 1, 1);
    const auto f = make_field(Cylinder{0.1, 0, 0.25}, dom, {{4, 4, 2}});
    std::vector<P3> pts;
    for (int i = 0; i < 400; ++i)
      for (int j = 0; j <= 100; ++j) {
        const double p = 2 * PI * i / 400;
        pts.push_back({{0.1 + 0.5 * std::cos(p), 0.5 * std::sin(p), -1 + 2. * j / 100}});
      }
    const double inf = std::numeric_limits<double>::infinity();
    const auto res = run_octree(f, 0.5, 0, inf, 10);
    check_octree("cylinder", f, res, 0.5, 0, inf, in_domain(pts, dom));
  }
  // a field whose Hessian enclosure failed (NaN): nothing may be certified, nothing is lost
  {
    struct Nan_hessian : Sphere {
      void eval(const Interval& x, const Interval& y, const Interval& z, Interval& F,
                std::array<Interval, 3>& G, std::array<Interval, 6>& H) const {
        Sphere::eval(x, y, z, F, G, H);
        H[4] = Interval(std::numeric_limits<double>::quiet_NaN());
      }
      using Sphere::eval;
    };
    const CGAL::Bbox_3 dom(-1, -1, -1, 1, 1, 1);
    Nan_hessian s;
    s.cx = s.cy = s.cz = 0;
    s.r = 0.7;
    const auto f = make_field(s, dom, {{2, 2, 2}});
    const auto res = run_octree(f, 0.5, 0, std::numeric_limits<double>::infinity(), 3);
    bool finite = true;
    for (const auto& l : res.leaves)
      finite = finite && std::isfinite(l.kappa) && l.kappa > 0;
    check(res.st.uncertified == res.st.leaves && res.st.leaves > 0 && finite,
          "NaN Hessian: all leaves uncertified, with finite curvature estimates");
  }
  // parameter validation
  {
    const auto f = make_field(Sphere{0, 0, 0, 0.5}, CGAL::Bbox_3(-1, -1, -1, 1, 1, 1), {{1, 1, 1}});
    auto throws = [&](std::function<void()> fn) {
      try {
        fn();
      } catch (const AFM::Meshing_error& e) {
        return e.code() == AFM::Error_code::INVALID_PARAMETER;
      }
      return false;
    };
    auto nop = [](const AI::Certified_leaf&) {};
    check(throws([&] { AI::certified_octree(f, 0., 0., 0., 1., 5, nop); }), "octree: rho 0");
    check(throws([&] { AI::certified_octree(f, 0., 0.5, 2., 1., 5, nop); }),
          "octree: min_size > max_size");
    check(throws([&] { AI::certified_octree(f, 0., 0.5, 0., 1., -1, nop); }), "octree: depth -1");
    check(throws([&] { AI::isotopic_boundary_loops(f, 0., false, -1); }), "boundary: depth -1");
  }
}

// ======================================================================= (c) boundary loops
typedef std::vector<std::vector<P3>> Loops;

// which planes of the domain faces contain p: bit 2a + side
int face_bits(const CGAL::Bbox_3& d, const P3& p) {
  int b = 0;
  for (int a = 0; a < 3; ++a) {
    if (p[a] == d.min(a))
      b |= 1 << (2 * a);
    if (p[a] == d.max(a))
      b |= 1 << (2 * a + 1);
  }
  return b;
}

double orient2d(double ax, double ay, double bx, double by, double cx, double cy) {
  return (bx - ax) * (cy - ay) - (by - ay) * (cx - ax);
}

bool segments_meet(const double* p, const double* q, const double* r, const double* s) {
  const double d1 = orient2d(p[0], p[1], q[0], q[1], r[0], r[1]);
  const double d2 = orient2d(p[0], p[1], q[0], q[1], s[0], s[1]);
  const double d3 = orient2d(r[0], r[1], s[0], s[1], p[0], p[1]);
  const double d4 = orient2d(r[0], r[1], s[0], s[1], q[0], q[1]);
  if (((d1 > 0 && d2 < 0) || (d1 < 0 && d2 > 0)) && ((d3 > 0 && d4 < 0) || (d3 < 0 && d4 > 0)))
    return true;
  auto on = [](const double* a, const double* b, const double* c, double o) {
    return o == 0 && (std::min)(a[0], b[0]) <= c[0] && c[0] <= (std::max)(a[0], b[0]) &&
           (std::min)(a[1], b[1]) <= c[1] && c[1] <= (std::max)(a[1], b[1]);
  };
  return on(p, q, r, d1) || on(p, q, s, d2) || on(r, s, p, d3) || on(r, s, q, d4);
}

struct Loop_report {
  int bad_level = 0, bad_face = 0, bad_orient = 0, duplicates = 0, crossings = 0, points = 0;
  int oriented = 0;
};

// checks of every loop: points on the level set and on a face, no duplicate points, orientation
// dot(cross(n, t), m) < 0 at the points inside one face, no two segments of a face meeting
// except consecutive ones at their common point
template <class Field>
Loop_report check_loops(const Field& f, double a, bool positive_inside, const Loops& loops) {
  Loop_report rep;
  const CGAL::Bbox_3 d = f.domain();
  const double s = positive_inside ? -1 : 1;
  struct Seg {
    std::size_t loop, i;
    double p[2], q[2];
  };
  std::vector<Seg> by_face[6];
  for (std::size_t li = 0; li < loops.size(); ++li) {
    const auto& L = loops[li];
    const std::size_t n = L.size();
    for (std::size_t i = 0; i < n; ++i) {
      ++rep.points;
      const P3& p = L[i];
      double v;
      std::array<double, 3> g;
      std::array<double, 6> h;
      f.evaluate(p, v, g, h);
      const double gn = std::sqrt(g[0] * g[0] + g[1] * g[1] + g[2] * g[2]);
      if (!(std::abs(v - a) / gn < 1e-9))
        ++rep.bad_level;
      const int fb = face_bits(d, p);
      if (fb == 0)
        ++rep.bad_face;
      for (std::size_t j = i + 1; j < n; ++j)
        if (L[j] == p)
          ++rep.duplicates;
      const int fq = face_bits(d, L[(i + 1) % n]);
      const int common = fb & fq;
      for (int k = 0; k < 6; ++k)
        if (common & (1 << k)) {
          const int ax = k / 2, u = (ax + 1) % 3, w = (ax + 2) % 3;
          const P3& q = L[(i + 1) % n];
          by_face[k].push_back(Seg{li, i, {p[u], p[w]}, {q[u], q[w]}});
        }
      if (fb == 1 || fb == 2 || fb == 4 || fb == 8 || fb == 16 || fb == 32) {
        const int k = fb == 1 ? 0 : fb == 2 ? 1 : fb == 4 ? 2 : fb == 8 ? 3 : fb == 16 ? 4 : 5;
        const P3& pn = L[(i + 1) % n];
        const P3& pp = L[(i + n - 1) % n];
        const P3 t{{pn[0] - pp[0], pn[1] - pp[1], pn[2] - pp[2]}};
        const P3 nn{{s * g[0] / gn, s * g[1] / gn, s * g[2] / gn}};
        const P3 c{{nn[1] * t[2] - nn[2] * t[1], nn[2] * t[0] - nn[0] * t[2],
                    nn[0] * t[1] - nn[1] * t[0]}};
        P3 m{{0, 0, 0}};
        m[k / 2] = (k % 2) ? 1 : -1;
        ++rep.oriented;
        if (!(c[0] * m[0] + c[1] * m[1] + c[2] * m[2] < 0))
          ++rep.bad_orient;
      }
    }
  }
  for (int k = 0; k < 6; ++k) {
    const auto& S = by_face[k];
    for (std::size_t i = 0; i < S.size(); ++i)
      for (std::size_t j = i + 1; j < S.size(); ++j) {
        const bool same = S[i].loop == S[j].loop;
        const std::size_t n = loops[S[i].loop].size();
        const bool adjacent = same && ((S[i].i + 1) % n == S[j].i || (S[j].i + 1) % n == S[i].i);
        if (adjacent)
          continue;
        if (segments_meet(S[i].p, S[i].q, S[j].p, S[j].q))
          ++rep.crossings;
      }
  }
  return rep;
}

template <class Field>
Loops run_boundary(const std::string& name, const Field& f, bool positive_inside, int depth,
                   std::size_t expected, AI::Boundary_statistics* out = nullptr,
                   double spacing = 0) {
  AI::Boundary_statistics st;
  const auto t0 = std::chrono::steady_clock::now();
  Loops loops;
  try {
    loops = AI::isotopic_boundary_loops(f, 0., positive_inside, depth, &st, spacing);
  } catch (const std::exception& e) {
    check(false, name + ": threw " + e.what());
    return loops;
  }
  const double t = seconds_since(t0);
  const Loop_report rep = check_loops(f, 0., positive_inside, loops);
  check(loops.size() == expected, name + ": " + std::to_string(loops.size()) + " loops, expected " +
                                      std::to_string(expected));
  check(rep.bad_level == 0, name + ": loop points on the level set (|f|/|grad f| < 1e-9)");
  check(rep.bad_face == 0, name + ": loop points on the domain faces");
  check(rep.duplicates == 0, name + ": no repeated point in a loop");
  check(rep.bad_orient == 0, name + ": orientation dot(cross(n, t), m) < 0 (" +
                                 std::to_string(rep.bad_orient) + " of " +
                                 std::to_string(rep.oriented) + " wrong)");
  check(rep.crossings == 0, name + ": loops are simple and disjoint");
  for (const auto& L : loops)
    check(L.size() >= 3, name + ": loops have at least 3 points");
  std::size_t min_pts = loops.empty() ? 0 : loops[0].size();
  for (const auto& L : loops)
    min_pts = (std::min)(min_pts, L.size());
  std::printf("(c) %-22s %zu loops (min %zu points), faces %zu quads %zu segments %zu depth %d "
              "uncertified %zu ambiguous %zu, %.3f s\n",
              name.c_str(), loops.size(), min_pts, st.faces_crossed, st.quads, st.segments,
              st.max_depth, st.uncertified, st.ambiguous, t);
  if (out)
    *out = st;
  return loops;
}

void test_boundaries() {
  const CGAL::Bbox_3 cube(-1, -1, -1, 1, 1, 1);
  // cylinder through the top and bottom faces; with 4 x 4 root cells the circle passes exactly
  // through grid vertices (f = 0 there)
  for (bool pin : {false, true}) {
    const auto f = make_field(Cylinder{0, 0, 0.5}, cube, {{4, 4, 2}});
    const Loops L =
        run_boundary(std::string("cylinder 4x4x2") + (pin ? " pos-in" : ""), f, pin, 8, 2);
    for (const auto& l : L) {
      bool one_face = true;
      for (const P3& p : l)
        one_face = one_face && (p[2] == l[0][2]) && std::abs(p[2]) == 1;
      check(one_face, "cylinder: each loop lies on the top or the bottom face");
    }
  }
  {
    // radius 0.5 on 4 x 4 root cells: the circle is tangent to the root edges x, y = +-0.5 at
    // lattice vertices (a degenerate input: those edges cannot be certified)
    const auto f = make_field(Cylinder{0, 0, 0.25}, cube, {{4, 4, 2}});
    const Loops L = run_boundary("cylinder tangent", f, false, 6, 2);
    for (const auto& l : L) {
      bool one_face = true;
      for (const P3& p : l)
        one_face = one_face && (p[2] == l[0][2]) && std::abs(p[2]) == 1;
      check(one_face, "cylinder: each loop lies on the top or the bottom face");
    }
  }
  {
    const auto f = make_field(Cylinder{0.1, -0.05, 0.2025}, cube, {{3, 3, 2}});
    run_boundary("cylinder 3x3x2", f, false, 8, 2);
    AI::Boundary_statistics st;
    const Loops dense = run_boundary("cylinder spacing 0.01", f, false, 10, 2, &st, 0.01);
    std::size_t n = 0;
    for (const auto& l : dense)
      n += l.size();
    check(n >= 2 * 2 * PI * 0.45 / 0.015, "cylinder: max_spacing gives dense loops");
  }
  // sphere centred at a corner of the box: one loop over three faces
  {
    const auto f = make_field(Sphere{1, 1, 1, 0.7}, cube, {{2, 2, 2}});
    const Loops L = run_boundary("sphere at a corner", f, false, 8, 1);
    if (L.size() == 1) {
      int faces = 0;
      for (int a = 0; a < 3; ++a) {
        bool any = false;
        for (const P3& p : L[0])
          any = any || p[a] == 1;
        faces += any;
      }
      check(faces == 3, "sphere at a corner: the loop spans three faces");
    }
  }
  // a sphere whose caps on the faces y = ymax and z = zmax are separated by a sliver narrower
  // than 1e-2 (found by the random test below, where a sampled count on the sphere merged them)
  {
    const Sphere s{0.082153074728478437, 0.1610277523287392, 0.24638592289710387,
                   1.2415505229560582};
    const CGAL::Bbox_3 d(-1.1439173870033907, -1.1975222797673273, -1.0662811276166044,
                         0.90626285613461222, 1.1178864265307864, 1.04507381810541);
    run_boundary("sphere, caps nearly meet", make_field(s, d, {{3, 2, 4}}), false, 9, 3);
  }
  // sphere inside the box: no loop
  {
    const auto f = make_field(Sphere{0.02, 0, -0.01, 0.7}, cube, {{3, 2, 2}});
    run_boundary("sphere inside", f, false, 8, 0);
  }
  // two spheres centred on the top face, 0.02 apart: two nearby contours on one face, a saddle
  // of f between them (one root cell: marching squares on the root face would see one square)
  {
    const Two_spheres s{Sphere{-0.06, 0, 1, 0.05}, Sphere{0.06, 0, 1, 0.05}};
    const auto f = make_field(s, cube, {{1, 1, 1}});
    run_boundary("two nearby contours", f, false, 14, 2);
    const Two_spheres s2{Sphere{-0.0505, 0.01, 1, 0.05}, Sphere{0.0505, 0.01, 1, 0.05}};
    const auto f2 = make_field(s2, cube, {{2, 2, 2}});
    run_boundary("contours 0.001 apart", f2, false, 16, 2);
  }
  // a saddle of f on the top and bottom faces: xy = c has two sheets, each bounded by one loop;
  // with max_depth 0 the root face is an ambiguous marching-squares cell, resolved by the
  // asymptotic decider (whose answer is right here: the saddle value -c < 0)
  {
    const auto f = make_field(Saddle{0.01}, cube, {{1, 1, 1}});
    AI::Boundary_statistics st;
    const Loops L = run_boundary("saddle depth 0", f, false, 0, 2, &st);
    check(st.ambiguous == 2 && st.uncertified > 0, "saddle depth 0: two ambiguous cells resolved");
    for (const auto& l : L) {
      bool one_sheet = true;
      for (const P3& p : l)
        one_sheet = one_sheet && (p[0] + p[1] > 0) == (l[0][0] + l[0][1] > 0);
      check(one_sheet, "saddle depth 0: each loop bounds one sheet (asymptotic decider)");
    }
    run_boundary("saddle", f, false, 10, 2, &st);
    check(st.ambiguous == 0, "saddle: no ambiguous cell once certified");
  }
  // half torus: the face z = 0 cuts it along two nested circles of opposite orientation
  {
    const auto f = make_field(Torus{0.6, 0.25}, CGAL::Bbox_3(-1, -1, -1, 1, 1, 0), {{3, 3, 2}});
    const Loops L = run_boundary("half torus", f, false, 8, 2);
    if (L.size() == 2) {
      double area[2];
      for (int k = 0; k < 2; ++k) {
        area[k] = 0;
        for (std::size_t i = 0; i < L[k].size(); ++i) {
          const P3& p = L[k][i];
          const P3& q = L[k][(i + 1) % L[k].size()];
          area[k] += p[0] * q[1] - q[0] * p[1];
        }
      }
      check(area[0] * area[1] < 0, "half torus: the two loops have opposite orientations");
    }
  }
  // the torus crossing the side faces x = +-0.7 (the box cuts both arms)
  {
    const auto f =
        make_field(Torus{0.6, 0.25}, CGAL::Bbox_3(-0.7, -1, -0.5, 0.7, 1, 0.5), {{2, 3, 2}});
    run_boundary("torus cut at x = +-0.7", f, false, 8, 2);
  }
}

// random spheres and tori against random boxes and root cells: the loops close up, lie on the
// level set and on the faces, are oriented and simple; for spheres the loop count is compared
// with an independent count on the sphere (sphere_box_curves)
template <class Field>
bool quiet_loops(const Field& f, int depth, Loops& loops, Loop_report& rep) {
  try {
    loops = AI::isotopic_boundary_loops(f, 0., false, depth);
  } catch (const std::exception&) {
    return false;
  }
  rep = check_loops(f, 0., false, loops);
  return true;
}

// the number of boundary curves of (sphere ∩ box) on the sphere: components of the inside part
// plus components of the outside part minus 1 (their adjacency graph on the sphere is a tree whose
// edges are the curves), by flood fill on a latitude-longitude grid
int sphere_box_curves(const Sphere& s, const CGAL::Bbox_3& d) {
  const int nt = 240, np = 480;
  std::vector<int> inside(nt * np), label(nt * np, -1);
  for (int i = 0; i < nt; ++i)
    for (int j = 0; j < np; ++j) {
      const double t = PI * (i + 0.5) / nt, p = 2 * PI * j / np;
      const P3 x{{s.cx + s.r * std::sin(t) * std::cos(p), s.cy + s.r * std::sin(t) * std::sin(p),
                  s.cz + s.r * std::cos(t)}};
      inside[i * np + j] = in_box(d, x);
    }
  int comps[2] = {0, 0};
  std::vector<int> stack;
  for (int start = 0; start < nt * np; ++start) {
    if (label[start] >= 0)
      continue;
    ++comps[inside[start]];
    label[start] = 1;
    stack.push_back(start);
    while (!stack.empty()) {
      const int c = stack.back();
      stack.pop_back();
      const int i = c / np, j = c % np;
      int nb[5], k = 0;
      nb[k++] = i * np + (j + 1) % np;
      nb[k++] = i * np + (j + np - 1) % np;
      if (i > 0)
        nb[k++] = (i - 1) * np + j;
      if (i + 1 < nt)
        nb[k++] = (i + 1) * np + j;
      if (i == 0 || i == nt - 1) // the polar rows are connected around the pole
        nb[k++] = i * np + (j + np / 2) % np;
      for (int m = 0; m < k; ++m) {
        const int q = nb[m];
        if (label[q] < 0 && inside[q] == inside[c]) {
          label[q] = 1;
          stack.push_back(q);
        }
      }
    }
  }
  return comps[0] && comps[1] ? comps[0] + comps[1] - 1 : 0;
}

// true if the sphere passes within 3% of its radius of a face plane, an edge or a corner of the
// box: the curves nearly touch there and the sampled count of sphere_box_curves() is unreliable
// (the certified extraction is not: such a case, with two caps 1e-3 apart, is what made this
// filter necessary)
bool nearly_degenerate(const Sphere& s, const CGAL::Bbox_3& d) {
  const double c[3] = {s.cx, s.cy, s.cz};
  auto close = [&](double dist) { return std::abs(dist - s.r) < 0.03 * s.r; };
  for (int mask = 0; mask < 27; ++mask) { // each coordinate: free (0), min (1) or max (2)
    double d2 = 0;
    int m = mask;
    for (int a = 0; a < 3; ++a, m /= 3) {
      double q = m % 3 == 1   ? d.min(a)
                 : m % 3 == 2 ? d.max(a)
                              : std::clamp(c[a], d.min(a), d.max(a));
      d2 += sq(q - c[a]);
    }
    if (mask != 0 && close(std::sqrt(d2)))
      return true;
  }
  return false;
}

void test_random_boundaries() {
  std::mt19937_64 rng(2024);
  std::uniform_real_distribution<double> U(-1, 1);
  int cases = 0, threw = 0, bad = 0, total_loops = 0, bad_count = 0, counted = 0;
  for (int t = 0; t < 300; ++t) {
    const CGAL::Bbox_3 dom(-1 + 0.2 * U(rng), -1 + 0.2 * U(rng), -1 + 0.2 * U(rng),
                           1 + 0.2 * U(rng), 1 + 0.2 * U(rng), 1 + 0.2 * U(rng));
    const std::array<std::size_t, 3> n{
        {std::size_t(1 + (rng() % 5)), std::size_t(1 + (rng() % 5)), std::size_t(1 + (rng() % 5))}};
    Loops loops;
    Loop_report rep;
    bool ok;
    if (t % 2 == 0) {
      const Sphere s{1.2 * U(rng), 1.2 * U(rng), 1.2 * U(rng), 0.2 + 1.2 * std::abs(U(rng))};
      ok = quiet_loops(make_field(s, dom, n), 9, loops, rep);
      if (ok && !nearly_degenerate(s, dom)) {
        ++counted;
        if (int(loops.size()) != sphere_box_curves(s, dom))
          ++bad_count;
      }
    } else {
      const double R = 0.3 + 0.4 * std::abs(U(rng)), r = (0.1 + 0.8 * std::abs(U(rng))) * R;
      // a torus moved by a translation of the domain (the field is centred at the origin)
      const CGAL::Bbox_3 d2(dom.xmin() + 0.5 * U(rng), dom.ymin(), dom.zmin() + 0.3 * U(rng),
                            dom.xmax(), dom.ymax() + 0.5 * U(rng), dom.zmax());
      ok = quiet_loops(make_field(Torus{R, r}, d2, n), 9, loops, rep);
    }
    ++cases;
    if (!ok) {
      ++threw;
      continue;
    }
    total_loops += int(loops.size());
    if (rep.bad_level || rep.bad_face || rep.duplicates || rep.bad_orient || rep.crossings)
      ++bad;
  }
  check(threw == 0, "random boundaries: no inconsistent contour (" + std::to_string(threw) + ")");
  check(bad == 0, "random boundaries: all loops valid (" + std::to_string(bad) + " bad)");
  check(bad_count == 0, "random spheres: loop counts as counted on the sphere (" +
                            std::to_string(bad_count) + " differ)");
  std::printf("(c) %d random spheres and tori: %d loops, all closed, on the level set, oriented, "
              "simple; %d sphere loop counts checked\n",
              cases, total_loops, counted);
}

// ============================================================= (d) independence of the threads
void test_threads() {
#ifdef CGAL_LINKED_WITH_TBB
  const auto f = make_field(Torus{0.6, 0.25}, CGAL::Bbox_3(-1, -1, -0.5, 1, 1, 0.5), {{7, 7, 5}});
  const double inf = std::numeric_limits<double>::infinity();
  auto run = [&](int threads) {
    std::vector<AI::Certified_leaf> leaves;
    tbb::task_arena arena(threads);
    arena.execute([&] {
      AI::certified_octree(f, 0., 0.4, 0, inf, 10,
                           [&](const AI::Certified_leaf& l) { leaves.push_back(l); });
    });
    return leaves;
  };
  const auto t0 = std::chrono::steady_clock::now();
  const auto a = run(1);
  const double t1 = seconds_since(t0);
  const auto t2s = std::chrono::steady_clock::now();
  const auto b = run(2);
  const double t2 = seconds_since(t2s);
  bool same = a.size() == b.size();
  for (std::size_t i = 0; same && i < a.size(); ++i)
    same = a[i].box == b[i].box && a[i].cell == b[i].cell && a[i].kappa == b[i].kappa &&
           a[i].certified == b[i].certified;
  check(same && !a.empty(), "octree: the same leaves with 1 and 2 threads");
  std::printf("(d) %zu leaves identical with 1 and 2 threads (%.3f s, %.3f s)\n", a.size(), t1, t2);
#else
  std::printf("(d) skipped: TBB not linked\n");
#endif
}

} // namespace

int main(int, char**) {
  const auto t0 = std::chrono::steady_clock::now();
  test_interval_utilities();
  test_octree();
  test_boundaries();
  test_random_boundaries();
  test_threads();
  std::printf("test_certified_bounds: %s (%d failures), %.2f s\n", failures ? "FAILED" : "passed",
              failures, seconds_since(t0));
  return failures ? 1 : 0;
}
