#include "sim/controller.h"

#include <algorithm>
#include <string>

#include "common/check.h"

namespace jist {

ArmController::ArmController(const RobotModel& robot) : robot_(robot) {
  const mjModel* m = robot.mj();
  std::vector<int> planning_of_joint(m->njnt, -1);
  for (int i = 0; i < robot.num_joints(); ++i) planning_of_joint[robot.joint_ids()[i]] = i;
  for (int j = 0; j < m->njnt; ++j) {
    const int type = m->jnt_type[j];
    if (type != mjJNT_HINGE && type != mjJNT_SLIDE) continue;
    const char* name = mj_id2name(m, mjOBJ_JOINT, j);
    if (name == nullptr) continue;
    const int pos = mj_name2id(m, mjOBJ_ACTUATOR, (std::string(name) + "_pos").c_str());
    const int vel = mj_name2id(m, mjOBJ_ACTUATOR, (std::string(name) + "_vel").c_str());
    if (pos < 0) {
      if (planning_of_joint[j] >= 0) {
        throw InputError(StrCat("controller: planning joint '", name,
                                "' has no position actuator '", name, "_pos'"));
      }
      continue;  // not a robot joint (a finger, an object)
    }
    joints_.push_back({m->jnt_qposadr[j], m->jnt_dofadr[j], pos, vel, planning_of_joint[j],
                       m->qpos0[m->jnt_qposadr[j]]});
  }
  acc_.assign(m->nv, 0.0);
  force_.assign(m->nv, 0.0);
}

void ArmController::SetHoldPositions(const double* qpos) {
  for (Joint& j : joints_) j.hold = qpos[j.qpos_adr];
}

void ArmController::Apply(mjData* d, const Eigen::Ref<const VecX>& q_ref,
                          const Eigen::Ref<const VecX>& qd_ref,
                          const Eigen::Ref<const VecX>& qdd_ref) {
  const mjModel* m = robot_.mj();
  // M qdd_ref on the planning dofs (the other entries of acc_ stay zero).
  for (const Joint& j : joints_) {
    if (j.planning_index >= 0) acc_[j.dof_adr] = qdd_ref[j.planning_index];
  }
  mj_mulM(m, d, force_.data(), acc_.data());
  for (const Joint& j : joints_) {
    const bool planned = j.planning_index >= 0;
    const double q = planned ? q_ref[j.planning_index] : j.hold;
    const double qd = planned ? qd_ref[j.planning_index] : 0.0;
    if (j.pos_actuator >= 0) {
      double c = q;
      if (m->actuator_ctrllimited[j.pos_actuator]) {
        c = std::clamp(c, m->actuator_ctrlrange[2 * j.pos_actuator],
                       m->actuator_ctrlrange[2 * j.pos_actuator + 1]);
      }
      d->ctrl[j.pos_actuator] = c;
    }
    if (j.vel_actuator >= 0) {
      double c = qd;
      if (m->actuator_ctrllimited[j.vel_actuator]) {
        c = std::clamp(c, m->actuator_ctrlrange[2 * j.vel_actuator],
                       m->actuator_ctrlrange[2 * j.vel_actuator + 1]);
      }
      d->ctrl[j.vel_actuator] = c;
    }
    d->qfrc_applied[j.dof_adr] = d->qfrc_bias[j.dof_adr] + (planned ? force_[j.dof_adr] : 0.0);
  }
}

}  // namespace jist
