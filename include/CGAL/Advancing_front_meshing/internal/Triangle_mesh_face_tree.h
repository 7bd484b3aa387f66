// Copyright (c) 2026 The Advancing_front_meshing project.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s): The Advancing_front_meshing team

#ifndef CGAL_ADVANCING_FRONT_MESHING_INTERNAL_TRIANGLE_MESH_FACE_TREE_H
#define CGAL_ADVANCING_FRONT_MESHING_INTERNAL_TRIANGLE_MESH_FACE_TREE_H

// A compact bounding-volume hierarchy over the faces of a triangle mesh, for the two queries of
// `Triangle_mesh_surface`: the closest point (best-first branch and bound) and the ring
// intersection (a traversal with a caller-supplied box test).
//
// Why not CGAL::AABB_tree? Its memory. Measured on a 1.2M-face mesh (bunny00 split 1-to-4
// twice; input Surface_mesh 76 MB): the tree over `AABB_primitive`s with face indices (64-byte
// node per face, plus the primitives) and its k-d tree for accelerated distance queries took
// 174 MB after construction and 303 MB at the peak of its construction, together with the
// 72-byte `Triangle_3` per face it was built over (87 MB); this tree takes 19 MB (a 32-byte
// node per 2 faces) and 34 MB more at the peak of its construction, and the faces are not
// copied (the tree sorts the caller's vertex-index triples in place, leaves are contiguous
// ranges). The query results are the same up to ties between equidistant faces: the closest
// point of a face is computed by the caller (with the kernel's `Construct_projected_point_3`,
// as AABB_traits does), and the ring traversal visits a superset of the faces whose boxes meet
// the ring.
//
// Boxes are stored in float, rounded outwards (each float box contains the double box of its
// faces), so pruning is conservative.

#include <CGAL/Advancing_front_meshing/internal/float_bounds.h>
#include <CGAL/number_utils.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <vector>

namespace CGAL {
namespace Advancing_front_meshing {
namespace internal {

class Triangle_mesh_face_tree {
public:
  typedef std::array<std::uint32_t, 3> Face;

  // Preorder layout: the left child of an inner node i is i + 1, its right child `index`. A leaf
  // has `count` > 0 faces starting at face `index` (in the reordered face array).
  struct Node {
    float lo[3], hi[3];
    std::uint32_t index, count;
  };

  static constexpr std::uint32_t leaf_size = 8;

  std::size_t number_of_nodes() const { return nodes_.size(); }
  std::size_t memory_bytes() const { return nodes_.capacity() * sizeof(Node); }
  void clear() { std::vector<Node>().swap(nodes_); }

  // Builds the tree over `faces` (indices into `points`, whose elements have x(), y(), z()
  // convertible with CGAL::to_double) and reorders `faces` so that each leaf is a contiguous
  // range. Splits at the median of the face centroids along the longest extent of the
  // centroids' box.
  template <class PointVector>
  void build(const PointVector& points, std::vector<Face>& faces) {
    clear();
    const std::size_t n = faces.size();
    if (n == 0)
      return;
    std::vector<Item> items(n);
    for (std::size_t f = 0; f < n; ++f) {
      double c[3] = {0, 0, 0};
      for (std::uint32_t v : faces[f]) {
        c[0] += CGAL::to_double(points[v].x());
        c[1] += CGAL::to_double(points[v].y());
        c[2] += CGAL::to_double(points[v].z());
      }
      for (int k = 0; k < 3; ++k)
        items[f].c[k] = static_cast<float>(c[k] / 3);
      items[f].face = static_cast<std::uint32_t>(f);
    }
    nodes_.reserve(2 * ((n + leaf_size - 1) / leaf_size) - 1); // exactly: 2 * leaves - 1
    build_rec(items, 0, static_cast<std::uint32_t>(n));
    // reorder the faces in leaf order in place (position i receives face items[i].face; the
    // high bit of `face` marks the positions done), then compute the boxes bottom-up
    const std::uint32_t done = std::uint32_t(1) << 31; // n < 2^31 (checked by the builder)
    for (std::size_t i = 0; i < n; ++i) {
      if (items[i].face & done)
        continue;
      const Face tmp = faces[i];
      std::size_t j = i;
      for (;;) {
        const std::size_t k = items[j].face;
        items[j].face |= done;
        if (k == i) {
          faces[j] = tmp;
          break;
        }
        faces[j] = faces[k];
        j = k;
      }
    }
    std::vector<Item>().swap(items);
    compute_box(points, faces, 0);
  }

  // Calls `visit(f)` for every face of every leaf whose box passes `box_test(lo, hi)` (double
  // arrays of 3) along with all its ancestors.
  template <class BoxTest, class FaceVisitor>
  void traverse(const BoxTest& box_test, FaceVisitor&& visit) const {
    if (nodes_.empty())
      return;
    std::uint32_t stack[stack_capacity];
    int top = 0;
    stack[top++] = 0;
    while (top > 0) {
      const std::uint32_t i = stack[--top];
      const Node& n = nodes_[i];
      double lo[3], hi[3];
      box(n, lo, hi);
      if (!box_test(lo, hi))
        continue;
      if (n.count > 0) {
        for (std::uint32_t f = n.index; f < n.index + n.count; ++f)
          visit(f);
      } else {
        stack[top++] = n.index;
        stack[top++] = i + 1;
      }
    }
  }

