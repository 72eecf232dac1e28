#include "kinematics/forward.h"

#include <algorithm>

#include "common/check.h"

namespace jist {

namespace {

// UpdateKinematics, with `geoms_on_demand`: the folded chain leaves the collision geoms to
// ArmChain::GeomFrame. True when the folded chain computed the frames.
bool Update(const RobotModel& model, Workspace& ws, const Eigen::Ref<const VecX>& q,
            Frames frames, bool geoms_on_demand) {
  JIST_DEMAND(q.size() == model.num_joints(), "configuration has ", q.size(), " values, the arm ",
              model.num_joints());
  model.SetArmConfiguration(q, ws.data->qpos);
  if (ws.static_frames_valid && model.moving_body_end() > model.moving_body_begin()) {
    // Joints outside the arm must not have moved since the last full update (cheap to check,
    // and it keeps callers who write other joints' qpos correct).
    const double* now = ws.data->qpos;
    const double* then = ws.qpos_at_full.data();
    bool unchanged = true;
    for (const auto& [begin, end] : model.other_qpos_runs()) {
      unchanged = unchanged && std::equal(now + begin, now + end, then + begin);
    }
    if (unchanged) {
      if (frames != Frames::kAll) {
        // The hot loops' updates: the folded chain when the subtree folds (arm_chain.h).
        if (!ws.chain_current) {
          ws.chain.Compile(model, ws.data.get());
          ws.chain_current = true;
        }
        if (ws.chain.compiled()) {
          ws.chain.Update(q, frames == Frames::kCollision && !geoms_on_demand, ws.data.get());
          return true;
        }
      }
      SubtreeKinematics(model, ws.data.get(), frames);
      return false;
    }
  }
  UpdateAllKinematics(model, ws);
  return false;
}

}  // namespace

void UpdateKinematics(const RobotModel& model, Workspace& ws, const Eigen::Ref<const VecX>& q,
                      Frames frames) {
  Update(model, ws, q, frames, false);
}

bool UpdateFoldedKinematics(const RobotModel& model, Workspace& ws,
                            const Eigen::Ref<const VecX>& q) {
  return Update(model, ws, q, Frames::kCollision, true);
}

void UpdateAllKinematics(const RobotModel& model, Workspace& ws) {
  mj_kinematics(model.kinematics_mj(), ws.data.get());
  ws.qpos_at_full = Eigen::Map<const VecX>(ws.data->qpos, model.mj()->nq);
  ws.static_frames_valid = true;
  ws.chain_current = false;  // the other joints may have moved
}

namespace {

// mj_kinematics' step for body i (its parent's frame up to date), the inertial frame only when
// asked.
void BodyFrame(const mjModel* m, mjData* d, int i, bool inertia) {
  mjtNum xpos[3], xquat[4];
  const int pid = m->body_parentid[i];
  mju_mulMatVec3(xpos, d->xmat + 9 * pid, m->body_pos + 3 * i);
  mju_addTo3(xpos, d->xpos + 3 * pid);
  mju_mulQuat(xquat, d->xquat + 4 * pid, m->body_quat + 4 * i);
  for (int j = m->body_jntadr[i]; j >= 0 && j < m->body_jntadr[i] + m->body_jntnum[i]; ++j) {
    const int qadr = m->jnt_qposadr[j];
    mju_rotVecQuat(d->xaxis + 3 * j, m->jnt_axis + 3 * j, xquat);
    mju_rotVecQuat(d->xanchor + 3 * j, m->jnt_pos + 3 * j, xquat);
    mju_addTo3(d->xanchor + 3 * j, xpos);
    if (m->jnt_type[j] == mjJNT_SLIDE) {
      mju_addToScl3(xpos, d->xaxis + 3 * j, d->qpos[qadr] - m->qpos0[qadr]);
    } else {  // hinge: turn about the anchor
      mjtNum qloc[4], vec[3];
      mju_axisAngle2Quat(qloc, m->jnt_axis + 3 * j, d->qpos[qadr] - m->qpos0[qadr]);
      mju_mulQuat(xquat, xquat, qloc);
      mju_rotVecQuat(vec, m->jnt_pos + 3 * j, xquat);
      mju_sub3(xpos, d->xanchor + 3 * j, vec);
    }
  }
  mju_normalize4(xquat);
  mju_copy4(d->xquat + 4 * i, xquat);
  mju_copy3(d->xpos + 3 * i, xpos);
  mju_quat2Mat(d->xmat + 9 * i, xquat);
  if (inertia) {
    mj_local2Global(d, d->xipos + 3 * i, d->ximat + 9 * i, m->body_ipos + 3 * i,
                    m->body_iquat + 4 * i, i, m->body_sameframe[i]);
  }
}

void GeomFrame(const mjModel* m, mjData* d, int g) {
  mj_local2Global(d, d->geom_xpos + 3 * g, d->geom_xmat + 9 * g, m->geom_pos + 3 * g,
                  m->geom_quat + 4 * g, m->geom_bodyid[g], m->geom_sameframe[g]);
}

void SiteFrame(const mjModel* m, mjData* d, int s) {
  mj_local2Global(d, d->site_xpos + 3 * s, d->site_xmat + 9 * s, m->site_pos + 3 * s,
                  m->site_quat + 4 * s, m->site_bodyid[s], m->site_sameframe[s]);
}

}  // namespace

void SubtreeKinematics(const RobotModel& model, mjData* d, Frames frames) {
  const mjModel* m = model.kinematics_mj();
  switch (frames) {
    case Frames::kAll:
      for (int i = model.moving_body_begin(); i < model.moving_body_end(); ++i) {
        BodyFrame(m, d, i, true);
      }
      for (int g : model.moving_geoms()) GeomFrame(m, d, g);
      for (int s : model.moving_sites()) SiteFrame(m, d, s);
      break;
    case Frames::kCollision:
      for (int i = model.moving_body_begin(); i < model.moving_body_end(); ++i) {
        BodyFrame(m, d, i, false);
      }
      for (int g : model.moving_collision_geoms()) GeomFrame(m, d, g);
      SiteFrame(m, d, model.tcp_site());
      break;
    case Frames::kTcp:
      for (int i : model.tcp_chain_bodies()) BodyFrame(m, d, i, false);
      SiteFrame(m, d, model.tcp_site());
      break;
  }
}

void UpdateKinematicsAndJacobians(const RobotModel& model, Workspace& ws,
                                  const Eigen::Ref<const VecX>& q) {
  UpdateKinematics(model, ws, q);
  mj_comPos(model.kinematics_mj(), ws.data.get());
}

Transform SitePose(const Workspace& ws, int site) {
  return TransformFromPosMat(ws.data->site_xpos + 3 * site, ws.data->site_xmat + 9 * site);
}

void SiteJacobian(const RobotModel& model, Workspace& ws, int site, ArmJacobian& J) {
  mj_jacSite(model.kinematics_mj(), ws.data.get(), ws.jacp.data(), ws.jacr.data(), site);
  J.resize(6, model.num_joints());
  for (int i = 0; i < model.num_joints(); ++i) {
    const int dof = model.dof_adr()[i];
    J.block<3, 1>(0, i) = ws.jacp.col(dof);
    J.block<3, 1>(3, i) = ws.jacr.col(dof);
  }
}

void TcpJacobian(const RobotModel& model, const Workspace& ws,
                 Eigen::Ref<Eigen::Matrix<double, 6, Eigen::Dynamic>> J) {
  const mjModel* m = model.kinematics_mj();
  const mjData* d = ws.data.get();
  const Eigen::Map<const Vec3> p(d->site_xpos + 3 * model.tcp_site());
  for (int i = 0; i < model.num_joints(); ++i) {
    const int j = model.joint_ids()[i];
    const Eigen::Map<const Vec3> axis(d->xaxis + 3 * j);
    if (m->jnt_type[j] == mjJNT_SLIDE) {
      J.col(i) << axis, Vec3::Zero();
    } else {
      J.col(i) << axis.cross(p - Eigen::Map<const Vec3>(d->xanchor + 3 * j)), axis;
    }
  }
}

Transform TcpPoseAt(const RobotModel& model, Workspace& ws, const Eigen::Ref<const VecX>& q) {
  UpdateKinematics(model, ws, q, Frames::kTcp);
  return TcpPose(model, ws);
}

}  // namespace jist
