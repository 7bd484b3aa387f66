// Copyright (c) 2026 The Advancing_front_meshing project.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s): The Advancing_front_meshing team

#ifndef CGAL_SURFACE_MESH_CROSS_PARAMETERIZATION_PROGRESSIVE_MESH_H
#define CGAL_SURFACE_MESH_CROSS_PARAMETERIZATION_PROGRESSIVE_MESH_H

#include <CGAL/Surface_mesh_cross_parameterization/Consistent_partition.h>
#include <CGAL/Surface_mesh_cross_parameterization/Cross_parameterization_error.h>
#include <CGAL/Surface_mesh_cross_parameterization/internal/Constrained_simplification.h>
#include <CGAL/Surface_mesh_cross_parameterization/parameters.h>

#include <CGAL/Named_function_parameters.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/Euler_operations.h>
#include <CGAL/boost/graph/iterator.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cstddef>
#include <functional>
#include <map>
#include <string>
#include <utility>
#include <vector>

namespace CGAL {
namespace Surface_mesh_cross_parameterization {

namespace internal {
struct Progressive_mesh_builder;
}

/// \ingroup PkgSurfaceMeshCrossParameterizationRef
/// \brief One refinement step of a `Progressive_mesh`: the inverse of the half-edge collapse of
/// `vertex` into `target`.
///
/// All vertex indices are indices of the *full* mesh (the vertex indices of
/// `Consistent_partition::mesh(i)`). Before the split, `target`, `left` and `right` are vertices
/// of the current mesh and `left`, `right` are neighbours of `target`; the split re-inserts
/// `vertex` at `position`, creates the faces (`vertex`, `target`, `left`) and (`target`,
/// `vertex`, `right`) (counterclockwise) and moves to `vertex` the faces around `target` that lie
/// counterclockwise between `left` and `right`.
///
/// On a mesh with boundaries, a vertex on a boundary is split off along the boundary: the edge
/// `vertex`-`target` is then a boundary edge and the side without a face has `left` (or
/// `right`) equal to `Progressive_mesh::npos`, as its entry in `face_patches` and its two
/// entries in `edge_paths`; the border halfedge into `target` takes the place of the missing
/// neighbour (the faces between it and the other neighbour move to `vertex`).
template <class Point_3>
struct Vertex_split {
  std::size_t vertex; ///< full-mesh index of the vertex re-inserted by the split
  std::size_t target; ///< full-mesh index of the vertex it was collapsed into (keeps its position)
  std::size_t left;   ///< full-mesh index of the vertex opposite the edge in (vertex, target, left)
  std::size_t right; ///< full-mesh index of the vertex opposite the edge in (target, vertex, right)
  Point_3 position;  ///< position of `vertex`
  /// patch indices of the two new faces (`vertex`, `target`, `left`) and (`target`, `vertex`,
  /// `right`)
  std::array<std::size_t, 2> face_patches;
  /// path indices (`Consistent_partition::npos` if none) after the split of the edges
  /// `vertex`-`target`, `vertex`-`left`, `vertex`-`right`, `target`-`left`, `target`-`right`
  std::array<std::size_t, 5> edge_paths;
  /// 0 if the collapse passed the strict geometric tests, 1 to 3 for the relaxed levels
  /// (see `simplify_to_base_mesh()`)
  int relaxation_level = 0;
};

/// \ingroup PkgSurfaceMeshCrossParameterizationRef
/// \brief What `simplify_to_base_mesh()` did.
struct Simplification_statistics {
  std::size_t collapses = 0;         ///< half-edge collapses (= splits of the progressive mesh)
  std::size_t relaxed_collapses = 0; ///< collapses accepted at a relaxed geometric level
  /// collapses accepted at each level: 0 strict (normal change <= 60 degrees, no new face of
  /// quality below 0.15 unless the star of the removed vertex had a worse one, no new fold sharper
  /// than 120 degrees, no shortcut of a path); 1 normal change
  /// <= 90 degrees, quality >= 0.02; 2 no face turned over or degenerate; 3 topology only
  std::array<std::size_t, 4> collapses_per_level{{0, 0, 0, 0}};
  /// for the relaxed collapses, the strict test that rejected them: 0 the shortcut rule, 1 the
  /// normal change, 2 the face quality, 3 a new fold, 4 a degenerate face
  std::array<std::size_t, 5> relaxed_because{{0, 0, 0, 0, 0}};
  std::size_t queue_rebuilds = 0; ///< full re-evaluations of the priority queue
  double time = 0;                ///< seconds
};

/// \ingroup PkgSurfaceMeshCrossParameterizationRef
/// \brief A progressive mesh (Hoppe 1996) of one mesh of a `Consistent_partition`: a base mesh
/// whose vertices are the landmarks and whose faces are the patches, and the sequence of vertex
/// splits that refines it back to the partition's refined mesh, the result of
/// `simplify_to_base_mesh()`.
///
/// The base mesh has vertex `k` = landmark `k` (at its position on the mesh) and face `j` =
/// patch `j` with the corner order of `Consistent_partition::Patch::corners`
/// (counterclockwise, oriented like the input), so the base meshes of the two meshes of a
/// partition have identical connectivity. Its edges are the paths. The base mesh carries the
/// properties `v:smcp_full_index` (full-mesh vertex index), `e:smcp_path` (path index) and
/// `f:smcp_patch` (patch index).
///
/// \tparam Point_3 the point type of the partition's refined meshes
template <class Point_3>
class Progressive_mesh {
public:
  typedef CGAL::Surface_mesh<Point_3> Mesh;
  typedef typename Mesh::Vertex_index vertex_descriptor;
  typedef typename Mesh::Halfedge_index halfedge_descriptor;
  typedef typename Mesh::Edge_index edge_descriptor;
  typedef typename Mesh::Face_index face_descriptor;
  typedef Vertex_split<Point_3> Split;
  /// "no index"
  static constexpr std::size_t npos = std::size_t(-1);

