// Copyright (c) 2026 The Advancing_front_meshing project.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s): The Advancing_front_meshing team

#ifndef CGAL_ADVANCING_FRONT_MESHING_INTERNAL_TRIANGULATOR_H
#define CGAL_ADVANCING_FRONT_MESHING_INTERNAL_TRIANGULATOR_H

#include <CGAL/Advancing_front_meshing/Meshing_error.h>
#include <CGAL/Advancing_front_meshing/Meshing_statistics.h>
#include <CGAL/Advancing_front_meshing/internal/Front_crossing.h>
#include <CGAL/Advancing_front_meshing/internal/Front_grid.h>
#include <CGAL/Advancing_front_meshing/internal/Polygon_triangulation.h>
#include <CGAL/Advancing_front_meshing/predicates.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <deque>
#include <limits>
#include <queue>
#include <vector>

// CGAL_AFM_PROFILE_TRIANGULATOR: count the work of the triangulator (development aid; the
// counters are printed to std::cerr at the end of run())
#ifdef CGAL_AFM_PROFILE_TRIANGULATOR
#include <iostream>
#include <map>
#include <set>
#include <string>
#define CGAL_AFM_COUNT(name, n) (prof_.name += (n))
#define CGAL_AFM_EVENT(key) (++prof_.events[key])
#define CGAL_AFM_EVENT_N(key, n) (prof_.events[key] += (n))
#include <x86intrin.h>
#define CGAL_AFM_TIMER(key) Prof_timer prof_timer_##__LINE__(prof_.cycles[key])
#define CGAL_AFM_TIMER2(var, key) Prof_timer var(prof_.cycles[key])
#else
#define CGAL_AFM_COUNT(name, n) ((void)0)
#define CGAL_AFM_EVENT(key) ((void)0)
#define CGAL_AFM_EVENT_N(key, n) ((void)0)
#define CGAL_AFM_TIMER(key) ((void)0)
#define CGAL_AFM_TIMER2(var, key) ((void)0)
#endif

namespace CGAL {
namespace Advancing_front_meshing {
namespace internal {

#ifdef CGAL_AFM_PROFILE_TRIANGULATOR
struct Prof_timer {
  std::uint64_t& acc;
  std::uint64_t t0;
  explicit Prof_timer(std::uint64_t& a) : acc(a), t0(__rdtsc()) {}
  ~Prof_timer() { acc += __rdtsc() - t0; }
};
#endif

// Calls v.progress(...) when the visitor has it.
template <class V>
auto call_progress(V& v, std::size_t n, double f, int) -> decltype(v.progress(n, f), void()) {
  v.progress(n, f);
}
template <class V>
void call_progress(V&, std::size_t, double, long) {}

struct Triangulator_options {
  double rho = 0.5;
  double eta = 1.2;
  // fence height = fence_factor * g(v); see fence_height() for the derivation
  double fence_factor = 0.25;
  // a new vertex is rejected (front interference) when it comes closer than these fractions of
  // the local target length to a front vertex / front edge / when a front vertex comes this
  // close to a new edge
  double vertex_clearance = 0.55;
  double edge_clearance = 0.45;
  double new_edge_clearance = 0.3;
  double connection_clearance = 0.1; // front vertices to the new edges of a connection (x g)
  // and when it comes closer than this to any output vertex (the meshed region)
  double interior_clearance = 0.5;
  // fronts this small whose vertices are all within `fill_radius` * g of their centroid are
  // filled by the optimal (max-min quality) polygon triangulation
  int fill_max_size = 6;
  // radius of the working areas in units of the guidance field at their center (0: off)
  double area_factor = 0.0;
  double fill_radius = 0.9;
};

// The advancing-front triangulator of Section 4.4 (Figure 4.15), blind to the surface
// definition: it talks to a model of AdvancingFrontSurface, a guidance field and a model of
// AdvancingFrontOutput.
//
// Fronts are doubly linked loops of front elements (FE); the free region lies on the left of
// every front edge a->b seen from the normal side. Triangles are counterclockwise.
template <class Surface, class GuidanceField, class Output, class Visitor>
class Triangulator {
  typedef typename Surface::Geom_traits K;
  typedef typename K::FT FT;
  typedef typename K::Point_3 Point_3;
  typedef typename K::Vector_3 Vector_3;

  struct Vertex {
    Point_3 p;
    Vector_3 n;
    double g; // guidance field value
    int refs; // number of front elements referencing this vertex
  };
  struct FE {
    int v;
    int prev, next;
    int front;
    unsigned edge_stamp; // changes when the edge (this -> next) changes
    unsigned heap_stamp; // changes when this FE or its neighbours change
    unsigned free_dead[2]; // edge_stamp at which the free triangle failed for good
    float conn_key;        // quality of the last connection candidate (2: none searched yet)
    bool alive;
    Vector_3 tn; // unit normal of the output triangle on the right of the edge (0: boundary)
  };
  struct Front {
    int size;
    int head;
    bool alive;
  };
  enum Class : unsigned char { FREE = 0, CONNECT = 1, RETRY = 2 };
  struct Entry {
    unsigned char cls;
    float key;         // higher is better
    std::uint64_t seq; // older first
    int fe;
    unsigned stamp;
    int target;                            // FE to connect to (CONNECT)
    std::uint64_t ops;                     // number of operations when pushed (RETRY)
    bool operator<(const Entry& o) const { // std::priority_queue pops the largest
      if (cls != o.cls)
        return cls > o.cls;
      if (key != o.key)
        return key < o.key;
      return seq > o.seq;
    }
  };
  // The priority queue of the working area: the same order as std::priority_queue<Entry> (the
  // order of Entry is total, every entry having its own seq, so any correct priority queue pops
  // the same sequence), faster for the bulk of the entries: free entries, whose keys are the
  // quantized predicted qualities k/10, k = 0..10, sit in one FIFO per key (pushed in
  // increasing seq: the front is the oldest, i.e. the best of its key). Other entries, and a
  // free entry older than the last one of its FIFO, go to a binary heap; top() is the better
  // of the best FIFO front and the heap's top.
  class Entry_queue {
  public:
    bool empty() const { return size_ == 0; }
    std::size_t size() const { return size_; }
    void push(const Entry& e) {
      const int b = bucket(e);
      if (b >= 0 && (free_[b].empty() || free_[b].back().seq < e.seq)) {
        free_[b].push_back(e);
        best_bucket_ = std::max(best_bucket_, b);
      } else {
        rest_.push(e);
      }
      ++size_;
    }
    const Entry& top() const { return from_bucket() ? free_[best_bucket_].front() : rest_.top(); }
    void pop() {
      if (from_bucket()) {
        free_[best_bucket_].pop_front();
        while (best_bucket_ >= 0 && free_[best_bucket_].empty())
          --best_bucket_;
      } else {
        rest_.pop();
      }
      --size_;
    }

  private:
    static constexpr int kBuckets = 11;
    static int bucket(const Entry& e) {
      if (e.cls != FREE || !(e.key >= 0.0f && e.key <= 1.0f))
        return -1;
      const int k = static_cast<int>(e.key * 10.0f + 0.5f);
      return e.key == static_cast<float>(k / 10.0) ? k : -1;
    }
    // is the top in the best FIFO (not in the heap)?
    bool from_bucket() const {
      if (best_bucket_ < 0)
        return false;
      return rest_.empty() || rest_.top() < free_[best_bucket_].front();
    }
    std::array<std::deque<Entry>, kBuckets> free_;
    std::priority_queue<Entry> rest_;
    int best_bucket_ = -1; // the highest non-empty FIFO, -1 if none
    std::size_t size_ = 0;
  };

public:
  Triangulator(const Surface& surface, const GuidanceField& field, Output& out, Visitor& visitor,
               const Triangulator_options& opt)
      : surface_(surface), field_(field), out_(out), visitor_(visitor), opt_(opt) {
    const double r = opt.rho;
    xi_ = (1.0 - std::sqrt((1.0 + 2.0 * std::cos(r)) / 3.0)) / (2.0 * std::sin(r / 2.0));
    // Fences must be taller than the distance between the surface and the triangles built near
    // the fence (Section 4.4.3). Eq. 4.15 bounds it by xi * l(v), which is unbounded where the
    // surface is flat. The triangles actually built near v have edges of at most about
    // eta * g(v) <= 2 g(v), and an edge e sized by g <= l deviates from the surface by at most
    // xi * e (eq. 4.14), so 2 * xi * g(v) bounds the deviation; a floor of 0.25 g(v) keeps the
    // fences meaningful for small rho and for inputs that are not smooth.
    fence_factor_ = std::max(2.0 * xi_, opt.fence_factor);
    total_area_ = CGAL::to_double(surface.area());
  }

  const Meshing_statistics& statistics() const { return stats_; }
  std::size_t number_of_open_fronts() const { return open_fronts_; }

  // bbox of the surface (for the grid unit), initial loops (already in surface orientation),
  // seeds
  void run(const std::vector<std::vector<Point_3>>& loops, const std::vector<Point_3>& seeds,
           const std::array<double, 6>& bbox) {
    const double diag =
        std::sqrt(CGAL::square(bbox[3] - bbox[0]) + CGAL::square(bbox[4] - bbox[1]) +
                  CGAL::square(bbox[5] - bbox[2]));
    const double unit = std::max(diag, 1e-300) * std::ldexp(1.0, -30);
    grid_.reset(unit, {{bbox[0], bbox[1], bbox[2]}}, kFrontCells);
    pgrid_.reset(unit, {{bbox[0], bbox[1], bbox[2]}}, kFrontVertexCells);
    vgrid_.reset(unit, {{bbox[0], bbox[1], bbox[2]}}, kVertexCells);
    tgrid_.reset(unit, {{bbox[0], bbox[1], bbox[2]}}, kTriangleCells);

    for (const auto& loop : loops)
      init_boundary_front(loop);
    main_loop();
    // Seeds are processed one at a time, once everything started so far is closed: a seed that
    // lies on the output (on a component already meshed from a boundary or an earlier seed) is
    // skipped, so models may give several seeds per component (isosurfaces do: one per group of
    // octree leaves) without the components being meshed twice.
    for (const auto& s : seeds)
      if (init_seed(s))
        main_loop();

    // close whatever is left (should be nothing)
    for (std::size_t f = 0; f < fronts_.size(); ++f)
      if (fronts_[f].alive) {
        ++open_fronts_;
      }
    // finalize any vertex still referenced by a dead front (failure case)
    for (std::size_t v = 0; v < verts_.size(); ++v)
      if (verts_[v].refs > 0) {
        verts_[v].refs = 0;
        out_.finalize_vertex(v);
      }
    stats_.vertices = verts_.size();
    call_progress(visitor_, stats_.faces, open_fronts_ == 0 ? 1.0 : -1.0, 0);
#ifdef CGAL_AFM_PROFILE_TRIANGULATOR
    const double F = double(std::max<std::size_t>(1, stats_.faces));
    std::cerr << "profile per face: pops free " << prof_.pops[0] / F << " connect "
              << prof_.pops[1] / F << " retry " << prof_.pops[2] / F << " | free_candidate "
              << prof_.free_cand / F << " (projections " << prof_.proj / F << ", vgrid items/query "
              << prof_.vq_items / double(std::max<std::uint64_t>(1, prof_.vq))
              << ") | connection_candidate " << prof_.conn_cand / F << " edges/query "
              << prof_.conn_near / double(std::max<std::uint64_t>(1, prof_.conn_cand))
              << " | triangle_valid " << prof_.tv / F << " edges/test "
              << prof_.tv_edges / double(std::max<std::uint64_t>(1, prof_.tv)) << " fence preds/test "
              << prof_.tv_fence / double(std::max<std::uint64_t>(1, prof_.tv)) << " | meets_output "
              << prof_.mo / F << " tris/test "
              << prof_.mo_tris / double(std::max<std::uint64_t>(1, prof_.mo)) << " preds/test "
              << prof_.mo_pred / double(std::max<std::uint64_t>(1, prof_.mo)) << " | field evals "
              << prof_.field / F << "\n";
    for (const auto& ev : prof_.events)
      std::cerr << "  " << ev.first << " " << ev.second / F << "\n";
    for (const auto& ev : prof_.cycles)
      std::cerr << "  cycles " << ev.first << " " << ev.second / F << " per face\n";
#endif
  }

private:
  // ---------------------------------------------------------------- geometry helpers
  static std::array<double, 3> arr(const Point_3& p) {
    return {{CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z())}};
  }
  static double len(const Vector_3& v) { return std::sqrt(CGAL::to_double(v.squared_length())); }
  static Vector_3 unit(const Vector_3& v) {
    const double l = len(v);
    return l > 0 ? v / l : v;
  }
  static double dist(const Point_3& a, const Point_3& b) {
    return std::sqrt(CGAL::to_double(CGAL::squared_distance(a, b)));
  }
  static double quality(const Point_3& a, const Point_3& b, const Point_3& c) {
    // 2 r / R = 16 A^2 / (abc * (a+b+c)) * ... use the side formula q = (b+c-a)(c+a-b)(a+b-c)/(abc)
    const double la = dist(b, c), lb = dist(c, a), lc = dist(a, b);
    const double den = la * lb * lc;
    if (!(den > 0))
      return 0;
    const double q = (lb + lc - la) * (lc + la - lb) * (la + lb - lc) / den;
    return q > 0 ? q : 0;
  }
  static double seg_dist(const Point_3& p, const Point_3& a, const Point_3& b) {
    const Vector_3 ab = b - a;
    const double l2 = CGAL::to_double(ab.squared_length());
    double t = l2 > 0 ? CGAL::to_double((p - a) * ab) / l2 : 0;
    t = std::min(1.0, std::max(0.0, t));
    return dist(p, a + t * ab);
  }
  // Orientation reference of the edge f -> next(f): the normal of the triangle already built
  // on its right (reliable where the input's normals are not, e.g. across thin sheets and
  // creases), blended with the surface normals at its ends.
  Vector_3 edge_normal(int f) const {
    const Vector_3 n = verts_[fes_[f].v].n + verts_[fes_[fes_[f].next].v].n;
    return unit(fes_[f].tn * 2.0 + unit(n));
  }
  static Vector_3 triangle_normal(const Point_3& a, const Point_3& b, const Point_3& c) {
    return unit(CGAL::cross_product(b - a, c - a));
  }
  double fence_height(int v) const { return fence_scale_ * fence_factor_ * verts_[v].g; }
  // The fence of the front edge u -> w is the ruled quad between the posts u +- h(u) n(u) and
  // w +- h(w) n(w). Where the normals at u and w differ by an angle theta, the ruling halfway
  // along the edge is only cos(theta/2) as tall as the posts: on a surface that turns faster
  // than the guidance field resolves (a crest held up by the minimum edge length), a step
  // passed over such a sagging fence and crossed the front edge (skull_2.9.inr at the smallest
  // grid spacing, test_volume: a fold). The posts of such an edge grow by 1 / cos(theta/2) =
  // 2 / |n(u) + n(w)| (at most 4), so the whole fence is at least as tall as eq. 4.14 needs.
  // (A shared vertex keeps the post direction: the fences of consecutive edges still meet.)
  double fence_sag(int u, int w) const {
    const double s = len(verts_[u].n + verts_[w].n);
    return s >= 2.0 * 0.999 ? 1.0 : (s > 0.5 ? 2.0 / s : 4.0);
  }

