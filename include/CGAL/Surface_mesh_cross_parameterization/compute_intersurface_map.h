// Copyright (c) 2026 The Advancing_front_meshing project.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s): The Advancing_front_meshing team

#ifndef CGAL_SURFACE_MESH_CROSS_PARAMETERIZATION_COMPUTE_INTERSURFACE_MAP_H
#define CGAL_SURFACE_MESH_CROSS_PARAMETERIZATION_COMPUTE_INTERSURFACE_MAP_H

#include <CGAL/Surface_mesh_cross_parameterization/Consistent_partition.h>
#include <CGAL/Surface_mesh_cross_parameterization/Cross_parameterization_error.h>
#include <CGAL/Surface_mesh_cross_parameterization/Intersurface_map.h>
#include <CGAL/Surface_mesh_cross_parameterization/Progressive_mesh.h>
#include <CGAL/Surface_mesh_cross_parameterization/internal/Input_locator.h>
#include <CGAL/Surface_mesh_cross_parameterization/parameters.h>

#include <CGAL/Named_function_parameters.h>
#include <CGAL/Polygon_mesh_processing/locate.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/named_params_helper.h>

#include <array>
#include <chrono>
#include <cstddef>
#include <functional>
#include <memory>
#include <string>
#include <utility>
#include <vector>

namespace CGAL {
namespace Surface_mesh_cross_parameterization {

/// \ingroup PkgSurfaceMeshCrossParameterizationRef
/// The phases of `compute_intersurface_map()` reported to its visitor.
enum class Mapping_phase {
  PARTITION,          ///< the consistent partitioning (`compute_consistent_partition()`)
  SIMPLIFICATION,     ///< the constrained simplifications (`simplify_to_base_mesh()`)
  REFINEMENT,         ///< the coarse-to-fine refinement with local and global optimization
  FINAL_OPTIMIZATION, ///< the optimization sweeps over the fully refined map
  CERTIFICATION       ///< the bijectivity certificate of the final map
};

/// \ingroup PkgSurfaceMeshCrossParameterizationRef
/// What `compute_intersurface_map()` did.
struct Mapping_statistics {
  Partition_statistics partition;                         ///< of the partitioning
  std::array<Simplification_statistics, 2> simplification; ///< of each simplification
  std::array<std::size_t, 2> splits{{0, 0}};              ///< vertex splits replayed per mesh
  std::size_t local_optimizations = 0; ///< vertex optimizations tried after splits
  std::size_t global_sweeps = 0;       ///< sweeps over all vertices (refinement and final)
  std::size_t accepted_moves = 0;      ///< vertex optimizations that changed the map
  double base_stretch_efficiency = 0;  ///< of the trivial map between the base meshes
  double stretch_efficiency = 0;       ///< of the final map (see `Cross_parameterization`)
  double dirichlet_energy = 0;         ///< of the final map
  std::size_t meta_vertices = 0;       ///< of the final meta-mesh
  std::size_t meta_triangles = 0;      ///< of the final meta-mesh
  double time_partition = 0;           ///< seconds
  double time_simplification = 0;      ///< seconds
  double time_refinement = 0;          ///< seconds
  double time_final_optimization = 0;  ///< seconds
  double time_certification = 0;       ///< seconds
  double time_total = 0;               ///< seconds
};

/// \ingroup PkgSurfaceMeshCrossParameterizationRef
/// The visitor of `compute_intersurface_map()` that does nothing. A user visitor may define any
/// subset of these functions (and of those of `Default_visitor`, which receive the phases of
/// the partitioning).
struct Default_mapping_visitor {
  /// a phase starts
  void start_phase(Mapping_phase) {}
  /// a phase ended after `seconds`
  void end_phase(Mapping_phase, double /*seconds*/) {}
  /// `done` of the `total` vertex splits of both progressive meshes have been replayed
  void refinement_progress(std::size_t /*done*/, std::size_t /*total*/) {}
};

namespace internal {
template <class V>
auto call_map_start(V& v, Mapping_phase p, int) -> decltype(v.start_phase(p), void()) {
  v.start_phase(p);
}
template <class V>
void call_map_start(V&, Mapping_phase, long) {}
template <class V>
auto call_map_end(V& v, Mapping_phase p, double s, int) -> decltype(v.end_phase(p, s), void()) {
  v.end_phase(p, s);
}
template <class V>
void call_map_end(V&, Mapping_phase, double, long) {}
template <class V>
auto call_map_progress(V& v, std::size_t d, std::size_t t, int)
    -> decltype(v.refinement_progress(d, t), void()) {
  v.refinement_progress(d, t);
}
template <class V>
void call_map_progress(V&, std::size_t, std::size_t, long) {}

template <class TriangleMesh, class GeomTraits>
struct Intersurface_map_builder;
} // namespace internal

/// \ingroup PkgSurfaceMeshCrossParameterizationRef
/// \brief The result of `compute_intersurface_map()`: a continuous, bijective, piecewise-linear
/// map between two input meshes `tm1` and `tm2`.
///
/// The map is built between refined copies of the two meshes (the input meshes with the
/// Steiner vertices of the partition's paths, see `Consistent_partition`) and is exposed on
/// the input meshes themselves: `image()` takes a point of `tm1` as a
/// `Polygon_mesh_processing::Face_location` and returns the corresponding point of `tm2`,
/// `preimage()` the converse. The input meshes must outlive this object and stay unchanged.
///
/// \tparam TriangleMesh the input mesh type (a model of `FaceListGraph`)
/// \tparam GeomTraits the geometric traits (a CGAL kernel)
template <class TriangleMesh, class GeomTraits>
class Cross_parameterization {
public:
  typedef typename GeomTraits::Point_3 Point_3;
  typedef CGAL::Surface_mesh<Point_3> Refined_mesh; ///< the refined copies' type
  typedef Consistent_partition<TriangleMesh, GeomTraits> Partition;
  typedef Intersurface_map<Refined_mesh> Refined_map; ///< the map between the refined copies
  typedef CGAL::Polygon_mesh_processing::Face_location<TriangleMesh, double> Input_location;
  typedef typename boost::graph_traits<TriangleMesh>::vertex_descriptor Input_vertex;

