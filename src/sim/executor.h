// Simulated execution of a planned pick or place in MuJoCo physics (gravity, contacts, the
// clutter as free bodies), with an honest verdict.
//
//   ExecutionReport report = Execute(problem, plan.path, plan.goal_index);
//   if (!report.success) std::puts(report.reason.c_str());
//
// Pick: the scene settles; the arm follows the time-parameterised plan to the pre-grasp; the
// ReFlex hand takes the grasp's preshape; the TCP moves `approach_distance` along its approach
// axis on a straight line (damped least squares on the TCP); the gripper closes (fingers, jaws,
// or suction on); the TCP rises `lift_height` straight up (lower where a bin's ceiling is
// nearer: as high as the goal's follow-up found free) and holds for `hold_time`. Verdict: the
// target rose at least `min_lift_fraction` of that and stays in the gripper (in contact, its grasp point
// sliding less than `max_slip` from the TCP during the hold). How far each clutter object was pushed
// is reported.
// Place: the gripper closes on the object held in the start state (a stiff spring holds the
// object where it is while the gripper closes); the arm follows the plan to the pre-placement,
// lowers the object `lower_distance` (the line shifted by how far the object as the gripper
// really holds it would miss the placement: a suction cup draws it in on its bellows, fingers
// pull it toward the palm and let it tilt), releases it, retreats along the approach axis
// until the open gripper clears it (`retreat_distance` at least) and waits. Verdict:
// the object rests as placed (upright, or a mesh on the face it was set down on) within
// `place_position_tolerance` and `place_rotation_tolerance` of the placement, touching the
// gripper no more.
//
// The simulator never plans and never renders: an ExecutionObserver sees the state at a frame
// rate of its choice (and at key moments) and may disturb the run (fault injection).
#pragma once

#include <string>
#include <vector>

#include "manipulation/problem.h"
#include "kinematics/straight_line.h"
#include "sim/suction_seal.h"
#include "sim/trajectory.h"