  // ---------------------------------------------------------------- bookkeeping
  int new_vertex(const Point_3& p, const Vector_3& n) {
    Vertex v;
    v.p = p;
    v.n = unit(n);
    v.g = CGAL::to_double(field_(p));
    CGAL_AFM_COUNT(field, 1);
    v.refs = 0;
    verts_.push_back(v);
    adj_.emplace_back();
    const int id = static_cast<int>(verts_.size()) - 1;
    out_.add_vertex(static_cast<std::size_t>(id), v.p, v.n);
    // cells of about g: a clearance query of radius g/2 visits a few cells of a few vertices
    const std::array<double, 3> c = arr(v.p);
    vgrid_.insert(id, {{c[0], c[1], c[2], c[0], c[1], c[2]}}, 0.25 * v.g);
    return id;
  }
  int new_fe(int v, int front) {
    FE f;
    f.v = v;
    f.prev = f.next = -1;
    f.front = front;
    f.edge_stamp = 0;
    f.heap_stamp = 0;
    f.free_dead[0] = f.free_dead[1] = std::numeric_limits<unsigned>::max();
    f.conn_key = 2.0f;
    f.alive = true;
    f.tn = Vector_3(0, 0, 0);
    fes_.push_back(f);
    const int id = static_cast<int>(fes_.size()) - 1;
    {
      // the connection search's grid of front vertices (a front element keeps its vertex)
      const std::array<double, 3> c = arr(verts_[v].p);
      pgrid_.insert(id, {{c[0], c[1], c[2], c[0], c[1], c[2]}}, 0.25 * verts_[v].g);
    }
    ++verts_[v].refs;
    ++front_vertices_;
    stats_.max_front_size = std::max(stats_.max_front_size, front_vertices_);
    return id;
  }
  void kill_fe(int f) {
    fes_[f].alive = false;
    grid_.remove(f);
    pgrid_.remove(f);
    --front_vertices_;
    const int v = fes_[f].v;
    if (--verts_[v].refs == 0) {
      out_.finalize_vertex(static_cast<std::size_t>(v));
      std::vector<int>().swap(adj_[v]); // no new triangle will use v
    }
  }
  int new_front() {
    fronts_.push_back(Front{0, -1, true});
    ++stats_.fronts_created;
    return static_cast<int>(fronts_.size()) - 1;
  }
  // the edge f -> next(f) changed: register it in the grid
  void edge_changed(int f) {
    FE& e = fes_[f];
    ++e.edge_stamp;
    // the bounding box of the fence at full height (fence_scale_ <= 1 only lowers it)
    const Vertex& U = verts_[e.v];
    const Vertex& W = verts_[fes_[e.next].v];
    const double sag = fence_sag(e.v, fes_[e.next].v);
    const double hu = sag * fence_factor_ * U.g, hw = sag * fence_factor_ * W.g;
    std::array<double, 6> fbox = bbox_of(U.p - hu * U.n, W.p - hw * W.n, W.p + hw * W.n);
    extend(fbox, U.p + hu * U.n);
    // (stored at the level of at least kLevelLift g(u): see min_item_size())
    grid_.insert(f, fbox, std::max(max_side(fbox), kLevelLift * U.g));
  }
  void link(int a, int b) {
    fes_[a].next = b;
    fes_[b].prev = a;
  }
  void push_free(int f) {
    FE& e = fes_[f];
    ++e.heap_stamp;
    Entry en;
    en.cls = FREE;
    en.key = static_cast<float>(predicted_quality(f));
    en.seq = seq_++;
    en.fe = f;
    en.stamp = e.heap_stamp;
    en.target = -1;
    en.ops = ops_;
    push(en);
  }

  // ---------------------------------------------------------------- working areas
  // Section 4.8.1: all triangles, free and connection, are built inside a working area (a ball
  // of radius area_factor * g around its center) before the triangulation moves on, which keeps
  // the fronts short: without it every connection waits until the whole surface is covered by
  // free triangles and the fronts hold about half of the vertices. Entries of edges inside the
  // area go to the local heap, the others to the global heap.
  bool in_area(int f) const {
    if (area_disabled_)
      return true;
    const Point_3& a = verts_[fes_[f].v].p;
    const Point_3& b = verts_[fes_[fes_[f].next].v].p;
    return CGAL::to_double(CGAL::squared_distance(CGAL::midpoint(a, b), area_center_)) <=
           area_radius_ * area_radius_;
  }
  void push(const Entry& en) {
    CGAL_AFM_EVENT(en.cls == FREE ? "push free" : en.cls == CONNECT ? (en.target >= 0 ? "push connect target" : "push connect deferred") : "push retry");
    if (in_area(en.fe))
      heap_.push(en);
    else
      global_.push(en);
  }
  bool entry_valid(const Entry& en) const {
    return fes_[en.fe].alive && fes_[en.fe].heap_stamp == en.stamp &&
           fronts_[fes_[en.fe].front].alive;
  }
  // moves the working area to the best edge outside it; false if there is none
  bool move_area() {
    while (!heap_.empty()) {
      if (entry_valid(heap_.top()))
        global_.push(heap_.top());
      heap_.pop();
    }
    while (!global_.empty() && !entry_valid(global_.top()))
      global_.pop();
    if (global_.empty())
      return false;
    const int f = global_.top().fe;
    area_center_ = CGAL::midpoint(verts_[fes_[f].v].p, verts_[fes_[fes_[f].next].v].p);
    area_radius_ = opt_.area_factor * verts_[fes_[f].v].g;
    std::vector<Entry> outside;
    while (!global_.empty()) {
      const Entry en = global_.top();
      global_.pop();
      if (!entry_valid(en))
        continue;
      if (in_area(en.fe))
        heap_.push(en);
      else
        outside.push_back(en);
    }
    global_ = std::priority_queue<Entry>(std::less<Entry>(), std::move(outside));
    return true;
  }
  // the top of the local heap can do nothing until something changes
  bool local_stuck() const {
    return heap_.empty() || (heap_.top().cls == RETRY && heap_.top().ops == ops_);
  }
  // the FE f and its neighbours changed: their edges must be re-evaluated
  void touch(int f) {
    const int p = fes_[f].prev;
    push_free(f);
    if (p != f)
      push_free(p);
    const int pp = fes_[p].prev;
    if (pp != f && pp != p)
      push_free(pp);
  }

  double predicted_quality(int fa) const {
    // quality of the free triangle the edge would get, with sides |ab|, g(a), g(b): quantized,
    // so that among equally good candidates the oldest edge goes first (short, regular fronts)
    const FE& a = fes_[fa];
    const Vertex& va = verts_[a.v];
    const Vertex& vb = verts_[fes_[a.next].v];
    const double l = dist(va.p, vb.p);
    double da, db;
    target_lengths(l, va.g, vb.g, da, db);
    const double den = l * da * db;
    double q = den > 0 ? (da + db - l) * (db + l - da) * (l + da - db) / den : 0;
    return std::floor(std::max(0.0, q) * 10.0) / 10.0;
  }

  // side lengths of the free triangle on an edge of length l between vertices with guidance
  // values ga, gb: (ga, gb) when the triangle (l, ga, gb) has longest/shortest <= eta, else an
  // isosceles triangle with legs clamp((ga+gb)/2, l/eta, l*eta) (Section 4.3.5: free triangles
  // keep longest/shortest <= eta).
  void target_lengths(double l, double ga, double gb, double& da, double& db) const {
    da = ga;
    db = gb;
    const double mx = std::max(l, std::max(ga, gb)), mn = std::min(l, std::min(ga, gb));
    if (mx <= opt_.eta * mn)
      return;
    const double eta = opt_.eta * (1.0 - 1e-9);
    const double d = std::min(l * eta, std::max(l / eta, 0.5 * (ga + gb)));
    da = db = d;
  }