  /// the image on `tm2` of the point `l` of `tm1`
  Input_location image(const Input_location& l) const { return transfer(0, l); }
  /// the preimage on `tm1` of the point `l` of `tm2`
  Input_location preimage(const Input_location& l) const { return transfer(1, l); }

  /// the meta-mesh (mutual tessellation of the two meshes, the pieces on which the map is
  /// linear) embedded on `tm1` (`on1`) and on `tm2` (`on2`): identical connectivity, same
  /// vertex order, so that vertex `k` of `on1` is mapped to vertex `k` of `on2`
  template <class OutputMesh>
  void export_meta_mesh(OutputMesh& on1, OutputMesh& on2) const {
    map_->export_meta_mesh(on1, on2);
  }

  /// symmetric L2 stretch efficiency of the map: 2 / (sum of the symmetric L2 stretch of eq.
  /// 3.1 of the reference, normalized to be invariant to the scale of either mesh); at most 1,
  /// 1 exactly for a similarity between the two meshes
  double stretch_efficiency() const { return map_->stretch_efficiency(); }
  /// the area-normalized symmetric Dirichlet energy of the map (at least 4, 4 for a similarity)
  double dirichlet_energy() const { return map_->dirichlet_energy(); }
  /// re-runs the bijectivity certificate of the map between the refined copies
  Certificate_report certify() const { return map_->certify(); }

  /// the landmark pairs of the partition, given and automatic, in the order of the partition
  std::vector<std::pair<Input_vertex, Input_vertex>> landmarks() const {
    std::vector<std::pair<Input_vertex, Input_vertex>> r;
    for (const auto& l : partition_->landmarks())
      r.emplace_back(l.input_vertices[0], l.input_vertices[1]);
    return r;
  }
  /// the landmark pairs that were added automatically
  std::vector<std::pair<Input_vertex, Input_vertex>> automatic_landmarks() const {
    std::vector<std::pair<Input_vertex, Input_vertex>> r;
    for (const auto& l : partition_->landmarks())
      if (l.is_automatic)
        r.emplace_back(l.input_vertices[0], l.input_vertices[1]);
    return r;
  }

