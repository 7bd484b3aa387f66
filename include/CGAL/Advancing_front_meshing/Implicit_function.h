// Copyright (c) 2026 The Advancing_front_meshing project.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s): The Advancing_front_meshing team

#ifndef CGAL_ADVANCING_FRONT_MESHING_IMPLICIT_FUNCTION_H
#define CGAL_ADVANCING_FRONT_MESHING_IMPLICIT_FUNCTION_H

#include <CGAL/Advancing_front_meshing/Meshing_error.h>

#include <CGAL/Bbox_3.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Interval_nt.h>

#include <Eigen/Core>
#include <unsupported/Eigen/AutoDiff>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <sstream>
#include <string>
#include <type_traits>
#include <utility>

namespace CGAL {
namespace Advancing_front_meshing {
namespace internal {

template <class Inner>
class Autodiff_number;

template <class T>
struct Autodiff_base {
  typedef T type;
};
template <class Inner>
struct Autodiff_base<Autodiff_number<Inner>> {
  typedef typename Autodiff_base<Inner>::type type;
};

// A number with its three partial derivatives, by forward-mode automatic differentiation: a thin
// wrapper around `Eigen::AutoDiffScalar<Eigen::Matrix<Inner, 3, 1>>`, which does the chain rule.
// `Inner` is `double`, `Interval_nt_advanced` or again an `Autodiff_number` (nesting gives the
// second and third derivatives).
//
// Why a wrapper: Eigen's nested AutoDiffScalar over a class-type scalar such as
// `Interval_nt` does not compile beyond two levels (Eigen writes `Scalar(0)` and `Scalar(1)`,
// which then needs two user-defined conversions), and a user functor could not even write
// `2 * x` or `x - 1.5` at the second level. The wrapper converts from `int` and `double` at
// every level and is its own `NumTraits<>::Real`.
template <class Inner>
class Autodiff_number {
public:
  typedef Eigen::Matrix<Inner, 3, 1> Derivatives;
  typedef Eigen::AutoDiffScalar<Derivatives> Eigen_scalar;
  typedef typename Autodiff_base<Inner>::type Base;

  Autodiff_number() : a_(Inner(0), Derivatives::Constant(Inner(0))) {}
  Autodiff_number(double c) : a_(Inner(c), Derivatives::Constant(Inner(0))) {}
  Autodiff_number(int c) : Autodiff_number(double(c)) {}
  template <class X, class = std::enable_if_t<std::is_same<X, Inner>::value &&
                                              !std::is_arithmetic<X>::value>>
  Autodiff_number(const X& v) : a_(v, Derivatives::Constant(Inner(0))) {}
  explicit Autodiff_number(const Eigen_scalar& a) : a_(a) {}
  template <class D>
  explicit Autodiff_number(const Eigen::AutoDiffScalar<D>& a) : a_(a) {}

  /// the variable number `k` (0, 1, 2) of value `v`, at every nesting level
  static Autodiff_number variable(const Base& v, int k) {
    Autodiff_number r(make_inner_variable(v, k, std::is_same<Inner, Base>()));
    r.a_.derivatives()(k) = Inner(1);
    return r;
  }

  const Inner& value() const { return a_.value(); }
  const Inner& derivative(int k) const { return a_.derivatives()(k); }
  // 0: the value, 1 + k: the derivative along k (as Taylor_jet::coefficient())
  const Inner& coefficient(int n) const { return n == 0 ? value() : derivative(n - 1); }
  const Eigen_scalar& eigen() const { return a_; }

  friend Autodiff_number operator+(const Autodiff_number& x, const Autodiff_number& y) {
    return Autodiff_number(x.a_ + y.a_);
  }
  friend Autodiff_number operator-(const Autodiff_number& x, const Autodiff_number& y) {
    return Autodiff_number(x.a_ - y.a_);
  }
  friend Autodiff_number operator*(const Autodiff_number& x, const Autodiff_number& y) {
    return Autodiff_number(x.a_ * y.a_);
  }
  friend Autodiff_number operator/(const Autodiff_number& x, const Autodiff_number& y) {
    return Autodiff_number(x.a_ / y.a_);
  }
  friend Autodiff_number operator-(const Autodiff_number& x) { return Autodiff_number(-x.a_); }
  friend Autodiff_number operator+(const Autodiff_number& x) { return x; }

  friend Autodiff_number operator+(const Autodiff_number& x, double c) {
    return Autodiff_number(x.a_ + Inner(c));
  }
  friend Autodiff_number operator+(double c, const Autodiff_number& x) {
    return Autodiff_number(x.a_ + Inner(c));
  }
  friend Autodiff_number operator-(const Autodiff_number& x, double c) {
    return Autodiff_number(x.a_ - Inner(c));
  }
  friend Autodiff_number operator-(double c, const Autodiff_number& x) {
    return Autodiff_number(Inner(c) - x.a_);
  }
  friend Autodiff_number operator*(const Autodiff_number& x, double c) {
    return Autodiff_number(x.a_ * Inner(c));
  }
  friend Autodiff_number operator*(double c, const Autodiff_number& x) {
    return Autodiff_number(x.a_ * Inner(c));
  }
  friend Autodiff_number operator/(const Autodiff_number& x, double c) {
    return Autodiff_number(x.a_ / Inner(c));
  }
  friend Autodiff_number operator/(double c, const Autodiff_number& x) {
    return Autodiff_number(Inner(c) / x.a_);
  }

  Autodiff_number& operator+=(const Autodiff_number& y) { return *this = *this + y; }
  Autodiff_number& operator-=(const Autodiff_number& y) { return *this = *this - y; }
  Autodiff_number& operator*=(const Autodiff_number& y) { return *this = *this * y; }
  Autodiff_number& operator/=(const Autodiff_number& y) { return *this = *this / y; }

