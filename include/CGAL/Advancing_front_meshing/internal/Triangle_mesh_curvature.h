// Copyright (c) 2026 The Advancing_front_meshing project.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s): The Advancing_front_meshing team

#ifndef CGAL_ADVANCING_FRONT_MESHING_INTERNAL_TRIANGLE_MESH_CURVATURE_H
#define CGAL_ADVANCING_FRONT_MESHING_INTERNAL_TRIANGLE_MESH_CURVATURE_H

// Curvature phase of `Triangle_mesh_surface`: per-vertex maximum absolute principal curvature
// by fitting a degree-2 jet (`CGAL::Monge_via_jet_fitting`) to a k-ring of the vertex
// (Section 4.2.1 of the reference: "the 3-ring neighborhood works well for all the meshes").

#ifndef CGAL_EIGEN3_ENABLED
#error                                                                                             \
    "Triangle_mesh_surface needs Eigen 3 for jet fitting: define CGAL_EIGEN3_ENABLED (CMake: link CGAL::Eigen3_support)"
#endif

#include <CGAL/Default_diagonalize_traits.h>
#include <CGAL/Monge_via_jet_fitting.h>

#include <Eigen/Cholesky>
#include <Eigen/Core>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <vector>

#ifdef CGAL_LINKED_WITH_TBB
#include <tbb/blocked_range.h>
#include <tbb/enumerable_thread_specific.h>
#include <tbb/parallel_for.h>
#endif

namespace CGAL {
namespace Advancing_front_meshing {
namespace internal {

// One-ring adjacency of the vertices, in dense vertex indices (compressed rows).
struct Triangle_mesh_vertex_adjacency {
  std::vector<std::size_t> offsets;     // size = number of vertices + 1
  std::vector<std::uint32_t> neighbors; // neighbors of i: [offsets[i], offsets[i+1])
  std::size_t size() const { return offsets.empty() ? 0 : offsets.size() - 1; }
};

// The degree-2 jet fit of `CGAL::Monge_via_jet_fitting` (d = d' = 2, Cazals and Pouget), step
// by step with the same formulas, but with fixed-size matrices and no allocation:
//  1. PCA of the points (the same sums and the same `Default_diagonalize_traits` call): the
//     eigenvector of the smallest eigenvalue is the height axis z, the other two span (x, y);
//  2. local coordinates relative to the first point (the vertex itself);
//  3. preconditioning by the mean of |x| + |y| and the least-squares fit of
//     z = A0 + A1 x + A2 y + A3 x^2/2 + A4 xy + A5 y^2/2. Monge_via_jet_fitting solves the
//     N x 6 system with a JacobiSVD of a dynamic matrix (most of its time); here the 6 x 6
//     normal equations are solved by Cholesky (LLT), followed by one step of iterative
//     refinement with the residual of the N x 6 system, which brings the solution back to the
//     accuracy of an orthogonal solver for the well-conditioned preconditioned systems of a
//     k-ring (measured: largest relative difference of kappa_max to Monge_via_jet_fitting about
//     1e-12 on the CGAL demo meshes and on randomly perturbed ones, see
//     test_triangle_mesh_surface);
//  4. the Weingarten map in the orthonormal basis of the tangent plane and its eigenvalues (the
//     same matrix algebra and the same 2 x 2 `Default_diagonalize_traits` call).
// Returns false when the normal equations are not (numerically) positive definite or the
// result is not finite; the caller then uses Monge_via_jet_fitting itself.
struct Degree2_jet_fitter {
  std::vector<std::array<double, 3>> local; // local coordinates, reused between calls

