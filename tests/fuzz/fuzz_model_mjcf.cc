// The robot and end-effector MJCF checks: a user's file given as --robot or --gripper
// (ResolveRobot / ResolveGripper: the conventions test, else the import with MuJoCo's model
// editing API), then the composer's checks of it with a shipped partner (Compose). Any bytes
// give a composed model or an InputError. The first byte picks the role: even, a robot
// (composed with the parallel jaws); odd, an end effector (on the iiwa 14). The rest is the
// file.
#include <string>

#include "common/check.h"
#include "fuzz_input.h"
#include "model/catalog.h"
#include "model/compose.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size < 1) return 0;
  const bool robot = (data[0] & 1) == 0;
  // The importers keep results per path, size and modification time; a path per role keeps
  // the two apart, and every write changes the time.
  const std::string path =
      jist::fuzz::WriteInput(robot ? "robot.xml" : "gripper.xml", data + 1, size - 1).string();
  try {
    jist::CompositionRequest request;
    request.exclude_always_touching = false;  // sampling self-contacts is slow and reads no input
    if (robot) {
      (void)jist::ResolveRobot(path);
      request.robot = path;
      request.gripper = "parallel";
    } else {
      (void)jist::ResolveGripper(path);
      request.robot = "iiwa14";
      request.gripper = path;
    }
    (void)jist::Compose(request);
  } catch (const jist::InputError&) {
  }
  return 0;
}
