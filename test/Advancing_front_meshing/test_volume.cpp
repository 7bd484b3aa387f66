// Copyright (c) 2026 The Advancing_front_meshing project.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s): The Advancing_front_meshing team
//
// Regular-grid volumes: the spline reconstruction of Regular_grid_volume (polynomial
// reproduction as the theory predicts, interpolation, derivatives against exact rational and
// automatic-differentiation evaluations of eq. 4.21), the certified enclosures of bound() and
// bound_value() (random boxes, faces, edges and points of random cells of synthetic volumes and
// of skull_2.9.inr: every value inside, exactly), the readers of read_volume.h (INR, raw, NRRD
// round trips, bad files), and mesh_isosurface() on synthetic volumes of known topology and on
// skull_2.9.inr at isovalue 2.9 (valid, manifold, no self-intersection, vertices on the
// isosurface, min angle >= 12 degrees and fewer triangles than Marching Cubes on the same grid).
// argv[1] is <build>/data/meshes; the skull is argv[1]/../images/skull_2.9.inr.

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Exact_rational.h>
#include <CGAL/Random.h>
#include <CGAL/Surface_mesh.h>

#include <CGAL/Advancing_front_meshing/Mesh_quality.h>
#include <CGAL/Advancing_front_meshing/Meshing_error.h>
#include <CGAL/Advancing_front_meshing/Regular_grid_volume.h>
#include <CGAL/Advancing_front_meshing/mesh_isosurface.h>
#include <CGAL/Advancing_front_meshing/parameters.h>
#include <CGAL/Advancing_front_meshing/read_volume.h>

#include <CGAL/Polygon_mesh_processing/border.h>
#include <CGAL/Polygon_mesh_processing/connected_components.h>
#include <CGAL/Polygon_mesh_processing/measure.h>
#include <CGAL/Polygon_mesh_processing/self_intersections.h>
#include <CGAL/boost/graph/helpers.h>

#include <unsupported/Eigen/AutoDiff>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <iostream>
#include <map>
#include <memory>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#ifdef CGAL_USE_ZLIB
#include <zlib.h>
#endif

#ifdef _WIN32
#include <process.h>
#define AFM_GETPID() _getpid()
#else
#include <unistd.h>
#define AFM_GETPID() getpid()
#endif

namespace AFM = CGAL::Advancing_front_meshing;
namespace P = CGAL::Advancing_front_meshing::parameters;
namespace PMP = CGAL::Polygon_mesh_processing;
typedef CGAL::Epick K;
typedef K::Point_3 Point;
typedef K::Vector_3 Vector;
typedef CGAL::Surface_mesh<Point> Mesh;
typedef CGAL::Interval_nt_advanced Interval;
typedef CGAL::Exact_rational Q;
typedef AFM::Regular_grid_volume<float> Volume;
typedef AFM::Regular_grid_volume<double> Volume_d;

static int failures = 0;
#define CHECK(cond, msg)                                                                           \
  do {                                                                                             \
    if (!(cond)) {                                                                                 \
      ++failures;                                                                                  \
      std::cerr << "FAIL " << msg << "  [" #cond "]\n";                                            \
    }                                                                                              \
  } while (0)

template <class F>
static void expect_error(const std::string& what, AFM::Error_code code, F&& f) {
  try {
    f();
    ++failures;
    std::cerr << "FAIL " << what << ": no exception\n";
  } catch (const AFM::Meshing_error& e) {
    const std::string msg = e.what();
    CHECK(e.code() == code, what << ": wrong error code (" << msg << ")");
    CHECK(!msg.empty() && msg.find('\n') == std::string::npos, what << ": message not one line");
    std::cout << "  ok " << what << ": " << msg << "\n";
  } catch (const std::exception& e) {
    ++failures;
    std::cerr << "FAIL " << what << ": unexpected exception " << e.what() << "\n";
  }
}

static double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

// uniform in [a, b] (also for a == b, which CGAL::Random does not accept)
static double uniform(CGAL::Random& rng, double a, double b) {
  return b > a ? rng.get_double(a, b) : a;
}

// ------------------------------------------------------------------------------------------
// Reference evaluation of eq. 4.21 in any number type T: the straightforward formula with the
// matrices of eq. 4.23 / 4.24, the clamped samples, and u = (x - o)/s - cell.
// ------------------------------------------------------------------------------------------

template <class T, class Vol>
T reference_value(const Vol& v, const std::array<std::size_t, 3>& cell, const std::array<T, 3>& x) {
  T M[4][4];
  if (v.spline_kind() == AFM::Spline_kind::B_SPLINE) {
    const double m[4][4] = {{-1, 3, -3, 1}, {3, -6, 3, 0}, {-3, 0, 3, 0}, {1, 4, 1, 0}};
    for (int i = 0; i < 4; ++i)
      for (int j = 0; j < 4; ++j)
        M[i][j] = T(m[i][j]) / T(6);
  } else {
    const T t(v.tension());
    const T m[4][4] = {{-t, T(2) - t, t - T(2), t},
                       {T(2) * t, t - T(3), T(3) - T(2) * t, -t},
                       {-t, T(0), t, T(0)},
                       {T(0), T(1), T(0), T(0)}};
    for (int i = 0; i < 4; ++i)
      for (int j = 0; j < 4; ++j)
        M[i][j] = m[i][j];
  }
  T b[3][4];
  for (int d = 0; d < 3; ++d) {
    const T u = (x[d] - T(v.origin()[d])) / T(v.spacing()[d]) - T(double(cell[d]));
    const T pw[4] = {u * u * u, u * u, u, T(1)};
    for (int a = 0; a < 4; ++a) {
      b[d][a] = T(0);
      for (int k = 0; k < 4; ++k)
        b[d][a] = b[d][a] + pw[k] * M[k][a];
    }
  }
  auto idx = [&](int d, int a) {
    const long i = long(cell[d]) - 1 + a;
    const long n = long(v.dimensions()[d]);
    return std::size_t(i < 0 ? 0 : i >= n ? n - 1 : i);
  };
  T f(0);
  for (int c = 0; c < 4; ++c)
    for (int bb = 0; bb < 4; ++bb)
      for (int a = 0; a < 4; ++a)
        f = f +
            T(double(v.sample(idx(0, a), idx(1, bb), idx(2, c)))) * b[0][a] * b[1][bb] * b[2][c];
  return f;
}

typedef Eigen::AutoDiffScalar<Eigen::Vector3d> AD1;
typedef Eigen::AutoDiffScalar<Eigen::Matrix<AD1, 3, 1>> AD2;

// gradient and Hessian of eq. 4.21 by nested forward automatic differentiation
template <class Vol>
void reference_derivatives(const Vol& v, const std::array<std::size_t, 3>& cell,
                           const std::array<double, 3>& p, double& f, std::array<double, 3>& g,
                           std::array<double, 6>& h) {
  std::array<AD2, 3> x;
  for (int i = 0; i < 3; ++i) {
    AD1 xi(p[i], 3, i);
    Eigen::Matrix<AD1, 3, 1> d = Eigen::Matrix<AD1, 3, 1>::Zero();
    d[i] = AD1(1.0, Eigen::Vector3d::Zero());
    x[i] = AD2(xi, d);
  }
  const AD2 r = reference_value<AD2>(v, cell, x);
  f = r.value().value();
  for (int i = 0; i < 3; ++i)
    g[i] = r.value().derivatives()[i];
  const int I[6][2] = {{0, 0}, {0, 1}, {0, 2}, {1, 1}, {1, 2}, {2, 2}};
  for (int k = 0; k < 6; ++k)
    h[k] = r.derivatives()[I[k][0]].derivatives()[I[k][1]];
}

// exact f at a point given in doubles
template <class Vol>
Q exact_value(const Vol& v, const std::array<std::size_t, 3>& cell,
              const std::array<double, 3>& p) {
  return reference_value<Q>(v, cell, {{Q(p[0]), Q(p[1]), Q(p[2])}});
}

// exact f at the point of the cell nearest to p (p clamped to the cell, exactly): the
// enclosures are those of the box intersected with the cell, and a box built in doubles from
// the grid planes o + c s may stick out of the cell by an ulp
template <class Vol>
Q exact_value_in_cell(const Vol& v, const std::array<std::size_t, 3>& cell,
                      const std::array<double, 3>& p) {
  std::array<Q, 3> x;
  for (int d = 0; d < 3; ++d) {
    const Q lo = Q(v.origin()[d]) + Q(double(cell[d])) * Q(v.spacing()[d]);
    const Q hi = lo + Q(v.spacing()[d]);
    const Q xd(p[d]);
    x[d] = xd < lo ? lo : hi < xd ? hi : xd;
  }
  return reference_value<Q>(v, cell, x);
}

static bool contains_exact(const Interval& I, const Q& x) {
  return Q(I.inf()) <= x && x <= Q(I.sup());
}

// ------------------------------------------------------------------------------------------
// Synthetic volumes
// ------------------------------------------------------------------------------------------

