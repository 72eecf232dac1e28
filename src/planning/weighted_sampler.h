// Drawing an index with probability proportional to its weight, with weights that can be
// appended and changed in O(log n) (a Fenwick tree). JIST's SearchSelection uses it.
#pragma once

#include <vector>

#include "common/rng.h"

namespace jist {

class WeightedSampler {
 public:
  void Reserve(int n) {
    weights_.reserve(n);
    tree_.reserve(n + 1);
  }
  int size() const { return static_cast<int>(weights_.size()); }
  double total() const { return total_; }
  double weight(int i) const { return weights_[i]; }

  /// Appends an item with weight w >= 0; returns its index.
  int Add(double w);
  /// Changes item i's weight to w >= 0.
  void Set(int i, double w);
  /// An index drawn with probability weight / total; -1 when the total is zero.
  int Sample(Rng& rng) const;

 private:
  void AddToTree(int i, double delta);
  std::vector<double> weights_;
  std::vector<double> tree_ = {0.0};  // 1-based Fenwick tree
  double total_ = 0;
};

}  // namespace jist
