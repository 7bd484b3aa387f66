// Copyright (c) 2026 The Advancing_front_meshing project.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s): The Advancing_front_meshing team

#ifndef CGAL_SURFACE_MESH_CROSS_PARAMETERIZATION_INTERNAL_META_MESH_H
#define CGAL_SURFACE_MESH_CROSS_PARAMETERIZATION_INTERNAL_META_MESH_H

#include <CGAL/Surface_mesh_cross_parameterization/Certificate_report.h>
#include <CGAL/Surface_mesh_cross_parameterization/Cross_parameterization_error.h>
#include <CGAL/Surface_mesh_cross_parameterization/internal/Stretch_metric.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Kernel_traits.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/iterator.h>

#include <algorithm>
#include <array>
#include <limits>
#include <cmath>
#include <cstddef>
#include <functional>
#include <map>
#include <unordered_map>
#include <utility>
#include <vector>

namespace CGAL {
namespace Surface_mesh_cross_parameterization {

namespace internal {

// The meta-mesh (mutual tessellation) of two closed triangle meshes M[0], M[1] (Section 3.2),
// stored triangulated: every meta vertex has a location on both meshes (a PMP Face_location:
// barycentric coordinates w.r.t. source(halfedge(f)), target(halfedge(f)),
// target(next(halfedge(f)))), every meta triangle lies in one host face of each mesh and the
// map is linear on it. Points on a mesh edge (vertex) have exactly one (two) zero coordinates;
// all decisions on locations are exact on these doubles.
template <class TriangleMesh>
class Meta_mesh {
public:
  typedef TriangleMesh Mesh;
  typedef typename Mesh::Point Point_3;
  typedef typename Kernel_traits<Point_3>::Kernel K;
  typedef typename boost::graph_traits<Mesh>::vertex_descriptor vertex_descriptor;
  typedef typename boost::graph_traits<Mesh>::halfedge_descriptor halfedge_descriptor;
  typedef typename boost::graph_traits<Mesh>::face_descriptor face_descriptor;
  typedef typename boost::graph_traits<Mesh>::edge_descriptor edge_descriptor;
  typedef std::array<double, 3> Bary;
  typedef std::pair<face_descriptor, Bary> Location; // = PMP::Face_location<Mesh, double>

  struct Vertex {
    Location loc[2];
    int mesh_vertex[2] = {-1, -1}; // index of the vertex of M[s] it is, or -1
    bool alive = true;
  };
  struct Triangle {
    std::array<int, 3> v;
    face_descriptor host[2];
    bool alive = true;
  };

  Meta_mesh(const Mesh& m1, const Mesh& m2) {
    m_[0] = &m1;
    m_[1] = &m2;
    for (int s = 0; s < 2; ++s) {
      in_host_[s].assign(num_faces(*m_[s]) + 1, {});
      stamp_[s].assign(num_faces(*m_[s]) + 1, 0);
      vertex_of_[s].assign(num_vertices(*m_[s]), -1);
      area_[s] = 0;
      for (face_descriptor f : faces(*m_[s]))
        area_[s] += face_area(s, f);
      cone_[s].assign(num_vertices(*m_[s]), 0.);
      cached_[s].assign(num_faces(*m_[s]), {});
      for (face_descriptor f : faces(*m_[s])) {
        auto c = corners(s, f);
        cached_[s][std::size_t(f)] = c;
        for (int i = 0; i < 3; ++i)
          cone_[s][c[i]] += angle(point(s, c[i]), point(s, c[(i + 1) % 3]),
                                  point(s, c[(i + 2) % 3]));
      }
    }
  }