template <class Value, class Fn>
AFM::Regular_grid_volume<Value> make_volume(const std::array<std::size_t, 3>& n,
                                            const std::array<double, 3>& s,
                                            const std::array<double, 3>& o, Fn fn,
                                            AFM::Spline_kind kind = AFM::Spline_kind::B_SPLINE) {
  std::vector<Value> data(n[0] * n[1] * n[2]);
  for (std::size_t k = 0; k < n[2]; ++k)
    for (std::size_t j = 0; j < n[1]; ++j)
      for (std::size_t i = 0; i < n[0]; ++i)
        data[i + n[0] * (j + n[1] * k)] = static_cast<Value>(
            fn(o[0] + double(i) * s[0], o[1] + double(j) * s[1], o[2] + double(k) * s[2]));
  return AFM::Regular_grid_volume<Value>(n, std::move(data), s, o, kind);
}

// a random point in the cell `cell` of `v`, and the cell
template <class Vol>
std::array<double, 3> random_point_in_cell(const Vol& v, const std::array<std::size_t, 3>& c,
                                           CGAL::Random& rng) {
  std::array<double, 3> p;
  for (int d = 0; d < 3; ++d)
    p[d] = v.origin()[d] + (double(c[d]) + rng.get_double(0, 1)) * v.spacing()[d];
  return p;
}

// ------------------------------------------------------------------------------------------
// 1. Reconstruction
// ------------------------------------------------------------------------------------------

static void test_reconstruction() {
  std::cout << "== reconstruction\n";
  CGAL::Random rng(7);
  const std::array<std::size_t, 3> n = {{9, 8, 10}};
  const std::array<double, 3> s = {{0.5, 1.25, 0.75}}, o = {{-1, 2, 0.5}};
  // interior cells: their 4x4x4 samples lie in the grid
  auto interior_cell = [&]() {
    std::array<std::size_t, 3> c;
    for (int d = 0; d < 3; ++d)
      c[d] = std::size_t(rng.get_int(1, int(n[d]) - 2)); // 1 .. n-3
    return c;
  };
  const double tol = 1e-9;

  // B-spline: linear functions are reproduced exactly (f, gradient, zero Hessian)
  {
    auto lin = [](double x, double y, double z) { return 1.5 + 2 * x - 3 * y + 0.5 * z; };
    const Volume_d v = make_volume<double>(n, s, o, lin);
    double err = 0;
    for (int it = 0; it < 200; ++it) {
      const auto c = interior_cell();
      const auto p = random_point_in_cell(v, c, rng);
      double f;
      std::array<double, 3> g;
      std::array<double, 6> h;
      v.evaluate(p, f, g, h);
      err = std::max({err, std::abs(f - lin(p[0], p[1], p[2])), std::abs(g[0] - 2),
                      std::abs(g[1] + 3), std::abs(g[2] - 0.5)});
      for (double e : h)
        err = std::max(err, std::abs(e));
      CHECK(exact_value(v, c, p) == Q(1.5) + Q(2) * Q(p[0]) - Q(3) * Q(p[1]) + Q(0.5) * Q(p[2]),
            "B-spline: eq. 4.21 reproduces a linear function exactly");
    }
    CHECK(err < tol, "B-spline reproduces linear functions: error " << err);
    std::cout << "B-spline, linear samples: max error " << err << "\n";
  }
  // B-spline of quadratic and cubic samples (theory: sum_i i^2 N(u-i) = u^2 + 1/3 and
  // sum_i i^3 N(u-i) = u^3 + u for the uniform cubic B-spline N; with the spacing s:
  // x^2 -> x^2 + s^2/3, x^3 -> x^3 + s^2 x, x y -> x y)
  {
    auto quad = [](double x, double y, double z) { return x * x + 2 * y * y * y - x * z; };
    auto expect = [&](double x, double y, double z) {
      return x * x + s[0] * s[0] / 3 + 2 * (y * y * y + s[1] * s[1] * y) - x * z;
    };
    const Volume_d v = make_volume<double>(n, s, o, quad);
    double err = 0;
    for (int it = 0; it < 200; ++it) {
      const auto c = interior_cell();
      const auto p = random_point_in_cell(v, c, rng);
      double f;
      std::array<double, 3> g;
      std::array<double, 6> h;
      v.evaluate(p, f, g, h);
      const double x = p[0], y = p[1], z = p[2];
      err = std::max({err, std::abs(f - expect(x, y, z)), std::abs(g[0] - (2 * x - z)),
                      std::abs(g[1] - (6 * y * y + 2 * s[1] * s[1])), std::abs(g[2] + x),
                      std::abs(h[0] - 2), std::abs(h[1]), std::abs(h[2] + 1),
                      std::abs(h[3] - 12 * y), std::abs(h[4]), std::abs(h[5])});
    }
    CHECK(err < 1e-8, "B-spline of x^2 + 2y^3 - xz is x^2 + s^2/3 + 2(y^3 + s^2 y) - xz: " << err);
    std::cout << "B-spline, quadratic/cubic samples vs theory: max error " << err << "\n";
  }
  // Catmull-Rom: interpolates the samples (everywhere, borders included) and reproduces
  // quadratic functions in the interior cells
  {
    auto quad = [](double x, double y, double z) {
      return 0.5 + x - y + 0.25 * x * x - y * z + 0.5 * z * z + x * y;
    };
    const Volume_d v = make_volume<double>(n, s, o, quad, AFM::Spline_kind::CATMULL_ROM);
    double err = 0;
    for (int it = 0; it < 200; ++it) {
      const auto c = interior_cell();
      const auto p = random_point_in_cell(v, c, rng);
      double f;
      std::array<double, 3> g;
      std::array<double, 6> h;
      v.evaluate(p, f, g, h);
      const double x = p[0], y = p[1], z = p[2];
      err = std::max({err, std::abs(f - quad(x, y, z)), std::abs(g[0] - (1 + 0.5 * x + y)),
                      std::abs(g[1] - (-1 - z + x)), std::abs(g[2] - (-y + z)),
                      std::abs(h[0] - 0.5), std::abs(h[1] - 1), std::abs(h[2]), std::abs(h[3]),
                      std::abs(h[4] + 1), std::abs(h[5] - 1)});
    }
    CHECK(err < tol, "Catmull-Rom reproduces quadratics: error " << err);
    std::cout << "Catmull-Rom, quadratic samples: max error " << err << "\n";
    // interpolation of random samples at every grid point (exact, by eq. 4.21 in rationals)
    const Volume_d r = make_volume<double>(
        n, s, o, [&](double, double, double) { return rng.get_double(-5, 5); },
        AFM::Spline_kind::CATMULL_ROM);
    std::size_t exact = 0, total = 0;
    double ierr = 0;
    for (std::size_t k = 0; k < n[2]; ++k)
      for (std::size_t j = 0; j < n[1]; ++j)
        for (std::size_t i = 0; i < n[0]; ++i) {
          const std::array<double, 3> p = {
              {o[0] + double(i) * s[0], o[1] + double(j) * s[1], o[2] + double(k) * s[2]}};
          std::array<std::size_t, 3> c = {
              {std::min(i, n[0] - 2), std::min(j, n[1] - 2), std::min(k, n[2] - 2)}};
          ierr = std::max(ierr, std::abs(r.value(p) - r.sample(i, j, k)));
          // exactly at the grid point u = 0 (or 1 in the last cell)
          std::array<Q, 3> x;
          for (int d = 0; d < 3; ++d)
            x[d] = Q(r.origin()[d]) + Q(double(d == 0 ? i : d == 1 ? j : k)) * Q(r.spacing()[d]);
          exact += reference_value<Q>(r, c, x) == Q(r.sample(i, j, k));
          ++total;
        }
    CHECK(exact == total, "Catmull-Rom interpolates (eq. 4.21 exact): " << exact << "/" << total);
    CHECK(ierr < 1e-12, "Catmull-Rom value() at the samples: error " << ierr);
    std::cout << "Catmull-Rom interpolation at " << total << " grid points: max error " << ierr
              << "\n";
    // B-spline does not interpolate random data (sanity: the check above can fail)
    Volume_d rb = r;
    rb.set_spline(AFM::Spline_kind::B_SPLINE);
    double berr = 0;
    for (int it = 0; it < 50; ++it) {
      const std::size_t i = 1 + rng.get_int(0, int(n[0]) - 3),
                        j = 1 + rng.get_int(0, int(n[1]) - 3),
                        k = 1 + rng.get_int(0, int(n[2]) - 3);
      berr = std::max(berr, std::abs(rb.value({{o[0] + double(i) * s[0], o[1] + double(j) * s[1],
                                                o[2] + double(k) * s[2]}}) -
                                     rb.sample(i, j, k)));
    }
    CHECK(berr > 0.1, "B-spline approximates (does not interpolate) random samples: " << berr);
  }
  // derivatives and values of random data against eq. 4.21 (automatic differentiation, and
  // exact rationals for f), both splines, all cells including the borders; value() and
  // evaluate() agree
  for (int kind = 0; kind < 2; ++kind) {
    const AFM::Spline_kind sk = kind ? AFM::Spline_kind::CATMULL_ROM : AFM::Spline_kind::B_SPLINE;
    const Volume v = make_volume<float>(
        n, s, o, [&](double, double, double) { return rng.get_double(0, 100); }, sk);
    double ef = 0, eg = 0, eh = 0, ev = 0, eq = 0;
    for (int it = 0; it < 300; ++it) {
      std::array<std::size_t, 3> c;
      for (int d = 0; d < 3; ++d)
        c[d] = std::size_t(rng.get_int(0, int(n[d]) - 1));
      const auto p = random_point_in_cell(v, c, rng);
      double f, fr;
      std::array<double, 3> g, gr;
      std::array<double, 6> h, hr;
      v.evaluate(p, c, f, g, h);
      reference_derivatives(v, c, p, fr, gr, hr);
      ef = std::max(ef, std::abs(f - fr));
      for (int i = 0; i < 3; ++i)
        eg = std::max(eg, std::abs(g[i] - gr[i]));
      for (int i = 0; i < 6; ++i)
        eh = std::max(eh, std::abs(h[i] - hr[i]));
      ev = std::max(ev, std::abs(v.value(p) - f));
      eq = std::max(eq, std::abs(CGAL::to_double(exact_value(v, c, p)) - f));
    }
    const char* name = kind ? "Catmull-Rom" : "B-spline";
    CHECK(ef < 1e-9 && eq < 1e-9 && ev < 1e-9, name << ": f vs eq. 4.21: " << ef << " " << eq);
    CHECK(eg < 1e-8, name << ": gradient vs automatic differentiation: " << eg);
    CHECK(eh < 1e-7, name << ": Hessian vs automatic differentiation: " << eh);
    std::cout << name << ", random samples: |f - ref| " << ef << ", |grad - AD| " << eg
              << ", |H - AD| " << eh << "\n";
  }
  // C2 (B-spline) and C1 (Catmull-Rom) across a cell face
  {
    const Volume v =
        make_volume<float>(n, s, o, [&](double, double, double) { return rng.get_double(0, 10); });
    Volume w = v;
    w.set_spline(AFM::Spline_kind::CATMULL_ROM);
    double jb = 0, jc1 = 0, jc2 = 0;
    for (int it = 0; it < 100; ++it) {
      std::array<std::size_t, 3> c = {
          {4, std::size_t(rng.get_int(0, 7)), std::size_t(rng.get_int(0, 9))}};
      std::array<double, 3> p = random_point_in_cell(v, c, rng);
      p[0] = o[0] + 5 * s[0]; // the face between cells 4 and 5 along x
      std::array<std::size_t, 3> c2 = c;
      c2[0] = 5;
      double f1, f2;
      std::array<double, 3> g1, g2;
      std::array<double, 6> h1, h2;
      v.evaluate(p, c, f1, g1, h1);
      v.evaluate(p, c2, f2, g2, h2);
      jb = std::max({jb, std::abs(f1 - f2), std::abs(g1[0] - g2[0]), std::abs(h1[0] - h2[0])});
      w.evaluate(p, c, f1, g1, h1);
      w.evaluate(p, c2, f2, g2, h2);
      jc1 = std::max({jc1, std::abs(f1 - f2), std::abs(g1[0] - g2[0])});
      jc2 = std::max(jc2, std::abs(h1[0] - h2[0]));
    }
    CHECK(jb < 1e-9, "B-spline is C2 across cells: jump " << jb);
    CHECK(jc1 < 1e-9, "Catmull-Rom is C1 across cells: jump " << jc1);
    CHECK(jc2 > 1e-3, "Catmull-Rom is not C2 (sanity): jump of f_xx " << jc2);
  }
  // constructor errors
  expect_error("dimension 1", AFM::Error_code::INVALID_INPUT, [] {
    Volume v({{1, 4, 4}}, std::vector<float>(16, 0.f));
  });
  expect_error("sample count", AFM::Error_code::INVALID_INPUT, [] {
    Volume v({{4, 4, 4}}, std::vector<float>(63, 0.f));
  });
  expect_error("NaN sample", AFM::Error_code::INVALID_INPUT, [] {
    std::vector<float> d(64, 0.f);
    d[17] = std::nanf("");
    Volume v({{4, 4, 4}}, d);
  });
  expect_error("zero spacing", AFM::Error_code::INVALID_PARAMETER, [] {
    Volume v({{4, 4, 4}}, std::vector<float>(64, 0.f), {{1, 0, 1}});
  });
  expect_error("tension 0", AFM::Error_code::INVALID_PARAMETER, [] {
    Volume v({{4, 4, 4}}, std::vector<float>(64, 0.f), {{1, 1, 1}}, {{0, 0, 0}},
             AFM::Spline_kind::CATMULL_ROM, 0.0);
  });
  // the domain and the root cells
  {
    const Volume v = make_volume<float>(n, s, o, [](double, double, double) { return 0.0; });
    const CGAL::Bbox_3 d = v.domain();
    CHECK(d.xmin() == o[0] && d.ymin() == o[1] && d.zmin() == o[2] && d.xmax() == o[0] + 8 * s[0] &&
              d.ymax() == o[1] + 7 * s[1] && d.zmax() == o[2] + 9 * s[2],
          "domain = box of the sample positions");
    CHECK(v.root_cells()[0] == 8 && v.root_cells()[1] == 7 && v.root_cells()[2] == 9,
          "root cells = grid cells");
  }
}

