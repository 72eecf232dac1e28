#include "kinematics/straight_line.h"

#include <algorithm>
#include <cmath>

#include "common/check.h"
#include "kinematics/forward.h"

namespace jist {

bool StraightLinePath(const RobotModel& robot, Workspace& ws, const VecX& q_from,
                      const Transform& X_WT_target, const StraightLineSettings& s,
                      std::vector<VecX>& path, std::string* why) {
  if (!(s.step > 0) || !std::isfinite(s.step)) {
    throw InputError(StrCat("straight line: step ", s.step, ": must be a positive length (m)"));
  }
  const int n = robot.num_joints();
  if (q_from.size() != n || !q_from.allFinite()) {
    throw InputError(StrCat("straight line: q_from has ", q_from.size(), " values, expected ", n,
                            " finite ones"));
  }
  const Transform X_start = TcpPoseAt(robot, ws, q_from);
  const double distance = (X_WT_target.translation() - X_start.translation()).norm();
  const double angle = RotationAngle(X_start.linear(), X_WT_target.linear());
  const int steps = std::max(
      1, static_cast<int>(std::ceil(std::max(distance / s.step, angle / (2 * M_PI / 180)))));
  path.clear();
  path.push_back(q_from);
  VecX q = q_from;
  ArmJacobian J(6, n);
  Eigen::VectorXd dq(n);
  const PoseInterpolation line(X_start, X_WT_target);
  for (int k = 1; k <= steps; ++k) {
    const Transform X_k = line.At(static_cast<double>(k) / steps);
    double position_error = 0, rotation_error = 0;
    for (int it = 0;; ++it) {
      UpdateKinematics(robot, ws, q, Frames::kTcp);
      Eigen::Matrix<double, 6, 1> e = PoseError(TcpPose(robot, ws), X_k);
      position_error = e.head<3>().norm();
      rotation_error = e.tail<3>().norm();
      const bool reached = position_error <= s.position_tolerance &&
                           rotation_error <= s.rotation_tolerance;
      if (reached || it >= s.max_iterations) break;
      TcpJacobian(robot, ws, J);
      J.bottomRows<3>() *= s.rotation_scale;
      e.tail<3>() *= s.rotation_scale;
      Eigen::Matrix<double, 6, 6> A = J * J.transpose();
      A.diagonal().array() += s.damping * s.damping;
      const Eigen::LDLT<Eigen::Matrix<double, 6, 6>> solver(A);
      dq.noalias() = J.transpose() * solver.solve(e);
      const double largest = dq.cwiseAbs().maxCoeff();
      if (largest > s.max_joint_step) dq *= s.max_joint_step / largest;
      q += dq;
      q = q.cwiseMax(robot.lower()).cwiseMin(robot.upper());
    }
    if (position_error > s.position_tolerance || rotation_error > s.rotation_tolerance) {
      if (why != nullptr) {
        *why = StrCat("the TCP cannot follow the straight line: ", k, " of ", steps,
                      " steps along, it stays ", position_error * 1000, " mm and ",
                      rotation_error * 180 / M_PI, " deg off (joint limits or a singularity)");
      }
      return false;
    }
    path.push_back(q);
  }
  return true;
}

}  // namespace jist