  // `points[0..n)` are {x, y, z} in world coordinates, the first one the fitting origin
  template <class PointAccess>
  bool max_abs_curvature(std::size_t n, const PointAccess& point, double& kappa) {
    typedef Eigen::Matrix<double, 6, 6> Matrix6;
    typedef Eigen::Matrix<double, 6, 1> Vector6;
    // 1. PCA, with the arithmetic of Monge_via_jet_fitting::compute_PCA, term by term: the
    //    covariance E[x^2] - E[x]^2 cancels badly far from the origin, where dividing the sums
    //    once instead of every term already changes kappa by up to 3e-4 relative (measured on
    //    bunny00 translated by (1000, -2000, 500)); replicated, the difference stays below 1e-9
    const int ni = static_cast<int>(n);
    double sumX = 0., sumY = 0., sumZ = 0., sumX2 = 0., sumY2 = 0., sumZ2 = 0., sumXY = 0.,
           sumXZ = 0., sumYZ = 0.;
    for (std::size_t i = 0; i < n; ++i) {
      const std::array<double, 3> p = point(i);
      const double x = p[0], y = p[1], z = p[2];
      sumX += x / ni;
      sumY += y / ni;
      sumZ += z / ni;
      sumX2 += x * x / ni;
      sumY2 += y * y / ni;
      sumZ2 += z * z / ni;
      sumXY += x * y / ni;
      sumXZ += x * z / ni;
      sumYZ += y * z / ni;
    }
    const std::array<double, 6> covariance = {
        {sumX2 - sumX * sumX, sumXY - sumX * sumY, sumXZ - sumX * sumZ, sumY2 - sumY * sumY,
         sumYZ - sumY * sumZ, sumZ2 - sumZ * sumZ}};
    std::array<double, 3> eigen_values = {{0., 0., 0.}};
    std::array<double, 9> eigen_vectors = {{0., 0., 0., 0., 0., 0., 0., 0., 0.}};
    CGAL::Default_diagonalize_traits<double, 3>::diagonalize_selfadjoint_covariance_matrix(
        covariance, eigen_values, eigen_vectors);
    // rows of the change of basis world -> fitting: largest, middle, smallest eigenvector
    double R[3][3] = {{eigen_vectors[6], eigen_vectors[7], eigen_vectors[8]},
                      {eigen_vectors[3], eigen_vectors[4], eigen_vectors[5]},
                      {eigen_vectors[0], eigen_vectors[1], eigen_vectors[2]}};
    // (Monge_via_jet_fitting makes the basis direct by flipping the first vector; a flip of x
    // changes the signs of A1 and A4 only, not the principal curvatures: done for fidelity)
    const double det = R[0][0] * (R[1][1] * R[2][2] - R[1][2] * R[2][1]) -
                       R[0][1] * (R[1][0] * R[2][2] - R[1][2] * R[2][0]) +
                       R[0][2] * (R[1][0] * R[2][1] - R[1][1] * R[2][0]);
    if (det < 0)
      for (double& c : R[0])
        c = -c;

    // 2. local coordinates (translation to the first point, then the change of basis)
    local.resize(n);
    const std::array<double, 3> p0 = point(0);
    double precond = 0.;
    for (std::size_t i = 0; i < n; ++i) {
      const std::array<double, 3> p = point(i);
      const double d[3] = {p[0] - p0[0], p[1] - p0[1], p[2] - p0[2]};
      std::array<double, 3>& q = local[i];
      for (int k = 0; k < 3; ++k)
        q[k] = R[k][0] * d[0] + R[k][1] * d[1] + R[k][2] * d[2];
      precond += std::abs(q[0]) + std::abs(q[1]);
    }
    precond /= 2 * ni;
    if (!(precond > 0) || !std::isfinite(precond))
      return false;

    // 3. normal equations of the preconditioned system, Cholesky, one refinement step
    const double ip = 1. / precond, ip2 = ip * ip;
    auto row = [ip, ip2](const std::array<double, 3>& q, Vector6& r) {
      const double x = q[0], y = q[1];
      r << 1., x * ip, y * ip, 0.5 * x * x * ip2, x * y * ip2, 0.5 * y * y * ip2;
    };
    Matrix6 G = Matrix6::Zero();
    Vector6 h = Vector6::Zero(), r;
    for (std::size_t i = 0; i < n; ++i) {
      row(local[i], r);
      for (int c = 0; c < 6; ++c)
        for (int k = c; k < 6; ++k)
          G(k, c) += r[k] * r[c];
      h += local[i][2] * r;
    }
    const Eigen::LLT<Matrix6, Eigen::Lower> llt(G);
    if (llt.info() != Eigen::Success)
      return false;
    // reject nearly singular systems, where the normal equations lose too much accuracy
    const auto L = llt.matrixLLT().diagonal();
    if (!(L.minCoeff() > 1e-5 * L.maxCoeff()))
      return false;
    Vector6 a = llt.solve(h);
    h.setZero();
    for (std::size_t i = 0; i < n; ++i) {
      row(local[i], r);
      h += (local[i][2] - r.dot(a)) * r;
    }
    a += llt.solve(h);
    // undo the preconditioning (Monge_via_jet_fitting::solve_linear_system)
    const double A1 = a[1] / precond, A2 = a[2] / precond;
    const double pc2 = precond * precond;
    const double l = a[3] / pc2, m = a[4] / pc2, nn = a[5] / pc2;

    // 4. Weingarten map, as Monge_via_jet_fitting::compute_Monge_basis
    const double norm2 = 1 + A1 * A1 + A2 * A2;
    const double e = 1 + A1 * A1, f = A1 * A2, g = 1 + A2 * A2;
    const double s = std::sqrt(norm2) * norm2;
    const double w00 = (g * l - f * m) / s, w01 = (g * m - f * nn) / s,
                 w10 = (e * m - f * l) / s, w11 = (e * nn - f * m) / s;
    // Gram-Schmidt of Xu = (1, 0, A1), Xv = (0, 1, A2): C maps (Y, Z) coordinates to (Xu, Xv)
    const double normXu = std::sqrt(1 + A1 * A1);
    const double XudotXv = A1 * A2;
    const double z0 = -XudotXv / (normXu * normXu), z1 = 1.,
                 z2 = A2 - XudotXv * A1 / (normXu * normXu);
    const double normZ = std::sqrt(z0 * z0 + z1 * z1 + z2 * z2);
    const double c00 = 1 / normXu, c01 = -XudotXv / (normXu * normXu * normZ), c11 = 1 / normZ;
    // C^-1 W C with C = [[c00, c01], [0, c11]]
    const double wc00 = w00 * c00, wc01 = w00 * c01 + w01 * c11;
    const double wc10 = w10 * c00, wc11 = w10 * c01 + w11 * c11;
    (void)wc01; // the (0, 1) entry: the matrix is symmetric, its (1, 0) entry is used
    const std::array<double, 3> W = {
        {wc00 / c00 - c01 / (c00 * c11) * wc10, wc10 / c11, wc11 / c11}};
    std::array<double, 2> eval = {{0., 0.}};
    std::array<double, 4> evec = {{0., 0., 0., 0.}};
    CGAL::Default_diagonalize_traits<double, 2>::diagonalize_selfadjoint_covariance_matrix(
        W, eval, evec);
    kappa = (std::max)(std::abs(eval[0]), std::abs(eval[1]));
    return std::isfinite(kappa);
  }
};

// Estimates kappa_max = max(|k1|, |k2|) at every vertex.
//
// The neighbourhood of a vertex is its k-ring (breadth-first over the one-ring adjacency,
// k = `ring_size`), grown ring by ring while it has fewer than `preferred_points` points.
// A degree-2 jet needs 6 points; a vertex whose whole connected component has fewer gets 0.
template <class GeomTraits>
class Triangle_mesh_curvature_estimator {
public:
  typedef typename GeomTraits::FT FT;
  typedef typename GeomTraits::Point_3 Point_3;

