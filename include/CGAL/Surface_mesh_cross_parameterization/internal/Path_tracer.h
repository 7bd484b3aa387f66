// Copyright (c) 2026 The Advancing_front_meshing project.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s): The Advancing_front_meshing team

#ifndef CGAL_SURFACE_MESH_CROSS_PARAMETERIZATION_INTERNAL_PATH_TRACER_H
#define CGAL_SURFACE_MESH_CROSS_PARAMETERIZATION_INTERNAL_PATH_TRACER_H

#include <CGAL/Surface_mesh_cross_parameterization/internal/Refined_mesh.h>
#include <CGAL/Surface_mesh_cross_parameterization/internal/predicates.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <functional>
#include <limits>
#include <queue>
#include <unordered_map>
#include <utility>
#include <vector>

namespace CGAL {
namespace Surface_mesh_cross_parameterization {
namespace internal {

// Shortest constrained paths on the graph of mesh vertices and edge midpoints (Section 3.3.1).
//
// The graph is implicit: a vertex is joined to its neighbours and to the midpoints of its
// incident edges (steps along an edge), and to the midpoint of the opposite edge of each
// incident face (a chord); a midpoint is joined to the two ends of its edge and to the other
// five boundary nodes of its two faces. A step costs its length, times (1 + steiner_penalty)
// when it uses a midpoint, so that paths without Steiner vertices are preferred.
//
// Constraints. The hole faces that close the boundary loops while the network is traced (see
// Refined_mesh::fill_hole) are never entered, nor their centers and edge midpoints, so a path
// meets a boundary only at its end landmarks. The embedded network (paths are chains of mesh
// edges) blocks its vertices, the
// midpoints of its edges and the steps along its edges; face interiors are always free, so a
// chord never crosses an embedded path. Landmarks other than the two ends are blocked. The
// first and last steps can be restricted to sets of nodes (the sectors between the paths
// already at a landmark). Temporary obstacles (traced but not embedded paths, used by the
// swirl heuristic) block their nodes and their chords: a chord that meets an obstacle chord
// in the same face is rejected by the exact predicate `Segments_intersect_2`, evaluated in
// the host input face's barycentric plane.
//
// Sectors and sides are combinatorial: the directions out of a node are the discrete slots
// of its star (an edge or a face of a vertex; for a midpoint, the edge ends and the three
// boundary nodes of each of its faces), ordered counterclockwise by the halfedge structure.
// No arithmetic is involved, so these decisions are exact by construction.
//
// Written here rather than with boost::dijkstra_shortest_paths because the graph is implicit
// (midpoints exist only as node ids), its constraints depend on the predecessor (sectors at
// the source, consecutive chords in one face) and each search stops at its target; the state
// arrays are reused across the many searches with run stamps.
template <class GT>
class Path_tracer {
public:
  typedef Refined_mesh<GT> RM;
  typedef typename RM::Mesh Mesh;
  typedef typename RM::Vertex Vertex;
  typedef typename RM::Halfedge Halfedge;
  typedef typename RM::Edge Edge;
  typedef typename RM::Face Face;
  typedef typename RM::Node Node;
  typedef typename RM::Coords Coords;
  typedef typename GT::Point_2 Point_2;

  struct Trace {
    std::vector<Node> nodes;          // from the source landmark to the target landmark
    std::vector<std::size_t> faces;   // per step: chord face index, or npos along an edge
    double length = 0;                // geometric length
    std::size_t source_sector = npos; // path preceding the first step counterclockwise
    std::size_t target_sector = npos; // path preceding the last step counterclockwise
    std::size_t version = 0;          // mesh version at trace time
    bool empty() const { return nodes.empty(); }
  };

  // An allowed set of first (or last-but-one) nodes; `any` means unconstrained.
  struct Node_set {
    bool any = true;
    std::vector<Node> nodes; // sorted
    bool contains(Node n) const { return any || std::binary_search(nodes.begin(), nodes.end(), n); }
  };

