// JIST's tree (Algorithm 1 of the paper): its nodes, the weighted selection, the actions
// (target poses traced along the A*'s search tree, then random controls and goal
// configurations), the Jacobian-steered edges with their cost, collision and branch-and-bound
// checks, and the solutions at the goals, fine-checked before they count. The direct sweep and
// the goal forest add their straight edges through the same checks (StraightEdge, AddEdgeNode).
// The tree's arrays live in the JistWorkspace. Not API.
#pragma once

#include <cstdint>
#include <vector>

#include "jist/search_context.h"
#include "jist/solution_polish.h"

namespace jist::detail {

// The verdict of the fine check of solutions per goal-forest edge (forest node -> its parent):
// 0 not checked yet, 1 free, -1 colliding. The forest grows it; a tree edge that copies a
// forest edge (a graft) shares its verdict, so a branch that failed is never grafted again.
using ForestEdgeVerdicts = std::vector<int8_t>;

// Where a new tree edge comes from: the tree itself (the default), or a graft of the goal
// forest.
struct EdgeOrigin {
  bool grafted = false;
  // Of a grafted edge: the forest edge it copies, or -1 for the connection from the tree to the
  // forest.
  int forest_edge = -1;
  // Of the connection: it passed the fine check already.
  bool fine_checked = false;
};

class SearchTree {
 public:
  using Action = JistWorkspace::Action;
  using Kind = JistWorkspace::ActionKind;
  using Candidates = JistWorkspace::Candidates;

  SearchTree(SearchContext& context, ForestEdgeVerdicts& forest_verdicts);

  // Clears the workspace and adds the root at the start: a solution already when the start is
  // at a goal.
  void AddRoot();
  // The heuristic is ready (after the sweep's first goals): the nodes so far get their
  // heuristic and weights, and kappa is set from the roadmap's size.
  void UseHeuristic();
  // The heuristic was computed again from other goals: every node's heuristic, weight and
  // actions are reset, since the old targets lead to the old goals.
  void ResetToHeuristic();
  bool heuristic_ready() const { return heuristic_ready_; }

  // The node to expand: the one just added (`latest`, or -1) when its heuristic improved on
  // its parent's (greedy descent), else a weighted draw.
  int SelectNext(int latest);
  // A node drawn by weight alone, as the tree draws the nodes it expands (-1: none).
  int DrawByWeight();
  // Expands the node: its best untried action, steered, costed, bounded and checked; the node
  // added, or -1. Sets *stop when the search should end.
  int Expand(int node, bool* stop);

  // Edges from outside the tree's own actions, in ws.steer: the straight joint-space line from
  // a to b in steps of at most joint_step; false when a and b coincide.
  bool StraightEdge(const Eigen::Ref<const VecX>& a, const Eigen::Ref<const VecX>& b);
  // DISP summed along the edge from node `from` (eq. 2); leaves the end's hull and TCP pose
  // for the node to be added.
  double EdgeCostAndEnd(int from);
  const Transform& edge_end_pose() const { return end_X_WT_; }
  // How many of the edge's waypoints, from node `from`, are reached without collision.
  int FreePrefix(int from);
  // Whether the whole edge is free: FreePrefix(from) == its waypoints, decided by the same
  // configurations, in an order that finds a collision sooner (WaypointsFreeEndFirst).
  bool EdgeFree(int from);
  // Whether the edge passes the fine check of solutions.
  bool EdgeFreeFine(int from);
  // Adds the node at the end of the edge (cost-to-come g) and records a solution when it
  // reaches a goal; returns the node. Sets *stop when the search should end.
  int AddEdgeNode(int from, double g, bool* stop, EdgeOrigin origin = {});

 private:
  int AddNode(int parent, double g, int goal, EdgeOrigin origin);
  void Failed(int node);
  double Weight(int node) const;
  void ReweighNodes();
  int Select();
  void PushAction(int node, Kind kind, double h, int target);
  void GreedyEdges(int node);
  void FallbackEdges(int node);
  bool PopBest(int node, Action* action);
  bool Steer(int from, const Action& action);
  void AppendInterpolation(const Eigen::Ref<const VecX>& a, const Eigen::Ref<const VecX>& b);
  // The goal the node at (X_WT, q) reaches and can carry on from (its follow-up), or -1.
  int GoalAt(const Transform& X_WT, const Eigen::Ref<const VecX>& q);
  std::vector<VecX> PathTo(int node) const;
  // Whether the tree's path to the node passes the fine check of solutions; each edge is
  // checked once (ws.fine).
  bool PathFreeFine(int node);

  SearchContext& c_;
  const PlanningProblem& p_;
  const JistSettings& s_;
  JistWorkspace& ws_;
  Rng& rng_;
  ForestEdgeVerdicts& forest_verdicts_;
  SolutionPolisher polisher_;
  bool heuristic_ready_ = false;
  int kappa_ = 1;
  double f_ref_ = 1;  // the root's heuristic, which the selection weights are relative to
  // The end of the edge being tried: its hull points (base frame) and TCP pose.
  std::vector<double> end_hull_, prev_hull_;
  Transform end_X_WT_ = Transform::Identity();
  // Marks for GreedyEdges (no duplicate targets), stamped per call.
  std::vector<uint32_t> mark_;
  uint32_t stamp_ = 0;
};

}  // namespace jist::detail