  // ---------------------------------------------------------------- initialization
  void init_boundary_front(const std::vector<Point_3>& loop) {
    if (loop.size() < 3)
      return;
    // 1D advancing front along the closed polyline: each new point at chord distance g(x) from
    // the previous one (Section 4.4.1)
    const std::size_t m = loop.size();
    std::vector<Point_3> pts;
    pts.push_back(loop[0]);
    std::vector<double> gs;
    gs.push_back(CGAL::to_double(field_(loop[0])));
    std::size_t seg = 0; // current polyline segment [seg, seg+1]
    Point_3 cur = loop[0];
    double total = 0;
    for (std::size_t i = 0; i < m; ++i)
      total += dist(loop[i], loop[(i + 1) % m]);
    for (std::size_t guard = 0; guard < 100 * m + 1000000; ++guard) {
      const double d = gs.back();
      // find the first point after cur on segments seg.. at distance d from cur
      bool found = false;
      while (seg < m) {
        // the first crossing of the sphere (cur, d) along the polyline is the larger root on
        // the first segment that leaves the sphere
        const Point_3& s1 = loop[(seg + 1) % m];
        const Point_3 a = loop[seg];
        const Vector_3 ab = s1 - a;
        const Vector_3 ac = a - cur;
        const double A = CGAL::to_double(ab.squared_length());
        const double B = 2.0 * CGAL::to_double(ab * ac);
        const double C = CGAL::to_double(ac.squared_length()) - d * d;
        const double disc = B * B - 4 * A * C;
        if (A > 0 && disc >= 0) {
          const double t = (-B + std::sqrt(disc)) / (2 * A);
          if (t >= 0 && t <= 1) {
            cur = a + t * ab;
            found = true;
            break;
          }
        }
        ++seg;
      }
      if (!found)
        break;
      pts.push_back(cur);
      gs.push_back(CGAL::to_double(field_(cur)));
    }
    // the last gap (back to loop[0]) is shorter than g: merge or even it out
    if (pts.size() >= 2) {
      const double last_gap = dist(pts.back(), pts.front());
      if (last_gap < 0.5 * gs.back() && pts.size() > 3) {
        pts.pop_back();
        gs.pop_back();
      }
    }
    if (pts.size() < 3) {
      // a tiny loop: three points evenly spaced by arc length
      pts.clear();
      std::vector<double> acc(m + 1, 0.0);
      for (std::size_t i = 0; i < m; ++i)
        acc[i + 1] = acc[i] + dist(loop[i], loop[(i + 1) % m]);
      for (int k = 0; k < 3; ++k) {
        const double s = total * k / 3.0;
        std::size_t i = std::upper_bound(acc.begin(), acc.end(), s) - acc.begin() - 1;
        i = std::min(i, m - 1);
        const double sl = acc[i + 1] - acc[i];
        const double t = sl > 0 ? (s - acc[i]) / sl : 0;
        pts.push_back(loop[i] + t * (loop[(i + 1) % m] - loop[i]));
      }
    }
    const int front = new_front();
    int first = -1, prev = -1;
    for (const Point_3& p : pts) {
      const int v = new_vertex(p, surface_.normal(p));
      const int f = new_fe(v, front);
      if (first < 0)
        first = f;
      else
        link(prev, f);
      prev = f;
    }
    link(prev, first);
    fronts_[front].size = static_cast<int>(pts.size());
    fronts_[front].head = first;
    int f = first;
    do {
      edge_changed(f);
      f = fes_[f].next;
    } while (f != first);
    do {
      push_free(f);
      f = fes_[f].next;
    } while (f != first);
  }

  // Is q (a point of the surface) on the output built so far: within `r` of an output triangle?
  bool on_output(const Point_3& q, double r) {
    const std::array<double, 3> c = arr(q);
    const double r2 = r * r;
    bool hit = false;
    tgrid_.query(
        {{c[0] - r, c[1] - r, c[2] - r, c[0] + r, c[1] + r, c[2] + r}}, [&](int t) {
          if (hit)
            return;
          const std::array<int, 3>& T = tris_[t];
          hit =
              CGAL::to_double(CGAL::squared_distance(
                  q, typename K::Triangle_3(verts_[T[0]].p, verts_[T[1]].p, verts_[T[2]].p))) <= r2;
        });
    return hit;
  }

  // starts a front from a seed triangle at `s`; false if `s` cannot be projected or lies on
  // the output already
  bool init_seed(const Point_3& s) {
    Point_3 q;
    Vector_3 n;
    if (!surface_.project(s, q, n))
      return false;
    n = unit(n);
    const double g = CGAL::to_double(field_(q));
    // The output deviates from the surface by at most xi * e <= 2 xi g near q (eq. 4.14): a
    // point of an already meshed component is within that distance of the output. A floor of
    // 0.25 g (the fence floor) covers inputs that are not smooth.
    if (on_output(q, fence_factor_ * g)) {
      ++stats_.seeds_skipped;
      return false;
    }
    // tangent frame
    Vector_3 t1 = CGAL::cross_product(
        n, std::abs(CGAL::to_double(n.x())) < 0.6 ? Vector_3(1, 0, 0) : Vector_3(0, 1, 0));
    t1 = unit(t1);
    Point_3 p1;
    Vector_3 n1;
    if (!surface_.project(q + g * t1, p1, n1))
      return false;
    const double l = dist(q, p1);
    if (!(l > 0))
      return false;
    const Vector_3 left = unit(CGAL::cross_product(n + unit(n1), p1 - q));
    const Point_3 mid = q + 0.5 * (p1 - q);
    const double h = std::sqrt(std::max(0.0, g * g - 0.25 * l * l));
    Point_3 p2;
    Vector_3 n2;
    if (!surface_.project_on_ring(q, p1, g, g, mid + h * left, n, p2, n2) &&
        !surface_.project(mid + h * left, p2, n2))
      return false;
    const int v0 = new_vertex(q, n), v1 = new_vertex(p1, n1), v2 = new_vertex(p2, n2);
    emit_triangle(v0, v1, v2);
    ++stats_.seed_triangles;
    const int front = new_front();
    // front v0 -> v2 -> v1 -> v0 (the triangle lies on the right)
    const int f0 = new_fe(v0, front), f2 = new_fe(v2, front), f1 = new_fe(v1, front);
    link(f0, f2);
    link(f2, f1);
    link(f1, f0);
    fronts_[front].size = 3;
    fronts_[front].head = f0;
    for (int f : {f0, f2, f1}) {
      fes_[f].tn = triangle_normal(verts_[v0].p, verts_[v1].p, verts_[v2].p);
      edge_changed(f);
    }
    for (int f : {f0, f2, f1})
      push_free(f);
    return true;
  }

  bool adjacent(int x, int y) const {
    const std::vector<int>& ax = adj_[x];
    return std::find(ax.begin(), ax.end(), y) != ax.end();
  }
  void add_adjacency(int x, int y) {
    if (!adjacent(x, y)) {
      adj_[x].push_back(y);
      adj_[y].push_back(x);
    }
  }

  void emit_triangle(int a, int b, int c) {
    CGAL_AFM_TIMER("emit_triangle");
    add_adjacency(a, b);
    add_adjacency(b, c);
    add_adjacency(c, a);
    // register the triangle for the intersection guard
    const Point_3 &pa = verts_[a].p, &pb = verts_[b].p, &pc = verts_[c].p;
    const double e = std::max(dist(pa, pb), std::max(dist(pb, pc), dist(pc, pa)));
    tris_.push_back({{a, b, c}});
    const std::array<double, 6> tb = bbox_of(pa, pb, pc);
    // (stored at the level of at least kLevelLift g(a): see min_item_size())
    tgrid_.insert(static_cast<int>(tris_.size()) - 1, tb,
                  std::max(max_side(tb), kLevelLift * verts_[a].g));
    out_.add_triangle(static_cast<std::size_t>(a), static_cast<std::size_t>(b),
                      static_cast<std::size_t>(c));
    ++stats_.faces;
    stats_.max_edge_length = std::max(stats_.max_edge_length, e);
    area_done_ += 0.5 * len(CGAL::cross_product(pb - pa, pc - pa));
    if ((stats_.faces & 4095) == 0)
      call_progress(visitor_, stats_.faces, total_area_ > 0 ? area_done_ / total_area_ : -1.0, 0);
  }

  // ---------------------------------------------------------------- validity tests
  // Sector test at front element f: is x strictly inside the free sector of f?
  bool in_sector(int f, const Point_3& x) const {
    const FE& e = fes_[f];
    const Vertex& v = verts_[e.v];
    const Point_3& next = verts_[fes_[e.next].v].p;
    const Point_3& prev = verts_[fes_[e.prev].v].p;
    // the free sector at v goes counterclockwise from (next - v) to (prev - v)
    return pred_.sector_contains(v.p, v.p + v.n, next, prev, x);
  }

  // Is the triangle with corners P[i] valid against the fronts? vid[i] is the vertex id of a
  // corner (-1 for a new vertex), fe[i] its front element (-1 for a new vertex).
  // Tests (all decisions exact): each existing corner sees the two others inside its free
  // sector (unless they are its front neighbours); the triangle is counterclockwise seen from
  // the normals; no fence of a nearby front edge is crossed (Section 4.4.3). With `clearance`,
  // a new vertex must also keep its distance from the fronts.
  bool triangle_valid(const std::array<Point_3, 3>& P, const std::array<int, 3>& vid,
                      const std::array<int, 3>& fe, const Vector_3& normal, double gbar,
                      double clearance, bool check_sectors = true, int skip_front = -1) {
    CGAL_AFM_TIMER("triangle_valid");
    for (int i = 0; i < 3; ++i) {
      if (fe[i] < 0 || !check_sectors)
        continue;
      const FE& e = fes_[fe[i]];
      const int nv = fes_[e.next].v, pv = fes_[e.prev].v;
      for (int j = 0; j < 3; ++j) {
        if (j == i)
          continue;
        if (vid[j] >= 0 && (vid[j] == nv || vid[j] == pv))
          continue;
        if (!in_sector(fe[i], P[j]))
          return CGAL_AFM_EVENT("tv fail sector"), false;
      }
    }
    // combinatorics: a directed edge x -> y of the triangle either is new or is the front
    // edge x -> y (an existing interior edge would get a third triangle)
    for (int i = 0; i < 3; ++i) {
      const int x = vid[i], y = vid[(i + 1) % 3];
      if (x < 0 || y < 0 || !adjacent(x, y))
        continue;
      // (the front element of y must be the one after x's: at a vertex the fronts pass twice,
      // another front element of y would leave the front edge x -> y open behind the triangle)
      if (fe[i] >= 0 && fes_[fes_[fe[i]].next].v == y &&
          (fe[(i + 1) % 3] < 0 || fes_[fe[i]].next == fe[(i + 1) % 3]))
        continue;
      return CGAL_AFM_EVENT("tv fail combinatorics"), false;
    }
    if (!pred_.positive_triangle(P[0], P[1], P[2], P[0] + normal))
      return CGAL_AFM_EVENT("tv fail orientation"), false;
    // the triangle must face the way the surface does at each existing corner: a connection
    // across a thin part of the surface (the two sides have opposite normals) would make a
    // tunnel that no fence sees
    {
      const Vector_3 nt = CGAL::cross_product(P[1] - P[0], P[2] - P[0]);
      for (int i = 0; i < 3; ++i)
        if (vid[i] >= 0 && !(CGAL::to_double(nt * verts_[vid[i]].n) > 0))
          return CGAL_AFM_EVENT("tv fail normals"), false;
    }
    CGAL_AFM_EVENT("tv grid query");

    std::array<double, 6> tb = bbox_of(P[0], P[1], P[2]);
    const int new_corner = (vid[0] < 0) ? 0 : (vid[1] < 0) ? 1 : (vid[2] < 0) ? 2 : -1;
    // the new edges of a connection triangle (between existing vertices not yet joined)
    bool new_edge[3] = {false, false, false};
    if (new_corner < 0)
      for (int i = 0; i < 3; ++i)
        new_edge[i] = !adjacent(vid[i], vid[(i + 1) % 3]);
    const double connection_clearance = opt_.connection_clearance * fence_scale_ * gbar;
    double margin = 0;
    if (new_corner >= 0 && clearance > 0)
      margin =
          std::max(opt_.vertex_clearance, std::max(opt_.edge_clearance, opt_.new_edge_clearance)) *
          clearance * gbar;
    if (new_corner < 0)
      margin = std::max(margin, connection_clearance);
    margin = 1.001 * margin + 1e-12 * gbar;
    // the nearby front edges: an edge whose fence box (at full height) is farther from the
    // triangle's box than every clearance distance can neither be too close nor have its fence
    // crossed
    CGAL_AFM_TIMER2(tq, "tv grid query+loop");
    candidates_.clear();
#ifdef CGAL_AFM_PROFILE_TRIANGULATOR
    const grid_cells::Probe_counters pc0 = grid_cells::probe_counters();
#endif
    {
      const std::array<double, 6> qb{{tb[0] - margin, tb[1] - margin, tb[2] - margin,
                                       tb[3] + margin, tb[4] + margin, tb[5] + margin}};
      grid_.query(qb, [&](int f) { candidates_.push_back(f); }, min_item_size(qb, vid));
    }
#ifdef CGAL_AFM_PROFILE_TRIANGULATOR
    count_probes("tgrid", pc0);
    CGAL_AFM_EVENT_N("tgrid items found", candidates_.size());
#endif
    CGAL_AFM_COUNT(tv, 1);
    CGAL_AFM_COUNT(tv_edges, candidates_.size());
    bool new_side[3]; // the new edges, tested against the front in the tangent plane
    for (int i = 0; i < 3; ++i)
      new_side[i] =
          new_corner >= 0 ? (i == new_corner || (i + 1) % 3 == new_corner) : new_edge[i];
    const double crossing_height = crossing_.height_factor * gbar;
    crossing_.set_axis(normal);
    for (int f : candidates_) {
      const FE& e = fes_[f];
      if (e.front == skip_front)
        continue;
      const int u = e.v, w = fes_[e.next].v;
      int shared_u = -1, shared_w = -1;
      for (int i = 0; i < 3; ++i) {
        if (vid[i] == u)
          shared_u = i;
        if (vid[i] == w)
          shared_w = i;
      }
      if (shared_u >= 0 && shared_w >= 0)
        continue; // the edge is an edge of the triangle
      const Vertex& U = verts_[u];
      const Vertex& W = verts_[w];
      for (int i = 0; i < 3; ++i) {
        const int x = vid[i], y = vid[(i + 1) % 3];
        if (new_side[i] && x != u && x != w && y != u && y != w &&
            crossing_.crosses(P[i], P[(i + 1) % 3], U.p, W.p, U.n, W.n, crossing_height))
          return CGAL_AFM_EVENT("tv fail crossing"), false;
      }
      if (new_corner >= 0 && clearance > 0) {
        const Point_3& p = P[new_corner];
        if (shared_u < 0 && dist(p, U.p) < opt_.vertex_clearance * clearance * gbar)
          return CGAL_AFM_EVENT("tv fail clearance"), false;
        if (shared_u < 0 && shared_w < 0 &&
            seg_dist(p, U.p, W.p) < opt_.edge_clearance * clearance * gbar)
          return CGAL_AFM_EVENT("tv fail clearance"), false;
        if (shared_u < 0)
          for (int i = 0; i < 3; ++i)
            if (i != new_corner &&
                seg_dist(U.p, p, P[i]) < opt_.new_edge_clearance * clearance * gbar)
              return CGAL_AFM_EVENT("tv fail clearance"), false;
      }
      // a new edge of a connection must not pass (almost) through a front vertex: the fences
      // of its two front edges meet at the vertex, and a segment through the gap between them
      // leaves a front pinched at a point, which no triangulation can close
      if (new_corner < 0 && shared_u < 0)
        for (int i = 0; i < 3; ++i)
          if (new_edge[i] && seg_dist(U.p, P[i], P[(i + 1) % 3]) < connection_clearance)
            return CGAL_AFM_EVENT("tv fail conn clearance"), false;
      const double sag = fence_sag(u, w);
      const double hu = sag * fence_height(u), hw = sag * fence_height(w);
      const Point_3 f0 = U.p - hu * U.n, f1 = W.p - hw * W.n, f2 = W.p + hw * W.n,
                    f3 = U.p + hu * U.n;
      std::array<double, 6> fb = bbox_of(f0, f1, f2);
      extend(fb, f3);
      if (!overlap(tb, fb))
        continue;
      CGAL_AFM_COUNT(tv_fence, 1);
      if (shared_u < 0 && shared_w < 0) {
        if (pred_.triangle_fence_intersection(P[0], P[1], P[2], f0, f1, f2, f3))
          return CGAL_AFM_EVENT("tv fail fence"), false;
      } else {
        // one shared corner s: the opposite side of the triangle must not cross the fence, and
        // the fence post at the other end must not pierce the triangle
        const int s = shared_u >= 0 ? shared_u : shared_w;
        const Point_3& o1 = P[(s + 1) % 3];
        const Point_3& o2 = P[(s + 2) % 3];
        if (pred_.segment_fence_intersection(o1, o2, f0, f1, f2, f3))
          return CGAL_AFM_EVENT("tv fail fence"), false;
        const Point_3 post0 = shared_u >= 0 ? f1 : f0;
        const Point_3 post1 = shared_u >= 0 ? f2 : f3;
        if (pred_.segment_triangle_intersection(post0, post1, P[0], P[1], P[2]))
          return CGAL_AFM_EVENT("tv fail fence"), false;
      }
    }
    if (meets_output(P, vid))
      return CGAL_AFM_EVENT("tv fail meets_output"), false;
    CGAL_AFM_EVENT("tv ok");
    return true;
  }

