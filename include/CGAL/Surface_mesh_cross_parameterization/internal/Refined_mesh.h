// Copyright (c) 2026 The Advancing_front_meshing project.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s): The Advancing_front_meshing team

#ifndef CGAL_SURFACE_MESH_CROSS_PARAMETERIZATION_INTERNAL_REFINED_MESH_H
#define CGAL_SURFACE_MESH_CROSS_PARAMETERIZATION_INTERNAL_REFINED_MESH_H

#include <CGAL/Surface_mesh_cross_parameterization/Cross_parameterization_error.h>
#include <CGAL/Surface_mesh_cross_parameterization/internal/predicates.h>

#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/Euler_operations.h>
#include <CGAL/boost/graph/helpers.h>

#include <array>
#include <cmath>
#include <cstddef>
#include <string>
#include <utility>
#include <vector>

namespace CGAL {
namespace Surface_mesh_cross_parameterization {
namespace internal {

constexpr std::size_t npos = std::size_t(-1);

// The refined copy of one input mesh: a `Surface_mesh` whose vertices are the input vertices
// plus the Steiner vertices inserted by the path network, with the bookkeeping the partition
// and the later layers need, kept as named `Surface_mesh` properties (so they follow copies
// of the mesh):
//
//   v:smcp_location_face    input face id hosting the vertex (Face_location convention)
//   v:smcp_location_coords  barycentric coordinates in that face (std::array<double,3>)
//   v:smcp_input_vertex     input vertex id, or npos for a Steiner vertex
//   v:smcp_landmark         landmark index, or npos
//   v:smcp_path             path index for an interior vertex of a path, or npos
//   e:smcp_path             path index of a path edge, or npos
//   f:smcp_input_face       input face id containing the face
//   f:smcp_patch            patch index (set when the partition is complete)
//   e:smcp_stamp, f:smcp_stamp  internal: version of the last modification (removed at the end)
//
// Every refined face lies inside one input face, and every refined vertex of that face is
// located in (or on the boundary of) that input face, so all local geometry can be expressed
// in the input face's barycentric parameter plane, where points on an input edge have an
// exactly zero coordinate.
//
// Graph nodes of the path tracing are encoded as `2 * vertex` for a mesh vertex and
// `2 * edge + 1` for the midpoint of an edge (a potential Steiner vertex).
template <class GT>
class Refined_mesh {
public:
  typedef typename GT::Point_3 Point_3;
  typedef CGAL::Surface_mesh<Point_3> Mesh;
  typedef typename Mesh::Vertex_index Vertex;
  typedef typename Mesh::Halfedge_index Halfedge;
  typedef typename Mesh::Edge_index Edge;
  typedef typename Mesh::Face_index Face;
  typedef std::array<double, 3> Coords;
  typedef std::size_t Node;
  template <class I, class T>
  using Pmap = typename Mesh::template Property_map<I, T>;

  Mesh& mesh;
  Pmap<Vertex, std::size_t> v_loc_face;
  Pmap<Vertex, Coords> v_loc_coords;
  Pmap<Vertex, std::size_t> v_input;
  Pmap<Vertex, std::size_t> v_landmark;
  Pmap<Vertex, std::size_t> v_path;
  Pmap<Edge, std::size_t> e_path;
  Pmap<Face, std::size_t> f_input;
  Pmap<Face, std::size_t> f_patch;
  Pmap<Edge, std::size_t> e_stamp;
  Pmap<Face, std::size_t> f_stamp;

  // input face id -> input vertex ids, in Face_location order
  std::vector<std::array<std::size_t, 3>> input_face_vertices;
  // input vertex id -> refined vertex
  std::vector<Vertex> refined_vertex;

  std::size_t version = 1;
  std::size_t steiner_vertices = 0;

  explicit Refined_mesh(Mesh& m) : mesh(m) {
    v_loc_face = add<Vertex>("v:smcp_location_face", npos);
    v_loc_coords = add<Vertex>("v:smcp_location_coords", Coords{{0., 0., 0.}});
    v_input = add<Vertex>("v:smcp_input_vertex", npos);
    v_landmark = add<Vertex>("v:smcp_landmark", npos);
    v_path = add<Vertex>("v:smcp_path", npos);
    e_path = add<Edge>("e:smcp_path", npos);
    f_input = add<Face>("f:smcp_input_face", npos);
    f_patch = add<Face>("f:smcp_patch", npos);
    e_stamp = add<Edge>("e:smcp_stamp", std::size_t(0));
    f_stamp = add<Face>("f:smcp_stamp", std::size_t(0));
  }