  /// the consistent partition the map was built from
  const Partition& partition() const { return *partition_; }
  /// the refined copy `i` (0 for `tm1`, 1 for `tm2`) the map is built on
  const Refined_mesh& refined_mesh(std::size_t i) const { return refiner_[i]->mesh(); }
  /// the map between the refined copies
  const Refined_map& refined_map() const { return *map_; }
  /// what the construction did
  const Mapping_statistics& statistics() const { return statistics_; }

private:
  template <class, class>
  friend struct internal::Intersurface_map_builder;
  typedef Progressive_mesh<Point_3> PM;
  typedef internal::Input_locator<TriangleMesh, Refined_mesh> Locator;

  Input_location transfer(int s, const Input_location& l) const {
    const typename Locator::Refined_location r = locator_[s]->to_refined(l);
    const typename Refined_map::Face_location on(r.first, r.second);
    const typename Refined_map::Face_location out = s == 0 ? map_->image(on) : map_->preimage(on);
    return locator_[1 - s]->to_input(typename Locator::Refined_location(out.first, out.second));
  }

  std::unique_ptr<Partition> partition_;
  std::array<std::unique_ptr<PM>, 2> pm_;
  std::array<std::unique_ptr<typename PM::Refiner>, 2> refiner_;
  std::unique_ptr<Refined_map> map_;
  std::array<std::unique_ptr<Locator>, 2> locator_;
  Mapping_statistics statistics_;
};

namespace internal {

struct Mapping_parameters {
  bool keep_landmarks = false;    // landmarks fixed during the whole optimization
  bool keep_path_constraints = false; // path constraints (and their ends) kept likewise
  std::size_t final_sweeps = 3;   // sweeps over the fully refined map (stops early if idle)
  double global_factor = 1.5;     // global sweep whenever the vertex count grew by this factor
  double batch_factor = 1.5;      // one mesh is refined until its count grows by this factor
  bool optimize_neighbours = true; // after a split, also the neighbours of the new vertex
};

template <class TriangleMesh, class GeomTraits>
struct Intersurface_map_builder {
  typedef Cross_parameterization<TriangleMesh, GeomTraits> Result;
  typedef typename Result::Refined_mesh Mesh;
  typedef typename Mesh::Vertex_index vertex_descriptor;
  typedef typename Mesh::Halfedge_index halfedge_descriptor;


