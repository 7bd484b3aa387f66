/*!
\ingroup PkgAdvancingFrontMeshingConcepts
\cgalConcept

The concept `IsosurfaceField` describes a scalar field \f$ f : D \to \mathbb{R} \f$ on an
axis-aligned box \f$ D \f$ whose level sets \f$ \{f = a\} \f$ are meshed by
`Isosurface_surface` and `mesh_isosurface()`.

\f$ D \f$ is split into `root_cells()` equal boxes ("root cells"). Inside each root cell
\f$ f \f$ must be \f$ C^2 \f$ (for a spline volume: one polynomial piece per grid cell; across
root cells \f$ f \f$ needs only be \f$ C^1 \f$). Besides point evaluation of \f$ f \f$, its
gradient and its Hessian, a model gives *certified enclosures* of \f$ f \f$, its gradient and
its Hessian over any axis-aligned box inside one root cell (Section 4.6.2 of the reference):
they must contain every value taken in the box, rounding errors included. These enclosures drive
the certified guidance field (curvature bound \f$ \kappa_{\max} \le r(H)/|\nabla f| \f$,
eq. 4.18), the isotopic boundary extraction on the faces of \f$ D \f$ (Section 4.6.3) and the
rejection of empty cells.

\cgalHasModel `CGAL::Advancing_front_meshing::Implicit_function`
\cgalHasModel `CGAL::Advancing_front_meshing::Regular_grid_volume`
*/
class IsosurfaceField {
public:
  /// \name Types
  /// @{
  /// a model of `Kernel` whose `FT` is convertible to `double`
  typedef unspecified_type Geom_traits;
  /// the interval type of the enclosures: `CGAL::Interval_nt_advanced`
  /// (`CGAL::Interval_nt<false>`). `bound()` and `bound_value()` are called with the FPU
  /// rounding mode set upward (the caller holds a `CGAL::Protect_FPU_rounding<true>`), as
  /// `Interval_nt_advanced` requires.
  typedef CGAL::Interval_nt_advanced Interval;
  /// @}

  /// \name Domain
  /// @{
  /// the box \f$ D \f$ on which \f$ f \f$ is defined
  CGAL::Bbox_3 domain() const;
  /// the number of root cells along x, y and z (each at least 1)
  std::array<std::size_t, 3> root_cells() const;
  /// @}

  /// \name Point evaluation (round-to-nearest mode)
  /// @{
  /// \f$ f(p) \f$, for `p` in \f$ D \f$ (coordinates x, y, z)
  double value(const std::array<double, 3>& p) const;
  /// \f$ f(p) \f$, \f$ \nabla f(p) \f$ and the Hessian of \f$ f \f$ at `p`, stored as
  /// (xx, xy, xz, yy, yz, zz)
  void evaluate(const std::array<double, 3>& p, double& f, std::array<double, 3>& gradient,
                std::array<double, 6>& hessian) const;
  /// *Optional.* \f$ f(p) \f$ and \f$ \nabla f(p) \f$ only, with the values the full
  /// `evaluate()` gives. When a model has it, `Isosurface_surface` calls it wherever the Hessian
  /// is not needed (normals, distance estimates, the normal at a root of the ring projection);
  /// otherwise it calls the full `evaluate()`. `Implicit_function` and `Regular_grid_volume`
  /// have it.
  void evaluate(const std::array<double, 3>& p, double& f,
                std::array<double, 3>& gradient) const;
  /// @}

  /// \name Certified enclosures (round-upward mode)
  /// @{
  /// an interval containing \f$ f(x) \f$ for every \f$ x \f$ of `box`. `box` lies in the root
  /// cell of index (i, j, k) given by `cell` and may be flat along some axes (a face, an edge
  /// or a point of a cell). Meant to be cheap: it is used to reject the boxes the level set
  /// cannot cross.
  Interval bound_value(const CGAL::Bbox_3& box, const std::array<std::size_t, 3>& cell) const;
  /// enclosures, over `box` (as in `bound_value()`), of \f$ f \f$ (`F`), of the gradient
  /// (`G`: x, y, z) and of the Hessian (`H`: xx, xy, xz, yy, yz, zz).
  void bound(const CGAL::Bbox_3& box, const std::array<std::size_t, 3>& cell, Interval& F,
             std::array<Interval, 3>& G, std::array<Interval, 6>& H) const;
  /// @}
};
