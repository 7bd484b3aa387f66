// Copyright (c) 2026 The Advancing_front_meshing project.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s): The Advancing_front_meshing team

#ifndef CGAL_ADVANCING_FRONT_MESHING_MESH_QUALITY_H
#define CGAL_ADVANCING_FRONT_MESHING_MESH_QUALITY_H

#include <CGAL/Kernel_traits.h>
#include <CGAL/Named_function_parameters.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/iterator.h>
#include <CGAL/boost/graph/named_params_helper.h>
#include <CGAL/number_utils.h>

#include <boost/graph/graph_traits.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <limits>
#include <type_traits>
#include <vector>

namespace CGAL {
namespace Advancing_front_meshing {

namespace internal {

typedef std::array<double, 3> Quality_point;

template <class Point_3>
Quality_point to_quality_point(const Point_3& p) {
  return {{CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z())}};
}

inline Quality_point qp_sub(const Quality_point& a, const Quality_point& b) {
  return {{a[0] - b[0], a[1] - b[1], a[2] - b[2]}};
}
inline double qp_dot(const Quality_point& a, const Quality_point& b) {
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}
inline Quality_point qp_cross(const Quality_point& a, const Quality_point& b) {
  return {{a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]}};
}
inline double qp_norm(const Quality_point& a) { return std::sqrt(qp_dot(a, a)); }

// 2 * inradius / circumradius = 4 |(q-p) x (r-p)|^2 / ((a+b+c) a b c), clamped to [0,1].
inline double quality_of(const Quality_point& p, const Quality_point& q, const Quality_point& r) {
  const double a = qp_norm(qp_sub(q, r)), b = qp_norm(qp_sub(r, p)), c = qp_norm(qp_sub(p, q));
  const double abc = a * b * c;
  if (!(abc > 0) || !std::isfinite(abc))
    return 0;
  const Quality_point n = qp_cross(qp_sub(q, p), qp_sub(r, p));
  const double value = 4 * qp_dot(n, n) / ((a + b + c) * abc);
  if (!(value > 0))
    return 0;
  return value < 1 ? value : 1;
}

// angle in degrees at `o` between the rays o->u and o->v; 0 if one of them is degenerate.
inline double angle_deg_at(const Quality_point& o, const Quality_point& u, const Quality_point& v) {
  const Quality_point d1 = qp_sub(u, o), d2 = qp_sub(v, o);
  const double n1 = qp_norm(d1), n2 = qp_norm(d2);
  if (!(n1 > 0) || !(n2 > 0))
    return 0;
  const double s = qp_norm(qp_cross(d1, d2)), c = qp_dot(d1, d2);
  const double a = std::atan2(s, c) * (180.0 / 3.14159265358979323846);
  return std::isfinite(a) ? a : 0;
}

// min and max angle of a triangle in degrees. A triangle with two coincident vertices has
// min 0 and max 180 (the limit of a collinear triangle).
inline void angles_of(const Quality_point& p, const Quality_point& q, const Quality_point& r,
                      double& min_deg, double& max_deg) {
  const double a0 = angle_deg_at(p, q, r), a1 = angle_deg_at(q, r, p), a2 = angle_deg_at(r, p, q);
  const bool degenerate = qp_dot(qp_sub(p, q), qp_sub(p, q)) == 0 ||
                          qp_dot(qp_sub(q, r), qp_sub(q, r)) == 0 ||
                          qp_dot(qp_sub(r, p), qp_sub(r, p)) == 0;
  if (degenerate) {
    min_deg = 0;
    max_deg = 180;
    return;
  }
  min_deg = (std::min)(a0, (std::min)(a1, a2));
  max_deg = (std::max)(a0, (std::max)(a1, a2));
}

template <class K, class Point_3>
struct Quality_kernel {
  typedef K type;
};
template <class Point_3>
struct Quality_kernel<void, Point_3> {
  typedef typename CGAL::Kernel_traits<Point_3>::Kernel type;
};

} // namespace internal

/// \ingroup PkgAdvancingFrontMeshingRef
/// \brief returns the quality \f$q = 2r/R\f$ of the triangle `(p, q, r)`, twice its inradius
/// over its circumradius: 1 for an equilateral triangle, 0 for a degenerate one (collinear or
/// coincident points, or non-finite coordinates).
///
/// Computed in double precision as \f$4|(q-p)\times(r-p)|^2 / ((a+b+c)\,abc)\f$, where
/// \f$a, b, c\f$ are the edge lengths, and clamped to \f$[0, 1]\f$.
///
/// \tparam K a model of `Kernel`; it may be omitted, in which case it is the kernel of
///         `Point_3` (`CGAL::Kernel_traits`).
/// \tparam Point_3 `K::Point_3`, deduced.
template <class K = void, class Point_3>
double triangle_quality(const Point_3& p, const Point_3& q, const Point_3& r) {
  static_assert(
      std::is_same<Point_3, typename internal::Quality_kernel<K, Point_3>::type::Point_3>::value,
      "triangle_quality<K>(): the points must be of type K::Point_3");
  return internal::quality_of(internal::to_quality_point(p), internal::to_quality_point(q),
                              internal::to_quality_point(r));
}

