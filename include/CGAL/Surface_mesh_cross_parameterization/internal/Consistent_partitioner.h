// Copyright (c) 2026 The Advancing_front_meshing project.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s): The Advancing_front_meshing team

#ifndef CGAL_SURFACE_MESH_CROSS_PARAMETERIZATION_INTERNAL_CONSISTENT_PARTITIONER_H
#define CGAL_SURFACE_MESH_CROSS_PARAMETERIZATION_INTERNAL_CONSISTENT_PARTITIONER_H

#include <CGAL/Surface_mesh_cross_parameterization/Consistent_partition.h>
#include <CGAL/Surface_mesh_cross_parameterization/internal/Input_mesh.h>
#include <CGAL/Surface_mesh_cross_parameterization/internal/Landmark_geodesics.h>
#include <CGAL/Surface_mesh_cross_parameterization/internal/Nonseparating_cycles.h>
#include <CGAL/Surface_mesh_cross_parameterization/internal/Patch_layout.h>
#include <CGAL/Surface_mesh_cross_parameterization/internal/Path_tracer.h>
#include <CGAL/Surface_mesh_cross_parameterization/internal/Refined_mesh.h>

#include <CGAL/use.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <functional>
#include <limits>
#include <memory>
#include <numeric>
#include <queue>
#include <set>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

namespace CGAL {
namespace Surface_mesh_cross_parameterization {
namespace internal {

inline double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

// Visitor adapter: calls the member functions the user's visitor has, ignores the others;
// accepts std::reference_wrapper.
template <class V>
V& unwrap(V& v) {
  return v;
}
template <class V>
V& unwrap(std::reference_wrapper<V>& v) {
  return v.get();
}
template <class V>
auto call_start(V& v, Phase p, int) -> decltype(v.start_phase(p), void()) {
  v.start_phase(p);
}
template <class V>
void call_start(V&, Phase, long) {}
template <class V>
auto call_end(V& v, Phase p, double s, int) -> decltype(v.end_phase(p, s), void()) {
  v.end_phase(p, s);
}
template <class V>
void call_end(V&, Phase, double, long) {}
template <class V>
auto call_inserted(V& v, std::size_t n, std::size_t m, int)
    -> decltype(v.path_inserted(n, m), void()) {
  v.path_inserted(n, m);
}
template <class V>
void call_inserted(V&, std::size_t, std::size_t, long) {}

template <class V>
struct Visitor_ref {
  V& v;
  void start_phase(Phase p) { call_start(v, p, 0); }
  void end_phase(Phase p, double s) { call_end(v, p, s, 0); }
  void path_inserted(std::size_t n, std::size_t m) { call_inserted(v, n, m, 0); }
};

struct Partition_parameters {
  std::size_t nearest_candidates = 10;
  std::size_t minimum_landmarks = 4;
  bool automatic_landmarks = true;
  double steiner_penalty = 1.;
  bool avoid_swirls = true;
  // swirl heuristics (Section 3.3.3): neighbours for the extremity measure, the quantile of
  // extremities, and the nearest landmarks of each end examined by the side test
  std::size_t extremity_neighbours = 8;
  double extremity_fraction = 0.25;
  std::size_t side_neighbours = 4;

  void check() const {
    auto fail = [](const std::string& m) {
      throw Cross_parameterization_error(Error_code::INVALID_PARAMETER, m);
    };
    if (nearest_candidates < 1)
      fail("number_of_nearest_candidates must be at least 1");
    if (minimum_landmarks < 3)
      fail("minimum_number_of_landmarks must be at least 3");
    if (!(steiner_penalty >= 0.) || !std::isfinite(steiner_penalty))
      fail("steiner_penalty must be a finite number >= 0");
  }
};

// The consistent partitioning of Section 3.3 for meshes of any genus g (closed, or with
// boundaries: set_up_boundaries() and remove_boundary_centers(), Section 3.3.4), one method per
// phase: set_up (checks and copies), farthest_point_landmarks and add_distance_row (landmark
// distances), spanning_tree, nonseparating_cycles (g > 0, Section 3.3.2), completion,
// add_patch_center_landmark and add_region_landmark (automatic landmarks) and extract_patches
// (with the certificate).
//
// Genus g > 0 (Section 3.3.2). After the spanning tree, the surface cut open along the network
// is one region of genus g (plus the hole triangles of the boundaries). Paths closing a cycle
// are then accepted only if they are non-separating on both meshes (the flood test of
// Nonseparating_cycles), until 2g of them cut the region into a disk; only then are separating
// cycles allowed, and from there on every region is a disk, so the genus-0 test of the
// completion (same corner sequences on both meshes) is exact again. If no traced candidate is
// non-separating on both meshes, one is built on each mesh independently: a non-separating
// loop of the region, a new pair of automatic landmarks X at its vertex nearest (on each mesh)
// to a chosen landmark A, and the paths A-X and X-B that reach X from the two sides of the loop
// and never cross it elsewhere; A-X-B crosses the loop once, so it is non-separating (on a
// planar region with several boundary walks, A and B are on two of them and no loop is needed).
// The base mesh must not have double edges (Progressive_mesh), so a region whose remaining
// corner pairs are all joined already, or the same landmark, gets an automatic landmark at its
// center (add_region_landmark), as in the text ("additional feature points are automatically
// introduced to support the new path").
template <class TriangleMesh, class GT>
class Consistent_partitioner {
public:
  typedef Consistent_partition<TriangleMesh, GT> Result;
  typedef Refined_mesh<GT> RM;
  typedef Path_tracer<GT> Tracer;
  typedef typename Tracer::Trace Trace;
  typedef typename Tracer::Node_set Node_set;
  typedef typename RM::Vertex Vertex;
  typedef typename RM::Halfedge Halfedge;
  typedef typename RM::Face Face;
  typedef typename RM::Edge Edge;
  typedef typename GT::Point_3 Point_3;
  typedef Input_mesh<TriangleMesh, Point_3> Input;

  Consistent_partitioner(Result& r, const Partition_parameters& p) : res_(r), prm_(p) {}

  typedef typename boost::graph_traits<TriangleMesh>::vertex_descriptor Input_vertex;
  // user path constraints: corresponding vertex sequences of tm1 and tm2
  typedef std::vector<std::pair<std::vector<Input_vertex>, std::vector<Input_vertex>>>
      Constraints;

  template <class VPM1, class VPM2, class LandmarkRange, class Visitor>
  void run(const TriangleMesh& tm1, const TriangleMesh& tm2, VPM1 vpm1, VPM2 vpm2,
           const LandmarkRange& landmarks, const Constraints& constraints, Visitor& visitor) {
    const auto t0 = std::chrono::steady_clock::now();
    visitor.start_phase(Phase::INPUT_CHECK);
    set_up(tm1, tm2, vpm1, vpm2, landmarks, constraints);
    visitor.end_phase(Phase::INPUT_CHECK, seconds_since(t0));

    const auto t1 = std::chrono::steady_clock::now();
    visitor.start_phase(Phase::LANDMARK_DISTANCES);
    if (lm_.size() < 3)
      farthest_point_landmarks();
    for (std::size_t i = 0; i < lm_.size(); ++i)
      add_distance_row(i);
    update_neighbours();
    visitor.end_phase(Phase::LANDMARK_DISTANCES, seconds_since(t1));
    res_.statistics_.time_setup = seconds_since(t0);

    for (bool first = true;; first = false) {
      const auto ts = std::chrono::steady_clock::now();
      visitor.start_phase(Phase::SPANNING_TREE);
      if (first)
        seed_nearest();
      spanning_tree(visitor);
      const double dts = seconds_since(ts);
      res_.statistics_.time_spanning_tree += dts;
      visitor.end_phase(Phase::SPANNING_TREE, dts);

      if (first && genus_ > 0)
        deficit_ = region_deficit();
      if (handles_remaining()) {
        const auto th = std::chrono::steady_clock::now();
        visitor.start_phase(Phase::NONSEPARATING_CYCLES);
        nonseparating_cycles(visitor);
        const double dth = seconds_since(th);
        res_.statistics_.time_nonseparating_cycles += dth;
        visitor.end_phase(Phase::NONSEPARATING_CYCLES, dth);
      }

      const auto tc = std::chrono::steady_clock::now();
      visitor.start_phase(Phase::COMPLETION);
      completion(visitor);
      const double dtc = seconds_since(tc);
      res_.statistics_.time_completion += dtc;
      visitor.end_phase(Phase::COMPLETION, dtc);
      if (lm_.size() >= prm_.minimum_landmarks)
        break;
      add_patch_center_landmark();
    }

    const auto tp = std::chrono::steady_clock::now();
    visitor.start_phase(Phase::PATCHES);
    extract_patches();
    const double dtp = seconds_since(tp);
    res_.statistics_.time_patches = dtp;
    visitor.end_phase(Phase::PATCHES, dtp);

    for (int k = 0; k < 2; ++k) {
      res_.statistics_.steiner_vertices[k] = rm_[k]->steiner_vertices;
      res_.statistics_.searches += tracer_[k]->runs;
      rm_[k]->remove_internal_properties();
    }
    remove_boundary_centers();
    res_.statistics_.boundary_loops = boundary_loops_;
    res_.statistics_.genus = std::size_t(genus_);
    res_.statistics_.nonseparating_cycles = handles_done_;
    res_.statistics_.landmarks = res_.landmarks_.size();
    res_.statistics_.paths = res_.paths_.size();
    res_.statistics_.patches = res_.patches_.size();
    res_.statistics_.time_total = seconds_since(t0);
  }

private:
  struct Candidate {
    std::size_t a = npos, b = npos;
    std::array<Trace, 2> t;
    double cost = 0;
    bool sides_evaluated = false;
    bool penalized = false;
    bool rerouted = false;
    std::size_t offender = npos;
    std::array<int, 2> offender_side{{0, 0}};
    int tier = 1;
    // sectors imposed at a and b on both meshes (npos: free), kept when it is traced again
    std::size_t sa = npos, sb = npos;
  };
  struct Key {
    int penalized;
    int tier;
    double cost;
    std::size_t id;
    bool operator>(const Key& o) const {
      return std::tie(penalized, tier, cost, id) > std::tie(o.penalized, o.tier, o.cost, o.id);
    }
  };

  Result& res_;
  Partition_parameters prm_;
  std::array<std::unique_ptr<RM>, 2> rm_;
  std::array<std::unique_ptr<Tracer>, 2> tracer_;
  std::array<double, 2> scale_{{1., 1.}};
  std::vector<std::array<Vertex, 2>> lm_;
  std::vector<std::vector<double>> dist_; // summed normalized geodesic distances
  std::vector<std::vector<std::size_t>> neighbours_;
  std::vector<char> extremal_;
  std::vector<std::size_t> uf_;
  std::vector<std::size_t> degree_;
  std::set<std::pair<std::size_t, std::size_t>> connected_;
  std::vector<Candidate> pool_;
  std::priority_queue<Key, std::vector<Key>, std::greater<Key>> queue_;
  std::vector<std::size_t> deferred_;
  std::vector<char> is_center_; // per landmark: a boundary center (removed at the end)
  std::size_t boundary_loops_ = 0;
  int genus_ = 0;                 // of both meshes (closed up)
  std::size_t handles_done_ = 0;  // non-separating cycles inserted (deficit_ in the end)
  // non-separating cycles needed after the spanning tree: 2g, less the non-separating cycles
  // of the path constraints (region_deficit())
  std::size_t deficit_ = 0;

