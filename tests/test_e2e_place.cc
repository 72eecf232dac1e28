// End to end, place: the robot starts holding the target, follows the plan to a pre-placement,
// lowers, releases, retreats; the object must rest upright within 1 cm and 5 degrees of the
// placement. The SDA10F with the vacuum cup on each scene, and the iiwa14 with the ReFlex,
// with the public testbed API.
#include <cmath>
#include <string>

#include <gtest/gtest.h>

#include "support/e2e_request.h"
#include "support/test_support.h"
#include "testbed/trial.h"

namespace jist {
namespace {

struct Case {
  const char* scene;
  uint64_t seed;
};

class PlaceWithTheVacuumCup : public testing::MujocoTest,
                              public ::testing::WithParamInterface<Case> {};

TEST_P(PlaceWithTheVacuumCup, TheObjectRestsUprightAtThePlacement) {
  const TrialResult result = RunTrial(testing::EndToEndRequest(
      "sda10f", "vacuum", GetParam().scene, GetParam().seed, Task::kPlace, "e2e_place"));

  ASSERT_TRUE(result.plan.solved()) << result.summary;
  EXPECT_TRUE(result.validation.valid) << result.validation.reason;
  ASSERT_TRUE(result.executed);
  EXPECT_TRUE(result.success) << result.summary;
  const ExecutionReport& e = result.execution;
  EXPECT_EQ(e.task, Task::kPlace);
  EXPECT_LE(e.place_position_error, 0.01);
  // Well within it: the lowering is shifted by how far the object, as the cup really holds it
  // (drawn in on the bellows, 7 mm along the approach), would miss the placement; without
  // that correction the shelf's side-grasped placement would rest about that draw-in from it,
  // past this bound.
  EXPECT_LE(e.place_position_error, 0.003);
  EXPECT_LE(e.place_rotation_error, 5 * M_PI / 180);
  EXPECT_LE(e.place_tilt, 5 * M_PI / 180);
  // At rest: the rest phase lasts until the object's mean speed is below settle_speed (the
  // shelf's cylinder, let go with a degree of tilt, rocks for a while before it stands upright).
  EXPECT_LE(e.object_speed, ExecutionSettings{}.settle_speed) << "the object should be at rest";
  EXPECT_LT(e.path_deviation, 0.01);
  // The phases of a place, in order.
  std::vector<Phase> phases;
  for (const PhaseSpan& s : e.phases) phases.push_back(s.phase);
  const std::vector<Phase> expected = {Phase::kSecure,  Phase::kTransit, Phase::kLower,
                                       Phase::kRelease, Phase::kRetreat, Phase::kRest,
                                       Phase::kDone};
  EXPECT_EQ(phases, expected);
}

INSTANTIATE_TEST_SUITE_P(EachScene, PlaceWithTheVacuumCup,
                         ::testing::Values(Case{"table", 1}, Case{"shelf", 1}),
                         [](const ::testing::TestParamInfo<Case>& info) {
                           return std::string(info.param.scene);
                         });

// The ReFlex holds what it places in its fingers, which pull the object toward the palm, turn
// it and let it tilt; closed on a box's edges they wedged and stayed locked on it. Each case
// failed before the secure phase's spring, the lowering by the object's standing point and
// lowest point, and the retreat until the open hand clears the object: table seeds 2 and 4
// stayed in the hand (not_released), table_objects seed 3 still touched the thumb after a
// 5 cm retreat, and seed 4 rested 14 mm off.
class PlaceWithTheReflex : public testing::MujocoTest,
                           public ::testing::WithParamInterface<Case> {};

TEST_P(PlaceWithTheReflex, LetsGoAndTheObjectRestsAtThePlacement) {
  const TrialResult result = RunTrial(testing::EndToEndRequest(
      "iiwa14", "reflex", GetParam().scene, GetParam().seed, Task::kPlace, "e2e_place"));

  ASSERT_TRUE(result.plan.solved()) << result.summary;
  ASSERT_TRUE(result.executed);
  const ExecutionReport& e = result.execution;
  EXPECT_NE(e.failure, Failure::kNotReleased) << result.summary;
  EXPECT_TRUE(result.success) << result.summary;
  EXPECT_LE(e.place_position_error, 0.01);
  EXPECT_LE(e.place_tilt, 5 * M_PI / 180);
}

INSTANTIATE_TEST_SUITE_P(Seeds, PlaceWithTheReflex,
                         ::testing::Values(Case{"table", 2}, Case{"table", 4},
                                           Case{"table_objects", 3}, Case{"table_objects", 4}),
                         [](const ::testing::TestParamInfo<Case>& info) {
                           return std::string(info.param.scene) + "_seed_" +
                                  std::to_string(info.param.seed);
                         });

}  // namespace
}  // namespace jist
