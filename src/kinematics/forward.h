// Forward kinematics and Jacobians of the planning arm, computed by MuJoCo.
#pragma once

#include "common/pose.h"
#include "model/robot_model.h"

namespace jist {

/// 6 x n Jacobian: rows 0-2 linear velocity, rows 3-5 angular velocity, both in the world
/// frame; one column per planning joint.
using ArmJacobian = Eigen::Matrix<double, 6, Eigen::Dynamic>;

/// Writes the planning-joint values q (n) into ws.data->qpos and updates the frames they move:
/// MuJoCo's forward kinematics restricted to the arm's moving subtree when
/// ws.static_frames_valid (the rest cannot have changed), the full mj_kinematics otherwise.
/// The other joints keep their values.
void UpdateKinematics(const RobotModel& model, Workspace& ws, const Eigen::Ref<const VecX>& q);

/// The full mj_kinematics on ws.data->qpos (after changing joints outside the arm); sets
/// ws.static_frames_valid.
void UpdateAllKinematics(const RobotModel& model, Workspace& ws);

/// mj_kinematics for the bodies [model.moving_body_begin(), end) and their geoms and sites
/// only, with the same operations in the same order as MuJoCo's, so the result is identical.
/// Requires every other body's frame to be up to date in d.
void SubtreeKinematics(const RobotModel& model, mjData* d);

/// UpdateKinematics plus mj_comPos, which MuJoCo's Jacobians need.
void UpdateKinematicsAndJacobians(const RobotModel& model, Workspace& ws,
                                  const Eigen::Ref<const VecX>& q);

/// Pose of a site in the world. Requires UpdateKinematics.
Transform SitePose(const Workspace& ws, int site);

/// Pose of the tool centre point in the world. Requires UpdateKinematics.
inline Transform TcpPose(const RobotModel& model, const Workspace& ws) {
  return SitePose(ws, model.tcp_site());
}

/// Jacobian of a site's origin (6 x n) from mj_jacSite. Requires UpdateKinematicsAndJacobians.
void SiteJacobian(const RobotModel& model, Workspace& ws, int site, ArmJacobian& J);

/// FK of the TCP for a configuration: UpdateKinematics then TcpPose.
Transform TcpPoseAt(const RobotModel& model, Workspace& ws, const Eigen::Ref<const VecX>& q);

}  // namespace jist
