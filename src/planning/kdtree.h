// A k-d tree for nearest-neighbour queries under any metric whose value is at least the
// difference of any single coordinate (Euclidean, L-infinity, and DISP over stacked hull
// points: the largest displacement of a point is at least the change of one of its
// coordinates). That property is what makes the usual split-plane pruning exact.
//
// Points are copied in. Build() indexes a batch; Insert() appends points that queries scan
// linearly until the unindexed tail grows past half the indexed part, when the whole tree is
// rebuilt (amortised O(log^2 n) per insertion). Queries are const and thread-safe.
#pragma once

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <vector>

namespace jist {

/// Euclidean distance.
struct EuclideanMetric {
  double operator()(const double* a, const double* b, int dim) const {
    double s = 0;
    for (int i = 0; i < dim; ++i) s += (a[i] - b[i]) * (a[i] - b[i]);
    return std::sqrt(s);
  }
};

/// The largest Euclidean length over consecutive 3-blocks: DISP over stacked hull points.
struct BlockMaxMetric {
  double operator()(const double* a, const double* b, int dim) const {
    double best = 0;
    for (int i = 0; i + 2 < dim; i += 3) {
      const double dx = a[i] - b[i], dy = a[i + 1] - b[i + 1], dz = a[i + 2] - b[i + 2];
      best = std::max(best, dx * dx + dy * dy + dz * dz);
    }
    return std::sqrt(best);
  }
};

template <class Metric>
class KdTree {
 public:
  explicit KdTree(int dim, Metric metric = {}) : dim_(dim), metric_(metric) {}

  int dim() const { return dim_; }
  int size() const { return static_cast<int>(points_.size() / dim_); }
  const double* point(int i) const { return points_.data() + static_cast<size_t>(i) * dim_; }

  void Reserve(int n) { points_.reserve(static_cast<size_t>(n) * dim_); }

  /// Replaces the contents with n points (n * dim values) and indexes them.
  void Build(const double* points, int n) {
    points_.assign(points, points + static_cast<size_t>(n) * dim_);
    Rebuild();
  }

  /// Appends one point (dim values); its id is the previous size().
  int Insert(const double* p) {
    points_.insert(points_.end(), p, p + dim_);
    const int tail = size() - indexed_;
    if (tail > 32 && tail > indexed_ / 2) Rebuild();
    return size() - 1;
  }

  /// The k nearest points to q: writes up to k ids and distances, nearest first, and returns
  /// how many were written (fewer when the tree holds fewer points).
  int Nearest(const double* q, int k, int* ids, double* dists) const {
    int count = 0;
    if (k <= 0) return 0;
    if (!nodes_.empty()) Search(0, q, k, ids, dists, count);
    for (int i = indexed_; i < size(); ++i) Offer(i, metric_(q, point(i), dim_), k, ids, dists, count);
    return count;
  }

  /// The nearest point's id (-1 when empty), and its distance in *dist when non-null.
  int NearestOne(const double* q, double* dist = nullptr) const {
    int id = -1;
    double d = std::numeric_limits<double>::infinity();
    Nearest(q, 1, &id, &d);
    if (dist != nullptr) *dist = d;
    return id;
  }

 private:
  struct Node {
    int begin, end;     // range of perm_
    int axis = -1;      // -1: leaf
    double split = 0;
    int left = -1, right = -1;
  };
  static constexpr int kLeafSize = 8;

  void Rebuild() {
    indexed_ = size();
    perm_.resize(indexed_);
    std::iota(perm_.begin(), perm_.end(), 0);
    nodes_.clear();
    if (indexed_ > 0) BuildNode(0, indexed_);
  }

  int BuildNode(int begin, int end) {
    const int id = static_cast<int>(nodes_.size());
    nodes_.push_back({begin, end});
    if (end - begin <= kLeafSize) return id;
    // Split on the axis of largest spread at the median.
    int axis = 0;
    double spread = -1;
    for (int a = 0; a < dim_; ++a) {
      double lo = std::numeric_limits<double>::infinity(), hi = -lo;
      for (int i = begin; i < end; ++i) {
        const double v = point(perm_[i])[a];
        lo = std::min(lo, v);
        hi = std::max(hi, v);
      }
      if (hi - lo > spread) {
        spread = hi - lo;
        axis = a;
      }
    }
    const int mid = (begin + end) / 2;
    std::nth_element(perm_.begin() + begin, perm_.begin() + mid, perm_.begin() + end,
                     [&](int a, int b) { return point(a)[axis] < point(b)[axis]; });
    const double split = point(perm_[mid])[axis];
    const int left = BuildNode(begin, mid);
    const int right = BuildNode(mid, end);
    nodes_[id].axis = axis;
    nodes_[id].split = split;
    nodes_[id].left = left;
    nodes_[id].right = right;
    return id;
  }

  // Keeps the k best in ids/dists sorted by distance.
  static void Offer(int id, double d, int k, int* ids, double* dists, int& count) {
    if (count == k && d >= dists[k - 1]) return;
    int i = count < k ? count++ : k - 1;
    while (i > 0 && dists[i - 1] > d) {
      ids[i] = ids[i - 1];
      dists[i] = dists[i - 1];
      --i;
    }
    ids[i] = id;
    dists[i] = d;
  }

  void Search(int node, const double* q, int k, int* ids, double* dists, int& count) const {
    const Node& n = nodes_[node];
    if (n.axis < 0) {
      for (int i = n.begin; i < n.end; ++i) {
        Offer(perm_[i], metric_(q, point(perm_[i]), dim_), k, ids, dists, count);
      }
      return;
    }
    const double diff = q[n.axis] - n.split;
    const int near = diff < 0 ? n.left : n.right;
    const int far = diff < 0 ? n.right : n.left;
    Search(near, q, k, ids, dists, count);
    if (count < k || std::abs(diff) < dists[count - 1]) Search(far, q, k, ids, dists, count);
  }

  int dim_;
  Metric metric_;
  std::vector<double> points_;
  std::vector<int> perm_;
  std::vector<Node> nodes_;
  int indexed_ = 0;
};

}  // namespace jist
