// Copyright (c) 2026 The Advancing_front_meshing project.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s): The Advancing_front_meshing team

#ifndef CGAL_SURFACE_MESH_CROSS_PARAMETERIZATION_PARAMETERS_H
#define CGAL_SURFACE_MESH_CROSS_PARAMETERIZATION_PARAMETERS_H

#include <CGAL/Named_function_parameters.h>

#include <utility>

// The package's named parameters. CGAL 5.5.1's own list cannot be extended without editing its
// headers, so the tags live in this package's namespace; the parameter packs are ordinary
// `CGAL::Named_function_parameters`, so they chain with CGAL's own parameters
// (`number_of_nearest_candidates(8).geom_traits(k)`) and can be joined with `combine()`.
//
// X-macro list: (tag type, tag value, builder name)
#define CGAL_SMCP_NAMED_PARAMETERS(X)                                                              \
  X(vertex_point_map_1_t, vertex_point_map_1_v, vertex_point_map_1)                                \
  X(vertex_point_map_2_t, vertex_point_map_2_v, vertex_point_map_2)                                \
  X(number_of_nearest_candidates_t, number_of_nearest_candidates_v, number_of_nearest_candidates)  \
  X(minimum_number_of_landmarks_t, minimum_number_of_landmarks_v, minimum_number_of_landmarks)     \
  X(automatic_landmarks_t, automatic_landmarks_v, automatic_landmarks)                             \
  X(steiner_penalty_t, steiner_penalty_v, steiner_penalty)                                         \
  X(avoid_swirls_t, avoid_swirls_v, avoid_swirls)                                                  \
  X(visitor_t, visitor_v, visitor)                                                                 \
  X(keep_landmarks_t, keep_landmarks_v, keep_landmarks)                                           \
  X(keep_path_constraints_t, keep_path_constraints_v, keep_path_constraints)                      \
  X(path_constraints_t, path_constraints_v, path_constraints)

namespace CGAL {
namespace Surface_mesh_cross_parameterization {
namespace internal_np {
#define CGAL_SMCP_DECLARE_TAG(T, V, N) enum T { V };
CGAL_SMCP_NAMED_PARAMETERS(CGAL_SMCP_DECLARE_TAG)
#undef CGAL_SMCP_DECLARE_TAG
} // namespace internal_np

/// \ingroup PkgSurfaceMeshCrossParameterizationRef
/// Builders of the package's named parameters. Each `name(v)` starts a pack, `name(v, np)`
/// prepends to an existing pack `np` (of this package or of CGAL).
namespace parameters {

#define CGAL_SMCP_DECLARE_BUILDER(T, V, N)                                                         \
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
CGAL_SMCP_NAMED_PARAMETERS(CGAL_SMCP_DECLARE_BUILDER)
#undef CGAL_SMCP_DECLARE_BUILDER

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
} // namespace Surface_mesh_cross_parameterization
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_CROSS_PARAMETERIZATION_PARAMETERS_H