  // -----------------------------------------------------------------------------------------
  // set-up
  // -----------------------------------------------------------------------------------------
  template <class VPM1, class VPM2, class LandmarkRange>
  void set_up(const TriangleMesh& tm1, const TriangleMesh& tm2, VPM1 vpm1, VPM2 vpm2,
              const LandmarkRange& landmarks, const Constraints& constraints) {
    Input in1(tm1, vpm1, "tm1"), in2(tm2, vpm2, "tm2");
    if (in1.genus != in2.genus)
      throw Cross_parameterization_error(Error_code::TOPOLOGY_MISMATCH,
                                         "the meshes have different genus (" +
                                             std::to_string(in1.genus) + " and " +
                                             std::to_string(in2.genus) + ")");
    if (in1.boundary_loops != in2.boundary_loops)
      throw Cross_parameterization_error(Error_code::TOPOLOGY_MISMATCH,
                                         "the meshes have different numbers of boundary loops (" +
                                             std::to_string(in1.boundary_loops) + " and " +
                                             std::to_string(in2.boundary_loops) + ")");
    genus_ = in1.genus;
    deficit_ = 2 * std::size_t(genus_);
    // landmarks
    std::vector<std::array<std::size_t, 2>> ids;
    std::set<std::size_t> used1, used2;
    std::size_t index = 0;
    for (const auto& pr : landmarks) {
      const std::string which = "landmark " + std::to_string(index++);
      if (!in1.is_vertex(pr.first, tm1))
        throw Cross_parameterization_error(Error_code::INVALID_LANDMARKS,
                                           which + ": not a vertex of a face of tm1");
      if (!in2.is_vertex(pr.second, tm2))
        throw Cross_parameterization_error(Error_code::INVALID_LANDMARKS,
                                           which + ": not a vertex of a face of tm2");
      const std::size_t i1 = get(in1.id_of_vertex, pr.first), i2 = get(in2.id_of_vertex, pr.second);
      if (!used1.insert(i1).second)
        throw Cross_parameterization_error(Error_code::INVALID_LANDMARKS,
                                           which + ": its tm1 vertex is already a landmark");
      if (!used2.insert(i2).second)
        throw Cross_parameterization_error(Error_code::INVALID_LANDMARKS,
                                           which + ": its tm2 vertex is already a landmark");
      ids.push_back({{i1, i2}});
    }
    // (each boundary loop's center counts: the minimum applies to the closed-up meshes)
    if (ids.size() + std::size_t(in1.boundary_loops) < prm_.minimum_landmarks &&
        !prm_.automatic_landmarks)
      throw Cross_parameterization_error(
          Error_code::INVALID_LANDMARKS,
          std::to_string(ids.size()) + " landmark pairs given, at least " +
              std::to_string(prm_.minimum_landmarks) + " needed (automatic_landmarks is off)");

    // the refined copies
    const Input* in[2] = {&in1, &in2};
    for (int k = 0; k < 2; ++k) {
      rm_[k].reset(new RM(res_.meshes_[k]));
      rm_[k]->build(in[k]->points, in[k]->triangles);
      tracer_[k].reset(new Tracer(*rm_[k]));
      tracer_[k]->steiner_penalty = prm_.steiner_penalty;
      res_.input_vertices_[k] = in[k]->vertex_of_id;
      res_.input_faces_[k] = in[k]->face_of_id;
      double area = 0;
      for (Face f : res_.meshes_[k].faces()) {
        const Halfedge h = res_.meshes_[k].halfedge(f);
        area += std::sqrt(CGAL::to_double(CGAL::squared_area(
            rm_[k]->point(res_.meshes_[k].source(h)), rm_[k]->point(res_.meshes_[k].target(h)),
            rm_[k]->point(res_.meshes_[k].target(res_.meshes_[k].next(h))))));
      }
      scale_[k] = area > 0 ? std::sqrt(area) : 1.;
    }
    for (const auto& id : ids)
      add_landmark(rm_[0]->refined_vertex[id[0]], rm_[1]->refined_vertex[id[1]], false);
    if (!constraints.empty())
      set_up_constraints({{&in1, &in2}}, {{&tm1, &tm2}}, constraints);
    if (in1.boundary_loops > 0)
      set_up_boundaries();
    if (!constraints.empty())
      insert_constraints();
  }

  void add_landmark(Vertex v0, Vertex v1, bool automatic, bool center = false) {
    const std::size_t i = lm_.size();
    lm_.push_back({{v0, v1}});
    rm_[0]->v_landmark[v0] = i;
    rm_[1]->v_landmark[v1] = i;
    uf_.push_back(i);
    degree_.push_back(0);
    is_center_.push_back(center ? 1 : 0);
    typename Result::Landmark l;
    l.vertices = {{v0, v1}};
    for (int k = 0; k < 2; ++k) {
      const std::size_t id = rm_[k]->v_input[lm_[i][k]];
      l.input_vertices[k] = id == npos ? boost::graph_traits<TriangleMesh>::null_vertex()
                                       : res_.input_vertices_[k][id];
    }
    l.is_automatic = automatic || center;
    res_.landmarks_.push_back(l);
    if (automatic && !center)
      ++res_.statistics_.automatic_landmarks;
  }

  // farthest-point sampling on each mesh, up to 3 landmarks: the correspondence of these
  // automatic landmarks is the sampling rule itself
  void farthest_point_landmarks() {
    while (lm_.size() < 3) {
      std::array<Vertex, 2> v;
      for (int k = 0; k < 2; ++k) {
        std::vector<Vertex> sources;
        for (const auto& l : lm_)
          sources.push_back(l[k]);
        if (sources.empty()) // start from the vertex of smallest x (then y, z)
          sources.push_back(lowest_vertex(k));
        // (not on a path constraint either)
        std::vector<std::size_t> taken(rm_[k]->mesh.number_of_vertices(), npos);
        for (Vertex w : rm_[k]->mesh.vertices())
          if (rm_[k]->v_landmark[w] != npos || rm_[k]->v_path[w] != npos)
            taken[std::size_t(w)] = 0;
        v[k] = farthest_vertex(rm_[k]->mesh, sources, taken);
      }
      add_landmark(v[0], v[1], true);
    }
  }

  Vertex lowest_vertex(int k) const {
    const auto& m = rm_[k]->mesh;
    Vertex best = *m.vertices().begin();
    for (Vertex v : m.vertices()) {
      const Point_3 &p = m.point(v), &q = m.point(best);
      if (std::make_tuple(p.x(), p.y(), p.z()) < std::make_tuple(q.x(), q.y(), q.z()))
        best = v;
    }
    return best;
  }

  void add_distance_row(std::size_t i) {
    const std::size_t n = lm_.size();
    dist_.resize(n);
    for (auto& row : dist_)
      row.resize(n, 0.);
    std::vector<double> d(n, 0.);
    for (int k = 0; k < 2; ++k) {
      std::vector<Vertex> targets;
      for (const auto& l : lm_)
        targets.push_back(l[k]);
      std::vector<char> blocked;
      if (boundary_loops_ > 0) {
        blocked.assign(rm_[k]->mesh.number_of_vertices(), 0);
        for (Vertex v : rm_[k]->mesh.vertices())
          blocked[std::size_t(v)] = rm_[k]->is_hole_vertex(v) ? 1 : 0;
      }
      const std::vector<double> dk = geodesic_distances(rm_[k]->mesh, lm_[i][k], targets,
                                                        blocked.empty() ? nullptr : &blocked);
      for (std::size_t j = 0; j < n; ++j)
        d[j] += dk[j] / scale_[k];
    }
    for (std::size_t j = 0; j < n; ++j) {
      dist_[i][j] = d[j];
      dist_[j][i] = d[j];
    }
  }

  void update_neighbours() {
    const std::size_t n = lm_.size();
    neighbours_.assign(n, {});
    std::vector<double> spread(n, 0.);
    for (std::size_t i = 0; i < n; ++i) {
      std::vector<std::size_t>& nb = neighbours_[i];
      if (is_center_[i])
        continue; // boundary centers are joined by construction and are no one's neighbour
      for (std::size_t j = 0; j < n; ++j)
        if (j != i && !is_center_[j])
          nb.push_back(j);
      std::sort(nb.begin(), nb.end(), [&](std::size_t a, std::size_t b) {
        return std::make_pair(dist_[i][a], a) < std::make_pair(dist_[i][b], b);
      });
      const std::size_t m = (std::min)(nb.size(), prm_.extremity_neighbours);
      for (std::size_t j = 0; j < m; ++j)
        spread[i] += dist_[i][nb[j]] / double(m);
    }
    // extremities: the top quarter by mean distance to the nearest landmarks
    extremal_.assign(n, 0);
    std::vector<std::size_t> order(n);
    std::iota(order.begin(), order.end(), std::size_t(0));
    std::sort(order.begin(), order.end(),
              [&](std::size_t a, std::size_t b) { return spread[a] > spread[b]; });
    const std::size_t top = std::size_t(std::ceil(prm_.extremity_fraction * double(n)));
    for (std::size_t j = 0; j < top && j < n; ++j)
      extremal_[order[j]] = 1;
  }

  // -----------------------------------------------------------------------------------------
  // boundaries (Section 3.3.4)
  //
  // Each pair of corresponding boundary loops carries at least 3 corresponding landmarks; the
  // loop pieces between consecutive ones are "boundary paths" (chains of boundary edges, the
  // mesh on their left). Each loop is then closed by a fan of hole faces around a boundary
  // center, a landmark joined to every landmark of its loop by a one-edge "spoke" path. The
  // closed-up meshes are partitioned as closed ones (the tracer never enters a hole face, so
  // that interior paths touch a boundary only at their end landmarks: they are clipped by
  // construction), and remove_boundary_centers() deletes centers, hole faces, spokes and hole
  // patches at the end. The hole patches (center, l_i, l_i+1) are triangles by construction,
  // so all remaining patches are triangles with corners on landmarks.
  // -----------------------------------------------------------------------------------------
  double edge_length(int k, Halfedge h) const {
    const auto& m = rm_[k]->mesh;
    return std::sqrt(
        CGAL::to_double(CGAL::squared_distance(m.point(m.source(h)), m.point(m.target(h)))));
  }

  struct Loop_landmark {
    std::size_t landmark;
    std::array<std::size_t, 2> pos; // index of the landmark's vertex in each loop
  };

  void set_up_boundaries() {
    auto fail = [](Error_code c, const std::string& m) {
      throw Cross_parameterization_error(c, m);
    };
    std::array<std::vector<std::vector<Halfedge>>, 2> loops;
    std::array<std::vector<std::size_t>, 2> loop_of;
    for (int k = 0; k < 2; ++k) {
      loops[k] = rm_[k]->border_loops();
      loop_of[k].assign(rm_[k]->mesh.number_of_vertices(), npos);
      for (std::size_t j = 0; j < loops[k].size(); ++j)
        for (Halfedge h : loops[k][j])
          loop_of[k][std::size_t(rm_[k]->mesh.source(h))] = j;
    }
    const std::size_t b = loops[0].size();
    boundary_loops_ = b;
    // 1. corresponding loops: those of the given boundary landmarks, then the others by
    //    decreasing length (relative to the square root of the mesh area)
    std::vector<std::size_t> match(b, npos), matched(b, npos);
    for (std::size_t i = 0; i < lm_.size(); ++i) {
      const std::size_t j0 = loop_of[0][std::size_t(lm_[i][0])];
      const std::size_t j1 = loop_of[1][std::size_t(lm_[i][1])];
      if ((j0 == npos) != (j1 == npos))
        fail(Error_code::INVALID_LANDMARKS, "landmark " + std::to_string(i) +
                                                ": on a boundary of " +
                                                (j0 == npos ? "tm2" : "tm1") + " only");
      if (j0 == npos)
        continue;
      if (match[j0] == npos && matched[j1] == npos) {
        match[j0] = j1;
        matched[j1] = j0;
      } else if (match[j0] != j1) {
        fail(Error_code::INVALID_LANDMARKS,
             "landmark " + std::to_string(i) +
                 ": its boundary loops do not correspond like those of other boundary landmarks");
      }
    }
    std::array<std::vector<std::size_t>, 2> rest;
    for (std::size_t j = 0; j < b; ++j) {
      if (match[j] == npos)
        rest[0].push_back(j);
      if (matched[j] == npos)
        rest[1].push_back(j);
    }
    for (int k = 0; k < 2; ++k) {
      std::vector<double> len(b, 0.);
      for (std::size_t j = 0; j < b; ++j)
        for (Halfedge h : loops[k][j])
          len[j] += edge_length(k, h) / scale_[k];
      std::stable_sort(rest[k].begin(), rest[k].end(),
                       [&](std::size_t x, std::size_t y) { return len[x] > len[y]; });
    }
    for (std::size_t q = 0; q < rest[0].size(); ++q)
      match[rest[0][q]] = rest[1][q];

    // 2. at least 3 corresponding landmarks on each pair of loops
    std::vector<std::vector<Loop_landmark>> on_loop(b);
    for (std::size_t j = 0; j < b; ++j)
      on_loop[j] = boundary_landmarks({{&loops[0][j], &loops[1][match[j]]}}, j);

    // 3. close the loops; 4. boundary paths, then spokes, loop by loop
    for (std::size_t j = 0; j < b; ++j) {
      const std::array<const std::vector<Halfedge>*, 2> loop{{&loops[0][j], &loops[1][match[j]]}};
      const Vertex c0 = rm_[0]->fill_hole(*loop[0]), c1 = rm_[1]->fill_hole(*loop[1]);
      const std::size_t center = lm_.size();
      add_landmark(c0, c1, true, true);
      const std::vector<Loop_landmark>& ll = on_loop[j];
      const std::size_t m = ll.size();
      for (std::size_t q = 0; q < m; ++q) {
        const Loop_landmark &x = ll[q], &y = ll[(q + 1) % m];
        std::array<std::vector<Halfedge>, 2> hs;
        for (int k = 0; k < 2; ++k) {
          const std::size_t n = loop[k]->size();
          // border halfedges x..y reversed and flipped: from y to x with the mesh on the left
          for (std::size_t i = x.pos[k]; i != y.pos[k]; i = (i + 1) % n)
            hs[k].push_back(rm_[k]->mesh.opposite((*loop[k])[i]));
          std::reverse(hs[k].begin(), hs[k].end());
        }
        insert_fixed(y.landmark, x.landmark, hs);
      }
      for (std::size_t q = 0; q < m; ++q) {
        std::array<std::vector<Halfedge>, 2> hs;
        for (int k = 0; k < 2; ++k) {
          const auto he = CGAL::halfedge(lm_[center][k], lm_[ll[q].landmark][k], rm_[k]->mesh);
          CGAL_assertion(he.second);
          hs[k].push_back(he.first);
        }
        insert_fixed(center, ll[q].landmark, hs);
      }
    }
  }