namespace jist {

/// The steps of an execution, in order.
enum class Phase {
  kSettle,     ///< pick: the scene settles under gravity before the arm moves
  kSecure,     ///< place: the gripper closes on the held object
  kTransit,    ///< the planned path, time-parameterised
  kPreshape,   ///< pick: the ReFlex fingers turn to the grasp's preshape
  kApproach,   ///< pick: straight along the approach axis to the grasp
  kClose,      ///< pick: the gripper closes (suction on)
  kLift,       ///< pick: straight up
  kHold,       ///< pick: the object is held still
  kLower,      ///< place: straight down onto the support
  kRelease,    ///< place: the gripper opens (suction off)
  kRetreat,    ///< place: straight back along the approach axis
  kRest,       ///< place: the object comes to rest
  kDone,
};
const char* PhaseName(Phase phase);

/// Why an execution failed (kNone when it succeeded).
enum class Failure {
  kNone,
  kTimeout,          ///< the arm did not reach a waypoint in time (blocked, or out of reach)
  kUnreachable,      ///< a straight-line TCP motion has no joint-space solution
  kFingersBlocked,   ///< the gripper closed on something other than the target
  kNothingGrasped,   ///< the gripper closed on nothing
  kDropped,          ///< the object fell out of the gripper
  kSlipped,          ///< the object moved in the gripper while held
  kNotLifted,        ///< the target did not rise far enough
  kNotReleased,      ///< place: the object stuck to the gripper
  kPlacementOff,     ///< place: the object rests too far from the placement
  kTipped,           ///< place: the object does not rest as placed (upright, or a mesh on the face set down on)
  kUnstable,         ///< the simulation diverged (MuJoCo warnings, non-finite state)
};
/// "none", "timeout", "unreachable", "fingers_blocked", "nothing_grasped", "dropped",
/// "slipped", "not_lifted", "not_released", "placement_off", "tipped", "unstable".
const char* FailureName(Failure failure);

struct ExecutionSettings {
  /// Timing of the planned path (fractions of the joint limits).
  TimingSettings transit{.velocity_scale = 0.6, .acceleration_scale = 0.5};
  /// Timing of the straight-line TCP motions (slow, as near objects).
  TimingSettings cartesian{.velocity_scale = 0.12,
                           .acceleration_scale = 0.25,
                           .thinning_tolerance = 2e-4,
                           .blend_deviation = 2e-4};
  /// The straight-line TCP motions' inverse kinematics.
  StraightLineSettings straight_line;
  double approach_distance = 0.02;  ///< pick: from the pre-grasp to the grasp (m)
  /// Pick (m); lower where the goal's follow-up lift ends short under a bin's ceiling
  /// (ManipulationProblem::follow_ups).
  double lift_height = 0.10;
  double hold_time = 2.0;           ///< pick (s)
  double lower_distance = 0.05;     ///< place: from the pre-placement down (m)
  /// Place: back along the approach axis (m), at least; on from there, where that is free,
  /// until the open gripper clears the object (ReleaseRetreat).
  double retreat_distance = 0.05;
  double settle_time = 0.3;         ///< pick: the scene settles first (s)
  double preshape_time = 0.6;       ///< pick: the ReFlex preshape turns (s)
  double close_time = 1.2;          ///< the gripper closes (s)
  /// Place: while the gripper closes on the held object at the start, a critically damped
  /// spring of this natural frequency (rad/s) holds the object at its start pose, its weight
  /// carried. The fingers push an object that yields, as a real grasp's do; on one held fixed
  /// in place they sink in, and the ReFlex's fingers, closing on a box's edges, wedged there
  /// and stayed locked on it after release.
  double secure_spring_frequency = 100;
  double release_time = 0.8;        ///< place: the gripper opens (s)
  double rest_time = 1.0;           ///< place: the object comes to rest (s), at least
  /// Place: the rest goes on, a quarter of rest_time at a time, while the object's mean speed
  /// over the last quarter is above settle_speed (m/s), up to max_rest_time (s): a cylinder
  /// let go with a degree of tilt rocks back upright over a few seconds.
  double settle_speed = 0.005;
  double max_rest_time = 4.0;
  /// The suction cup's seal: a weld that holds the body rigidly up to a force and a moment,
  /// which MuJoCo's adhesion alone does not (see sim/suction_seal.h); max_force = 0 turns it
  /// off.
  SuctionSealSettings suction_seal;
  /// After a trajectory ends, the arm has this long to come within `arrival_tolerance` (rad,
  /// largest joint error) of its end, or its TCP within `arrival_tcp_tolerance` (m) and
  /// `arrival_tcp_rotation_tolerance` (rad) of the end's, else the step times out.
  double arrival_timeout = 1.5;
  double arrival_tolerance = 0.01;
  double arrival_tcp_tolerance = 0.002;
  double arrival_tcp_rotation_tolerance = 1 * M_PI / 180;
  // Verdict thresholds.
  /// Pick: the target rises at least this fraction of the TCP's lift (report.lift_height).
  double min_lift_fraction = 0.8;
  double max_slip = 0.01;                       ///< pick: largest slip while held (m)
  double place_position_tolerance = 0.01;       ///< place (m)
  double place_rotation_tolerance = 5 * M_PI / 180;  ///< place (rad)
  /// A contact counts when its distance is below this (m): touching, or within a suction
  /// cup's attraction margin.
  double contact_distance = 0.002;
};

/// Each phase's interval of simulated time.
struct PhaseSpan {
  Phase phase;
  double start = 0, end = 0;
  double tracking_error = 0;  ///< m: largest TCP distance from the reference in this phase
};

/// How far a clutter object moved from its rest pose (after the scene settled).
struct ObjectMotion {
  std::string name;
  double displacement = 0;  ///< m, of its centre
  double rotation = 0;      ///< rad
};

struct ExecutionReport {
  Task task = Task::kPick;
  bool success = false;
  Failure failure = Failure::kNone;
  std::string reason;            ///< one sentence: why it failed, or what succeeded
  Phase failed_phase = Phase::kDone;

