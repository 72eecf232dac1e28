// The motion-planning problem every planner solves: move the arm from a start configuration to
// any configuration whose tool centre point reaches one of a set of goal poses (a goal-
// constrained task space), without collision, minimising the DISP path cost.
#pragma once

#include <memory>
#include <vector>

#include "collision/collision_model.h"
#include "collision/follow_up.h"
#include "common/pose.h"
#include "model/robot_model.h"

namespace jist {

class EeRoadmap;
struct ManipulationProblem;

struct PlanningProblem {
  RobotModelPtr robot;
  CollisionModelPtr collision;           ///< world, objects, attached body (place)
  VecX q_start;                          ///< (n) planning joints
  std::vector<Transform> goals;          ///< TCP goal poses in the world (pre-grasps, ...)
  Transform X_WB = Transform::Identity(); ///< the robot base in the world (roadmap frame)
  /// The end-effector roadmap for JIST (base frame); may be null for other planners.
  std::shared_ptr<const EeRoadmap> roadmap;
  /// Per goal (or empty), the motions the executor makes after it; a configuration at the
  /// goal pose counts as a goal only when FollowUpFree (see AcceptedGoal).
  std::vector<FollowUp> follow_ups;
  int follow_up_ignore_body = -1;
  /// rad: a solution is checked this finely (largest joint change between checked
  /// configurations) before a planner reports it, as finely as ValidatePathWithMujoco checks:
  /// edges are checked at the planners' coarser resolution, which can step over a graze.
  double solution_resolution = 0.005;
  /// A goal counts as reached within these tolerances of its pose.
  double goal_position_tolerance = 0.002;  ///< m
  double goal_rotation_tolerance = 0.02;   ///< rad

  const Eigen::Matrix3Xd& hull() const { return robot->hull_points_tcp(); }
};

/// The planning problem of a pick or place (goals are its pre-grasps / pre-placements).
PlanningProblem MakePlanningProblem(const ManipulationProblem& problem);

}  // namespace jist
