// The verdict is honest: a gripper opened during the lift drops the target, a plan to a pose
// beside the object grasps nothing, and an unsolved plan is no success. The faults are
// injected through the public API: an ExecutionObserver that changes the controls, and a
// ManipulationProblem edited before planning.
#include <filesystem>
#include <string>

#include <gtest/gtest.h>

#include "collision/checks.h"
#include "common/check.h"
#include "support/e2e_request.h"
#include "support/test_support.h"
#include "testbed/trial.h"

namespace jist {
namespace {

TrialRequest Request(const char* robot, const char* gripper, uint64_t seed) {
  return testing::EndToEndRequest(robot, gripper, "table", seed, Task::kPick, "e2e_verdict");
}

// Opens the gripper (suction off) 0.3 s into the lift, and notes how high the target was then.
class OpenDuringLift : public ExecutionObserver {
 public:
  explicit OpenDuringLift(const RobotModel& robot) : robot_(robot) {
    target_ = mj_name2id(robot.mj(), mjOBJ_BODY, "target");
  }
  void OnControl(const mjModel*, mjData* d, double time, Phase phase) override {
    if (phase == Phase::kSettle) rest_z_ = d->xpos[3 * target_ + 2];
    if (phase != Phase::kLift) return;
    if (lift_start_ < 0) lift_start_ = time;
    if (time - lift_start_ < 0.3) return;
    if (!opened_) risen_when_opened_ = d->xpos[3 * target_ + 2] - rest_z_;
    opened_ = true;
    testing::OpenGripper(robot_, d);
  }
  bool opened_ = false;
  double risen_when_opened_ = 0;

 private:
  const RobotModel& robot_;
  int target_ = -1;
  double lift_start_ = -1, rest_z_ = 0;
};

class Verdict : public testing::MujocoTest, public ::testing::WithParamInterface<const char*> {};

TEST_P(Verdict, OpeningTheGripperDuringTheLiftDropsTheTarget) {
  TrialResult result = testing::PlannedTrial(Request("iiwa14", GetParam(), 1));
  ASSERT_TRUE(result.plan.solved());
  OpenDuringLift fault(*result.problem.robot);
  result.request.observer = &fault;
  ExecuteTrial(result);
  ASSERT_TRUE(result.executed);
  ASSERT_TRUE(fault.opened_);
  // The grasp held until the fault: the target was on its way up.
  EXPECT_GT(fault.risen_when_opened_, 0.005) << "the target should be rising when released";
  EXPECT_FALSE(result.success) << result.summary;
  EXPECT_FALSE(result.execution.in_hand);
  EXPECT_LT(result.execution.lift, 0.08);
  EXPECT_TRUE(result.execution.failure == Failure::kDropped ||
              result.execution.failure == Failure::kNotLifted)
      << FailureName(result.execution.failure) << ": " << result.execution.reason;
}

TEST_P(Verdict, APlanToAPoseBesideTheObjectGraspsNothing) {
  TrialRequest request = Request("iiwa14", GetParam(), 1);
  TrialResult result;
  result.request = request;
  result.problem = PrepareTrial(request);
  // Every goal moved 8 cm sideways (horizontally, across its approach), where the free-flying
  // gripper is clear of everything.
  ManipulationProblem& p = result.problem;
  CollisionWorkspace cws(*p.collision);
  std::vector<GoalPose> beside;
  for (const GoalPose& g : p.goals) {
    const Vec3 approach = g.X_WG_final.linear().col(2);
    Vec3 across = Vec3::UnitZ().cross(approach);
    if (across.norm() < 0.3) across = g.X_WG_final.linear().col(1);  // from above
    across.z() = 0;
    across.normalize();
    for (const double sign : {1.0, -1.0}) {
      GoalPose moved = g;
      moved.X_WG.translation() += sign * 0.08 * across;
      moved.X_WG_final.translation() += sign * 0.08 * across;
      if (GripperPoseFree(*p.collision, cws, moved.X_WG) &&
          GripperPoseFree(*p.collision, cws, moved.X_WG_final)) {
        beside.push_back(moved);
        break;
      }
    }
  }
  ASSERT_FALSE(beside.empty()) << "no free pose beside the object";
  p.goals = beside;
  Rng rng(request.seed);
  result.plan = PlanTrial(p, request, rng, &result.timings, &result.validation);
  ASSERT_TRUE(result.plan.solved()) << result.plan.message;
  ExecuteTrial(result);
  ASSERT_TRUE(result.executed);
  EXPECT_FALSE(result.success) << result.summary;
  EXPECT_LT(result.execution.lift, 0.02);
  EXPECT_TRUE(result.execution.failure == Failure::kNothingGrasped ||
              result.execution.failure == Failure::kFingersBlocked)
      << FailureName(result.execution.failure) << ": " << result.execution.reason;
}

INSTANTIATE_TEST_SUITE_P(EachGripper, Verdict, ::testing::Values("reflex", "parallel", "vacuum"));

// Opens the gripper half way through a place's transit: the object falls, and the verdict says
// so (the lowering is not tried toward where it now lies).
class OpenDuringTransit : public ExecutionObserver {
 public:
  explicit OpenDuringTransit(const RobotModel& robot) : robot_(robot) {}
  void OnControl(const mjModel*, mjData* d, double time, Phase phase) override {
    if (phase != Phase::kTransit) return;
    if (start_ < 0) start_ = time;
    if (time - start_ < 0.5) return;
    opened_ = true;
    testing::OpenGripper(robot_, d);
  }
  bool opened_ = false;

