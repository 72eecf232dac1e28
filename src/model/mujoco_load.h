// Loading MJCF text into MuJoCo, with ownership and warning capture.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include <mujoco/mujoco.h>

namespace jist {

struct MjModelDeleter {
  void operator()(mjModel* m) const { mj_deleteModel(m); }
};
struct MjDataDeleter {
  void operator()(mjData* d) const { mj_deleteData(d); }
};
using MjModelPtr = std::unique_ptr<mjModel, MjModelDeleter>;
using MjDataPtr = std::unique_ptr<mjData, MjDataDeleter>;

/// Compiles MJCF text (all includes resolved, no mesh files) into a model. `origin` names the
/// text in error messages (a file path or a description). Throws InputError with MuJoCo's
/// message when the text does not compile, and when MuJoCo warned while compiling.
MjModelPtr LoadModelFromXml(const std::string& xml, const std::string& origin);

/// Loads an MJCF file from disk (meshes and includes relative to it). Throws InputError.
MjModelPtr LoadModelFromFile(const std::string& path);

/// While alive, collects MuJoCo warnings raised on this thread instead of printing them.
/// Nested captures are allowed; the innermost receives the messages.
class MujocoWarningCapture {
 public:
  MujocoWarningCapture();
  ~MujocoWarningCapture();
  MujocoWarningCapture(const MujocoWarningCapture&) = delete;
  MujocoWarningCapture& operator=(const MujocoWarningCapture&) = delete;

  const std::vector<std::string>& warnings() const { return warnings_; }
  /// Called by the process-wide MuJoCo warning handler.
  void Record(const char* message) { warnings_.emplace_back(message); }

 private:
  std::vector<std::string> warnings_;
  MujocoWarningCapture* previous_;
};

/// Names of mjData warnings raised since the data was reset (e.g. "mjWARN_BADQACC").
std::vector<std::string> DataWarnings(const mjData* d);

}  // namespace jist
