// Copyright (c) 2026 The Advancing_front_meshing project.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s): The Advancing_front_meshing team

#ifndef CGAL_SURFACE_MESH_CROSS_PARAMETERIZATION_INTERNAL_LOCAL_CHART_H
#define CGAL_SURFACE_MESH_CROSS_PARAMETERIZATION_INTERNAL_LOCAL_CHART_H

#include <CGAL/Surface_mesh_cross_parameterization/internal/Meta_mesh.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/boost/graph/iterator.h>

#include <Eigen/Dense>

#include <algorithm>
#include <array>
#include <cmath>
#include <unordered_map>
#include <unordered_set>
#include <utility>
#include <vector>

namespace CGAL {
namespace Surface_mesh_cross_parameterization {
namespace internal {

struct Pt {
  double x, y;
};
inline double cross2(const Pt& o, const Pt& a, const Pt& b) {
  return (a.x - o.x) * (b.y - o.y) - (a.y - o.y) * (b.x - o.x);
}
/// exact orientation of three chart points (filtered, exact on the doubles)
inline CGAL::Orientation orient2(const Pt& a, const Pt& b, const Pt& c) {
  typedef Exact_predicates_inexact_constructions_kernel EK;
  return EK().orientation_2_object()(EK::Point_2(a.x, a.y), EK::Point_2(b.x, b.y),
                                     EK::Point_2(c.x, c.y));
}

/// sorts the items (with chart point `c` and a scratch angle `ang`) of a convex cell by angle
/// around their centroid, and returns the centroid
template <class Item>
Pt sort_around_centroid(std::vector<Item>& items) {
  Pt m{0, 0};
  for (const Item& x : items) {
    m.x += x.c.x / items.size();
    m.y += x.c.y / items.size();
  }
  for (Item& x : items)
    x.ang = std::atan2(x.c.y - m.y, x.c.x - m.x);
  std::sort(items.begin(), items.end(), [](const Item& a, const Item& b) { return a.ang < b.ang; });
  return m;
}

// The local 2D chart of Section 3.4.1 for a vertex v of the moving mesh A = M[s]; B = M[1-s]
// is the other mesh. The 1-ring of v is unfolded (radii = lengths of the images on B of the
// edges (v, w_i), angles from the law of cosines on the image path lengths, scaled to 2 pi);
// every meta vertex of the neighbourhood gets its chart position from its barycentric
// coordinates in the unfolded star triangle (v, w_i, w_i+1) that hosts it. The pieces of B
// inside the neighbourhood (one per connected component of f n N(v~), f a face of B) are the
// polygons of the meta-mesh boundary of those components, reduced to their structural vertices
// (vertices of B and points of the neighbourhood boundary; the crossings inside are removed).
// The vertices of B inside are relaxed with Floater's mean-value weights (computed on B), the
// boundary points fixed; each piece is then triangulated by ear clipping with ears valid both in
// the chart and in the host face on B (exact predicates), so that the map chart -> B is affine
// on each of these triangles. All pieces strictly positive in the chart <=> the relaxation did
// not fold (the pieces' boundary chains add up to the simple boundary of the chart).
template <class Mesh>
class Local_chart {
public:
  typedef Meta_mesh<Mesh> MM;
  typedef typename MM::vertex_descriptor vertex_descriptor;
  typedef typename MM::halfedge_descriptor halfedge_descriptor;
  typedef typename MM::face_descriptor face_descriptor;
  typedef typename MM::Bary Bary;
  typedef typename MM::Point_3 Point_3;

  struct Node {
    int meta;
    int fi;    // star face hosting its A-location
    Bary ab;   // A-location in fi, coefficients of (v, w_fi, w_fi+1), normalized
    bool boundary;
    int tri[2]; // star triangles containing a boundary node
    int b_vertex;
    bool structural, is_free;
    bool on_line = false; // on the boundary line of a half-disk chart (v on a boundary of A)
    bool pinned = false;  // a point of an edge of B kept in a flat piece (pin_flat_pieces())
    Pt c;
  };
  struct Piece {
    face_descriptor g;
    std::vector<int> poly;
    std::vector<char> on_bnd; // edge (poly[j], poly[j+1]) lies on the neighbourhood boundary
    std::vector<int> cycle;   // the boundary cycle before the reduction to structural vertices
  };
  struct Tau {
    std::array<int, 3> n;
    int piece;
    std::array<char, 3> on_bnd; // edge (n[j], n[j+1])
    std::array<Bary, 3> bb;     // normalized B-coordinates in the piece's face
  };

  Local_chart(const MM& mm, int s) : mm_(mm), s(s), o(1 - s) {}