/// \ingroup PkgAdvancingFrontMeshingRef
/// \brief returns the smallest angle of the triangle `(p, q, r)`, in degrees; 0 for a
/// degenerate triangle.
///
/// \tparam K a model of `Kernel`; it may be omitted, in which case it is the kernel of
///         `Point_3` (`CGAL::Kernel_traits`).
/// \tparam Point_3 `K::Point_3`, deduced.
template <class K = void, class Point_3>
double min_angle_deg(const Point_3& p, const Point_3& q, const Point_3& r) {
  static_assert(
      std::is_same<Point_3, typename internal::Quality_kernel<K, Point_3>::type::Point_3>::value,
      "min_angle_deg<K>(): the points must be of type K::Point_3");
  double mn, mx;
  internal::angles_of(internal::to_quality_point(p), internal::to_quality_point(q),
                      internal::to_quality_point(r), mn, mx);
  return mn;
}

/// \ingroup PkgAdvancingFrontMeshingRef
/// \brief The quality of a triangle mesh, as computed by `compute_quality()` or accumulated by
/// `Quality_accumulator`.
///
/// The quality of a triangle is `triangle_quality()`. A percentile \f$q_p\f$ is the value of
/// rank \f$\lceil p\,n \rceil\f$ (from 1) among the \f$n\f$ qualities sorted increasingly, so
/// that fewer than \f$p\,n\f$ triangles have a quality below \f$q_p\f$. For an empty mesh all
/// fields are 0.
struct Quality_report {
  std::size_t faces = 0;            ///< number of triangles
  std::size_t vertices = 0;         ///< number of vertices
  double min_angle_deg = 0;         ///< smallest angle of all triangles, in degrees
  double max_angle_deg = 0;         ///< largest angle of all triangles, in degrees
  double q_min = 0;                 ///< smallest triangle quality
  double q_p05 = 0;                 ///< quality at the 0.5th percentile
  double q_p1 = 0;                  ///< quality at the 1st percentile
  double q_p5 = 0;                  ///< quality at the 5th percentile
  double q_median = 0;              ///< median quality (50th percentile)
  double q_mean = 0;                ///< mean quality
  double fraction_q_below_half = 0; ///< fraction of the triangles with quality below 0.5
  double max_edge = 0;              ///< longest edge
  double min_edge = 0;              ///< shortest edge
  double mean_edge = 0;             ///< mean edge length
  double bbox_diagonal = 0;         ///< length of the diagonal of the vertices' bounding box
};

/// \ingroup PkgAdvancingFrontMeshingRef
/// \brief Accumulates the statistics of a `Quality_report` from triangles, edges and vertices
/// given one at a time, e.g. while a mesh is streamed to disk.
///
/// Memory: one `double` per triangle (to compute the percentiles).
class Quality_accumulator {
public:
  /// adds a vertex at `p` (counts it and grows the bounding box)
  template <class Point_3>
  void add_vertex(const Point_3& p) {
    const internal::Quality_point a = internal::to_quality_point(p);
    for (int i = 0; i < 3; ++i) {
      lo_[i] = (std::min)(lo_[i], a[i]);
      hi_[i] = (std::max)(hi_[i], a[i]);
    }
    ++vertices_;
  }
  /// adds an edge of length `length`
  void add_edge(double length) {
    if (edges_ == 0) {
      min_edge_ = max_edge_ = length;
    } else {
      min_edge_ = (std::min)(min_edge_, length);
      max_edge_ = (std::max)(max_edge_, length);
    }
    sum_edge_ += length;
    ++edges_;
  }
  /// adds the triangle `(p, q, r)`; its edges are not added (see `add_edge()`)
  template <class Point_3>
  void add_triangle(const Point_3& p, const Point_3& q, const Point_3& r) {
    const internal::Quality_point a = internal::to_quality_point(p),
                                  b = internal::to_quality_point(q),
                                  c = internal::to_quality_point(r);
    qualities_.push_back(internal::quality_of(a, b, c));
    double mn, mx;
    internal::angles_of(a, b, c, mn, mx);
    if (qualities_.size() == 1) {
      min_angle_ = mn;
      max_angle_ = mx;
    } else {
      min_angle_ = (std::min)(min_angle_, mn);
      max_angle_ = (std::max)(max_angle_, mx);
    }
  }
  /// the number of triangles added so far
  std::size_t number_of_triangles() const { return qualities_.size(); }

