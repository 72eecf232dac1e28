// SDA10F kinematics: for both arms, MuJoCo's flange pose equals a chain of transforms built
// independently from the published joint table (ros-industrial motoman_sda10f_support, current
// frames), including the shared torso joint; limits match the table; the home pose is sensible.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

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
  double axis_z;  ///< the joint axis is (0, 0, axis_z) in the child frame
};

// The published chain of one arm, torso_link_b1 -> link_7_t; reflect = +1 left, -1 right.
std::vector<UrdfJoint> ArmTable(double reflect) {
  return {
      {{0.100, reflect * 0.265, 0}, {M_PI / 2, 0, reflect > 0 ? 0.0 : -M_PI}, -reflect},  // 1_s
      {{0, 0, 0}, {-M_PI / 2, 0, 0}, -reflect},                                           // 2_l
      {{0, 0.360, 0}, {M_PI / 2, 0, 0}, -reflect},                                        // 3_e
      {{0, 0, 0}, {-M_PI / 2, 0, 0}, reflect},                                            // 4_u
      {{0, 0.360, 0}, {M_PI / 2, 0, 0}, reflect},                                         // 5_r
      {{0, 0, 0}, {-M_PI / 2, 0, 0}, reflect},                                            // 6_b
      {{0, 0.155, 0}, {-M_PI / 2, 0, 0}, -reflect},                                       // 7_t
  };
}

Transform Origin(const Vec3& xyz, const Vec3& rpy) {
  Transform X = Transform::Identity();
  X.translation() = xyz;
  X.linear() = RotationFromRpy(rpy.x(), rpy.y(), rpy.z());
  return X;
}

// base_link (world) -> torso_base_link (z 1.2) -> torso_joint_b1 (z) -> arm -> link_tool0.
Transform FlangeFromTable(const std::string& arm, double torso, const VecX& q) {
  const double reflect = arm == "left" ? 1.0 : -1.0;
  Transform X = Origin(Vec3(0, 0, 1.2), Vec3::Zero());
  X = X * Eigen::AngleAxisd(torso, Vec3::UnitZ());
  const std::vector<UrdfJoint> table = ArmTable(reflect);
  for (int i = 0; i < 7; ++i) {
    X = X * Origin(table[i].xyz, table[i].rpy) *
        Eigen::AngleAxisd(q[i] * table[i].axis_z, Vec3::UnitZ());
  }
  return X * Origin(Vec3::Zero(), Vec3(0, 0, M_PI));  // joint_tool0
}

int TorsoQposAdr(const RobotModel& model) {
  const int j = mj_name2id(model.mj(), mjOBJ_JOINT, "torso_joint_b1");
  return j < 0 ? -1 : model.mj()->jnt_qposadr[j];
}

class Sda10fKinematics : public testing::MujocoTest,
                         public ::testing::WithParamInterface<std::string> {};

TEST_P(Sda10fKinematics, FlangeMatchesThePublishedTable) {
  const std::string arm = GetParam();
  const RobotModelPtr model = testing::ComposeRobot("sda10f", "vacuum", arm);
  ASSERT_EQ(model->arm(), arm);
  ASSERT_EQ(model->num_joints(), 7);
  const int torso_adr = TorsoQposAdr(*model);
  ASSERT_GE(torso_adr, 0);
  Workspace ws(*model);
  Rng rng(arm == "left" ? 11 : 12);
  for (int trial = 0; trial < 51; ++trial) {
    VecX q(7);
    for (int i = 0; i < 7; ++i) q[i] = rng.Uniform(model->lower()[i], model->upper()[i]);
    double torso = 0.0;
    if (trial == 0) {
      q.setZero();
    } else if (trial % 2 == 0) {
      torso = rng.Uniform(-2.96706, 2.96706);  // the shared torso, not a planning joint
    }
    ws.data->qpos[torso_adr] = torso;
    UpdateKinematics(*model, ws, q);
    const Transform X_mj = SitePose(ws, model->flange_site());
    const Transform X_table = FlangeFromTable(arm, torso, q);
    EXPECT_LT((X_mj.translation() - X_table.translation()).norm(), 1e-3) << "trial " << trial;
    EXPECT_LT(RotationAngle(X_mj.linear(), X_table.linear()), 1e-3) << "trial " << trial;
  }
}