  // ---------------------------------------------------------------- growing meshes
  // The meshes may be refined in place by vertex splits (Progressive_mesh::Refiner); the corners
  // of every face as the meta-mesh last saw them are cached, so that the locations stored in
  // faces changed by a split can still be interpreted (see Vertex_optimizer::split_vertex).
  const std::array<vertex_descriptor, 3>& cached_corners(int s, face_descriptor f) const {
    return cached_[s][std::size_t(f)];
  }
  double cached_face_area(int s, face_descriptor f) const {
    const auto& c = cached_corners(s, f);
    return std::sqrt(CGAL::to_double(
        K().compute_squared_area_3_object()(point(s, c[0]), point(s, c[1]), point(s, c[2]))));
  }
  /// grows the per-face and per-vertex arrays to the current size of M[s]
  void grow(int s) {
    const std::size_t nf = num_faces(*m_[s]) + 1, nv = num_vertices(*m_[s]);
    if (in_host_[s].size() < nf)
      in_host_[s].resize(nf);
    if (stamp_[s].size() < nf)
      stamp_[s].resize(nf, 0);
    if (cached_[s].size() < nf)
      cached_[s].resize(nf);
    if (vertex_of_[s].size() < nv)
      vertex_of_[s].resize(nv, -1);
    if (cone_[s].size() < nv)
      cone_[s].resize(nv, 0.);
  }
  /// after a split: the faces `changed` of M[s] have new corners (old ones in the cache);
  /// updates the cache, the mesh area and the cone angles of the vertices involved
  void update_faces(int s, const std::vector<face_descriptor>& old_faces,
                    const std::vector<face_descriptor>& new_faces) {
    grow(s);
    std::vector<vertex_descriptor> vs;
    for (face_descriptor f : old_faces)
      area_[s] -= cached_face_area(s, f);
    for (face_descriptor f : new_faces) {
      cached_[s][std::size_t(f)] = corners(s, f);
      area_[s] += face_area(s, f);
      for (vertex_descriptor v : corners(s, f))
        vs.push_back(v);
    }
    std::sort(vs.begin(), vs.end());
    vs.erase(std::unique(vs.begin(), vs.end()), vs.end());
    for (vertex_descriptor v : vs) {
      double a = 0;
      for (face_descriptor f : faces_around_target(halfedge(v, *m_[s]), *m_[s])) {
        if (f == boost::graph_traits<Mesh>::null_face())
          continue;
        auto c = corners(s, f);
        int i = 0;
        while (c[i] != v)
          ++i;
        a += angle(point(s, c[i]), point(s, c[(i + 1) % 3]), point(s, c[(i + 2) % 3]));
      }
      cone_[s][v] = a;
    }
  }

  const Mesh& mesh(int s) const { return *m_[s]; }
  double mesh_area(int s) const { return area_[s]; }

  // ---------------------------------------------------------------- kept path constraints
  /// the edges of M[s] on a path constraint kept during the optimization: `kept(e)` for a
  /// current edge of M[s] (evaluated when needed: the mesh may grow by splits)
  void set_kept_path_edges(int s, std::function<bool(edge_descriptor)> kept) {
    kept_[s] = std::move(kept);
  }
  bool has_kept_paths() const { return kept_[0] || kept_[1]; }
  /// is the edge of `h` on a kept path constraint of M[s]?
  bool is_kept_edge(int s, halfedge_descriptor h) const {
    return kept_[s] && kept_[s](edge(h, *m_[s]));
  }
  /// the vertices joined to `v` by kept edges of M[s]
  std::vector<vertex_descriptor> kept_neighbours(int s, vertex_descriptor v) const {
    std::vector<vertex_descriptor> r;
    if (kept_[s])
      for (halfedge_descriptor h : halfedges_around_source(v, *m_[s]))
        if (kept_[s](edge(h, *m_[s])))
          r.push_back(target(h, *m_[s]));
    return r;
  }

  // ---------------------------------------------------------------- mesh helpers
  std::array<vertex_descriptor, 3> corners(int s, face_descriptor f) const {
    halfedge_descriptor h = halfedge(f, *m_[s]);
    return {source(h, *m_[s]), target(h, *m_[s]), target(next(h, *m_[s]), *m_[s])};
  }
  const Point_3& point(int s, vertex_descriptor v) const { return m_[s]->point(v); }
  double face_area(int s, face_descriptor f) const {
    auto c = corners(s, f);
    return std::sqrt(CGAL::to_double(
               K().compute_squared_area_3_object()(point(s, c[0]), point(s, c[1]), point(s, c[2]))));
  }
  static double angle(const Point_3& at, const Point_3& a, const Point_3& b) {
    const double ux = a.x() - at.x(), uy = a.y() - at.y(), uz = a.z() - at.z();
    const double vx = b.x() - at.x(), vy = b.y() - at.y(), vz = b.z() - at.z();
    const double cx = uy * vz - uz * vy, cy = uz * vx - ux * vz, cz = ux * vy - uy * vx;
    return std::atan2(std::sqrt(cx * cx + cy * cy + cz * cz), ux * vx + uy * vy + uz * vz);
  }
  double cone_angle(int s, vertex_descriptor v) const { return cone_[s][v]; }

