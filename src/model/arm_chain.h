// The planning arm's forward kinematics folded into constant transforms, for the planners' hot
// loops (a collision check, a TCP pose, a Jacobian column).
//
// mj_kinematics composes every body of the moving subtree from quaternions, one small library
// call per operation, bodies without a planning joint included (the ReFlex hand has 17), and a
// search does it for every configuration check and TCP pose: its dominant cost. The joints the
// planner does not move hold still while it plans, so everything between two planning joints
// is one constant: the chain keeps one link per planning joint (a constant from its parent
// link, then the joint's turn or slide) and, per collision geom and for the TCP site, a
// constant from the nearest link above it. A pose then costs a sine, a cosine and two small
// products per link and one product per geom, inlined: less work than MuJoCo's for a TCP pose.
// The frames agree with mj_kinematics to rounding (1e-12 in the tests), not to the bit: the
// products are ordered differently.
//
// A chain is compiled from a Workspace's data at the values its other joints have then, so it
// belongs to that workspace (it holds scratch) and is recompiled after a full kinematics
// update (see UpdateKinematics).
#pragma once

#include <vector>

#include <mujoco/mujoco.h>

#include "common/pose.h"

namespace jist {

class RobotModel;

class ArmChain {
 public:
  /// Folds the moving subtree of `robot` at d->qpos (the joints that are not planning joints)
  /// onto the world frames in d of the bodies it hangs from (mj_kinematics must be current
  /// for them). False, and nothing compiled, when the subtree has a joint other than hinge or
  /// slide or a mocap body.
  bool Compile(const RobotModel& robot, const mjData* d);
  bool compiled() const { return compiled_; }

  /// Writes, for planning-joint values q (n), the frames MuJoCo's kinematics would: each
  /// planning joint's xaxis and xanchor and its body's xpos and xmat, the TCP site's
  /// site_xpos and site_xmat, and with `collision_geoms` the moving collision geoms'
  /// geom_xpos and geom_xmat. Other moving frames (xquat, bodies without a planning joint,
  /// other geoms and sites) are left as they were. No allocation.
  void Update(const Eigen::Ref<const VecX>& q, bool collision_geoms, mjData* d);

  /// The world frame of the k-th moving collision geom (robot.moving_collision_geoms()[k]) at
  /// the q of the last Update, the same values Update(q, true, d) writes: a collision check
  /// poses only the geoms its broad phase reaches. No allocation.
  void GeomFrame(int k, Mat3& R, Vec3& p) const {
    const Attached& g = geoms_[k];
    p = p_[g.link] + R_[g.link] * g.p;
    R.noalias() = R_[g.link] * g.R;
  }

 private:
  struct Link {
    int parent = -1;  ///< link index, or -1: the constant is the joint frame in the world
    Mat3 R_c = Mat3::Identity();  ///< parent link's frame to the joint's frame before it moves
    Vec3 p_c = Vec3::Zero();
    bool hinge = true;
    int q_index = 0;  ///< into q
    double qpos0 = 0;
    Vec3 axis = Vec3::UnitZ();  ///< unit, in the joint's frame
    Vec3 anchor = Vec3::Zero(); ///< hinge centre, in the joint's frame
    /// +1 or -1 when the axis is +z or -z (every joint of the shipped arms): the turn then
    /// mixes two columns (12 products) instead of a Rodrigues matrix product (45); 0 otherwise.
    int z_sign = 0;
    Mat3 K = Mat3::Zero();      ///< axis cross-product matrix (Rodrigues: I + sin K + (1-cos) K^2)
    Mat3 K2 = Mat3::Zero();
    int joint = -1;             ///< MuJoCo joint id
  };
  /// A frame rigidly carried by a link: a body, a geom or the TCP site.
  struct Attached {
    int link = 0;
    Mat3 R = Mat3::Identity();  ///< in the link's frame
    Vec3 p = Vec3::Zero();
    bool identity = false;      ///< R = I and p = 0 exactly (a link's own body): a copy
    int id = -1;                ///< MuJoCo body, geom or site id
  };
  static void Write(const Attached& a, const Mat3& R_L, const Vec3& p_L, mjtNum* xpos,
                    mjtNum* xmat);

  bool compiled_ = false;
  std::vector<Link> links_;
  std::vector<Attached> bodies_, geoms_;
  Attached tcp_;
  std::vector<Mat3> R_;  ///< per link, world frame after its joint (scratch)
  std::vector<Vec3> p_;
};

}  // namespace jist
