#include "sim/suction_seal.h"

#include <algorithm>
#include <cmath>

namespace jist {
namespace {

using RowMat3 = Eigen::Matrix<double, 3, 3, Eigen::RowMajor>;

// A force at a world point and a torque, as the 6 values xfrc_applied holds for body b (which
// act at its centre of mass).
Eigen::Matrix<double, 6, 1> Wrench(const mjData* d, int b, const Vec3& force, const Vec3& torque,
                                   const Vec3& point) {
  const Vec3 com(d->xipos + 3 * b);
  Eigen::Matrix<double, 6, 1> w;
  w << force, torque + (point - com).cross(force);
  return w;
}

void Add(mjData* d, int b, const Eigen::Matrix<double, 6, 1>& w, double sign) {
  for (int i = 0; i < 6; ++i) d->xfrc_applied[6 * b + i] += sign * w[i];
}

}  // namespace

SuctionSeal::SuctionSeal(const RobotModel& robot, const SuctionSealSettings& settings)
    : robot_(robot), s_(settings) {
  const int actuator = robot.gripper().suction_actuator;
  const mjModel* m = robot.mj();
  if (actuator >= 0 && m->actuator_trntype[actuator] == mjTRN_BODY) {
    cup_body_ = m->actuator_trnid[2 * actuator];
  }
}

void SuctionSeal::Apply(mjData* d) {
  const mjModel* m = robot_.mj();
  // Take back last step's wrench (anything else in xfrc_applied stays).
  if (applied_body_ >= 0) {
    Add(d, applied_body_, on_body_, -1);
    Add(d, cup_body_, on_cup_, -1);
    applied_body_ = -1;
  }
  if (cup_body_ < 0 || s_.max_force <= 0) return;
  const int actuator = robot_.gripper().suction_actuator;
  if (d->ctrl[actuator] <= 0.5) {
    body_ = -1;
    return;
  }
  // The free body the cup touches (the nearest contact).
  int touching = -1;
  double nearest = s_.contact_distance;
  for (int i = 0; i < d->ncon; ++i) {
    const mjContact& c = d->contact[i];
    const int b1 = m->geom_bodyid[c.geom1], b2 = m->geom_bodyid[c.geom2];
    const int other = b1 == cup_body_ ? b2 : b2 == cup_body_ ? b1 : -1;
    if (other < 0 || c.dist > nearest) continue;
    const int joint = m->body_jntadr[other];
    if (joint < 0 || m->jnt_type[joint] != mjJNT_FREE) continue;
    touching = other;
    nearest = c.dist;
  }
  if (touching < 0) {
    body_ = -1;
    return;
  }
  const Mat3 R_cup = Eigen::Map<const RowMat3>(d->xmat + 9 * cup_body_);
  const Vec3 p_cup(d->xpos + 3 * cup_body_);
  const Mat3 R_body = Eigen::Map<const RowMat3>(d->xmat + 9 * touching);
  const Vec3 com(d->xipos + 3 * touching);
  if (touching != body_) {  // a new seal keeps the pose it forms at
    body_ = touching;
    R_cup_body_ = R_cup.transpose() * R_body;
    p_cup_com_ = R_cup.transpose() * (com - p_cup);
  }
  // Velocities (world frame, [rotation; translation] at each body's origin).
  double v_body[6], v_cup[6];
  mj_objectVelocity(m, d, mjOBJ_BODY, touching, v_body, 0);
  mj_objectVelocity(m, d, mjOBJ_BODY, cup_body_, v_cup, 0);
  const Vec3 w_body(v_body), w_cup(v_cup);
  const Vec3 v_body_com = Vec3(v_body + 3) + w_body.cross(com - Vec3(d->xpos + 3 * touching));
  const Vec3 v_cup_at_com = Vec3(v_cup + 3) + w_cup.cross(com - p_cup);
  // Stiffness kept below what an explicit spring on this body's mass and inertia tolerates.
  const double dt = m->opt.timestep;
  const double rate = std::pow(0.3 / dt, 2);
  const double mass = std::max(1e-6, m->body_mass[touching]);
  const double inertia = std::max(1e-9, Vec3(m->body_inertia + 3 * touching).minCoeff());
  const double k_rot = std::min(s_.stiffness, rate * inertia);
  const double c_rot = 2 * s_.damping_ratio * std::sqrt(k_rot * inertia);
  const double k_lin = std::min(s_.linear_stiffness, rate * mass);
  const double c_lin = 2 * s_.damping_ratio * std::sqrt(k_lin * mass);
  // Torque toward the sealed orientation, force toward the sealed position.
  const Eigen::AngleAxisd error((R_cup * R_cup_body_) * R_body.transpose());
  Vec3 torque = k_rot * error.angle() * error.axis() - c_rot * (w_body - w_cup);
  if (torque.norm() > s_.max_moment) torque *= s_.max_moment / torque.norm();
  Vec3 force = k_lin * (p_cup + R_cup * p_cup_com_ - com) - c_lin * (v_body_com - v_cup_at_com);
  if (force.norm() > s_.max_force) force *= s_.max_force / force.norm();
  on_body_ = Wrench(d, touching, force, torque, com);
  on_cup_ = Wrench(d, cup_body_, -force, -torque, com);
  Add(d, touching, on_body_, 1);
  Add(d, cup_body_, on_cup_, 1);
  applied_body_ = touching;
}

}  // namespace jist
