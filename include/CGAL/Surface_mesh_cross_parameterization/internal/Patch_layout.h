// Copyright (c) 2026 The Advancing_front_meshing project.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s): The Advancing_front_meshing team

#ifndef CGAL_SURFACE_MESH_CROSS_PARAMETERIZATION_INTERNAL_PATCH_LAYOUT_H
#define CGAL_SURFACE_MESH_CROSS_PARAMETERIZATION_INTERNAL_PATCH_LAYOUT_H

#include <CGAL/Surface_mesh_cross_parameterization/internal/Refined_mesh.h>

#include <CGAL/Polygon_mesh_processing/connected_components.h>
#include <CGAL/property_map.h>

#include <algorithm>
#include <array>
#include <set>
#include <utility>
#include <vector>

namespace CGAL {
namespace Surface_mesh_cross_parameterization {
namespace internal {

// -------------------------------------------------------------------------------------------
// The abstract path network: landmarks, paths, and the counterclockwise order of the paths
// around each landmark (read from one mesh). Its regions are walked like the faces of a
// combinatorial map: arriving at a landmark along a path, leave along the path that
// precedes it counterclockwise, so that the region stays on the left.
// -------------------------------------------------------------------------------------------
struct Network {
  std::vector<std::vector<std::size_t>> rotations; // per landmark, path ids counterclockwise
  std::vector<std::array<std::size_t, 2>> ends;    // per path, its two landmarks
};

// A corner of a region: a landmark and the sector between two consecutive paths there,
// named by the path that precedes it counterclockwise (the path along which the region's
// boundary leaves the landmark).
struct Corner {
  std::size_t landmark;
  std::size_t sector;
  bool operator==(const Corner& o) const { return landmark == o.landmark && sector == o.sector; }
  bool operator!=(const Corner& o) const { return !(*this == o); }
  bool operator<(const Corner& o) const {
    return std::make_pair(landmark, sector) < std::make_pair(o.landmark, o.sector);
  }
};

// the corners of the region that has corner `start`, in order; empty if there is none
inline std::vector<Corner> region_walk(const Network& n, Corner start) {
  std::vector<Corner> out;
  const auto& r0 = n.rotations[start.landmark];
  if (std::find(r0.begin(), r0.end(), start.sector) == r0.end())
    return out;
  Corner c = start;
  const std::size_t limit = 2 * n.ends.size() + 2;
  do {
    out.push_back(c);
    const auto& e = n.ends[c.sector];
    const std::size_t w = e[0] == c.landmark ? e[1] : e[0];
    const auto& rw = n.rotations[w];
    const std::size_t idx = std::size_t(std::find(rw.begin(), rw.end(), c.sector) - rw.begin());
    if (idx >= rw.size())
      return std::vector<Corner>();
    c = Corner{w, rw[(idx + rw.size() - 1) % rw.size()]};
    if (out.size() > limit)
      return std::vector<Corner>();
  } while (c != start);
  return out;
}

inline std::vector<std::vector<Corner>> regions(const Network& n) {
  std::vector<std::vector<Corner>> out;
  std::set<Corner> seen;
  for (std::size_t v = 0; v < n.rotations.size(); ++v)
    for (std::size_t p : n.rotations[v]) {
      const Corner c{v, p};
      if (seen.count(c))
        continue;
      std::vector<Corner> w = region_walk(n, c);
      for (const Corner& x : w)
        seen.insert(x);
      if (!w.empty())
        out.push_back(w);
    }
  return out;
}

inline bool all_regions_triangular(const Network& n) {
  for (const auto& r : regions(n))
    if (r.size() != 3)
      return false;
  return true;
}

// -------------------------------------------------------------------------------------------
// Patches of a refined mesh: the connected components of its faces across non-path edges
// (PMP::connected_components with the path edges as constraints).
// -------------------------------------------------------------------------------------------
template <class GT>
struct Path_edge_map {
  typedef typename Refined_mesh<GT>::Edge key_type;
  typedef bool value_type;
  typedef bool reference;
  typedef boost::readable_property_map_tag category;
  const Refined_mesh<GT>* rm;
  friend bool get(const Path_edge_map& m, key_type e) { return m.rm->e_path[e] != npos; }
};

template <class GT>
std::size_t label_patches(const Refined_mesh<GT>& rm, std::vector<std::size_t>& label) {
  label.assign(rm.mesh.number_of_faces(), npos);
  return CGAL::Polygon_mesh_processing::connected_components(
      rm.mesh, CGAL::make_property_map(label),
      CGAL::parameters::edge_is_constrained_map(Path_edge_map<GT>{&rm}));
}

// The boundary of one patch: three paths (darts: path, traversed source to target?) in
// counterclockwise order around the patch, starting at the smallest corner.
struct Patch_boundary {
  bool valid = false;
  std::array<std::size_t, 3> corners{{npos, npos, npos}};
  std::array<std::pair<std::size_t, bool>, 3> darts;
};

template <class GT, class Paths>
std::vector<Patch_boundary> patch_boundaries(const Refined_mesh<GT>& rm, const Paths& paths, int k,
                                             const std::vector<std::size_t>& label,
                                             std::size_t count) {
  const auto& m = rm.mesh;
  std::vector<std::vector<std::pair<std::size_t, bool>>> darts(count);
  std::vector<char> broken(count, 0);
  for (std::size_t p = 0; p < paths.size(); ++p) {
    const auto& hs = paths[p].halfedges[k];
    const std::size_t left = label[std::size_t(m.face(hs.front()))];
    const std::size_t right = label[std::size_t(m.face(m.opposite(hs.front())))];
    for (auto h : hs)
      if (label[std::size_t(m.face(h))] != left ||
          label[std::size_t(m.face(m.opposite(h)))] != right)
        broken[left] = broken[right] = 1;
    if (left == right)
      broken[left] = 1;
    darts[left].emplace_back(p, true);
    darts[right].emplace_back(p, false);
  }
  std::vector<Patch_boundary> out(count);
  for (std::size_t t = 0; t < count; ++t) {
    if (broken[t] || darts[t].size() != 3)
      continue;
    auto start = [&](const std::pair<std::size_t, bool>& d) {
      return d.second ? paths[d.first].source : paths[d.first].target;
    };
    auto end = [&](const std::pair<std::size_t, bool>& d) {
      return d.second ? paths[d.first].target : paths[d.first].source;
    };
    std::vector<std::pair<std::size_t, bool>> ds = darts[t];
    std::sort(ds.begin(), ds.end(), [&](const auto& x, const auto& y) {
      return std::make_pair(start(x), x.first) < std::make_pair(start(y), y.first);
    });
    Patch_boundary b;
    b.darts[0] = ds[0];
    std::vector<char> used(3, 0);
    used[0] = 1;
    bool ok = true;
    for (int j = 1; j < 3 && ok; ++j) {
      ok = false;
      for (int i = 0; i < 3; ++i)
        if (!used[i] && start(ds[i]) == end(b.darts[j - 1])) {
          b.darts[j] = ds[i];
          used[i] = 1;
          ok = true;
          break;
        }
    }
    if (!ok || end(b.darts[2]) != start(b.darts[0]))
      continue;
    for (int j = 0; j < 3; ++j)
      b.corners[j] = start(b.darts[j]);
    if (b.corners[0] == b.corners[1] || b.corners[1] == b.corners[2] ||
        b.corners[0] == b.corners[2])
      continue;
    b.valid = true;
    out[t] = b;
  }
  return out;
}

// V - E + F of the closed patch t (faces with f_patch == t)
template <class GT>
long long patch_euler_characteristic(const Refined_mesh<GT>& rm, std::size_t t) {
  const auto& m = rm.mesh;
  std::vector<char> vseen(m.number_of_vertices(), 0), eseen(m.number_of_edges(), 0);
  long long v = 0, e = 0, f = 0;
  for (auto fc : m.faces()) {
    if (rm.f_patch[fc] != t)
      continue;
    ++f;
    for (auto h : CGAL::halfedges_around_face(m.halfedge(fc), m)) {
      if (!vseen[std::size_t(m.target(h))]) {
        vseen[std::size_t(m.target(h))] = 1;
        ++v;
      }
      if (!eseen[std::size_t(m.edge(h))]) {
        eseen[std::size_t(m.edge(h))] = 1;
        ++e;
      }
    }
  }
  return v - e + f;
}

} // namespace internal
} // namespace Surface_mesh_cross_parameterization
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_CROSS_PARAMETERIZATION_INTERNAL_PATCH_LAYOUT_H