  class Refiner;

  /// the base mesh (see the class description)
  const Mesh& base_mesh() const { return base_; }
  /// the vertex splits in refinement order (the reverse of the collapse order)
  const std::vector<Split>& splits() const { return splits_; }
  /// number of vertices of the full mesh
  std::size_t number_of_full_vertices() const { return full_vertices_; }
  /// which mesh of the partition this is (0 or 1)
  std::size_t mesh_index() const { return mesh_index_; }
  /// full-mesh index of landmark `k` (base vertex `k`)
  std::size_t base_full_index(std::size_t k) const { return base_full_index_[k]; }
  /// the path of a base edge
  std::size_t base_path(edge_descriptor e) const {
    return get(base_.template property_map<edge_descriptor, std::size_t>("e:smcp_path").first, e);
  }
  /// the patch of a base face (its index)
  std::size_t base_patch(face_descriptor f) const { return std::size_t(f); }
  const Simplification_statistics& statistics() const { return statistics_; }

  /// applies the splits `[0, k)` to a copy of the base mesh and returns it; `full_index`
  /// receives, for each vertex of the result, its full-mesh index
  Mesh refined_mesh(std::size_t k, std::vector<std::size_t>& full_index) const;

private:
  friend struct internal::Progressive_mesh_builder;

  Mesh base_;
  std::vector<Split> splits_;
  std::vector<std::size_t> base_full_index_;
  std::size_t full_vertices_ = 0;
  std::size_t mesh_index_ = 0;
  Simplification_statistics statistics_;
};

/// \ingroup PkgSurfaceMeshCrossParameterizationRef
/// \brief Replays the vertex splits of a `Progressive_mesh` one by one on a copy of its base
/// mesh, keeping the full-mesh index of every current vertex, the patch of every current face
/// and the path of every current edge.
///
/// After `k` splits, the current mesh has the landmarks as vertices `0..L-1` and the vertex
/// re-inserted by split `j` as vertex `L + j`. After all splits it equals the full mesh:
/// same vertex positions (by full index), same faces (as triples of full indices), same patch
/// and path labels. At every step each patch is a disc bounded by its three paths.
template <class Point_3>
class Progressive_mesh<Point_3>::Refiner {
public:
  /// starts at the base mesh of `pm` (which must outlive the refiner)
  explicit Refiner(const Progressive_mesh& pm)
      : pm_(&pm), mesh_(pm.base_mesh()), vertex_of_(pm.number_of_full_vertices()) {
    full_ = mesh_.template property_map<vertex_descriptor, std::size_t>("v:smcp_full_index").first;
    path_ = mesh_.template property_map<edge_descriptor, std::size_t>("e:smcp_path").first;
    patch_ = mesh_.template property_map<face_descriptor, std::size_t>("f:smcp_patch").first;
    for (vertex_descriptor v : mesh_.vertices())
      vertex_of_[get(full_, v)] = v;
  }

