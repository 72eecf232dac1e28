#include "jist/goal_forest.h"

#include <algorithm>
#include <cmath>

#include "collision/checks.h"
#include "kinematics/disp.h"
#include "kinematics/forward.h"
#include "planning/path_tools.h"

namespace jist::detail {

GoalForest::GoalForest(SearchContext& context, SearchTree& tree, ForestEdgeVerdicts& verdicts)
    : c_(context), p_(context.problem), s_(context.settings), ws_(context.ws), rng_(context.rng),
      tree_(tree), nodes_(context.ws.n), verdicts_(verdicts),
      roots_at_goal_(context.problem.goals.size(), 0),
      tries_at_goal_(context.problem.goals.size(), 0), tree_index_(context.ws.n) {}

double GoalForest::Resolution() const {
  return s_.forest_fine ? p_.solution_resolution : s_.collision_resolution;
}

void GoalForest::RandomConfigurationInto(VecX& q) {
  for (int i = 0; i < ws_.n; ++i) q[i] = rng_.Uniform(c_.robot.lower()[i], c_.robot.upper()[i]);
}

int GoalForest::AddRoot(const Eigen::Ref<const VecX>& q) {
  parent_.push_back(-1);
  verdicts_.push_back(1);
  blocked_.push_back(0);
  ++roots_;
  return nodes_.Insert(q.data());
}

int GoalForest::TryIkRoot() {
  const int goal = static_cast<int>(rng_.UniformIndex(p_.goals.size()));
  if (s_.ik_seed_tree > 0 && rng_.Bernoulli(s_.ik_seed_tree)) {
    // A node drawn as the tree draws the ones it expands: a root found from it is in the
    // tree's arm posture, a short way from the tree, where a random seed's is anywhere.
    const int seed = tree_.DrawByWeight();
    ws_.q_c = ws_.Q(std::max(seed, 0));
  } else {
    RandomConfigurationInto(ws_.q_c);
  }
  PlanCounters& counters = c_.result.counters;
  ++counters.ik_attempts;
  ++tries_at_goal_[goal];
  if (SteerToPose(c_.robot, ws_.collision.kin, p_.goals[goal], s_.ik.steering, ws_.q_c).status !=
      SteerStatus::kReached) {
    return -1;
  }
  if (!ConfigurationFree(*p_.collision, ws_.collision, ws_.q_c) ||
      !FollowUpAt(p_, ws_.collision, ws_.q_c, goal)) {
    return -1;
  }
  ++roots_at_goal_[goal];
  ++counters.ik_goals;
  return AddRoot(ws_.q_c);
}

int GoalForest::ConnectionSource(const Eigen::Ref<const VecX>& q) {
  for (int v = tree_index_.size(); v < ws_.size(); ++v) tree_index_.Insert(ws_.Q(v).data());
  if (s_.connect_tries <= 0) return tree_index_.NearestOne(q.data());
  constexpr int kCandidates = 16;
  int ids[kCandidates];
  double dists[kCandidates];
  const int count = tree_index_.Nearest(q.data(), kCandidates, ids, dists);
  int least = -1;
  for (int i = 0; i < count; ++i) {
    const int v = ids[i];
    if (ws_.connect_failures[v] < s_.connect_tries) return v;
    if (least < 0 || ws_.connect_failures[v] < ws_.connect_failures[least]) least = v;
  }
  return least;
}

int GoalForest::GrowTowardRandom() {
  RandomConfigurationInto(ws_.q_c);
  double d = 0;
  const int nearest = nodes_.NearestOne(ws_.q_c.data(), &d);
  // A branch that failed the fine check is left as it is: grown further, it would only fill
  // the space around it with more nodes that can never be grafted.
  if (Blocked(nearest)) return -1;
  const Eigen::Map<const VecX> q_near = Q(nearest);
  if (d > s_.forest_step) ws_.q_c = q_near + (ws_.q_c - q_near) * (s_.forest_step / d);
  return Extend(nearest);
}

int GoalForest::Extend(int from) {
  const Eigen::Map<const VecX> q_from = Q(from);
  VecX& delta = ws_.q_a;
  delta = ws_.q_c - q_from;  // sized scratch: no allocation
  const double resolution = Resolution();
  const int steps =
      std::max(1, static_cast<int>(std::ceil(delta.cwiseAbs().maxCoeff() / resolution)));
  // RRT's extend: as far toward the target as the motion is free. Near an IK goal in clutter
  // (the hand between objects on a shelf) nearly every full step collides somewhere.
  int free = 0;
  for (int i = 1; i <= steps; ++i) {
    ws_.q_b = q_from + delta * (double(i) / steps);
    if (!ConfigurationFree(*p_.collision, ws_.collision, ws_.q_b)) break;
    free = i;
  }
  // At least two of the tree's coarse steps: shorter ones only crowd the same spot.
  if (free * resolution < 2 * s_.collision_resolution - 1e-12) return -1;
  ws_.q_c = q_from + delta * (double(free) / steps);
  parent_.push_back(from);
  verdicts_.push_back(s_.forest_fine ? 1 : 0);
  blocked_.push_back(0);
  return nodes_.Insert(ws_.q_c.data());
}

int GoalForest::GrowAlongRoadmap() {
  const int f = static_cast<int>(rng_.UniformIndex(parent_.size()));
  if (Blocked(f)) return -1;
  ws_.q_c = Q(f);
  hull_.resize(ws_.hull_dim);
  StackHullPoints(p_.hull(), c_.X_BW * TcpPoseAt(c_.robot, ws_.collision.kin, ws_.q_c),
                  hull_.data());
  const EeHeuristic& eh = ws_.heuristic;
  int v = -1;
  eh.Value(hull_.data(), &v);
  if (v < 0) return -1;
  int target = -1, seen = 0;
  eh.ForEachNeighbour(v, [&](int w) {
    if (!eh.closed(w) || !(eh.g2(w) > eh.g2(v))) return;
    if (rng_.UniformIndex(++seen) == 0) target = w;  // uniform over the candidates
  });
  if (target < 0) return -1;
  // The steering gives the configuration with the hand at the neighbour (in the node's arm
  // posture); the forest's edge to it is the straight line the tree would copy in a graft.
  SteerToPose(c_.robot, ws_.collision.kin, eh.pose_world(target), s_.steering, ws_.q_c);
  return Extend(f);
}

bool GoalForest::Blocked(int f) {
  walk_.clear();
  bool blocked = false;
  for (int v = f; v >= 0; v = parent_[v]) {
    if (blocked_[v] || verdicts_[v] < 0) {
      blocked = true;
      blocked_[v] = 1;
      break;
    }
    walk_.push_back(v);
  }
  if (blocked) {
    for (const int v : walk_) blocked_[v] = 1;
  }
  return blocked;
}

int GoalForest::Step(bool stalled, bool* stop) {
  const int n = ws_.n;
  // The pool of roots, and one more per ik_goal_growth forest steps once it is full: a search
  // whose first roots all sit where the forest cannot leave keeps getting new chances.
  const uint64_t pool = static_cast<uint64_t>(s_.ik_goal_pool) +
                        (s_.ik_goal_growth > 0 ? steps_ / s_.ik_goal_growth : 0);
  ++steps_;
  if (static_cast<uint64_t>(roots_) < pool) TryIkRoot();
  if (parent_.empty()) return -1;
  // RRT-Connect: the forest extends, then the tree's nearest node tries to reach the new
  // forest node in a straight line; on success the forest branch is grafted onto the tree.
  // The forest's growth: along R_ee out of the clutter, or toward a random configuration.
  // The former only once the search has stalled: its grafts bring other arm postures, dearer
  // first solutions where the tree would soon have found its own.
  int f = tree_.heuristic_ready() && stalled && s_.forest_roadmap > 0 &&
                  rng_.Bernoulli(s_.forest_roadmap)
              ? GrowAlongRoadmap()
              : GrowTowardRandom();
  if (f < 0) f = static_cast<int>(rng_.UniformIndex(parent_.size()));
  if (Blocked(f)) return -1;
  int from = ConnectionSource(Q(f));
  if (ws_.fine[from] < 0) return -1;  // below an edge that failed the fine check
  if (c_.Bounded(ws_.g[from])) return -1;
  if (!tree_.StraightEdge(ws_.Q(from), Q(f))) return -1;
  const int waypoints = static_cast<int>(ws_.steer.size()) / n;
  const int free = tree_.FreePrefix(from);
  PlanCounters& counters = c_.result.counters;
  if (free < waypoints) {
    ++counters.rejected_collision;
    if (free == 0) {
      ++ws_.connect_failures[from];  // see ConnectionSource
      return -1;
    }
    ws_.steer.resize(static_cast<size_t>(free) * n);
    const double g = ws_.g[from] + tree_.EdgeCostAndEnd(from);
    if (c_.Bounded(g)) return -1;
    return tree_.AddEdgeNode(from, g, stop);
  }
  // Connected: the tree follows the forest branch from f down to its root, an IK goal. The
  // connection passes the fine check of solutions first when the graft can end in a solution
  // (DISP's triangle inequality bounds the branch's cost from below): one that fails would
  // leave a branch of the tree whose every solution fails it.
  const double g_connect = ws_.g[from] + tree_.EdgeCostAndEnd(from);
  if (c_.Bounded(g_connect)) return -1;
  int root = f;
  while (parent_[root] >= 0) root = parent_[root];
  EdgeOrigin origin{.grafted = true, .forest_edge = -1};  // the connection is the tree's own edge
  origin.fine_checked =
      !s_.branch_and_bound ||
      g_connect + Disp(p_.hull(), tree_.edge_end_pose(),
                       TcpPoseAt(c_.robot, ws_.collision.kin, Q(root))) <
          c_.incumbent.tree_cost;
  if (origin.fine_checked && !tree_.EdgeFreeFine(from)) {
    ++counters.rejected_collision;
    return -1;
  }
  int node = -1;
  for (int v = f, child = -1; v >= 0 && !*stop; child = v, v = parent_[v]) {
    double g = g_connect;
    if (node >= 0) {
      tree_.StraightEdge(ws_.Q(from), Q(v));
      origin.forest_edge = child;
      g = ws_.g[from] + tree_.EdgeCostAndEnd(from);
    }
    if (c_.Bounded(g)) break;
    node = tree_.AddEdgeNode(from, g, stop, origin);
    from = node;
  }
  return node;
}

}  // namespace jist::detail
