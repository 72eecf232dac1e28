// Grasp-RRT (Vahrenkamp, Asfour, Dillmann 2012, "Simultaneous grasp and motion planning"), as
// the JIST paper used it: an RRT in the arm's configuration space whose goal-biasing step
// discovers grasp states with Jacobian pseudo-inverse steering.
//
// Each iteration, with probability goal_bias: pick a goal pose at random, take the tree node
// whose end effector is nearest to it in DISP (among the goal_neighbours nearest, the first
// not yet steered toward that goal), and steer it toward the pose with damped least-squares
// J+ steering (SteerToPose); the collision-free prefix of the steered motion becomes a new
// node, and reaching the pose within the problem's tolerance ends the search. Otherwise a
// standard RRT extension: a uniformly random configuration, its nearest node (Euclidean in
// C-space, k-d tree), a step of at most `step` toward it if the motion is free. The first path
// found is returned (no smoothing).
#pragma once

#include "planning/plan_result.h"
#include "planning/planner_info.h"
#include "planning/planning_problem.h"
#include "kinematics/steering.h"

namespace jist {

struct GraspRrtSettings {
  double goal_bias = 0.15;             ///< probability of a J+ step toward a goal pose
  double step = 0.3;                   ///< rad: largest C-space extension (Euclidean)
  double collision_resolution = 0.02;  ///< rad: largest joint change between checked configurations
  int goal_neighbours = 8;             ///< nearest nodes (DISP) considered per goal step
  SteeringSettings steering{.damping = 0.02,
                            .max_joint_step = 0.05,
                            .max_task_step = 0.03,
                            .rotation_scale = 0.15,
                            .position_tolerance = 0.001,
                            .rotation_tolerance = 0.01,
                            .max_steps = 60,
                            .min_progress = 0.01};
};

/// The settings for `--set name=value` overrides (`jist plan --help` lists them): defaults
/// where a name is absent; InputError for a name that is not a setting or a value out of range.
GraspRrtSettings ParseGraspRrtSettings(const PlannerOptions& options);

PlanResult SolveGraspRrt(const PlanningProblem& problem, const GraspRrtSettings& settings,
                         const Termination& termination, Rng& rng);

PlannerInfo GraspRrtPlannerInfo();

}  // namespace jist
