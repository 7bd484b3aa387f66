// Copyright (c) 2026 The Advancing_front_meshing project.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s): The Advancing_front_meshing team

#ifndef CGAL_ADVANCING_FRONT_MESHING_MESHING_ERROR_H
#define CGAL_ADVANCING_FRONT_MESHING_MESHING_ERROR_H

#include <stdexcept>
#include <string>

namespace CGAL {
namespace Advancing_front_meshing {

/// \ingroup PkgAdvancingFrontMeshingRef
/// What went wrong, carried by `Meshing_error`.
enum class Error_code {
  INVALID_PARAMETER, ///< a named parameter is out of its documented range
  INVALID_INPUT, ///< the input surface cannot be meshed (empty, non-triangle, non-manifold, NaN,
                 ///< ...)
  MESHING_FAILED ///< the triangulator could not close all fronts
};

/// \ingroup PkgAdvancingFrontMeshingRef
/// \brief The exception thrown by the functions of this package when the caller's data or
/// parameters violate a documented precondition, or when meshing cannot be completed.
/// `what()` is a one-line, human-readable message.
class Meshing_error : public std::runtime_error {
public:
  Meshing_error(Error_code code, const std::string& message)
      : std::runtime_error(message), code_(code) {}
  /// the category of the error
  Error_code code() const { return code_; }

private:
  Error_code code_;
};

} // namespace Advancing_front_meshing
} // namespace CGAL

#endif // CGAL_ADVANCING_FRONT_MESHING_MESHING_ERROR_H
