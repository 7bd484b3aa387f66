// Copyright (c) 2026 The Advancing_front_meshing project.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s): The Advancing_front_meshing team

#ifndef CGAL_ADVANCING_FRONT_MESHING_PREDICATES_H
#define CGAL_ADVANCING_FRONT_MESHING_PREDICATES_H

#include <CGAL/Bbox_3.h>
#include <CGAL/Cartesian_converter.h>
#include <CGAL/Exact_kernel_selector.h>
#include <CGAL/Filtered_predicate.h>
#include <CGAL/Interval_nt.h>
#include <CGAL/Simple_cartesian.h>
#include <CGAL/intersections.h>

#include <cstddef>

namespace CGAL {
namespace Advancing_front_meshing {

/// \ingroup PkgAdvancingFrontMeshingRef
/// \brief The topological predicates of the triangulator (Section 4.4.3 of the reference).
///
/// Each predicate is written once as a template `Pred<K>` over a kernel and evaluated through
/// `CGAL::Filtered_predicate`: interval arithmetic first, exact rational arithmetic when the
/// intervals cannot decide. Inputs are the (inexactly constructed) double coordinates; the
/// decision on those coordinates is exact.
namespace predicates {

/// Does the closed triangle `(a,b,c)` meet the closed fence quad `(f0,f1,f2,f3)` (a planar or
/// slightly skew quad, split along `f0 f2`)?
template <class K>
struct Triangle_fence_intersection {
  typedef bool result_type;
  typedef typename K::Point_3 Point_3;
  bool operator()(const Point_3& a, const Point_3& b, const Point_3& c, const Point_3& f0,
                  const Point_3& f1, const Point_3& f2, const Point_3& f3) const {
    typename K::Triangle_3 t(a, b, c);
    auto do_intersect = K().do_intersect_3_object();
    return do_intersect(t, typename K::Triangle_3(f0, f1, f2)) ||
           do_intersect(t, typename K::Triangle_3(f0, f2, f3));
  }
};

/// Does the closed segment `(p,q)` meet the closed fence quad `(f0,f1,f2,f3)`?
template <class K>
struct Segment_fence_intersection {
  typedef bool result_type;
  typedef typename K::Point_3 Point_3;
  bool operator()(const Point_3& p, const Point_3& q, const Point_3& f0, const Point_3& f1,
                  const Point_3& f2, const Point_3& f3) const {
    typename K::Segment_3 s(p, q);
    auto do_intersect = K().do_intersect_3_object();
    return do_intersect(s, typename K::Triangle_3(f0, f1, f2)) ||
           do_intersect(s, typename K::Triangle_3(f0, f2, f3));
  }
};

/// Does the closed segment `(p,q)` meet the closed triangle `(a,b,c)`?
template <class K>
struct Segment_triangle_intersection {
  typedef bool result_type;
  typedef typename K::Point_3 Point_3;
  bool operator()(const Point_3& p, const Point_3& q, const Point_3& a, const Point_3& b,
                  const Point_3& c) const {
    return K().do_intersect_3_object()(typename K::Segment_3(p, q),
                                       typename K::Triangle_3(a, b, c));
  }
};

/// Do the closed triangles `(a,b,c)` and `(p,q,r)` meet? Both must be non-degenerate.
template <class K>
struct Triangle_triangle_intersection {
  typedef bool result_type;
  typedef typename K::Point_3 Point_3;
  bool operator()(const Point_3& a, const Point_3& b, const Point_3& c, const Point_3& p,
                  const Point_3& q, const Point_3& r) const {
    return K().do_intersect_3_object()(typename K::Triangle_3(a, b, c),
                                       typename K::Triangle_3(p, q, r));
  }
};

/// Is the direction `x - a` strictly inside the sector swept counterclockwise (seen from
/// `axis - a`, the normal direction at `a`) from `b1 - a` to `b2 - a`? Angles are measured
/// after projection along the axis. A sector whose two sides have the same direction is a full
/// turn (a spike of the front), minus its side.
template <class K>
struct Sector_contains {
  typedef bool result_type;
  typedef typename K::Point_3 Point_3;
  bool operator()(const Point_3& a, const Point_3& axis, const Point_3& b1, const Point_3& b2,
                  const Point_3& x) const {
    auto orientation = K().orientation_3_object();
    // sign of det(n, u, v) for directions u, v at a
    const CGAL::Orientation s12 = orientation(a, axis, b1, b2);
    const CGAL::Orientation s1x = orientation(a, axis, b1, x);
    const CGAL::Orientation sx2 = orientation(a, axis, x, b2);
    if (s12 == CGAL::POSITIVE)
      return s1x == CGAL::POSITIVE && sx2 == CGAL::POSITIVE;
    if (s12 == CGAL::NEGATIVE)
      return s1x == CGAL::POSITIVE || sx2 == CGAL::POSITIVE;
    // b1, b2 collinear with the axis plane: half turn or full turn
    auto angle = K().angle_3_object();
    if (angle(b1, a, b2) == CGAL::OBTUSE) // opposite directions: a half turn
      return s1x == CGAL::POSITIVE;
    // same direction: full turn minus the side itself
    return s1x != CGAL::ZERO || angle(b1, a, x) == CGAL::OBTUSE;
  }
};

/// Is the triangle `(a,b,c)` counterclockwise seen from the direction `axis - a`?
template <class K>
struct Positive_triangle {
  typedef bool result_type;
  typedef typename K::Point_3 Point_3;
  bool operator()(const Point_3& a, const Point_3& b, const Point_3& c, const Point_3& axis) const {
    return K().orientation_3_object()(a, b, c, axis) == CGAL::POSITIVE;
  }
};

namespace internal {
// An exact early-out in front of an intersection predicate on two objects given by their
// corner points (the first `M` points, then the others): two closed convex sets whose bounding
// boxes are disjoint do not meet. No error bound is involved: `Point_3::bbox()` encloses the
// point for every kernel (it is the point itself for doubles, and an enclosing interval box for
// lazy or rational numbers), the union of the boxes encloses each convex hull, and
// `CGAL::do_overlap` compares closed boxes exactly, so boxes that touch go on to the
// predicate. The answer is the predicate's in every case; in the triangulator's intersection
// guard, where most tested pairs are triangles of one fan around a front vertex, it settles
// about 98% of the segment/triangle tests (armadillo) with six comparisons instead of two to
// five orientation determinants.
template <class Pred, std::size_t M>
struct Bbox_prefiltered {
  typedef bool result_type;
  Pred pred;
  template <class... Points>
  bool operator()(const Points&... p) const {
    static_assert(M < sizeof...(Points), "two objects");
    const CGAL::Bbox_3 boxes[] = {p.bbox()...};
    CGAL::Bbox_3 first, second;
    for (std::size_t i = 0; i < sizeof...(Points); ++i)
      (i < M ? first : second) += boxes[i];
    if (!CGAL::do_overlap(first, second))
      return false;
    return pred(p...);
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
} // namespace internal

/// \ingroup PkgAdvancingFrontMeshingRef
/// The exact predicates for a kernel `K` with double coordinates: `Pred<K>` wrapped in
/// `CGAL::Filtered_predicate` (interval arithmetic, then exact arithmetic). When `K` already
/// has filtered predicates (`K::Has_filtered_predicates` is true, e.g. `Epick`), `Pred<K>` is
/// used directly: it is composed only of `K`'s own filtered predicates (`Orientation_3`,
/// `Angle_3`, `Do_intersect_3`), which add a static (semi-static error bound) filter in front
/// of the interval and exact stages, so the decision is equally exact and about twice as fast.
///
/// The four intersection predicates first compare the bounding boxes of their two objects
/// (exactly: disjoint boxes mean disjoint objects) and evaluate the predicate only for boxes
/// that overlap or touch; the answers are those of the predicates themselves.
template <class K, bool direct = K::Has_filtered_predicates>
struct Exact_predicates {
  internal::Bbox_prefiltered<typename internal::Filtered<K, Triangle_fence_intersection>::type, 3>
      triangle_fence_intersection;
  internal::Bbox_prefiltered<typename internal::Filtered<K, Segment_fence_intersection>::type, 2>
      segment_fence_intersection;
  internal::Bbox_prefiltered<typename internal::Filtered<K, Segment_triangle_intersection>::type,
                             2>
      segment_triangle_intersection;
  internal::Bbox_prefiltered<typename internal::Filtered<K, Triangle_triangle_intersection>::type,
                             3>
      triangle_triangle_intersection;
  typename internal::Filtered<K, Sector_contains>::type sector_contains;
  typename internal::Filtered<K, Positive_triangle>::type positive_triangle;
};

template <class K>
struct Exact_predicates<K, true> {
  internal::Bbox_prefiltered<Triangle_fence_intersection<K>, 3> triangle_fence_intersection;
  internal::Bbox_prefiltered<Segment_fence_intersection<K>, 2> segment_fence_intersection;
  internal::Bbox_prefiltered<Segment_triangle_intersection<K>, 2> segment_triangle_intersection;
  internal::Bbox_prefiltered<Triangle_triangle_intersection<K>, 3> triangle_triangle_intersection;
  Sector_contains<K> sector_contains;
  Positive_triangle<K> positive_triangle;
};

} // namespace predicates
} // namespace Advancing_front_meshing
} // namespace CGAL

#endif
