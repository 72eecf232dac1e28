#include "model/menagerie.h"

#include <algorithm>
#include <cstdlib>

#include "common/check.h"

namespace jist {
namespace {

namespace fs = std::filesystem;

std::string WithoutUnderscores(std::string s) {
  s.erase(std::remove(s.begin(), s.end(), '_'), s.end());
  return s;
}

bool StartsWith(const std::string& s, const char* prefix) { return s.rfind(prefix, 0) == 0; }

// The folder NAME: directly under a Menagerie root, or as the cache publishes it
// (models/NAME-<oid> with a ".complete" marker).
fs::path FindFolder(const fs::path& dir, const std::string& folder, bool cache_layout) {
  std::error_code ec;
  if (!cache_layout) {
    const fs::path p = dir / folder;
    return fs::is_directory(p, ec) ? p : fs::path();
  }
  std::vector<fs::path> found;
  for (const auto& item : fs::directory_iterator(dir / "models", ec)) {
    const std::string n = item.path().filename().string();
    if (n.size() > folder.size() + 1 && StartsWith(n, (folder + "-").c_str()) &&
        fs::is_regular_file(item.path() / ".complete", ec)) {
      found.push_back(item.path());
    }
  }
  std::sort(found.begin(), found.end());
  return found.empty() ? fs::path() : found.back();
}

std::vector<std::string> ModelFiles(const fs::path& folder) {
  std::vector<std::string> files;
  std::error_code ec;
  for (const auto& item : fs::directory_iterator(folder, ec)) {
    const std::string n = item.path().filename().string();
    if (item.path().extension() != ".xml" || StartsWith(n, "scene") || StartsWith(n, "mjx_")) {
      continue;
    }
    files.push_back(n);
  }
  std::sort(files.begin(), files.end());
  return files;
}

}  // namespace

bool IsMenagerieName(const std::string& name) { return StartsWith(name, kMenageriePrefix); }

std::vector<fs::path> MenagerieSearchPath() {
  std::vector<fs::path> dirs;
  if (const char* root = std::getenv("MENAGERIE_ROOT"); root != nullptr && *root != '\0') {
    dirs.emplace_back(root);
  }
  if (const char* cache = std::getenv("MENAGERIE_CACHE_DIR"); cache != nullptr && *cache != '\0') {
    dirs.emplace_back(cache);
  } else if (const char* xdg = std::getenv("XDG_CACHE_HOME"); xdg != nullptr && *xdg != '\0') {
    dirs.push_back(fs::path(xdg) / "mujoco_menagerie");
  } else if (const char* home = std::getenv("HOME"); home != nullptr && *home != '\0') {
    dirs.push_back(fs::path(home) / ".cache" / "mujoco_menagerie");
  }
  return dirs;
}

std::vector<std::string> MenagerieFolders() {
  const bool from_root = std::getenv("MENAGERIE_ROOT") != nullptr &&
                         *std::getenv("MENAGERIE_ROOT") != '\0';
  const std::vector<fs::path> dirs = MenagerieSearchPath();
  std::vector<std::string> folders;
  std::error_code ec;
  for (size_t i = 0; i < dirs.size(); ++i) {
    const bool cache_layout = !(from_root && i == 0);
    for (const auto& item : fs::directory_iterator(cache_layout ? dirs[i] / "models" : dirs[i], ec)) {
      if (!item.is_directory(ec) || ModelFiles(item.path()).empty()) continue;
      std::string name = item.path().filename().string();
      if (cache_layout) {
        if (!fs::is_regular_file(item.path() / ".complete", ec)) continue;
        name = name.substr(0, name.rfind('-'));  // NAME-<oid>
      }
      folders.push_back(name);
    }
  }
  std::sort(folders.begin(), folders.end());
  folders.erase(std::unique(folders.begin(), folders.end()), folders.end());
  return folders;
}

fs::path ResolveMenagerieFile(const std::string& name, const char* field) {
  const std::string rest = name.substr(std::string(kMenageriePrefix).size());
  const size_t slash = rest.find('/');
  const std::string folder = rest.substr(0, slash);
  const std::string file = slash == std::string::npos ? "" : rest.substr(slash + 1);
  if (folder.empty() || folder == "." || folder == ".." ||
      file.find("..") != std::string::npos) {
    throw InputError(StrCat(field, " '", name, "' is not a Menagerie name; write menagerie:FOLDER "
                            "or menagerie:FOLDER/FILE.xml, e.g. menagerie:universal_robots_ur5e"));
  }
  const bool from_root = std::getenv("MENAGERIE_ROOT") != nullptr &&
                         *std::getenv("MENAGERIE_ROOT") != '\0';
  const std::vector<fs::path> dirs = MenagerieSearchPath();
  fs::path dir;
  for (size_t i = 0; i < dirs.size() && dir.empty(); ++i) {
    dir = FindFolder(dirs[i], folder, !(from_root && i == 0));
  }
  if (dir.empty()) {
    std::vector<std::string> searched;
    for (size_t i = 0; i < dirs.size(); ++i) {
      searched.push_back(from_root && i == 0 ? StrCat("MENAGERIE_ROOT=", dirs[i].string())
                                             : StrCat(dirs[i].string(), " (the mujoco-menagerie cache)"));
    }
    throw InputError(StrCat(field, " '", name, "': no Menagerie folder '", folder,
                            "' on this machine (searched ", JoinNames(searched),
                            "); set MENAGERIE_ROOT to a MuJoCo Menagerie checkout, or run "
                            "`python -m mujoco_menagerie prefetch ", folder,
                            "` where the network allows"));
  }
  std::error_code ec;
  if (!file.empty()) {
    const fs::path p = dir / file;
    if (!fs::is_regular_file(p, ec)) {
      throw InputError(StrCat(field, " '", name, "': ", dir.string(), " has no file '", file,
                              "'; its models: ", JoinNames(ModelFiles(dir))));
    }
    return p;
  }
  const std::vector<std::string> files = ModelFiles(dir);
  std::vector<std::string> named;
  for (const std::string& f : files) {
    const std::string stem = WithoutUnderscores(fs::path(f).stem().string());
    if (WithoutUnderscores(folder).find(stem) != std::string::npos) named.push_back(f);
  }
  if (named.size() == 1) return dir / named.front();
  if (files.size() == 1) return dir / files.front();
  throw InputError(StrCat(field, " '", name, "': ", dir.string(),
                          files.empty() ? " holds no model file"
                                        : StrCat(" holds several models (", JoinNames(files),
                                                 "); name one, e.g. menagerie:", folder, "/",
                                                 files.front())));
}

}  // namespace jist