  template <class LandmarkRange, class NamedParameters, class Visitor>
  static void build(Result& r, const TriangleMesh& tm1, const TriangleMesh& tm2,
                    const LandmarkRange& landmarks, const NamedParameters& np,
                    const Mapping_parameters& p, Visitor& visitor) {
    typedef std::chrono::steady_clock Clock;
    auto seconds = [](Clock::time_point a) {
      return std::chrono::duration<double>(Clock::now() - a).count();
    };
    const auto t0 = Clock::now();
    Mapping_statistics& st = r.statistics_;
    // meshes with boundaries: the partition matches the loops (a different number of loops is a
    // TOPOLOGY_MISMATCH there) and the optimization keeps boundaries on boundaries

    const auto t_partition = Clock::now();
    call_map_start(visitor, Mapping_phase::PARTITION, 0);
    r.partition_.reset(
        new typename Result::Partition(compute_consistent_partition(tm1, tm2, landmarks, np)));
    st.partition = r.partition_->statistics();
    st.time_partition = seconds(t_partition);
    call_map_end(visitor, Mapping_phase::PARTITION, st.time_partition, 0);

    const auto t_simplify = Clock::now();
    call_map_start(visitor, Mapping_phase::SIMPLIFICATION, 0);
    for (std::size_t i = 0; i < 2; ++i) {
      r.pm_[i].reset(new typename Result::PM(simplify_to_base_mesh(*r.partition_, i)));
      st.simplification[i] = r.pm_[i]->statistics();
      r.refiner_[i].reset(new typename Result::PM::Refiner(*r.pm_[i]));
    }
    st.time_simplification = seconds(t_simplify);
    call_map_end(visitor, Mapping_phase::SIMPLIFICATION, st.time_simplification, 0);

    r.map_.reset(new typename Result::Refined_map(r.refiner_[0]->mesh(), r.refiner_[1]->mesh()));
    refine(r, p, visitor);

    const auto t_cert = Clock::now();
    call_map_start(visitor, Mapping_phase::CERTIFICATION, 0);
    const Certificate_report cert = r.map_->certify();
    if (!cert.is_valid())
      throw Cross_parameterization_error(Error_code::MAPPING_FAILED,
                                         "compute_intersurface_map: the final map failed its "
                                         "bijectivity certificate");
    for (std::size_t i = 0; i < 2; ++i) {
      const auto& refiner = *r.refiner_[i];
      r.locator_[i].reset(new typename Result::Locator(
          i == 0 ? tm1 : tm2, *r.partition_, i, refiner.mesh(),
          [&refiner](vertex_descriptor v) {
            return refiner.full_index(v);
          }));
    }
    st.time_certification = seconds(t_cert);
    call_map_end(visitor, Mapping_phase::CERTIFICATION, st.time_certification, 0);

    st.stretch_efficiency = r.map_->stretch_efficiency();
    st.dirichlet_energy = r.map_->dirichlet_energy();
    st.meta_vertices = r.map_->number_of_meta_vertices();
    st.meta_triangles = r.map_->number_of_meta_triangles();
    st.time_total = seconds(t0);
  }

