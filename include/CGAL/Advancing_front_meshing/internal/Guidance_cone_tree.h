// Copyright (c) 2026 The Advancing_front_meshing project.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s): The Advancing_front_meshing team

#ifndef CGAL_ADVANCING_FRONT_MESHING_INTERNAL_GUIDANCE_CONE_TREE_H
#define CGAL_ADVANCING_FRONT_MESHING_INTERNAL_GUIDANCE_CONE_TREE_H

#include <CGAL/assertions.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numeric>
#include <vector>

namespace CGAL {
namespace Advancing_front_meshing {
namespace internal {

// Trimming of the guidance field (Section 4.3.3, Fig. 4.11 of the reference).
//
// Sample i (position s_i, ideal size l_i) dominates sample j iff
//     l_j >= l_i + (eta - 1) * |s_i - s_j|,
// i.e. iff (s_j, l_j) lies in the 4D cone with apex (s_i, l_i), axis +l and slope eta - 1.
// (Dominance means g_i(x) <= g_j(x) for all x, with g_i(x) = (1 - 1/eta)|x - s_i| + l_i/eta.
// By the triangle inequality |x - s_i| <= |x - s_j| + |s_i - s_j|, with equality at x = s_j,
// so max_x (g_i(x) - g_j(x)) = (1 - 1/eta)|s_i - s_j| + (l_i - l_j)/eta; this is <= 0 iff
// l_j >= l_i + eta(1 - 1/eta)|s_i - s_j| = l_i + (eta - 1)|s_i - s_j|.)
//
// The samples are stored in a static kd-tree over (x, y, z, l). Samples are processed by
// increasing l (a sample is never dominated by one with a larger l, except by an exact
// duplicate of itself, which is then processed later and already marked); each unmarked
// sample marks all samples inside its cone, except itself. Every node keeps the number of its
// unmarked samples so that fully marked subtrees are pruned from later queries; a node whose box
// lies inside the cone is marked at once, a node whose box misses the cone is skipped.
// CGAL's Kd_tree cannot do this (no per-node state, no way to prune marked subtrees), hence
// this small dedicated tree.
//
// Rounding: the box tests use the same operation order as the point test; since rounding is
// monotone, "box inside cone" implies the point test for each of its points and "box misses
// the cone" implies its failure, so the result is exactly the set of samples dominated (by the
// floating-point point test) by some unmarked sample, and the survivors are pairwise
// non-dominated under the same test.
//
// Memory: the samples are not copied. `trim()` permutes the caller's vector in place into the
// tree's order (the tree reads them through `ToSample`), then compacts it to the survivors in
// their original order; besides the vector it needs about 24 bytes per sample (input order,
// nodes, marks, processing order).
struct Guidance_cone_sample {
  double p[3];
  double l;
};

// `T` is the element type of the sample vector, `ToSample` a function object giving the
// `Guidance_cone_sample` of a `T`.
template <class T, class ToSample>
class Guidance_cone_tree {
public:
  typedef Guidance_cone_sample Sample;

  /// Removes from `samples` those that do not survive trimming; the others keep their relative
  /// order. `e1 = eta - 1`.
  static void trim(std::vector<T>& samples, const ToSample& to_sample, double e1) {
    Guidance_cone_tree t(samples, to_sample, e1);
    t.run();
  }

private:
  static constexpr int leaf_size = 8;

  struct Node {
    double lo[3], hi[3];
    double lmin, lmax;
    std::uint32_t begin, end; // range in tree order
    std::int32_t left, right; // -1 for leaves
    std::uint32_t unmarked;
  };

  Guidance_cone_tree(std::vector<T>& samples, const ToSample& to_sample, double e1)
      : e1_(e1), v_(samples), to_sample_(to_sample) {
    const std::size_t n = samples.size();
    order_.resize(n);
    std::iota(order_.begin(), order_.end(), std::uint32_t(0));
    if (n > 0) {
      nodes_.reserve(2 * ((n + leaf_size - 1) / leaf_size) - 1); // exactly: 2 * leaves - 1
      build_rec(0, static_cast<std::uint32_t>(n));
    }
    // permute the samples into tree order in place: position i receives sample order_[i]
    std::vector<bool> done(n, false);
    for (std::size_t i = 0; i < n; ++i) {
      if (done[i])
        continue;
      T tmp = std::move(v_[i]);
      std::size_t j = i;
      for (;;) {
        done[j] = true;
        const std::size_t k = order_[j];
        if (k == i) {
          v_[j] = std::move(tmp);
          break;
        }
        v_[j] = std::move(v_[k]);
        j = k;
      }
    }
    marked_.assign(n, 0);
  }

  Sample sample(std::size_t pos) const { return to_sample_(v_[pos]); }

  void run() {
    const std::size_t n = v_.size();
    {
      // process by increasing l; ties by input index, so that of several equal samples the first
      // one given is kept
      std::vector<std::uint32_t> by_l(n);
      std::iota(by_l.begin(), by_l.end(), std::uint32_t(0));
      std::sort(by_l.begin(), by_l.end(), [this](std::uint32_t a, std::uint32_t b) {
        const double la = sample(a).l, lb = sample(b).l;
        if (la != lb)
          return la < lb;
        return order_[a] < order_[b];
      });
      for (std::uint32_t pos : by_l) {
        if (marked_[pos])
          continue;
        if (nodes_[0].unmarked <= 1)
          break; // only this sample is left
        mark(0, sample(pos), pos);
      }
    }
    std::vector<Node>().swap(nodes_);
    // the survivors, in input order
    std::vector<std::uint32_t> kept;
    for (std::size_t i = 0; i < n; ++i)
      if (!marked_[i])
        kept.push_back(static_cast<std::uint32_t>(i));
    std::sort(kept.begin(), kept.end(),
              [this](std::uint32_t a, std::uint32_t b) { return order_[a] < order_[b]; });
    std::vector<T> result;
    result.reserve(kept.size());
    for (std::uint32_t pos : kept)
      result.push_back(std::move(v_[pos]));
    v_.swap(result);
  }

