// Copyright (c) 2026 The Advancing_front_meshing project.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s): The Advancing_front_meshing team

#ifndef CGAL_SURFACE_MESH_CROSS_PARAMETERIZATION_OCTAHEDRAL_PARAMETERIZATION_H
#define CGAL_SURFACE_MESH_CROSS_PARAMETERIZATION_OCTAHEDRAL_PARAMETERIZATION_H

#include <CGAL/Surface_mesh_cross_parameterization/Cross_parameterization_error.h>
#include <CGAL/Surface_mesh_cross_parameterization/compute_intersurface_map.h>

#include <CGAL/Polygon_mesh_processing/locate.h>
#include <CGAL/boost/graph/Euler_operations.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/iterator.h>

#include <array>
#include <cmath>
#include <cstdlib>
#include <map>
#include <memory>
#include <set>
#include <tuple>
#include <utility>
#include <vector>

namespace CGAL {
namespace Surface_mesh_cross_parameterization {

/// \ingroup PkgSurfaceMeshCrossParameterizationRef
/// \brief The octahedral parameterization of Section 3.5.3 of the reference: a bijective map
/// between a closed genus-0 triangle mesh and the regular octahedron
/// \f$|x| + |y| + |z| = 1\f$, optimized directly (no intermediate sphere), and the geometry
/// image it defines.
///
/// The octahedron is built by this class (its six vertices are \f$\pm e_x, \pm e_y, \pm e_z\f$,
/// in the order \f$+x, -x, +y, -y, +z, -z\f$) and mapped onto `tm` with
/// `compute_intersurface_map()`, the octahedron being the first mesh. The six landmarks are
/// the vertices of `tm` that correspond to the octahedron's vertices (by default the extreme
/// vertices of `tm` along the six axis directions, `octahedral_landmarks()`); as in the
/// reference they only initialize the map unless `keep_landmarks` is set. Since the faces of
/// the octahedron are equilateral, the map's symmetric stretch is the stretch of the
/// octahedral parameterization itself.
///
/// The octahedron unfolds isometrically, face by face, onto the square \f$[-1, 1]^2\f$
/// (Praun and Hoppe): the upper half \f$z \ge 0\f$ onto the diamond \f$|u| + |v| \le 1\f$
/// by \f$(u, v) = (x, y)\f$, each face of the lower half onto the corner triangle of its
/// quadrant. `point()` evaluates the parameterization at any \f$(u, v)\f$ of the square and
/// `geometry_image()` samples it on an \f$n \times n\f$ grid; `geometry_image_mesh()` builds
/// the closed remesh of `tm` whose vertices are the samples (the square's boundary is glued by
/// the octahedron's symmetry, so the result is a closed genus-0 mesh with
/// \f$(n - 1)^2 + 2\f$ vertices, the distinct octahedron points of the grid, and
/// \f$2 (n - 1)^2\f$ triangles).
///
/// \tparam TriangleMesh a model of `FaceListGraph` and `MutableFaceGraph` (e.g.
///   `CGAL::Surface_mesh`) with a vertex point map of points of `GeomTraits`
/// \tparam GeomTraits a CGAL kernel
template <class TriangleMesh, class GeomTraits = typename CGAL::Kernel_traits<
                                  typename boost::property_traits<typename boost::property_map<
                                      TriangleMesh, CGAL::vertex_point_t>::const_type>::value_type>::
                                  Kernel>
class Octahedral_parameterization {
public:
  typedef typename GeomTraits::Point_3 Point_3;
  typedef typename boost::graph_traits<TriangleMesh>::vertex_descriptor vertex_descriptor;
  typedef typename boost::graph_traits<TriangleMesh>::face_descriptor face_descriptor;
  typedef typename boost::graph_traits<TriangleMesh>::halfedge_descriptor halfedge_descriptor;
  typedef Cross_parameterization<TriangleMesh, GeomTraits> Map;
  typedef typename Map::Input_location Face_location;

