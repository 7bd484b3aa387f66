// Copyright (c) 2026 The Advancing_front_meshing project.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s): The Advancing_front_meshing team

#ifndef CGAL_ADVANCING_FRONT_MESHING_EDGE_FLIP_BAND_H
#define CGAL_ADVANCING_FRONT_MESHING_EDGE_FLIP_BAND_H

#include <CGAL/Advancing_front_meshing/Meshing_error.h>
#include <CGAL/Advancing_front_meshing/internal/Polygon_triangulation.h>
#include <CGAL/Advancing_front_meshing/predicates.h>

#include <CGAL/assertions.h>
#include <CGAL/number_type_config.h>
#include <CGAL/number_utils.h>

#include <boost/container/small_vector.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <unordered_map>
#include <vector>

namespace CGAL {
namespace Advancing_front_meshing {

/*!
\ingroup PkgAdvancingFrontMeshingRef

\brief An output controller, model of `AdvancingFrontOutput`, that improves the worst triangles
with edge flips in a band behind the advancing fronts (Section 4.5 of the reference, after the
"virtual front" of Silva and Mitchell) and passes the result on to another output controller.

Vertices are passed on to `next` immediately. Triangles are kept until they can no longer
change. A vertex is <em>processed</em> once it and all its neighbors are finalized: then no
front can reach it or its neighbors any more, its umbrella is final, and the greedy flips
below are done around it. A triangle is passed on (`next.add_triangle()`) once its three
vertices are processed, and a vertex is finalized in `next` once it is processed and all its
triangles were passed on. The band held in memory is therefore made of the triangles within
about two rings of the fronts.

Around a processed vertex `w`, an interior edge `wx` with the triangles `(w,x,a)` and `(x,w,b)`
is replaced by `ab` if
- the smallest angle of the two new triangles exceeds the smallest angle of the two old ones by
  more than 0.001 radian (the main objective; the margin prevents cycling),
- `ab` is not already an edge (the mesh stays manifold),
- the normal of each new triangle is not opposed to the normals of the two old triangles
  (positive dot product; Section 4.5), and deviates by less than `max_normal_angle` from the
  normals given to `add_vertex()` at its three vertices (this rejects folds, non-convex
  quadrilaterals, and flips across sharp creases).
  With a projection (the constructor with `project`), a flip that repairs a poor pair (smallest
  angle below 20 degrees) and fails only the vertex-normal test, as at sharp tips and thin folds
  where the vertex normals disagree with each other, is accepted if each new triangle deviates
  by less than `max_normal_angle` from the surface normal at the projection of its centroid, is
  not opposed to its vertex normals, and its centroid is at most 5% of its longest edge farther
  from the surface than the farther old centroid (the a-priori error bound of a triangle at
  rho = 0.5 is 8.4% of its longest edge, eq. 4.14).

The edge of the worst pair of triangles is flipped first, until no edge of `w` qualifies.
Since every flip increases the smallest angle of the triangles it replaces, the smallest angle of
the mesh never decreases. Why processing waits until the neighbors are finalized: the new edge
`ab` joins two finalized vertices, so the fronts can never create it again.

The band assumes a smooth surface. A flip can only create an edge `ab` whose vertex normals are
less than `2 * max_normal_angle` apart, so creases sharper than that are kept; smoother creases
may be crossed. The default, 45 degrees, is looser than the deviation between triangle and
vertex normals on a mesh of bounded approximation error, and rejects the flips across sharp
features that the test of the reference alone (positive dot products, i.e. 90 degrees) lets
through: streaming CGAL's `fandisk.off` with area-weighted vertex normals, 39 of its 722 sharp
(30 degree) edges were flipped away at 90 degrees, none at 45; on `fandisk_large.off`, 4 of
1883 at 45 degrees. Lower `max_normal_angle` or disable the band for surfaces with features.

The memory used is proportional to the size of the band (hash maps keyed by the stream index;
emitted triangles and finished vertices are erased).

\tparam NextOutput a model of `AdvancingFrontOutput`, that accepts `GeomTraits::Point_3` and
        `GeomTraits::Vector_3` in `add_vertex()`
\tparam GeomTraits a model of `Kernel`

\cgalModels `AdvancingFrontOutput`

\sa `Polygon_mesh_output`
\sa `Sma_stream_output`
*/
template <class NextOutput, class GeomTraits>
class Edge_flip_band {
public:
  /// \name Types
  /// @{
  /// point type
  typedef typename GeomTraits::Point_3 Point_3;
  /// vector type
  typedef typename GeomTraits::Vector_3 Vector_3;
  /// @}

  /// \name Creation
  /// @{
  /// passes the (improved) mesh on to `next`. If `enabled` is `false`, every call is forwarded
  /// unchanged. `max_normal_angle` (radians, in \f$(0,\pi/2]\f$) is the largest angle allowed
  /// between the normal of a triangle created by a flip and the normals of its vertices.
  /// \throws Meshing_error (`Error_code::INVALID_PARAMETER`) if `max_normal_angle` is out of range.
  explicit Edge_flip_band(NextOutput& next, bool enabled = true,
                          double max_normal_angle = 0.25 * CGAL_PI)
      : next_(next), enabled_(enabled), cos_max_normal_angle_(std::cos(max_normal_angle)) {
    if (!(max_normal_angle > 0 && max_normal_angle <= 0.5 * CGAL_PI + 1e-12))
      throw Meshing_error(Error_code::INVALID_PARAMETER,
                          "Edge_flip_band: max_normal_angle must be in (0, pi/2]");
    if (enabled_) {
      slot_of_.reserve(4096);
      vertices_.reserve(4096);
      triangles_.reserve(8192);
    }
  }
  /// also relocates vertices: as `Edge_flip_band(next, true, max_normal_angle)`, and in addition
  /// each processed interior vertex whose umbrella has a smallest angle below 30 degrees is
  /// moved towards the centroid of its neighbors and projected back onto the surface with
  /// `project(p, q, n)` (which writes the surface point `q` and the unit normal `n` there and
  /// returns `false` on failure), if that raises the smallest angle of its umbrella and passes
  /// the normal tests of the flips. Vertices are then passed on to `next` once processed, in
  /// that order and renumbered consecutively from 0 (their final positions are only known
  /// then).
  typedef std::function<bool(const std::array<double, 3>&, std::array<double, 3>&,
                             std::array<double, 3>&)>
      Projection;
  Edge_flip_band(NextOutput& next, Projection project, double max_normal_angle = 0.25 * CGAL_PI)
      : Edge_flip_band(next, true, max_normal_angle) {
    project_ = std::move(project);
    relocate_ = static_cast<bool>(project_);
  }
  /// also repairs the poor umbrellas left by the flips and relocations (only with a projection,
  /// off by default): a processed interior vertex whose umbrella has a smallest angle below 20
  /// degrees is removed if it has valence 3 (its three triangles become one), or else collapsed
  /// onto the neighbor at the other end of the shortest edge of one of its poor triangles (the
  /// link condition holds, the triangles of the vertex are attached to that neighbor), if that
  /// raises the smallest angle of the triangles involved by the margin, and each new triangle
  /// passes the normal test against the triangle it replaces and, against the surface normal at
  /// the projection of its centroid, the `max_normal_angle` test, with its centroid at most 5%
  /// of its longest edge farther from the surface than the farthest old centroid. No vertex is
  /// moved or created: the vertices and triangles passed on are fewer than those received (see
  /// `number_of_removals()` and `number_of_collapses()`).
  /// Before that, a cap pair is repaired: if the vertex is the apex of a poor triangle whose
  /// longest edge `AB` has the triangle `(B, A, d)` on its other side (as at thin folds, sharp
  /// creases and claw tips, where no flip helps), both triangles are removed and the two apexes
  /// become one vertex, at the projection of their midpoint or at one of them (link condition,
  /// exact orientation of every new triangle against the one it replaces, the normal tests
  /// above, where the surface-normal test allows no more deviation than the worst old triangle;
  /// see `number_of_merges()`). The processing of an apex whose other apex is not finalized yet
  /// waits for it once. Before everything else, a fold is repaired: if the vertex is a corner of
  /// a triangle whose normal is not within 90 degrees of the vertex normals at two of its corners
  /// (left by a forced closing of a front that had no fold-free triangulation, as around a spike
  /// thinner than the minimum edge length), the vertex is removed and its link is triangulated
  /// again by the max-min angle triangulation whose triangles face like the vertex normals at
  /// their corners and like the surface normal at the projection of their centroid, with their
  /// centroids at most 5% of their longest edge farther from the surface than the farthest old
  /// centroid, without creating an existing edge (see `number_of_fold_removals()`).
  /// Flips, relocations, merges and fold repairs are refused when a new triangle would meet a
  /// triangle of the band around it (exact predicates), as the other sheet of a thin fold.
  void set_vertex_removal(bool b) { remove_ = b && relocate_; }
  /// @}