TEST_P(Sda10fKinematics, ArmsStickOutSidewaysAtZero) {
  // Published FK check values: flange at (0.1, +-1.14, 1.2), z along +-y.
  const std::string arm = GetParam();
  const double reflect = arm == "left" ? 1.0 : -1.0;
  const RobotModelPtr model = testing::ComposeRobot("sda10f", "vacuum", arm);
  Workspace ws(*model);
  ws.data->qpos[TorsoQposAdr(*model)] = 0.0;
  UpdateKinematics(*model, ws, VecX::Zero(7));
  const Transform X = SitePose(ws, model->flange_site());
  EXPECT_NEAR((X.translation() - Vec3(0.1, reflect * 1.14, 1.2)).norm(), 0.0, 1e-6)
      << X.translation().transpose();
  EXPECT_NEAR((X.linear().col(2) - Vec3(0, reflect, 0)).norm(), 0.0, 1e-6)
      << X.linear().col(2).transpose();
}

TEST_P(Sda10fKinematics, LimitsMatchThePublishedTable) {
  const std::string arm = GetParam();
  const RobotModelPtr model = testing::ComposeRobot("sda10f", "vacuum", arm);
  ASSERT_EQ(model->num_joints(), 7);
  const char* kSuffix[7] = {"1_s", "2_l", "3_e", "4_u", "5_r", "6_b", "7_t"};
  const double kLimit[7] = {M_PI, 1.91986, 2.96706, 2.35619, M_PI, 1.91986, M_PI};
  const double kVelocity[7] = {2.96706, 2.96706, 2.96706, 2.96706, 3.49066, 3.49066, 6.98132};
  for (int i = 0; i < 7; ++i) {
    EXPECT_EQ(model->joint_names()[i], "arm_" + arm + "_joint_" + kSuffix[i]);
    EXPECT_NEAR(model->upper()[i], kLimit[i], 1e-12) << i;
    EXPECT_NEAR(model->lower()[i], -kLimit[i], 1e-12) << i;
    EXPECT_DOUBLE_EQ(model->max_velocity()[i], kVelocity[i]) << i;
    EXPECT_GT(model->max_acceleration()[i], 0.0) << i;
  }
  const mjModel* m = model->mj();
  const int torso = mj_name2id(m, mjOBJ_JOINT, "torso_joint_b1");
  ASSERT_GE(torso, 0);
  EXPECT_EQ(m->jnt_type[torso], mjJNT_HINGE);
  EXPECT_DOUBLE_EQ(m->jnt_range[2 * torso], -2.96706);
  EXPECT_DOUBLE_EQ(m->jnt_range[2 * torso + 1], 2.96706);
  EXPECT_DOUBLE_EQ(m->jnt_user[torso * m->nuser_jnt], 2.26893);
  int hinges = 0;
  for (int j = 0; j < m->njnt; ++j) hinges += m->jnt_type[j] == mjJNT_HINGE;
  EXPECT_EQ(hinges, 15);  // torso + 2 x 7; the mimic joint torso_joint_b2 is left out
  EXPECT_LT(mj_name2id(m, mjOBJ_JOINT, "torso_joint_b2"), 0);
}

