#include "support/test_support.h"

#include <cstdlib>
#include <filesystem>
#include <map>
#include <mutex>

#include <unistd.h>

#include "common/check.h"
#include "model/compose.h"

namespace jist::testing {

std::string InputErrorMessage(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  ADD_FAILURE() << "expected an InputError";
  return "";
}

RobotModelPtr ComposeRobot(const std::string& robot, const std::string& gripper,
                           const std::string& arm) {
  // Composition samples self-collisions, so cache per process.
  static std::mutex mutex;
  static std::map<std::string, RobotModelPtr> cache;
  const std::string key = robot + "/" + gripper + "/" + arm;
  std::lock_guard<std::mutex> lock(mutex);
  auto it = cache.find(key);
  if (it != cache.end()) return it->second;
  CompositionRequest request;
  request.robot = robot;
  request.gripper = gripper;
  request.arm = arm;
  RobotModelPtr model = RobotModel::FromComposition(Compose(request));
  cache[key] = model;
  return model;
}

void OpenGripper(const RobotModel& robot, mjData* d) {
  const GripperCommands& g = robot.gripper();
  for (size_t i = 0; i < g.actuators.size(); ++i) {
    if (g.actuators[i] != g.preshape_actuator) d->ctrl[g.actuators[i]] = g.open_ctrl[i];
  }
}

std::string TempDir() {
  const ::testing::TestInfo* info = ::testing::UnitTest::GetInstance()->current_test_info();
  std::filesystem::path dir = std::filesystem::temp_directory_path() /
                              ("jist_test_" + std::to_string(::getpid()) + "_" +
                               (info ? std::string(info->test_suite_name()) + "_" + info->name()
                                     : std::string("global")));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir.string();
}

}  // namespace jist::testing
