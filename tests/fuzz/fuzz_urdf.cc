// The URDF import (`jist urdf2mjcf`, UrdfToMjcf): any text gives MJCF or an InputError. The
// first byte picks the options: bit 0 sets default velocity and effort limits (so joints
// without <limit> go through), bit 1 sets a home pose of three values (too short or too long
// for most inputs, which the importer must refuse). The rest is the URDF.
#include <string>
#include <vector>

#include "common/check.h"
#include "fuzz_input.h"
#include "model/urdf_import.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size < 1) return 0;
  jist::UrdfImportOptions options;
  options.origin = "fuzz.urdf";
  options.base_dir = jist::fuzz::ScratchDir().string();
  if (data[0] & 1) {
    options.default_velocity = 1.0;
    options.default_effort = 10.0;
  }
  if (data[0] & 2) options.home = {0.1, -0.2, 0.3};
  const std::string text(reinterpret_cast<const char*>(data) + 1, size - 1);
  std::vector<std::string> notes;
  try {
    (void)jist::UrdfToMjcf(text, options, &notes);
  } catch (const jist::InputError&) {
  }
  return 0;
}
