#include "collision/box_tree.h"

#include <algorithm>
#include <numeric>

#include "common/check.h"

namespace jist {

BoxTree::BoxTree(const std::vector<Vec3>& lower, const std::vector<Vec3>& upper,
                 const std::vector<int>& ids) {
  JIST_DEMAND(lower.size() == upper.size() && lower.size() == ids.size(),
              "box tree: ", lower.size(), " lower corners, ", upper.size(), " upper, ", ids.size(),
              " ids");
  JIST_DEMAND(lower.size() < (size_t{1} << kMaxDepth), "box tree: ", lower.size(), " boxes");
  for (size_t k = 0; k < lower.size(); ++k) {
    JIST_DEMAND(lower[k].allFinite() && upper[k].allFinite(), "box tree: box ", ids[k],
                " is unbounded");
  }
  if (lower.empty()) return;
  std::vector<int> order(lower.size());
  std::iota(order.begin(), order.end(), 0);
  nodes_.reserve(2 * lower.size() - 1);
  nodes_.emplace_back();
  Build(0, order, 0, static_cast<int>(order.size()), lower, upper, ids);
}

// Splits at the median of the box centres along the axis where they spread most.
void BoxTree::Build(int node, std::vector<int>& order, int begin, int end,
                    const std::vector<Vec3>& lower, const std::vector<Vec3>& upper,
                    const std::vector<int>& ids) {
  Vec3 lo = lower[order[begin]], hi = upper[order[begin]];
  Vec3 centre_lo = lo + hi, centre_hi = centre_lo;
  for (int k = begin + 1; k < end; ++k) {
    lo = lo.cwiseMin(lower[order[k]]);
    hi = hi.cwiseMax(upper[order[k]]);
    const Vec3 centre = lower[order[k]] + upper[order[k]];
    centre_lo = centre_lo.cwiseMin(centre);
    centre_hi = centre_hi.cwiseMax(centre);
  }
  nodes_[node].lower = lo;
  nodes_[node].upper = hi;
  if (end - begin == 1) {
    nodes_[node].leaf = true;
    nodes_[node].id = ids[order[begin]];
    return;
  }
  int axis = 0;
  (centre_hi - centre_lo).maxCoeff(&axis);
  const int mid = begin + (end - begin) / 2;
  std::nth_element(order.begin() + begin, order.begin() + mid, order.begin() + end,
                   [&](int a, int b) {
                     const double ca = lower[a][axis] + upper[a][axis];
                     const double cb = lower[b][axis] + upper[b][axis];
                     return ca < cb || (ca == cb && a < b);
                   });
  const int child = static_cast<int>(nodes_.size());
  nodes_[node].child = child;
  nodes_.emplace_back();
  nodes_.emplace_back();
  Build(child, order, begin, mid, lower, upper, ids);
  Build(child + 1, order, mid, end, lower, upper, ids);
}

}  // namespace jist