  /// square root (found by argument-dependent lookup: write `using std::sqrt; sqrt(t)`)
  friend Autodiff_number sqrt(const Autodiff_number& x) {
    using std::sqrt;
    return Autodiff_number(sqrt(x.a_));
  }

  // Comparisons compare the values (of type `bool`, or `CGAL::Uncertain<bool>` over intervals,
  // whose conversion to `bool` throws when the answer is not known).
  friend auto operator<(const Autodiff_number& x, const Autodiff_number& y) {
    return x.value() < y.value();
  }
  friend auto operator>(const Autodiff_number& x, const Autodiff_number& y) {
    return x.value() > y.value();
  }
  friend auto operator<=(const Autodiff_number& x, const Autodiff_number& y) {
    return x.value() <= y.value();
  }
  friend auto operator>=(const Autodiff_number& x, const Autodiff_number& y) {
    return x.value() >= y.value();
  }
  friend auto operator==(const Autodiff_number& x, const Autodiff_number& y) {
    return x.value() == y.value();
  }
  friend auto operator!=(const Autodiff_number& x, const Autodiff_number& y) {
    return x.value() != y.value();
  }

private:
  static Inner make_inner_variable(const Base& v, int, std::true_type) { return Inner(v); }
  static Inner make_inner_variable(const Base& v, int k, std::false_type) {
    return Inner::variable(v, k);
  }
  Eigen_scalar a_;
};

} // namespace internal
} // namespace Advancing_front_meshing
} // namespace CGAL

namespace Eigen {
// The automatic-differentiation number is its own real type (see Autodiff_number).
template <class Inner>
struct NumTraits<CGAL::Advancing_front_meshing::internal::Autodiff_number<Inner>>
    : NumTraits<double> {
  typedef CGAL::Advancing_front_meshing::internal::Autodiff_number<Inner> Real;
  typedef Real NonInteger;
  typedef Real Nested;
  typedef double Literal;
  enum {
    IsComplex = 0,
    IsInteger = 0,
    IsSigned = 1,
    RequireInitialization = 1,
    ReadCost = 1,
    AddCost = 4 * NumTraits<Inner>::AddCost,
    MulCost = 4 * NumTraits<Inner>::MulCost
  };
  static Real epsilon() { return Real(0.0); }
  static Real dummy_precision() { return Real(0.0); }
  static Real highest() { return Real(std::numeric_limits<double>::max()); }
  static Real lowest() { return Real(-std::numeric_limits<double>::max()); }
};
} // namespace Eigen

namespace CGAL {
namespace Advancing_front_meshing {
namespace internal {

// ----------------------------------------------------------------------------------------------
// Detection of the optional members `gradient(x, y, z)` and `hessian(x, y, z)` of a functor.
// ----------------------------------------------------------------------------------------------
template <class F, class T, class = void>
struct Has_gradient : std::false_type {};
template <class F, class T>
struct Has_gradient<
    F, T,
    std::void_t<decltype(T(std::declval<const F&>().gradient(
        std::declval<const T&>(), std::declval<const T&>(), std::declval<const T&>())[2]))>>
    : std::true_type {};
template <class F, class T, class = void>
struct Has_hessian : std::false_type {};
template <class F, class T>
struct Has_hessian<
    F, T,
    std::void_t<decltype(T(std::declval<const F&>().hessian(
        std::declval<const T&>(), std::declval<const T&>(), std::declval<const T&>())[5]))>>
    : std::true_type {};

// Interval helpers (the caller has set the rounding mode upward)
typedef CGAL::Interval_nt_advanced Certified_interval;

inline bool is_valid_interval(const Certified_interval& x) {
  return !(std::isnan(x.inf()) || std::isnan(x.sup()));
}
// the intersection of two enclosures of the same set (never empty in exact arithmetic; if it
// were by a rounding accident, the first one is kept)
inline Certified_interval intersect(const Certified_interval& a, const Certified_interval& b) {
  if (!is_valid_interval(b))
    return a;
  if (!is_valid_interval(a))
    return b;
  const double lo = (std::max)(a.inf(), b.inf()), hi = (std::min)(a.sup(), b.sup());
  if (!(lo <= hi))
    return a;
  return Certified_interval(lo, hi);
}
inline Certified_interval sanitize(const Certified_interval& a) {
  return is_valid_interval(a) ? a : Certified_interval::largest();
}

// index of the Hessian entry (i, j) in the (xx, xy, xz, yy, yz, zz) order
inline int hessian_index(int i, int j) {
  static const int idx[3][3] = {{0, 1, 2}, {1, 3, 4}, {2, 4, 5}};
  return idx[i][j];
}

// ----------------------------------------------------------------------------------------------
// Truncated Taylor arithmetic (forward-mode automatic differentiation of order N in x, y, z at
// once): a Taylor_jet holds the Taylor coefficients f_abc = d^(a+b+c) f / (dx^a dy^b dz^c) /
// (a! b! c!) for a + b + c <= N, by degree, then (a, b, c) in decreasing lexicographic order
// (for N = 3: 1; x, y, z; xx, xy, xz, yy, yz, zz; xxx, xxy, xxz, xyy, xyz, xzz, yyy, yyz, yzz,
// zzz). The product is the truncated Cauchy product; 1/b and sqrt(b) are the truncated series
// about the value of b. Over intervals every coefficient is computed by interval operations, so
// each one encloses the range of its derivative (divided by a! b! c!) over the box the variables
// range over, like nested first-order differentiation, which computes the same sums but keeps
// every mixed derivative once per ordering of its indices: here the order-3 product takes 84
// products of coefficients instead of 343 for three nested levels of 3 derivatives (5 times
// faster on the built-in functions, see the documentation of Implicit_function).
//
// Structural zeros. Each jet carries a bit mask of the coefficients that may be nonzero (a
// constant has only its value, a variable its value and one first-order coefficient, x * x no
// mixed or third-order terms, ...). A product only forms the terms whose two factors are both
// present: the skipped terms are products with an exact zero, whose sum leaves the other terms
// unchanged, so the coefficients are those of the full product (up to the sign of zeros), at a
// fraction of the cost (for the genus-2 function the order-3 interval evaluation forms 68 instead
// of 420 products).
// ----------------------------------------------------------------------------------------------
template <int N>
struct Taylor_jet_layout {
  static constexpr int size = (N + 1) * (N + 2) * (N + 3) / 6;
  static constexpr int terms = N == 1 ? 7 : N == 2 ? 28 : 84; // pairs with degree sum <= N
  std::array<std::array<int, 3>, size> exponent{};
  std::array<std::array<unsigned char, 3>, terms> product{}; // (i, j, k): c_k += a_i b_j
  std::array<std::array<std::array<signed char, N + 1>, N + 1>, N + 1> table{}; // index(a, b, c)
  std::array<std::array<signed char, size>, size> target{}; // k with c_k += a_i b_j, or -1
  std::array<std::uint32_t, size> partners{}; // bit j: degree(i) + degree(j) <= N

