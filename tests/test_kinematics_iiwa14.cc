// iiwa14 kinematics: MuJoCo's flange pose equals a chain of transforms built independently from
// the published joint table (Drake's iiwa14 URDF origins), and the home pose is sensible.
#include <gtest/gtest.h>

#include "common/pose.h"
#include "common/rng.h"
#include "kinematics/forward.h"
#include "support/test_support.h"

namespace jist {
namespace {

struct UrdfJoint {
  Vec3 xyz;
  Vec3 rpy;
};

// The published table: origin of each joint in its parent link; every axis is local z.
const UrdfJoint kIiwaTable[7] = {
    {{0, 0, 0.1575}, {0, 0, 0}},          {{0, 0, 0.2025}, {M_PI / 2, 0, M_PI}},
    {{0, 0.2045, 0}, {M_PI / 2, 0, M_PI}}, {{0, 0, 0.2155}, {M_PI / 2, 0, 0}},
    {{0, 0.1845, 0}, {-M_PI / 2, M_PI, 0}}, {{0, 0, 0.2155}, {M_PI / 2, 0, 0}},
    {{0, 0.081, 0}, {-M_PI / 2, M_PI, 0}}};

Transform FlangeFromTable(const VecX& q) {
  Transform X = Transform::Identity();
  for (int i = 0; i < 7; ++i) {
    Transform joint = Transform::Identity();
    joint.translation() = kIiwaTable[i].xyz;
    joint.linear() = RotationFromRpy(kIiwaTable[i].rpy.x(), kIiwaTable[i].rpy.y(),
                                     kIiwaTable[i].rpy.z());
    X = X * joint * Eigen::AngleAxisd(q[i], Vec3::UnitZ());
  }
  Transform flange = Transform::Identity();
  flange.translation() = Vec3(0, 0, 0.045);
  return X * flange;
}

class IiwaKinematics : public testing::MujocoTest {};

TEST_F(IiwaKinematics, FlangeMatchesThePublishedTable) {
  const RobotModelPtr model = testing::ComposeRobot("iiwa14", "vacuum");
  ASSERT_EQ(model->num_joints(), 7);
  Workspace ws(*model);
  Rng rng(7);
  for (int trial = 0; trial < 50; ++trial) {
    VecX q(7);
    for (int i = 0; i < 7; ++i) q[i] = rng.Uniform(model->lower()[i], model->upper()[i]);
    if (trial == 0) q.setZero();
    UpdateKinematics(*model, ws, q);
    const Transform X_mj = SitePose(ws, model->flange_site());
    const Transform X_table = FlangeFromTable(q);
    EXPECT_LT((X_mj.translation() - X_table.translation()).norm(), 1e-3) << "trial " << trial;
    EXPECT_LT(RotationAngle(X_mj.linear(), X_table.linear()), 1e-3) << "trial " << trial;
  }
}

TEST_F(IiwaKinematics, CandlePoseIsStraightUp) {
  const RobotModelPtr model = testing::ComposeRobot("iiwa14", "vacuum");
  Workspace ws(*model);
  UpdateKinematics(*model, ws, VecX::Zero(7));
  const Transform X = SitePose(ws, model->flange_site());
  EXPECT_NEAR(X.translation().z(), 1.306, 1e-4);
  EXPECT_NEAR(X.translation().head<2>().norm(), 0.0, 1e-6);
}

TEST_F(IiwaKinematics, LimitsMatchThePublishedTable) {
  const RobotModelPtr model = testing::ComposeRobot("iiwa14", "vacuum");
  const double kLimit[7] = {2.96706, 2.0944, 2.96706, 2.0944, 2.96706, 2.0944, 3.05433};
  const double kVelocity[7] = {1.48353, 1.48353, 1.74533, 1.309, 2.26893, 2.35619, 2.35619};
  for (int i = 0; i < 7; ++i) {
    EXPECT_DOUBLE_EQ(model->upper()[i], kLimit[i]);
    EXPECT_DOUBLE_EQ(model->lower()[i], -kLimit[i]);
    EXPECT_DOUBLE_EQ(model->max_velocity()[i], kVelocity[i]);
  }
}

}  // namespace
}  // namespace jist
