// Copyright (c) 2026 The Advancing_front_meshing project.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s): The Advancing_front_meshing team

#ifndef CGAL_SURFACE_MESH_CROSS_PARAMETERIZATION_INTERNAL_NONSEPARATING_CYCLES_H
#define CGAL_SURFACE_MESH_CROSS_PARAMETERIZATION_INTERNAL_NONSEPARATING_CYCLES_H

#include <CGAL/Surface_mesh_cross_parameterization/internal/Path_tracer.h>
#include <CGAL/Surface_mesh_cross_parameterization/internal/Refined_mesh.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <functional>
#include <limits>
#include <queue>
#include <utility>
#include <vector>

namespace CGAL {
namespace Surface_mesh_cross_parameterization {
namespace internal {

// The topological tests of Section 3.3.2 (avoiding separating cycles) on a refined mesh whose
// path network is embedded (chains of edges). All decisions are combinatorial (face and edge
// adjacency, slots of a halfedge structure): no arithmetic is involved, so they are exact.
//
//  - trace_is_nonseparating(): is a traced (not embedded) path non-separating, i.e. are its two
//    sides in one region of the mesh cut by the network and the path? The text's two
//    simultaneous searches from the two sides of the path are one flood here: from the face piece
//    on the left of one step of the path, across every half-edge segment that neither the
//    network nor the path occupies, until the piece on the right is reached (or not). A face
//    crossed by a chord of the path is two pieces (the path has at most one chord per face);
//    an edge is two segments (either side of its midpoint, a potential Steiner vertex).
//  - region_euler_characteristic(): V - E + F of the open region (vertices and edges not on
//    the network), the Euler characteristic of the region cut open along the network.
//  - nonseparating_loop(): a simple closed edge cycle inside a region, through vertices off the
//    network, whose two sides are connected (it exists when the region has a handle). It is a
//    fundamental cycle of a shortest-path tree of the region's free vertices, from the vertex
//    farthest from the network, tried by increasing length (Erickson and Har-Peled 2004: the
//    shortest non-separating cycle through a root is a fundamental cycle of its shortest-path
//    tree); those left over by a tree-cotree decomposition (Eppstein 2003) are tried first, as
//    they generate the homology of the region. This replaces the contour split/merge events of
//    the text's breadth-first search, which give a non-separating cycle of the same kind.
template <class GT>
class Nonseparating_cycles {
public:
  typedef Refined_mesh<GT> RM;
  typedef typename RM::Mesh Mesh;
  typedef typename RM::Vertex Vertex;
  typedef typename RM::Halfedge Halfedge;
  typedef typename RM::Edge Edge;
  typedef typename RM::Face Face;
  typedef typename RM::Node Node;
  typedef typename Path_tracer<GT>::Trace Trace;

  explicit Nonseparating_cycles(const RM& rm) : rm_(rm), m_(rm.mesh) {}

  // -----------------------------------------------------------------------------------------
  // the flood test of a traced path
  // -----------------------------------------------------------------------------------------
  bool trace_is_nonseparating(const Trace& t) const {
    const std::size_t nf = m_.num_faces(), ne = m_.num_edges();
    std::vector<std::array<Node, 2>> chord(nf, std::array<Node, 2>{{npos, npos}});
    std::vector<char> blocked(2 * ne, 0); // per edge, its two segments (see segment())
    for (Edge e : m_.edges())
      if (rm_.e_path[e] != npos)
        blocked[2 * std::size_t(e)] = blocked[2 * std::size_t(e) + 1] = 1;
    const std::size_t steps = t.nodes.size() - 1;
    for (std::size_t i = 0; i < steps; ++i) {
      const Node x = t.nodes[i], y = t.nodes[i + 1];
      if (t.faces[i] != npos) {
        chord[t.faces[i]] = {{x, y}};
        continue;
      }
      const Halfedge h = step_halfedge(x, y);
      if (h == Mesh::null_halfedge())
        return false; // not a step of this mesh: the trace is stale
      const Edge e = m_.edge(h);
      const bool forward = h == m_.halfedge(e);
      if (RM::is_vertex_node(x) && RM::is_vertex_node(y)) {
        blocked[2 * std::size_t(e)] = blocked[2 * std::size_t(e) + 1] = 1;
      } else {
        // the half of e from the vertex end of the step to the midpoint
        const bool first_half = RM::is_vertex_node(x); // along h: [source(h), mid]
        blocked[2 * std::size_t(e) + ((first_half == forward) ? 0 : 1)] = 1;
      }
    }
    // the two sides of a middle step
    const std::size_t i = steps / 2;
    std::size_t left = npos, right = npos;
    if (t.faces[i] != npos) {
      left = 2 * t.faces[i];
      right = 2 * t.faces[i] + 1;
    } else {
      const Halfedge h = step_halfedge(t.nodes[i], t.nodes[i + 1]);
      // the segment of h the step runs along (its first half, unless it starts at the midpoint)
      const bool first_half = RM::is_vertex_node(t.nodes[i]);
      const Halfedge o = m_.opposite(h);
      if (m_.is_border(h) || m_.is_border(o))
        return false;
      left = piece(m_.face(h), segment_index(h, first_half), chord);
      right = piece(m_.face(o), segment_index(o, !first_half), chord);
    }
    return reaches(left, right, chord, blocked);
  }

