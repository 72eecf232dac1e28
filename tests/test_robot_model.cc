// Properties every composed robot + end effector must have: MuJoCo's Jacobians equal finite
// differences of its forward kinematics, the home pose is free of self-collision, the planning
// group and the hull points are what DISP and the planner expect.
#include <algorithm>
#include <cmath>

#include <gtest/gtest.h>

#include "common/rng.h"
#include "kinematics/disp.h"
#include "kinematics/forward.h"
#include "kinematics/steering.h"
#include "model/catalog.h"
#include "model/compose.h"
#include "support/test_support.h"

namespace jist {
namespace {

struct Combo {
  std::string robot, gripper, arm;
};
void PrintTo(const Combo& c, std::ostream* os) { *os << c.robot << "+" << c.gripper << "/" << c.arm; }

std::vector<Combo> AllCombos() {
  std::vector<Combo> out;
  for (const auto& r : RobotCatalog()) {
    for (const auto& g : GripperCatalog()) {
      for (const std::string& arm : RobotArms(r.id)) out.push_back({r.id, g.id, arm});
    }
  }
  return out;
}

class EveryModel : public testing::MujocoTest, public ::testing::WithParamInterface<Combo> {
 protected:
  RobotModelPtr Model() const {
    return testing::ComposeRobot(GetParam().robot, GetParam().gripper, GetParam().arm);
  }
};

TEST_P(EveryModel, JacobianEqualsFiniteDifferencesOfForwardKinematics) {
  const RobotModelPtr model = Model();
  Workspace ws(*model);
  Rng rng(11);
  const int n = model->num_joints();
  const double h = 1e-6;
  for (int trial = 0; trial < 10; ++trial) {
    const VecX q = RandomConfiguration(*model, rng);
    UpdateKinematicsAndJacobians(*model, ws, q);
    ArmJacobian J;
    SiteJacobian(*model, ws, model->tcp_site(), J);
    const Transform X0 = TcpPose(*model, ws);
    for (int i = 0; i < n; ++i) {
      VecX qh = q;
      qh[i] += h;
      const Transform X1 = TcpPoseAt(*model, ws, qh);
      const Eigen::Matrix<double, 6, 1> fd = PoseError(X0, X1) / h;
      EXPECT_LT((fd - J.col(i)).norm(), 1e-4) << "joint " << i << " trial " << trial << "\n"
                                               << fd.transpose() << "\n"
                                               << J.col(i).transpose();
    }
  }
}

TEST_P(EveryModel, TcpJacobianFromTheJointAxesEqualsMujocosJacSite) {
  const RobotModelPtr model = Model();
  Workspace ws(*model);
  Rng rng(12);
  ArmJacobian reference, J(6, model->num_joints());
  for (int trial = 0; trial < 20; ++trial) {
    const VecX q = RandomConfiguration(*model, rng);
    UpdateKinematicsAndJacobians(*model, ws, q);
    SiteJacobian(*model, ws, model->tcp_site(), reference);
    UpdateKinematics(*model, ws, RandomConfiguration(*model, rng));  // somewhere else first
    UpdateKinematics(*model, ws, q, Frames::kTcp);
    TcpJacobian(*model, ws, J);
    EXPECT_LT((J - reference).cwiseAbs().maxCoeff(), 1e-12) << "trial " << trial;
  }
}

TEST_P(EveryModel, HomeIsFreeOfSelfCollision) {
  const RobotModelPtr model = Model();
  const mjModel* m = model->mj();
  MjDataPtr d(mj_makeData(m));
  mj_resetDataKeyframe(m, d.get(), mj_name2id(m, mjOBJ_KEY, "home"));
  mj_forward(m, d.get());
  const int floor = mj_name2id(m, mjOBJ_GEOM, "floor");
  for (int c = 0; c < d->ncon; ++c) {
    const mjContact& con = d->contact[c];
    if (con.geom1 == floor || con.geom2 == floor) continue;
    EXPECT_GE(con.dist, 0) << "home: " << mj_id2name(m, mjOBJ_BODY, m->geom_bodyid[con.geom1])
                           << " touches " << mj_id2name(m, mjOBJ_BODY, m->geom_bodyid[con.geom2]);
  }
}

TEST_P(EveryModel, HomeIsWithinLimitsAndAboveTheFloor) {
  const RobotModelPtr model = Model();
  const VecX home = model->ArmConfiguration(model->KeyframeQpos("home"));
  EXPECT_TRUE(model->WithinLimits(home));
  Workspace ws(*model);
  const Transform X_WT = TcpPoseAt(*model, ws, home);
  const mjModel* m = model->mj();
  const int floor = mj_name2id(m, mjOBJ_GEOM, "floor");
  ASSERT_GE(floor, 0);
  EXPECT_GT(X_WT.translation().z(), ws.data->geom_xpos[3 * floor + 2] + 0.3)
      << "the tool should be well above the floor at home";
}

TEST_P(EveryModel, PlanningGroupIsOneArm) {
  const RobotModelPtr model = Model();
  EXPECT_EQ(model->num_joints(), 7);
  EXPECT_EQ(model->arm(), GetParam().arm);
  for (int i = 0; i < model->num_joints(); ++i) {
    EXPECT_LT(model->lower()[i], model->upper()[i]);
    EXPECT_GT(model->max_velocity()[i], 0);
    EXPECT_GT(model->max_acceleration()[i], 0);
  }
  // The end effector moves with the arm; the world does not.
  EXPECT_TRUE(model->BodyMovesWithArm(model->gripper_mount_body()));
  EXPECT_FALSE(model->BodyMovesWithArm(0));
}

TEST_P(EveryModel, HullPointsSpanTheEndEffector) {
  const RobotModelPtr model = Model();
  const Eigen::Matrix3Xd& hull = model->hull_points_tcp();
  ASSERT_GE(hull.cols(), 4);
  // The hull must span 3-D for DISP to be a metric: its points are not coplanar.
  Eigen::Matrix3Xd centred = hull.colwise() - hull.rowwise().mean();
  Eigen::JacobiSVD<Eigen::Matrix3Xd> svd(centred);
  EXPECT_GT(svd.singularValues()[2], 1e-3);
  // Every collision geom of the end effector lies inside the hull's bounding box (open hand).
  const mjModel* m = model->mj();
  Workspace ws(*model);
  const VecX home = model->ArmConfiguration(model->KeyframeQpos("home"));
  const Transform X_TW = TcpPoseAt(*model, ws, home).inverse();
  const Vec3 lo = hull.rowwise().minCoeff();
  const Vec3 hi = hull.rowwise().maxCoeff();
  for (int g = 0; g < m->ngeom; ++g) {
    if (!model->BodyIsGripper(m->geom_bodyid[g]) || m->geom_contype[g] == 0) continue;
    const Vec3 p_T = X_TW * Vec3(ws.data->geom_xpos[3 * g], ws.data->geom_xpos[3 * g + 1],
                                 ws.data->geom_xpos[3 * g + 2]);
    EXPECT_TRUE((p_T.array() >= lo.array() - 1e-9).all() && (p_T.array() <= hi.array() + 1e-9).all())
        << "geom " << g << " centre " << p_T.transpose() << " outside the hull box";
  }
}

INSTANTIATE_TEST_SUITE_P(Models, EveryModel, ::testing::ValuesIn(AllCombos()),
                         [](const auto& info) {
                           return info.param.robot + "_" + info.param.gripper + "_" +
                                  info.param.arm;
                         });

TEST(Disp, IsAMetricAndBoundsPointTravel) {
  const RobotModelPtr model = testing::ComposeRobot("iiwa14", "reflex");
  const Eigen::Matrix3Xd& hull = model->hull_points_tcp();
  Rng rng(3);
  auto random_pose = [&] {
    Quat q(rng.Normal(), rng.Normal(), rng.Normal(), rng.Normal());
    return MakeTransform(Vec3(rng.Uniform(-1, 1), rng.Uniform(-1, 1), rng.Uniform(0, 1)), q);
  };
  for (int i = 0; i < 200; ++i) {
    const Transform a = random_pose(), b = random_pose(), c = random_pose();
    const double ab = Disp(hull, a, b), ba = Disp(hull, b, a);
    EXPECT_NEAR(ab, ba, 1e-12);
    EXPECT_LE(ab, Disp(hull, a, c) + Disp(hull, c, b) + 1e-12);
    EXPECT_NEAR(Disp(hull, a, a), 0.0, 1e-12);
    EXPECT_GT(ab, 0.0);
    // Any point of the hull (a convex combination of its vertices) moves at most DISP, and
    // the TCP is inside the hull.
    Eigen::VectorXd w = Eigen::VectorXd::NullaryExpr(hull.cols(), [&] { return rng.Uniform01(); });
    w /= w.sum();
    const Vec3 p = hull * w;
    EXPECT_LE(((a * p) - (b * p)).norm(), ab + 1e-12);
    EXPECT_LE((a.translation() - b.translation()).norm(), ab + 1e-12);
    // The stacked form agrees.
    std::vector<double> sa(3 * hull.cols()), sb(3 * hull.cols());
    StackHullPoints(hull, a, sa.data());
    StackHullPoints(hull, b, sb.data());
    EXPECT_NEAR(DispStacked(sa.data(), sb.data(), static_cast<int>(hull.cols())), ab, 1e-12);
  }
}

}  // namespace
}  // namespace jist