  // The landmarks of one pair of loops in the order of loop 0 (given ones, checked for the
  // same cyclic order on both loops, plus automatic ones up to 3; see set_up_boundaries()).
  std::vector<Loop_landmark>
  boundary_landmarks(const std::array<const std::vector<Halfedge>*, 2>& loop, std::size_t j) {
    auto fail = [](Error_code c, const std::string& m) {
      throw Cross_parameterization_error(c, m);
    };
    std::array<std::vector<double>, 2> arc; // arc length from the loop start to each vertex
    std::array<std::vector<std::size_t>, 2> index_of; // refined vertex -> loop index
    for (int k = 0; k < 2; ++k) {
      const auto& m = rm_[k]->mesh;
      const std::vector<Halfedge>& l = *loop[k];
      arc[k].assign(l.size() + 1, 0.);
      index_of[k].assign(m.number_of_vertices(), npos);
      for (std::size_t q = 0; q < l.size(); ++q) {
        index_of[k][std::size_t(m.source(l[q]))] = q;
        arc[k][q + 1] = arc[k][q] + edge_length(k, l[q]);
      }
    }
    std::vector<Loop_landmark> ll;
    for (std::size_t i = 0; i < lm_.size(); ++i) {
      const std::size_t p0 = index_of[0][std::size_t(lm_[i][0])];
      if (p0 != npos)
        ll.push_back(Loop_landmark{i, {{p0, index_of[1][std::size_t(lm_[i][1])]}}});
    }
    std::sort(ll.begin(), ll.end(),
              [](const Loop_landmark& x, const Loop_landmark& y) { return x.pos[0] < y.pos[0]; });
    std::size_t descents = 0;
    for (std::size_t q = 0; q < ll.size(); ++q)
      descents += ll[(q + 1) % ll.size()].pos[1] < ll[q].pos[1];
    if (ll.size() >= 3 && descents > 1)
      fail(Error_code::INVALID_LANDMARKS, "the landmarks on boundary loop " + std::to_string(j) +
                                              " are not in the same order on both meshes");
    if (ll.size() < 3 && !prm_.automatic_landmarks)
      fail(Error_code::INVALID_LANDMARKS,
           "boundary loop " + std::to_string(j) + " has " + std::to_string(ll.size()) +
               " landmarks, at least 3 needed (automatic_landmarks is off)");
    if (ll.empty()) {
      // the start: the loop vertex nearest to the first landmark (edge-graph geodesic), or,
      // without any landmark, the smallest loop vertex by (x, y, z)
      std::array<std::size_t, 2> start{{0, 0}};
      for (int k = 0; k < 2; ++k) {
        const auto& m = rm_[k]->mesh;
        const std::vector<Halfedge>& l = *loop[k];
        std::vector<double> d;
        if (!lm_.empty())
          geodesic_distances(m, lm_[0][k], d);
        for (std::size_t q = 1; q < l.size(); ++q) {
          const Vertex v = m.source(l[q]), w = m.source(l[start[k]]);
          const Point_3 &p = m.point(v), &r = m.point(w);
          const bool better = lm_.empty() ? std::make_tuple(p.x(), p.y(), p.z()) <
                                                std::make_tuple(r.x(), r.y(), r.z())
                                          : d[std::size_t(v)] < d[std::size_t(w)];
          if (better)
            start[k] = q;
        }
      }
      ll.push_back(Loop_landmark{lm_.size(), start});
      add_landmark(rm_[0]->mesh.source((*loop[0])[start[0]]),
                   rm_[1]->mesh.source((*loop[1])[start[1]]), true);
    }
    while (ll.size() < 3) {
      // the longest piece (summed relative length) with a free vertex inside on both loops,
      // cut at its arc-length fraction 1/3 (a single landmark) or 1/2
      const double fraction = ll.size() == 1 ? 1. / 3. : 0.5;
      std::size_t best = npos;
      double best_len = -1;
      std::array<std::size_t, 2> best_pos{{npos, npos}};
      for (std::size_t q = 0; q < ll.size(); ++q) {
        const Loop_landmark &x = ll[q], &y = ll[(q + 1) % ll.size()];
        double len = 0;
        std::array<std::size_t, 2> pos{{npos, npos}};
        for (int k = 0; k < 2; ++k) {
          const std::size_t n = loop[k]->size();
          const double total = arc[k][n];
          auto offset = [&](std::size_t i) {
            double o = arc[k][i] - arc[k][x.pos[k]];
            return o < 0 ? o + total : o;
          };
          const double piece = y.pos[k] == x.pos[k] ? total : offset(y.pos[k]);
          len += piece / scale_[k];
          double err = 2;
          for (std::size_t i = (x.pos[k] + 1) % n; i != y.pos[k]; i = (i + 1) % n) {
            const double e = std::abs(offset(i) / piece - fraction);
            if (e < err) {
              err = e;
              pos[k] = i;
            }
          }
        }
        if (pos[0] != npos && pos[1] != npos && len > best_len) {
          best = q;
          best_len = len;
          best_pos = pos;
        }
      }
      if (best == npos)
        fail(Error_code::PARTITION_FAILED, "consistent partition: boundary loop " +
                                               std::to_string(j) +
                                               " has too few vertices for 3 landmarks");
      ll.insert(ll.begin() + std::ptrdiff_t(best + 1), Loop_landmark{lm_.size(), best_pos});
      add_landmark(rm_[0]->mesh.source((*loop[0])[best_pos[0]]),
                   rm_[1]->mesh.source((*loop[1])[best_pos[1]]), true);
    }
    return ll;
  }

  // inserts a path whose halfedges already exist (a boundary path or a spoke)
  void insert_fixed(std::size_t a, std::size_t b, const std::array<std::vector<Halfedge>, 2>& hs,
                    std::size_t constraint = npos) {
    const std::size_t p = res_.paths_.size();
    typename Result::Path path;
    path.source = a;
    path.target = b;
    path.constraint = constraint;
    for (int k = 0; k < 2; ++k) {
      const auto& m = rm_[k]->mesh;
      double len = 0;
      for (std::size_t q = 0; q < hs[k].size(); ++q) {
        rm_[k]->e_path[m.edge(hs[k][q])] = p;
        if (q > 0)
          rm_[k]->v_path[m.source(hs[k][q])] = p;
        len += edge_length(k, hs[k][q]);
      }
      ++rm_[k]->version;
      path.halfedges[k] = hs[k];
      path.length[k] = len;
    }
    res_.paths_.push_back(path);
    connected_.insert(std::make_pair((std::min)(a, b), (std::max)(a, b)));
    uf_[find(a)] = find(b);
    ++degree_[a];
    ++degree_[b];
    for (std::size_t e : {a, b})
      if (!same_cycle(tracer_[0]->rotation(lm_[e][0]), tracer_[1]->rotation(lm_[e][1])))
        throw Cross_parameterization_error(
            constraint == npos ? Error_code::PARTITION_FAILED : Error_code::INVALID_PARAMETER,
            constraint == npos ? "consistent partition: the boundary paths around landmark " +
                                     std::to_string(e) + " are not in the same order on both meshes"
                               : "path constraint " + std::to_string(constraint) +
                                     ": the constrained paths around landmark " +
                                     std::to_string(e) + " are not in the same order on both meshes");
  }

  // -----------------------------------------------------------------------------------------
  // user path constraints (Section 3.3.4): corresponding vertex sequences, split at the
  // landmarks they pass through into pieces joining two landmarks; the open ends become
  // landmarks, a closed cycle gets landmarks until it has 3 pieces, and a piece joining two
  // landmarks already joined is split at its middle, so that the base mesh has no double edge.
  // The pieces are inserted before any other path (after the boundary paths), and the regions
  // they cut must correspond on both meshes (same boundary walks, Euler characteristics and
  // landmarks inside).
  // -----------------------------------------------------------------------------------------
  struct Constraint_piece {
    std::size_t a, b, constraint;
    std::array<std::vector<Vertex>, 2> vertices; // from landmark a to landmark b
  };
  std::vector<Constraint_piece> pieces_;

