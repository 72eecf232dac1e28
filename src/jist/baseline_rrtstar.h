// RRT* (Karaman and Frazzoli 2011), OMPL's implementation, as the asymptotically optimal
// comparison: the same goal states as IK-BiRRT (collision-free IK solutions at the goal
// poses), the same collision checker (baseline_ompl.h), and the DISP objective, so RRT*
// minimises exactly the cost every planner reports (a motion's cost is the DISP summed along
// it at PathCost's 0.02 rad discretisation). Anytime: it keeps improving until the termination;
// each improvement (ProblemDefinition's intermediate-solution callback) enters the history.
#pragma once

#include "jist/baseline_common.h"
#include "jist/plan_result.h"
#include "jist/planner_registry.h"
#include "jist/planning_problem.h"

namespace jist {

struct RrtStarSettings {
  double range = 1.0;                  ///< rad: longest extension; 0 = OMPL's default (0.2 x extent)
  double goal_bias = 0.05;             ///< probability of extending toward a goal state
  double rewire_factor = 1.1;          ///< scales the k-nearest rewiring neighbourhood
  double collision_resolution = 0.02;  ///< rad: largest joint change between checked configurations
  GoalIkSettings ik;                   ///< goal states: per_goal 2, attempts 8 per goal
};

/// Settings from `--set`: range, goal_bias, rewire_factor, resolution, ik_per_goal,
/// ik_attempts.
RrtStarSettings ParseRrtStarSettings(const PlannerOptions& options);

/// Iterations: one per IK attempt, one per RRT* iteration.
PlanResult SolveRrtStar(const PlanningProblem& problem, const RrtStarSettings& settings,
                        const Termination& termination, Rng& rng);

PlannerInfo RrtStarPlannerInfo();

}  // namespace jist
