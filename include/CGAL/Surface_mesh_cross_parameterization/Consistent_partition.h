// Copyright (c) 2026 The Advancing_front_meshing project.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s): The Advancing_front_meshing team

#ifndef CGAL_SURFACE_MESH_CROSS_PARAMETERIZATION_CONSISTENT_PARTITION_H
#define CGAL_SURFACE_MESH_CROSS_PARAMETERIZATION_CONSISTENT_PARTITION_H

#include <CGAL/Surface_mesh_cross_parameterization/Cross_parameterization_error.h>
#include <CGAL/Surface_mesh_cross_parameterization/parameters.h>

#include <CGAL/Named_function_parameters.h>
#include <CGAL/Polygon_mesh_processing/locate.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/named_params_helper.h>

#include <array>
#include <cstddef>
#include <string>
#include <vector>

namespace CGAL {
namespace Surface_mesh_cross_parameterization {

/// \ingroup PkgSurfaceMeshCrossParameterizationRef
/// The phases of a run, reported to the visitor.
enum class Phase {
  INPUT_CHECK,        ///< checking and copying the two meshes and the landmarks
  LANDMARK_DISTANCES, ///< geodesic distances between landmarks (nearest candidates, extremities)
  SPANNING_TREE,      ///< tracing the paths of a spanning tree of the landmarks
  COMPLETION,         ///< tracing the remaining paths until every patch is a triangle
  PATCHES,            ///< extracting and certifying the patches
  /// meshes of genus g > 0 only, between `SPANNING_TREE` and `COMPLETION`: tracing the 2g
  /// non-separating cycles that cut the surface into a disk (Section 3.3.2)
  NONSEPARATING_CYCLES
};

/// \ingroup PkgSurfaceMeshCrossParameterizationRef
/// \brief What `compute_consistent_partition()` did.
struct Partition_statistics {
  std::size_t landmarks = 0;           ///< landmark pairs of the partition (given + automatic)
  std::size_t automatic_landmarks = 0; ///< landmark pairs added automatically
  std::size_t boundary_loops = 0;      ///< boundary loops b of each mesh
  std::size_t genus = 0;               ///< genus g of each mesh
  /// paths (3L-6+6g for L landmarks on a closed mesh of genus g; 3L-6+6g+3b-B with b boundary
  /// loops carrying B landmarks in all, B of them boundary paths)
  std::size_t paths = 0;
  /// triangular patches (2L-4+4g; 2L-4+4g+2b-B with boundaries)
  std::size_t patches = 0;
  /// genus g > 0: the non-separating cycles closed before any separating one (2g, less the
  /// non-separating cycles formed by the path constraints)
  std::size_t nonseparating_cycles = 0;
  /// genus g > 0: of these, the cycles built through a new automatic landmark on a
  /// non-separating loop of the surface cut open by the network (Section 3.3.2), when no
  /// traced candidate was non-separating on both meshes
  std::size_t constructed_cycles = 0;
  /// automatic landmarks added inside a non-triangular region that no path could split (two of
  /// its corners are the same landmark or are already joined: the base mesh has no double edge)
  std::size_t region_landmarks = 0;
  std::array<std::size_t, 2> steiner_vertices{{0, 0}}; ///< Steiner vertices added to each mesh
  std::size_t candidates_traced = 0;      ///< candidate pairs traced (initial traces and re-traces)
  std::size_t candidates_revalidated = 0; ///< stale candidates found still valid when popped
  std::size_t sector_conflicts = 0;       ///< pairs whose free paths started or ended in
                                          ///< different sectors (traced again with imposed sectors)
  std::size_t penalized_candidates = 0;   ///< swirl test: a neighbour on different sides
  std::size_t reroutes = 0;               ///< swirl re-routings attempted
  std::size_t successful_reroutes = 0;    ///< re-routings that removed the penalty
  std::size_t penalized_insertions = 0;   ///< paths inserted while still penalized
  std::size_t searches = 0;               ///< Dijkstra searches on both meshes
  std::size_t separation_tests = 0;       ///< flood tests of candidate cycles (genus g > 0)
  double time_setup = 0;                  ///< seconds: input checks, copies, landmark distances
  double time_spanning_tree = 0;          ///< seconds: spanning tree phase(s)
  double time_nonseparating_cycles = 0;   ///< seconds: non-separating cycles (genus g > 0)
  double time_completion = 0;             ///< seconds: completion phase(s)
  double time_patches = 0;                ///< seconds: patch extraction and certification
  double time_total = 0;                  ///< wall-clock seconds of the whole run
};

/// \ingroup PkgSurfaceMeshCrossParameterizationRef
/// \brief The default visitor: does nothing. A visitor passed with the named parameter
/// `visitor` may define any of these member functions with the same signatures.
struct Default_visitor {
  /// a phase starts
  void start_phase(Phase) {}
  /// a phase ends after `seconds`
  void end_phase(Phase, double /*seconds*/) {}
  /// a path was inserted: `paths` so far out of `expected` (3L-6+6g for the current L)
  void path_inserted(std::size_t /*paths*/, std::size_t /*expected*/) {}
};

namespace internal {
template <class TriangleMesh, class GeomTraits>
class Consistent_partitioner;
template <class TriangleMesh>
using Input_vertex_of = typename boost::graph_traits<TriangleMesh>::vertex_descriptor;
}

/// \ingroup PkgSurfaceMeshCrossParameterizationRef
/// \brief A consistent partition of two meshes into corresponding triangular patches
/// (Section 3.3 of the reference), the result of `compute_consistent_partition()`.
///
/// The input meshes are not modified: the partition holds a refined copy of each,
/// `mesh(0)` for `tm1` and `mesh(1)` for `tm2`, a `CGAL::Surface_mesh` in which every path
/// is a chain of edges. A refined mesh has the input vertices (same positions) plus Steiner
/// vertices, each lying on an input edge or inside an input face; every refined face lies
/// in one input face, so the refined mesh has exactly the geometry of its input. The
/// correspondence with the input is kept per element (`input_location()`, `input_vertex()`,
/// `input_face()`), using the `Face_location` convention of `Polygon_mesh_processing`.
///
/// Landmarks, paths and patches are numbered identically on both meshes. Landmark `i` is a
/// vertex of each refined mesh; path `p` joins landmarks `source` and `target` on both
/// meshes; patch `t` is a topological disk bounded by three paths on both meshes, with the
/// same corners in the same counterclockwise order (with respect to each mesh's face
/// orientation). On meshes with boundaries, every boundary edge lies on a *boundary path*, which
/// runs along the boundary between two consecutive landmarks of one boundary loop with the mesh
/// on its left (`Path::patches[1]` and the `Patch::neighbours` entry across it are `npos`); all
/// other paths are interior and touch a boundary only at their two end landmarks. The per-element
/// indices are also stored as named properties of the
/// refined meshes (`v:smcp_landmark`, `e:smcp_path`, `f:smcp_patch`, `v:smcp_input_vertex`,
/// `v:smcp_location_face`, `v:smcp_location_coords`, `f:smcp_input_face`; ids index
/// `input_vertices()` / `input_faces()`), so they follow copies of the meshes.
///
/// \tparam TriangleMesh the type of the input meshes
/// \tparam GeomTraits the kernel; the refined meshes are `Surface_mesh<GeomTraits::Point_3>`
template <class TriangleMesh, class GeomTraits>
class Consistent_partition {
public:
  typedef GeomTraits Geom_traits;
  typedef typename GeomTraits::Point_3 Point_3;
  /// the type of the refined meshes
  typedef CGAL::Surface_mesh<Point_3> Refined_mesh;
  typedef typename Refined_mesh::Vertex_index vertex_descriptor;
  typedef typename Refined_mesh::Halfedge_index halfedge_descriptor;
  typedef typename Refined_mesh::Edge_index edge_descriptor;
  typedef typename Refined_mesh::Face_index face_descriptor;
  typedef typename boost::graph_traits<TriangleMesh>::vertex_descriptor Input_vertex;
  typedef typename boost::graph_traits<TriangleMesh>::face_descriptor Input_face;
  /// a point of an input mesh: input face and barycentric coordinates (PMP convention)
  typedef CGAL::Polygon_mesh_processing::Face_location<TriangleMesh, double> Input_location;
  typedef typename Refined_mesh::template Property_map<vertex_descriptor, std::size_t>
      Vertex_index_map;
  typedef typename Refined_mesh::template Property_map<edge_descriptor, std::size_t> Edge_index_map;
  typedef typename Refined_mesh::template Property_map<face_descriptor, std::size_t> Face_index_map;
  typedef typename Refined_mesh::template Property_map<vertex_descriptor, std::array<double, 3>>
      Vertex_coordinates_map;

