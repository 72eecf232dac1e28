#include "jist/search_tree.h"

#include <algorithm>
#include <cmath>
#include <utility>

#include "collision/checks.h"
#include "kinematics/disp.h"
#include "kinematics/forward.h"
#include "planning/path_tools.h"

namespace jist::detail {

SearchTree::SearchTree(SearchContext& context, ForestEdgeVerdicts& forest_verdicts)
    : c_(context), p_(context.problem), s_(context.settings), ws_(context.ws), rng_(context.rng),
      forest_verdicts_(forest_verdicts), polisher_(context) {}

double SearchTree::Weight(int node) const {
  // Nodes with a low cost-to-come plus heuristic are drawn more often, nodes that failed to
  // expand less; none has weight 0.
  const double f = ws_.g[node] + ws_.h[node];
  return std::pow(f_ref_ / (f + 0.01 * f_ref_), s_.selection_power) /
         std::pow(1.0 + ws_.failures[node], s_.failure_decay);
}

void SearchTree::Failed(int node) {
  ++ws_.failures[node];
  if (ws_.selection.weight(node) > 0) ws_.selection.Set(node, Weight(node));
}

int SearchTree::GoalAt(const Transform& X_WT, const Eigen::Ref<const VecX>& q) {
  bool at_pose = false;
  for (size_t g = 0; g < p_.goals.size(); ++g) {
    const Transform& G = p_.goals[g];
    if ((X_WT.translation() - G.translation()).norm() <= p_.goal_position_tolerance &&
        RotationAngle(X_WT.linear(), G.linear()) <= p_.goal_rotation_tolerance) {
      at_pose = true;
      if (FollowUpAt(p_, ws_.collision, VecX(q), static_cast<int>(g))) return static_cast<int>(g);
    }
  }
  if (at_pose) ++c_.result.counters.rejected_follow_up;
  return -1;
}

void SearchTree::AddRoot() {
  ws_.Clear();
  ws_.hull_dim = p_.robot ? 3 * static_cast<int>(p_.hull().cols()) : 0;
  end_hull_.resize(ws_.hull_dim);
  prev_hull_.resize(ws_.hull_dim);
  end_X_WT_ = TcpPoseAt(c_.robot, ws_.collision.kin, p_.q_start);
  StackHullPoints(p_.hull(), c_.X_BW * end_X_WT_, end_hull_.data());
  ws_.steer.clear();
  ws_.steer_poses.clear();
  const int goal = GoalAt(end_X_WT_, p_.q_start);
  AddNode(-1, 0.0, goal, {});
  if (goal < 0) return;
  ws_.goal_nodes.push_back(0);
  c_.incumbent.tree_cost = 0;
  c_.incumbent.tree_node = 0;
  c_.incumbent.path = {p_.q_start};
  c_.Reported(0.0, goal);
}

// Appends the node whose configuration is the last of ws_.steer (or the start, for the root)
// and whose hull and pose are end_hull_ / end_X_WT_.
int SearchTree::AddNode(int parent, double g, int goal, EdgeOrigin origin) {
  const int id = ws_.size();
  const int n = ws_.n;
  const int count = static_cast<int>(ws_.steer.size()) / n;
  if (parent < 0) {
    ws_.q.insert(ws_.q.end(), p_.q_start.data(), p_.q_start.data() + n);
  } else {
    ws_.q.insert(ws_.q.end(), ws_.steer.end() - n, ws_.steer.end());
  }
  ws_.hull.insert(ws_.hull.end(), end_hull_.begin(), end_hull_.end());
  ws_.parent.push_back(parent);
  ws_.g.push_back(g);
  // Before the A* (the root, the first sweep) a node's heuristic is set when it is known.
  ws_.h.push_back(goal >= 0 || !heuristic_ready_ ? 0.0 : ws_.heuristic.Value(end_hull_.data()));
  ws_.edge_begin.push_back(static_cast<int>(ws_.waypoints.size()) / n);
  ws_.edge_count.push_back(parent < 0 ? 0 : count);
  if (parent >= 0) ws_.waypoints.insert(ws_.waypoints.end(), ws_.steer.begin(), ws_.steer.end());
  ws_.candidates.push_back(Candidates::kNone);
  ws_.action_begin.push_back(0);
  ws_.action_count.push_back(0);
  ws_.goal_of_node.push_back(goal);
  ws_.node_iteration.push_back(c_.iteration);
  ws_.failures.push_back(0);
  ws_.connect_failures.push_back(0);
  // A graft's connection passed the fine check already; its forest edges share the forest's.
  const bool checked =
      parent < 0 || (origin.grafted && origin.forest_edge < 0 && origin.fine_checked);
  ws_.fine.push_back(checked ? 1 : 0);
  ws_.forest_edge.push_back(origin.forest_edge);
  ws_.selection.Add(Weight(id));
  return id;
}

void SearchTree::ReweighNodes() {
  f_ref_ = std::max(1e-3, ws_.h[0]);
  for (int v = 0; v < ws_.size(); ++v) {
    if (ws_.selection.weight(v) > 0) ws_.selection.Set(v, Weight(v));
  }
}

void SearchTree::UseHeuristic() {
  heuristic_ready_ = true;
  const int V = ws_.heuristic.num_roadmap_vertices();
  kappa_ = s_.kappa > 0 ? s_.kappa : 2 * static_cast<int>(std::ceil(std::log(double(V))));
  if (ws_.goal_of_node[0] < 0) ws_.h[0] = ws_.heuristic.Value(ws_.hull.data());
  ReweighNodes();
}

void SearchTree::ResetToHeuristic() {
  for (int v = 0; v < ws_.size(); ++v) {
    if (ws_.goal_of_node[v] < 0) {
      ws_.h[v] = ws_.heuristic.Value(ws_.hull.data() + static_cast<size_t>(v) * ws_.hull_dim);
    }
    ws_.candidates[v] = Candidates::kNone;
    ws_.action_count[v] = 0;
  }
  ws_.actions.clear();
  ReweighNodes();
}

int SearchTree::SelectNext(int latest) {
  if (latest >= 0 && ws_.h[latest] < ws_.h[ws_.parent[latest]]) return latest;
  return Select();
}

int SearchTree::Select() {
  const int size = ws_.size();
  for (int tries = 0; tries < 64; ++tries) {
    int node = rng_.Bernoulli(s_.uniform_selection) ? static_cast<int>(rng_.UniformIndex(size))
                                                    : ws_.selection.Sample(rng_);
    if (node < 0) node = static_cast<int>(rng_.UniformIndex(size));
    // Below an edge that failed the fine check of solutions, a node leads to none.
    if (ws_.fine[node] < 0) {
      ws_.selection.Set(node, 0.0);
      continue;
    }
    // Branch and bound: a node that already costs as much as the best solution is done.
    if (c_.Bounded(ws_.g[node])) {
      ws_.selection.Set(node, 0.0);
      continue;
    }
    return node;
  }
  return 0;
}

int SearchTree::DrawByWeight() { return ws_.selection.Sample(rng_); }

void SearchTree::PushAction(int node, Kind kind, double h, int target) {
  ws_.actions.push_back({kind, h, target});
  ++ws_.action_count[node];
}

// Target poses traced along the A* search tree from the closed vertex nearest the node:
// its closed neighbours with a better heuristic than the node, then its predecessor's, and so
// on toward the goals; goal poses fill the rest.
void SearchTree::GreedyEdges(int node) {
  ws_.action_begin[node] = static_cast<int>(ws_.actions.size());
  ws_.action_count[node] = 0;
  const EeHeuristic& eh = ws_.heuristic;
  if (mark_.size() != static_cast<size_t>(eh.num_vertices())) mark_.assign(eh.num_vertices(), 0);
  if (++stamp_ == 0) {
    std::fill(mark_.begin(), mark_.end(), 0);
    stamp_ = 1;
  }
  const double h_node = ws_.h[node];
  auto consider = [&](int w) {
    if (ws_.action_count[node] >= kappa_ || !eh.closed(w) || mark_[w] == stamp_) return;
    if (!(eh.g2(w) < h_node)) return;
    mark_[w] = stamp_;
    PushAction(node, Kind::kPose, eh.g2(w), w);
  };
  int v = -1;
  eh.Value(ws_.hull.data() + static_cast<size_t>(node) * ws_.hull_dim, &v);
  while (v >= 0 && ws_.action_count[node] < kappa_) {
    eh.ForEachNeighbour(v, consider);
    consider(v);
    v = eh.predecessor(v);
  }
  const std::vector<int>& goals = eh.source_goals();
  for (int attempt = 0; ws_.action_count[node] < kappa_ && attempt < 4 * kappa_; ++attempt) {
    const int w = eh.goal_vertex(goals[rng_.UniformIndex(goals.size())]);
    if (mark_[w] == stamp_) continue;
    mark_[w] = stamp_;
    PushAction(node, Kind::kPose, 0.0, w);
  }
  ws_.candidates[node] = ws_.action_count[node] > 0 ? Candidates::kSome : Candidates::kExhausted;
}

// A random joint velocity for a random duration, and steering to a goal configuration
// already found.
void SearchTree::FallbackEdges(int node) {
  ws_.action_begin[node] = static_cast<int>(ws_.actions.size());
  ws_.action_count[node] = 0;
  PushAction(node, Kind::kRandom, ws_.h[node], -1);
  if (!ws_.goal_nodes.empty()) {
    PushAction(node, Kind::kGoalConfiguration, 0.0,
               ws_.goal_nodes[rng_.UniformIndex(ws_.goal_nodes.size())]);
  }
  ws_.candidates[node] = Candidates::kSome;
}

bool SearchTree::PopBest(int node, Action* action) {
  const int begin = ws_.action_begin[node];
  int& count = ws_.action_count[node];
  if (count == 0) return false;
  int best = begin;
  for (int i = begin + 1; i < begin + count; ++i) {
    if (ws_.actions[i].h < ws_.actions[best].h) best = i;
  }
  *action = ws_.actions[best];
  std::swap(ws_.actions[best], ws_.actions[begin + count - 1]);
  if (--count == 0) ws_.candidates[node] = Candidates::kExhausted;
  return true;
}

void SearchTree::AppendInterpolation(const Eigen::Ref<const VecX>& a,
                                     const Eigen::Ref<const VecX>& b) {
  const double largest = (b - a).cwiseAbs().maxCoeff();
  if (largest < 1e-9) return;
  const int steps = std::max(1, static_cast<int>(std::ceil(largest / s_.steering.max_joint_step)));
  for (int i = 1; i <= steps; ++i) {
    ws_.q_b = a + (b - a) * (double(i) / steps);
    ws_.steer.insert(ws_.steer.end(), ws_.q_b.data(), ws_.q_b.data() + ws_.n);
  }
}

bool SearchTree::StraightEdge(const Eigen::Ref<const VecX>& a, const Eigen::Ref<const VecX>& b) {
  ws_.steer.clear();
  ws_.steer_poses.clear();
  AppendInterpolation(a, b);
  return !ws_.steer.empty();
}

// Fills ws_.steer with the waypoints from the node (excluded) along the action.
bool SearchTree::Steer(int from, const Action& action) {
  ws_.steer.clear();
  ws_.steer_poses.clear();
  ws_.q_a = ws_.Q(from);
  switch (action.kind) {
    case Kind::kPose: {
      // Jacobian pseudo-inverse steering toward the target pose.
      ws_.q_b = ws_.q_a;
      SteerToPose(c_.robot, ws_.collision.kin, ws_.heuristic.pose_world(action.target),
                  s_.steering, ws_.q_b, &ws_.steer, &ws_.steer_poses);
      break;
    }
    case Kind::kGoalConfiguration:
      AppendInterpolation(ws_.q_a, ws_.Q(action.target));
      break;
    case Kind::kRandom: {
      const double duration = rng_.Uniform(s_.random_duration_min, s_.random_duration_max);
      VecX& end = ws_.q_c;
      for (int i = 0; i < ws_.n; ++i) {
        const double v = rng_.Uniform(-1, 1) * c_.robot.max_velocity()[i];
        end[i] = std::clamp(ws_.q_a[i] + v * duration, c_.robot.lower()[i], c_.robot.upper()[i]);
      }
      AppendInterpolation(ws_.q_a, end);
      break;
    }
  }
  return !ws_.steer.empty();
}

double SearchTree::EdgeCostAndEnd(int from) {
  const int n = ws_.n;
  const int dim = ws_.hull_dim;
  const double* start = ws_.hull.data() + static_cast<size_t>(from) * dim;
  prev_hull_.assign(start, start + dim);
  double cost = 0;
  const int count = static_cast<int>(ws_.steer.size()) / n;
  // The steering's poses where it left them (the same bits), else forward kinematics.
  const bool cached = ws_.steer_poses.size() >= static_cast<size_t>(count);
  for (int i = 0; i < count; ++i) {
    end_X_WT_ = cached ? ws_.steer_poses[i]
                       : TcpPoseAt(c_.robot, ws_.collision.kin,
                                   Eigen::Map<const VecX>(
                                       ws_.steer.data() + static_cast<size_t>(i) * n, n));
    StackHullPoints(p_.hull(), c_.X_BW * end_X_WT_, end_hull_.data());
    cost += DispStacked(prev_hull_.data(), end_hull_.data(), dim / 3);
    prev_hull_ = end_hull_;
  }
  return cost;
}

int SearchTree::FreePrefix(int from) {
  const int n = ws_.n;
  const int count = static_cast<int>(ws_.steer.size()) / n;
  const double* previous = ws_.q.data() + static_cast<size_t>(from) * n;
  for (int i = 0; i < count; ++i) {
    const double* next = ws_.steer.data() + static_cast<size_t>(i) * n;
    if (!MotionFree(*p_.collision, ws_.collision, Eigen::Map<const VecX>(previous, n),
                    Eigen::Map<const VecX>(next, n), s_.collision_resolution)) {
      return i;
    }
    previous = next;
  }
  return count;
}

bool SearchTree::EdgeFree(int from) {
  const int n = ws_.n;
  return WaypointsFreeEndFirst(
      *p_.collision, ws_.collision, static_cast<int>(ws_.steer.size()) / n,
      [&](int i) {
        return Eigen::Map<const VecX>(i < 0 ? ws_.q.data() + static_cast<size_t>(from) * n
                                            : ws_.steer.data() + static_cast<size_t>(i) * n,
                                      n);
      },
      s_.collision_resolution);
}

bool SearchTree::EdgeFreeFine(int from) {
  const int n = ws_.n;
  const double* previous = ws_.q.data() + static_cast<size_t>(from) * n;
  for (size_t w = 0; w < ws_.steer.size(); w += n) {
    const double* next = ws_.steer.data() + w;
    if (!MotionFree(*p_.collision, ws_.collision, Eigen::Map<const VecX>(previous, n),
                    Eigen::Map<const VecX>(next, n), p_.solution_resolution)) {
      return false;
    }
    previous = next;
  }
  return true;
}

std::vector<VecX> SearchTree::PathTo(int node) const {
  std::vector<int> chain;
  for (int v = node; v >= 0; v = ws_.parent[v]) chain.push_back(v);
  std::reverse(chain.begin(), chain.end());
  std::vector<VecX> path;
  path.push_back(p_.q_start);
  for (size_t c = 1; c < chain.size(); ++c) {
    const int v = chain[c];
    for (int w = 0; w < ws_.edge_count[v]; ++w) {
      path.emplace_back(Eigen::Map<const VecX>(
          ws_.waypoints.data() + static_cast<size_t>(ws_.edge_begin[v] + w) * ws_.n, ws_.n));
    }
  }
  return path;
}

bool SearchTree::PathFreeFine(int node) {
  ws_.chain.clear();
  for (int v = node; ws_.parent[v] >= 0; v = ws_.parent[v]) {
    const int e = ws_.forest_edge[v];
    if (ws_.fine[v] == 0 && e >= 0) ws_.fine[v] = forest_verdicts_[e];
    if (ws_.fine[v] < 0) return false;
    if (ws_.fine[v] == 0) ws_.chain.push_back(v);
  }
  // From the goal back: the edges near it, the hand among the clutter, are the ones that
  // graze something.
  const int n = ws_.n;
  for (const int v : ws_.chain) {
    const double* previous = ws_.q.data() + static_cast<size_t>(ws_.parent[v]) * n;
    bool free = true;
    for (int w = 0; w < ws_.edge_count[v] && free; ++w) {
      const double* next = ws_.waypoints.data() + static_cast<size_t>(ws_.edge_begin[v] + w) * n;
      free = MotionFree(*p_.collision, ws_.collision, Eigen::Map<const VecX>(previous, n),
                        Eigen::Map<const VecX>(next, n), p_.solution_resolution);
      previous = next;
    }
    ws_.fine[v] = free ? 1 : -1;
    if (ws_.forest_edge[v] >= 0) forest_verdicts_[ws_.forest_edge[v]] = ws_.fine[v];
    if (!free) {
      // Every node below the edge is as lost: none is drawn or connected from again.
      for (int u = node; u != ws_.parent[v]; u = ws_.parent[u]) {
        ws_.fine[u] = -1;
        ws_.selection.Set(u, 0.0);
      }
      return false;
    }
  }
  return true;
}

int SearchTree::AddEdgeNode(int from, double g, bool* stop, EdgeOrigin origin) {
  const int goal =
      GoalAt(end_X_WT_, Eigen::Map<const VecX>(ws_.steer.data() + ws_.steer.size() - ws_.n, ws_.n));
  const int node = AddNode(from, g, goal, origin);
  if (goal < 0) return node;
  ws_.goal_nodes.push_back(node);
  if (!(g < c_.incumbent.tree_cost)) return node;
  if (!PathFreeFine(node)) {
    ++c_.result.counters.rejected_solutions;
    return node;
  }
  c_.incumbent.tree_cost = g;
  c_.incumbent.tree_node = node;
  *stop = c_.termination.stop_at_first_solution();
  if (g < c_.incumbent.cost) {
    c_.incumbent.path = PathTo(node);
    c_.Reported(g, goal);
  }
  // A first solution that ends the search is wanted as soon as it is found, unpolished.
  if (!*stop && polisher_.Wanted(origin.grafted)) {
    polisher_.Polish(PathTo(node), goal, g, origin.grafted);
  }
  return node;
}

int SearchTree::Expand(int node, bool* stop) {
  if (ws_.candidates[node] == Candidates::kNone) {
    GreedyEdges(node);
  } else if (ws_.candidates[node] == Candidates::kExhausted) {
    FallbackEdges(node);
  }
  Action action;
  if (!PopBest(node, &action)) return -1;
  PlanCounters& counters = c_.result.counters;
  if (!Steer(node, action)) {
    ++counters.steer_failures;
    Failed(node);
    return -1;
  }
  double g = ws_.g[node] + EdgeCostAndEnd(node);
  if (c_.Bounded(g)) {
    ++counters.rejected_bound;
    Failed(node);
    return -1;
  }
  const int waypoints = static_cast<int>(ws_.steer.size()) / ws_.n;
  // The free part is wanted only when this failure would make the node truncate its edge.
  const bool would_truncate = s_.truncate_after >= 0 && ws_.failures[node] + 1 > s_.truncate_after;
  const int free = would_truncate ? FreePrefix(node) : EdgeFree(node) ? waypoints : 0;
  if (free < waypoints) {
    ++counters.rejected_collision;
    Failed(node);
    if (s_.truncate_after < 0 || ws_.failures[node] <= s_.truncate_after || free == 0) return -1;
    // A node whose edges keep colliding keeps the collision-free part of this one: the tree
    // creeps along the obstacle instead of retrying edges that cannot pass it.
    ws_.steer.resize(static_cast<size_t>(free) * ws_.n);
    g = ws_.g[node] + EdgeCostAndEnd(node);
  }
  return AddEdgeNode(node, g, stop);
}

}  // namespace jist::detail