  // Intersection guard: does the candidate triangle meet an output triangle improperly? The
  // fences only stand along the fronts; across sharp creases and folds of the input a
  // triangle can pass beside a fence into the meshed region. Exact tests: triangles sharing no
  // vertex must be disjoint; triangles sharing one vertex must not have the opposite side of
  // one meet the other.
  bool meets_output(const std::array<Point_3, 3>& P, const std::array<int, 3>& vid) {
    CGAL_AFM_TIMER("meets_output");
    const std::array<double, 6> tb = bbox_of(P[0], P[1], P[2]);
    bool hit = false;
    CGAL_AFM_COUNT(mo, 1);
    tgrid_.query(tb, [&](int t) {
          if (hit)
            return;
          CGAL_AFM_COUNT(mo_tris, 1);
          const std::array<int, 3>& T = tris_[t];
          const Point_3 &q0 = verts_[T[0]].p, &q1 = verts_[T[1]].p, &q2 = verts_[T[2]].p;
          int shared = 0, si = -1, sj = -1;
          for (int i = 0; i < 3; ++i)
            for (int j = 0; j < 3; ++j)
              if (vid[i] >= 0 && vid[i] == T[j]) {
                ++shared;
                si = i;
                sj = j;
              }
          if (shared >= 2)
            return;
          if (shared == 0) {
            hit = pred_.triangle_triangle_intersection(P[0], P[1], P[2], q0, q1, q2);
            return;
          }
          const Point_3 Q[3] = {q0, q1, q2};
          hit = pred_.segment_triangle_intersection(P[(si + 1) % 3], P[(si + 2) % 3], q0, q1, q2) ||
                pred_.segment_triangle_intersection(Q[(sj + 1) % 3], Q[(sj + 2) % 3], P[0], P[1],
                                                    P[2]);
        }, min_item_size(tb, vid));
    return hit;
  }

  // The fence boxes and the output triangles are stored in their grids at the level of their
  // size or of kLevelLift g at their first vertex u, whichever is larger: s >= lambda g(u),
  // lambda = kLevelLift. An item whose box meets the query box Q contains u, so u is within
  // diam(Q) + sqrt(3) s of a corner c of Q's triangle (an existing vertex, g known), and g being
  // (1 - 1/eta)-Lipschitz (L), g(u) >= g(c) - L (diam(Q) + sqrt(3) s): together,
  // s >= lambda (g(c) - L diam(Q)) / (1 + lambda L sqrt(3)). The levels of smaller items hold
  // no item the query can report and are skipped (the reported items are the same). 0 when no
  // corner is an existing vertex.
  double min_item_size(const std::array<double, 6>& q, const std::array<int, 3>& vid) const {
    const int c = vid[0] >= 0 ? vid[0] : vid[1] >= 0 ? vid[1] : vid[2];
    if (c < 0)
      return 0.0;
    double d2 = 0, mx = 0;
    for (int i = 0; i < 3; ++i) {
      d2 += CGAL::square(q[i + 3] - q[i]);
      mx = std::max(mx, std::max(std::abs(q[i]), std::abs(q[i + 3])));
    }
    // (plus the float rounding of the stored boxes, and a margin for the rounding of g)
    const double L = 1.01 * (1.0 - 1.0 / opt_.eta);
    const double diam = std::sqrt(d2) + 1e-6 * mx;
    const double g = verts_[c].g;
    const double s = 0.99 * kLevelLift * (g - L * diam) / (1.0 + kLevelLift * L * std::sqrt(3.0));
    return s > 1e-9 * g ? s - 1e-9 * g : 0.0;
  }
  static double max_side(const std::array<double, 6>& b) {
    return std::max(b[3] - b[0], std::max(b[4] - b[1], b[5] - b[2]));
  }
  static std::array<double, 6> bbox_of(const Point_3& a, const Point_3& b, const Point_3& c) {
    std::array<double, 6> bb{{CGAL::to_double(a.x()), CGAL::to_double(a.y()),
                              CGAL::to_double(a.z()), CGAL::to_double(a.x()),
                              CGAL::to_double(a.y()), CGAL::to_double(a.z())}};
    extend(bb, b);
    extend(bb, c);
    return bb;
  }
  static void extend(std::array<double, 6>& bb, const Point_3& p) {
    const double x[3] = {CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z())};
    for (int d = 0; d < 3; ++d) {
      bb[d] = std::min(bb[d], x[d]);
      bb[d + 3] = std::max(bb[d + 3], x[d]);
    }
  }
  static bool overlap(const std::array<double, 6>& a, const std::array<double, 6>& b) {
    for (int d = 0; d < 3; ++d)
      if (a[d] > b[d + 3] || b[d] > a[d + 3])
        return false;
    return true;
  }

  // ---------------------------------------------------------------- candidates
  struct Cand {
    double score; // quality of the triangle and of the small fronts it forces
    float key;    // quality of the triangle (the entry key of the connection)
    int f;
  };
  struct Free_candidate {
    Point_3 p;
    Vector_3 n;
  };
  struct Projection_cache_entry {
    int fe;
    unsigned stamp;
    int slot;
    Point_3 q;
    Vector_3 n;
  };

  // Is an output vertex other than a and b (vertex ids) closer than r to x, a point at
  // distance d_a from a? (g is (1 - 1/eta)-Lipschitz: such a vertex v has
  // |g(v) - g(a)| <= (1 - 1/eta) (r + d_a); vgrid_ holds vertices at 0.25 g(v))
  bool near_output_vertex(const Point_3& x, double r, int a, int b, double d_a) {
    bool near = false;
    const std::array<double, 3> px = arr(x);
    CGAL_AFM_COUNT(vq, 1);
    const double ga = verts_[a].g;
    const double spread = 1.01 * (1.0 - 1.0 / opt_.eta) * (r + d_a) + 1e-12 * ga;
    vgrid_.query(
        {{px[0] - r, px[1] - r, px[2] - r, px[0] + r, px[1] + r, px[2] + r}},
        [&](int v) {
          CGAL_AFM_COUNT(vq_items, 1);
          if (!near && v != a && v != b && dist(verts_[v].p, x) < r)
            near = true;
        },
        0.25 * (ga - spread), 0.25 * (ga + spread));
    return near;
  }

