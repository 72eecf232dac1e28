// Straight-line TCP motions by damped least squares (the approach, the lift, the lowering).
#include <algorithm>
#include <cmath>

#include "common/check.h"
#include "kinematics/forward.h"
#include "kinematics/steering.h"
#include "sim/executor.h"

namespace jist {

bool StraightLinePath(const RobotModel& robot, Workspace& ws, const VecX& q_from,
                      const Transform& X_WT_target, double step, std::vector<VecX>& path,
                      std::string* why) {
  if (!(step > 0) || !std::isfinite(step)) {
    throw InputError(StrCat("straight line: step ", step, ": must be a positive length (m)"));
  }
  if (q_from.size() != robot.num_joints() || !q_from.allFinite()) {
    throw InputError(StrCat("straight line: q_from has ", q_from.size(), " values, expected ",
                            robot.num_joints(), " finite ones"));
  }
  const Transform X_start = TcpPoseAt(robot, ws, q_from);
  const double distance = (X_WT_target.translation() - X_start.translation()).norm();
  const double angle = RotationAngle(X_start.linear(), X_WT_target.linear());
  const int steps = std::max(1, static_cast<int>(std::ceil(std::max(distance / step,
                                                                    angle / (2 * M_PI / 180)))));
  SteeringSettings steering{.damping = 0.005,
                            .max_joint_step = 0.05,
                            .max_task_step = 0.02,
                            .rotation_scale = 0.15,
                            .position_tolerance = 1e-4,
                            .rotation_tolerance = 1e-3,
                            .max_steps = 60,
                            .min_progress = 1e-5};
  path.clear();
  path.push_back(q_from);
  VecX q = q_from;
  for (int k = 1; k <= steps; ++k) {
    const Transform X_k = Interpolate(X_start, X_WT_target, static_cast<double>(k) / steps);
    const SteerResult r = SteerToPose(robot, ws, X_k, steering, q);
    if (r.position_error > 5e-4 || r.rotation_error > 0.3 * M_PI / 180) {
      if (why != nullptr) {
        *why = StrCat("the TCP cannot follow the straight line: ", k, " of ", steps,
                      " steps along, it stays ", r.position_error * 1000, " mm and ",
                      r.rotation_error * 180 / M_PI, " deg off (joint limits or a singularity)");
      }
      return false;
    }
    path.push_back(q);
  }
  return true;
}

}  // namespace jist
