// The stiffness of a sealed suction cup.
//
// MuJoCo 2.2.2's adhesion actuator pulls an object onto the cup through the cup's contacts, and
// a cylinder lip against a face gives MuJoCo a single contact point: the object hangs from a
// pivot and swings (a box held by its side turns 50 degrees) and creeps along the lip (about
// 1 cm in 8 s). A real sealed cup holds a force up to about (pressure difference x lip area x
// friction) and a moment up to about (pressure difference x lip area x lip radius). This model
// adds that: while suction is on (the suction actuator's ctrl > 0.5, read after any disturbance
// an observer injects) and the cup touches a free body, a spring-damper wrench holds the body's
// pose relative to the cup at its value when the seal formed, capped at `max_force` and
// `max_moment`; the opposite wrench acts on the cup. No contact or suction off: nothing, and the
// seal is forgotten.
#pragma once

#include "model/robot_model.h"

namespace jist {

struct SuctionSealSettings {
  double max_force = 15.0;   ///< N: the seal's largest shear / pull force (0: no seal model)
  double max_moment = 0.8;   ///< N m: the seal's largest bending moment
  double stiffness = 5.0;    ///< N m / rad, lowered for light bodies to stay stable
  double linear_stiffness = 2000;  ///< N / m, lowered for light bodies to stay stable
  double damping_ratio = 0.7;
  double contact_distance = 0.004;  ///< m: the cup "touches" within this (its margin is 6 mm)
};

class SuctionSeal {
 public:
  /// For a model with a suction actuator (RobotModel::gripper().suction_actuator); inert
  /// otherwise.
  SuctionSeal(const RobotModel& robot, const SuctionSealSettings& settings);

  /// Adds the seal's wrench to d->xfrc_applied (taking back what it added the step before).
  /// Requires current kinematics and contacts (mj_step1, or mj_forward). Does not allocate.
  void Apply(mjData* d);

  /// The body the seal holds (-1: none).
  int sealed_body() const { return body_; }

 private:
  const RobotModel& robot_;
  SuctionSealSettings s_;
  int cup_body_ = -1;
  int body_ = -1;              // sealed free body
  Mat3 R_cup_body_ = Mat3::Identity();  // the body's orientation in the cup frame at sealing
  Vec3 p_cup_com_ = Vec3::Zero();       // the body's centre of mass in the cup frame at sealing
  int applied_body_ = -1;      // where torques were added last step
  Eigen::Matrix<double, 6, 1> on_body_, on_cup_;  // what was added to xfrc_applied
};

}  // namespace jist
