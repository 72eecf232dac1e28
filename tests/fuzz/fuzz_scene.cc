// The scene file reader (jist-scene/1): any bytes give a SceneSpec or an InputError. The input
// is written beside links to the shipped scenes' files, so that the relative "mjcf" and mesh
// paths of the seeds (scenes/*.json) resolve and the reader goes past them.
#include <filesystem>

#include "common/check.h"
#include "common/data_dir.h"
#include "fuzz_input.h"
#include "scene/scene_spec.h"

namespace fs = std::filesystem;

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  const fs::path dir = jist::fuzz::ScratchDir() / "scenes";
  fs::create_directories(dir);
  for (const fs::directory_entry& e : fs::directory_iterator(jist::DataDir() / "scenes")) {
    if (e.path().extension() != ".json") fs::create_symlink(e.path(), dir / e.path().filename());
  }
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string path = jist::fuzz::WriteInput("scenes/fuzz.json", data, size).string();
  try {
    const jist::SceneSpec spec = jist::LoadSceneSpec(path);
    (void)jist::SceneViews(spec);
  } catch (const jist::InputError&) {
  }
  return 0;
}