  void remove_internal_properties() {
    mesh.remove_property_map(e_stamp);
    mesh.remove_property_map(f_stamp);
  }

  // Builds the mesh from an input triangle mesh given as points and faces (input ids).
  void build(const std::vector<Point_3>& points,
             const std::vector<std::array<std::size_t, 3>>& faces) {
    CGAL_precondition(mesh.is_empty());
    refined_vertex.clear();
    refined_vertex.reserve(points.size());
    for (std::size_t i = 0; i < points.size(); ++i) {
      Vertex v = mesh.add_vertex(points[i]);
      v_input[v] = i;
      refined_vertex.push_back(v);
    }
    input_face_vertices = faces;
    for (std::size_t fi = 0; fi < faces.size(); ++fi) {
      const auto& t = faces[fi];
      Face f = mesh.add_face(refined_vertex[t[0]], refined_vertex[t[1]], refined_vertex[t[2]]);
      if (f == Mesh::null_face())
        throw Cross_parameterization_error(Error_code::INVALID_MESH,
                                           "a mesh is not an orientable 2-manifold");
      f_input[f] = fi;
      for (int k = 0; k < 3; ++k) {
        Vertex v = refined_vertex[t[k]];
        if (v_loc_face[v] == npos) {
          v_loc_face[v] = fi;
          Coords c{{0., 0., 0.}};
          c[k] = 1.;
          v_loc_coords[v] = c;
        }
      }
    }
  }

  // ---------------------------------------------------------------------------------------
  // nodes
  // ---------------------------------------------------------------------------------------
  static Node vnode(Vertex v) { return 2 * std::size_t(v); }
  static Node enode(Edge e) { return 2 * std::size_t(e) + 1; }
  static bool is_vertex_node(Node n) { return (n & 1) == 0; }
  static Vertex node_vertex(Node n) { return Vertex(typename Mesh::size_type(n >> 1)); }
  static Edge node_edge(Node n) { return Edge(typename Mesh::size_type(n >> 1)); }
  std::size_t node_capacity() const {
    return 2 * (std::max)(mesh.number_of_vertices(), mesh.number_of_edges()) + 2;
  }

  const Point_3& point(Vertex v) const { return mesh.point(v); }
  Point_3 node_point(Node n) const {
    if (is_vertex_node(n))
      return mesh.point(node_vertex(n));
    const Halfedge h = mesh.halfedge(node_edge(n));
    return CGAL::midpoint(mesh.point(mesh.source(h)), mesh.point(mesh.target(h)));
  }

  // ---------------------------------------------------------------------------------------
  // locations in the input faces
  // ---------------------------------------------------------------------------------------
  // barycentric coordinates of `v` in input face `H`; `v` must lie in H or on its boundary
  Coords coords_in(Vertex v, std::size_t H) const {
    const std::size_t H0 = v_loc_face[v];
    const Coords& c0 = v_loc_coords[v];
    if (H0 == H)
      return c0;
    Coords c{{0., 0., 0.}};
    const auto& from = input_face_vertices[H0];
    const auto& to = input_face_vertices[H];
    for (int i = 0; i < 3; ++i) {
      if (c0[i] == 0.)
        continue;
      int j = 0;
      while (j < 3 && to[j] != from[i])
        ++j;
      CGAL_assertion(j < 3); // v is on the boundary of H
      if (j < 3)
        c[j] = c0[i];
    }
    return c;
  }

  Coords node_coords_in(Node n, std::size_t H) const {
    if (is_vertex_node(n))
      return coords_in(node_vertex(n), H);
    const Halfedge h = mesh.halfedge(node_edge(n));
    const Coords a = coords_in(mesh.source(h), H), b = coords_in(mesh.target(h), H);
    return Coords{{0.5 * (a[0] + b[0]), 0.5 * (a[1] + b[1]), 0.5 * (a[2] + b[2])}};
  }