  void set_up_constraints(const std::array<const Input*, 2>& in,
                          const std::array<const TriangleMesh*, 2>& tm, const Constraints& cs) {
    auto fail = [](const std::string& m) {
      throw Cross_parameterization_error(Error_code::INVALID_PARAMETER, m);
    };
    std::array<std::vector<std::size_t>, 2> owner; // constraint of an inner vertex
    for (int k = 0; k < 2; ++k)
      owner[k].assign(rm_[k]->mesh.number_of_vertices(), npos);
    std::set<std::pair<std::size_t, std::size_t>> joined;
    for (std::size_t ci = 0; ci < cs.size(); ++ci) {
      const std::string which = "path constraint " + std::to_string(ci);
      std::array<std::vector<Vertex>, 2> seq;
      for (int k = 0; k < 2; ++k) {
        const auto& src = k == 0 ? cs[ci].first : cs[ci].second;
        for (const Input_vertex& v : src) {
          if (!in[k]->is_vertex(v, *tm[k]))
            fail(which + ": not a vertex of a face of tm" + std::to_string(k + 1));
          seq[k].push_back(rm_[k]->refined_vertex[get(in[k]->id_of_vertex, v)]);
        }
        if (seq[k].size() < 2)
          fail(which + ": fewer than 2 vertices on tm" + std::to_string(k + 1));
      }
      const bool closed = seq[0].front() == seq[0].back();
      if (closed != (seq[1].front() == seq[1].back()))
        fail(which + ": closed on one mesh only");
      for (int k = 0; k < 2; ++k) {
        if (closed)
          seq[k].pop_back();
        const auto& m = rm_[k]->mesh;
        const std::size_t n = seq[k].size();
        if (closed && n < 3)
          fail(which + ": a closed constraint needs at least 3 vertices");
        std::set<Vertex> seen;
        for (std::size_t i = 0; i < n; ++i) {
          if (!seen.insert(seq[k][i]).second)
            fail(which + ": repeats a vertex of tm" + std::to_string(k + 1));
          const bool end = !closed && (i == 0 || i + 1 == n);
          if (!end && m.is_border(seq[k][i]))
            fail(which + ": an inner vertex is on a boundary of tm" + std::to_string(k + 1));
          if (i + 1 < n || closed) {
            const auto he = CGAL::halfedge(seq[k][i], seq[k][(i + 1) % n], m);
            if (!he.second)
              fail(which + ": consecutive vertices not joined by an edge of tm" +
                   std::to_string(k + 1));
            if (m.is_border(he.first) || m.is_border(m.opposite(he.first)))
              fail(which + ": runs along a boundary of tm" + std::to_string(k + 1));
          }
        }
      }
      // the landmarks along the constraint, in the same order on both meshes
      auto landmarks_on = [&](int k) {
        std::vector<std::pair<std::size_t, std::size_t>> on; // (position, landmark)
        for (std::size_t i = 0; i < seq[k].size(); ++i)
          if (rm_[k]->v_landmark[seq[k][i]] != npos)
            on.emplace_back(i, rm_[k]->v_landmark[seq[k][i]]);
        return on;
      };
      if (closed) {
        // start both cycles at the same landmark (an automatic one at their first vertices if
        // they have none)
        std::array<std::vector<std::pair<std::size_t, std::size_t>>, 2> on{
            {landmarks_on(0), landmarks_on(1)}};
        if (on[0].size() != on[1].size())
          fail(which + ": passes through different landmarks on the two meshes");
        if (on[0].empty()) {
          if (owner[0][std::size_t(seq[0][0])] != npos || owner[1][std::size_t(seq[1][0])] != npos)
            fail(which + ": touches another path constraint");
          add_landmark(seq[0][0], seq[1][0], true);
        } else {
          const std::size_t l = on[0][0].second;
          for (int k = 0; k < 2; ++k) {
            std::size_t pos = npos;
            for (const auto& x : on[k])
              if (x.second == l)
                pos = x.first;
            if (pos == npos)
              fail(which + ": passes through different landmarks on the two meshes");
            std::rotate(seq[k].begin(), seq[k].begin() + std::ptrdiff_t(pos), seq[k].end());
          }
        }
        for (int k = 0; k < 2; ++k)
          seq[k].push_back(seq[k].front()); // closed again: the last vertex is the first
      } else {
        for (int end = 0; end < 2; ++end) {
          const Vertex v0 = end == 0 ? seq[0].front() : seq[0].back();
          const Vertex v1 = end == 0 ? seq[1].front() : seq[1].back();
          const std::size_t l0 = rm_[0]->v_landmark[v0], l1 = rm_[1]->v_landmark[v1];
          if (l0 == npos && l1 == npos) {
            if (owner[0][std::size_t(v0)] != npos || owner[1][std::size_t(v1)] != npos)
              fail(which + ": touches another path constraint");
            add_landmark(v0, v1, true);
          } else if (l0 != l1) {
            fail(which + ": its ends are not corresponding landmarks");
          }
        }
      }
      // (a cycle starts and ends at its first landmark, listed twice)
      std::array<std::vector<std::pair<std::size_t, std::size_t>>, 2> on{
          {landmarks_on(0), landmarks_on(1)}};
      if (on[0].size() != on[1].size())
        fail(which + ": passes through different landmarks on the two meshes");
      for (std::size_t j = 0; j < on[0].size(); ++j)
        if (on[0][j].second != on[1][j].second)
          fail(which + ": passes through its landmarks in different orders on the two meshes");
      // cuts (positions of landmarks), split where a piece would be a loop or a double edge
      std::array<std::vector<std::size_t>, 2> cut;
      for (int k = 0; k < 2; ++k)
        for (const auto& x : on[k])
          cut[k].push_back(x.first);
      for (std::size_t j = 0; j + 1 < cut[0].size();) {
        const std::size_t a = rm_[0]->v_landmark[seq[0][cut[0][j]]];
        const std::size_t b = rm_[0]->v_landmark[seq[0][cut[0][j + 1]]];
        const auto key = std::make_pair((std::min)(a, b), (std::max)(a, b));
        if (a != b && !joined.count(key)) {
          joined.insert(key);
          ++j;
          continue;
        }
        // split the piece at the inner vertex nearest to its middle (arc length) on each mesh
        std::array<std::size_t, 2> mid;
        for (int k = 0; k < 2; ++k) {
          const std::size_t s0 = cut[k][j], s1 = cut[k][j + 1];
          if (s1 < s0 + 2)
            fail(which + ": a piece joining landmarks " + std::to_string(a) + " and " +
                 std::to_string(b) + " has no inner vertex to split it (double edge)");
          std::vector<double> arc(1, 0.);
          for (std::size_t i = s0; i < s1; ++i)
            arc.push_back(arc.back() + std::sqrt(CGAL::to_double(CGAL::squared_distance(
                                           rm_[k]->point(seq[k][i]), rm_[k]->point(seq[k][i + 1])))));
          mid[k] = s0 + 1;
          for (std::size_t i = s0 + 1; i < s1; ++i)
            if (std::abs(arc[i - s0] - 0.5 * arc.back()) <
                std::abs(arc[mid[k] - s0] - 0.5 * arc.back()))
              mid[k] = i;
        }
        if (owner[0][std::size_t(seq[0][mid[0]])] != npos ||
            owner[1][std::size_t(seq[1][mid[1]])] != npos)
          fail(which + ": touches another path constraint");
        add_landmark(seq[0][mid[0]], seq[1][mid[1]], true);
        for (int k = 0; k < 2; ++k)
          cut[k].insert(cut[k].begin() + std::ptrdiff_t(j + 1), mid[k]);
      }
      // the pieces; their inner vertices belong to this constraint
      for (std::size_t j = 0; j + 1 < cut[0].size(); ++j) {
        Constraint_piece piece;
        piece.a = rm_[0]->v_landmark[seq[0][cut[0][j]]];
        piece.b = rm_[0]->v_landmark[seq[0][cut[0][j + 1]]];
        piece.constraint = ci;
        for (int k = 0; k < 2; ++k) {
          piece.vertices[k].assign(seq[k].begin() + std::ptrdiff_t(cut[k][j]),
                                   seq[k].begin() + std::ptrdiff_t(cut[k][j + 1] + 1));
          for (std::size_t i = 1; i + 1 < piece.vertices[k].size(); ++i) {
            std::size_t& o = owner[k][std::size_t(piece.vertices[k][i])];
            if (o != npos)
              fail(which + ": crosses or touches path constraint " + std::to_string(o));
            o = ci;
          }
        }
        pieces_.push_back(piece);
      }
    }
    // an end landmark of a piece must not be an inner vertex of another
    for (const auto& piece : pieces_)
      for (int k = 0; k < 2; ++k)
        for (Vertex v : {piece.vertices[k].front(), piece.vertices[k].back()})
          if (owner[k][std::size_t(v)] != npos)
            fail("path constraint " + std::to_string(piece.constraint) +
                 ": ends on path constraint " + std::to_string(owner[k][std::size_t(v)]));
  }

  void insert_constraints() {
    for (const auto& piece : pieces_) {
      if (is_connected(piece.a, piece.b))
        throw Cross_parameterization_error(
            Error_code::INVALID_PARAMETER,
            "path constraint " + std::to_string(piece.constraint) + ": joins landmarks " +
                std::to_string(piece.a) + " and " + std::to_string(piece.b) +
                ", already joined by a boundary path");
      std::array<std::vector<Halfedge>, 2> hs;
      for (int k = 0; k < 2; ++k)
        for (std::size_t i = 0; i + 1 < piece.vertices[k].size(); ++i)
          hs[k].push_back(
              CGAL::halfedge(piece.vertices[k][i], piece.vertices[k][i + 1], rm_[k]->mesh).first);
      insert_fixed(piece.a, piece.b, hs, piece.constraint);
    }
    check_regions("the path constraints");
  }

  // The regions of the network (faces joined across non-path edges) must correspond on both
  // meshes: the same boundary walks, Euler characteristics and landmarks inside.
  void check_regions(const std::string& what) {
    std::array<std::vector<std::size_t>, 2> label;
    std::array<std::size_t, 2> count;
    for (int k = 0; k < 2; ++k)
      count[k] = label_patches(*rm_[k], label[k]);
    auto fail = [&]() {
      throw Cross_parameterization_error(Error_code::INVALID_PARAMETER,
                                         what + " cut the two meshes into different regions");
    };
    if (count[0] != count[1])
      fail();
    std::vector<std::size_t> match(count[0], npos);
    // the walks: a corner's region on each mesh
    for (const auto& w : regions(network(0)))
      for (const Corner& c : w) {
        const Face f0 = face_of_corner(0, c), f1 = face_of_corner(1, c);
        if (f0 == RM::Mesh::null_face() || f1 == RM::Mesh::null_face())
          fail();
        const std::size_t r0 = label[0][std::size_t(f0)], r1 = label[1][std::size_t(f1)];
        if (match[r0] == npos)
          match[r0] = r1;
        else if (match[r0] != r1)
          fail();
      }
    // landmarks without path: inside one region, the same on both meshes
    for (std::size_t l = 0; l < lm_.size(); ++l) {
      if (degree_[l] != 0)
        continue;
      const std::size_t r0 = label[0][std::size_t(rm_[0]->mesh.face(rm_[0]->mesh.halfedge(lm_[l][0])))];
      const std::size_t r1 = label[1][std::size_t(rm_[1]->mesh.face(rm_[1]->mesh.halfedge(lm_[l][1])))];
      if (match[r0] == npos)
        match[r0] = r1;
      else if (match[r0] != r1)
        fail();
    }
    std::vector<char> used(count[1], 0);
    for (std::size_t r = 0; r < count[0]; ++r) {
      if (match[r] == npos || used[match[r]]++)
        fail();
      if (Nonseparating_cycles<GT>(*rm_[0]).region_euler_characteristic(label[0], r) !=
          Nonseparating_cycles<GT>(*rm_[1]).region_euler_characteristic(label[1], match[r]))
        fail();
    }
  }

  // sum over the regions of (1 - Euler characteristic): the non-separating cycles still needed
  // to cut every region into a disk (2g after a spanning tree without path constraints)
  std::size_t region_deficit() const {
    std::vector<std::size_t> label;
    const std::size_t count = label_patches(*rm_[0], label);
    const auto& m = rm_[0]->mesh;
    const Nonseparating_cycles<GT> ns(*rm_[0]);
    std::vector<long long> chi(count, 0); // V - E + F of each open region, in one pass
    for (Face f : m.faces())
      ++chi[label[std::size_t(f)]];
    for (Edge e : m.edges())
      if (rm_[0]->e_path[e] == npos && !m.is_border(m.halfedge(e)))
        --chi[label[std::size_t(m.face(m.halfedge(e)))]];
    for (Vertex v : m.vertices())
      if (ns.is_free(v) && !m.is_border(m.halfedge(v)))
        ++chi[label[std::size_t(m.face(m.halfedge(v)))]];
    long long deficit = 0;
    for (long long c : chi)
      deficit += 1 - c;
    return deficit > 0 ? std::size_t(deficit) : 0;
  }