  const MM& mm_;
  int s, o;
  vertex_descriptor v;
  int k = 0;  // star faces f_0 .. f_k-1
  int nw = 0; // link vertices w_0 .. w_nw-1: k (closed star), k + 1 (v on a boundary of A)
  bool open = false; // v on a boundary of A: the chart is a half-disk, v^ on the x-axis
  // v inside a kept path constraint of A (two kept edges (v, w_0), (v, w_jb)): the two sides of
  // the path are unfolded as two half-disks, the path on the x-axis, v^ on it (Section 3.4.2)
  bool on_path = false;
  bool line = false; // open or on_path: v^ moves along the x-axis
  int jb = 0;        // the spokes on the x-axis: w_0 (positive side) and w_jb (k if open)
  std::vector<face_descriptor> f;
  std::vector<vertex_descriptor> w;
  std::vector<std::array<int, 3>> cidx;
  std::vector<double> r, theta;
  std::vector<Pt> W;
  std::vector<int> old_tris;
  std::vector<Node> nodes;
  std::unordered_map<int, int> local;
  std::vector<int> wnode;
  int vnode = -1;
  std::vector<Piece> pieces;
  std::vector<Tau> taus;
  std::vector<int> free_nodes;
  std::vector<std::vector<std::pair<int, double>>> mv; // per free node: (node, weight)
  bool convex = false;
  // a one-face side of a kept path split in two virtual star triangles (split_one_face_side):
  // link vertex virt (-1: none) is the meta vertex virt_meta at parameter vt on F's link edge
  int virt = -1, virt_meta = -1;
  double vt = 0;
  std::vector<int> split;
  int pinned = 0; // nodes pinned by pin_flat_pieces()

  int next_w(int i) const { return (i + 1) % nw; }

  int star_index(face_descriptor g) const {
    for (int i = 0; i < k; ++i)
      if (f[i] == g)
        return i;
    return -1;
  }

