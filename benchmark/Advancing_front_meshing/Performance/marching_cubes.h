// Copyright (c) 2026 The Advancing_front_meshing project.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s): The Advancing_front_meshing team
//
// Marching Cubes (Lorensen & Cline) at the resolution of a grid of samples, for the benchmarks:
// the reference a user of CT/MRI data or of an implicit function compares with. Written without
// the usual 256-case table: in each cube the polygon edges are found face by face (a face with
// two crossings gets one segment; a face with four is resolved by the asymptotic decider of
// Nielson and Hamann, so the two cubes sharing a face agree), the segments are chained into
// closed polygons (every crossed edge of the cube belongs to two faces) and each polygon with k
// vertices is fanned into k - 2 triangles, as the table entries are. The output is a closed
// (where the level set does not leave the grid), consistently oriented 2-manifold.

#ifndef CGAL_ADVANCING_FRONT_MESHING_BENCHMARK_MARCHING_CUBES_H
#define CGAL_ADVANCING_FRONT_MESHING_BENCHMARK_MARCHING_CUBES_H

#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <unordered_map>
#include <vector>

namespace afm_benchmark {

struct Marching_cubes_soup {
  std::vector<std::array<double, 3>> points;
  std::vector<std::array<std::size_t, 3>> triangles;
};

// value(i, j, k): the sample minus the isovalue; point(i, j, k): its position. The surface is
// oriented with its normals towards the side where `value` is negative if `positive_inside`,
// positive otherwise (so a closed surface is outward oriented).
template <class Value, class Position>
Marching_cubes_soup marching_cubes(const std::array<std::size_t, 3>& n, const Value& value,
                                   const Position& point, bool positive_inside) {
  Marching_cubes_soup soup;
  std::unordered_map<std::uint64_t, std::size_t> vertex_of_edge;
  // corner c of a cube: offsets (c & 1, (c >> 1) & 1, (c >> 2) & 1)
  static const int edge_corners[12][2] = {{0, 1}, {2, 3}, {4, 5}, {6, 7}, {0, 2}, {1, 3},
                                          {4, 6}, {5, 7}, {0, 4}, {1, 5}, {2, 6}, {3, 7}};
  // faces as 4 corners in cyclic order, and their 4 edges (edge k joins corners k and k+1)
  static const int face_corners[6][4] = {{0, 2, 6, 4}, {1, 5, 7, 3}, {0, 4, 5, 1},
                                         {2, 3, 7, 6}, {0, 1, 3, 2}, {4, 6, 7, 5}};
  auto edge_index = [](int a, int b) {
    for (int e = 0; e < 12; ++e)
      if ((edge_corners[e][0] == a && edge_corners[e][1] == b) ||
          (edge_corners[e][0] == b && edge_corners[e][1] == a))
        return e;
    return -1;
  };
  int face_edges[6][4];
  for (int f = 0; f < 6; ++f)
    for (int k = 0; k < 4; ++k)
      face_edges[f][k] = edge_index(face_corners[f][k], face_corners[f][(k + 1) % 4]);

  const std::uint64_t nx = n[0], ny = n[1];
  for (std::size_t k = 0; k + 1 < n[2]; ++k)
    for (std::size_t j = 0; j + 1 < n[1]; ++j)
      for (std::size_t i = 0; i + 1 < n[0]; ++i) {
        double d[8];
        int positives = 0;
        for (int c = 0; c < 8; ++c) {
          d[c] = value(i + (c & 1), j + ((c >> 1) & 1), k + ((c >> 2) & 1));
          positives += d[c] > 0 ? 1 : 0;
        }
        if (positives == 0 || positives == 8)
          continue;
        // crossing vertices, shared between cubes through the grid edge they lie on
        long vid[12];
        for (int e = 0; e < 12; ++e) {
          const int a = edge_corners[e][0], b = edge_corners[e][1];
          vid[e] = -1;
          if ((d[a] > 0) == (d[b] > 0))
            continue;
          const std::uint64_t ia = i + (a & 1), ja = j + ((a >> 1) & 1), ka = k + ((a >> 2) & 1);
          const int axis = (a ^ b) == 1 ? 0 : ((a ^ b) == 2 ? 1 : 2);
          const std::uint64_t key = 3 * (ia + nx * (ja + ny * ka)) + std::uint64_t(axis);
          auto it = vertex_of_edge.find(key);
          if (it == vertex_of_edge.end()) {
            const std::array<double, 3> pa =
                point(i + (a & 1), j + ((a >> 1) & 1), k + ((a >> 2) & 1));
            const std::array<double, 3> pb =
                point(i + (b & 1), j + ((b >> 1) & 1), k + ((b >> 2) & 1));
            const double t = d[a] / (d[a] - d[b]);
            soup.points.push_back({{pa[0] + t * (pb[0] - pa[0]), pa[1] + t * (pb[1] - pa[1]),
                                    pa[2] + t * (pb[2] - pa[2])}});
            it = vertex_of_edge.emplace(key, soup.points.size() - 1).first;
          }
          vid[e] = static_cast<long>(it->second);
        }
        // segments, face by face
        std::array<std::array<int, 2>, 12> nbr;
        for (auto& x : nbr)
          x = {{-1, -1}};
        auto connect = [&](int e1, int e2) {
          nbr[e1][nbr[e1][0] < 0 ? 0 : 1] = e2;
          nbr[e2][nbr[e2][0] < 0 ? 0 : 1] = e1;
        };
        for (int f = 0; f < 6; ++f) {
          int crossed[4], m = 0;
          for (int q = 0; q < 4; ++q)
            if (vid[face_edges[f][q]] >= 0)
              crossed[m++] = q;
          if (m == 2) {
            connect(face_edges[f][crossed[0]], face_edges[f][crossed[1]]);
          } else if (m == 4) {
            const double a = d[face_corners[f][0]], b = d[face_corners[f][1]],
                         c = d[face_corners[f][2]], e = d[face_corners[f][3]];
            // value of the bilinear interpolant at its saddle point
            const double saddle = (a * c - b * e) / (a + c - b - e);
            // the corners whose sign differs from the saddle's are cut off one by one:
            // corner q is cut by the segment joining its two face edges q-1 and q
            const bool positive_saddle = saddle > 0;
            for (int q = 0; q < 4; ++q)
              if ((d[face_corners[f][q]] > 0) != positive_saddle)
                connect(face_edges[f][(q + 3) % 4], face_edges[f][q]);
          }
        }
        // chain into polygons
        bool used[12] = {false};
        for (int e0 = 0; e0 < 12; ++e0) {
          if (vid[e0] < 0 || used[e0] || nbr[e0][0] < 0 || nbr[e0][1] < 0)
            continue;
          std::vector<int> poly;
          int prev = -1, cur = e0;
          while (!used[cur]) {
            used[cur] = true;
            poly.push_back(cur);
            const int next = nbr[cur][0] != prev ? nbr[cur][0] : nbr[cur][1];
            prev = cur;
            cur = next;
            if (cur < 0)
              break;
          }
          if (poly.size() < 3)
            continue;
          // orientation: the Newell normal must point from the positive to the negative corners
          // (towards the outside if positive_inside)
          double nn[3] = {0, 0, 0}, dir[3] = {0, 0, 0};
          for (std::size_t q = 0; q < poly.size(); ++q) {
            const auto& p = soup.points[static_cast<std::size_t>(vid[poly[q]])];
            const auto& r = soup.points[static_cast<std::size_t>(vid[poly[(q + 1) % poly.size()]])];
            nn[0] += (p[1] - r[1]) * (p[2] + r[2]);
            nn[1] += (p[2] - r[2]) * (p[0] + r[0]);
            nn[2] += (p[0] - r[0]) * (p[1] + r[1]);
            const int a = edge_corners[poly[q]][0], b = edge_corners[poly[q]][1];
            const int pos = d[a] > 0 ? a : b, neg = d[a] > 0 ? b : a;
            for (int x = 0; x < 3; ++x)
              dir[x] += double((neg >> x) & 1) - double((pos >> x) & 1);
          }
          const double s = nn[0] * dir[0] + nn[1] * dir[1] + nn[2] * dir[2];
          const bool reverse = positive_inside ? s < 0 : s > 0;
          if (reverse)
            std::reverse(poly.begin(), poly.end());
          for (std::size_t q = 1; q + 1 < poly.size(); ++q)
            soup.triangles.push_back({{static_cast<std::size_t>(vid[poly[0]]),
                                       static_cast<std::size_t>(vid[poly[q]]),
                                       static_cast<std::size_t>(vid[poly[q + 1]])}});
        }
      }
  return soup;
}

} // namespace afm_benchmark

#endif
