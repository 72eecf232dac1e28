// What every planner returns: a status, the best path, its cost, the anytime history of
// improvements and counters.
#pragma once

#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include "common/pose.h"

namespace jist {

enum class PlanStatus {
  kSolved,          ///< a path was found (the best one is returned)
  kTimeout,         ///< the deadline passed before any path was found
  kIterationLimit,  ///< the iteration cap was reached before any path was found
  kCancelled,       ///< cancelled before any path was found
  kInvalidStart,    ///< the start is in collision, outside the limits or not finite
  kNoGoal,          ///< the goal set is empty
  kInvalidInput,    ///< malformed input (non-finite goal, wrong sizes); see message
};

/// "solved", "timeout", "iteration_limit", "cancelled", "invalid_start", "no_goal",
/// "invalid_input".
const char* PlanStatusName(PlanStatus status);

/// A new best solution found during an anytime search.
struct Improvement {
  double time = 0;        ///< seconds since the planner started
  double cost = 0;        ///< DISP cost of the solution
  uint64_t iteration = 0;
};

struct PlanCounters {
  uint64_t iterations = 0;
  uint64_t configuration_checks = 0;  ///< arm configurations collision-checked
  uint64_t gripper_checks = 0;        ///< free-flying end-effector poses checked
  uint64_t motion_checks = 0;
  uint64_t tree_size = 0;             ///< nodes of the search tree(s)
  uint64_t rejected_collision = 0;    ///< new edges rejected by the collision check
  uint64_t rejected_bound = 0;        ///< new edges rejected by branch and bound
  uint64_t rejected_follow_up = 0;    ///< configurations at a goal pose whose follow-up collides
  uint64_t rejected_solutions = 0;    ///< solutions that failed the fine check (SolutionPathFree)
  uint64_t steer_failures = 0;        ///< steering that produced no motion
  uint64_t astar_expansions = 0;      ///< JIST: vertices closed by the MSMO A*
  uint64_t ik_attempts = 0;           ///< JIST: IK tries for goal configurations
  uint64_t ik_goals = 0;              ///< JIST: collision-free IK goal configurations found
  uint64_t shortcuts = 0;             ///< JIST: solutions shortcut (ShortcutPath runs)
  uint64_t retargets = 0;             ///< JIST: grafted solutions re-targeted (RetargetPath runs)
  uint64_t retargeted = 0;            ///< JIST: of those, made cheaper
  uint64_t refocuses = 0;             ///< JIST: heuristics recomputed for the goals with IK roots
  double time_astar = 0;              ///< seconds in the end-effector roadmap search
  double time_tree = 0;               ///< seconds growing the arm's tree
  double time_total = 0;
};

struct PlanResult {
  PlanStatus status = PlanStatus::kIterationLimit;
  std::string message;                ///< why, for the non-solved statuses
  std::vector<VecX> path;             ///< waypoints (n each); straight joint-space segments
  double cost = std::numeric_limits<double>::infinity();  ///< DISP cost of `path`
  int goal_index = -1;                ///< which goal pose the path ends at
  double time_to_first = -1;          ///< seconds to the first solution (-1: none)
  std::vector<Improvement> history;   ///< every improvement, in order (costs decrease)
  PlanCounters counters;

  bool solved() const { return status == PlanStatus::kSolved; }
};

}  // namespace jist