  // The free triangle of edge fa -> next(fa), scaled by `scale`; false on interference.
  // A failure that no later step can undo (the tentative vertex cannot be placed, or lands
  // too close to an output vertex: output vertices are never removed) is remembered for the
  // edge's current version, for the two (scale, clearance) pairs of the unrelaxed steps, so
  // an edge touched again and again by its neighbours is not projected again.
  bool free_candidate(int fa, double scale, double clearance, Free_candidate& fc) {
    const int slot = (scale == 1.0 && clearance == 1.0) ? 0
                     : (scale == 0.75 && clearance == 0.8) ? 1
                                                          : -1;
    FE& e = fes_[fa];
    CGAL_AFM_EVENT(slot == 0 ? "free call s0" : slot == 1 ? "free call s1" : "free call relaxed");
    if (slot >= 0 && e.free_dead[slot] == e.edge_stamp)
      return CGAL_AFM_EVENT("free dead skip"), false;
    bool permanent = false;
    const bool ok = free_candidate_impl(fa, scale, clearance, slot, fc, permanent);
    if (!ok && permanent && slot >= 0)
      e.free_dead[slot] = e.edge_stamp;
    CGAL_AFM_EVENT(ok ? "free ok" : permanent ? "free fail placement" : "free fail tv");
    return ok;
  }
  bool free_candidate_impl(int fa, double scale, double clearance, int slot, Free_candidate& fc,
                           bool& permanent) {
    CGAL_AFM_TIMER("free_candidate_impl");
    permanent = true;
    CGAL_AFM_COUNT(free_cand, 1);
    const FE& a = fes_[fa];
    const int fb = a.next;
    const Vertex& va = verts_[a.v];
    const Vertex& vb = verts_[fes_[fb].v];
    const double l = dist(va.p, vb.p);
    if (!(l > 0))
      return false;
    double da, db;
    target_lengths(l, va.g * scale, vb.g * scale, da, db);
    if (scale < 1) { // relaxed: keep a valid triangle
      da = std::max(da, 0.55 * l);
      db = std::max(db, 0.55 * l);
    }
    // ring of points at distances da, db
    const double x = (l * l + da * da - db * db) / (2 * l);
    const double r2 = da * da - x * x;
    if (!(r2 > 0))
      return false;
    const Vector_3 nbar = edge_normal(fa);
    Point_3 q;
    Vector_3 nq;
    // the tentative vertex depends only on the edge's current version and the scale: an edge
    // evaluated again (its free triangle was blocked by a front that may have moved since)
    // reuses it from a small direct-mapped cache
    Projection_cache_entry* ce =
        slot >= 0 ? &projection_cache_[(static_cast<std::size_t>(fa) * 2 + slot) &
                                       (projection_cache_.size() - 1)]
                  : nullptr;
    if (ce && ce->fe == fa && ce->slot == slot && ce->stamp == a.edge_stamp) {
      q = ce->q;
      nq = ce->n;
      CGAL_AFM_EVENT("proj cache hit");
    } else {
#ifdef CGAL_AFM_PROFILE_TRIANGULATOR
      if (slot >= 0 && !prof_.projected.insert((std::uint64_t(fa) << 34) | (std::uint64_t(slot) << 32) | a.edge_stamp).second)
        CGAL_AFM_EVENT("proj repeated (cache evicted)");
#endif
      const Vector_3 axis = (vb.p - va.p) / l;
      const Point_3 c = va.p + x * axis;
      Vector_3 left = CGAL::cross_product(nbar, axis);
      if (!(len(left) > 1e-12))
        return false;
      left = unit(left);
      const Point_3 t = c + std::sqrt(r2) * left;
      // The new vertex must not land in the meshed region behind the fronts (below): nor may
      // the tentative point, by a slightly smaller distance, which rejects most of the edges
      // whose free triangle would fail that test (a front across a gap narrower than the
      // triangle) before their projection
      if (near_output_vertex(t, kTentativeClearance * opt_.interior_clearance * 0.5 * (da + db),
                             a.v, fes_[fb].v, da))
        return CGAL_AFM_EVENT("place fail near vertex (tentative)"), false;
      CGAL_AFM_COUNT(proj, 1);
      CGAL_AFM_TIMER2(tp, "projection");
      if (!surface_.project_on_ring(va.p, vb.p, FT(da), FT(db), t, nbar, q, nq)) {
        CGAL_AFM_EVENT("proj ring failed");
        if (!surface_.project(t, q, nq))
          return CGAL_AFM_EVENT("place fail project"), false;
        // the fallback does not preserve edge lengths: keep the free-triangle ratio bound
        const double e1 = dist(q, va.p), e2 = dist(q, vb.p);
        const double mx = std::max(l, std::max(e1, e2)), mn = std::min(l, std::min(e1, e2));
        if (!(mx <= opt_.eta * mn))
          return CGAL_AFM_EVENT("place fail ratio"), false;
      }
      nq = unit(nq);
      if (!(CGAL::to_double(nq * (va.n + vb.n)) > 0))
        return CGAL_AFM_EVENT("place fail normal"), false;
      if (!(CGAL::to_double(nq * nbar) > 0.2))
        return CGAL_AFM_EVENT("place fail normal"), false;
      if (ce)
        *ce = Projection_cache_entry{fa, a.edge_stamp, slot, q, nq};
    }
    fc.p = q;
    fc.n = nq;
    const double gbar = 0.5 * (da + db);
    // the new vertex must not land in the meshed region behind the fronts, which has no fences
    // (a fold of the input can carry a projected point over a fence): no output vertex other
    // than a and b may be that close
    if (near_output_vertex(q, opt_.interior_clearance * gbar, a.v, fes_[fb].v, dist(q, va.p)))
      return CGAL_AFM_EVENT("place fail near vertex"), false;
    permanent = false;
    return triangle_valid({{va.p, vb.p, q}}, {{a.v, fes_[fb].v, -1}}, {{fa, fb, -1}}, nbar + nq,
                          gbar, clearance);
  }

  // the best connection triangle (a, b, v) for edge fa -> next(fa); returns the FE of v or -1
  // (with `allow_merge` false, only vertices of the same front: the relaxed tests of a stuck
  // triangulation must not join two fronts, which could bridge two free regions)
  int connection_candidate(int fa, double radius_scale, bool allow_merge = true) {
    connection_candidates(fa, radius_scale, allow_merge);
    score_connection_candidates(fa);
    return first_valid_connection(fa);
  }
  // Lists the connection candidates (a, b, v) of edge fa -> next(fa) in conn_cands_ (not yet
  // scored, see score_connection_candidates()). Returns the largest key (triangle quality) of
  // a candidate, an upper bound of the key of the connection first_valid_connection() will
  // find, or -1 if there is no candidate.
  float connection_candidates(int fa, double radius_scale, bool allow_merge) {
    CGAL_AFM_TIMER("connection_candidates");
    const FE& a = fes_[fa];
    const int fb = a.next;
    const Vertex& va = verts_[a.v];
    const Vertex& vb = verts_[fes_[fb].v];
    const double l = dist(va.p, vb.p);
    const double gmax = std::max(l, std::max(va.g, vb.g));
    const std::array<double, 3> pa = arr(va.p), pb = arr(vb.p);
    const std::array<double, 3> mid{
        {0.5 * (pa[0] + pb[0]), 0.5 * (pa[1] + pb[1]), 0.5 * (pa[2] + pb[2])}};
    const double R = 1.6 * gmax * radius_scale;
    std::vector<Cand>& cands = conn_cands_;
    cands.clear();
    near_.clear();
    float bound = -1.0f;
#ifdef CGAL_AFM_PROFILE_TRIANGULATOR
    const grid_cells::Probe_counters pc0 = grid_cells::probe_counters();
#endif
    // the candidates lie in the half ball on the left of the edge: query its bounding box
    // (padded: the side test below decides)
    std::array<double, 6> qb;
    double d[3]; // the unit direction to the left of the edge
    bool side_test = false;
    {
      const Vector_3 sv = CGAL::cross_product(edge_normal(fa), vb.p - va.p);
      const Vector_3 side = unit(sv);
      d[0] = CGAL::to_double(side.x());
      d[1] = CGAL::to_double(side.y());
      d[2] = CGAL::to_double(side.z());
      // (the direction is accurate when the edge is far from parallel to the normal)
      side_test = len(sv) > 0.1 * l;
      const double pad = 1e-6 * R;
      for (int i = 0; i < 3; ++i) {
        // the extent of {x : |x - mid| <= R, (x - mid).side >= 0} along axis i
        const double disk = R * std::sqrt(std::max(0.0, 1.0 - d[i] * d[i]));
        qb[i] = mid[i] - (d[i] <= 0 ? R : disk) - pad;
        qb[i + 3] = mid[i] + (d[i] >= 0 ? R : disk) + pad;
      }
    }
    // (a front vertex v within R of the midpoint is within R + l/2 of a, so g being
    // (1 - 1/eta)-Lipschitz, |g(v) - g(a)| <= (1 - 1/eta) (R + l/2): only the levels of the
    // vertex grid that may hold such a vertex are visited, as in near_output_vertex())
    const double spread = 1.01 * (1.0 - 1.0 / opt_.eta) * (R + 0.5 * l) + 1e-12 * va.g;
    // Items are rejected from their stored box (which contains the vertex) when the vertex is
    // surely farther than R from the midpoint or surely on the right of the edge, i.e. when
    // the tests below would reject it too (the margins exceed their rounding errors by far),
    // without loading the front element and the vertex.
    const double R2 = R * R * (1.0 + 1e-9);
    const double side_tol = 1e-9 * (R + l);
    pgrid_.query(
        qb,
        [&](int f, const float* lo, const float* hi) {
          double d2 = 0, s = 0;
          for (int i = 0; i < 3; ++i) {
            const double x0 = double(lo[i]) - mid[i], x1 = double(hi[i]) - mid[i];
            const double e = x0 > 0 ? x0 : (x1 < 0 ? -x1 : 0.0);
            d2 += e * e;
            s += d[i] * (d[i] >= 0 ? x1 : x0); // the largest (x - mid).side over the box
          }
          if (d2 > R2 || (side_test && s < -side_tol))
            return;
          near_.push_back(f);
        },
        0.25 * (va.g - spread), 0.25 * (va.g + spread));
#ifdef CGAL_AFM_PROFILE_TRIANGULATOR
    count_probes("cgrid", pc0);
#endif
    CGAL_AFM_COUNT(conn_cand, 1);
    CGAL_AFM_COUNT(conn_near, near_.size());
    const Vector_3 nbar = edge_normal(fa);
    const Point_3 m(mid[0], mid[1], mid[2]);
    for (int g : near_) {
      // the vertex of each front element in the box is a candidate (found once)
      const int v = fes_[g].v;
      if (v == a.v || v == fes_[fb].v || (!allow_merge && fes_[g].front != a.front))
        continue;
      const Point_3& pv = verts_[v].p;
      if (dist(pv, m) > R || !(CGAL::to_double(verts_[v].n * nbar) > 0))
        continue;
      if (!(CGAL::to_double(CGAL::cross_product(vb.p - va.p, pv - va.p) * nbar) > 0))
        continue;
      const double q = quality(va.p, vb.p, pv);
      if (!(q > 0.02))
        continue;
      const float key = static_cast<float>(q);
      cands.push_back(Cand{q, key, g});
      bound = std::max(bound, key);
    }
    CGAL_AFM_EVENT("conn cands listed");
    CGAL_AFM_EVENT_N("conn cands", cands.size());
    return bound;
  }
  // scores the candidates listed by connection_candidates() for edge fa by the worst of their
  // triangle and the small fronts it forces (forced_quality()), keeps those above 0.02 and
  // sorts them, best first
  void score_connection_candidates(int fa) {
    CGAL_AFM_TIMER("score_connection_candidates");
    std::vector<Cand>& cands = conn_cands_;
    std::size_t n = 0;
    for (std::size_t i = 0; i < cands.size(); ++i) {
      Cand c = cands[i];
      c.score = std::min(c.score, forced_quality(fa, c.f));
      if (c.score > 0.02)
        cands[n++] = c;
    }
    cands.resize(n);
    // (ties, e.g. the two front elements of a vertex on two fronts, by front element: the
    // order does not depend on the grid's storage)
    std::sort(cands.begin(), cands.end(), [](const Cand& x, const Cand& y) {
      return x.score > y.score || (x.score == y.score && x.f < y.f);
    });
  }
  // the first valid one of the (at most 12) best candidates listed by connection_candidates()
  // for edge fa; returns its FE (its key in `key`) or -1
  int first_valid_connection(int fa, float* key = nullptr) {
    CGAL_AFM_TIMER("first_valid_connection");
    const FE& a = fes_[fa];
    const int fb = a.next;
    const Vertex& va = verts_[a.v];
    const Vertex& vb = verts_[fes_[fb].v];
    const Vector_3 nbar = edge_normal(fa);
    int tried = 0;
    for (const Cand& c : conn_cands_) {
      if (++tried > 12)
        break;
      CGAL_AFM_EVENT("conn tv");
      const Vertex& vv = verts_[fes_[c.f].v];
      if (triangle_valid({{va.p, vb.p, vv.p}}, {{a.v, fes_[fb].v, fes_[c.f].v}}, {{fa, fb, c.f}},
                         nbar + unit(vv.n), 0.5 * (va.g + vb.g), 0.0))
      {
        if (key)
          *key = c.key;
        return CGAL_AFM_EVENT(tried == 1 ? "conn found 1st" : "conn found later"), c.f;
      }
    }
    CGAL_AFM_EVENT("conn none");
    return -1;
  }

  // the front elements of a front, in order; false if the links disagree with its size
  bool front_ring(int front, std::vector<int>& ring) const {
    const Front& F = fronts_[front];
    ring.clear();
    int f = F.head;
    do {
      ring.push_back(f);
      f = fes_[f].next;
    } while (f != F.head && static_cast<int>(ring.size()) <= F.size);
    return static_cast<int>(ring.size()) == F.size;
  }