  constexpr Taylor_jet_layout() {
    int n = 0;
    for (int d = 0; d <= N; ++d)
      for (int a = d; a >= 0; --a)
        for (int b = d - a; b >= 0; --b) {
          exponent[n][0] = a;
          exponent[n][1] = b;
          exponent[n][2] = d - a - b;
          ++n;
        }
    int t = 0;
    for (int i = 0; i < size; ++i) {
      for (int j = 0; j < size; ++j) {
        const int e0 = exponent[i][0] + exponent[j][0], e1 = exponent[i][1] + exponent[j][1],
                  e2 = exponent[i][2] + exponent[j][2];
        if (e0 + e1 + e2 > N)
          continue;
        product[t][0] = static_cast<unsigned char>(i);
        product[t][1] = static_cast<unsigned char>(j);
        product[t][2] = static_cast<unsigned char>(index(e0, e1, e2));
        ++t;
      }
    }
    for (int a = 0; a <= N; ++a)
      for (int b = 0; b <= N; ++b)
        for (int c = 0; c <= N; ++c)
          table[a][b][c] = static_cast<signed char>(index(a, b, c));
    for (int i = 0; i < size; ++i) {
      partners[i] = 0;
      for (int j = 0; j < size; ++j) {
        target[i][j] = -1;
        const int e0 = exponent[i][0] + exponent[j][0], e1 = exponent[i][1] + exponent[j][1],
                  e2 = exponent[i][2] + exponent[j][2];
        if (e0 + e1 + e2 <= N) {
          target[i][j] = static_cast<signed char>(index(e0, e1, e2));
          partners[i] |= std::uint32_t(1) << j;
        }
      }
    }
  }
  constexpr int index(int a, int b, int c) const {
    for (int n = 0; n < size; ++n)
      if (exponent[n][0] == a && exponent[n][1] == b && exponent[n][2] == c)
        return n;
    return -1;
  }
};

template <class T, int N>
class Taylor_jet {
  static_assert(N >= 1 && N <= 3, "Taylor_jet: order 1 to 3");

public:
  static constexpr Taylor_jet_layout<N> layout{};
  static constexpr int size = Taylor_jet_layout<N>::size;

  Taylor_jet() : c_() {
    for (T& x : c_)
      x = T(0);
  }
  Taylor_jet(double v) : Taylor_jet() {
    c_[0] = T(v);
    mask_ = 1;
  }
  Taylor_jet(int v) : Taylor_jet(double(v)) {}
  template <class X,
            class = std::enable_if_t<std::is_same<X, T>::value && !std::is_arithmetic<X>::value>>
  Taylor_jet(const X& v) : Taylor_jet() {
    c_[0] = v;
    mask_ = 1;
  }

  // the variable number k (0: x, 1: y, 2: z) of value v
  static Taylor_jet variable(const T& v, int k) {
    Taylor_jet r;
    r.c_[0] = v;
    r.c_[1 + k] = T(1);
    r.mask_ = 1u | (1u << (1 + k));
    return r;
  }

  const T& value() const { return c_[0]; }
  const T& coefficient(int n) const { return c_[n]; }
  // the partial derivative d^(a+b+c) / dx^a dy^b dz^c (a + b + c <= N)
  T derivative(int a, int b, int c) const {
    static const double factorial[4] = {1, 1, 2, 6};
    const double m = factorial[a] * factorial[b] * factorial[c];
    const T& x = c_[layout.table[a][b][c]];
    return m == 1 ? x : x * m;
  }