  Point_3 interpolate(std::size_t H, const Coords& c) const {
    const auto& t = input_face_vertices[H];
    const Point_3& a = mesh.point(refined_vertex[t[0]]);
    const Point_3& b = mesh.point(refined_vertex[t[1]]);
    const Point_3& d = mesh.point(refined_vertex[t[2]]);
    return Point_3(c[0] * a.x() + c[1] * b.x() + c[2] * d.x(),
                   c[0] * a.y() + c[1] * b.y() + c[2] * d.y(),
                   c[0] * a.z() + c[1] * b.z() + c[2] * d.z());
  }

  bool is_path_edge(Edge e) const { return e_path[e] != npos; }

  // ---------------------------------------------------------------------------------------
  // boundaries (Section 3.3.4): while the network is traced, every boundary loop is closed by
  // a fan of "hole" faces around a boundary-center vertex; hole elements have no input
  // location (v_loc_face / f_input are npos) and the path tracer never enters them
  // ---------------------------------------------------------------------------------------
  // the boundary loops, each as its border halfedges in order (next() along the loop)
  std::vector<std::vector<Halfedge>> border_loops() const {
    std::vector<std::vector<Halfedge>> out;
    std::vector<char> seen(mesh.number_of_halfedges(), 0);
    for (Halfedge h : mesh.halfedges()) {
      if (!mesh.is_border(h) || seen[std::size_t(h)])
        continue;
      out.emplace_back();
      Halfedge g = h;
      do {
        seen[std::size_t(g)] = 1;
        out.back().push_back(g);
        g = mesh.next(g);
      } while (g != h);
    }
    return out;
  }

  // closes the boundary loop `loop` (border halfedges in order) by a fan of hole faces around a
  // new center vertex (at the centroid of the loop); returns the center
  Vertex fill_hole(const std::vector<Halfedge>& loop) {
    double x = 0, y = 0, z = 0;
    for (Halfedge h : loop) {
      const Point_3& p = mesh.point(mesh.source(h));
      x += CGAL::to_double(p.x());
      y += CGAL::to_double(p.y());
      z += CGAL::to_double(p.z());
    }
    const double n = double(loop.size());
    const Vertex c = mesh.add_vertex(Point_3(x / n, y / n, z / n));
    v_loc_face[c] = npos;
    v_input[c] = npos;
    v_landmark[c] = npos;
    v_path[c] = npos;
    std::vector<std::array<Vertex, 2>> sides;
    for (Halfedge h : loop)
      sides.push_back({{mesh.source(h), mesh.target(h)}});
    for (const auto& s : sides) {
      const Face f = mesh.add_face(s[0], s[1], c);
      if (f == Mesh::null_face())
        throw Cross_parameterization_error(Error_code::INVALID_MESH,
                                           "a boundary loop could not be closed (non-manifold?)");
      f_input[f] = npos;
      f_patch[f] = npos;
    }
    for (Halfedge h : CGAL::halfedges_around_source(c, mesh))
      e_path[mesh.edge(h)] = npos;
    ++version;
    return c;
  }

  bool is_hole_vertex(Vertex v) const { return v_loc_face[v] == npos; }
  bool is_hole_face(Face f) const { return f_input[f] == npos; }
  // a graph node the path tracer must not use: a boundary center, or the midpoint of an edge
  // of a hole face
  bool is_hole_node(Node n) const {
    if (is_vertex_node(n))
      return is_hole_vertex(node_vertex(n));
    const Halfedge h = mesh.halfedge(node_edge(n));
    return is_hole_face(mesh.face(h)) || is_hole_face(mesh.face(mesh.opposite(h)));
  }

  // Is face f counterclockwise in the barycentric plane of its input face?
  bool is_positive(Face f) const {
    const std::size_t H = f_input[f];
    std::array<typename GT::Point_2, 3> t;
    int k = 0;
    for (Halfedge h : CGAL::halfedges_around_face(mesh.halfedge(f), mesh)) {
      if (k == 3)
        return false;
      const Coords c = coords_in(mesh.target(h), H);
      t[k++] = typename GT::Point_2(c[1], c[2]);
    }
    return k == 3 && predicates_.positive_triangle(t[0], t[1], t[2]);
  }

