#include "collision/follow_up.h"

#include "collision/checks.h"

namespace jist {

bool FollowUpFree(const CollisionModel& model, CollisionWorkspace& ws, const VecX& q,
                  const FollowUp& follow_up, int ignore_body,
                  const StraightLineSettings& settings) {
  if (follow_up.poses.empty()) return true;
  const RobotModel& robot = model.robot();
  const mjModel* m = robot.mj();
  std::vector<VecX> line;
  VecX from = q;
  for (const Transform& target : follow_up.poses) {
    if (!StraightLinePath(robot, ws.kin, from, target, settings, line, nullptr)) return false;
    for (size_t i = 1; i < line.size(); ++i) {
      if (ConfigurationFree(model, ws, line[i])) continue;
      // In collision: acceptable only when every touching pair involves the ignored body.
      if (ignore_body < 0) return false;
      for (const auto& [a, b] : CollidingGeomPairs(model, ws, line[i])) {
        if (m->geom_bodyid[a] != ignore_body && m->geom_bodyid[b] != ignore_body) return false;
      }
    }
    from = line.back();
  }
  return true;
}

}  // namespace jist
