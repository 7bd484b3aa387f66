// Copyright (c) 2026 The Advancing_front_meshing project.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s): The Advancing_front_meshing team

#ifndef CGAL_ADVANCING_FRONT_MESHING_PARAMETERS_H
#define CGAL_ADVANCING_FRONT_MESHING_PARAMETERS_H

#include <CGAL/Named_function_parameters.h>

#include <utility>

// The package's named parameters. CGAL 5.5.1's own list cannot be extended without editing its
// headers, so the tags live in this package's namespace; the parameter packs are ordinary
// `CGAL::Named_function_parameters`, so they chain with CGAL's own parameters
// (`rho(0.5).geom_traits(k)`) and can be joined with `combine()`.
//
// X-macro list: (tag type, tag value, builder name)
#define CGAL_AFM_NAMED_PARAMETERS(X)                                                               \
  X(rho_t, rho_v, rho)                                                                             \
  X(eta_t, eta_v, eta)                                                                             \
  X(minimum_edge_length_t, minimum_edge_length_v, minimum_edge_length)                             \
  X(maximum_edge_length_t, maximum_edge_length_v, maximum_edge_length)                             \
  X(max_error_t, max_error_v, max_error)                                                           \
  X(certify_error_bound_t, certify_error_bound_v, certify_error_bound)                             \
  X(error_target_passes_t, error_target_passes_v, error_target_passes)                             \
  X(curvature_ring_size_t, curvature_ring_size_v, curvature_ring_size)                             \
  X(edge_flips_t, edge_flips_v, edge_flips)                                                        \
  X(vertex_relocation_t, vertex_relocation_v, vertex_relocation)                                   \
  X(trim_guidance_field_t, trim_guidance_field_v, trim_guidance_field)                             \
  X(boundary_fit_size_t, boundary_fit_size_v, boundary_fit_size)                                   \
  X(working_area_t, working_area_v, working_area)                                                  \
  X(positive_inside_t, positive_inside_v, positive_inside)                                         \
  X(subdivision_depth_t, subdivision_depth_v, subdivision_depth)                                   \
  X(visitor_t, visitor_v, visitor)

namespace CGAL {
namespace Advancing_front_meshing {
namespace internal_np {
#define CGAL_AFM_DECLARE_TAG(T, V, N) enum T { V };
CGAL_AFM_NAMED_PARAMETERS(CGAL_AFM_DECLARE_TAG)
#undef CGAL_AFM_DECLARE_TAG
} // namespace internal_np

/// \ingroup PkgAdvancingFrontMeshingRef
/// Builders of the package's named parameters. Each `name(v)` starts a pack, `name(v, np)`
/// prepends to an existing pack `np` (of this package or of CGAL).
namespace parameters {

#define CGAL_AFM_DECLARE_BUILDER(T, V, N)                                                          \
  template <typename K>                                                                            \
  CGAL::Named_function_parameters<K, internal_np::T> N(const K& k) {                               \
    return CGAL::Named_function_parameters<K, internal_np::T>(k);                                  \
  }                                                                                                \
  template <typename K, typename T2, typename Tag2, typename Base2>                                \
  CGAL::Named_function_parameters<K, internal_np::T,                                               \
                                  CGAL::Named_function_parameters<T2, Tag2, Base2>>                \
  N(const K& k, const CGAL::Named_function_parameters<T2, Tag2, Base2>& np) {                      \
    return CGAL::Named_function_parameters<K, internal_np::T,                                      \
                                           CGAL::Named_function_parameters<T2, Tag2, Base2>>(k,    \
                                                                                             np);  \
  }
CGAL_AFM_NAMED_PARAMETERS(CGAL_AFM_DECLARE_BUILDER)
#undef CGAL_AFM_DECLARE_BUILDER

namespace internal {
template <typename NP>
struct Is_default : std::false_type {};
template <>
struct Is_default<CGAL::parameters::Default_named_parameters> : std::true_type {};

// Re-chains the pack `b` on top of the pack `a`.
template <typename A, typename T, typename Tag, typename Base>
auto chain(const A& a, const CGAL::Named_function_parameters<T, Tag, Base>& b) {
  if constexpr (std::is_same<Tag, CGAL::internal_np::all_default_t>::value) {
    return a;
  } else if constexpr (std::is_same<Base, CGAL::internal_np::No_property>::value) {
    if constexpr (Is_default<A>::value)
      return CGAL::Named_function_parameters<T, Tag>(b.v);
    else
      return CGAL::Named_function_parameters<T, Tag, A>(b.v, a);
  } else {
    const Base& base = static_cast<const Base&>(b);
    auto rest = chain(a, base);
    if constexpr (Is_default<decltype(rest)>::value)
      return CGAL::Named_function_parameters<T, Tag>(b.v);
    else
      return CGAL::Named_function_parameters<T, Tag, decltype(rest)>(b.v, rest);
  }
}
} // namespace internal

/// joins any number of named-parameter packs (of this package or of CGAL) into one.
inline CGAL::parameters::Default_named_parameters combine() {
  return CGAL::parameters::default_values();
}
template <typename NP>
NP combine(const NP& np) {
  return np;
}
template <typename NP1, typename NP2, typename... Rest>
auto combine(const NP1& a, const NP2& b, const Rest&... rest) {
  return combine(internal::chain(a, b), rest...);
}

} // namespace parameters
} // namespace Advancing_front_meshing
} // namespace CGAL

#endif // CGAL_ADVANCING_FRONT_MESHING_PARAMETERS_H