  struct Slot {
    Node node;
    int slot;
  };

  RM& rm;
  double steiner_penalty = 1.0;
  double side_reach = 0.5; // see side()
  std::size_t runs = 0;

  explicit Path_tracer(RM& r) : rm(r) {}

  // ---------------------------------------------------------------------------------------
  // stars, slots, sectors
  // ---------------------------------------------------------------------------------------
  // the directions out of node x, counterclockwise; returns the number of slots
  int star(Node x, std::vector<Slot>& out) const {
    const Mesh& m = rm.mesh;
    out.clear();
    if (RM::is_vertex_node(x)) {
      const Vertex v = RM::node_vertex(x);
      const Halfedge g0 = m.opposite(m.halfedge(v));
      Halfedge g = g0;
      int k = 0;
      do {
        out.push_back(Slot{RM::vnode(m.target(g)), 2 * k});
        out.push_back(Slot{RM::enode(m.edge(g)), 2 * k});
        out.push_back(Slot{RM::enode(m.edge(m.next(g))), 2 * k + 1});
        g = m.opposite(m.prev(g));
        ++k;
      } while (g != g0);
      return 2 * k;
    }
    const Halfedge h = m.halfedge(RM::node_edge(x));
    const Halfedge o = m.opposite(h);
    out.push_back(Slot{RM::vnode(m.target(h)), 0});
    out.push_back(Slot{RM::enode(m.edge(m.next(h))), 1});
    out.push_back(Slot{RM::vnode(m.target(m.next(h))), 2});
    out.push_back(Slot{RM::enode(m.edge(m.prev(h))), 3});
    out.push_back(Slot{RM::vnode(m.source(h)), 4});
    out.push_back(Slot{RM::enode(m.edge(m.next(o))), 5});
    out.push_back(Slot{RM::vnode(m.target(m.next(o))), 6});
    out.push_back(Slot{RM::enode(m.edge(m.prev(o))), 7});
    return 8;
  }

  int slot_of(Node x, Node y) const {
    std::vector<Slot> s;
    star(x, s);
    for (const Slot& sl : s)
      if (sl.node == y)
        return sl.slot;
    return -1;
  }

  // path edges at landmark v, counterclockwise: (slot, path id)
  void path_slots(Vertex v, std::vector<std::pair<int, std::size_t>>& out) const {
    const Mesh& m = rm.mesh;
    out.clear();
    const Halfedge g0 = m.opposite(m.halfedge(v));
    Halfedge g = g0;
    int k = 0;
    do {
      const std::size_t p = rm.e_path[m.edge(g)];
      if (p != npos)
        out.emplace_back(2 * k, p);
      g = m.opposite(m.prev(g));
      ++k;
    } while (g != g0);
  }

  // cyclic list of the paths at landmark v, counterclockwise
  std::vector<std::size_t> rotation(Vertex v) const {
    std::vector<std::pair<int, std::size_t>> ps;
    path_slots(v, ps);
    std::vector<std::size_t> r;
    for (const auto& p : ps)
      r.push_back(p.second);
    return r;
  }

  // sector (the path preceding `slot` counterclockwise) at landmark v; npos if v has no path
  static std::size_t sector_of_slot(const std::vector<std::pair<int, std::size_t>>& ps, int slot) {
    if (ps.empty())
      return npos;
    std::size_t best = ps.back().second; // wraps around
    for (const auto& p : ps)
      if (p.first < slot)
        best = p.second;
    return best;
  }

  std::size_t sector_of(Vertex v, Node neighbour) const {
    std::vector<std::pair<int, std::size_t>> ps;
    path_slots(v, ps);
    return sector_of_slot(ps, slot_of(RM::vnode(v), neighbour));
  }