  static constexpr std::size_t minimum_points = 6;    // (d+1)(d+2)/2 for d = 2
  static constexpr std::size_t preferred_points = 15; // below this the fit is noisy

  Triangle_mesh_curvature_estimator(const std::vector<Point_3>& points,
                                    const Triangle_mesh_vertex_adjacency& adjacency,
                                    std::size_t ring_size)
      : points_(points), adjacency_(adjacency), ring_size_(ring_size) {}

  // Fills `kappa` (resized to the number of vertices). Uses TBB when `parallel` is true and
  // CGAL_LINKED_WITH_TBB is defined; the result does not depend on the number of threads.
  void run(std::vector<FT>& kappa, bool parallel = true) const {
    const std::size_t n = adjacency_.size();
    kappa.assign(n, FT(0));
#ifdef CGAL_LINKED_WITH_TBB
    if (parallel && n > 1024) {
      tbb::enumerable_thread_specific<Workspace> workspaces;
      tbb::parallel_for(tbb::blocked_range<std::size_t>(0, n, 512),
                        [&](const tbb::blocked_range<std::size_t>& range) {
                          Workspace& ws = workspaces.local();
                          for (std::size_t i = range.begin(); i != range.end(); ++i)
                            kappa[i] = estimate(i, ws);
                        });
      return;
    }
#else
    (void)parallel;
#endif
    Workspace ws;
    for (std::size_t i = 0; i < n; ++i)
      kappa[i] = estimate(i, ws);
  }