  /// "no index": a vertex that is no landmark, an edge on no path
  static constexpr std::size_t npos = std::size_t(-1);

  /// a pair of corresponding landmarks
  struct Landmark {
    std::array<vertex_descriptor, 2> vertices; ///< the landmark in `mesh(0)` and `mesh(1)`
    /// the input vertices (`boost::graph_traits<TriangleMesh>::null_vertex()` for an
    /// automatic landmark placed on a Steiner vertex)
    std::array<Input_vertex, 2> input_vertices;
    bool is_automatic = false; ///< added automatically (not given by the caller)
  };

  /// a pair of corresponding paths
  struct Path {
    std::size_t source = npos; ///< landmark index
    std::size_t target = npos; ///< landmark index
    /// the halfedges of the path on each refined mesh, from `source` to `target`
    std::array<std::vector<halfedge_descriptor>, 2> halfedges;
    std::array<double, 2> length{{0., 0.}}; ///< length on each mesh
    /// the patches on the left (`patches[0]`) and on the right of the path, going from
    /// `source` to `target` (the same on both meshes); `patches[1]` is `npos` for a boundary
    /// path (the mesh is on its left)
    std::array<std::size_t, 2> patches{{npos, npos}};
    /// the index of the path constraint (named parameter `path_constraints`) this path is a
    /// piece of, `npos` if none
    std::size_t constraint = npos;
  };