  // the nodes of the star of landmark v in sector `sector` (any if v has no path)
  Node_set sector_nodes(Vertex v, std::size_t sector) const {
    Node_set s;
    std::vector<std::pair<int, std::size_t>> ps;
    path_slots(v, ps);
    if (ps.empty())
      return s;
    s.any = false;
    std::vector<Slot> st;
    star(RM::vnode(v), st);
    for (const Slot& sl : st) {
      if (sl.slot % 2 == 0 && rm.e_path[m_edge_of_slot(v, sl.slot)] != npos)
        continue;
      if (sector_of_slot(ps, sl.slot) == sector)
        s.nodes.push_back(sl.node);
    }
    std::sort(s.nodes.begin(), s.nodes.end());
    return s;
  }

  // the nodes of the star of v whose slot lies strictly between slots lo and hi
  // (counterclockwise), lo == hi meaning the full turn minus that slot
  Node_set slot_range_nodes(Vertex v, int lo, int hi) const {
    Node_set s;
    s.any = false;
    std::vector<Slot> st;
    const int n = star(RM::vnode(v), st);
    for (const Slot& sl : st) {
      const int a = ((sl.slot - lo) % n + n) % n, b = ((hi - lo) % n + n) % n;
      if (a != 0 && (b == 0 || a < b))
        s.nodes.push_back(sl.node);
    }
    std::sort(s.nodes.begin(), s.nodes.end());
    return s;
  }

  static Node_set intersect(const Node_set& a, const Node_set& b) {
    if (a.any)
      return b;
    if (b.any)
      return a;
    Node_set s;
    s.any = false;
    std::set_intersection(a.nodes.begin(), a.nodes.end(), b.nodes.begin(), b.nodes.end(),
                          std::back_inserter(s.nodes));
    return s;
  }

  // ---------------------------------------------------------------------------------------
  // temporary obstacles
  // ---------------------------------------------------------------------------------------
  void clear_obstacles() {
    ++obstacle_run_;
    chords_.clear();
  }

  // the points of a trace: its nodes plus the midpoints passed by steps along whole edges
  std::vector<Node> expanded_nodes(const Trace& t) const {
    std::vector<Node> out;
    for (std::size_t i = 0; i < t.nodes.size(); ++i) {
      out.push_back(t.nodes[i]);
      if (i + 1 < t.nodes.size() && t.faces[i] == npos && RM::is_vertex_node(t.nodes[i]) &&
          RM::is_vertex_node(t.nodes[i + 1])) {
        const auto he =
            CGAL::halfedge(RM::node_vertex(t.nodes[i]), RM::node_vertex(t.nodes[i + 1]), rm.mesh);
        out.push_back(RM::enode(rm.mesh.edge(he.first)));
      }
    }
    return out;
  }

  // makes the interior points of t obstacles (or targets of `route`), and its chords barriers
  void add_obstacle(const Trace& t, bool as_targets) {
    ensure_size();
    const std::vector<Node> pts = expanded_nodes(t);
    for (std::size_t i = 1; i + 1 < pts.size(); ++i)
      (as_targets ? target_stamp_ : obstacle_stamp_)[pts[i]] = obstacle_run_;
    for (std::size_t i = 0; i + 1 < t.nodes.size(); ++i)
      if (t.faces[i] != npos)
        chords_[t.faces[i]].emplace_back(t.nodes[i], t.nodes[i + 1]);
  }

  // ---------------------------------------------------------------------------------------
  // searches
  // ---------------------------------------------------------------------------------------
  // shortest path from landmark a to landmark b; `departure`: allowed first nodes, `arrival`:
  // allowed nodes before b. The result is embeddable (make_embeddable) and has its sectors.
  bool trace(Vertex a, Vertex b, const Node_set& departure, const Node_set& arrival, Trace& out) {
    out = Trace();
    const Node src = RM::vnode(a), dst = RM::vnode(b);
    if (!search(src, dst, departure, arrival, false))
      return false;
    extract(dst, out);
    if (!make_embeddable(out))
      return false;
    if (!departure.contains(out.nodes[1]) || !arrival.contains(out.nodes[out.nodes.size() - 2]))
      return false;
    finish(out);
    return true;
  }