  /// builds the parameterization of `tm` (closed, connected, genus 0, triangulated);
  /// `landmarks[k]` is the vertex of `tm` mapped to the octahedron vertex `k` (order
  /// \f$+x, -x, +y, -y, +z, -z\f$); `np` are the named parameters of
  /// `compute_intersurface_map()`. `tm` must outlive this object and stay unchanged.
  /// \throws Cross_parameterization_error as `compute_intersurface_map()` does, and
  ///   `INVALID_LANDMARKS` if two landmarks are the same vertex
  template <class NamedParameters = CGAL::parameters::Default_named_parameters>
  Octahedral_parameterization(const TriangleMesh& tm, const std::array<vertex_descriptor, 6>& landmarks,
                              const NamedParameters& np = CGAL::parameters::default_values())
      : tm_(&tm), domain_(new TriangleMesh()) {
    const std::set<vertex_descriptor> distinct(landmarks.begin(), landmarks.end());
    if (distinct.size() != 6)
      throw Cross_parameterization_error(Error_code::INVALID_LANDMARKS,
                                         "octahedral parameterization: the six landmarks must "
                                         "be six different vertices");
    build_octahedron();
    std::vector<std::pair<vertex_descriptor, vertex_descriptor>> pairs;
    for (int k = 0; k < 6; ++k)
      pairs.emplace_back(corner_[k], landmarks[k]);
    map_.reset(new Map(compute_intersurface_map(*domain_, tm, pairs, np)));
  }

  /// the octahedron (the first mesh of the map)
  const TriangleMesh& domain() const { return *domain_; }
  /// the octahedron's vertex `k` (order \f$+x, -x, +y, -y, +z, -z\f$)
  vertex_descriptor domain_vertex(int k) const { return corner_[std::size_t(k)]; }
  /// the inter-surface map from the octahedron to `tm`
  const Map& map() const { return *map_; }

  /// the point of the octahedron at the square coordinates `(u, v)`, \f$|u|, |v| \le 1\f$
  static std::array<double, 3> unfold_inverse(double u, double v) {
    const double s = std::abs(u) + std::abs(v);
    if (s <= 1)
      return {{u, v, 1 - s}};
    return {{sign(u) * (1 - std::abs(v)), sign(v) * (1 - std::abs(u)), 1 - s}};
  }

  /// the location on the octahedron of its point `p` (\f$|x| + |y| + |z| = 1\f$ up to
  /// rounding; `p` is projected radially onto the octahedron first)
  Face_location locate_on_domain(const std::array<double, 3>& p) const {
    const double n = std::abs(p[0]) + std::abs(p[1]) + std::abs(p[2]);
    if (!(n > 0) || !std::isfinite(n))
      throw Cross_parameterization_error(Error_code::INVALID_PARAMETER,
                                         "octahedral parameterization: the origin (or a "
                                         "non-finite point) has no location on the octahedron");
    const int sx = p[0] >= 0 ? 0 : 1, sy = p[1] >= 0 ? 0 : 1, sz = p[2] >= 0 ? 0 : 1;
    const face_descriptor f = face_[sx][sy][sz];
    // weights of the octant's corners +-e_x, +-e_y, +-e_z are |x|, |y|, |z|
    std::array<double, 3> w{{0, 0, 0}};
    const halfedge_descriptor h = halfedge(f, *domain_);
    const vertex_descriptor vs[3] = {source(h, *domain_), target(h, *domain_),
                                     target(next(h, *domain_), *domain_)};
    for (int i = 0; i < 3; ++i)
      for (int axis = 0; axis < 3; ++axis)
        if (vs[i] == corner_[std::size_t(2 * axis + (axis == 0 ? sx : axis == 1 ? sy : sz))])
          w[std::size_t(i)] = std::abs(p[std::size_t(axis)]) / n;
    return Face_location(f, w);
  }

