// Copyright (c) 2026 The Advancing_front_meshing project.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s): The Advancing_front_meshing team

#ifndef CGAL_ADVANCING_FRONT_MESHING_INTERNAL_GUIDANCE_EVALUATION_TREE_H
#define CGAL_ADVANCING_FRONT_MESHING_INTERNAL_GUIDANCE_EVALUATION_TREE_H

#include <CGAL/assertions.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

namespace CGAL {
namespace Advancing_front_meshing {
namespace internal {

/// A guidance-field sample as the evaluation structures see it: position and `w = l / eta`,
/// the value of the sample's cone at its apex.
struct Guidance_weighted_point {
  double p[3];
  double w;
};

// Static 3D kd-tree answering  min_i  slope * |q - p_i| + w_i  (eq. 4.12 before clamping).
//
// Why not CGAL::Orthogonal_incremental_neighbor_search (the reference's ordered traversal,
// Fig. 4.18, stopped once (1 - 1/eta) d + l_min/eta >= best)? Each node here stores the smallest
// w of its subtree, so the lower bound of a node is  slope * dist(q, box) + min_w(node)  instead
// of  slope * dist(q, box) + min_w(all samples); the traversal is a depth-first branch-and-bound
// visiting the child with the smaller bound first, with a fixed-size stack (no allocation,
// thread-safe). Measured (bench_guidance.cpp, for benchmark/.../Performance/; g++ 12 -O2
// -frounding-math, Epick, CPU time on one core of a shared 2-core AMD EPYC VM; 100K samples on a
// torus, kappa = 1/r with 20% noise, with or without 5 curvature bumps of amplitude 60; rho = 0.3,
// eta = 1.3; 1M queries near the surface, in random order / sorted along a Morton curve):
//                               CGAL incremental        this tree
//   no bumps, 100K untrimmed     4.99 / 4.40 us          0.75 / 0.40 us
//   no bumps,  34K trimmed       3.43 / 2.89 us          0.53 / 0.29 us
//   bumps,    100K untrimmed      244 /  226 us          1.63 / 0.75 us
//   bumps,     32K trimmed         80 /   78 us          1.11 / 0.51 us
// (CGAL's stop criterion uses the global l_min, which is tiny with the bumps; CGAL timed on
// 100K of the queries in that case). Both give bit-identical values, so this tree is kept.
//
// Exactness: the node bound is computed with the same operation order as the value of a
// sample (per-axis gap squared, summed x, y, z, sqrt, times slope, plus w). Rounding is monotone,
// so the computed bound never exceeds the computed value of any sample below the node and the
// result is bit-identical to a linear scan with the same formula.
class Guidance_evaluation_tree {
public:
  static constexpr int leaf_size = 8;

  Guidance_evaluation_tree() = default;

  void clear() {
    nodes_.clear();
    pts_.clear();
  }

  bool empty() const { return pts_.empty(); }
  std::size_t size() const { return pts_.size(); }

  /// builds the tree over `pts` (taken by value and reordered); `slope = 1 - 1/eta`.
  void build(std::vector<Guidance_weighted_point> pts, double slope) {
    slope_ = slope;
    pts_ = std::move(pts);
    nodes_.clear();
    if (pts_.empty())
      return;
    nodes_.reserve(2 * (pts_.size() / leaf_size + 1));
    max_depth_ = 0;
    build_rec(0, static_cast<std::int32_t>(pts_.size()), 0);
    CGAL_assertion(max_depth_ < stack_capacity);
  }