  // Max-min triangulation of a polygon 0..N-1 (counterclockwise around the free region), see
  // max_min_polygon_triangulation(); fills dp_arg_ for emit_dp()
  template <class Value, class Admissible>
  double polygon_dp(int N, const Value& value, const Admissible& admissible) const {
    return max_min_polygon_triangulation(N, value, admissible, dp_best_, dp_arg_);
  }
  template <class F>
  void emit_dp(int N, const F& emit) const {
    emit_polygon_triangulation(N, dp_arg_, emit);
  }
  // the front's triangles are emitted: the front is gone
  void close_front(int front, const std::vector<int>& ring) {
    ++ops_;
    fronts_[front].alive = false;
    fronts_[front].size = 0;
    for (int e : ring)
      kill_fe(e);
  }

  // Best min quality over the triangulations of a small polygon (vertex ids, counterclockwise
  // around the free region), in floating point: used to score the connections that would
  // leave such a polygon, whose triangles are then forced. Returns 0 if none is positive.
  double small_polygon_quality(const std::vector<int>& poly) const {
    const int N = static_cast<int>(poly.size());
    if (N < 3)
      return 0;
    Vector_3 n(0, 0, 0);
    for (int v : poly)
      n = n + verts_[v].n;
    auto P = [&](int i) -> const Point_3& { return verts_[poly[i]].p; };
    const double q = polygon_dp(
        N, [&](int i, int k, int j) { return quality(P(i), P(k), P(j)); },
        [&](int i, int k, int j) {
          return CGAL::to_double(CGAL::cross_product(P(k) - P(i), P(j) - P(i)) * n) > 0;
        });
    return std::max(0.0, std::min(1.0, q));
  }

  // collects the vertex ids of the loop from FE `from` (with vertex `first_v` in its place)
  // following next pointers until FE `to` (inclusive); false if longer than `max`
  bool collect(int from, int to, std::size_t max, std::vector<int>& out) const {
    for (int z = from;; z = fes_[z].next) {
      out.push_back(fes_[z].v);
      if (z == to)
        return true;
      if (out.size() >= max)
        return false;
    }
  }

  // The connection (a, b, v) may leave small fronts whose triangulation is then forced: score
  // the connection by the worst of the triangles involved.
  double forced_quality(int fa, int fv) const {
    const int fb = fes_[fa].next;
    const int front = fes_[fa].front;
    const std::size_t max_poly = 7;
    std::vector<int>& poly = poly_;
    double q = 1.0;
    if (fv == fes_[fb].next || fv == fes_[fa].prev) { // ear: the front loses a vertex
      if (fronts_[front].size <= static_cast<int>(max_poly) + 1) {
        poly.clear();
        // the remaining loop: a -> v -> ... -> a   or   v -> b -> ... -> v
        const bool ok =
            fv == fes_[fb].next ? collect(fv, fa, max_poly, poly) : collect(fb, fv, max_poly, poly);
        if (ok && poly.size() >= 3 && poly.size() <= max_poly)
          q = std::min(q, small_polygon_quality(poly));
      }
      return q;
    }
    if (fes_[fv].front != front)
      return q; // a merge leaves one big front
    // split: loop a -> v -> ... -> a and loop b -> ... -> v' -> b
    poly.clear();
    poly.push_back(fes_[fa].v);
    if (collect(fv, fes_[fa].prev, max_poly, poly) && poly.size() <= max_poly)
      q = std::min(q, small_polygon_quality(poly));
    poly.clear();
    if (collect(fb, fes_[fv].prev, max_poly, poly) && poly.size() + 1 <= max_poly) {
      poly.push_back(fes_[fv].v);
      q = std::min(q, small_polygon_quality(poly));
    }
    return q;
  }

  // ---------------------------------------------------------------- operations
  void do_free(int fa, const Free_candidate& fc) {
    const int fb = fes_[fa].next;
    const int front = fes_[fa].front;
    const int v = new_vertex(fc.p, fc.n);
    emit_triangle(fes_[fa].v, fes_[fb].v, v);
    ++stats_.free_triangles;
    const Point_3 &pa = verts_[fes_[fa].v].p, &pb = verts_[fes_[fb].v].p;
    const double e0 = dist(pa, pb), e1 = dist(pb, fc.p), e2 = dist(fc.p, pa);
    stats_.max_free_edge_ratio =
        std::max(stats_.max_free_edge_ratio,
                 std::max(e0, std::max(e1, e2)) / std::min(e0, std::min(e1, e2)));
    const int fp = new_fe(v, front);
    const Vector_3 tn = triangle_normal(pa, pb, fc.p);
    link(fa, fp);
    link(fp, fb);
    fes_[fa].tn = tn;
    fes_[fp].tn = tn;
    ++fronts_[front].size;
    edge_changed(fa);
    edge_changed(fp);
    ++ops_;
    push_free(fp);
    touch(fa);
    push_free(fb);
    maybe_fill(front);
  }

  // the triangle (x, y, z) of consecutive front elements was emitted: x -> y -> z becomes
  // x -> z
  void clip_ear(int x, int y, int z, const Vector_3& tn) {
    const int front = fes_[x].front;
    link(x, z);
    fes_[x].tn = tn;
    kill_fe(y);
    --fronts_[front].size;
    fronts_[front].head = x;
    edge_changed(x);
    if (!close_if_triangle(front)) {
      touch(z);
      push_free(x);
      maybe_fill(front);
    }
  }

  // connection triangle (a, b, v) with v = fes_[fv]
  void do_connect(int fa, int fv) {
    const int fb = fes_[fa].next;
    emit_triangle(fes_[fa].v, fes_[fb].v, fes_[fv].v);
    const Vector_3 tn =
        triangle_normal(verts_[fes_[fa].v].p, verts_[fes_[fb].v].p, verts_[fes_[fv].v].p);
    ++stats_.connection_triangles;
    ++ops_;
    const int front = fes_[fa].front;
    if (fronts_[front].size == 3 && fv == fes_[fb].next) { // the front is this triangle
      close_front(front, {fa, fb, fv});
      return;
    }
    if (fv == fes_[fb].next) { // ear at b: a -> b -> v  becomes  a -> v
      clip_ear(fa, fb, fv, tn);
      return;
    }
    if (fv == fes_[fa].prev) { // ear at a: v -> a -> b  becomes  v -> b
      clip_ear(fv, fa, fb, tn);
      return;
    }
    // split (same front) or merge (different fronts):
    //   a -> v -> (old next of v) ...   and   (old prev of v) -> v' -> b ...
    const int other = fes_[fv].front;
    const int u = fes_[fv].prev;
    const int fv2 = new_fe(fes_[fv].v, front);
    link(fa, fv);
    link(u, fv2);
    link(fv2, fb);
    fes_[fa].tn = tn;
    fes_[fv2].tn = tn;
    edge_changed(fa);
    edge_changed(u);
    edge_changed(fv2);
    if (other == front) {
      // the loop through a and the loop through b: relabel the smaller one
      const int f1 = new_front();
      int x = fa, y = fb, nx = 1, ny = 1;
      // walk both loops simultaneously until one closes
      int loop_small = -1;
      while (true) {
        x = fes_[x].next;
        if (x == fa) {
          loop_small = fa;
          break;
        }
        ++nx;
        y = fes_[y].next;
        if (y == fb) {
          loop_small = fb;
          break;
        }
        ++ny;
      }
      const int total = fronts_[front].size + 1;
      int small_size = 0;
      int z = loop_small;
      do {
        fes_[z].front = f1;
        ++small_size;
        z = fes_[z].next;
      } while (z != loop_small);
      fronts_[f1].size = small_size;
      fronts_[f1].head = loop_small;
      fronts_[front].size = total - small_size;
      fronts_[front].head = loop_small == fa ? fb : fa;
      (void)nx;
      (void)ny;
    } else {
      // merge: relabel the smaller front
      const int big = fronts_[front].size >= fronts_[other].size ? front : other;
      const int small = big == front ? other : front;
      // the merged loop is  a -> v ... u -> v' -> b ... a : the old front of a is the part
      // b ... a, the old front of v the part v ... v'
      const int first = small == front ? fb : fv;
      const int last = small == front ? fa : fv2;
      fes_[fv2].front = big;
      for (int z = first;; z = fes_[z].next) {
        fes_[z].front = big;
        if (z == last)
          break;
      }
      fronts_[big].size = fronts_[front].size + fronts_[other].size + 1;
      fronts_[big].head = fa;
      fronts_[small].alive = false;
      fronts_[small].size = 0;
    }
    touch(fv);
    touch(fv2);
    touch(fb);
    push_free(fa);
    for (int f : {fa, fb}) {
      const int fr = fes_[f].front;
      if (fronts_[fr].alive && !close_if_triangle(fr))
        maybe_fill(fr);
    }
  }

  // a front of three vertices is closed by its triangle when that triangle is valid
  bool close_if_triangle(int front) {
    Front& F = fronts_[front];
    if (!F.alive || F.size != 3)
      return false;
    const int f0 = F.head, f1 = fes_[f0].next, f2 = fes_[f1].next;
    const int v0 = fes_[f0].v, v1 = fes_[f1].v, v2 = fes_[f2].v;
    // the front v0 -> v1 -> v2 has the free region on its left: it is the triangle itself,
    // counterclockwise
    const std::array<Point_3, 3> P{{verts_[v0].p, verts_[v1].p, verts_[v2].p}};
    const Vector_3 n = verts_[v0].n + verts_[v1].n + verts_[v2].n;
    const double gbar = (verts_[v0].g + verts_[v1].g + verts_[v2].g) / 3.0;
    if (!triangle_valid(P, {{v0, v1, v2}}, {{f0, f1, f2}}, n, gbar, 0.0))
      return false;
    emit_triangle(v0, v1, v2);
    ++stats_.connection_triangles;
    close_front(front, {f0, f1, f2});
    return true;
  }

  // optimal (max-min quality) triangulation of a small front, when no vertex fits inside
  bool maybe_fill(int front) {
    Front& F = fronts_[front];
    if (!F.alive || F.size > opt_.fill_max_size || F.size < 4)
      return false;
    std::vector<int> ring;
    if (!front_ring(front, ring))
      return false;
    const int N = static_cast<int>(ring.size());
    double cx = 0, cy = 0, cz = 0, gmin = std::numeric_limits<double>::max();
    for (int e : ring) {
      const std::array<double, 3> p = arr(verts_[fes_[e].v].p);
      cx += p[0];
      cy += p[1];
      cz += p[2];
      gmin = std::min(gmin, verts_[fes_[e].v].g);
    }
    const Point_3 c(cx / N, cy / N, cz / N);
    for (int e : ring)
      if (dist(verts_[fes_[e].v].p, c) > opt_.fill_radius * gmin)
        return false;
    auto V = [&](int i) { return fes_[ring[i]].v; };
    auto P = [&](int i) -> const Point_3& { return verts_[V(i)].p; };
    const double q = polygon_dp(
        N, [&](int i, int k, int j) { return quality(P(i), P(k), P(j)); },
        [&](int i, int k, int j) {
          // the loop runs i -> k -> j with the free region on the left: triangle (i, k, j)
          return triangle_valid({{P(i), P(k), P(j)}}, {{V(i), V(k), V(j)}},
                                {{ring[i], ring[k], ring[j]}},
                                verts_[V(i)].n + verts_[V(k)].n + verts_[V(j)].n,
                                (verts_[V(i)].g + verts_[V(k)].g + verts_[V(j)].g) / 3.0, 0.0);
        });
    if (q < 0.05)
      return false;
    emit_dp(N, [&](int i, int k, int j) {
      emit_triangle(V(i), V(k), V(j));
      ++stats_.polygon_fill_triangles;
    });
    close_front(front, ring);
    return true;
  }

  // Last resort for a small front the advancing front cannot close (crumpled input, noisy
  // normals): if it projects to a simple polygon along its Newell normal, fill it with the
  // max-min quality triangulation whose triangles are all counterclockwise in that projection
  // (such a triangulation of a simple polygon is an embedding), without duplicate edges and
  // without crossing the fences of other fronts.
  bool rescue_fill(int front, int max_size) {
    // projection axes: the Newell normal of the front, then the mean vertex normal
    return rescue_fill(front, max_size, 0) || rescue_fill(front, max_size, 1);
  }