  /// the location on `tm` of the parameterization at the square coordinates `(u, v)`
  Face_location location(double u, double v) const {
    if (!(std::abs(u) <= 1 && std::abs(v) <= 1))
      throw Cross_parameterization_error(Error_code::INVALID_PARAMETER,
                                         "octahedral parameterization: (u, v) outside [-1, 1]^2");
    return map_->image(locate_on_domain(unfold_inverse(u, v)));
  }

  /// the point of `tm` at the square coordinates `(u, v)`
  Point_3 point(double u, double v) const {
    return CGAL::Polygon_mesh_processing::construct_point(location(u, v), *tm_);
  }

  /// the geometry image: `n * n` points of `tm`, row `j` (v from -1 to 1), column `i` (u from
  /// -1 to 1), row-major; `n` odd and at least 3 so that the octahedron's edges run along the
  /// grid
  std::vector<Point_3> geometry_image(std::size_t n) const {
    check_size(n);
    std::vector<Point_3> img;
    img.reserve(n * n);
    const long c = long(n - 1) / 2;
    for (std::size_t j = 0; j < n; ++j)
      for (std::size_t i = 0; i < n; ++i)
        img.push_back(point(double(long(i) - c) / double(c), double(long(j) - c) / double(c)));
    return img;
  }

  /// the closed remesh of `tm` defined by the geometry image of size `n` (odd, >= 3): one
  /// vertex per distinct octahedron point of the grid, two triangles per grid cell, every
  /// triangle inside one face of the octahedron (cells are split along the diagonal parallel
  /// to the octahedron's edges in their quadrant); a closed genus-0 mesh.
  template <class OutputMesh>
  void geometry_image_mesh(std::size_t n, OutputMesh& out) const {
    check_size(n);
    typedef typename boost::graph_traits<OutputMesh>::vertex_descriptor Out_vertex;
    const long c = long(n - 1) / 2;
    // integer octahedron coordinates of grid vertex (i, j), |x| + |y| + |z| = c
    auto octa = [c](long i, long j) {
      const long I = i - c, J = j - c, s = std::labs(I) + std::labs(J);
      if (s <= c)
        return std::make_tuple(I, J, c - s);
      return std::make_tuple((I > 0 ? 1 : I < 0 ? -1 : 0) * (c - std::labs(J)),
                             (J > 0 ? 1 : J < 0 ? -1 : 0) * (c - std::labs(I)), c - s);
    };
    auto vpm = get(CGAL::vertex_point, out);
    std::map<std::tuple<long, long, long>, Out_vertex> made;
    std::vector<Out_vertex> grid(n * n);
    for (long j = 0; j < long(n); ++j)
      for (long i = 0; i < long(n); ++i) {
        const auto key = octa(i, j);
        auto it = made.find(key);
        if (it == made.end()) {
          const Out_vertex v = add_vertex(out);
          put(vpm, v, point(double(i - c) / double(c), double(j - c) / double(c)));
          it = made.emplace(key, v).first;
        }
        grid[std::size_t(j) * n + std::size_t(i)] = it->second;
      }
    // the unfolding preserves the orientation: on the upper half (u, v) = (x, y) seen from
    // +z; on a lower face the map (u, v) -> (x, y) is a reflection and the face is seen from
    // -z, so counterclockwise in the square is outward everywhere
    for (long j = 0; j < c * 2; ++j)
      for (long i = 0; i < c * 2; ++i) {
        // the cell's quadrant: the signs of its centre
        const int qu = (2 * (i - c) + 1) > 0 ? 1 : -1, qv = (2 * (j - c) + 1) > 0 ? 1 : -1;
        const Out_vertex a = grid[std::size_t(j) * n + std::size_t(i)],
                         b = grid[std::size_t(j) * n + std::size_t(i + 1)],
                         d = grid[std::size_t(j + 1) * n + std::size_t(i)],
                         e = grid[std::size_t(j + 1) * n + std::size_t(i + 1)];
        // the octahedron edge in the quadrant runs along (1, -1) if qu == qv, else (1, 1)
        std::array<std::array<Out_vertex, 3>, 2> t;
        if (qu == qv) // split along the anti-diagonal b-d
          t = {{{{a, b, d}}, {{b, e, d}}}};
        else // split along the diagonal a-e
          t = {{{{a, b, e}}, {{a, e, d}}}};
        for (const auto& tri : t) {
          const std::vector<Out_vertex> vs(tri.begin(), tri.end());
          if (CGAL::Euler::add_face(vs, out) ==
              boost::graph_traits<OutputMesh>::null_face())
            throw Cross_parameterization_error(Error_code::MAPPING_FAILED,
                                               "geometry_image_mesh: the grid triangulation is "
                                               "not a manifold (internal error)");
        }
      }
  }