  // shortest route from landmark n to the nearest target point (see add_obstacle); returns
  // the target reached and the node before it
  bool route(Vertex n, Node& hit, Node& before) {
    Node_set any;
    if (!search(RM::vnode(n), npos, any, any, true))
      return false;
    hit = hit_;
    before = pred_[hit_];
    return true;
  }

  // Is the stored trace still valid on the current network? (Nodes still free, the edges and
  // faces it uses not modified since it was traced.) Updates its sectors.
  bool still_valid(Trace& t) const {
    const Mesh& m = rm.mesh;
    const std::size_t n = t.nodes.size();
    for (std::size_t i = 0; i < n; ++i) {
      const Node x = t.nodes[i];
      if (RM::is_vertex_node(x)) {
        if (i > 0 && i + 1 < n && !free_vertex(RM::node_vertex(x)))
          return false;
      } else {
        const Edge e = RM::node_edge(x);
        if (rm.e_stamp[e] > t.version || rm.e_path[e] != npos)
          return false;
      }
    }
    for (std::size_t i = 0; i + 1 < n; ++i) {
      if (t.faces[i] != npos) {
        if (rm.f_stamp[Face(typename Mesh::size_type(t.faces[i]))] > t.version)
          return false;
      } else if (RM::is_vertex_node(t.nodes[i]) && RM::is_vertex_node(t.nodes[i + 1])) {
        const auto he =
            CGAL::halfedge(RM::node_vertex(t.nodes[i]), RM::node_vertex(t.nodes[i + 1]), m);
        if (!he.second || rm.e_stamp[m.edge(he.first)] > t.version ||
            rm.e_path[m.edge(he.first)] != npos)
          return false;
      }
    }
    finish(t);
    t.version = rm.version;
    return true;
  }

  // the side of trace t on which the shortest route from landmark n meets it: +1 left,
  // -1 right, 0 if no route
  int side(const Trace& t, Vertex n) {
    clear_obstacles();
    add_obstacle(t, true);
    Node hit, before;
    const bool ok = route(n, hit, before);
    clear_obstacles();
    if (!ok)
      return 0;
    const std::vector<Node> pts = expanded_nodes(t);
    std::size_t i = 1;
    while (i + 1 < pts.size() && pts[i] != hit)
      ++i;
    if (i + 1 >= pts.size())
      return 0;
    // a route that meets the path closer to one of its ends (along the path) than side_reach
    // times its own length comes from "behind" that end: its side is not meaningful (with 0,
    // the heuristic penalized such noise and lengthened the networks by 10-40% on the demo
    // pairs; with 0.5 it is neutral there)
    double along = 0, total = 0;
    for (std::size_t j = 0; j + 1 < pts.size(); ++j) {
      const double l = std::sqrt(CGAL::to_double(
          CGAL::squared_distance(rm.node_point(pts[j]), rm.node_point(pts[j + 1]))));
      if (j < i)
        along += l;
      total += l;
    }
    const double reach = side_reach * dist_[hit];
    if (along < reach || total - along < reach)
      return 0;
    std::vector<Slot> st;
    const int ns = star(hit, st);
    auto slot = [&](Node y) {
      for (const Slot& s : st)
        if (s.node == y)
          return s.slot;
      return -1;
    };
    const int sn = slot(pts[i + 1]), sp = slot(pts[i - 1]), sr = slot(before);
    if (sn < 0 || sp < 0 || sr < 0 || sr == sn || sr == sp)
      return 0;
    const int a = ((sr - sn) % ns + ns) % ns, b = ((sp - sn) % ns + ns) % ns;
    return a < b ? 1 : -1;
  }

