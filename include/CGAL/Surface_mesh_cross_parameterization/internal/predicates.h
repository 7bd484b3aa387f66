// Copyright (c) 2026 The Advancing_front_meshing project.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s): The Advancing_front_meshing team

#ifndef CGAL_SURFACE_MESH_CROSS_PARAMETERIZATION_INTERNAL_PREDICATES_H
#define CGAL_SURFACE_MESH_CROSS_PARAMETERIZATION_INTERNAL_PREDICATES_H

#include <CGAL/Cartesian_converter.h>
#include <CGAL/Exact_kernel_selector.h>
#include <CGAL/Filtered_predicate.h>
#include <CGAL/Interval_nt.h>
#include <CGAL/Simple_cartesian.h>
#include <CGAL/intersections.h>

namespace CGAL {
namespace Surface_mesh_cross_parameterization {
namespace internal {

// The geometric predicates of the consistent partitioning.
//
// They are evaluated in the parameter plane of the *input* face that hosts the refined face:
// a point is given by its barycentric coordinates (b1, b2) with respect to the input triangle
// (b0 = 1 - b1 - b2 is implied). That plane is an affine image of the input face, so
// orientations and intersections are those of the face itself, and points on an input edge
// have an exactly zero coordinate (collinearity along input edges is exact in doubles).
//
// Each predicate is written once as `Pred<K>` and evaluated through `CGAL::Filtered_predicate`
// (interval arithmetic, then exact arithmetic) unless `K` already has filtered predicates
// (`Epick`): then `Pred<K>` is used directly, since it is composed of `K`'s own filtered
// `Orientation_2` / `Do_intersect_2` (a static filter in front of the same interval and exact
// stages). Either way the decision on the given double coordinates is exact.
namespace predicates {

/// Do the closed segments `[p,q]` and `[r,s]` intersect? (Two chords of a face cross, touch
/// or overlap.)
template <class K>
struct Segments_intersect_2 {
  typedef bool result_type;
  typedef typename K::Point_2 Point_2;
  bool operator()(const Point_2& p, const Point_2& q, const Point_2& r, const Point_2& s) const {
    return K().do_intersect_2_object()(typename K::Segment_2(p, q), typename K::Segment_2(r, s));
  }
};

/// Is the triangle `(a,b,c)` strictly counterclockwise?
template <class K>
struct Positive_triangle_2 {
  typedef bool result_type;
  typedef typename K::Point_2 Point_2;
  bool operator()(const Point_2& a, const Point_2& b, const Point_2& c) const {
    return K().orientation_2_object()(a, b, c) == CGAL::POSITIVE;
  }
};

template <class K, template <class> class Pred>
struct Filtered {
  typedef typename Exact_kernel_selector<K>::Exact_kernel EK;
  typedef typename Exact_kernel_selector<K>::C2E C2E;
  typedef Simple_cartesian<Interval_nt_advanced> FK;
  typedef Cartesian_converter<K, FK> C2F;
  typedef Filtered_predicate<Pred<EK>, Pred<FK>, C2E, C2F> type;
};

/// The exact predicates for a kernel `K` with double coordinates (see above).
template <class K, bool direct = K::Has_filtered_predicates>
struct Exact_predicates {
  typename Filtered<K, Segments_intersect_2>::type segments_intersect;
  typename Filtered<K, Positive_triangle_2>::type positive_triangle;
};

template <class K>
struct Exact_predicates<K, true> {
  Segments_intersect_2<K> segments_intersect;
  Positive_triangle_2<K> positive_triangle;
};

} // namespace predicates
} // namespace internal
} // namespace Surface_mesh_cross_parameterization
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_CROSS_PARAMETERIZATION_INTERNAL_PREDICATES_H
