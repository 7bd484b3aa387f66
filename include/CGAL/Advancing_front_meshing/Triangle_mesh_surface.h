// Copyright (c) 2026 The Advancing_front_meshing project.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s): The Advancing_front_meshing team

#ifndef CGAL_ADVANCING_FRONT_MESHING_TRIANGLE_MESH_SURFACE_H
#define CGAL_ADVANCING_FRONT_MESHING_TRIANGLE_MESH_SURFACE_H

#include <CGAL/Advancing_front_meshing/Meshing_error.h>
#include <CGAL/Advancing_front_meshing/internal/Triangle_mesh_builder.h>
#include <CGAL/Advancing_front_meshing/internal/Triangle_mesh_data.h>
#include <CGAL/Advancing_front_meshing/internal/Triangle_mesh_ring_intersection.h>
#include <CGAL/Advancing_front_meshing/parameters.h>

#include <CGAL/Bbox_3.h>
#include <CGAL/Default.h>
#include <CGAL/Kernel_traits.h>
#include <CGAL/Named_function_parameters.h>
#include <CGAL/boost/graph/named_params_helper.h>
#include <CGAL/boost/graph/properties.h>

#include <boost/graph/graph_traits.hpp>
#include <boost/property_map/property_map.hpp>

#include <cmath>
#include <cstddef>
#include <memory>
#include <type_traits>
#include <utility>
#include <vector>