  // Tracking, over every arm motion (transit and the straight-line moves).
  double tracking_error = 0;       ///< m: largest TCP distance from the reference at that time
  double tracking_rotation_error = 0;  ///< rad: the same for the TCP orientation
  double path_deviation = 0;       ///< m: largest TCP distance from the planned path's TCP curve (transit)
  double joint_tracking_error = 0; ///< rad: largest joint error against the reference
  double timing_deviation = 0;     ///< rad: the timing's bound on its distance from the polyline
  double transit_duration = 0;     ///< s: the planned path, time-parameterised
  double peak_velocity_ratio = 0;  ///< largest |qd_ref| / v_max of the references (<= 1)
  double peak_acceleration_ratio = 0;  ///< largest |qdd_ref| / a_max of the references
  double sim_time = 0;             ///< s of simulated time
  long steps = 0;                  ///< physics steps

  // Pick.
  double lift_height = 0;  ///< m: how far the TCP rose on the lift (ExecutionSettings)
  double lift = 0;      ///< m: the target's rise above its rest height at the end
  /// m: during the hold, how far the object's grasp point (the TCP's position in the object
  /// frame at the end of the lift) moved away from the TCP: sliding, not turning about it.
  double slip = 0;
  double hold_rotation = 0;  ///< rad: how far the object turned in the gripper during the hold
  bool in_hand = false; ///< in contact with the gripper at the end
  // Place.
  double place_position_error = 0;  ///< m: object centre to the placement's
  double place_rotation_error = 0;  ///< rad: to the placement's orientation (cylinders: tilt)
  double place_tilt = 0;            ///< rad: the object's z from the world's z
  double object_speed = 0;          ///< m/s: mean over the last quarter of the rest

  std::vector<ObjectMotion> clutter;
  double max_clutter_displacement = 0;  ///< m
  std::vector<PhaseSpan> phases;
  std::vector<std::string> warnings;     ///< MuJoCo warnings raised during the run
};

/// Watches (and may disturb) an execution. Every callback gets the live mjData with current
/// kinematics (the state at that time): render it, record it, or change ctrl / qfrc_applied /
/// xfrc_applied in OnControl to inject faults.
class ExecutionObserver {
 public:
  virtual ~ExecutionObserver() = default;
  /// Simulated seconds between OnFrame calls; 0 (the default) for none.
  virtual double frame_interval() const { return 0; }
  /// At t = 0 and then every frame_interval() of simulated time.
  virtual void OnFrame(const mjModel* /*m*/, mjData* /*d*/, double /*time*/, Phase /*phase*/) {}
  /// At the key moments: "start", "pregrasp", "grasp", "lift" (pick); "start", "preplace",
  /// "placed", "release" (place).
  virtual void OnKeyFrame(const char* /*name*/, const mjModel* /*m*/, mjData* /*d*/) {}
  /// Every physics step, after the controller wrote ctrl and qfrc_applied, before the step.
  virtual void OnControl(const mjModel* /*m*/, mjData* /*d*/, double /*time*/, Phase /*phase*/) {}
  /// Once at the end with the verdict and the final state.
  virtual void OnFinish(const ExecutionReport& /*report*/, const mjModel* /*m*/, mjData* /*d*/) {}
};

/// The gap a place's retreat leaves between the open gripper and the object it let go (m).
inline constexpr double kReleaseClearance = 0.01;

/// How far the open gripper (its hull, RobotModel::hull_points_tcp) goes back along the
/// approach axis (the TCP's z) until it has passed the object held at X_TO (the object in the
/// TCP frame) by kReleaseClearance; 0 when it is that far behind it already. A hand holding a
/// tall object from above still surrounds it after a short retreat.
double ReleaseRetreat(const RobotModel& robot, const ObjectShape& shape, const Transform& X_TO);

/// Executes a planned path of `problem` (its task decides pick or place) ending at goal
/// `goal_index`. The path's first waypoint must be the problem's start (within 1e-3 rad).
/// Throws InputError for an empty or malformed path or a goal index out of range.
ExecutionReport Execute(const ManipulationProblem& problem, const std::vector<VecX>& path,
                        int goal_index, const ExecutionSettings& settings = {},
                        ExecutionObserver* observer = nullptr);

}  // namespace jist
