// The robots and end effectors this project ships, by id, and resolution of user-given files.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace jist {

struct CatalogEntry {
  std::string id;                  ///< e.g. "iiwa14"
  std::filesystem::path mjcf;      ///< the model file
  std::string description;         ///< the model's one-line title
  /// The MJCF text the composer uses (set by ResolveRobot and ResolveGripper): the file's, or
  /// for a robot file written for plain MuJoCo, its import (model/robot_import.h).
  std::string xml;
  std::vector<std::string> notes;  ///< what the import assumed or changed
  /// The xml is an import or a URDF conversion, so its home pose was derived (model/home_pose.h)
  /// rather than designed with an end effector mounted.
  bool imported = false;
};

/// Robots in <data>/models/robots, sorted by id.
std::vector<CatalogEntry> RobotCatalog();
/// End effectors in <data>/models/grippers, sorted by id.
std::vector<CatalogEntry> GripperCatalog();

/// An id from the catalog, a path to a user's MJCF file (anything with a '/' or ending in
/// ".xml"), or a MuJoCo Menagerie name ("menagerie:FOLDER[/FILE.xml]", model/menagerie.h).
/// A robot file without the project's conventions (no "<arm>_flange" site) is imported
/// (model/robot_import.h); `flange` names its flange site or body (empty: found). Throws
/// InputError naming `field` and listing the valid ids for an unknown id.
CatalogEntry ResolveRobot(const std::string& id_or_path, const std::string& flange = "");
/// As ResolveRobot for end effectors: an end-effector file without the conventions (no site
/// "tcp" or no keyframes "open" and "closed") is imported (model/gripper_import.h).
CatalogEntry ResolveGripper(const std::string& id_or_path);

/// The id of a model file: its stem, or its folder's name for a file named only for what it
/// holds (`robot.xml`, `model.xml`, `gripper.xml`: robosuite's robots/kinova3/robot.xml is
/// "kinova3").
std::string FileId(const std::filesystem::path& path);

/// Reads a whole text file; throws InputError naming the file when it cannot be read.
std::string ReadTextFile(const std::filesystem::path& path);

}  // namespace jist