  // ---------------------------------------------------------------- locations
  Location vertex_location(int s, vertex_descriptor v) const {
    face_descriptor f = face(halfedge(v, *m_[s]), *m_[s]);
    if (f == boost::graph_traits<Mesh>::null_face())
      f = face(opposite(halfedge(v, *m_[s]), *m_[s]), *m_[s]);
    auto c = corners(s, f);
    Bary b = {0, 0, 0};
    for (int i = 0; i < 3; ++i)
      if (c[i] == v)
        b[i] = 1;
    return {f, b};
  }
  static int support_size(const Bary& b) { return (b[0] != 0) + (b[1] != 0) + (b[2] != 0); }
  // the mesh vertex a location with one non-zero coordinate is
  vertex_descriptor location_vertex(int s, const Location& l) const {
    auto c = corners(s, l.first);
    for (int i = 0; i < 3; ++i)
      if (l.second[i] != 0)
        return c[i];
    return vertex_descriptor();
  }
  /// expresses `l` in the face `g` (which must contain the support of `l`); false if it does not
  bool to_face(int s, const Location& l, face_descriptor g, Bary& out) const {
    if (l.first == g) {
      out = l.second;
      return true;
    }
    auto cf = corners(s, l.first), cg = corners(s, g);
    out = {0, 0, 0};
    for (int i = 0; i < 3; ++i) {
      if (l.second[i] == 0)
        continue;
      int j = 0;
      while (j < 3 && cg[j] != cf[i])
        ++j;
      if (j == 3)
        return false;
      out[j] = l.second[i];
    }
    return true;
  }
  Point_3 position(int s, const Location& l) const {
    auto c = corners(s, l.first);
    const Bary& b = l.second;
    const double w = b[0] + b[1] + b[2];
    double x = 0, y = 0, z = 0;
    for (int i = 0; i < 3; ++i) {
      const Point_3& p = point(s, c[i]);
      x += b[i] * p.x();
      y += b[i] * p.y();
      z += b[i] * p.z();
    }
    return Point_3(x / w, y / w, z / w);
  }
  Point_3 position(int s, int meta_vertex) const { return position(s, V_[meta_vertex].loc[s]); }

  /// exact: are the three homogeneous barycentric points strictly counterclockwise?
  static bool positive(const Bary& a, const Bary& b, const Bary& c) {
    typedef Exact_predicates_inexact_constructions_kernel EK; // filtered exact on doubles
    typedef EK::Point_3 P;
    return EK().orientation_3_object()(P(0, 0, 0), P(a[0], a[1], a[2]), P(b[0], b[1], b[2]),
                                       P(c[0], c[1], c[2])) == CGAL::POSITIVE;
  }

  // ---------------------------------------------------------------- storage
  std::size_t vertex_capacity() const { return V_.size(); }
  std::size_t triangle_capacity() const { return T_.size(); }
  const Vertex& vertex(int i) const { return V_[i]; }
  Vertex& vertex(int i) { return V_[i]; }
  const Triangle& triangle(int t) const { return T_[t]; }
  /// a counter increased by every change of the meta triangles, and its value at the last
  /// change of those hosted by the face `f` of M[s] (0: never changed)
  unsigned long long change_clock() const { return clock_; }
  unsigned long long face_stamp(int s, face_descriptor f) const {
    return std::size_t(f) < stamp_[s].size() ? stamp_[s][std::size_t(f)] : clock_ + 1;
  }
  const std::vector<int>& triangles_in_host(int s, face_descriptor f) const {
    return in_host_[s][std::size_t(f)];
  }
  int meta_vertex_of(int s, vertex_descriptor v) const { return vertex_of_[s][std::size_t(v)]; }
  std::size_t number_of_vertices() const { return V_.size() - free_v_.size(); }
  std::size_t number_of_triangles() const { return T_.size() - free_t_.size(); }

