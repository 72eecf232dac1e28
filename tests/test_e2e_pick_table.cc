// End to end on the table, every robot with every end effector: scene, JIST plan, execution in
// MuJoCo physics, verdict. Written with the public testbed API (testbed/trial.h), the way a
// user writes their own end-to-end tests. Fixed seeds, iteration caps, small roadmaps.
#include <filesystem>
#include <string>

#include <gtest/gtest.h>

#include "support/test_support.h"
#include "testbed/trial.h"

namespace jist {
namespace {

struct Case {
  const char* robot;
  const char* gripper;
  uint64_t seed;
};

std::string Name(const ::testing::TestParamInfo<Case>& info) {
  return std::string(info.param.robot) + "_" + info.param.gripper + "_seed" +
         std::to_string(info.param.seed);
}

class PickOnTheTable : public testing::MujocoTest, public ::testing::WithParamInterface<Case> {};

TEST_P(PickOnTheTable, PlansExecutesAndLiftsTheTarget) {
  const Case& c = GetParam();
  TrialRequest request;
  request.robot = c.robot;
  request.gripper = c.gripper;
  request.scene = "table";
  request.seed = c.seed;
  request.task = Task::kPick;
  request.iterations = 3000;
  request.roadmap_vertices = 4000;
  request.cache_dir = std::filesystem::path(JIST_BINARY_DIR) / "test_cache" / "e2e_pick_table";
  const TrialResult result = RunTrial(request);

  ASSERT_TRUE(result.plan.solved()) << result.summary;
  EXPECT_TRUE(result.validation.valid) << result.validation.reason;
  ASSERT_TRUE(result.executed);
  EXPECT_TRUE(result.success) << result.summary;
  const ExecutionReport& e = result.execution;
  EXPECT_EQ(e.failure, Failure::kNone) << e.reason;
  EXPECT_GE(e.lift, 0.08) << result.summary;
  EXPECT_TRUE(e.in_hand);
  EXPECT_LE(e.slip, 0.01);
  // The executor tracked the plan: the TCP stayed near the planned path, within the limits.
  EXPECT_LT(e.path_deviation, 0.01) << "TCP off the planned path";
  EXPECT_LT(e.tracking_error, 0.05);
  EXPECT_LE(e.peak_velocity_ratio, 1.0 + 1e-9);
  EXPECT_LE(e.peak_acceleration_ratio, 1.0 + 1e-9);
  EXPECT_GT(e.transit_duration, 0);
  EXPECT_EQ(e.clutter.size(), result.problem.scene.objects.size() - 1);
  EXPECT_TRUE(e.warnings.empty());
  // Nothing was rendered: no video, no key frames.
  EXPECT_EQ(result.video_frames, 0);
  EXPECT_TRUE(result.key_frames.empty());
}

INSTANTIATE_TEST_SUITE_P(
    EveryRobotAndGripper, PickOnTheTable,
    ::testing::Values(Case{"iiwa14", "reflex", 1}, Case{"iiwa14", "parallel", 1},
                      Case{"iiwa14", "vacuum", 1}, Case{"baxter", "reflex", 1},
                      Case{"baxter", "parallel", 1}, Case{"baxter", "vacuum", 1},
                      Case{"sda10f", "reflex", 1}, Case{"sda10f", "parallel", 1},
                      Case{"sda10f", "vacuum", 1}),
    Name);

}  // namespace
}  // namespace jist
