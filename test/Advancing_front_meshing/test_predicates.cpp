// Copyright (c) 2026 The Advancing_front_meshing project.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s): The Advancing_front_meshing team
//
// The triangulator's topological predicates on near-degenerate configurations: the filtered
// predicates (direct Epick path and the Filtered_predicate wrapper used for kernels without
// filtered predicates) must agree with an evaluation in exact rational arithmetic, on the same
// double inputs, in every case. A naive double evaluation is run alongside to show the
// configurations are really degenerate enough to fool floating point. The intersection
// predicates start with an exact comparison of bounding boxes: boxes that only touch must still
// go on to the predicate (the bbox cases below fail for a strict comparison).

#include <CGAL/Advancing_front_meshing/internal/Triangle_mesh_error_bound.h>
#include <CGAL/Advancing_front_meshing/predicates.h>
#include <CGAL/Cartesian_converter.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Exact_rational.h>
#include <CGAL/Simple_cartesian.h>
#include <CGAL/Surface_mesh.h>

#include <cmath>
#include <iostream>
#include <random>

namespace AP = CGAL::Advancing_front_meshing::predicates;
typedef CGAL::Epick K;
typedef CGAL::Simple_cartesian<double> DK; // no filtered predicates: Filtered_predicate wrapper
typedef CGAL::Simple_cartesian<CGAL::Exact_rational> QK;
typedef K::Point_3 P;

static int failures = 0;
static long checks = 0, naive_wrong = 0;

static QK::Point_3 q(const P& p) { return CGAL::Cartesian_converter<K, QK>()(p); }
static DK::Point_3 d(const P& p) { return DK::Point_3(p.x(), p.y(), p.z()); }

template <class A, class B>
void expect(const char* what, A got, B exact, bool naive) {
  ++checks;
  if (naive != static_cast<bool>(exact))
    ++naive_wrong;
  if (static_cast<bool>(got) != static_cast<bool>(exact)) {
    ++failures;
    if (failures < 20)
      std::cerr << "FAIL " << what << ": filtered " << got << " exact " << exact << "\n";
  }
}

// The certified distance bound remesh() reports (internal/Triangle_mesh_error_bound.h), on
// exact answers: a unit square A at z = 0 (two triangles) and a pyramid B over the same square
// with its apex at (0.5, 0.5, -h). The distance from A to B is largest at the centre of A,
// 0.5 h / sqrt(h^2 + 0.25), where no vertex of A is (all four lie on B): a bound from the
// vertices alone fails; from B to A it is h, at the apex.
static void test_certified_distance() {
  typedef CGAL::Surface_mesh<P> Mesh;
  typedef CGAL::AABB_face_graph_triangle_primitive<Mesh> Primitive;
  typedef CGAL::AABB_tree<CGAL::AABB_traits<K, Primitive>> Tree;
  namespace AI = CGAL::Advancing_front_meshing::internal;
  const double h = 0.2, centre = 0.5 * h / std::sqrt(h * h + 0.25);
  Mesh a, b;
  {
    const auto v0 = a.add_vertex(P(0, 0, 0)), v1 = a.add_vertex(P(1, 0, 0)),
               v2 = a.add_vertex(P(1, 1, 0)), v3 = a.add_vertex(P(0, 1, 0));
    a.add_face(v0, v1, v2);
    a.add_face(v0, v2, v3);
    const auto w0 = b.add_vertex(P(0, 0, 0)), w1 = b.add_vertex(P(1, 0, 0)),
               w2 = b.add_vertex(P(1, 1, 0)), w3 = b.add_vertex(P(0, 1, 0)),
               c = b.add_vertex(P(0.5, 0.5, -h));
    b.add_face(w0, w1, c);
    b.add_face(w1, w2, c);
    b.add_face(w2, w3, c);
    b.add_face(w3, w0, c);
  }
  Tree ta(faces(a).first, faces(a).second, a), tb(faces(b).first, faces(b).second, b);
  auto va = get(CGAL::vertex_point, a);
  auto vb = get(CGAL::vertex_point, b);
  auto na = [&](const P& p) { return ta.closest_point_and_primitive(p).second; };
  auto nb = [&](const P& p) { return tb.closest_point_and_primitive(p).second; };
  // certified at 1.01 x the exact distance: returns that limit; at 0.99 x: raised to within
  // 1% above the exact distance (never below it)
  const double r[4] = {AI::certify_one_sided_distance<K>(a, va, b, vb, nb, 1.01 * centre),
                       AI::certify_one_sided_distance<K>(a, va, b, vb, nb, 0.99 * centre),
                       AI::certify_one_sided_distance<K>(b, vb, a, va, na, 1.01 * h),
                       AI::certify_one_sided_distance<K>(b, vb, a, va, na, 0.99 * h)};
  if (r[0] != 1.01 * centre || !(r[1] >= centre && r[1] <= 1.0101 * centre) || r[2] != 1.01 * h ||
      !(r[3] >= h && r[3] <= 1.0101 * h)) {
    std::cerr << "FAIL certified one-sided distance: " << r[0] << " " << r[1] << " " << r[2]
              << " " << r[3] << " (exact " << centre << ", " << h << ")\n";
    ++failures;
  }
  // kept when certified, else raised to a certified bound within 1% of the distance
  const double kept = AI::error_bound_for_mesh_input<K>(b, vb, a, 0.25);
  const double raised = AI::error_bound_for_mesh_input<K>(b, vb, a, 0.1);
  if (kept != 0.25 || !(raised >= h && raised <= 1.0101 * h)) {
    std::cerr << "FAIL error_bound_for_mesh_input: " << kept << " (expected 0.25), " << raised
              << " (expected in [" << h << ", " << 1.0101 * h << "])\n";
    ++failures;
  }
  ++checks;
}