  // number of samples newly marked below node `ni` by the cone of `apex` (tree position `self`)
  std::uint32_t mark(std::int32_t ni, const Sample& apex, std::uint32_t self) {
    Node& n = nodes_[ni];
    if (n.unmarked == 0)
      return 0;
    double dmin2 = 0, dmax2 = 0;
    for (int k = 0; k < 3; ++k) {
      const double a = apex.p[k] - n.lo[k], b = n.hi[k] - apex.p[k];
      // a, b are the (signed) distances to the two slabs; gap = max(-a, -b, 0), span = max(|a|,|b|)
      double gap = 0;
      if (a < 0)
        gap = -a;
      else if (b < 0)
        gap = -b;
      dmin2 += gap * gap;
      const double span = (std::max)(std::abs(a), std::abs(b));
      dmax2 += span * span;
    }
    if (n.lmax < apex.l + e1_ * std::sqrt(dmin2))
      return 0; // box misses the cone
    std::uint32_t count = 0;
    if (n.lmin >= apex.l + e1_ * std::sqrt(dmax2)) { // box inside the cone
      for (std::uint32_t i = n.begin; i < n.end; ++i)
        if (!marked_[i] && i != self) {
          marked_[i] = 1;
          ++count;
        }
    } else if (n.left < 0) {
      for (std::uint32_t i = n.begin; i < n.end; ++i) {
        if (marked_[i] || i == self)
          continue;
        const Sample s = sample(i);
        const double dx = s.p[0] - apex.p[0], dy = s.p[1] - apex.p[1], dz = s.p[2] - apex.p[2];
        if (s.l >= apex.l + e1_ * std::sqrt(dx * dx + dy * dy + dz * dz)) {
          marked_[i] = 1;
          ++count;
        }
      }
    } else {
      const std::int32_t l = n.left, r = n.right;
      count = mark(l, apex, self);
      count += mark(r, apex, self);
    }
    nodes_[ni].unmarked -= count;
    return count;
  }

  // (before the permutation: the samples are read through order_)
  std::int32_t build_rec(std::uint32_t begin, std::uint32_t end) {
    const std::vector<T>& s = v_;
    const ToSample& f = to_sample_;
    Node n;
    for (int k = 0; k < 3; ++k) {
      n.lo[k] = std::numeric_limits<double>::infinity();
      n.hi[k] = -std::numeric_limits<double>::infinity();
    }
    n.lmin = std::numeric_limits<double>::infinity();
    n.lmax = -std::numeric_limits<double>::infinity();
    for (std::uint32_t i = begin; i < end; ++i) {
      const Sample p = f(s[order_[i]]);
      for (int k = 0; k < 3; ++k) {
        n.lo[k] = (std::min)(n.lo[k], p.p[k]);
        n.hi[k] = (std::max)(n.hi[k], p.p[k]);
      }
      n.lmin = (std::min)(n.lmin, p.l);
      n.lmax = (std::max)(n.lmax, p.l);
    }
    n.begin = begin;
    n.end = end;
    n.unmarked = end - begin;
    n.left = n.right = -1;
    const std::int32_t id = static_cast<std::int32_t>(nodes_.size());
    nodes_.push_back(n);
    if (end - begin <= leaf_size)
      return id;
    // split dimension: largest extent, the l extent measured in length units along the cone
    // (a difference dl in l corresponds to a distance dl / (eta - 1) in space)
    int axis = 0;
    double ext = n.hi[0] - n.lo[0];
    for (int k = 1; k < 3; ++k)
      if (n.hi[k] - n.lo[k] > ext) {
        ext = n.hi[k] - n.lo[k];
        axis = k;
      }
    const double lext = n.lmax - n.lmin; // may be inf - inf = nan: then never chosen
    if (lext / e1_ > ext)
      axis = 3;
    // the left child gets half of the leaves (rounded up), all full: ceil(n / leaf_size) leaves
    // (the result does not depend on the tree's shape, only the speed and the memory do)
    const std::uint32_t leaves = (end - begin + leaf_size - 1) / leaf_size;
    const std::uint32_t mid = begin + (leaves + 1) / 2 * leaf_size;
    std::nth_element(order_.begin() + begin, order_.begin() + mid, order_.begin() + end,
                     [&s, &f, axis](std::uint32_t a, std::uint32_t b) {
                       const Sample sa = f(s[a]), sb = f(s[b]);
                       const double va = axis < 3 ? sa.p[axis] : sa.l;
                       const double vb = axis < 3 ? sb.p[axis] : sb.l;
                       return va < vb;
                     });
    const std::int32_t l = build_rec(begin, mid);
    const std::int32_t r = build_rec(mid, end);
    nodes_[id].left = l;
    nodes_[id].right = r;
    return id;
  }

  double e1_;
  std::vector<T>& v_; // the samples, in tree order after the constructor
  ToSample to_sample_;
  std::vector<std::uint32_t> order_; // tree position -> input index
  std::vector<Node> nodes_;
  std::vector<unsigned char> marked_;
};

} // namespace internal
} // namespace Advancing_front_meshing
} // namespace CGAL

#endif // CGAL_ADVANCING_FRONT_MESHING_INTERNAL_GUIDANCE_CONE_TREE_H
