#include "jist/jist_search.h"

#include <algorithm>
#include <cmath>

#include "collision/checks.h"
#include "planning/path_tools.h"
#include "kinematics/disp.h"
#include "kinematics/forward.h"

namespace jist::detail {

void Search::RandomConfigurationInto(VecX& q) {
  for (int i = 0; i < ws_.n; ++i) q[i] = rng_.Uniform(robot_.lower()[i], robot_.upper()[i]);
}

void Search::TryIkGoal(PlanCounters& counters) {
  const int goal = static_cast<int>(rng_.UniformIndex(p_.goals.size()));
  if (s_.ik_seed_tree > 0 && rng_.Bernoulli(s_.ik_seed_tree)) {
    // A node drawn as the tree draws the ones it expands: a root found from it is in the
    // tree's arm posture, a short way from the tree, where a random seed's is anywhere.
    const int seed = ws_.selection.Sample(rng_);
    ws_.q_c = ws_.Q(std::max(seed, 0));
  } else {
    RandomConfigurationInto(ws_.q_c);
  }
  ++counters.ik_attempts;
  ++tries_at_goal_[goal];
  if (SteerToPose(robot_, ws_.collision.kin, p_.goals[goal], s_.ik.steering, ws_.q_c).status !=
      SteerStatus::kReached) {
    return;
  }
  if (!ConfigurationFree(*p_.collision, ws_.collision, ws_.q_c) ||
      !FollowUpAt(p_, ws_.collision, ws_.q_c, goal)) {
    return;
  }
  ++roots_at_goal_[goal];
  forest_.Insert(ws_.q_c.data());
  forest_parent_.push_back(-1);
  forest_fine_.push_back(1);
  forest_blocked_.push_back(0);
  ++forest_roots_;
  ++counters.ik_goals;
}

int Search::ConnectDirect(PlanResult& result, uint64_t iteration, bool* stop) {
  if (direct_next_ < direct_known_) {
    ++direct_next_;
    return -1;
  }
  const int goal = direct_order_[direct_next_++];
  ws_.q_c = p_.q_start;
  ++result.counters.ik_attempts;
  if (SteerToPose(robot_, ws_.collision.kin, p_.goals[goal], s_.ik.steering, ws_.q_c).status !=
      SteerStatus::kReached) {
    return -1;
  }
  ws_.steer.clear();
  ws_.steer_poses.clear();
  AppendInterpolation(p_.q_start, ws_.q_c);
  if (ws_.steer.empty()) return -1;
  // The cost first: in clutter most straight edges collide, but most are also dearer than the
  // best solution once there is one.
  const double g = EdgeCostAndEnd(0);
  if (s_.branch_and_bound && g >= best_cost_) return -1;
  if (!EdgeFree(0)) {
    ++result.counters.rejected_collision;
    return -1;
  }
  return AddEdgeNode(0, g, result, iteration, stop);
}

int Search::NearestTreeNode(const Eigen::Ref<const VecX>& q) {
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

int Search::GrowForest() {
  RandomConfigurationInto(ws_.q_c);
  double d = 0;
  const int nearest = forest_.NearestOne(ws_.q_c.data(), &d);
  // A branch that failed the fine check is left as it is: grown further, it would only fill
  // the space around it with more nodes that can never be grafted.
  if (ForestBlocked(nearest)) return -1;
  const Eigen::Map<const VecX> q_near = ForestQ(nearest);
  if (d > s_.forest_step) ws_.q_c = q_near + (ws_.q_c - q_near) * (s_.forest_step / d);
  return ExtendForest(nearest);
}

int Search::ExtendForest(int from) {
  const Eigen::Map<const VecX> q_from = ForestQ(from);
  VecX& delta = ws_.q_a;
  delta = ws_.q_c - q_from;  // sized scratch: no allocation
  const double resolution = ForestResolution();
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
  forest_parent_.push_back(from);
  forest_fine_.push_back(s_.forest_fine ? 1 : 0);
  forest_blocked_.push_back(0);
  return forest_.Insert(ws_.q_c.data());
}

int Search::GrowForestAlongRoadmap() {
  const int f = static_cast<int>(rng_.UniformIndex(forest_parent_.size()));
  if (ForestBlocked(f)) return -1;
  ws_.q_c = ForestQ(f);
  StackHullPoints(p_.hull(), X_BW_ * TcpPoseAt(robot_, ws_.collision.kin, ws_.q_c),
                  end_hull_.data());
  const EeHeuristic& eh = ws_.heuristic;
  int v = -1;
  eh.Value(end_hull_.data(), &v);
  if (v < 0) return -1;
  int target = -1, seen = 0;
  eh.ForEachNeighbour(v, [&](int w) {
    if (!eh.closed(w) || !(eh.g2(w) > eh.g2(v))) return;
    if (rng_.UniformIndex(++seen) == 0) target = w;  // uniform over the candidates
  });
  if (target < 0) return -1;
  // The steering gives the configuration with the hand at the neighbour (in the node's arm
  // posture); the forest's edge to it is the straight line the tree would copy in a graft.
  SteerToPose(robot_, ws_.collision.kin, eh.pose_world(target), s_.steering, ws_.q_c);
  return ExtendForest(f);
}

bool Search::ForestBlocked(int f) {
  forest_walk_.clear();
  bool blocked = false;
  for (int v = f; v >= 0; v = forest_parent_[v]) {
    if (forest_blocked_[v] || forest_fine_[v] < 0) {
      blocked = true;
      forest_blocked_[v] = 1;
      break;
    }
    forest_walk_.push_back(v);
  }
  if (blocked) {
    for (const int v : forest_walk_) forest_blocked_[v] = 1;
  }
  return blocked;
}

int Search::ExtendTowardIkGoal(PlanResult& result, uint64_t iteration, bool* stop) {
  const int n = ws_.n;
  // The pool of roots, and one more per ik_goal_growth forest steps once it is full: a search
  // whose first roots all sit where the forest cannot leave keeps getting new chances.
  const uint64_t pool = static_cast<uint64_t>(s_.ik_goal_pool) +
                        (s_.ik_goal_growth > 0 ? forest_steps_ / s_.ik_goal_growth : 0);
  ++forest_steps_;
  if (static_cast<uint64_t>(forest_roots_) < pool) TryIkGoal(result.counters);
  if (forest_parent_.empty()) return -1;
  // RRT-Connect between the tree and the forest rooted at the IK goals: the forest extends
  // toward a random configuration as far as free, then the tree's nearest node tries to reach the new
  // forest node in a straight line; on success the forest branch is grafted onto the tree.
  // The forest's growth: along R_ee out of the clutter, or toward a random configuration.
  // The former only once the search has stalled: its grafts bring other arm postures, dearer
  // first solutions where the tree would soon have found its own.
  int f = heuristic_ready_ && stalled_ && s_.forest_roadmap > 0 &&
                  rng_.Bernoulli(s_.forest_roadmap)
              ? GrowForestAlongRoadmap()
              : GrowForest();
  if (f < 0) f = static_cast<int>(rng_.UniformIndex(forest_parent_.size()));
  if (ForestBlocked(f)) return -1;
  int from = NearestTreeNode(ForestQ(f));
  if (ws_.fine[from] < 0) return -1;  // below an edge that failed the fine check
  if (s_.branch_and_bound && ws_.g[from] >= best_cost_) return -1;
  ws_.steer.clear();
  ws_.steer_poses.clear();
  AppendInterpolation(ws_.Q(from), ForestQ(f));
  if (ws_.steer.empty()) return -1;
  const int waypoints = static_cast<int>(ws_.steer.size()) / n;
  const int free = FreePrefix(from);
  if (free < waypoints) {
    ++result.counters.rejected_collision;
    if (free == 0) {
      ++ws_.connect_failures[from];  // see NearestTreeNode
      return -1;
    }
    ws_.steer.resize(static_cast<size_t>(free) * n);
    const double g = ws_.g[from] + EdgeCostAndEnd(from);
    if (s_.branch_and_bound && g >= best_cost_) return -1;
    return AddEdgeNode(from, g, result, iteration, stop);
  }
  // Connected: the tree follows the forest branch from f down to its root, an IK goal. The
  // connection passes the fine check of solutions first when the graft can end in a solution
  // (DISP's triangle inequality bounds the branch's cost from below): one that fails would
  // leave a branch of the tree whose every solution fails it.
  const double g_connect = ws_.g[from] + EdgeCostAndEnd(from);
  if (s_.branch_and_bound && g_connect >= best_cost_) return -1;
  int root = f;
  while (forest_parent_[root] >= 0) root = forest_parent_[root];
  graft_checked_ = !s_.branch_and_bound ||
                   g_connect + Disp(p_.hull(), end_X_WT_,
                                    TcpPoseAt(robot_, ws_.collision.kin, ForestQ(root))) <
                       best_cost_;
  if (graft_checked_ && !SteerFreeFine(from)) {
    ++result.counters.rejected_collision;
    return -1;
  }
  int node = -1;
  grafting_ = true;
  graft_edge_ = -1;  // the connection is the tree's own edge
  for (int v = f, child = -1; v >= 0 && !*stop; child = v, v = forest_parent_[v]) {
    double g = g_connect;
    if (node >= 0) {
      ws_.steer.clear();
      ws_.steer_poses.clear();
      AppendInterpolation(ws_.Q(from), ForestQ(v));
      graft_edge_ = child;
      g = ws_.g[from] + EdgeCostAndEnd(from);
    }
    if (s_.branch_and_bound && g >= best_cost_) break;
    node = AddEdgeNode(from, g, result, iteration, stop);
    from = node;
  }
  grafting_ = false;
  return node;
}

}  // namespace jist::detail