  /// applies the next split; returns `false` (and does nothing) when all are done
  bool split_next() {
    if (done_ == pm_->splits().size())
      return false;
    const Split& s = pm_->splits()[done_];
    // a split of a boundary vertex along its boundary has no face on one side (left or right
    // npos): there the border halfedge into t takes the place of (l, t) or (r, t)
    const bool top = s.left != npos, bottom = s.right != npos;
    const vertex_descriptor t = vertex_of_[s.target];
    const vertex_descriptor l = top ? vertex_of_[s.left] : Mesh::null_vertex();
    const vertex_descriptor r = bottom ? vertex_of_[s.right] : Mesh::null_vertex();
    CGAL_assertion(t != Mesh::null_vertex() && (!top || l != Mesh::null_vertex()) &&
                   (!bottom || r != Mesh::null_vertex()));
    halfedge_descriptor h1 = bottom ? mesh_.halfedge(r, t) : border_halfedge_into(t);
    halfedge_descriptor h2 = top ? mesh_.halfedge(l, t) : border_halfedge_into(t);
    CGAL_assertion(h1 != Mesh::null_halfedge() && h2 != Mesh::null_halfedge());
    // (t, l) on the boundary: the left face had its third edge on the boundary (no face of t
    // across it), so (l, t) is now a border halfedge and the left face is re-created by closing
    // the border notch l -> v -> t
    const bool top_on_border = top && mesh_.is_border(h2);
    // (vertex, right) on the boundary: vertex was a boundary corner with the single face
    // (t, vertex, r), so (r, t) is now a border halfedge; the face is added back outside it
    const bool bottom_on_border = bottom && mesh_.is_border(h1);
    const std::size_t fan_patch = bottom && !bottom_on_border ? get(patch_, mesh_.face(h1)) : npos;
    halfedge_descriptor hnew;
    if (bottom_on_border) {
      CGAL_assertion(!top);
      const halfedge_descriptor hn =
          CGAL::Euler::add_vertex_and_face_to_border(mesh_.prev(h1), h1, mesh_);
      const vertex_descriptor v =
          mesh_.target(hn) == t || mesh_.target(hn) == r ? mesh_.source(hn) : mesh_.target(hn);
      hnew = mesh_.halfedge(v, t);
      place_new_vertex(hnew, s);
      put(patch_, mesh_.face(h1), s.face_patches[1]);
      put(path_, mesh_.edge(mesh_.halfedge(v, r)), s.edge_paths[2]);
      put(path_, mesh_.edge(h1), s.edge_paths[4]);
    } else if (top_on_border && !bottom) {
      // t was a boundary corner with the single face (vertex, t, l): vertex takes all the
      // edges of t but (l, t), and the face of t across (t, l) is split into (z, v, l) and
      // (v, t, l)
      h1 = h2;                             // l -> t, border
      h2 = mesh_.prev(mesh_.opposite(h1)); // z -> t, followed by t -> l
      const std::size_t quad_patch = get(patch_, mesh_.face(h2));
      hnew = CGAL::Euler::split_vertex(h1, h2, mesh_); // v -> t
      place_new_vertex(hnew, s);
      const halfedge_descriptor h3 =
          CGAL::Euler::split_face(h2, mesh_.next(mesh_.next(h2)), mesh_); // v -> l
      put(patch_, mesh_.face(h3), quad_patch);
      put(patch_, mesh_.face(hnew), s.face_patches[0]);
      put(path_, mesh_.edge(h3), s.edge_paths[1]);
      put(path_, mesh_.edge(h1), s.edge_paths[3]);
    } else {
      const std::size_t other_patch = top && !top_on_border ? get(patch_, mesh_.face(h2)) : npos;
      // the faces around t counterclockwise from l to r (clockwise from r, exclusive, to l)
      // move to the new vertex; the faces of h1 and h2 become quadrilaterals
      hnew = CGAL::Euler::split_vertex(h1, h2, mesh_); // v -> t
      place_new_vertex(hnew, s);
      // (r, t, v, x) -> (r, t, v) + (r, v, x);  (l, v, t, y) -> (l, v, t) + (l, t, y)
      if (bottom) {
        const halfedge_descriptor hr =
            CGAL::Euler::split_face(mesh_.prev(h1), mesh_.opposite(hnew), mesh_);
        put(patch_, mesh_.face(h1), s.face_patches[1]);
        put(patch_, mesh_.face(hr), fan_patch);
        put(path_, mesh_.edge(hr), s.edge_paths[2]);
        put(path_, mesh_.edge(h1), s.edge_paths[4]);
      }
      if (top && !top_on_border) {
        const halfedge_descriptor hl = CGAL::Euler::split_face(mesh_.prev(h2), hnew, mesh_);
        put(patch_, mesh_.face(h2), s.face_patches[0]);
        put(patch_, mesh_.face(hl), other_patch);
        put(path_, mesh_.edge(h2), s.edge_paths[1]);
        put(path_, mesh_.edge(hl), s.edge_paths[3]);
      }
      if (top_on_border) { // h2 is now the border halfedge l -> v, followed by hnew = v -> t
        const halfedge_descriptor hn =
            CGAL::Euler::add_face_to_border(mesh_.prev(h2), hnew, mesh_); // t -> l
        put(patch_, mesh_.face(hn), s.face_patches[0]);
        put(path_, mesh_.edge(h2), s.edge_paths[1]);
        put(path_, mesh_.edge(hn), s.edge_paths[3]);
      }
    }
    put(path_, mesh_.edge(hnew), s.edge_paths[0]);
    last_ = hnew;
    ++done_;
    return true;
  }
  /// applies splits until `k` are done (or all, if fewer)
  void refine_to(std::size_t k) {
    while (done_ < k && split_next()) {
    }
  }
  /// number of splits applied so far
  std::size_t number_of_splits_done() const { return done_; }
  /// have all splits been applied?
  bool is_fully_refined() const { return done_ == pm_->splits().size(); }
  /// the current mesh
  const Mesh& mesh() const { return mesh_; }
  /// the full-mesh index of a current vertex
  std::size_t full_index(vertex_descriptor v) const { return get(full_, v); }
  /// the current vertex of a full-mesh index (`Mesh::null_vertex()` if not inserted yet)
  vertex_descriptor vertex(std::size_t full_index) const { return vertex_of_[full_index]; }
  /// the patch of a current face
  std::size_t patch(face_descriptor f) const { return get(patch_, f); }
  /// the path of a current edge (`npos` if none)
  std::size_t path(edge_descriptor e) const { return get(path_, e); }
  /// after `split_next()`: the halfedge from the new vertex to the split's target
  halfedge_descriptor last_split_halfedge() const { return last_; }

private:
  void place_new_vertex(halfedge_descriptor hnew, const Split& s) {
    const vertex_descriptor v = mesh_.source(hnew);
    mesh_.point(v) = s.position;
    put(full_, v, s.vertex);
    vertex_of_[s.vertex] = v;
  }

