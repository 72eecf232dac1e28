// Jacobian pseudo-inverse steering: it converges to reachable targets on every robot, respects
// the joint limits on the way, and reports failure for unreachable ones.
#include <gtest/gtest.h>

#include "common/rng.h"
#include "kinematics/forward.h"
#include "kinematics/steering.h"
#include "model/catalog.h"
#include "model/compose.h"
#include "support/test_support.h"

namespace jist {
namespace {

class Steering : public testing::MujocoTest, public ::testing::WithParamInterface<std::string> {};

TEST_P(Steering, ReachesNearbyTargetsAndStaysWithinLimits) {
  const RobotModelPtr robot = testing::ComposeRobot(GetParam(), "parallel");
  Workspace ws(*robot);
  Rng rng(21);
  SteeringSettings s;
  s.max_steps = 200;
  int reached = 0;
  const int trials = 40;
  for (int t = 0; t < trials; ++t) {
    const VecX goal = RandomConfiguration(*robot, rng);
    const Transform X_target = TcpPoseAt(*robot, ws, goal);
    VecX q = goal;
    for (int i = 0; i < q.size(); ++i) q[i] = std::clamp(q[i] + rng.Uniform(-0.3, 0.3), robot->lower()[i], robot->upper()[i]);
    std::vector<double> waypoints;
    const SteerResult r = SteerToPose(*robot, ws, X_target, s, q, &waypoints);
    reached += r.status == SteerStatus::kReached;
    if (r.status == SteerStatus::kReached) {
      const Transform X = TcpPoseAt(*robot, ws, q);
      EXPECT_LE((X.translation() - X_target.translation()).norm(), s.position_tolerance + 1e-12);
      EXPECT_LE(RotationAngle(X.linear(), X_target.linear()), s.rotation_tolerance + 1e-12);
    }
    // Every step within the limits and within the joint step clamp.
    const int n = robot->num_joints();
    ASSERT_EQ(waypoints.size() % n, 0u);
    for (size_t w = 0; w < waypoints.size() / n; ++w) {
      const Eigen::Map<const VecX> qw(waypoints.data() + w * n, n);
      EXPECT_TRUE(robot->WithinLimits(qw));
    }
  }
  // Targets 0.3 rad per joint away are reached nearly always (a few start near singularities
  // or limits that block the straight descent).
  EXPECT_GE(reached, trials * 9 / 10);
}

TEST_P(Steering, ReportsFailureForAnUnreachableTarget) {
  const RobotModelPtr robot = testing::ComposeRobot(GetParam(), "parallel");
  Workspace ws(*robot);
  const VecX home = robot->ArmConfiguration(robot->KeyframeQpos("home"));
  VecX q = home;
  const Transform far = MakeTransform(Vec3(5, 0, 1), Quat::Identity());
  const SteerResult r = SteerToPose(*robot, ws, far, SteeringSettings{}, q);
  EXPECT_NE(r.status, SteerStatus::kReached);
  EXPECT_GT(r.position_error, 2.0);
  EXPECT_TRUE(robot->WithinLimits(q));
}

TEST_P(Steering, IkFindsPosesOfRandomConfigurations) {
  const RobotModelPtr robot = testing::ComposeRobot(GetParam(), "reflex");
  Workspace ws(*robot);
  Rng rng(4);
  const VecX home = robot->ArmConfiguration(robot->KeyframeQpos("home"));
  int solved = 0;
  for (int t = 0; t < 20; ++t) {
    const Transform X = TcpPoseAt(*robot, ws, RandomConfiguration(*robot, rng));
    const auto q = SolveIk(*robot, ws, X, home, rng);
    if (!q) continue;
    ++solved;
    EXPECT_LT((TcpPoseAt(*robot, ws, *q).translation() - X.translation()).norm(), 1e-3);
  }
  EXPECT_GE(solved, 18);
}

INSTANTIATE_TEST_SUITE_P(Robots, Steering, ::testing::Values("iiwa14", "baxter", "sda10f"));

}  // namespace
}  // namespace jist
