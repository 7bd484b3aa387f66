// Copyright (c) 2026 The Advancing_front_meshing project.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s): The Advancing_front_meshing team

#ifndef CGAL_SURFACE_MESH_CROSS_PARAMETERIZATION_CROSS_PARAMETERIZATION_ERROR_H
#define CGAL_SURFACE_MESH_CROSS_PARAMETERIZATION_CROSS_PARAMETERIZATION_ERROR_H

#include <stdexcept>
#include <string>

namespace CGAL {
namespace Surface_mesh_cross_parameterization {

/// \ingroup PkgSurfaceMeshCrossParameterizationRef
/// What went wrong, carried by `Cross_parameterization_error`.
enum class Error_code {
  INVALID_MESH,         ///< a mesh is empty, not a triangle mesh, not closed, not manifold,
                        ///< not connected, or has non-finite coordinates
  TOPOLOGY_MISMATCH,    ///< the two meshes have different genus
  UNSUPPORTED_TOPOLOGY, ///< the meshes have the same topology, but a case this version does not handle
  INVALID_LANDMARKS,    ///< a landmark is not a vertex of its mesh, is repeated, or there are too
                        ///< few landmarks and `automatic_landmarks(false)` was given
  INVALID_PARAMETER,    ///< a named parameter is out of its documented range
  PARTITION_FAILED,     ///< no consistent partition could be completed (an internal certificate
                        ///< failed); the inputs are left untouched
  MAPPING_FAILED        ///< the map could not be built from the partition, or its bijectivity
                        ///< certificate failed (an internal error); the inputs are left untouched
};

/// \ingroup PkgSurfaceMeshCrossParameterizationRef
/// \brief The exception thrown by the functions of this package when the caller's data or
/// parameters violate a documented precondition, or when a consistent partition cannot be
/// completed. `what()` is a one-line, human-readable message.
class Cross_parameterization_error : public std::runtime_error {
public:
  Cross_parameterization_error(Error_code code, const std::string& message)
      : std::runtime_error(message), code_(code) {}
  /// the category of the error
  Error_code code() const { return code_; }

private:
  Error_code code_;
};

} // namespace Surface_mesh_cross_parameterization
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_CROSS_PARAMETERIZATION_CROSS_PARAMETERIZATION_ERROR_H