  // -----------------------------------------------------------------------------------------
  // regions (faces labelled by connected component across non-network edges)
  // -----------------------------------------------------------------------------------------
  bool is_free(Vertex v) const {
    return rm_.v_landmark[v] == npos && rm_.v_path[v] == npos && !rm_.is_hole_vertex(v);
  }

  long long region_euler_characteristic(const std::vector<std::size_t>& label,
                                        std::size_t region) const {
    long long v = 0, e = 0, f = 0;
    for (Face fc : m_.faces())
      f += label[std::size_t(fc)] == region;
    for (Edge ed : m_.edges()) {
      if (rm_.e_path[ed] != npos)
        continue;
      const Halfedge h = m_.halfedge(ed);
      if (!m_.is_border(h) && label[std::size_t(m_.face(h))] == region)
        ++e;
    }
    for (Vertex vx : m_.vertices()) {
      if (!is_free(vx))
        continue;
      const Halfedge h = m_.halfedge(vx);
      if (!m_.is_border(h) && label[std::size_t(m_.face(h))] == region)
        ++v;
    }
    return v - e + f;
  }

  // A non-separating simple cycle of free vertices of `region` (closed: the first vertex is not
  // repeated at the end), empty if none was found. `root` is a free vertex of the region.
  std::vector<Vertex> nonseparating_loop(const std::vector<std::size_t>& label, std::size_t region,
                                         Vertex root) const {
    const std::size_t nv = m_.num_vertices(), ne = m_.num_edges(), nf = m_.num_faces();
    auto in_region = [&](Vertex v) {
      if (!is_free(v))
        return false;
      const Halfedge h = m_.halfedge(v);
      return !m_.is_border(h) && label[std::size_t(m_.face(h))] == region;
    };
    // shortest-path tree of the free vertices of the region
    std::vector<double> d(nv, std::numeric_limits<double>::infinity());
    std::vector<Halfedge> parent(nv, Mesh::null_halfedge()); // halfedge from the parent
    std::vector<char> tree_edge(ne, 0);
    typedef std::pair<double, std::size_t> Entry;
    std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> heap;
    d[std::size_t(root)] = 0;
    heap.emplace(0., std::size_t(root));
    while (!heap.empty()) {
      const Entry top = heap.top();
      heap.pop();
      const Vertex u{typename Mesh::size_type(top.second)};
      if (top.first > d[top.second])
        continue;
      if (parent[top.second] != Mesh::null_halfedge())
        tree_edge[std::size_t(m_.edge(parent[top.second]))] = 1;
      for (Halfedge g : CGAL::halfedges_around_source(u, m_)) {
        const Vertex w = m_.target(g);
        if (!in_region(w))
          continue;
        const double nd = top.first + length(g);
        if (nd < d[std::size_t(w)]) {
          d[std::size_t(w)] = nd;
          parent[std::size_t(w)] = g;
          heap.emplace(nd, std::size_t(w));
        }
      }
    }
    // dual spanning tree of the region's faces across non-network, non-tree edges
    std::vector<char> cotree_edge(ne, 0), seen(nf, 0);
    for (Face f0 : m_.faces()) {
      if (label[std::size_t(f0)] != region || seen[std::size_t(f0)])
        continue;
      std::vector<Face> stack{f0};
      seen[std::size_t(f0)] = 1;
      while (!stack.empty()) {
        const Face f = stack.back();
        stack.pop_back();
        for (Halfedge h : CGAL::halfedges_around_face(m_.halfedge(f), m_)) {
          const Edge e = m_.edge(h);
          const Halfedge o = m_.opposite(h);
          if (rm_.e_path[e] != npos || tree_edge[std::size_t(e)] || m_.is_border(o))
            continue;
          const Face g = m_.face(o);
          if (seen[std::size_t(g)] || label[std::size_t(g)] != region)
            continue;
          seen[std::size_t(g)] = 1;
          cotree_edge[std::size_t(e)] = 1;
          stack.push_back(g);
        }
      }
      break; // the region is connected
    }
    // candidate edges: non-tree edges between reached free vertices, the left-over ones first,
    // each by the length of its fundamental cycle
    struct Cand {
      int rank;
      double length;
      Edge e;
    };
    std::vector<Cand> cands;
    for (Edge e : m_.edges()) {
      if (tree_edge[std::size_t(e)])
        continue;
      const Halfedge h = m_.halfedge(e);
      const Vertex a = m_.source(h), b = m_.target(h);
      if (!in_region(a) || !in_region(b) || !std::isfinite(d[std::size_t(a)]) ||
          !std::isfinite(d[std::size_t(b)]))
        continue;
      cands.push_back(Cand{cotree_edge[std::size_t(e)] ? 1 : 0,
                           d[std::size_t(a)] + d[std::size_t(b)] + length(h), e});
    }
    std::sort(cands.begin(), cands.end(), [](const Cand& x, const Cand& y) {
      return std::make_pair(x.rank, x.length) < std::make_pair(y.rank, y.length);
    });
    auto depth_of = [&](Vertex v) {
      std::size_t k = 0;
      while (parent[std::size_t(v)] != Mesh::null_halfedge()) {
        v = m_.source(parent[std::size_t(v)]);
        ++k;
      }
      return k;
    };
    const std::size_t max_tests = 400;
    for (std::size_t c = 0; c < cands.size() && c < max_tests; ++c) {
      const Halfedge h = m_.halfedge(cands[c].e);
      // the fundamental cycle: a -> ... -> lca <- ... <- b, closed by the edge (b, a)
      Vertex a = m_.source(h), b = m_.target(h);
      std::size_t da = depth_of(a), db = depth_of(b);
      std::vector<Vertex> up_a{a}, up_b{b};
      while (da > db) {
        a = m_.source(parent[std::size_t(a)]);
        up_a.push_back(a);
        --da;
      }
      while (db > da) {
        b = m_.source(parent[std::size_t(b)]);
        up_b.push_back(b);
        --db;
      }
      while (a != b) {
        a = m_.source(parent[std::size_t(a)]);
        b = m_.source(parent[std::size_t(b)]);
        up_a.push_back(a);
        up_b.push_back(b);
      }
      // cycle: up_a (source .. lca), then up_b reversed without lca (.. target)
      std::vector<Vertex> cycle(up_a.begin(), up_a.end());
      for (std::size_t k = up_b.size() - 1; k-- > 0;)
        cycle.push_back(up_b[k]);
      if (cycle.size() < 3)
        continue;
      if (cycle_is_nonseparating(cycle, label, region))
        return cycle;
    }
    return std::vector<Vertex>();
  }