int main() {
  test_certified_distance();
  std::mt19937_64 rng(12345);
  std::uniform_real_distribution<double> U(-1, 1);
  AP::Exact_predicates<K> fast;  // direct (Epick's static + interval + exact filters)
  AP::Exact_predicates<DK> wrap; // Filtered_predicate<Pred<EK>, Pred<Interval>, ...>
  AP::Sector_contains<QK> sector_q;
  AP::Positive_triangle<QK> positive_q;
  AP::Triangle_fence_intersection<QK> tf_q;
  AP::Segment_fence_intersection<QK> sf_q;
  AP::Segment_triangle_intersection<QK> st_q;
  AP::Triangle_triangle_intersection<QK> tt_q;
  AP::Triangle_triangle_intersection<DK> tt_d;
  AP::Sector_contains<DK> sector_d;
  AP::Positive_triangle<DK> positive_d;
  AP::Triangle_fence_intersection<DK> tf_d;
  AP::Segment_fence_intersection<DK> sf_d;

  auto tiny = [&]() { return std::ldexp(U(rng), -50); };

  for (int it = 0; it < 4000; ++it) {
    // a point x almost on the line through a and b1 (near-collinear sector side) and almost
    // on the plane through a, the axis and b2
    const P a(U(rng), U(rng), U(rng));
    const P axis(a.x() + tiny(), a.y() + tiny(), a.z() + 1.0);
    const P b1(U(rng), U(rng), a.z() + tiny());
    const P b2(U(rng), U(rng), a.z() + tiny());
    const double t = std::abs(U(rng)) * 2;
    const P x(a.x() + t * (b1.x() - a.x()) + tiny(), a.y() + t * (b1.y() - a.y()) + tiny(),
              a.z() + tiny());
    expect("sector", fast.sector_contains(a, axis, b1, b2, x),
           sector_q(q(a), q(axis), q(b1), q(b2), q(x)),
           sector_d(d(a), d(axis), d(b1), d(b2), d(x)));
    expect("sector/wrap", wrap.sector_contains(d(a), d(axis), d(b1), d(b2), d(x)),
           sector_q(q(a), q(axis), q(b1), q(b2), q(x)),
           sector_d(d(a), d(axis), d(b1), d(b2), d(x)));
    // sides of the sector exactly collinear (a spike or a half turn)
    const P b3(2 * a.x() - b1.x(), 2 * a.y() - b1.y(), 2 * a.z() - b1.z());
    expect("sector/half", fast.sector_contains(a, axis, b1, b3, x),
           sector_q(q(a), q(axis), q(b1), q(b3), q(x)),
           sector_d(d(a), d(axis), d(b1), d(b3), d(x)));
    expect("sector/full", fast.sector_contains(a, axis, b1, b1, x),
           sector_q(q(a), q(axis), q(b1), q(b1), q(x)),
           sector_d(d(a), d(axis), d(b1), d(b1), d(x)));

    // nearly degenerate triangle orientation: c almost on the line ab
    const double s = U(rng);
    const P c(a.x() + s * (b1.x() - a.x()) + tiny(), a.y() + s * (b1.y() - a.y()) + tiny(),
              a.z() + s * (b1.z() - a.z()) + tiny());
    expect("positive", fast.positive_triangle(a, b1, c, axis),
           positive_q(q(a), q(b1), q(c), q(axis)), positive_d(d(a), d(b1), d(c), d(axis)));
    expect("positive/wrap", wrap.positive_triangle(d(a), d(b1), d(c), d(axis)),
           positive_q(q(a), q(b1), q(c), q(axis)), positive_d(d(a), d(b1), d(c), d(axis)));

    // a fence (vertical quad over u-w) grazed by a triangle: one triangle vertex almost on
    // the fence plane, inside its extent
    const P u(U(rng), U(rng), 0), w(U(rng), U(rng), 0);
    const double h = 0.1 + std::abs(U(rng));
    const P f0(u.x(), u.y(), -h), f1(w.x(), w.y(), -h), f2(w.x(), w.y(), h), f3(u.x(), u.y(), h);
    const double r = 0.05 + 0.9 * std::abs(U(rng));
    const P on(u.x() + r * (w.x() - u.x()) + tiny(), u.y() + r * (w.y() - u.y()) + tiny(),
               0.5 * h * U(rng));
    const double nx = -(w.y() - u.y()), ny = w.x() - u.x();
    const P t1(on.x() + nx, on.y() + ny, on.z() + 0.1 * U(rng));
    const P t2(on.x() + nx + 0.3 * U(rng), on.y() + ny + 0.3 * U(rng), on.z());
    expect("triangle/fence", fast.triangle_fence_intersection(on, t1, t2, f0, f1, f2, f3),
           tf_q(q(on), q(t1), q(t2), q(f0), q(f1), q(f2), q(f3)),
           tf_d(d(on), d(t1), d(t2), d(f0), d(f1), d(f2), d(f3)));
    expect("triangle/fence/wrap",
           wrap.triangle_fence_intersection(d(on), d(t1), d(t2), d(f0), d(f1), d(f2), d(f3)),
           tf_q(q(on), q(t1), q(t2), q(f0), q(f1), q(f2), q(f3)),
           tf_d(d(on), d(t1), d(t2), d(f0), d(f1), d(f2), d(f3)));
    expect("segment/fence", fast.segment_fence_intersection(on, t1, f0, f1, f2, f3),
           sf_q(q(on), q(t1), q(f0), q(f1), q(f2), q(f3)),
           sf_d(d(on), d(t1), d(f0), d(f1), d(f2), d(f3)));
    // a fence post grazing a triangle edge
    const P p0(on.x(), on.y(), -1), p1(on.x(), on.y(), 1);
    const P e0(u.x() - tiny(), u.y(), 0), e1(w.x(), w.y() + tiny(), 0);
    const P e2(u.x() + nx, u.y() + ny, tiny());
    expect("segment/triangle", fast.segment_triangle_intersection(p0, p1, e0, e1, e2),
           st_q(q(p0), q(p1), q(e0), q(e1), q(e2)), true);
    // two triangles grazing each other (the flip band's fold test): a vertex of the second
    // almost on the first, the second crossing its plane there
    const P g0(e0.x() + 0.3 * (e1.x() - e0.x()) + 0.3 * (e2.x() - e0.x()) + tiny(),
               e0.y() + 0.3 * (e1.y() - e0.y()) + 0.3 * (e2.y() - e0.y()) + tiny(), tiny());
    const P g1(g0.x() + 0.5 * U(rng), g0.y() + 0.5 * U(rng), 0.5 + std::abs(U(rng)));
    const P g2(g0.x() + 0.5 * U(rng), g0.y() + 0.5 * U(rng), 0.5 + std::abs(U(rng)));
    expect("triangle/triangle", fast.triangle_triangle_intersection(e0, e1, e2, g0, g1, g2),
           tt_q(q(e0), q(e1), q(e2), q(g0), q(g1), q(g2)),
           tt_d(d(e0), d(e1), d(e2), d(g0), d(g1), d(g2)));
    expect("triangle/triangle/wrap",
           wrap.triangle_triangle_intersection(d(e0), d(e1), d(e2), d(g0), d(g1), d(g2)),
           tt_q(q(e0), q(e1), q(e2), q(g0), q(g1), q(g2)),
           tt_d(d(e0), d(e1), d(e2), d(g0), d(g1), d(g2)));
  }

  // The exact bounding-box early-out in front of the intersection predicates (a segment or a
  // triangle whose box is disjoint from the other object's box cannot meet it): objects whose
  // boxes only touch, in one coordinate, at the touching point itself. A strict box comparison
  // would answer "disjoint" here, and the exact answer is "they meet". Perturbations by a few
  // ulps make the boxes disjoint (exact answer: no) or overlap slightly.
  for (int it = 0; it < 4000; ++it) {
    const P t0(U(rng), U(rng), U(rng)), t1(U(rng), U(rng), U(rng)), t2(U(rng), U(rng), U(rng));
    // the corner with the largest x, y or z (the box is touched in that coordinate only)
    const int axis = it % 3;
    const P* T[3] = {&t0, &t1, &t2};
    const P* cp = T[0];
    for (const P* c : T)
      if ((*c)[axis] > (*cp)[axis])
        cp = c;
    const P c = *cp;
    double dv[3] = {U(rng), U(rng), U(rng)};
    dv[axis] = 0.1 + std::abs(dv[axis]);
    const int ulps = (it / 3) % 3; // 0: exactly at the corner, 1: just outside, 2: just inside
    double s0[3] = {c.x(), c.y(), c.z()};
    if (ulps == 1)
      s0[axis] = std::nextafter(s0[axis], 2.0);
    if (ulps == 2)
      s0[axis] = std::nextafter(s0[axis], -2.0);
    const P a0(s0[0], s0[1], s0[2]), a1(s0[0] + dv[0], s0[1] + dv[1], s0[2] + dv[2]);
    const P a2(s0[0] + dv[1], s0[1] + dv[2], s0[2] + std::abs(dv[0]) * (axis == 2 ? 1 : -1));
    const bool naive_no = ulps == 1; // what a comparison of the boxes alone would say
    expect("bbox/segment/triangle", fast.segment_triangle_intersection(a0, a1, t0, t1, t2),
           st_q(q(a0), q(a1), q(t0), q(t1), q(t2)), !naive_no);
    expect("bbox/segment/triangle/wrap",
           wrap.segment_triangle_intersection(d(a0), d(a1), d(t0), d(t1), d(t2)),
           st_q(q(a0), q(a1), q(t0), q(t1), q(t2)), !naive_no);
    expect("bbox/triangle/segment", fast.segment_triangle_intersection(t1, t2, a0, a1, a2),
           st_q(q(t1), q(t2), q(a0), q(a1), q(a2)), !naive_no);
    if (!CGAL::collinear(a0, a1, a2) && !CGAL::collinear(t0, t1, t2)) {
      expect("bbox/triangle/triangle", fast.triangle_triangle_intersection(t0, t1, t2, a0, a1, a2),
             tt_q(q(t0), q(t1), q(t2), q(a0), q(a1), q(a2)), !naive_no);
      expect("bbox/triangle/triangle/wrap",
             wrap.triangle_triangle_intersection(d(t0), d(t1), d(t2), d(a0), d(a1), d(a2)),
             tt_q(q(t0), q(t1), q(t2), q(a0), q(a1), q(a2)), !naive_no);
    }
    // a fence quad (t0, t1, t1 + e, t0 + e) touched by the segment at its corner t1 or t0
    const P e(0.25 * U(rng), 0.25 * U(rng), 0.25 * U(rng));
    const P f0 = t0, f1 = t1, f2 = t1 + (e - CGAL::ORIGIN), f3 = t0 + (e - CGAL::ORIGIN);
    if (!CGAL::collinear(f0, f1, f2) && !CGAL::collinear(f0, f2, f3)) {
      expect("bbox/segment/fence", fast.segment_fence_intersection(a0, a1, f0, f1, f2, f3),
             sf_q(q(a0), q(a1), q(f0), q(f1), q(f2), q(f3)), !naive_no);
      expect("bbox/segment/fence/wrap",
             wrap.segment_fence_intersection(d(a0), d(a1), d(f0), d(f1), d(f2), d(f3)),
             sf_q(q(a0), q(a1), q(f0), q(f1), q(f2), q(f3)), !naive_no);
      if (!CGAL::collinear(a0, a1, a2)) {
        expect("bbox/triangle/fence", fast.triangle_fence_intersection(a0, a1, a2, f0, f1, f2, f3),
               tf_q(q(a0), q(a1), q(a2), q(f0), q(f1), q(f2), q(f3)), !naive_no);
        expect("bbox/triangle/fence/wrap",
               wrap.triangle_fence_intersection(d(a0), d(a1), d(a2), d(f0), d(f1), d(f2), d(f3)),
               tf_q(q(a0), q(a1), q(a2), q(f0), q(f1), q(f2), q(f3)), !naive_no);
      }
    }
  }
  // exactly touching boxes on exact inputs: a segment from the corner (1, 0, 0) outwards meets
  // the triangle there; moved one ulp outwards it does not
  {
    const P a(0, 0, 0), b(1, 0, 0), c(0, 1, 0);
    const bool touch = fast.segment_triangle_intersection(P(1, 0, 0), P(2, -1, 1), a, b, c) &&
                       wrap.segment_triangle_intersection(d(P(1, 0, 0)), d(P(2, -1, 1)), d(a),
                                                          d(b), d(c)) &&
                       fast.triangle_triangle_intersection(a, b, c, P(1, 0, 0), P(2, -1, 1),
                                                           P(2, 0, -1));
    const P b1(std::nextafter(1.0, 2.0), 0, 0);
    const bool apart = fast.segment_triangle_intersection(b1, P(2, -1, 1), a, b, c) ||
                       fast.triangle_triangle_intersection(a, b, c, b1, P(2, -1, 1), P(2, 0, -1));
    if (!touch || apart) {
      std::cerr << "FAIL exact answers of the bbox early-out (touching " << touch << ", apart "
                << apart << ")\n";
      ++failures;
    }
  }

  // exact answers on exactly representable configurations
  const P o(0, 0, 0), z(0, 0, 1), ex(1, 0, 0), ey(0, 1, 0);
  if (!fast.sector_contains(o, z, ex, ey, P(1, 1, 0)) ||
      fast.sector_contains(o, z, ex, ey, P(-1, 1, 0)) ||
      !fast.sector_contains(o, z, ey, ex, P(-1, 1, 0)) ||         // reflex sector
      fast.sector_contains(o, z, ex, ey, P(2, 0, 0)) ||           // on a side: not strictly inside
      !fast.sector_contains(o, z, ex, P(-1, 0, 0), P(0, 1, 0)) || // half turn
      fast.sector_contains(o, z, ex, P(-1, 0, 0), P(0, -1, 0)) ||
      !fast.sector_contains(o, z, ex, ex, P(0, -1, 0))) { // full turn (spike)
    std::cerr << "FAIL exact sector answers\n";
    ++failures;
  }
  if (!fast.triangle_fence_intersection(P(0, 0, 0), P(1, 0, 0), P(0, 1, 0), P(0.5, 0, -1),
                                        P(0.5, 2, -1), P(0.5, 2, 1), P(0.5, 0, 1)) ||
      fast.triangle_fence_intersection(P(0, 0, 0), P(1, 0, 0), P(0, 1, 0), P(0.6, 0.6, -1),
                                       P(2, 2, -1), P(2, 2, 1), P(0.6, 0.6, 1)) ||
      !fast.triangle_fence_intersection(P(0, 0, 0), P(1, 0, 0), P(0, 1, 0), P(0.5, 0.5, -1),
                                        P(2, 2, -1), P(2, 2, 1), P(0.5, 0.5, 1))) { // touching
    std::cerr << "FAIL exact fence answers\n";
    ++failures;
  }
  if (!fast.triangle_triangle_intersection(P(0, 0, 0), P(1, 0, 0), P(0, 1, 0), P(0.25, 0.25, -1),
                                           P(0.25, 0.25, 1), P(2, 2, 0)) || // pierced
      fast.triangle_triangle_intersection(P(0, 0, 0), P(1, 0, 0), P(0, 1, 0), P(0.6, 0.6, -1),
                                          P(0.6, 0.6, 1), P(2, 2, 0)) || // beyond the edge
      !fast.triangle_triangle_intersection(P(0, 0, 0), P(1, 0, 0), P(0, 1, 0), P(0.5, 0.5, 0),
                                           P(1, 1, 1), P(1, 1, -1))) { // touching the edge
    std::cerr << "FAIL exact triangle/triangle answers\n";
    ++failures;
  }

  std::cout << "predicate checks: " << checks << ", disagreements with exact: " << failures
            << ", naive double evaluation wrong in " << naive_wrong << " cases\n";
  if (naive_wrong == 0) {
    std::cerr << "FAIL the configurations are not degenerate enough to test the filters\n";
    ++failures;
  }
  return failures == 0 ? 0 : 1;
}