  /// the one-way L2 stretch efficiency of the parameterization (octahedron to `tm`, the
  /// measure of Praun and Hoppe and of table 3.1 of the reference): \f$A_{tm} / \sum_T
  /// A_D(T) (\Gamma_T^2 + \gamma_T^2) / 2\f$ over the meta-mesh triangles, at most 1, 1 for a
  /// similarity; computed exactly on the meta-mesh (the map is linear on each meta triangle)
  double one_way_stretch_efficiency() const {
    TriangleMesh on_d, on_m;
    map_->export_meta_mesh(on_d, on_m);
    auto pd = get(CGAL::vertex_point, on_d);
    auto pm = get(CGAL::vertex_point, on_m);
    std::vector<vertex_descriptor> vd, vm;
    for (vertex_descriptor v : vertices(on_d))
      vd.push_back(v);
    for (vertex_descriptor v : vertices(on_m))
      vm.push_back(v);
    // same vertex order: map vertex k of on_d to vertex k of on_m
    std::map<vertex_descriptor, std::size_t> index;
    for (std::size_t k = 0; k < vd.size(); ++k)
      index[vd[k]] = k;
    double energy = 0, area_m = 0;
    for (face_descriptor f : faces(on_d)) {
      std::array<Point_3, 3> a, b;
      int k = 0;
      for (vertex_descriptor v : CGAL::vertices_around_face(halfedge(f, on_d), on_d)) {
        a[std::size_t(k)] = get(pd, v);
        b[std::size_t(k)] = get(pm, vm[index[v]]);
        ++k;
      }
      // Dirichlet energy of the affine map a -> b: (1/4) sum_i cot(alpha_i) |b-edge_i|^2
      for (int i = 0; i < 3; ++i) {
        const auto& o = a[std::size_t(i)];
        const auto& p = a[std::size_t((i + 1) % 3)];
        const auto& q = a[std::size_t((i + 2) % 3)];
        const typename GeomTraits::Vector_3 u = p - o, w = q - o;
        const double cr = std::sqrt(CGAL::to_double(CGAL::cross_product(u, w).squared_length()));
        if (!(cr > 0))
          continue; // a meta triangle of zero area on the octahedron (not in a certified map)
        const double cot = CGAL::to_double(u * w) / cr;
        energy += 0.25 * cot *
                  CGAL::to_double(CGAL::squared_distance(b[std::size_t((i + 1) % 3)],
                                                         b[std::size_t((i + 2) % 3)]));
      }
      area_m += std::sqrt(CGAL::to_double(CGAL::squared_area(b[0], b[1], b[2])));
    }
    // the octahedron's area is fixed: 8 equilateral faces of side sqrt(2), 4 sqrt(3); with
    // the energy taken on the octahedron as is, scale by the area ratio to make it unit-less
    return energy > 0 ? area_m / energy : 0;
  }

private:
  static double sign(double x) { return x > 0 ? 1. : x < 0 ? -1. : 0.; }
  static void check_size(std::size_t n) {
    if (n < 3 || n % 2 == 0 || n > 100001)
      throw Cross_parameterization_error(Error_code::INVALID_PARAMETER,
                                         "geometry image: the size must be odd, >= 3 and "
                                         "<= 100001");
  }