  int add_vertex(const Vertex& v) {
    int i;
    if (!free_v_.empty()) {
      i = free_v_.back();
      free_v_.pop_back();
      V_[i] = v;
    } else {
      i = int(V_.size());
      V_.push_back(v);
    }
    V_[i].alive = true;
    for (int s = 0; s < 2; ++s)
      if (v.mesh_vertex[s] >= 0)
        vertex_of_[s][v.mesh_vertex[s]] = i;
    return i;
  }
  void remove_vertex(int i) {
    for (int s = 0; s < 2; ++s)
      if (V_[i].mesh_vertex[s] >= 0 && vertex_of_[s][V_[i].mesh_vertex[s]] == i)
        vertex_of_[s][V_[i].mesh_vertex[s]] = -1;
    V_[i].alive = false;
    free_v_.push_back(i);
  }
  void set_mesh_vertex(int i, int s, int mv) {
    if (V_[i].mesh_vertex[s] >= 0 && vertex_of_[s][V_[i].mesh_vertex[s]] == i)
      vertex_of_[s][V_[i].mesh_vertex[s]] = -1;
    V_[i].mesh_vertex[s] = mv;
    if (mv >= 0)
      vertex_of_[s][mv] = i;
  }
  int add_triangle(const std::array<int, 3>& v, face_descriptor h0, face_descriptor h1) {
    int t;
    if (!free_t_.empty()) {
      t = free_t_.back();
      free_t_.pop_back();
    } else {
      t = int(T_.size());
      T_.push_back(Triangle());
    }
    T_[t].v = v;
    T_[t].host[0] = h0;
    T_[t].host[1] = h1;
    T_[t].alive = true;
    in_host_[0][std::size_t(h0)].push_back(t);
    stamp_[0][std::size_t(h0)] = stamp_[1][std::size_t(h1)] = ++clock_;
    in_host_[1][std::size_t(h1)].push_back(t);
    return t;
  }
  void remove_triangle(int t) {
    for (int s = 0; s < 2; ++s) {
      auto& l = in_host_[s][std::size_t(T_[t].host[s])];
      for (std::size_t k = 0; k < l.size(); ++k)
        if (l[k] == t) {
          l[k] = l.back();
          l.pop_back();
          break;
        }
    }
    T_[t].alive = false;
    stamp_[0][std::size_t(T_[t].host[0])] = stamp_[1][std::size_t(T_[t].host[1])] = ++clock_;
    free_t_.push_back(t);
  }

  Meta_vertex_kind kind(int i) const {
    const Vertex& v = V_[i];
    if (v.mesh_vertex[0] >= 0 && v.mesh_vertex[1] >= 0)
      return Meta_vertex_kind::COINCIDENT;
    if (v.mesh_vertex[0] >= 0)
      return Meta_vertex_kind::MESH_1_VERTEX;
    if (v.mesh_vertex[1] >= 0)
      return Meta_vertex_kind::MESH_2_VERTEX;
    const int n0 = support_size(v.loc[0].second), n1 = support_size(v.loc[1].second);
    if (n0 == 2 && n1 == 2)
      return Meta_vertex_kind::CROSSING;
    if (n0 == 3 && n1 == 3)
      return Meta_vertex_kind::STEINER;
    return Meta_vertex_kind::KINK;
  }

  // ---------------------------------------------------------------- initialization
  /// the trivial map between two meshes with identical connectivity (same vertex and face
  /// indices, same corner order): every vertex and face to its counterpart.
  void initialize_identical_connectivity() {
    const Mesh &a = *m_[0], &b = *m_[1];
    if (num_vertices(a) != num_vertices(b) || num_faces(a) != num_faces(b) ||
        a.number_of_removed_vertices() != 0 || b.number_of_removed_vertices() != 0 ||
        a.number_of_removed_faces() != 0 || b.number_of_removed_faces() != 0)
      throw Cross_parameterization_error(Error_code::INVALID_MESH,
                                         "meshes do not have identical connectivity");
    for (face_descriptor f : faces(a)) {
      auto ca = corners(0, f), cb = corners(1, f);
      // same vertex set in the same cyclic order
      int k = 0;
      while (k < 3 && cb[k] != ca[0])
        ++k;
      if (k == 3 || cb[(k + 1) % 3] != ca[1] || cb[(k + 2) % 3] != ca[2])
        throw Cross_parameterization_error(Error_code::INVALID_MESH,
                                           "meshes do not have identical connectivity");
    }
    for (vertex_descriptor v : vertices(a)) {
      Vertex mv;
      mv.loc[0] = vertex_location(0, v);
      mv.loc[1] = vertex_location(1, v);
      mv.mesh_vertex[0] = mv.mesh_vertex[1] = int(v);
      add_vertex(mv);
    }
    for (face_descriptor f : faces(a)) {
      auto c = corners(0, f);
      add_triangle({vertex_of_[0][c[0]], vertex_of_[0][c[1]], vertex_of_[0][c[2]]}, f, f);
    }
  }

