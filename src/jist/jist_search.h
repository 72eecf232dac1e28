// One run of JIST's Algorithm 1 over a JistWorkspace. The planner's internals, in two files:
// jist_search.cc, the tree (selection, Jacobian-steered edges toward the A*'s poses, solutions,
// the loop), and jist_goal_forest.cc, the direct sweep and the forest rooted at IK goal
// configurations that the tree meets by RRT-Connect steps. Not API: users call SolveJist
// (jist_planner.h).
#pragma once

#include <cstdint>
#include <limits>
#include <vector>

#include "jist/jist_planner.h"
#include "planning/path_retarget.h"
#include "planning/path_shortcut.h"
#include "planning/kdtree.h"

namespace jist::detail {

using Action = JistWorkspace::Action;
using Kind = JistWorkspace::ActionKind;
using Candidates = JistWorkspace::Candidates;

inline constexpr double kInf = std::numeric_limits<double>::infinity();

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
  // Whether the whole edge is free: FreePrefix(from) == its waypoints, decided by the same
  // configurations, in an order that finds a collision sooner (WaypointsFreeEndFirst).
  bool EdgeFree(int from);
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

}  // namespace jist::detail
