// Copyright (c) 2026 The Advancing_front_meshing project.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s): The Advancing_front_meshing team
//
// Conservative conversion of doubles to floats for boxes stored in single precision (the search
// grid of the triangulator, the face tree of Triangle_mesh_surface): the float box always
// contains the double one, so an overlap test on floats never misses an overlap.

#ifndef CGAL_ADVANCING_FRONT_MESHING_INTERNAL_FLOAT_BOUNDS_H
#define CGAL_ADVANCING_FRONT_MESHING_INTERNAL_FLOAT_BOUNDS_H

#include <cmath>
#include <limits>

namespace CGAL {
namespace Advancing_front_meshing {
namespace internal {

// the largest float <= x
inline float float_round_down(double x) {
  float f = static_cast<float>(x);
  if (static_cast<double>(f) > x)
    f = std::nextafter(f, -std::numeric_limits<float>::infinity());
  return f;
}
// the smallest float >= x
inline float float_round_up(double x) {
  float f = static_cast<float>(x);
  if (static_cast<double>(f) < x)
    f = std::nextafter(f, std::numeric_limits<float>::infinity());
  return f;
}

} // namespace internal
} // namespace Advancing_front_meshing
} // namespace CGAL

#endif // CGAL_ADVANCING_FRONT_MESHING_INTERNAL_FLOAT_BOUNDS_H
