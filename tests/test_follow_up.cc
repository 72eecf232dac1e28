// The follow-up check: a pick's goal configuration counts only when the executor's approach
// (2 cm to the grasp) and lift (10 cm up, or at least 5 cm under a bin's ceiling) from it are
// collision-free for the arm, and the lift for the target it carries.
#include <gtest/gtest.h>

#include "collision/checks.h"
#include "collision/follow_up.h"
#include "planning/path_tools.h"
#include "planning/planning_problem.h"
#include "manipulation/problem.h"
#include "support/test_support.h"

namespace jist {
namespace {

class FollowUpTest : public testing::MujocoTest {
 protected:
  static ManipulationProblem ShelfPick(bool check_follow_up, const std::string& robot = "iiwa14",
                                       const std::string& gripper = "reflex", uint64_t seed = 1) {
    SceneRequest request;
    request.robot = robot;
    request.gripper = gripper;
    request.scene = "shelf";
    request.seed = seed;
    ProblemSettings settings;
    settings.check_follow_up = check_follow_up;
    return MakeProblem(request, Task::kPick, settings);
  }
};

TEST_F(FollowUpTest, EveryPickGoalHasTheApproachAndTheLift) {
  const ManipulationProblem p = ShelfPick(true);
  ASSERT_FALSE(p.goals.empty());
  ASSERT_EQ(p.follow_ups.size(), p.goals.size());
  EXPECT_GE(p.follow_up_ignore_body, 0);
  for (size_t g = 0; g < p.goals.size(); ++g) {
    ASSERT_EQ(p.follow_ups[g].poses.size(), 2u);
    EXPECT_EQ(p.follow_ups[g].carry_from, 1) << "the lift carries the target";
    const Transform& grasp = p.follow_ups[g].poses[0];
    const Transform& lifted = p.follow_ups[g].poses[1];
    EXPECT_LT((grasp.translation() - p.goals[g].X_WG_final.translation()).norm(), 1e-12);
    EXPECT_NEAR(lifted.translation().z() - grasp.translation().z(), 0.10, 1e-12);
    EXPECT_EQ(p.follow_ups[g].last_at_least, 0.05) << "under a bin's ceiling, 5 cm will do";
    EXPECT_NEAR((p.goals[g].X_WG.translation() - grasp.translation()).norm(), 0.02, 1e-9);
  }
  // Off: the paper's goal test, no follow-ups.
  EXPECT_TRUE(ShelfPick(false).follow_ups.empty());
}

TEST_F(FollowUpTest, TheFeasibleGoalPassesAndImpossibleMotionsFail) {
  const ManipulationProblem p = ShelfPick(true);
  ASSERT_EQ(p.q_feasible_goal.size(), p.robot->num_joints()) << "no feasible goal was found";
  const PlanningProblem planning = MakePlanningProblem(p);
  CollisionWorkspace ws(*p.collision);
  // The solvability check's configuration is a goal whose follow-up is free.
  const int g = AcceptedGoal(planning, ws, p.q_feasible_goal);
  ASSERT_GE(g, 0);
  EXPECT_TRUE(FollowUpAt(planning, ws, p.q_feasible_goal, g));
  // A lift of 40 cm goes through the ceiling of a 30 cm bin.
  FollowUp through_ceiling = p.follow_ups[g];
  through_ceiling.poses[1].translation().z() += 0.30;
  through_ceiling.last_at_least = -1;
  EXPECT_FALSE(
      FollowUpFree(*p.collision, ws, p.q_feasible_goal, through_ceiling, p.follow_up_ignore_body));
  // Allowed to end short, it ends below the ceiling: at least the 5 cm asked, less than 30.
  through_ceiling.last_at_least = 0.05;
  double lift = -1;
  EXPECT_TRUE(FollowUpFree(*p.collision, ws, p.q_feasible_goal, through_ceiling,
                           p.follow_up_ignore_body, kFollowUpLines, &lift));
  EXPECT_GE(lift, 0.05);
  EXPECT_LT(lift, 0.30);
  // Asked for more than the bin's height, it is not free.
  through_ceiling.last_at_least = 0.30;
  EXPECT_FALSE(
      FollowUpFree(*p.collision, ws, p.q_feasible_goal, through_ceiling, p.follow_up_ignore_body));
  // An approach 40 cm deeper goes through the back of the shelf (the target is ignored, the
  // shelf is not).
  FollowUp through_back;
  Transform deep = p.follow_ups[g].poses[0];
  deep.translation() += 0.40 * deep.linear().col(2);
  through_back.poses.push_back(deep);
  EXPECT_FALSE(
      FollowUpFree(*p.collision, ws, p.q_feasible_goal, through_back, p.follow_up_ignore_body));
  // Nothing to follow is free.
  EXPECT_TRUE(FollowUpFree(*p.collision, ws, p.q_feasible_goal, FollowUp{}, -1));
}

TEST_F(FollowUpTest, AGoalPoseWithABlockedFollowUpIsNotAGoal) {
  const ManipulationProblem p = ShelfPick(true);
  ASSERT_EQ(p.q_feasible_goal.size(), p.robot->num_joints());
  PlanningProblem planning = MakePlanningProblem(p);
  CollisionWorkspace ws(*p.collision);
  const int g = AcceptedGoal(planning, ws, p.q_feasible_goal);
  ASSERT_GE(g, 0);
  Workspace kin(*p.robot);
  EXPECT_EQ(ReachedGoal(planning, kin, p.q_feasible_goal), g);
  // Every lift through the ceiling, all the way: the pose still matches, the goal test no
  // longer does.
  for (FollowUp& f : planning.follow_ups) {
    f.poses[1].translation().z() += 0.30;
    f.last_at_least = -1;
  }
  EXPECT_EQ(AcceptedGoal(planning, ws, p.q_feasible_goal), -1);
  EXPECT_GE(ReachedGoal(planning, kin, p.q_feasible_goal), 0);
}

TEST_F(FollowUpTest, TheTargetMovedUpAFullBinMeetsTheBoardAboveAndACentimetreUpNothing) {
  const ManipulationProblem p = ShelfPick(true);
  const int target = p.follow_up_ignore_body;
  ASSERT_GE(target, 0);
  CollisionWorkspace ws(*p.collision);
  const mjModel* m = p.robot->mj();
  Transform up = Transform::Identity();
  up.translation().z() = 0.01;
  EXPECT_TRUE(MovedBodyContacts(*p.collision, ws, target, up).empty());
  // The bins are 0.30 m high: raised that much, the target is inside the board above.
  up.translation().z() = 0.30;
  const auto contacts = MovedBodyContacts(*p.collision, ws, target, up);
  ASSERT_FALSE(contacts.empty());
  for (const auto& [a, b] : contacts) {
    EXPECT_EQ(m->geom_bodyid[a], target);
    EXPECT_NE(m->geom_bodyid[b], target);
  }
}

// The held target moves with the hand on the lift. Baxter + parallel jaws, shelf seed 4: the
// target's top stands above the jaws, so as the lift grows it meets the board above 1 cm
// before the arm and the hand do. The arm's check alone would pass such a lift.
TEST_F(FollowUpTest, ALiftThatDrivesTheHeldTargetIntoTheBoardAboveIsNotFree) {
  const ManipulationProblem p = ShelfPick(true, "baxter", "parallel", 4);
  ASSERT_EQ(p.q_feasible_goal.size(), p.robot->num_joints()) << "no feasible goal was found";
  const PlanningProblem planning = MakePlanningProblem(p);
  CollisionWorkspace ws(*p.collision);
  const int g = AcceptedGoal(planning, ws, p.q_feasible_goal);
  ASSERT_GE(g, 0);
  // The shortest lift, in whole centimetres, that collides: carrying the target or not.
  auto first_blocked_lift = [&](bool carried) {
    for (int cm = 1; cm <= 30; ++cm) {
      FollowUp f = p.follow_ups[g];
      f.poses[1].translation().z() = f.poses[0].translation().z() + 0.01 * cm;
      f.last_at_least = -1;
      if (!carried) f.carry_from = -1;
      if (!FollowUpFree(*p.collision, ws, p.q_feasible_goal, f, p.follow_up_ignore_body)) return cm;
    }
    return -1;
  };
  const int arm_alone = first_blocked_lift(false);
  const int with_target = first_blocked_lift(true);
  ASSERT_GT(arm_alone, 10) << "the executor's 10 cm lift is free";
  EXPECT_GT(with_target, 10);
  EXPECT_LT(with_target, arm_alone);
}

}  // namespace
}  // namespace jist