// ------------------------------------------------------------------------------------------
// 2. Enclosures
// ------------------------------------------------------------------------------------------

struct Enclosure_stats {
  std::size_t boxes = 0, points = 0, bad = 0, bad_exact = 0, bad_value = 0, empty = 0,
              bad_sharp = 0, sharp_narrower = 0;
  std::size_t restricted = 0;            // boxes where monotonicity restricted some hull
  std::size_t narrowed = 0;              // boxes where that narrowed some enclosure
  std::size_t basis_strictly_better = 0; // boxes where the spline basis form narrowed it
  std::size_t both_needed = 0;           // intersection narrower than either form alone
  std::vector<double> ratio_gradient;    // enclosure width / sampled range (gradient x)
  double best_gain = 1;                  // smallest width(intersection) / min(widths)
};

// A random sub-box of cell c: per axis a dyadic sub-interval of random level, sometimes flat
// (a face, an edge or a point of the sub-box).
template <class Vol>
CGAL::Bbox_3 random_box(const Vol& v, const std::array<std::size_t, 3>& c, CGAL::Random& rng,
                        int max_level) {
  double lo[3], hi[3];
  for (int d = 0; d < 3; ++d) {
    const double s = v.spacing()[d], x0 = v.origin()[d] + double(c[d]) * s;
    const int level = rng.get_int(0, max_level + 1);
    const double w = std::ldexp(1.0, -level);
    const double a = w * double(rng.get_int(0, 1 << level));
    lo[d] = x0 + a * s;
    hi[d] = x0 + (a + w) * s;
    if (rng.get_int(0, 6) == 0)
      hi[d] = lo[d] = rng.get_int(0, 2) ? hi[d] : lo[d];
  }
  return CGAL::Bbox_3(lo[0], lo[1], lo[2], hi[0], hi[1], hi[2]);
}