  friend Taylor_jet operator+(const Taylor_jet& x, const Taylor_jet& y) {
    Taylor_jet r(x);
    r += y;
    return r;
  }
  friend Taylor_jet operator-(const Taylor_jet& x, const Taylor_jet& y) {
    Taylor_jet r(x);
    r -= y;
    return r;
  }
  // the truncated Cauchy product, term by term in the order of layout.product (so every
  // coefficient is summed in the same order); over intervals the terms with a structurally zero
  // factor are skipped
  friend Taylor_jet operator*(const Taylor_jet& x, const Taylor_jet& y) {
    Taylor_jet r;
    if constexpr (std::is_arithmetic<T>::value) {
      // doubles: all the terms, unrolled (cheaper than skipping)
      dense_product(x, y, r, std::make_index_sequence<Taylor_jet_layout<N>::terms>());
      r.mask_ = (std::uint32_t(1) << size) - 1; // (a superset of the nonzero coefficients)
      return r;
    }
    std::uint32_t rm = 0;
    for (std::uint32_t mx = x.mask_; mx != 0; mx &= mx - 1) {
      const int i = lowest_bit(mx);
      const T& xi = x.c_[i];
      for (std::uint32_t my = y.mask_ & layout.partners[i]; my != 0; my &= my - 1) {
        const int j = lowest_bit(my);
        const int k = layout.target[i][j];
        r.c_[k] += xi * y.c_[j];
        rm |= std::uint32_t(1) << k;
      }
    }
    r.mask_ = rm;
    return r;
  }
  friend Taylor_jet operator/(const Taylor_jet& x, const Taylor_jet& y) { return x * inverse(y); }
  friend Taylor_jet operator-(const Taylor_jet& x) {
    Taylor_jet r;
    for (int n = 0; n < size; ++n)
      r.c_[n] = -x.c_[n];
    r.mask_ = x.mask_;
    return r;
  }
  friend Taylor_jet operator+(const Taylor_jet& x) { return x; }

  friend Taylor_jet operator+(const Taylor_jet& x, double c) {
    Taylor_jet r(x);
    r.c_[0] += c;
    r.mask_ |= 1u;
    return r;
  }
  friend Taylor_jet operator+(double c, const Taylor_jet& x) { return x + c; }
  friend Taylor_jet operator-(const Taylor_jet& x, double c) {
    Taylor_jet r(x);
    r.c_[0] -= c;
    r.mask_ |= 1u;
    return r;
  }
  friend Taylor_jet operator-(double c, const Taylor_jet& x) {
    Taylor_jet r = -x;
    r.c_[0] += c;
    r.mask_ |= 1u;
    return r;
  }
  friend Taylor_jet operator*(const Taylor_jet& x, double c) {
    Taylor_jet r;
    for (std::uint32_t m = x.mask_; m != 0; m &= m - 1)
      r.c_[lowest_bit(m)] = x.c_[lowest_bit(m)] * c;
    r.mask_ = x.mask_;
    return r;
  }
  friend Taylor_jet operator*(double c, const Taylor_jet& x) { return x * c; }
  friend Taylor_jet operator/(const Taylor_jet& x, double c) {
    Taylor_jet r;
    for (std::uint32_t m = x.mask_; m != 0; m &= m - 1)
      r.c_[lowest_bit(m)] = x.c_[lowest_bit(m)] / c;
    r.mask_ = x.mask_;
    return r;
  }
  friend Taylor_jet operator/(double c, const Taylor_jet& x) { return inverse(x) * c; }

  Taylor_jet& operator+=(const Taylor_jet& y) {
    for (int n = 0; n < size; ++n)
      c_[n] += y.c_[n];
    mask_ |= y.mask_;
    return *this;
  }
  Taylor_jet& operator-=(const Taylor_jet& y) {
    for (int n = 0; n < size; ++n)
      c_[n] -= y.c_[n];
    mask_ |= y.mask_;
    return *this;
  }
  Taylor_jet& operator*=(const Taylor_jet& y) { return *this = *this * y; }
  Taylor_jet& operator/=(const Taylor_jet& y) { return *this = *this / y; }

  // sqrt(b) = sqrt(b0) (1 + w/2 - w^2/8 + w^3/16 - ...), w = (b - b0) / b0
  friend Taylor_jet sqrt(const Taylor_jet& x) {
    using std::sqrt;
    const T s0 = sqrt(x.c_[0]);
    static const double series[4] = {1, 0.5, -0.125, 0.0625};
    return composed(x, series).scaled(s0);
  }

  // Comparisons compare the values (`bool`, or `CGAL::Uncertain<bool>` over intervals).
  friend auto operator<(const Taylor_jet& x, const Taylor_jet& y) { return x.value() < y.value(); }
  friend auto operator>(const Taylor_jet& x, const Taylor_jet& y) { return x.value() > y.value(); }
  friend auto operator<=(const Taylor_jet& x, const Taylor_jet& y) {
    return x.value() <= y.value();
  }
  friend auto operator>=(const Taylor_jet& x, const Taylor_jet& y) {
    return x.value() >= y.value();
  }
  friend auto operator==(const Taylor_jet& x, const Taylor_jet& y) {
    return x.value() == y.value();
  }
  friend auto operator!=(const Taylor_jet& x, const Taylor_jet& y) {
    return x.value() != y.value();
  }

private:
  template <std::size_t... t>
  static void dense_product(const Taylor_jet& x, const Taylor_jet& y, Taylor_jet& r,
                            std::index_sequence<t...>) {
    ((r.c_[layout.product[t][2]] += x.c_[layout.product[t][0]] * y.c_[layout.product[t][1]]), ...);
  }
  static int lowest_bit(std::uint32_t m) {
#if defined(__GNUC__) || defined(__clang__)
    return __builtin_ctz(m);
#else
    int i = 0;
    while (!((m >> i) & 1u))
      ++i;
    return i;
#endif
  }
  Taylor_jet scaled(const T& c) const {
    Taylor_jet r;
    for (std::uint32_t m = mask_; m != 0; m &= m - 1)
      r.c_[lowest_bit(m)] = c_[lowest_bit(m)] * c;
    r.mask_ = mask_;
    return r;
  }
  // sum_k series[k] w^k (k <= N) with w = (x - x0) / x0, by Horner's rule
  static Taylor_jet composed(const Taylor_jet& x, const double* series) {
    const T inv0 = T(1) / x.c_[0];
    Taylor_jet w;
    w.mask_ = x.mask_ & ~1u;
    for (std::uint32_t m = w.mask_; m != 0; m &= m - 1)
      w.c_[lowest_bit(m)] = x.c_[lowest_bit(m)] * inv0;
    Taylor_jet r(series[N]);
    for (int k = N - 1; k >= 0; --k)
      r = r * w + series[k];
    return r;
  }
  // 1/b = (1/b0) (1 - w + w^2 - w^3 + ...)
  static Taylor_jet inverse(const Taylor_jet& x) {
    static const double series[4] = {1, -1, 1, -1};
    return composed(x, series).scaled(T(1) / x.c_[0]);
  }