  /// a pair of corresponding triangular patches
  struct Patch {
    /// landmark indices, counterclockwise on both meshes, the smallest first
    std::array<std::size_t, 3> corners;
    /// `paths[k]` joins `corners[k]` and `corners[(k+1)%3]`
    std::array<std::size_t, 3> paths;
    /// whether `paths[k]` goes from `corners[k]` to `corners[(k+1)%3]`
    std::array<bool, 3> forward;
    /// the patch on the other side of `paths[k]` (`npos` if it is a boundary path)
    std::array<std::size_t, 3> neighbours;
  };

  /// the refined copy of `tm1` (`i == 0`) or `tm2` (`i == 1`)
  const Refined_mesh& mesh(std::size_t i) const { return meshes_[i]; }
  /// the landmark pairs, those given first (in the given order), then the automatic ones
  const std::vector<Landmark>& landmarks() const { return landmarks_; }
  const std::vector<Path>& paths() const { return paths_; }
  const std::vector<Patch>& patches() const { return patches_; }
  const Partition_statistics& statistics() const { return statistics_; }

  /// per-vertex landmark index of `mesh(i)` (npos if none)
  Vertex_index_map landmark_map(std::size_t i) const { return vmap(i, "v:smcp_landmark"); }
  /// per-edge path index of `mesh(i)` (npos if not on a path)
  Edge_index_map path_map(std::size_t i) const {
    return meshes_[i].template property_map<edge_descriptor, std::size_t>("e:smcp_path").first;
  }
  /// per-face patch index of `mesh(i)`
  Face_index_map patch_map(std::size_t i) const { return fmap(i, "f:smcp_patch"); }

  std::size_t landmark(std::size_t i, vertex_descriptor v) const { return get(landmark_map(i), v); }
  std::size_t path(std::size_t i, edge_descriptor e) const { return get(path_map(i), e); }
  std::size_t patch(std::size_t i, face_descriptor f) const { return get(patch_map(i), f); }

