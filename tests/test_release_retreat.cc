// How far a place's retreat goes: the open gripper's hull must pass the object it let go. And
// the shape support it is measured with.
#include <cmath>

#include <gtest/gtest.h>

#include "scene/objects.h"
#include "sim/executor.h"
#include "support/test_support.h"

namespace jist {
namespace {

TEST(ShapeSupport, OfABoxIsItsFarthestCornerAlongTheDirection) {
  ObjectShape box;
  box.kind = ShapeKind::kBox;
  box.half_size = Vec3(0.02, 0.03, 0.07);
  EXPECT_NEAR(ShapeSupport(box, Vec3::UnitZ()), 0.07, 1e-12);
  EXPECT_NEAR(ShapeSupport(box, -Vec3::UnitY()), 0.03, 1e-12);
  const Vec3 d = Vec3(1, -1, 1).normalized();
  EXPECT_NEAR(ShapeSupport(box, d), (0.02 + 0.03 + 0.07) / std::sqrt(3.0), 1e-12);
}

TEST(ShapeSupport, OfACylinderIsOnItsRimAlongATiltedDirection) {
  ObjectShape cylinder;
  cylinder.kind = ShapeKind::kCylinder;
  cylinder.half_size = Vec3(0.03, 0.03, 0.07);
  EXPECT_NEAR(ShapeSupport(cylinder, Vec3::UnitX()), 0.03, 1e-12);
  EXPECT_NEAR(ShapeSupport(cylinder, -Vec3::UnitZ()), 0.07, 1e-12);
  // 45 degrees between the axis and the side: the rim point (r, 0, h).
  const Vec3 d = Vec3(1, 0, 1).normalized();
  EXPECT_NEAR(ShapeSupport(cylinder, d), (0.03 + 0.07) / std::sqrt(2.0), 1e-12);
}

class ReleaseRetreatTest : public testing::MujocoTest {};

TEST_F(ReleaseRetreatTest, ClearsATallBoxHeldFromAbove) {
  const RobotModelPtr robot = testing::ComposeRobot("iiwa14", "reflex");
  const double hull_front = robot->hull_points_tcp().row(2).maxCoeff();
  ASSERT_GT(hull_front, 0.0) << "the open ReFlex's fingertips reach beyond its TCP";
  ObjectShape box;
  box.kind = ShapeKind::kBox;
  box.half_size = Vec3(0.027, 0.027, 0.073);
  // From above: the TCP's z is the object's -z, the TCP 1.3 cm above the box's centre, so
  // its top is 6 cm behind the TCP.
  const Transform X_TO = MakeTransform(Vec3(0, 0, 0.013),
                                       Quat(Eigen::AngleAxisd(M_PI, Vec3::UnitX())));
  EXPECT_NEAR(ReleaseRetreat(*robot, box, X_TO), hull_front + 0.06 + kReleaseClearance, 1e-9);
  // Drawn 2 cm deeper into the hand, it needs 2 cm more.
  const Transform X_TO_deeper = MakeTransform(Vec3(0, 0, -0.007), Quat(X_TO.linear()));
  EXPECT_NEAR(ReleaseRetreat(*robot, box, X_TO_deeper),
              ReleaseRetreat(*robot, box, X_TO) + 0.02, 1e-9);
}

TEST_F(ReleaseRetreatTest, IsZeroForAnObjectAlreadyAheadOfTheHand) {
  const RobotModelPtr robot = testing::ComposeRobot("iiwa14", "reflex");
  ObjectShape cylinder;
  cylinder.kind = ShapeKind::kCylinder;
  cylinder.half_size = Vec3(0.03, 0.03, 0.05);
  // Its nearest point 1 m ahead of the TCP.
  const Transform X_TO = MakeTransform(Vec3(0, 0, 1.05), Quat::Identity());
  EXPECT_EQ(ReleaseRetreat(*robot, cylinder, X_TO), 0.0);
}

}  // namespace
}  // namespace jist
