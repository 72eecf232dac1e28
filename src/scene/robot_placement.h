// Where a robot stands in a scene whose file does not place it (no entry for its id and no
// "default" entry in "robots"), so that any robot a user brings starts in reach of the target.
//
// The rule (scenes/README.md): the arm's reach R is the largest distance from its first joint's
// axis point (the shoulder) to the tool centre point over 500 random configurations. The robot
// stands on a pedestal that puts the shoulder 0.25 R above the target's surface. Along the
// scene's `front` direction from the target, the shoulder starts 0.35 R away and moves out in
// 2 cm steps until the robot at its start pose and its pedestal keep 2 cm from every geom of
// the scene; this for the base turned so that the home pose's tool centre point points from
// the shoulder toward the target, and turned by a quarter, a half and three quarters more; the
// nearest stand wins (the first turn on a tie). The target's and the place region's centres
// (5 cm above their surfaces) must then lie within 0.85 R of the shoulder, or the scene is
// refused as out of reach.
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
/// of the scene, or when the target or the place region is out of reach from there.
RobotPlacement PlaceRobot(const SceneSpec& spec, const PlacementRequest& request,
                          std::vector<std::string>* notes);

}  // namespace jist