  // Removes the boundary centers, their hole faces, spokes and hole patches from the result,
  // renumbering landmarks, paths and patches (keeping their order) and rebuilding the refined
  // meshes without the hole elements (vertex and face order kept).
  void remove_boundary_centers() {
    if (boundary_loops_ == 0)
      return;
    const std::size_t L = lm_.size();
    std::vector<std::size_t> lnew(L, npos), pnew(res_.paths_.size(), npos),
        tnew(res_.patches_.size(), npos);
    std::size_t n = 0;
    for (std::size_t i = 0; i < L; ++i)
      if (!is_center_[i])
        lnew[i] = n++;
    n = 0;
    for (std::size_t p = 0; p < res_.paths_.size(); ++p)
      if (!is_center_[res_.paths_[p].source] && !is_center_[res_.paths_[p].target])
        pnew[p] = n++;
    n = 0;
    for (std::size_t t = 0; t < res_.patches_.size(); ++t) {
      const auto& c = res_.patches_[t].corners;
      if (!is_center_[c[0]] && !is_center_[c[1]] && !is_center_[c[2]])
        tnew[t] = n++;
    }
    auto remap = [](const std::vector<std::size_t>& table, std::size_t x) {
      return x == npos ? npos : table[x];
    };
    typedef typename RM::Mesh Mesh;
    std::array<std::vector<Vertex>, 2> vmap;
    std::array<Mesh, 2> out;
    for (int k = 0; k < 2; ++k) {
      const Mesh& old = res_.meshes_[k];
      const RM& r = *rm_[k];
      RM rn(out[k]);
      vmap[k].assign(old.number_of_vertices(), Mesh::null_vertex());
      for (Vertex v : old.vertices()) {
        if (r.is_hole_vertex(v))
          continue;
        const Vertex w = out[k].add_vertex(old.point(v));
        vmap[k][std::size_t(v)] = w;
        rn.v_loc_face[w] = r.v_loc_face[v];
        rn.v_loc_coords[w] = r.v_loc_coords[v];
        rn.v_input[w] = r.v_input[v];
        rn.v_landmark[w] = remap(lnew, r.v_landmark[v]);
        rn.v_path[w] = remap(pnew, r.v_path[v]);
      }
      for (Face f : old.faces()) {
        if (r.is_hole_face(f))
          continue;
        std::vector<Vertex> vs;
        for (Halfedge h : CGAL::halfedges_around_face(old.halfedge(f), old))
          vs.push_back(vmap[k][std::size_t(old.source(h))]);
        const Face g = out[k].add_face(vs);
        if (g == Mesh::null_face())
          throw Cross_parameterization_error(Error_code::PARTITION_FAILED,
                                             "consistent partition: the refined mesh could not "
                                             "be rebuilt without its boundary centers");
        rn.f_input[g] = r.f_input[f];
        rn.f_patch[g] = remap(tnew, r.f_patch[f]);
      }
      for (auto e : old.edges()) {
        const Halfedge h = old.halfedge(e);
        const Vertex s = vmap[k][std::size_t(old.source(h))],
                     t = vmap[k][std::size_t(old.target(h))];
        if (s == Mesh::null_vertex() || t == Mesh::null_vertex())
          continue;
        const auto he = CGAL::halfedge(s, t, out[k]);
        if (he.second)
          rn.e_path[out[k].edge(he.first)] = remap(pnew, r.e_path[e]);
      }
      rn.remove_internal_properties();
    }
    std::vector<typename Result::Landmark> landmarks;
    for (std::size_t i = 0; i < L; ++i)
      if (lnew[i] != npos) {
        typename Result::Landmark l = res_.landmarks_[i];
        for (int k = 0; k < 2; ++k)
          l.vertices[k] = vmap[k][std::size_t(l.vertices[k])];
        landmarks.push_back(l);
      }
    std::vector<typename Result::Path> paths;
    for (std::size_t p = 0; p < res_.paths_.size(); ++p)
      if (pnew[p] != npos) {
        typename Result::Path path = res_.paths_[p];
        path.source = lnew[path.source];
        path.target = lnew[path.target];
        for (int k = 0; k < 2; ++k)
          for (Halfedge& h : path.halfedges[k]) {
            const Mesh& old = res_.meshes_[k];
            h = CGAL::halfedge(vmap[k][std::size_t(old.source(h))],
                               vmap[k][std::size_t(old.target(h))], out[k])
                    .first;
          }
        for (std::size_t& t : path.patches)
          t = remap(tnew, t);
        paths.push_back(path);
      }
    std::vector<typename Result::Patch> patches;
    for (std::size_t t = 0; t < res_.patches_.size(); ++t)
      if (tnew[t] != npos) {
        typename Result::Patch patch = res_.patches_[t];
        for (int j = 0; j < 3; ++j) {
          patch.corners[j] = lnew[patch.corners[j]];
          patch.paths[j] = pnew[patch.paths[j]];
          patch.neighbours[j] = remap(tnew, patch.neighbours[j]);
        }
        patches.push_back(patch);
      }
    for (int k = 0; k < 2; ++k) {
      rm_[k].reset();
      res_.meshes_[k] = std::move(out[k]);
    }
    res_.landmarks_.swap(landmarks);
    res_.paths_.swap(paths);
    res_.patches_.swap(patches);
  }

  // -----------------------------------------------------------------------------------------
  // candidates
  // -----------------------------------------------------------------------------------------
  std::size_t find(std::size_t i) {
    while (uf_[i] != i)
      i = uf_[i] = uf_[uf_[i]];
    return i;
  }
  std::size_t components() {
    std::size_t c = 0;
    for (std::size_t i = 0; i < uf_.size(); ++i)
      c += find(i) == i;
    return c;
  }
  bool is_connected(std::size_t a, std::size_t b) const {
    return connected_.count(std::make_pair((std::min)(a, b), (std::max)(a, b))) != 0;
  }
  // 3L-6+6g: a triangulation of the closed-up surface (V - E + F = 2 - 2g, 3F = 2E)
  std::size_t expected_paths() const {
    return lm_.size() >= 3 ? 3 * lm_.size() - 6 + 6 * std::size_t(genus_) : 0;
  }
  // non-separating cycles still to close before a separating one is allowed
  bool handles_remaining() const { return handles_done_ < deficit_; }

  double cost_of(const Candidate& c) const {
    return c.t[0].length / scale_[0] + c.t[1].length / scale_[1];
  }

  int tier_of(const Candidate& c, bool tree_phase) const {
    if (!tree_phase || !prm_.avoid_swirls)
      return 1;
    return ((extremal_[c.a] && degree_[c.a] == 0) || (extremal_[c.b] && degree_[c.b] == 0)) ? 0 : 1;
  }

  Node_set sector_set(int k, std::size_t landmark, std::size_t sector) const {
    return tracer_[k]->sector_nodes(lm_[landmark][k], sector);
  }

  static bool same_sectors(const Trace& x, const Trace& y) {
    return x.source_sector == y.source_sector && x.target_sector == y.target_sector;
  }

  // traces the pair (a,b) on both meshes with corresponding sectors (Section 3.3.1); `sa`, `sb`
  // impose sectors at a and b on both meshes (npos: free), `dep`, `arr` restrict the first and
  // the last step on each mesh further (null: no restriction)
  bool trace_pair(std::size_t a, std::size_t b, Candidate& c, std::size_t sa = npos,
                  std::size_t sb = npos, const std::array<Node_set, 2>* dep = nullptr,
                  const std::array<Node_set, 2>* arr = nullptr) {
    ++res_.statistics_.candidates_traced;
    c = Candidate();
    c.a = a;
    c.b = b;
    c.sa = sa;
    c.sb = sb;
    std::array<Node_set, 2> d, r;
    for (int k = 0; k < 2; ++k) {
      if (sa != npos)
        d[k] = sector_set(k, a, sa);
      if (sb != npos)
        r[k] = sector_set(k, b, sb);
      if (dep)
        d[k] = Tracer::intersect(d[k], (*dep)[k]);
      if (arr)
        r[k] = Tracer::intersect(r[k], (*arr)[k]);
    }
    Trace t0, t1;
    if (!tracer_[0]->trace(lm_[a][0], lm_[b][0], d[0], r[0], t0) ||
        !tracer_[1]->trace(lm_[a][1], lm_[b][1], d[1], r[1], t1))
      return false;
    if (same_sectors(t0, t1)) {
      c.t = {{t0, t1}};
    } else {
      ++res_.statistics_.sector_conflicts;
      Trace u0, u1;
      const bool ok1 =
          tracer_[1]->trace(lm_[a][1], lm_[b][1],
                            Tracer::intersect(d[1], sector_set(1, a, t0.source_sector)),
                            Tracer::intersect(r[1], sector_set(1, b, t0.target_sector)), u1) &&
          same_sectors(t0, u1);
      const bool ok0 =
          tracer_[0]->trace(lm_[a][0], lm_[b][0],
                            Tracer::intersect(d[0], sector_set(0, a, t1.source_sector)),
                            Tracer::intersect(r[0], sector_set(0, b, t1.target_sector)), u0) &&
          same_sectors(u0, t1);
      const double c1 = t0.length / scale_[0] + u1.length / scale_[1];
      const double c0 = u0.length / scale_[0] + t1.length / scale_[1];
      if (ok1 && (!ok0 || c1 <= c0))
        c.t = {{t0, u1}};
      else if (ok0)
        c.t = {{u0, t1}};
      else
        return false;
    }
    if (find(a) == find(b) && !closing_ok(c))
      return false;
    c.cost = cost_of(c);
    return true;
  }

  // may the candidate close a cycle now? Before the 2g non-separating cycles: only if it is
  // non-separating on both meshes; after them (every region a disk): the genus-0 test
  bool closing_ok(const Candidate& c) {
    if (!handles_remaining())
      return cycle_is_consistent(c);
    for (int k = 0; k < 2; ++k) {
      ++res_.statistics_.separation_tests;
      if (!Nonseparating_cycles<GT>(*rm_[k]).trace_is_nonseparating(c.t[k]))
        return false;
    }
    return true;
  }

  // Separating-cycle test (Section 3.3.2) for genus 0: a path joining two landmarks of one
  // component closes a cycle, which separates the sphere. It is accepted only if its two
  // corners lie on one region of the network on both meshes and split that region in the same
  // way: same corner sequences on both sides, at least three corners each.
  bool cycle_is_consistent(const Candidate& c) const {
    std::array<std::vector<Corner>, 2> walk;
    for (int k = 0; k < 2; ++k) {
      walk[k] = region_walk(network(k), Corner{c.a, c.t[k].source_sector});
      if (walk[k].empty())
        return false;
    }
    if (walk[0] != walk[1])
      return false;
    const std::vector<Corner>& w = walk[0];
    for (std::size_t j = 0; j < w.size(); ++j)
      if (w[j].landmark == c.b && w[j].sector == c.t[0].target_sector) {
        if (j < 2 || w.size() - j < 2)
          return false;
        // a patch closed by this path must not have its three corners (nearly) collinear on
        // either mesh: its base triangle would be degenerate and the map could not start from it
        if (j == 2 && is_flat_triangle(c.a, w[1].landmark, c.b))
          return false;
        if (w.size() - j == 2 && is_flat_triangle(c.b, w[j + 1].landmark, c.a))
          return false;
        return true;
      }
    return false;
  }

  // are the landmarks x, y, z (nearly) collinear on one of the meshes (triangle quality
  // 4 sqrt(3) area / sum of squared edges below 1e-6)? A geometric tolerance, not a
  // topological decision: exactly collinear is caught, and so are rounding-level areas.
  bool is_flat_triangle(std::size_t x, std::size_t y, std::size_t z) const {
    if (is_center_[x] || is_center_[y] || is_center_[z])
      return false;
    for (int k = 0; k < 2; ++k) {
      const Point_3 &p = rm_[k]->point(lm_[x][k]), &q = rm_[k]->point(lm_[y][k]),
                    &r = rm_[k]->point(lm_[z][k]);
      const double a = std::sqrt(CGAL::to_double(CGAL::squared_area(p, q, r)));
      const double e = CGAL::to_double(CGAL::squared_distance(p, q) + CGAL::squared_distance(q, r) +
                                       CGAL::squared_distance(r, p));
      if (!(e > 0) || 4. * std::sqrt(3.) * a < 1e-6 * e)
        return true;
    }
    return false;
  }

  Network network(int k) const {
    Network n;
    n.rotations.resize(lm_.size());
    for (std::size_t i = 0; i < lm_.size(); ++i)
      n.rotations[i] = tracer_[k]->rotation(lm_[i][k]);
    for (const auto& p : res_.paths_)
      n.ends.push_back({{p.source, p.target}});
    return n;
  }

