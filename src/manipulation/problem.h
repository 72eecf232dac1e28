// Pick and place problems: a scene, the arm's start, and a goal *set* of end-effector poses
// (pre-grasps 2 cm back from each grasp, pre-placements 5 cm above the support), never a
// single arm configuration. Grasps whose free-flying, open end effector collides at the grasp
// or the pre-grasp are dropped, as in the paper, and so are poses beyond the arm's reach.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "collision/follow_up.h"
#include "collision/collision_model.h"
#include "manipulation/grasps.h"
#include "scene/scene_builder.h"

namespace jist {

enum class Task { kPick, kPlace };
const char* TaskName(Task task);
/// "pick" or "place"; throws InputError naming the field otherwise.
Task ParseTask(const std::string& name);

/// One goal of the set: the pose the planner must reach and the final pose the executor goes
/// on to (the grasp, or the placement).
struct GoalPose {
  Transform X_WG;        ///< pre-grasp or pre-placement TCP pose: the planner's goal
  Transform X_WG_final;  ///< grasp or placement TCP pose
  Grasp grasp;           ///< the grasp (in the object frame) this goal uses
  Transform X_WO_final = Transform::Identity();  ///< place: the object's final pose
};

/// How the goal set was filtered, so an empty set says why.
struct GoalSetReport {
  int generated = 0;       ///< candidate grasps or placements
  int collision_free = 0;  ///< after the free-flying end-effector checks
  int reachable = 0;       ///< within the arm's reach: the goal set
};

struct ProblemSettings {
  double pregrasp_distance = 0.02;   ///< back-off of the pre-grasp along the approach (m)
  double lift_height = 0.05;         ///< place: the held object starts this high (m)
  double preplace_height = 0.05;     ///< pre-placements this far above the support (m)
  double placement_spacing = 0.03;   ///< grid of placement positions (m)
  int placement_yaws = 4;            ///< object yaws per placement position
  /// A mesh target's resting poses a place uses: the one it stands in, then the steadiest
  /// others (MeshShape::other_rests), this many in all. Which of them the hand, holding the
  /// object as it does, can set down is left to the approach test (a side grasp cannot lay
  /// the object on the face its approach points away from). Boxes and cylinders are placed
  /// upright.
  int placement_rests = 6;
  double placement_gap = 0.01;       ///< a placement keeps this gap to other objects (m)
  uint64_t seed = 1;                 ///< for the IK restarts of the place start state
  /// Draws of the clutter to try until some goal has a collision-free IK solution (scenes are
  /// solvable at the goal by construction); 0 keeps the first draw whatever it is.
  int max_redraws = 20;
  int feasibility_attempts = 16;     ///< IK starts per goal in that check
  /// A goal configuration counts only when the arm can carry on from it without collision and
  /// within its joint limits, as the executor moves (see collision/follow_up.h). A pick:
  /// straight to the grasp (pregrasp_distance) and up `follow_up_lift`, or, where a bin's
  /// ceiling is nearer, at least `follow_up_min_lift` up. A place: down to the placement and,
  /// the object let go, back `follow_up_retreat` along the approach axis. false: the paper's
  /// goal test (the pose only).
  bool check_follow_up = true;
  double follow_up_lift = 0.10;      ///< m: the executor's lift where there is room
  double follow_up_min_lift = 0.05;  ///< m: the lowest lift a goal configuration may have
  double follow_up_retreat = 0.05;   ///< m: the executor's retreat after a place
};

struct ManipulationProblem {
  Task task = Task::kPick;
  Scene scene;
  RobotModelPtr robot;
  CollisionModelPtr collision;  ///< the held object attached for a place
  VecX start_qpos;              ///< full qpos (nq) of the keyframe "start"
  VecX q_start;                 ///< planning joints (n)
  std::vector<GoalPose> goals;
  /// Per goal, the executor's motions after it (a pick: to the grasp, then the lift; a
  /// place: down to the placement, then the retreat); empty when
  /// ProblemSettings::check_follow_up is off.
  std::vector<FollowUp> follow_ups;
  /// The target, which a pick's follow-up reaches and carries and a place's leaves out.
  int follow_up_ignore_body = -1;
  GoalSetReport report;
  double reach = 0;             ///< largest TCP distance from the arm's first joint (m)
  // Place tasks: the held object and its pose in the TCP frame.
  int attached_body = -1;
  Transform X_TO = Transform::Identity();
  Grasp held_grasp;
  /// A collision-free arm configuration at some goal, found by the solvability check (empty
  /// when the check was skipped or failed).
  VecX q_feasible_goal;
  int redraws = 0;              ///< how many clutter draws were rejected
  std::vector<std::string> notes;
};

/// Builds the scene and the goal set. For a place, the start is the post-grasp state: the
/// target held by a collision-free, reachable grasp and lifted `lift_height` clear of its
/// support. The clutter is drawn again (deterministically, up to max_redraws times) while no
/// goal has a collision-free IK solution. Throws InputError when no draw gives a place a
/// post-grasp start; an empty goal set is not an error (the planner reports it as a status).
ManipulationProblem MakeProblem(const SceneRequest& scene, Task task,
                                const ProblemSettings& settings = {});

/// The arm's reach: the largest distance from its first joint's axis point to the TCP over
/// random configurations (a conservative workspace bound).
double ArmReach(const RobotModel& robot, Workspace& ws, Rng& rng, int samples = 2000);

}  // namespace jist
