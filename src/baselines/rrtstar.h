// RRT* (Karaman and Frazzoli 2011), OMPL's implementation, as the asymptotically optimal
// comparison: the same goal states as IK-BiRRT (collision-free IK solutions at the goal
// poses), the same collision checker (ompl_glue.h), and the DISP objective, so RRT*
// minimises exactly the cost every planner reports (a motion's cost is the DISP summed along
// it at PathCost's 0.02 rad discretisation). Anytime: it keeps improving until the termination;
// each improvement (ProblemDefinition's intermediate-solution callback) enters the history.
#pragma once

#include "baselines/common.h"
#include "planning/plan_result.h"
#include "planning/planner_info.h"
#include "planning/planning_problem.h"

namespace jist {

struct RrtStarSettings {
  double range = 1.0;                  ///< rad: longest extension; 0 = OMPL's default (0.2 x extent)
  double goal_bias = 0.05;             ///< probability of extending toward a goal state
  /// k-nearest rewiring: k = rewire_factor e (1 + 1/d) log n, Karaman and Frazzoli's (2011)
  /// constant. OMPL 1.5 multiplies it by 2^(d+1) (the corrected bound of Solovey et al.
  /// 2020), 256 for 7 joints, which makes every node a neighbour at the tree sizes reached in
  /// seconds and each iteration O(n) DISP evaluations; we divide that factor out.
  double rewire_factor = 1.1;
  double collision_resolution = 0.02;  ///< rad: largest joint change between checked configurations
  /// rad: the DISP objective's discretisation of a motion (0: end poses only); see DispObjective
  double cost_resolution = 0.1;
  GoalIkSettings ik;                   ///< the goal states
};

/// The settings for `--set name=value` overrides (`jist plan --help` lists them): defaults
/// where a name is absent; InputError for a name that is not a setting or a value out of range.
RrtStarSettings ParseRrtStarSettings(const PlannerOptions& options);

/// Iterations: one per IK attempt, one per RRT* iteration.
PlanResult SolveRrtStar(const PlanningProblem& problem, const RrtStarSettings& settings,
                        const Termination& termination, Rng& rng);

PlannerInfo RrtStarPlannerInfo();

}  // namespace jist