  // ---------------------------------------------------------------- distortion
  // Distortion of the linear piece with barycentric coordinates b[s][k] (k-th vertex) in the
  // host faces h[s]. The edge vectors are assembled from differences of barycentric
  // coordinates (exact for nearby points) times the host's edge vectors, so the Jacobian of
  // the stored map is accurate even on tiny pieces (differences of 3D positions would not be).
  Triangle_distortion distortion(const std::array<Bary, 3> (&b)[2], const face_descriptor (&h)[2]) const {
    double F[2][4];
    for (int s = 0; s < 2; ++s) {
      auto c = corners(s, h[s]);
      const Point_3 &p0 = point(s, c[0]), &p1 = point(s, c[1]), &p2 = point(s, c[2]);
      const double e1[3] = {p1.x() - p0.x(), p1.y() - p0.y(), p1.z() - p0.z()};
      const double e2[3] = {p2.x() - p0.x(), p2.y() - p0.y(), p2.z() - p0.z()};
      Bary n[3];
      for (int k = 0; k < 3; ++k) {
        const double w = b[s][k][0] + b[s][k][1] + b[s][k][2];
        n[k] = {b[s][k][0] / w, b[s][k][1] / w, b[s][k][2] / w};
      }
      double u[3], v[3];
      for (int j = 0; j < 3; ++j) {
        u[j] = (n[1][1] - n[0][1]) * e1[j] + (n[1][2] - n[0][2]) * e2[j];
        v[j] = (n[2][1] - n[0][1]) * e1[j] + (n[2][2] - n[0][2]) * e2[j];
      }
      F[s][0] = u[0] * u[0] + u[1] * u[1] + u[2] * u[2];
      F[s][1] = u[0] * v[0] + u[1] * v[1] + u[2] * v[2];
      F[s][2] = v[0] * v[0] + v[1] * v[1] + v[2] * v[2];
      const double cx = u[1] * v[2] - u[2] * v[1], cy = u[2] * v[0] - u[0] * v[2],
                   cz = u[0] * v[1] - u[1] * v[0];
      F[s][3] = cx * cx + cy * cy + cz * cz; // det of the form, without cancellation
    }
    return distortion_from_forms(F[0][0], F[0][1], F[0][2], F[0][3], F[1][0], F[1][1], F[1][2],
                                 F[1][3], 0.5);
  }
  Triangle_distortion distortion(int t) const {
    const Triangle& T = T_[t];
    std::array<Bary, 3> b[2];
    face_descriptor h[2] = {T.host[0], T.host[1]};
    for (int s = 0; s < 2; ++s)
      for (int k = 0; k < 3; ++k)
        if (!to_face(s, V_[T.v[k]].loc[s], h[s], b[s][k]))
          return Triangle_distortion();
    return distortion(b, h);
  }
  Stretch_accumulator total_distortion() const {
    Stretch_accumulator acc(area_[0], area_[1]);
    for (std::size_t t = 0; t < T_.size(); ++t)
      if (T_[t].alive)
        acc.add(distortion(int(t)));
    return acc;
  }
  double l2_squared(int t) const { return symmetric_l2_squared(distortion(t), area_[0], area_[1]); }

