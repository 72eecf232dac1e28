#include "jist/jist_planner.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>

#include "collision/checks.h"
#include "common/check.h"
#include "jist/path_retarget.h"
#include "jist/path_shortcut.h"
#include "jist/path_tools.h"
#include "kinematics/disp.h"
#include "kinematics/forward.h"
#include "planning/kdtree.h"

namespace jist {
namespace {

using Action = JistWorkspace::Action;
using Kind = JistWorkspace::ActionKind;
using Candidates = JistWorkspace::Candidates;

constexpr double kInf = std::numeric_limits<double>::infinity();

// One run of Algorithm 1 over a workspace.
class Search {
 public:
  Search(const PlanningProblem& problem, const JistSettings& settings,
         const Termination& termination, JistWorkspace& ws, Rng& rng)
      : p_(problem), s_(settings), term_(termination), ws_(ws), rng_(rng),
        robot_(*problem.robot), X_BW_(problem.X_WB.inverse()), retarget_settings_(settings.retarget),
        shortcut_rng_(rng.Next()), forest_(ws.n), tree_index_(ws.n) {
    retarget_settings_.steering = settings.steering;
    retarget_settings_.steering.max_steps = settings.retarget.max_steps;
  }

  PlanResult Run();

 private:
  int AddNode(int parent, double g, int goal);
  void Failed(int node);
  int Select();
  void GreedyEdges(int node);
  void FallbackEdges(int node);
  bool PopBest(int node, Action* action);
  bool Steer(int from, const Action& action);
  void AppendInterpolation(const Eigen::Ref<const VecX>& a, const Eigen::Ref<const VecX>& b);
  double EdgeCostAndEnd(int from);
  // How many of the edge's waypoints (ws_.steer), from tree node `from` or from the
  // configuration at `start`, are reached without collision.
  int FreePrefix(int from);
  int FreePrefixFrom(const double* start);
  // The goal the node at (X_WT, q) reaches and can carry on from (its follow-up), or -1.
  int GoalAt(const Transform& X_WT, const Eigen::Ref<const VecX>& q, PlanCounters& counters);
  void PushAction(int node, Kind kind, double h, int target);
  double Weight(int node) const;
  std::vector<VecX> PathTo(int node) const;
  // Whether the tree's path to the node passes the fine check of solutions; each edge is
  // checked once (ws_.fine).
  bool PathFreeFine(int node);
  // Whether the edge in ws_.steer from the node passes that check.
  bool SteerFreeFine(int from);
  // Adds the node at the end of ws_.steer (edge cost g from sel) and records a solution when
  // it reaches a goal; returns the node. Sets *stop when the search should end.
  int AddEdgeNode(int sel, double g, PlanResult& result, uint64_t iteration, bool* stop);
  // One try of IK at a random goal pose from a random configuration, or from a tree node
  // (ik_seed_tree); a collision-free result whose follow-up is free becomes a root of the
  // goal forest.
  void TryIkGoal(PlanCounters& counters);
  // One step of RRT-Connect between the tree and the IK goal forest; returns the last node
  // added to the tree or -1.
  int ExtendTowardIkGoal(PlanResult& result, uint64_t iteration, bool* stop);
  // Extends the forest's nearest node toward a random configuration by up to forest_step, as far
  // as the motion is free (at least two checks' worth); the new forest node or -1.
  int GrowForest();
  // The forest's edge from node `from` toward ws_.q_c: the straight line as far as it is
  // free (at least two coarse steps); the new forest node or -1.
  int ExtendForest(int from);
  // Steers a random forest node's hand to a neighbour of its nearest R_ee vertex that lies
  // farther from the goals (the A*'s way to the goals, walked backwards), and extends the
  // node toward the configuration reached; the new forest node or -1.
  int GrowForestAlongRoadmap();
  // The next goal of the direct sweep: IK from the start, then a straight edge from the root;
  // returns the node added or -1.
  int ConnectDirect(PlanResult& result, uint64_t iteration, bool* stop);
  // The tree node a straight edge toward the forest node at q starts from: the nearest one,
  // unless connect_tries edges from it collided at once; then the nearest of the 16 nearest
  // that has not, else the one of them with the fewest such failures.
  int NearestTreeNode(const Eigen::Ref<const VecX>& q);
  // The goal forest's edges are checked at the fine resolution of solutions (forest_fine):
  // grown near the goals, among the clutter, they are the edges that graze something.
  double ForestResolution() const {
    return s_.forest_fine ? p_.solution_resolution : s_.collision_resolution;
  }
  void RandomConfigurationInto(VecX& q);
  // Recomputes the heuristic without the goals IK found no root at in refocus_tries tries,
  // when other goals have roots, and resets every node's heuristic, weight and actions.
  void Refocus(PlanResult& result);
  // Sets the node weights and the root's f_ref_ from the heuristic just computed.
  void ReweighNodes();