  void build_octahedron() {
    TriangleMesh& d = *domain_;
    auto vpm = get(CGAL::vertex_point, d);
    const double P[6][3] = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
    for (int k = 0; k < 6; ++k) {
      corner_[std::size_t(k)] = add_vertex(d);
      put(vpm, corner_[std::size_t(k)], Point_3(P[k][0], P[k][1], P[k][2]));
    }
    for (int sx = 0; sx < 2; ++sx)
      for (int sy = 0; sy < 2; ++sy)
        for (int sz = 0; sz < 2; ++sz) {
          const vertex_descriptor x = corner_[std::size_t(sx)], y = corner_[std::size_t(2 + sy)],
                                  z = corner_[std::size_t(4 + sz)];
          // (x, y, z) is counterclockwise seen from outside iff the octant has an even number
          // of negative signs
          std::vector<vertex_descriptor> vs = (sx + sy + sz) % 2 == 0
                                                  ? std::vector<vertex_descriptor>{x, y, z}
                                                  : std::vector<vertex_descriptor>{x, z, y};
          face_[sx][sy][sz] = CGAL::Euler::add_face(vs, d);
        }
  }

  const TriangleMesh* tm_;
  std::unique_ptr<TriangleMesh> domain_;
  std::array<vertex_descriptor, 6> corner_;
  face_descriptor face_[2][2][2];
  std::unique_ptr<Map> map_;
};

/// \ingroup PkgSurfaceMeshCrossParameterizationRef
/// the default landmarks of `Octahedral_parameterization`: the vertices of `tm` extreme along
/// \f$+x, -x, +y, -y, +z, -z\f$ once its bounding box is mapped to \f$[-1, 1]^3\f$ (six
/// different vertices; for a mesh in a canonical pose)
template <class TriangleMesh>
std::array<typename boost::graph_traits<TriangleMesh>::vertex_descriptor, 6>
octahedral_landmarks(const TriangleMesh& tm) {
  typedef typename boost::graph_traits<TriangleMesh>::vertex_descriptor vertex_descriptor;
  auto vpm = get(CGAL::vertex_point, tm);
  double lo[3] = {1e300, 1e300, 1e300}, hi[3] = {-1e300, -1e300, -1e300};
  for (vertex_descriptor v : vertices(tm)) {
    const auto& p = get(vpm, v);
    for (int a = 0; a < 3; ++a) {
      lo[a] = (std::min)(lo[a], CGAL::to_double(p[a]));
      hi[a] = (std::max)(hi[a], CGAL::to_double(p[a]));
    }
  }
  std::array<vertex_descriptor, 6> r;
  std::set<vertex_descriptor> used;
  for (int k = 0; k < 6; ++k) {
    const int axis = k / 2;
    const double s = k % 2 == 0 ? 1. : -1.;
    double best = -1e300;
    vertex_descriptor bv = boost::graph_traits<TriangleMesh>::null_vertex();
    for (vertex_descriptor v : vertices(tm)) {
      if (used.count(v))
        continue;
      const double x = CGAL::to_double(get(vpm, v)[axis]);
      const double t = hi[axis] > lo[axis] ? s * (2 * (x - lo[axis]) / (hi[axis] - lo[axis]) - 1) : 0;
      if (t > best) {
        best = t;
        bv = v;
      }
    }
    if (bv == boost::graph_traits<TriangleMesh>::null_vertex())
      throw Cross_parameterization_error(Error_code::INVALID_LANDMARKS,
                                         "octahedral_landmarks: the mesh has fewer than six "
                                         "vertices");
    used.insert(bv);
    r[std::size_t(k)] = bv;
  }
  return r;
}

} // namespace Surface_mesh_cross_parameterization
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_CROSS_PARAMETERIZATION_OCTAHEDRAL_PARAMETERIZATION_H
