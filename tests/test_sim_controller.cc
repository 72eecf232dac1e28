// The joint controller in MuJoCo physics: with the gravity feed-forward the arms hold still and
// track a time-parameterised motion closely; the joints that are not planned hold their start;
// stepping in two halves (mj_step1 / mj_step2, which the controller needs) is mj_step.
#include <cmath>

#include <gtest/gtest.h>

#include "common/check.h"
#include "kinematics/forward.h"
#include "sim/controller.h"
#include "kinematics/straight_line.h"
#include "sim/trajectory.h"
#include "support/test_support.h"

namespace jist {
namespace {

class Controller : public testing::MujocoTest {};

// Largest joint error while holding the home pose for `seconds`, with or without feed-forward.
double HoldError(const RobotModel& robot, double seconds, bool feed_forward) {
  const mjModel* m = robot.mj();
  MjDataPtr d(mj_makeData(m));
  mj_resetDataKeyframe(m, d.get(), mj_name2id(m, mjOBJ_KEY, "home"));
  ArmController controller(robot);
  controller.SetHoldPositions(d->qpos);
  const VecX q0 = robot.ArmConfiguration(Eigen::Map<const VecX>(d->qpos, m->nq));
  const VecX zero = VecX::Zero(robot.num_joints());
  double worst = 0;
  while (d->time < seconds) {
    mj_step1(m, d.get());
    controller.Apply(d.get(), q0, zero, zero);
    if (!feed_forward) mju_zero(d->qfrc_applied, m->nv);
    mj_step2(m, d.get());
    const VecX q = robot.ArmConfiguration(Eigen::Map<const VecX>(d->qpos, m->nq));
    worst = std::max(worst, (q - q0).cwiseAbs().maxCoeff());
  }
  return worst;
}

TEST_F(Controller, GravityFeedForwardHoldsEveryArmStill) {
  for (const char* robot : {"iiwa14", "baxter", "sda10f"}) {
    const RobotModelPtr model = testing::ComposeRobot(robot, "reflex");
    const double with = HoldError(*model, 1.0, true);
    const double without = HoldError(*model, 1.0, false);
    EXPECT_LT(with, 2e-4) << robot;
    EXPECT_GT(without, 3 * with) << robot << ": the feed-forward should matter";
  }
}

TEST_F(Controller, TracksATimeParameterisedMotion) {
  const RobotModelPtr robot = testing::ComposeRobot("iiwa14", "parallel");
  const mjModel* m = robot->mj();
  MjDataPtr d(mj_makeData(m));
  mj_resetDataKeyframe(m, d.get(), mj_name2id(m, mjOBJ_KEY, "home"));
  ArmController controller(*robot);
  controller.SetHoldPositions(d->qpos);
  const VecX q0 = robot->ArmConfiguration(Eigen::Map<const VecX>(d->qpos, m->nq));
  VecX q1 = q0;
  q1 << 0.8, 0.5, -0.4, -1.0, 0.6, 1.0, -0.5;
  const JointTrajectory traj =
      TimeParameterise({q0, q1}, robot->max_velocity(), robot->max_acceleration(),
                       TimingSettings{.velocity_scale = 0.6, .acceleration_scale = 0.5});
  const int n = robot->num_joints();
  VecX q(n), qd(n), qdd(n);
  double worst = 0;
  while (d->time < traj.duration() + 0.5) {
    mj_step1(m, d.get());
    traj.Sample(d->time, q, qd, qdd);
    controller.Apply(d.get(), q, qd, qdd);
    mj_step2(m, d.get());
    traj.Sample(d->time, q, qd, qdd);
    const VecX actual = robot->ArmConfiguration(Eigen::Map<const VecX>(d->qpos, m->nq));
    worst = std::max(worst, (actual - q).cwiseAbs().maxCoeff());
  }
  EXPECT_LT(worst, 0.01) << "largest joint tracking error (rad)";
  const VecX end = robot->ArmConfiguration(Eigen::Map<const VecX>(d->qpos, m->nq));
  EXPECT_LT((end - q1).cwiseAbs().maxCoeff(), 1e-3);
}

TEST_F(Controller, HoldsTheJointsThatAreNotPlanned) {
  // Baxter plans its right arm; the left arm holds the keyframe while the right one moves.
  const RobotModelPtr robot = testing::ComposeRobot("baxter", "parallel", "right");
  const mjModel* m = robot->mj();
  MjDataPtr d(mj_makeData(m));
  mj_resetDataKeyframe(m, d.get(), mj_name2id(m, mjOBJ_KEY, "home"));
  const VecX start(Eigen::Map<const VecX>(d->qpos, m->nq));
  ArmController controller(*robot);
  EXPECT_GT(controller.num_driven(), robot->num_joints());
  controller.SetHoldPositions(d->qpos);
  const VecX q0 = robot->ArmConfiguration(start);
  const VecX q1 = (q0.array() + 0.1).cwiseMin(robot->upper().array() - 0.01).matrix();
  const JointTrajectory traj =
      TimeParameterise({q0, q1}, robot->max_velocity(), robot->max_acceleration());
  const int n = robot->num_joints();
  VecX q(n), qd(n), qdd(n);
  while (d->time < traj.duration() + 0.3) {
    mj_step1(m, d.get());
    traj.Sample(d->time, q, qd, qdd);
    controller.Apply(d.get(), q, qd, qdd);
    mj_step2(m, d.get());
  }
  const int left = mj_name2id(m, mjOBJ_JOINT, "left_e1");
  ASSERT_GE(left, 0);
  EXPECT_NEAR(d->qpos[m->jnt_qposadr[left]], start[m->jnt_qposadr[left]], 2e-3);
  const VecX end = robot->ArmConfiguration(Eigen::Map<const VecX>(d->qpos, m->nq));
  EXPECT_LT((end - q1).cwiseAbs().maxCoeff(), 2e-3)
      << "end " << end.transpose() << "\nq1  " << q1.transpose() << "\ncontacts " << d->ncon;
}

TEST_F(Controller, SteppingInTwoHalvesIsMjStep) {
  const RobotModelPtr robot = testing::ComposeRobot("iiwa14", "reflex");
  const mjModel* m = robot->mj();
  ASSERT_EQ(m->opt.integrator, mjINT_IMPLICIT);
  MjDataPtr a(mj_makeData(m)), b(mj_makeData(m));
  const int key = mj_name2id(m, mjOBJ_KEY, "home");
  mj_resetDataKeyframe(m, a.get(), key);
  mj_resetDataKeyframe(m, b.get(), key);
  for (int i = 0; i < m->nu; ++i) a->ctrl[i] = b->ctrl[i] = 0.1 * (i % 3);
  for (int step = 0; step < 500; ++step) {
    mj_step(m, a.get());
    mj_step1(m, b.get());
    mj_step2(m, b.get());
  }
  for (int i = 0; i < m->nq; ++i) EXPECT_DOUBLE_EQ(a->qpos[i], b->qpos[i]) << i;
}

TEST_F(Controller, StraightLinePathKeepsTheTcpOnTheLine) {
  const RobotModelPtr robot = testing::ComposeRobot("iiwa14", "reflex");
  Workspace ws(*robot);
  const VecX q0 = robot->ArmConfiguration(robot->KeyframeQpos("home"));
  mju_copy(ws.data->qpos, robot->KeyframeQpos("home").data(), robot->mj()->nq);
  const Transform X0 = TcpPoseAt(*robot, ws, q0);
  Transform X1 = X0;
  X1.translation() += Vec3(0.05, -0.03, 0.10);
  std::vector<VecX> path;
  std::string why;
  ASSERT_TRUE(StraightLinePath(*robot, ws, q0, X1, StraightLineSettings{}, path, &why)) << why;
  ASSERT_GT(path.size(), 50u);
  EXPECT_EQ(path.front(), q0);
  const Vec3 direction = (X1.translation() - X0.translation()).normalized();
  for (const VecX& q : path) {
    const Transform X = TcpPoseAt(*robot, ws, q);
    const Vec3 offset = X.translation() - X0.translation();
    const double off_line = (offset - offset.dot(direction) * direction).norm();
    EXPECT_LT(off_line, 1.2e-3);
    EXPECT_LT(RotationAngle(X.linear(), X0.linear()), 0.6 * M_PI / 180);
  }
  EXPECT_LT((TcpPoseAt(*robot, ws, path.back()).translation() - X1.translation()).norm(), 1e-3);
  // Out of reach: a clear failure, not a crash.
  Transform far = X0;
  far.translation() += Vec3(3, 0, 0);
  EXPECT_FALSE(StraightLinePath(*robot, ws, q0, far, StraightLineSettings{}, path, &why));
  EXPECT_NE(why.find("straight line"), std::string::npos) << why;
  StraightLineSettings bad;
  bad.step = 0;
  EXPECT_THROW(StraightLinePath(*robot, ws, q0, X1, bad, path, &why), InputError);
}

}  // namespace
}  // namespace jist
