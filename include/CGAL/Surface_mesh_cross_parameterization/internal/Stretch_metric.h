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
// Eq. 3.2 as printed is not unit-less: with A_T, A_M1 in U1^2 and A_T~, A_M2 in U2^2 (as the
// text says) its first term has units (U2/U1)^2 and its second (U1/U2)^2; the printed factors
// A_M2/A_M1^2 and A_M1/A_M2^2 correspond to scaling the Jacobian by the area ratio A_M1/A_M2
// instead of its square root. The normalization used here: scale both meshes to unit area
// (M1 by 1/sqrt(A_M1), M2 by 1/sqrt(A_M2)); the normalized Jacobian is J' = J sqrt(A_M1/A_M2).
// The L2 stretch of Sander et al. of M1 -> M2 on the normalized meshes (whose domain has unit
// area) and the one of the inverse map are
//   L2(M1->M2)^2 = sum_T A1(T)/A_M1 (Gamma'^2+gamma'^2)/2  = sum_T A1(T) s12 / (2 A_M2),
//   L2(M2->M1)^2 = sum_T A2(T)/A_M2 (Gamma'^-2+gamma'^-2)/2 = sum_T A2(T) s21 / (2 A_M1),
// and the per-piece symmetric term of eq. 3.1 is
//   L2(T)^2 = A1(T) s12 / (2 A_M2) + A2(T) s21 / (2 A_M1)          (unit-less).
// Each of the two sums is >= 1 ((x^2+y^2)/2 >= xy and sum A1' Gamma' gamma' = sum A2' = 1), so
// the symmetric stretch efficiency 2 / sum_T L2(T)^2 is <= 1, with equality iff J' is a
// rotation everywhere (phi is a global similarity; an isometry when A_M1 = A_M2). Scaling M1
// by a multiplies A1, A_M1 by a^2 and divides s12 by a^2, multiplies s21 by a^2: every term is
// unchanged; swapping the meshes swaps (A1, s12, A_M1) with (A2, s21, A_M2): the sum is
// unchanged.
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
  return d.area1 * d.s12 / (2 * mesh_area_2) + d.area2 * d.s21 / (2 * mesh_area_1);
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
      fwd_ += d.area1 * d.s12 / (2 * A2_);
      inv_ += d.area2 * d.s21 / (2 * A1_);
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