template <class Vol>
void check_enclosures(const std::string& name, const Vol& v, int n_boxes, int points_per_box,
                      bool near_level, double level, CGAL::Random& rng, Enclosure_stats& S) {
  const auto nc = v.root_cells();
  const double scale = std::max(std::abs(v.min_sample()), std::abs(v.max_sample())) + 1;
  for (int b = 0; b < n_boxes; ++b) {
    std::array<std::size_t, 3> c;
    for (int tries = 0;; ++tries) {
      for (int d = 0; d < 3; ++d)
        c[d] = std::size_t(rng.get_int(0, int(nc[d])));
      if (!near_level || tries > 200)
        break;
      // a cell the level set may cross
      CGAL::Protect_FPU_rounding<true> up;
      const CGAL::Bbox_3 cb(
          v.origin()[0] + c[0] * v.spacing()[0], v.origin()[1] + c[1] * v.spacing()[1],
          v.origin()[2] + c[2] * v.spacing()[2], v.origin()[0] + (c[0] + 1) * v.spacing()[0],
          v.origin()[1] + (c[1] + 1) * v.spacing()[1], v.origin()[2] + (c[2] + 1) * v.spacing()[2]);
      const Interval bv = v.bound_value(cb, c);
      if (bv.inf() <= level && level <= bv.sup())
        break;
    }
    const CGAL::Bbox_3 box = random_box(v, c, rng, 10);
    std::array<Interval, 20> E, E_plain;
    Interval F;
    std::array<Interval, 3> G;
    std::array<Interval, 6> H;
    Interval BV, BS;
    AFM::internal::Volume_bound_details det;
    {
      CGAL::Protect_FPU_rounding<true> up;
      v.bound(box, c, F, G, H);
      v.bound_derivatives(box, c, E_plain);
      v.bound_derivatives(box, c, E, &det);
      BV = v.bound_value(box, c);
      BS = v.bound_value_sharp(box, c);
    }
    // bound_value_sharp() is the value enclosure of the Bernstein form (bound() may narrow it
    // further by monotonicity and by the basis form, never widen it)
    if (!(BS.inf() <= E_plain[0].inf() && E_plain[0].sup() <= BS.sup()))
      ++S.bad_sharp;
    {
      // on the whole cell (where bound_value() is the cheap hull of the samples), at a random
      // point of the cell: bound_value_sharp() contains the exact value, and it is narrower
      const CGAL::Bbox_3 cell_box(
          v.origin()[0] + c[0] * v.spacing()[0], v.origin()[1] + c[1] * v.spacing()[1],
          v.origin()[2] + c[2] * v.spacing()[2], v.origin()[0] + (c[0] + 1) * v.spacing()[0],
          v.origin()[1] + (c[1] + 1) * v.spacing()[1], v.origin()[2] + (c[2] + 1) * v.spacing()[2]);
      Interval CV, CS;
      {
        CGAL::Protect_FPU_rounding<true> up;
        CV = v.bound_value(cell_box, c);
        CS = v.bound_value_sharp(cell_box, c);
      }
      // (a generator of its own: the boxes and points of the checks below stay those of `rng`)
      CGAL::Random cell_rng(int(S.boxes) + 1);
      std::array<double, 3> p;
      for (int d = 0; d < 3; ++d)
        p[d] = uniform(cell_rng, cell_box.min(d), cell_box.max(d));
      if (!contains_exact(CS, exact_value_in_cell(v, c, p)))
        ++S.bad_sharp;
      S.sharp_narrower += CS.sup() - CS.inf() < 0.999 * (CV.sup() - CV.inf());
    }
    ++S.boxes;
    bool narrowed = false, basis_better = false;
    const bool restricted = det.restricted_axes > 0;
    for (int i = 0; i < 10; ++i) {
      const Interval& p = det.power_form[i];
      const Interval& a = det.basis_form[i];
      const double lo = std::max(p.inf(), a.inf()), hi = std::min(p.sup(), a.sup());
      if (!(lo <= hi))
        ++S.empty;
      const double wp = p.sup() - p.inf(), wa = a.sup() - a.inf(), wi = hi - lo;
      const double floor_width = 1e-12 * scale; // ignore rounding-level widths
      if (wi < 0.999 * std::min(wp, wa) && std::min(wp, wa) > floor_width) {
        ++S.both_needed;
        S.best_gain = std::min(S.best_gain, wi / std::min(wp, wa));
      }
      const double we = E_plain[i].sup() - E_plain[i].inf();
      if (we < 0.999 * wp && wp > floor_width)
        narrowed = true;
      const double wd = E[i].sup() - E[i].inf();
      if (wd < 0.999 * we && we > floor_width)
        basis_better = true;
    }
    S.restricted += restricted;
    S.narrowed += narrowed;
    S.basis_strictly_better += basis_better;
    // bound() = bound_derivatives() without details
    bool same = F.inf() == E_plain[0].inf() && F.sup() == E_plain[0].sup();
    for (int i = 0; i < 3; ++i)
      same = same && G[i].inf() == E_plain[1 + i].inf() && G[i].sup() == E_plain[1 + i].sup();
    for (int i = 0; i < 6; ++i)
      same = same && H[i].inf() == E_plain[4 + i].inf() && H[i].sup() == E_plain[4 + i].sup();
    CHECK(same, name << ": bound() differs from bound_derivatives()");
    double gmin = 1e300, gmax = -1e300;
    for (int k = 0; k < points_per_box; ++k) {
      std::array<double, 3> p;
      for (int d = 0; d < 3; ++d) {
        // corners and face points too
        const int mode = rng.get_int(0, 8);
        p[d] = mode == 0   ? box.min(d)
               : mode == 1 ? box.max(d)
                           : uniform(rng, box.min(d), box.max(d));
      }
      double f;
      std::array<double, 3> g;
      std::array<double, 6> h;
      v.evaluate(p, c, f, g, h);
      ++S.points;
      const double vals[10] = {f, g[0], g[1], g[2], h[0], h[1], h[2], h[3], h[4], h[5]};
      const Interval* encl[10] = {&F,    &G[0], &G[1], &G[2], &H[0],
                                  &H[1], &H[2], &H[3], &H[4], &H[5]};
      for (int i = 0; i < 10; ++i) {
        // double evaluation error: a few ulps of the samples, scaled as the derivative
        const int order = i == 0 ? 0 : i < 4 ? 1 : 2;
        double sc = scale * 1e-12;
        for (int o = 0; o < order; ++o)
          sc /= *std::min_element(v.spacing().begin(), v.spacing().end());
        if (vals[i] < encl[i]->inf() - sc || vals[i] > encl[i]->sup() + sc) {
          if (S.bad < 5)
            std::cerr << name << ": value " << vals[i] << " of derivative " << i << " outside ["
                      << encl[i]->inf() << ", " << encl[i]->sup() << "]\n";
          ++S.bad;
        }
        if (vals[i] < E[i].inf() - sc || vals[i] > E[i].sup() + sc)
          ++S.bad;
      }
      if (k < 3) { // exact f inside the enclosures of bound() and bound_value() (of box and cell)
        const Q fe = exact_value_in_cell(v, c, p);
        if (!contains_exact(F, fe) || !contains_exact(E[0], fe))
          ++S.bad_exact;
        if (!contains_exact(BV, fe))
          ++S.bad_value;
        if (!contains_exact(BS, fe))
          ++S.bad_sharp;
      }
      gmin = std::min(gmin, g[0]);
      gmax = std::max(gmax, g[0]);
    }
    const double wg = G[0].sup() - G[0].inf();
    if (gmax - gmin > 1e-6 * (std::abs(gmax) + std::abs(gmin)) && box.xmax() > box.xmin() &&
        box.ymax() > box.ymin() && box.zmax() > box.zmin())
      S.ratio_gradient.push_back(wg / (gmax - gmin));
  }
}

static void report_enclosures(const std::string& name, Enclosure_stats& S) {
  CHECK(S.bad == 0, name << ": " << S.bad << " values outside their enclosures");
  CHECK(S.bad_exact == 0, name << ": " << S.bad_exact << " exact values of f outside bound()");
  CHECK(S.bad_value == 0,
        name << ": " << S.bad_value << " exact values of f outside bound_value()");
  CHECK(S.bad_sharp == 0, name << ": " << S.bad_sharp
                               << " exact values of f outside bound_value_sharp() or bound()'s"
                                  " value enclosure not inside it");
  CHECK(S.sharp_narrower > 0, name << ": bound_value_sharp() never narrower than bound_value()");
  CHECK(S.empty == 0, name << ": " << S.empty << " empty intersections of the two forms");
  // the monotonicity rule is exercised (it seldom narrows the Bernstein hull: a sign of the
  // derivative certified by its Bernstein coefficients makes the coefficients monotone, so the
  // full hull already has its extremes on the faces)
  CHECK(S.restricted > 0, name << ": monotonicity never applied");
  double median = 0, p90 = 0;
  if (!S.ratio_gradient.empty()) {
    std::sort(S.ratio_gradient.begin(), S.ratio_gradient.end());
    median = S.ratio_gradient[S.ratio_gradient.size() / 2];
    p90 = S.ratio_gradient[S.ratio_gradient.size() * 9 / 10];
  }
  // tightness: the enclosure of the gradient is close to the range sampled at random points
  // (which is itself smaller than the true range)
  CHECK(median < 1.6,
        name << ": enclosures of the gradient too wide: median width / sampled range " << median);
  std::cout << name << ": " << S.boxes << " boxes, " << S.points
            << " points, all inside; monotonicity restricted the hulls on " << S.restricted
            << " boxes and narrowed an enclosure on " << S.narrowed
            << "; spline basis form (4.21) narrower than the Bernstein power form on "
            << S.basis_strictly_better << " boxes, intersection narrower than both forms for "
            << S.both_needed << " (box, derivative) pairs (best ratio " << S.best_gain
            << "); gradient enclosure / sampled range: median " << median << ", p90 " << p90
            << "\n";
}

