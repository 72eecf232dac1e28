#include "planning/weighted_sampler.h"

#include "common/check.h"

namespace jist {

int WeightedSampler::Add(double w) {
  JIST_DEMAND(w >= 0, "negative weight ", w);
  weights_.push_back(0.0);
  const int n = size();
  // The new Fenwick cell covers (n - lowbit(n), n]: sum those existing items.
  double cell = 0;
  const int low = n & -n;
  for (int j = n - 1; j > n - low; j -= j & -j) cell += tree_[j];
  tree_.push_back(cell);
  Set(n - 1, w);
  return n - 1;
}

void WeightedSampler::Set(int i, double w) {
  JIST_DEMAND(w >= 0 && i >= 0 && i < size(), "bad weight update");
  const double delta = w - weights_[i];
  weights_[i] = w;
  total_ += delta;
  AddToTree(i + 1, delta);
}

void WeightedSampler::AddToTree(int i, double delta) {
  for (; i < static_cast<int>(tree_.size()); i += i & -i) tree_[i] += delta;
}

int WeightedSampler::Sample(Rng& rng) const {
  if (!(total_ > 0)) return -1;
  double r = rng.Uniform01() * total_;
  int pos = 0;
  int step = 1;
  while (step * 2 < static_cast<int>(tree_.size())) step *= 2;
  for (; step > 0; step /= 2) {
    const int next = pos + step;
    if (next < static_cast<int>(tree_.size()) && tree_[next] <= r) {
      pos = next;
      r -= tree_[pos];
    }
  }
  // pos is the largest prefix with sum <= r; the drawn item is pos (0-based), skipping
  // zero-weight items that rounding may land on.
  int i = std::min(pos, size() - 1);
  while (i < size() - 1 && weights_[i] == 0) ++i;
  while (i > 0 && weights_[i] == 0) --i;
  return weights_[i] > 0 ? i : -1;
}

}  // namespace jist