  // swirl test (Section 3.3.3): on which side of the path do the nearby landmarks lie?
  void evaluate_sides(Candidate& c) {
    c.sides_evaluated = true;
    c.penalized = false;
    c.offender = npos;
    if (!prm_.avoid_swirls)
      return;
    std::vector<std::size_t> nb;
    for (std::size_t e : {c.a, c.b}) {
      const std::size_t m = (std::min)(neighbours_[e].size(), prm_.side_neighbours);
      for (std::size_t j = 0; j < m; ++j) {
        const std::size_t x = neighbours_[e][j];
        if (x != c.a && x != c.b && std::find(nb.begin(), nb.end(), x) == nb.end())
          nb.push_back(x);
      }
    }
    for (std::size_t x : nb) {
      const int s0 = tracer_[0]->side(c.t[0], lm_[x][0]);
      if (s0 == 0)
        continue;
      const int s1 = tracer_[1]->side(c.t[1], lm_[x][1]);
      if (s1 != 0 && s1 != s0) {
        c.penalized = true;
        c.offender = x;
        c.offender_side = {{s0, s1}};
        ++res_.statistics_.penalized_candidates;
        return;
      }
    }
  }

  // the slots of the sector `sector` at landmark v that lie on side `want` of the slot
  // `pivot` (a temporary path): before it (clockwise) or after it (counterclockwise)
  Node_set side_range(int k, Vertex v, std::size_t sector, int pivot, bool before) const {
    std::vector<std::pair<int, std::size_t>> ps;
    tracer_[k]->path_slots(v, ps);
    int lo = pivot, hi = pivot;
    if (!ps.empty()) {
      for (std::size_t j = 0; j < ps.size(); ++j)
        if (ps[j].second == sector) {
          lo = ps[j].first;
          hi = ps[(j + 1) % ps.size()].first;
        }
    }
    return before ? tracer_[k]->slot_range_nodes(v, lo, pivot)
                  : tracer_[k]->slot_range_nodes(v, pivot, hi);
  }

  // re-routes the path of candidate c on mesh k so that landmark x lies on side `want`
  // (Section 3.3.3): paths from x to both ends are traced and temporarily added to the
  // network, and the path is traced again on the wanted side of them.
  bool reroute_on(int k, const Candidate& c, std::size_t x, int want, Trace& out) {
    Tracer& T = *tracer_[k];
    const Vertex va = lm_[c.a][k], vb = lm_[c.b][k], vx = lm_[x][k];
    Node_set any;
    Trace ta, tb;
    T.clear_obstacles();
    bool ok = T.trace(va, vx, sector_set(k, c.a, c.t[k].source_sector), any, ta);
    if (ok) {
      T.add_obstacle(ta, false);
      ok = T.trace(vb, vx, sector_set(k, c.b, c.t[k].target_sector), any, tb);
    }
    if (ok) {
      T.add_obstacle(tb, false);
      const int pa = T.slot_of(Tracer::RM::vnode(va), ta.nodes[1]);
      const int pb = T.slot_of(Tracer::RM::vnode(vb), tb.nodes[1]);
      // left (+1): the temporary path at a is the first thing counterclockwise after the new
      // path, and the one at b the first thing clockwise before its arrival
      // (an end whose side range is empty is left to its sector: the other end may suffice)
      Node_set dep = Tracer::intersect(sector_set(k, c.a, c.t[k].source_sector),
                                       side_range(k, va, c.t[k].source_sector, pa, want > 0));
      if (!dep.any && dep.nodes.empty())
        dep = sector_set(k, c.a, c.t[k].source_sector);
      Node_set arr = Tracer::intersect(sector_set(k, c.b, c.t[k].target_sector),
                                       side_range(k, vb, c.t[k].target_sector, pb, want < 0));
      if (!arr.any && arr.nodes.empty())
        arr = sector_set(k, c.b, c.t[k].target_sector);
      ok = T.trace(va, vb, dep, arr, out);
    }
    T.clear_obstacles();
    if (!ok)
      return false;
    return out.source_sector == c.t[k].source_sector && out.target_sector == c.t[k].target_sector &&
           T.side(out, vx) == want;
  }

  void reroute(Candidate& c) {
    ++res_.statistics_.reroutes;
    c.rerouted = true;
    Candidate best;
    bool found = false;
    for (int k = 0; k < 2; ++k) {
      Trace r;
      if (!reroute_on(k, c, c.offender, c.offender_side[1 - k], r))
        continue;
      Candidate d = c;
      d.t[k] = r;
      d.cost = cost_of(d);
      evaluate_sides(d);
      if (!found ||
          std::make_pair(d.penalized, d.cost) < std::make_pair(best.penalized, best.cost)) {
        best = d;
        found = true;
      }
    }
    if (found && !best.penalized && genus_ > 0 && find(best.a) == find(best.b) &&
        !closing_ok(best))
      found = false; // (genus 0: the sectors, unchanged, decide alone)
    if (found && !best.penalized) {
      ++res_.statistics_.successful_reroutes;
      best.rerouted = true;
      c = best;
    }
  }

  void push(std::size_t id, bool tree_phase) {
    Candidate& c = pool_[id];
    c.tier = tier_of(c, tree_phase);
    queue_.push(Key{c.penalized ? 1 : 0, c.tier, c.cost, id});
  }

  void add_candidate(std::size_t a, std::size_t b, bool tree_phase, std::size_t sa = npos,
                     std::size_t sb = npos) {
    if (is_center_[a] || is_center_[b])
      return; // complete by construction (its regions are the hole triangles)
    Candidate c;
    if (!trace_pair(a, b, c, sa, sb))
      return;
    pool_.push_back(c);
    push(pool_.size() - 1, tree_phase);
  }

  void seed_nearest() {
    std::set<std::pair<std::size_t, std::size_t>> pairs;
    for (std::size_t i = 0; i < lm_.size(); ++i) {
      const std::size_t m = (std::min)(neighbours_[i].size(), prm_.nearest_candidates);
      for (std::size_t j = 0; j < m; ++j) {
        const std::size_t x = neighbours_[i][j];
        pairs.insert(std::make_pair((std::min)(i, x), (std::max)(i, x)));
      }
    }
    for (const auto& p : pairs)
      if (!is_connected(p.first, p.second))
        add_candidate(p.first, p.second, true);
  }

  bool is_stale(const Candidate& c) const {
    return c.t[0].version != rm_[0]->version || c.t[1].version != rm_[1]->version;
  }

  // Pops the best candidate that is valid now (re-validating or re-tracing stale ones) and
  // accepted by `usable`; returns npos when the queue is empty.
  template <class Usable, class Reject>
  std::size_t pop_valid(bool tree_phase, Usable usable, Reject reject) {
    while (!queue_.empty()) {
      const Key key = queue_.top();
      queue_.pop();
      Candidate& c = pool_[key.id];
      if (!usable(c)) {
        reject(key.id);
        continue;
      }
      if (is_stale(c)) {
        const bool valid = tracer_[0]->still_valid(c.t[0]) && tracer_[1]->still_valid(c.t[1]) &&
                           same_sectors(c.t[0], c.t[1]) &&
                           (find(c.a) != find(c.b) || closing_ok(c));
        if (valid) {
          ++res_.statistics_.candidates_revalidated;
          // the network changed: the side test must be made again
          c.sides_evaluated = false;
          c.penalized = false;
          c.offender = npos;
        } else {
          Candidate fresh;
          if (!trace_pair(c.a, c.b, fresh, c.sa, c.sb)) {
            // no valid path now: dropped (the completion re-seeds from the regions); a
            // separating one is kept for the completion, where it may become valid
            if (handles_remaining())
              deferred_.push_back(key.id);
            continue;
          }
          c = fresh;
        }
        push(key.id, tree_phase);
        continue;
      }
      if (!c.sides_evaluated) {
        evaluate_sides(c);
        if (c.penalized) {
          push(key.id, tree_phase);
          continue;
        }
      }
      const int tier = tier_of(c, tree_phase);
      if (tier > key.tier) {
        push(key.id, tree_phase);
        continue;
      }
      if (c.penalized && !c.rerouted) {
        reroute(c);
        push(key.id, tree_phase);
        continue;
      }
      return key.id;
    }
    return npos;
  }

  template <class Visitor>
  void insert(Candidate& c, Visitor& visitor) {
    if (c.penalized)
      ++res_.statistics_.penalized_insertions;
    const std::size_t p = res_.paths_.size();
    typename Result::Path path;
    path.source = c.a;
    path.target = c.b;
    for (int k = 0; k < 2; ++k) {
      path.halfedges[k] = rm_[k]->embed(c.t[k].nodes, c.t[k].faces, p);
      path.length[k] = c.t[k].length;
    }
    res_.paths_.push_back(path);
    connected_.insert(std::make_pair((std::min)(c.a, c.b), (std::max)(c.a, c.b)));
    if (find(c.a) == find(c.b) && handles_remaining())
      ++handles_done_; // a cycle accepted as non-separating on both meshes
    uf_[find(c.a)] = find(c.b);
    ++degree_[c.a];
    ++degree_[c.b];
    // invariant: the same cyclic order of paths around both ends on both meshes
    for (std::size_t e : {c.a, c.b})
      if (!same_cycle(tracer_[0]->rotation(lm_[e][0]), tracer_[1]->rotation(lm_[e][1])))
        throw Cross_parameterization_error(Error_code::PARTITION_FAILED,
                                           "consistent partition: the paths around landmark " +
                                               std::to_string(e) +
                                               " are not in the same order on both meshes");
    visitor.path_inserted(res_.paths_.size(), expected_paths());
  }

  static bool same_cycle(const std::vector<std::size_t>& x, const std::vector<std::size_t>& y) {
    if (x.size() != y.size())
      return false;
    if (x.empty())
      return true;
    const auto it = std::find(y.begin(), y.end(), x[0]);
    if (it == y.end())
      return false;
    const std::size_t off = std::size_t(it - y.begin());
    for (std::size_t i = 0; i < x.size(); ++i)
      if (x[i] != y[(i + off) % y.size()])
        return false;
    return true;
  }

  // -----------------------------------------------------------------------------------------
  // phases
  // -----------------------------------------------------------------------------------------
  template <class Visitor>
  void spanning_tree(Visitor& visitor) {
    bool reseeded = false;
    while (components() > 1) {
      const std::size_t id = pop_valid(
          true, [&](const Candidate& c) { return find(c.a) != find(c.b); },
          [&](std::size_t id) { deferred_.push_back(id); });
      if (id == npos) {
        if (reseeded)
          throw Cross_parameterization_error(Error_code::PARTITION_FAILED,
                                             "consistent partition: the landmarks could not be "
                                             "connected by a spanning tree");
        reseeded = true;
        seed_across_components();
        continue;
      }
      reseeded = false;
      insert(pool_[id], visitor);
    }
  }

  void seed_across_components() {
    for (std::size_t i = 0; i < lm_.size(); ++i) {
      std::size_t added = 0;
      for (std::size_t x : neighbours_[i]) {
        if (added >= prm_.nearest_candidates)
          break;
        if (find(x) != find(i) && i < x) {
          add_candidate(i, x, true);
          ++added;
        }
      }
    }
  }

  template <class Visitor>
  void completion(Visitor& visitor) {
    for (std::size_t id : deferred_)
      push(id, false);
    deferred_.clear();
    // when no candidate is left: 1. pairs of corners of the non-triangular regions, 2. the same
    // with the sectors of the corners imposed (a path that stays in the region), 3. an automatic
    // landmark inside the largest non-triangular region
    int stuck = 0;
    while (res_.paths_.size() < expected_paths()) {
      const std::size_t id = pop_valid(
          false, [&](const Candidate& c) { return !is_connected(c.a, c.b); }, [&](std::size_t) {});
      if (id == npos) {
        if (stuck == 0) {
          stuck = 1;
          seed_from_regions();
          continue;
        }
        if (stuck == 1) {
          stuck = 2;
          seed_corner_pairs(false);
          continue;
        }
        const std::string what = "consistent partition: no valid path left to split a "
                                 "non-triangular region";
        if (!prm_.automatic_landmarks)
          throw Cross_parameterization_error(Error_code::PARTITION_FAILED,
                                             what + " (automatic_landmarks is off)");
        if (res_.statistics_.region_landmarks > 4 * lm_.size() + 16 || !add_region_landmark())
          throw Cross_parameterization_error(Error_code::PARTITION_FAILED, what);
        stuck = 0;
        continue;
      }
      stuck = 0;
      insert(pool_[id], visitor);
    }
    if (!all_regions_triangular(network(0)))
      throw Cross_parameterization_error(Error_code::PARTITION_FAILED,
                                         "consistent partition: a region is not a triangle");
  }

