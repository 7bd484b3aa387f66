/*!
\ingroup PkgAdvancingFrontMeshingConcepts
\cgalConcept

The concept `AdvancingFrontSurface` describes everything the advancing-front triangulator
knows about the surface it meshes. The triangulator is blind to how the surface is defined:
triangle meshes, implicit functions, volumes, point sets and CSG combinations are all models.

All points given to and returned by a model are in the same Cartesian frame.
The surface must be an orientable 2-manifold (possibly with boundary) whose `normal()` is
consistently oriented; triangles are produced counterclockwise seen from the normal side.

\cgalHasModel `CGAL::Advancing_front_meshing::Triangle_mesh_surface`
*/
class AdvancingFrontSurface {
public:
  /// \name Types
  /// @{
  /// a model of `Kernel`
  typedef unspecified_type Geom_traits;
  typedef Geom_traits::FT FT;
  typedef Geom_traits::Point_3 Point_3;
  typedef Geom_traits::Vector_3 Vector_3;
  /// @}

  /// \name Guidance-field input
  /// @{
  /// writes samples of the maximum absolute curvature as `std::pair<Point_3, FT>` (a point on
  /// or near the surface, \f$\kappa\ge 0\f$) to `out`. Each sample adds the cone
  /// \f$ (1-\eta^{-1})|x-s| + l(\kappa)/\eta \f$ to the guidance field, so a sample need not
  /// lie on the surface: a certified model writes, for each cell of a cover of the surface, a
  /// point of the cell with an upper bound of \f$\kappa_{\max}\f$ over the cell. The samples must
  /// be dense enough for the guidance field to bound the ideal size from below
  /// (Section 4.3.2 of the reference).
  template <class OutputIterator> OutputIterator curvature_samples(OutputIterator out) const;
  /// @}

  /// \name Initial fronts
  /// @{
  /// writes the boundary curves as `std::vector<Point_3>` (closed polylines, last point not
  /// repeated) to `out`. Each loop is oriented so that the surface lies on its left seen from
  /// the normal side (the orientation of the halfedges of the faces incident to a mesh border).
  template <class OutputIterator> OutputIterator boundary_loops(OutputIterator out) const;
  /// writes at least one `Point_3` on (or near: it is projected with `project()`) each
  /// connected component that has no boundary to `out`. The triangulator takes the seeds one
  /// at a time once everything started so far is meshed, and skips a seed that lies on the
  /// output already, so several seeds per component are allowed (and cost little).
  template <class OutputIterator> OutputIterator seeds(OutputIterator out) const;
  /// an estimate of the total area of the surface, or 0 if unknown (used for progress only).
  FT area() const;
  /// @}

  /// \name Differential geometry
  /// @{
  /// the unit normal at `p`, a point on the surface.
  Vector_3 normal(const Point_3& p) const;
  /// the maximum absolute principal curvature at `p`, a point on the surface.
  FT max_curvature(const Point_3& p) const;
  /// @}

  /// \name Projections
  /// @{
  /// projects `p` (near the surface) onto the surface: writes the projected point to `q` and the
  /// unit normal there to `n`; returns `false` if no projection exists.
  bool project(const Point_3& p, Point_3& q, Vector_3& n) const;

  /// edge-length-preserving projection (Section 4.2): finds the point `q` of the surface on the
  /// ring \f$\{x : |x-p_1| = d_1, |x-p_2| = d_2\}\f$ that is nearest, along the ring, to the
  /// tentative point `t` (a point on that ring), among the points whose normal agrees with
  /// `n_hint` (positive dot product). Writes the unit normal at `q` to `n`. Returns `false` if
  /// the ring does not meet the surface within a quarter turn of `t`; the triangulator then
  /// falls back to `project()`.
  bool project_on_ring(const Point_3& p1, const Point_3& p2, FT d1, FT d2, const Point_3& t,
                       const Vector_3& n_hint, Point_3& q, Vector_3& n) const;
  /// @}
};
