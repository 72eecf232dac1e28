// Where a robot stands in a scene whose file does not place it (no entry for its id and no
// "default" entry in "robots"), so that any robot a user brings starts in reach of the target.
//
// The rule (scenes/README.md): the arm's reach R is the largest distance from its first joint's
// axis point (the shoulder) to the tool centre point over 500 random configurations. The robot
// stands on a pedestal that puts the shoulder 0.25 R above the target's surface; when that
// surface is a bin (its max_height below R / 2), level with a point 8 cm above it first. Along
// the scene's `front` direction from the target, the shoulder starts 0.55 R away and moves
// out in 2 cm steps, up to 0.95 R, until the robot at its start pose and its pedestal keep
// 2 cm from every geom of the scene and the arm reaches the target's and the place region's
// centres: a collision-free IK solution (32 starts, the home pose first) for a grasp 8 cm
// above the surface coming level along -front or from the shoulder, or 15 cm above it from
// above, the hand first 12 cm back along the approach, then at the grasp, then lifted 10 cm
// (5 cm when no probe has that). This for the base turned so that the home pose's tool centre
// point points from the shoulder toward the target, and turned by a quarter, a half and three
// quarters more; the nearest stand wins (the first turn on a tie); when none on the line along
// front passes, those 6, 12 and 18 cm beside it; when none of those passes either, all of it
// again with one more probe, the hand coming along -front pitched 20 degrees down. The answer
// is kept per scene file, robot, end effector, arm and flange for the life of the process.
#pragma once

#include <string>
#include <vector>

#include "scene/scene_spec.h"

namespace jist {

struct PlacementRequest {
  std::string robot;    ///< as SceneRequest::robot
  std::string gripper;
  std::string arm;
  std::string flange;
};

/// Places the robot in the scene by the rule above. `notes` receives one line saying where it
/// stands and why. Throws InputError when no base position along `front` leaves the robot clear
/// of the scene with the target and the place region in reach.
RobotPlacement PlaceRobot(const SceneSpec& spec, const PlacementRequest& request,
                          std::vector<std::string>* notes);

}  // namespace jist
