// Straight-line TCP motions (the approach, the lift, the lowering, the retreat) by damped least
// squares on the TCP.
#pragma once

#include <string>
#include <vector>

#include "model/robot_model.h"

namespace jist {

struct StraightLineSettings {
  double step = 0.002;                 ///< m between waypoints (and at most 2 degrees)
  double position_tolerance = 1e-3;    ///< m: each waypoint is reached within this
  double rotation_tolerance = 0.5 * M_PI / 180;  ///< rad
  double damping = 0.005;              ///< DLS damping (m)
  double rotation_scale = 0.15;        ///< m per rad in the task error
  double max_joint_step = 0.05;        ///< rad per iteration
  int max_iterations = 60;             ///< per waypoint
};

/// The joint waypoints (n each, `q_from` first) that move the TCP on a straight line from its
/// pose at q_from to X_WT_target (position linear, orientation slerp). Each waypoint is solved
/// by damped least squares from the previous one (the minimum-norm joint motion). The joints
/// that are not planned take their values from ws.data->qpos (set it to the scene's state
/// first). Returns false with `why` when a waypoint cannot be reached within the tolerances.
/// Throws InputError for a step <= 0 or a q_from of the wrong size.
bool StraightLinePath(const RobotModel& robot, Workspace& ws, const VecX& q_from,
                      const Transform& X_WT_target, const StraightLineSettings& settings,
                      std::vector<VecX>& path, std::string* why);

}  // namespace jist
