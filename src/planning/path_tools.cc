#include "planning/path_tools.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "collision/checks.h"
#include "common/check.h"
#include "kinematics/disp.h"
#include "kinematics/forward.h"

namespace jist {

double PathCost(const PlanningProblem& problem, Workspace& ws, const std::vector<VecX>& path,
                double resolution) {
  VecX scratch;
  double cost = 0;
  for (size_t i = 1; i < path.size(); ++i) {
    cost += SegmentCost(problem, ws, path[i - 1], path[i], resolution, scratch);
  }
  return cost;
}

double SegmentCost(const PlanningProblem& problem, Workspace& kin, const VecX& a, const VecX& b,
                   double resolution, VecX& scratch) {
  const Eigen::Matrix3Xd& hull = problem.hull();
  const int steps =
      std::max(1, static_cast<int>(std::ceil((b - a).cwiseAbs().maxCoeff() / resolution)));
  Transform previous = TcpPoseAt(*problem.robot, kin, a);
  double cost = 0;
  for (int s = 1; s <= steps; ++s) {
    scratch = a + (b - a) * (double(s) / steps);
    const Transform X = TcpPoseAt(*problem.robot, kin, scratch);
    cost += Disp(hull, previous, X);
    previous = X;
  }
  return cost;
}

int ReachedGoal(const PlanningProblem& problem, Workspace& ws, const VecX& q) {
  const Transform X = TcpPoseAt(*problem.robot, ws, q);
  for (size_t g = 0; g < problem.goals.size(); ++g) {
    const Transform& G = problem.goals[g];
    if ((X.translation() - G.translation()).norm() <= problem.goal_position_tolerance &&
        RotationAngle(X.linear(), G.linear()) <= problem.goal_rotation_tolerance) {
      return static_cast<int>(g);
    }
  }
  return -1;
}

int AcceptedGoal(const PlanningProblem& problem, CollisionWorkspace& ws, const VecX& q) {
  const Transform X = TcpPoseAt(*problem.robot, ws.kin, q);
  for (size_t g = 0; g < problem.goals.size(); ++g) {
    const Transform& G = problem.goals[g];
    if ((X.translation() - G.translation()).norm() > problem.goal_position_tolerance ||
        RotationAngle(X.linear(), G.linear()) > problem.goal_rotation_tolerance) {
      continue;
    }
    if (FollowUpAt(problem, ws, q, static_cast<int>(g))) return static_cast<int>(g);
  }
  return -1;
}

bool ProblemUsable(const PlanningProblem& problem, CollisionWorkspace& ws, PlanResult* result) {
  std::string message;
  const PlanStatus check = CheckProblem(problem, ws, &message);
  if (check == PlanStatus::kSolved) return true;
  result->status = check;
  result->message = message;
  return false;
}

bool SolutionPathFree(const PlanningProblem& problem, CollisionWorkspace& ws,
                      const std::vector<VecX>& path) {
  for (size_t i = 1; i < path.size(); ++i) {
    if (!MotionFree(*problem.collision, ws, path[i - 1], path[i], problem.solution_resolution)) {
      return false;
    }
  }
  return true;
}

bool FollowUpAt(const PlanningProblem& problem, CollisionWorkspace& ws, const VecX& q, int g) {
  if (g < 0 || g >= static_cast<int>(problem.follow_ups.size())) return true;
  return FollowUpFree(*problem.collision, ws, q, problem.follow_ups[g],
                      problem.follow_up_ignore_body);
}

PlanStatus CheckProblem(const PlanningProblem& problem, CollisionWorkspace& ws,
                        std::string* message) {
  const RobotModel& robot = *problem.robot;
  if (problem.q_start.size() != robot.num_joints()) {
    *message = StrCat("start has ", problem.q_start.size(), " joint values; the arm has ",
                      robot.num_joints());
    return PlanStatus::kInvalidInput;
  }
  if (!problem.q_start.allFinite()) {
    *message = "the start configuration has a non-finite value";
    return PlanStatus::kInvalidStart;
  }
  for (size_t g = 0; g < problem.goals.size(); ++g) {
    if (!problem.goals[g].matrix().allFinite()) {
      *message = StrCat("goal ", g, " has a non-finite pose");
      return PlanStatus::kInvalidInput;
    }
  }
  if (!robot.WithinLimits(problem.q_start, 1e-6)) {
    for (int i = 0; i < robot.num_joints(); ++i) {
      if (problem.q_start[i] < robot.lower()[i] - 1e-6 || problem.q_start[i] > robot.upper()[i] + 1e-6) {
        *message = StrCat("the start puts joint '", robot.joint_names()[i], "' at ",
                          problem.q_start[i], ", outside [", robot.lower()[i], ", ",
                          robot.upper()[i], "]");
      }
    }
    return PlanStatus::kInvalidStart;
  }
  if (!ConfigurationFree(*problem.collision, ws, problem.q_start)) {
    const auto pairs = CollidingGeomPairs(*problem.collision, ws, problem.q_start);
    const mjModel* m = robot.mj();
    *message = "the start configuration is in collision";
    if (!pairs.empty()) {
      *message += StrCat(": body '", mj_id2name(m, mjOBJ_BODY, m->geom_bodyid[pairs[0].first]),
                         "' touches body '",
                         mj_id2name(m, mjOBJ_BODY, m->geom_bodyid[pairs[0].second]), "'");
    }
    return PlanStatus::kInvalidStart;
  }
  if (problem.goals.empty()) {
    *message = "the goal set is empty: no grasp or placement is reachable";
    return PlanStatus::kNoGoal;
  }
  return PlanStatus::kSolved;
}

PathValidation ValidatePathWithMujoco(const PlanningProblem& problem,
                                      const std::vector<VecX>& path, double resolution,
                                      double penetration_tolerance) {
  PathValidation v;
  if (path.empty()) {
    v.reason = "the path is empty";
    return v;
  }
  const RobotModel& robot = *problem.robot;
  // A copy without contact margins or gaps: the question is whether geoms overlap, and a
  // distance measured through shapes inflated by a margin is an estimate that can err (a
  // pair a fraction of a millimetre apart can come out penetrating, with either of FCL's GJK
  // solvers). Without them a contact exists only when the shapes really overlap.
  MjModelPtr unpadded(mj_copyModel(nullptr, robot.mj()));
  mjModel* m = unpadded.get();
  for (int g = 0; g < m->ngeom; ++g) m->geom_margin[g] = m->geom_gap[g] = 0;
  const CollisionSetup& setup = problem.collision->setup();
  MjDataPtr d(mj_makeData(m));
  mju_copy(d->qpos, setup.reference_qpos.data(), m->nq);
  const int attached = setup.attached_body;
  const int attached_qpos = attached > 0 ? m->jnt_qposadr[m->body_jntadr[attached]] : -1;
  auto moves = [&](int body) { return robot.BodyMovesWithArm(body) || body == attached; };
  auto check = [&](const VecX& q) -> bool {
    ++v.checked_configurations;
    if (!robot.WithinLimits(q, 1e-9)) {
      v.reason = "a waypoint is outside the joint limits";
      return false;
    }
    robot.SetArmConfiguration(q, d->qpos);
    mj_kinematics(m, d.get());
    if (attached > 0) {
      const int t = robot.tcp_site();
      const Transform X_WO =
          TransformFromPosMat(d->site_xpos + 3 * t, d->site_xmat + 9 * t) * setup.X_TO;
      const Quat quat(X_WO.linear());
      d->qpos[attached_qpos + 0] = X_WO.translation().x();
      d->qpos[attached_qpos + 1] = X_WO.translation().y();
      d->qpos[attached_qpos + 2] = X_WO.translation().z();
      d->qpos[attached_qpos + 3] = quat.w();
      d->qpos[attached_qpos + 4] = quat.x();
      d->qpos[attached_qpos + 5] = quat.y();
      d->qpos[attached_qpos + 6] = quat.z();
      mj_kinematics(m, d.get());
    }
    mj_collision(m, d.get());
    for (int c = 0; c < d->ncon; ++c) {
      const mjContact& con = d->contact[c];
      const int b1 = m->geom_bodyid[con.geom1], b2 = m->geom_bodyid[con.geom2];
      if (!moves(b1) && !moves(b2)) continue;
      // The hand holding the object touches it by design.
      if ((b1 == attached && robot.BodyIsGripper(b2)) || (b2 == attached && robot.BodyIsGripper(b1))) {
        continue;
      }
      v.deepest_penetration = std::max(v.deepest_penetration, -con.dist);
      if (con.dist < -penetration_tolerance) {
        v.reason = StrCat("body '", mj_id2name(m, mjOBJ_BODY, b1), "' penetrates body '",
                          mj_id2name(m, mjOBJ_BODY, b2), "' by ", -con.dist * 1000, " mm");
        return false;
      }
    }
    return true;
  };
  if (!check(path.front())) return v;
  for (size_t i = 1; i < path.size(); ++i) {
    const VecX& a = path[i - 1];
    const VecX& b = path[i];
    const int steps = std::max(1, static_cast<int>(std::ceil((b - a).cwiseAbs().maxCoeff() / resolution)));
    for (int s = 1; s <= steps; ++s) {
      if (!check(a + (b - a) * (double(s) / steps))) return v;
    }
  }
  // The end reaches a goal.
  robot.SetArmConfiguration(path.back(), d->qpos);
  mj_kinematics(m, d.get());
  const int t = robot.tcp_site();
  const Transform X = TransformFromPosMat(d->site_xpos + 3 * t, d->site_xmat + 9 * t);
  v.goal_position_error = std::numeric_limits<double>::infinity();
  for (const Transform& G : problem.goals) {
    const double dp = (X.translation() - G.translation()).norm();
    const double dr = RotationAngle(X.linear(), G.linear());
    if (dp + 0.1 * dr < v.goal_position_error + 0.1 * v.goal_rotation_error) {
      v.goal_position_error = dp;
      v.goal_rotation_error = dr;
    }
  }
  if (v.goal_position_error > 0.01 || v.goal_rotation_error > 5.0 * M_PI / 180) {
    v.reason = StrCat("the path ends ", v.goal_position_error * 1000, " mm and ",
                      v.goal_rotation_error * 180 / M_PI, " degrees from the nearest goal");
    return v;
  }
  v.valid = true;
  return v;
}

}  // namespace jist