  // every pair of corners of a non-triangular region that may still be joined
  void seed_from_regions() {
    std::set<std::pair<std::size_t, std::size_t>> pairs;
    for (const auto& region : regions(network(0))) {
      if (region.size() <= 3)
        continue;
      for (std::size_t i = 0; i < region.size(); ++i)
        for (std::size_t j = i + 2; j < region.size(); ++j) {
          const std::size_t a = region[i].landmark, b = region[j].landmark;
          if (a != b && !is_connected(a, b))
            pairs.insert(std::make_pair((std::min)(a, b), (std::max)(a, b)));
        }
    }
    for (const auto& p : pairs)
      add_candidate(p.first, p.second, false);
  }

  // -----------------------------------------------------------------------------------------
  // genus g > 0: the 2g non-separating cycles (Section 3.3.2)
  // -----------------------------------------------------------------------------------------
  template <class Visitor>
  void nonseparating_cycles(Visitor& visitor) {
    for (std::size_t id : deferred_)
      push(id, false);
    deferred_.clear();
    // when no candidate is left: 1. pairs of corners of the region (two different boundary walks
    // first: such a path is non-separating on both meshes), 2. a constructed cycle
    int stuck = 0;
    std::size_t constructions = 0;
    while (handles_remaining()) {
      const std::size_t id = pop_valid(
          false, [&](const Candidate& c) { return !is_connected(c.a, c.b); }, [&](std::size_t) {});
      if (id == npos) {
        if (stuck == 0) {
          stuck = 1;
          seed_corner_pairs(true);
          continue;
        }
        if (!prm_.automatic_landmarks)
          throw Cross_parameterization_error(
              Error_code::INVALID_LANDMARKS,
              "the meshes have genus " + std::to_string(genus_) +
                  ": no path between the landmarks closes a non-separating cycle on both "
                  "meshes, an automatic landmark is needed (automatic_landmarks is off)");
        if (++constructions > 4 * std::size_t(genus_) + 8)
          throw Cross_parameterization_error(Error_code::PARTITION_FAILED,
                                             "consistent partition: the non-separating cycles "
                                             "could not be built");
        construct_cycle(visitor);
        stuck = 0;
        continue;
      }
      stuck = 0;
      insert(pool_[id], visitor);
    }
  }

  // the walks (combinatorial regions) of network(0) that are not hole triangles
  std::vector<std::vector<Corner>> open_walks() const {
    std::vector<std::vector<Corner>> out;
    for (auto& w : regions(network(0))) {
      bool hole = false;
      for (const Corner& c : w)
        hole = hole || is_center_[c.landmark];
      if (!hole)
        out.push_back(w);
    }
    return out;
  }

  // the face of mesh k right after path `c.sector` counterclockwise around landmark c.landmark
  Face face_of_corner(int k, const Corner& c) const {
    const auto& m = rm_[k]->mesh;
    for (Halfedge g : CGAL::halfedges_around_source(lm_[c.landmark][k], m))
      if (rm_[k]->e_path[m.edge(g)] == c.sector)
        return m.face(g);
    return RM::Mesh::null_face();
  }

  // Candidates between corners of the open walks, with the corners' sectors imposed, nearest
  // pairs first (`handles`: corners of two different walks before those of one walk, and
  // adjacent corners too; otherwise only walks of more than 3 corners, non-adjacent corners)
  void seed_corner_pairs(bool handles) {
    const std::vector<std::vector<Corner>> walks = open_walks();
    struct Pair {
      int same_walk;
      double d;
      Corner x, y;
    };
    std::vector<Pair> pairs;
    std::set<std::tuple<std::size_t, std::size_t, std::size_t, std::size_t>> seen;
    std::vector<std::pair<Corner, std::size_t>> all;
    for (std::size_t w = 0; w < walks.size(); ++w)
      if (handles || walks[w].size() > 3)
        for (std::size_t i = 0; i < walks[w].size(); ++i)
          all.emplace_back(walks[w][i], w * 100000 + i);
    for (std::size_t i = 0; i < all.size(); ++i)
      for (std::size_t j = i + 1; j < all.size(); ++j) {
        const Corner &x = all[i].first, &y = all[j].first;
        const std::size_t wx = all[i].second / 100000, wy = all[j].second / 100000;
        if (!handles) {
          if (wx != wy)
            continue;
          const std::size_t n = walks[wx].size(), ix = all[i].second % 100000,
                            iy = all[j].second % 100000;
          if (iy == ix + 1 || (ix == 0 && iy == n - 1))
            continue;
        }
        if (x.landmark == y.landmark || is_connected(x.landmark, y.landmark))
          continue;
        if (!seen.insert(std::make_tuple(x.landmark, x.sector, y.landmark, y.sector)).second)
          continue;
        pairs.push_back(Pair{wx == wy ? 1 : 0, dist_[x.landmark][y.landmark], x, y});
      }
    std::sort(pairs.begin(), pairs.end(), [](const Pair& p, const Pair& q) {
      return std::make_pair(p.same_walk, p.d) < std::make_pair(q.same_walk, q.d);
    });
    const std::size_t limit = 400;
    for (std::size_t i = 0; i < pairs.size() && i < limit; ++i)
      add_candidate(pairs[i].x.landmark, pairs[i].y.landmark, false, pairs[i].x.sector,
                    pairs[i].y.sector);
  }

  std::vector<char> hole_vertices(int k) const {
    std::vector<char> blocked(rm_[k]->mesh.number_of_vertices(), 0);
    for (Vertex v : rm_[k]->mesh.vertices())
      blocked[std::size_t(v)] = rm_[k]->is_hole_vertex(v) ? 1 : 0;
    return blocked;
  }

  // inserts a Steiner vertex at the midpoint of every edge of `region` (not on a path) that
  // joins two vertices of the network; returns their number
  std::size_t subdivide_bridges(int k, const std::vector<std::size_t>& label, std::size_t region) {
    const auto& m = rm_[k]->mesh;
    const Nonseparating_cycles<GT> ns(*rm_[k]);
    std::vector<Edge> bridges;
    for (Edge e : m.edges()) {
      const Halfedge h = m.halfedge(e);
      if (rm_[k]->e_path[e] != npos || m.is_border(h) || m.is_border(m.opposite(h)) ||
          label[std::size_t(m.face(h))] != region ||
          label[std::size_t(m.face(m.opposite(h)))] != region || ns.is_free(m.source(h)) ||
          ns.is_free(m.target(h)))
        continue;
      bridges.push_back(e);
    }
    for (Edge e : bridges)
      rm_[k]->insert_midpoint(e);
    return bridges.size();
  }

  // The nodes of the star of x = loop[0] on one side of the loop: strictly between the loop's
  // next vertex and its previous one counterclockwise (`first`), or the other way round
  Node_set loop_side(int k, const std::vector<Vertex>& loop, bool first) const {
    const Tracer& T = *tracer_[k];
    const Vertex x = loop[0];
    const int sn = T.slot_of(RM::vnode(x), RM::vnode(loop[1]));
    const int sp = T.slot_of(RM::vnode(x), RM::vnode(loop.back()));
    return first ? T.slot_range_nodes(x, sn, sp) : T.slot_range_nodes(x, sp, sn);
  }

  // A non-separating cycle built on each mesh (see the class comment): a new pair of automatic
  // landmarks X and the paths A-X and X-B.
  template <class Visitor>
  void construct_cycle(Visitor& visitor) {
    auto fail = [](const std::string& m) {
      throw Cross_parameterization_error(Error_code::PARTITION_FAILED,
                                         "consistent partition: " + m);
    };
    ++res_.statistics_.constructed_cycles;
    // the open region: a region that is not a disk (the only one without path constraints), of
    // Euler characteristic chi with b boundary walks
    std::array<std::vector<std::size_t>, 2> label;
    std::array<std::size_t, 2> region{{npos, npos}};
    for (int k = 0; k < 2; ++k)
      label_patches(*rm_[k], label[k]);
    std::vector<std::vector<Corner>> walks;
    long long chi = 1;
    {
      const Nonseparating_cycles<GT> ns(*rm_[0]);
      for (const auto& w : open_walks()) {
        const Face f = face_of_corner(0, w[0]);
        if (f == RM::Mesh::null_face())
          fail("a corner of the open region has no face");
        const std::size_t r = label[0][std::size_t(f)];
        if (region[0] == npos) {
          const long long c = ns.region_euler_characteristic(label[0], r);
          if (c >= 1)
            continue;
          region[0] = r;
          chi = c;
        }
        if (r == region[0])
          walks.push_back(w);
      }
    }
    if (walks.empty())
      fail("no open region left for a non-separating cycle");
    {
      const Face f = face_of_corner(1, walks[0][0]);
      if (f == RM::Mesh::null_face())
        fail("a corner of the open region has no face");
      region[1] = label[1][std::size_t(f)];
      if (Nonseparating_cycles<GT>(*rm_[1]).region_euler_characteristic(label[1], region[1]) !=
          chi)
        fail("the open regions of the two meshes have different Euler characteristics");
    }
    const long long handles = (2 - chi - (long long)walks.size()) / 2;
    std::array<std::vector<Vertex>, 2> loop;
    std::array<std::vector<char>, 2> blocked{{hole_vertices(0), hole_vertices(1)}};
    std::size_t a = npos, b = npos, sa = npos, sb = npos;
    std::array<Vertex, 2> x;
    if (handles >= 1) {
      // a non-separating loop on each mesh; A the landmark nearest to both loops
      std::array<std::vector<double>, 2> to_loop;
      for (int k = 0; k < 2; ++k) {
        // (a handle whose faces all have their vertices on the network has no loop of free
        // vertices: Steiner vertices are then inserted at the midpoints of the region's edges
        // that join two network vertices, and the search is made again)
        for (int round = 0; round < 3 && loop[k].empty(); ++round) {
          if (round > 0) {
            if (subdivide_bridges(k, label[k], region[k]) == 0)
              break;
            label_patches(*rm_[k], label[k]);
            region[k] = label[k][std::size_t(face_of_corner(k, walks[0][0]))];
            blocked[k] = hole_vertices(k);
          }
          const Vertex root = patch_center(*rm_[k], label[k], region[k]);
          if (root != RM::Mesh::null_vertex())
            loop[k] =
                Nonseparating_cycles<GT>(*rm_[k]).nonseparating_loop(label[k], region[k], root);
        }
        if (loop[k].empty())
          fail("no non-separating loop found on mesh " + std::to_string(k + 1));
        to_loop[k] = multi_source_distances(rm_[k]->mesh, loop[k], &blocked[k]);
      }
      double best = std::numeric_limits<double>::infinity();
      for (const auto& w : walks)
        for (const Corner& c : w) {
          const double d = to_loop[0][std::size_t(lm_[c.landmark][0])] / scale_[0] +
                           to_loop[1][std::size_t(lm_[c.landmark][1])] / scale_[1];
          if (d < best) {
            best = d;
            a = c.landmark;
          }
        }
      // X: the loop vertex nearest to A on each mesh (the loop rotated to start there)
      std::array<std::vector<double>, 2> from_x;
      for (int k = 0; k < 2; ++k) {
        std::vector<double> da;
        geodesic_distances(rm_[k]->mesh, lm_[a][k], da, &blocked[k]);
        std::size_t best_i = 0;
        for (std::size_t i = 1; i < loop[k].size(); ++i)
          if (da[std::size_t(loop[k][i])] < da[std::size_t(loop[k][best_i])])
            best_i = i;
        std::rotate(loop[k].begin(), loop[k].begin() + std::ptrdiff_t(best_i), loop[k].end());
        x[k] = loop[k][0];
        geodesic_distances(rm_[k]->mesh, x[k], from_x[k], &blocked[k]);
      }
      // B: the landmark other than A nearest to both X
      best = std::numeric_limits<double>::infinity();
      for (const auto& w : walks)
        for (const Corner& c : w) {
          if (c.landmark == a)
            continue;
          const double d = from_x[0][std::size_t(lm_[c.landmark][0])] / scale_[0] +
                           from_x[1][std::size_t(lm_[c.landmark][1])] / scale_[1];
          if (d < best) {
            best = d;
            b = c.landmark;
          }
        }
    } else {
      // a planar region with several boundary walks: A and B on two of them (nearest pair),
      // X the free vertex nearest to A
      if (walks.size() < 2)
        fail("the open region is a disk before its 2g non-separating cycles");
      double best = std::numeric_limits<double>::infinity();
      for (std::size_t i = 0; i < walks.size(); ++i)
        for (std::size_t j = i + 1; j < walks.size(); ++j)
          for (const Corner& p : walks[i])
            for (const Corner& q : walks[j])
              if (p.landmark != q.landmark && dist_[p.landmark][q.landmark] < best) {
                best = dist_[p.landmark][q.landmark];
                a = p.landmark;
                sa = p.sector;
                b = q.landmark;
                sb = q.sector;
              }
      for (int k = 0; k < 2; ++k) {
        std::vector<double> da;
        geodesic_distances(rm_[k]->mesh, lm_[a][k], da, &blocked[k]);
        const Nonseparating_cycles<GT> ns(*rm_[k]);
        x[k] = RM::Mesh::null_vertex();
        for (Vertex v : rm_[k]->mesh.vertices()) {
          if (!ns.is_free(v) || label[k][std::size_t(rm_[k]->mesh.face(rm_[k]->mesh.halfedge(
                                    v)))] != region[k])
            continue;
          if (x[k] == RM::Mesh::null_vertex() || da[std::size_t(v)] < da[std::size_t(x[k])])
            x[k] = v;
        }
        if (x[k] == RM::Mesh::null_vertex())
          fail("the open region of mesh " + std::to_string(k + 1) + " has no interior vertex");
      }
    }
    if (a == npos || b == npos)
      fail("no landmark on the open region");
    const std::size_t xi = lm_.size();
    add_landmark(x[0], x[1], true);
    add_distance_row(xi);
    update_neighbours();

    // A -> X, arriving at X on the first side of the loop
    auto set_obstacles = [&](bool on) {
      for (int k = 0; k < 2; ++k) {
        tracer_[k]->clear_obstacles();
        if (on && handles >= 1)
          tracer_[k]->add_obstacle(Nonseparating_cycles<GT>::cycle_trace(loop[k]), false);
      }
    };
    std::array<Node_set, 2> side;
    set_obstacles(true);
    for (int k = 0; k < 2 && handles >= 1; ++k)
      side[k] = loop_side(k, loop[k], true);
    Candidate c1;
    bool ok = trace_pair(a, xi, c1, sa, npos, nullptr, handles >= 1 ? &side : nullptr);
    set_obstacles(false);
    if (!ok)
      fail("no path to the automatic landmark of a non-separating cycle");
    insert(c1, visitor);
    // X -> B, leaving X on the other side of the loop (closes the non-separating cycle)
    set_obstacles(true);
    for (int k = 0; k < 2 && handles >= 1; ++k)
      side[k] = loop_side(k, loop[k], false);
    Candidate c2;
    const std::size_t before = handles_done_;
    ok = trace_pair(xi, b, c2, npos, sb, handles >= 1 ? &side : nullptr, nullptr);
    set_obstacles(false);
    if (!ok)
      return; // X stays joined to A only; the next candidates or constructions go on
    insert(c2, visitor);
    CGAL_assertion(handles_done_ == before + 1);
    CGAL_USE(before);
  }

