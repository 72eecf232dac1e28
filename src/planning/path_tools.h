// Tools every planner shares: the DISP cost of a joint-space path, goal tests, input checks,
// and the independent validation of a finished path with MuJoCo's own contacts.
#pragma once

#include <string>
#include <vector>

#include "collision/collision_model.h"
#include "planning/plan_result.h"
#include "planning/planning_problem.h"

namespace jist {

/// DISP cost (eq. 2) of the straight joint-space segments through `path`, each discretised so
/// that no joint moves more than `resolution` between evaluated configurations.
double PathCost(const PlanningProblem& problem, Workspace& ws, const std::vector<VecX>& path,
                double resolution = 0.02);

/// DISP cost of the straight segment a -> b, discretised as in PathCost; `scratch` holds the
/// intermediate configurations (no allocation once sized).
double SegmentCost(const PlanningProblem& problem, Workspace& kin, const VecX& a, const VecX& b,
                   double resolution, VecX& scratch);

/// The index of a goal whose pose the TCP at q reaches within the problem's tolerances, or -1.
/// Requires nothing; computes FK in ws.
int ReachedGoal(const PlanningProblem& problem, Workspace& ws, const VecX& q);

/// The goal test of every planner: the index of a goal whose pose the TCP at q reaches and
/// whose follow-up (problem.follow_ups: the approach and the lift of a pick) the arm can make
/// from q without collision, or -1. The follow-up is checked only at a pose match, so the test
/// costs one FK otherwise. Leaves ws.kin at some configuration of the follow-up.
int AcceptedGoal(const PlanningProblem& problem, CollisionWorkspace& ws, const VecX& q);

/// True when every segment of `path` is collision-free at problem.solution_resolution: the
/// last check of a solution before a planner reports it.
bool SolutionPathFree(const PlanningProblem& problem, CollisionWorkspace& ws,
                      const std::vector<VecX>& path);

/// True when the arm at q (already at goal g's pose) can make goal g's follow-up without
/// collision, or the goal has none.
bool FollowUpAt(const PlanningProblem& problem, CollisionWorkspace& ws, const VecX& q, int g);

/// Checks a problem before planning: the status to return (kSolved means "fine, go on"):
/// kInvalidInput for wrong sizes or non-finite numbers, kInvalidStart for a start outside the
/// limits or in collision, kNoGoal for an empty goal set. `message` says which.
PlanStatus CheckProblem(const PlanningProblem& problem, CollisionWorkspace& ws,
                        std::string* message);

/// CheckProblem for a planner's entry: false, with the result's status and message set, when
/// the problem cannot be planned.
bool ProblemUsable(const PlanningProblem& problem, CollisionWorkspace& ws, PlanResult* result);

/// The verdict of an independent check of a path, at a finer resolution than planners use,
/// with MuJoCo's own contacts (not FCL): every waypoint within the joint limits, no moving geom
/// (arm, end effector, held object) penetrating anything, the end within 1 cm and 5 degrees
/// of a goal.
struct PathValidation {
  bool valid = false;
  std::string reason;              ///< why not, naming the bodies or the joint
  double deepest_penetration = 0;  ///< m, worst MuJoCo contact distance below zero
  double goal_position_error = 0;  ///< m, at the end
  double goal_rotation_error = 0;  ///< rad, at the end
  int checked_configurations = 0;
};

PathValidation ValidatePathWithMujoco(const PlanningProblem& problem,
                                      const std::vector<VecX>& path, double resolution = 0.005,
                                      double penetration_tolerance = 1e-4);

}  // namespace jist
