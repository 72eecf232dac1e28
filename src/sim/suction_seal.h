// The seal of a suction cup.
//
// MuJoCo's adhesion actuator pulls an object onto the cup through the cup's contacts, and
// a cylinder lip against a face gives MuJoCo a single contact point, which jumps around the rim
// as the load shifts: the object hangs from a pivot, swings (a box held by its side turns 50
// degrees), jolts and creeps along the lip. A real sealed cup holds the object rigidly up to a
// force of about (pressure difference x lip area x friction) and a moment of about (pressure
// difference x lip area x lip radius), and lets go beyond.
//
// This model: while suction is on (the suction actuator's ctrl > 0.5, read after any
// disturbance an observer injects) and a free body rests on the lip, the weld the composer put
// between the cup and that body (model/compose.h) is switched on at the pose the two have then.
// The constraint solver holds it, implicitly, so light bodies stay stable; the lip stops
// colliding meanwhile (the body covers it). When the weld's force exceeds `max_force` or its
// moment `max_moment` while it carries the body alone (the body touches nothing else), the seal
// breaks and stays broken until suction goes off. Suction off: the weld goes off and the lip
// collides again.
#pragma once

#include <vector>

#include <mujoco/mujoco.h>

namespace jist {

struct SuctionSealSettings {
  double max_force = 15.0;  ///< N: the seal breaks above this pull / shear force (0: no seal)
  double max_moment = 0.8;  ///< N m: the seal breaks above this bending / twisting moment
  /// m: the seal forms when the lip is this near a face (the lip's margin, 6 mm, is where the
  /// adhesion starts to pull; 0 is touching).
  double contact_distance = 0.0;
  /// The seal forms once the body rests on the lip: sunk into it at most `max_depth` (m),
  /// moving against it slower than `settled_speed` (m/s) and `settled_rate` (rad/s).
  double max_depth = 0.002;
  double settled_speed = 0.02;
  double settled_rate = 0.2;
};

class SuctionSeal {
 public:
  /// `m` is the caller's own copy of the model: the seal switches the lip's contacts on and
  /// off in it (the welds themselves are switched in mjData's eq_active).
  /// Inert when the model has no suction actuator or no seal welds.
  SuctionSeal(mjModel* m, int suction_actuator, const SuctionSealSettings& settings);

  /// Forms or releases the seal. Call after mj_step1 (current kinematics and contacts), before
  /// mj_step2; a weld switched on here acts from the next step. Does not allocate.
  void Apply(mjData* d);

  /// Breaks the seal when the weld's force or moment of the step just taken exceeds the limits.
  /// Call after mj_step2.
  void AfterStep(mjData* d);

  /// The body the seal holds (-1: none).
  int sealed_body() const { return body_; }
  /// True once the seal has broken under load (until suction goes off).
  bool broken() const { return broken_; }
  /// The largest force (N) and moment (N m) the seal has carried alone so far.
  double peak_force() const { return peak_force_; }
  double peak_moment() const { return peak_moment_; }

 private:
  void Release(mjData* d);
  void SetLipColliding(bool on);

  struct LipGeom {
    int geom, contype, conaffinity;
  };

  mjModel* m_;
  int actuator_;
  SuctionSealSettings s_;
  int cup_body_ = -1;
  std::vector<int> weld_of_body_;  // body id -> its seal weld (-1: none)
  std::vector<LipGeom> lip_;       // the cup body's colliding geoms, as the model has them
  int body_ = -1;                  // sealed body
  int weld_ = -1;                  // its active weld
  bool broken_ = false;
  double peak_force_ = 0, peak_moment_ = 0;
};

}  // namespace jist