 private:
  const RobotModel& robot_;
  double start_ = -1;
};

TEST(VerdictOfAPlace, AnObjectLetGoDuringTheTransitIsDroppedThere) {
  TrialResult result = testing::PlannedTrial(
      testing::EndToEndRequest("iiwa14", "parallel", "table", 1, Task::kPlace, "e2e_verdict"));
  ASSERT_TRUE(result.plan.solved());
  OpenDuringTransit fault(*result.problem.robot);
  result.request.observer = &fault;
  ExecuteTrial(result);
  ASSERT_TRUE(result.executed);
  ASSERT_TRUE(fault.opened_) << "the transit should last over 0.5 s";
  EXPECT_FALSE(result.success);
  EXPECT_EQ(result.execution.failure, Failure::kDropped) << result.execution.reason;
  EXPECT_EQ(result.execution.failed_phase, Phase::kTransit) << result.execution.reason;
}

TEST(VerdictOfAnUnsolvedPlan, IsAFailureAndNothingIsExecuted) {
  TrialRequest request = Request("iiwa14", "parallel", 1);
  request.iterations = 1;
  // Without the straight lines JIST tries before its A* (they solve this open table at once),
  // one iteration of the tree cannot reach a grasp.
  request.planner_options["direct_first"] = "0";
  const TrialResult result = RunTrial(request);
  EXPECT_FALSE(result.plan.solved());
  EXPECT_FALSE(result.executed);
  EXPECT_FALSE(result.success);
  EXPECT_NE(result.summary.find("failure (plan"), std::string::npos) << result.summary;
}

TEST(TrialInput, BadValuesAreInputErrorsNamingTheField) {
  TrialRequest request = Request("iiwa14", "parallel", 1);
  request.robot = "no_such_robot";
  EXPECT_THROW(PrepareTrial(request), InputError);
  request = Request("iiwa14", "parallel", 1);
  request.scene = "no_such_scene";
  EXPECT_THROW(PrepareTrial(request), InputError);
  request = Request("iiwa14", "parallel", 1);
  const ManipulationProblem problem = PrepareTrial(request);
  Rng rng(1);
  request.planner = "no_such_planner";
  EXPECT_THROW(PlanTrial(problem, request, rng), InputError);
  request.planner = "jist";
  request.iterations = 0;
  request.planning_time = 0;
  try {
    PlanTrial(problem, request, rng);
    FAIL() << "no termination should be an InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("planning_time"), std::string::npos) << e.what();
  }
  // A path that does not start at the problem's start.
  std::vector<VecX> path = {problem.q_start.array() + 0.5};
  EXPECT_THROW(Execute(problem, path, 0), InputError);
  EXPECT_THROW(Execute(problem, {problem.q_start}, -1), InputError);
  EXPECT_THROW(Execute(problem, {}, 0), InputError);
}

}  // namespace
}  // namespace jist