  template <class Visitor>
  static void refine(Result& r, const Mapping_parameters& p, Visitor& visitor) {
    typedef std::chrono::steady_clock Clock;
    auto seconds = [](Clock::time_point a) {
      return std::chrono::duration<double>(Clock::now() - a).count();
    };
    Mapping_statistics& st = r.statistics_;
    auto& map = *r.map_;
    const std::size_t L = r.partition_->landmarks().size();
    const std::size_t total = r.pm_[0]->splits().size() + r.pm_[1]->splits().size();

    // the trivial map between the base meshes (identical connectivity by construction)
    map.initialize_identical_connectivity();
    st.base_stretch_efficiency = map.stretch_efficiency();
    if (p.keep_landmarks) // otherwise they move freely after the base map (Section 3.4.2)
      for (int s = 0; s < 2; ++s)
        for (std::size_t k = 0; k < L; ++k)
          map.set_fixed(s, vertex_descriptor(static_cast<typename vertex_descriptor::size_type>(k)));
    if (p.keep_path_constraints) {
      // the paths of the constraints stay mapped onto each other; their ends stay fixed
      const auto& paths = r.partition_->paths();
      std::vector<char> kept(paths.size(), 0);
      bool any = false;
      for (std::size_t q = 0; q < paths.size(); ++q)
        if (paths[q].constraint != Result::Partition::npos) {
          kept[q] = any = 1;
          for (int s = 0; s < 2; ++s)
            for (std::size_t k : {paths[q].source, paths[q].target})
              map.set_fixed(
                  s, vertex_descriptor(static_cast<typename vertex_descriptor::size_type>(k)));
        }
      if (any)
        for (int s = 0; s < 2; ++s) {
          const auto* refiner = r.refiner_[s].get();
          map.set_kept_path_edges(s, [refiner, kept](typename Mesh::Edge_index e) {
            const std::size_t q = refiner->path(e);
            return q < kept.size() && kept[q] != 0;
          });
        }
    }

    const auto t_refine = Clock::now();
    call_map_start(visitor, Mapping_phase::REFINEMENT, 0);
    std::size_t count = 2 * L, last_global = 2 * L, done = 0;
    int side = 1; // M2 first, as in Section 3.4
    while (!r.refiner_[0]->is_fully_refined() || !r.refiner_[1]->is_fully_refined()) {
      if (r.refiner_[side]->is_fully_refined())
        side = 1 - side;
      auto& refiner = *r.refiner_[side];
      const std::size_t start = refiner.mesh().number_of_vertices();
      const std::size_t stop = static_cast<std::size_t>(p.batch_factor * double(start)) + 1;
      while (refiner.mesh().number_of_vertices() < stop && refiner.split_next()) {
        const halfedge_descriptor h = refiner.last_split_halfedge();
        const vertex_descriptor vt = refiner.mesh().source(h), vs = refiner.mesh().target(h);
        if (!map.split_vertex(side, vs, vt))
          throw Cross_parameterization_error(
              Error_code::MAPPING_FAILED,
              "compute_intersurface_map: the map could not be updated after a vertex split of "
              "mesh " + std::to_string(side + 1));
        ++st.splits[side];
        ++done;
        ++count;
        // the new vertex, its parent and their neighbours
        std::vector<vertex_descriptor> local{vt, vs};
        if (p.optimize_neighbours)
          for (vertex_descriptor w : vertices_around_target(h, refiner.mesh()))
            if (w != vs)
              local.push_back(w);
        for (vertex_descriptor w : local) {
          ++st.local_optimizations;
          st.accepted_moves += map.optimize_vertex(side, w);
        }
        if (double(count) >= p.global_factor * double(last_global)) {
          st.accepted_moves += map.optimize_sweep();
          ++st.global_sweeps;
          last_global = count;
        }
        if ((done & 255) == 0)
          call_map_progress(visitor, done, total, 0);
      }
      side = 1 - side;
    }
    call_map_progress(visitor, done, total, 0);
    st.time_refinement = seconds(t_refine);
    call_map_end(visitor, Mapping_phase::REFINEMENT, st.time_refinement, 0);

    const auto t_final = Clock::now();
    call_map_start(visitor, Mapping_phase::FINAL_OPTIMIZATION, 0);
    for (std::size_t k = 0; k < p.final_sweeps; ++k) {
      const std::size_t moved = map.optimize_sweep();
      ++st.global_sweeps;
      st.accepted_moves += moved;
      if (moved == 0)
        break;
    }
    st.time_final_optimization = seconds(t_final);
    call_map_end(visitor, Mapping_phase::FINAL_OPTIMIZATION, st.time_final_optimization, 0);
  }
};

} // namespace internal

/// \ingroup PkgSurfaceMeshCrossParameterizationRef
/// \brief Builds a continuous, bijective, piecewise-linear map between two triangle meshes of
/// the same genus (any genus), closed or with the same number of boundary loops, with
/// corresponding landmarks (Chapter 3 of the reference).
///
/// The meshes are partitioned consistently (`compute_consistent_partition()`), each refined
/// copy is simplified into a progressive mesh whose base mesh is the patch layout
/// (`simplify_to_base_mesh()`), the trivial map between the two base meshes is refined by
/// replaying the vertex splits of both progressive meshes (one mesh at a time, a batch growing
/// its vertex count by 1.5x, then the other), and after each split the new vertex, its parent
/// and their neighbours are optimized (Section 3.4.1), all vertices whenever the total count
/// grew by 1.5x, then again at full resolution. Boundaries are path constraints (Section
/// 3.4.2): the boundary loops are matched by the partition, a boundary vertex of one mesh stays
/// on the boundary of the other (its chart is a half-disk whose boundary edges lie on a line,
/// and it moves by one line search along that line) and the vertices of the other mesh on that
/// boundary stay on it; with `keep_path_constraints(true)` the paths of the `path_constraints`
/// are kept the same way (two half-disks, one on each side of the path). The result is
/// certified: every meta triangle is strictly positive in its host face on both meshes (exact
/// predicates), the meta-mesh is manifold, winds once
/// around every interior vertex (half a turn, or the corner's angle, around a boundary one),
/// covers both meshes, and its boundary edges lie on boundary edges of both meshes.
///
/// \param tm1, tm2 connected triangle meshes of the same genus, closed or with the same number
/// of boundary loops
/// \param landmarks a range of pairs (vertex of `tm1`, vertex of `tm2`)
/// \param np optional named parameters: those of `compute_consistent_partition()`, and
/// \cgalNamedParamsBegin
///   \cgalParamNBegin{keep_landmarks}
///     \cgalParamDescription{keep the landmarks fixed during the whole optimization; by
///       default they are fixed only in the base map and optimized like every other vertex
///       afterwards, as in Section 3.4.2 of the reference}
///     \cgalParamType{bool}
///     \cgalParamDefault{false}
///   \cgalParamNEnd
///   \cgalParamNBegin{keep_path_constraints}
///     \cgalParamDescription{keep the paths of the `path_constraints` (of
///       `compute_consistent_partition()`) mapped onto each other during the whole optimization,
///       as the boundaries are (Section 3.4.2): a vertex inside a constraint's path moves only
///       along the corresponding path of the other mesh, the other vertices never cross it, a
///       vertex split along it places the new vertex on it, and the landmarks at the ends of its
///       pieces stay fixed; so the final map sends each constraint's path of `tm1` onto its path
///       of `tm2`. By default the constraints shape the partition and the base map only and are
///       optimized freely afterwards, as in the reference}
///     \cgalParamType{bool}
///     \cgalParamDefault{false}
///   \cgalParamNEnd
///   \cgalParamNBegin{number_of_iterations}
///     \cgalParamDescription{the maximum number of optimization sweeps over the fully refined
///       map (`CGAL::parameters::number_of_iterations`); the sweeps stop early when one moves
///       nothing}
///     \cgalParamType{unsigned int}
///     \cgalParamDefault{3}
///   \cgalParamNEnd
///   \cgalParamNBegin{visitor}
///     \cgalParamDescription{progress callbacks: any subset of the member functions of
///       `Default_mapping_visitor` and of `Default_visitor`}
///     \cgalParamDefault{`Default_mapping_visitor`}
///   \cgalParamNEnd
/// \cgalNamedParamsEnd
///
/// \throws Cross_parameterization_error with a one-line message for invalid meshes,
/// landmarks or parameters, and `Error_code::MAPPING_FAILED` if the map could not be built
/// or its certificate failed.
template <class TriangleMesh, class LandmarkRange,
          class NamedParameters = CGAL::parameters::Default_named_parameters>
Cross_parameterization<TriangleMesh,
                       typename CGAL::GetGeomTraits<TriangleMesh, NamedParameters>::type>
compute_intersurface_map(const TriangleMesh& tm1, const TriangleMesh& tm2,
                         const LandmarkRange& landmarks,
                         const NamedParameters& np = CGAL::parameters::default_values()) {
  typedef typename CGAL::GetGeomTraits<TriangleMesh, NamedParameters>::type GT;
  typedef Cross_parameterization<TriangleMesh, GT> Result;
  typedef internal::Intersurface_map_builder<TriangleMesh, GT> Builder;
  using CGAL::parameters::choose_parameter;
  using CGAL::parameters::get_parameter;

  internal::Mapping_parameters p;
  p.keep_landmarks = choose_parameter(get_parameter(np, internal_np::keep_landmarks_v), false);
  p.keep_path_constraints =
      choose_parameter(get_parameter(np, internal_np::keep_path_constraints_v), false);
  const int sweeps = choose_parameter(get_parameter(np, CGAL::internal_np::number_of_iterations), 3);
  if (sweeps < 0)
    throw Cross_parameterization_error(Error_code::INVALID_PARAMETER,
                                       "number_of_iterations must be >= 0");
  p.final_sweeps = static_cast<std::size_t>(sweeps);

  Default_mapping_visitor default_visitor;
  auto user_visitor = choose_parameter(
      get_parameter(np, internal_np::visitor_v),
      choose_parameter(get_parameter(np, CGAL::internal_np::visitor), default_visitor));
  auto& visitor = internal::unwrap(user_visitor);

  Result r;
  Builder::build(r, tm1, tm2, landmarks, np, p, visitor);
  return r;
}

} // namespace Surface_mesh_cross_parameterization
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_CROSS_PARAMETERIZATION_COMPUTE_INTERSURFACE_MAP_H
