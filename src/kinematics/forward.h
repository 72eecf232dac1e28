// Forward kinematics and Jacobians of the planning arm, computed by MuJoCo.
#pragma once

#include <cstdint>

#include "common/pose.h"
#include "model/robot_model.h"

namespace jist {

/// 6 x n Jacobian: rows 0-2 linear velocity, rows 3-5 angular velocity, both in the world
/// frame; one column per planning joint.
using ArmJacobian = Eigen::Matrix<double, 6, Eigen::Dynamic>;

/// Which of the moving frames a kinematics update computes. The planners' hot loops need few
/// of them: a collision check, the bodies and the collision geoms (a ReFlex hand has more
/// visual geoms than collision ones); a TCP pose, the chain of bodies it hangs from.
enum class Frames : uint8_t {
  kAll,        ///< bodies with their inertial frames, joints, geoms, sites (as mj_kinematics)
  kCollision,  ///< bodies, joints, collision geoms and the TCP site
  kTcp,        ///< the bodies from the first planning joint to the TCP's, and the TCP site
};

/// Writes the planning-joint values q (n) into ws.data->qpos and updates the frames they move:
/// MuJoCo's forward kinematics restricted to the arm's moving subtree when
/// ws.static_frames_valid (the rest cannot have changed), the full mj_kinematics otherwise.
/// The other joints keep their values. With `frames` other than kAll, the moving frames it
/// leaves out keep stale values until the next kAll update.
void UpdateKinematics(const RobotModel& model, Workspace& ws, const Eigen::Ref<const VecX>& q,
                      Frames frames = Frames::kAll);

/// The full mj_kinematics on ws.data->qpos (after changing joints outside the arm); sets
/// ws.static_frames_valid.
void UpdateAllKinematics(const RobotModel& model, Workspace& ws);

/// mj_kinematics for the bodies [model.moving_body_begin(), end) and their geoms and sites
/// only (those of `frames`), with the same operations in the same order as MuJoCo's, so the
/// frames it computes are identical. Requires every other body's frame to be up to date in d.
void SubtreeKinematics(const RobotModel& model, mjData* d, Frames frames = Frames::kAll);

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

/// 6 x n Jacobian of the TCP from the joint axes and anchors of the last UpdateKinematics (any
/// Frames): column i is [a_i x (p - anchor_i); a_i] for a hinge, [a_i; 0] for a slide, which
/// is what mj_jacSite computes from d->cdof (equal to 1e-12, tested). It skips mj_comPos, the
/// composite inertias of every body in the model, which mj_jacSite needs only for an offset
/// that cancels: in Jacobian steering that call cost a third of each step.
void TcpJacobian(const RobotModel& model, const Workspace& ws,
                 Eigen::Ref<Eigen::Matrix<double, 6, Eigen::Dynamic>> J);

/// FK of the TCP for a configuration: UpdateKinematics (Frames::kTcp) then TcpPose.
Transform TcpPoseAt(const RobotModel& model, Workspace& ws, const Eigen::Ref<const VecX>& q);

}  // namespace jist
