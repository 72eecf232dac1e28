// A k-d tree for nearest-neighbour queries under a metric that is monotone in the coordinate
// differences (Euclidean, and DISP over stacked hull points: the largest displacement of a
// point). A query keeps, per coordinate, how far the current cell lies from it along that
// coordinate (Arya and Mount's incremental distance) and skips a cell when the metric of those
// offsets, a lower bound for every point in it, is past the k-th best; a point's distance stops
// being summed once it is past it. Both only skip work whose outcome is known, so the answer is
// that of a scan of every point. Hints (a nearby query's answer) give the bound from the
// start. That suits JIST's attachment queries on R_ee: most are corridor poses, each hinted by
// the answer for the pose 4 cm before it, so the bound is tight from the first point.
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

// A metric gives, besides the distance, Bounded(a, b, dim, limit): the distance when it is
// below `limit`, otherwise any value at or past it; and OfOffsets(off, dim): the distance of a
// point whose coordinate differences are `off` (the cell bound). Squared sums beyond the limit
// by a relative 1e-9 are surely beyond it whatever the rounding.
inline constexpr double kSurelyBeyond = 1 + 1e-9;

/// Euclidean distance.
struct EuclideanMetric {
  double operator()(const double* a, const double* b, int dim) const {
    return Bounded(a, b, dim, std::numeric_limits<double>::infinity());
  }
  double Bounded(const double* a, const double* b, int dim, double limit) const {
    const double stop = limit * limit * kSurelyBeyond;
    double s = 0;
    for (int i = 0; i < dim; ++i) {
      s += (a[i] - b[i]) * (a[i] - b[i]);
      if (s > stop) return std::numeric_limits<double>::infinity();
    }
    return std::sqrt(s);
  }
  double OfOffsets(const double* off, int dim) const {
    double s = 0;
    for (int i = 0; i < dim; ++i) s += off[i] * off[i];
    return std::sqrt(s);
  }
};

/// The largest Euclidean length over consecutive 3-blocks: DISP over stacked hull points.
struct BlockMaxMetric {
  double operator()(const double* a, const double* b, int dim) const {
    return Bounded(a, b, dim, std::numeric_limits<double>::infinity());
  }
  double Bounded(const double* a, const double* b, int dim, double limit) const {
    const double stop = limit * limit * kSurelyBeyond;
    double best = 0;
    for (int i = 0; i + 2 < dim; i += 3) {
      const double dx = a[i] - b[i], dy = a[i + 1] - b[i + 1], dz = a[i + 2] - b[i + 2];
      best = std::max(best, dx * dx + dy * dy + dz * dz);
      if (best > stop) return std::numeric_limits<double>::infinity();
    }
    return std::sqrt(best);
  }
  double OfOffsets(const double* off, int dim) const {
    double best = 0;
    for (int i = 0; i + 2 < dim; i += 3) {
      best = std::max(best, off[i] * off[i] + off[i + 1] * off[i + 1] + off[i + 2] * off[i + 2]);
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
  /// how many were written (fewer when the tree holds fewer points). `hints` are ids of points
  /// likely to be among them (a nearby query's answer): measured first, they set a tight bound
  /// from the start and the search skips more; the answer is the same with or without them.
  int Nearest(const double* q, int k, int* ids, double* dists, const int* hints = nullptr,
              int num_hints = 0) const {
    int count = 0;
    if (k <= 0) return 0;
    for (int h = 0; h < num_hints; ++h) {
      const int id = hints[h];
      if (std::find(ids, ids + count, id) != ids + count) continue;
      Offer(id, metric_(q, point(id), dim_), k, ids, dists, count, false);
    }
    const bool dedupe = num_hints > 0;  // a hint met again in the search is not added twice
    if (!nodes_.empty()) {
      // The offsets of the root cell (all zero); on the stack unless the points are long.
      double small[kStackDim];
      std::vector<double> large;
      double* off = small;
      if (dim_ > kStackDim) {
        large.resize(dim_);
        off = large.data();
      }
      std::fill(off, off + dim_, 0.0);
      Search(0, q, k, ids, dists, count, off, dedupe);
    }
    for (int i = indexed_; i < size(); ++i) {
      Offer(i, metric_.Bounded(q, point(i), dim_, Limit(k, dists, count)), k, ids, dists, count,
            dedupe);
    }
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
  static constexpr int kLeafSize = 16;
  static constexpr int kStackDim = 96;  // 32 stacked hull points

  void Rebuild() {
    indexed_ = size();
    perm_.resize(indexed_);
    std::iota(perm_.begin(), perm_.end(), 0);
    nodes_.clear();
    if (indexed_ > 0) BuildNode(0, indexed_);
    // A copy in leaf order: a query reads its leaves' points from consecutive memory.
    leaf_points_.resize(static_cast<size_t>(indexed_) * dim_);
    for (int i = 0; i < indexed_; ++i) {
      std::copy(point(perm_[i]), point(perm_[i]) + dim_, leaf_points_.data() + static_cast<size_t>(i) * dim_);
    }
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

  // Keeps the k best in ids/dists sorted by distance; with `dedupe`, skips an id already there.
  static void Offer(int id, double d, int k, int* ids, double* dists, int& count, bool dedupe) {
    if (count == k && d >= dists[k - 1]) return;
    if (dedupe && std::find(ids, ids + count, id) != ids + count) return;
    int i = count < k ? count++ : k - 1;
    while (i > 0 && dists[i - 1] > d) {
      ids[i] = ids[i - 1];
      dists[i] = dists[i - 1];
      --i;
    }
    ids[i] = id;
    dists[i] = d;
  }

  // The distance past which a point cannot enter the k best.
  static double Limit(int k, const double* dists, int count) {
    return count < k ? std::numeric_limits<double>::infinity() : dists[k - 1];
  }

  // `off` holds the node's cell offsets from q and is restored on return.
  void Search(int node, const double* q, int k, int* ids, double* dists, int& count,
              double* off, bool dedupe) const {
    const Node& n = nodes_[node];
    if (n.axis < 0) {
      const double* p = leaf_points_.data() + static_cast<size_t>(n.begin) * dim_;
      for (int i = n.begin; i < n.end; ++i, p += dim_) {
        Offer(perm_[i], metric_.Bounded(q, p, dim_, Limit(k, dists, count)), k, ids, dists, count,
              dedupe);
      }
      return;
    }
    const double diff = q[n.axis] - n.split;
    const int near = diff < 0 ? n.left : n.right;
    const int far = diff < 0 ? n.right : n.left;
    Search(near, q, k, ids, dists, count, off, dedupe);
    // The far cell lies beyond the split plane: its offset along the axis is |diff|.
    const double kept = off[n.axis];
    off[n.axis] = std::abs(diff);
    if (count < k || metric_.OfOffsets(off, dim_) < dists[count - 1] * kSurelyBeyond) {
      Search(far, q, k, ids, dists, count, off, dedupe);
    }
    off[n.axis] = kept;
  }

  int dim_;
  Metric metric_;
  std::vector<double> points_;
  std::vector<double> leaf_points_;  // the indexed points in perm_ order
  std::vector<int> perm_;
  std::vector<Node> nodes_;
  int indexed_ = 0;
};

}  // namespace jist
