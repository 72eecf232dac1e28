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
};

/// Robots in <data>/models/robots, sorted by id.
std::vector<CatalogEntry> RobotCatalog();
/// End effectors in <data>/models/grippers, sorted by id.
std::vector<CatalogEntry> GripperCatalog();

/// An id from the catalog, or a path to a user's MJCF file (anything with a '/' or ending in
/// ".xml"). Throws InputError naming `field` and listing the valid ids for an unknown id.
CatalogEntry ResolveRobot(const std::string& id_or_path);
CatalogEntry ResolveGripper(const std::string& id_or_path);

/// Reads a whole text file; throws InputError naming the file when it cannot be read.
std::string ReadTextFile(const std::filesystem::path& path);

}  // namespace jist