  halfedge_descriptor border_halfedge_into(vertex_descriptor t) const {
    for (halfedge_descriptor h : CGAL::halfedges_around_target(t, mesh_))
      if (mesh_.is_border(h))
        return h;
    return Mesh::null_halfedge();
  }

  const Progressive_mesh* pm_;
  Mesh mesh_;
  std::vector<vertex_descriptor> vertex_of_;
  typename Mesh::template Property_map<vertex_descriptor, std::size_t> full_;
  typename Mesh::template Property_map<edge_descriptor, std::size_t> path_;
  typename Mesh::template Property_map<face_descriptor, std::size_t> patch_;
  std::size_t done_ = 0;
  halfedge_descriptor last_;
};

template <class Point_3>
typename Progressive_mesh<Point_3>::Mesh
Progressive_mesh<Point_3>::refined_mesh(std::size_t k, std::vector<std::size_t>& full_index) const {
  Refiner r(*this);
  r.refine_to(k);
  full_index.clear();
  for (vertex_descriptor v : r.mesh().vertices())
    full_index.push_back(r.full_index(v));
  return r.mesh();
}

/// \ingroup PkgSurfaceMeshCrossParameterizationRef
/// \brief do two progressive meshes have base meshes with identical connectivity (the same
/// faces as vertex index triples, in the same order)?
template <class P1, class P2>
bool have_identical_base_connectivity(const Progressive_mesh<P1>& a,
                                      const Progressive_mesh<P2>& b) {
  const auto& ma = a.base_mesh();
  const auto& mb = b.base_mesh();
  if (ma.number_of_vertices() != mb.number_of_vertices() ||
      ma.number_of_faces() != mb.number_of_faces())
    return false;
  auto fa = ma.faces().begin();
  auto fb = mb.faces().begin();
  for (; fa != ma.faces().end(); ++fa, ++fb) {
    std::vector<std::size_t> va, vb;
    for (auto v : CGAL::vertices_around_face(ma.halfedge(*fa), ma))
      va.push_back(std::size_t(v));
    for (auto v : CGAL::vertices_around_face(mb.halfedge(*fb), mb))
      vb.push_back(std::size_t(v));
    if (va != vb)
      return false;
  }
  return true;
}

namespace internal {
// fills the private members of a Progressive_mesh
struct Progressive_mesh_builder {
  template <class PM>
  static typename PM::Mesh& base(PM& pm) {
    return pm.base_;
  }
  template <class PM>
  static auto& splits(PM& pm) {
    return pm.splits_;
  }
  template <class PM>
  static std::vector<std::size_t>& base_full_index(PM& pm) {
    return pm.base_full_index_;
  }
  template <class PM>
  static void set(PM& pm, std::size_t mesh_index, std::size_t full_vertices,
                  const Simplification_statistics& s) {
    pm.mesh_index_ = mesh_index;
    pm.full_vertices_ = full_vertices;
    pm.statistics_ = s;
  }
};

template <class V>
auto call_collapse_done(V& v, std::size_t d, std::size_t t, int)
    -> decltype(v.collapse_done(d, t), void()) {
  v.collapse_done(d, t);
}
template <class V>
void call_collapse_done(V&, std::size_t, std::size_t, long) {}
} // namespace internal

namespace internal {
// the algorithm behind simplify_to_base_mesh(), with its internal parameters
template <class TriangleMesh, class GeomTraits>
Progressive_mesh<typename GeomTraits::Point_3>
simplify_to_base_mesh_impl(const Consistent_partition<TriangleMesh, GeomTraits>& partition,
                           std::size_t i, const Simplification_parameters& param,
                           const std::function<void(std::size_t, std::size_t)>& progress) {
  typedef typename GeomTraits::Point_3 Point_3;
  typedef Consistent_partition<TriangleMesh, GeomTraits> Partition;
  typedef typename Partition::Refined_mesh Mesh;
  typedef Progressive_mesh<Point_3> PM;
  typedef typename PM::vertex_descriptor vertex_descriptor;
  typedef typename PM::edge_descriptor edge_descriptor;
  typedef typename PM::face_descriptor face_descriptor;
  const std::size_t npos = Partition::npos;
  const auto start = std::chrono::steady_clock::now();

  auto fail = [](Error_code c, const std::string& m) { throw Cross_parameterization_error(c, m); };
  if (i > 1)
    fail(Error_code::INVALID_PARAMETER, "simplify_to_base_mesh: mesh index must be 0 or 1");
  const std::size_t L = partition.landmarks().size();
  const Mesh& m = partition.mesh(i);
  // (a closed base mesh needs a tetrahedron; one with a boundary may be a single triangle)
  const std::size_t min_landmarks = CGAL::is_closed(m) ? 4 : 3;
  if (L < min_landmarks)
    fail(Error_code::INVALID_LANDMARKS, "simplify_to_base_mesh needs at least " +
                                            std::to_string(min_landmarks) + " landmarks (got " +
                                            std::to_string(L) + ")");
  if (m.has_garbage())
    fail(Error_code::INVALID_MESH, "simplify_to_base_mesh: the refined mesh has garbage");
  {
    std::map<std::pair<std::size_t, std::size_t>, std::size_t> seen;
    for (std::size_t p = 0; p < partition.paths().size(); ++p) {
      const auto& path = partition.paths()[p];
      const auto key = std::make_pair((std::min)(path.source, path.target),
                                      (std::max)(path.source, path.target));
      auto it = seen.find(key);
      if (it != seen.end())
        fail(Error_code::PARTITION_FAILED,
             "paths " + std::to_string(it->second) + " and " + std::to_string(p) +
                 " both join landmarks " + std::to_string(key.first) + " and " +
                 std::to_string(key.second) + ": the base mesh would have a double edge");
      seen[key] = p;
    }
  }

  Simplification_input_labels labels;
  labels.landmark_of_vertex.resize(m.number_of_vertices());
  labels.path_of_edge.resize(m.number_of_edges());
  labels.patch_of_face.resize(m.number_of_faces());
  for (vertex_descriptor v : m.vertices())
    labels.landmark_of_vertex[std::size_t(v)] = partition.landmark(i, v);
  for (edge_descriptor e : m.edges())
    labels.path_of_edge[std::size_t(e)] = partition.path(i, e);
  for (face_descriptor f : m.faces())
    labels.patch_of_face[std::size_t(f)] = partition.patch(i, f);
  for (const auto& path : partition.paths())
    labels.path_ends.push_back({{path.source, path.target}});

  Constrained_simplifier<GeomTraits> simplifier(m, labels, param, i, progress);
  simplifier.run();

  // certificate: the simplified mesh has one face per patch, with the patch's corners in order,
  // and its edges carry the patches' paths
  const Mesh& w = simplifier.mesh();
  auto certificate_failed = [&](const std::string& what) {
    fail(Error_code::PARTITION_FAILED,
         "simplification of mesh " + std::to_string(i) + " failed its certificate: " + what);
  };
  if (w.number_of_vertices() != L || w.number_of_faces() != partition.patches().size())
    certificate_failed("wrong number of base vertices or faces");
  std::vector<int> patch_seen(partition.patches().size(), 0);
  for (face_descriptor f : w.faces()) {
    const std::size_t t = simplifier.patch(f);
    if (t >= patch_seen.size() || patch_seen[t]++)
      certificate_failed("a patch is not a single base face");
    const auto& patch = partition.patches()[t];
    auto h = w.halfedge(f);
    int k0 = -1;
    for (int k = 0; k < 3; ++k)
      if (simplifier.landmark(w.source(h)) == patch.corners[k])
        k0 = k;
    if (k0 < 0)
      certificate_failed("a base face has a vertex that is not a corner of its patch");
    for (int j = 0; j < 3; ++j, h = w.next(h)) {
      const int k = (k0 + j) % 3;
      if (simplifier.landmark(w.source(h)) != patch.corners[k] ||
          simplifier.path(w.edge(h)) != patch.paths[k])
        certificate_failed("a base face does not have the corners and paths of its patch");
    }
  }

  typedef Progressive_mesh_builder B;
  PM pm;
  auto& base = B::base(pm);
  auto vd = [](std::size_t k) {
    return vertex_descriptor(static_cast<typename vertex_descriptor::size_type>(k));
  };
  auto full =
      base.template add_property_map<vertex_descriptor, std::size_t>("v:smcp_full_index", npos)
          .first;
  auto epath =
      base.template add_property_map<edge_descriptor, std::size_t>("e:smcp_path", npos).first;
  auto fpatch =
      base.template add_property_map<face_descriptor, std::size_t>("f:smcp_patch", npos).first;
  for (std::size_t k = 0; k < L; ++k) {
    const vertex_descriptor lv = partition.landmarks()[k].vertices[i];
    const vertex_descriptor v = base.add_vertex(m.point(lv));
    put(full, v, std::size_t(lv));
    B::base_full_index(pm).push_back(std::size_t(lv));
  }
  for (std::size_t t = 0; t < partition.patches().size(); ++t) {
    const auto& patch = partition.patches()[t];
    const face_descriptor f =
        base.add_face(vd(patch.corners[0]), vd(patch.corners[1]), vd(patch.corners[2]));
    if (f == Mesh::null_face())
      certificate_failed("the patch table is not a valid mesh");
    put(fpatch, f, t);
    auto h = base.halfedge(f);
    while (base.source(h) != vd(patch.corners[0]))
      h = base.next(h);
    for (int k = 0; k < 3; ++k, h = base.next(h))
      put(epath, base.edge(h), patch.paths[k]);
  }

  const auto& records = simplifier.records();
  auto& splits = B::splits(pm);
  splits.reserve(records.size());
  for (auto it = records.rbegin(); it != records.rend(); ++it) {
    Vertex_split<Point_3> s;
    s.vertex = it->vertex;
    s.target = it->target;
    s.left = it->left;
    s.right = it->right;
    s.position = it->position;
    s.face_patches = it->face_patches;
    s.edge_paths = it->edge_paths;
    s.relaxation_level = it->level;
    splits.push_back(s);
  }
  const auto& c = simplifier.counts();
  Simplification_statistics stats;
  stats.collapses = c.collapses;
  stats.collapses_per_level = c.per_level;
  stats.relaxed_collapses = c.per_level[1] + c.per_level[2] + c.per_level[3];
  stats.queue_rebuilds = c.rebuilds;
  for (int k = 0; k < 5; ++k)
    stats.relaxed_because[k] = c.relaxed_because[k + 1];
  CGAL_assertion(c.relaxed_because[0] == 0);
  stats.time = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  B::set(pm, i, m.number_of_vertices(), stats);
  return pm;
}
} // namespace internal

/// \ingroup PkgSurfaceMeshCrossParameterizationRef
/// \brief simplifies mesh `i` of a consistent partition to its base mesh by constrained
/// half-edge collapses, and returns the progressive mesh (base mesh and vertex splits).
///
/// Every non-landmark vertex is removed by a half-edge collapse into a neighbour (which keeps
/// its position, so the base vertices are exactly the landmarks), under constraints that keep
/// the patch network (Sander et al. 2001): landmarks are never removed; a boundary vertex
/// collapses only along its boundary path (every boundary edge is on one); a vertex inside a patch
/// collapses only into a vertex of the same patch's closure; a vertex on a path collapses only
/// along the path; the link condition holds; two paths are never merged; so every patch stays
/// a disc bounded by its three paths and the result has one triangle per patch. The collapses
/// are taken from a priority queue ordered by the quadric error (Garland and Heckbert, planes of
/// the input faces weighted by area, accumulated) at the kept vertex, plus 0.1 times the area of
/// the removed vertex's star times the squared length of the collapsed edge: the coarse levels
/// stay close to the surface and the collapses spread uniformly, which keeps the intermediate
/// triangles well shaped for the coarse-to-fine optimization of the map. A collapse is rejected
/// if it turns a face normal by more than 60 degrees, creates a face of quality (4 sqrt(3) area /
/// sum of squared edge lengths) below 0.15 and worse than the worst face around the removed
/// vertex, creates a new fold (normals of adjacent faces more than 120 degrees apart, and more
/// than before), or creates an edge joining two vertices of one path through a patch (a
/// shortcut of the path). When these tests block every remaining
/// collapse, one collapse is accepted at a relaxed level (90 degrees and quality 0.02; then no
/// face turned over or degenerate; then topology only) and the strict tests apply again: the
/// simplification always ends at the base mesh. `statistics()` counts the relaxed collapses.
///
/// \tparam TriangleMesh, GeomTraits the types of the partition
/// \tparam NamedParameters a sequence of named parameters
/// \param partition the consistent partition (any genus; at least 4 landmarks, or 3 with
///   boundaries; the base mesh of genus g has V - E + F = 2 - 2g - b)
/// \param i the mesh of the partition to simplify: 0 or 1
/// \param np optional named parameters among:
/// \cgalNamedParamsBegin
///   \cgalParamNBegin{visitor}
///     \cgalParamDescription{progress callback: if it has a member function
///       `collapse_done(std::size_t done, std::size_t total)`, it is called after each collapse
///       (this package's tag or CGAL's `visitor`; a `std::reference_wrapper` is accepted)}
///     \cgalParamType{a class}
///     \cgalParamDefault{no callback}
///   \cgalParamNEnd
/// \cgalNamedParamsEnd
/// \returns the progressive mesh; its base meshes for `i = 0` and `i = 1` have identical
///   connectivity (`have_identical_base_connectivity()`)
/// \throws Cross_parameterization_error `INVALID_PARAMETER` if `i > 1`; `INVALID_LANDMARKS` with
///   fewer than 4 landmarks on closed meshes or 3 with boundaries (the base mesh would not be a
///   valid mesh);
///   `PARTITION_FAILED` if two paths join the same two landmarks (a double base edge) or if the
///   simplification cannot end at the base mesh (never observed; an internal certificate)
template <class TriangleMesh, class GeomTraits,
          class NamedParameters = CGAL::parameters::Default_named_parameters>
Progressive_mesh<typename GeomTraits::Point_3>
simplify_to_base_mesh(const Consistent_partition<TriangleMesh, GeomTraits>& partition,
                      std::size_t i,
                      const NamedParameters& np = CGAL::parameters::default_values()) {
  using CGAL::parameters::choose_parameter;
  using CGAL::parameters::get_parameter;
  Default_visitor default_visitor;
  auto user_visitor = choose_parameter(
      get_parameter(np, internal_np::visitor_v),
      choose_parameter(get_parameter(np, CGAL::internal_np::visitor), default_visitor));
  auto& visitor = internal::unwrap(user_visitor);
  std::function<void(std::size_t, std::size_t)> progress =
      [&visitor](std::size_t d, std::size_t t) { internal::call_collapse_done(visitor, d, t, 0); };

  return internal::simplify_to_base_mesh_impl(partition, i, internal::Simplification_parameters(),
                                              progress);
}

/// \ingroup PkgSurfaceMeshCrossParameterizationRef
/// \brief simplifies both meshes of a partition (`simplify_to_base_mesh()` with `i = 0, 1`).
template <class TriangleMesh, class GeomTraits,
          class NamedParameters = CGAL::parameters::Default_named_parameters>
std::array<Progressive_mesh<typename GeomTraits::Point_3>, 2>
simplify_to_base_meshes(const Consistent_partition<TriangleMesh, GeomTraits>& partition,
                        const NamedParameters& np = CGAL::parameters::default_values()) {
  return {{simplify_to_base_mesh(partition, 0, np), simplify_to_base_mesh(partition, 1, np)}};
}

} // namespace Surface_mesh_cross_parameterization
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_CROSS_PARAMETERIZATION_PROGRESSIVE_MESH_H