  // ---------------------------------------------------------------------------------------
  // embedding of a traced path
  // ---------------------------------------------------------------------------------------
  // `nodes` is the node sequence of a path from one landmark vertex to another, `faces[i]` the
  // face of the chord from nodes[i] to nodes[i+1] or npos for a step along an edge. The path
  // must be embeddable (at most one chord per face, see Path_tracer::make_embeddable). The
  // midpoints are split into Steiner vertices, the chords inserted as edges, the split faces
  // triangulated; returns the halfedges of the path, from nodes.front() to nodes.back().
  std::vector<Halfedge> embed(const std::vector<Node>& nodes, const std::vector<std::size_t>& faces,
                              std::size_t path_id) {
    ++version;
    // trace-time faces that will be modified, with their corners
    struct Face_record {
      Face f;
      std::array<Vertex, 3> corners;
      std::vector<std::pair<Vertex, unsigned>> labels; // vertex -> line bits
      std::vector<Face> pieces;
    };
    std::vector<Face_record> records;
    auto record_of = [&](Face f) -> std::size_t {
      for (std::size_t i = 0; i < records.size(); ++i)
        if (records[i].f == f)
          return i;
      Face_record r;
      r.f = f;
      Halfedge h = mesh.halfedge(f);
      r.corners = {{mesh.source(h), mesh.target(h), mesh.target(mesh.next(h))}};
      for (int k = 0; k < 3; ++k)
        r.labels.emplace_back(r.corners[k], (1u << k) | (1u << ((k + 2) % 3)));
      r.pieces.push_back(f);
      records.push_back(r);
      return records.size() - 1;
    };
    auto add_label = [](Face_record& r, Vertex v, unsigned bits) {
      for (auto& l : r.labels)
        if (l.first == v) {
          l.second |= bits;
          return;
        }
      r.labels.emplace_back(v, bits);
    };
    auto side_of = [](const Face_record& r, Vertex p, Vertex q) -> unsigned {
      for (unsigned k = 0; k < 3; ++k) {
        Vertex a = r.corners[k], b = r.corners[(k + 1) % 3];
        if ((a == p && b == q) || (a == q && b == p))
          return k;
      }
      CGAL_assertion(false);
      return 0;
    };

    // 1. split the midpoints (no triangulation yet: the faces become polygons)
    std::vector<Vertex> vertices(nodes.size());
    for (std::size_t i = 0; i < nodes.size(); ++i) {
      if (is_vertex_node(nodes[i])) {
        vertices[i] = node_vertex(nodes[i]);
        continue;
      }
      const Edge e = node_edge(nodes[i]);
      const Halfedge h = mesh.halfedge(e);
      const Vertex p = mesh.source(h), q = mesh.target(h);
      const Face f1 = mesh.face(h), f2 = mesh.face(mesh.opposite(h));
      const std::size_t r1 = record_of(f1), r2 = record_of(f2);
      const std::size_t H = f_input[f1];
      const Coords cp = coords_in(p, H), cq = coords_in(q, H);
      const Coords c{{0.5 * (cp[0] + cq[0]), 0.5 * (cp[1] + cq[1]), 0.5 * (cp[2] + cq[2])}};
      const Point_3 point = interpolate(H, c);
      const Halfedge hnew = CGAL::Euler::split_edge(h, mesh);
      const Vertex s = mesh.target(hnew);
      mesh.point(s) = point;
      v_loc_face[s] = H;
      v_loc_coords[s] = c;
      v_input[s] = npos;
      v_landmark[s] = npos;
      v_path[s] = npos;
      e_stamp[e] = version;
      e_stamp[mesh.edge(hnew)] = version;
      e_path[mesh.edge(hnew)] = npos;
      ++steiner_vertices;
      vertices[i] = s;
      add_label(records[r1], s, 1u << side_of(records[r1], p, q));
      add_label(records[r2], s, 1u << side_of(records[r2], p, q));
    }
    for (auto& r : records)
      f_stamp[r.f] = version;

    // 2. insert the chords
    for (std::size_t i = 0; i + 1 < nodes.size(); ++i) {
      if (faces[i] == npos)
        continue;
      const Face f{typename Mesh::size_type(faces[i])};
      const std::size_t ri = record_of(f);
      Face_record& r = records[ri];
      add_label(r, vertices[i], 8u);
      add_label(r, vertices[i + 1], 8u);
      const Face g = split_polygon(f, vertices[i], vertices[i + 1]);
      r.pieces.push_back(g);
    }

    // 3. triangulate the pieces without degenerate triangles: a triangle is degenerate when
    // its three vertices lie on one side of the trace-time face or on the chord
    for (auto& r : records) {
      for (std::size_t k = 0; k < r.pieces.size(); ++k) {
        const Face g = r.pieces[k];
        std::vector<Vertex> cycle;
        for (Halfedge h : CGAL::halfedges_around_face(mesh.halfedge(g), mesh))
          cycle.push_back(mesh.target(h));
        if (cycle.size() == 3)
          continue;
        std::vector<unsigned> bits(cycle.size(), 0u);
        for (std::size_t j = 0; j < cycle.size(); ++j)
          for (const auto& l : r.labels)
            if (l.first == cycle[j])
              bits[j] = l.second;
        std::vector<std::pair<std::size_t, std::size_t>> diagonals;
        std::vector<std::size_t> idx(cycle.size());
        for (std::size_t j = 0; j < idx.size(); ++j)
          idx[j] = j;
        if (!triangulate(idx, bits, diagonals))
          throw Cross_parameterization_error(Error_code::PARTITION_FAILED,
                                             "consistent partition: a split face could not be "
                                             "triangulated (degenerate input face?)");
        for (const auto& d : diagonals) {
          const Face piece = find_common_face(r.pieces, cycle[d.first], cycle[d.second]);
          CGAL_assertion(piece != Mesh::null_face());
          r.pieces.push_back(split_polygon(piece, cycle[d.first], cycle[d.second]));
        }
      }
    }

    // certificate: every face made here is counterclockwise in its input face's plane (exact
    // predicate on the barycentric coordinates, where points on input edges are exact)
    for (const auto& r : records)
      for (Face g : r.pieces)
        if (!is_positive(g))
          throw Cross_parameterization_error(Error_code::PARTITION_FAILED,
                                             "consistent partition: a split face is inverted "
                                             "(degenerate input face?)");

    // 4. the path edges
    std::vector<Halfedge> result;
    result.reserve(vertices.size());
    for (std::size_t i = 0; i + 1 < vertices.size(); ++i) {
      const auto he = CGAL::halfedge(vertices[i], vertices[i + 1], mesh);
      if (!he.second)
        throw Cross_parameterization_error(Error_code::PARTITION_FAILED,
                                           "consistent partition: a path could not be embedded");
      result.push_back(he.first);
      e_path[mesh.edge(he.first)] = path_id;
      if (i > 0)
        v_path[vertices[i]] = path_id;
    }
    return result;
  }