TEST_P(Sda10fKinematics, HomeIsInFrontAtWorkingHeightAndFreeOfSelfCollision) {
  const std::string arm = GetParam();
  const double reflect = arm == "left" ? 1.0 : -1.0;
  const RobotModelPtr model = testing::ComposeRobot("sda10f", "vacuum", arm);
  const mjModel* m = model->mj();
  MjDataPtr d(mj_makeData(m));
  mj_resetDataKeyframe(m, d.get(), mj_name2id(m, mjOBJ_KEY, "home"));
  mj_forward(m, d.get());
  const int floor = mj_name2id(m, mjOBJ_GEOM, "floor");
  for (int c = 0; c < d->ncon; ++c) {
    const mjContact& con = d->contact[c];
    if (con.geom1 == floor || con.geom2 == floor) continue;
    EXPECT_GE(con.dist, 0.0) << "home: "
                             << mj_id2name(m, mjOBJ_BODY, m->geom_bodyid[con.geom1]) << " vs "
                             << mj_id2name(m, mjOBJ_BODY, m->geom_bodyid[con.geom2]);
  }
  const VecX q = model->ArmConfiguration(Eigen::Map<const VecX>(d->qpos, m->nq));
  EXPECT_TRUE(model->WithinLimits(q));
  EXPECT_DOUBLE_EQ(d->qpos[TorsoQposAdr(*model)], 0.0);
  const Transform X = TransformFromPosMat(d->site_xpos + 3 * model->flange_site(),
                                          d->site_xmat + 9 * model->flange_site());
  EXPECT_GT(X.translation().x(), 0.4);                    // in front of the robot
  EXPECT_GT(reflect * X.translation().y(), 0.1);          // on its own side
  EXPECT_NEAR(X.translation().z(), 1.05, 0.1);            // working height
  EXPECT_LT(X.linear().col(2).z(), -0.5);                 // pointing down ...
  EXPECT_GT(X.linear().col(2).x(), 0.3);                  // ... and forward
  std::printf("[ sda10f   ] home %s flange at (%.4f, %.4f, %.4f), z axis (%.3f, %.3f, %.3f)\n",
              arm.c_str(), X.translation().x(), X.translation().y(), X.translation().z(),
              X.linear()(0, 2), X.linear()(1, 2), X.linear()(2, 2));
  // The home pose agrees with the independent chain too.
  EXPECT_LT((X.translation() - FlangeFromTable(arm, 0.0, q).translation()).norm(), 1e-3);
}

TEST_P(Sda10fKinematics, ServosHoldHomeUnderGravity) {
  // No feed-forward: the position servos alone hold both arms within 1.5 cm at the flange.
  const std::string arm = GetParam();
  const RobotModelPtr model = testing::ComposeRobot("sda10f", "vacuum", arm);
  const mjModel* m = model->mj();
  MjDataPtr d(mj_makeData(m));
  mj_resetDataKeyframe(m, d.get(), mj_name2id(m, mjOBJ_KEY, "home"));
  mj_forward(m, d.get());
  const int sites[2] = {mj_name2id(m, mjOBJ_SITE, "flange"),
                        mj_name2id(m, mjOBJ_SITE, arm == "left" ? "right_flange" : "left_flange")};
  ASSERT_GE(sites[0], 0);
  ASSERT_GE(sites[1], 0);
  Vec3 p0[2];
  for (int k = 0; k < 2; ++k) p0[k] = Eigen::Map<const Vec3>(d->site_xpos + 3 * sites[k]);
  double worst[2] = {0, 0};
  while (d->time < 3.0) {
    mj_step(m, d.get());
    for (int k = 0; k < 2; ++k) {
      const double e = (Eigen::Map<const Vec3>(d->site_xpos + 3 * sites[k]) - p0[k]).norm();
      worst[k] = std::max(worst[k], e);
    }
  }
  EXPECT_TRUE(DataWarnings(d.get()).empty());
  EXPECT_LT(worst[0], 0.015) << "planning arm";
  EXPECT_LT(worst[1], 0.015) << "other arm";
  double speed = 0;
  for (int i = 0; i < m->nv; ++i) speed = std::max(speed, std::abs(d->qvel[i]));
  EXPECT_LT(speed, 1e-3) << "settled";
  std::printf("[ sda10f   ] %s arm: worst flange sag %.2f mm (other arm %.2f mm)\n", arm.c_str(),
              1e3 * worst[0], 1e3 * worst[1]);
}

INSTANTIATE_TEST_SUITE_P(Arms, Sda10fKinematics, ::testing::Values("left", "right"),
                         [](const auto& info) { return info.param; });

}  // namespace
}  // namespace jist
