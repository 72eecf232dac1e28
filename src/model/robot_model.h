// The planning view of a composed MuJoCo model: the joints the planner moves, the flange and
// tool-centre-point sites, the end effector's hull points, the gripper's commands.
//
// Immutable after construction and safe to share between threads (MuJoCo's model/data split):
// everything that changes while planning or simulating lives in a Workspace (mjData + scratch).
#pragma once

#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "common/pose.h"
#include "model/arm_chain.h"
#include "model/compose.h"
#include "model/mujoco_load.h"

namespace jist {

/// How to open and close the end effector: ctrl values for its actuators.
struct GripperCommands {
  std::vector<int> actuators;      ///< actuator ids of the end effector
  std::vector<double> open_ctrl;   ///< per actuator, the "open" keyframe's ctrl
  std::vector<double> closed_ctrl; ///< per actuator, the "closed" keyframe's ctrl
  int preshape_actuator = -1;      ///< ReFlex finger rotation, -1 when there is none
  int suction_actuator = -1;       ///< adhesion actuator of a suction cup, -1 when none
};

class RobotModel {
 public:
  /// Reads the jist metadata (<custom> jist_*) and the naming conventions of a composed model.
  /// Throws InputError naming what is missing when the model is not a jist composition.
  static std::shared_ptr<const RobotModel> FromXml(const std::string& xml,
                                                   const std::string& origin);
  static std::shared_ptr<const RobotModel> FromFile(const std::string& path);
  static std::shared_ptr<const RobotModel> FromComposition(const ComposedModel& composed);

  const mjModel* mj() const { return model_.get(); }
  /// The same model with a small arena (no room for contacts or constraints): the mjData of a
  /// Workspace is made from it, so per-thread kinematics scratch does not carry the arena the
  /// physics reserves for its contacts, constraints and solver. Use it for
  /// mj_kinematics, mj_comPos and the Jacobians; use mj() for anything that collides or steps.
  const mjModel* kinematics_mj() const { return kinematics_model_.get(); }
  const std::string& xml() const { return xml_; }
  const std::string& robot_id() const { return robot_id_; }
  const std::string& gripper_id() const { return gripper_id_; }
  const std::string& arm() const { return arm_; }

  /// Number of planning joints n (the arm's joints; the torso and the other arm stay put).
  int num_joints() const { return static_cast<int>(joint_ids_.size()); }
  const std::vector<int>& joint_ids() const { return joint_ids_; }
  const std::vector<int>& qpos_adr() const { return qpos_adr_; }
  const std::vector<int>& dof_adr() const { return dof_adr_; }
  const std::vector<std::string>& joint_names() const { return joint_names_; }
  const VecX& lower() const { return lower_; }                       ///< (n) rad or m
  const VecX& upper() const { return upper_; }                       ///< (n)
  const VecX& max_velocity() const { return max_velocity_; }         ///< (n) per second
  const VecX& max_acceleration() const { return max_acceleration_; } ///< (n) per second^2

  int flange_site() const { return flange_site_; }
  int tcp_site() const { return tcp_site_; }
  /// Hull points of the end effector in the TCP frame (3 x k), open fingers: DISP uses them.
  const Eigen::Matrix3Xd& hull_points_tcp() const { return hull_points_tcp_; }

  /// True for bodies that move when a planning joint moves (arm links after the first
  /// planning joint, the end effector, and anything attached below them).
  bool BodyMovesWithArm(int body) const { return moves_with_arm_[body]; }
  /// True for the end effector's bodies (the subtree of "gripper_mount").
  bool BodyIsGripper(int body) const { return is_gripper_[body]; }
  int gripper_mount_body() const { return gripper_mount_body_; }

