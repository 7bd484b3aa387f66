// Copyright (c) 2026 The Advancing_front_meshing project.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s): The Advancing_front_meshing team

#ifndef CGAL_ADVANCING_FRONT_MESHING_INTERNAL_TRIANGLE_MESH_CURVATURE_H
#define CGAL_ADVANCING_FRONT_MESHING_INTERNAL_TRIANGLE_MESH_CURVATURE_H

// Curvature phase of `Triangle_mesh_surface`: per-vertex maximum absolute principal curvature
// by fitting a degree-2 jet (`CGAL::Monge_via_jet_fitting`) to a k-ring of the vertex
// (Section 4.2.1 of the reference: "the 3-ring neighborhood works well for all the meshes").

#ifndef CGAL_EIGEN3_ENABLED
#error                                                                                             \
    "Triangle_mesh_surface needs Eigen 3 for jet fitting: define CGAL_EIGEN3_ENABLED (CMake: link CGAL::Eigen3_support)"
#endif

#include <CGAL/Monge_via_jet_fitting.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <vector>

#ifdef CGAL_LINKED_WITH_TBB
#include <tbb/blocked_range.h>
#include <tbb/enumerable_thread_specific.h>
#include <tbb/parallel_for.h>
#endif

namespace CGAL {
namespace Advancing_front_meshing {
namespace internal {

// One-ring adjacency of the vertices, in dense vertex indices (compressed rows).
struct Triangle_mesh_vertex_adjacency {
  std::vector<std::size_t> offsets;     // size = number of vertices + 1
  std::vector<std::uint32_t> neighbors; // neighbors of i: [offsets[i], offsets[i+1])
  std::size_t size() const { return offsets.empty() ? 0 : offsets.size() - 1; }
};

// Estimates kappa_max = max(|k1|, |k2|) at every vertex.
//
// The neighbourhood of a vertex is its k-ring (breadth-first over the one-ring adjacency,
// k = `ring_size`), grown ring by ring while it has fewer than `preferred_points` points.
// A degree-2 jet needs 6 points; a vertex whose whole connected component has fewer gets 0.
template <class GeomTraits>
class Triangle_mesh_curvature_estimator {
public:
  typedef typename GeomTraits::FT FT;
  typedef typename GeomTraits::Point_3 Point_3;

  static constexpr std::size_t minimum_points = 6;    // (d+1)(d+2)/2 for d = 2
  static constexpr std::size_t preferred_points = 15; // below this the fit is noisy

  Triangle_mesh_curvature_estimator(const std::vector<Point_3>& points,
                                    const Triangle_mesh_vertex_adjacency& adjacency,
                                    std::size_t ring_size)
      : points_(points), adjacency_(adjacency), ring_size_(ring_size) {}

  // Fills `kappa` (resized to the number of vertices). Uses TBB when `parallel` is true and
  // CGAL_LINKED_WITH_TBB is defined; the result does not depend on the number of threads.
  void run(std::vector<FT>& kappa, bool parallel = true) const {
    const std::size_t n = adjacency_.size();
    kappa.assign(n, FT(0));
#ifdef CGAL_LINKED_WITH_TBB
    if (parallel && n > 1024) {
      tbb::enumerable_thread_specific<Workspace> workspaces;
      tbb::parallel_for(tbb::blocked_range<std::size_t>(0, n, 512),
                        [&](const tbb::blocked_range<std::size_t>& range) {
                          Workspace& ws = workspaces.local();
                          for (std::size_t i = range.begin(); i != range.end(); ++i)
                            kappa[i] = estimate(i, ws);
                        });
      return;
    }
#else
    (void)parallel;
#endif
    Workspace ws;
    for (std::size_t i = 0; i < n; ++i)
      kappa[i] = estimate(i, ws);
  }

  // kappa_max at vertex `i` (reentrant given a per-thread workspace).
  struct Workspace {
    std::vector<std::uint32_t> stamp; // stamp[j] == generation <=> j is in the current ring
    std::uint32_t generation = 0;
    std::vector<std::uint32_t> ring;
    std::vector<Point_3> pts;
    CGAL::Monge_via_jet_fitting<GeomTraits> fitter;
  };

  FT estimate(std::size_t i, Workspace& ws) const {
    const std::size_t n = adjacency_.size();
    if (ws.stamp.size() != n) {
      ws.stamp.assign(n, 0);
      ws.generation = 0;
    }
    if (++ws.generation == 0) { // wrapped around: reset the stamps
      std::fill(ws.stamp.begin(), ws.stamp.end(), 0);
      ws.generation = 1;
    }
    const std::uint32_t gen = ws.generation;
    ws.ring.clear();
    ws.ring.push_back(static_cast<std::uint32_t>(i));
    ws.stamp[i] = gen;
    std::size_t level_begin = 0, level_end = 1, level = 0;
    while (level < ring_size_ || ws.ring.size() < preferred_points) {
      if (level_begin == level_end)
        break; // the component is exhausted
      for (std::size_t k = level_begin; k < level_end; ++k) {
        const std::uint32_t a = ws.ring[k];
        for (std::size_t j = adjacency_.offsets[a]; j < adjacency_.offsets[a + 1]; ++j) {
          const std::uint32_t b = adjacency_.neighbors[j];
          if (ws.stamp[b] != gen) {
            ws.stamp[b] = gen;
            ws.ring.push_back(b);
          }
        }
      }
      level_begin = level_end;
      level_end = ws.ring.size();
      ++level;
    }
    if (ws.ring.size() < minimum_points)
      return FT(0);

    ws.pts.clear();
    for (std::uint32_t j : ws.ring) // the first point is the vertex itself (fitting origin)
      ws.pts.push_back(points_[j]);
    typename CGAL::Monge_via_jet_fitting<GeomTraits>::Monge_form form =
        ws.fitter(ws.pts.begin(), ws.pts.end(), 2, 2);
    const double k1 = CGAL::to_double(form.principal_curvatures(0));
    const double k2 = CGAL::to_double(form.principal_curvatures(1));
    const double k = (std::max)(std::abs(k1), std::abs(k2));
    return std::isfinite(k) ? FT(k) : FT(0);
  }

private:
  const std::vector<Point_3>& points_;
  const Triangle_mesh_vertex_adjacency& adjacency_;
  std::size_t ring_size_;
};

} // namespace internal
} // namespace Advancing_front_meshing
} // namespace CGAL

#endif // CGAL_ADVANCING_FRONT_MESHING_INTERNAL_TRIANGLE_MESH_CURVATURE_H