  bool build(vertex_descriptor vv) {
    v = vv;
    const Mesh& A = mm_.mesh(s);
    const Mesh& B = mm_.mesh(o);
    halfedge_descriptor h0 = opposite(halfedge(v, A), A), h = h0;
    open = static_cast<bool>(is_border(v, A));
    const std::vector<vertex_descriptor> kept = mm_.kept_neighbours(s, v);
    if (!kept.empty()) { // on a kept path: only inside it, away from a boundary
      if (open || kept.size() != 2)
        return false;
      on_path = true;
      h0 = h = halfedge(v, kept[0], A).first;
    }
    line = open || on_path;
    if (open) {
      // start at the outgoing halfedge whose opposite is a border halfedge (one boundary fan)
      int borders = 0;
      for (halfedge_descriptor hh : halfedges_around_source(v, A))
        if (is_border(opposite(hh, A), A)) {
          h0 = hh;
          ++borders;
        }
      if (borders != 1 || is_border(h0, A))
        return false;
      h = h0;
    }
    do {
      f.push_back(face(h, A));
      w.push_back(target(h, A));
      h = opposite(prev(h, A), A);
    } while (h != h0 && !(open && is_border(h, A)) && f.size() < 1000);
    k = int(f.size());
    if (open) {
      if (!is_border(h, A))
        return false;
      w.push_back(target(h, A));
    }
    nw = int(w.size());
    if (k < (open ? 2 : 3) || (!open && h != h0))
      return false;
    jb = k;
    if (on_path) {
      jb = 0;
      while (jb < k && w[jb] != kept[1])
        ++jb;
      if (jb == 0 || jb == k || jb < 1 || k - jb < 1)
        return false;
    }
    for (int i = 0; i < nw; ++i)
      for (int j = i + 1; j < nw; ++j)
        if (w[i] == w[j])
          return false;
    for (int i = 0; i < k; ++i) {
      auto c = mm_.corners(s, f[i]);
      std::array<int, 3> id = {-1, -1, -1};
      for (int q = 0; q < 3; ++q) {
        if (c[q] == v)
          id[0] = q;
        if (c[q] == w[i])
          id[1] = q;
        if (c[q] == w[next_w(i)])
          id[2] = q;
      }
      if (id[0] < 0 || id[1] < 0 || id[2] < 0)
        return false;
      cidx.push_back(id);
    }
    for (int i = 0; i < k; ++i)
      for (int t : mm_.triangles_in_host(s, f[i]))
        old_tris.push_back(t);
    if (on_path && (jb == 1 || k - jb == 1) && !split_one_face_side(jb == 1 ? 0 : k - 1))
      return false;
    // nodes
    for (int t : old_tris)
      for (int m : mm_.triangle(t).v) {
        if (local.count(m))
          continue;
        Node nd;
        nd.meta = m;
        const auto& loc = mm_.vertex(m).loc[s];
        int fi = star_index(loc.first);
        Bary b;
        if (fi >= 0)
          b = loc.second;
        else {
          for (int i = 0; i < k && fi < 0; ++i)
            if (mm_.to_face(s, loc, f[i], b))
              fi = i;
          if (fi < 0)
            return false;
        }
        nd.fi = fi;
        nd.ab = {b[cidx[fi][0]], b[cidx[fi][1]], b[cidx[fi][2]]};
        const double sum = nd.ab[0] + nd.ab[1] + nd.ab[2];
        for (double& x : nd.ab)
          x /= sum;
        if (virt >= 0 && split[fi] != 0) {
          to_virtual_face(m, nd);
          fi = nd.fi;
        }
        nd.boundary = nd.ab[0] == 0;
        nd.tri[0] = nd.tri[1] = -1;
        if (nd.boundary) {
          if (nd.ab[2] == 0) {
            nd.tri[0] = open && fi == 0 ? -1 : (fi + k - 1) % k;
            nd.tri[1] = fi;
          } else if (nd.ab[1] == 0) {
            nd.tri[0] = fi;
            nd.tri[1] = open && fi == k - 1 ? -1 : (fi + 1) % k;
          } else
            nd.tri[0] = fi;
        }
        // on the boundary of A (on a kept path of A): on the spoke (v, w_0) or (v, w_jb) (or v~)
        if (line && !nd.boundary) {
          const int sp = nd.ab[2] == 0 ? fi : nd.ab[1] == 0 ? (open ? fi + 1 : next_w(fi)) : -1;
          nd.on_line = (nd.ab[1] == 0 && nd.ab[2] == 0) || sp == 0 || sp == jb;
        }
        nd.b_vertex = mm_.vertex(m).mesh_vertex[o];
        nd.structural = nd.boundary || nd.b_vertex >= 0;
        nd.is_free = !nd.boundary && !nd.on_line && nd.b_vertex >= 0;
        nd.c = Pt{0, 0};
        local[m] = int(nodes.size());
        if (mm_.vertex(m).mesh_vertex[s] == int(v))
          vnode = int(nodes.size());
        nodes.push_back(nd);
      }
    if (vnode < 0)
      return false;
    for (int i = 0; i < nw; ++i) {
      auto it = local.find(i == virt ? virt_meta : mm_.meta_vertex_of(s, w[i]));
      if (it == local.end())
        return false;
      wnode.push_back(it->second);
    }
    if (!unfold())
      return false;
    if (!make_pieces())
      return false;
    if (mm_.has_kept_paths() && pin_flat_pieces()) {
      pieces.clear();
      if (!make_pieces())
        return false;
    }
    // mean-value weights of the free vertices of B (on B's geometry)
    std::unordered_map<long, int> succ_index;
    for (std::size_t pi = 0; pi < pieces.size(); ++pi) {
      const auto& P = pieces[pi];
      for (std::size_t j = 0; j < P.poly.size(); ++j)
        if (nodes[P.poly[j]].is_free)
          succ_index[long(std::size_t(P.g)) * 100000L + P.poly[j]] =
              P.poly[(j + 1) % P.poly.size()];
    }
    for (std::size_t u = 0; u < nodes.size(); ++u) {
      if (!nodes[u].is_free)
        continue;
      free_nodes.push_back(int(u));
      std::vector<std::pair<int, double>> nb;
      if (nodes[u].pinned) { // (not relaxed: it stays where its A-location puts it)
        mv.push_back(nb);
        continue;
      }
      vertex_descriptor bu(nodes[u].b_vertex);
      const Point_3& pu = mm_.point(o, bu);
      for (halfedge_descriptor hin : halfedges_around_target(halfedge(bu, B), B)) {
        halfedge_descriptor hout = opposite(hin, B);
        face_descriptor gl = face(hout, B), gr = face(hin, B);
        auto it = succ_index.find(long(std::size_t(gl)) * 100000L + long(u));
        if (it == succ_index.end() || gl == boost::graph_traits<Mesh>::null_face() ||
            gr == boost::graph_traits<Mesh>::null_face())
          return false;
        const Point_3& px = mm_.point(o, target(hout, B));
        const Point_3& py = mm_.point(o, target(next(hout, B), B));  // third of gl
        const Point_3& pz = mm_.point(o, source(prev(hin, B), B));   // third of gr
        const double al = MM::angle(pu, px, py), ar = MM::angle(pu, px, pz);
        const Point_3 pn = mm_.position(o, nodes[it->second].meta);
        const double d = std::sqrt(CGAL::to_double(CGAL::squared_distance(pu, pn)));
        if (!(d > 0))
          return false;
        nb.push_back({it->second, (std::tan(al / 2) + std::tan(ar / 2)) / d});
      }
      mv.push_back(nb);
    }
    return true;
  }