static void test_enclosures(const Volume* skull) {
  std::cout << "== enclosures\n";
  CGAL::Random rng(11);
  const std::array<std::size_t, 3> n = {{10, 9, 8}};
  const std::array<double, 3> s = {{0.7, 0.4, 1.1}}, o = {{3, -2, 1}};
  for (int kind = 0; kind < 2; ++kind) {
    const AFM::Spline_kind sk = kind ? AFM::Spline_kind::CATMULL_ROM : AFM::Spline_kind::B_SPLINE;
    const std::string kn = kind ? "Catmull-Rom" : "B-spline";
    // a noisy sphere (float) and random 8-bit data
    const Volume sphere = make_volume<float>(
        n, s, o,
        [&](double x, double y, double z) {
          return 3 - std::sqrt((x - 6.5) * (x - 6.5) + (y + 0.4) * (y + 0.4) + (z - 5) * (z - 5)) +
                 rng.get_double(-0.05, 0.05);
        },
        sk);
    Enclosure_stats S1;
    check_enclosures(kn + " sphere", sphere, 1500, 20, false, 0, rng, S1);
    report_enclosures(kn + " noisy sphere", S1);
    const AFM::Regular_grid_volume<unsigned char> bytes = make_volume<unsigned char>(
        n, s, o, [&](double, double, double) { return rng.get_int(0, 256); }, sk);
    Enclosure_stats S2;
    check_enclosures(kn + " uint8", bytes, 1500, 20, false, 0, rng, S2);
    report_enclosures(kn + " random uint8", S2);
    if (skull) {
      Volume v = *skull;
      v.set_spline(sk);
      Enclosure_stats S3;
      check_enclosures(kn + " skull", v, 2500, 12, true, 2.9, rng, S3);
      report_enclosures(kn + " skull (cells crossing 2.9)", S3);
    }
  }
}

// ------------------------------------------------------------------------------------------
// 3. Readers
// ------------------------------------------------------------------------------------------

static std::string temp_dir() {
  const char* t = std::getenv("TMPDIR");
  std::string d = t && *t ? t : "/tmp";
  return d + "/afm_test_volume_" + std::to_string(long(AFM_GETPID()));
}

static void write_bytes(const std::string& path, const std::string& bytes) {
  std::ofstream os(path, std::ios::binary | std::ios::trunc);
  os.write(bytes.data(), std::streamsize(bytes.size()));
  CHECK(bool(os), "cannot write " << path);
}

template <class T>
std::string encode(const std::vector<T>& v, bool big_endian) {
  std::string s(v.size() * sizeof(T), '\0');
  for (std::size_t i = 0; i < v.size(); ++i) {
    unsigned char b[sizeof(T)];
    std::memcpy(b, &v[i], sizeof(T));
    if (big_endian == AFM::internal::host_is_little_endian())
      std::reverse(b, b + sizeof(T));
    std::memcpy(&s[i * sizeof(T)], b, sizeof(T));
  }
  return s;
}

template <class T>
std::vector<T> ramp(std::size_t count, double a, double b) {
  std::vector<T> v(count);
  for (std::size_t i = 0; i < count; ++i)
    v[i] = static_cast<T>(a + b * double((i * 7919) % 1000));
  return v;
}

template <class T, class Vol>
bool same_samples(const std::vector<T>& ref, const Vol& v) {
  if (ref.size() != v.samples().size())
    return false;
  for (std::size_t i = 0; i < ref.size(); ++i)
    if (double(ref[i]) != double(v.samples()[i]))
      return false;
  return true;
}