  // Are the two sides of the closed edge cycle `cycle` (free vertices) connected in the region
  // cut by the network and the cycle?
  bool cycle_is_nonseparating(const std::vector<Vertex>& cycle,
                              const std::vector<std::size_t>& label, std::size_t region) const {
    const std::size_t nf = m_.num_faces(), ne = m_.num_edges();
    std::vector<char> blocked(2 * ne, 0);
    for (Edge e : m_.edges())
      if (rm_.e_path[e] != npos)
        blocked[2 * std::size_t(e)] = blocked[2 * std::size_t(e) + 1] = 1;
    for (std::size_t k = 0; k < cycle.size(); ++k) {
      const Halfedge h = m_.halfedge(cycle[k], cycle[(k + 1) % cycle.size()]);
      if (h == Mesh::null_halfedge())
        return false;
      const Edge e = m_.edge(h);
      blocked[2 * std::size_t(e)] = blocked[2 * std::size_t(e) + 1] = 1;
    }
    const Halfedge h = m_.halfedge(cycle[0], cycle[1]);
    const Halfedge o = m_.opposite(h);
    if (m_.is_border(h) || m_.is_border(o) || label[std::size_t(m_.face(h))] != region ||
        label[std::size_t(m_.face(o))] != region)
      return false;
    std::vector<std::array<Node, 2>> no_chord(nf, std::array<Node, 2>{{npos, npos}});
    return reaches(2 * std::size_t(m_.face(h)), 2 * std::size_t(m_.face(o)), no_chord, blocked);
  }

  // The trace of a closed cycle of vertices, from cycle[0] around back to cycle[0] along edges
  // (a temporary obstacle for the path tracer: all its points but cycle[0])
  static Trace cycle_trace(const std::vector<Vertex>& cycle) {
    Trace t;
    for (Vertex v : cycle)
      t.nodes.push_back(RM::vnode(v));
    t.nodes.push_back(RM::vnode(cycle[0]));
    t.faces.assign(cycle.size(), npos);
    return t;
  }

private:
  const RM& rm_;
  const Mesh& m_;

