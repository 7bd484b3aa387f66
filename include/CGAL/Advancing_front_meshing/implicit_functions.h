// Copyright (c) 2026 The Advancing_front_meshing project.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s): The Advancing_front_meshing team

#ifndef CGAL_ADVANCING_FRONT_MESHING_IMPLICIT_FUNCTIONS_H
#define CGAL_ADVANCING_FRONT_MESHING_IMPLICIT_FUNCTIONS_H

#include <CGAL/Advancing_front_meshing/Implicit_function.h>
#include <CGAL/Advancing_front_meshing/Meshing_error.h>

#include <CGAL/Bbox_3.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include <array>
#include <cstddef>
#include <memory>
#include <string>
#include <type_traits>

namespace CGAL {
namespace Advancing_front_meshing {

/// \ingroup PkgAdvancingFrontMeshingRef
/// \brief Built-in implicit functions with known topology, for tests, examples and benchmarks,
/// and `Builtin_field`, which selects one by name at run time.
///
/// Each is a functor usable with `Implicit_function` (a templated call operator written with
/// `+`, `-`, `*` only) and carries its name, a description, the domain box, the suggested root
/// cells, the isovalue, the side of the inside, and the expected topology of the level set
/// inside the domain.
namespace implicit_functions {

/// The topology of a surface: number of connected components, total genus (the sum over the
/// components) and number of boundary loops.
struct Expected_topology {
  std::size_t components = 0;     ///< connected components
  std::size_t genus = 0;          ///< sum of the genera of the components
  std::size_t boundary_loops = 0; ///< boundary curves
  /// V - E + F of any triangulation: 2 c - 2 g - b
  long euler_characteristic() const {
    return 2 * long(components) - 2 * long(genus) - long(boundary_loops);
  }
};

/// The unit sphere \f$ x^2 + y^2 + z^2 - 1 \f$.
struct Sphere {
  static const char* name() { return "sphere"; }
  static const char* description() { return "unit sphere x^2 + y^2 + z^2 = 1"; }
  template <class T>
  T operator()(const T& x, const T& y, const T& z) const {
    return x * x + y * y + z * z - 1;
  }
  static CGAL::Bbox_3 domain() { return CGAL::Bbox_3(-1.25, -1.25, -1.25, 1.25, 1.25, 1.25); }
  static std::array<std::size_t, 3> root_cells() { return {{8, 8, 8}}; }
  static double isovalue() { return 0; }
  static bool positive_inside() { return false; }
  static Expected_topology topology() { return {1, 0, 0}; }
};

/// The torus of radii R = 1 and r = 0.4 around the z axis:
/// \f$ (x^2 + y^2 + z^2 + R^2 - r^2)^2 - 4 R^2 (x^2 + y^2) \f$ (a quartic, smooth everywhere on the
/// surface).
struct Torus {
  static const char* name() { return "torus"; }
  static const char* description() { return "torus of radii 1 and 0.4 around the z axis"; }
  template <class T>
  T operator()(const T& x, const T& y, const T& z) const {
    const T q = x * x + y * y;
    const T s = q + z * z + (1.0 - 0.16);
    return s * s - 4.0 * q;
  }
  static CGAL::Bbox_3 domain() { return CGAL::Bbox_3(-1.6, -1.6, -0.6, 1.6, 1.6, 0.6); }
  static std::array<std::size_t, 3> root_cells() { return {{8, 8, 3}}; }
  static double isovalue() { return 0; }
  static bool positive_inside() { return false; }
  static Expected_topology topology() { return {1, 1, 0}; }
};

/// A genus-2 surface: the tube \f$ g(x, y)^2 + z^2 = c \f$ around the lemniscate of Bernoulli
/// \f$ g = (x^2 + y^2)^2 - x^2 + y^2 = 0 \f$, with c = 0.04. Inside (f < 0) is a thickened
/// figure eight: \f$ |g| < 0.2 \f$ in the plane z = 0 leaves two holes because g reaches -1/4
/// at the centres of the lobes (\f$ x = \pm 1/\sqrt 2 \f$), so the genus is 2. The surface is
/// smooth: \f$ \nabla f = 0 \f$ needs z = 0 and either g = 0 (where f = -c) or
/// \f$ \nabla g = 0 \f$, i.e. the origin (f = -c) or the lobe centres (f = 1/16 - c > 0).
struct Genus_two {
  static const char* name() { return "genus2"; }
  static const char* description() {
    return "genus-2 tube ((x^2+y^2)^2 - x^2 + y^2)^2 + z^2 = 0.04 around a lemniscate";
  }
  template <class T>
  T operator()(const T& x, const T& y, const T& z) const {
    const T x2 = x * x, y2 = y * y;
    const T g = (x2 + y2) * (x2 + y2) - x2 + y2;
    return g * g + z * z - 0.04;
  }
  static CGAL::Bbox_3 domain() { return CGAL::Bbox_3(-1.3, -0.75, -0.35, 1.3, 0.75, 0.35); }
  static std::array<std::size_t, 3> root_cells() { return {{8, 5, 2}}; }
  static double isovalue() { return 0; }
  static bool positive_inside() { return false; }
  static Expected_topology topology() { return {1, 2, 0}; }
};

/// The tangle cube \f$ x^4 - 5x^2 + y^4 - 5y^2 + z^4 - 5z^2 + 11.8 \f$. With
/// \f$ h(t) = t^4 - 5t^2 \f$ (minimum -6.25 at \f$ t = \pm\sqrt{2.5} \f$, h(0) = 0), f is -6.95
/// at the 8 points \f$ (\pm\sqrt{2.5})^3 \f$, -0.7 at the 12 points with two coordinates
/// \f$ \pm\sqrt{2.5} \f$ and one 0, and 5.55 at the 6 points with one coordinate
/// \f$ \pm\sqrt{2.5} \f$: inside (f < 0) are 8 blobs at the corners of a cube joined by 12
/// tubes along its edges, a thickened cube frame of genus 12 - 8 + 1 = 5, one component. Its
/// extent is \f$ |x| \le 2.27 \f$.
struct Tangle_cube {
  static const char* name() { return "tangle"; }
  static const char* description() {
    return "tangle cube x^4 - 5x^2 + y^4 - 5y^2 + z^4 - 5z^2 + 11.8 = 0 (genus 5)";
  }
  template <class T>
  T operator()(const T& x, const T& y, const T& z) const {
    const T x2 = x * x, y2 = y * y, z2 = z * z;
    return x2 * (x2 - 5.0) + y2 * (y2 - 5.0) + z2 * (z2 - 5.0) + 11.8;
  }
  static CGAL::Bbox_3 domain() { return CGAL::Bbox_3(-2.5, -2.5, -2.5, 2.5, 2.5, 2.5); }
  static std::array<std::size_t, 3> root_cells() { return {{8, 8, 8}}; }
  static double isovalue() { return 0; }
  static bool positive_inside() { return false; }
  static Expected_topology topology() { return {1, 5, 0}; }
};

/// An ellipsoid of extreme aspect, semi-axes 1, 1 and 0.1:
/// \f$ x^2 + y^2 + 100 z^2 - 1 \f$. The curvature ranges from 0.1 at the poles to 100 on the rim
/// (a/c^2), so the ideal edge length varies by a factor 1000 and the two sheets are 0.2 apart
/// where the triangles are largest: this stresses the grading, the certified sampling and
/// the front interference tests. A thinner one (c = 0.05, curvature 400 on the rim) is as
/// meshable but needs about four times as many triangles for the same rho, which is too slow
/// for the unit test.
struct Flat_ellipsoid {
  static const char* name() { return "ellipsoid"; }
  static const char* description() {
    return "flat ellipsoid x^2 + y^2 + (z/0.1)^2 = 1 (curvature 0.1 to 100)";
  }
  template <class T>
  T operator()(const T& x, const T& y, const T& z) const {
    return x * x + y * y + 100.0 * (z * z) - 1;
  }
  static CGAL::Bbox_3 domain() { return CGAL::Bbox_3(-1.2, -1.2, -0.15, 1.2, 1.2, 0.15); }
  static std::array<std::size_t, 3> root_cells() { return {{8, 8, 1}}; }
  static double isovalue() { return 0; }
  static bool positive_inside() { return false; }
  static Expected_topology topology() { return {1, 0, 0}; }
};

/// The unit sphere clipped by the cube \f$ [-0.9, 0.9]^3 \f$, as \f$ 1 - x^2 - y^2 - z^2 \f$ with
/// the inside where f > 0 (`positive_inside`). Each face of the cube (at distance 0.9) cuts the
/// sphere along a circle of radius \f$ \sqrt{1 - 0.81} = 0.436 \f$, which lies inside the face
/// (half-width 0.9); the edges and corners of the cube are outside the sphere (at distances 1.27
/// and 1.56). So the surface is a sphere minus 6 disks: one component, genus 0, 6 boundary
/// loops. The root-cell lines (multiples of 0.3) are not tangent to the circles: a tangency would
/// leave the boundary subdivision uncertified there.
struct Clipped_sphere {
  static const char* name() { return "clipped_sphere"; }
  static const char* description() {
    return "unit sphere 1 - x^2 - y^2 - z^2 = 0 clipped by the cube [-0.9, 0.9]^3 (6 holes)";
  }
  template <class T>
  T operator()(const T& x, const T& y, const T& z) const {
    return 1 - (x * x + y * y + z * z);
  }
  static CGAL::Bbox_3 domain() { return CGAL::Bbox_3(-0.9, -0.9, -0.9, 0.9, 0.9, 0.9); }
  static std::array<std::size_t, 3> root_cells() { return {{6, 6, 6}}; }
  static double isovalue() { return 0; }
  static bool positive_inside() { return true; }
  static Expected_topology topology() { return {1, 0, 6}; }
};

/// The torus of `Torus` cut in half by the plane y = 0 through its axis (the domain is
/// \f$ y \le 0 \f$): a bent tube whose two boundary loops are circles of radius 0.4 centred at
/// \f$ (\pm 1, 0, 0) \f$ on the face y = 0. One component, genus 0, 2 boundary loops.
struct Half_torus {
  static const char* name() { return "half_torus"; }
  static const char* description() {
    return "torus of radii 1 and 0.4 cut in half by the plane y = 0 (2 boundary circles)";
  }
  template <class T>
  T operator()(const T& x, const T& y, const T& z) const {
    return Torus()(x, y, z);
  }
  static CGAL::Bbox_3 domain() { return CGAL::Bbox_3(-1.6, -1.6, -0.6, 1.6, 0.0, 0.6); }
  static std::array<std::size_t, 3> root_cells() { return {{8, 4, 3}}; }
  static double isovalue() { return 0; }
  static bool positive_inside() { return false; }
  static Expected_topology topology() { return {1, 0, 2}; }
};

/// calls `v(F())` for every built-in function `F` above, in the order of their listing.
template <class Visitor>
void for_each_function(Visitor&& v) {
  v(Sphere());
  v(Torus());
  v(Genus_two());
  v(Tangle_cube());
  v(Flat_ellipsoid());
  v(Clipped_sphere());
  v(Half_torus());
}

/// calls `v(F())` for the built-in function named `name`; returns `false` if there is none.
template <class Visitor>
bool visit_function(const std::string& name, Visitor&& v) {
  bool found = false;
  for_each_function([&](const auto& f) {
    if (!found && name == f.name()) {
      found = true;
      v(f);
    }
  });
  return found;
}

/*!
\ingroup PkgAdvancingFrontMeshingRef
\brief A model of `IsosurfaceField`: the `Implicit_function` of one of the built-in functions,
chosen at run time by its name, behind a virtual interface (so that the mesher is compiled once
for all of them), with the function's isovalue, side of the inside and expected topology.

Copies share the function (cheap).

\tparam GeomTraits a model of `Kernel` with `FT` convertible to `double`

\cgalModels `IsosurfaceField`
*/
template <class GeomTraits = CGAL::Epick>
class Builtin_field {
public:
  /// \name Types
  /// @{
  typedef GeomTraits Geom_traits;              ///< the geometric traits
  typedef CGAL::Interval_nt_advanced Interval; ///< the interval type
  /// @}

