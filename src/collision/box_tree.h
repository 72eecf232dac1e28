// A bounding-volume tree over the static geoms' world-aligned boxes, for the broad phase: which
// static geoms can a sphere touch? A moving link in the paper's scenes is near 0-2 of the 20-40
// static geoms, so testing its sphere against every box in a loop would spend most of
// a configuration check on pairs that are nowhere near each other.
//
// Exactness: a node's box is the union (min / max, no rounding) of its children's, so a sphere
// that passes a leaf's test passes every test above it in floating point too (clamping is exact
// and the squared distance only shrinks). A query reports every box the sphere touches, as the
// loop over all boxes would, in a different order.
#pragma once

#include <vector>

#include "common/pose.h"

namespace jist {

class BoxTree {
 public:
  BoxTree() = default;
  /// Boxes [lower[k], upper[k]] with ids[k]; every box must be bounded.
  BoxTree(const std::vector<Vec3>& lower, const std::vector<Vec3>& upper,
          const std::vector<int>& ids);

  /// Calls visit(id) for every box that the open ball (c, r) meets: squared distance from c to
  /// the box < r * r (the broad-phase test of collision/checks.cc). Stops, and returns true, at
  /// the first visit that returns true.
  template <class Visit>
  bool Query(const Vec3& c, double r, Visit&& visit) const {
    if (nodes_.empty()) return false;
    const double r2 = r * r;
    int stack[kMaxDepth + 2];
    int top = 0;
    stack[top++] = 0;
    while (top > 0) {
      const Node& node = nodes_[stack[--top]];
      const Vec3 nearest = c.cwiseMax(node.lower).cwiseMin(node.upper);
      if (!((c - nearest).squaredNorm() < r2)) continue;
      if (node.leaf) {
        if (visit(node.id)) return true;
      } else {
        stack[top++] = node.child + 1;
        stack[top++] = node.child;
      }
    }
    return false;
  }

 private:
  // Median splits halve the boxes at each level: 2^kMaxDepth boxes at most.
  static constexpr int kMaxDepth = 30;
  struct Node {
    Vec3 lower, upper;
    int child = -1;  ///< internal: the children are child and child + 1
    int id = -1;     ///< leaf: the box's id
    bool leaf = false;
  };
  void Build(int node, std::vector<int>& order, int begin, int end,
             const std::vector<Vec3>& lower, const std::vector<Vec3>& upper,
             const std::vector<int>& ids);
  std::vector<Node> nodes_;
};

}  // namespace jist
