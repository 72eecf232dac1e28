// What the baseline planners (Grasp-RRT, IK-BiRRT, RRT*, CHOMP) share: collision-free IK
// solutions at the goal poses, and the bookkeeping that turns a finished search into a
// PlanResult the same way JIST does (status from the termination, counters, DISP cost).
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "collision/collision_model.h"
#include "common/rng.h"
#include "planning/plan_result.h"
#include "planning/planning_problem.h"
#include "kinematics/steering.h"
#include "planning/termination.h"

namespace jist {

/// A collision-free arm configuration whose TCP reaches goal pose `goal` within the problem's
/// tolerances.
struct GoalConfiguration {
  VecX q;        ///< (n)
  int goal = -1; ///< index into PlanningProblem::goals
};

struct GoalIkSettings {
  int per_goal = 2;             ///< collision-free solutions kept per goal pose
  int attempts = 8;             ///< IK descents per goal pose (the first starts at q_start)
  double min_separation = 0.2;  ///< rad: solutions of one goal differ by more (largest joint)
  /// One damped least-squares descent per attempt (SolveIk's steering, no inner restarts).
  IkSettings ik;
};

/// IK at the goal poses, one descent at a time, round robin over the goals in a random order:
/// the first attempt at each goal starts from q_start (it tends to find the solution nearest
/// the start), the others from random configurations drawn from the Rng. Keeps solutions
/// that are within the joint limits, reach the goal within the problem's tolerances, are
/// collision-free and are not near-duplicates.
class GoalIkSolver {
 public:
  GoalIkSolver(const PlanningProblem& problem, CollisionWorkspace& ws,
               const GoalIkSettings& settings, Rng& rng);

  /// One IK attempt at the next goal in turn; the new solution, if this attempt found one.
  /// Once every goal is Exhausted but no solution exists at all, it keeps trying (a planner
  /// has nothing to plan toward without one).
  std::optional<GoalConfiguration> Attempt(Rng& rng);

  /// Every goal has its per_goal solutions or has used its attempts, and some solution exists.
  bool Exhausted() const;

  const std::vector<GoalConfiguration>& solutions() const { return solutions_; }
  uint64_t attempts() const { return attempts_; }

 private:
  bool GoalOpen(int goal) const;

  const PlanningProblem& p_;
  CollisionWorkspace& ws_;
  GoalIkSettings s_;
  std::vector<int> order_;         // goals in a random order
  std::vector<int> tried_, found_; // per goal
  size_t cursor_ = 0;
  uint64_t attempts_ = 0;
  std::vector<GoalConfiguration> solutions_;
};

/// Runs IK attempts until the solver is exhausted or the termination says stop; every attempt
/// counts as one iteration (`*iterations` is advanced).
void SolveGoalIk(GoalIkSolver& solver, Rng& rng, const Termination& termination,
                 uint64_t* iterations);

/// The goal states of a planner that plans to IK solutions at the goal poses: SolveGoalIk,
/// then, when no goal pose has a collision-free solution, FinishResult with that reason.
/// Returns whether there are goal states to plan to.
bool SolveGoalStates(const PlanningProblem& problem, GoalIkSolver& solver, Rng& rng,
                     const Termination& termination, CollisionWorkspace& ws,
                     uint64_t* iterations, PlanResult* result);

/// Fills the parts of a result every planner sets the same way: counters from the collision
/// workspace, the total time, and, for a run that found no path, the status from the
/// termination (cancelled, timeout, else iteration limit) with `why` as the message. For a
/// solved run (result->path non-empty) it sets kSolved, the DISP cost of the path (PathCost,
/// the problem's hull), the goal index and the time to the first solution (history.front()).
void FinishResult(const PlanningProblem& problem, const Termination& termination,
                  uint64_t iterations, CollisionWorkspace& ws, const std::string& why,
                  PlanResult* result);

/// Appends an improvement to the history when `cost` beats the last one recorded.
void RecordImprovement(PlanResult* result, double time, double cost, uint64_t iteration);

}  // namespace jist