  const PlanningProblem& p_;
  const JistSettings& s_;
  const Termination& term_;
  JistWorkspace& ws_;
  Rng& rng_;
  const RobotModel& robot_;
  const Transform X_BW_;
  int kappa_ = 1;
  double f_ref_ = 1;
  double best_cost_ = kInf;  // the tree's: branch and bound prunes against it
  int best_node_ = -1;
  // The best path so far: the tree's path to a goal, or its shortcut, whichever is cheaper.
  std::vector<VecX> best_path_, candidate_;
  double reported_cost_ = kInf;
  int reported_goal_ = -1;
  ShortcutWorkspace shortcut_;
  RetargetSettings retarget_settings_;  // the tree's steering
  RetargetWorkspace retarget_;
  // True while ExtendTowardIkGoal adds a forest branch to the tree: its edges passed the fine
  // check already, and a solution found then ends at an IK root, perhaps in another arm posture
  // than the start's (re-targeted).
  bool grafting_ = false;
  // Its own stream, so the tree grows the same with or without shortcuts.
  Rng shortcut_rng_;
  uint64_t iteration_ = 0;
  // The end of the edge being tried: its hull points (base frame) and TCP pose.
  std::vector<double> end_hull_, prev_hull_;
  Transform end_X_WT_ = Transform::Identity();
  // Marks for GreedyEdges (no duplicate targets), stamped per call.
  std::vector<uint32_t> mark_;
  uint32_t stamp_ = 0;
  // A forest in joint space rooted at goal configurations found by IK (other arm postures at
  // the goals than the tree's): n values and a parent per node, roots first-come.
  KdTree<EuclideanMetric> forest_{1};
  std::vector<int> forest_parent_;
  // The forest's extensions are checked at the tree's coarse resolution; the fine check of
  // solutions sees a forest edge when a graft of it reaches a goal. Its verdict per forest
  // edge (node -> parent: 0 not checked yet, 1 free, -1 colliding) is kept here, so a branch
  // that failed is never grafted again (grafted, it would fail once more each time, as new
  // tree nodes), nor grown further.
  std::vector<int8_t> forest_fine_;
  std::vector<uint8_t> forest_blocked_;  // 1: the way to the root has a colliding edge
  std::vector<int> forest_walk_;
  // Whether the way from forest node f to its root has an edge known to collide.
  bool ForestBlocked(int f);
  int graft_edge_ = -1;  // the forest edge the tree edge being added copies, or -1
  bool graft_checked_ = false;  // the graft's connection passed the fine check
  int forest_roots_ = 0;
  std::vector<int> roots_at_goal_;  // IK roots found per goal
  std::vector<int> tries_at_goal_;  // IK tries of the goal forest per goal
  std::vector<char> focus_;         // the goals the heuristic was last computed from
  uint64_t next_refocus_ = 0;
  double refocus_time_ = 0;  // s, counted as A* time
  // The search has gone stall_after iterations without a solution: the forest grows along
  // R_ee too, and takes stalled_ik_goal_bias of the iterations until a solution.
  bool stalled_ = false;
  Eigen::Map<const VecX> ForestQ(int f) const { return {forest_.point(f), ws_.n}; }
  // The tree's configurations for nearest-node queries, brought up to date when queried.
  KdTree<EuclideanMetric> tree_index_{1};
  // The direct sweep: goal indices nearest (DISP from the start) first, and the next one.
  std::vector<int> direct_order_;
  size_t direct_next_ = 0;
  /// Goals the sweep tried before the A* without solving: their turns in the loop pass
  /// without redoing them (their verdict cannot change), so the search after such a sweep
  /// makes the same draws, and grows the same tree, as one without it.
  size_t direct_known_ = 0;
  uint64_t forest_iterations_ = 0;
  uint64_t forest_steps_ = 0;  // calls of ExtendTowardIkGoal
  bool heuristic_ready_ = false;
};

double Search::Weight(int node) const {
  // Nodes with a low cost-to-come plus heuristic are drawn more often, nodes that failed to
  // expand less; none has weight 0.
  const double f = ws_.g[node] + ws_.h[node];
  return std::pow(f_ref_ / (f + 0.01 * f_ref_), s_.selection_power) /
         std::pow(1.0 + ws_.failures[node], s_.failure_decay);
}

void Search::Failed(int node) {
  ++ws_.failures[node];
  if (ws_.selection.weight(node) > 0) ws_.selection.Set(node, Weight(node));
}

int Search::GoalAt(const Transform& X_WT, const Eigen::Ref<const VecX>& q,
                   PlanCounters& counters) {
  bool at_pose = false;
  for (size_t g = 0; g < p_.goals.size(); ++g) {
    const Transform& G = p_.goals[g];
    if ((X_WT.translation() - G.translation()).norm() <= p_.goal_position_tolerance &&
        RotationAngle(X_WT.linear(), G.linear()) <= p_.goal_rotation_tolerance) {
      at_pose = true;
      if (FollowUpAt(p_, ws_.collision, VecX(q), static_cast<int>(g))) return static_cast<int>(g);
    }
  }
  if (at_pose) ++counters.rejected_follow_up;
  return -1;
}

// Appends the node whose configuration is the last of ws_.steer (or the start, for the root)
// and whose hull and pose are end_hull_ / end_X_WT_.
int Search::AddNode(int parent, double g, int goal) {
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
  ws_.node_iteration.push_back(iteration_);
  ws_.failures.push_back(0);
  ws_.connect_failures.push_back(0);
  // A graft's connection passed the fine check already; its forest edges share the forest's.
  ws_.fine.push_back(parent < 0 || (grafting_ && graft_edge_ < 0 && graft_checked_) ? 1 : 0);
  ws_.forest_edge.push_back(grafting_ ? graft_edge_ : -1);
  ws_.selection.Add(Weight(id));
  return id;
}

int Search::Select() {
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
    if (s_.branch_and_bound && ws_.g[node] >= best_cost_) {
      ws_.selection.Set(node, 0.0);
      continue;
    }
    return node;
  }
  return 0;
}

void Search::PushAction(int node, Kind kind, double h, int target) {
  ws_.actions.push_back({kind, h, target});
  ++ws_.action_count[node];
}

// Target poses traced along the A* search tree from the closed vertex nearest the node:
// its closed neighbours with a better heuristic than the node, then its predecessor's, and so
// on toward the goals; goal poses fill the rest.
void Search::GreedyEdges(int node) {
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
void Search::FallbackEdges(int node) {
  ws_.action_begin[node] = static_cast<int>(ws_.actions.size());
  ws_.action_count[node] = 0;
  PushAction(node, Kind::kRandom, ws_.h[node], -1);
  if (!ws_.goal_nodes.empty()) {
    PushAction(node, Kind::kGoalConfiguration, 0.0,
               ws_.goal_nodes[rng_.UniformIndex(ws_.goal_nodes.size())]);
  }
  ws_.candidates[node] = Candidates::kSome;
}

bool Search::PopBest(int node, Action* action) {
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

void Search::AppendInterpolation(const Eigen::Ref<const VecX>& a, const Eigen::Ref<const VecX>& b) {
  const double largest = (b - a).cwiseAbs().maxCoeff();
  if (largest < 1e-9) return;
  const int steps = std::max(1, static_cast<int>(std::ceil(largest / s_.steering.max_joint_step)));
  for (int i = 1; i <= steps; ++i) {
    ws_.q_b = a + (b - a) * (double(i) / steps);
    ws_.steer.insert(ws_.steer.end(), ws_.q_b.data(), ws_.q_b.data() + ws_.n);
  }
}

// Fills ws_.steer with the waypoints from the node (excluded) along the action.
bool Search::Steer(int from, const Action& action) {
  ws_.steer.clear();
  ws_.steer_poses.clear();
  ws_.q_a = ws_.Q(from);
  switch (action.kind) {
    case Kind::kPose: {
      // Jacobian pseudo-inverse steering toward the target pose.
      ws_.q_b = ws_.q_a;
      SteerToPose(robot_, ws_.collision.kin, ws_.heuristic.pose_world(action.target), s_.steering,
                  ws_.q_b, &ws_.steer, &ws_.steer_poses);
      break;
    }
    case Kind::kGoalConfiguration:
      AppendInterpolation(ws_.q_a, ws_.Q(action.target));
      break;
    case Kind::kRandom: {
      const double duration = rng_.Uniform(s_.random_duration_min, s_.random_duration_max);
      VecX& end = ws_.q_c;
      for (int i = 0; i < ws_.n; ++i) {
        const double v = rng_.Uniform(-1, 1) * robot_.max_velocity()[i];
        end[i] = std::clamp(ws_.q_a[i] + v * duration, robot_.lower()[i], robot_.upper()[i]);
      }
      AppendInterpolation(ws_.q_a, end);
      break;
    }
  }
  return !ws_.steer.empty();
}

// DISP summed along the edge (eq. 2); leaves the end's hull and TCP pose in end_*.
double Search::EdgeCostAndEnd(int from) {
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
                       : TcpPoseAt(robot_, ws_.collision.kin,
                                   Eigen::Map<const VecX>(ws_.steer.data() + static_cast<size_t>(i) * n, n));
    StackHullPoints(p_.hull(), X_BW_ * end_X_WT_, end_hull_.data());
    cost += DispStacked(prev_hull_.data(), end_hull_.data(), dim / 3);
    prev_hull_ = end_hull_;
  }
  return cost;
}

int Search::FreePrefix(int from) {
  return FreePrefixFrom(ws_.q.data() + static_cast<size_t>(from) * ws_.n);
}

int Search::FreePrefixFrom(const double* start) {
  const int n = ws_.n;
  const int count = static_cast<int>(ws_.steer.size()) / n;
  const double* previous = start;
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

std::vector<VecX> Search::PathTo(int node) const {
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

bool Search::PathFreeFine(int node) {
  ws_.chain.clear();
  for (int v = node; ws_.parent[v] >= 0; v = ws_.parent[v]) {
    const int e = ws_.forest_edge[v];
    if (ws_.fine[v] == 0 && e >= 0) ws_.fine[v] = forest_fine_[e];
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
    if (ws_.forest_edge[v] >= 0) forest_fine_[ws_.forest_edge[v]] = ws_.fine[v];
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

bool Search::SteerFreeFine(int from) {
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

int Search::AddEdgeNode(int sel, double g, PlanResult& result, uint64_t iteration, bool* stop) {
  const int goal =
      GoalAt(end_X_WT_, Eigen::Map<const VecX>(ws_.steer.data() + ws_.steer.size() - ws_.n, ws_.n),
             result.counters);
  const int node = AddNode(sel, g, goal);
  if (goal < 0) return node;
  ws_.goal_nodes.push_back(node);
  if (!(g < best_cost_)) return node;
  if (!PathFreeFine(node)) {
    ++result.counters.rejected_solutions;
    return node;
  }
  best_cost_ = g;
  best_node_ = node;
  *stop = term_.stop_at_first_solution();
  if (g < reported_cost_) {
    best_path_ = PathTo(node);
    reported_cost_ = g;
    reported_goal_ = goal;
    result.history.push_back({term_.Elapsed(), g, iteration});
  }
  // The tree goes on from its own path; the re-targeted and shortcut ones are only reported.
  // Not for a first solution that ends the search: that one is wanted as soon as it is found.
  const bool retarget = grafting_ && s_.retarget.starts > 0;
  if (*stop || (!retarget && s_.shortcut.attempts == 0)) return node;
  auto report = [&](double cost, bool keep_candidate) {
    if (keep_candidate) {
      best_path_ = candidate_;
    } else {
      std::swap(best_path_, candidate_);
    }
    reported_cost_ = cost;
    reported_goal_ = goal;
    result.history.push_back({term_.Elapsed(), cost, iteration});
  };
  candidate_ = PathTo(node);
  // Re-targeting first: a path that swings the arm into another posture is not worth
  // shortcutting when the same goal pose is reached in the start's.
  if (retarget && !term_.TimeUp() && !term_.Cancelled()) {
    ++result.counters.retargets;
    const double c = RetargetPath(p_, ws_.collision, retarget_settings_, goal, g, candidate_,
                                  retarget_);
    if (c < g) {
      ++result.counters.retargeted;
      if (c < reported_cost_) report(c, s_.shortcut.attempts > 0);
    }
  }
  if (s_.shortcut.attempts > 0) {
    const double c =
        ShortcutPath(p_, ws_.collision, s_.shortcut, shortcut_rng_, candidate_, shortcut_,
                     [this] { return term_.TimeUp() || term_.Cancelled(); });
    ++result.counters.shortcuts;
    if (c < reported_cost_) report(c, false);
  }
  return node;
}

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
  if (FreePrefix(0) < static_cast<int>(ws_.steer.size()) / ws_.n) {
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

void Search::ReweighNodes() {
  f_ref_ = std::max(1e-3, ws_.h[0]);
  for (int v = 0; v < ws_.size(); ++v) {
    if (ws_.selection.weight(v) > 0) ws_.selection.Set(v, Weight(v));
  }
}

void Search::Refocus(PlanResult& result) {
  // The A* checks the free-flying hand only, so it also leads to goal poses that the arm
  // cannot take (a top grasp under a shelf board): the tree then crowds the hand a centimetre
  // from such a goal for good. IK from random configurations tells them apart: tens of tries
  // at each goal, and only the ones the arm can take have roots. A goal is left out only
  // after refocus_tries tries without one: with a hundred placements and a pool of eight
  // roots, most goals have had no try at all.
  std::vector<char> focus(p_.goals.size(), 0);
  bool some = false, all = true;
  for (size_t g = 0; g < focus.size(); ++g) {
    some = some || roots_at_goal_[g] > 0;
    focus[g] = roots_at_goal_[g] > 0 || tries_at_goal_[g] < s_.refocus_tries;
    all = all && focus[g];
  }
  if (!some || focus == focus_) return;
  const auto t0 = std::chrono::steady_clock::now();
  ws_.heuristic.Compute(p_, ws_.collision, s_.heuristic, all ? nullptr : &focus);
  ++result.counters.refocuses;
  result.counters.astar_expansions += ws_.heuristic.expansions();
  focus_ = focus;
  for (int v = 0; v < ws_.size(); ++v) {
    if (ws_.goal_of_node[v] < 0) {
      ws_.h[v] = ws_.heuristic.Value(ws_.hull.data() + static_cast<size_t>(v) * ws_.hull_dim);
    }
    // The targets of the old heuristic lead to the old goals.
    ws_.candidates[v] = Candidates::kNone;
    ws_.action_count[v] = 0;
  }
  ws_.actions.clear();
  ReweighNodes();
  refocus_time_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

PlanResult Search::Run() {
  using Clock = std::chrono::steady_clock;
  PlanResult result;
  const auto t0 = Clock::now();
  if (!ProblemUsable(p_, ws_.collision, &result)) return result;

  // 1. The tree's root, at the start (its heuristic comes with the A* below).
  ws_.Clear();
  ws_.hull_dim = p_.robot ? 3 * static_cast<int>(p_.hull().cols()) : 0;
  end_hull_.resize(ws_.hull_dim);
  prev_hull_.resize(ws_.hull_dim);
  end_X_WT_ = TcpPoseAt(robot_, ws_.collision.kin, p_.q_start);
  StackHullPoints(p_.hull(), X_BW_ * end_X_WT_, end_hull_.data());
  ws_.steer.clear();
  ws_.steer_poses.clear();
  const int root_goal = GoalAt(end_X_WT_, p_.q_start, result.counters);
  AddNode(-1, 0.0, root_goal);
  if (root_goal >= 0) {
    ws_.goal_nodes.push_back(0);
    best_cost_ = 0;
    best_node_ = 0;
    best_path_ = {p_.q_start};
    reported_cost_ = 0;
    reported_goal_ = root_goal;
    result.history.push_back({term_.Elapsed(), 0.0, 0});
  }

  const bool sweep = s_.direct_connect && s_.ik_goal_bias > 0;
  if (sweep) {
    const Eigen::Matrix3Xd& hull = p_.hull();
    const Transform X_start = TcpPoseAt(robot_, ws_.collision.kin, p_.q_start);
    std::vector<std::pair<double, int>> by_distance;
    for (size_t g = 0; g < p_.goals.size(); ++g) {
      by_distance.emplace_back(Disp(hull, X_start, p_.goals[g]), static_cast<int>(g));
    }
    std::sort(by_distance.begin(), by_distance.end());
    direct_order_.clear();
    for (const auto& [d, g] : by_distance) direct_order_.push_back(g);
  }

  // 2. The nearest goals' straight lines first: on an open table the first solution is there,
  // found in a few milliseconds, before the heuristic's tens.
  bool stopped_early = false;
  for (int k = 0;
       sweep && k < s_.direct_first && direct_next_ < direct_order_.size() && !stopped_early;
       ++k) {
    ConnectDirect(result, 0, &stopped_early);
  }

  // 3. The heuristic: MSMO A* over R_ee from the goals toward the start; then the nodes the
  // sweep added get their selection weights.
  const auto t_astar = Clock::now();
  if (!stopped_early) {
    direct_known_ = direct_next_;
    direct_next_ = 0;
    ws_.heuristic.Compute(p_, ws_.collision, s_.heuristic);
    heuristic_ready_ = true;
    result.counters.astar_expansions = ws_.heuristic.expansions();
    const int V = ws_.heuristic.num_roadmap_vertices();
    kappa_ = s_.kappa > 0 ? s_.kappa : 2 * static_cast<int>(std::ceil(std::log(double(V))));
    if (ws_.goal_of_node[0] < 0) ws_.h[0] = ws_.heuristic.Value(ws_.hull.data());
    ReweighNodes();
  }
  focus_.assign(p_.goals.size(), 1);
  roots_at_goal_.assign(p_.goals.size(), 0);
  tries_at_goal_.assign(p_.goals.size(), 0);
  next_refocus_ = s_.refocus_after;
  const auto t1 = Clock::now();
  result.counters.time_astar = std::chrono::duration<double>(t1 - t_astar).count();

  // 4. The tree.
  uint64_t iteration = 0;
  int new_node = -1;
  for (; !stopped_early && !term_.Done(iteration); ++iteration) {
    iteration_ = iteration;
    if (iteration == next_refocus_ && s_.refocus_after > 0 && best_node_ < 0) {
      next_refocus_ += s_.refocus_after;
      Refocus(result);
    }
    // Select: the node just added if it improved on its parent, else a weighted draw.
    int sel;
    if (new_node >= 0 && ws_.h[new_node] < ws_.h[ws_.parent[new_node]]) {
      sel = new_node;
    } else {
      sel = Select();
    }
    new_node = -1;
    // A search that stalls is one whose Jacobian steering keeps the tree in an arm posture
    // that cannot reach the goals (a joint at its limit): the forest brings the others.
    if (!stalled_ && best_node_ < 0 && iteration >= static_cast<uint64_t>(s_.stall_after)) {
      stalled_ = true;
    }
    const double ik_goal_bias = s_.ik_goal_bias > 0 && stalled_ && best_node_ < 0
                                    ? std::max(s_.ik_goal_bias, s_.stalled_ik_goal_bias)
                                    : s_.ik_goal_bias;
    if (ik_goal_bias > 0 && rng_.Bernoulli(ik_goal_bias)) {
      bool stop = false;
      if (direct_next_ < direct_order_.size() && forest_iterations_++ % 2 == 0) {
        ConnectDirect(result, iteration, &stop);
      } else {
        ExtendTowardIkGoal(result, iteration, &stop);
      }
      if (stop) {
        ++iteration;
        break;
      }
      continue;
    }
    if (ws_.candidates[sel] == Candidates::kNone) {
      GreedyEdges(sel);
    } else if (ws_.candidates[sel] == Candidates::kExhausted) {
      FallbackEdges(sel);
    }
    Action action;
    if (!PopBest(sel, &action)) continue;
    if (!Steer(sel, action)) {
      ++result.counters.steer_failures;
      Failed(sel);
      continue;
    }
    double g = ws_.g[sel] + EdgeCostAndEnd(sel);
    if (s_.branch_and_bound && g >= best_cost_) {
      ++result.counters.rejected_bound;
      Failed(sel);
      continue;
    }
    const int waypoints = static_cast<int>(ws_.steer.size()) / ws_.n;
    const int free = FreePrefix(sel);
    if (free < waypoints) {
      ++result.counters.rejected_collision;
      Failed(sel);
      if (s_.truncate_after < 0 || ws_.failures[sel] <= s_.truncate_after || free == 0) continue;
      // A node whose edges keep colliding keeps the collision-free part of this one: the
      // tree creeps along the obstacle instead of retrying edges that cannot pass it.
      ws_.steer.resize(static_cast<size_t>(free) * ws_.n);
      g = ws_.g[sel] + EdgeCostAndEnd(sel);
    }
    bool stop = false;
    new_node = AddEdgeNode(sel, g, result, iteration, &stop);
    if (stop) {
      ++iteration;
      break;
    }
  }

  // 5. The result.
  const auto t2 = Clock::now();
  result.counters.time_astar += refocus_time_;
  result.counters.time_tree =
      std::chrono::duration<double>(t2 - t0).count() - result.counters.time_astar;
  result.counters.time_total = std::chrono::duration<double>(t2 - t0).count();
  result.counters.iterations = iteration;
  result.counters.tree_size = ws_.size();
  result.counters.configuration_checks = ws_.collision.counters.configurations;
  result.counters.gripper_checks = ws_.collision.counters.gripper_poses;
  result.counters.motion_checks = ws_.collision.counters.motions;
  if (best_node_ >= 0) {
    result.status = PlanStatus::kSolved;
    result.path = best_path_;
    result.cost = reported_cost_;
    result.goal_index = reported_goal_;
    result.time_to_first = result.history.front().time;
  } else if (term_.Cancelled()) {
    result.status = PlanStatus::kCancelled;
  } else if (term_.TimeUp()) {
    result.status = PlanStatus::kTimeout;
  } else {
    result.status = PlanStatus::kIterationLimit;
  }
  if (!result.solved()) {
    result.message = ws_.heuristic.reached_start()
                         ? "no goal configuration reached in time"
                         : "no goal configuration reached; the end effector's roadmap search "
                           "found no way from the goals to the start";
  }
  return result;
}

}  // namespace

JistWorkspace::JistWorkspace(const PlanningProblem& problem)
    : collision(*problem.collision), n(problem.robot->num_joints()) {
  q_a.resize(n);
  q_b.resize(n);
  q_c.resize(n);
}

void JistWorkspace::Clear() {
  q.clear();
  hull.clear();
  parent.clear();
  g.clear();
  h.clear();
  edge_begin.clear();
  edge_count.clear();
  waypoints.clear();
  candidates.clear();
  action_begin.clear();
  action_count.clear();
  actions.clear();
  selection = WeightedSampler();
  goal_nodes.clear();
  goal_of_node.clear();
  node_iteration.clear();
  failures.clear();
  connect_failures.clear();
  fine.clear();
  forest_edge.clear();
  chain.clear();
  steer.clear();
  steer_poses.clear();
}

PlanResult SolveJist(const PlanningProblem& problem, const JistSettings& settings,
                     const Termination& termination, JistWorkspace& workspace, Rng& rng) {
  return Search(problem, settings, termination, workspace, rng).Run();
}

JistSettings ParseJistSettings(const PlannerOptions& options) {
  JistSettings s;
  OptionReader r(options, "jist");
  s.kappa = r.Integer("kappa", s.kappa, 0, 1000);
  s.collision_resolution = r.Number("resolution", s.collision_resolution, 1e-4, 0.5);
  s.steering.max_steps = r.Integer("steer_steps", s.steering.max_steps, 1, 10000);
  s.steering.max_joint_step = r.Number("joint_step", s.steering.max_joint_step, 1e-4, 1.0);
  s.selection_power = r.Number("selection_power", s.selection_power, 0, 20);
  s.uniform_selection = r.Number("uniform_selection", s.uniform_selection, 0, 1);
  s.failure_decay = r.Number("failure_decay", s.failure_decay, 0, 10);
  s.steering.limit_avoidance = r.Number("limit_avoidance", s.steering.limit_avoidance, 0, 10);
  s.branch_and_bound = r.Flag("bab", s.branch_and_bound);
  s.truncate_after = r.Integer("truncate_after", s.truncate_after, -1, 1000000);
  s.ik_goal_bias = r.Number("ik_goal_bias", s.ik_goal_bias, 0, 1);
  s.ik_goal_pool = r.Integer("ik_goal_pool", s.ik_goal_pool, 1, 10000);
  s.ik_goal_growth = r.Integer("ik_goal_growth", s.ik_goal_growth, 0, 1000000000);
  s.forest_step = r.Number("forest_step", s.forest_step, 1e-3, 100);
  s.forest_roadmap = r.Number("forest_roadmap", s.forest_roadmap, 0, 1);
  s.stall_after = r.Integer("stall_after", s.stall_after, 0, 1000000000);
  s.stalled_ik_goal_bias = r.Number("stalled_ik_goal_bias", s.stalled_ik_goal_bias, 0, 1);
  s.ik_seed_tree = r.Number("ik_seed_tree", s.ik_seed_tree, 0, 1);
  s.forest_fine = r.Flag("forest_fine", s.forest_fine);
  s.connect_tries = r.Integer("connect_tries", s.connect_tries, 0, 1000000000);
  s.direct_connect = r.Flag("direct_connect", s.direct_connect);
  s.direct_first = r.Integer("direct_first", s.direct_first, 0, 1000000);
  s.shortcut.attempts = r.Integer("shortcut", s.shortcut.attempts, 0, 1000000);
  s.retarget.starts = r.Integer("retarget", s.retarget.starts, 0, 100000);
  s.refocus_after = r.Integer("refocus", s.refocus_after, 0, 1000000000);
  s.refocus_tries = r.Integer("refocus_tries", s.refocus_tries, 1, 1000000);
  s.heuristic.check_stride = r.Integer("astar_stride", s.heuristic.check_stride, 1, 1000);
  r.Finish();
  return s;
}

PlannerInfo JistPlannerInfo() {
  PlannerInfo info;
  info.name = "jist";
  info.description =
      "Jacobian Informed Search Tree (Kimmel et al. 2018): MSMO A* over the end-effector "
      "roadmap guides a Jacobian-steered anytime tree. Settings: kappa=0 (2 ceil(log|V_ee|)), "
      "resolution=0.02, steer_steps=40, joint_step=0.05, selection_power=3, "
      "uniform_selection=0.1, failure_decay=0, limit_avoidance=0.05, truncate_after=3, bab=true, "
      "ik_goal_bias=0.2 (share of iterations spent on RRT-Connect with a forest rooted at IK "
      "goal configurations, after a sweep of straight edges from the start to IK goals; 0 is the "
      "paper's JIST), ik_goal_pool=8, ik_goal_growth=1000 (goal-forest iterations per extra "
      "IK root once the pool is full; 0: never), forest_step=1.0, forest_roadmap=0.5 (share of "
      "the forest's growth steps that steer its hand outward along the A*'s roadmap instead of "
      "toward a random configuration, once the search stalled: stall_after=1000 iterations "
      "without a solution), stalled_ik_goal_bias=0.5 (the forest's share of the iterations "
      "then, until a solution), connect_tries=4 (straight edges toward the forest that may "
      "collide at once from a tree node before one of its 16 nearest neighbours is tried "
      "instead; 0: always the nearest), ik_seed_tree=0.5 (share of the forest's IK tries "
      "seeded from a tree node instead of a random configuration), forest_fine=true (the "
      "forest's edges checked at the solutions' resolution as they grow), "
      "direct_connect=true (that sweep), direct_first=8 (goals it "
      "tries before the heuristic's A*), astar_stride=1 (the A* checks every k-th pose along a roadmap edge; "
      "1: every pose, the paper's), "
      "shortcut=100 (shortcut attempts on each new solution; 0: none, as in the paper), "
      "retarget=16 (waypoints a solution ending in a grafted forest branch steers to its goal "
      "pose again from; 0: none), refocus=2000 (iterations without a solution after which the "
      "heuristic is computed again without the goals IK found no root at in refocus_tries=10 "
      "tries while others have roots; 0: never)";
  info.needs_roadmap = true;
  info.solve = [](const PlanningProblem& problem, const PlannerOptions& options,
                  const Termination& termination, Rng& rng) {
    const JistSettings settings = ParseJistSettings(options);
    JistWorkspace workspace(problem);
    return SolveJist(problem, settings, termination, workspace, rng);
  };
  return info;
}

}  // namespace jist
