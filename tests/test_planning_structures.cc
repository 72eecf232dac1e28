// The generic planning pieces: MSMO A* on hand-made graphs, the k-d tree against brute force,
// the weighted sampler's distribution, and termination.
#include <algorithm>
#include <cmath>
#include <map>
#include <vector>

#include <gtest/gtest.h>

#include "common/rng.h"
#include "planning/kdtree.h"
#include "planning/msmo_astar.h"
#include "planning/termination.h"
#include "planning/weighted_sampler.h"

namespace jist {
namespace {

// A small explicit graph: undirected edges with a cost and a number of colliding poses.
struct ToyGraph {
  struct Edge {
    int to;
    double cost;
    int collisions;
  };
  std::vector<std::vector<Edge>> adjacency;
  std::vector<double> h;  // heuristic per vertex
  int collision_evaluations = 0;

  explicit ToyGraph(int n) : adjacency(n), h(n, 0.0) {}
  void Add(int a, int b, double cost, int collisions = 0) {
    adjacency[a].push_back({b, cost, collisions});
    adjacency[b].push_back({a, cost, collisions});
  }
  int num_vertices() const { return static_cast<int>(adjacency.size()); }
  template <class F>
  void ForEachEdge(int u, F&& f) const {
    for (size_t i = 0; i < adjacency[u].size(); ++i) f(adjacency[u][i].to, static_cast<int>(i));
  }
  double EdgeCost(int u, int, int edge) const { return adjacency[u][edge].cost; }
  int EdgeCollisions(int u, int, int edge) {
    ++collision_evaluations;
    return adjacency[u][edge].collisions;
  }
  double Heuristic(int v) const { return h[v]; }
};

TEST(MsmoAStar, FindsTheCheapestPathFromTheNearestOfSeveralStarts) {
  // Starts 0 and 1; target 5. Via 0: 0-2-5 costs 1 + 5 = 6. Via 1: 1-3-4-5 costs 1+1+1 = 3.
  ToyGraph g(6);
  g.Add(0, 2, 1);
  g.Add(2, 5, 5);
  g.Add(1, 3, 1);
  g.Add(3, 4, 1);
  g.Add(4, 5, 1);
  AStarWorkspace ws;
  const AStarResult r = MsmoAStar(g, {0, 1}, 5, ws);
  ASSERT_TRUE(r.reached);
  EXPECT_DOUBLE_EQ(r.target_g2, 3.0);
  EXPECT_EQ(r.target_f1, 0);
  // The predecessors trace back to the start that serves the target.
  std::vector<int> path;
  for (int v = 5; v >= 0; v = ws.parent[v]) path.push_back(v);
  EXPECT_EQ(path, (std::vector<int>{5, 4, 3, 1}));
  EXPECT_DOUBLE_EQ(ws.g2[0], 0.0);
  EXPECT_DOUBLE_EQ(ws.g2[1], 0.0);
  EXPECT_DOUBLE_EQ(ws.g2[3], 1.0);
  EXPECT_DOUBLE_EQ(ws.g2[4], 2.0);
}

TEST(MsmoAStar, PrefersFewerCollisionsOverLowerCost) {
  // Short route 0-1-3 crosses one colliding pose; the long route 0-2-3 is free.
  ToyGraph g(4);
  g.Add(0, 1, 1, 1);
  g.Add(1, 3, 1, 0);
  g.Add(0, 2, 5, 0);
  g.Add(2, 3, 5, 0);
  AStarWorkspace ws;
  const AStarResult r = MsmoAStar(g, {0}, 3, ws);
  ASSERT_TRUE(r.reached);
  EXPECT_EQ(r.target_f1, 0);
  EXPECT_DOUBLE_EQ(r.target_g2, 10.0);
  EXPECT_EQ(ws.parent[3], 2);
}

TEST(MsmoAStar, WithoutAFreePathReturnsTheLeastColliding) {
  ToyGraph g(4);
  g.Add(0, 1, 1, 2);
  g.Add(1, 3, 1, 0);
  g.Add(0, 2, 5, 1);
  g.Add(2, 3, 5, 0);
  AStarWorkspace ws;
  const AStarResult r = MsmoAStar(g, {0}, 3, ws);
  ASSERT_TRUE(r.reached);
  EXPECT_EQ(r.target_f1, 1);
  EXPECT_DOUBLE_EQ(r.target_g2, 10.0);
}

TEST(MsmoAStar, TheClosedListHoldsExactCostsToGoAndStopsAtTheTarget) {
  // A line 0-1-2-3-4 with unit costs and a consistent heuristic toward 4; a side branch 2-5-6
  // away from the target is never closed.
  ToyGraph g(7);
  for (int i = 0; i < 4; ++i) g.Add(i, i + 1, 1);
  g.Add(2, 5, 1);
  g.Add(5, 6, 1);
  for (int v = 0; v <= 4; ++v) g.h[v] = 4 - v;
  g.h[5] = 3;
  g.h[6] = 4;
  AStarWorkspace ws;
  const AStarResult r = MsmoAStar(g, {0}, 4, ws);
  ASSERT_TRUE(r.reached);
  EXPECT_EQ(r.expansions, 5u);
  for (int v = 0; v <= 4; ++v) {
    EXPECT_TRUE(ws.closed[v]);
    EXPECT_DOUBLE_EQ(ws.g2[v], v);
  }
  EXPECT_FALSE(ws.closed[6]);
  // Lazy checks: only the edge by which each vertex after the start was closed (0-1, 1-2,
  // 2-3, 3-4), not 2-5, whose vertex never reached the top of the queue.
  EXPECT_EQ(g.collision_evaluations, 4);
}

TEST(MsmoAStar, ACheaperCollidingCandidateDoesNotHideAFreeOne) {
  // Vertex 3 is reached cheaply via 1 (g2 = 2, one colliding pose) and dearer via 2 (g2 = 3,
  // free); the free one must win, and the target 4 hangs off 3.
  ToyGraph g(5);
  g.Add(0, 1, 1);
  g.Add(0, 2, 1);
  g.Add(1, 3, 1, 1);
  g.Add(2, 3, 2);
  g.Add(3, 4, 1);
  AStarWorkspace ws;
  const AStarResult r = MsmoAStar(g, {0}, 4, ws);
  ASSERT_TRUE(r.reached);
  EXPECT_EQ(r.target_f1, 0);
  EXPECT_DOUBLE_EQ(r.target_g2, 4.0);
  EXPECT_EQ(ws.parent[4], 3);
  EXPECT_EQ(ws.parent[3], 2);
}

TEST(MsmoAStar, AnUnreachableTargetExhaustsTheComponent) {
  ToyGraph g(4);
  g.Add(0, 1, 1);
  g.Add(2, 3, 1);
  AStarWorkspace ws;
  const AStarResult r = MsmoAStar(g, {0}, 3, ws);
  EXPECT_FALSE(r.reached);
  EXPECT_EQ(r.expansions, 2u);
}

template <class Metric>
void CompareWithBruteForce(Metric metric, int dim, bool incremental) {
  Rng rng(17);
  const int n = 2000;
  std::vector<double> points(n * dim);
  for (double& v : points) v = rng.Uniform(-1, 1);
  KdTree<Metric> tree(dim, metric);
  if (incremental) {
    for (int i = 0; i < n; ++i) tree.Insert(points.data() + i * dim);
  } else {
    tree.Build(points.data(), n);
  }
  ASSERT_EQ(tree.size(), n);
  for (int trial = 0; trial < 200; ++trial) {
    std::vector<double> q(dim);
    for (double& v : q) v = rng.Uniform(-1.2, 1.2);
    std::vector<std::pair<double, int>> brute;
    for (int i = 0; i < n; ++i) brute.emplace_back(metric(q.data(), points.data() + i * dim, dim), i);
    std::sort(brute.begin(), brute.end());
    constexpr int k = 7;
    int ids[k];
    double dists[k];
    ASSERT_EQ(tree.Nearest(q.data(), k, ids, dists), k);
    for (int j = 0; j < k; ++j) {
      EXPECT_NEAR(dists[j], brute[j].first, 1e-12);
      EXPECT_EQ(ids[j], brute[j].second);
    }
    // Hints change the work, not the answer: some of the answer, a repeat, far points.
    const int hints[5] = {brute[3].second, brute[n - 1].second, brute[3].second, brute[0].second,
                          brute[n / 2].second};
    int hinted_ids[k];
    double hinted_dists[k];
    ASSERT_EQ(tree.Nearest(q.data(), k, hinted_ids, hinted_dists, hints, 5), k);
    for (int j = 0; j < k; ++j) {
      EXPECT_EQ(hinted_ids[j], ids[j]);
      EXPECT_EQ(hinted_dists[j], dists[j]);
    }
  }
}

TEST(KdTree, NearestNeighboursMatchBruteForce) {
  CompareWithBruteForce(EuclideanMetric{}, 7, false);
  CompareWithBruteForce(EuclideanMetric{}, 7, true);
  // DISP over 8 stacked hull points (24 coordinates).
  CompareWithBruteForce(BlockMaxMetric{}, 24, false);
  CompareWithBruteForce(BlockMaxMetric{}, 24, true);
}

TEST(KdTree, HandlesFewerPointsThanAsked) {
  KdTree<EuclideanMetric> tree(2);
  const double p[4] = {0, 0, 1, 1};
  tree.Build(p, 2);
  int ids[5];
  double d[5];
  EXPECT_EQ(tree.Nearest(p + 2, 5, ids, d), 2);
  EXPECT_EQ(ids[0], 1);
  KdTree<EuclideanMetric> empty(2);
  EXPECT_EQ(empty.NearestOne(p), -1);
}

TEST(WeightedSampler, DrawsInProportionToWeights) {
  WeightedSampler s;
  const std::vector<double> w = {1, 0, 3, 6, 0, 10};
  for (double x : w) s.Add(x);
  s.Set(0, 2);  // 2 0 3 6 0 10, total 21
  EXPECT_DOUBLE_EQ(s.total(), 21);
  Rng rng(1);
  std::vector<int> counts(w.size(), 0);
  const int draws = 210000;
  for (int i = 0; i < draws; ++i) ++counts[s.Sample(rng)];
  EXPECT_EQ(counts[1], 0);
  EXPECT_EQ(counts[4], 0);
  const double expected[] = {2, 0, 3, 6, 0, 10};
  for (size_t i = 0; i < w.size(); ++i) {
    EXPECT_NEAR(counts[i] / double(draws), expected[i] / 21.0, 0.005) << i;
  }
  for (int i = 0; i < 6; ++i) s.Set(i, 0);
  EXPECT_EQ(s.Sample(rng), -1);
}

TEST(Termination, IterationCapsAndCancelFlags) {
  Termination t = Termination::AfterIterations(10);
  EXPECT_FALSE(t.Done(9));
  EXPECT_TRUE(t.Done(10));
  std::atomic<bool> cancel{false};
  Termination c;
  c.SetCancelFlag(&cancel);
  EXPECT_FALSE(c.Done(1000000));
  cancel = true;
  EXPECT_TRUE(c.Done(0));
  EXPECT_TRUE(c.Cancelled());
  Termination expired = Termination::After(0.0);
  EXPECT_TRUE(expired.TimeUp());
}

}  // namespace
}  // namespace jist
