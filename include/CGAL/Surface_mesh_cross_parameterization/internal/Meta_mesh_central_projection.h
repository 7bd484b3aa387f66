// Copyright (c) 2026 The Advancing_front_meshing project.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s): The Advancing_front_meshing team

#ifndef CGAL_SURFACE_MESH_CROSS_PARAMETERIZATION_INTERNAL_META_MESH_CENTRAL_PROJECTION_H
#define CGAL_SURFACE_MESH_CROSS_PARAMETERIZATION_INTERNAL_META_MESH_CENTRAL_PROJECTION_H

#include <CGAL/Surface_mesh_cross_parameterization/internal/Meta_mesh.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <vector>

namespace CGAL {
namespace Surface_mesh_cross_parameterization {
namespace internal {

// The meta-mesh of the map between two meshes that are star-shaped w.r.t. the origin (e.g.
// two triangulations of the unit sphere), each point mapped to the point of the other mesh on
// the same ray (central projection). The overlay is computed face pair by face pair: the cell
// f1 n f2 is bounded by planes through the origin, its vertices are the vertices of one face
// strictly inside the other (cone of) face and the proper crossings of their edges; all these
// decisions are exact (orientation of (O, a, b, c) on the input doubles). The meshes must be in
// general position (no vertex of one on a plane of an edge of the other): a throw otherwise.
template <class Mesh>
void initialize_by_central_projection(Meta_mesh<Mesh>& mm) {
  typedef Meta_mesh<Mesh> MM;
  typedef typename MM::face_descriptor face_descriptor;
  typedef typename MM::vertex_descriptor vertex_descriptor;
  typedef typename MM::Bary Bary;
  typedef typename MM::Point_3 Point_3;
  typedef Exact_predicates_inexact_constructions_kernel EK;
  typedef EK::Point_3 P;
  struct V3 {
    double x, y, z;
  };
  auto vec = [&](int s, vertex_descriptor v) {
    const Point_3& p = mm.point(s, v);
    return V3{CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z())};
  };
  auto cross = [](const V3& a, const V3& b) {
    return V3{a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
  };
  auto dot = [](const V3& a, const V3& b) { return a.x * b.x + a.y * b.y + a.z * b.z; };
  auto orient = [](const V3& a, const V3& b, const V3& c) {
    return EK().orientation_3_object()(P(0, 0, 0), P(a.x, a.y, a.z), P(b.x, b.y, b.z),
                                       P(c.x, c.y, c.z));
  };
  auto degenerate = []() {
    throw Cross_parameterization_error(Error_code::INVALID_MESH,
                                       "central projection: meshes not in general position");
  };
  // caps bounding each face
  struct Cap {
    V3 c;
    double r;
  };
  std::vector<Cap> caps[2];
  for (int s = 0; s < 2; ++s)
    for (face_descriptor f : faces(mm.mesh(s))) {
      auto c = mm.corners(s, f);
      V3 a = vec(s, c[0]), b = vec(s, c[1]), d = vec(s, c[2]);
      V3 m{a.x + b.x + d.x, a.y + b.y + d.y, a.z + b.z + d.z};
      const double n = std::sqrt(dot(m, m));
      m = V3{m.x / n, m.y / n, m.z / n};
      double r = 0;
      for (const V3& x : {a, b, d})
        r = std::max(r, std::acos(std::max(-1., std::min(1., dot(m, x) / std::sqrt(dot(x, x))))));
      caps[s].push_back(Cap{m, r});
    }
  std::map<std::array<long, 3>, int> id;
  // location on mesh s of the direction x inside (the cone of) face f
  auto in_face = [&](int s, face_descriptor f, const V3& x) {
    auto c = mm.corners(s, f);
    V3 p[3] = {vec(s, c[0]), vec(s, c[1]), vec(s, c[2])};
    Bary b = {dot(x, cross(p[1], p[2])), dot(x, cross(p[2], p[0])), dot(x, cross(p[0], p[1]))};
    const double w = b[0] + b[1] + b[2];
    for (double& t : b)
      t /= w;
    return b;
  };
  for (face_descriptor f1 : faces(mm.mesh(0))) {
    auto c1 = mm.corners(0, f1);
    V3 p1[3] = {vec(0, c1[0]), vec(0, c1[1]), vec(0, c1[2])};
    for (face_descriptor f2 : faces(mm.mesh(1))) {
      const Cap &k1 = caps[0][std::size_t(f1)], &k2 = caps[1][std::size_t(f2)];
      if (std::acos(std::max(-1., std::min(1., dot(k1.c, k2.c)))) > k1.r + k2.r + 1e-9)
        continue;
      auto c2 = mm.corners(1, f2);
      V3 p2[3] = {vec(1, c2[0]), vec(1, c2[1]), vec(1, c2[2])};
      struct Item {
        int meta;
        V3 dir;
      };
      std::vector<Item> cell;
      auto inside = [&](const V3 (&t)[3], const V3& x) {
        int pos = 0;
        for (int i = 0; i < 3; ++i) {
          auto o = orient(t[i], t[(i + 1) % 3], x);
          if (o == CGAL::ZERO)
            degenerate();
          pos += (o == CGAL::POSITIVE);
        }
        return pos == 3 && dot(x, t[0]) > 0;
      };
      // vertices of f1 inside f2
      for (int i = 0; i < 3; ++i)
        if (inside(p2, p1[i])) {
          std::array<long, 3> key = {0, long(c1[i]), 0};
          auto it = id.find(key);
          int m;
          if (it == id.end()) {
            typename MM::Vertex v;
            v.loc[0] = mm.vertex_location(0, c1[i]);
            v.loc[1] = {f2, in_face(1, f2, p1[i])};
            v.mesh_vertex[0] = int(c1[i]);
            m = mm.add_vertex(v);
            id[key] = m;
          } else
            m = it->second;
          cell.push_back(Item{m, p1[i]});
        }
      for (int i = 0; i < 3; ++i)
        if (inside(p1, p2[i])) {
          std::array<long, 3> key = {1, long(c2[i]), 0};
          auto it = id.find(key);
          int m;
          if (it == id.end()) {
            typename MM::Vertex v;
            v.loc[0] = {f1, in_face(0, f1, p2[i])};
            v.loc[1] = mm.vertex_location(1, c2[i]);
            v.mesh_vertex[1] = int(c2[i]);
            m = mm.add_vertex(v);
            id[key] = m;
          } else
            m = it->second;
          cell.push_back(Item{m, p2[i]});
        }
      // edge crossings
      for (int i = 0; i < 3; ++i) {
        const V3 &a0 = p1[i], &a1 = p1[(i + 1) % 3];
        for (int j = 0; j < 3; ++j) {
          const V3 &b0 = p2[j], &b1 = p2[(j + 1) % 3];
          auto o0 = orient(a0, a1, b0), o1 = orient(a0, a1, b1);
          auto o2 = orient(b0, b1, a0), o3 = orient(b0, b1, a1);
          if (o0 == CGAL::ZERO || o1 == CGAL::ZERO || o2 == CGAL::ZERO || o3 == CGAL::ZERO)
            degenerate();
          if (o0 == o1 || o2 == o3)
            continue;
          V3 n1 = cross(a0, a1), n2 = cross(b0, b1), d = cross(n1, n2);
          V3 sa{a0.x + a1.x, a0.y + a1.y, a0.z + a1.z};
          if (dot(d, sa) < 0)
            d = V3{-d.x, -d.y, -d.z};
          V3 sb{b0.x + b1.x, b0.y + b1.y, b0.z + b1.z};
          if (dot(d, sb) <= 0)
            continue; // the antipodal crossing of the great circles
          vertex_descriptor u0 = c1[i], u1 = c1[(i + 1) % 3], w0 = c2[j], w1 = c2[(j + 1) % 3];
          std::array<long, 3> key = {2, long(std::min(u0, u1)) * 0x100000L + long(std::max(u0, u1)),
                                     long(std::min(w0, w1)) * 0x100000L + long(std::max(w0, w1))};
          auto it = id.find(key);
          int m;
          if (it == id.end()) {
            // parameter along the chords
            const double n1n = dot(n1, n1), n2n = dot(n2, n2);
            const double al = dot(cross(d, a1), n1) / n1n, be = dot(cross(a0, d), n1) / n1n;
            const double ga = dot(cross(d, b1), n2) / n2n, de = dot(cross(b0, d), n2) / n2n;
            const double t = be / (al + be), u = de / (ga + de);
            typename MM::Vertex v;
            Bary b1b = {0, 0, 0}, b2b = {0, 0, 0};
            b1b[i] = 1 - t;
            b1b[(i + 1) % 3] = t;
            b2b[j] = 1 - u;
            b2b[(j + 1) % 3] = u;
            v.loc[0] = {f1, b1b};
            v.loc[1] = {f2, b2b};
            m = mm.add_vertex(v);
            id[key] = m;
          } else
            m = it->second;
          cell.push_back(Item{m, d});
        }
      }
      if (cell.size() < 3)
        continue;
      // order around the cell's center in the tangent plane of f1
      V3 ctr{0, 0, 0};
      for (auto& it : cell) {
        const double n = std::sqrt(dot(it.dir, it.dir));
        it.dir = V3{it.dir.x / n, it.dir.y / n, it.dir.z / n};
        ctr = V3{ctr.x + it.dir.x, ctr.y + it.dir.y, ctr.z + it.dir.z};
      }
      V3 ex = cross(ctr, std::abs(ctr.x) < 0.6 * std::sqrt(dot(ctr, ctr)) ? V3{1, 0, 0} : V3{0, 1, 0});
      V3 ey = cross(ctr, ex);
      std::sort(cell.begin(), cell.end(), [&](const Item& a, const Item& b) {
        return std::atan2(dot(a.dir, ey), dot(a.dir, ex)) < std::atan2(dot(b.dir, ey), dot(b.dir, ex));
      });
      // fan from the first vertex whose fan is positive on both meshes
      const std::size_t n = cell.size();
      bool done = false;
      for (std::size_t a = 0; a < n && !done; ++a) {
        std::vector<std::array<int, 3>> tris;
        bool ok = true;
        for (std::size_t k = 1; k + 1 < n && ok; ++k) {
          std::array<int, 3> t = {cell[a].meta, cell[(a + k) % n].meta, cell[(a + k + 1) % n].meta};
          for (int s = 0; s < 2 && ok; ++s) {
            const face_descriptor h = s == 0 ? f1 : f2;
            Bary b[3];
            for (int q = 0; q < 3; ++q)
              if (!mm.to_face(s, mm.vertex(t[q]).loc[s], h, b[q]))
                ok = false;
            ok = ok && MM::positive(b[0], b[1], b[2]);
          }
          tris.push_back(t);
        }
        if (ok) {
          for (const auto& t : tris)
            mm.add_triangle(t, f1, f2);
          done = true;
        }
      }
      if (!done)
        degenerate();
    }
  }
}

} // namespace internal
} // namespace Surface_mesh_cross_parameterization
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_CROSS_PARAMETERIZATION_INTERNAL_META_MESH_CENTRAL_PROJECTION_H
