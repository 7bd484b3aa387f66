// Copyright (c) 2026 The Advancing_front_meshing project.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s): The Advancing_front_meshing team

#ifndef CGAL_ADVANCING_FRONT_MESHING_INTERNAL_POLYGON_TRIANGULATION_H
#define CGAL_ADVANCING_FRONT_MESHING_INTERNAL_POLYGON_TRIANGULATION_H

#include <algorithm>
#include <utility>
#include <vector>

namespace CGAL {
namespace Advancing_front_meshing {
namespace internal {

// Max-min optimal triangulation of a polygon with corners 0..N-1 by dynamic programming (the
// triangulator's small-front fills and the flip band's fold repair). best[i * N + j] is the
// best smallest value(i, k, j) over the triangulations of the sub-polygon i..j, a triangle
// (i, k, j) (i < k < j) being admitted when admissible(i, k, j); admissible() is only asked
// for a triangle that would improve best[i * N + j] (it is usually the expensive test), after
// value(). Returns the best value for the whole polygon (negative if there is none, or if
// N < 3) and fills `arg` for emit_polygon_triangulation(); `best` and `arg` are workspaces
// (resized here, kept by the caller to avoid allocations).
template <class Value, class Admissible>
double max_min_polygon_triangulation(int N, const Value& value, const Admissible& admissible,
                                     std::vector<double>& best, std::vector<int>& arg) {
  best.assign(static_cast<std::size_t>(N) * N, -1.0);
  arg.assign(static_cast<std::size_t>(N) * N, -1);
  for (int i = 0; i + 1 < N; ++i)
    best[i * N + i + 1] = 2.0; // an edge: neutral (above every value)
  for (int gap = 2; gap < N; ++gap)
    for (int i = 0; i + gap < N; ++i) {
      const int j = i + gap;
      for (int k = i + 1; k < j; ++k) {
        const double bl = best[i * N + k], br = best[k * N + j];
        if (bl < 0 || br < 0)
          continue;
        const double val = (std::min)(value(i, k, j), (std::min)(bl, br));
        if (val <= best[i * N + j] || !admissible(i, k, j))
          continue;
        best[i * N + j] = val;
        arg[i * N + j] = k;
      }
    }
  return N >= 3 ? best[N - 1] : -1.0;
}

// Calls emit(i, k, j) for the triangles of the triangulation found by
// max_min_polygon_triangulation() (which must have returned a non-negative value), the
// triangle on the edge (0, N-1) first.
template <class Emit>
void emit_polygon_triangulation(int N, const std::vector<int>& arg, const Emit& emit) {
  std::vector<std::pair<int, int>> stack{{0, N - 1}};
  while (!stack.empty()) {
    const std::pair<int, int> ij = stack.back();
    stack.pop_back();
    if (ij.second - ij.first < 2)
      continue;
    const int k = arg[ij.first * N + ij.second];
    emit(ij.first, k, ij.second);
    stack.push_back({ij.first, k});
    stack.push_back({k, ij.second});
  }
}

} // namespace internal
} // namespace Advancing_front_meshing
} // namespace CGAL

#endif
