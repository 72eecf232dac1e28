#include "model/arm_chain.h"

#include <algorithm>
#include <cmath>

#include "common/sin_cos.h"
#include "model/robot_model.h"

namespace jist {
namespace {

Transform Translation(const Vec3& p) {
  Transform X = Transform::Identity();
  X.translation() = p;
  return X;
}

Vec3 Vec3At(const mjtNum* v) { return Vec3(v[0], v[1], v[2]); }

using RowMajor3 = Eigen::Matrix<double, 3, 3, Eigen::RowMajor>;

}  // namespace

bool ArmChain::Compile(const RobotModel& robot, const mjData* d) {
  compiled_ = false;
  links_.clear();
  bodies_.clear();
  geoms_.clear();
  const mjModel* m = robot.kinematics_mj();
  const int begin = robot.moving_body_begin(), end = robot.moving_body_end();
  if (end <= begin) return false;
  // Per moving body: the link it hangs from (-1: none yet) and its frame in that link's frame.
  std::vector<int> link_of(end - begin, -1);
  std::vector<Transform> X_LB(end - begin, Transform::Identity());
  const std::vector<int>& planned = robot.qpos_adr();
  for (int b = begin; b < end; ++b) {
    if (m->body_mocapid[b] >= 0) return false;
    const int parent = m->body_parentid[b];
    int L = -1;
    Transform X = Transform::Identity();
    if (parent >= begin && parent < end) {
      L = link_of[parent - begin];
      X = X_LB[parent - begin];
    } else {
      X = TransformFromPosMat(d->xpos + 3 * parent, d->xmat + 9 * parent);
    }
    X = X * TransformFromPosQuat(m->body_pos + 3 * b, m->body_quat + 4 * b);
    bool has_link = false;
    for (int j = m->body_jntadr[b]; j >= 0 && j < m->body_jntadr[b] + m->body_jntnum[b]; ++j) {
      const int type = m->jnt_type[j];
      if (type != mjJNT_HINGE && type != mjJNT_SLIDE) return false;
      const Vec3 axis = Vec3At(m->jnt_axis + 3 * j).normalized();
      const Vec3 anchor = Vec3At(m->jnt_pos + 3 * j);
      const int adr = m->jnt_qposadr[j];
      const auto it = std::find(planned.begin(), planned.end(), adr);
      if (it == planned.end()) {
        // Not a planning joint: part of the constant, at its value now.
        const double value = d->qpos[adr] - m->qpos0[adr];
        X = type == mjJNT_HINGE ? X * Translation(anchor) * Eigen::AngleAxisd(value, axis) *
                                      Translation(-anchor)
                                : X * Translation(axis * value);
        continue;
      }
      Link link;
      link.parent = L;
      link.R_c = X.linear();
      link.p_c = X.translation();
      link.hinge = type == mjJNT_HINGE;
      link.q_index = static_cast<int>(it - planned.begin());
      link.qpos0 = m->qpos0[adr];
      link.axis = axis;
      link.anchor = anchor;
      link.K << 0, -axis.z(), axis.y(), axis.z(), 0, -axis.x(), -axis.y(), axis.x(), 0;
      link.K2 = link.K * link.K;
      if (axis == Vec3::UnitZ()) link.z_sign = 1;
      if (axis == -Vec3::UnitZ()) link.z_sign = -1;
      link.joint = j;
      links_.push_back(link);
      L = static_cast<int>(links_.size()) - 1;
      X = Transform::Identity();
      has_link = true;
    }
    link_of[b - begin] = L;
    X_LB[b - begin] = X;
    if (has_link) {
      const bool identity = X.matrix() == Eigen::Matrix4d::Identity();
      bodies_.push_back({L, X.linear(), X.translation(), identity, b});
    }
  }
  // A frame on a moving body, carried by its link.
  auto attach = [&](int body, const mjtNum* pos, const mjtNum* quat, int id, Attached& out) {
    if (body < begin || body >= end || link_of[body - begin] < 0) return false;
    const Transform X = X_LB[body - begin] * TransformFromPosQuat(pos, quat);
    out = {link_of[body - begin], X.linear(), X.translation(), false, id};
    return true;
  };
  for (int g : robot.moving_collision_geoms()) {
    Attached a;
    if (!attach(m->geom_bodyid[g], m->geom_pos + 3 * g, m->geom_quat + 4 * g, g, a)) return false;
    geoms_.push_back(a);
  }
  const int s = robot.tcp_site();
  if (!attach(m->site_bodyid[s], m->site_pos + 3 * s, m->site_quat + 4 * s, s, tcp_)) {
    return false;
  }
  R_.assign(links_.size(), Mat3::Identity());
  p_.assign(links_.size(), Vec3::Zero());
  compiled_ = true;
  return true;
}

void ArmChain::Write(const Attached& a, const Mat3& R_L, const Vec3& p_L, mjtNum* xpos,
                     mjtNum* xmat) {
  Eigen::Map<Vec3> p_out(xpos);
  Eigen::Map<RowMajor3> R_out(xmat);
  if (a.identity) {
    p_out = p_L;
    R_out = R_L;
    return;
  }
  p_out = p_L + R_L * a.p;
  R_out.noalias() = R_L * a.R;
}

void ArmChain::Update(const Eigen::Ref<const VecX>& q, bool collision_geoms, mjData* d) {
  for (size_t k = 0; k < links_.size(); ++k) {
    const Link& l = links_[k];
    Mat3 R_F;
    Vec3 p_F;
    if (l.parent < 0) {
      R_F = l.R_c;
      p_F = l.p_c;
    } else {
      R_F.noalias() = R_[l.parent] * l.R_c;
      p_F = p_[l.parent] + R_[l.parent] * l.p_c;
    }
    Eigen::Map<Vec3> axis_W(d->xaxis + 3 * l.joint), anchor_W(d->xanchor + 3 * l.joint);
    axis_W = R_F * l.axis;
    anchor_W = p_F + R_F * l.anchor;
    const double value = q[l.q_index] - l.qpos0;
    if (l.hinge) {
      double sin, cos;
      SinCos(value, &sin, &cos);
      if (l.z_sign != 0) {
        const double s = l.z_sign * sin;  // R_F * Rz(+-value)
        R_[k].col(0) = cos * R_F.col(0) + s * R_F.col(1);
        R_[k].col(1) = cos * R_F.col(1) - s * R_F.col(0);
        R_[k].col(2) = R_F.col(2);
      } else {
        R_[k].noalias() = R_F * (Mat3::Identity() + sin * l.K + (1 - cos) * l.K2);
      }
      p_[k] = anchor_W - R_[k] * l.anchor;
    } else {
      R_[k] = R_F;
      p_[k] = p_F + axis_W * value;
    }
  }
  for (const Attached& b : bodies_) {
    Write(b, R_[b.link], p_[b.link], d->xpos + 3 * b.id, d->xmat + 9 * b.id);
  }
  Write(tcp_, R_[tcp_.link], p_[tcp_.link], d->site_xpos + 3 * tcp_.id, d->site_xmat + 9 * tcp_.id);
  if (!collision_geoms) return;
  for (const Attached& g : geoms_) {
    Write(g, R_[g.link], p_[g.link], d->geom_xpos + 3 * g.id, d->geom_xmat + 9 * g.id);
  }
}

}  // namespace jist