  std::array<T, size> c_;
  std::uint32_t mask_ = 0; // bit n clear: c_[n] is exactly zero
};

} // namespace internal

/*!
\ingroup PkgAdvancingFrontMeshingRef
\brief A model of `IsosurfaceField` over a user functor \f$ f(x, y, z) \f$: its value, gradient and
Hessian by automatic differentiation (or by the functor's own derivatives) and certified
interval enclosures of all three over boxes.

<b>Requirements on the functor</b> (a copyable class; `f` below):
- a call operator generic over the number type,
  \code
  template <class T> T operator()(const T& x, const T& y, const T& z) const;
  \endcode
  that is called with `T` = `double`, `CGAL::Interval_nt_advanced` and internal automatic-
  differentiation types (first order: `Eigen::AutoDiffScalar`; second and third order:
  truncated Taylor arithmetic in x, y, z, over `double` or intervals). Its body may use
  `+`, `-`, `*`, `/` between `T` values and with `int` or `double` constants, unary minus,
  compound assignments, and `sqrt` through argument-dependent lookup
  (`using std::sqrt; sqrt(t)`). Other functions (`exp`, `sin`, `pow`, ...) are not available for
  intervals: write powers as products.
- no branch on a value of type `T`: over intervals a comparison returns `CGAL::Uncertain<bool>`,
  whose conversion to `bool` throws `CGAL::Uncertain_conversion_exception` when undecided.
- \f$ f \f$ is \f$ C^3 \f$ in the domain box (\f$ C^2 \f$ suffices for meshing; the third
  derivatives only tighten the Hessian enclosures) and its gradient does not vanish on the level
  set that is meshed.
- optionally `gradient(x, y, z)` returning three values and `hessian(x, y, z)` returning six
  (xx, xy, xz, yy, yz, zz), each indexable with `[]` and convertible to `T`. They are used
  (detected at compile time) for every `T` they accept; if `hessian` accepts the first-level
  differentiation type, the third derivatives come from differentiating it once.

<b>Derivatives.</b> `evaluate()` differentiates the functor twice by truncated Taylor
arithmetic (forward-mode automatic differentiation of all the second-order Taylor coefficients at
once; exact up to rounding: no finite differences). Two or three nested levels of
`Eigen::AutoDiffScalar` compute the same derivatives, but every mixed derivative once per
order of its indices: on the built-in functions the third-order interval evaluation is 5 times
faster this way (3.5 instead of 18 microseconds for the genus-2 function; over intervals the
enclosures are those of the same sums, up to rounding).

<b>Enclosures.</b> `bound()` evaluates the functor over the box with intervals, differentiated
three times, which gives natural enclosures of \f$ f \f$, \f$ \nabla f \f$, \f$ H \f$ and of the
third derivatives \f$ T \f$ over the box; it evaluates \f$ f \f$, \f$ \nabla f \f$ and \f$ H \f$
with intervals at the centre \f$ c \f$ of the box too (so that this is certified as well). Each
enclosure is intersected with its centred (mean-value) form, which is valid as well (Section
4.6.2.2 of the reference):
\f$ H \subset H(c) + T(B)\,(B - c) \f$, then
\f$ \nabla f \subset \nabla f(c) + H(B)\,(B - c) \f$, then
\f$ f \subset f(c) + \nabla f(B) \cdot (B - c) \f$; finally monotonicity is used: where a
derivative enclosure does not contain 0, the extreme values lie on a face, an edge or a corner
of the box, which is evaluated instead (Section 4.6.2.2). `bound_value()` does the same with
the first derivatives only.

The object is immutable; all const member functions may be called concurrently (if the functor's
are).

\tparam Functor the functor, as described above
\tparam GeomTraits a model of `Kernel` with `FT` convertible to `double`

\cgalModels `IsosurfaceField`
*/
template <class Functor, class GeomTraits = CGAL::Epick>
class Implicit_function {
public:
  /// \name Types
  /// @{
  /// the geometric traits
  typedef GeomTraits Geom_traits;
  /// the interval type of the enclosures
  typedef CGAL::Interval_nt_advanced Interval;
  /// the functor type
  typedef Functor Function;
  /// @}

private:
  typedef internal::Taylor_jet<double, 1> D1;
  typedef internal::Taylor_jet<double, 2> D2;
  typedef internal::Autodiff_number<Interval> I1;
  // first order over intervals: the same sums as I1 for +, -, * (so the same enclosures for the
  // built-in functions), without Eigen's temporaries (about twice as fast)
  typedef internal::Taylor_jet<Interval, 1> J1;
  typedef internal::Taylor_jet<Interval, 2> I2;
  typedef internal::Taylor_jet<Interval, 3> I3;

public:
  /// \name Creation
  /// @{
  /*!
  the field `f` on the box `domain`, split into `root_cells` equal boxes along x, y and z
  (the root cells of the certified octree and of the boundary extraction).
  \throws Meshing_error with `Error_code::INVALID_PARAMETER` if `domain` is not a box of
          positive finite size along every axis or if a root-cell count is 0.
  */
  Implicit_function(const Functor& f, const CGAL::Bbox_3& domain,
                    const std::array<std::size_t, 3>& root_cells = {{8, 8, 8}})
      : f_(f), domain_(domain), cells_(root_cells) {
    for (int d = 0; d < 3; ++d) {
      if (!(std::isfinite(domain.min(d)) && std::isfinite(domain.max(d)) &&
            domain.min(d) < domain.max(d))) {
        std::ostringstream s;
        s << "Implicit_function: the domain must have a positive finite extent along every axis, "
             "got ["
          << domain.xmin() << ", " << domain.xmax() << "] x [" << domain.ymin() << ", "
          << domain.ymax() << "] x [" << domain.zmin() << ", " << domain.zmax() << "]";
        throw Meshing_error(Error_code::INVALID_PARAMETER, s.str());
      }
      if (root_cells[d] < 1)
        throw Meshing_error(Error_code::INVALID_PARAMETER,
                            "Implicit_function: the number of root cells must be at least 1 "
                            "along every axis");
    }
  }
  /// @}