  /// \name Output controller
  /// @{
  /// stores the vertex and passes it on to `next` immediately (when vertices are not
  /// relocated).
  /// \throws Meshing_error (`Error_code::INVALID_INPUT`) if `i` is not the number of vertices
  /// received so far.
  void add_vertex(std::size_t i, const Point_3& p, const Vector_3& n) {
    if (enabled_) {
      if (i != number_of_vertices_)
        throw Meshing_error(Error_code::INVALID_INPUT,
                            "Edge_flip_band: vertex indices must be consecutive from 0");
      Index s = new_vertex_slot();
      Vertex& v = vertices_[s];
      v.id = i;
      v.deferred = false;
      v.waiters.clear();
      v.p = {CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z())};
      v.n = unit({CGAL::to_double(n.x()), CGAL::to_double(n.y()), CGAL::to_double(n.z())});
      slot_of_.emplace(i, s);
      ++number_of_vertices_;
      if (relocate_)
        return; // passed on once processed
    }
    next_.add_vertex(i, p, n);
  }

  /// stores the triangle `(i, j, k)` in the band.
  /// \throws Meshing_error (`Error_code::INVALID_INPUT`) if an index is not a vertex received and
  /// not yet finalized, or if two indices are equal.
  void add_triangle(std::size_t i, std::size_t j, std::size_t k) {
    if (!enabled_) {
      next_.add_triangle(i, j, k);
      return;
    }
    const std::array<Index, 3> s = {live_slot(i), live_slot(j), live_slot(k)};
    if (s[0] == s[1] || s[1] == s[2] || s[2] == s[0])
      throw Meshing_error(Error_code::INVALID_INPUT,
                          "Edge_flip_band: degenerate triangle (repeated vertex)");
    Index t = new_triangle_slot();
    triangles_[t].v = s;
    triangles_[t].quality =
        min_angle_quality(vertices_[s[0]].p, vertices_[s[1]].p, vertices_[s[2]].p);
    for (int c = 0; c < 3; ++c) {
      vertices_[s[c]].tris.push_back(t);
      add_edge(s[c], s[(c + 1) % 3]);
    }
    ++band_size_;
    maximum_band_size_ = (std::max)(maximum_band_size_, band_size_);
  }

  /// marks `i` finalized, processes the vertices that became ready and passes on what can no
  /// longer change.
  /// \throws Meshing_error (`Error_code::INVALID_INPUT`) if `i` is not a vertex received and not
  /// yet finalized.
  void finalize_vertex(std::size_t i) {
    if (!enabled_) {
      next_.finalize_vertex(i);
      return;
    }
    const Index s = live_slot(i);
    Vertex& v = vertices_[s];
    v.finalized = true;
    ready_.clear();
    if (v.unfinalized_neighbors == 0)
      ready_.push_back(s);
    for (Index u : v.nbrs) {
      Vertex& nu = vertices_[u];
      CGAL_assertion(nu.unfinalized_neighbors > 0);
      if (--nu.unfinalized_neighbors == 0 && nu.finalized)
        ready_.push_back(u);
    }
    // the vertices whose processing waited for this one (see process())
    for (const auto& wt : v.waiters) {
      const Vertex& x = vertices_[wt.first];
      if (x.id == wt.second && x.finalized && !x.processed && x.unfinalized_neighbors == 0)
        ready_.push_back(wt.first);
    }
    v.waiters.clear();
    for (Index r : ready_)
      process(r);
  }

  /// finalizes the vertices that were not finalized (none if the stream respected
  /// `AdvancingFrontOutput`), passes everything on and calls `next.finish()`.
  void finish() {
    if (enabled_) {
      std::vector<std::size_t> left;
      for (const auto& e : slot_of_)
        if (!vertices_[e.second].finalized)
          left.push_back(e.first);
      std::sort(left.begin(), left.end());
      for (std::size_t i : left)
        finalize_vertex(i);
      CGAL_assertion(slot_of_.empty());
      CGAL_assertion(band_size_ == 0);
    }
    next_.finish();
  }
  /// @}

  /// \name Statistics
  /// @{
  /// number of edge flips performed so far
  std::size_t number_of_flips() const { return number_of_flips_; }
  /// number of vertices relocated so far
  std::size_t number_of_relocations() const { return number_of_relocations_; }
  /// number of interior vertices of valence 3 removed so far (their three triangles became one)
  std::size_t number_of_removals() const { return number_of_removals_; }
  /// number of edges collapsed so far (a vertex merged into a neighbor)
  std::size_t number_of_collapses() const { return number_of_collapses_; }
  /// number of cap pairs removed so far by merging their two apexes (see `set_vertex_removal()`)
  std::size_t number_of_merges() const { return number_of_merges_; }
  /// number of vertices of folded triangles removed so far (see `set_vertex_removal()`)
  std::size_t number_of_fold_removals() const { return number_of_fold_removals_; }
  /// number of triangles held in the band now
  std::size_t band_size() const { return band_size_; }
  /// largest number of triangles held in the band at once
  std::size_t maximum_band_size() const { return maximum_band_size_; }
  /// whether flips are enabled
  bool is_enabled() const { return enabled_; }
  /// @}

private:
  typedef std::uint32_t Index;
  typedef std::array<double, 3> Vec;

  struct Vertex {
    std::size_t id = 0;
    Vec p{}, n{};
    boost::container::small_vector<Index, 8> tris; // triangles in the band
    boost::container::small_vector<Index, 8> nbrs; // adjacent vertices (band or emitted edges)
    Index unfinalized_neighbors = 0;
    std::size_t out = 0; // index given to `next`
    unsigned queued = 0; // stamp of the flip work list
    // vertices (slot, stream index) whose processing waits for this one to be finalized
    boost::container::small_vector<std::pair<Index, std::size_t>, 1> waiters;
    bool deferred = false; // the processing of this vertex waited once
    bool finalized = false;
    bool processed = false;
  };
  struct Triangle {
    std::array<Index, 3> v{};
    double quality = 0; // sin^2 of the smallest angle (see min_angle_quality())
    bool alive = false;
  };

