// Copyright (c) 2026 The Advancing_front_meshing project.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s): The Advancing_front_meshing team
//
// Tests of CGAL::Advancing_front_meshing::Guidance_field: trimming leaves g unchanged and
// leaves a minimal sample set, the kd-tree evaluation equals a linear scan, Lipschitz bound and
// clamps, curvature of polylines (circle, helix, line), parameter and input validation, xi.
// Timings are printed, never asserted.

#include <CGAL/Advancing_front_meshing/Guidance_field.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>
#include <random>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef K::Point_3 Point;
typedef K::FT FT;
namespace AFM = CGAL::Advancing_front_meshing;
typedef AFM::Guidance_field<K> Field;

namespace {

int failures = 0;
const double PI = std::acos(-1.);

void check(bool ok, const std::string& what) {
  if (!ok) {
    ++failures;
    std::printf("FAILED: %s\n", what.c_str());
  }
}

std::string num(double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

template <class F>
bool throws_code(F f, AFM::Error_code code) {
  try {
    f();
  } catch (const AFM::Meshing_error& e) {
    return e.code() == code;
  } catch (...) {
    return false;
  }
  return false;
}

double rel_err(double a, double b) {
  const double s = (std::max)(std::abs(a), std::abs(b));
  return s == 0 ? 0 : std::abs(a - b) / s;
}

// i dominates j: l_j >= l_i + (eta - 1)|s_i - s_j| (same formula as the trimming)
bool dominates(const std::pair<Point, FT>& i, const std::pair<Point, FT>& j, double eta) {
  const double dx = j.first.x() - i.first.x(), dy = j.first.y() - i.first.y(),
               dz = j.first.z() - i.first.z();
  return j.second >= i.second + (eta - 1) * std::sqrt(dx * dx + dy * dy + dz * dz);
}

// random samples on a unit sphere and a noisy torus, random curvatures, plus duplicates
void add_random_samples(Field& f, std::mt19937_64& rng, int n_sphere, int n_torus, int n_dup,
                        std::vector<Point>& pts) {
  std::uniform_real_distribution<double> U(0, 1);
  std::normal_distribution<double> N(0, 1);
  std::vector<std::pair<Point, double>> added;
  for (int i = 0; i < n_sphere; ++i) {
    double x = N(rng), y = N(rng), z = N(rng), r = std::sqrt(x * x + y * y + z * z);
    Point p(x / r, y / r, z / r);
    const double kappa = std::exp(std::log(0.5) + U(rng) * std::log(200.)); // 0.5 .. 100
    f.add_curvature_sample(p, kappa);
    added.emplace_back(p, kappa);
  }
  for (int i = 0; i < n_torus; ++i) {
    const double u = 2 * PI * U(rng), v = 2 * PI * U(rng), h = 0.02 * (U(rng) - 0.5);
    const double R = 2.5, r = 0.6 + h;
    Point p((R + r * std::cos(v)) * std::cos(u), (R + r * std::cos(v)) * std::sin(u),
            r * std::sin(v) + 0.5);
    const double kappa = (1 / 0.6) * (1 + 2 * U(rng) * U(rng)) + (U(rng) < 0.01 ? 50 : 0);
    f.add_curvature_sample(p, kappa);
    added.emplace_back(p, kappa);
  }
  for (int i = 0; i < n_dup; ++i) {
    const auto& s = added[std::size_t(U(rng) * added.size()) % added.size()];
    f.add_curvature_sample(s.first, s.second);         // exact duplicate
    f.add_curvature_sample(s.first, s.second * 0.999); // same point, slightly larger size
  }
  for (int i = 0; i < 40; ++i) // many samples at one point
    f.add_curvature_sample(added[0].first, 1 + 200 * U(rng));
  for (const auto& s : added)
    pts.push_back(s.first);
}

std::vector<Point> random_queries(std::mt19937_64& rng, const std::vector<Point>& near, int n) {
  std::uniform_real_distribution<double> U(0, 1);
  std::vector<Point> q;
  for (int i = 0; i < n; ++i) {
    if (i % 4 == 3) { // anywhere in a box around both shapes, some far away
      const double s = (i % 40 == 3) ? 20 : 4;
      q.emplace_back(s * (2 * U(rng) - 1), s * (2 * U(rng) - 1), s * (2 * U(rng) - 1));
    } else { // near a sample
      const Point& p = near[std::size_t(U(rng) * near.size()) % near.size()];
      const double e = 0.05;
      q.emplace_back(p.x() + e * (2 * U(rng) - 1), p.y() + e * (2 * U(rng) - 1),
                     p.z() + e * (2 * U(rng) - 1));
    }
  }
  return q;
}

// (1) + (2) + (3): trimming, evaluation, Lipschitz, g at samples, clamps
void test_trimming_and_evaluation(double rho, double eta, double min_size, double max_size,
                                  bool print_timing) {
  const std::string tag = "[rho=" + num(rho) + " eta=" + num(eta) + " min=" + num(min_size) +
                          " max=" + num(max_size) + "] ";
  std::mt19937_64 rng(12345);
  Field full(rho, eta, min_size, max_size);
  std::vector<Point> pts;
  add_random_samples(full, rng, 20000, 20000, 1000, pts);
  Field trimmed = full;
  full.build();

  auto t0 = std::chrono::steady_clock::now();
  const std::size_t remaining = trimmed.trim();
  const double t_trim = seconds_since(t0);

  check(full.number_of_samples() == 42040, tag + "all samples kept before trimming");
  check(trimmed.number_of_samples_before_trimming() == 42040, tag + "samples before trimming");
  check(remaining == trimmed.number_of_samples() && remaining == trimmed.samples().size(),
        tag + "trim() returns the remaining count");
  check(remaining < full.number_of_samples() / 2,
        tag + "trimming removed samples (" + std::to_string(remaining) + " of 42040 remain)");
  check(remaining > 0, tag + "trimming kept samples");
  check(trimmed.min_ideal_size() == full.min_ideal_size(), tag + "min ideal size kept");

  // g after trimming == brute force over the untrimmed set; operator() == brute_force()
  const std::vector<Point> queries = random_queries(rng, pts, 10000);
  double worst_trim = 0;
  int differ_untrimmed = 0, differ_trimmed = 0, out_of_clamp = 0;
  for (const Point& q : queries) {
    const double reference = full.brute_force(q);
    const double g = trimmed(q);
    worst_trim = (std::max)(worst_trim, rel_err(g, reference));
    if (full(q) != reference)
      ++differ_untrimmed;
    if (g != trimmed.brute_force(q))
      ++differ_trimmed;
    if (!(g >= min_size && g <= max_size))
      ++out_of_clamp;
  }
  check(worst_trim <= 1e-12,
        tag + "g after trimming equals g before, rel. error " + num(worst_trim));
  check(differ_untrimmed == 0, tag + std::to_string(differ_untrimmed) +
                                   " kd-tree values differ from brute force (untrimmed)");
  check(differ_trimmed == 0,
        tag + std::to_string(differ_trimmed) + " kd-tree values differ from brute force (trimmed)");
  check(out_of_clamp == 0, tag + std::to_string(out_of_clamp) + " values outside the clamps");

  // (3) Lipschitz: |g(x) - g(y)| <= (1 - 1/eta)|x - y|
  std::uniform_real_distribution<double> U(0, 1);
  const double slope = 1 - 1 / eta;
  int lipschitz_violations = 0;
  for (std::size_t i = 0; i + 1 < queries.size(); i += 2) {
    const Point& x = queries[i];
    const double s = std::pow(10., -4 + 4 * U(rng));
    const Point y(x.x() + s * (2 * U(rng) - 1), x.y() + s * (2 * U(rng) - 1),
                  x.z() + s * (2 * U(rng) - 1));
    const double gx = trimmed(x), gy = trimmed(y);
    const double d = std::sqrt(CGAL::squared_distance(x, y));
    if (std::abs(gx - gy) > slope * d + 1e-13 * (std::max)(gx, gy))
      ++lipschitz_violations;
  }
  check(lipschitz_violations == 0,
        tag + std::to_string(lipschitz_violations) + " Lipschitz violations");

  // at a remaining (non-dominated) sample, the sample is its own minimiser: g = clamp(l/eta)
  double worst_at_sample = 0;
  for (const auto& s : trimmed.samples()) {
    const double expected = (std::min)((std::max)(s.second / eta, min_size), max_size);
    worst_at_sample = (std::max)(worst_at_sample, rel_err(trimmed(s.first), expected));
  }
  check(worst_at_sample <= 1e-12,
        tag + "g(s_i) == l_i/eta at remaining samples, rel. error " + num(worst_at_sample));

  if (print_timing) {
    t0 = std::chrono::steady_clock::now();
    // queries near the samples (what the mesher asks) and anywhere in a box (worse: far from
    // the samples many cones compete)
    const int n_eval = 200000;
    std::vector<Point> near, box;
    for (const Point& q : random_queries(rng, pts, n_eval * 4 / 3))
      (near.size() < std::size_t(n_eval) && box.size() * 3 >= near.size() ? near : box)
          .push_back(q);
    double sum = 0, t_eval[2];
    for (int k = 0; k < 2; ++k) {
      t0 = std::chrono::steady_clock::now();
      for (const Point& q : (k == 0 ? near : box))
        sum += trimmed(q);
      t_eval[k] = seconds_since(t0) / (k == 0 ? near : box).size() * 1e6;
    }
    std::printf("timing (not asserted): trim %zu -> %zu samples in %.3f s; evaluation %.3f us "
                "per query near the samples (%zu random queries), %.3f us in a box (%zu), "
                "checksum %.6g\n",
                full.number_of_samples(), remaining, t_trim, t_eval[0], near.size(), t_eval[1],
                box.size(), sum);
  }

  // thread safety: two threads evaluate concurrently and get the same values
  {
    std::vector<double> a(2000), b(2000);
    auto work = [&](std::vector<double>& out) {
      for (std::size_t i = 0; i < out.size(); ++i)
        out[i] = trimmed(queries[i]);
    };
    std::thread t1(work, std::ref(a)), t2(work, std::ref(b));
    t1.join();
    t2.join();
    bool same = true;
    for (std::size_t i = 0; i < a.size(); ++i)
      same = same && a[i] == b[i] && a[i] == trimmed.brute_force(queries[i]);
    check(same, tag + "concurrent evaluation");
  }
}

// (1) minimality and exact trimmed set on a small set, brute force
void test_minimality() {
  std::mt19937_64 rng(777);
  std::uniform_real_distribution<double> U(0, 1);
  const double eta = 1.25;
  Field f(0.5, eta, 0.01, 2.0); // clamps create many equal sizes
  for (int i = 0; i < 1500; ++i) {
    Point p(U(rng), U(rng), 0.1 * U(rng));
    const double kappa = U(rng) < 0.05 ? 0 : std::exp(4 * U(rng)) - 0.5;
    f.add_curvature_sample(p, kappa);
    if (i % 10 == 0)
      f.add_curvature_sample(p, kappa); // duplicate
    if (i % 15 == 0)
      f.add_size_sample(Point(p.x(), p.y(), p.z() + 1e-3), 0.5); // nearby, larger
  }
  // many samples at one point (a degenerate kd-tree box, marked as a whole): the one with the
  // smallest size (of the identical smallest ones, the first) survives
  const Point hot(0.25, 0.75, 0.05);
  for (int i = 0; i < 60; ++i)
    f.add_curvature_sample(hot, 20 + 100 * U(rng));
  const std::vector<std::pair<Point, FT>> all = f.samples();
  // expected survivors: the samples not dominated by any other one
  std::vector<std::pair<Point, FT>> expected;
  for (std::size_t j = 0; j < all.size(); ++j) {
    bool dominated = false;
    for (std::size_t i = 0; i < all.size() && !dominated; ++i) {
      if (i == j)
        continue;
      // of two samples dominating each other (identical ones), the first one is kept
      dominated = dominates(all[i], all[j], eta) && (i < j || !dominates(all[j], all[i], eta));
    }
    if (!dominated)
      expected.push_back(all[j]);
  }
  f.trim();
  const auto& kept = f.samples();
  check(kept.size() == expected.size(), "minimality: trimmed set has " +
                                            std::to_string(kept.size()) + " samples, expected " +
                                            std::to_string(expected.size()));
  check(kept == expected, "minimality: trimmed set equals the non-dominated set (in order)");
  int dominated_pairs = 0;
  for (std::size_t i = 0; i < kept.size(); ++i)
    for (std::size_t j = 0; j < kept.size(); ++j)
      if (i != j && dominates(kept[i], kept[j], eta))
        ++dominated_pairs;
  check(dominated_pairs == 0,
        "minimality: " + std::to_string(dominated_pairs) + " dominated pairs remain");
  check(std::count_if(kept.begin(), kept.end(),
                      [&](const std::pair<Point, FT>& s) { return s.first == hot; }) == 1,
        "minimality: exactly one of the samples at one point survives");
  check(f.number_of_samples_before_trimming() == all.size(), "minimality: count before trim");

  // trimming twice changes nothing; adding after trimming, then trimming again, works
  const std::size_t n1 = f.number_of_samples();
  check(f.trim() == n1, "second trim() is a no-op");
  f.add_size_sample(Point(0.5, 0.5, 0.05), 0.01); // min_size: dominates its neighbourhood
  bool threw = false;
  try {
    f(Point(0, 0, 0));
  } catch (const std::logic_error&) {
    threw = true;
  }
  check(threw, "evaluation after adding samples without build() throws std::logic_error");
  std::vector<Point> probes;
  std::vector<double> before;
  for (int i = 0; i < 200; ++i) {
    probes.emplace_back(U(rng), U(rng), 0.1 * U(rng));
    before.push_back(f.brute_force(probes.back()));
  }
  const std::size_t n2 = f.trim();
  check(n2 <= n1 + 1, "trim after adding a sample");
  double worst = 0;
  for (std::size_t i = 0; i < probes.size(); ++i)
    worst = (std::max)(worst, rel_err(f(probes[i]), before[i]));
  check(worst <= 1e-12, "re-trimming leaves g unchanged, rel. error " + num(worst));
  check(f.number_of_samples_before_trimming() == all.size() + 1, "count after adding");
  const Point q(0.3, 0.6, 0.05);
  check(f(q) == f.brute_force(q), "evaluation after re-trimming");
}

// (3) clamps, ideal sizes, empty field, input validation
void test_sizes_and_inputs() {
  const double rho = 0.6, eta = 1.5;
  Field f(rho, eta, 0.01, 0.4);
  const double two_sin = 2 * std::sin(rho / 2);
  check(f.ideal_size(0) == 0.4, "ideal_size(0) == max_size");
  check(std::abs(f.ideal_size(2) - two_sin / 2) <= 1e-15, "ideal_size(2) (eq. 4.1)");
  check(f.ideal_size(1e9) == 0.01, "ideal_size clamped to min_size");
  check(f.ideal_size(1e-3) == 0.4, "ideal_size clamped to max_size");
  Field unclamped(rho, eta);
  check(unclamped.ideal_size(0) == std::numeric_limits<double>::infinity(),
        "ideal_size(0) == +inf without max_size");
  check(unclamped.max_size() == std::numeric_limits<double>::infinity(), "default max_size");
  check(unclamped.min_size() == 0, "default min_size");
  check(f.rho() == rho && f.eta() == eta && f.min_size() == 0.01 && f.max_size() == 0.4,
        "parameter accessors");

  // empty field: max_size everywhere
  check(f(Point(1, 2, 3)) == 0.4 && f.brute_force(Point(1, 2, 3)) == 0.4,
        "empty field evaluates to max_size");
  f.build();
  check(f(Point(1, 2, 3)) == 0.4, "empty built field evaluates to max_size");
  check(f.min_ideal_size() == 0.4, "min_ideal_size of an empty field");

  // clamps at a sample with tiny size and far away
  f.add_curvature_sample(Point(0, 0, 0), 1e6); // l = min_size
  f.add_size_sample(Point(1, 0, 0), 100.);     // clamped to 0.4
  f.add_size_sample(Point(2, 0, 0), 0.);       // clamped to 0.01
  check(f.samples()[1].second == 0.4 && f.samples()[2].second == 0.01, "add_size_sample clamps");
  f.build();
  check(f(Point(0, 0, 0)) == 0.01, "g clamped to min_size at a tiny sample");
  check(f(Point(100, 0, 0)) == 0.4, "g clamped to max_size far away");
  const double slope = 1 - 1 / eta;
  const Point x(0, 0.2, 0);
  check(rel_err(f(x), 0.2 * slope + 0.01 / eta) <= 1e-15, "g = (1-1/eta)d + l/eta (eq. 4.12)");

  // absolute error target (set_max_error, lead): below the rho size, the ideal edge's a-priori
  // error l xi(2 asin(l kappa / 2)) of eq. 4.14 equals delta; above it, the rho size is kept
  {
    const double big_rho = 2.0943951, delta = 0.01;
    Field d(big_rho, 1.25);
    check(d.max_error() == 0 && d.ideal_size(2) == Field(big_rho, 1.25).ideal_size(2),
          "no max_error by default");
    d.set_max_error(delta);
    for (double kappa : {0.01, 0.3, 1., 10., 60., 200.}) {
      const double l = d.ideal_size(kappa), l_rho = 2 * std::sin(big_rho / 2) / kappa;
      const double angle = 2 * std::asin((std::min)(1., l * kappa / 2));
      const double err = l * Field::xi(angle);
      check(l <= l_rho * (1 + 1e-15), "max_error: never above the rho size, kappa " + num(kappa));
      if (l < l_rho * (1 - 1e-12))
        check(rel_err(err, delta) <= 1e-12, "max_error: ideal edge error == delta, kappa " +
                                                num(kappa) + " got " + num(err));
      else
        check(err <= delta * (1 + 1e-12), "max_error: rho size within delta, kappa " + num(kappa));
    }
    check(std::abs(d.ideal_size(0.01) - std::sqrt(3 * delta * (2 - delta * 0.01) / 0.01)) <=
              1e-12,
          "max_error: closed form");
    check(throws_code([&] { d.set_max_error(-1); }, AFM::Error_code::INVALID_PARAMETER) &&
              throws_code([&] { d.set_max_error(std::numeric_limits<double>::infinity()); },
                          AFM::Error_code::INVALID_PARAMETER),
          "max_error: invalid values throw INVALID_PARAMETER");
  }

  // input validation
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  check(throws_code([&] { f.add_curvature_sample(Point(nan, 0, 0), 1); },
                    AFM::Error_code::INVALID_INPUT),
        "NaN point throws INVALID_INPUT");
  check(
      throws_code([&] { f.add_size_sample(Point(0, inf, 0), 1); }, AFM::Error_code::INVALID_INPUT),
      "infinite point throws INVALID_INPUT");
  check(throws_code([&] { f.add_curvature_sample(Point(0, 0, 0), -1); },
                    AFM::Error_code::INVALID_INPUT),
        "negative curvature throws INVALID_INPUT");
  check(throws_code([&] { f.add_curvature_sample(Point(0, 0, 0), nan); },
                    AFM::Error_code::INVALID_INPUT),
        "NaN curvature throws INVALID_INPUT");
  check(
      throws_code([&] { f.add_size_sample(Point(0, 0, 0), -0.1); }, AFM::Error_code::INVALID_INPUT),
      "negative size throws INVALID_INPUT");
  check(throws_code([&] { f(Point(nan, 0, 0)); }, AFM::Error_code::INVALID_INPUT),
        "evaluation at NaN throws INVALID_INPUT");
  check(throws_code(
            [&] {
              f.add_curve({Point(0, 0, 0), Point(1, nan, 0), Point(2, 0, 0)}, false);
            },
            AFM::Error_code::INVALID_INPUT),
        "add_curve with NaN throws INVALID_INPUT");
  check(throws_code(
            [&] {
              f.add_curve({Point(0, 0, 0), Point(1, 0, 0), Point(2, 0, 0)}, false, 0);
            },
            AFM::Error_code::INVALID_PARAMETER),
        "add_curve with fit_size 0 throws INVALID_PARAMETER");
  check(f.number_of_samples() == 3, "failed additions add nothing");
  // reserve() changes no value
  Field r(f.rho(), f.eta(), f.min_size(), f.max_size());
  r.reserve(100);
  for (const auto& s : f.samples())
    r.add_size_sample(s.first, s.second);
  check(r.number_of_samples() == 3 && r.trim() == f.trim() &&
            r.brute_force(Point(0.3, 0.2, 0.1)) == f.brute_force(Point(0.3, 0.2, 0.1)),
        "reserve() changes nothing");
}

// (4) curvature of polylines
void test_curves() {
  // a circle of radius R in a tilted plane, centre c
  const double R = 2.5;
  const double cx = 1, cy = -2, cz = 0.5;
  const double ux[3] = {1 / std::sqrt(2.), 1 / std::sqrt(2.), 0};
  const double uy[3] = {-1 / std::sqrt(6.), 1 / std::sqrt(6.), 2 / std::sqrt(6.)};
  auto circle = [&](double a) {
    return Point(cx + R * (std::cos(a) * ux[0] + std::sin(a) * uy[0]),
                 cy + R * (std::cos(a) * ux[1] + std::sin(a) * uy[1]),
                 cz + R * (std::cos(a) * ux[2] + std::sin(a) * uy[2]));
  };
  auto worst_rel = [](const std::vector<FT>& k, double expected, std::size_t from = 0,
                      std::size_t skip_end = 0) {
    double w = 0;
    for (std::size_t i = from; i + skip_end < k.size(); ++i)
      w = (std::max)(w, std::abs(k[i] - expected) / expected);
    return w;
  };
  {
    Field f(0.5, 1.3);
    const int N = 20000;
    std::vector<Point> poly;
    for (int i = 0; i < N; ++i)
      poly.push_back(circle(2 * PI * i / N));
    const std::vector<FT> k = f.add_curve(poly, true);
    check(k.size() == std::size_t(N) && f.number_of_samples() == std::size_t(N),
          "add_curve adds one sample per vertex");
    const double w = worst_rel(k, 1 / R);
    check(w <= 1e-6, "uniform circle (N=20000): curvature rel. error " + num(w));
    check(std::abs(f.samples()[7].second - f.ideal_size(k[7])) == 0,
          "add_curve sample sizes are ideal_size(kappa)");
  }
  {
    // coarse uniform circle: the fit error is about 1.54 (h/R)^2 for k = 3
    const int N = 200;
    std::vector<Point> poly;
    for (int i = 0; i < N; ++i)
      poly.push_back(circle(2 * PI * i / N));
    Field f(0.5, 1.3);
    const double w = worst_rel(f.add_curve(poly, true), 1 / R);
    const double theta = 2 * PI / N;
    check(w <= 2 * theta * theta, "uniform circle (N=200): curvature rel. error " + num(w));
  }
  {
    // non-uniform spacing: jitter of the angles by up to +-35% of the spacing
    std::mt19937_64 rng(99);
    std::uniform_real_distribution<double> U(-0.35, 0.35);
    const int N = 400;
    std::vector<Point> poly;
    for (int i = 0; i < N; ++i)
      poly.push_back(circle(2 * PI * (i + U(rng)) / N));
    Field f(0.5, 1.3);
    const double w = worst_rel(f.add_curve(poly, true), 1 / R);
    check(w <= 0.03, "non-uniform circle: curvature rel. error " + num(w));
    // geometric spacing (strongly graded), open arc over half the circle
    std::vector<Point> arc;
    double a = 0, step = 0.002;
    while (a < PI) {
      arc.push_back(circle(a));
      a += step;
      step *= 1.01;
    }
    Field g(0.5, 1.3);
    const double wa = worst_rel(g.add_curve(arc, false), 1 / R);
    check(wa <= 0.03, "graded open arc (" + std::to_string(arc.size()) +
                          " points): curvature rel. error " + num(wa));
  }
  {
    // helix (r cos t, r sin t, c t): curvature r / (r^2 + c^2); open curve, one-sided at ends
    const double r = 1, c = 0.5;
    std::vector<Point> poly;
    const int N = 12000;
    for (int i = 0; i < N; ++i) {
      const double t = 6 * PI * i / N;
      poly.emplace_back(r * std::cos(t), r * std::sin(t), c * t);
    }
    Field f(0.5, 1.3);
    const std::vector<FT> k = f.add_curve(poly, false);
    const double expected = r / (r * r + c * c);
    const double w_in = worst_rel(k, expected, 3, 3);
    const double w_all = worst_rel(k, expected);
    check(w_in <= 1e-5, "helix interior: curvature rel. error " + num(w_in));
    check(w_all <= 1e-3, "helix including ends: curvature rel. error " + num(w_all));
    // larger fit size on the same helix
    Field f5(0.5, 1.3);
    const double w5 = worst_rel(f5.add_curve(poly, false, 5), expected, 5, 5);
    check(w5 <= 1e-4, "helix, fit_size 5: curvature rel. error " + num(w5));
  }
  {
    // straight line with non-uniform spacing: curvature 0, sample size max_size
    std::mt19937_64 rng(5);
    std::uniform_real_distribution<double> U(0.1, 1);
    std::vector<Point> poly;
    double t = 0;
    for (int i = 0; i < 100; ++i) {
      poly.emplace_back(1 + 0.3 * t, 2 - 0.5 * t, 0.7 * t);
      t += U(rng);
    }
    Field f(0.5, 1.3, 0, 10);
    const std::vector<FT> k = f.add_curve(poly, false);
    double worst = 0;
    for (FT v : k)
      worst = (std::max)(worst, double(v));
    check(worst <= 1e-9, "straight line: curvature " + num(worst));
    // degenerate polylines: fewer than 3 vertices
    const std::vector<FT> k2 = f.add_curve({Point(0, 0, 0), Point(1, 0, 0)}, false);
    check(k2.size() == 2 && k2[0] == 0 && k2[1] == 0, "two-vertex polyline: curvature 0");
    check(f.add_curve({}, true).empty(), "empty polyline");
    // a closed triangle (3 vertices): the circumscribed circle of an equilateral triangle
    Field g(0.5, 1.3);
    const std::vector<FT> k3 = g.add_curve(
        {Point(1, 0, 0), Point(-0.5, std::sqrt(3.) / 2, 0), Point(-0.5, -std::sqrt(3.) / 2, 0)},
        true);
    check(k3.size() == 3 && k3[0] > 0, "closed triangle has positive curvature");
  }
}

// (5) parameter validation
void test_parameters() {
  auto bad = [](double rho, double eta, double mn, double mx) {
    return throws_code([&] { Field f(rho, eta, mn, mx); }, AFM::Error_code::INVALID_PARAMETER);
  };
  const double inf = std::numeric_limits<double>::infinity();
  const double nan = std::numeric_limits<double>::quiet_NaN();
  check(bad(0, 1.3, 0, inf), "rho = 0 throws");
  check(bad(-0.1, 1.3, 0, inf), "rho < 0 throws");
  check(bad(2 * PI / 3 + 1e-9, 1.3, 0, inf), "rho > 2pi/3 throws");
  check(bad(nan, 1.3, 0, inf), "rho = NaN throws");
  check(bad(0.5, 1, 0, inf), "eta = 1 throws");
  check(bad(0.5, 0.9, 0, inf), "eta < 1 throws");
  check(bad(0.5, 2, 0, inf), "eta = 2 throws");
  check(bad(0.5, 2.5, 0, inf), "eta > 2 throws");
  check(bad(0.5, 1.3, 2, 1), "min_size > max_size throws");
  check(bad(0.5, 1.3, -1, 1), "min_size < 0 throws");
  check(bad(0.5, 1.3, 0, nan), "max_size = NaN throws");
  check(!bad(2 * PI / 3, 1.999, 0, inf), "rho = 2pi/3, eta = 1.999 accepted");
  check(!bad(1e-6, 1.0001, 1, 1), "small rho and eta, min_size == max_size accepted");
  check(throws_code([] { Field::xi(0); }, AFM::Error_code::INVALID_PARAMETER), "xi(0) throws");
}

// (6) xi (eq. 4.13) against the closed form: distance between a sphere of radius r and an
// inscribed equilateral triangle of edge e = 2 r sin(rho/2) is r - sqrt(r^2 - e^2/3)
void test_xi() {
  const double expected[2] = {0.08422294761672443, 0.17438848824380868};
  const double rhos[2] = {0.5, 1.0};
  for (int i = 0; i < 2; ++i) {
    const double rho = rhos[i];
    const double r = 3.7, e = 2 * r * std::sin(rho / 2);
    const double geometric = (r - std::sqrt(r * r - e * e / 3)) / e;
    const double xi = Field::xi(rho);
    check(rel_err(xi, geometric) <= 1e-13,
          "xi(" + num(rho) + ") = " + num(xi) + " vs geometric " + num(geometric));
    check(rel_err(xi, expected[i]) <= 1e-14, "xi(" + num(rho) + ") vs tabulated value");
  }
  // at rho = 2pi/3, xi has an infinite derivative: a 1-ulp change of rho moves it by ~1e-8
  check(rel_err(Field::xi(2 * PI / 3), 1 / std::sqrt(3.)) <= 1e-7, "xi(2pi/3) = 1/sqrt(3)");
}

} // namespace

int main() {
  test_parameters();
  test_xi();
  test_sizes_and_inputs();
  test_curves();
  test_minimality();
  test_trimming_and_evaluation(0.4, 1.4, 0, std::numeric_limits<double>::infinity(), true);
  test_trimming_and_evaluation(0.8, 1.15, 0.02, 0.3, false);
  if (failures != 0) {
    std::printf("test_guidance_field: %d check(s) FAILED\n", failures);
    return 1;
  }
  std::printf("test_guidance_field: all checks passed\n");
  return 0;
}
