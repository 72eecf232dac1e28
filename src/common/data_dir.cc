#include "common/data_dir.h"

#include <cstdlib>

#include "common/check.h"

namespace jist {
namespace {

bool HoldsModels(const std::filesystem::path& dir) {
  std::error_code ec;
  return std::filesystem::is_directory(dir / "models", ec);
}

}  // namespace

std::filesystem::path DataDir() {
  if (const char* env = std::getenv("JIST_DATA_DIR"); env != nullptr && *env != '\0') {
    if (!HoldsModels(env)) {
      throw InputError(StrCat("JIST_DATA_DIR='", env, "' has no models/ folder; point it at the ",
                              "directory that holds models/ and scenes/"));
    }
    return env;
  }
  for (const char* candidate : {JIST_SOURCE_DATA_DIR, JIST_INSTALL_DATA_DIR}) {
    if (HoldsModels(candidate)) return candidate;
  }
  throw InputError(StrCat("cannot find the jist data (models/, scenes/): looked in '",
                          JIST_SOURCE_DATA_DIR, "' and '", JIST_INSTALL_DATA_DIR,
                          "'; set JIST_DATA_DIR to the directory that holds them"));
}

std::filesystem::path CacheDir() {
  if (const char* env = std::getenv("JIST_CACHE_DIR"); env != nullptr && *env != '\0') return env;
  if (const char* xdg = std::getenv("XDG_CACHE_HOME"); xdg != nullptr && *xdg != '\0') {
    return std::filesystem::path(xdg) / "jist";
  }
  if (const char* home = std::getenv("HOME"); home != nullptr && *home != '\0') {
    return std::filesystem::path(home) / ".cache" / "jist";
  }
  return std::filesystem::temp_directory_path() / "jist-cache";
}

}  // namespace jist