namespace CGAL {
namespace Advancing_front_meshing {

/*!
\ingroup PkgAdvancingFrontMeshingRef
\brief A triangle mesh seen as the smooth surface it approximates (Section 4.2.1 of the
reference): a model of `AdvancingFrontSurface` over any triangle mesh.

At construction the input is validated and four phases are run once:
- unit vertex normals, those of `CGAL::Polygon_mesh_processing::compute_vertex_normals()`
  (computed vertex by vertex, without a normal stored per face), oriented like the faces;
- the maximum absolute principal curvature \f$\kappa_{\max} = \max(|k_1|,|k_2|)\f$ at every
  vertex, from the degree-2 jet of `CGAL::Monge_via_jet_fitting` fitted to the k-ring of the
  vertex (k = `curvature_ring_size`, grown further ring by ring while it has fewer than 15
  points; 0 if the component of the vertex has fewer than 6 vertices). The fit follows
  `Monge_via_jet_fitting` step by step with fixed-size matrices and solves the least-squares
  system by its normal equations with one step of iterative refinement instead of a singular
  value decomposition: about 7 times faster, with curvatures within \f$10^{-9}\f$ relative of
  `Monge_via_jet_fitting` (measured: below \f$4 \cdot 10^{-13}\f$ on the CGAL demo meshes), which
  is used itself for the rare ill-conditioned systems;
- a compact bounding-volume hierarchy over the faces (a `CGAL::AABB_tree` with its accelerated
  distance queries over the same faces would take about ten times its memory);
- the boundary loops, the connected components and one seed per closed component.

The normals and curvatures are computed in parallel with TBB when `CGAL_LINKED_WITH_TBB` is
defined (the results do not depend on it). Memory: besides the input, about 60 bytes per
vertex and 20 bytes per face are kept, and the peak of the construction is about 80 bytes
per face.

Normals and curvatures at an arbitrary point of the mesh are the barycentric interpolation of
the vertex values in the face that contains the point. `project_on_ring()` computes the exact
intersection of the ring with the mesh by a traversal of the hierarchy.

Requires Eigen 3 (`CGAL_EIGEN3_ENABLED`, e.g. by linking `CGAL::Eigen3_support`).

The object is immutable after construction; all const member functions may be called
concurrently. Copies share the data (cheap). The mesh must outlive the object (only `mesh()`
refers to it; geometry is copied at construction).

\tparam TriangleMesh a model of `FaceListGraph` (e.g. `CGAL::Surface_mesh`,
        `CGAL::Polyhedron_3`) whose faces are triangles.
\tparam GeomTraits a model of `Kernel` whose `FT` is convertible to `double` (e.g.
        `CGAL::Exact_predicates_inexact_constructions_kernel`); default: the kernel of the
        point type of `VertexPointMap`.
\tparam VertexPointMap a model of `ReadablePropertyMap` from the vertex descriptor of
        `TriangleMesh` to `GeomTraits::Point_3`; default: the type of
        `get_const_property_map(CGAL::vertex_point, tm)`. With C++17 class template argument
        deduction, `Triangle_mesh_surface surface(tm, np)` deduces it from `np`.

\cgalModels `AdvancingFrontSurface`
*/
template <class TriangleMesh, class GeomTraits = CGAL::Default,
          class VertexPointMap = CGAL::Default>
class Triangle_mesh_surface {
public:
  /// \name Types
  /// @{
  /// the mesh type
  typedef TriangleMesh Triangle_mesh;
  /// the vertex point map type
  typedef typename CGAL::Default::Get<
      VertexPointMap,
      typename boost::property_map<TriangleMesh, CGAL::vertex_point_t>::const_type>::type
      Vertex_point_map;
  /// the geometric traits
  typedef typename CGAL::Default::Get<GeomTraits,
                                      typename CGAL::Kernel_traits<typename boost::property_traits<
                                          Vertex_point_map>::value_type>::Kernel>::type Geom_traits;
  /// the number type
  typedef typename Geom_traits::FT FT;
  /// the point type
  typedef typename Geom_traits::Point_3 Point_3;
  /// the vector type
  typedef typename Geom_traits::Vector_3 Vector_3;
  /// the vertex descriptor of the mesh
  typedef typename boost::graph_traits<TriangleMesh>::vertex_descriptor vertex_descriptor;
  /// @}

private:
  typedef internal::Triangle_mesh_data<Geom_traits, vertex_descriptor> Data;
  std::shared_ptr<const Data> data_;
  const TriangleMesh* tm_;

public:
  /// \name Creation
  /// @{
  /*!
  builds the surface of `tm`.

  \param tm the input mesh: a non-empty, valid, manifold triangle mesh (possibly with borders
         and several connected components) without isolated vertices, with finite coordinates
         and no zero-area face.
  \param np an optional sequence of named parameters among the ones listed below; CGAL's
         parameters and this package's (`CGAL::Advancing_front_meshing::parameters`) can be
         mixed, e.g. `parameters::curvature_ring_size(2, CGAL::parameters::geom_traits(k))`.

  \cgalNamedParamsBegin
    \cgalParamNBegin{vertex_point_map}
      \cgalParamDescription{a property map associating points to the vertices of `tm`}
      \cgalParamType{`Vertex_point_map`}
      \cgalParamDefault{`get_const_property_map(CGAL::vertex_point, tm)`}
    \cgalParamNEnd
    \cgalParamNBegin{geom_traits}
      \cgalParamDescription{an instance of the geometric traits class}
      \cgalParamType{`Geom_traits`}
      \cgalParamDefault{`Geom_traits()`}
    \cgalParamNEnd
    \cgalParamNBegin{vertex_index_map}
      \cgalParamDescription{a property map associating to each vertex of `tm` a unique index
                            in `[0, num_vertices(tm))`}
      \cgalParamType{a model of `ReadablePropertyMap` with `std::size_t` values}
      \cgalParamDefault{an automatically indexed internal map}
    \cgalParamNEnd
    \cgalParamNBegin{face_index_map}
      \cgalParamDescription{a property map associating to each face of `tm` a unique index in
                            `[0, num_faces(tm))`}
      \cgalParamType{a model of `ReadablePropertyMap` with `std::size_t` values}
      \cgalParamDefault{an automatically indexed internal map}
    \cgalParamNEnd
    \cgalParamNBegin{curvature_ring_size}
      \cgalParamDescription{the number k of vertex rings around a vertex to which the
                            curvature jet is fitted (the ring is grown further when it has
                            fewer than 15 points)}
      \cgalParamType{an integer type}
      \cgalParamDefault{3}
      \cgalParamExtra{must be at least 1}
    \cgalParamNEnd
  \cgalNamedParamsEnd

  \throws Meshing_error with `Error_code::INVALID_PARAMETER` if `curvature_ring_size` < 1.
  \throws Meshing_error with `Error_code::INVALID_INPUT` if `tm` is empty, has an isolated
          vertex, a non-triangle face, a non-finite coordinate, an invalid halfedge structure
          (`CGAL::is_valid_polygon_mesh()`), a non-manifold vertex, or a zero-area face, if it
          has removed elements that were not garbage-collected (`Surface_mesh`), or if an
          index map is not a bijection.
  */
  template <class NamedParameters = CGAL::parameters::Default_named_parameters>
  explicit Triangle_mesh_surface(const TriangleMesh& tm,
                                 const NamedParameters& np = CGAL::parameters::default_values())
      : tm_(&tm) {
    using CGAL::parameters::choose_parameter;
    using CGAL::parameters::get_parameter;

    auto data = std::make_shared<Data>();
    data->traits = choose_parameter<Geom_traits>(get_parameter(np, CGAL::internal_np::geom_traits));

    const auto ring = choose_parameter(
        get_parameter(np, CGAL::Advancing_front_meshing::internal_np::curvature_ring_size_v), 3);
    if (!(ring >= 1))
      throw Meshing_error(Error_code::INVALID_PARAMETER,
                          "Triangle_mesh_surface: curvature_ring_size must be at least 1");
    data->ring_size = static_cast<std::size_t>(ring);

    Vertex_point_map vpm = get_vertex_point_map(tm, np);
    typedef decltype(CGAL::get_initialized_vertex_index_map(tm, np)) Vertex_index_map;
    typedef decltype(CGAL::get_initialized_face_index_map(tm, np)) Face_index_map;
    typedef internal::Triangle_mesh_surface_builder<TriangleMesh, Geom_traits, Vertex_point_map,
                                                    Vertex_index_map, Face_index_map>
        Builder;
    Builder::validate(tm, vpm, data->traits);
    Builder builder(tm, vpm, CGAL::get_initialized_vertex_index_map(tm, np),
                    CGAL::get_initialized_face_index_map(tm, np), *data);
    builder.run();
    data_ = std::move(data);
  }
  /// @}

