// Shared helpers for the test programs.
#pragma once

#include <functional>
#include <string>

#include <gtest/gtest.h>

#include "model/mujoco_load.h"
#include "model/robot_model.h"

namespace jist::testing {

/// A fixture that fails the test when MuJoCo warns on this thread during it.
class MujocoTest : public ::testing::Test {
 protected:
  void TearDown() override {
    EXPECT_TRUE(capture_.warnings().empty())
        << "MuJoCo warned: " << (capture_.warnings().empty() ? "" : capture_.warnings().front());
  }
  MujocoWarningCapture capture_;
};

/// Composes robot + gripper (on `arm`, default arm when empty) and builds the RobotModel.
RobotModelPtr ComposeRobot(const std::string& robot, const std::string& gripper,
                           const std::string& arm = "");

/// The message of the InputError `f` throws; a test failure and "" when it throws none.
std::string InputErrorMessage(const std::function<void()>& f);

/// A fresh temporary directory for the running test, removed at exit.
std::string TempDir();

/// Commands the gripper open (suction off), its preshape left as it is: a fault an observer
/// injects mid-run.
void OpenGripper(const RobotModel& robot, mjData* d);

}  // namespace jist::testing
