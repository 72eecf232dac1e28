#include "collision/follow_up.h"

#include <algorithm>
#include <cmath>

#include "collision/checks.h"
#include "kinematics/forward.h"

namespace jist {
namespace {
const std::vector<std::pair<int, int>> kNoPairs;

// Where the line first takes a joint closer to a limit than the follow-up's margin and closer
// than it started: line.size() when nowhere.
size_t FirstNearLimit(const RobotModel& robot, const FollowUp& follow_up,
                      const std::vector<VecX>& line) {
  if (line.empty()) return 0;
  const mjModel* m = robot.mj();
  const VecX& lo = robot.lower();
  const VecX& hi = robot.upper();
  const auto room = [&](const VecX& q, int j) { return std::min(q[j] - lo[j], hi[j] - q[j]); };
  for (size_t i = 1; i < line.size(); ++i) {
    for (int j = 0; j < robot.num_joints(); ++j) {
      const double margin = m->jnt_type[robot.joint_ids()[j]] == mjJNT_SLIDE
                                ? follow_up.slide_margin
                                : follow_up.hinge_margin;
      const double r = room(line[i], j);
      if (r < margin && r < room(line.front(), j) - 1e-9) return i;
    }
  }
  return line.size();
}
}  // namespace

bool FollowUpFree(const CollisionModel& model, CollisionWorkspace& ws, const VecX& q,
                  const FollowUp& follow_up, int ignore_body,
                  const StraightLineSettings& settings, double* last_length) {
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
    const bool may_end_short = k + 1 == follow_up.poses.size() && follow_up.last_at_least >= 0;
    if (carried && k == static_cast<size_t>(follow_up.carry_from)) {
      X_WT_grasp = TcpPoseAt(robot, ws.kin, from);
      at_rest = MovedBodyContacts(model, ws, ignore_body, Transform::Identity());
    }
    const Vec3 line_start =
        may_end_short ? Vec3(TcpPoseAt(robot, ws.kin, from).translation()) : Vec3::Zero();
    bool whole =
        StraightLinePath(robot, ws.kin, from, follow_up.poses[k], settings, line, nullptr);
    // A line that drives a joint against its limit is one the executor, starting a little
    // elsewhere, may not follow: it ends where the joint comes near.
    const size_t near_limit = FirstNearLimit(robot, follow_up, line);
    if (near_limit < line.size()) {
      line.resize(near_limit);
      whole = false;
    }
    if ((!whole && !may_end_short) || line.empty()) return false;
    // The waypoints up to the last checked one before the first that collides (or all the
    // line could reach), checked kFollowUpCheckSpacing apart and at the end.
    const size_t stride = std::max<size_t>(1, std::lround(kFollowUpCheckSpacing / settings.step));
    size_t free_end = line.size();
    size_t last_free = 0;
    for (size_t i = 1; i < line.size() && free_end == line.size(); ++i) {
      if (i % stride != 0 && i + 1 != line.size()) continue;
      bool touches = false;
      if (!ConfigurationFree(model, ws, line[i])) {
        // In collision: acceptable only when every touching pair involves the ignored body.
        touches = ignore_body < 0;
        for (const auto& [a, b] : touches ? kNoPairs : CollidingGeomPairs(model, ws, line[i])) {
          if (m->geom_bodyid[a] != ignore_body && m->geom_bodyid[b] != ignore_body) touches = true;
        }
      }
      if (!touches && carried) {
        const Transform X_delta = TcpPoseAt(robot, ws.kin, line[i]) * X_WT_grasp.inverse();
        for (const auto& pair : MovedBodyContacts(model, ws, ignore_body, X_delta)) {
          if (std::find(at_rest.begin(), at_rest.end(), pair) == at_rest.end()) touches = true;
        }
      }
      if (touches) {
        free_end = last_free + 1;
      } else {
        last_free = i;
      }
    }
    if (!may_end_short) {
      if (free_end < line.size()) return false;
    } else {
      const double gone =
          (TcpPoseAt(robot, ws.kin, line[free_end - 1]).translation() - line_start).norm();
      if (gone < follow_up.last_at_least - 1e-9) return false;
      if (last_length != nullptr) *last_length = gone;
    }
    from = line[free_end - 1];
  }
  return true;
}

}  // namespace jist