  // -----------------------------------------------------------------------------------------
  // automatic landmarks at region and patch centers
  // -----------------------------------------------------------------------------------------
  // the longest edge of mesh k between two faces of `region`, not on a path (Edge() if none)
  Edge longest_interior_edge(int k, const std::vector<std::size_t>& label,
                             std::size_t region) const {
    const auto& m = rm_[k]->mesh;
    Edge best = Edge();
    double best_l = -1;
    for (Edge e : m.edges()) {
      if (rm_[k]->e_path[e] != npos)
        continue;
      const Halfedge h = m.halfedge(e);
      if (m.is_border(h) || m.is_border(m.opposite(h)) ||
          label[std::size_t(m.face(h))] != region ||
          label[std::size_t(m.face(m.opposite(h)))] != region)
        continue;
      const double l = edge_length(k, h);
      if (l > best_l) {
        best_l = l;
        best = e;
      }
    }
    return best;
  }

  // an automatic landmark at the center of the largest non-triangular region (on both meshes),
  // with candidates to its corners; false if no such region has an interior vertex
  bool add_region_landmark() {
    const std::vector<std::vector<Corner>> walks = open_walks();
    std::array<std::vector<std::size_t>, 2> label;
    std::array<std::size_t, 2> count;
    std::array<std::vector<double>, 2> area;
    for (int k = 0; k < 2; ++k) {
      count[k] = label_patches(*rm_[k], label[k]);
      area[k] = patch_areas(*rm_[k], label[k], count[k]);
    }
    std::vector<std::pair<double, std::size_t>> order;
    std::vector<std::array<std::size_t, 2>> region(walks.size());
    for (std::size_t w = 0; w < walks.size(); ++w) {
      if (walks[w].size() <= 3)
        continue;
      bool ok = true;
      for (int k = 0; k < 2; ++k) {
        const Face f = face_of_corner(k, walks[w][0]);
        ok = ok && f != RM::Mesh::null_face();
        if (ok)
          region[w][k] = label[k][std::size_t(f)];
      }
      if (ok)
        order.emplace_back(-(area[0][region[w][0]] / (scale_[0] * scale_[0]) +
                             area[1][region[w][1]] / (scale_[1] * scale_[1])),
                           w);
    }
    std::sort(order.begin(), order.end());
    for (const auto& o : order) {
      const std::size_t w = o.second;
      std::array<Vertex, 2> c;
      std::array<Edge, 2> split;
      bool ok = true;
      for (int k = 0; k < 2; ++k) {
        c[k] = patch_center(*rm_[k], label[k], region[w][k]);
        split[k] = Edge();
        if (c[k] == RM::Mesh::null_vertex()) {
          // no interior vertex: a Steiner vertex at the midpoint of its longest interior edge
          split[k] = longest_interior_edge(k, label[k], region[w][k]);
          ok = ok && split[k] != Edge();
        }
      }
      if (!ok)
        continue;
      for (int k = 0; k < 2; ++k)
        if (c[k] == RM::Mesh::null_vertex())
          c[k] = rm_[k]->insert_midpoint(split[k]);
      const Vertex c0 = c[0], c1 = c[1];
      const std::size_t i = lm_.size();
      add_landmark(c0, c1, true);
      ++res_.statistics_.region_landmarks;
      add_distance_row(i);
      update_neighbours();
      std::set<std::size_t> done;
      for (const Corner& c : walks[w])
        if (done.insert(c.landmark).second)
          add_candidate(i, c.landmark, false, npos, c.sector);
      return true;
    }
    return false;
  }

  void add_patch_center_landmark() {
    std::array<std::vector<std::size_t>, 2> patch;
    std::array<std::size_t, 2> count;
    for (int k = 0; k < 2; ++k)
      count[k] = label_patches(*rm_[k], patch[k]);
    // match the patches of mesh 1 to those of mesh 0 by their boundary
    const std::vector<Patch_boundary> b0 =
        patch_boundaries(*rm_[0], res_.paths_, 0, patch[0], count[0]);
    const std::vector<Patch_boundary> b1 =
        patch_boundaries(*rm_[1], res_.paths_, 1, patch[1], count[1]);
    std::vector<std::size_t> match(count[0], npos);
    for (std::size_t i = 0; i < count[0]; ++i)
      for (std::size_t j = 0; j < count[1]; ++j)
        if (b0[i].valid && b1[j].valid && b0[i].darts == b1[j].darts)
          match[i] = j;
    std::array<std::vector<double>, 2> area;
    for (int k = 0; k < 2; ++k)
      area[k] = patch_areas(*rm_[k], patch[k], count[k]);
    std::size_t best = npos;
    double best_area = -1;
    std::array<Vertex, 2> centre;
    for (std::size_t i = 0; i < count[0]; ++i) {
      if (match[i] == npos)
        continue;
      const double a =
          area[0][i] / (scale_[0] * scale_[0]) + area[1][match[i]] / (scale_[1] * scale_[1]);
      if (a <= best_area)
        continue;
      const Vertex c0 = patch_center(*rm_[0], patch[0], i);
      const Vertex c1 = patch_center(*rm_[1], patch[1], match[i]);
      if (c0 == RM::Mesh::null_vertex() || c1 == RM::Mesh::null_vertex())
        continue;
      best = i;
      best_area = a;
      centre = {{c0, c1}};
    }
    if (best == npos)
      throw Cross_parameterization_error(Error_code::PARTITION_FAILED,
                                         "consistent partition: no patch has an interior vertex "
                                         "for an automatic landmark");
    const std::size_t i = lm_.size();
    add_landmark(centre[0], centre[1], true);
    add_distance_row(i);
    update_neighbours();
    for (std::size_t corner : b0[best].corners)
      add_candidate(i, corner, true);
  }

  // -----------------------------------------------------------------------------------------
  // patches and certificate
  // -----------------------------------------------------------------------------------------
  void extract_patches() {
    auto fail = [](const std::string& m) {
      throw Cross_parameterization_error(Error_code::PARTITION_FAILED,
                                         "consistent partition: " + m);
    };
    std::array<std::vector<std::size_t>, 2> comp;
    std::array<std::size_t, 2> count;
    std::array<std::vector<Patch_boundary>, 2> bnd;
    for (int k = 0; k < 2; ++k) {
      count[k] = label_patches(*rm_[k], comp[k]);
      bnd[k] = patch_boundaries(*rm_[k], res_.paths_, k, comp[k], count[k]);
    }
    const std::size_t expected = 2 * lm_.size() - 4 + 4 * std::size_t(genus_);
    if (count[0] != expected || count[1] != expected)
      fail("wrong number of patches");
    std::vector<std::size_t> match(count[0], npos);
    for (std::size_t i = 0; i < count[0]; ++i) {
      if (!bnd[0][i].valid)
        fail("a patch of mesh 1 is not bounded by three paths");
      for (std::size_t j = 0; j < count[1]; ++j)
        if (bnd[1][j].valid && bnd[0][i].darts == bnd[1][j].darts)
          match[i] = j;
      if (match[i] == npos)
        fail("the patch layouts of the two meshes differ");
    }
    std::vector<std::size_t> index_of_comp1(count[1], npos);
    for (std::size_t i = 0; i < count[0]; ++i)
      index_of_comp1[match[i]] = i;
    for (int k = 0; k < 2; ++k) {
      for (Face f : rm_[k]->mesh.faces()) {
        const std::size_t c = comp[k][std::size_t(f)];
        rm_[k]->f_patch[f] = k == 0 ? c : index_of_comp1[c];
      }
      for (std::size_t t = 0; t < expected; ++t)
        if (patch_euler_characteristic(*rm_[k], t) != 1)
          fail("a patch is not a topological disk");
    }
    res_.patches_.clear();
    for (std::size_t i = 0; i < count[0]; ++i) {
      typename Result::Patch t;
      for (int j = 0; j < 3; ++j) {
        t.corners[j] = bnd[0][i].corners[j];
        t.paths[j] = bnd[0][i].darts[j].first;
        t.forward[j] = bnd[0][i].darts[j].second;
      }
      res_.patches_.push_back(t);
    }
    for (std::size_t t = 0; t < res_.patches_.size(); ++t)
      for (int j = 0; j < 3; ++j) {
        auto& path = res_.paths_[res_.patches_[t].paths[j]];
        path.patches[res_.patches_[t].forward[j] ? 0 : 1] = t;
      }
    for (auto& t : res_.patches_)
      for (int j = 0; j < 3; ++j) {
        const auto& path = res_.paths_[t.paths[j]];
        t.neighbours[j] = path.patches[t.forward[j] ? 1 : 0];
      }
  }
};

} // namespace internal
} // namespace Surface_mesh_cross_parameterization
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_CROSS_PARAMETERIZATION_INTERNAL_CONSISTENT_PARTITIONER_H