  // A one-face side of a kept path: the face F = f[fs] = (v, w_fs, w_fs+1) whose link edge
  // joins the two path neighbours of v. Laid out as one face it would be flat in the chart
  // (angle pi at v^), so that v could never move. It is laid out instead as two virtual star
  // triangles (v, w_fs, U) and (v, U, w_fs+1), U = the meta vertex on the link edge of F nearest
  // its middle (a fixed boundary node at parameter vt from w_fs): the chart -> A map is affine on
  // each of them (both host F) and the new meta-mesh is cut along the segment (v, U) of F like
  // along a spoke. False if the link edge holds no meta vertex (v then cannot move: as before).
  bool split_one_face_side(int fs) {
    int best = -1;
    double bt = 0;
    for (int t : mm_.triangles_in_host(s, f[fs]))
      for (int m : mm_.triangle(t).v) {
        Bary b;
        if (!mm_.to_face(s, mm_.vertex(m).loc[s], f[fs], b))
          continue;
        const double bv = b[cidx[fs][0]], b0 = b[cidx[fs][1]], b1 = b[cidx[fs][2]];
        if (bv != 0 || !(b0 > 0) || !(b1 > 0))
          continue;
        const double tt = b1 / (b0 + b1);
        if (tt > 1e-3 && tt < 1 - 1e-3 && (best < 0 || std::abs(tt - 0.5) < std::abs(bt - 0.5))) {
          best = m;
          bt = tt;
        }
      }
    if (best < 0)
      return false;
    virt = fs + 1;
    virt_meta = best;
    vt = bt;
    split.assign(k + 1, 0);
    split[fs] = 1;
    split[fs + 1] = 2;
    f.insert(f.begin() + fs + 1, f[fs]);
    cidx.insert(cidx.begin() + fs + 1, cidx[fs]);
    w.insert(w.begin() + fs + 1, w[fs]); // (placeholder: link vertex virt is U, not a vertex of A)
    if (fs < jb)
      ++jb;
    ++k;
    ++nw;
    return true;
  }

  /// split face of star triangle i: 0 none, 1 (v, w_fs, U), 2 (v, U, w_fs+1)
  int split_of(int i) const { return virt >= 0 ? split[i] : 0; }

  /// the coefficients of (v, w_fs, w_fs+1) in F of the point (cv, c0, c1) of split star face i
  void from_virtual(int i, double& c0, double& c1) const {
    if (split_of(i) == 1) {
      c0 = c0 + c1 * (1 - vt);
      c1 = c1 * vt;
    } else if (split_of(i) == 2) {
      const double a0 = c0;
      c0 = a0 * (1 - vt);
      c1 = a0 * vt + c1;
    }
  }

  /// point of A at link vertex i (U for the virtual one)
  Point_3 link_point(int i) const {
    return i == virt ? mm_.position(s, virt_meta) : mm_.point(s, w[i]);
  }

  // node of F (coefficients nd.ab of (v, w_fs, w_fs+1)): its virtual star triangle and
  // coefficients there (U exactly the corner; zero coefficients stay zero)
  void to_virtual_face(int m, Node& nd) const {
    const int fa = virt - 1;
    const double bv = nd.ab[0], b0 = nd.ab[1], b1 = nd.ab[2];
    if (m == virt_meta) {
      nd.fi = fa;
      nd.ab = {0., 0., 1.};
      return;
    }
    if (b0 * vt >= b1 * (1 - vt)) {
      nd.fi = fa;
      nd.ab = {bv, b1 == 0 ? b0 : std::max(0., b0 - b1 * (1 - vt) / vt), b1 / vt};
    } else {
      nd.fi = virt;
      nd.ab = {bv, b0 / (1 - vt), b0 == 0 ? b1 : std::max(0., b1 - b0 * vt / (1 - vt))};
    }
    const double sum = nd.ab[0] + nd.ab[1] + nd.ab[2];
    for (double& x : nd.ab)
      x /= sum;
  }

