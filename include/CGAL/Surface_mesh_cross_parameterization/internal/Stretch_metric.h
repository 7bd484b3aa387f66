// Copyright (c) 2026 The Advancing_front_meshing project.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s): The Advancing_front_meshing team

#ifndef CGAL_SURFACE_MESH_CROSS_PARAMETERIZATION_INTERNAL_STRETCH_METRIC_H
#define CGAL_SURFACE_MESH_CROSS_PARAMETERIZATION_INTERNAL_STRETCH_METRIC_H

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

namespace CGAL {
namespace Surface_mesh_cross_parameterization {
namespace internal {

// The symmetric distortion of a piecewise-linear map phi : M1 -> M2 (Section 3.4.4).
//
// On a pair of corresponding triangles (T1 on M1, T2 = phi(T1) on M2) the map is linear; let
// Gamma >= gamma be the singular values of its Jacobian J (units U2/U1). Then
//   s12 = Gamma^2 + gamma^2          = |J|_F^2,
//   s21 = Gamma^-2 + gamma^-2        = |J^-1|_F^2,   A(T2) = Gamma gamma A(T1).
//
// Eq. 3.2 reads  A_T~ A_M2 / A_M1^2 (1/gamma^2 + 1/Gamma^2) + A_T A_M1 / A_M2^2 (gamma^2 + Gamma^2).
// With the units the text assigns (A_T, A_M1 in U1^2; A_T~, A_M2 in U2^2) its first term has
// units (U2/U1)^2 and its second (U1/U2)^2: as written it is not unit-less. It is unit-less, and
// it is the stretch of Sander et al. 2001 in both directions, when T~ is the piece on M1 and T
// the piece on M2 (as in Figs. 3.6-3.7: N(v~) lies on M1): Sander's L2 stretch of a
// parameterization weighs (Gamma^2 + gamma^2)/2 by the area of the *image* surface, after
// scaling the domain to the area of the surface. Normalizing both meshes to unit area (M1 by
// 1/sqrt(A_M1), M2 by 1/sqrt(A_M2); then J' = J sqrt(A_M1/A_M2)):
//   L2(M1->M2)^2 = sum_T A2(T)/A_M2 (Gamma'^2+gamma'^2)/2   = sum_T A2(T) s12 A_M1 / (2 A_M2^2),
//   L2(M2->M1)^2 = sum_T A1(T)/A_M1 (Gamma'^-2+gamma'^-2)/2 = sum_T A1(T) s21 A_M2 / (2 A_M1^2),
//   L2(T)^2 = [A2(T) s12 A_M1 / A_M2^2 + A1(T) s21 A_M2 / A_M1^2] / 2,
// i.e. eq. 3.2 with T on M2, T~ on M1 and a factor 1/2 (which makes the efficiency exactly 1,
// not 1/2, at an isometry). Each direction is >= 1: with a = A1(T)/A_M1 (sum 1) and A2/A_M2 =
// a Gamma' gamma', sum a G'g' (G'^2+g'^2)/2 >= sum a (G'g')^2 >= (sum a G'g')^2 = 1, with
// equality iff Gamma' = gamma' = 1 everywhere. Hence the symmetric stretch efficiency
// 2 / sum_T L2(T)^2 is <= 1, and = 1 iff phi is a global similarity (an isometry if A_M1 = A_M2).
// Weighting each direction by the area of its *domain* instead would give exactly 1 for every
// conformal map (sum a G'^2 = 1 and sum a G'g'(1/G'^2 + 1/g'^2)/2 = 1 when G' = g'): it would not
// penalize scale distortion. Scaling M1 by c multiplies A1, A_M1 by c^2, divides s12 by c^2 and
// multiplies s21 by c^2: every term is unchanged; swapping the meshes swaps (A1, s12, A_M1) and
// (A2, s21, A_M2): the sum is unchanged.
//
// The area-normalized symmetric Dirichlet energy integrates |J'|_F^2 + |J'^-1|_F^2 (= 4 at a
// rotation, >= 4 everywhere since x^2 + x^-2 >= 2) against the mean of the two normalized area
// measures, which makes it symmetric as well:
//   D = sum_T (A1(T)/A_M1 + A2(T)/A_M2)/2 (s12 A_M1/A_M2 + s21 A_M2/A_M1).

/// Distortion data of the linear map between a triangle on M1 and a triangle on M2.
struct Triangle_distortion {
  double area1 = 0, area2 = 0; // areas of the two triangles
  double s12 = 0, s21 = 0;     // Gamma^2 + gamma^2 and Gamma^-2 + gamma^-2
  bool degenerate = true;      // one of the triangles has (numerically) zero area
};

/// Distortion from the first fundamental forms (a, b, c) = (e1.e1, e1.e2, e2.e2) of the two
/// triangles in a common parameterization (the parameter domain may be anything: a chart, the
/// barycentric plane, ...); `da1`, `da2` are the parameter-domain area elements sqrt(det G).
inline Triangle_distortion distortion_from_forms(double a1, double b1, double c1, double det1,
                                                 double a2, double b2, double c2, double det2,
                                                 double domain_area) {
  Triangle_distortion d;
  if (!(det1 > 0) || !(det2 > 0))
    return d;
  const double n = a1 * c2 + c1 * a2 - 2 * b1 * b2; // det1 tr(G1^-1 G2) = det2 tr(G2^-1 G1)
  d.s12 = n / det1;
  d.s21 = n / det2;
  d.area1 = domain_area * std::sqrt(det1);
  d.area2 = domain_area * std::sqrt(det2);
  d.degenerate = false;
  return d;
}
inline Triangle_distortion distortion_from_forms(double a1, double b1, double c1, double a2,
                                                 double b2, double c2, double domain_area) {
  return distortion_from_forms(a1, b1, c1, a1 * c1 - b1 * b1, a2, b2, c2, a2 * c2 - b2 * b2,
                               domain_area);
}

/// Distortion of the linear map sending the triangle (p0,p1,p2) onto (q0,q1,q2) (3D points
/// with x(), y(), z(), or anything with operator[]-free access through the lambda below).
template <class Point_3>
Triangle_distortion triangle_distortion(const Point_3& p0, const Point_3& p1, const Point_3& p2,
                                        const Point_3& q0, const Point_3& q1, const Point_3& q2) {
  auto form = [](const Point_3& x0, const Point_3& x1, const Point_3& x2, double& a, double& b,
                 double& c) {
    const double ux = x1.x() - x0.x(), uy = x1.y() - x0.y(), uz = x1.z() - x0.z();
    const double vx = x2.x() - x0.x(), vy = x2.y() - x0.y(), vz = x2.z() - x0.z();
    a = ux * ux + uy * uy + uz * uz;
    b = ux * vx + uy * vy + uz * vz;
    c = vx * vx + vy * vy + vz * vz;
  };
  double a1, b1, c1, a2, b2, c2;
  form(p0, p1, p2, a1, b1, c1);
  form(q0, q1, q2, a2, b2, c2);
  // parameter domain: the standard simplex (area 1/2)
  return distortion_from_forms(a1, b1, c1, a2, b2, c2, 0.5);
}

/// The singular values (Gamma, gamma), Gamma >= gamma, of the Jacobian of M1 -> M2.
inline std::pair<double, double> singular_values(const Triangle_distortion& d) {
  if (d.degenerate)
    return {std::numeric_limits<double>::infinity(), 0.};
  const double p = d.area2 / d.area1; // Gamma gamma
  const double disc = std::max(0., d.s12 * d.s12 - 4 * p * p);
  const double G2 = (d.s12 + std::sqrt(disc)) / 2, g2 = std::max(0., d.s12 - G2);
  return {std::sqrt(G2), std::sqrt(g2)};
}

/// The symmetric L2 stretch term L2(T)^2 of one pair of pieces (see above).
inline double symmetric_l2_squared(const Triangle_distortion& d, double mesh_area_1,
                                   double mesh_area_2) {
  if (d.degenerate)
    return std::numeric_limits<double>::infinity();
  return (d.area2 * d.s12 * mesh_area_1 / (mesh_area_2 * mesh_area_2) +
          d.area1 * d.s21 * mesh_area_2 / (mesh_area_1 * mesh_area_1)) /
         2;
}

/// The term of the area-normalized symmetric Dirichlet energy of one pair of pieces.
inline double symmetric_dirichlet_term(const Triangle_distortion& d, double mesh_area_1,
                                       double mesh_area_2) {
  if (d.degenerate)
    return std::numeric_limits<double>::infinity();
  const double w = (d.area1 / mesh_area_1 + d.area2 / mesh_area_2) / 2;
  return w * (d.s12 * mesh_area_1 / mesh_area_2 + d.s21 * mesh_area_2 / mesh_area_1);
}

/// Accumulates the map's distortion over pairs of pieces.
class Stretch_accumulator {
public:
  Stretch_accumulator(double mesh_area_1, double mesh_area_2) : A1_(mesh_area_1), A2_(mesh_area_2) {}
  void add(const Triangle_distortion& d) {
    l2_ += symmetric_l2_squared(d, A1_, A2_);
    dir_ += symmetric_dirichlet_term(d, A1_, A2_);
    if (!d.degenerate) {
      fwd_ += d.area2 * d.s12 * A1_ / (2 * A2_ * A2_);
      inv_ += d.area1 * d.s21 * A2_ / (2 * A1_ * A1_);
    }
  }
  /// sum_T L2(T)^2 (>= 2)
  double sum_l2_squared() const { return l2_; }
  /// 2 / sum_T L2(T)^2, in (0, 1]
  double stretch_efficiency() const { return 2 / l2_; }
  /// area-normalized symmetric Dirichlet energy (>= 4)
  double dirichlet_energy() const { return dir_; }
  /// the normalized L2 stretch of M1 -> M2 and of M2 -> M1 (each >= 1)
  double l2_stretch_12() const { return std::sqrt(fwd_); }
  double l2_stretch_21() const { return std::sqrt(inv_); }

private:
  double A1_, A2_, l2_ = 0, dir_ = 0, fwd_ = 0, inv_ = 0;
};

} // namespace internal
} // namespace Surface_mesh_cross_parameterization
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_CROSS_PARAMETERIZATION_INTERNAL_STRETCH_METRIC_H