  // Removes what cannot be embedded: two chords of one face (replaced by the direct step
  // between the outer ends, which stays in that face's interior) and a step along an edge
  // whose midpoint is also on the path. Returns false if that cannot be repaired.
  bool make_embeddable(Trace& t) const {
    for (int iter = 0; iter < 16; ++iter) {
      bool changed = false;
      std::unordered_map<std::size_t, std::size_t> first_chord;
      for (std::size_t i = 0; i + 1 < t.nodes.size() && !changed; ++i) {
        const std::size_t f = t.faces[i];
        if (f == npos)
          continue;
        auto it = first_chord.find(f);
        if (it == first_chord.end()) {
          first_chord.emplace(f, i);
          continue;
        }
        const std::size_t s = it->second; // chords s and i share face f
        const Node x = t.nodes[s], y = t.nodes[i + 1];
        std::size_t step_face;
        if (!direct_step(x, y, Face(typename Mesh::size_type(f)), step_face))
          return false;
        std::vector<Node> nodes(t.nodes.begin(), t.nodes.begin() + s + 1);
        std::vector<std::size_t> faces(t.faces.begin(), t.faces.begin() + s);
        faces.push_back(step_face);
        nodes.insert(nodes.end(), t.nodes.begin() + i + 1, t.nodes.end());
        faces.insert(faces.end(), t.faces.begin() + i + 1, t.faces.end());
        t.nodes.swap(nodes);
        t.faces.swap(faces);
        changed = true;
      }
      if (changed)
        continue;
      // a whole-edge step whose midpoint is on the path
      std::vector<Node> sorted(t.nodes);
      std::sort(sorted.begin(), sorted.end());
      for (std::size_t i = 0; i + 1 < t.nodes.size(); ++i)
        if (t.faces[i] == npos && RM::is_vertex_node(t.nodes[i]) &&
            RM::is_vertex_node(t.nodes[i + 1])) {
          const auto he =
              CGAL::halfedge(RM::node_vertex(t.nodes[i]), RM::node_vertex(t.nodes[i + 1]), rm.mesh);
          if (std::binary_search(sorted.begin(), sorted.end(), RM::enode(rm.mesh.edge(he.first))))
            return false;
        }
      return true;
    }
    return false;
  }

  void finish(Trace& t) const {
    t.length = 0;
    for (std::size_t i = 0; i + 1 < t.nodes.size(); ++i)
      t.length += std::sqrt(CGAL::to_double(
          CGAL::squared_distance(rm.node_point(t.nodes[i]), rm.node_point(t.nodes[i + 1]))));
    const Vertex a = RM::node_vertex(t.nodes.front()), b = RM::node_vertex(t.nodes.back());
    t.source_sector = sector_of(a, t.nodes[1]);
    t.target_sector = sector_of(b, t.nodes[t.nodes.size() - 2]);
    t.version = rm.version;
  }

  // Do the chords (x1,y1) and (x2,y2) of face f meet (other than at a common node)?
  bool chords_meet(Face f, Node x1, Node y1, Node x2, Node y2) const {
    if (x1 == x2 || x1 == y2 || y1 == x2 || y1 == y2)
      return true;
    const std::size_t H = rm.f_input[f];
    auto p2 = [&](Node n) {
      const Coords c = rm.node_coords_in(n, H);
      return Point_2(c[1], c[2]);
    };
    return predicates_.segments_intersect(p2(x1), p2(y1), p2(x2), p2(y2));
  }

private:
  predicates::Exact_predicates<GT> predicates_;
  std::vector<double> dist_;
  std::vector<Node> pred_;
  std::vector<std::size_t> pred_face_;
  std::vector<std::uint32_t> seen_, done_;
  std::vector<std::uint32_t> obstacle_stamp_, target_stamp_;
  std::uint32_t run_ = 0, obstacle_run_ = 1;
  std::unordered_map<std::size_t, std::vector<std::pair<Node, Node>>> chords_;
  Node hit_ = 0;

