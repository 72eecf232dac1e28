#include "jist/baseline_tcp_chain.h"

#include <algorithm>
#include <cmath>

namespace jist {
namespace {

Quat QuatAt(const mjtNum* wxyz) { return Quat(wxyz[0], wxyz[1], wxyz[2], wxyz[3]).normalized(); }
Vec3 Vec3At(const mjtNum* v) { return Vec3(v[0], v[1], v[2]); }

Transform Translation(const Vec3& p) {
  Transform X = Transform::Identity();
  X.translation() = p;
  return X;
}

}  // namespace

TcpChain::TcpChain(const RobotModel& robot, const double* qpos) {
  const mjModel* m = robot.mj();
  const int site = robot.tcp_site();
  std::vector<int> bodies;
  for (int b = m->site_bodyid[site]; b > 0; b = m->body_parentid[b]) bodies.push_back(b);
  std::reverse(bodies.begin(), bodies.end());
  // The constant accumulated since the last planning joint.
  Transform constant = Transform::Identity();
  auto close_constant = [&](const Transform& X) {
    if (joints_.empty()) {
      R0_ = X.linear();
      p0_ = X.translation();
    } else {
      joints_.back().R_after = X.linear();
      joints_.back().p_after = X.translation();
    }
  };
  const auto& planned = robot.qpos_adr();
  for (int b : bodies) {
    if (m->body_mocapid[b] >= 0) supported_ = false;
    constant = constant * MakeTransform(Vec3At(m->body_pos + 3 * b), QuatAt(m->body_quat + 4 * b));
    for (int j = m->body_jntadr[b]; j >= 0 && j < m->body_jntadr[b] + m->body_jntnum[b]; ++j) {
      const int type = m->jnt_type[j];
      if (type != mjJNT_HINGE && type != mjJNT_SLIDE) {
        supported_ = false;
        continue;
      }
      const Vec3 axis = Vec3At(m->jnt_axis + 3 * j).normalized();
      const Vec3 anchor = Vec3At(m->jnt_pos + 3 * j);
      const int adr = m->jnt_qposadr[j];
      const auto it = std::find(planned.begin(), planned.end(), adr);
      if (it == planned.end()) {
        // A joint the planner does not move: part of the constant at its value.
        const double value = qpos[adr] - m->qpos0[adr];
        if (type == mjJNT_HINGE) {
          constant = constant * Translation(anchor) * Eigen::AngleAxisd(value, axis) *
                     Translation(-anchor);
        } else {
          constant = constant * Translation(axis * value);
        }
        continue;
      }
      Joint joint;
      joint.hinge = type == mjJNT_HINGE;
      joint.q_index = static_cast<int>(it - planned.begin());
      joint.qpos0 = m->qpos0[adr];
      joint.axis = axis;
      joint.K << 0, -axis.z(), axis.y(), axis.z(), 0, -axis.x(), -axis.y(), axis.x(), 0;
      joint.K2 = joint.K * joint.K;
      // A hinge rotates about its anchor: translate there, rotate, translate back.
      if (joint.hinge) constant = constant * Translation(anchor);
      close_constant(constant);
      joints_.push_back(joint);
      constant = joint.hinge ? Translation(-anchor) : Transform::Identity();
    }
  }
  constant = constant * MakeTransform(Vec3At(m->site_pos + 3 * site), QuatAt(m->site_quat + 4 * site));
  close_constant(constant);
}

Transform TcpChain::Pose(const Eigen::Ref<const VecX>& q) const {
  Mat3 R = R0_;
  Vec3 p = p0_;
  for (const Joint& j : joints_) {
    const double value = q[j.q_index] - j.qpos0;
    if (j.hinge) {
      const Mat3 Rj = Mat3::Identity() + std::sin(value) * j.K + (1 - std::cos(value)) * j.K2;
      R = R * Rj;
    } else {
      p += R * (j.axis * value);
    }
    p += R * j.p_after;
    R = R * j.R_after;
  }
  Transform X = Transform::Identity();
  X.linear() = R;
  X.translation() = p;
  return X;
}

}  // namespace jist
