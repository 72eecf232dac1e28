// Forward kinematics of the TCP alone, for the baselines' cost evaluations: the DISP objective
// of RRT* and the path simplifier evaluates the TCP pose thousands of times per iteration, and
// mj_kinematics poses every body of the composed scene (objects included) each time.
//
// TcpChain folds the bodies from the world to the TCP site into one constant transform per
// joint (MuJoCo's body offsets, joint anchors and axes; joints the planner does not move at
// their given values), so a pose costs one rotation (Rodrigues) or translation per planning
// joint and two small products. It agrees with TcpPoseAt to rounding (tests).
#pragma once

#include <vector>

#include "common/pose.h"
#include "model/robot_model.h"

namespace jist {

class TcpChain {
 public:
  /// `qpos` (nq): values of the chain's joints that are not planning joints (e.g. a torso).
  TcpChain(const RobotModel& robot, const double* qpos);

  /// False when the chain has a joint other than hinge or slide, or a mocap body (then Pose
  /// must not be used).
  bool supported() const { return supported_; }

  /// The TCP pose in the world at planning-joint values q (n). Thread-safe.
  Transform Pose(const Eigen::Ref<const VecX>& q) const;

 private:
  // X_WT = X_0 * J_1(q) * X_1 * J_2(q) * X_2 ... : joint motions J_k between constants X_k.
  struct Joint {
    bool hinge = true;
    int q_index = 0;
    double qpos0 = 0;
    Vec3 axis = Vec3::UnitZ();  // unit, in the frame after the preceding constant
    Mat3 K = Mat3::Zero();      // cross-product matrix of the axis (Rodrigues) ...
    Mat3 K2 = Mat3::Zero();     // ... and its square
    Mat3 R_after = Mat3::Identity();  // the constant that follows the joint
    Vec3 p_after = Vec3::Zero();
  };
  Mat3 R0_ = Mat3::Identity();
  Vec3 p0_ = Vec3::Zero();
  std::vector<Joint> joints_;
  bool supported_ = true;
};

}  // namespace jist
