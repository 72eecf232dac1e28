// Small helpers around MuJoCo's model editing API (mjSpec) for the importers: parsing and
// compiling with the file named in errors, asset paths made absolute, MJCF text out, and the
// check that the text compiles to the model the spec did.
#pragma once

#include <filesystem>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <system_error>
#include <utility>
#include <vector>

#include <mujoco/mujoco.h>

#include "model/mujoco_load.h"

namespace jist {

struct SpecDeleter {
  void operator()(mjSpec* s) const { mj_deleteSpec(s); }
};
using SpecPtr = std::unique_ptr<mjSpec, SpecDeleter>;

/// The text of an mjString ("" for null).
std::string SpecString(const mjString* s);
/// An element's name.
std::string SpecName(mjsElement* e);
/// A compiled model's name of an object ("" when unnamed).
std::string ModelName(const mjModel* m, mjtObj type, int id);

/// A fresh spec in radians with autolimits, for a part to be attached into.
SpecPtr MakeRadianSpec(const std::string& model_name, int nuser_jnt);

/// Parses an MJCF file (includes resolved). Throws InputError naming `origin`.
SpecPtr ParseSpecFile(const std::filesystem::path& file, const std::string& origin);
/// Compiles; throws InputError with MuJoCo's message naming `origin`.
MjModelPtr CompileSpec(mjSpec* spec, const std::string& origin);

/// Mesh, height-field, skin and texture files by absolute path (resolved as MuJoCo resolves
/// them from `file`: meshdir, texturedir, strippath), and meshdir and texturedir cleared, so the
/// written model loads from anywhere.
void MakeAssetPathsAbsolute(mjSpec* spec, const std::filesystem::path& file);

/// Deletes every element of a type.
void DeleteAll(mjSpec* spec, mjtObj type);

/// The spec as MJCF text. Throws InputError naming `origin`.
std::string SpecToXml(const mjSpec* spec, const std::string& origin);

/// Throws InputError unless `xml` compiles to a model with the element counts of `compiled` and
/// its frames, sizes and masses to 1e-4 (MJCF text keeps 6 significant digits).
void CheckRoundTrip(const mjModel* compiled, const std::string& xml, const std::string& origin);

/// (tag, name) of every named element of an MJCF text, in no particular order; empty when the
/// text is not MJCF. For the quick convention checks made before a file is parsed by MuJoCo.
std::vector<std::pair<std::string, std::string>> NamedElements(const std::string& xml);

/// make(path) for a file, kept for the life of the process per absolute path, size,
/// modification time and `variant` (an edited file is imported again). Thread-safe.
template <typename T, typename Make>
T CachedPerFile(const std::filesystem::path& file, const std::string& variant, Make make) {
  std::error_code ec;
  const std::filesystem::path path = std::filesystem::absolute(file, ec).lexically_normal();
  const std::string key =
      path.string() + "|" + std::to_string(std::filesystem::file_size(path, ec)) + "|" +
      std::to_string(std::filesystem::last_write_time(path, ec).time_since_epoch().count()) +
      "|" + variant;
  static std::mutex mutex;
  static std::map<std::string, T> cache;
  {
    std::lock_guard<std::mutex> lock(mutex);
    if (auto it = cache.find(key); it != cache.end()) return it->second;
  }
  T made = make(path);
  std::lock_guard<std::mutex> lock(mutex);
  return cache.emplace(key, std::move(made)).first->second;
}

/// Collects MuJoCo's warnings while alive, leaving out the two that attaching a part into a
/// fresh model always raises (an empty prefix; option values that differ), which the round
/// trip check covers.
class ImportWarnings {
 public:
  std::vector<std::string> Relevant() const;

 private:
  MujocoWarningCapture capture_;
};

}  // namespace jist
