// Forward kinematics and Jacobians of the planning arm: MuJoCo's, or the folded arm_chain.h.
#pragma once

#include <cstdint>

#include "common/pose.h"
#include "model/robot_model.h"

namespace jist {

/// 6 x n Jacobian: rows 0-2 linear velocity, rows 3-5 angular velocity, both in the world
/// frame; one column per planning joint.
using ArmJacobian = Eigen::Matrix<double, 6, Eigen::Dynamic>;

/// Which of the moving frames a kinematics update computes. The planners' hot loops need few
/// of them: a collision check, the collision geoms; a TCP pose, the TCP site. Both come from
/// the workspace's folded ArmChain (arm_chain.h: equal to MuJoCo's frames to rounding, for
/// less work); kAll is MuJoCo's own arithmetic, to the bit.
enum class Frames : uint8_t {
  kAll,        ///< bodies with their inertial frames, joints, geoms, sites (as mj_kinematics)
  kCollision,  ///< as kTcp, and the moving collision geoms
  kTcp,        ///< the planning joints' axes and anchors and their bodies, and the TCP site
};

/// Writes the planning-joint values q (n) into ws.data->qpos and updates the frames they move:
/// when ws.static_frames_valid and the other joints are where the last full update left them,
/// only the arm's moving subtree (kAll) or the folded chain (kCollision, kTcp); otherwise the
/// full mj_kinematics. The other joints keep their values. With `frames` other than kAll, the
/// moving frames it leaves out (body quaternions, the bodies between planning joints, visual
/// geoms, other sites) keep stale values until the next kAll update.
void UpdateKinematics(const RobotModel& model, Workspace& ws, const Eigen::Ref<const VecX>& q,
                      Frames frames = Frames::kAll);

/// As UpdateKinematics(model, ws, q, Frames::kTcp), and true when the folded chain computed
/// the frames: ws.chain then gives each moving collision geom's on demand (ArmChain::GeomFrame),
/// and ws.data's geom frames are stale. False after any other path, which also wrote the
/// Frames::kCollision frames into ws.data.
bool UpdateFoldedKinematics(const RobotModel& model, Workspace& ws, const Eigen::Ref<const VecX>& q);

/// The full mj_kinematics on ws.data->qpos (after changing joints outside the arm); sets
/// ws.static_frames_valid.
void UpdateAllKinematics(const RobotModel& model, Workspace& ws);

/// mj_kinematics for the bodies [model.moving_body_begin(), end) and their geoms and sites
/// only (those of `frames`), with the same operations in the same order as MuJoCo's, so the
/// frames it computes are identical. Requires every other body's frame to be up to date in d.
/// UpdateKinematics uses it for kAll, and for the others when the chain does not fold.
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
/// that cancels: Jacobian steering needs a Jacobian every step, and that call would be a large
/// share of the step.
void TcpJacobian(const RobotModel& model, const Workspace& ws,
                 Eigen::Ref<Eigen::Matrix<double, 6, Eigen::Dynamic>> J);

/// FK of the TCP for a configuration: UpdateKinematics (Frames::kTcp) then TcpPose.
Transform TcpPoseAt(const RobotModel& model, Workspace& ws, const Eigen::Ref<const VecX>& q);

}  // namespace jist
