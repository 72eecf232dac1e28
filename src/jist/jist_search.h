// One run of JIST's Algorithm 1 over a JistWorkspace: the loop that runs the parts of the
// search, each in its own file: the tree (search_tree.h: selection, Jacobian-steered edges
// toward the A*'s poses, solutions) with the polishing of its solutions (solution_polish.h),
// the direct sweep of straight edges from the start to IK goals (direct_sweep.h), and the
// forest rooted at IK goal configurations that the tree meets by RRT-Connect steps
// (goal_forest.h). They share a SearchContext (search_context.h). Not API: users call
// SolveJist (jist_planner.h).
#pragma once

#include <cstdint>
#include <vector>

#include "jist/direct_sweep.h"
#include "jist/goal_forest.h"
#include "jist/jist_planner.h"
#include "jist/search_context.h"
#include "jist/search_tree.h"

namespace jist::detail {

// The goals a refocused heuristic leads to (1 per goal kept): those at which the goal forest's
// IK found roots, and those it tried fewer than `refocus_tries` times. Empty while no goal has
// a root: nothing tells the goals the arm can take apart from the others yet.
std::vector<char> FocusedGoals(const std::vector<int>& roots_at_goal,
                               const std::vector<int>& tries_at_goal, int refocus_tries);

class Search {
 public:
  Search(const PlanningProblem& problem, const JistSettings& settings,
         const Termination& termination, JistWorkspace& ws, Rng& rng);

  PlanResult Run();

 private:
  // Recomputes the heuristic without the goals IK found no root at in refocus_tries tries,
  // when other goals have roots, and resets the tree's nodes to it.
  void Refocus();
  // The counters, status and path of the finished search.
  void Finish(double seconds);

  SearchContext c_;
  ForestEdgeVerdicts forest_verdicts_;
  SearchTree tree_;
  DirectSweep sweep_;
  GoalForest forest_;
  std::vector<char> focus_;  // the goals the heuristic was last computed from
  double refocus_time_ = 0;  // s, counted as A* time
  // The search has gone stall_after iterations without a solution: the forest grows along
  // R_ee too, and takes stalled_ik_goal_bias of the iterations until a solution.
  bool stalled_ = false;
  bool heuristic_computed_ = false;  // the A* ran (not when the termination was done at once)
  // Iterations given to the forest or the sweep while the sweep has goals left: they alternate.
  uint64_t forest_iterations_ = 0;
};

}  // namespace jist::detail
