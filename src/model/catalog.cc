#include "model/catalog.h"

#include <algorithm>
#include <fstream>
#include <sstream>

#include "common/check.h"
#include "common/data_dir.h"
#include "model/menagerie.h"
#include "model/gripper_import.h"
#include "model/robot_import.h"
#include "model/spec_tools.h"
#include "model/urdf_import.h"

namespace jist {
namespace {

// The first non-empty line of the file's leading comment, as the entry's description.
std::string DescriptionOf(const std::filesystem::path& file) {
  const std::string text = ReadTextFile(file);
  const size_t open = text.find("<!--");
  if (open == std::string::npos) return "";
  const size_t close = text.find("-->", open);
  std::istringstream comment(text.substr(open + 4, close - open - 4));
  std::string line;
  while (std::getline(comment, line)) {
    const size_t first = line.find_first_not_of(" \t");
    if (first != std::string::npos) return line.substr(first);
  }
  return "";
}

std::vector<CatalogEntry> ScanFolder(const std::filesystem::path& folder) {
  std::vector<CatalogEntry> entries;
  std::error_code ec;
  for (const auto& item : std::filesystem::directory_iterator(folder, ec)) {
    if (item.path().extension() != ".xml") continue;
    entries.push_back({item.path().stem().string(), item.path(), DescriptionOf(item.path())});
  }
  std::sort(entries.begin(), entries.end(),
            [](const CatalogEntry& a, const CatalogEntry& b) { return a.id < b.id; });
  return entries;
}

bool EndsWith(const std::string& s, const std::string& tail) {
  return s.size() > tail.size() && s.compare(s.size() - tail.size(), tail.size(), tail) == 0;
}

const char* FileKinds(const char* field) {
  return std::string(field) == "robot" ? "an MJCF or URDF file" : "an MJCF file";
}

bool LooksLikePath(const std::string& s) {
  return s.find('/') != std::string::npos || EndsWith(s, ".xml") || EndsWith(s, ".urdf");
}

CatalogEntry Resolve(const std::string& id_or_path, const std::vector<CatalogEntry>& catalog,
                     const char* field) {
  if (id_or_path.empty()) {
    std::vector<std::string> ids;
    for (const auto& e : catalog) ids.push_back(e.id);
    throw InputError(StrCat(field, " is empty; valid ids: ", JoinNames(ids),
                            " (or a path to ", FileKinds(field), ")"));
  }
  if (LooksLikePath(id_or_path)) {
    const std::filesystem::path path(id_or_path);
    std::error_code ec;
    if (!std::filesystem::is_regular_file(path, ec)) {
      throw InputError(StrCat(field, " '", id_or_path, "' is not a readable file"));
    }
    return {FileId(path), path, DescriptionOf(path)};
  }
  for (const auto& e : catalog) {
    if (e.id == id_or_path) return e;
  }
  std::vector<std::string> ids;
  for (const auto& e : catalog) ids.push_back(e.id);
  throw InputError(StrCat("unknown ", field, " '", id_or_path, "'; valid ids: ", JoinNames(ids),
                          " (or a path to ", FileKinds(field), ")"));
}

CatalogEntry MenagerieEntry(const std::string& name, const char* field) {
  CatalogEntry entry;
  entry.mjcf = ResolveMenagerieFile(name, field);
  entry.id = entry.mjcf.stem().string();
  entry.description = StrCat("MuJoCo Menagerie ", name.substr(std::string(kMenageriePrefix).size()),
                             " (imported)");
  return entry;
}

}  // namespace

std::string FileId(const std::filesystem::path& path) {
  const std::string stem = path.stem().string();
  if (stem != "robot" && stem != "model" && stem != "gripper") return stem;
  const std::filesystem::path folder = path.has_parent_path()
                                           ? path.parent_path().filename()
                                           : std::filesystem::absolute(path).parent_path().filename();
  return folder.empty() ? stem : folder.string();
}

std::string ReadTextFile(const std::filesystem::path& path) {
  // Model files are kilobytes to a few megabytes; a huge one is a wrong path or a hostile one,
  // refused before it fills the memory.
  constexpr std::uintmax_t kMaxBytes = std::uintmax_t{1} << 30;
  std::error_code ec;
  const std::uintmax_t size = std::filesystem::file_size(path, ec);
  if (!ec && size > kMaxBytes) {
    throw InputError(StrCat("file '", path.string(), "' is ", size, " bytes; text inputs are at "
                            "most ", kMaxBytes, " bytes"));
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(StrCat("cannot read file '", path.string(), "'"));
  std::ostringstream buffer;
  buffer << in.rdbuf();
  return buffer.str();
}

std::vector<CatalogEntry> RobotCatalog() { return ScanFolder(DataDir() / "models" / "robots"); }
std::vector<CatalogEntry> GripperCatalog() {
  return ScanFolder(DataDir() / "models" / "grippers");
}

CatalogEntry ResolveRobot(const std::string& id_or_path, const std::string& flange) {
  CatalogEntry entry = IsMenagerieName(id_or_path) ? MenagerieEntry(id_or_path, "robot")
                                                   : Resolve(id_or_path, RobotCatalog(), "robot");
  if (entry.mjcf.extension() == ".urdf") {
    // A robot description (a ROS package's URDF): converted as `jist urdf2mjcf` does, with
    // the flange named, else the tree's single leaf link.
    // Kept per file for the process, as imports are: a benchmark composes it for every trial.
    struct Converted {
      std::string xml;
      std::vector<std::string> notes;
    };
    const Converted converted =
        CachedPerFile<Converted>(entry.mjcf, flange, [&](const std::filesystem::path& path) {
          UrdfImportOptions options;
          if (!flange.empty()) options.flanges = {flange};
          Converted c;
          c.xml = UrdfFileToMjcf(path.string(), options, &c.notes);
          return c;
        });
    entry.xml = converted.xml;
    entry.notes = converted.notes;
    entry.imported = true;
    entry.description = StrCat("URDF ", entry.mjcf.string(), " (converted)");
    return entry;
  }
  entry.xml = ReadTextFile(entry.mjcf);
  const bool conventions = FollowsRobotConventions(entry.xml);
  if (conventions && !flange.empty()) {
    throw InputError(StrCat("flange '", flange, "': robot '", id_or_path, "' has sites "
                            "<arm>_flange of its own (the project's conventions); a flange is "
                            "chosen for robot files written for plain MuJoCo, and --arm picks "
                            "among the arms of this one"));
  }
  if (!conventions) {
    ImportedRobot imported = ImportRobot(entry.mjcf, RobotImportOptions{flange});
    entry.xml = std::move(imported.xml);
    entry.notes = std::move(imported.notes);
    entry.imported = true;
  }
  return entry;
}
CatalogEntry ResolveGripper(const std::string& id_or_path) {
  CatalogEntry entry = IsMenagerieName(id_or_path)
                           ? MenagerieEntry(id_or_path, "gripper")
                           : Resolve(id_or_path, GripperCatalog(), "gripper");
  entry.xml = ReadTextFile(entry.mjcf);
  if (!FollowsGripperConventions(entry.xml)) {
    ImportedGripper imported = ImportGripper(entry.mjcf);
    entry.xml = std::move(imported.xml);
    entry.notes = std::move(imported.notes);
  }
  return entry;
}

}  // namespace jist