  /// \name Creation
  /// @{
  /// the built-in function `f` (one of the types above)
  template <class Function,
            class = std::enable_if_t<!std::is_convertible<Function, std::string>::value>>
  explicit Builtin_field(const Function& f) : p_(std::make_shared<Model<Function>>(f)) {}
  /// the built-in function called `name`
  /// \throws Meshing_error with `Error_code::INVALID_PARAMETER` if there is none
  explicit Builtin_field(const std::string& name) {
    visit_function(name, [this](const auto& f) {
      p_ = std::make_shared<Model<std::decay_t<decltype(f)>>>(f);
    });
    if (!p_)
      throw Meshing_error(Error_code::INVALID_PARAMETER,
                          "unknown implicit function '" + name + "'");
  }
  /// @}

  /// \name The function
  /// @{
  const char* name() const { return p_->name(); }                ///< its name
  const char* description() const { return p_->description(); }  ///< its description
  double isovalue() const { return p_->isovalue(); }             ///< its isovalue
  bool positive_inside() const { return p_->positive_inside(); } ///< whether f > a is inside
  Expected_topology topology() const { return p_->topology(); }  ///< the expected topology
  /// @}

  /// \name IsosurfaceField
  /// @{
  CGAL::Bbox_3 domain() const { return p_->domain(); }
  std::array<std::size_t, 3> root_cells() const { return p_->root_cells(); }
  double value(const std::array<double, 3>& p) const { return p_->value(p); }
  void evaluate(const std::array<double, 3>& p, double& f, std::array<double, 3>& g,
                std::array<double, 6>& h) const {
    p_->evaluate(p, f, g, h);
  }
  /// f and its gradient only (see `Implicit_function::evaluate()`)
  void evaluate(const std::array<double, 3>& p, double& f, std::array<double, 3>& g) const {
    p_->evaluate(p, f, g);
  }
  Interval bound_value(const CGAL::Bbox_3& box, const std::array<std::size_t, 3>& cell) const {
    return p_->bound_value(box, cell);
  }
  void bound(const CGAL::Bbox_3& box, const std::array<std::size_t, 3>& cell, Interval& F,
             std::array<Interval, 3>& G, std::array<Interval, 6>& H) const {
    p_->bound(box, cell, F, G, H);
  }
  /// @}

private:
  struct Base {
    virtual ~Base() {}
    virtual const char* name() const = 0;
    virtual const char* description() const = 0;
    virtual double isovalue() const = 0;
    virtual bool positive_inside() const = 0;
    virtual Expected_topology topology() const = 0;
    virtual CGAL::Bbox_3 domain() const = 0;
    virtual std::array<std::size_t, 3> root_cells() const = 0;
    virtual double value(const std::array<double, 3>& p) const = 0;
    virtual void evaluate(const std::array<double, 3>& p, double& f, std::array<double, 3>& g,
                          std::array<double, 6>& h) const = 0;
    virtual void evaluate(const std::array<double, 3>& p, double& f,
                          std::array<double, 3>& g) const = 0;
    virtual Interval bound_value(const CGAL::Bbox_3& box,
                                 const std::array<std::size_t, 3>& cell) const = 0;
    virtual void bound(const CGAL::Bbox_3& box, const std::array<std::size_t, 3>& cell, Interval& F,
                       std::array<Interval, 3>& G, std::array<Interval, 6>& H) const = 0;
  };
  template <class Function>
  struct Model : Base {
    explicit Model(const Function& f) : field(f, Function::domain(), Function::root_cells()) {}
    const char* name() const override { return Function::name(); }
    const char* description() const override { return Function::description(); }
    double isovalue() const override { return Function::isovalue(); }
    bool positive_inside() const override { return Function::positive_inside(); }
    Expected_topology topology() const override { return Function::topology(); }
    CGAL::Bbox_3 domain() const override { return field.domain(); }
    std::array<std::size_t, 3> root_cells() const override { return field.root_cells(); }
    double value(const std::array<double, 3>& p) const override { return field.value(p); }
    void evaluate(const std::array<double, 3>& p, double& f, std::array<double, 3>& g,
                  std::array<double, 6>& h) const override {
      field.evaluate(p, f, g, h);
    }
    void evaluate(const std::array<double, 3>& p, double& f,
                  std::array<double, 3>& g) const override {
      field.evaluate(p, f, g);
    }
    Interval bound_value(const CGAL::Bbox_3& box,
                         const std::array<std::size_t, 3>& cell) const override {
      return field.bound_value(box, cell);
    }
    void bound(const CGAL::Bbox_3& box, const std::array<std::size_t, 3>& cell, Interval& F,
               std::array<Interval, 3>& G, std::array<Interval, 6>& H) const override {
      field.bound(box, cell, F, G, H);
    }
    Implicit_function<Function, GeomTraits> field;
  };
  std::shared_ptr<const Base> p_;
};

} // namespace implicit_functions
} // namespace Advancing_front_meshing
} // namespace CGAL

#endif // CGAL_ADVANCING_FRONT_MESHING_IMPLICIT_FUNCTIONS_H
