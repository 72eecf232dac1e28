// Multi-start, multi-objective A* (MSMO A*, Section IV-A of the paper): a search from several
// start vertices at once toward one target, ordering nodes lexicographically by
//   f1 = the number of colliding poses along the path so far, then
//   f2 = g2 + h2, the path cost so far plus a heuristic to the target.
// With a collision-free path it returns the cheapest; otherwise the least-colliding, cheapest
// among those. Its closed list and g2 values are JIST's heuristic (a discrete navigation
// function toward the start vertices).
//
// The graph is read through a small interface so edge collisions are evaluated lazily (as in
// lazy A*): relaxing an edge queues its far vertex with the optimistic key "no new collisions",
// and the edge is checked only when that entry reaches the top of the queue. A free edge then
// closes the vertex at once (nothing in the queue can beat it, and checks only add); a
// colliding one re-enters the queue with its true key. In a roadmap of degree ~20 this checks
// about one edge per closed vertex instead of every edge leaving it, and closes the same
// vertices with the same costs (up to ties).
//   int num_vertices() const;
//   template <class F> void ForEachEdge(int u, F&& f) const;   // f(int v, int edge)
//   double EdgeCost(int u, int v, int edge);                     // >= 0
//   int EdgeCollisions(int u, int v, int edge);                  // >= 0
//   double Heuristic(int v);                                     // >= 0, consistent
#pragma once

#include <cstdint>
#include <limits>
#include <queue>
#include <vector>

namespace jist {

/// Per-vertex search state, reused between searches (no allocation once sized).
struct AStarWorkspace {
  // g2, f1 and parent are exact for closed vertices; for the others they hold the best
  // candidate whose edges have all been checked.
  std::vector<double> g2;       ///< cost from the nearest start along the found path
  std::vector<int> f1;          ///< colliding poses along it
  std::vector<int> parent;      ///< predecessor toward the starts (-1 at a start)
  std::vector<uint8_t> closed;  ///< 1 once expanded
  std::vector<int> closed_order;  ///< vertices in the order they were closed
  struct Entry {
    int f1;  ///< exact, or optimistic (the parent's) while `edge` is unchecked
    double f2;
    double g2;
    int v;
    int parent;
    int edge;  ///< the unchecked edge from parent to v; -1 once checked
  };
  std::vector<Entry> heap;

  void Reset(int n) {
    g2.assign(n, std::numeric_limits<double>::infinity());
    f1.assign(n, std::numeric_limits<int>::max());
    parent.assign(n, -1);
    closed.assign(n, 0);
    closed_order.clear();
    heap.clear();
  }
};

struct AStarResult {
  bool reached = false;     ///< the target was closed
  int target_f1 = 0;        ///< colliding poses on the path to the target
  double target_g2 = 0;     ///< its cost
  uint64_t expansions = 0;  ///< vertices closed
};

namespace internal {
// Lexicographic (f1, f2); ties prefer the deeper node (larger g2).
inline bool Worse(const AStarWorkspace::Entry& a, const AStarWorkspace::Entry& b) {
  if (a.f1 != b.f1) return a.f1 > b.f1;
  if (a.f2 != b.f2) return a.f2 > b.f2;
  return a.g2 < b.g2;
}
}  // namespace internal

/// Runs the search from `sources` (g2 = 0, f1 = 0) until `target` is closed, the queue is
/// empty, or `max_expansions` vertices were closed. Results stay in ws.
template <class Graph>
AStarResult MsmoAStar(Graph& graph, const std::vector<int>& sources, int target,
                      AStarWorkspace& ws,
                      uint64_t max_expansions = std::numeric_limits<uint64_t>::max()) {
  ws.Reset(graph.num_vertices());
  auto push = [&](int f1, double g2, int v, int parent, int edge) {
    ws.heap.push_back({f1, g2 + graph.Heuristic(v), g2, v, parent, edge});
    std::push_heap(ws.heap.begin(), ws.heap.end(), internal::Worse);
  };
  // (f1, g2) improves on v's best checked candidate.
  auto improves = [&](int f1, double g2, int v) {
    return f1 < ws.f1[v] || (f1 == ws.f1[v] && g2 < ws.g2[v]);
  };
  for (int s : sources) {
    if (ws.f1[s] == 0 && ws.g2[s] == 0) continue;  // repeated source
    ws.g2[s] = 0;
    ws.f1[s] = 0;
    push(0, 0.0, s, -1, -1);
  }
  AStarResult result;
  while (!ws.heap.empty() && result.expansions < max_expansions) {
    std::pop_heap(ws.heap.begin(), ws.heap.end(), internal::Worse);
    const AStarWorkspace::Entry e = ws.heap.back();
    ws.heap.pop_back();
    const int u = e.v;
    if (ws.closed[u]) continue;
    if (e.edge >= 0) {
      const int collisions = graph.EdgeCollisions(e.parent, u, e.edge);
      if (collisions > 0) {
        const int f1 = e.f1 + collisions;
        if (improves(f1, e.g2, u)) {
          ws.f1[u] = f1;
          ws.g2[u] = e.g2;
          ws.parent[u] = e.parent;
          push(f1, e.g2, u, e.parent, -1);
        }
        continue;
      }
      // Free: its optimistic key was exact and is the least in the queue.
      ws.f1[u] = e.f1;
      ws.g2[u] = e.g2;
      ws.parent[u] = e.parent;
    } else if (e.f1 != ws.f1[u] || e.g2 != ws.g2[u]) {
      continue;  // stale: a better checked candidate was queued since
    }
    ws.closed[u] = 1;
    ws.closed_order.push_back(u);
    ++result.expansions;
    if (u == target) {
      result.reached = true;
      result.target_f1 = ws.f1[u];
      result.target_g2 = ws.g2[u];
      break;
    }
    graph.ForEachEdge(u, [&](int v, int edge) {
      if (ws.closed[v]) return;
      const double g2 = ws.g2[u] + graph.EdgeCost(u, v, edge);
      // Checks only add collisions, so a candidate no better than v's best checked one
      // with none added can be dropped unchecked.
      if (improves(ws.f1[u], g2, v)) push(ws.f1[u], g2, v, u, edge);
    });
  }
  return result;
}

}  // namespace jist
