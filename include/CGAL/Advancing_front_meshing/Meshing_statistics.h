// Copyright (c) 2026 The Advancing_front_meshing project.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s): The Advancing_front_meshing team

#ifndef CGAL_ADVANCING_FRONT_MESHING_MESHING_STATISTICS_H
#define CGAL_ADVANCING_FRONT_MESHING_MESHING_STATISTICS_H

#include <cstddef>

namespace CGAL {
namespace Advancing_front_meshing {

/// \ingroup PkgAdvancingFrontMeshingRef
/// The phases of a meshing run, reported to the visitor.
enum class Phase { CURVATURE, GUIDANCE_FIELD, TRIMMING, TRIANGULATION, FLIPS };

/// \ingroup PkgAdvancingFrontMeshingRef
/// \brief What a meshing run did, returned by `mesh_surface()` and `remesh()`.
struct Meshing_statistics {
  std::size_t vertices = 0;               ///< output vertices
  std::size_t faces = 0;                  ///< output triangles
  std::size_t free_triangles = 0;         ///< triangles with a new vertex (Section 4.3.5)
  std::size_t connection_triangles = 0;   ///< triangles joining existing front vertices
  std::size_t polygon_fill_triangles = 0; ///< triangles of optimally filled small fronts
  std::size_t seed_triangles = 0;         ///< one per closed component
  std::size_t seeds_skipped = 0;          ///< seeds already on the output when their turn came
  std::size_t rescued_fronts = 0;         ///< small fronts closed by the last-resort polygon fill
  std::size_t forced_fronts = 0;          ///< stuck fronts closed combinatorially (fan or ears)
  std::size_t forced_triangles = 0;       ///< triangles of the forced closings
  std::size_t fronts_created = 0;         ///< initial fronts + fronts created by splits
  std::size_t max_front_size = 0;         ///< largest total number of front vertices alive at once
  std::size_t samples = 0;                ///< guidance-field samples before trimming
  std::size_t samples_trimmed = 0;        ///< guidance-field samples left after trimming
  std::size_t flips = 0;                  ///< edge flips performed by the flip band
  std::size_t relocations = 0;            ///< vertices moved by the flip band
  double max_free_edge_ratio = 1;         ///< max longest/shortest edge over free triangles
  double max_edge_length = 0;             ///< e_max of eq. 4.14
  double error_bound = 0;                 ///< a-priori Hausdorff bound e_max * xi(rho) (eq. 4.14)
  /// certified two-sided Hausdorff bound between the input and the output (`remesh()` with
  /// `certify_error_bound(true)`): `error_bound` where the input is proved to be within it,
  /// else a proved bound at most 1% above the largest distance found; -1 if not computed
  double certified_error_bound = -1;
  double time_curvature = 0;              ///< seconds spent estimating curvature (surface set-up)
  double time_guidance_field = 0;         ///< seconds spent building the guidance field
  double time_trimming = 0;               ///< seconds spent trimming the guidance field
  double time_triangulation = 0;          ///< seconds spent advancing fronts
  double time_flips = 0;                  ///< seconds spent in the edge-flip band
  double time_total = 0;                  ///< wall-clock seconds of the whole run
};

/// \ingroup PkgAdvancingFrontMeshingRef
/// \brief The default visitor: does nothing. A visitor passed with the named parameter
/// `visitor` may define any of these member functions with the same signatures.
struct Default_visitor {
  /// a phase starts
  void start_phase(Phase) {}
  /// a phase ends after `seconds`
  void end_phase(Phase, double /*seconds*/) {}
  /// called regularly during triangulation with the number of triangles built so far and the
  /// fraction of the surface area covered (in [0,1], or negative if the area is unknown)
  void progress(std::size_t /*triangles*/, double /*fraction*/) {}
};

} // namespace Advancing_front_meshing
} // namespace CGAL

#endif