  // Is the loop `ring` (front elements) simple in the projection along `nn`: do its
  // non-adjacent edges (not sharing a vertex) stay strictly apart? (exact predicates)
  bool simple_in_projection(const std::vector<int>& ring, const Vector_3& nn) const {
    const int N = static_cast<int>(ring.size());
    auto P = [&](int i) -> const Point_3& { return verts_[fes_[ring[i]].v].p; };
    auto V = [&](int i) { return fes_[ring[i]].v; };
    for (int i = 0; i < N; ++i)
      for (int j = i + 2; j < N; ++j) {
        if (i == 0 && j == N - 1)
          continue;
        const int a0 = V(i), a1 = V((i + 1) % N), b0 = V(j), b1 = V((j + 1) % N);
        if (a0 == b0 || a0 == b1 || a1 == b0 || a1 == b1)
          continue;
        const Point_3 &pa = P(i), &pb = P((i + 1) % N), &pc = P(j), &pd = P((j + 1) % N);
        const bool s1 = pred_.positive_triangle(pa, pb, pc, pa + nn);
        const bool s2 = pred_.positive_triangle(pa, pb, pd, pa + nn);
        const bool s3 = pred_.positive_triangle(pc, pd, pa, pc + nn);
        const bool s4 = pred_.positive_triangle(pc, pd, pb, pc + nn);
        const bool n1 = pred_.positive_triangle(pb, pa, pc, pa + nn);
        const bool n2 = pred_.positive_triangle(pb, pa, pd, pa + nn);
        const bool n3 = pred_.positive_triangle(pd, pc, pa, pc + nn);
        const bool n4 = pred_.positive_triangle(pd, pc, pb, pc + nn);
        // strictly separated if c, d on the same strict side of ab, or a, b of cd
        const bool sep = (s1 && s2) || (n1 && n2) || (s3 && s4) || (n3 && n4);
        if (!sep)
          return false;
      }
    return true;
  }

  bool rescue_fill(int front, int max_size, int axis_kind) {
    Front& F = fronts_[front];
    if (!F.alive || F.size > max_size || F.size < 3)
      return false;
    std::vector<int> ring;
    if (!front_ring(front, ring))
      return false;
    const int N = static_cast<int>(ring.size());
    Vector_3 nn(0, 0, 0);
    for (int i = 0; i < N; ++i) {
      const Point_3& p = verts_[fes_[ring[i]].v].p;
      const Point_3& q = verts_[fes_[ring[(i + 1) % N]].v].p;
      nn = nn + (axis_kind == 0 ? CGAL::cross_product(p - CGAL::ORIGIN, q - CGAL::ORIGIN)
                                : verts_[fes_[ring[i]].v].n);
    }
    if (!(len(nn) > 0))
      return false;
    nn = unit(nn);
    auto P = [&](int i) -> const Point_3& { return verts_[fes_[ring[i]].v].p; };
    auto V = [&](int i) { return fes_[ring[i]].v; };
    // a front through a vertex twice (a pinched annulus) is not a simple polygon: fill it
    // anyway, testing every triangle against the front's own fences as well
    bool pinched = false;
    for (int i = 0; i < N; ++i)
      for (int j = i + 1; j < N; ++j)
        if (V(i) == V(j))
          pinched = true;
    if (!pinched && !simple_in_projection(ring, nn))
      return false;
    const double best = polygon_dp(
        N, [&](int i, int k, int j) { return quality(P(i), P(k), P(j)); },
        [&](int i, int k, int j) {
          if (V(i) == V(k) || V(k) == V(j) || V(i) == V(j))
            return false;
          const double gbar = (verts_[V(i)].g + verts_[V(k)].g + verts_[V(j)].g) / 3.0;
          return triangle_valid({{P(i), P(k), P(j)}}, {{V(i), V(k), V(j)}},
                                {{ring[i], ring[k], ring[j]}}, nn, gbar, 0.0, false,
                                pinched ? -1 : front);
        });
    if (!(best > 0)) {
      return false;
    }
    emit_dp(N, [&](int i, int k, int j) {
      emit_triangle(V(i), V(k), V(j));
      ++stats_.polygon_fill_triangles;
    });
    ++stats_.rescued_fronts;
    close_front(front, ring);
    return true;
  }

  // The end game when nothing else can move (a front stuck in a fold or a crease of the
  // input that the geometric tests cannot resolve): close the front combinatorially so the
  // output stays a closed, oriented 2-manifold. A front through distinct vertices gets a fan
  // around a new vertex at its projected centroid when every fan triangle is positively
  // oriented; otherwise ears are clipped, the best quality first, never creating an edge
  // that exists already. Clipping an ear at a pinched vertex joins two of its fans, so every
  // vertex ends with a single fan.
  bool force_close(int front) {
    Front& F = fronts_[front];
    if (!F.alive)
      return true;
    std::vector<int> ring;
    if (!front_ring(front, ring))
      return false;
    const int N = static_cast<int>(ring.size());
    bool pinched = false;
    for (int i = 0; i < N; ++i)
      for (int j = i + 1; j < N; ++j)
        if (fes_[ring[i]].v == fes_[ring[j]].v)
          pinched = true;
    // First choice: the max-min-quality triangulation of the front (a crumpled front whose
    // projection is not simple has one too) whose triangles all face like the normals at their
    // corners, create no existing edge and meet no output triangle; it ignores only the fences.
    if (!pinched && N <= 24) {
      auto P = [&](int i) -> const Point_3& { return verts_[fes_[ring[i]].v].p; };
      auto V = [&](int i) { return fes_[ring[i]].v; };
      auto new_edge_ok = [&](int a, int b) {
        return (b - a == 1) || (a == 0 && b == N - 1) || !adjacent(V(a), V(b));
      };
        const double best = polygon_dp(
          N, [&](int i, int k, int j) { return quality(P(i), P(k), P(j)); },
          [&](int i, int k, int j) {
            if (!new_edge_ok(i, k) || !new_edge_ok(k, j) || !new_edge_ok(i, j))
              return false;
            const Vector_3 nt = CGAL::cross_product(P(k) - P(i), P(j) - P(i));
            for (int c : {i, k, j})
              if (!(CGAL::to_double(nt * verts_[V(c)].n) > 0))
                return false;
            return !meets_output({{P(i), P(k), P(j)}}, {{V(i), V(k), V(j)}});
          });
      if (best > 0) {
        emit_dp(N, [&](int i, int k, int j) {
          emit_triangle(V(i), V(k), V(j));
          ++stats_.forced_triangles;
        });
        close_front(front, ring);
        return true;
      }
      // A front vertex lying on another edge of the same front (a pinch at a point, left by
      // a step that passed through the gap between the fences of two front edges) admits no
      // triangulation without a fold. Split the front there with the flat triangle on that
      // edge and close the two parts; the flip band can then remove the flat triangle.
      int best_e = -1, best_x = -1;
      double best_d = std::numeric_limits<double>::max();
      for (int e = 0; N >= 4 && e < N; ++e) {
        const int b = (e + 1) % N;
        const double lim = 0.1 * 0.5 * (verts_[V(e)].g + verts_[V(b)].g);
        for (int x = 0; x < N; ++x) {
          if (x == e || x == b || V(x) == V(e) || V(x) == V(b))
            continue;
          const double d = seg_dist(P(x), P(e), P(b));
          const bool ear = x == (b + 1) % N || x == (e + N - 1) % N;
          if (d < lim && d < best_d && (ear || (!adjacent(V(x), V(e)) && !adjacent(V(x), V(b))))) {
            best_d = d;
            best_e = e;
            best_x = x;
          }
        }
      }
      if (best_e >= 0) {
        // (a split leaves a -> x ... in one loop and x' -> b ... in the other: the second
        // loop is the one of b, not of x, and may keep the old front id, which the caller's
        // pass over the fronts has already seen)
        const int fb = ring[(best_e + 1) % N];
        do_connect(ring[best_e], ring[best_x]); // counted as a connection triangle
        const int f1 = fes_[ring[best_e]].front, f2 = fes_[fb].front;
        const bool ok1 = force_close(f1);
        const bool ok2 = f2 == f1 || force_close(f2);
        return ok1 && ok2;
      }
    }
    if (!pinched && N >= 5 && fan_close(front, true))
      return true;
    // ear clipping
    while (F.size > 3) {
      int best = -1;
      double best_score = -std::numeric_limits<double>::max();
      int x = F.head;
      for (int k = 0; k < F.size; ++k, x = fes_[x].next) {
        const int p = fes_[x].prev, n = fes_[x].next;
        const int vp = fes_[p].v, vx = fes_[x].v, vn = fes_[n].v;
        if (vp == vn || vp == vx || vn == vx || adjacent(vp, vn))
          continue;
        const Point_3 &pp = verts_[vp].p, &px = verts_[vx].p, &pn = verts_[vn].p;
        const Vector_3 ref = verts_[vp].n + verts_[vx].n + verts_[vn].n;
        double score = quality(pp, px, pn);
        if (!pred_.positive_triangle(pp, px, pn, pp + ref))
          score -= 2.0;
        if (meets_output({{pp, px, pn}}, {{vp, vx, vn}}))
          score -= 4.0;
        if (score > best_score) {
          best_score = score;
          best = x;
        }
      }
      if (best < 0) {
        // every ear would create an edge that exists already (e.g. a quadrilateral whose two
        // diagonals are edges of the output elsewhere): only a new vertex can close it
        return fan_close(front, false);
      }
      const int p = fes_[best].prev, n = fes_[best].next;
      emit_triangle(fes_[p].v, fes_[best].v, fes_[n].v);
      ++stats_.forced_triangles;
      link(p, n);
      kill_fe(best);
      --F.size;
      F.head = p;
      edge_changed(p);
    }
    const int f0 = F.head, f1 = fes_[f0].next, f2 = fes_[f1].next;
    const int v0 = fes_[f0].v, v1 = fes_[f1].v, v2 = fes_[f2].v;
    if (v0 == v1 || v1 == v2 || v0 == v2)
      return false;
    emit_triangle(v0, v1, v2);
    ++stats_.forced_triangles;
    close_front(front, {f0, f1, f2});
    return true;
  }

  // Closes a front through distinct vertices by a fan around a new vertex at its centroid,
  // projected onto the surface. With `checked`, only if every fan triangle is positively
  // oriented, not too flat and meets no output triangle. Without, whenever the vertices are
  // distinct (at the unprojected centroid if the projection fails): all new edges end at the
  // new vertex, so the fan never duplicates an edge, and the output stays a closed 2-manifold.
  bool fan_close(int front, bool checked) {
    std::vector<int> ring;
    if (!front_ring(front, ring))
      return false;
    const int N = static_cast<int>(ring.size());
    if (N < 3)
      return false;
    for (int i = 0; i < N; ++i)
      for (int j = i + 1; j < N; ++j)
        if (fes_[ring[i]].v == fes_[ring[j]].v)
          return false;
    double cx = 0, cy = 0, cz = 0;
    Vector_3 nsum(0, 0, 0);
    for (int e : ring) {
      const std::array<double, 3> p = arr(verts_[fes_[e].v].p);
      cx += p[0];
      cy += p[1];
      cz += p[2];
      nsum = nsum + verts_[fes_[e].v].n;
    }
    const Point_3 m(cx / N, cy / N, cz / N);
    Point_3 c;
    Vector_3 nc;
    if (!surface_.project(m, c, nc)) {
      if (checked)
        return false;
      c = m;
      nc = nsum;
    }
    if (checked)
      for (int i = 0; i < N; ++i) {
        const Point_3& p = verts_[fes_[ring[i]].v].p;
        const Point_3& q = verts_[fes_[ring[(i + 1) % N]].v].p;
        if (!(pred_.positive_triangle(p, q, c, c + nc) && quality(p, q, c) > 0.01 &&
              !meets_output({{p, q, c}}, {{fes_[ring[i]].v, fes_[ring[(i + 1) % N]].v, -1}})))
          return false;
      }
    const int vc = new_vertex(c, nc);
    for (int i = 0; i < N; ++i)
      emit_triangle(fes_[ring[i]].v, fes_[ring[(i + 1) % N]].v, vc);
    stats_.forced_triangles += N;
    close_front(front, ring);
    out_.finalize_vertex(static_cast<std::size_t>(vc));
    std::vector<int>().swap(adj_[vc]);
    return true;
  }