  // Best-first search of the smallest squared distance from `q`: `visit(f)` computes the
  // squared distance of face f (keeping the closest point if it wants) and returns the smallest
  // squared distance found so far. Faces in boxes farther than that are not visited.
  template <class FaceVisitor>
  void nearest(const double q[3], FaceVisitor&& visit) const {
    if (nodes_.empty())
      return;
    struct Item {
      std::uint32_t node;
      double d2;
    };
    Item stack[stack_capacity];
    int top = 0;
    double best = std::numeric_limits<double>::infinity();
    stack[top++] = Item{0, box_distance2(nodes_[0], q)};
    while (top > 0) {
      const Item it = stack[--top];
      if (!(it.d2 < best))
        continue;
      std::uint32_t i = it.node;
      for (;;) {
        const Node& n = nodes_[i];
        if (n.count > 0) {
          for (std::uint32_t f = n.index; f < n.index + n.count; ++f)
            best = visit(f);
          break;
        }
        std::uint32_t c_near = i + 1, c_far = n.index;
        double d_near = box_distance2(nodes_[c_near], q), d_far = box_distance2(nodes_[c_far], q);
        if (d_far < d_near) {
          std::swap(c_near, c_far);
          std::swap(d_near, d_far);
        }
        if (d_far < best)
          stack[top++] = Item{c_far, d_far};
        if (!(d_near < best))
          break;
        i = c_near;
      }
    }
  }

private:
  // depth <= ceil(log2(2^32 / leaf_size)) + 1 with median splits; one stack entry per level
  static constexpr int stack_capacity = 64;

  struct Item {
    float c[3];
    std::uint32_t face;
  };

  static void box(const Node& n, double lo[3], double hi[3]) {
    for (int k = 0; k < 3; ++k) {
      lo[k] = n.lo[k];
      hi[k] = n.hi[k];
    }
  }

  static double box_distance2(const Node& n, const double q[3]) {
    double d2 = 0;
    for (int k = 0; k < 3; ++k) {
      const double t = (std::max)((std::max)(double(n.lo[k]) - q[k], q[k] - double(n.hi[k])), 0.);
      d2 += t * t;
    }
    return d2;
  }

  std::uint32_t build_rec(std::vector<Item>& items, std::uint32_t begin, std::uint32_t end) {
    const std::uint32_t id = static_cast<std::uint32_t>(nodes_.size());
    nodes_.push_back(Node());
    if (end - begin <= leaf_size) {
      nodes_[id].index = begin;
      nodes_[id].count = end - begin;
      return id;
    }
    float lo[3], hi[3];
    for (int k = 0; k < 3; ++k) {
      lo[k] = std::numeric_limits<float>::infinity();
      hi[k] = -std::numeric_limits<float>::infinity();
    }
    for (std::uint32_t i = begin; i < end; ++i)
      for (int k = 0; k < 3; ++k) {
        lo[k] = (std::min)(lo[k], items[i].c[k]);
        hi[k] = (std::max)(hi[k], items[i].c[k]);
      }
    int axis = 0;
    for (int k = 1; k < 3; ++k)
      if (hi[k] - lo[k] > hi[axis] - lo[axis])
        axis = k;
    // the left child gets half of the leaves (rounded up), all full: ceil(n / leaf_size) leaves
    const std::uint32_t leaves = (end - begin + leaf_size - 1) / leaf_size;
    const std::uint32_t mid = begin + (leaves + 1) / 2 * leaf_size;
    std::nth_element(items.begin() + begin, items.begin() + mid, items.begin() + end,
                     [axis](const Item& a, const Item& b) {
                       if (a.c[axis] != b.c[axis])
                         return a.c[axis] < b.c[axis];
                       return a.face < b.face; // deterministic order of equal keys
                     });
    build_rec(items, begin, mid);
    const std::uint32_t right = build_rec(items, mid, end);
    nodes_[id].index = right;
    nodes_[id].count = 0;
    return id;
  }

  template <class PointVector>
  void compute_box(const PointVector& points, const std::vector<Face>& faces, std::uint32_t i) {
    // iterative post-order would avoid the recursion; the depth is only ~log2(n)
    Node& n = nodes_[i];
    if (n.count > 0) {
      double lo[3], hi[3];
      for (int k = 0; k < 3; ++k) {
        lo[k] = std::numeric_limits<double>::infinity();
        hi[k] = -std::numeric_limits<double>::infinity();
      }
      for (std::uint32_t f = n.index; f < n.index + n.count; ++f)
        for (std::uint32_t v : faces[f]) {
          const double x[3] = {CGAL::to_double(points[v].x()), CGAL::to_double(points[v].y()),
                               CGAL::to_double(points[v].z())};
          for (int k = 0; k < 3; ++k) {
            lo[k] = (std::min)(lo[k], x[k]);
            hi[k] = (std::max)(hi[k], x[k]);
          }
        }
      for (int k = 0; k < 3; ++k) {
        n.lo[k] = float_round_down(lo[k]);
        n.hi[k] = float_round_up(hi[k]);
      }
      return;
    }
    const std::uint32_t l = i + 1, r = n.index;
    compute_box(points, faces, l);
    compute_box(points, faces, r);
    Node& m = nodes_[i];
    for (int k = 0; k < 3; ++k) {
      m.lo[k] = (std::min)(nodes_[l].lo[k], nodes_[r].lo[k]);
      m.hi[k] = (std::max)(nodes_[l].hi[k], nodes_[r].hi[k]);
    }
  }

  std::vector<Node> nodes_;
};

} // namespace internal
} // namespace Advancing_front_meshing
} // namespace CGAL

#endif // CGAL_ADVANCING_FRONT_MESHING_INTERNAL_TRIANGLE_MESH_FACE_TREE_H