  Edge m_edge_of_slot(Vertex v, int slot) const {
    const Mesh& m = rm.mesh;
    Halfedge g = m.opposite(m.halfedge(v));
    for (int k = 0; k < slot / 2; ++k)
      g = m.opposite(m.prev(g));
    return m.edge(g);
  }

  void ensure_size() {
    const std::size_t n = rm.node_capacity();
    if (dist_.size() < n) {
      dist_.resize(n);
      pred_.resize(n);
      pred_face_.resize(n);
      seen_.resize(n, 0);
      done_.resize(n, 0);
      obstacle_stamp_.resize(n, 0);
      target_stamp_.resize(n, 0);
    }
  }

  bool free_vertex(Vertex v) const { return rm.v_landmark[v] == npos && rm.v_path[v] == npos; }
  bool is_target(Node n) const { return target_stamp_[n] == obstacle_run_; }
  bool is_obstacle(Node n) const { return obstacle_stamp_[n] == obstacle_run_; }
  bool free_node(Node n) const {
    if (is_obstacle(n) || is_target(n))
      return false;
    if (RM::is_vertex_node(n))
      return free_vertex(RM::node_vertex(n));
    return rm.e_path[RM::node_edge(n)] == npos;
  }

  // the step from x to y, both on the boundary of face f: along an edge of f or a chord
  bool direct_step(Node x, Node y, Face f, std::size_t& step_face) const {
    const Mesh& m = rm.mesh;
    // the boundary nodes of f in order: v0, m01, v1, m12, v2, m20
    Node b[6];
    int k = 0;
    for (Halfedge h : CGAL::halfedges_around_face(m.halfedge(f), m)) {
      b[2 * k] = RM::vnode(m.source(h));
      b[2 * k + 1] = RM::enode(m.edge(h));
      ++k;
    }
    int ix = -1, iy = -1;
    for (int i = 0; i < 6; ++i) {
      if (b[i] == x)
        ix = i;
      if (b[i] == y)
        iy = i;
    }
    if (ix < 0 || iy < 0 || ix == iy)
      return false;
    const int d = ((iy - ix) % 6 + 6) % 6;
    const bool same_edge = (d == 1 || d == 5) || ((d == 2 || d == 4) && ix % 2 == 0 && iy % 2 == 0);
    if (!same_edge) {
      step_face = std::size_t(f);
      return true;
    }
    step_face = npos;
    if (ix % 2 == 0 && iy % 2 == 0) { // two vertices: the midpoint between must be free
      const Node mid = b[(d == 2 ? ix + 1 : iy + 1) % 6];
      return rm.e_path[RM::node_edge(mid)] == npos;
    }
    return true;
  }

  template <class F>
  void for_each_neighbour(Node x, F&& f) const {
    const Mesh& m = rm.mesh;
    if (RM::is_vertex_node(x)) {
      const Vertex v = RM::node_vertex(x);
      const Halfedge g0 = m.opposite(m.halfedge(v));
      Halfedge g = g0;
      do {
        const Node me = RM::enode(m.edge(g));
        f(RM::vnode(m.target(g)), npos, me);
        f(me, npos, npos);
        f(RM::enode(m.edge(m.next(g))), std::size_t(m.face(g)), npos);
        g = m.opposite(m.prev(g));
      } while (g != g0);
      return;
    }
    const Halfedge h = m.halfedge(RM::node_edge(x));
    f(RM::vnode(m.source(h)), npos, npos);
    f(RM::vnode(m.target(h)), npos, npos);
    for (Halfedge k : {h, m.opposite(h)}) {
      const std::size_t fc = std::size_t(m.face(k));
      f(RM::vnode(m.target(m.next(k))), fc, npos);
      f(RM::enode(m.edge(m.next(k))), fc, npos);
      f(RM::enode(m.edge(m.prev(k))), fc, npos);
    }
  }

