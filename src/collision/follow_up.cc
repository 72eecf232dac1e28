#include "collision/follow_up.h"

#include <algorithm>

#include "collision/checks.h"
#include "kinematics/forward.h"

namespace jist {

bool FollowUpFree(const CollisionModel& model, CollisionWorkspace& ws, const VecX& q,
                  const FollowUp& follow_up, int ignore_body,
                  const StraightLineSettings& settings) {
  if (follow_up.poses.empty()) return true;
  const RobotModel& robot = model.robot();
  const mjModel* m = robot.mj();
  std::vector<VecX> line;
  std::vector<std::pair<int, int>> at_rest;
  Transform X_WT_grasp = Transform::Identity();
  VecX from = q;
  for (size_t k = 0; k < follow_up.poses.size(); ++k) {
    const bool carried = ignore_body >= 0 && follow_up.carry_from >= 0 &&
                         static_cast<int>(k) >= follow_up.carry_from;
    if (carried && k == static_cast<size_t>(follow_up.carry_from)) {
      X_WT_grasp = TcpPoseAt(robot, ws.kin, from);
      at_rest = MovedBodyContacts(model, ws, ignore_body, Transform::Identity());
    }
    if (!StraightLinePath(robot, ws.kin, from, follow_up.poses[k], settings, line, nullptr)) {
      return false;
    }
    for (size_t i = 1; i < line.size(); ++i) {
      if (!ConfigurationFree(model, ws, line[i])) {
        // In collision: acceptable only when every touching pair involves the ignored body.
        if (ignore_body < 0) return false;
        for (const auto& [a, b] : CollidingGeomPairs(model, ws, line[i])) {
          if (m->geom_bodyid[a] != ignore_body && m->geom_bodyid[b] != ignore_body) return false;
        }
      }
      if (!carried) continue;
      const Transform X_delta = TcpPoseAt(robot, ws.kin, line[i]) * X_WT_grasp.inverse();
      for (const auto& pair : MovedBodyContacts(model, ws, ignore_body, X_delta)) {
        if (std::find(at_rest.begin(), at_rest.end(), pair) == at_rest.end()) return false;
      }
    }
    from = line.back();
  }
  return true;
}

}  // namespace jist
