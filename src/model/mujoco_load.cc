#include "model/mujoco_load.h"

#include <cstdio>
#include <cstring>
#include <fstream>
#include <mutex>
#include <sstream>

#include "common/check.h"

namespace jist {
namespace {

thread_local MujocoWarningCapture* active_capture = nullptr;

// Warnings that leave the model as the file means it: an OBJ mesh whose faces name texture
// coordinates it lacks (robot descriptions exported for other simulators) is read without them,
// which only a textured material would show.
bool Benign(const char* message) {
  return std::strstr(message, "discarding texture coordinates") != nullptr;
}

void WarningHandler(const char* message) {
  if (Benign(message)) return;
  if (active_capture != nullptr) {
    active_capture->Record(message);
  } else {
    std::fprintf(stderr, "MuJoCo warning: %s\n", message);
  }
}

// MuJoCo's handler is a process-wide function pointer; install ours once. Messages raised on a
// thread without a capture are printed, as MuJoCo would.
void InstallHandlerOnce() {
  static std::once_flag once;
  std::call_once(once, [] { mju_user_warning = WarningHandler; });
}


}  // namespace

MujocoWarningCapture::MujocoWarningCapture() : previous_(active_capture) {
  InstallHandlerOnce();
  active_capture = this;
}

MujocoWarningCapture::~MujocoWarningCapture() { active_capture = previous_; }

MjModelPtr LoadModelFromXml(const std::string& xml, const std::string& origin) {
  // MuJoCo loads from memory through a virtual file system.
  auto vfs = std::make_unique<mjVFS>();
  mj_defaultVFS(vfs.get());
  const char* kName = "composed.xml";
  JIST_DEMAND(mj_addBufferVFS(vfs.get(), kName, xml.data(), static_cast<int>(xml.size())) == 0,
              "cannot add the composed model to MuJoCo's VFS");

  MujocoWarningCapture capture;
  char error[2048] = "";
  mjModel* raw = mj_loadXML(kName, vfs.get(), error, sizeof(error));
  mj_deleteVFS(vfs.get());
  MjModelPtr model(raw);
  if (!model) {
    throw InputError(StrCat("MuJoCo cannot compile ", origin, ": ", error));
  }
  if (Benign(error)) error[0] = '\0';  // mj_loadXML reports a warning there too
  if (error[0] != '\0' || !capture.warnings().empty()) {
    std::string text = error;
    for (const std::string& w : capture.warnings()) text += (text.empty() ? "" : "; ") + w;
    throw InputError(StrCat("MuJoCo warned while compiling ", origin, ": ", text));
  }
  return model;
}

MjModelPtr LoadModelFromFile(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InputError(StrCat("cannot open MJCF file '", path, "'"));
  MujocoWarningCapture capture;
  char error[2048] = "";
  MjModelPtr model(mj_loadXML(path.c_str(), nullptr, error, sizeof(error)));
  if (!model) throw InputError(StrCat("MuJoCo cannot load '", path, "': ", error));
  if (!capture.warnings().empty()) {
    throw InputError(StrCat("MuJoCo warned while loading '", path, "': ",
                            JoinNames(capture.warnings(), "; ")));
  }
  return model;
}

std::vector<std::string> DataWarnings(const mjData* d) {
  static const char* kNames[mjNWARNING] = {
      "mjWARN_INERTIA", "mjWARN_CONTACTFULL", "mjWARN_CNSTRFULL", "mjWARN_BADQPOS",
      "mjWARN_BADQVEL", "mjWARN_BADQACC",     "mjWARN_BADCTRL"};
  std::vector<std::string> out;
  for (int i = 0; i < mjNWARNING; ++i) {
    if (d->warning[i].number > 0) out.push_back(kNames[i]);
  }
  return out;
}

}  // namespace jist
