// Composition of one standalone MJCF model from a robot, an end effector and optional world
// parts, working on the MJCF text of each (the result is one standalone file).
//
// File conventions the composer relies on (see models/README.md):
//  - every part: <compiler angle="radian" eulerseq="XYZ" autolimits="true"/> (or none),
//    defaults only inside named classes, element names unique across parts;
//  - a robot: one site "<arm>_flange" per arm (z out of the flange), a keyframe "home";
//  - an end effector: exactly one root body in <worldbody> with a childclass, its frame the
//    mounting frame; a site "tcp" (z = approach direction); sites "hull_<i>" spanning its
//    convex hull; keyframes "open" and "closed".
// The composed model names the planning arm's flange site "flange", carries the self-collision
// exclusions found by sampling, metadata in <custom> (robot, gripper, arm, gripper commands) and
// the keyframes requested (always "home"). An end effector with a suction cup (an adhesion
// actuator on a body) gets one inactive weld per free body of the parts, named
// "seal_<cup body>_<free body>": the executor's suction seal turns one on while the cup holds
// that body (sim/suction_seal.h).
#pragma once

#include <map>
#include <string>
#include <vector>

#include "common/pose.h"

namespace jist {

/// An extra MJCF document merged into the composition (an environment, objects).
struct MjcfPart {
  std::string origin;  ///< file path or description, for error messages
  std::string xml;     ///< a whole <mujoco> document
};

/// A keyframe to write into the composed model. Joints not named keep the home value (robot),
/// the "open" value (gripper) or their qpos0 (free bodies: their initial pose in the XML).
struct KeyframeSpec {
  std::string name;
  /// Where the values come from, for messages (e.g. "scene 'a.json': robots.iiwa14.start");
  /// empty: "keyframe '<name>'".
  std::string origin;
  std::map<std::string, std::vector<double>> joint_qpos;  ///< joint name -> qpos entries
  /// Actuator name -> ctrl, overriding the hold-position ctrl computed from qpos.
  std::map<std::string, double> actuator_ctrl;
};

struct CompositionRequest {
  std::string robot = "iiwa14";  ///< catalog id, MJCF path or "menagerie:FOLDER[/FILE.xml]"
  std::string flange;            ///< an imported robot's flange site or body (empty: found)
  std::string gripper = "reflex";
  std::string arm;                 ///< empty: the robot's default arm ("right" if it has one)
  Transform X_WB = Transform::Identity();  ///< robot base in the world
  std::vector<MjcfPart> parts;     ///< environment and objects
  std::vector<KeyframeSpec> keyframes;  ///< besides "home"
  bool add_floor = true;           ///< a floor plane at the robot's floor height
  /// Sample random configurations and exclude body pairs in contact in (nearly) all of them.
  bool exclude_always_touching = true;
  std::string model_name;          ///< default "<robot>_<gripper>"
};

struct ComposedModel {
  std::string xml;        ///< standalone MJCF text
  std::string robot_id;
  std::string gripper_id;
  std::string arm;
  std::vector<std::string> arms;  ///< every arm of the robot
  /// What importing the robot or the end effector assumed or changed (empty for files that
  /// follow the conventions).
  std::vector<std::string> notes;
  /// Body pairs excluded because they touch in nearly every sampled configuration.
  std::vector<std::pair<std::string, std::string>> always_touching;
};

/// Composes the model. Throws InputError for unknown ids, files breaking the conventions
/// above (naming the file and the element), or a model MuJoCo refuses.
ComposedModel Compose(const CompositionRequest& request);

/// The arms of a robot (from its "<arm>_flange" sites), without composing.
std::vector<std::string> RobotArms(const std::string& robot_id_or_path);

}  // namespace jist