  /// The bodies the arm moves form one contiguous range [begin, end) in MuJoCo's depth-first
  /// body order (the subtree of the first planning joint's body), with their geoms and sites:
  /// the only frames that change when the planning joints do. Empty (begin == end) when the
  /// subtree holds a joint other than hinge or slide; kinematics then update everything.
  int moving_body_begin() const { return moving_body_begin_; }
  int moving_body_end() const { return moving_body_end_; }
  const std::vector<int>& moving_geoms() const { return moving_geoms_; }
  const std::vector<int>& moving_sites() const { return moving_sites_; }
  /// The moving geoms that collide (contype or conaffinity set): the collision checker's.
  const std::vector<int>& moving_collision_geoms() const { return moving_collision_geoms_; }
  /// The moving bodies the TCP hangs from (its body and its ancestors in the range), in order.
  const std::vector<int>& tcp_chain_bodies() const { return tcp_chain_bodies_; }
  /// Per qpos entry (nq): whether it belongs to a planning joint.
  const std::vector<bool>& is_arm_qpos() const { return is_arm_qpos_; }
  /// The qpos addresses that are not the arm's, ascending.
  const std::vector<int>& other_qpos() const { return other_qpos_; }
  /// other_qpos() as runs [begin, end) of consecutive addresses (a scene's objects' free
  /// joints make it long: the kinematics compare runs, not entries).
  const std::vector<std::pair<int, int>>& other_qpos_runs() const { return other_qpos_runs_; }

  const GripperCommands& gripper() const { return gripper_; }
  /// A <custom><numeric> field of the composed model by name (e.g. an imported end effector's
  /// "jist_parallel_geometry"); empty when the model has none.
  std::vector<double> CustomNumeric(const char* name) const;

  /// Full qpos (nq) of a keyframe; throws InputError listing the keyframes if absent.
  VecX KeyframeQpos(const std::string& key) const;
  /// Full ctrl (nu) of a keyframe.
  VecX KeyframeCtrl(const std::string& key) const;
  /// Planning-joint values (n) extracted from a full qpos.
  VecX ArmConfiguration(const VecX& qpos) const;
  /// Writes planning-joint values into a full qpos.
  void SetArmConfiguration(const Eigen::Ref<const VecX>& q, double* qpos) const;
  /// True when q is finite and inside the joint limits (with a tolerance).
  bool WithinLimits(const Eigen::Ref<const VecX>& q, double tolerance = 1e-9) const;

 private:
  RobotModel() = default;
  void Initialize();

  MjModelPtr model_;
  MjModelPtr kinematics_model_;
  std::string xml_;
  std::string robot_id_, gripper_id_, arm_;
  std::vector<int> joint_ids_, qpos_adr_, dof_adr_;
  std::vector<std::string> joint_names_;
  VecX lower_, upper_, max_velocity_, max_acceleration_;
  int flange_site_ = -1, tcp_site_ = -1, gripper_mount_body_ = -1;
  Eigen::Matrix3Xd hull_points_tcp_;
  std::vector<bool> moves_with_arm_, is_gripper_;
  int moving_body_begin_ = 0, moving_body_end_ = 0;
  std::vector<int> moving_geoms_, moving_sites_, moving_collision_geoms_, tcp_chain_bodies_;
  std::vector<bool> is_arm_qpos_;
  std::vector<int> other_qpos_;
  std::vector<std::pair<int, int>> other_qpos_runs_;
  GripperCommands gripper_;
};

using RobotModelPtr = std::shared_ptr<const RobotModel>;

/// Per-thread mutable state for one RobotModel's kinematics: MuJoCo data (of
/// kinematics_mj(): no room for contacts, never pass it to mj_collision, mj_forward or
/// mj_step) and scratch buffers.
struct Workspace {
  explicit Workspace(const RobotModel& model);
  MjDataPtr data;
  /// True while every frame outside the arm's moving subtree matches data->qpos, so arm
  /// kinematics may update the subtree alone. Clear it after writing other joints' qpos.
  bool static_frames_valid = false;
  VecX qpos_at_full;  ///< (nq) qpos of the last full update: a change outside the arm is seen
  /// The arm folded at the other joints' values of the last full update (UpdateKinematics
  /// compiles it on first use after one; see arm_chain.h).
  ArmChain chain;
  bool chain_current = false;
  Eigen::Matrix<double, 3, Eigen::Dynamic, Eigen::RowMajor> jacp;  ///< (3 x nv) scratch
  Eigen::Matrix<double, 3, Eigen::Dynamic, Eigen::RowMajor> jacr;  ///< (3 x nv) scratch
};

}  // namespace jist