  // ---------------------------------------------------------------- main loop
  void main_loop() {
    CGAL_AFM_TIMER("main_loop");
    std::size_t stuck = 0;
    area_disabled_ = opt_.area_factor <= 0;
    std::uint64_t ops_at_last_move = ops_;
    std::size_t idle_moves = 0;
    if (!area_disabled_ && !move_area())
      return;
    while (true) {
      if (!area_disabled_ && local_stuck()) {
        // the area is done (or stuck): move on; when the area keeps moving without any
        // progress, give up the areas and let the stuck handling below see every front
        idle_moves = ops_ == ops_at_last_move ? idle_moves + 1 : 0;
        ops_at_last_move = ops_;
        if (idle_moves > global_.size() + 2 || !move_area()) {
          area_disabled_ = true;
          while (!global_.empty()) {
            heap_.push(global_.top());
            global_.pop();
          }
        }
        continue;
      }
      if (heap_.empty())
        break;
      Entry en = heap_.top();
      heap_.pop();
      const int fa = en.fe;
      if (!fes_[fa].alive || fes_[fa].heap_stamp != en.stamp) {
        CGAL_AFM_EVENT(en.cls == FREE ? "pop stale free" : en.cls == CONNECT ? "pop stale connect" : "pop stale retry");
        continue;
      }
      CGAL_AFM_COUNT(pops[en.cls], 1);
      const int front = fes_[fa].front;
      if (!fronts_[front].alive)
        continue;
      if (close_if_triangle(front))
        continue;
      if (en.cls == CONNECT && en.target >= 0) {
        const int fv = en.target;
        if (fes_[fv].alive) {
          const int fb = fes_[fa].next;
          const Vertex& va = verts_[fes_[fa].v];
          const Vertex& vb = verts_[fes_[fb].v];
          const Vertex& vv = verts_[fes_[fv].v];
          if (fes_[fv].v != fes_[fa].v && fes_[fv].v != fes_[fb].v &&
              triangle_valid({{va.p, vb.p, vv.p}}, {{fes_[fa].v, fes_[fb].v, fes_[fv].v}},
                             {{fa, fb, fv}}, va.n + vb.n + vv.n, 0.5 * (va.g + vb.g), 0.0)) {
            do_connect(fa, fv);
            CGAL_AFM_EVENT("connect target done");
            stuck = 0;
            continue;
          }
        }
        CGAL_AFM_EVENT("connect target invalid");
        // stale: evaluate again below as a free edge
      }
      int relax = 0;
      if (en.cls == RETRY) {
        if (en.ops == ops_) {
          ++stuck;
          relax = stuck > 2 * heap_.size() + 10 ? 2 : (stuck > heap_.size() + 5 ? 1 : 0);
          if (stuck > 4 * heap_.size() + 40) {
            // nothing can move any more: rescue the small fronts, or give up
            bool rescued = false;
            if (++rescue_rounds_ <= 64)
              for (std::size_t fr = 0; fr < fronts_.size(); ++fr)
                if (fronts_[fr].alive && rescue_fill(static_cast<int>(fr), 16))
                  rescued = true;
            if (!rescued) {
              // (closing a front may split others off: repeat while it helps)
              for (bool closed = true; closed;) {
                closed = false;
                for (std::size_t fr = 0; fr < fronts_.size(); ++fr)
                  if (fronts_[fr].alive && force_close(static_cast<int>(fr))) {
                    ++stats_.forced_fronts;
                    closed = true;
                  }
              }
              break;
            }
            stuck = 0;
            continue;
          }
        } else {
          stuck = 0;
        }
      }
      Free_candidate fc;
      fence_scale_ = relax == 0 ? 1.0 : (relax == 1 ? 0.7 : 0.5);
      const double scale = relax == 0 ? 1.0 : (relax == 1 ? 0.7 : 0.5);
      const double clearance = relax == 0 ? 1.0 : (relax == 1 ? 0.6 : 0.3);
      // (a deferred connection entry behaves as the free entry it replaces: the smaller free
      // triangle is only tried by stale connections and retries)
      const bool deferred = en.cls == CONNECT && en.target < 0;
      CGAL_AFM_EVENT(en.cls == FREE ? "main free eval" : deferred ? "main deferred eval" : en.cls == CONNECT ? "main stale-connect eval" : "main retry eval");
      if (free_candidate(fa, scale, clearance, fc) ||
          (relax == 0 && en.cls != FREE && !deferred && free_candidate(fa, 0.75, 0.8, fc))) {
        CGAL_AFM_EVENT(en.cls == FREE ? "free done (free entry)" : "free done (other entry)");
        do_free(fa, fc);
        stuck = 0;
        continue;
      }
      if (en.cls == FREE) {
        // No free triangle: the edge waits for a connection, searched only when its entry
        // reaches the top of the heap (all free triangles are built first, and an edge is
        // touched again and again by its advancing neighbours meanwhile), keyed by an upper
        // bound of the quality of its connection: the best candidate triangle of a search
        // without validity tests, done now the first time, or the last search's result.
        if (fes_[fa].conn_key >= 2.0f) {
          CGAL_AFM_EVENT("conn bound (free entry)");
          const float bound = connection_candidates(fa, 1.0, true);
          if (bound > 0)
            fes_[fa].conn_key = bound;
        }
        if (fes_[fa].conn_key < 2.0f) {
          Entry c = en;
          c.cls = CONNECT;
          c.key = fes_[fa].conn_key;
          c.target = -1;
          c.seq = seq_++;
          push(c);
          continue;
        }
      } else if (deferred) {
        // a deferred entry: connect now unless a better connection waits (a candidate whose
        // key cannot beat the best waiting entry is not validated: the entry waits again,
        // keyed by the bound)
        CGAL_AFM_EVENT("conn search (deferred)");
        const float bound = connection_candidates(fa, 1.0, true);
        if (bound > 0) {
          while (!heap_.empty() && !entry_valid(heap_.top()))
            heap_.pop();
          const float waiting =
              !heap_.empty() && heap_.top().cls == CONNECT ? heap_.top().key : -1.0f;
          Entry c = en;
          c.seq = seq_++;
          if (waiting > bound) {
            CGAL_AFM_EVENT("deferred: bound loses, re-pushed");
            fes_[fa].conn_key = bound;
            c.key = bound;
            push(c);
            continue;
          }
          float q = 0;
          score_connection_candidates(fa);
          const int fv = first_valid_connection(fa, &q);
          if (fv >= 0) {
            fes_[fa].conn_key = q;
            if (waiting > q) {
              CGAL_AFM_EVENT("deferred: better waits, re-pushed");
              c.key = q;
              c.target = fv;
              push(c);
              continue;
            }
            CGAL_AFM_EVENT("connect done (search)");
            do_connect(fa, fv);
            stuck = 0;
            continue;
          }
        }
      } else {
        CGAL_AFM_EVENT("conn search (other)");
        const int fv =
            connection_candidate(fa, relax == 0 ? 1.0 : (relax == 1 ? 2.0 : 4.0), relax == 0);
        if (fv >= 0) {
          CGAL_AFM_EVENT("connect done (search)");
          do_connect(fa, fv);
          stuck = 0;
          continue;
        }
      }
      // nothing possible now: retry later
      Entry r = en;
      r.cls = RETRY;
      r.key = 0;
      r.seq = seq_++;
      r.ops = ops_;
      push(r);
    }
  }

  const Surface& surface_;
  const GuidanceField& field_;
  Output& out_;
  Visitor& visitor_;
  Triangulator_options opt_;
  predicates::Exact_predicates<K> pred_;
  Front_crossing_guard<K> crossing_;
  double xi_ = 0, fence_factor_ = 0.25;
  double fence_scale_ = 1.0; // lowered only when the fronts are stuck
  int rescue_rounds_ = 0;
  double total_area_ = 0, area_done_ = 0;

  std::vector<Vertex> verts_;
  std::vector<std::vector<int>> adj_; // output edges at vertices still on a front
  std::vector<FE> fes_;
  std::vector<Front> fronts_;
  Entry_queue heap_;                  // working area
  std::priority_queue<Entry> global_; // outside the working area
  Point_3 area_center_;
  double area_radius_ = 0;
  bool area_disabled_ = true;
  // cells of the grids in units of their items' size (measured on bunny00 / armadillo)
  // (vertices and triangles: Overlap_grid cells of 4x and 2x the level's item size; 1x for
  // the triangles tests fewer boxes but probes more cells and was slower)
  static constexpr double kFrontCells = 4.0, kVertexCells = 4.0, kTriangleCells = 2.0;
  // the front vertices (points at the level of g/4): cells of 2 to 4 g, about the size of the
  // connection search's half ball (on armadillo and bunny00 at rho 0.5, 1 to 2 g and, for the
  // front edges' grid now queried by triangle_valid() only, cells of 2x were slower)
  static constexpr double kFrontVertexCells = 8.0;
  // the clearance of the tentative free vertex from the output vertices, in units of the
  // clearance of the projected one (on armadillo rho 0.5, 0.9 rejects 77% of the projected
  // vertices that fail, and 0.1% of the rejected ones would have passed)
  static constexpr double kTentativeClearance = 0.9;
  // the smallest level of a fence box or an output triangle in its grid, in units of the
  // guidance value at its first vertex (see min_item_size())
  static constexpr double kLevelLift = 0.5;
  Front_grid grid_;  // front edges (their fence boxes)
  // the vertices of the front elements (by front element, at the level of g / 4): the
  // candidates of the connection search, which queried the front edges' fence boxes before
  // (armadillo rho 0.5: 216 boxes tested per output face over 7 levels, now 60 over 3)
  Front_grid pgrid_;
  Overlap_grid vgrid_; // all output vertices (at the level of their guidance value)
  Overlap_grid tgrid_; // all output triangles, for the intersection guard
  std::vector<std::array<int, 3>> tris_;
  std::uint64_t seq_ = 0, ops_ = 0;
  std::size_t front_vertices_ = 0;
  std::size_t open_fronts_ = 0;
  Meshing_statistics stats_;
#ifdef CGAL_AFM_PROFILE_TRIANGULATOR
  struct Profile {
    std::uint64_t pops[3] = {0, 0, 0}, free_cand = 0, conn_cand = 0, conn_near = 0, tv = 0,
                  tv_edges = 0, tv_fence = 0, mo = 0, mo_tris = 0, mo_pred = 0, field = 0,
                  proj = 0, vq = 0, vq_items = 0;
    std::map<std::string, std::uint64_t> events; // per-face counts of named events
    std::set<std::uint64_t> projected;
    std::map<std::string, std::uint64_t> cycles; // inclusive rdtsc cycles
  } prof_;
  // the probe counters of one grid query since pc0, as events "<grid> levels", ...
  void count_probes(const std::string& grid, const grid_cells::Probe_counters& pc0) {
    const grid_cells::Probe_counters& pc = grid_cells::probe_counters();
    CGAL_AFM_EVENT_N(grid + " levels", pc.levels - pc0.levels);
    CGAL_AFM_EVENT_N(grid + " probes", pc.probes - pc0.probes);
    CGAL_AFM_EVENT_N(grid + " coarse probes", pc.coarse - pc0.coarse);
    CGAL_AFM_EVENT_N(grid + " items tested", pc.items - pc0.items);
    CGAL_AFM_EVENT_N(grid + " scans", pc.scans - pc0.scans);
  }
#endif
  std::vector<int> candidates_, near_;

  std::vector<Cand> conn_cands_;
  // tentative free vertices that passed the placement tests, by (front element, scale slot)
  std::vector<Projection_cache_entry> projection_cache_ =
      std::vector<Projection_cache_entry>(std::size_t(1) << 14, Projection_cache_entry{-1, 0, -1,
                                                                                 Point_3(), Vector_3()});
  mutable std::vector<int> poly_, dp_arg_;
  mutable std::vector<double> dp_best_;
};

} // namespace internal
} // namespace Advancing_front_meshing
} // namespace CGAL

#endif
