// An end effector MJCF written for plain MuJoCo (a MuJoCo Menagerie gripper, a user's file)
// turned into one that follows the project's end-effector conventions (models/README.md), with
// MuJoCo's model editing API, so that the composer mounts it like the shipped ones:
//  - every name gets the prefix "<model name>/" (a Menagerie arm and gripper share names such
//    as "base"), and the root body the childclass of the file's defaults;
//  - the open and closed states: every actuator at one end of its control range, then at the
//    other, simulated without gravity until the fingers rest; the state with the wider gap
//    between the jaws is "open" (keyframes "open" and "closed");
//  - the jaws: the moving collision geoms, one on each side of the closing axis (the direction
//    the fingers move along as they close), farthest along the approach;
//  - the tool centre point "tcp": at the file's site "pinch", "tcp", "grip_site" or
//    "grasp_site" if it has one, else midway between the jaws; z along the root body's z (out
//    of the flange), y along the closing axis;
//  - hull sites "hull_0" .. "hull_7": the corners of the box that holds every geom when open;
//  - the grasp geometry (<custom><numeric name="jist_parallel_geometry">): the gap between the
//    jaws open and closed, the palm's distance behind the tcp and the jaws' half length.
// Only end effectors with two jaws are imported; a suction cup (an adhesion actuator) or a hand
// whose fingers do not close from two sides is refused with an error saying what was found.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace jist {

struct ImportedGripper {
  std::string xml;                 ///< MJCF following the end-effector conventions
  std::string model_name;
  std::vector<std::string> notes;  ///< what was derived, with the figures
};

/// True when the MJCF text already follows the end-effector conventions (a site "tcp" and
/// keyframes "open" and "closed").
bool FollowsGripperConventions(const std::string& xml);

/// Imports the end-effector file (kept per file for the life of the process). Throws
/// InputError naming the file and what is missing.
ImportedGripper ImportGripper(const std::filesystem::path& file);

}  // namespace jist