  /// is `v` a Steiner vertex of `mesh(i)` (not an input vertex)?
  bool is_steiner_vertex(std::size_t i, vertex_descriptor v) const {
    return get(vmap(i, "v:smcp_input_vertex"), v) == npos;
  }
  /// the input vertex of `tm(i)` that `v` copies (`null_vertex()` for a Steiner vertex)
  Input_vertex input_vertex(std::size_t i, vertex_descriptor v) const {
    const std::size_t id = get(vmap(i, "v:smcp_input_vertex"), v);
    return id == npos ? boost::graph_traits<TriangleMesh>::null_vertex() : input_vertices_[i][id];
  }
  /// where `v` lies on its input mesh
  Input_location input_location(std::size_t i, vertex_descriptor v) const {
    const std::size_t id = get(vmap(i, "v:smcp_location_face"), v);
    const std::array<double, 3> c =
        get(meshes_[i]
                .template property_map<vertex_descriptor, std::array<double, 3>>(
                    "v:smcp_location_coords")
                .first,
            v);
    return Input_location(input_faces_[i][id], {{c[0], c[1], c[2]}});
  }
  /// the input face of `tm(i)` containing the refined face `f`
  Input_face input_face(std::size_t i, face_descriptor f) const {
    return input_faces_[i][get(fmap(i, "f:smcp_input_face"), f)];
  }
  /// input vertex descriptors of `tm(i)`, indexed by the ids of `v:smcp_input_vertex`
  const std::vector<Input_vertex>& input_vertices(std::size_t i) const {
    return input_vertices_[i];
  }
  /// input face descriptors of `tm(i)`, indexed by the ids of `f:smcp_input_face`
  const std::vector<Input_face>& input_faces(std::size_t i) const { return input_faces_[i]; }

private:
  template <class, class>
  friend class internal::Consistent_partitioner;

  Vertex_index_map vmap(std::size_t i, const std::string& name) const {
    return meshes_[i].template property_map<vertex_descriptor, std::size_t>(name).first;
  }
  Face_index_map fmap(std::size_t i, const std::string& name) const {
    return meshes_[i].template property_map<face_descriptor, std::size_t>(name).first;
  }

  std::array<Refined_mesh, 2> meshes_;
  std::array<std::vector<Input_vertex>, 2> input_vertices_;
  std::array<std::vector<Input_face>, 2> input_faces_;
  std::vector<Landmark> landmarks_;
  std::vector<Path> paths_;
  std::vector<Patch> patches_;
  Partition_statistics statistics_;
};

} // namespace Surface_mesh_cross_parameterization
} // namespace CGAL

// The algorithm needs the types above.
#include <CGAL/Surface_mesh_cross_parameterization/internal/Consistent_partitioner.h>

