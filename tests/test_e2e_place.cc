// End to end, place: the SDA10F with the vacuum cup starts holding the target, follows the plan
// to a pre-placement, lowers, releases, retreats; the object must rest upright within 1 cm and
// 5 degrees of the placement. One place on each scene, with the public testbed API.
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
  // Well within it: the lowering is shifted across (or up) by how far the object, as the cup
  // really holds it (drawn in on the bellows, 7 mm along the approach), would miss the
  // placement; without that correction the shelf's side-grasped placement would rest about
  // that draw-in from it, past this bound (the error that remains is its drop on release).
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

}  // namespace
}  // namespace jist