namespace jist {
namespace {

TEST_P(EveryModel, SubtreeKinematicsEqualsMujocoKinematics) {
  const RobotModelPtr model = Model();
  ASSERT_GT(model->moving_body_end(), model->moving_body_begin());
  Workspace ws(*model);
  MjDataPtr full(mj_makeData(model->kinematics_mj()));
  Rng rng(31);
  const mjModel* m = model->kinematics_mj();
  for (int trial = 0; trial < 20; ++trial) {
    const VecX q = RandomConfiguration(*model, rng);
    UpdateKinematics(*model, ws, q);  // the subtree only
    mju_copy(full->qpos, ws.data->qpos, m->nq);
    mj_kinematics(m, full.get());     // everything
    for (int i = 0; i < 3 * m->nbody; ++i) ASSERT_EQ(ws.data->xpos[i], full->xpos[i]);
    for (int i = 0; i < 9 * m->nbody; ++i) ASSERT_EQ(ws.data->xmat[i], full->xmat[i]);
    for (int i = 0; i < 3 * m->ngeom; ++i) ASSERT_EQ(ws.data->geom_xpos[i], full->geom_xpos[i]);
    for (int i = 0; i < 9 * m->ngeom; ++i) ASSERT_EQ(ws.data->geom_xmat[i], full->geom_xmat[i]);
    for (int i = 0; i < 3 * m->nsite; ++i) ASSERT_EQ(ws.data->site_xpos[i], full->site_xpos[i]);
    for (int i = 0; i < 3 * m->njnt; ++i) ASSERT_EQ(ws.data->xanchor[i], full->xanchor[i]);
  }
  // A joint outside the arm written into the workspace (the SDA10F's torso) is noticed: the
  // next update is a full one.
  if (model->robot_id() == "sda10f") {
    const int torso = mj_name2id(m, mjOBJ_JOINT, "torso_joint_b1");
    ws.data->qpos[m->jnt_qposadr[torso]] = 0.3;
    const VecX q = RandomConfiguration(*model, rng);
    UpdateKinematics(*model, ws, q);
    mju_copy(full->qpos, ws.data->qpos, m->nq);
    mj_kinematics(m, full.get());
    for (int i = 0; i < 3 * m->nsite; ++i) ASSERT_EQ(ws.data->site_xpos[i], full->site_xpos[i]);
  }
}

// The hot loops' updates come from the folded ArmChain: what each computes equals MuJoCo's to
// rounding, from a workspace left at another configuration.
TEST_P(EveryModel, PartialKinematicsEqualMujocoKinematicsToRounding) {
  const RobotModelPtr model = Model();
  Workspace ws(*model);
  MjDataPtr full(mj_makeData(model->kinematics_mj()));
  Rng rng(32);
  const mjModel* m = model->kinematics_mj();
  const int tcp = model->tcp_site();
  auto near = [](const mjtNum* a, const mjtNum* b, int n) {
    double worst = 0;
    for (int i = 0; i < n; ++i) worst = std::max(worst, std::abs(a[i] - b[i]));
    return worst;
  };
  constexpr double kRounding = 1e-12;
  for (int trial = 0; trial < 20; ++trial) {
    UpdateKinematics(*model, ws, RandomConfiguration(*model, rng));
    const VecX q = RandomConfiguration(*model, rng);
    mju_copy(full->qpos, ws.data->qpos, m->nq);
    model->SetArmConfiguration(q, full->qpos);
    mj_kinematics(m, full.get());
    for (Frames frames : {Frames::kTcp, Frames::kCollision}) {
      UpdateKinematics(*model, ws, RandomConfiguration(*model, rng));
      UpdateKinematics(*model, ws, q, frames);
      const mjData* d = ws.data.get();
      ASSERT_LT(near(d->site_xpos + 3 * tcp, full->site_xpos + 3 * tcp, 3), kRounding);
      ASSERT_LT(near(d->site_xmat + 9 * tcp, full->site_xmat + 9 * tcp, 9), kRounding);
      for (int j : model->joint_ids()) {
        ASSERT_LT(near(d->xaxis + 3 * j, full->xaxis + 3 * j, 3), kRounding);
        ASSERT_LT(near(d->xanchor + 3 * j, full->xanchor + 3 * j, 3), kRounding);
        const int b = m->jnt_bodyid[j];
        ASSERT_LT(near(d->xpos + 3 * b, full->xpos + 3 * b, 3), kRounding);
        ASSERT_LT(near(d->xmat + 9 * b, full->xmat + 9 * b, 9), kRounding);
      }
      if (frames != Frames::kCollision) continue;
      ASSERT_FALSE(model->moving_collision_geoms().empty());
      for (int g : model->moving_collision_geoms()) {
        ASSERT_LT(near(d->geom_xpos + 3 * g, full->geom_xpos + 3 * g, 3), kRounding);
        ASSERT_LT(near(d->geom_xmat + 9 * g, full->geom_xmat + 9 * g, 9), kRounding);
      }
    }
  }
  // The other joints' values are folded into the chain: moving one (a ReFlex finger, the
  // SDA10F's torso) and updating everything recompiles it.
  const int other = [&] {
    for (int j = 0; j < m->njnt; ++j) {
      const bool planned = std::find(model->joint_ids().begin(), model->joint_ids().end(), j) !=
                           model->joint_ids().end();
      if (!planned && (m->jnt_type[j] == mjJNT_HINGE || m->jnt_type[j] == mjJNT_SLIDE) &&
          (model->BodyMovesWithArm(m->jnt_bodyid[j]) || model->robot_id() == "sda10f")) {
        return j;
      }
    }
    return -1;
  }();
  if (other >= 0) {
    ws.data->qpos[m->jnt_qposadr[other]] += 0.2;
    const VecX q = RandomConfiguration(*model, rng);
    UpdateKinematics(*model, ws, q);  // notices the change: a full update
    mju_copy(full->qpos, ws.data->qpos, m->nq);
    mj_kinematics(m, full.get());
    UpdateKinematics(*model, ws, RandomConfiguration(*model, rng), Frames::kTcp);
    UpdateKinematics(*model, ws, q, Frames::kTcp);
    EXPECT_LT(near(ws.data->site_xpos + 3 * tcp, full->site_xpos + 3 * tcp, 3), kRounding)
        << "after moving " << mj_id2name(m, mjOBJ_JOINT, other);
  }
}

}  // namespace
}  // namespace jist
