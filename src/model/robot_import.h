// A robot MJCF written for plain MuJoCo (a MuJoCo Menagerie arm, a user's file) turned into
// one that follows the project's robot conventions (models/README.md), with MuJoCo's model
// editing API (mjSpec), so that the composer takes it like the shipped robots:
//  - the flange: a site "<arm>_flange" at Menagerie's "attachment_site" (one arm per site
//    named "attachment_site" or ending in it: "left/attachment_site" is the arm "left"), else
//    at the frame of the chain's last link (the body deepest in joints), or at the site or body
//    the options name;
//  - the planning joints: the hinge and slide joints from the world to the flange;
//  - joint limits from the file; a hinge without a range gets [-2 pi, 2 pi] (noted);
//  - velocity and acceleration limits from the joints' user data (user="vmax amax"), else the
//    defaults below (noted);
//  - the file's actuators, sensors, lights and keyframes are dropped; every planning joint gets
//    the executor's position servo "<joint>_pos" and velocity servo "<joint>_vel", with gains
//    from the joint's inertia at the start pose and the force limit of the file's actuator on
//    that joint (or the joint's actuatorfrcrange);
//  - the keyframe "home": the file's "home", else its first keyframe, else qpos0; when that
//    pose is in self-collision, the nearest collision-free pose found by a seeded search
//    (noted with its distance);
//  - asset files by absolute path, every angle in radians and every orientation a quaternion.
// A model with a free joint (a mobile base) is refused with an error saying so.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace jist {

/// Velocity and acceleration limits used when a robot file gives none.
inline constexpr double kDefaultHingeVelocity = 1.0;       ///< rad/s
inline constexpr double kDefaultHingeAcceleration = 4.0;   ///< rad/s^2
inline constexpr double kDefaultSlideVelocity = 0.25;      ///< m/s
inline constexpr double kDefaultSlideAcceleration = 1.0;   ///< m/s^2

struct RobotImportOptions {
  /// A site or body name for the flange (one arm, "arm"); empty: found as described above.
  std::string flange;
};

struct ImportedRobot {
  std::string xml;                 ///< MJCF following the robot conventions
  std::string model_name;          ///< the file's model name
  std::vector<std::string> notes;  ///< every default applied and pose changed
};

/// True when the MJCF text already follows the robot conventions (it has a site named
/// "<arm>_flange"): it is used as written.
bool FollowsRobotConventions(const std::string& xml);

/// Imports the robot file. Results are kept per file (path, size and modification time) and
/// options for the life of the process. Throws InputError naming the file and what is wrong.
ImportedRobot ImportRobot(const std::filesystem::path& file, const RobotImportOptions& options);

}  // namespace jist