  // Inserts a Steiner vertex at the midpoint of the edge e (not on a path, not on a hole face)
  // and joins it to the opposite vertices of its two faces; returns the new vertex (used for an
  // automatic landmark in a region without interior vertex).
  Vertex insert_midpoint(Edge e) {
    ++version;
    const Halfedge h = mesh.halfedge(e);
    const Vertex p = mesh.source(h), q = mesh.target(h);
    const Face f1 = mesh.face(h), f2 = mesh.face(mesh.opposite(h));
    const Vertex r1 = mesh.target(mesh.next(h)), r2 = mesh.target(mesh.next(mesh.opposite(h)));
    const std::size_t H = f_input[f1];
    const Coords cp = coords_in(p, H), cq = coords_in(q, H);
    const Coords c{{0.5 * (cp[0] + cq[0]), 0.5 * (cp[1] + cq[1]), 0.5 * (cp[2] + cq[2])}};
    const Point_3 point = interpolate(H, c);
    const Halfedge hnew = CGAL::Euler::split_edge(h, mesh);
    const Vertex s = mesh.target(hnew);
    mesh.point(s) = point;
    v_loc_face[s] = H;
    v_loc_coords[s] = c;
    v_input[s] = npos;
    v_landmark[s] = npos;
    v_path[s] = npos;
    e_stamp[e] = version;
    e_stamp[mesh.edge(hnew)] = version;
    e_path[mesh.edge(hnew)] = npos;
    ++steiner_vertices;
    f_stamp[f1] = version;
    f_stamp[f2] = version;
    const Face g1 = split_polygon(f1, s, r1), g2 = split_polygon(f2, s, r2);
    for (Face f : {f1, f2, g1, g2})
      if (!is_positive(f))
        throw Cross_parameterization_error(Error_code::PARTITION_FAILED,
                                           "consistent partition: a split face is inverted "
                                           "(degenerate input face?)");
    return s;
  }

private:
  predicates::Exact_predicates<GT> predicates_;