  /// min_i slope*|q-p_i| + w_i over all points, +infinity if the tree is empty.
  double min_value(const double q[3]) const {
    double best = std::numeric_limits<double>::infinity();
    if (nodes_.empty())
      return best;
    struct Item {
      std::int32_t node;
      double bound;
    };
    Item stack[stack_capacity];
    int top = 0;
    stack[top++] = Item{0, bound(nodes_[0], q)};
    while (top > 0) {
      const Item it = stack[--top];
      if (it.bound >= best)
        continue;
      std::int32_t ni = it.node;
      for (;;) {
        const Node& n = nodes_[ni];
        if (n.second < 0) { // leaf
          const Guidance_weighted_point* p = pts_.data() + n.first;
          const Guidance_weighted_point* e = p - n.second;
          for (; p != e; ++p) {
            const double dx = p->p[0] - q[0], dy = p->p[1] - q[1], dz = p->p[2] - q[2];
            best = (std::min)(best, slope_ * std::sqrt(dx * dx + dy * dy + dz * dz) + p->w);
          }
          break;
        }
        std::int32_t c_near = ni + 1, c_far = n.second;
        double bn = bound(nodes_[c_near], q), bf = bound(nodes_[c_far], q);
        if (bf < bn) {
          std::swap(c_near, c_far);
          std::swap(bn, bf);
        }
        if (bf < best)
          stack[top++] = Item{c_far, bf};
        if (bn >= best)
          break;
        ni = c_near;
      }
    }
    return best;
  }

private:
  static constexpr int stack_capacity = 96;

  // Preorder layout: the left child of node i is i+1. `second` is the right child for an
  // inner node and minus the point count for a leaf; `first` is the first point of a leaf.
  struct Node {
    double lo[3], hi[3];
    double min_w;
    std::int32_t first, second;
  };

  double bound(const Node& n, const double q[3]) const {
    double d2 = 0;
    for (int k = 0; k < 3; ++k) {
      const double t = (std::max)((std::max)(n.lo[k] - q[k], q[k] - n.hi[k]), 0.);
      d2 += t * t;
    }
    return slope_ * std::sqrt(d2) + n.min_w;
  }

  std::int32_t build_rec(std::int32_t begin, std::int32_t end, int depth) {
    max_depth_ = (std::max)(max_depth_, depth);
    const std::int32_t id = static_cast<std::int32_t>(nodes_.size());
    nodes_.push_back(Node());
    Node n;
    n.min_w = std::numeric_limits<double>::infinity();
    double max_w = -std::numeric_limits<double>::infinity();
    for (int k = 0; k < 3; ++k) {
      n.lo[k] = std::numeric_limits<double>::infinity();
      n.hi[k] = -std::numeric_limits<double>::infinity();
    }
    for (std::int32_t i = begin; i < end; ++i) {
      const Guidance_weighted_point& p = pts_[i];
      for (int k = 0; k < 3; ++k) {
        n.lo[k] = (std::min)(n.lo[k], p.p[k]);
        n.hi[k] = (std::max)(n.hi[k], p.p[k]);
      }
      n.min_w = (std::min)(n.min_w, p.w);
      max_w = (std::max)(max_w, p.w);
    }
    if (end - begin <= leaf_size) {
      n.first = begin;
      n.second = -(end - begin);
      nodes_[id] = n;
      return id;
    }
    // Split at the median of the largest extent among x, y, z and w / slope (a difference of w
    // is worth that distance in space); splitting along w makes min_w bounds tighter where
    // nearby samples have very different sizes (about 8% faster queries on the benchmark
    // described above).
    int axis = 0;
    for (int k = 1; k < 3; ++k)
      if (n.hi[k] - n.lo[k] > n.hi[axis] - n.lo[axis])
        axis = k;
    if ((max_w - n.min_w) / slope_ > n.hi[axis] - n.lo[axis]) // false for nan (inf - inf)
      axis = 3;
    const std::int32_t mid = begin + (end - begin) / 2;
    std::nth_element(pts_.begin() + begin, pts_.begin() + mid, pts_.begin() + end,
                     [axis](const Guidance_weighted_point& a, const Guidance_weighted_point& b) {
                       return axis < 3 ? a.p[axis] < b.p[axis] : a.w < b.w;
                     });
    n.first = -1;
    build_rec(begin, mid, depth + 1);
    n.second = build_rec(mid, end, depth + 1);
    nodes_[id] = n;
    return id;
  }

  std::vector<Node> nodes_;
  std::vector<Guidance_weighted_point> pts_;
  double slope_ = 0;
  int max_depth_ = 0;
};

} // namespace internal
} // namespace Advancing_front_meshing
} // namespace CGAL

#endif // CGAL_ADVANCING_FRONT_MESHING_INTERNAL_GUIDANCE_EVALUATION_TREE_H
