// Copyright (c) 2026 The Advancing_front_meshing project.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s): The Advancing_front_meshing team

#ifndef CGAL_SURFACE_MESH_CROSS_PARAMETERIZATION_INTERNAL_CONSISTENT_PARTITIONER_H
#define CGAL_SURFACE_MESH_CROSS_PARAMETERIZATION_INTERNAL_CONSISTENT_PARTITIONER_H

#include <CGAL/Surface_mesh_cross_parameterization/Consistent_partition.h>
#include <CGAL/Surface_mesh_cross_parameterization/internal/Input_mesh.h>
#include <CGAL/Surface_mesh_cross_parameterization/internal/Landmark_geodesics.h>
#include <CGAL/Surface_mesh_cross_parameterization/internal/Patch_layout.h>
#include <CGAL/Surface_mesh_cross_parameterization/internal/Path_tracer.h>
#include <CGAL/Surface_mesh_cross_parameterization/internal/Refined_mesh.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <functional>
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

// The consistent partitioning of Section 3.3 for genus-0 meshes (closed, or with boundaries:
// set_up_boundaries() and remove_boundary_centers(), Section 3.3.4), one method per phase:
// set_up (checks and copies), farthest_point_landmarks and add_distance_row (landmark
// distances), spanning_tree, completion, add_patch_center_landmark (automatic landmarks)
// and extract_patches (with the certificate).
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
  typedef typename GT::Point_3 Point_3;
  typedef Input_mesh<TriangleMesh, Point_3> Input;

  Consistent_partitioner(Result& r, const Partition_parameters& p) : res_(r), prm_(p) {}

  template <class VPM1, class VPM2, class LandmarkRange, class Visitor>
  void run(const TriangleMesh& tm1, const TriangleMesh& tm2, VPM1 vpm1, VPM2 vpm2,
           const LandmarkRange& landmarks, Visitor& visitor) {
    const auto t0 = std::chrono::steady_clock::now();
    visitor.start_phase(Phase::INPUT_CHECK);
    set_up(tm1, tm2, vpm1, vpm2, landmarks);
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

  // -----------------------------------------------------------------------------------------
  // set-up
  // -----------------------------------------------------------------------------------------
  template <class VPM1, class VPM2, class LandmarkRange>
  void set_up(const TriangleMesh& tm1, const TriangleMesh& tm2, VPM1 vpm1, VPM2 vpm2,
              const LandmarkRange& landmarks) {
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
    if (in1.genus != 0)
      throw Cross_parameterization_error(Error_code::UNSUPPORTED_TOPOLOGY,
                                         "the meshes have genus " + std::to_string(in1.genus) +
                                             "; this version handles genus 0 only");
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
    if (in1.boundary_loops > 0)
      set_up_boundaries();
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
        v[k] = farthest_vertex(rm_[k]->mesh, sources, rm_[k]->v_landmark);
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
  void insert_fixed(std::size_t a, std::size_t b, const std::array<std::vector<Halfedge>, 2>& hs) {
    const std::size_t p = res_.paths_.size();
    typename Result::Path path;
    path.source = a;
    path.target = b;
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
        throw Cross_parameterization_error(Error_code::PARTITION_FAILED,
                                           "consistent partition: the boundary paths around "
                                           "landmark " +
                                               std::to_string(e) +
                                               " are not in the same order on both meshes");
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
  std::size_t expected_paths() const { return lm_.size() >= 3 ? 3 * lm_.size() - 6 : 0; }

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

  // traces the pair (a,b) on both meshes with corresponding sectors (Section 3.3.1)
  bool trace_pair(std::size_t a, std::size_t b, Candidate& c) {
    ++res_.statistics_.candidates_traced;
    c = Candidate();
    c.a = a;
    c.b = b;
    Node_set any;
    Trace t0, t1;
    if (!tracer_[0]->trace(lm_[a][0], lm_[b][0], any, any, t0) ||
        !tracer_[1]->trace(lm_[a][1], lm_[b][1], any, any, t1))
      return false;
    if (same_sectors(t0, t1)) {
      c.t = {{t0, t1}};
    } else {
      ++res_.statistics_.sector_conflicts;
      Trace u0, u1;
      const bool ok1 = tracer_[1]->trace(lm_[a][1], lm_[b][1], sector_set(1, a, t0.source_sector),
                                         sector_set(1, b, t0.target_sector), u1) &&
                       same_sectors(t0, u1);
      const bool ok0 = tracer_[0]->trace(lm_[a][0], lm_[b][0], sector_set(0, a, t1.source_sector),
                                         sector_set(0, b, t1.target_sector), u0) &&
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
    if (find(a) == find(b) && !cycle_is_consistent(c))
      return false;
    c.cost = cost_of(c);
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
      if (w[j].landmark == c.b && w[j].sector == c.t[0].target_sector)
        return j >= 2 && w.size() - j >= 2;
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

  void add_candidate(std::size_t a, std::size_t b, bool tree_phase) {
    if (is_center_[a] || is_center_[b])
      return; // complete by construction (its regions are the hole triangles)
    Candidate c;
    if (!trace_pair(a, b, c))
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
                           (find(c.a) != find(c.b) || cycle_is_consistent(c));
        if (valid) {
          ++res_.statistics_.candidates_revalidated;
          // the network changed: the side test must be made again
          c.sides_evaluated = false;
          c.penalized = false;
          c.offender = npos;
        } else {
          Candidate fresh;
          if (!trace_pair(c.a, c.b, fresh))
            continue; // no valid path now: dropped (the completion re-seeds from the regions)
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
    bool reseeded = false;
    while (res_.paths_.size() < expected_paths()) {
      const std::size_t id = pop_valid(
          false, [&](const Candidate& c) { return !is_connected(c.a, c.b); }, [&](std::size_t) {});
      if (id == npos) {
        if (reseeded)
          throw Cross_parameterization_error(Error_code::PARTITION_FAILED,
                                             "consistent partition: no valid path left to "
                                             "split a non-triangular region");
        reseeded = true;
        seed_from_regions();
        continue;
      }
      reseeded = false;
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
  // automatic landmarks at patch centers
  // -----------------------------------------------------------------------------------------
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
    const std::size_t expected = 2 * lm_.size() - 4;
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
