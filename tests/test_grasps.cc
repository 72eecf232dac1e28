// Grasps and goal sets: geometry of each end effector's grasps, the pre-grasp back-off, the
// free-flying filter, placements, the post-grasp start of a place, and empty goal sets.
#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

#include "collision/checks.h"
#include "common/data_dir.h"
#include "kinematics/forward.h"
#include "manipulation/problem.h"
#include "support/test_support.h"

namespace jist {
namespace {

ObjectShape Box(double x, double y, double z) {
  return {ShapeKind::kBox, Vec3(x, y, z) / 2};
}
ObjectShape Cylinder(double d, double h) {
  return {ShapeKind::kCylinder, Vec3(d / 2, d / 2, h / 2)};
}

// The object's extent along a unit direction (both sides of its centre).
double Extent(const ObjectShape& s, const Vec3& u) {
  if (s.kind == ShapeKind::kBox) return 2 * (s.half_size.array() * u.array().abs()).sum();
  return 2 * (s.half_size.x() * u.head<2>().norm() + s.half_size.z() * std::abs(u.z()));
}

TEST(Grasps, ParallelGraspsCloseAcrossAWidthTheJawsSpan) {
  const GraspGeometry g;
  for (const ObjectShape& s : {Box(0.05, 0.06, 0.12), Cylinder(0.05, 0.13)}) {
    const std::vector<Grasp> grasps = GenerateGrasps(GripperKind::kParallel, s);
    ASSERT_GE(grasps.size(), 8u);
    for (const Grasp& grasp : grasps) {
      const Mat3 R = grasp.X_OG.linear();
      EXPECT_LT((R.transpose() * R - Mat3::Identity()).norm(), 1e-9);
      EXPECT_GT(R.determinant(), 0.99);
      const Vec3 closing = R.col(1);
      EXPECT_NEAR(std::abs(closing.z()), 0.0, 1e-9) << "jaws close horizontally";
      EXPECT_NEAR(Extent(s, closing), grasp.width, 1e-9);
      EXPECT_LT(grasp.width, g.parallel_open_gap);
      EXPECT_GT(grasp.width, g.parallel_closed_gap);
      // The approach leads into the object: its centre is not behind the TCP.
      EXPECT_GE((R.transpose() * -grasp.X_OG.translation()).z(), -1e-9);
    }
  }
  // Too wide for the jaws: no grasp.
  EXPECT_TRUE(GenerateGrasps(GripperKind::kParallel, Box(0.09, 0.09, 0.1)).empty());
}

TEST(Grasps, SuctionGraspsFaceTheSurfaceAtAStandOff) {
  const GraspGeometry g;
  const ObjectShape s = Box(0.05, 0.06, 0.12);
  const std::vector<Grasp> grasps = GenerateGrasps(GripperKind::kVacuum, s);
  ASSERT_GE(grasps.size(), 4u);
  for (const Grasp& grasp : grasps) {
    const Vec3 approach = grasp.X_OG.linear().col(2);
    const Vec3 p = grasp.X_OG.translation();
    // The cup stands off the face by the stand-off, along the face normal (-approach).
    const Vec3 n = -approach;
    const double face = (s.half_size.array() * n.array().abs()).sum();  // box faces
    EXPECT_NEAR(p.dot(n), face + g.vacuum_standoff, 1e-9);
    EXPECT_NEAR(n.cwiseAbs().maxCoeff(), 1.0, 1e-9) << "along a face normal";
    EXPECT_LT(n.z(), 0.5 + 1e-9 + 0.5) << "never from below";
    EXPECT_GT(n.z(), -1e-9) << "never from below";
  }
}

TEST(Grasps, ReflexHasPowerAndPinchGraspsWithTheirPreshape) {
  const std::vector<Grasp> small = GenerateGrasps(GripperKind::kReflex, Box(0.03, 0.05, 0.12));
  bool power = false, pinch = false;
  for (const Grasp& g : small) {
    if (g.kind == "power") {
      power = true;
      EXPECT_EQ(g.preshape, 0.0);
      EXPECT_NEAR(Extent(Box(0.03, 0.05, 0.12), g.X_OG.linear().col(0)), g.width, 1e-9)
          << "power grasps close along the TCP's x";
    }
    if (g.kind == "pinch") {
      pinch = true;
      EXPECT_NEAR(g.preshape, M_PI / 2, 1e-12);
    }
  }
  EXPECT_TRUE(power);
  EXPECT_TRUE(pinch);
}

TEST(Grasps, BackOffMovesAgainstTheApproach) {
  const Transform X = MakeTransform(Vec3(1, 2, 3), Quat(Eigen::AngleAxisd(0.7, Vec3(1, 1, 0).normalized())));
  const Transform Y = BackOff(X, 0.02);
  EXPECT_NEAR((Y.translation() - X.translation()).norm(), 0.02, 1e-12);
  EXPECT_NEAR((X.translation() - Y.translation()).normalized().dot(X.linear().col(2)), 1.0, 1e-12);
  EXPECT_TRUE(Y.linear().isApprox(X.linear()));
}

class Problems : public testing::MujocoTest {};

TEST_F(Problems, PickGoalsArePreGraspsWithAFreeApproach) {
  for (const std::string gripper : {"parallel", "reflex", "vacuum"}) {
    SceneRequest r;
    r.robot = "iiwa14";
    r.gripper = gripper;
    r.scene = "table";
    r.seed = 2;
    const ManipulationProblem p = MakeProblem(r, Task::kPick);
    ASSERT_FALSE(p.goals.empty()) << gripper;
    EXPECT_LE(p.report.reachable, p.report.collision_free);
    EXPECT_LE(p.report.collision_free, p.report.generated);
    CollisionWorkspace ws(*p.collision);
    for (const GoalPose& goal : p.goals) {
      EXPECT_NEAR((goal.X_WG_final.translation() - goal.X_WG.translation()).norm(), 0.02, 1e-9);
      EXPECT_TRUE(GripperPoseFree(*p.collision, ws, goal.X_WG)) << gripper;
      EXPECT_TRUE(GripperPoseFree(*p.collision, ws, goal.X_WG_final)) << gripper;
    }
  }
}

TEST_F(Problems, PlaceStartsWithTheObjectLiftedInTheHand) {
  SceneRequest r;
  r.robot = "sda10f";
  r.gripper = "vacuum";
  r.scene = "table";
  r.seed = 4;
  const ManipulationProblem p = MakeProblem(r, Task::kPlace);
  ASSERT_GE(p.attached_body, 0);
  const mjModel* m = p.robot->mj();
  MjDataPtr d(mj_makeData(m));
  mju_copy(d->qpos, p.start_qpos.data(), m->nq);
  mj_kinematics(m, d.get());
  const Transform X_WT = TransformFromPosMat(d->site_xpos + 3 * p.robot->tcp_site(),
                                             d->site_xmat + 9 * p.robot->tcp_site());
  const Transform X_WO = TransformFromPosMat(d->xpos + 3 * p.attached_body, d->xmat + 9 * p.attached_body);
  EXPECT_LT(((X_WT * p.X_TO).translation() - X_WO.translation()).norm(), 1e-3);
  const double support = p.scene.spec.surfaces.at(p.scene.spec.target.surface).z;
  EXPECT_GT(X_WO.translation().z() - p.scene.target().shape.half_size.z() - support, 0.045);
  // The start is collision-free with the object attached.
  CollisionWorkspace ws(*p.collision);
  EXPECT_TRUE(ConfigurationFree(*p.collision, ws, p.q_start));
  // Goals: pre-placements 5 cm above the place surface, in the place region.
  ASSERT_FALSE(p.goals.empty());
  const double place_z = p.scene.spec.surfaces.at(p.scene.spec.place.surface).z;
  for (const GoalPose& g : p.goals) {
    const Transform X_WO_pre = g.X_WG * p.X_TO;
    EXPECT_NEAR(X_WO_pre.translation().z() - p.scene.target().shape.half_size.z() - place_z,
                0.05 + 1e-3, 1e-6);
    EXPECT_TRUE(p.scene.spec.place.Contains(g.X_WO_final.translation().head<2>()));
  }
}

TEST_F(Problems, ATargetBeyondReachGivesAnEmptyGoalSetThatSaysWhy) {
  // The table scene with the target region moved 2.5 m away from the robot.
  const std::string dir = testing::TempDir();
  const std::filesystem::path scenes = DataDir() / "scenes";
  std::filesystem::copy_file(scenes / "table.xml", dir + "/table.xml");
  std::ifstream in(scenes / "table.json");
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  auto replace = [&](const std::string& a, const std::string& b) {
    ASSERT_NE(text.find(a), std::string::npos);
    text.replace(text.find(a), a.size(), b);
  };
  replace("\"iiwa14\": {\"base\": [-0.6, 0.0, 0.75]", "\"iiwa14\": {\"base\": [-2.9, 0.0, 0.75]");
  std::ofstream(dir + "/far.json") << text;
  SceneRequest r;
  r.robot = "iiwa14";
  r.gripper = "parallel";
  r.scene = dir + "/far.json";
  const ManipulationProblem p = MakeProblem(r, Task::kPick);
  EXPECT_TRUE(p.goals.empty());
  EXPECT_GT(p.report.collision_free, 0) << "the grasps exist; the arm cannot reach them";
  EXPECT_EQ(p.report.reachable, 0);
}

}  // namespace
}  // namespace jist