  /// \name Domain
  /// @{
  /// the box on which the function is meshed
  CGAL::Bbox_3 domain() const { return domain_; }
  /// the number of root cells along x, y and z
  std::array<std::size_t, 3> root_cells() const { return cells_; }
  /// the functor
  const Functor& function() const { return f_; }
  /// @}

  /// \name Point evaluation (round-to-nearest mode)
  /// @{
  /// \f$ f(p) \f$
  double value(const std::array<double, 3>& p) const { return f_(p[0], p[1], p[2]); }

  /// \f$ f(p) \f$, \f$ \nabla f(p) \f$ and the Hessian (xx, xy, xz, yy, yz, zz) at `p`
  void evaluate(const std::array<double, 3>& p, double& value, std::array<double, 3>& gradient,
                std::array<double, 6>& hessian) const {
    constexpr bool user_g = internal::Has_gradient<Functor, double>::value;
    constexpr bool user_h = internal::Has_hessian<Functor, double>::value;
    if constexpr (user_g && user_h) {
      value = f_(p[0], p[1], p[2]);
      const auto g = f_.gradient(p[0], p[1], p[2]);
      const auto h = f_.hessian(p[0], p[1], p[2]);
      for (int i = 0; i < 3; ++i)
        gradient[i] = double(g[i]);
      for (int i = 0; i < 6; ++i)
        hessian[i] = double(h[i]);
    } else {
      const D2 r = f_(D2::variable(p[0], 0), D2::variable(p[1], 1), D2::variable(p[2], 2));
      value = r.value();
      for (int i = 0; i < 3; ++i)
        gradient[i] = r.coefficient(1 + i);
      // coefficients 4..9: xx, xy, xz, yy, yz, zz, the Hessian order; diagonal ones are halved
      for (int i = 0; i < 6; ++i)
        hessian[i] = (i == 0 || i == 3 || i == 5 ? 2 : 1) * r.coefficient(4 + i);
      if constexpr (user_g) {
        const auto g = f_.gradient(p[0], p[1], p[2]);
        for (int i = 0; i < 3; ++i)
          gradient[i] = double(g[i]);
      }
      if constexpr (user_h) {
        const auto h = f_.hessian(p[0], p[1], p[2]);
        for (int i = 0; i < 6; ++i)
          hessian[i] = double(h[i]);
      }
    }
  }

  /// \f$ f(p) \f$ and \f$ \nabla f(p) \f$ only: the values `evaluate()` gives, differentiated
  /// once instead of twice (about half the cost)
  void evaluate(const std::array<double, 3>& p, double& value,
                std::array<double, 3>& gradient) const {
    if constexpr (internal::Has_gradient<Functor, double>::value) {
      value = f_(p[0], p[1], p[2]);
      const auto g = f_.gradient(p[0], p[1], p[2]);
      for (int i = 0; i < 3; ++i)
        gradient[i] = double(g[i]);
    } else {
      const D1 r = f_(D1::variable(p[0], 0), D1::variable(p[1], 1), D1::variable(p[2], 2));
      value = r.value();
      for (int i = 0; i < 3; ++i)
        gradient[i] = r.coefficient(1 + i);
    }
  }
  /// @}

  /// \name Certified enclosures (round-upward mode)
  /// @{
  /// an enclosure of \f$ f \f$ over `box`: the natural interval evaluation intersected with the
  /// centred form of first order, tightened by monotonicity along the axes where the gradient
  /// enclosure has a sign.
  Interval bound_value(const CGAL::Bbox_3& box, const std::array<std::size_t, 3>& /*cell*/) const {
    Box X;
    std::array<double, 3> c;
    make_box(box, X, c);
    const J1 r = f_(J1::variable(X[0], 0), J1::variable(X[1], 1), J1::variable(X[2], 2));
    std::array<Interval, 3> G;
    for (int i = 0; i < 3; ++i)
      G[i] = internal::sanitize(r.coefficient(1 + i));
    if constexpr (internal::Has_gradient<Functor, Interval>::value) {
      const auto g = f_.gradient(X[0], X[1], X[2]);
      for (int i = 0; i < 3; ++i)
        G[i] = internal::intersect(G[i], Interval(g[i]));
    }
    Interval F = internal::sanitize(r.value());
    F = internal::intersect(F, centred_value(c, X, G));
    return monotone_value(X, G, F);
  }

