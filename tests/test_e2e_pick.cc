// End to end: on the table every robot with every end effector, on the shelf the paper's
// combinations (iiwa14 + ReFlex, Baxter + parallel jaws, SDA10F + ReFlex, SDA10F + vacuum):
// scene, JIST plan, execution in MuJoCo physics, verdict. Written with the public testbed API (testbed/trial.h), the way a
// user writes their own end-to-end tests. Fixed seeds, iteration caps, small roadmaps.
#include <string>

#include <gtest/gtest.h>

#include "support/e2e_request.h"
#include "support/test_support.h"
#include "testbed/trajectory_file.h"
#include "testbed/trial.h"

namespace jist {
namespace {

struct Case {
  const char* scene;
  const char* robot;
  const char* gripper;
  uint64_t seed;
};

std::string Name(const ::testing::TestParamInfo<Case>& info) {
  return std::string(info.param.scene) + "_" + info.param.robot + "_" + info.param.gripper + "_seed" +
         std::to_string(info.param.seed);
}

class Pick : public testing::MujocoTest, public ::testing::WithParamInterface<Case> {};

TEST_P(Pick, PlansExecutesAndLiftsTheTarget) {
  const Case& c = GetParam();
  const TrialResult result = RunTrial(
      testing::EndToEndRequest(c.robot, c.gripper, c.scene, c.seed, Task::kPick, "e2e_pick"));

  ASSERT_NO_FATAL_FAILURE(testing::ExpectSucceeded(result));
  const ExecutionReport& e = result.execution;
  EXPECT_GE(e.lift, 0.08) << result.summary;
  EXPECT_TRUE(e.in_hand);
  EXPECT_LE(e.slip, 0.01);
  // The executor tracked the plan: the TCP stayed near the planned path, within the limits.
  EXPECT_LT(e.path_deviation, 0.01) << "TCP off the planned path";
  EXPECT_LT(e.tracking_error, 0.05);
  EXPECT_LE(e.peak_velocity_ratio, 1.0 + 1e-9);
  EXPECT_LE(e.peak_acceleration_ratio, 1.0 + 1e-9);
  EXPECT_GT(e.transit_duration, 0);
  // The exported trajectory is the transit the executor followed.
  const nlohmann::json trajectory = PlanTrajectoryJson(
      *result.problem.robot, result.plan.path, result.request.execution.transit, 50);
  EXPECT_DOUBLE_EQ(trajectory.at("duration").get<double>(), e.transit_duration);
  EXPECT_EQ(trajectory.at("joint_names"), result.problem.robot->joint_names());
  EXPECT_EQ(e.clutter.size(), result.problem.scene.objects.size() - 1);
  EXPECT_TRUE(e.warnings.empty());
  // Nothing was rendered: no video, no key frames.
  EXPECT_EQ(result.video_frames, 0);
  EXPECT_TRUE(result.key_frames.empty());
}

void PrintTo(const Case& c, std::ostream* os) {
  *os << c.robot << "+" << c.gripper << "@" << c.scene << "#" << c.seed;
}

INSTANTIATE_TEST_SUITE_P(
    EveryRobotAndGripperOnTheTable, Pick,
    ::testing::Values(Case{"table", "iiwa14", "reflex", 1}, Case{"table", "iiwa14", "parallel", 1},
                      Case{"table", "iiwa14", "vacuum", 1}, Case{"table", "baxter", "reflex", 1},
                      Case{"table", "baxter", "parallel", 1}, Case{"table", "baxter", "vacuum", 1},
                      Case{"table", "sda10f", "reflex", 1}, Case{"table", "sda10f", "parallel", 1},
                      Case{"table", "sda10f", "vacuum", 1}),
    Name);

INSTANTIATE_TEST_SUITE_P(
    PaperCombinationsOnTheShelf, Pick,
    ::testing::Values(Case{"shelf", "iiwa14", "reflex", 6}, Case{"shelf", "baxter", "parallel", 1},
                      Case{"shelf", "sda10f", "reflex", 2}, Case{"shelf", "sda10f", "vacuum", 2}),
    Name);

}  // namespace
}  // namespace jist