  // ---------------------------------------------------------------- queries
  /// the image on M[1-s] of the point `l` of M[s]
  Location map(int s, const Location& l) const {
    const int o = 1 - s;
    const auto& list = in_host_[s][std::size_t(l.first)];
    const double wq = l.second[0] + l.second[1] + l.second[2];
    Bary q = {l.second[0] / wq, l.second[1] / wq, l.second[2] / wq};
    int best = -1;
    double best_min = -std::numeric_limits<double>::infinity();
    std::array<double, 3> best_lambda = {0, 0, 0};
    for (int t : list) {
      std::array<Bary, 3> b;
      for (int k = 0; k < 3; ++k) {
        to_face(s, V_[T_[t].v[k]].loc[s], l.first, b[k]);
        const double w = b[k][0] + b[k][1] + b[k][2];
        for (double& x : b[k])
          x /= w;
      }
      const double d = det(b[0], b[1], b[2]);
      if (!(d > 0))
        continue;
      std::array<double, 3> lam = {det(q, b[1], b[2]) / d, det(b[0], q, b[2]) / d,
                                   det(b[0], b[1], q) / d};
      const double mn = std::min(lam[0], std::min(lam[1], lam[2]));
      if (mn > best_min) {
        best_min = mn;
        best = t;
        best_lambda = lam;
      }
      if (mn >= 0)
        break;
    }
    if (best < 0)
      throw Cross_parameterization_error(Error_code::INVALID_PARAMETER,
                                         "location is not covered by the map");
    for (double& x : best_lambda)
      x = std::max(0., x);
    const double sl = best_lambda[0] + best_lambda[1] + best_lambda[2];
    const face_descriptor g = T_[best].host[o];
    Bary r = {0, 0, 0};
    for (int k = 0; k < 3; ++k) {
      Bary b;
      to_face(o, V_[T_[best].v[k]].loc[o], g, b);
      const double w = b[0] + b[1] + b[2];
      for (int j = 0; j < 3; ++j)
        r[j] += best_lambda[k] / sl * b[j] / w;
    }
    return {g, r};
  }
  static double det(const Bary& a, const Bary& b, const Bary& c) {
    return a[0] * (b[1] * c[2] - b[2] * c[1]) - a[1] * (b[0] * c[2] - b[2] * c[0]) +
           a[2] * (b[0] * c[1] - b[1] * c[0]);
  }

  // ---------------------------------------------------------------- export
  /// the meta-mesh embedded on M[0] and on M[1] (same vertex order, same faces), and the kind
  /// of each vertex. Returns the meta vertex index of each exported vertex.
  std::vector<int> export_meshes(Mesh& on1, Mesh& on2, std::vector<Meta_vertex_kind>* kinds) const {
    on1.clear();
    on2.clear();
    std::vector<int> idx(V_.size(), -1), back;
    for (std::size_t i = 0; i < V_.size(); ++i)
      if (V_[i].alive) {
        idx[i] = int(back.size());
        back.push_back(int(i));
        on1.add_vertex(position(0, int(i)));
        on2.add_vertex(position(1, int(i)));
        if (kinds)
          kinds->push_back(kind(int(i)));
      }
    typedef typename Mesh::Vertex_index VI;
    for (const Triangle& T : T_)
      if (T.alive) {
        on1.add_face(VI(idx[T.v[0]]), VI(idx[T.v[1]]), VI(idx[T.v[2]]));
        on2.add_face(VI(idx[T.v[0]]), VI(idx[T.v[1]]), VI(idx[T.v[2]]));
      }
    return back;
  }

  // ---------------------------------------------------------------- certificate
  /// the orientation of triangle t in its host face of M[s]; false also if a vertex is not in
  /// the closure of the host face
  bool is_positive_in_host(int t, int s, bool* outside = nullptr) const {
    std::array<Bary, 3> b;
    for (int k = 0; k < 3; ++k)
      if (!to_face(s, V_[T_[t].v[k]].loc[s], T_[t].host[s], b[k])) {
        if (outside)
          *outside = true;
        return false;
      }
    return positive(b[0], b[1], b[2]);
  }