  /// \name Guidance-field input
  /// @{
  /// writes `std::pair<Point_3, FT>(p, k)` to `out` for every vertex: its point and its
  /// \f$\kappa_{\max}\f$.
  template <class OutputIterator>
  OutputIterator curvature_samples(OutputIterator out) const {
    for (std::size_t i = 0; i < data_->points.size(); ++i)
      *out++ = std::pair<Point_3, FT>(data_->points[i], data_->kappa[i]);
    return out;
  }
  /// @}

  /// \name Initial fronts
  /// @{
  /// writes every border cycle of the mesh as a `std::vector<Point_3>` (last point not
  /// repeated) to `out`, in the direction of the face halfedges along the border: the surface
  /// lies on the left seen from the normal side.
  template <class OutputIterator>
  OutputIterator boundary_loops(OutputIterator out) const {
    for (const std::vector<Point_3>& loop : data_->boundary_loops)
      *out++ = loop;
    return out;
  }
  /// writes one `Point_3` per connected component without border to `out`: the centroid of
  /// the face of the component whose largest vertex curvature is the smallest.
  template <class OutputIterator>
  OutputIterator seeds(OutputIterator out) const {
    for (const Point_3& p : data_->seeds)
      *out++ = p;
    return out;
  }
  /// the total area of the mesh.
  FT area() const { return data_->area; }
  /// @}

  /// \name Differential geometry
  /// @{
  /// the unit normal at the point of the mesh closest to `p`: the normalized barycentric
  /// interpolation of the vertex normals of its face. The null vector if `p` is not finite.
  Vector_3 normal(const Point_3& p) const {
    if (!is_finite(p))
      return CGAL::NULL_VECTOR;
    return data_->normal_at(data_->locate(p));
  }
  /// \f$\kappa_{\max}\f$ at the point of the mesh closest to `p`: the barycentric
  /// interpolation of the vertex values of its face. 0 if `p` is not finite.
  FT max_curvature(const Point_3& p) const {
    if (!is_finite(p))
      return FT(0);
    return data_->kappa_at(data_->locate(p));
  }
  /// @}