  /// enclosures of \f$ f \f$, of \f$ \nabla f \f$ and of the Hessian (xx, xy, xz, yy, yz, zz)
  /// over `box` (see the class description).
  void bound(const CGAL::Bbox_3& box, const std::array<std::size_t, 3>& /*cell*/, Interval& F,
             std::array<Interval, 3>& G, std::array<Interval, 6>& H) const {
    Box X;
    std::array<double, 3> c;
    make_box(box, X, c);
    std::array<Interval, 3> D;
    for (int i = 0; i < 3; ++i)
      D[i] = X[i] - c[i];

    // natural enclosures over the box, with the third derivatives
    Interval Fn;
    std::array<Interval, 3> Gn;
    std::array<Interval, 6> Hn;
    std::array<std::array<Interval, 3>, 6> T; // T[hessian_index(i, j)][k] = d3f / dxi dxj dxk
    natural_third_order(X, Fn, Gn, Hn, T);

    // at the centre (interval evaluation: certified)
    Interval Fc;
    std::array<Interval, 3> Gc;
    std::array<Interval, 6> Hc;
    Box C;
    for (int i = 0; i < 3; ++i)
      C[i] = Interval(c[i]);
    second_order(C, Fc, Gc, Hc);

    // Hessian: natural and centred forms
    for (int i = 0; i < 3; ++i)
      for (int j = i; j < 3; ++j) {
        const int ij = internal::hessian_index(i, j);
        Interval m = Hc[ij];
        for (int k = 0; k < 3; ++k)
          m += T[ij][k] * D[k];
        H[ij] = internal::intersect(Hn[ij], internal::sanitize(m));
      }
    // gradient: natural and centred forms, then monotonicity (the rows of H)
    for (int i = 0; i < 3; ++i) {
      Interval m = Gc[i];
      for (int j = 0; j < 3; ++j)
        m += H[internal::hessian_index(i, j)] * D[j];
      G[i] = internal::intersect(Gn[i], internal::sanitize(m));
    }
    monotone_gradient(X, H, G);
    // value
    F = internal::intersect(Fn, internal::sanitize(Fc + G[0] * D[0] + G[1] * D[1] + G[2] * D[2]));
    F = monotone_value(X, G, F);
  }
  /// @}

private:
  typedef std::array<Interval, 3> Box;

  // the box as intervals and a centre inside it
  static void make_box(const CGAL::Bbox_3& box, Box& X, std::array<double, 3>& c) {
    for (int i = 0; i < 3; ++i) {
      const double lo = box.min(i), hi = box.max(i);
      X[i] = Interval(lo, hi);
      c[i] = (std::min)(hi, (std::max)(lo, lo + 0.5 * (hi - lo)));
    }
  }

  Interval centred_value(const std::array<double, 3>& c, const Box& X,
                         const std::array<Interval, 3>& G) const {
    Interval m = internal::sanitize(f_(Interval(c[0]), Interval(c[1]), Interval(c[2])));
    for (int i = 0; i < 3; ++i)
      m += G[i] * (X[i] - c[i]);
    return internal::sanitize(m);
  }

  // enclosure of f over the box X restricted by `G` (valid on X): plain interval evaluation and
  // centred form
  Interval value_on(const Box& X, const std::array<Interval, 3>& G) const {
    const Interval n = internal::sanitize(f_(X[0], X[1], X[2]));
    std::array<double, 3> c;
    for (int i = 0; i < 3; ++i)
      c[i] = (std::min)(X[i].sup(),
                        (std::max)(X[i].inf(), X[i].inf() + 0.5 * (X[i].sup() - X[i].inf())));
    return internal::intersect(n, centred_value(c, X, G));
  }

  // Where the derivative `D` along an axis has a sign, the minimum (maximum) over X lies on the
  // face x = lo or x = hi: restrict X to the faces where the minimum and the maximum lie.
  static bool monotone_faces(const Box& X, const std::array<Interval, 3>& D, Box& lo, Box& hi) {
    bool any = false;
    lo = X;
    hi = X;
    for (int k = 0; k < 3; ++k) {
      if (X[k].inf() == X[k].sup())
        continue;
      if (D[k].inf() > 0) {
        lo[k] = Interval(X[k].inf());
        hi[k] = Interval(X[k].sup());
        any = true;
      } else if (D[k].sup() < 0) {
        lo[k] = Interval(X[k].sup());
        hi[k] = Interval(X[k].inf());
        any = true;
      }
    }
    return any;
  }

  Interval monotone_value(const Box& X, const std::array<Interval, 3>& G, const Interval& F) const {
    Box lo, hi;
    if (!monotone_faces(X, G, lo, hi))
      return F;
    const Interval a = value_on(lo, G), b = value_on(hi, G);
    const double l = (std::max)(F.inf(), a.inf()), u = (std::min)(F.sup(), b.sup());
    if (!(l <= u))
      return F;
    return Interval(l, u);
  }

  // The natural interval gradients over the boxes evaluated during one monotone_gradient():
  // the faces, edges and corners it restricts to repeat (the corners of the different gradient
  // components and the centres of point boxes coincide), and the same evaluation gives the
  // same enclosure, so each box is evaluated once.
  struct Gradient_memo {
    int size = 0;
    std::array<Box, 12> box;
    std::array<std::array<Interval, 3>, 12> gradient;
  };
  static bool same_box(const Box& a, const Box& b) {
    for (int k = 0; k < 3; ++k)
      if (!(a[k].inf() == b[k].inf() && a[k].sup() == b[k].sup()))
        return false;
    return true;
  }
  const std::array<Interval, 3>& natural_gradient(const Box& X, Gradient_memo& memo) const {
    for (int e = 0; e < memo.size; ++e)
      if (same_box(memo.box[e], X))
        return memo.gradient[e];
    const J1 r = f_(J1::variable(X[0], 0), J1::variable(X[1], 1), J1::variable(X[2], 2));
    const int e = memo.size < int(memo.box.size()) ? memo.size++ : int(memo.box.size()) - 1;
    memo.box[e] = X;
    for (int k = 0; k < 3; ++k)
      memo.gradient[e][k] = r.coefficient(1 + k);
    return memo.gradient[e];
  }

