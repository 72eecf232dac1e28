// The follow-up check: a pick's goal configuration counts only when the executor's approach
// (2 cm to the grasp) and lift (10 cm up, or at least 5 cm under a bin's ceiling) from it are
// collision-free for the arm, and the lift for the target it carries; a place's when the
// lowering to the placement and the retreat after the release are.
#include <algorithm>
#include <cmath>
#include <vector>

#include <gtest/gtest.h>

#include "collision/checks.h"
#include "common/rng.h"
#include "collision/follow_up.h"
#include "kinematics/forward.h"
#include "kinematics/steering.h"
#include "kinematics/straight_line.h"
#include "planning/path_tools.h"
#include "planning/planning_problem.h"
#include "manipulation/problem.h"
#include "support/test_support.h"

namespace jist {
namespace {

class FollowUpTest : public testing::MujocoTest {
 protected:
  // The table with the iiwa14 and the parallel jaws, seed 1.
  static ManipulationProblem TableProblem(Task task, const ProblemSettings& settings = {}) {
    SceneRequest request;
    request.robot = "iiwa14";
    request.gripper = "parallel";
    request.scene = "table";
    request.seed = 1;
    return MakeProblem(request, task, settings);
  }

  // The goal whose pose the problem's solvability check reached, its follow-up free there.
  static int FeasibleGoal(const ManipulationProblem& p, CollisionWorkspace& ws) {
    EXPECT_EQ(p.q_feasible_goal.size(), p.robot->num_joints()) << "no feasible goal was found";
    if (p.q_feasible_goal.size() != p.robot->num_joints()) return -1;
    const PlanningProblem planning = MakePlanningProblem(p);
    const int g = AcceptedGoal(planning, ws, p.q_feasible_goal);
    if (g >= 0) EXPECT_TRUE(FollowUpAt(planning, ws, p.q_feasible_goal, g));
    return g;
  }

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
  CollisionWorkspace ws(*p.collision);
  // The solvability check's configuration is a goal whose follow-up is free.
  const int g = FeasibleGoal(p, ws);
  ASSERT_GE(g, 0);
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

// A place's follow-up: the lowering to the placement and, the object let go, the retreat 5 cm
// back along the approach axis, with the held object left out of the check.
TEST_F(FollowUpTest, APlaceGoalLowersTheObjectAndBacksAway) {
  const ManipulationProblem p = TableProblem(Task::kPlace);
  ASSERT_FALSE(p.goals.empty());
  ASSERT_EQ(p.follow_ups.size(), p.goals.size());
  ASSERT_GT(p.attached_body, 0);
  EXPECT_EQ(p.follow_up_ignore_body, p.attached_body);
  for (size_t g = 0; g < p.goals.size(); ++g) {
    const FollowUp& f = p.follow_ups[g];
    ASSERT_EQ(f.poses.size(), 2u);
    EXPECT_EQ(f.carry_from, -1) << "the lines carry nothing: the object is held or let go";
    EXPECT_LT(f.last_at_least, 0) << "the retreat goes all the way";
    EXPECT_TRUE(f.poses[0].isApprox(p.goals[g].X_WG_final, 1e-12));
    const Vec3 back = f.poses[0].translation() - f.poses[1].translation();
    EXPECT_NEAR(back.dot(f.poses[0].linear().col(2)), 0.05, 1e-12) << "back along the approach";
    EXPECT_NEAR(back.norm(), 0.05, 1e-12);
    EXPECT_TRUE(f.poses[1].linear().isApprox(f.poses[0].linear(), 1e-12));
  }
  CollisionWorkspace ws(*p.collision);
  const int g = FeasibleGoal(p, ws);
  ASSERT_GE(g, 0);
  // A retreat of 1.5 m leaves the arm's reach.
  FollowUp far = p.follow_ups[g];
  far.poses[1].translation() -= 1.45 * far.poses[0].linear().col(2);
  EXPECT_FALSE(FollowUpFree(*p.collision, ws, p.q_feasible_goal, far, p.follow_up_ignore_body));
  // Off: the paper's goal test, no follow-ups.
  ProblemSettings off;
  off.check_follow_up = false;
  EXPECT_TRUE(TableProblem(Task::kPlace, off).follow_ups.empty());
}

// At the start pose with the flange's joint 3.5 degrees inside its lower limit, a 2 degree
// wrist turn that drives it toward the limit, though the line stays within it, is not free
// (the 3 degree margin); the opposite turn, away from the limit, is.
TEST_F(FollowUpTest, ALineThatDrivesAJointAgainstItsLimitIsNotFree) {
  const ManipulationProblem p = TableProblem(Task::kPick);
  const int j = p.robot->num_joints() - 1;  // the flange's joint
  const double lower = p.robot->lower()[j];
  VecX q = p.q_start;
  q[j] = lower + 3.5 * M_PI / 180;
  CollisionWorkspace ws(*p.collision);
  ASSERT_TRUE(ConfigurationFree(*p.collision, ws, q));
  const Transform X_WT = TcpPoseAt(*p.robot, ws.kin, q);
  int toward = 0, away = 0;
  for (const double sign : {-1.0, 1.0}) {
    FollowUp turn;
    turn.poses = {X_WT * Transform(Eigen::AngleAxisd(sign * 2 * M_PI / 180, Vec3::UnitZ()))};
    std::vector<VecX> line;
    ASSERT_TRUE(
        StraightLinePath(*p.robot, ws.kin, q, turn.poses[0], kFollowUpLines, line, nullptr));
    if (line.back()[j] > q[j]) {
      ++away;
      EXPECT_TRUE(FollowUpFree(*p.collision, ws, q, turn, -1)) << "away from the limit";
      continue;
    }
    ++toward;
    ASSERT_LT(line.back()[j], lower + 3 * M_PI / 180) << "the turn hardly moved the joint";
    EXPECT_FALSE(FollowUpFree(*p.collision, ws, q, turn, -1));
    turn.hinge_margin = 0;
    EXPECT_TRUE(FollowUpFree(*p.collision, ws, q, turn, -1)) << "within the limits and clear";
  }
  EXPECT_EQ(toward, 1);
  EXPECT_EQ(away, 1);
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

// Carrying the target never frees a lift, and a tall target lifted in a bin meets the board
// above before the arm and the hand do: over Baxter's goals in a full bin, the shortest lift
// that collides (in whole centimetres, the joint-limit margins off) is never longer with the
// target carried than with the arm alone, and at some goal shorter.
TEST_F(FollowUpTest, ALiftThatDrivesTheHeldTargetIntoTheBoardAboveIsNotFree) {
  const ManipulationProblem p = ShelfPick(true, "baxter", "parallel", 4);
  CollisionWorkspace ws(*p.collision);
  auto first_blocked_lift = [&](const VecX& q, const FollowUp& lift, bool carried) {
    for (int cm = 1; cm <= 30; ++cm) {
      FollowUp f = lift;
      f.poses[1].translation().z() = f.poses[0].translation().z() + 0.01 * cm;
      f.last_at_least = -1;
      f.hinge_margin = f.slide_margin = 0;
      if (!carried) f.carry_from = -1;
      if (!FollowUpFree(*p.collision, ws, q, f, p.follow_up_ignore_body)) return cm;
    }
    return 31;
  };
  Rng rng(3);
  int compared = 0, sooner = 0;
  for (size_t g = 0; g < p.goals.size() && compared < 12; ++g) {
    const auto q = SolveIk(*p.robot, ws.kin, p.goals[g].X_WG, p.q_start, rng, IkSettings{});
    if (!q || !ConfigurationFree(*p.collision, ws, *q)) continue;
    const int arm_alone = first_blocked_lift(*q, p.follow_ups[g], false);
    if (arm_alone <= 10) continue;  // not a goal the executor's lift can leave
    const int with_target = first_blocked_lift(*q, p.follow_ups[g], true);
    EXPECT_LE(with_target, arm_alone) << "goal " << g;
    ++compared;
    sooner += with_target < arm_alone;
  }
  ASSERT_GT(compared, 0) << "no goal configuration lifts 10 cm";
  EXPECT_GT(sooner, 0) << "the target never met the board first, over " << compared << " goals";
}

}  // namespace
}  // namespace jist