  // radii and angles of the 1-ring unfolding
  bool unfold() {
    // spokes 0 .. nw-1, link edges 0 .. k-1 (edge i from w_i to w_i+1)
    std::vector<std::vector<std::pair<double, int>>> spoke(nw), bedge(k + 1);
    for (std::size_t n = 0; n < nodes.size(); ++n) {
      const Node& nd = nodes[n];
      const int fi = nd.fi, fn = next_w(fi), fp = open && fi == 0 ? k : (fi + k - 1) % k;
      const Bary& a = nd.ab;
      if (a[1] == 0 && a[2] == 0) {
        for (int j = 0; j < nw; ++j)
          spoke[j].push_back({0., int(n)});
      } else if (a[0] == 0) {
        if (a[2] == 0) {
          spoke[fi].push_back({1., int(n)});
          bedge[fi].push_back({0., int(n)});
          bedge[fp].push_back({1., int(n)}); // (bedge[k]: unused)
        } else if (a[1] == 0) {
          spoke[fn].push_back({1., int(n)});
          bedge[fi].push_back({1., int(n)});
          bedge[open && fn == k ? k : fn].push_back({0., int(n)});
        } else
          bedge[fi].push_back({a[2] / (a[1] + a[2]), int(n)});
      } else if (a[2] == 0)
        spoke[fi].push_back({a[1] / (a[0] + a[1]), int(n)});
      else if (a[1] == 0)
        spoke[fn].push_back({a[2] / (a[0] + a[2]), int(n)});
    }
    auto length = [&](std::vector<std::pair<double, int>>& l) {
      std::sort(l.begin(), l.end());
      double len = 0;
      for (std::size_t j = 1; j < l.size(); ++j)
        len += std::sqrt(CGAL::to_double(CGAL::squared_distance(
            mm_.position(o, nodes[l[j - 1].second].meta), mm_.position(o, nodes[l[j].second].meta))));
      return len;
    };
    r.assign(nw, 0.);
    std::vector<double> l(k);
    for (int i = 0; i < nw; ++i) {
      r[i] = length(spoke[i]);
      if (!(r[i] > 0))
        return false;
    }
    for (int i = 0; i < k; ++i) {
      l[i] = length(bedge[i]);
      if (!(l[i] > 0))
        return false;
    }
    theta.assign(k, 0.);
    double sum = 0;
    const Point_3 pv = mm_.position(o, nodes[vnode].meta);
    for (int i = 0; i < k; ++i) {
      double a = r[i], b = r[next_w(i)], c = l[i];
      if (!(a + b > c && a + c > b && b + c > a)) {
        const Point_3 p0 = mm_.position(o, nodes[wnode[i]].meta),
                      p1 = mm_.position(o, nodes[wnode[next_w(i)]].meta);
        a = std::sqrt(CGAL::to_double(CGAL::squared_distance(pv, p0)));
        b = std::sqrt(CGAL::to_double(CGAL::squared_distance(pv, p1)));
        c = std::sqrt(CGAL::to_double(CGAL::squared_distance(p0, p1)));
      }
      const double cs = (a * a + b * b - c * c) / (2 * a * b);
      theta[i] = std::acos(std::max(-1., std::min(1., cs)));
      if (!(theta[i] > 1e-12))
        theta[i] = 1e-12;
      sum += theta[i];
    }
    if (on_path) { // each side of the path: a half-disk
      double s0 = 0;
      for (int i = 0; i < jb; ++i)
        s0 += theta[i];
      for (int i = 0; i < k; ++i)
        theta[i] *= CGAL_PI / (i < jb ? s0 : sum - s0);
      return true;
    }
    for (double& t : theta)
      t *= (open ? CGAL_PI : 2 * CGAL_PI) / sum;
    return true;
  }

