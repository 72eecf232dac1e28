// The motions an executor makes after the planner's goal: for a pick, the 2 cm approach from
// the pre-grasp to the grasp and the lift; for a place, the lowering and, the object let go,
// the retreat. The paper's planners stop at the pre-grasp; a goal
// configuration whose elbow meets the shelf on the approach, or whose wrist meets the bin's
// ceiling on the lift, is a plan that cannot be executed. This check lets the planners count
// only goal configurations the arm can carry on from.
#pragma once

#include <cmath>
#include <vector>

#include "collision/collision_model.h"
#include "kinematics/straight_line.h"

namespace jist {

/// What follows a goal: the TCP moves on straight lines through `poses` (world frame), each
/// from the previous one, as kinematics/straight_line.h solves them. The lines to poses[k] for
/// k >= carry_from carry the ignored body (the target, grasped at poses[carry_from - 1]) with
/// the hand; -1 carries nothing. A last line with `last_at_least` >= 0 may end short of its
/// pose, at its last free waypoint, once the TCP has gone that far along it: a lift ends
/// lower where a bin's ceiling is near. A line may not drive a joint to within `hinge_margin`
/// or `slide_margin` of a limit: the executor, starting a little elsewhere, may not follow it.
struct FollowUp {
  std::vector<Transform> poses;
  int carry_from = -1;
  double last_at_least = -1;              ///< m; < 0: the last line goes all the way
  double hinge_margin = 3 * M_PI / 180;   ///< rad
  double slide_margin = 0.005;            ///< m
};

/// The check's straight lines: solved as the executor solves its own, waypoints 2 mm apart
/// (a line solved in longer steps takes other joint motions, and near a joint limit one may
/// pass where the other does not), and checked for collision 1 cm apart (a link moves about
/// as far as the TCP between checks).
inline constexpr StraightLineSettings kFollowUpLines{.step = 0.002};
inline constexpr double kFollowUpCheckSpacing = 0.01;  ///< m

/// True when the TCP can move from its pose at q (n planning joints) through follow_up.poses on
/// straight lines (StraightLinePath with `settings`), every waypoint within joint limits (no
/// joint driven toward one closer than the follow-up's margins) and touching nothing but
/// `ignore_body` (the target: the gripper reaches it at the grasp and carries it on the lift;
/// a place leaves the held object out; -1 ignores nothing). On the carried lines the body
/// moves rigidly with the TCP and must touch no static geom it did not already touch where the
/// scene holds it (its support, a neighbour it leans on: the lift slides off them): a tall
/// object lifted into the shelf board above fails, unless the last line may end short
/// (last_at_least) and the board is above that. An empty follow-up is free. `last_length`
/// (optional) receives how far the TCP goes along the last line when free. Leaves the
/// kinematics of the last configuration it checked in ws.kin.
bool FollowUpFree(const CollisionModel& model, CollisionWorkspace& ws, const VecX& q,
                  const FollowUp& follow_up, int ignore_body,
                  const StraightLineSettings& settings = kFollowUpLines,
                  double* last_length = nullptr);

}  // namespace jist