  /// \name Projections
  /// @{
  /// writes the point of the mesh closest to `p` to `q` and the interpolated unit normal there
  /// to `n`. Returns `false` (and leaves `q`, `n` unchanged) only if `p` is not finite.
  bool project(const Point_3& p, Point_3& q, Vector_3& n) const {
    if (!is_finite(p))
      return false;
    const typename Data::Location loc = data_->locate(p);
    q = loc.point;
    n = data_->normal_at(loc);
    return true;
  }

  /*!
  edge-length-preserving projection (Section 4.2.1): among the intersections of the mesh with
  the ring \f$\{x : |x-p_1| = d_1, |x-p_2| = d_2\}\f$ that lie within a quarter turn (around
  the axis \f$p_1p_2\f$) of the tentative point `t` and whose interpolated normal has a positive
  dot product with `n_hint`, writes the one closest in angle to `t` to `q`, and the
  interpolated unit normal there to `n`.

  The ring is the circle of center \f$c = p_1 + a\,(p_2-p_1)/|p_2-p_1|\f$,
  \f$a = (|p_1p_2|^2 + d_1^2 - d_2^2) / (2|p_1p_2|)\f$, and radius \f$\sqrt{d_1^2-a^2}\f$ in the
  plane orthogonal to \f$p_1p_2\f$. The faces it may cross are found with a traversal of the
  face hierarchy (boxes meeting both spherical shells, the ring plane and the bounding box of the
  arc searched), and each is intersected with the ring analytically. The arc within 30 degrees
  of `t` is searched first, and the half ring only if it holds no qualifying intersection: the
  result is the same (the best intersection of the narrow arc is the best of the half ring),
  and the narrow search visits fewer boxes and faces (on armadillo at rho 0.5, 97% of the
  projections end there; 23 faces and 39 boxes are tested per projection instead of 30 and
  42). `q` lies on the ring up to rounding and in the closure of a face up to a relative
  tolerance of \f$10^{-10}\f$.

  Returns `false`, leaving `q` and `n` unchanged, if the ring does not exist (the spheres do
  not meet, \f$p_1 = p_2\f$), if `t` is on the axis of the ring, or if no intersection
  qualifies.
  */
  bool project_on_ring(const Point_3& p1, const Point_3& p2, FT d1, FT d2, const Point_3& t,
                       const Vector_3& n_hint, Point_3& q, Vector_3& n) const {
    const double P1[3] = {CGAL::to_double(p1.x()), CGAL::to_double(p1.y()),
                          CGAL::to_double(p1.z())};
    const double P2[3] = {CGAL::to_double(p2.x()), CGAL::to_double(p2.y()),
                          CGAL::to_double(p2.z())};
    const double T[3] = {CGAL::to_double(t.x()), CGAL::to_double(t.y()), CGAL::to_double(t.z())};
    const double N[3] = {CGAL::to_double(n_hint.x()), CGAL::to_double(n_hint.y()),
                         CGAL::to_double(n_hint.z())};
    internal::Triangle_mesh_ring_query query;
    if (!query.set(P1, P2, CGAL::to_double(d1), CGAL::to_double(d2), T, N))
      return false;
    // The intersection is almost always within a few degrees of `t`: search the arc of
    // +-narrow_accept_deg first (a small part of the tree); its best intersection, if any, is
    // the best of the half ring (see `restrict_arc()`). Otherwise search the half ring.
    {
      internal::Triangle_mesh_ring_query narrow = query;
      const double deg = 3.14159265358979323846 / 180;
      narrow.restrict_arc(std::cos(narrow_prune_deg * deg), std::sin(narrow_prune_deg * deg),
                          std::cos(narrow_accept_deg * deg),
                          1e-6 * narrow.r + 4e-10 * data_->diagonal);
      internal::Triangle_mesh_ring_search<Data> search(narrow, *data_);
      search.run();
      if (search.found())
        return output(search, q, n);
    }
    internal::Triangle_mesh_ring_search<Data> search(query, *data_);
    search.run();
    if (!search.found())
      return false;
    return output(search, q, n);
  }
  /// @}