  // --- geometry in double precision ---------------------------------------------------------
  static Vec sub(const Vec& a, const Vec& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
  static double dot(const Vec& a, const Vec& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
  static Vec cross(const Vec& a, const Vec& b) {
    return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
  }
  static Vec unit(const Vec& a) {
    const double l = std::sqrt(dot(a, a));
    return l > 0 ? Vec{a[0] / l, a[1] / l, a[2] / l} : Vec{0, 0, 0};
  }
  // sin^2 of the smallest angle of the triangle (p, q, r), the angle opposite its shortest edge.
  // The smallest angle is at most 60 degrees, where sin^2 is increasing: comparing this value
  // compares the smallest angles, without trigonometric functions. 0 if degenerate.
  static double min_angle_quality(const Vec& p, const Vec& q, const Vec& r) {
    const Vec pq = sub(q, p), qr = sub(r, q), rp = sub(p, r);
    const double lp = dot(qr, qr), lq = dot(rp, rp), lr = dot(pq, pq);
    // the two edges at the vertex opposite the shortest edge, and their squared lengths
    double l1, l2;
    if (lp <= lq && lp <= lr) {
      l1 = lr;
      l2 = lq;
    } else if (lq <= lr) {
      l1 = lp;
      l2 = lr;
    } else {
      l1 = lq;
      l2 = lp;
    }
    const Vec c = cross(pq, qr); // twice the area, whichever pair of edges
    const double d = l1 * l2;
    return d > 0 ? dot(c, c) / d : 0.;
  }
  static double angle_of_quality(double q) {
    return std::asin(std::sqrt((std::min)(1., (std::max)(0., q))));
  }
  static Vec normal(const Vec& p, const Vec& q, const Vec& r) {
    return unit(cross(sub(q, p), sub(r, p)));
  }

  // --- storage --------------------------------------------------------------------------------
  Index new_vertex_slot() {
    if (!free_vertices_.empty()) {
      Index s = free_vertices_.back();
      free_vertices_.pop_back();
      return s;
    }
    vertices_.emplace_back();
    return static_cast<Index>(vertices_.size() - 1);
  }
  Index new_triangle_slot() {
    Index t;
    if (!free_triangles_.empty()) {
      t = free_triangles_.back();
      free_triangles_.pop_back();
    } else {
      triangles_.emplace_back();
      t = static_cast<Index>(triangles_.size() - 1);
    }
    triangles_[t].alive = true;
    return t;
  }
  Index live_slot(std::size_t i) const {
    auto it = slot_of_.find(i);
    if (it == slot_of_.end() || vertices_[it->second].finalized)
      throw Meshing_error(Error_code::INVALID_INPUT,
                          "Edge_flip_band: use of an unknown or finalized vertex");
    return it->second;
  }
  static bool contains(const boost::container::small_vector<Index, 8>& c, Index x) {
    return std::find(c.begin(), c.end(), x) != c.end();
  }
  static void erase_value(boost::container::small_vector<Index, 8>& c, Index x) {
    auto it = std::find(c.begin(), c.end(), x);
    CGAL_assertion(it != c.end());
    *it = c.back();
    c.pop_back();
  }
  void add_edge(Index a, Index b) {
    Vertex& va = vertices_[a];
    if (contains(va.nbrs, b))
      return;
    Vertex& vb = vertices_[b];
    va.nbrs.push_back(b);
    vb.nbrs.push_back(a);
    if (!vb.finalized)
      ++va.unfinalized_neighbors;
    if (!va.finalized)
      ++vb.unfinalized_neighbors;
  }

  // --- the band -------------------------------------------------------------------------------
  void process(Index s) {
    // a vertex merged away by merge_apexes() while waiting in the ready list is not finalized
    if (vertices_[s].processed || !vertices_[s].finalized)
      return;
    // the apex of a cap whose other apex is not finalized yet: wait for it (once), so that
    // merge_apexes() may move either
    Index d;
    if (remove_ && !vertices_[s].deferred && pending_apex(s, d)) {
      vertices_[s].deferred = true;
      vertices_[d].waiters.push_back({s, vertices_[s].id});
      return;
    }
    created_.clear();
    vertices_[s].processed = true;
    flip_from(s);
    if (relocate_ && relocate(s))
      flip_from(s);
    // a cap pair is merged first (the collapse onto an existing neighbor would leave the other
    // cap of the pair), then a poor umbrella is removed or collapsed
    int merged = remove_fold_vertex(s) ? 2 : 0;
    if (merged == 0)
      merged = merge_apexes(s);
    if (merged == 0 && remove_or_collapse(s))
      merged = 2;
    if (merged == 1) { // s stays (maybe moved): improve around the changed triangles
      ++stamp_;
      work_.clear();
      for (std::size_t k = 0; k < created_.size(); ++k)
        for (Index u : triangles_[created_[k]].v)
          enqueue(u);
      for (std::size_t k = 0; k < work_.size() && k < 64; ++k)
        flip_around(work_[k]);
    }
    if (merged == 2) {
      // s is gone: improve around the vertices of the changed triangles, then emit them
      ++stamp_;
      work_.clear();
      for (std::size_t k = 0; k < created_.size(); ++k)
        for (Index u : triangles_[created_[k]].v)
          enqueue(u);
      for (std::size_t k = 0; k < work_.size() && k < 64; ++k)
        flip_around(work_[k]);
      scratch_.assign(created_.begin(), created_.end());
      for (Index t : scratch_)
        try_emit(t);
      return;
    }
    Vertex& w = vertices_[s];
    if (relocate_) {
      w.out = number_forwarded_++;
      next_.add_vertex(w.out, Point_3(w.p[0], w.p[1], w.p[2]), Vector_3(w.n[0], w.n[1], w.n[2]));
    } else {
      w.out = w.id;
    }
    if (w.tris.empty()) {
      release(s);
      return;
    }
    scratch_.assign(w.tris.begin(), w.tris.end());
    scratch_.insert(scratch_.end(), created_.begin(), created_.end());
    for (Index t : scratch_)
      try_emit(t);
  }

  // Greedy flips around `s`, then around every processed vertex whose umbrella they changed
  // (the flips around one vertex change the umbrellas of its neighbors, which may then admit
  // improving flips of their own). Every flip raises the smallest angle of the pair of triangles
  // it replaces by the margin, so this terminates; the cap is a safeguard.
  void flip_from(Index s) {
    ++stamp_;
    work_.clear();
    work_.push_back(s);
    vertices_[s].queued = stamp_;
    for (std::size_t k = 0; k < work_.size() && k < 64; ++k)
      flip_around(work_[k]);
  }
  void enqueue(Index v) {
    Vertex& x = vertices_[v];
    if (x.processed && x.queued != stamp_) {
      x.queued = stamp_;
      work_.push_back(v);
    }
  }

  // Moves the interior vertex `s` (whose umbrella is final) towards the centroid of its ring,
  // projected onto the surface, if that raises the smallest angle of the umbrella.
  bool relocate(Index s) {
    Vertex& w = vertices_[s];
    const std::size_t m = w.tris.size();
    if (m < 3)
      return false;
    double old_q = 1;
    for (Index t : w.tris)
      old_q = (std::min)(old_q, triangles_[t].quality);
    if (!(old_q < relocation_threshold))
      return false;
    // closed umbrella: every `next` is the `prev` of exactly one other corner
    build_umbrella(s);
    Vec c{0, 0, 0};
    for (const Corner& k : umbrella_) {
      std::size_t matches = 0;
      for (const Corner& l : umbrella_)
        if (l.prev == k.next)
          ++matches;
      if (matches != 1)
        return false; // border or non-manifold vertex: stays
      const Vec& q = vertices_[k.next].p;
      c = {c[0] + q[0], c[1] + q[1], c[2] + q[2]};
    }
    c = {c[0] / m, c[1] / m, c[2] / m};
    const Vec p0 = w.p, n0 = w.n;
    const double old_angle = angle_of_quality(old_q);
    for (double step : {1.0, 0.5, 0.25}) {
      const Vec target{p0[0] + step * (c[0] - p0[0]), p0[1] + step * (c[1] - p0[1]),
                       p0[2] + step * (c[2] - p0[2])};
      Vec q, n;
      if (!project_(target, q, n))
        continue;
      n = unit(n);
      if (!(dot(n, n) > 0) || !(dot(n, n0) > cos_max_normal_angle_))
        continue;
      double new_q = 1;
      bool ok = true;
      for (const Corner& k : umbrella_) {
        const Vec& a = vertices_[k.next].p;
        const Vec& b = vertices_[k.prev].p;
        const Vec mo = normal(p0, a, b), mn = normal(q, a, b);
        if (!(dot(mn, mo) > 0) || !(dot(mn, n) > cos_max_normal_angle_) ||
            !(dot(mn, vertices_[k.next].n) > cos_max_normal_angle_) ||
            !(dot(mn, vertices_[k.prev].n) > cos_max_normal_angle_)) {
          ok = false;
          break;
        }
        new_q = (std::min)(new_q, min_angle_quality(q, a, b));
      }
      if (!ok || !(angle_of_quality(new_q) > old_angle + angle_margin))
        continue;
      // at thin folds the other sheet may be within reach
      if (crosses_band(q, s, s, no_index, no_index, false))
        continue;
      w.p = q;
      w.n = n;
      for (const Corner& k : umbrella_)
        triangles_[k.t].quality = min_angle_quality(q, vertices_[k.next].p, vertices_[k.prev].p);
      ++number_of_relocations_;
      return true;
    }
    return false;
  }

  void try_emit(Index t) {
    Triangle& tr = triangles_[t];
    if (!tr.alive)
      return;
    const std::array<Index, 3> s = tr.v;
    for (int c = 0; c < 3; ++c)
      if (!vertices_[s[c]].processed)
        return;
    next_.add_triangle(vertices_[s[0]].out, vertices_[s[1]].out, vertices_[s[2]].out);
    tr.alive = false;
    free_triangles_.push_back(t);
    --band_size_;
    for (int c = 0; c < 3; ++c)
      erase_value(vertices_[s[c]].tris, t);
    for (int c = 0; c < 3; ++c)
      if (vertices_[s[c]].tris.empty())
        release(s[c]);
  }

  // the vertex is processed and has no triangle left: finalize it downstream and forget it
  void release(Index s) {
    Vertex& v = vertices_[s];
    CGAL_assertion(v.processed && v.tris.empty());
    next_.finalize_vertex(v.out);
    for (Index u : v.nbrs)
      erase_value(vertices_[u].nbrs, s);
    slot_of_.erase(v.id);
    v.nbrs.clear();
    v.finalized = v.processed = false;
    v.unfinalized_neighbors = 0;
    free_vertices_.push_back(s);
  }

  struct Candidate {
    Index t1, t2, x, a, b;
    double old_angle, q1, q2;
  };

  // corners of the triangles around the vertex being processed: (triangle, next, previous)
  struct Corner {
    Index t, next, prev;
  };

  // finds the flip of the edge (w, x) = (w, umbrella_[i].next) if it is allowed and improves
  // the smallest angle
  bool evaluate(Index w, std::size_t i, Candidate& cand) const {
    const Index x = umbrella_[i].next;
    std::size_t j = umbrella_.size();
    for (std::size_t k = 0; k < umbrella_.size(); ++k) {
      if (k != i && umbrella_[k].next == x)
        return false; // non-manifold edge: never flipped
      if (umbrella_[k].prev == x) {
        if (j != umbrella_.size())
          return false;
        j = k;
      }
    }
    if (j == umbrella_.size())
      return false;                                       // a border edge
    const Index t1 = umbrella_[i].t, t2 = umbrella_[j].t; // (w, x, a), (x, w, b)
    const Index a = umbrella_[i].prev, b = umbrella_[j].next;
    if (a == b)
      return false;
    const Vec& pw = vertices_[w].p;
    const Vec& px = vertices_[x].p;
    const Vec& pa = vertices_[a].p;
    const Vec& pb = vertices_[b].p;
    const double old_q = (std::min)(triangles_[t1].quality, triangles_[t2].quality);
    const double q1 = min_angle_quality(pw, pb, pa);
    if (!(q1 > old_q))
      return false;
    const double q2 = min_angle_quality(pb, px, pa);
    if (!(q2 > old_q))
      return false;
    const double old_angle = angle_of_quality(old_q);
    if (!(angle_of_quality((std::min)(q1, q2)) > old_angle + angle_margin))
      return false;
    if (contains(vertices_[a].nbrs, b))
      return false; // the new edge exists already
    // after merge_apexes() a processed vertex may have neighbors that are not finalized: the
    // fronts could still create an edge between them, so a flip never does
    if (!vertices_[x].finalized || !vertices_[a].finalized || !vertices_[b].finalized)
      return false;
    // normal consistency: the new triangles (w, b, a) and (b, x, a)
    const Vec o1 = normal(pw, px, pa), o2 = normal(px, pw, pb);
    const Vec m1 = normal(pw, pb, pa), m2 = normal(pb, px, pa);
    // an old triangle that is degenerate, or folded against its vertex normals (a flat
    // triangle of a forced closing), is no orientation reference: the flip may repair it
    auto reference = [&](const Vec& o, const Vec& p, const Vec& q, const Vec& r) {
      return dot(o, o) > 0 && dot(o, p) > 0 && dot(o, q) > 0 && dot(o, r) > 0;
    };
    const bool o1_ok = reference(o1, vertices_[w].n, vertices_[x].n, vertices_[a].n),
               o2_ok = reference(o2, vertices_[x].n, vertices_[w].n, vertices_[b].n);
    if ((o1_ok && (dot(m1, o1) <= 0 || dot(m2, o1) <= 0)) ||
        (o2_ok && (dot(m1, o2) <= 0 || dot(m2, o2) <= 0)))
      return false;
    const double c = cos_max_normal_angle_;
    if ((dot(m1, vertices_[w].n) <= c || dot(m1, vertices_[b].n) <= c ||
         dot(m1, vertices_[a].n) <= c || dot(m2, vertices_[b].n) <= c ||
         dot(m2, vertices_[x].n) <= c || dot(m2, vertices_[a].n) <= c) &&
        !(old_angle < repair_angle &&
          ((surface_agrees(m1, w, b, a, std::array<Index, 2>{t1, t2}) &&
            surface_agrees(m2, b, x, a, std::array<Index, 2>{t1, t2})) ||
           // a nearly planar quadrilateral: the new normals are within the guard of both old
           // ones, so the flip cannot fold the mesh; a vertex normal that disagrees with the old
           // triangles as well (at a claw tip) is then no reference, the surface normal is.
           // Only for flips that lift the pair above the repair angle (else the needles it
           // makes would stand in the way of better repairs, merge_apexes())
           (angle_of_quality((std::min)(q1, q2)) >= repair_angle &&
            flat_quad_agrees(m1, m2, o1, o2, w, x, a, b, t1, t2)))))
      return false;
    if (triangle_crosses_band(w, pw, b, a, x, x) || triangle_crosses_band(b, pb, x, a, w, w))
      return false;
    cand = Candidate{t1, t2, x, a, b, old_angle, q1, q2};
    return true;
  }

  // the corners of the band's triangles around `w`
  void build_umbrella(Index w) {
    umbrella_.clear();
    for (Index t : vertices_[w].tris) {
      const auto& v = triangles_[t].v;
      const int c = v[0] == w ? 0 : v[1] == w ? 1 : 2;
      umbrella_.push_back(Corner{t, v[(c + 1) % 3], v[(c + 2) % 3]});
    }
  }

  // The fallback of the vertex-normal test for the repairs of poor triangles (smallest angle
  // below `repair_angle`) at sharp tips and thin folds, where the vertex normals disagree with
  // each other: the new triangle `(a, b, c)` with unit normal `m` must deviate by less than
  // `max_normal_angle` from the surface normal at the projection of its centroid, not be opposed
  // to its vertex normals, and its centroid must not be farther from the surface than the
  // farthest centroid of the triangles `old` it replaces (so the fidelity does not suffer).
  // Only with a projection.
  template <class Range>
  bool surface_agrees(const Vec& m, Index a, Index b, Index c, const Range& old,
                      bool no_worse = false) const {
    double d_old, cos_old = 1;
    return project_ && max_surface_distance(old, d_old, &cos_old) &&
           surface_agrees(m, a, b, c, d_old,
                          no_worse ? (std::min)(cos_max_normal_angle_, cos_old)
                                   : cos_max_normal_angle_);
  }
  // the same with the largest distance of the old centroids to the surface, `d_old`; the new
  // centroid may be farther by `fidelity_slack` times the new triangle's longest edge (a flip
  // across a fold, or a larger triangle on a curved surface, has a larger chordal error)
  bool surface_agrees(const Vec& m, Index a, Index b, Index c, double d_old) const {
    return surface_agrees(m, a, b, c, d_old, cos_max_normal_angle_);
  }
  // the same, with the normal deviation allowed given by its cosine `cos_min`
  bool surface_agrees(const Vec& m, Index a, Index b, Index c, double d_old,
                      double cos_min) const {
    if (!project_ || !(dot(m, m) > 0))
      return false;
    const Vec &pa = vertices_[a].p, &pb = vertices_[b].p, &pc = vertices_[c].p;
    if (!(dot(m, vertices_[a].n) > 0 && dot(m, vertices_[b].n) > 0 && dot(m, vertices_[c].n) > 0))
      return false;
    return surface_fits(m, pa, pb, pc, d_old, cos_min);
  }
  // the surface test of a new triangle (pa, pb, pc) with unit normal `m`: its normal within
  // `cos_min` of the surface normal at its projected centroid, and that centroid at most
  // `fidelity_slack` times its longest edge farther from the surface than `d_old`
  bool surface_fits(const Vec& m, const Vec& pa, const Vec& pb, const Vec& pc, double d_old,
                    double cos_min) const {
    double d;
    Vec n;
    if (!surface_distance(pa, pb, pc, d, n))
      return false;
    const double l2 = (std::max)({dot(sub(pa, pb), sub(pa, pb)), dot(sub(pb, pc), sub(pb, pc)),
                                  dot(sub(pc, pa), sub(pc, pa))});
    return dot(m, n) > cos_min && d <= d_old + fidelity_slack * std::sqrt(l2);
  }
  // the largest distance of the centroids of `old` to the surface and, in `cos_old` if given,
  // the smallest cosine of the angle between their normals and the surface normals there
  template <class Range>
  bool max_surface_distance(const Range& old, double& d_old, double* cos_old = nullptr) const {
    d_old = 0;
    for (Index t : old) {
      const auto& v = triangles_[t].v;
      const Vec &p0 = vertices_[v[0]].p, &p1 = vertices_[v[1]].p, &p2 = vertices_[v[2]].p;
      double d;
      Vec n;
      if (!surface_distance(p0, p1, p2, d, n))
        return false;
      d_old = (std::max)(d_old, d);
      if (cos_old)
        *cos_old = (std::min)(*cos_old, dot(normal(p0, p1, p2), n));
    }
    return true;
  }
  // distance from the centroid of (p, q, r) to its projection, and the unit normal there
  bool surface_distance(const Vec& p, const Vec& q, const Vec& r, double& d, Vec& n) const {
    const Vec c{(p[0] + q[0] + r[0]) / 3, (p[1] + q[1] + r[1]) / 3, (p[2] + q[2] + r[2]) / 3};
    Vec x;
    if (!project_(c, x, n))
      return false;
    n = unit(n);
    const Vec e = sub(x, c);
    d = std::sqrt(dot(e, e));
    return dot(n, n) > 0 && std::isfinite(d);
  }
  // the test of a flat repair flip (see evaluate()): new normals m1, m2 within the guard of the
  // old normals o1, o2, and the surface test of both new triangles without the vertex normals
  bool flat_quad_agrees(const Vec& m1, const Vec& m2, const Vec& o1, const Vec& o2, Index w,
                        Index x, Index a, Index b, Index t1, Index t2) const {
    const double c = cos_max_normal_angle_;
    if (!(dot(o1, o1) > 0 && dot(o2, o2) > 0 && dot(m1, o1) > c && dot(m1, o2) > c &&
          dot(m2, o1) > c && dot(m2, o2) > c))
      return false;
    double d_old;
    if (!project_ || !max_surface_distance(std::array<Index, 2>{t1, t2}, d_old))
      return false;
    return surface_fits(m1, vertices_[w].p, vertices_[b].p, vertices_[a].p, d_old, c) &&
           surface_fits(m2, vertices_[b].p, vertices_[x].p, vertices_[a].p, d_old, c);
  }
  // whether the triangle (a, b, c) with unit normal `m` passes the normal tests of a flip
  // against the triangles `old` it replaces: not opposed to a reference old triangle, close to
  // the vertex normals (or, for a repair, to the surface)
  template <class Range>
  bool normals_ok(const Vec& m, Index a, Index b, Index c, const Range& old, bool repair) const {
    if (!(dot(m, m) > 0))
      return false;
    for (Index t : old) {
      const auto& v = triangles_[t].v;
      const Vec o = normal(vertices_[v[0]].p, vertices_[v[1]].p, vertices_[v[2]].p);
      const bool reference = dot(o, o) > 0 && dot(o, vertices_[v[0]].n) > 0 &&
                             dot(o, vertices_[v[1]].n) > 0 && dot(o, vertices_[v[2]].n) > 0;
      if (reference && !(dot(m, o) > 0))
        return false;
    }
    const double cm = cos_max_normal_angle_;
    if (dot(m, vertices_[a].n) > cm && dot(m, vertices_[b].n) > cm && dot(m, vertices_[c].n) > cm)
      return true;
    return repair && surface_agrees(m, a, b, c, old);
  }

  // Removal of the interior vertex `s` of valence 3 (its three triangles become one) or its
  // collapse onto a neighbor `x` along the shortest edge of one of its poor triangles (the
  // triangles of `s` are attached to `x`), when its umbrella's smallest angle is below
  // `repair_angle` and the operation raises it by the margin. Both keep the other vertices
  // where they are. Only with relocation: `s` has not been passed on yet (vertices are passed
  // on once processed). Returns the triangles changed (in `created_`) or false.
  bool remove_or_collapse(Index s) {
    Vertex& w = vertices_[s];
    const std::size_t m = w.tris.size();
    if (!remove_ || m < 3 || w.nbrs.size() != m)
      return false;
    double old_q = 1;
    for (Index t : w.tris)
      old_q = (std::min)(old_q, triangles_[t].quality);
    if (!(angle_of_quality(old_q) < repair_angle))
      return false;
    build_umbrella(s);
    // closed umbrella, sorted: umbrella_[k + 1].next == umbrella_[k].prev
    for (std::size_t k = 0; k + 1 < m; ++k) {
      std::size_t j = k + 1;
      for (; j < m; ++j)
        if (umbrella_[j].next == umbrella_[k].prev)
          break;
      if (j == m)
        return false;
      std::swap(umbrella_[k + 1], umbrella_[j]);
    }
    if (umbrella_[0].next != umbrella_[m - 1].prev)
      return false;
    for (std::size_t k = 0; k < m; ++k)
      if (!contains(w.nbrs, umbrella_[k].next))
        return false;
    const double old_angle = angle_of_quality(old_q);
    std::vector<Index> old;
    for (const Corner& k : umbrella_)
      old.push_back(k.t);
    if (m == 3) {
      const Index a = umbrella_[0].next, b = umbrella_[0].prev, c = umbrella_[1].prev;
      // (a, b, c) must not exist already (a tetrahedron)
      for (Index t : vertices_[a].tris) {
        const auto& v = triangles_[t].v;
        if (std::find(v.begin(), v.end(), s) == v.end() &&
            std::find(v.begin(), v.end(), b) != v.end() &&
            std::find(v.begin(), v.end(), c) != v.end())
          return false;
      }
      const Vec &pa = vertices_[a].p, &pb = vertices_[b].p, &pc = vertices_[c].p;
      const double q = min_angle_quality(pa, pb, pc);
      if (!(angle_of_quality(q) > old_angle + angle_margin))
        return false;
      const Vec mn = normal(pa, pb, pc);
      double d_old;
      if (!normals_ok(mn, a, b, c, old, true) || !max_surface_distance(old, d_old) ||
          !surface_agrees(mn, a, b, c, d_old))
        return false;
      // (s, a, b) becomes (a, b, c); (s, b, c) and (s, c, a) go
      const Index t = umbrella_[0].t;
      triangles_[t].v = {a, b, c};
      triangles_[t].quality = q;
      erase_value(vertices_[a].tris, umbrella_[2].t);
      erase_value(vertices_[b].tris, umbrella_[1].t);
      erase_value(vertices_[c].tris, umbrella_[1].t);
      erase_value(vertices_[c].tris, umbrella_[2].t);
      vertices_[c].tris.push_back(t);
      for (std::size_t k = 1; k < 3; ++k)
        kill_triangle(umbrella_[k].t);
      w.tris.clear();
      created_.push_back(t);
      forget_vertex(s);
      ++number_of_removals_;
      return true;
    }
    // collapse s -> x = umbrella_[i].next, along the shortest edge of a poor triangle
    double d_old = -1; // computed on demand
    double best_q = old_q;
    std::size_t best_i = m;
    for (std::size_t i = 0; i < m; ++i) {
      const Index x = umbrella_[i].next;
      // (s, x) is the shortest edge of one of its two triangles, which is poor
      const std::size_t ip = (i + m - 1) % m; // the triangle (s, prev, x): umbrella_[ip].prev == x
      const Vec& ps = w.p;
      const Vec& px = vertices_[x].p;
      auto shortest = [&](const Corner& k) {
        const Vec& p1 = vertices_[k.next].p;
        const Vec& p2 = vertices_[k.prev].p;
        const double l0 = dot(sub(px, ps), sub(px, ps));
        return l0 <= dot(sub(p1, p2), sub(p1, p2)) &&
               l0 <= dot(sub(ps, k.next == x ? p2 : p1), sub(ps, k.next == x ? p2 : p1));
      };
      if (!((angle_of_quality(triangles_[umbrella_[i].t].quality) < repair_angle &&
             shortest(umbrella_[i])) ||
            (angle_of_quality(triangles_[umbrella_[ip].t].quality) < repair_angle &&
             shortest(umbrella_[ip]))))
        continue;
      // link condition: the common neighbors of s and x are the two opposite vertices
      const Index a = umbrella_[i].prev, b = umbrella_[ip].next;
      bool link_ok = true;
      for (Index u : w.nbrs)
        if (u != x && u != a && u != b && contains(vertices_[u].nbrs, x))
          link_ok = false;
      if (!link_ok || a == b)
        continue;
      double q = 1;
      bool ok = true;
      for (std::size_t k = 0; k < m && ok; ++k) {
        if (k == i || k == ip)
          continue;
        const Vec& p1 = vertices_[umbrella_[k].next].p;
        const Vec& p2 = vertices_[umbrella_[k].prev].p;
        q = (std::min)(q, min_angle_quality(px, p1, p2));
        if (!(q > best_q))
          ok = false;
      }
      if (!ok || !(angle_of_quality(q) > old_angle + angle_margin))
        continue;
      for (std::size_t k = 0; k < m && ok; ++k) {
        if (k == i || k == ip)
          continue;
        const Index u1 = umbrella_[k].next, u2 = umbrella_[k].prev;
        const Vec mk = normal(px, vertices_[u1].p, vertices_[u2].p);
        ok = normals_ok(mk, x, u1, u2, std::array<Index, 1>{umbrella_[k].t}, true);
        if (ok && d_old < 0 && !max_surface_distance(old, d_old))
          return false;
        ok = ok && surface_agrees(mk, x, u1, u2, d_old);
      }
      if (!ok)
        continue;
      best_q = q;
      best_i = i;
    }
    if (best_i == m)
      return false;
    const std::size_t i = best_i, ip = (i + m - 1) % m;
    const Index x = umbrella_[i].next;
    Vertex& vx = vertices_[x];
    for (std::size_t k = 0; k < m; ++k) {
      const Index t = umbrella_[k].t;
      const Index u1 = umbrella_[k].next, u2 = umbrella_[k].prev;
      if (k == i || k == ip) {
        erase_value(vertices_[u1].tris, t);
        erase_value(vertices_[u2].tris, t);
        kill_triangle(t);
        continue;
      }
      triangles_[t].v = {x, u1, u2};
      triangles_[t].quality = min_angle_quality(vx.p, vertices_[u1].p, vertices_[u2].p);
      vx.tris.push_back(t);
      created_.push_back(t);
    }
    w.tris.clear();
    for (Index u : w.nbrs)
      if (u != x && !contains(vx.nbrs, u)) {
        vx.nbrs.push_back(u);
        vertices_[u].nbrs.push_back(x);
      }
    forget_vertex(s);
    ++number_of_collapses_;
    return true;
  }
  // whether the triangle t is folded: its normal is opposed to (or orthogonal to) the vertex
  // normals at two of its corners at least
  bool is_folded(Index t) const {
    const auto& v = triangles_[t].v;
    const Vec m = normal(vertices_[v[0]].p, vertices_[v[1]].p, vertices_[v[2]].p);
    int against = 0;
    for (Index x : v)
      if (!(dot(m, vertices_[x].n) > 0))
        ++against;
    return against >= 2;
  }
  // Removal of a corner `s` of a folded triangle (a forced closing around a feature thinner
  // than the minimum edge length, whose front had no fold-free triangulation: skull_2.9.inr at
  // rho 1.1 with the minimum edge at one voxel): s goes and its link polygon is triangulated
  // again by the max-min angle triangulation whose triangles all face like the vertex normals
  // at their corners and like the surface normal at the projection of their centroid, keep
  // their centroid at most `fidelity_slack` times their longest edge farther from the surface
  // than the farthest old centroid, create no existing edge, and meet neither a triangle of the
  // band around them nor each other (exact predicates). The fold's other corners get the same
  // chance when they are processed. Only with vertex removal. Returns the triangles changed
  // (in `created_`) or false.
  bool remove_fold_vertex(Index s) {
    if (!remove_)
      return false;
    Vertex& w = vertices_[s];
    const std::size_t m = w.tris.size();
    if (m < 3 || w.nbrs.size() != m)
      return false;
    bool folded = false;
    for (Index t : w.tris)
      folded = folded || is_folded(t);
    if (!folded || !closed_umbrella(s))
      return false;
    std::vector<Index> old, L;
    for (const Corner& k : umbrella_) {
      old.push_back(k.t);
      L.push_back(k.next); // counterclockwise around s: the triangles are (s, L[k], L[k + 1])
    }
    for (Index x : L)
      if (!vertices_[x].finalized)
        return false;
    double d_old;
    if (!max_surface_distance(old, d_old))
      return false;
    const int N = static_cast<int>(m);
    auto admissible = [&](int i, int k, int j) {
      const Index a = L[i], b = L[k], c = L[j];
      // a diagonal of the link polygon must not be an edge already
      if ((k - i > 1 && contains(vertices_[a].nbrs, b)) ||
          (j - k > 1 && contains(vertices_[b].nbrs, c)) ||
          (j - i > 1 && !(i == 0 && j == N - 1) && contains(vertices_[a].nbrs, c)))
        return false;
      const Vec &pa = vertices_[a].p, &pb = vertices_[b].p, &pc = vertices_[c].p;
      const Vec mn = normal(pa, pb, pc);
      if (!(dot(mn, mn) > 0) || !(dot(mn, vertices_[a].n) > 0) ||
          !(dot(mn, vertices_[b].n) > 0) || !(dot(mn, vertices_[c].n) > 0) ||
          !surface_fits(mn, pa, pb, pc, d_old, 0.))
        return false;
      return !triangle_crosses_band(a, pa, b, c, s, s);
    };
    // max-min angle triangulation of the polygon L[0..N-1] (dynamic programming)
    const double best = internal::max_min_polygon_triangulation(
        N,
        [&](int i, int k, int j) {
          return min_angle_quality(vertices_[L[i]].p, vertices_[L[k]].p, vertices_[L[j]].p);
        },
        admissible, fold_best_, fold_arg_);
    if (!(best >= 0))
      return false;
    std::vector<std::array<Index, 3>> tris;
    internal::emit_polygon_triangulation(N, fold_arg_, [&](int i, int k, int j) {
      tris.push_back({L[i], L[k], L[j]});
    });
    // the new triangles must not meet each other (two sharing an edge are on its two sides:
    // their normals agree with the same vertex normals)
    auto to_point = [](const Vec& a) { return Point_3(a[0], a[1], a[2]); };
    for (std::size_t x = 0; x < tris.size(); ++x)
      for (std::size_t y = x + 1; y < tris.size(); ++y) {
        int shared = 0, sx = -1, sy = -1;
        for (int i = 0; i < 3; ++i)
          for (int j = 0; j < 3; ++j)
            if (tris[x][i] == tris[y][j]) {
              ++shared;
              sx = i;
              sy = j;
            }
        if (shared >= 2)
          continue;
        Point_3 P[3], Q[3];
        for (int i = 0; i < 3; ++i) {
          P[i] = to_point(vertices_[tris[x][i]].p);
          Q[i] = to_point(vertices_[tris[y][i]].p);
        }
        const bool meet =
            shared == 0
                ? exact_.triangle_triangle_intersection(P[0], P[1], P[2], Q[0], Q[1], Q[2])
                : (exact_.segment_triangle_intersection(P[(sx + 1) % 3], P[(sx + 2) % 3], Q[0],
                                                        Q[1], Q[2]) ||
                   exact_.segment_triangle_intersection(Q[(sy + 1) % 3], Q[(sy + 2) % 3], P[0],
                                                        P[1], P[2]));
        if (meet)
          return false;
      }
    // apply: the old triangles leave the link vertices, N - 2 of them take the new corners
    for (const Corner& k : umbrella_) {
      erase_value(vertices_[k.next].tris, k.t);
      erase_value(vertices_[k.prev].tris, k.t);
    }
    for (std::size_t k = 0; k < m; ++k) {
      const Index t = umbrella_[k].t;
      if (k >= tris.size()) {
        kill_triangle(t);
        continue;
      }
      triangles_[t].v = tris[k];
      triangles_[t].quality = min_angle_quality(vertices_[tris[k][0]].p, vertices_[tris[k][1]].p,
                                                vertices_[tris[k][2]].p);
      for (Index x : tris[k])
        vertices_[x].tris.push_back(t);
      created_.push_back(t);
      for (int c = 0; c < 3; ++c) {
        const Index a = tris[k][c], b = tris[k][(c + 1) % 3];
        if (!contains(vertices_[a].nbrs, b)) {
          vertices_[a].nbrs.push_back(b);
          vertices_[b].nbrs.push_back(a);
        }
      }
    }
    w.tris.clear();
    forget_vertex(s);
    ++number_of_fold_removals_;
    return true;
  }

  // Merge of the two apexes of a cap pair. `s` (being processed, not passed on yet) is the apex
  // of a poor triangle (s, A, B) whose longest edge is AB, and d the apex of the triangle
  // (B, A, d) on the other side: as at thin folds, sharp creases and claw tips where the caps'
  // apexes lie close to the line AB on both sides of it, and where no flip helps (the flip of AB
  // makes two needles, or is refused by the normal tests). The two triangles are removed and s
  // and d become one vertex: the flip of AB followed by the collapse of the new edge sd, done at
  // once. The vertex is placed at the projection of the midpoint of sd, at s or at d (only at d
  // if d was passed on already), whichever gives the largest smallest angle, if
  // - the link condition holds (the common neighbors of s and d are A and B, which keep three),
  //   s and, if it is not passed on, d are interior vertices with closed umbrellas, d is
  //   finalized,
  // - the smallest angle of the triangles involved rises by the margin,
  // - every new triangle keeps the orientation of the triangle it replaces (exact predicate:
  //   its normal has a positive component along the old normal), and passes the normal test of
  //   the flips against its vertex normals, or else deviates from the surface normal at the
  //   projection of its centroid by less than `max_normal_angle` or than the worst old
  //   triangle (the repair never makes a fold worse), with its centroid at most 5% of its
  //   longest edge farther from the surface than the farthest old centroid.
  // Returns 0 if nothing was done, 1 if s stays (d was merged into it), 2 if s is gone.
  int merge_apexes(Index s) {
    if (!remove_)
      return 0;
    const std::size_t m = vertices_[s].tris.size();
    if (m < 3 || vertices_[s].nbrs.size() != m)
      return 0;
    double old_q = 1;
    for (Index t : vertices_[s].tris)
      old_q = (std::min)(old_q, triangles_[t].quality);
    if (!(angle_of_quality(old_q) < repair_angle) || !closed_umbrella(s))
      return 0;
    const std::vector<Corner> us = umbrella_; // sorted
    struct Best {
      double q = -1;
      Index t = 0, t2 = 0, d = 0;
      Vec p{}, n{};
      bool at_d = false;
    } best;
    std::vector<Index> dt;       // triangles of d
    std::vector<Index> old_tris; // triangles of s and d (the ones a merge replaces)
    for (const Corner& k : us) {
      const Index A = k.next, B = k.prev, t = k.t;
      if (!(angle_of_quality(triangles_[t].quality) < repair_angle))
        continue;
      const Vec &ps = vertices_[s].p, &pa = vertices_[A].p, &pb = vertices_[B].p;
      const double lab = dot(sub(pa, pb), sub(pa, pb));
      if (lab < dot(sub(ps, pa), sub(ps, pa)) || lab < dot(sub(ps, pb), sub(ps, pb)))
        continue; // AB is not the longest edge
      // the other triangle (B, A, d) of AB, in the band
      Index t2 = 0, d = 0;
      int found = 0;
      for (Index u : vertices_[A].tris) {
        const auto& v = triangles_[u].v;
        if (u == t || std::find(v.begin(), v.end(), B) == v.end())
          continue;
        ++found;
        t2 = u;
        for (Index x : v)
          if (x != A && x != B)
            d = x;
      }
      if (found != 1 || d == s)
        continue;
      const Vertex& vd = vertices_[d];
      if (!vd.finalized || contains(vertices_[s].nbrs, d) || vertices_[A].nbrs.size() < 5 ||
          vertices_[B].nbrs.size() < 5)
        continue;
      bool link_ok = true;
      for (Index u : vertices_[s].nbrs)
        if (u != A && u != B && contains(vd.nbrs, u))
          link_ok = false;
      if (!link_ok)
        continue;
      const bool d_passed = vd.processed;
      if (!d_passed) {
        if (vd.tris.size() < 3 || vd.tris.size() != vd.nbrs.size() || !closed_umbrella(d))
          continue;
      }
      dt.assign(vd.tris.begin(), vd.tris.end());
      // the old triangles: those of s and d (in the band)
      double q_old = (std::min)(old_q, triangles_[t2].quality);
      for (Index u : dt)
        q_old = (std::min)(q_old, triangles_[u].quality);
      double d_old = 0, cos_dev_old = 1;
      old_tris.clear();
      for (const Corner& c : us)
        old_tris.push_back(c.t);
      old_tris.insert(old_tris.end(), dt.begin(), dt.end());
      if (!max_surface_distance(old_tris, d_old, &cos_dev_old))
        continue;
      const double cos_allowed = (std::min)(cos_max_normal_angle_, cos_dev_old);
      // candidate positions
      Vec cp[3], cn[3];
      int nc = 0;
      cp[nc] = vd.p;
      cn[nc++] = vd.n;
      if (!d_passed) {
        cp[nc] = ps;
        cn[nc++] = vertices_[s].n;
        const Vec mid{0.5 * (ps[0] + vd.p[0]), 0.5 * (ps[1] + vd.p[1]), 0.5 * (ps[2] + vd.p[2])};
        Vec q, n;
        if (project_(mid, q, n) && dot(n, n) > 0) {
          cp[nc] = q;
          cn[nc++] = unit(n);
        }
      }
      for (int c = 0; c < nc; ++c) {
        const Vec &p = cp[c], &pn = cn[c];
        double q_new = 1;
        bool ok = true;
        // the new triangle (P, u1, u2) replacing the old (x, u1, u2)
        auto check = [&](Index u, Index x) {
          const auto& v = triangles_[u].v;
          const int i = v[0] == x ? 0 : v[1] == x ? 1 : 2;
          const Index u1 = v[(i + 1) % 3], u2 = v[(i + 2) % 3];
          const Vec &p1 = vertices_[u1].p, &p2 = vertices_[u2].p;
          const double q = min_angle_quality(p, p1, p2);
          q_new = (std::min)(q_new, q);
          if (!(q_new > best.q) || !(angle_of_quality(q_new) > angle_of_quality(q_old) + angle_margin))
            return false;
          const Vec o = normal(vertices_[x].p, p1, p2), mk = normal(p, p1, p2);
          if (!(dot(o, o) > 0) || !(dot(mk, mk) > 0))
            return false;
          const Point_3 P(p[0], p[1], p[2]);
          if (!exact_.positive_triangle(P, Point_3(p1[0], p1[1], p1[2]), Point_3(p2[0], p2[1], p2[2]),
                                        Point_3(p[0] + o[0], p[1] + o[1], p[2] + o[2])))
            return false;
          const double cm = cos_max_normal_angle_;
          if (dot(mk, pn) > cm && dot(mk, vertices_[u1].n) > cm && dot(mk, vertices_[u2].n) > cm)
            return true;
          return surface_fits(mk, p, p1, p2, d_old, cos_allowed);
        };
        for (const Corner& c2 : us)
          if (ok && c2.t != t)
            ok = check(c2.t, s);
        if (!d_passed || c != 0) // d moves: its triangles change too
          for (Index u : dt)
            if (ok && u != t2)
              ok = check(u, d);
        if (!ok || crosses_band(p, s, d, t, t2, !d_passed || c != 0))
          continue;
        best.q = q_new;
        best.t = t;
        best.t2 = t2;
        best.d = d;
        best.p = p;
        best.n = pn;
        best.at_d = d_passed;
      }
    }
    if (best.q < 0)
      return 0;
    // apply: the survivor is d if it was passed on, else s
    const Index d = best.d;
    Index A = 0, B = 0;
    for (const Corner& k : us)
      if (k.t == best.t) {
        A = k.next;
        B = k.prev;
      }
    const Index keep = best.at_d ? d : s, gone = best.at_d ? s : d;
    for (Index x : {s, A, B})
      erase_value(vertices_[x].tris, best.t);
    for (Index x : {d, A, B})
      erase_value(vertices_[x].tris, best.t2);
    kill_triangle(best.t);
    kill_triangle(best.t2);
    Vertex& vk = vertices_[keep];
    Vertex& vg = vertices_[gone];
    vk.p = best.p;
    vk.n = best.n;
    for (Index u : vg.tris) {
      auto& v = triangles_[u].v;
      for (Index& x : v)
        if (x == gone)
          x = keep;
      vk.tris.push_back(u);
    }
    vg.tris.clear();
    for (Index u : vk.tris) {
      const auto& v = triangles_[u].v;
      triangles_[u].quality =
          min_angle_quality(vertices_[v[0]].p, vertices_[v[1]].p, vertices_[v[2]].p);
      created_.push_back(u);
    }
    // adjacency: A and B lose each other and `gone`; the neighbors of `gone` become `keep`'s
    erase_value(vertices_[A].nbrs, B);
    erase_value(vertices_[B].nbrs, A);
    for (Index u : vg.nbrs) {
      erase_value(vertices_[u].nbrs, gone);
      if (u == A || u == B)
        continue;
      vertices_[u].nbrs.push_back(keep);
      vk.nbrs.push_back(u);
      if (!vertices_[u].finalized)
        ++vk.unfinalized_neighbors;
    }
    vg.nbrs.clear();
    slot_of_.erase(vg.id);
    vg.finalized = vg.processed = false;
    vg.unfinalized_neighbors = 0;
    free_vertices_.push_back(gone);
    ++number_of_merges_;
    return best.at_d ? 2 : 1;
  }
  // whether a triangle of the merge of `s` and `d` at `p` (those of s but `t`, and of d but
  // `t2` if `move_d`) meets a triangle of the band around them (see triangle_crosses_band()).
  // With d == s and t == no_index: the triangles of s moved to p (a relocation).
  bool crosses_band(const Vec& p, Index s, Index d, Index t, Index t2, bool move_d) const {
    for (int k = 0; k < (move_d && d != s ? 2 : 1); ++k) {
      const Index x = k == 0 ? s : d;
      for (Index u : vertices_[x].tris) {
        if (u == t || u == t2)
          continue;
        const auto& v = triangles_[u].v;
        const int i = v[0] == x ? 0 : v[1] == x ? 1 : 2;
        if (triangle_crosses_band(x, p, v[(i + 1) % 3], v[(i + 2) % 3], s, d))
          return true;
      }
    }
    return false;
  }
  // whether the new triangle (i0 at p0, i1, i2) meets a triangle of the band incident to a
  // neighbor of i0, i1 or i2 that does not contain `skip1` or `skip2` (those are replaced) other
  // than at their common vertex, if they have one (exact predicates; triangles with a common
  // edge are left to the orientation tests). At thin folds and tips the other sheet of the
  // surface may be within reach of a flip, relocation or merge.
  bool triangle_crosses_band(Index i0, const Vec& p0, Index i1, Index i2, Index skip1,
                             Index skip2) const {
    auto to_point = [](const Vec& a) { return Point_3(a[0], a[1], a[2]); };
    const Vec &p1 = vertices_[i1].p, &p2 = vertices_[i2].p;
    const Vec nn = cross(sub(p1, p0), sub(p2, p0));
    if (!(dot(nn, nn) > 0))
      return true; // degenerate: refuse
    const Point_3 P0 = to_point(p0), P1 = to_point(p1), P2 = to_point(p2);
    for (Index x : {i0, i1, i2})
      for (Index u : vertices_[x].nbrs)
        for (Index o : vertices_[u].tris) {
          if (contains_vertex(o, skip1) || contains_vertex(o, skip2))
            continue;
          const int shared = int(contains_vertex(o, i0)) + int(contains_vertex(o, i1)) +
                             int(contains_vertex(o, i2));
          if (shared > 1)
            continue;
          const auto& w = triangles_[o].v;
          const Vec &q0 = vertices_[w[0]].p, &q1 = vertices_[w[1]].p, &q2 = vertices_[w[2]].p;
          const Vec no = cross(sub(q1, q0), sub(q2, q0));
          if (!(dot(no, no) > 0))
            continue;
          const Point_3 Q0 = to_point(q0), Q1 = to_point(q1), Q2 = to_point(q2);
          if (shared == 0) {
            if (exact_.triangle_triangle_intersection(P0, P1, P2, Q0, Q1, Q2))
              return true;
            continue;
          }
          // one common vertex: the edge of each opposite to it must miss the other triangle
          const Index iv[3] = {i0, i1, i2};
          const Point_3 pv[3] = {P0, P1, P2}, qv[3] = {Q0, Q1, Q2};
          int a = 0, b = 0;
          while (!contains_vertex(o, iv[a]))
            ++a;
          while (w[b] != iv[a])
            ++b;
          if (exact_.segment_triangle_intersection(pv[(a + 1) % 3], pv[(a + 2) % 3], Q0, Q1, Q2) ||
              exact_.segment_triangle_intersection(qv[(b + 1) % 3], qv[(b + 2) % 3], P0, P1, P2))
            return true;
        }
    return false;
  }
  bool contains_vertex(Index t, Index x) const {
    const auto& v = triangles_[t].v;
    return v[0] == x || v[1] == x || v[2] == x;
  }
  // whether `s` is the apex of a poor triangle (s, A, B) with AB its longest edge, whose other
  // triangle (B, A, d) in the band has an apex `d` that is not finalized
  bool pending_apex(Index s, Index& d) const {
    for (Index t : vertices_[s].tris) {
      if (!(angle_of_quality(triangles_[t].quality) < repair_angle))
        continue;
      const auto& v = triangles_[t].v;
      const int c = v[0] == s ? 0 : v[1] == s ? 1 : 2;
      const Index A = v[(c + 1) % 3], B = v[(c + 2) % 3];
      const Vec &ps = vertices_[s].p, &pa = vertices_[A].p, &pb = vertices_[B].p;
      const double lab = dot(sub(pa, pb), sub(pa, pb));
      if (lab < dot(sub(ps, pa), sub(ps, pa)) || lab < dot(sub(ps, pb), sub(ps, pb)))
        continue;
      for (Index u : vertices_[A].tris) {
        const auto& w = triangles_[u].v;
        if (u == t || std::find(w.begin(), w.end(), B) == w.end())
          continue;
        for (Index x : w)
          if (x != A && x != B && x != s && !vertices_[x].finalized) {
            d = x;
            return true;
          }
      }
    }
    return false;
  }
  // whether the band's triangles around `s` form a closed umbrella; sorts umbrella_ so that
  // umbrella_[k + 1].next == umbrella_[k].prev
  bool closed_umbrella(Index s) {
    build_umbrella(s);
    const std::size_t m = umbrella_.size();
    for (std::size_t k = 0; k + 1 < m; ++k) {
      std::size_t j = k + 1;
      for (; j < m; ++j)
        if (umbrella_[j].next == umbrella_[k].prev)
          break;
      if (j == m)
        return false;
      std::swap(umbrella_[k + 1], umbrella_[j]);
    }
    if (m < 3 || umbrella_[0].next != umbrella_[m - 1].prev)
      return false;
    for (std::size_t k = 0; k < m; ++k)
      if (!contains(vertices_[s].nbrs, umbrella_[k].next))
        return false;
    return true;
  }
  void kill_triangle(Index t) {
    triangles_[t].alive = false;
    free_triangles_.push_back(t);
    --band_size_;
  }
  // drops the vertex `s` (no triangle left, never passed on)
  void forget_vertex(Index s) {
    Vertex& v = vertices_[s];
    CGAL_assertion(v.tris.empty());
    for (Index u : v.nbrs)
      erase_value(vertices_[u].nbrs, s);
    slot_of_.erase(v.id);
    v.nbrs.clear();
    v.finalized = v.processed = false;
    v.unfinalized_neighbors = 0;
    free_vertices_.push_back(s);
  }

  void flip_around(Index w) {
    const std::size_t max_flips = 4 * vertices_[w].tris.size() + 4;
    for (std::size_t pass = 0; pass < max_flips; ++pass) {
      build_umbrella(w);
      Candidate best{}, cand{};
      bool found = false;
      for (std::size_t i = 0; i < umbrella_.size(); ++i) {
        if (evaluate(w, i, cand) && (!found || cand.old_angle < best.old_angle)) {
          best = cand;
          found = true;
        }
      }
      if (!found)
        return;
      apply(w, best);
    }
  }

  void apply(Index w, const Candidate& c) {
    // (w, x, a), (x, w, b)  ->  (w, b, a), (b, x, a)
    CGAL_assertion(vertices_[c.x].finalized && vertices_[c.a].finalized &&
                   vertices_[c.b].finalized);
    triangles_[c.t1].v = {w, c.b, c.a};
    triangles_[c.t1].quality = c.q1;
    triangles_[c.t2].v = {c.b, c.x, c.a};
    triangles_[c.t2].quality = c.q2;
    erase_value(vertices_[c.x].tris, c.t1);
    vertices_[c.b].tris.push_back(c.t1);
    erase_value(vertices_[w].tris, c.t2);
    vertices_[c.a].tris.push_back(c.t2);
    erase_value(vertices_[w].nbrs, c.x);
    erase_value(vertices_[c.x].nbrs, w);
    vertices_[c.a].nbrs.push_back(c.b);
    vertices_[c.b].nbrs.push_back(c.a);
    created_.push_back(c.t1);
    created_.push_back(c.t2);
    enqueue(c.x);
    enqueue(c.a);
    enqueue(c.b);
    ++number_of_flips_;
  }

  static constexpr double angle_margin = 1e-3;
  static constexpr Index no_index = Index(-1);
  static constexpr double relocation_threshold = 0.25; // sin^2(30 degrees)
  static constexpr double repair_angle = 20 * CGAL_PI / 180; // poor triangles, for the repairs
  // how much farther from the surface than the old ones a repaired triangle's centroid may be, in
  // units of its longest edge: below xi(0.5) = 0.084, the a-priori error bound of a triangle
  // (eq. 4.14) at the default rho, so a repair stays within the bound the mesh is built for
  static constexpr double fidelity_slack = 0.05;

  NextOutput& next_;
  bool enabled_;
  double cos_max_normal_angle_;
  std::unordered_map<std::size_t, Index> slot_of_; // stream index -> vertex slot
  std::vector<Vertex> vertices_;
  std::vector<Index> free_vertices_;
  std::vector<Triangle> triangles_;
  std::vector<Index> free_triangles_;
  std::vector<Index> ready_, scratch_, created_, work_;
  unsigned stamp_ = 0;
  Projection project_;
  bool relocate_ = false;
  bool remove_ = false;
  std::size_t number_forwarded_ = 0;
  std::size_t number_of_relocations_ = 0;
  std::size_t number_of_removals_ = 0;
  std::size_t number_of_collapses_ = 0;
  std::size_t number_of_merges_ = 0;
  std::size_t number_of_fold_removals_ = 0;
  std::vector<double> fold_best_;
  std::vector<int> fold_arg_;
  std::vector<Corner> umbrella_;
  predicates::Exact_predicates<GeomTraits> exact_;
  std::size_t number_of_vertices_ = 0;
  std::size_t number_of_flips_ = 0;
  std::size_t band_size_ = 0;
  std::size_t maximum_band_size_ = 0;
};

} // namespace Advancing_front_meshing
} // namespace CGAL

#endif // CGAL_ADVANCING_FRONT_MESHING_EDGE_FLIP_BAND_H
