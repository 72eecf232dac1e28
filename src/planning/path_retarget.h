// Re-targeting a finished path's end: from waypoints spread along the path, Jacobian
// pseudo-inverse steering to the path's goal pose again, and the path's tail replaced by the
// steered one when that is cheaper, collision-free and ends where the goal's follow-up is free.
//
// Why: a goal-forest branch grafted onto JIST's tree ends at an IK root, a configuration IK
// found from a random start, often in another arm posture than the start's. The path then
// swings the whole arm over; shortcuts cannot remove that, since every configuration they join
// is on the path. Steering from a waypoint still in the start's posture keeps that posture
// (J+ steering moves the hand along a near-straight line, the way DISP is cheapest) and
// reaches the same goal pose in it, where the clutter allows.
#pragma once

#include <utility>
#include <vector>

#include "collision/collision_model.h"
#include "planning/planning_problem.h"
#include "kinematics/steering.h"

namespace jist {

struct RetargetSettings {
  int starts = 16;  ///< waypoints steered from, evenly spread from the start on; 0: none
  /// The steering RetargetPath uses. JIST puts its tree's there, with max_steps below as the
  /// step limit: room for a whole approach (the tree's steering moves the hand 3 cm a step).
  SteeringSettings steering;
  int max_steps = 200;
  double cost_resolution = 0.02;  ///< rad: joint step of the DISP sums (as PathCost)
};

/// Scratch of RetargetPath, reused between calls (no allocation once sized).
struct RetargetWorkspace {
  std::vector<double> cumulative;  ///< DISP from the start to each waypoint
  std::vector<std::vector<double>> tails;  ///< steered waypoints per start (n values each)
  std::vector<std::pair<double, int>> order;  ///< (cost bound, start) of the tails that reached
  std::vector<Transform> poses;    ///< the steering's TCP poses along one tail
  std::vector<VecX> candidate;
  VecX q, scratch;
};

/// Tries to re-target `path` (start first, its last configuration at goal `goal`'s pose) and
/// replaces it when a re-targeted one costs less than `cost`; returns the new cost, or `cost`
/// when the path stays. Candidates are checked cheapest first, at problem.solution_resolution,
/// so the first free one is the best of them.
double RetargetPath(const PlanningProblem& problem, CollisionWorkspace& ws,
                    const RetargetSettings& settings, int goal, double cost,
                    std::vector<VecX>& path, RetargetWorkspace& scratch);

}  // namespace jist