namespace CGAL {
namespace Surface_mesh_cross_parameterization {

/// \ingroup PkgSurfaceMeshCrossParameterizationRef
/// \brief partitions two triangle meshes of the same genus, closed or with the same number of
/// boundary loops, into corresponding triangular patches whose corners are corresponding
/// landmarks (Section 3.3 of the reference).
///
/// Corresponding paths are traced between landmark pairs by Dijkstra searches on the mesh
/// vertices and edge midpoints (Steiner vertices are inserted only for the midpoints a path
/// uses; paths without them are preferred). A path never crosses or touches the paths already
/// inserted, and it leaves and reaches its landmarks in corresponding sectors on both meshes
/// (when the shortest paths disagree, the sectors of each are imposed on the other and the
/// shorter pair is kept). Paths are inserted greedily from a priority queue ordered by their
/// summed length on both meshes (each length divided by the square root of its mesh's area,
/// so that scaling a mesh does not change the result); the queue is seeded with each
/// landmark's nearest landmarks (by edge-graph geodesic distance, summed likewise) and every
/// candidate is re-validated, or traced again, when it reaches the top. A spanning tree of
/// the landmarks is built first. On meshes of genus g > 0 (Section 3.3.2), 2g non-separating
/// cycles follow: a path closing a cycle is accepted only if its two sides stay connected on
/// both meshes (a flood over the faces, split by the path, of each mesh cut by the network), so
/// that the surface cut along the network becomes a single disk; when no traced path qualifies,
/// the cycle is built on each mesh through a pair of automatic landmarks X: X lies on a
/// non-separating loop of the cut surface (a fundamental cycle of a shortest-path tree, tested
/// by the same flood), and the paths A-X and X-B reach X from the two sides of that loop without
/// crossing it elsewhere, so that A-X-B crosses it once and cannot separate. Then (and at genus
/// 0 right after the tree) paths are added until every patch is a triangle; a path closing a
/// cycle is accepted only if it splits corresponding regions of both networks in the same way
/// (the separating-cycle test, exact once every region is a disk). The swirl heuristics of Section 3.3.3 are applied:
/// landmarks at the extremities (the top quarter by mean distance to their 8 nearest
/// landmarks) are connected first, and a candidate that leaves one of the nearby landmarks on
/// different sides on the two meshes is delayed, then re-routed around it (the side is where the
/// landmark's shortest route meets the path; a route that meets it nearer to an end than half
/// its own length is ignored, its side being meaningless).
///
/// Boundaries (Section 3.3.4). The boundary loops of the two meshes correspond: two loops carrying
/// corresponding given landmarks correspond (a landmark on a boundary of one mesh only, or loops
/// that would correspond to two different loops, is an error); the remaining loops are matched
/// by decreasing length (relative to the square root of their mesh's area). Every pair of loops
/// carries at least 3 landmarks: the given ones (they must appear in the same cyclic order along
/// both loops, both traversed with the mesh on the left) and automatic ones: with none given, one
/// at the loop vertex nearest (edge-graph geodesic) to the first landmark, or, without any
/// landmark at all, at the loop vertex smallest by (x, y, z); then, while fewer than 3, one in
/// the longest loop piece between consecutive landmarks (lengths summed over both meshes as
/// above), at the loop vertex nearest to arc-length fraction 1/3 of the piece after a single
/// landmark, else 1/2. The loop pieces between consecutive landmarks become boundary paths.
/// While the paths are traced, each loop is closed by a fan of temporary faces around a
/// boundary center joined to the loop's landmarks; the paths never enter these faces, so
/// interior paths are clipped to the boundary by construction, and the centers, their faces and
/// their patches are removed at the end.
///
/// With L landmarks on meshes of genus g, the result has 3L-6+6g paths and 2L-4+4g patches; with
/// b boundary loops carrying B landmarks in all, it has 3L-6+6g+3b-B paths (B of them boundary
/// paths) and 2L-4+4g+2b-B patches (L - paths + patches = 2 - 2g - b). No two paths join the
/// same two landmarks and no path is a loop, so the patch layout is a simplicial surface (the
/// base meshes of `simplify_to_base_mesh()` have no double edge); this needs at least 7
/// landmarks at genus 1 and 10 at genus 2. If fewer than `minimum_number_of_landmarks` pairs are
/// given, pairs are added automatically: by farthest-point sampling (edge-graph geodesic, on
/// each mesh) up to 3 landmarks, then one at a time at the center (the vertex farthest from the
/// boundary) of the largest patch, corresponding by construction. Pairs are also added, whatever
/// the minimum, for the constructed non-separating cycles above and at the center of a region
/// that no path can split (its corner pairs are all joined already or are the same landmark; a
/// Steiner vertex at the midpoint of its longest interior edge if it has no interior vertex).
///
/// \tparam TriangleMesh a model of `FaceListGraph` and `VertexListGraph` (e.g.
///   `CGAL::Surface_mesh`, `CGAL::Polyhedron_3`)
/// \tparam LandmarkRange a range of `std::pair<vertex_descriptor, vertex_descriptor>`
///   (a vertex of `tm1`, the corresponding vertex of `tm2`)
/// \tparam NamedParameters a sequence of named parameters
///
/// \param tm1, tm2 connected, manifold triangle meshes of the same genus, closed or with the same
///   number of boundary loops, consistently oriented (e.g. both outward); they are not modified
/// \param landmarks the corresponding vertex pairs
/// \param np optional named parameters among:
/// \cgalNamedParamsBegin
///   \cgalParamNBegin{vertex_point_map_1}
///     \cgalParamDescription{the points of the vertices of `tm1`}
///     \cgalParamType{a model of `ReadablePropertyMap` from vertices of `tm1` to points}
///     \cgalParamDefault{CGAL's `vertex_point_map` if given, else
///       `boost::get(CGAL::vertex_point, tm1)`}
///   \cgalParamNEnd
///   \cgalParamNBegin{vertex_point_map_2}
///     \cgalParamDescription{the points of the vertices of `tm2`}
///     \cgalParamType{a model of `ReadablePropertyMap` from vertices of `tm2` to points}
///     \cgalParamDefault{CGAL's `vertex_point_map` if given (it then applies to both meshes),
///       else `boost::get(CGAL::vertex_point, tm2)`}
///   \cgalParamNEnd
///   \cgalParamNBegin{geom_traits}
///     \cgalParamDescription{an instance of the kernel}
///     \cgalParamType{a model of `Kernel` with double coordinates}
///     \cgalParamDefault{the kernel of the point type of `tm1`}
///   \cgalParamNEnd
///   \cgalParamNBegin{number_of_nearest_candidates}
///     \cgalParamDescription{each landmark seeds the queue with pairs to this many nearest
///       landmarks}
///     \cgalParamType{`std::size_t`, at least 1}
///     \cgalParamDefault{10}
///   \cgalParamNEnd
///   \cgalParamNBegin{minimum_number_of_landmarks}
///     \cgalParamDescription{landmark pairs are added automatically up to this number}
///     \cgalParamType{`std::size_t`, at least 3 (3 landmarks give two triangles sharing their
///       three sides); on meshes with boundaries each loop's boundary center counts, and the
///       3 landmarks per loop are added even if the minimum is reached}
///     \cgalParamDefault{4}
///   \cgalParamNEnd
///   \cgalParamNBegin{automatic_landmarks}
///     \cgalParamDescription{if `false`, too few landmarks (or fewer than 3 on a boundary loop,
///       or a positive genus that needs more) raise an error instead}
///     \cgalParamType{`bool`}
///     \cgalParamDefault{`true`}
///   \cgalParamNEnd
///   \cgalParamNBegin{steiner_penalty}
///     \cgalParamDescription{a step through an edge midpoint costs (1 + penalty) times its
///       length, so that paths without Steiner vertices are preferred}
///     \cgalParamType{`double`, at least 0}
///     \cgalParamDefault{1}
///   \cgalParamNEnd
///   \cgalParamNBegin{avoid_swirls}
///     \cgalParamDescription{apply the swirl heuristics of Section 3.3.3}
///     \cgalParamType{`bool`}
///     \cgalParamDefault{`true`}
///   \cgalParamNEnd
///   \cgalParamNBegin{path_constraints}
///     \cgalParamDescription{corresponding paths that become paths of the network (Section
///       3.3.4 of the reference), inserted before any other path and kept by the
///       simplification: each element is a pair of vertex sequences, of `tm1` and of `tm2`,
///       consecutive vertices joined by an edge, not along a boundary and with no inner vertex on
///       one; a sequence whose last vertex is its first is a closed cycle. A constraint is split
///       into paths at the landmarks it passes through (in the same order on both meshes);
///       automatic landmarks are added at its two ends if they are not landmarks, on a cycle
///       until it has three paths, and at the middle of a path that would join two landmarks
///       already joined. Constraints may share landmarks only; the regions they cut must
///       correspond (same boundary walks, Euler characteristics and landmarks inside).
///       `Path::constraint` tells which constraint a path comes from.}
///     \cgalParamType{a range of `std::pair<R1, R2>`, `R1` and `R2` ranges of vertex
///       descriptors of `TriangleMesh`}
///     \cgalParamDefault{no constraint}
///   \cgalParamNEnd
///   \cgalParamNBegin{visitor}
///     \cgalParamDescription{progress callbacks, see `Default_visitor` (this package's tag or
///       CGAL's `visitor`; a `std::reference_wrapper` is accepted)}
///     \cgalParamType{a class with any of the member functions of `Default_visitor`}
///     \cgalParamDefault{`Default_visitor`}
///   \cgalParamNEnd
/// \cgalNamedParamsEnd
///
/// \returns the partition, with refined copies of both meshes
/// \throws Cross_parameterization_error on invalid meshes (`INVALID_MESH`), different genus or
///   numbers of boundary loops (`TOPOLOGY_MISMATCH`),
///   invalid or repeated landmarks, too few with `automatic_landmarks(false)`, a landmark on a
///   boundary of one mesh only or boundary landmarks in different orders along corresponding
///   loops (`INVALID_LANDMARKS`), parameters
///   out of range or invalid path constraints (`INVALID_PARAMETER`), or if the partition cannot be
///   completed or fails its
///   certificate (`PARTITION_FAILED`). All checks of the input are made before any long work.
template <class TriangleMesh, class LandmarkRange,
          class NamedParameters = CGAL::parameters::Default_named_parameters>
Consistent_partition<TriangleMesh,
                     typename CGAL::GetGeomTraits<TriangleMesh, NamedParameters>::type>
compute_consistent_partition(const TriangleMesh& tm1, const TriangleMesh& tm2,
                             const LandmarkRange& landmarks,
                             const NamedParameters& np = CGAL::parameters::default_values()) {
  typedef typename CGAL::GetGeomTraits<TriangleMesh, NamedParameters>::type GT;
  using CGAL::parameters::choose_parameter;
  using CGAL::parameters::get_parameter;

  internal::Partition_parameters p;
  p.nearest_candidates =
      choose_parameter(get_parameter(np, internal_np::number_of_nearest_candidates_v), 10);
  p.minimum_landmarks =
      choose_parameter(get_parameter(np, internal_np::minimum_number_of_landmarks_v), 4);
  p.automatic_landmarks =
      choose_parameter(get_parameter(np, internal_np::automatic_landmarks_v), true);
  p.steiner_penalty = choose_parameter(get_parameter(np, internal_np::steiner_penalty_v), 1.);
  p.avoid_swirls = choose_parameter(get_parameter(np, internal_np::avoid_swirls_v), true);
  p.check();

  auto vpm_default_1 = choose_parameter(get_parameter(np, CGAL::internal_np::vertex_point),
                                        get_const_property_map(CGAL::vertex_point, tm1));
  auto vpm_default_2 = choose_parameter(get_parameter(np, CGAL::internal_np::vertex_point),
                                        get_const_property_map(CGAL::vertex_point, tm2));
  auto vpm1 = choose_parameter(get_parameter(np, internal_np::vertex_point_map_1_v), vpm_default_1);
  auto vpm2 = choose_parameter(get_parameter(np, internal_np::vertex_point_map_2_v), vpm_default_2);

  Default_visitor default_visitor;
  auto user_visitor = choose_parameter(
      get_parameter(np, internal_np::visitor_v),
      choose_parameter(get_parameter(np, CGAL::internal_np::visitor), default_visitor));
  auto& visitor_object = internal::unwrap(user_visitor);
  internal::Visitor_ref<std::remove_reference_t<decltype(visitor_object)>> visitor{visitor_object};

  typedef internal::Consistent_partitioner<TriangleMesh, GT> Partitioner;
  typename Partitioner::Constraints constraints;
  const typename Partitioner::Constraints no_constraints;
  // (a copy: choose_parameter() may return a reference into a temporary)
  const auto given_constraints =
      choose_parameter(get_parameter(np, internal_np::path_constraints_v), no_constraints);
  for (const auto& c : given_constraints)
    constraints.emplace_back(
        std::vector<internal::Input_vertex_of<TriangleMesh>>(c.first.begin(), c.first.end()),
        std::vector<internal::Input_vertex_of<TriangleMesh>>(c.second.begin(), c.second.end()));

  Consistent_partition<TriangleMesh, GT> result;
  Partitioner partitioner(result, p);
  partitioner.run(tm1, tm2, vpm1, vpm2, landmarks, constraints, visitor);
  return result;
}

} // namespace Surface_mesh_cross_parameterization
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_CROSS_PARAMETERIZATION_CONSISTENT_PARTITION_H