  template <class I, class T>
  Pmap<I, T> add(const std::string& name, const T& def) {
    auto pm = mesh.template property_map<I, T>(name);
    if (pm.second)
      return pm.first;
    return mesh.template add_property_map<I, T>(name, def).first;
  }

  // splits polygon face `f` by a new edge between its vertices u and w; returns the new face
  Face split_polygon(Face f, Vertex u, Vertex w) {
    Halfedge hu = Mesh::null_halfedge(), hw = Mesh::null_halfedge();
    for (Halfedge h : CGAL::halfedges_around_face(mesh.halfedge(f), mesh)) {
      if (mesh.target(h) == u)
        hu = h;
      if (mesh.target(h) == w)
        hw = h;
    }
    if (hu == Mesh::null_halfedge() || hw == Mesh::null_halfedge() || mesh.next(hu) == hw ||
        mesh.next(hw) == hu)
      throw Cross_parameterization_error(Error_code::PARTITION_FAILED,
                                         "consistent partition: a path could not be embedded");
    const std::size_t H = f_input[f];
    const Halfedge h3 = CGAL::Euler::split_face(hu, hw, mesh);
    const Face g = mesh.face(mesh.opposite(h3));
    f_input[g] = H;
    f_patch[g] = npos;
    f_stamp[g] = version;
    f_stamp[f] = version;
    e_path[mesh.edge(h3)] = npos;
    e_stamp[mesh.edge(h3)] = version;
    return g;
  }

  Face find_common_face(const std::vector<Face>& pieces, Vertex u, Vertex w) const {
    for (Face g : pieces) {
      bool hu = false, hw = false;
      for (Halfedge h : CGAL::halfedges_around_face(mesh.halfedge(g), mesh)) {
        hu = hu || mesh.target(h) == u;
        hw = hw || mesh.target(h) == w;
      }
      if (hu && hw)
        return g;
    }
    return Mesh::null_face();
  }

  // Triangulates the convex polygon idx (indices into the cycle) so that no triangle has its
  // three vertices on one common line (bits); appends the diagonals. Polygons have at most
  // 7 vertices, so the exhaustive recursion is cheap.
  static bool triangulate(const std::vector<std::size_t>& idx, const std::vector<unsigned>& bits,
                          std::vector<std::pair<std::size_t, std::size_t>>& diagonals) {
    const std::size_t n = idx.size();
    if (n < 3)
      return true;
    auto flat = [&](std::size_t a, std::size_t b, std::size_t c) {
      return (bits[a] & bits[b] & bits[c]) != 0u;
    };
    if (n == 3)
      return !flat(idx[0], idx[1], idx[2]);
    for (std::size_t j = 1; j + 1 < n; ++j) {
      if (flat(idx[0], idx[j], idx[n - 1]))
        continue;
      std::vector<std::size_t> left(idx.begin(), idx.begin() + j + 1);
      std::vector<std::size_t> right(idx.begin() + j, idx.end());
      std::vector<std::pair<std::size_t, std::size_t>> d;
      if (!triangulate(left, bits, d) || !triangulate(right, bits, d))
        continue;
      if (j > 1)
        diagonals.emplace_back(idx[0], idx[j]);
      if (j + 2 < n)
        diagonals.emplace_back(idx[j], idx[n - 1]);
      diagonals.insert(diagonals.end(), d.begin(), d.end());
      return true;
    }
    return false;
  }
};

} // namespace internal
} // namespace Surface_mesh_cross_parameterization
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_CROSS_PARAMETERIZATION_INTERNAL_REFINED_MESH_H