  bool make_pieces() {
    const long N = long(nodes.size()) + 1;
    std::unordered_set<long> all;
    std::unordered_map<std::size_t, std::vector<int>> groups;
    std::vector<face_descriptor> order;
    for (int t : old_tris) {
      const auto& T = mm_.triangle(t);
      for (int j = 0; j < 3; ++j)
        all.insert(long(local[T.v[j]]) * N + local[T.v[(j + 1) % 3]]);
      auto& g = groups[std::size_t(T.host[o])];
      if (g.empty())
        order.push_back(T.host[o]);
      g.push_back(t);
    }
    for (face_descriptor g : order) {
      const auto& tl = groups[std::size_t(g)];
      std::unordered_set<long> es;
      for (int t : tl) {
        const auto& T = mm_.triangle(t);
        for (int j = 0; j < 3; ++j)
          es.insert(long(local[T.v[j]]) * N + local[T.v[(j + 1) % 3]]);
      }
      std::unordered_map<int, std::pair<int, char>> nxt;
      for (int t : tl) {
        const auto& T = mm_.triangle(t);
        for (int j = 0; j < 3; ++j) {
          const int a = local[T.v[j]], b = local[T.v[(j + 1) % 3]];
          if (es.count(long(b) * N + a))
            continue;
          const char bnd = all.count(long(b) * N + a) ? 0 : 1;
          if (!nxt.insert({a, {b, bnd}}).second)
            return false; // pinched piece
        }
      }
      std::unordered_set<int> seen;
      for (const auto& e : nxt) {
        if (seen.count(e.first))
          continue;
        // raw cycle
        std::vector<int> cyc;
        std::vector<char> fl;
        int x = e.first;
        do {
          seen.insert(x);
          cyc.push_back(x);
          auto it = nxt.find(x);
          if (it == nxt.end())
            return false;
          fl.push_back(it->second.second);
          x = it->second.first;
        } while (x != e.first && cyc.size() <= nxt.size());
        if (x != e.first)
          return false;
        // reduce to structural vertices
        Piece P;
        P.g = g;
        const std::size_t n = cyc.size();
        std::size_t start = n;
        for (std::size_t j = 0; j < n; ++j)
          if (nodes[cyc[j]].structural) {
            start = j;
            break;
          }
        if (start == n)
          return false;
        for (std::size_t q = 0; q < n; ++q) {
          const std::size_t j = (start + q) % n;
          if (!nodes[cyc[j]].structural)
            continue;
          const std::size_t jn = (j + 1) % n;
          P.poly.push_back(cyc[j]);
          // a run through non-structural nodes is on the boundary only along the boundary
          // line (through v~ inside an edge of B); elsewhere it crossed the interior
          char bnd = fl[j];
          for (std::size_t q2 = jn; !nodes[cyc[q2]].structural; q2 = (q2 + 1) % n)
            bnd = bnd && fl[q2] && nodes[cyc[q2]].on_line;
          P.on_bnd.push_back(bnd);
        }
        if (P.poly.size() < 3)
          return false;
        P.cycle = cyc;
        pieces.push_back(P);
      }
    }
    return true;
  }

  // A piece of B whose structural vertices all lie on one line of the chart: on one link edge
  // (the same boundary edge), or on the line of a kept path of A (the x-axis). This is the
  // image of a face of B with its three corners on a kept path of B (a "tooth": two of its edges
  // on the path), mapped along the path of A: its area on A lies between that line and its third
  // edge, which bends at the kinks and crossings inside N(v). Reduced to its structural vertices
  // it is flat, no ear is valid and the chart is refused, so that no vertex of A whose
  // neighbourhood holds the whole tooth could ever move (the tooth stays the sliver the vertex
  // split made it). The points of B's edges on its boundary cycle (inside N(v), off the line)
  // are then kept as vertices of the pieces, pinned where they lie in the chart (not relaxed):
  // in the rebuild they are moved to their new A-location like free vertices of B (their
  // location on B, on the edge, is unchanged). True if a node was pinned (the pieces must then
  // be rebuilt).
  bool pin_flat_pieces() {
    auto on_axis = [&](int n) {
      return line && (nodes[n].on_line || n == wnode[0] || n == wnode[jb < nw ? jb : nw - 1]);
    };
    bool any = false;
    for (const Piece& P : pieces) {
      unsigned long long common = ~0ULL;
      bool axis = line;
      for (int n : P.poly) {
        common &= boundary_edges(n);
        axis = axis && on_axis(n);
      }
      if (common == 0 && !axis)
        continue;
      for (int n : P.cycle) {
        Node& nd = nodes[n];
        if (nd.structural || nd.boundary || nd.on_line || nd.b_vertex >= 0 || n == vnode)
          continue;
        nd.structural = nd.is_free = nd.pinned = true;
        ++pinned;
        any = true;
      }
    }
    return any;
  }

  void set_chart(bool make_convex) {
    convex = make_convex;
    std::vector<double> th = theta;
    double R = 0;
    for (double x : r)
      R += x / nw;
    if (convex) {
      double mx = 0;
      for (double t : th)
        mx = std::max(mx, t);
      if (mx > 0.9 * CGAL_PI)
        for (int i = 0; i < k; ++i)
          th[i] = on_path ? CGAL_PI / (i < jb ? jb : k - jb) : (open ? CGAL_PI : 2 * CGAL_PI) / k;
    }
    W.assign(nw, Pt{0, 0});
    double phi = 0;
    for (int i = 0; i < nw; ++i) {
      const double rad = convex ? R : r[i];
      W[i] = Pt{rad * std::cos(phi), rad * std::sin(phi)};
      if (line && i == 0)
        W[i] = Pt{rad, 0.}; // the boundary (kept path) of A on the x-axis, exactly
      if (line && i == jb)
        W[i] = Pt{-rad, 0.};
      if (i < k)
        phi += th[i];
    }
    for (Node& nd : nodes) {
      const Pt &a = W[nd.fi], &b = W[next_w(nd.fi)];
      nd.c = Pt{nd.ab[1] * a.x + nd.ab[2] * b.x, nd.ab[1] * a.y + nd.ab[2] * b.y};
      if (nd.on_line)
        nd.c.y = 0; // (exact already: W_0, W_k and v^ are on the axis)
    }
    for (int i = 0; i < nw; ++i)
      nodes[wnode[i]].c = W[i];
  }