  // kappa_max at vertex `i` (reentrant given a per-thread workspace).
  struct Workspace {
    std::vector<std::uint32_t> stamp; // stamp[j] == generation <=> j is in the current ring
    std::uint32_t generation = 0;
    std::vector<std::uint32_t> ring;
    std::vector<Point_3> pts;
    Degree2_jet_fitter fast_fitter;
    CGAL::Monge_via_jet_fitting<GeomTraits> fitter;
  };

  // Use Monge_via_jet_fitting for every vertex (the reference of the tests) instead of
  // `Degree2_jet_fitter` (which falls back to it only for ill-conditioned fits).
  void set_use_monge_only(bool b) { monge_only_ = b; }

  FT estimate(std::size_t i, Workspace& ws) const {
    const std::size_t n = adjacency_.size();
    if (ws.stamp.size() != n) {
      ws.stamp.assign(n, 0);
      ws.generation = 0;
    }
    if (++ws.generation == 0) { // wrapped around: reset the stamps
      std::fill(ws.stamp.begin(), ws.stamp.end(), 0);
      ws.generation = 1;
    }
    const std::uint32_t gen = ws.generation;
    ws.ring.clear();
    ws.ring.push_back(static_cast<std::uint32_t>(i));
    ws.stamp[i] = gen;
    std::size_t level_begin = 0, level_end = 1, level = 0;
    while (level < ring_size_ || ws.ring.size() < preferred_points) {
      if (level_begin == level_end)
        break; // the component is exhausted
      for (std::size_t k = level_begin; k < level_end; ++k) {
        const std::uint32_t a = ws.ring[k];
        for (std::size_t j = adjacency_.offsets[a]; j < adjacency_.offsets[a + 1]; ++j) {
          const std::uint32_t b = adjacency_.neighbors[j];
          if (ws.stamp[b] != gen) {
            ws.stamp[b] = gen;
            ws.ring.push_back(b);
          }
        }
      }
      level_begin = level_end;
      level_end = ws.ring.size();
      ++level;
    }
    if (ws.ring.size() < minimum_points)
      return FT(0);

    // the first point is the vertex itself (fitting origin)
    if (!monge_only_) {
      double k = 0;
      const std::vector<std::uint32_t>& ring = ws.ring;
      const std::vector<Point_3>& points = points_;
      auto point = [&ring, &points](std::size_t j) {
        const Point_3& p = points[ring[j]];
        return std::array<double, 3>{
            {CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z())}};
      };
      if (ws.fast_fitter.max_abs_curvature(ring.size(), point, k))
        return FT(k);
    }
    ws.pts.clear();
    for (std::uint32_t j : ws.ring)
      ws.pts.push_back(points_[j]);
    typename CGAL::Monge_via_jet_fitting<GeomTraits>::Monge_form form =
        ws.fitter(ws.pts.begin(), ws.pts.end(), 2, 2);
    const double k1 = CGAL::to_double(form.principal_curvatures(0));
    const double k2 = CGAL::to_double(form.principal_curvatures(1));
    const double k = (std::max)(std::abs(k1), std::abs(k2));
    return std::isfinite(k) ? FT(k) : FT(0);
  }

private:
  const std::vector<Point_3>& points_;
  const Triangle_mesh_vertex_adjacency& adjacency_;
  std::size_t ring_size_;
  bool monge_only_ = false;
};

} // namespace internal
} // namespace Advancing_front_meshing
} // namespace CGAL

#endif // CGAL_ADVANCING_FRONT_MESHING_INTERNAL_TRIANGLE_MESH_CURVATURE_H
