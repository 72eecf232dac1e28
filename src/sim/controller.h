// The robot's joint controller in a composed MuJoCo scene, like an industrial arm's: a PD
// servo on every robot joint through its actuators "<joint>_pos" (reference position) and
// "<joint>_vel" (reference velocity), plus a model-based feed-forward through qfrc_applied,
// which leaves the robot's model as its file gives it (no gravcomp added): qfrc_bias (gravity,
// Coriolis and centrifugal terms at the current state) on every robot joint and M(q) qdd_ref on the
// planning joints (computed-torque feed-forward; contact forces are left to the servo).
// Joints that are not planned (the other arm, a torso) hold their reference (start) values.
#pragma once

#include <vector>

#include "model/robot_model.h"

namespace jist {

class ArmController {
 public:
  /// Finds the actuators of every robot joint. Throws InputError naming the joint when a
  /// planning joint has no "<joint>_pos" actuator.
  explicit ArmController(const RobotModel& robot);

  /// The values every robot joint holds when not driven by a reference: taken from a full
  /// qpos (nq), e.g. the start keyframe.
  void SetHoldPositions(const double* qpos);

  /// Writes ctrl of the robot joints' actuators and qfrc_applied of their dofs for the
  /// planning-joint reference (n values each). Requires mj_step1 on d (current qM and
  /// qfrc_bias); call mj_step2 afterwards. Does not allocate.
  void Apply(mjData* d, const Eigen::Ref<const VecX>& q_ref, const Eigen::Ref<const VecX>& qd_ref,
             const Eigen::Ref<const VecX>& qdd_ref);

  /// Number of robot joints driven (planning joints and held ones).
  int num_driven() const { return static_cast<int>(joints_.size()); }

 private:
  struct Joint {
    int qpos_adr, dof_adr;
    int pos_actuator, vel_actuator;  // -1 when absent
    int planning_index;              // -1 for a held joint
    double hold = 0;
  };
  const RobotModel& robot_;
  std::vector<Joint> joints_;
  std::vector<double> acc_, force_;  // (nv) scratch for M qdd
};

}  // namespace jist