  // the boundary edges (of the chart polygon) a node lies on, as a bit set (k < 64) or ~0 for
  // a vertex not on the boundary
  unsigned long long boundary_edges(int n) const {
    const Node& nd = nodes[n];
    if (!nd.boundary || k >= 64)
      return 0;
    const int fi = nd.fi;
    if (nd.ab[2] == 0)
      return (1ULL << fi) | (open && fi == 0 ? 0ULL : 1ULL << ((fi + k - 1) % k));
    if (nd.ab[1] == 0)
      return (1ULL << fi) | (open && fi == k - 1 ? 0ULL : 1ULL << ((fi + 1) % k));
    return 1ULL << fi;
  }
  /// orientation of three nodes in the chart: exact on the chart coordinates, except that
  /// three points of one boundary edge (whose chart positions are rounded) are collinear
  CGAL::Orientation orient_nodes(int a, int b, int c) const {
    if ((boundary_edges(a) & boundary_edges(b) & boundary_edges(c)) != 0)
      return CGAL::ZERO;
    return orient2(nodes[a].c, nodes[b].c, nodes[c].c);
  }

  /// squared size of the chart
  double scale2() const {
    double m = 0;
    for (const Pt& x : W)
      m = std::max(m, x.x * x.x + x.y * x.y);
    return m;
  }

  /// is the unfolded star valid (every star triangle strictly positive, exact)?
  bool star_is_valid() const {
    const Pt O{0, 0};
    for (int i = 0; i < k; ++i)
      if (orient2(O, W[i], W[next_w(i)]) != CGAL::POSITIVE)
        return false;
    return true;
  }

  /// the free vertices of B at their current chart positions (from their A-locations)
  bool place_free_at_current() {
    for (int u : free_nodes) {
      Node& nd = nodes[u];
      const Pt &a = W[nd.fi], &b = W[next_w(nd.fi)];
      nd.c = Pt{nd.ab[1] * a.x + nd.ab[2] * b.x, nd.ab[1] * a.y + nd.ab[2] * b.y};
    }
    return true;
  }

  bool relax() {
    const int n = int(free_nodes.size());
    if (n == 0)
      return true;
    std::unordered_map<int, int> col;
    for (int j = 0; j < n; ++j)
      col[free_nodes[j]] = j;
    Eigen::MatrixXd M = Eigen::MatrixXd::Zero(n, n);
    Eigen::MatrixXd rhs = Eigen::MatrixXd::Zero(n, 2);
    for (int j = 0; j < n; ++j) {
      if (nodes[free_nodes[j]].pinned) {
        M(j, j) = 1;
        rhs(j, 0) = nodes[free_nodes[j]].c.x;
        rhs(j, 1) = nodes[free_nodes[j]].c.y;
      }
      for (const auto& e : mv[j]) {
        M(j, j) += e.second;
        auto it = col.find(e.first);
        if (it != col.end())
          M(j, it->second) -= e.second;
        else {
          rhs(j, 0) += e.second * nodes[e.first].c.x;
          rhs(j, 1) += e.second * nodes[e.first].c.y;
        }
      }
    }
    Eigen::MatrixXd X = M.partialPivLu().solve(rhs);
    for (int j = 0; j < n; ++j) {
      if (nodes[free_nodes[j]].pinned)
        continue;
      if (!std::isfinite(X(j, 0)) || !std::isfinite(X(j, 1)))
        return false;
      nodes[free_nodes[j]].c = Pt{X(j, 0), X(j, 1)};
    }
    return true;
  }

