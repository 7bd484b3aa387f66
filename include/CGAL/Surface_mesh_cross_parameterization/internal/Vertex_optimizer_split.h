// Copyright (c) 2026 The Advancing_front_meshing project.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s): The Advancing_front_meshing team

#ifndef CGAL_SURFACE_MESH_CROSS_PARAMETERIZATION_INTERNAL_VERTEX_OPTIMIZER_SPLIT_H
#define CGAL_SURFACE_MESH_CROSS_PARAMETERIZATION_INTERNAL_VERTEX_OPTIMIZER_SPLIT_H

// The update of the meta-mesh after a vertex split of one mesh (the refinement step of the
// coarse-to-fine optimization, Section 3.4): see Vertex_optimizer::split_vertex(). Included by
// Vertex_optimizer.h.

#include <CGAL/Surface_mesh_cross_parameterization/internal/Vertex_optimizer.h>

namespace CGAL {
namespace Surface_mesh_cross_parameterization {
namespace internal {

// barycentric coordinates of the point of triangle (a, b, c) closest to p
template <class Point_3>
std::array<double, 3> closest_barycentric(const Point_3& a, const Point_3& b, const Point_3& c,
                                          const Point_3& p) {
  auto sub = [](const Point_3& x, const Point_3& y) {
    return std::array<double, 3>{x.x() - y.x(), x.y() - y.y(), x.z() - y.z()};
  };
  auto dot = [](const std::array<double, 3>& x, const std::array<double, 3>& y) {
    return x[0] * y[0] + x[1] * y[1] + x[2] * y[2];
  };
  const auto ab = sub(b, a), ac = sub(c, a), ap = sub(p, a);
  const double d00 = dot(ab, ab), d01 = dot(ab, ac), d11 = dot(ac, ac), d20 = dot(ap, ab),
               d21 = dot(ap, ac), den = d00 * d11 - d01 * d01;
  if (den > 0) {
    const double v = (d11 * d20 - d01 * d21) / den, w = (d00 * d21 - d01 * d20) / den;
    if (v >= 0 && w >= 0 && v + w <= 1)
      return {1 - v - w, v, w};
  }
  // on the boundary: the best of the three edges
  std::array<double, 3> best = {1, 0, 0};
  double bd = std::numeric_limits<double>::infinity();
  const Point_3* P[3] = {&a, &b, &c};
  for (int e = 0; e < 3; ++e) {
    const Point_3 &x = *P[e], &y = *P[(e + 1) % 3];
    const auto xy = sub(y, x), xp = sub(p, x);
    const double L = dot(xy, xy);
    const double t = L > 0 ? std::max(0., std::min(1., dot(xp, xy) / L)) : 0.;
    const std::array<double, 3> q = {x.x() + t * xy[0] - p.x(), x.y() + t * xy[1] - p.y(),
                                     x.z() + t * xy[2] - p.z()};
    const double d = dot(q, q);
    if (d < bd) {
      bd = d;
      best = {0, 0, 0};
      best[e] = 1 - t;
      best[(e + 1) % 3] = t;
    }
  }
  return best;
}

template <class Mesh>
bool Vertex_optimizer<Mesh>::split_vertex(int s, vertex_descriptor t, vertex_descriptor v,
                                        int attempt, bool keep_t, bool geometric) {
  const int o = 1 - s;
  auto split_fail = [&](int r) {
    if (!split_dry_run_) // a dry run (a trial placement) is not a failed split
      ++stats_.split_fail[std::min(r, 39)];
    return false;
  };
  const Mesh& A = mm_.mesh(s);
  mm_.grow(s);
  // the new star of the edge (t, v), and the old star of t among its faces (cache)
  std::vector<face_descriptor> new_faces, old_faces;
  for (vertex_descriptor x : {t, v})
    for (face_descriptor f : faces_around_target(halfedge(x, A), A))
      if (f != boost::graph_traits<Mesh>::null_face() &&
          std::find(new_faces.begin(), new_faces.end(), f) == new_faces.end())
        new_faces.push_back(f);
  std::unordered_map<vertex_descriptor, std::pair<vertex_descriptor, face_descriptor>> link;
  for (face_descriptor f : new_faces) {
    const auto& c = mm_.cached_corners(s, f);
    for (int j = 0; j < 3; ++j)
      if (c[j] == t) {
        old_faces.push_back(f);
        link[c[(j + 1) % 3]] = {c[(j + 2) % 3], f};
      }
  }
  const int k = int(old_faces.size());
  // t on a boundary of A (before the split): its old star is an open fan w_0 .. w_k, laid out
  // as a half-disk whose boundary edges (t, w_0) and (t, w_k) lie on the x-axis (Section 3.4.2:
  // the boundary is a path constraint mapped to a straight line)
  vertex_descriptor x_start = link.begin()->first;
  {
    std::unordered_set<vertex_descriptor> targets;
    for (const auto& e : link)
      targets.insert(e.second.first);
    for (const auto& e : link)
      if (!targets.count(e.first))
        x_start = e.first;
  }
  const bool open = !link.empty() && link.count(x_start) &&
                    [&] {
                      for (const auto& e : link)
                        if (e.second.first == x_start)
                          return false;
                      return true;
                    }();
#ifdef CGAL_SMCP_DEBUG_SPLIT
  if (attempt == 0 && geometric)
    std::cerr << "split s=" << s << " open=" << open << " v_border=" << is_border(v, A).has_value()
              << " k=" << k << " new_faces=" << new_faces.size() << " keep_t=" << keep_t << std::endl;
#endif
  if (k < (open ? 2 : 3))
    return split_fail(1);
  const bool v_on_border = static_cast<bool>(is_border(v, A));
  if (v_on_border && !open)
    return split_fail(26);
  // kept path constraints of A, handled as the boundaries (Section 3.4.2): t on one keeps its
  // image (the nodes on its kept edges stay on them); v split off along one (path t, v, wb)
  // goes on the old edge (t, wb), where the path of B lies, and it and the old nodes on that
  // edge are located by their parameter along it (exact zero coordinates, not orientations)
  const bool t_on_path = mm_.has_kept_paths() && !mm_.kept_neighbours(s, t).empty();
  bool v_on_path = false;
  vertex_descriptor wb_path = Mesh::null_vertex();
  if (mm_.has_kept_paths()) {
    const std::vector<vertex_descriptor> kv = mm_.kept_neighbours(s, v);
    if (!kv.empty()) {
      if (v_on_border || kv.size() != 2 || (kv[0] != t && kv[1] != t) || !t_on_path)
        return split_fail(35);
      v_on_path = true;
      wb_path = kv[0] == t ? kv[1] : kv[0];
    }
  }
  if (open || t_on_path)
    keep_t = true; // t stays on its boundary (its kept path)
#ifdef CGAL_SMCP_DEBUG_SPLIT
  if (attempt == 0 && geometric)
    std::cerr << "  path: t " << int(t) << " on " << t_on_path << " v " << int(v) << " on " << v_on_path
              << " wb " << int(wb_path) << " fixed " << split_t_fixed_ << std::endl;
#endif
  const int nw = open ? k + 1 : k; // link vertices
  std::vector<vertex_descriptor> w;
  std::vector<face_descriptor> of;
  {
    vertex_descriptor x = x_start;
    for (int i = 0; i < k; ++i) {
      auto it = link.find(x);
      if (it == link.end())
        return split_fail(2);
      w.push_back(x);
      of.push_back(it->second.second);
      x = it->second.first;
    }
    if (open)
      w.push_back(x);
    else if (x != w[0])
      return split_fail(3);
  }
  if (v_on_path && std::find(w.begin(), w.end(), wb_path) == w.end())
    return split_fail(36);
  double lam_path = 0; // v_on_path: chart[v] = lam_path chart[wb_path]
  // convex chart: old angles at t, proportional, on the unit circle (half-circle)
  const double turn = open ? CGAL_PI : 2 * CGAL_PI;
  std::vector<double> th(k);
  double sum = 0, mx = 0;
  for (int i = 0; i < k; ++i) {
    th[i] = MM::angle(mm_.point(s, t), mm_.point(s, w[i]), mm_.point(s, w[(i + 1) % nw]));
    sum += th[i];
  }
  for (double& x : th) {
    x *= turn / sum;
    mx = std::max(mx, x);
  }
  if (mx > 0.9 * CGAL_PI) {
    if (geometric)
      return split_fail(30);
    for (double& x : th)
      x = turn / k;
  }
  if (v_on_path) {
    // v goes on the ray from t to wb: each new face of t spans the old faces between two of its
    // new neighbours (v in the direction of wb), which must be less than a half-turn; when the
    // proportional angles do not give that (by a margin), each new face of t gets the same angle
    std::vector<int> div; // the old link vertices that divide the new faces of t
    for (int i = 0; i < nw; ++i)
      if (w[i] == wb_path || halfedge(t, w[i], A).second)
        div.push_back(i);
    const int m = open ? int(div.size()) - 1 : int(div.size());
    if (m < (open ? 1 : 3) || (open && (div.front() != 0 || div.back() != k)))
      return split_fail(35);
    double widest = 0;
    for (int a = 0; a < m; ++a) {
      const int i0 = div[a], i1 = open || a + 1 < m ? div[a + 1] : div[0] + k;
      double span = 0;
      for (int i = i0; i < i1; ++i)
        span += th[i % k];
      widest = std::max(widest, span);
    }
    if (widest > 0.9 * CGAL_PI)
      for (int a = 0; a < m; ++a) {
        const int i0 = div[a], i1 = open || a + 1 < m ? div[a + 1] : div[0] + k;
        for (int i = i0; i < i1; ++i)
          th[i % k] = turn / m / (i1 - i0);
      }
  }
  // geometric chart: the 1-ring unfolding (radii |t w_i|); otherwise the convex circle chart
  std::unordered_map<vertex_descriptor, Pt> chart;
  chart[t] = Pt{0, 0};
  double phi = 0;
  for (int i = 0; i < nw; ++i) {
    const double rad =
        geometric ? std::sqrt(CGAL::to_double(CGAL::squared_distance(mm_.point(s, t), mm_.point(s, w[i]))))
                  : 1.;
    chart[w[i]] = Pt{rad * std::cos(phi), rad * std::sin(phi)};
    if (open && i == 0)
      chart[w[i]] = Pt{rad, 0.};
    if (open && i == k)
      chart[w[i]] = Pt{-rad, 0.}; // exactly on the line
    if (i < k)
      phi += th[i];
  }
  // the old content
  std::vector<int> old_tris;
  for (face_descriptor f : old_faces)
    for (int tr : mm_.triangles_in_host(s, f))
      old_tris.push_back(tr);
  struct Node {
    int meta;
    Pt c;
    bool boundary;
    vertex_descriptor sup[2]; // support on the link (boundary nodes)
    double coef[2];
    int nsup = 0;
    double tcoef = 0;
    bool on_spoke = false; // on an old edge (t, sup[0]) that is also an edge of the new star
  };
  std::vector<Node> nodes;
  std::unordered_map<int, int> local;
  for (int tr : old_tris)
    for (int m : mm_.triangle(tr).v) {
      if (local.count(m))
        continue;
      const Location& l = mm_.vertex(m).loc[s];
      const auto& c = mm_.cached_corners(s, l.first);
      Node nd;
      nd.meta = m;
      double x = 0, y = 0, wsum = 0;
      bool on_t = false;
      for (int j = 0; j < 3; ++j) {
        if (l.second[j] == 0)
          continue;
        auto it = chart.find(c[j]);
        if (it == chart.end())
          return split_fail(4);
        x += l.second[j] * it->second.x;
        y += l.second[j] * it->second.y;
        wsum += l.second[j];
        if (c[j] == t) {
          on_t = true;
          nd.tcoef = l.second[j];
        } else if (nd.nsup < 2) {
          nd.sup[nd.nsup] = c[j];
          nd.coef[nd.nsup++] = l.second[j];
        }
      }
      nd.c = Pt{x / wsum, y / wsum};
      nd.boundary = !on_t;
      local[m] = int(nodes.size());
      nodes.push_back(nd);
    }
  // the new faces in the chart: t and v by Tutte's embedding (uniform weights)
  {
    double st[2] = {0, 0}, sv[2] = {0, 0};
    int dt = 0, dv = 0;
    for (vertex_descriptor x : vertices_around_target(halfedge(t, A), A)) {
      ++dt;
      if (x != v) {
        auto it = chart.find(x);
        if (it == chart.end())
          return split_fail(5);
        st[0] += it->second.x;
        st[1] += it->second.y;
      }
    }
    for (vertex_descriptor x : vertices_around_target(halfedge(v, A), A)) {
      ++dv;
      if (x != t) {
        auto it = chart.find(x);
        if (it == chart.end())
          return split_fail(6);
        sv[0] += it->second.x;
        sv[1] += it->second.y;
      }
    }
    if (keep_t && geometric) {
      // t stays; v at the chart point of the old star closest to it in space
      chart[t] = Pt{0, 0};
      const Point_3& pv = mm_.point(s, v);
      double best = std::numeric_limits<double>::infinity();
      for (int i = 0; i < k; ++i) {
        const Point_3 &a = mm_.point(s, t), &b = mm_.point(s, w[i]), &c = mm_.point(s, w[(i + 1) % k]);
        const std::array<double, 3> l = closest_barycentric(a, b, c, pv);
        const Point_3 q(l[0] * a.x() + l[1] * b.x() + l[2] * c.x(),
                        l[0] * a.y() + l[1] * b.y() + l[2] * c.y(),
                        l[0] * a.z() + l[1] * b.z() + l[2] * c.z());
        const double d = CGAL::to_double(CGAL::squared_distance(q, pv));
        if (d < best) {
          best = d;
          const Pt &W0 = chart[w[i]], &W1 = chart[w[(i + 1) % k]];
          chart[v] = Pt{l[1] * W0.x + l[2] * W1.x, l[1] * W0.y + l[2] * W1.y};
        }
      }
    } else if (keep_t) { // t stays at the origin (its old image); v at the mean of its neighbours
      chart[t] = Pt{0, 0};
      chart[v] = Pt{sv[0] / dv, sv[1] / dv};
    } else { // dt T - V = st, -T + dv V = sv
      const double D = double(dt) * dv - 1;
      chart[t] = Pt{(dv * st[0] + sv[0]) / D, (dv * st[1] + sv[1]) / D};
      chart[v] = Pt{(st[0] + dt * sv[0]) / D, (st[1] + dt * sv[1]) / D};
    }
    if (v_on_border) {
      // v on the boundary segment between t and its other boundary neighbour (w_0 or w_k)
      vertex_descriptor wb = Mesh::null_vertex();
      for (halfedge_descriptor hb : halfedges_around_target(halfedge(v, A), A))
        if (is_border(hb, A) || is_border(opposite(hb, A), A)) {
          const vertex_descriptor x = source(hb, A);
          if (x != t)
            wb = x;
        }
      if (wb != w[0] && wb != w[k])
        return split_fail(27);
      const double dt = std::sqrt(CGAL::to_double(CGAL::squared_distance(mm_.point(s, t), mm_.point(s, v))));
      const double dw = std::sqrt(CGAL::to_double(CGAL::squared_distance(mm_.point(s, wb), mm_.point(s, v))));
      static const double lams[9] = {-1, 0.5, 0.3, 0.7, 0.2, 0.8, 0.4, 0.6, 0.1};
      double lam = attempt == 0 && geometric ? dt / (dt + dw) : lams[(attempt % 8) + 1];
      if (!(lam > 0.05 && lam < 0.95))
        lam = 0.5;
      chart[t] = Pt{0, 0};
      chart[v] = Pt{lam * chart[wb].x, 0.};
    } else if (v_on_path) { // on the segment from t to wb (the old kept edge)
      const double dt = std::sqrt(CGAL::to_double(CGAL::squared_distance(mm_.point(s, t), mm_.point(s, v))));
      const double dw = std::sqrt(CGAL::to_double(CGAL::squared_distance(mm_.point(s, wb_path), mm_.point(s, v))));
      static const double lams[9] = {-1, 0.5, 0.3, 0.7, 0.2, 0.8, 0.4, 0.6, 0.1};
      lam_path = attempt == 0 && geometric ? dt / (dt + dw) : lams[(attempt % 8) + 1];
      if (!(lam_path > 0.05 && lam_path < 0.95))
        lam_path = 0.5;
      chart[t] = Pt{0, 0};
      chart[v] = Pt{lam_path * chart[wb_path].x, lam_path * chart[wb_path].y};
    } else if (attempt > 0) { // a deterministic perturbation (degenerate position of t or v)
      const double e = 0.02 * attempt;
      if (!keep_t) {
        chart[t].x += e * std::cos(1.3 * attempt);
        chart[t].y += e * std::sin(1.3 * attempt);
      }
      chart[v].x += e * std::cos(2.1 * attempt + 1);
      chart[v].y += e * std::sin(2.1 * attempt + 1);
    }
  }
  // t kept (a fixed landmark, or on a boundary): if v's faces are not all positive at its
  // tentative place, v goes to the centroid of the kernel of its link (the half-planes left of
  // the edges opposite to v in its new faces), when that kernel is not empty
  if (keep_t && !v_on_border && !v_on_path &&
      (split_t_fixed_ || open || t_on_path)) { // (else t moves in later attempts)
    std::vector<std::pair<Pt, Pt>> hp; // v must be strictly left of a -> b
    bool all_positive = true;
    for (face_descriptor f : faces_around_target(halfedge(v, A), A)) {
      if (f == boost::graph_traits<Mesh>::null_face())
        continue;
      auto c = mm_.corners(s, f);
      while (c[0] != v)
        std::rotate(c.begin(), c.begin() + 1, c.end());
      if (!chart.count(c[1]) || !chart.count(c[2]))
        return split_fail(7);
      hp.push_back({chart[c[1]], chart[c[2]]});
      all_positive = all_positive && orient2(chart[c[1]], chart[c[2]], chart[v]) == CGAL::POSITIVE;
    }
    if (!all_positive) {
      double R = 1;
      for (const auto& e : chart)
        R = std::max(R, 2 * (std::abs(e.second.x) + std::abs(e.second.y)));
      std::vector<Pt> poly = {{-R, -R}, {R, -R}, {R, R}, {-R, R}};
      for (const auto& h : hp) {
        std::vector<Pt> out;
        for (std::size_t j = 0; j < poly.size(); ++j) {
          const Pt &P0 = poly[j], &Q0 = poly[(j + 1) % poly.size()];
          const double dp = cross2(h.first, h.second, P0), dq = cross2(h.first, h.second, Q0);
          if (dp > 0)
            out.push_back(P0);
          if ((dp > 0) != (dq > 0)) {
            const double u = dp / (dp - dq);
            out.push_back(Pt{P0.x + u * (Q0.x - P0.x), P0.y + u * (Q0.y - P0.y)});
          }
        }
        poly.swap(out);
        if (poly.size() < 3)
          break;
      }
      if (poly.size() >= 3) {
        Pt m{0, 0};
        for (const Pt& q : poly) {
          m.x += q.x / poly.size();
          m.y += q.y / poly.size();
        }
        chart[v] = m;
      }
    }
  }
  // v_on_path: the parameter (0 at t, 1 at wb) of the nodes on the old kept edge (t, wb)
  std::vector<double> path_mu(nodes.size(), -1.);
  if (v_on_path)
    for (std::size_t n = 0; n < nodes.size(); ++n) {
      Node& nd = nodes[n];
      if (mm_.vertex(nd.meta).mesh_vertex[s] == int(t))
        path_mu[n] = 0;
      else if (nd.nsup == 1 && nd.sup[0] == wb_path) {
        path_mu[n] = nd.boundary ? 1. : nd.coef[0] / (nd.coef[0] + nd.tcoef);
        if (!nd.boundary)
          nd.c = Pt{path_mu[n] * chart[wb_path].x, path_mu[n] * chart[wb_path].y};
      }
    }
  if (v_on_path) {
    // A path ear: the edge (t, wb) is still an edge, and the new face (t, wb, v) (or (t, v, wb))
    // would be flat with v on it. As for an ear on a boundary, the path is bent to the side of
    // that face, its apex at v, by less than the distance of the nearest node on that side; the
    // nodes on the bent path are located by their parameter along it (above), not by orientations.
    int side = 0;
    for (face_descriptor f : new_faces) {
      auto c = mm_.corners(s, f);
      while (c[0] != t && c[1] != t && c[2] != t)
        break;
      for (int r = 0; r < 3 && c[0] != t; ++r)
        std::rotate(c.begin(), c.begin() + 1, c.end());
      if (c[0] != t)
        continue;
      if (c[1] == wb_path && c[2] == v)
        side = 1;
      else if (c[1] == v && c[2] == wb_path)
        side = -1;
    }
    if (side != 0) {
      const Pt wbc = chart[wb_path];
      const double len = std::sqrt(wbc.x * wbc.x + wbc.y * wbc.y);
      const Pt nrm{-side * wbc.y / len, side * wbc.x / len}; // towards the face (t, wb, v)
      double hmin = len;
      for (std::size_t n = 0; n < nodes.size(); ++n)
        if (path_mu[n] < 0) {
          const double y = nodes[n].c.x * nrm.x + nodes[n].c.y * nrm.y;
          if (y > 0)
            hmin = std::min(hmin, y);
        }
      double hgt = 0.25 * std::min(hmin, 0.5 * len);
      bool positive = false;
      for (int halving = 0; halving < 40 && !positive; ++halving, hgt /= 2) {
        for (std::size_t n = 0; n < nodes.size(); ++n)
          if (path_mu[n] > 0 && path_mu[n] < 1) {
            const double mu = path_mu[n];
            const double tent = hgt * (mu <= lam_path ? mu / lam_path : (1 - mu) / (1 - lam_path));
            nodes[n].c = Pt{mu * wbc.x + tent * nrm.x, mu * wbc.y + tent * nrm.y};
          }
        chart[v] = Pt{lam_path * wbc.x + hgt * nrm.x, lam_path * wbc.y + hgt * nrm.y};
        // the bent nodes and v strictly on the ear's side of its chord (t, wb) in the rounded
        // chart (they lie on the new kept edges (t, v), (v, wb) of A, located by parameter; a
        // node rounded onto the chord or across it would miss its crossing with the chord)
        const CGAL::Orientation ear_side = side > 0 ? CGAL::POSITIVE : CGAL::NEGATIVE;
        positive = orient2(chart[t], wbc, chart[v]) == ear_side;
        for (std::size_t n = 0; n < nodes.size() && positive; ++n)
          if (path_mu[n] > 0 && path_mu[n] < 1)
            positive = orient2(chart[t], wbc, nodes[n].c) == ear_side;
        for (int tr : old_tris) {
          const auto& T = mm_.triangle(tr);
          positive = positive && orient2(nodes[local[T.v[0]]].c, nodes[local[T.v[1]]].c,
                                         nodes[local[T.v[2]]].c) == CGAL::POSITIVE;
        }
      }
      if (!positive)
        return split_fail(33);
    }
  }
  // nodes on the boundary line of an open chart, with their abscissa on it
  std::vector<char> line(nodes.size(), 0);
  std::vector<double> xline(nodes.size(), 0.);
  for (std::size_t n = 0; n < nodes.size(); ++n)
    if (open && nodes[n].c.y == 0) {
      line[n] = 1;
      xline[n] = nodes[n].c.x;
    }
  // An ear: v (or t) has a single face after the split, whose three corners are consecutive on
  // the boundary; on a straight boundary line it would be flat. The line is then bent below the
  // axis with its apex at the ear's tip (v, or t), by less than the height of the lowest node
  // above the axis; the nodes on the bent line are located on A by their abscissa (exactly on
  // the boundary edges), not by orientations.
  int ear = 0; // 1: tip v, 2: tip t
  double x_v = v_on_border ? chart[v].x : 0.;
  // An ear at v whose chord (t, w) holds no vertex of B on the line between t and w: the chord
  // is then the edge along the line of one old meta triangle (a, b, c), which is affine to B, so
  // that the face of the ear would be flat on B whatever the bend (its three corners on one
  // boundary edge of B). That meta triangle is split at v into (a, v, c) and (v, b, c) (v becomes
  // a corner, on the boundary edge of B by its abscissa): the chord then crosses (v, c) inside B.
  // ear_tri: that old meta triangle, ear_edge: its edge (ear_edge, ear_edge + 1) on the line.
  bool ear_split = false;
  int ear_tri = -1, ear_edge = -1;
  if (v_on_border) {
    std::size_t fv = 0, ft = 0;
    for (face_descriptor f : faces_around_target(halfedge(v, A), A))
      fv += f != boost::graph_traits<Mesh>::null_face();
    for (face_descriptor f : faces_around_target(halfedge(t, A), A))
      ft += f != boost::graph_traits<Mesh>::null_face();
    ear = fv == 1 ? 1 : ft == 1 ? 2 : 0;
  }
  if (ear) {
    double lo = ear == 1 ? std::min(0., x_v) : chart[w[k]].x;
    double hi = ear == 1 ? std::max(0., x_v) : chart[w[0]].x;
    if (ear == 1) { // between t and v's other boundary neighbour
      const double xr = x_v > 0 ? chart[w[0]].x : chart[w[k]].x;
      lo = std::min(0., xr);
      hi = std::max(0., xr);
    }
    const double apex = ear == 1 ? x_v : 0.;
    double ymin = hi - lo;
    for (const Node& nd : nodes)
      if (nd.c.y > 0)
        ymin = std::min(ymin, nd.c.y);
    // the depth: halved until every old meta triangle is still positive in the chart
    double hgt = 0.25 * std::min(ymin, 0.5 * (hi - lo));
    const std::vector<Pt> flat_c = [&] {
      std::vector<Pt> c;
      for (const Node& nd : nodes)
        c.push_back(nd.c);
      return c;
    }();
    const double t_y = chart[t].y, v_y = chart[v].y;
    if (ear == 1) {
      ear_split = true;
      for (std::size_t n = 0; n < nodes.size(); ++n)
        if (line[n] && xline[n] > lo && xline[n] < hi)
          ear_split = false;
      for (std::size_t q = 0; q < old_tris.size() && ear_split && ear_tri < 0; ++q) {
        const auto& T = mm_.triangle(old_tris[q]);
        for (int j = 0; j < 3; ++j) {
          const int a = local[T.v[j]], b = local[T.v[(j + 1) % 3]];
          if (line[a] && line[b] && std::min(xline[a], xline[b]) == lo &&
              std::max(xline[a], xline[b]) == hi) {
            ear_tri = int(q);
            ear_edge = j;
          }
        }
      }
      if (ear_split && ear_tri < 0)
        return split_fail(33);
    }
    for (int halving = 0; halving < 40; ++halving, hgt /= 2) {
      auto lowered = [&](double x) {
        if (!(x > lo && x < hi))
          return 0.;
        return -hgt * (x <= apex ? (x - lo) / (apex - lo) : (hi - x) / (hi - apex));
      };
      for (std::size_t n = 0; n < nodes.size(); ++n)
        nodes[n].c.y = line[n] ? lowered(xline[n]) : flat_c[n].y;
      chart[t].y = t_y + lowered(chart[t].x);
      chart[v].y = v_y + lowered(chart[v].x);
      bool positive = true;
      for (int tr : old_tris) {
        const auto& T = mm_.triangle(tr);
        positive = positive && orient2(nodes[local[T.v[0]]].c, nodes[local[T.v[1]]].c,
                                       nodes[local[T.v[2]]].c) == CGAL::POSITIVE;
      }
      if (ear_tri >= 0) { // both parts of the split meta triangle positive (v sees c across the chord)
        const auto& T = mm_.triangle(old_tris[std::size_t(ear_tri)]);
        const Pt &a = nodes[local[T.v[ear_edge]]].c, &b = nodes[local[T.v[(ear_edge + 1) % 3]]].c,
                 &c = nodes[local[T.v[(ear_edge + 2) % 3]]].c;
        positive = positive && orient2(a, chart[v], c) == CGAL::POSITIVE &&
                   orient2(chart[v], b, c) == CGAL::POSITIVE;
      }
      if (positive)
        break;
    }
  }
  struct Alpha {
    face_descriptor f;
    std::array<vertex_descriptor, 3> c;
    Pt p[3];
  };
  std::vector<Alpha> alphas;
  // the corners ia and ib of a and b in c; false unless both are corners
  auto edge_corners = [](const std::array<vertex_descriptor, 3>& c, vertex_descriptor a,
                         vertex_descriptor b, int& ia, int& ib) {
    ia = ib = -1;
    for (int j = 0; j < 3; ++j) {
      if (c[j] == a)
        ia = j;
      if (c[j] == b)
        ib = j;
    }
    return ia >= 0 && ib >= 0;
  };
  for (face_descriptor f : new_faces) {
    Alpha a;
    a.f = f;
    a.c = mm_.corners(s, f);
    for (int j = 0; j < 3; ++j) {
      auto it = chart.find(a.c[j]);
      if (it == chart.end())
        return split_fail(7);
      a.p[j] = it->second;
    }
    if (orient2(a.p[0], a.p[1], a.p[2]) != CGAL::POSITIVE) {
#ifdef CGAL_SMCP_DEBUG_SPLIT
      std::cerr << "   alpha " << int(a.c[0]) << "," << int(a.c[1]) << "," << int(a.c[2]) << " t=" << int(t)
                << " v=" << int(v) << " t_on_path=" << t_on_path << " v_on_path=" << v_on_path
                << " wb=" << int(wb_path) << " lam=" << lam_path << " fixed=" << split_t_fixed_ << ":";
      for (int j = 0; j < 3; ++j)
        std::cerr << " (" << a.p[j].x << "," << a.p[j].y << ")";
      std::cerr << " new faces:";
      for (face_descriptor g : new_faces) {
        const auto cc = mm_.corners(s, g);
        std::cerr << " [" << int(cc[0]) << "," << int(cc[1]) << "," << int(cc[2]) << "]";
      }
      std::cerr << " link:";
      for (vertex_descriptor y : w)
        std::cerr << " " << int(y) << "(" << chart[y].x << "," << chart[y].y << ")";
      std::cerr << std::endl;
#endif
      return split_fail(8);
    }
    alphas.push_back(a);
  }
  auto alpha_location = [&](const Alpha& a, const Pt& x, const CGAL::Orientation (&ori)[3]) {
    // ori[j]: orientation of x w.r.t. edge (p[j+1], p[j+2]) (the edge opposite to corner j)
    const double D = cross2(a.p[0], a.p[1], a.p[2]);
    Bary b = {ori[0] == CGAL::ZERO ? 0. : cross2(x, a.p[1], a.p[2]) / D,
              ori[1] == CGAL::ZERO ? 0. : cross2(a.p[0], x, a.p[2]) / D,
              ori[2] == CGAL::ZERO ? 0. : cross2(a.p[0], a.p[1], x) / D};
    return Location(a.f, b);
  };
  // taus: the old meta triangles
  typedef typename Chart::Tau Tau;
  std::vector<Tau> taus;
  std::vector<face_descriptor> tau_g;
  std::set<std::pair<int, int>> old_dir;
  for (int tr : old_tris) {
    const auto& T = mm_.triangle(tr);
    for (int j = 0; j < 3; ++j)
      old_dir.insert({T.v[j], T.v[(j + 1) % 3]});
  }
  for (int tr : old_tris) {
    const auto& T = mm_.triangle(tr);
    Tau ta;
    ta.piece = 0;
    for (int j = 0; j < 3; ++j) {
      ta.n[j] = local[T.v[j]];
      ta.on_bnd[j] = old_dir.count({T.v[(j + 1) % 3], T.v[j]}) ? 0 : 1;
      mm_.to_face(o, mm_.vertex(T.v[j]).loc[o], T.host[o], ta.bb[j]);
      const double sm = ta.bb[j][0] + ta.bb[j][1] + ta.bb[j][2];
      for (double& x : ta.bb[j])
        x /= sm;
    }
    taus.push_back(ta);
    tau_g.push_back(T.host[o]);
  }
  if (ear)
    for (const auto& T : taus)
      if (orient2(nodes[T.n[0]].c, nodes[T.n[1]].c, nodes[T.n[2]].c) != CGAL::POSITIVE)
        return split_fail(33);
  Patch P;
  // new A-locations of the old nodes
  std::vector<std::vector<int>> node_alphas(nodes.size());
  for (std::size_t n = 0; n < nodes.size(); ++n) {
    const Node& nd = nodes[n];
    if (nd.boundary) {
      for (std::size_t a = 0; a < alphas.size(); ++a) {
        bool in = true;
        for (int q = 0; q < nd.nsup; ++q)
          in = in && std::find(alphas[a].c.begin(), alphas[a].c.end(), nd.sup[q]) != alphas[a].c.end();
        if (in)
          node_alphas[n].push_back(int(a));
      }
      if (node_alphas[n].empty())
        return split_fail(9);
      const Alpha& a = alphas[node_alphas[n][0]];
      Bary b = {0, 0, 0};
      for (int q = 0; q < nd.nsup; ++q)
        for (int j = 0; j < 3; ++j)
          if (a.c[j] == nd.sup[q])
            b[j] = nd.coef[q];
      P.moved.push_back({nd.meta, Location(a.f, b)});
      continue;
    }
    if (ear && line[n] && mm_.vertex(nd.meta).mesh_vertex[s] != int(t)) {
      // on the bent boundary line: on the boundary edge of A between the two consecutive
      // vertices of A on the line around its abscissa
      std::vector<std::pair<double, vertex_descriptor>> on_line = {
          {chart[w[0]].x, w[0]}, {chart[w[k]].x, w[k]}, {0., t}, {x_v, v}};
      std::sort(on_line.begin(), on_line.end(),
                [](const std::pair<double, vertex_descriptor>& a,
                   const std::pair<double, vertex_descriptor>& b) { return a.first < b.first; });
      const double x = xline[n];
      std::size_t j = 0;
      while (j + 1 < on_line.size() && !(x >= on_line[j].first && x <= on_line[j + 1].first))
        ++j;
      if (j + 1 == on_line.size() || x == on_line[j].first || x == on_line[j + 1].first)
        return split_fail(28);
      const vertex_descriptor a = on_line[j].second, b = on_line[j + 1].second;
      const double mu = (x - on_line[j].first) / (on_line[j + 1].first - on_line[j].first);
      for (std::size_t q = 0; q < alphas.size(); ++q) {
        int ia, ib;
        if (!edge_corners(alphas[q].c, a, b, ia, ib))
          continue;
        Bary bb = {0, 0, 0};
        bb[ia] = 1 - mu;
        bb[ib] = mu;
        node_alphas[n].push_back(int(q));
        P.moved.push_back({nd.meta, Location(alphas[q].f, bb)});
        break;
      }
      if (node_alphas[n].empty())
        return split_fail(29);
      continue;
    }
    if (path_mu[n] > 0 && path_mu[n] < 1) {
      // on the old kept edge (t, wb): on the new kept edge (t, v) or (v, wb), exactly
      const double mu = path_mu[n];
      if (mu == lam_path)
        return split_fail(37);
      const vertex_descriptor a = mu < lam_path ? t : v, b = mu < lam_path ? v : wb_path;
      const double u = mu < lam_path ? mu / lam_path : (mu - lam_path) / (1 - lam_path);
      for (std::size_t q = 0; q < alphas.size(); ++q) {
        int ia, ib;
        if (!edge_corners(alphas[q].c, a, b, ia, ib))
          continue;
        if (node_alphas[n].empty()) {
          Bary bb = {0, 0, 0};
          bb[ia] = 1 - u;
          bb[ib] = u;
          P.moved.push_back({nd.meta, Location(alphas[q].f, bb)});
        }
        node_alphas[n].push_back(int(q));
      }
      if (node_alphas[n].empty())
        return split_fail(38);
      continue;
    }
    if (keep_t && nd.nsup == 1 && nd.tcoef != 0 && mm_.vertex(nd.meta).mesh_vertex[s] != int(t)) {
      // on an old edge (t, w) that is still an edge: it stays on it (exactly)
      for (std::size_t a = 0; a < alphas.size(); ++a)
        if (std::find(alphas[a].c.begin(), alphas[a].c.end(), t) != alphas[a].c.end() &&
            std::find(alphas[a].c.begin(), alphas[a].c.end(), nd.sup[0]) != alphas[a].c.end())
          node_alphas[n].push_back(int(a));
      if (!node_alphas[n].empty()) {
        const Alpha& a = alphas[node_alphas[n][0]];
        Bary b = {0, 0, 0};
        for (int j = 0; j < 3; ++j) {
          if (a.c[j] == t)
            b[j] = nd.tcoef;
          if (a.c[j] == nd.sup[0])
            b[j] = nd.coef[0];
        }
        P.moved.push_back({nd.meta, Location(a.f, b)});
        nodes[n].on_spoke = true;
        continue;
      }
    }
    if (keep_t && mm_.vertex(nd.meta).mesh_vertex[s] == int(t)) {
      // the old image of t is kept: the node is the vertex t of the new star
      for (std::size_t a = 0; a < alphas.size(); ++a)
        if (std::find(alphas[a].c.begin(), alphas[a].c.end(), t) != alphas[a].c.end())
          node_alphas[n].push_back(int(a));
      P.moved.push_back({nd.meta, mm_.vertex_location(s, t)});
      continue;
    }
    bool located = false;
    for (std::size_t a = 0; a < alphas.size(); ++a) {
      const Alpha& al = alphas[a];
      CGAL::Orientation ori[3];
      bool in = true;
      for (int j = 0; j < 3 && in; ++j) {
        ori[j] = orient2(al.p[(j + 1) % 3], al.p[(j + 2) % 3], nd.c);
        in = ori[j] != CGAL::NEGATIVE;
      }
      if (!in)
        continue;
      if ((ori[0] == CGAL::ZERO) + (ori[1] == CGAL::ZERO) + (ori[2] == CGAL::ZERO) >= 2)
        return split_fail(10); // on a vertex of the new star
      node_alphas[n].push_back(int(a));
      if (!located)
        P.moved.push_back({nd.meta, alpha_location(al, nd.c, ori)});
      located = true;
    }
    if (!located)
      return split_fail(11);
    if (mm_.vertex(nd.meta).mesh_vertex[s] == int(t))
      P.unset.push_back({nd.meta, s});
  }
  // t and v: new meta vertices, located on M[1-s] by the tau holding them
  std::unordered_map<vertex_descriptor, int> vref;
  std::unordered_map<vertex_descriptor, int> vtau, vtau2;
  std::vector<vertex_descriptor> placed;
  if (!keep_t)
    placed.push_back(t);
  placed.push_back(v);
  const std::size_t n_placed = placed.size();
  for (vertex_descriptor x : placed) {
    const Pt& X = chart[x];
    const bool on_line = x == v && v_on_border; // on a boundary edge (on_bnd) of its tau
    int found = -1, zero_edge = -1, zero_edge2 = -1; // (zero_edge2: of vtau2[x])
    for (std::size_t q = 0; q < taus.size() && found < 0; ++q) {
      const auto& T = taus[q];
      bool in = true;
      int ze = -1;
      for (int j = 0; j < 3 && in; ++j) {
        const auto ori = orient2(nodes[T.n[j]].c, nodes[T.n[(j + 1) % 3]].c, X);
        if (ori == CGAL::ZERO && on_line && T.on_bnd[j] && ze < 0 && nodes[T.n[j]].c.y == 0 &&
            nodes[T.n[(j + 1) % 3]].c.y == 0)
          ze = j;
        else
          in = ori == CGAL::POSITIVE;
      }
      if (in && on_line != (ze < 0)) {
        found = int(q);
        zero_edge = ze;
      }
    }
    double lw[3] = {0, 0, 0};
    if (x == v && v_on_path) {
      // on the old kept edge (t, wb): on the edge along it of the tau on each side (the path of
      // B), by its parameter lam_path
      found = -1;
      for (std::size_t q = 0; q < taus.size(); ++q)
        for (int j = 0; j < 3; ++j) {
          const int a = taus[q].n[j], b = taus[q].n[(j + 1) % 3];
          if (path_mu[a] < 0 || path_mu[b] < 0)
            continue;
          const double xa = path_mu[a], xb = path_mu[b];
          if (lam_path == xa || lam_path == xb)
            return split_fail(39);
          if (!((lam_path - xa) * (lam_path - xb) < 0))
            continue;
          if (found < 0) {
            found = int(q);
            zero_edge = j; // edge (j, j+1) of the tau: the opposite corner has weight 0
            lw[j] = (xb - lam_path) / (xb - xa);
            lw[(j + 1) % 3] = (lam_path - xa) / (xb - xa);
            lw[(j + 2) % 3] = 0;
          } else {
            vtau2[x] = int(q);
            zero_edge2 = j;
          }
        }
      if (found < 0 || !vtau2.count(x))
        return split_fail(32);
    } else if (on_line && ear) {
      // on the bent line: the boundary edge of a tau whose ends bracket v's abscissa
      found = -1;
      for (std::size_t q = 0; q < taus.size() && found < 0; ++q)
        for (int j = 0; j < 3 && found < 0; ++j) {
          const int a = taus[q].n[j], b = taus[q].n[(j + 1) % 3];
          if (!taus[q].on_bnd[j] || !line[a] || !line[b])
            continue;
          const double xa = xline[a], xb = xline[b];
          if (x_v == xa || x_v == xb)
            return split_fail(31);
          if ((x_v - xa) * (x_v - xb) < 0) {
            found = int(q);
            if (ear_split && int(q) != ear_tri)
              return split_fail(33);
            lw[j] = (xb - x_v) / (xb - xa);
            lw[(j + 1) % 3] = (x_v - xa) / (xb - xa);
          }
        }
      if (found < 0)
        return split_fail(32);
    } else if (found >= 0) {
      const auto& T = taus[found];
      const Pt &c0 = nodes[T.n[0]].c, &c1 = nodes[T.n[1]].c, &c2 = nodes[T.n[2]].c;
      const double D = cross2(c0, c1, c2);
      // weight of corner j: 0 exactly on the edge opposite to it (edge (j+1, j+2))
      lw[0] = zero_edge == 1 ? 0. : cross2(X, c1, c2) / D;
      lw[1] = zero_edge == 2 ? 0. : cross2(c0, X, c2) / D;
      lw[2] = zero_edge == 0 ? 0. : cross2(c0, c1, X) / D;
    }
    if (found < 0)
      return split_fail(12);
    const auto& T = taus[found];
    if (!(on_line && ear)) { // (v_on_path: its own edge of T, zero_edge, is skipped)
      // strictly inside its tau by a margin (as the optimizer's v^): a vertex within rounding of
      // an edge of B would be rounded onto it by every later chart of its neighbourhood (and its
      // spokes would cross that edge at rounding distance from it), so that a later split or
      // optimization there could not be rebuilt; a perturbed placement is tried instead
      // (v on a kept path: of both taus along the path, v is pushed into the cells of each)
      double scale = 0;
      for (vertex_descriptor y : w)
        scale = std::max(scale, std::abs(chart[y].x) + std::abs(chart[y].y));
      const bool second = x == v && v_on_path && vtau2.count(x);
      for (int side = 0; side < (second ? 2 : 1); ++side) {
        const auto& TT = side == 0 ? T : taus[vtau2[x]];
        const int ze = side == 0 ? zero_edge : zero_edge2;
        for (int j = 0; j < 3; ++j) {
          if (j == ze)
            continue;
          const Pt &a = nodes[TT.n[j]].c, &b = nodes[TT.n[(j + 1) % 3]].c;
          const double l = std::sqrt((b.x - a.x) * (b.x - a.x) + (b.y - a.y) * (b.y - a.y));
          if (!(cross2(a, b, X) >= 1e-10 * l * scale))
            return split_fail(34);
        }
      }
    }
    const double l0 = lw[0], l1 = lw[1], l2 = lw[2];
    typename MM::Vertex nv;
    nv.loc[s] = mm_.vertex_location(s, x);
    nv.loc[o] = Location(tau_g[found], combine(T.bb, l0, l1, l2));
    nv.mesh_vertex[s] = int(x);
    P.added.push_back(nv);
    vref[x] = -int(P.added.size());
    vtau[x] = found;
  }
  if (v_on_path || ear_split) {
    // v becomes a corner of the taus: the two taus along the path at v (one on each side) are
    // split there into two (B is affine on each part), so that the path of B can bend at v as
    // the path of A does (a path ear, above); v is a node of the chart, of every new face at v.
    // (ear_split: the one tau along the boundary line under the ear's chord, see above)
    Node pn;
    pn.meta = vref[v];
    pn.c = chart[v];
    pn.boundary = false;
    nodes.push_back(pn);
    path_mu.push_back(v_on_path ? lam_path : -1.);
    line.push_back(ear_split ? 1 : 0);
    xline.push_back(ear_split ? x_v : 0.);
    node_alphas.emplace_back();
    for (std::size_t a = 0; a < alphas.size(); ++a)
      if (std::find(alphas[a].c.begin(), alphas[a].c.end(), v) != alphas[a].c.end())
        node_alphas.back().push_back(int(a));
    const int pv = int(nodes.size()) - 1;
    const Location& lv = P.added[-1 - vref[v]].loc[o];
    std::vector<int> split_taus{vtau[v]};
    if (v_on_path)
      split_taus.push_back(vtau2[v]);
    for (int q : split_taus) {
      const Tau T = taus[q];
      int j = 0;
      if (v_on_path)
        while (j < 3 && !(path_mu[T.n[j]] >= 0 && path_mu[T.n[(j + 1) % 3]] >= 0 &&
                          (lam_path - path_mu[T.n[j]]) * (lam_path - path_mu[T.n[(j + 1) % 3]]) < 0))
          ++j;
      else
        while (j < 3 && !(T.on_bnd[j] && line[T.n[j]] && line[T.n[(j + 1) % 3]] &&
                          (x_v - xline[T.n[j]]) * (x_v - xline[T.n[(j + 1) % 3]]) < 0))
          ++j;
      if (j == 3)
        return split_fail(33);
      Bary bv;
      if (!mm_.to_face(o, lv, tau_g[q], bv))
        return split_fail(33);
      const double sm = bv[0] + bv[1] + bv[2];
      for (double& x : bv)
        x /= sm;
      const int j1 = (j + 1) % 3, j2 = (j + 2) % 3;
      Tau T1 = T, T2 = T; // (a, v, c) and (v, b, c)
      T1.n = {T.n[j], pv, T.n[j2]};
      T1.bb = {T.bb[j], bv, T.bb[j2]};
      T1.on_bnd = {T.on_bnd[j], 0, T.on_bnd[j2]}; // (on_bnd[j]: 0 on a kept path, 1 on the boundary)
      T2.n = {pv, T.n[j1], T.n[j2]};
      T2.bb = {bv, T.bb[j1], T.bb[j2]};
      T2.on_bnd = {T.on_bnd[j], T.on_bnd[j1], 0};
      for (const Tau* X : {&T1, &T2})
        if (orient2(nodes[X->n[0]].c, nodes[X->n[1]].c, nodes[X->n[2]].c) != CGAL::POSITIVE)
          return split_fail(33);
      taus[q] = T1;
      taus.push_back(T2);
      tau_g.push_back(tau_g[q]);
    }
    vtau[v] = -1; // (a node now)
    vtau2.erase(v);
  }
  // crossings of the new interior edges (those at t or v) with the edges of the taus
  struct Cross {
    int ref;
    Pt c;
  };
  std::map<std::array<long, 4>, Cross> crossings;
  std::set<std::pair<vertex_descriptor, vertex_descriptor>> aedges;
  for (const Alpha& al : alphas)
    for (int j = 0; j < 3; ++j) {
      vertex_descriptor x = al.c[j], y = al.c[(j + 1) % 3];
      if (x != t && x != v && y != t && y != v)
        continue;
      if (!aedges.insert({std::min(x, y), std::max(x, y)}).second)
        continue;
      { // a boundary edge of A crosses nothing (the edges of B along it are boundary edges too),
        // nor does an edge on a kept path (the path of B lies along it)
        const auto he = halfedge(x, y, A);
        if (he.second && (is_border(he.first, A) || is_border(opposite(he.first, A), A) ||
                          mm_.is_kept_edge(s, he.first)))
          continue;
      }
      if (y < x)
        std::swap(x, y);
      const Pt &px = chart[x], &py = chart[y];
      std::set<std::pair<int, int>> done;
      for (std::size_t q = 0; q < taus.size(); ++q) {
        const auto& T = taus[q];
        for (int e = 0; e < 3; ++e) {
          if (T.on_bnd[e])
            continue;
          const int a = T.n[e], b = T.n[(e + 1) % 3];
          if (!done.insert({std::min(a, b), std::max(a, b)}).second)
            continue;
          if (path_mu[a] >= 0 && path_mu[b] >= 0)
            continue; // along the old kept edge (t, wb): on the new kept edges, touched at v only
          const Pt &pa = nodes[a].c, &pb = nodes[b].c;
          // a node on the kept edge (t, w) = (x, y) is exactly on it
          auto on_this_edge = [&](int nn) {
            return nodes[nn].on_spoke && ((x == t && nodes[nn].sup[0] == y) ||
                                          (y == t && nodes[nn].sup[0] == x));
          };
          const auto oa = on_this_edge(a) ? CGAL::ZERO : orient2(px, py, pa);
          const auto ob = on_this_edge(b) ? CGAL::ZERO : orient2(px, py, pb);
          if (oa == CGAL::ZERO || ob == CGAL::ZERO || oa == ob)
            continue;
          const auto ox = orient2(pa, pb, px), oy = orient2(pa, pb, py);
          if (ox == CGAL::ZERO || oy == CGAL::ZERO) {
            if (!((x == t || x == v) ? ox != CGAL::ZERO : true) || !((y == t || y == v) ? oy != CGAL::ZERO : true))
              return split_fail(13); // t or v on an old meta edge
            continue; // the edge ends on a boundary node
          }
          if (ox == oy)
            continue;
          const double da = cross2(px, py, pa), db = cross2(px, py, pb);
          // a proper crossing (exact): the rounded parameters are clamped inside (0, 1); the
          // triangles built on them are checked exactly below
          const double tt = std::min(1 - 1e-15, std::max(1e-15, da / (da - db)));
          const Pt X{pa.x + tt * (pb.x - pa.x), pa.y + tt * (pb.y - pa.y)};
          const double ex = py.x - px.x, ey = py.y - px.y;
          const double lam = std::min(1 - 1e-15, std::max(1e-15,
              ((X.x - px.x) * ex + (X.y - px.y) * ey) / (ex * ex + ey * ey)));
          if (!std::isfinite(tt) || !std::isfinite(lam))
            return split_fail(14);
          typename MM::Vertex nv;
          Bary ba = {0, 0, 0};
          for (int jj = 0; jj < 3; ++jj) {
            if (al.c[jj] == x)
              ba[jj] = 1 - lam;
            if (al.c[jj] == y)
              ba[jj] = lam;
          }
          nv.loc[s] = Location(al.f, ba);
          Bary bb;
          for (int jj = 0; jj < 3; ++jj)
            bb[jj] = (1 - tt) * T.bb[e][jj] + tt * T.bb[(e + 1) % 3][jj];
          nv.loc[o] = Location(tau_g[q], bb);
          P.added.push_back(nv);
          crossings[{long(x), long(y), std::min(a, b), std::max(a, b)}] =
              Cross{-int(P.added.size()), X};
        }
      }
    }
  // cells
  std::unordered_map<int, int> moved_index;
  for (std::size_t j = 0; j < P.moved.size(); ++j)
    moved_index[P.moved[j].first] = int(j);
  struct Item {
    int ref;
    Pt c;
    double ang;
    Bary b[2];
  };
  for (std::size_t q = 0; q < taus.size(); ++q) {
    const auto& T = taus[q];
    for (std::size_t ai = 0; ai < alphas.size(); ++ai) {
      const Alpha& al = alphas[ai];
      face_descriptor host[2];
      host[s] = al.f;
      host[o] = tau_g[q];
      std::vector<Item> items;
      auto push = [&](int ref, const Pt& c) {
        Item it;
        it.ref = ref;
        it.c = c;
        it.ang = 0;
        for (int side = 0; side < 2; ++side)
          if (!mm_.to_face(side, location(P, moved_index, ref, side, s), host[side], it.b[side]))
            return split_fail(15);
        items.push_back(it);
        return true;
      };
      for (int j = 0; j < 3; ++j) {
        const auto& na = node_alphas[T.n[j]];
        if (std::find(na.begin(), na.end(), int(ai)) != na.end() &&
            !push(nodes[T.n[j]].meta, nodes[T.n[j]].c))
          return split_fail(16);
      }
      for (vertex_descriptor x : placed)
        if ((vtau[x] == int(q) || (vtau2.count(x) && vtau2[x] == int(q))) &&
            std::find(al.c.begin(), al.c.end(), x) != al.c.end() && !push(vref[x], chart[x]))
          return split_fail(17);
      for (int j = 0; j < 3; ++j) {
        vertex_descriptor x = al.c[j], y = al.c[(j + 1) % 3];
        if (y < x)
          std::swap(x, y);
        for (int e = 0; e < 3; ++e) {
          const int a = T.n[e], b = T.n[(e + 1) % 3];
          auto it = crossings.find({long(x), long(y), std::min(a, b), std::max(a, b)});
          if (it != crossings.end() && !push(it->second.ref, it->second.c))
            return split_fail(18);
        }
      }
      if (items.size() < 3)
        continue;
      const Pt m = sort_around_centroid(items);
      auto positive = [&](const Item& a, const Item& b, const Item& c) {
        return MM::positive(a.b[0], b.b[0], c.b[0]) && MM::positive(a.b[1], b.b[1], c.b[1]);
      };
      if (fan_from_a_corner(items, positive, host, P))
        continue;
      // (all on one line of a host face: the cell is empty; with v on a bent path, the points of
      // the path in the face of a path ear are on one line of B only)
      if (!has_positive_triple(items, s) || (v_on_path && !has_positive_triple(items, o)))
        continue;
      // Steiner point at the center
      const Pt &c0 = nodes[T.n[0]].c, &c1 = nodes[T.n[1]].c, &c2 = nodes[T.n[2]].c;
      const double E = cross2(c0, c1, c2);
      const double D = cross2(al.p[0], al.p[1], al.p[2]);
      typename MM::Vertex nv;
      nv.loc[s] = Location(al.f, Bary{cross2(m, al.p[1], al.p[2]) / D, cross2(al.p[0], m, al.p[2]) / D,
                                      cross2(al.p[0], al.p[1], m) / D});
      nv.loc[o] = Location(tau_g[q], combine(T.bb, cross2(m, c1, c2) / E, cross2(c0, m, c2) / E,
                                             cross2(c0, c1, m) / E));
      P.added.push_back(nv);
      Item st;
      st.ref = -int(P.added.size());
      for (int side = 0; side < 2; ++side)
        mm_.to_face(side, nv.loc[side], host[side], st.b[side]);
      if (!fan_around(st, items, positive, host, P))
        return split_fail(19);
    }
  }
  // remove what is not needed any more: interior old nodes and new non-crossing vertices
  {
    std::vector<int> cand;
    for (const Node& nd : nodes)
      if (!nd.boundary)
        cand.push_back(nd.meta);
    for (std::size_t a = n_placed; a < P.added.size(); ++a)
      cand.push_back(-1 - int(a));
    for (int pass = 0; pass < 2; ++pass)
      if (!remove_vertices(s, cand, P))
        break;
  }
  // checks: orientation on both meshes, boundary chain, areas
  double e_new = 0; // the distortion of the new patch (for split_dry_run_)
  {
    std::multiset<std::pair<int, int>> ne, oe;
    double area_new[2] = {0, 0}, area_old_o = 0, area_faces = 0;
    for (std::size_t q = 0; q < P.tris.size(); ++q) {
      std::array<Bary, 3> b[2];
      face_descriptor h[2] = {P.hosts[q][0], P.hosts[q][1]};
      for (int side = 0; side < 2; ++side) {
        for (int j = 0; j < 3; ++j)
          if (!mm_.to_face(side, location(P, moved_index, P.tris[q][j], side, s), h[side], b[side][j]))
            return split_fail(20);
        if (!MM::positive(b[side][0], b[side][1], b[side][2]))
          return split_fail(21);
      }
      // (last resort: a triangle that is exactly positive but numerically flat is accepted; its
      // infinite distortion makes the next optimization of its neighbourhood replace it)
      const Triangle_distortion d = mm_.distortion(b, h);
      if (d.degenerate && split_strict_)
        return split_fail(22);
      area_new[0] += d.area1;
      area_new[1] += d.area2;
      e_new += symmetric_l2_squared(d, mm_.mesh_area(0), mm_.mesh_area(1));
      for (int j = 0; j < 3; ++j)
        ne.insert({P.tris[q][j], P.tris[q][(j + 1) % 3]});
    }
    for (int tr : old_tris) {
      const auto& vv = mm_.triangle(tr).v;
      for (int j = 0; j < 3; ++j)
        oe.insert({vv[j], vv[(j + 1) % 3]});
    }
    for (int tr : old_tris) {
      // area on M[o] from the (unchanged) locations on M[o]
      const auto& T = mm_.triangle(tr);
      std::array<Bary, 3> bo;
      for (int j = 0; j < 3; ++j)
        mm_.to_face(o, mm_.vertex(T.v[j]).loc[o], T.host[o], bo[j]);
      auto cc = mm_.corners(o, T.host[o]);
      const Point_3 q0 = mm_.position(o, Location(T.host[o], bo[0])),
                    q1 = mm_.position(o, Location(T.host[o], bo[1])),
                    q2 = mm_.position(o, Location(T.host[o], bo[2]));
      (void)cc;
      area_old_o += std::sqrt(CGAL::to_double(CGAL::squared_area(q0, q1, q2)));
    }
    for (face_descriptor f : new_faces)
      area_faces += mm_.face_area(s, f);
    // (on a boundary of A, the chain along the boundary line gains v: those edges are left out;
    // the covered areas below check that the line is still covered)
    std::unordered_set<int> on_line;
    if (open) {
      for (std::size_t n = 0; n < nodes.size(); ++n)
        if (line[n])
          on_line.insert(nodes[n].meta);
      if (v_on_border)
        on_line.insert(vref[v]);
    }
    auto unmatched = [&](const std::multiset<std::pair<int, int>>& es) {
      std::multiset<std::pair<int, int>> u;
      for (const auto& e : es)
        if (es.count({e.second, e.first}) == 0) {
          if (!(on_line.count(e.first) && on_line.count(e.second)))
            u.insert(e);
        } else if (es.count(e) != 1)
          u.insert({-1000000, -1000000});
      return u;
    };
    if (unmatched(ne) != unmatched(oe)) {
#ifdef CGAL_SMCP_DEBUG_SPLIT
      const auto un = unmatched(ne), uo = unmatched(oe);
      std::cerr << "   chain new " << un.size() << " old " << uo.size() << " tris " << P.tris.size() << " old " << old_tris.size() << ":";
      for (const auto& e : un)
        if (!uo.count(e))
          std::cerr << " +(" << e.first << "," << e.second << ")";
      for (const auto& e : uo)
        if (!un.count(e))
          std::cerr << " -(" << e.first << "," << e.second << ")";
      std::cerr << std::endl;
      for (const auto& e : un)
        if (!uo.count(e))
          for (int m : {e.first, e.second})
            if (local.count(m)) {
              const Node& nd = nodes[local[m]];
              const auto& L0 = mm_.vertex(m).loc[s];
              std::cerr << "    node " << m << " boundary " << nd.boundary << " c " << nd.c.x << "," << nd.c.y
                        << " kind " << int(mm_.kind(m)) << " locA " << L0.second[0] << " " << L0.second[1] << " " << L0.second[2]
                        << " nsup " << nd.nsup << " tcoef " << nd.tcoef << " on_spoke " << nd.on_spoke << std::endl;
            } else
              std::cerr << "    ref " << m << " not a node" << std::endl;
      for (const auto& e : uo)
        if (!un.count(e))
          for (int m : {e.first, e.second})
            if (local.count(m)) {
              const Node& nd = nodes[local[m]];
              std::cerr << "    old node " << m << " boundary " << nd.boundary << " c " << nd.c.x << "," << nd.c.y
                        << " kind " << int(mm_.kind(m)) << " nsup " << nd.nsup << std::endl;
            }
#endif
      return split_fail(23);
    }
    if (!(std::abs(area_new[s] - area_faces) <= 1e-9 * area_faces) ||
        !(std::abs(area_new[o] - area_old_o) <= 1e-9 * area_old_o))
      return split_fail(24);
  }
  if (split_dry_run_) { // a candidate of split_vertex(s, t, v, fixed): checked, not committed
    split_dry_energy_ = e_new;
    return true;
  }
  // commit
  std::set<int> referenced;
  for (const auto& tr : P.tris)
    for (int r : tr)
      if (r >= 0)
        referenced.insert(r);
  for (const Node& nd : nodes)
    if (nd.boundary && !referenced.count(nd.meta))
      return split_fail(25); // cannot happen: boundary nodes are never removed
  for (int tr : old_tris)
    mm_.remove_triangle(tr);
  for (const auto& u : P.unset)
    mm_.set_mesh_vertex(u.first, u.second, -1);
  for (const Node& nd : nodes)
    if (nd.meta >= 0 && !referenced.count(nd.meta))
      mm_.remove_vertex(nd.meta);
  for (const auto& mvd : P.moved)
    if (referenced.count(mvd.first))
      mm_.vertex(mvd.first).loc[s] = mvd.second;
  std::vector<char> used(P.added.size(), 0);
  for (const auto& tr : P.tris)
    for (int r : tr)
      if (r < 0)
        used[-1 - r] = 1;
  std::vector<int> id(P.added.size(), -1);
  for (std::size_t j = 0; j < P.added.size(); ++j)
    if (used[j] || j < n_placed)
      id[j] = mm_.add_vertex(P.added[j]);
  for (std::size_t q = 0; q < P.tris.size(); ++q) {
    std::array<int, 3> vv;
    for (int j = 0; j < 3; ++j)
      vv[j] = P.tris[q][j] >= 0 ? P.tris[q][j] : id[-1 - P.tris[q][j]];
    mm_.add_triangle(vv, P.hosts[q][0], P.hosts[q][1]);
  }
  mm_.update_faces(s, old_faces, new_faces);
  stats_.ear_tau_splits += ear_split;
  return true;
}

} // namespace internal
} // namespace Surface_mesh_cross_parameterization
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_CROSS_PARAMETERIZATION_INTERNAL_VERTEX_OPTIMIZER_SPLIT_H
