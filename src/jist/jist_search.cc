#include "jist/jist_search.h"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "collision/checks.h"
#include "planning/path_tools.h"
#include "kinematics/disp.h"
#include "kinematics/forward.h"

namespace jist::detail {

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

bool Search::EdgeFree(int from) {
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
    // Each shortening is reported as it lands: a hundred attempts with fine checks take tens of
    // milliseconds, and the path after the first few is most of the gain.
    const double c = ShortcutPath(
        p_, ws_.collision, s_.shortcut, shortcut_rng_, candidate_, shortcut_,
        [this] { return term_.TimeUp() || term_.Cancelled(); },
        [&](double cost) {
          if (cost < reported_cost_) report(cost, true);
        });
    ++result.counters.shortcuts;
    if (c < reported_cost_) report(c, false);
  }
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
  // found in a few milliseconds, before the heuristic's tens. Like the A* below, this is work
  // before the first iteration, so a termination already done (cancelled, out of time, no
  // iterations allowed) skips it.
  bool stopped_early = false;
  for (int k = 0; sweep && k < s_.direct_first && direct_next_ < direct_order_.size() &&
                  !stopped_early && !term_.Done(0);
       ++k) {
    ConnectDirect(result, 0, &stopped_early);
  }

  // 3. The heuristic: MSMO A* over R_ee from the goals toward the start; then the nodes the
  // sweep added get their selection weights.
  const auto t_astar = Clock::now();
  if (!stopped_early && !term_.Done(0)) {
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
    // The free part is wanted only when this failure would make the node truncate its edge.
    const bool would_truncate =
        s_.truncate_after >= 0 && ws_.failures[sel] + 1 > s_.truncate_after;
    const int free = would_truncate ? FreePrefix(sel) : EdgeFree(sel) ? waypoints : 0;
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
    if (!heuristic_ready_) {
      result.message = "stopped before the search began";
    } else if (ws_.heuristic.reached_start()) {
      result.message = "no goal configuration reached in time";
    } else {
      result.message = "no goal configuration reached; the end effector's roadmap search "
                       "found no way from the goals to the start";
    }
  }
  return result;
}

}  // namespace jist::detail
