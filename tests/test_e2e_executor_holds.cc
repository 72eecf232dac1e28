// The executor holds what the planner assumes: the hand's fingers stay where the planner's
// collision model has them while the arm swings the hand, and a suction seal lifts the target
// with the cup from the pose it sealed at. Otherwise a sound plan fails in execution (a ReFlex
// thumb sags onto a shelf board; a box sealed away from the arm's reference is dragged down
// against its support and rises less than the hand).
#include <algorithm>
#include <cmath>
#include <vector>

#include <gtest/gtest.h>

#include "support/e2e_request.h"
#include "support/test_support.h"
#include "testbed/trial.h"

namespace jist {
namespace {

// The largest change of any finger joint (the hand's hinges) during the transit, from its
// value when the transit began. With `drop_feed_forward`, the finger joints' feed-forward
// forces are removed before each step, as if the executor did not hold them.
class FingerSag : public ExecutionObserver {
 public:
  FingerSag(const RobotModel& robot, bool drop_feed_forward) : drop_(drop_feed_forward) {
    const mjModel* m = robot.mj();
    for (int j = 0; j < m->njnt; ++j) {
      if (robot.BodyIsGripper(m->jnt_bodyid[j]) && m->jnt_type[j] == mjJNT_HINGE) {
        joints_.push_back({m->jnt_qposadr[j], m->jnt_dofadr[j]});
      }
    }
  }
  void OnControl(const mjModel*, mjData* d, double, Phase phase) override {
    if (phase != Phase::kTransit) return;
    if (start_.empty()) {
      for (const auto& [qpos, dof] : joints_) start_.push_back(d->qpos[qpos]);
    }
    for (size_t i = 0; i < joints_.size(); ++i) {
      sag_ = std::max(sag_, std::abs(d->qpos[joints_[i].first] - start_[i]));
      if (drop_) d->qfrc_applied[joints_[i].second] = 0;
    }
  }
  size_t joints() const { return joints_.size(); }
  double sag() const { return sag_; }

 private:
  bool drop_;
  std::vector<std::pair<int, int>> joints_;  // qpos address, dof address
  std::vector<double> start_;
  double sag_ = 0;
};

double TransitSag(const char* robot, const char* scene, uint64_t seed, bool drop_feed_forward) {
  TrialResult result = testing::PlannedTrial(
      testing::EndToEndRequest(robot, "reflex", scene, seed, Task::kPick, "e2e_holds"));
  EXPECT_TRUE(result.plan.solved());
  FingerSag observer(*result.problem.robot, drop_feed_forward);
  EXPECT_EQ(observer.joints(), 8u) << "the ReFlex hand's hinges";
  result.request.observer = &observer;
  ExecuteTrial(result);
  EXPECT_TRUE(result.executed);
  return observer.sag();
}

class ExecutorHolds : public testing::MujocoTest {};

// SDA10F + ReFlex at the shelf, seed 2: the transit turns the hand about 1.5 rad.
TEST_F(ExecutorHolds, TheFingersKeepTheirJointsWhileTheArmSwingsTheHand) {
  const double held = TransitSag("sda10f", "shelf", 2, false);
  const double unheld = TransitSag("sda10f", "shelf", 2, true);
  EXPECT_LT(held, 0.015) << "rad";
  EXPECT_GT(unheld, 0.05) << "rad: without the feed-forward the fingers sag";
}

// The TCP's rise during the lift, from the lift's first step to the hold's.
class HandRise : public ExecutionObserver {
 public:
  explicit HandRise(int tcp_site) : site_(tcp_site) {}
  void OnControl(const mjModel*, mjData* d, double, Phase phase) override {
    const double z = d->site_xpos[3 * site_ + 2];
    if (phase == Phase::kLift && start_ < 0) start_ = z;
    if (phase == Phase::kHold && start_ >= 0 && rise_ < 0) rise_ = z - start_;
  }
  double rise_ = -1;

 private:
  int site_;
  double start_ = -1;
};

class SealedLift : public testing::MujocoTest,
                   public ::testing::WithParamInterface<std::pair<const char*, uint64_t>> {};

// The sealed target rises with the hand. SDA10F + vacuum, shelf seed 3: the box is held by its
// side, and the seal forms where the lip has pushed it, short of where the approach ends; an
// arm still driving the cup to the approach's end would drag the box against its support.
TEST_P(SealedLift, TheTargetRisesWithTheHand) {
  const auto& [scene, seed] = GetParam();
  TrialResult result = testing::PlannedTrial(
      testing::EndToEndRequest("sda10f", "vacuum", scene, seed, Task::kPick, "e2e_holds"));
  ASSERT_TRUE(result.plan.solved());
  HandRise observer(result.problem.robot->tcp_site());
  result.request.observer = &observer;
  ExecuteTrial(result);
  ASSERT_TRUE(result.executed);
  EXPECT_TRUE(result.success) << result.summary;
  ASSERT_GT(observer.rise_, 0.08) << "m: the hand's lift";
  EXPECT_NEAR(result.execution.lift, observer.rise_, 0.005) << "m: the target's against the hand's";
}

INSTANTIATE_TEST_SUITE_P(SDA10FVacuum, SealedLift,
                         ::testing::Values(std::make_pair("shelf", uint64_t{2}),
                                           std::make_pair("shelf", uint64_t{3}),
                                           std::make_pair("table", uint64_t{1})));

}  // namespace
}  // namespace jist