  bool search(Node src, Node dst, const Node_set& departure, const Node_set& arrival,
              bool route_mode) {
    ensure_size();
    ++runs;
    ++run_;
    if (run_ == 0) { // wrapped: reset the stamps
      std::fill(seen_.begin(), seen_.end(), 0);
      std::fill(done_.begin(), done_.end(), 0);
      run_ = 1;
    }
    // A* towards a single target: the Euclidean distance to it is a consistent lower bound of
    // the remaining cost (a step costs at least its length), so the path found is the
    // shortest and the search settles far fewer nodes
    const bool goal = !route_mode;
    const auto pdst = goal ? rm.node_point(dst) : rm.node_point(src);
    auto bound = [&](const typename GT::Point_3& p) {
      return goal ? std::sqrt(CGAL::to_double(CGAL::squared_distance(p, pdst))) : 0.;
    };
    typedef std::pair<double, Node> Entry; // (distance + bound, node)
    std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> heap;
    seen_[src] = run_;
    dist_[src] = 0;
    pred_[src] = src;
    pred_face_[src] = npos;
    heap.emplace(bound(rm.node_point(src)), src);
    while (!heap.empty()) {
      const Entry top = heap.top();
      heap.pop();
      const Node x = top.second;
      if (done_[x] == run_)
        continue;
      done_[x] = run_;
      if (route_mode) {
        if (x != src && is_target(x)) {
          hit_ = x;
          return true;
        }
      } else if (x == dst) {
        return true;
      }
      if (x != src && RM::is_vertex_node(x) && rm.v_landmark[RM::node_vertex(x)] != npos)
        continue; // never through a landmark
      const auto px = rm.node_point(x);
      const double dx = dist_[x];
      for_each_neighbour(x, [&](Node y, std::size_t face, Node through) {
        if (y >= done_.size() || done_[y] == run_)
          return;
        // never into the hole faces closing the boundary loops (Section 3.3.4)
        if ((face != npos && rm.is_hole_face(Face(typename Mesh::size_type(face)))) ||
            rm.is_hole_node(y))
          return;
        if (x == src && !departure.contains(y))
          return;
        if (!route_mode && y == dst) {
          if (!arrival.contains(x))
            return;
        } else if (!(route_mode && is_target(y)) && !free_node(y)) {
          return;
        }
        if (through != npos && !free_node(through))
          return;
        if (face != npos) {
          if (pred_face_[x] == face && x != src)
            return; // two consecutive chords in one face
          auto it = chords_.empty() ? chords_.end() : chords_.find(face);
          if (it != chords_.end()) {
            const Face fc{typename Mesh::size_type(face)};
            for (const auto& c : it->second)
              if (chords_meet(fc, x, y, c.first, c.second))
                return;
          }
        }
        const auto py = rm.node_point(y);
        double w = std::sqrt(CGAL::to_double(CGAL::squared_distance(px, py)));
        if (!RM::is_vertex_node(x) || !RM::is_vertex_node(y))
          w *= 1. + steiner_penalty;
        const double d = dx + w;
        if (seen_[y] != run_ || d < dist_[y]) {
          seen_[y] = run_;
          dist_[y] = d;
          pred_[y] = x;
          pred_face_[y] = face;
          heap.emplace(d + bound(py), y);
        }
      });
    }
    return false;
  }

  void extract(Node dst, Trace& out) const {
    std::vector<Node> nodes;
    std::vector<std::size_t> faces;
    Node x = dst;
    while (pred_[x] != x) {
      nodes.push_back(x);
      faces.push_back(pred_face_[x]);
      x = pred_[x];
    }
    nodes.push_back(x);
    std::reverse(nodes.begin(), nodes.end());
    std::reverse(faces.begin(), faces.end());
    out.nodes.swap(nodes);
    out.faces.swap(faces);
  }
};

} // namespace internal
} // namespace Surface_mesh_cross_parameterization
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_CROSS_PARAMETERIZATION_INTERNAL_PATH_TRACER_H