static void test_readers(const std::string& skull_path) {
  std::cout << "== readers\n";
  // the skull: INR through CGAL::Image_3
  {
    AFM::Volume_file_info info;
    try {
      const Volume v = AFM::read_volume(skull_path, nullptr, &info);
      CHECK(v.dimensions()[0] == 64 && v.dimensions()[1] == 64 && v.dimensions()[2] == 64,
            "skull: 64^3 samples");
      CHECK(std::abs(v.spacing()[0] - 3.94305) < 1e-9 &&
                std::abs(v.spacing()[1] - 3.94305) < 1e-9 &&
                std::abs(v.spacing()[2] - 3.65079) < 1e-9,
            "skull: spacing (3.94305, 3.94305, 3.65079)");
      CHECK(info.format == "inr" && info.type == AFM::Volume_sample_type::FLOAT32,
            "skull: INR float32");
      CHECK(
          v.min_sample() >= 0 && v.min_sample() < 1e-6 && std::abs(v.max_sample() - 5.4288) < 1e-3,
          "skull: values in [0, 5.4288], got [" << v.min_sample() << ", " << v.max_sample() << "]");
      std::cout << "skull: " << v.dimensions()[0] << "x" << v.dimensions()[1] << "x"
                << v.dimensions()[2] << " float32, spacing " << v.spacing()[0] << " "
                << v.spacing()[1] << " " << v.spacing()[2] << ", values in [" << v.min_sample()
                << ", " << v.max_sample() << "]\n";
    } catch (const std::exception& e) {
      ++failures;
      std::cerr << "FAIL reading " << skull_path << ": " << e.what() << "\n";
    }
  }
  const std::string dir = temp_dir();
#ifdef _WIN32
  std::system(("mkdir \"" + dir + "\"").c_str());
#else
  std::system(("mkdir -p '" + dir + "'").c_str());
#endif
  const std::array<std::size_t, 3> n = {{5, 6, 7}};
  const std::size_t count = 5 * 6 * 7;

  // raw round trips, every type of the tool, both byte orders
  {
    const std::vector<std::int16_t> i16 = ramp<std::int16_t>(count, -30000, 61);
    const std::vector<std::uint16_t> u16 = ramp<std::uint16_t>(count, 3, 65);
    const std::vector<std::uint8_t> u8 = ramp<std::uint8_t>(count, 0, 0.25);
    const std::vector<float> f32 = ramp<float>(count, -1.5, 0.123);
    for (int big = 0; big < 2; ++big) {
      AFM::Raw_volume_layout L;
      L.dimensions = n;
      L.spacing = {{0.5, 2, 1.25}};
      L.origin = {{1, 2, 3}};
      L.big_endian = big != 0;
      const std::string p = dir + "/v.raw";
      write_bytes(p, encode(i16, big));
      L.type = AFM::Volume_sample_type::INT16;
      const Volume a = AFM::read_raw_volume(p, L);
      CHECK(same_samples(i16, a), "raw int16 round trip (big endian " << big << ")");
      write_bytes(p, encode(u16, big));
      L.type = AFM::Volume_sample_type::UINT16;
      CHECK(same_samples(u16, AFM::read_raw_volume(p, L)), "raw uint16 round trip");
      write_bytes(p, encode(f32, big));
      L.type = AFM::Volume_sample_type::FLOAT32;
      const Volume c = AFM::read_raw_volume(p, L);
      CHECK(same_samples(f32, c), "raw float32 round trip");
      CHECK(c.spacing() == L.spacing && c.origin() == L.origin, "raw spacing and origin");
      write_bytes(p, encode(u8, big));
      L.type = AFM::Volume_sample_type::UINT8;
      CHECK(same_samples(u8, AFM::read_raw_volume(p, L)), "raw uint8 round trip");
      // into an integer volume
      CHECK(same_samples(u8, AFM::read_raw_volume<unsigned char>(p, L)), "raw uint8 -> uint8");
    }
    // with a header to skip
    AFM::Raw_volume_layout L;
    L.dimensions = n;
    L.type = AFM::Volume_sample_type::INT16;
    L.header_bytes = 13;
    write_bytes(dir + "/h.raw", std::string(13, 'x') + encode(i16, false));
    CHECK(same_samples(i16, AFM::read_raw_volume(dir + "/h.raw", L)), "raw with header bytes");
    // bad raw files
    L.header_bytes = 0;
    write_bytes(dir + "/short.raw", encode(i16, false).substr(0, 2 * count - 1));
    expect_error("raw truncated by one byte", AFM::Error_code::INVALID_INPUT,
                 [&] { AFM::read_raw_volume(dir + "/short.raw", L); });
    write_bytes(dir + "/long.raw", encode(i16, false) + "zz");
    expect_error("raw longer than its dimensions", AFM::Error_code::INVALID_INPUT,
                 [&] { AFM::read_raw_volume(dir + "/long.raw", L); });
    AFM::Raw_volume_layout W = L;
    W.dimensions = {{5, 6, 8}};
    write_bytes(dir + "/ok.raw", encode(i16, false));
    expect_error("raw with wrong dimensions", AFM::Error_code::INVALID_INPUT,
                 [&] { AFM::read_raw_volume(dir + "/ok.raw", W); });
    W.dimensions = {{1, 30, 7}};
    expect_error("raw with a dimension of 1", AFM::Error_code::INVALID_INPUT,
                 [&] { AFM::read_raw_volume(dir + "/ok.raw", W); });
    W = L;
    W.type = AFM::Volume_sample_type::FLOAT32;
    expect_error("raw with the wrong type", AFM::Error_code::INVALID_INPUT,
                 [&] { AFM::read_raw_volume(dir + "/ok.raw", W); });
    expect_error("raw missing file", AFM::Error_code::INVALID_INPUT,
                 [&] { AFM::read_raw_volume(dir + "/missing.raw", L); });
    std::vector<float> nan = f32;
    nan[10] = std::nanf("");
    write_bytes(dir + "/nan.raw", encode(nan, false));
    W.type = AFM::Volume_sample_type::FLOAT32;
    expect_error("raw with a NaN sample", AFM::Error_code::INVALID_INPUT,
                 [&] { AFM::read_raw_volume(dir + "/nan.raw", W); });
    W.type = AFM::Volume_sample_type::INT16;
    expect_error("int16 samples into an unsigned char volume", AFM::Error_code::INVALID_INPUT,
                 [&] { AFM::read_raw_volume<unsigned char>(dir + "/ok.raw", W); });
  }

  // NRRD: attached, detached (byte skip, line skip, -1), space directions with a flip
  {
    const std::vector<std::int16_t> i16 = ramp<std::int16_t>(count, -3000, 7);
    const std::string attached = "NRRD0004\n# a comment\ntype: short\ndimension: 3\n"
                                 "sizes: 5 6 7\nspacings: 0.5 1 2\nencoding: raw\n"
                                 "endian: big\ncontent: test:=not a key\nkey:=value\n\n";
    write_bytes(dir + "/a.nrrd", attached + encode(i16, true));
    AFM::Volume_file_info info;
    const Volume a = AFM::read_volume(dir + "/a.nrrd", nullptr, &info);
    CHECK(same_samples(i16, a), "NRRD attached big-endian int16 round trip");
    CHECK(a.spacing()[0] == 0.5 && a.spacing()[1] == 1 && a.spacing()[2] == 2, "NRRD spacings");
    CHECK(info.format == "nrrd" && info.type == AFM::Volume_sample_type::INT16, "NRRD info");

    const std::vector<float> f32 = ramp<float>(count, 0.25, 0.5);
    write_bytes(dir + "/d.raw",
                "HEADERLINE 1\nline 2\n" + std::string(5, '#') + encode(f32, false));
    write_bytes(dir + "/d.nhdr", "NRRD0005\ntype: float\ndimension: 3\nsizes: 5 6 7\n"
                                 "space dimension: 3\n"
                                 "space directions: (1.5,0,0) (0,-2,0) (0,0,0.5)\n"
                                 "space origin: (10,20,30)\nencoding: raw\nendian: little\n"
                                 "data file: d.raw\nline skip: 2\nbyte skip: 5\n");
    const Volume d = AFM::read_volume(dir + "/d.nhdr", nullptr, &info);
    CHECK(d.spacing()[0] == 1.5 && d.spacing()[1] == 2 && d.spacing()[2] == 0.5,
          "NRRD space directions: spacing");
    CHECK(info.flipped[1] && !info.flipped[0] && !info.flipped[2], "NRRD flip along y");
    // the sample (i, j, k) of the file is at origin + (1.5 i, -2 j, 0.5 k): same position
    bool positions = d.origin()[1] == 20 - 2 * 5;
    for (std::size_t k = 0; k < 7; ++k)
      for (std::size_t j = 0; j < 6; ++j)
        for (std::size_t i = 0; i < 5; ++i) {
          const double y_file = 20 - 2.0 * double(j);
          const std::size_t jj = std::size_t(std::lround((y_file - d.origin()[1]) / 2));
          positions = positions && d.sample(i, jj, k) == f32[i + 5 * (j + 6 * k)];
        }
    CHECK(positions, "NRRD negative direction: samples keep their positions");
    write_bytes(dir + "/e.nhdr", "NRRD0004\ntype: float\ndimension: 3\nsizes: 5 6 7\n"
                                 "encoding: raw\nendian: little\ndata file: ./d.raw\n"
                                 "byte skip: -1\n");
    CHECK(same_samples(f32, AFM::read_volume(dir + "/e.nhdr")), "NRRD byte skip -1");

    // bad NRRD files
    auto bad = [&](const std::string& what, const std::string& text) {
      write_bytes(dir + "/bad.nrrd", text);
      expect_error("NRRD " + what, AFM::Error_code::INVALID_INPUT,
                   [&] { AFM::read_volume(dir + "/bad.nrrd"); });
    };
    const std::string body = encode(i16, false);
    bad("truncated data", "NRRD0004\ntype: short\ndimension: 3\nsizes: 5 6 7\nencoding: raw\n"
                          "endian: little\n\n" +
                              body.substr(0, body.size() - 2));
    bad("more data than announced",
        "NRRD0004\ntype: short\ndimension: 3\nsizes: 5 6 6\nencoding: raw\nendian: little\n\n" +
            body);
    bad("gzip encoding", "NRRD0004\ntype: short\ndimension: 3\nsizes: 5 6 7\nencoding: gzip\n"
                         "endian: little\n\n" +
                             body);
    bad("dimension 2", "NRRD0004\ntype: short\ndimension: 2\nsizes: 35 6\nencoding: raw\n"
                       "endian: little\n\n" +
                           body);
    bad("missing endian",
        "NRRD0004\ntype: short\ndimension: 3\nsizes: 5 6 7\nencoding: raw\n\n" + body);
    bad("unknown type", "NRRD0004\ntype: complex\ndimension: 3\nsizes: 5 6 7\nencoding: raw\n"
                        "endian: little\n\n" +
                            body);
    bad("rotated axes", "NRRD0004\ntype: short\ndimension: 3\nsizes: 5 6 7\nencoding: raw\n"
                        "endian: little\nspace directions: (1,1,0) (0,1,0) (0,0,1)\n\n" +
                            body);
    bad("no magic", "NRRX0004\ntype: short\n\n" + body);
    bad("missing data file", "NRRD0004\ntype: short\ndimension: 3\nsizes: 5 6 7\nencoding: raw\n"
                             "endian: little\ndata file: nowhere.raw\n");
    bad("size of 1", "NRRD0004\ntype: short\ndimension: 3\nsizes: 1 30 7\nencoding: raw\n"
                     "endian: little\n\n" +
                         body);
  }

  // INR: a copy of the skull cut short, garbage, an unsupported extension, gzip
  {
    std::ifstream in(skull_path, std::ios::binary);
    std::string all((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    CHECK(all.size() == 256 + 64 * 64 * 64 * 4, "skull file size");
    write_bytes(dir + "/cut.inr", all.substr(0, all.size() - 1000));
    expect_error("INR truncated", AFM::Error_code::INVALID_INPUT,
                 [&] { AFM::read_volume(dir + "/cut.inr"); });
    write_bytes(dir + "/long.inr", all + "extra");
    expect_error("INR longer than its header", AFM::Error_code::INVALID_INPUT,
                 [&] { AFM::read_volume(dir + "/long.inr"); });
    write_bytes(dir + "/garbage.inr", "this is not an image\n");
    expect_error("INR garbage", AFM::Error_code::INVALID_INPUT,
                 [&] { AFM::read_volume(dir + "/garbage.inr"); });
    std::string vec = all;
    const std::size_t vd = vec.find("VDIM=1");
    if (vd != std::string::npos) {
      vec[vd + 5] = '3';
      write_bytes(dir + "/vector.inr", vec);
      expect_error("INR vector image", AFM::Error_code::INVALID_INPUT,
                   [&] { AFM::read_volume(dir + "/vector.inr"); });
    }
    expect_error("INR missing file", AFM::Error_code::INVALID_INPUT,
                 [&] { AFM::read_volume(dir + "/missing.inr"); });
    expect_error("unknown extension", AFM::Error_code::INVALID_INPUT,
                 [&] { AFM::read_volume(dir + "/v.xyz"); });
    // a small INR written by CGAL::Image_3's own writer reads back
    {
      std::vector<std::uint16_t> u16 = ramp<std::uint16_t>(count, 100, 3);
      _image* im = ::_createImage(5, 6, 7, 1, 0.5f, 0.25f, 2.f, 2, WK_FIXED, SGN_UNSIGNED);
      std::memcpy(im->data, u16.data(), u16.size() * 2);
      CGAL::Image_3 img(im);
      const std::string p = dir + "/w.inr";
      CHECK(::_writeImage(img.image(), p.c_str()) >= 0, "Image_3 writes an INR");
      AFM::Volume_file_info info;
      const Volume v = AFM::read_volume(p, nullptr, &info);
      CHECK(same_samples(u16, v) && info.type == AFM::Volume_sample_type::UINT16 &&
                v.spacing()[0] == 0.5 && v.spacing()[1] == 0.25 && v.spacing()[2] == 2,
            "INR uint16 round trip through CGAL::Image_3");
    }
#ifdef CGAL_USE_ZLIB
    {
      gzFile gz = gzopen((dir + "/skull.inr.gz").c_str(), "wb");
      gzwrite(gz, all.data(), unsigned(all.size()));
      gzclose(gz);
      const Volume v = AFM::read_volume(dir + "/skull.inr.gz");
      CHECK(v.dimensions()[0] == 64 && v.max_sample() > 5.4, ".inr.gz reads");
    }
#else
    // gzip magic: compressed data, which needs zlib
    write_bytes(dir + "/skull.inr.gz", std::string("\x1f\x8b\x08\x00", 4) + all);
    expect_error(".inr.gz without zlib", AFM::Error_code::INVALID_INPUT,
                 [&] { AFM::read_volume(dir + "/skull.inr.gz"); });
#endif
  }
#ifndef _WIN32
  std::system(("rm -rf '" + dir + "'").c_str());
#endif
}

// ------------------------------------------------------------------------------------------
// 4. Meshing
// ------------------------------------------------------------------------------------------

// Marching Cubes triangle count on the samples (trilinear sign pattern; a corner is inside if
// its value is >= a): per cell, the crossed edges are joined into cycles face by face (on an
// ambiguous face, the inside corners are kept apart), and a cycle of k points gives k - 2
// triangles, as in every Marching Cubes table.
template <class Vol>
std::size_t marching_cubes_triangles(const Vol& v, double a) {
  const auto n = v.dimensions();
  // corners: bit x | y << 1 | z << 2; edges: 12, each a pair of corners
  static const int E[12][2] = {{0, 1}, {2, 3}, {4, 5}, {6, 7}, {0, 2}, {1, 3},
                               {4, 6}, {5, 7}, {0, 4}, {1, 5}, {2, 6}, {3, 7}};
  // faces: 4 corners in cyclic order
  static const int F[6][4] = {{0, 2, 6, 4}, {1, 3, 7, 5}, {0, 1, 5, 4},
                              {2, 3, 7, 6}, {0, 1, 3, 2}, {4, 5, 7, 6}};
  auto edge_of = [](int c0, int c1) {
    for (int e = 0; e < 12; ++e)
      if ((E[e][0] == c0 && E[e][1] == c1) || (E[e][0] == c1 && E[e][1] == c0))
        return e;
    return -1;
  };
  std::size_t total = 0;
  for (std::size_t k = 0; k + 1 < n[2]; ++k)
    for (std::size_t j = 0; j + 1 < n[1]; ++j)
      for (std::size_t i = 0; i + 1 < n[0]; ++i) {
        bool in[8];
        int count_in = 0;
        for (int c = 0; c < 8; ++c) {
          in[c] = double(v.sample(i + (c & 1), j + ((c >> 1) & 1), k + ((c >> 2) & 1))) >= a;
          count_in += in[c];
        }
        if (count_in == 0 || count_in == 8)
          continue;
        std::vector<std::vector<int>> adj(12);
        for (int f = 0; f < 6; ++f) {
          std::vector<int> cross; // crossed edges of the face, in cyclic order
          for (int q = 0; q < 4; ++q) {
            const int c0 = F[f][q], c1 = F[f][(q + 1) % 4];
            if (in[c0] != in[c1])
              cross.push_back(edge_of(c0, c1));
          }
          if (cross.size() == 2) {
            adj[cross[0]].push_back(cross[1]);
            adj[cross[1]].push_back(cross[0]);
          } else if (cross.size() == 4) {
            // all 4 sides are crossed: keep the inside corners apart, i.e. cut off each inside
            // corner by a segment joining the two sides that meet at it
            for (int q = 0; q < 4; ++q) {
              const int corner = F[f][q];
              if (!in[corner])
                continue;
              const int e1 = edge_of(F[f][(q + 3) % 4], corner),
                        e2 = edge_of(corner, F[f][(q + 1) % 4]);
              adj[e1].push_back(e2);
              adj[e2].push_back(e1);
            }
          }
        }
        std::vector<bool> seen(12, false);
        for (int e = 0; e < 12; ++e) {
          if (seen[e] || adj[e].empty())
            continue;
          std::size_t len = 0;
          int prev = -1, cur = e;
          while (!seen[cur]) {
            seen[cur] = true;
            ++len;
            const int next = adj[cur][0] != prev ? adj[cur][0] : adj[cur][1];
            prev = cur;
            cur = next;
          }
          total += len - 2;
        }
      }
  return total;
}

struct Topology {
  std::size_t components = 0, loops = 0;
  long chi = 0;
};

static Topology topology(const Mesh& m) {
  Topology t;
  t.chi = long(num_vertices(m)) - long(num_edges(m)) + long(num_faces(m));
  std::vector<Mesh::Halfedge_index> b;
  PMP::extract_boundary_cycles(m, std::back_inserter(b));
  t.loops = b.size();
  std::map<Mesh::Face_index, std::size_t> fcc;
  t.components = PMP::connected_components(m, boost::make_assoc_property_map(fcc));
  return t;
}

struct Mesh_expect {
  long components = -1, loops = -1, chi = -1000; // -1 / -1000: not checked
  double min_angle = 12;
  bool fewer_than_mc = false;
  bool certify = false; // also check the error bounds (a-priori and certified) against 28 points
                        // of every triangle
};

template <class Vol>
void check_mesh(const std::string& tag, const Vol& v, double a, double rho, const Mesh_expect& ex,
                double min_edge = 0) {
  Mesh m;
  AFM::Isosurface_statistics st;
  const auto t0 = std::chrono::steady_clock::now();
  try {
    st = AFM::mesh_isosurface(v, a, m,
                              P::combine(P::rho(rho), P::positive_inside(true),
                                         P::minimum_edge_length(min_edge),
                                         P::certify_error_bound(ex.certify)));
  } catch (const std::exception& e) {
    ++failures;
    std::cerr << "FAIL " << tag << ": " << e.what() << "\n";
    return;
  }
  const double seconds = seconds_since(t0);
  CHECK(CGAL::is_valid_polygon_mesh(m) && CGAL::is_triangle_mesh(m), tag << ": valid");
  CHECK(num_faces(m) > 0, tag << ": no faces");
  const Topology t = topology(m);
  if (ex.components >= 0)
    CHECK(long(t.components) == ex.components, tag << ": components " << t.components);
  if (ex.loops >= 0)
    CHECK(long(t.loops) == ex.loops, tag << ": boundary loops " << t.loops);
  if (ex.chi > -1000)
    CHECK(t.chi == ex.chi, tag << ": Euler characteristic " << t.chi << " expected " << ex.chi);
  // closed iff the extraction found no boundary curve
  CHECK(CGAL::is_closed(m) == (st.boundary_loops == 0), tag << ": closed " << CGAL::is_closed(m)
                                                            << " but " << st.boundary_loops
                                                            << " boundary loops extracted");
  CHECK(t.loops == st.boundary_loops, tag << ": " << t.loops << " mesh boundaries for "
                                          << st.boundary_loops << " extracted loops");
  // manifold vertices: the faces around every vertex form one fan
  std::size_t non_manifold = 0;
  for (auto vd : vertices(m)) {
    std::size_t border = 0;
    for (auto h : CGAL::halfedges_around_target(vd, m))
      border += m.is_border(h);
    if (border > 1)
      ++non_manifold;
  }
  CHECK(non_manifold == 0, tag << ": " << non_manifold << " non-manifold vertices");
  CHECK(!PMP::does_self_intersect(m), tag << ": self-intersections");
  // orientation (values above the isovalue inside): a closed component encloses a positive
  // volume, normals point towards decreasing values
  std::size_t misoriented = 0;
  double dmax = 0, dmax_border = 0;
  const AFM::Quality_report q = AFM::compute_quality(m);
  for (auto vd : vertices(m)) {
    const Point& p = m.point(vd);
    double f;
    std::array<double, 3> g;
    std::array<double, 6> h;
    v.evaluate({{p.x(), p.y(), p.z()}}, f, g, h);
    const double d = std::abs(f - a) / std::sqrt(g[0] * g[0] + g[1] * g[1] + g[2] * g[2]);
    double& slot = m.is_border(vd) ? dmax_border : dmax;
    slot = std::max(slot, d);
  }
  for (auto fd : faces(m)) {
    const auto h = halfedge(fd, m);
    const Point &p0 = m.point(source(h, m)), &p1 = m.point(target(h, m)),
                &p2 = m.point(target(next(h, m), m));
    const Point c = CGAL::centroid(p0, p1, p2);
    double f;
    std::array<double, 3> g;
    std::array<double, 6> hh;
    v.evaluate({{c.x(), c.y(), c.z()}}, f, g, hh);
    if (!(CGAL::scalar_product(CGAL::cross_product(p1 - p0, p2 - p0), Vector(g[0], g[1], g[2])) <
          0))
      ++misoriented;
  }
  CHECK(misoriented == 0, tag << ": " << misoriented << " faces oriented against -grad f");
  // |f - a| / |grad f| relative to the diagonal: projected vertices, and boundary vertices
  // (on the boundary curves, which are refined to a tolerance)
  const double dist = dmax / q.bbox_diagonal, dist_border = dmax_border / q.bbox_diagonal;
  CHECK(dist < 1e-9, tag << ": vertices off the isosurface: " << dist << " of the diagonal");
  CHECK(dist_border < 1e-6, tag << ": boundary vertices off the isosurface: " << dist_border);
  CHECK(q.min_angle_deg >= ex.min_angle,
        tag << ": min angle " << q.min_angle_deg << " < " << ex.min_angle);
  if (ex.certify) {
    // the largest |f - a| / |grad f| at 28 points of every triangle (barycentric step 1/6) is
    // within the a-priori bound (the minimum edge length clamps the field here: eq. 4.14's
    // e_max xi(rho) is exceeded, see mesh_isosurface()) and within the certified bound
    double worst = 0;
    for (auto fd : faces(m)) {
      const auto h = halfedge(fd, m);
      const Point &p0 = m.point(source(h, m)), &p1 = m.point(target(h, m)),
                  &p2 = m.point(target(next(h, m), m));
      for (int i = 0; i <= 6; ++i)
        for (int j = 0; i + j <= 6; ++j) {
          const double s = i / 6., t = j / 6., r = 1 - s - t;
          double f;
          std::array<double, 3> g;
          std::array<double, 6> hh;
          v.evaluate({{r * p0.x() + s * p1.x() + t * p2.x(), r * p0.y() + s * p1.y() + t * p2.y(),
                       r * p0.z() + s * p1.z() + t * p2.z()}},
                     f, g, hh);
          worst =
              std::max(worst, std::abs(f - a) / std::sqrt(g[0] * g[0] + g[1] * g[1] + g[2] * g[2]));
        }
    }
    CHECK(worst <= st.error_bound * (1 + 1e-6),
          tag << ": error " << worst << " above the a-priori bound " << st.error_bound);
    CHECK(st.certified_error_bound >= 0 && worst <= st.certified_error_bound * (1 + 1e-9),
          tag << ": error " << worst << " above the certified bound " << st.certified_error_bound);
    std::cout << tag << ": error " << worst / q.bbox_diagonal * 100
              << "% of the diagonal, e_max xi(rho) "
              << st.max_edge_length * AFM::Guidance_field<K>::xi(rho) / q.bbox_diagonal * 100
              << "%, a-priori bound " << st.error_bound / q.bbox_diagonal * 100 << "% ("
              << st.clamped_faces << " clamped faces, " << st.covering_radius_faces
              << " by the covering radius), certified "
              << st.certified_error_bound / q.bbox_diagonal * 100 << "% (" << st.certified_pieces
              << " pieces, " << st.time_certification << " s)\n";
  }
  const std::size_t mc = marching_cubes_triangles(v, a);
  if (ex.fewer_than_mc)
    CHECK(q.faces < mc,
          tag << ": " << q.faces << " triangles, not fewer than Marching Cubes (" << mc << ")");
  std::cout << tag << ": grid " << v.dimensions()[0] << "x" << v.dimensions()[1] << "x"
            << v.dimensions()[2] << ", rho " << rho << ", min edge " << min_edge << ": " << q.faces
            << " faces (Marching Cubes " << mc << "), components " << t.components << ", chi "
            << t.chi << ", loops " << t.loops << ", min angle " << q.min_angle_deg << ", q(0.5%) "
            << q.q_p05 << ", median q " << q.q_median << ", max |f-a|/|grad f| " << dist
            << " (boundary " << dist_border << ") of the diagonal; cells " << st.cells
            << ", octree nodes " << st.octree_nodes << ", leaves " << st.octree_leaves << " ("
            << st.uncertified_nodes << " uncertified), seeds " << st.seeds << "; times: sampling "
            << st.time_sampling << " s, boundaries " << st.time_boundaries << " s, seeds "
            << st.time_seeds << " s, guidance field " << st.time_guidance_field << " s, trimming "
            << st.time_trimming << " s, triangulation " << st.time_triangulation << " s, flips "
            << st.time_flips << " s, total " << seconds << " s\n";
}

static void test_meshing(const Volume* skull) {
  std::cout << "== meshing\n";
  // a sampled sphere (values above 0 inside), closed, genus 0
  {
    const Volume v = make_volume<float>(
        {{20, 20, 20}}, {{1, 1, 1}}, {{0, 0, 0}}, [](double x, double y, double z) {
          return 6.3 -
                 std::sqrt((x - 9.6) * (x - 9.6) + (y - 9.3) * (y - 9.3) + (z - 9.1) * (z - 9.1));
        });
    Mesh_expect ex;
    ex.components = 1;
    ex.loops = 0;
    ex.chi = 2;
    ex.min_angle = 15;
    ex.fewer_than_mc = true;
    check_mesh("sphere (B-spline)", v, 0.0, 0.5, ex);
    Volume w = v;
    w.set_spline(AFM::Spline_kind::CATMULL_ROM);
    check_mesh("sphere (Catmull-Rom)", w, 0.0, 0.5, ex);
  }
  // a sampled torus of int16 values cut by the domain: genus 1, closed; and a slab crossing
  // the domain (two boundary loops? no: one open sheet with one boundary loop)
  {
    const AFM::Regular_grid_volume<short> v = make_volume<short>(
        {{28, 28, 14}}, {{0.5, 0.5, 0.5}}, {{-7, -7, -3.5}}, [](double x, double y, double z) {
          const double r = std::sqrt(x * x + y * y) - 4;
          return std::lround(1000 * (1.6 - std::sqrt(r * r + z * z)));
        });
    Mesh_expect ex;
    ex.components = 1;
    ex.loops = 0;
    ex.chi = 0;
    ex.min_angle = 15;
    check_mesh("torus (int16, B-spline)", v, 0.0, 0.5, ex);
    const Volume sheet = make_volume<float>(
        {{12, 12, 12}}, {{1, 1, 1}}, {{0, 0, 0}},
        [](double x, double y, double z) { return 5.3 + 0.3 * std::sin(0.5 * x) + 0.1 * y - z; });
    Mesh_expect es;
    es.components = 1;
    es.loops = 1;
    es.chi = 1;
    es.min_angle = 12;
    check_mesh("sheet crossing the domain", sheet, 0.0, 0.5, es);
    // a ball cut by the six faces of the domain: a sphere with six holes (chi = 2 - 6)
    const Volume cut = make_volume<float>(
        {{10, 10, 10}}, {{1, 1, 1}}, {{0, 0, 0}}, [](double x, double y, double z) {
          return 5.2 -
                 std::sqrt((x - 4.5) * (x - 4.5) + (y - 4.5) * (y - 4.5) + (z - 4.5) * (z - 4.5));
        });
    Mesh_expect ec;
    ec.components = 1;
    ec.loops = 6;
    ec.chi = -4;
    ec.min_angle = 12;
    check_mesh("ball cut by the domain", cut, 0.0, 0.5, ec);
    // the same with 8-bit samples on a coarse grid (the ball of test_mesh_isosurface_tool):
    // bumpy boundary curves, 26 levels
    const AFM::Regular_grid_volume<unsigned char> bytes = make_volume<unsigned char>(
        {{8, 8, 8}}, {{1, 1, 1}}, {{0, 0, 0}}, [](double x, double y, double z) {
          const long d2 = std::lround((2 * x - 7) * (2 * x - 7) + (2 * y - 7) * (2 * y - 7) +
                                      (2 * z - 7) * (2 * z - 7));
          return 65 + std::max(0L, 25 - d2 * 3 / 16);
        });
    Mesh_expect eb;
    eb.components = 1;
    eb.loops = 6;
    eb.chi = -4;
    eb.min_angle = 12;
    check_mesh("8-bit ball cut by the domain", bytes, 80.0, 0.5, eb);
  }
  if (skull) {
    // The B-spline isosurface of this 64^3 grid has many spots of very high curvature (thin
    // bone, near-critical points of f): resolving them all (no minimum edge length) takes
    // 100K triangles at rho = 1 and 64K at rho = 2, against 37.8K for Marching Cubes. Like
    // Marching Cubes, the run below does not resolve features below the grid resolution: the
    // minimum edge length is the smallest spacing.
    Mesh_expect ex;
    ex.min_angle = 12;
    ex.fewer_than_mc = true;
    ex.certify = true;
    const double h = std::min({skull->spacing()[0], skull->spacing()[1], skull->spacing()[2]});
    check_mesh("skull_2.9.inr at 2.9 (B-spline)", *skull, 2.9, 1.0, ex, h);
  }
}

int main(int argc, char** argv) {
  const std::string data = argc > 1 ? argv[1] : "data/meshes";
  const std::string skull_path = data + "/../images/skull_2.9.inr";
  std::unique_ptr<Volume> skull;
  try {
    skull.reset(new Volume(AFM::read_volume(skull_path)));
  } catch (const std::exception& e) {
    ++failures;
    std::cerr << "FAIL cannot read " << skull_path << ": " << e.what() << "\n";
  }
  auto run = [](const char* name, auto&& f) {
    const auto t0 = std::chrono::steady_clock::now();
    try {
      f();
    } catch (const std::exception& e) {
      ++failures;
      std::cerr << "FAIL " << name << ": unexpected exception: " << e.what() << "\n";
    }
    std::cout << "(" << name << ": " << seconds_since(t0) << " s)\n";
  };
  run("reconstruction", [] { test_reconstruction(); });
  run("enclosures", [&] { test_enclosures(skull.get()); });
  run("readers", [&] { test_readers(skull_path); });
  run("meshing", [&] { test_meshing(skull.get()); });
  if (failures) {
    std::cerr << failures << " failure(s)\n";
    return 1;
  }
  std::cout << "all volume tests passed\n";
  return 0;
}