  double length(Halfedge h) const {
    return std::sqrt(CGAL::to_double(
        CGAL::squared_distance(m_.point(m_.source(h)), m_.point(m_.target(h)))));
  }

  // the halfedge a step along an edge runs on (from x towards y), null if none
  Halfedge step_halfedge(Node x, Node y) const {
    if (RM::is_vertex_node(x) && RM::is_vertex_node(y)) {
      const auto he = CGAL::halfedge(RM::node_vertex(x), RM::node_vertex(y), m_);
      return he.second ? he.first : Mesh::null_halfedge();
    }
    if (RM::is_vertex_node(x) == RM::is_vertex_node(y))
      return Mesh::null_halfedge();
    const Vertex v = RM::node_vertex(RM::is_vertex_node(x) ? x : y);
    const Edge e = RM::node_edge(RM::is_vertex_node(x) ? y : x);
    Halfedge h = m_.halfedge(e);
    // from the vertex to the midpoint (x a vertex) or from the midpoint to the vertex
    if (RM::is_vertex_node(x)) {
      if (m_.source(h) != v)
        h = m_.opposite(h);
      return m_.source(h) == v ? h : Mesh::null_halfedge();
    }
    if (m_.target(h) != v)
      h = m_.opposite(h);
    return m_.target(h) == v ? h : Mesh::null_halfedge();
  }

  // the boundary segment of a face: 2j for [source(h_j), mid(h_j)], 2j + 1 for the other half,
  // with h_j = next^j(halfedge(f))
  std::size_t segment_index(Halfedge h, bool first_half) const {
    const Face f = m_.face(h);
    Halfedge g = m_.halfedge(f);
    std::size_t j = 0;
    while (g != h && j < 3) {
      g = m_.next(g);
      ++j;
    }
    return 2 * j + (first_half ? 0 : 1);
  }

  // which piece (2 f or 2 f + 1) of face f holds boundary segment s (0..5); the face's
  // boundary nodes are v0 m0 v1 m1 v2 m2 (positions 0..5), segment s joins positions s, s+1
  std::size_t piece(Face f, std::size_t s, const std::vector<std::array<Node, 2>>& chord) const {
    const std::array<Node, 2>& c = chord[std::size_t(f)];
    if (c[0] == npos)
      return 2 * std::size_t(f);
    Node b[6];
    int k = 0;
    for (Halfedge h : CGAL::halfedges_around_face(m_.halfedge(f), m_)) {
      b[2 * k] = RM::vnode(m_.source(h));
      b[2 * k + 1] = RM::enode(m_.edge(h));
      ++k;
    }
    std::size_t lo = 6, hi = 6;
    for (std::size_t i = 0; i < 6; ++i) {
      if (b[i] == c[0] || b[i] == c[1]) {
        if (lo == 6)
          lo = i;
        else
          hi = i;
      }
    }
    const bool inside = lo < 6 && hi < 6 && s >= lo && s < hi;
    return 2 * std::size_t(f) + (inside ? 1 : 0);
  }

  // flood over face pieces from `from`; is `to` reached?
  bool reaches(std::size_t from, std::size_t to, const std::vector<std::array<Node, 2>>& chord,
               const std::vector<char>& blocked) const {
    if (from == to)
      return true;
    std::vector<char> seen(2 * m_.num_faces(), 0);
    std::vector<std::size_t> stack{from};
    seen[from] = 1;
    while (!stack.empty()) {
      const std::size_t p = stack.back();
      stack.pop_back();
      const Face f{typename Mesh::size_type(p / 2)};
      Halfedge h = m_.halfedge(f);
      for (std::size_t j = 0; j < 3; ++j, h = m_.next(h)) {
        const Halfedge o = m_.opposite(h);
        if (m_.is_border(o))
          continue;
        const Edge e = m_.edge(h);
        const bool forward = h == m_.halfedge(e);
        for (int half = 0; half < 2; ++half) {
          // segment 2j + half of f: [source(h), mid] if half == 0
          const std::size_t s = 2 * j + std::size_t(half);
          if (piece(f, s, chord) != p)
            continue;
          const std::size_t edge_half = (half == 0) == forward ? 0 : 1;
          if (blocked[2 * std::size_t(e) + edge_half])
            continue;
          // the same half seen from the opposite face: [target(o), mid] = second half of o
          const std::size_t q = piece(m_.face(o), segment_index(o, half != 0), chord);
          if (seen[q])
            continue;
          if (q == to)
            return true;
          seen[q] = 1;
          stack.push_back(q);
        }
      }
    }
    return false;
  }
};

} // namespace internal
} // namespace Surface_mesh_cross_parameterization
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_CROSS_PARAMETERIZATION_INTERNAL_NONSEPARATING_CYCLES_H