  /// the statistics of everything added so far
  Quality_report report() const {
    Quality_report r;
    r.faces = qualities_.size();
    r.vertices = vertices_;
    if (vertices_ > 0) {
      double d2 = 0;
      for (int i = 0; i < 3; ++i)
        d2 += (hi_[i] - lo_[i]) * (hi_[i] - lo_[i]);
      r.bbox_diagonal = std::sqrt(d2);
    }
    if (edges_ > 0) {
      r.min_edge = min_edge_;
      r.max_edge = max_edge_;
      r.mean_edge = sum_edge_ / double(edges_);
    }
    if (qualities_.empty())
      return r;
    std::vector<double> q(qualities_);
    std::sort(q.begin(), q.end());
    const std::size_t n = q.size();
    auto percentile = [&](double p) {
      std::size_t rank = static_cast<std::size_t>(std::ceil(p * double(n)));
      if (rank < 1)
        rank = 1;
      if (rank > n)
        rank = n;
      return q[rank - 1];
    };
    r.min_angle_deg = min_angle_;
    r.max_angle_deg = max_angle_;
    r.q_min = q.front();
    r.q_p05 = percentile(0.005);
    r.q_p1 = percentile(0.01);
    r.q_p5 = percentile(0.05);
    r.q_median = percentile(0.5);
    double sum = 0;
    std::size_t below = 0;
    for (double v : q) {
      sum += v;
      if (v < 0.5)
        ++below;
    }
    r.q_mean = sum / double(n);
    r.fraction_q_below_half = double(below) / double(n);
    return r;
  }

private:
  std::vector<double> qualities_;
  std::size_t vertices_ = 0, edges_ = 0;
  double lo_[3] = {std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity(),
                   std::numeric_limits<double>::infinity()};
  double hi_[3] = {-std::numeric_limits<double>::infinity(),
                   -std::numeric_limits<double>::infinity(),
                   -std::numeric_limits<double>::infinity()};
  double min_edge_ = 0, max_edge_ = 0, sum_edge_ = 0;
  double min_angle_ = 0, max_angle_ = 0;
};

/// \ingroup PkgAdvancingFrontMeshingRef
/// \brief computes the triangle-quality, angle and edge-length statistics of a triangle mesh.
///
/// Degenerate triangles count with quality 0 and minimum angle 0; the function never fails on
/// them. Computations are done in double precision.
///
/// \tparam TriangleMesh a model of `FaceListGraph` and `EdgeListGraph`
/// \tparam NamedParameters a sequence of named parameters
///
/// \param tmesh the mesh
/// \param np an optional sequence of named parameters among the ones listed below
///
/// \pre `CGAL::is_triangle_mesh(tmesh)`; a face of larger degree is measured by its first three
///      vertices.
///
/// \cgalNamedParamsBegin
///   \cgalParamNBegin{vertex_point_map}
///     \cgalParamDescription{a property map associating points to the vertices of `tmesh`}
///     \cgalParamType{a class model of `ReadablePropertyMap` with
///                    `boost::graph_traits<TriangleMesh>::%vertex_descriptor` as key type and
///                    a CGAL `Point_3` as value type}
///     \cgalParamDefault{`boost::get(CGAL::vertex_point, tmesh)`}
///   \cgalParamNEnd
/// \cgalNamedParamsEnd
template <class TriangleMesh, class NamedParameters = CGAL::parameters::Default_named_parameters>
Quality_report compute_quality(const TriangleMesh& tmesh,
                               const NamedParameters& np = CGAL::parameters::default_values()) {
  using CGAL::parameters::choose_parameter;
  using CGAL::parameters::get_parameter;
  typedef typename boost::graph_traits<TriangleMesh>::halfedge_descriptor halfedge_descriptor;

  const auto vpm = choose_parameter(get_parameter(np, CGAL::internal_np::vertex_point),
                                    get_const_property_map(CGAL::vertex_point, tmesh));

  Quality_accumulator acc;
  for (auto v : vertices(tmesh))
    acc.add_vertex(get(vpm, v));
  for (auto e : edges(tmesh)) {
    const halfedge_descriptor h = halfedge(e, tmesh);
    const internal::Quality_point a = internal::to_quality_point(get(vpm, source(h, tmesh)));
    const internal::Quality_point b = internal::to_quality_point(get(vpm, target(h, tmesh)));
    acc.add_edge(internal::qp_norm(internal::qp_sub(a, b)));
  }
  for (auto f : faces(tmesh)) {
    const halfedge_descriptor h = halfedge(f, tmesh);
    acc.add_triangle(get(vpm, source(h, tmesh)), get(vpm, target(h, tmesh)),
                     get(vpm, target(next(h, tmesh), tmesh)));
  }
  return acc.report();
}

} // namespace Advancing_front_meshing
} // namespace CGAL

#endif // CGAL_ADVANCING_FRONT_MESHING_MESH_QUALITY_H