  // corner angles and area of triangle t on M[s], from differences of barycentric
  // coordinates in the host face (accurate on tiny triangles)
  void corner_angles(int t, int s, double (&ang)[3], double& area) const {
    const face_descriptor h = T_[t].host[s];
    auto c = corners(s, h);
    const Point_3 &p0 = point(s, c[0]), &p1 = point(s, c[1]), &p2 = point(s, c[2]);
    const double e1[3] = {p1.x() - p0.x(), p1.y() - p0.y(), p1.z() - p0.z()};
    const double e2[3] = {p2.x() - p0.x(), p2.y() - p0.y(), p2.z() - p0.z()};
    Bary n[3];
    for (int k = 0; k < 3; ++k) {
      Bary b = {0, 0, 0};
      to_face(s, V_[T_[t].v[k]].loc[s], h, b);
      const double w = b[0] + b[1] + b[2];
      n[k] = {b[0] / w, b[1] / w, b[2] / w};
    }
    auto vec = [&](int from, int to, double (&d)[3]) {
      const double d1 = n[to][1] - n[from][1], d2 = n[to][2] - n[from][2];
      for (int j = 0; j < 3; ++j)
        d[j] = d1 * e1[j] + d2 * e2[j];
    };
    for (int k = 0; k < 3; ++k) {
      double u[3], v[3];
      vec(k, (k + 1) % 3, u);
      vec(k, (k + 2) % 3, v);
      const double cx = u[1] * v[2] - u[2] * v[1], cy = u[2] * v[0] - u[0] * v[2],
                   cz = u[0] * v[1] - u[1] * v[0];
      const double cr = std::sqrt(cx * cx + cy * cy + cz * cz);
      ang[k] = std::atan2(cr, u[0] * v[0] + u[1] * v[1] + u[2] * v[2]);
      if (k == 0)
        area = cr / 2;
    }
  }

  /// does the directed meta edge (a, b) of a triangle hosted by `f` lie on a boundary edge of
  /// M[s] (both endpoints exactly on an edge of `f` whose other side has no face)?
  bool is_on_mesh_boundary(int s, int a, int b, face_descriptor f) const {
    Bary ba, bb;
    if (!to_face(s, V_[a].loc[s], f, ba) || !to_face(s, V_[b].loc[s], f, bb))
      return false;
    for (int j = 0; j < 3; ++j) {
      if (ba[j] != 0 || bb[j] != 0)
        continue;
      const halfedge_descriptor h0 = halfedge(f, *m_[s]);
      const halfedge_descriptor h = j == 0 ? next(h0, *m_[s]) : j == 1 ? prev(h0, *m_[s]) : h0;
      if (is_border(opposite(h, *m_[s]), *m_[s]))
        return true;
    }
    return false;
  }