  // enclosure of the gradient component i over the box X, whose Hessian row is in H
  Interval gradient_on(const Box& X, int i, const std::array<Interval, 6>& H,
                       Gradient_memo& memo) const {
    Interval n = internal::sanitize(natural_gradient(X, memo)[i]);
    std::array<double, 3> c;
    Box C;
    for (int k = 0; k < 3; ++k) {
      c[k] = (std::min)(X[k].sup(),
                        (std::max)(X[k].inf(), X[k].inf() + 0.5 * (X[k].sup() - X[k].inf())));
      C[k] = Interval(c[k]);
    }
    Interval m = natural_gradient(C, memo)[i];
    for (int k = 0; k < 3; ++k)
      m += H[internal::hessian_index(i, k)] * (X[k] - c[k]);
    return internal::intersect(n, internal::sanitize(m));
  }

  void monotone_gradient(const Box& X, const std::array<Interval, 6>& H,
                         std::array<Interval, 3>& G) const {
    Gradient_memo memo;
    for (int i = 0; i < 3; ++i) {
      const std::array<Interval, 3> row = {{H[internal::hessian_index(i, 0)],
                                            H[internal::hessian_index(i, 1)],
                                            H[internal::hessian_index(i, 2)]}};
      Box lo, hi;
      if (!monotone_faces(X, row, lo, hi))
        continue;
      const Interval a = gradient_on(lo, i, H, memo), b = gradient_on(hi, i, H, memo);
      const double l = (std::max)(G[i].inf(), a.inf()), u = (std::min)(G[i].sup(), b.sup());
      if (l <= u)
        G[i] = Interval(l, u);
    }
  }

  // f, gradient, Hessian and third derivatives over X, by interval evaluation
  void natural_third_order(const Box& X, Interval& F, std::array<Interval, 3>& G,
                           std::array<Interval, 6>& H,
                           std::array<std::array<Interval, 3>, 6>& T) const {
    if constexpr (internal::Has_hessian<Functor, I1>::value) {
      // the user's Hessian, differentiated once
      const auto h =
          f_.hessian(I1::variable(X[0], 0), I1::variable(X[1], 1), I1::variable(X[2], 2));
      for (int ij = 0; ij < 6; ++ij) {
        const I1 hij(h[ij]);
        H[ij] = internal::sanitize(hij.value());
        for (int k = 0; k < 3; ++k)
          T[ij][k] = internal::sanitize(hij.derivative(k));
      }
      const I1 r = f_(I1::variable(X[0], 0), I1::variable(X[1], 1), I1::variable(X[2], 2));
      F = internal::sanitize(r.value());
      for (int i = 0; i < 3; ++i)
        G[i] = internal::sanitize(r.derivative(i));
    } else {
      const I3 r = f_(I3::variable(X[0], 0), I3::variable(X[1], 1), I3::variable(X[2], 2));
      F = internal::sanitize(r.value());
      for (int i = 0; i < 3; ++i) {
        int e[3] = {0, 0, 0};
        ++e[i];
        G[i] = internal::sanitize(r.derivative(e[0], e[1], e[2]));
        for (int j = i; j < 3; ++j) {
          const int ij = internal::hessian_index(i, j);
          ++e[j];
          H[ij] = internal::sanitize(r.derivative(e[0], e[1], e[2]));
          for (int k = 0; k < 3; ++k) {
            ++e[k];
            T[ij][k] = internal::sanitize(r.derivative(e[0], e[1], e[2]));
            --e[k];
          }
          --e[j];
        }
      }
    }
    user_derivatives(X, G, H);
  }

  // f, gradient and Hessian over X, by interval evaluation
  void second_order(const Box& X, Interval& F, std::array<Interval, 3>& G,
                    std::array<Interval, 6>& H) const {
    const I2 r = f_(I2::variable(X[0], 0), I2::variable(X[1], 1), I2::variable(X[2], 2));
    F = internal::sanitize(r.value());
    for (int i = 0; i < 3; ++i) {
      int e[3] = {0, 0, 0};
      ++e[i];
      G[i] = internal::sanitize(r.derivative(e[0], e[1], e[2]));
      for (int j = i; j < 3; ++j) {
        ++e[j];
        H[internal::hessian_index(i, j)] = internal::sanitize(r.derivative(e[0], e[1], e[2]));
        --e[j];
      }
    }
    user_derivatives(X, G, H);
  }

  // intersects with the user's own interval derivatives, if any
  void user_derivatives(const Box& X, std::array<Interval, 3>& G,
                        std::array<Interval, 6>& H) const {
    if constexpr (internal::Has_gradient<Functor, Interval>::value) {
      const auto g = f_.gradient(X[0], X[1], X[2]);
      for (int i = 0; i < 3; ++i)
        G[i] = internal::intersect(G[i], Interval(g[i]));
    }
    if constexpr (internal::Has_hessian<Functor, Interval>::value) {
      const auto h = f_.hessian(X[0], X[1], X[2]);
      for (int i = 0; i < 6; ++i)
        H[i] = internal::intersect(H[i], Interval(h[i]));
    }
  }

  Functor f_;
  CGAL::Bbox_3 domain_;
  std::array<std::size_t, 3> cells_;
};

} // namespace Advancing_front_meshing
} // namespace CGAL

#endif // CGAL_ADVANCING_FRONT_MESHING_IMPLICIT_FUNCTION_H