  /// \name Access
  /// @{
  /// the input mesh.
  const TriangleMesh& mesh() const { return *tm_; }
  /// the geometric traits.
  const Geom_traits& geom_traits() const { return data_->traits; }
  /// the bounding box of the vertices.
  const CGAL::Bbox_3& bbox() const { return data_->bbox; }
  /// the length of the diagonal of `bbox()`.
  FT bbox_diagonal() const { return FT(data_->diagonal); }
  /// the number of border cycles (the size of the range written by `boundary_loops()`).
  std::size_t number_of_boundary_loops() const { return data_->boundary_loops.size(); }
  /// the number of connected components of faces.
  std::size_t number_of_components() const { return data_->number_of_components; }
  /// the number of seeds (connected components without border).
  std::size_t number_of_seeds() const { return data_->seeds.size(); }
  /// the k of the k-rings used for the curvature.
  std::size_t curvature_ring_size() const { return data_->ring_size; }
  /// the number of vertices of the mesh.
  std::size_t number_of_vertices() const { return data_->points.size(); }
  /// the `i`-th vertex in the order of `vertices(mesh())`, `i < number_of_vertices()`; the
  /// per-vertex accessors below use this numbering.
  vertex_descriptor vertex(std::size_t i) const { return data_->vertex_handles[i]; }
  /// the point of the `i`-th vertex.
  const Point_3& vertex_point(std::size_t i) const { return data_->points[i]; }
  /// the unit normal at the `i`-th vertex.
  const Vector_3& vertex_normal(std::size_t i) const { return data_->normals[i]; }
  /// \f$\kappa_{\max}\f$ at the `i`-th vertex (0 if its connected component has fewer than 6
  /// vertices).
  FT vertex_max_curvature(std::size_t i) const { return data_->kappa[i]; }
  /// @}

private:
  // the arcs of the first ring search (degrees around the tentative direction)
#ifndef CGAL_AFM_RING_ACCEPT_DEG
  static constexpr double narrow_accept_deg = 30, narrow_prune_deg = 36;
#else
  static constexpr double narrow_accept_deg = CGAL_AFM_RING_ACCEPT_DEG,
                          narrow_prune_deg = CGAL_AFM_RING_ACCEPT_DEG + 6;
#endif

  template <class Search>
  static bool output(const Search& search, Point_3& q, Vector_3& n) {
    const double* x = search.point();
    const double* m = search.normal();
    q = Point_3(FT(x[0]), FT(x[1]), FT(x[2]));
    n = Vector_3(FT(m[0]), FT(m[1]), FT(m[2]));
    return true;
  }

  static bool is_finite(const Point_3& p) {
    return std::isfinite(CGAL::to_double(p.x())) && std::isfinite(CGAL::to_double(p.y())) &&
           std::isfinite(CGAL::to_double(p.z()));
  }

  template <class NamedParameters>
  static Vertex_point_map get_vertex_point_map(const TriangleMesh& tm, const NamedParameters& np) {
    if constexpr (CGAL::parameters::is_default_parameter<
                      NamedParameters, CGAL::internal_np::vertex_point_t>::value) {
      return get_const_property_map(CGAL::vertex_point, tm);
    } else {
      (void)tm;
      return CGAL::parameters::get_parameter(np, CGAL::internal_np::vertex_point);
    }
  }
};

#ifndef DOXYGEN_RUNNING
// C++17 deduction guide: `Triangle_mesh_surface s(tm, np)` takes the point map and the traits
// from `np`.
template <class TriangleMesh, class NamedParameters>
Triangle_mesh_surface(const TriangleMesh&, const NamedParameters&) -> Triangle_mesh_surface<
    TriangleMesh, typename CGAL::GetGeomTraits<TriangleMesh, NamedParameters>::type,
    typename CGAL::GetVertexPointMap<TriangleMesh, NamedParameters>::const_type>;
#endif

} // namespace Advancing_front_meshing
} // namespace CGAL

#endif // CGAL_ADVANCING_FRONT_MESHING_TRIANGLE_MESH_SURFACE_H