  Certificate_report certify() const {
    Certificate_report r;
    std::map<std::pair<int, int>, std::pair<int, int>> dir; // directed edge -> (count, triangle)
    std::vector<std::vector<std::pair<int, int>>> link(V_.size());
    std::vector<double> angle_sum[2] = {std::vector<double>(V_.size(), 0.),
                                        std::vector<double>(V_.size(), 0.)};
    std::vector<double> host_area[2] = {std::vector<double>(num_faces(*m_[0]), 0.),
                                        std::vector<double>(num_faces(*m_[1]), 0.)};
    for (std::size_t t = 0; t < T_.size(); ++t) {
      if (!T_[t].alive)
        continue;
      ++r.meta_triangles;
      const auto& v = T_[t].v;
      for (int s = 0; s < 2; ++s) {
        bool outside = false;
        if (!is_positive_in_host(int(t), s, &outside)) {
          if (outside)
            ++r.outside_host[s];
          else
            ++r.flipped_triangles[s];
        }
        double ang[3], area;
        corner_angles(int(t), s, ang, area);
        for (int k = 0; k < 3; ++k)
          angle_sum[s][v[k]] += ang[k];
        host_area[s][std::size_t(T_[t].host[s])] += area;
      }
      for (int k = 0; k < 3; ++k) {
        auto& d = dir[{v[k], v[(k + 1) % 3]}];
        ++d.first;
        d.second = int(t);
        link[v[k]].push_back({v[(k + 1) % 3], v[(k + 2) % 3]});
      }
    }
    std::vector<char> on_boundary(V_.size(), 0);
    for (const auto& e : dir) {
      auto it = dir.find({e.first.second, e.first.first});
      if (e.first.first < e.first.second || it == dir.end())
        ++r.meta_edges;
      if (e.second.first != 1 || (it != dir.end() && it->second.first != 1)) {
        ++r.non_manifold_edges;
      } else if (it == dir.end()) {
        // a boundary edge of the meta-mesh: on a boundary edge of both meshes
        ++r.boundary_meta_edges;
        on_boundary[e.first.first] = on_boundary[e.first.second] = 1;
        for (int s = 0; s < 2; ++s)
          if (!is_on_mesh_boundary(s, e.first.first, e.first.second, T_[e.second.second].host[s]))
            ++r.off_boundary_edges[s];
      }
    }
    std::vector<int> count[2] = {std::vector<int>(num_vertices(*m_[0]), 0),
                                 std::vector<int>(num_vertices(*m_[1]), 0)};
    for (std::size_t i = 0; i < V_.size(); ++i) {
      if (!V_[i].alive)
        continue;
      ++r.meta_vertices;
      // link: one cycle (one path at a boundary vertex)
      const auto& L = link[i];
      bool ok = !L.empty();
      if (ok) {
        std::unordered_map<int, int> nxt;
        std::unordered_map<int, int> in_degree;
        for (const auto& e : L) {
          if (!nxt.insert(e).second)
            ok = false;
          ++in_degree[e.second];
        }
        int x = L[0].first;
        if (on_boundary[i]) { // start at the only link vertex that is no edge's target
          int starts = 0;
          for (const auto& e : L)
            if (!in_degree.count(e.first)) {
              x = e.first;
              ++starts;
            }
          if (starts != 1)
            ok = false;
        }
        // walk the cycle (path) from x: exactly |L| steps back to x (to the path's end)
        const int x0 = x;
        std::size_t steps = 0;
        while (ok && steps < L.size()) {
          auto it = nxt.find(x);
          if (it == nxt.end())
            break;
          x = it->second;
          ++steps;
          if (!on_boundary[i] && x == x0)
            break;
        }
        if (steps != L.size() || (on_boundary[i] ? nxt.count(x) != 0 : x != x0))
          ok = false;
      }
      if (!ok)
        ++r.bad_vertex_links;
      for (int s = 0; s < 2; ++s) {
        const Location& l = V_[i].loc[s];
        double cone = on_boundary[i] ? CGAL_PI : 2 * CGAL_PI; // inside a face or an edge
        if (support_size(l.second) == 1)
          cone = cone_[s][location_vertex(s, l)];
        else if (on_boundary[i] && support_size(l.second) == 3)
          cone = 0; // a boundary vertex inside a face: always a failure
        if (std::abs(angle_sum[s][i] - cone) > 1e-6 * cone) {
          ++r.bad_angle_sums[s];
        }
        const int mv = V_[i].mesh_vertex[s];
        if (mv >= 0) {
          ++count[s][mv];
          if (support_size(l.second) != 1 || location_vertex(s, l) != vertex_descriptor(mv))
            ++count[s][mv]; // not at its own vertex: counted as a failure
        }
      }
    }
    for (int s = 0; s < 2; ++s) {
      for (int c : count[s])
        if (c != 1)
          ++r.missing_mesh_vertices[s];
      double sum = 0;
      for (face_descriptor f : faces(*m_[s])) {
        const double a = face_area(s, f), h = host_area[s][std::size_t(f)];
        sum += h;
        if (std::abs(a - h) > 1e-9 * std::max(a, 1e-300) + 1e-12 * area_[s] / num_faces(*m_[s]))
          ++r.bad_host_faces[s];
      }
      r.area_relative_error[s] = std::abs(sum - area_[s]) / area_[s];
    }
    return r;
  }

private:
  const Mesh* m_[2];
  double area_[2];
  std::vector<double> cone_[2];
  std::vector<std::array<vertex_descriptor, 3>> cached_[2];
  std::vector<Vertex> V_;
  std::vector<Triangle> T_;
  std::vector<int> free_v_, free_t_;
  std::vector<std::vector<int>> in_host_[2];
  std::vector<unsigned long long> stamp_[2];
  unsigned long long clock_ = 0;
  std::vector<int> vertex_of_[2];
  std::function<bool(edge_descriptor)> kept_[2];
};

} // namespace internal
} // namespace Surface_mesh_cross_parameterization
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_CROSS_PARAMETERIZATION_INTERNAL_META_MESH_H
