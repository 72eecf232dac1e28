// End to end with robot files written for other tools, unmodified: robosuite's robot.xml files
// (no keyframe, no velocity limits, a jointless `right_hand` body as the mounting frame, links
// resting flat on their pedestals) and PyBullet's URDF description of the Panda (OBJ meshes,
// materials defined in the links that first use them), with the project's parallel jaws on the
// table: import, placement by the rule, JIST plan, execution in MuJoCo physics, verdict. The
// files come from pinned wheels (tools/install-test-models.py).
#include <string>
#include <utility>

#include <gtest/gtest.h>

#include "support/e2e_request.h"
#include "support/test_support.h"
#include "testbed/trial.h"

namespace jist {
namespace {

class RobosuitePick : public testing::MujocoTest,
                      public ::testing::WithParamInterface<const char*> {};

// kinova3 and ur5e mount at right_hand, whose frame is turned away from the last link's;
// panda's qpos0 folds the jaws into link 5; sawyer's first link rests flat on its pedestal.
TEST_P(RobosuitePick, TheArmPlansExecutesAndLiftsTheTarget) {
  const std::string robot =
      std::string(JIST_TEST_ROBOSUITE_ROOT) + "/robots/" + GetParam() + "/robot.xml";
  const TrialResult result = RunTrial(
      testing::EndToEndRequest(robot, "parallel", "table", 1, Task::kPick, "e2e_third_party"));
  ASSERT_NO_FATAL_FAILURE(testing::ExpectSucceeded(result));
  const ExecutionReport& e = result.execution;
  EXPECT_GE(e.lift, 0.8 * e.lift_height) << result.summary;
  EXPECT_TRUE(e.in_hand);
  EXPECT_LT(e.path_deviation, 0.01) << "TCP off the planned path";
  EXPECT_TRUE(e.warnings.empty());
}

// Dual-arm robots: an arm per chain, told apart by the names left and right.
TEST_F(RobosuitePick, BaxtersLeftArmAndTiagosRightArmPick) {
  for (const auto& [robot, arm] : {std::pair{"baxter", "left"}, std::pair{"tiago", "right"}}) {
    TrialRequest request = testing::EndToEndRequest(
        std::string(JIST_TEST_ROBOSUITE_ROOT) + "/robots/" + robot + "/robot.xml", "parallel",
        "table", 1, Task::kPick, "e2e_third_party");
    request.arm = arm;
    const TrialResult result = RunTrial(request);
    ASSERT_NO_FATAL_FAILURE(testing::ExpectSucceeded(result)) << robot;
    EXPECT_TRUE(result.execution.in_hand) << robot;
  }
}

TEST(UrdfDescriptionPick, PybulletsPandaPlansExecutesAndLiftsTheTarget) {
  const std::string urdf = std::string(JIST_TEST_MODELS_ROOT) + "/urdf/panda_bullet/panda_nohand.urdf";
  const TrialResult result = RunTrial(
      testing::EndToEndRequest(urdf, "parallel", "table", 1, Task::kPick, "e2e_third_party"));
  ASSERT_NO_FATAL_FAILURE(testing::ExpectSucceeded(result));
  EXPECT_TRUE(result.execution.in_hand);
}

INSTANTIATE_TEST_SUITE_P(Arms, RobosuitePick,
                         ::testing::Values("kinova3", "ur5e", "panda", "sawyer"),
                         [](const ::testing::TestParamInfo<const char*>& info) {
                           return std::string(info.param);
                         });

}  // namespace
}  // namespace jist
