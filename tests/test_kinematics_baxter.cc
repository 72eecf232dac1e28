// Baxter kinematics: for both arms MuJoCo's flange pose equals a chain of transforms built
// independently from the published joint table (Rethink's baxter.urdf origins), the published
// zero-pose check value holds, limits match the table, the home (untuck) pose is free of
// self-collision, and the servos hold the arm under gravity without feed-forward.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "common/pose.h"
#include "common/rng.h"
#include "kinematics/forward.h"
#include "support/test_support.h"

namespace jist {
namespace {

struct UrdfOrigin {
  Vec3 xyz;
  Vec3 rpy;
};

constexpr double kHalfPi = M_PI / 2;

// torso -> <arm>_arm_mount (fixed); the left mount mirrors y and the yaw.
UrdfOrigin MountOrigin(const std::string& arm) {
  const double s = arm == "right" ? -1.0 : 1.0;
  return {{0.024645, s * 0.219645, 0.118588}, {0, 0, s * 0.7854}};
}

// s0 s1 e0 e1 w0 w1 w2: origin of each joint in its parent link; every axis is local z.
const UrdfOrigin kArmTable[7] = {
    {{0.055695, 0, 0.011038}, {0, 0, 0}},          {{0.069, 0, 0.27035}, {-kHalfPi, 0, 0}},
    {{0.102, 0, 0}, {kHalfPi, 0, kHalfPi}},        {{0.069, 0, 0.26242}, {-kHalfPi, -kHalfPi, 0}},
    {{0.10359, 0, 0}, {kHalfPi, 0, kHalfPi}},      {{0.01, 0, 0.2707}, {-kHalfPi, -kHalfPi, 0}},
    {{0.115975, 0, 0}, {kHalfPi, 0, kHalfPi}}};
const Vec3 kHandOffset(0, 0, 0.11355);  // wrist -> hand (the tool flange), fixed

const char* kJointSuffix[7] = {"s0", "s1", "e0", "e1", "w0", "w1", "w2"};
const double kLower[7] = {-1.70168, -2.147, -3.05418, -0.05, -3.059, -1.5708, -3.059};
const double kUpper[7] = {1.70168, 1.047, 3.05418, 2.618, 3.059, 2.094, 3.059};
const double kVelocity[7] = {1.5, 1.5, 1.5, 1.5, 4.0, 4.0, 4.0};
// baxter_tools tuck_arms.py "untuck", joint order s0 s1 e0 e1 w0 w1 w2.
const double kUntuckRight[7] = {0.08, -1.0, 1.19, 1.94, -0.67, 1.03, 0.50};
const double kUntuckLeft[7] = {-0.08, -1.0, -1.19, 1.94, 0.67, 1.03, -0.50};

// URDF origin: translate by xyz, then rotate by the fixed-axis rpy R = Rz(y) Ry(p) Rx(r).
Transform OriginTransform(const UrdfOrigin& o) {
  Transform X = Transform::Identity();
  X.translation() = o.xyz;
  X.linear() = (Eigen::AngleAxisd(o.rpy.z(), Vec3::UnitZ()) *
                Eigen::AngleAxisd(o.rpy.y(), Vec3::UnitY()) *
                Eigen::AngleAxisd(o.rpy.x(), Vec3::UnitX()))
                   .toRotationMatrix();
  return X;
}

// Pose of <arm>_hand in the torso (= robot base = world) frame.
Transform FlangeFromTable(const std::string& arm, const VecX& q) {
  Transform X = OriginTransform(MountOrigin(arm));
  for (int i = 0; i < 7; ++i) {
    X = X * OriginTransform(kArmTable[i]) * Eigen::AngleAxisd(q[i], Vec3::UnitZ());
  }
  Transform hand = Transform::Identity();
  hand.translation() = kHandOffset;
  return X * hand;
}

int JointId(const mjModel* m, const std::string& name) {
  return mj_name2id(m, mjOBJ_JOINT, name.c_str());
}

// Control that holds the current qpos: position servos at their joint's value, the rest 0.
void SetHoldCtrl(const mjModel* m, mjData* d) {
  for (int a = 0; a < m->nu; ++a) {
    d->ctrl[a] = 0;
    const bool servo = m->actuator_biastype[a] == mjBIAS_AFFINE &&
                       m->actuator_biasprm[a * mjNBIAS + 1] != 0;
    if (servo && m->actuator_trntype[a] == mjTRN_JOINT) {
      d->ctrl[a] = d->qpos[m->jnt_qposadr[m->actuator_trnid[2 * a]]];
    }
  }
}

class BaxterKinematics : public testing::MujocoTest,
                         public ::testing::WithParamInterface<std::string> {};

TEST_P(BaxterKinematics, FlangeMatchesThePublishedTable) {
  const std::string arm = GetParam();
  const RobotModelPtr model = testing::ComposeRobot("baxter", "vacuum", arm);
  ASSERT_EQ(model->arm(), arm);
  ASSERT_EQ(model->num_joints(), 7);
  Workspace ws(*model);
  Rng rng(arm == "right" ? 11 : 12);
  for (int trial = 0; trial <= 50; ++trial) {
    VecX q(7);
    for (int i = 0; i < 7; ++i) q[i] = rng.Uniform(model->lower()[i], model->upper()[i]);
    if (trial == 0) q.setZero();
    UpdateKinematics(*model, ws, q);
    const Transform X_mj = SitePose(ws, model->flange_site());
    const Transform X_table = FlangeFromTable(arm, q);
    EXPECT_LT((X_mj.translation() - X_table.translation()).norm(), 1e-3)
        << arm << " trial " << trial;
    EXPECT_LT(RotationAngle(X_mj.linear(), X_table.linear()), 1e-3) << arm << " trial " << trial;
  }
}

TEST_P(BaxterKinematics, ZeroPoseHandIsAtThePublishedCheckValue) {
  const std::string arm = GetParam();
  const RobotModelPtr model = testing::ComposeRobot("baxter", "vacuum", arm);
  Workspace ws(*model);
  UpdateKinematics(*model, ws, VecX::Zero(7));
  const Vec3 p = SitePose(ws, model->flange_site()).translation();
  const double s = arm == "right" ? -1.0 : 1.0;
  EXPECT_NEAR(p.x(), 0.7975, 1e-3);
  EXPECT_NEAR(p.y(), s * 0.9925, 1e-3);
  EXPECT_NEAR(p.z(), 0.321, 1e-3);
  // The table chain gives the same check value (guards the table in this test too).
  const Vec3 p_table = FlangeFromTable(arm, VecX::Zero(7)).translation();
  EXPECT_LT((p_table - Vec3(0.7975, s * 0.9925, 0.321)).norm(), 1.5e-3);
}

TEST_P(BaxterKinematics, LimitsMatchThePublishedTable) {
  const std::string arm = GetParam();
  const RobotModelPtr model = testing::ComposeRobot("baxter", "vacuum", arm);
  ASSERT_EQ(model->num_joints(), 7);
  for (int i = 0; i < 7; ++i) {
    EXPECT_EQ(model->joint_names()[i], arm + "_" + kJointSuffix[i]);
    EXPECT_DOUBLE_EQ(model->lower()[i], kLower[i]) << model->joint_names()[i];
    EXPECT_DOUBLE_EQ(model->upper()[i], kUpper[i]) << model->joint_names()[i];
    EXPECT_DOUBLE_EQ(model->max_velocity()[i], kVelocity[i]) << model->joint_names()[i];
    EXPECT_GT(model->max_acceleration()[i], 0.0) << model->joint_names()[i];
  }
  // Both arms are in the model: 14 arm hinges with the same limits, the head has no joint.
  const mjModel* m = model->mj();
  int hinges = 0;
  for (int j = 0; j < m->njnt; ++j) hinges += m->jnt_type[j] == mjJNT_HINGE;
  EXPECT_EQ(hinges, 14);
  for (const std::string side : {"right", "left"}) {
    for (int i = 0; i < 7; ++i) {
      const std::string name = side + "_" + kJointSuffix[i];
      const int j = JointId(m, name);
      ASSERT_GE(j, 0) << name;
      EXPECT_EQ(m->jnt_type[j], mjJNT_HINGE) << name;
      EXPECT_DOUBLE_EQ(m->jnt_range[2 * j], kLower[i]) << name;
      EXPECT_DOUBLE_EQ(m->jnt_range[2 * j + 1], kUpper[i]) << name;
      EXPECT_DOUBLE_EQ(m->jnt_user[j * m->nuser_jnt], kVelocity[i]) << name;
      EXPECT_DOUBLE_EQ(m->dof_damping[m->jnt_dofadr[j]], 0.7) << name;  // published
    }
  }
}

TEST_P(BaxterKinematics, ActuatorsCarryThePublishedEfforts) {
  const std::string arm = GetParam();
  const RobotModelPtr model = testing::ComposeRobot("baxter", "vacuum", arm);
  const mjModel* m = model->mj();
  const double kEffort[7] = {50, 100, 50, 50, 15, 15, 15};
  for (const std::string side : {"right", "left"}) {
    for (int i = 0; i < 7; ++i) {
      const std::string joint = side + "_" + kJointSuffix[i];
      for (const char* kind : {"_pos", "_vel"}) {
        const std::string name = joint + kind;
        const int a = mj_name2id(m, mjOBJ_ACTUATOR, name.c_str());
        ASSERT_GE(a, 0) << name;
        EXPECT_EQ(m->actuator_trnid[2 * a], JointId(m, joint)) << name;
        EXPECT_TRUE(m->actuator_forcelimited[a]) << name;
        EXPECT_DOUBLE_EQ(m->actuator_forcerange[2 * a], -kEffort[i]) << name;
        EXPECT_DOUBLE_EQ(m->actuator_forcerange[2 * a + 1], kEffort[i]) << name;
        const bool position = std::string(kind) == "_pos";
        EXPECT_DOUBLE_EQ(m->actuator_ctrlrange[2 * a], position ? kLower[i] : -kVelocity[i])
            << name;
        EXPECT_DOUBLE_EQ(m->actuator_ctrlrange[2 * a + 1], position ? kUpper[i] : kVelocity[i])
            << name;
      }
    }
  }
}

TEST_P(BaxterKinematics, HomeIsTheUntuckPoseAndFreeOfSelfCollision) {
  const std::string arm = GetParam();
  const RobotModelPtr model = testing::ComposeRobot("baxter", "vacuum", arm);
  const mjModel* m = model->mj();
  const VecX home = model->KeyframeQpos("home");
  for (int i = 0; i < 7; ++i) {
    EXPECT_DOUBLE_EQ(home[m->jnt_qposadr[JointId(m, std::string("right_") + kJointSuffix[i])]],
                     kUntuckRight[i]);
    EXPECT_DOUBLE_EQ(home[m->jnt_qposadr[JointId(m, std::string("left_") + kJointSuffix[i])]],
                     kUntuckLeft[i]);
  }
  MjDataPtr d(mj_makeData(m));
  mj_resetDataKeyframe(m, d.get(), mj_name2id(m, mjOBJ_KEY, "home"));
  mj_forward(m, d.get());
  const int floor = mj_name2id(m, mjOBJ_GEOM, "floor");
  ASSERT_GE(floor, 0);
  int penetrating = 0;
  for (int c = 0; c < d->ncon; ++c) {
    const mjContact& contact = d->contact[c];
    if (contact.geom1 == floor || contact.geom2 == floor || contact.dist >= 0) continue;
    ++penetrating;
    ADD_FAILURE() << "home: bodies "
                  << mj_id2name(m, mjOBJ_BODY, m->geom_bodyid[contact.geom1]) << " and "
                  << mj_id2name(m, mjOBJ_BODY, m->geom_bodyid[contact.geom2])
                  << " penetrate by " << -contact.dist;
  }
  EXPECT_EQ(penetrating, 0);
  // The untucked hands are in front of the robot, apart, above the pedestal.
  const Vec3 p = SitePose(Workspace(*model), model->flange_site()).translation();
  EXPECT_GT(p.x(), 0.4);
  EXPECT_LT(arm == "right" ? p.y() : -p.y(), -0.1);
  EXPECT_GT(p.z(), -0.2);
}

// The servos alone (no gravity feed-forward) hold the arm: from the home pose and from the
// outstretched q = 0 (the largest gravity torques), the flange settles within 1.5 cm of its
// commanded pose, without instability.
TEST_P(BaxterKinematics, ServosHoldTheArmUnderGravity) {
  const std::string arm = GetParam();
  const RobotModelPtr model = testing::ComposeRobot("baxter", "vacuum", arm);
  const mjModel* m = model->mj();
  for (const bool outstretched : {false, true}) {
    MjDataPtr d(mj_makeData(m));
    mj_resetDataKeyframe(m, d.get(), mj_name2id(m, mjOBJ_KEY, "home"));
    if (outstretched) {
      for (const std::string side : {"right", "left"}) {
        for (const char* suffix : kJointSuffix) {
          d->qpos[m->jnt_qposadr[JointId(m, side + "_" + suffix)]] = 0;
        }
      }
    }
    mj_forward(m, d.get());
    SetHoldCtrl(m, d.get());
    const int site = model->flange_site();
    const Vec3 target(d->site_xpos[3 * site], d->site_xpos[3 * site + 1],
                      d->site_xpos[3 * site + 2]);
    for (int step = 0; step < 1500; ++step) mj_step(m, d.get());  // 3 s
    const Vec3 held(d->site_xpos[3 * site], d->site_xpos[3 * site + 1],
                    d->site_xpos[3 * site + 2]);
    const double sag = (held - target).norm();
    EXPECT_LT(sag, 0.015) << arm << (outstretched ? " outstretched" : " home");
    double speed = 0;
    for (int i = 0; i < model->num_joints(); ++i) {
      speed = std::max(speed, std::abs(d->qvel[model->dof_adr()[i]]));
    }
    EXPECT_LT(speed, 1e-3) << arm << (outstretched ? " outstretched" : " home");
    EXPECT_TRUE(DataWarnings(d.get()).empty()) << DataWarnings(d.get()).front();
    std::printf("[ info ] %s arm, %s: flange sag %.2f mm\n", arm.c_str(),
                outstretched ? "outstretched" : "home", 1000 * sag);
  }
}

INSTANTIATE_TEST_SUITE_P(Arms, BaxterKinematics, ::testing::Values("right", "left"),
                         [](const auto& info) { return info.param; });

}  // namespace
}  // namespace jist
