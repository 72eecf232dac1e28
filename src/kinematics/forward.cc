#include "kinematics/forward.h"

#include "common/check.h"

namespace jist {

void UpdateKinematics(const RobotModel& model, Workspace& ws, const Eigen::Ref<const VecX>& q) {
  JIST_DEMAND(q.size() == model.num_joints(), "configuration has ", q.size(), " values, the arm ",
              model.num_joints());
  model.SetArmConfiguration(q, ws.data->qpos);
  mj_kinematics(model.mj(), ws.data.get());
}

void UpdateKinematicsAndJacobians(const RobotModel& model, Workspace& ws,
                                  const Eigen::Ref<const VecX>& q) {
  UpdateKinematics(model, ws, q);
  mj_comPos(model.mj(), ws.data.get());
}

Transform SitePose(const Workspace& ws, int site) {
  return TransformFromPosMat(ws.data->site_xpos + 3 * site, ws.data->site_xmat + 9 * site);
}

void SiteJacobian(const RobotModel& model, Workspace& ws, int site, ArmJacobian& J) {
  mj_jacSite(model.mj(), ws.data.get(), ws.jacp.data(), ws.jacr.data(), site);
  J.resize(6, model.num_joints());
  for (int i = 0; i < model.num_joints(); ++i) {
    const int dof = model.dof_adr()[i];
    J.block<3, 1>(0, i) = ws.jacp.col(dof);
    J.block<3, 1>(3, i) = ws.jacr.col(dof);
  }
}

Transform TcpPoseAt(const RobotModel& model, Workspace& ws, const Eigen::Ref<const VecX>& q) {
  UpdateKinematics(model, ws, q);
  return TcpPose(model, ws);
}

}  // namespace jist