  /// ear clipping of every piece with ears valid in the chart and on B
  bool triangulate_pieces() {
    taus.clear();
    for (std::size_t pi = 0; pi < pieces.size(); ++pi) {
      const Piece& P = pieces[pi];
      std::vector<int> idx(P.poly.size());
      std::vector<Bary> bb(P.poly.size());
      for (std::size_t j = 0; j < P.poly.size(); ++j) {
        idx[j] = int(j);
        if (!mm_.to_face(o, mm_.vertex(nodes[P.poly[j]].meta).loc[o], P.g, bb[j]))
          return false;
        const double sum = bb[j][0] + bb[j][1] + bb[j][2];
        for (double& x : bb[j])
          x /= sum;
      }
      // flags of the current polygon edges: original edge (j, j+1) or a diagonal (0)
      std::vector<char> fl(P.on_bnd.begin(), P.on_bnd.end());
      auto inside_closed = [&](int a, int b, int c, int x) {
        const int na = P.poly[a], nb = P.poly[b], nc = P.poly[c], nx = P.poly[x];
        const bool in2 = orient_nodes(na, nb, nx) != CGAL::NEGATIVE &&
                         orient_nodes(nb, nc, nx) != CGAL::NEGATIVE &&
                         orient_nodes(nc, na, nx) != CGAL::NEGATIVE;
        const bool inB = !MM::positive(bb[b], bb[a], bb[x]) && !MM::positive(bb[c], bb[b], bb[x]) &&
                         !MM::positive(bb[a], bb[c], bb[x]);
        return in2 || inB;
      };
      // a valid ear: strictly positive in the chart and on B (exact), and not a sliver in the
      // chart (nearly coincident points would make the chart -> B Jacobian meaningless)
      auto valid = [&](int a, int b, int c) {
        if (orient_nodes(P.poly[a], P.poly[b], P.poly[c]) != CGAL::POSITIVE ||
            !MM::positive(bb[a], bb[b], bb[c]))
          return false;
        const Pt &pa = nodes[P.poly[a]].c, &pb = nodes[P.poly[b]].c, &pc = nodes[P.poly[c]].c;
        auto l2 = [](const Pt& x, const Pt& y) {
          return (x.x - y.x) * (x.x - y.x) + (x.y - y.y) * (x.y - y.y);
        };
        const double m = std::max(l2(pa, pb), std::max(l2(pb, pc), l2(pc, pa)));
        return cross2(pa, pb, pc) > 1e-12 * m && std::min(l2(pa, pb), std::min(l2(pb, pc), l2(pc, pa))) > 1e-24 * scale2();
      };
      while (idx.size() > 3) {
        const std::size_t n = idx.size();
        std::size_t best = n;
        double best_q = -1;
        for (std::size_t j = 0; j < n; ++j) {
          const int a = idx[(j + n - 1) % n], b = idx[j], c = idx[(j + 1) % n];
          if (!valid(a, b, c))
            continue;
          bool empty = true;
          for (std::size_t q = 0; q < n && empty; ++q) {
            const int x = idx[q];
            if (x == a || x == b || x == c)
              continue;
            if (inside_closed(a, b, c, x))
              empty = false;
          }
          if (!empty)
            continue;
          // quality: smallest chart angle sine proxy
          const Pt &pa = nodes[P.poly[a]].c, &pb = nodes[P.poly[b]].c, &pc = nodes[P.poly[c]].c;
          const double ar = cross2(pa, pb, pc);
          auto l2 = [](const Pt& x, const Pt& y) {
            return (x.x - y.x) * (x.x - y.x) + (x.y - y.y) * (x.y - y.y);
          };
          const double q = ar / (l2(pa, pb) + l2(pb, pc) + l2(pc, pa));
          if (q > best_q) {
            best_q = q;
            best = j;
          }
        }
        if (best == n)
          return false;
        const int a = idx[(best + n - 1) % n], b = idx[best], c = idx[(best + 1) % n];
        const char fab = fl[(best + n - 1) % n], fbc = fl[best];
        Tau T;
        T.n = {P.poly[a], P.poly[b], P.poly[c]};
        T.piece = int(pi);
        T.on_bnd = {fab, fbc, 0};
        T.bb = {bb[a], bb[b], bb[c]};
        taus.push_back(T);
        // remove b: edge (a, c) becomes a diagonal
        fl[(best + n - 1) % n] = 0;
        fl.erase(fl.begin() + best);
        idx.erase(idx.begin() + best);
      }
      const int a = idx[0], b = idx[1], c = idx[2];
      if (!valid(a, b, c))
        return false;
      Tau T;
      T.n = {P.poly[a], P.poly[b], P.poly[c]};
      T.piece = int(pi);
      T.on_bnd = {fl[0], fl[1], fl[2]};
      T.bb = {bb[a], bb[b], bb[c]};
      taus.push_back(T);
    }
    return true;
  }
};

} // namespace internal
} // namespace Surface_mesh_cross_parameterization
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_CROSS_PARAMETERIZATION_INTERNAL_LOCAL_CHART_H
