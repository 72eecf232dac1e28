// The FCL collision checker: it agrees with MuJoCo's own contacts, measures exact distances,
// carries an attached object, checks motions at a resolution and is safe from many threads.
#include <cmath>
#include <fstream>
#include <set>
#include <thread>

#include <gtest/gtest.h>

#include "collision/checks.h"
#include "collision/convex_intersect.h"
#include "collision/segment_separation.h"
#include "kinematics/forward.h"
#include "kinematics/steering.h"
#include "scene/scene_builder.h"
#include "support/test_support.h"

namespace jist {
namespace {

using GeomPair = std::pair<int, int>;

GeomPair Ordered(int a, int b) { return a < b ? GeomPair{a, b} : GeomPair{b, a}; }

// A random rotation (a normalised quaternion from the unit cube) and a position in the cube
// of half side `reach`.
fcl::Transform3d RandomFclPose(Rng& rng, double reach) {
  fcl::Transform3d X = fcl::Transform3d::Identity();
  X.linear() = Quat(rng.Uniform(-1, 1), rng.Uniform(-1, 1), rng.Uniform(-1, 1),
                    rng.Uniform(-1, 1)).normalized().toRotationMatrix();
  X.translation() = Vec3(rng.Uniform(-reach, reach), rng.Uniform(-reach, reach), rng.Uniform(-reach, reach));
  return X;
}

// MuJoCo's penetrating contacts at the arm configuration q that involve a geom the arm moves.
std::map<GeomPair, double> MujocoPenetrations(const RobotModel& robot, mjData* d,
                                              const VecX& start_qpos, const VecX& q) {
  const mjModel* m = robot.mj();
  mju_copy(d->qpos, start_qpos.data(), m->nq);
  robot.SetArmConfiguration(q, d->qpos);
  mj_kinematics(m, d);
  mj_collision(m, d);
  std::map<GeomPair, double> out;
  for (int c = 0; c < d->ncon; ++c) {
    const mjContact& con = d->contact[c];
    if (con.dist >= 0) continue;
    if (!robot.BodyMovesWithArm(m->geom_bodyid[con.geom1]) &&
        !robot.BodyMovesWithArm(m->geom_bodyid[con.geom2])) {
      continue;
    }
    const GeomPair p = Ordered(con.geom1, con.geom2);
    out[p] = std::max(out.count(p) ? out[p] : 0.0, -con.dist);
  }
  return out;
}

double FclPenetration(const mjModel* m, const mjData* d, int g1, int g2) {
  const FclShape a = MakeFclShape(m, g1), b = MakeFclShape(m, g2);
  fcl::CollisionRequestd request(1, true);
  fcl::CollisionResultd result;
  fcl::collide(a.get(), FclTransform(d->geom_xpos + 3 * g1, d->geom_xmat + 9 * g1), b.get(),
               FclTransform(d->geom_xpos + 3 * g2, d->geom_xmat + 9 * g2), request, result);
  return result.numContacts() > 0 ? result.getContact(0).penetration_depth : 0.0;
}

struct SceneCase {
  std::string robot, scene;
};
void PrintTo(const SceneCase& c, std::ostream* os) { *os << c.robot << "@" << c.scene; }

class FclAgreesWithMujoco : public testing::MujocoTest,
                            public ::testing::WithParamInterface<SceneCase> {};

// The two engines judge every geom pair alike, except pairs that touch within a band of
// kBand: there MuJoCo's and FCL's convex solvers may round to different sides.
constexpr double kBand = 0.002;

TEST_P(FclAgreesWithMujoco, OnTenThousandRandomConfigurations) {
  SceneRequest request;
  request.robot = GetParam().robot;
  request.gripper = "reflex";
  request.scene = GetParam().scene;
  request.seed = 3;
  const Scene scene = BuildScene(request);
  const RobotModelPtr robot = RobotModel::FromComposition(scene.composed);
  const VecX start = robot->KeyframeQpos("start");
  CollisionSetup setup;
  setup.reference_qpos = start;
  const CollisionModel model(robot, setup);
  CollisionWorkspace ws(model);
  MjDataPtr d(mj_makeData(robot->mj()));
  Rng rng(5);
  int colliding = 0, verdicts_differ = 0, pairs_in_band = 0;
  for (int trial = 0; trial < 10000; ++trial) {
    const VecX q = RandomConfiguration(*robot, rng);
    const auto mujoco = MujocoPenetrations(*robot, d.get(), start, q);
    // The check before the listing: the workspace still holds the last configuration's
    // poses, so a geom the check's on-demand posing missed would show.
    const bool fcl_free = ConfigurationFree(model, ws, q);
    std::set<GeomPair> fcl;
    for (const auto& [a, b] : CollidingGeomPairs(model, ws, q)) fcl.insert(Ordered(a, b));
    EXPECT_EQ(fcl_free, fcl.empty());
    colliding += !fcl_free;
    if (fcl_free != mujoco.empty()) ++verdicts_differ;
    for (const auto& [pair, depth] : mujoco) {
      if (fcl.count(pair)) continue;
      ++pairs_in_band;
      EXPECT_LT(depth, kBand) << "MuJoCo sees " << depth * 1000 << " mm between geoms "
                              << pair.first << " and " << pair.second << "; FCL sees nothing";
    }
    for (const GeomPair& pair : fcl) {
      if (mujoco.count(pair)) continue;
      ++pairs_in_band;
      const double depth = FclPenetration(robot->mj(), d.get(), pair.first, pair.second);
      EXPECT_LT(depth, kBand) << "FCL sees " << depth * 1000 << " mm between geoms "
                              << pair.first << " and " << pair.second << "; MuJoCo nothing";
    }
  }
  // Random configurations in clutter collide often; both verdicts must be exercised.
  EXPECT_GT(colliding, 1000);
  EXPECT_LT(colliding, 9900);
  EXPECT_LT(verdicts_differ, 100) << "verdicts differ on more than 1% of configurations";
  std::printf("[ info ] %s@%s: %d of 10000 colliding, verdicts differ on %d, %d pairs in the "
              "%.0f mm band\n", GetParam().robot.c_str(), GetParam().scene.c_str(), colliding,
              verdicts_differ, pairs_in_band, kBand * 1000);
}

INSTANTIATE_TEST_SUITE_P(Scenes, FclAgreesWithMujoco,
                         ::testing::Values(SceneCase{"iiwa14", "table"}, SceneCase{"iiwa14", "shelf"},
                                           SceneCase{"baxter", "table"}, SceneCase{"baxter", "shelf"},
                                           SceneCase{"sda10f", "table"}, SceneCase{"sda10f", "shelf"}),
                         [](const auto& info) { return info.param.robot + "_" + info.param.scene; });

// A probe: a one-axis gantry carrying a "gripper" that is a single sphere or capsule, above
// obstacles whose distance is known in closed form.
constexpr const char* kGantry = R"(
<mujoco model="gantry">
  <compiler angle="radian" eulerseq="XYZ" autolimits="true"/>
  <size nuser_jnt="2"/>
  <default><default class="gantry"><joint damping="50"/></default></default>
  <worldbody>
    <body name="gantry_carriage" pos="0 0 1" childclass="gantry">
      <joint name="gantry_x" type="slide" axis="1 0 0" range="-1 1" user="0.5 2"/>
      <inertial pos="0 0 0" mass="1" diaginertia="0.01 0.01 0.01"/>
      <site name="arm_flange"/>
    </body>
  </worldbody>
  <keyframe><key name="home" qpos="0"/></keyframe>
</mujoco>)";

std::string ProbeGripper(const std::string& geom) {
  return R"(<mujoco model="probe"><compiler angle="radian" eulerseq="XYZ" autolimits="true"/>
  <default><default class="probe"><geom contype="1" conaffinity="1"/></default></default>
  <worldbody><body name="probe" childclass="probe">
    <inertial pos="0 0 0" mass="0.1" diaginertia="1e-4 1e-4 1e-4"/>)" +
         geom + R"(
    <site name="tcp"/>
    <site name="hull_0" pos="0.01 0 0"/><site name="hull_1" pos="0 0.01 0"/>
    <site name="hull_2" pos="0 0 0.01"/><site name="hull_3" pos="0 0 0"/>
  </body></worldbody>
  <keyframe><key name="open"/><key name="closed"/></keyframe></mujoco>)";
}

struct Probe {
  RobotModelPtr robot;
  std::unique_ptr<CollisionModel> model;
};

Probe MakeProbe(const std::string& geom, const std::string& obstacles) {
  const std::string dir = testing::TempDir();
  std::ofstream(dir + "/gantry.xml") << kGantry;
  std::ofstream(dir + "/probe.xml") << ProbeGripper(geom);
  CompositionRequest request;
  request.robot = dir + "/gantry.xml";
  request.gripper = dir + "/probe.xml";
  request.add_floor = false;
  request.parts.push_back({"obstacles", "<mujoco><worldbody>" + obstacles + "</worldbody></mujoco>"});
  Probe p;
  p.robot = RobotModel::FromComposition(Compose(request));
  p.model = std::make_unique<CollisionModel>(p.robot, CollisionSetup{});
  return p;
}

class Distances : public testing::MujocoTest {};

TEST_F(Distances, SphereToBoxIsExact) {
  // Sphere r 0.05 at (x, 0, 1); box centred (0.5, 0, 0.8), half (0.1, 0.2, 0.1).
  Probe p = MakeProbe(R"(<geom type="sphere" size="0.05"/>)",
                      R"(<geom type="box" pos="0.5 0 0.8" size="0.1 0.2 0.1"/>)");
  CollisionWorkspace ws(*p.model);
  for (double x = -0.5; x <= 0.3; x += 0.05) {
    const Vec3 c(x, 0, 1);
    const Vec3 nearest(std::clamp(x, 0.4, 0.6), 0.0, 0.9);
    const double expected = (c - nearest).norm() - 0.05;
    VecX q(1);
    q << x;
    EXPECT_NEAR(Clearance(*p.model, ws, q), expected, 1e-6) << "x = " << x;
    EXPECT_TRUE(ConfigurationFree(*p.model, ws, q));
  }
  VecX inside(1);
  inside << 0.5;  // sphere centre 0.1 above the box top, radius 0.05: 5 cm gap
  EXPECT_NEAR(Clearance(*p.model, ws, inside), 0.05, 1e-6);
}

double SegmentSegmentDistance(const Vec3& p1, const Vec3& q1, const Vec3& p2, const Vec3& q2) {
  // Dense sampling of one segment with the exact point-segment distance to the other.
  auto point_segment = [](const Vec3& p, const Vec3& a, const Vec3& b) {
    const double t = std::clamp((p - a).dot(b - a) / (b - a).squaredNorm(), 0.0, 1.0);
    return (p - (a + t * (b - a))).norm();
  };
  double best = 1e9;
  for (int i = 0; i <= 20000; ++i) {
    const double s = i / 20000.0;
    best = std::min(best, point_segment(p1 + s * (q1 - p1), p2, q2));
  }
  return best;
}

TEST_F(Distances, CapsuleToCapsuleIsExact) {
  // Probe capsule along the world x axis (fromto), obstacle capsule tilted in y-z.
  Probe p = MakeProbe(R"(<geom type="capsule" fromto="-0.1 0 0 0.1 0 0" size="0.03"/>)",
                      R"(<geom type="capsule" fromto="0.4 -0.2 0.8 0.5 0.2 0.9" size="0.04"/>)");
  CollisionWorkspace ws(*p.model);
  for (double x = -0.6; x <= 0.2; x += 0.1) {
    VecX q(1);
    q << x;
    const double expected = SegmentSegmentDistance(Vec3(x - 0.1, 0, 1), Vec3(x + 0.1, 0, 1),
                                                   Vec3(0.4, -0.2, 0.8), Vec3(0.5, 0.2, 0.9)) -
                            0.07;
    EXPECT_NEAR(Clearance(*p.model, ws, q), expected, 1e-5) << "x = " << x;
  }
}

TEST_F(Distances, CollisionIsDetectedWhenShapesOverlap) {
  Probe p = MakeProbe(R"(<geom type="sphere" size="0.05"/>)",
                      R"(<geom type="box" pos="0.5 0 1" size="0.1 0.2 0.1"/>)");
  CollisionWorkspace ws(*p.model);
  VecX q(1);
  q << 0.36;  // sphere reaches x = 0.41 > 0.4
  EXPECT_FALSE(ConfigurationFree(*p.model, ws, q));
  EXPECT_EQ(Clearance(*p.model, ws, q), 0.0);
  q << 0.34;
  EXPECT_TRUE(ConfigurationFree(*p.model, ws, q));
}

TEST_F(Distances, MotionChecksFindAThinWallAtFineResolutionOnly) {
  // A 1 cm wall at x = 0.2; the probe sphere (r 1 cm) flies from x = -0.5 to 0.9.
  Probe p = MakeProbe(R"(<geom type="sphere" size="0.01"/>)",
                      R"(<geom type="box" pos="0.2 0 1" size="0.005 0.3 0.3"/>)");
  CollisionWorkspace ws(*p.model);
  VecX a(1), b(1);
  a << -0.5;
  b << 0.9;
  EXPECT_TRUE(ConfigurationFree(*p.model, ws, a));
  EXPECT_TRUE(ConfigurationFree(*p.model, ws, b));
  EXPECT_FALSE(MotionFree(*p.model, ws, a, b, 0.01));
  // A resolution coarser than the motion checks only its ends and misses the wall: the
  // resolution is what makes the check sound.
  EXPECT_TRUE(MotionFree(*p.model, ws, a, b, 2.0));
}

TEST_F(Distances, AMotionsInteriorIsCheckedWithoutItsEnds) {
  // The same wall; the probe starts inside it, or ends inside it, or crosses it.
  Probe p = MakeProbe(R"(<geom type="sphere" size="0.01"/>)",
                      R"(<geom type="box" pos="0.2 0 1" size="0.005 0.3 0.3"/>)");
  CollisionWorkspace ws(*p.model);
  VecX in_wall(1), before(1), after(1);
  in_wall << 0.2;
  before << -0.5;
  after << 0.9;
  // Ends in the wall, interior clear of it (checked 5 cm apart, the nearest 5 cm from the
  // wall's middle): the interior is free, the motion is not.
  EXPECT_TRUE(MotionInteriorFree(*p.model, ws, before, in_wall, 0.05));
  EXPECT_FALSE(MotionFree(*p.model, ws, before, in_wall, 0.05));
  EXPECT_TRUE(MotionInteriorFree(*p.model, ws, in_wall, after, 0.05));
  // Crossing it: the interior meets it (x = 0.2 is the 14th of 28 steps), the ends do not.
  EXPECT_FALSE(MotionInteriorFree(*p.model, ws, before, after, 0.05));
  // It checks the configurations MotionFree checks besides the end: one fewer.
  ws.counters = {};
  VecX near(1);
  near << -0.3;
  EXPECT_TRUE(MotionFree(*p.model, ws, before, near, 0.01));
  const uint64_t motion = ws.counters.configurations;
  ws.counters = {};
  EXPECT_TRUE(MotionInteriorFree(*p.model, ws, before, near, 0.01));
  EXPECT_EQ(ws.counters.configurations, motion - 1);
}

TEST_F(Distances, WaypointsAreCheckedEndFirstWithMotionFreesVerdict) {
  // The probe moves in x through waypoints 5 cm apart toward the wall at x = 0.2.
  Probe p = MakeProbe(R"(<geom type="sphere" size="0.01"/>)",
                      R"(<geom type="box" pos="0.2 0 1" size="0.005 0.3 0.3"/>)");
  CollisionWorkspace ws(*p.model);
  auto path_to = [](double end) {
    std::vector<VecX> path;
    for (double x = -0.5; x <= end + 1e-9; x += 0.05) path.push_back(VecX::Constant(1, x));
    return path;
  };
  auto end_first = [&](const std::vector<VecX>& path) {
    return WaypointsFreeEndFirst(
        *p.model, ws, static_cast<int>(path.size()) - 1,
        [&](int i) -> const VecX& { return path[i + 1]; }, 0.01);
  };
  auto from_start = [&](const std::vector<VecX>& path) {
    for (size_t i = 1; i < path.size(); ++i) {
      if (!MotionFree(*p.model, ws, path[i - 1], path[i], 0.01)) return false;
    }
    return true;
  };
  // Short of the wall: free either way, the same configurations checked.
  const std::vector<VecX> short_of = path_to(0.1);
  ws.counters = {};
  EXPECT_TRUE(from_start(short_of));
  const uint64_t sequential = ws.counters.configurations;
  ws.counters = {};
  EXPECT_TRUE(end_first(short_of));
  EXPECT_EQ(ws.counters.configurations, sequential);
  // Ending in the wall: both find it, end first with one check.
  const std::vector<VecX> into = path_to(0.2);
  ws.counters = {};
  EXPECT_FALSE(from_start(into));
  EXPECT_GT(ws.counters.configurations, 10u);
  ws.counters = {};
  EXPECT_FALSE(end_first(into));
  EXPECT_EQ(ws.counters.configurations, 1u);
  // Through it in one segment, both ends free: found among the interiors.
  const std::vector<VecX> through = {VecX::Constant(1, -0.5), VecX::Constant(1, 0.9)};
  EXPECT_FALSE(end_first(through));
  EXPECT_FALSE(from_start(through));
  // No waypoints: nothing to check.
  ws.counters = {};
  EXPECT_TRUE(WaypointsFreeEndFirst(*p.model, ws, 0, [&](int) -> const VecX& { return into[0]; },
                                    0.01));
  EXPECT_EQ(ws.counters.configurations, 0u);
}

class Attached : public testing::MujocoTest {};

TEST_F(Attached, HeldObjectMovesWithTheGripperAndIsChecked) {
  // The probe holds a free box 10 cm below its TCP; an obstacle wall stands at x = 0.5 whose
  // top (z 0.95) is below the probe (z 1) but above the box's bottom.
  Probe p = MakeProbe(R"(<geom type="sphere" size="0.02"/>)",
                      R"(<geom type="box" pos="0.5 0 0.5" size="0.02 0.5 0.45"/>
                         <body name="held" pos="0 0 0.3"><freejoint/>
                           <geom type="box" size="0.02 0.02 0.04" mass="0.1"/></body>)");
  CollisionSetup setup;
  setup.attached_body = mj_name2id(p.robot->mj(), mjOBJ_BODY, "held");
  setup.X_TO = MakeTransform(Vec3(0, 0, -0.1), Quat::Identity());
  const CollisionModel held(p.robot, setup);
  CollisionWorkspace ws(held), bare_ws(*p.model);
  VecX q(1);
  q << 0.5;  // over the wall: the probe clears it, the held box does not
  EXPECT_TRUE(ConfigurationFree(*p.model, bare_ws, q)) << "without the object the probe clears";
  EXPECT_FALSE(ConfigurationFree(held, ws, q)) << "the held box hits the wall";
  ASSERT_EQ(ws.attached_pose.size(), 1u);
  EXPECT_NEAR(ws.attached_pose[0].translation().x(), 0.5, 1e-9);
  EXPECT_NEAR(ws.attached_pose[0].translation().z(), 0.9, 1e-9);
  q << -0.3;
  EXPECT_TRUE(ConfigurationFree(held, ws, q));
  EXPECT_NEAR(ws.attached_pose[0].translation().x(), -0.3, 1e-9);
  // The free-flying end effector carries it too.
  EXPECT_FALSE(GripperPoseFree(held, ws, MakeTransform(Vec3(0.5, 0, 1), Quat::Identity())));
  EXPECT_TRUE(GripperPoseFree(*p.model, bare_ws, MakeTransform(Vec3(0.5, 0, 1), Quat::Identity())));
}

// The separating-axis test is exact for boxes: it separates exactly the pairs FCL finds
// apart (beyond a hair), and never a pair that touches.
TEST(BoxSeparation, AgreesWithFclOnRandomBoxPairs) {
  Rng rng(17);
  int separated = 0, touching = 0;
  for (int trial = 0; trial < 20000; ++trial) {
    LocalBox a, b;
    a.half = Vec3(rng.Uniform(0.01, 0.2), rng.Uniform(0.01, 0.2), rng.Uniform(0.01, 0.2));
    b.half = Vec3(rng.Uniform(0.01, 0.2), rng.Uniform(0.01, 0.2), rng.Uniform(0.01, 0.2));
    a.centre = Vec3(rng.Uniform(-0.05, 0.05), 0, 0);
    a.bounded = b.bounded = true;
    const fcl::Transform3d X_a = RandomFclPose(rng, 0.4), X_b = RandomFclPose(rng, 0.4);
    const fcl::Boxd box_a(2 * a.half), box_b(2 * b.half);
    fcl::Transform3d X_box_a = X_a;
    X_box_a.translation() = X_a * a.centre;
    fcl::DistanceRequestd request;
    fcl::DistanceResultd result;
    const double d = fcl::distance(&box_a, X_box_a, &box_b, X_b, request, result);
    const bool sep = BoxesSeparated(a, X_a, b, X_b);
    if (d <= 0) {
      EXPECT_FALSE(sep) << "trial " << trial << ": touching boxes separated";
    } else if (d > 1e-6) {
      EXPECT_TRUE(sep) << "trial " << trial << ": boxes " << d << " m apart not separated";
    }
    separated += sep;
    touching += d <= 0;
  }
  EXPECT_GT(separated, 2000);
  EXPECT_GT(touching, 2000);
  LocalBox plane;  // unbounded: never separated
  EXPECT_FALSE(BoxesSeparated(plane, fcl::Transform3d::Identity(), plane, fcl::Transform3d::Identity()));
}

// Collide takes "not separated" for FCL's verdict on a box pair (boxBox2 decides by the same
// 15 axes): on random poses, a good share of them overlapping, the two agree every time
// beyond the test's 1e-9 slack.
TEST(BoxSeparation, IsFclsCollideVerdictForBoxPairs) {
  Rng rng(29);
  fcl::CollisionRequestd request;
  request.gjk_solver_type = fcl::GST_INDEP;
  int overlapping = 0;
  for (int trial = 0; trial < 20000; ++trial) {
    LocalBox a, b;
    a.half = Vec3(rng.Uniform(0.01, 0.2), rng.Uniform(0.01, 0.2), rng.Uniform(0.01, 0.2));
    b.half = Vec3(rng.Uniform(0.01, 0.2), rng.Uniform(0.01, 0.2), rng.Uniform(0.01, 0.2));
    a.bounded = b.bounded = true;
    const fcl::Transform3d X_a = RandomFclPose(rng, 0.3), X_b = RandomFclPose(rng, 0.3);
    const fcl::Boxd box_a(2 * a.half), box_b(2 * b.half);
    fcl::CollisionResultd result;
    const bool fcl_says = fcl::collide(&box_a, X_a, &box_b, X_b, request, result) > 0;
    const bool overlap = !BoxesSeparated(a, X_a, b, X_b);
    if (overlap != fcl_says) {
      fcl::DistanceRequestd distance_request;
      fcl::DistanceResultd distance_result;
      const double d = fcl::distance(&box_a, X_a, &box_b, X_b, distance_request, distance_result);
      EXPECT_LT(std::abs(d), 1e-8) << "trial " << trial << ": FCL says " << fcl_says
                                   << ", the separating-axis test " << overlap;
    }
    overlapping += fcl_says;
  }
  EXPECT_GT(overlapping, 4000);
  EXPECT_LT(overlapping, 16000);
}

// ConvexIntersect is FCL's verdict for every pair FCL decides by GJK (it stops before the
// EPA FCL runs for a depth nobody asked for): on random poses of each such pair of the shapes
// MuJoCo geoms become, a good share of them overlapping, the two agree every time.
TEST(ConvexIntersect, GivesFclsVerdictOnEveryPairFclDecidesByGjk) {
  auto hull = std::make_shared<std::vector<fcl::Vector3d>>(std::vector<fcl::Vector3d>{
      {0.1, 0, 0}, {-0.05, 0.08, 0}, {-0.05, -0.08, 0}, {0, 0, 0.12}, {0.02, 0.01, -0.06}});
  auto faces = std::make_shared<std::vector<int>>(std::vector<int>{
      3, 0, 1, 3, 3, 1, 2, 3, 3, 2, 0, 3, 3, 0, 4, 1, 3, 1, 4, 2, 3, 2, 4, 0});
  const std::vector<std::shared_ptr<fcl::ShapeBased>> shapes = {
      std::make_shared<fcl::Boxd>(0.2, 0.05, 0.12),     std::make_shared<fcl::Sphered>(0.06),
      std::make_shared<fcl::Capsuled>(0.03, 0.2),       std::make_shared<fcl::Cylinderd>(0.05, 0.1),
      std::make_shared<fcl::Ellipsoidd>(0.08, 0.03, 0.05), std::make_shared<fcl::Convexd>(hull, 6, faces),
  };
  Rng rng(23);
  auto pose = [&rng] { return RandomFclPose(rng, 0.12); };
  fcl::CollisionRequestd request;
  request.gjk_solver_type = fcl::GST_INDEP;
  int pairs = 0;
  for (const auto& a : shapes) {
    for (const auto& b : shapes) {
      if (!DecidedByGjk(a->getNodeType(), b->getNodeType())) continue;
      ++pairs;
      int overlapping = 0;
      constexpr int kPoses = 2000;
      for (int trial = 0; trial < kPoses; ++trial) {
        const fcl::Transform3d X_a = pose(), X_b = pose();
        fcl::CollisionResultd result;
        const bool fcl_says = fcl::collide(a.get(), X_a, b.get(), X_b, request, result) > 0;
        ASSERT_EQ(ConvexIntersect(*a, X_a, *b, X_b, request.gjk_tolerance), fcl_says)
            << "shapes " << a->getNodeType() << " and " << b->getNodeType() << ", pose " << trial;
        overlapping += fcl_says;
      }
      EXPECT_GT(overlapping, kPoses / 10) << a->getNodeType() << " and " << b->getNodeType();
      EXPECT_LT(overlapping, kPoses * 9 / 10) << a->getNodeType() << " and " << b->getNodeType();
    }
  }
  // Of the 36 ordered pairs: less box-box, sphere-sphere and sphere with capsule, box and
  // cylinder either way round.
  EXPECT_EQ(pairs, 36 - 1 - 1 - 2 * 3);
  EXPECT_FALSE(DecidedByGjk(fcl::GEOM_SPHERE, fcl::GEOM_CAPSULE));
  EXPECT_FALSE(DecidedByGjk(fcl::GEOM_CYLINDER, fcl::GEOM_SPHERE));
  EXPECT_FALSE(DecidedByGjk(fcl::GEOM_CAPSULE, fcl::GEOM_HALFSPACE));
  EXPECT_TRUE(DecidedByGjk(fcl::GEOM_CAPSULE, fcl::GEOM_BOX));
}

class BroadPhase : public testing::MujocoTest {
 protected:
  void SetUp() override {
    SceneRequest request;
    request.robot = "iiwa14";
    request.gripper = "reflex";
    request.scene = "shelf";
    scene_ = BuildScene(request);
    robot_ = RobotModel::FromComposition(scene_.composed);
    CollisionSetup setup;
    setup.reference_qpos = robot_->KeyframeQpos("start");
    model_ = std::make_unique<CollisionModel>(robot_, setup);
  }
  Scene scene_;
  RobotModelPtr robot_;
  std::unique_ptr<CollisionModel> model_;
};

// A plane is a half-space, not a box: the bounding-sphere test against it passes a sphere near
// or below its surface, and only those. The plane is tilted 30 degrees about y through
// (0.5, 0, 1); the probe sphere (radius 0.05) rides at z = 1, so its centre is 0.5 (x - 0.5)
// above the plane.
TEST_F(Distances, ATiltedPlaneIsAHalfSpace) {
  Probe p = MakeProbe(R"(<geom type="sphere" size="0.05"/>)",
                      R"(<geom type="plane" size="1 1 0.1" pos="0.5 0 1" euler="0 0.5235987755982988 0"/>)");
  CollisionWorkspace ws(*p.model);
  ASSERT_EQ(p.model->statics().size(), 1u);
  EXPECT_NEAR(p.model->static_halfspaces()[0][0], 0.5, 1e-9);
  VecX q(1);
  for (double x : {-0.9, 0.0, 0.55, 0.59}) {
    q << x;
    EXPECT_FALSE(ConfigurationFree(*p.model, ws, q)) << "x = " << x;
  }
  for (double x : {0.61, 0.7, 0.95}) {
    q << x;
    EXPECT_TRUE(ConfigurationFree(*p.model, ws, q)) << "x = " << x;
  }
}

// The ReFlex fingers do not move while the arm plans: their pairs with the palm and with each
// other are judged once (free at the open hand), the arm's pairs stay.
TEST_F(BroadPhase, RigidPairsOfTheOpenHandAreResolvedOnce) {
  const mjModel* m = robot_->mj();
  const auto& moving = model_->moving();
  int filtered = 0;
  for (size_t i = 0; i < moving.size(); ++i) {
    for (size_t j = i + 1; j < moving.size(); ++j) {
      filtered += !CollisionModel::MujocoFilters(m, moving[i].mj_geom, moving[j].mj_geom);
    }
  }
  EXPECT_GE(model_->rigid_free_pairs(), 6);
  EXPECT_EQ(static_cast<int>(model_->self_pairs().size()) + model_->rigid_free_pairs(), filtered);
  for (const auto& [i, j] : model_->self_pairs()) {
    const bool both_in_hand = robot_->BodyIsGripper(m->geom_bodyid[moving[i].mj_geom]) &&
                              robot_->BodyIsGripper(m->geom_bodyid[moving[j].mj_geom]);
    EXPECT_FALSE(both_in_hand) << "geoms " << moving[i].mj_geom << " and " << moving[j].mj_geom;
  }
}

// The free-flying check's broad phase (a sphere around the whole hand and what it holds, then
// each geom's) only skips pairs that cannot touch: on poses all over the shelf, with the
// target held below the palm, it agrees with FCL on every flying pair.
TEST_F(BroadPhase, FreeFlyingChecksAgreeWithEveryPairTestedByFcl) {
  CollisionSetup setup;
  setup.reference_qpos = robot_->KeyframeQpos("start");
  setup.attached_body = mj_name2id(robot_->mj(), mjOBJ_BODY, "target");
  ASSERT_GE(setup.attached_body, 0);
  setup.X_TO = MakeTransform(Vec3(0, 0, 0.08), Quat::Identity());
  const CollisionModel holding(robot_, setup);
  ASSERT_FALSE(holding.attached().empty());
  for (const CollisionModel* model : {static_cast<const CollisionModel*>(model_.get()), &holding}) {
    CollisionWorkspace ws(*model);
    Rng rng(41);
    fcl::CollisionRequestd request;
    request.gjk_solver_type = fcl::GST_INDEP;
    int free = 0;
    constexpr int kPoses = 3000;
    for (int trial = 0; trial < kPoses; ++trial) {
      const Transform X_WT = MakeTransform(
          Vec3(rng.Uniform(0.3, 1.0), rng.Uniform(-0.5, 0.5), rng.Uniform(0.6, 1.4)),
          Quat(rng.Uniform(-1, 1), rng.Uniform(-1, 1), rng.Uniform(-1, 1), rng.Uniform(-1, 1)).normalized());
      fcl::Transform3d X = fcl::Transform3d::Identity();
      X.linear() = X_WT.linear();
      X.translation() = X_WT.translation();
      bool hit = false;
      for (const auto& [k, j] : model->gripper_static_pairs()) {
        const CollisionModel::Geom& g = model->moving()[model->gripper_geoms()[k]];
        fcl::CollisionResultd result;
        hit |= fcl::collide(g.shape.get(), X * model->X_TG()[k], model->statics()[j].shape.get(),
                            model->static_poses()[j], request, result) > 0;
      }
      for (const auto& [a, j] : model->attached_static_pairs()) {
        fcl::CollisionResultd result;
        hit |= fcl::collide(model->attached()[a].shape.get(), X * model->X_TA()[a],
                            model->statics()[j].shape.get(), model->static_poses()[j], request,
                            result) > 0;
      }
      ASSERT_EQ(GripperPoseFree(*model, ws, X_WT), !hit) << "pose " << trial;
      free += !hit;
    }
    EXPECT_GT(free, kPoses / 10);
    EXPECT_LT(free, kPoses * 9 / 10);
  }
}

// The batch of poses along an edge (one broad-phase query for all of them) gives each pose
// GripperPoseFree's verdict: on interpolated runs of poses of every length from 1 to 12, from
// short steps to long ones, across the shelf, the counts match pose by pose.
TEST_F(BroadPhase, BatchedFreeFlyingChecksCountWhatSingleChecksFind) {
  CollisionWorkspace batch_ws(*model_), single_ws(*model_);
  Rng rng(43);
  auto random_pose = [&rng] {
    return MakeTransform(
        Vec3(rng.Uniform(0.3, 1.0), rng.Uniform(-0.5, 0.5), rng.Uniform(0.6, 1.4)),
        Quat(rng.Uniform(-1, 1), rng.Uniform(-1, 1), rng.Uniform(-1, 1), rng.Uniform(-1, 1)).normalized());
  };
  std::vector<Transform> poses;
  int colliding_runs = 0, free_runs = 0, mixed_runs = 0;
  for (int trial = 0; trial < 1500; ++trial) {
    const Transform A = random_pose();
    const Transform B = rng.Bernoulli(0.5) ? Interpolate(A, random_pose(), 0.15) : random_pose();
    const int count = 1 + static_cast<int>(rng.UniformIndex(12));
    const PoseInterpolation between(A, B);
    poses.clear();
    int expected = 0;
    for (int i = 1; i <= count; ++i) {
      poses.push_back(between.At(double(i) / count));
      expected += !GripperPoseFree(*model_, single_ws, poses.back());
    }
    const uint64_t before = batch_ws.counters.gripper_poses;
    ASSERT_EQ(GripperPosesColliding(*model_, batch_ws, poses.data(), count), expected)
        << "run " << trial;
    EXPECT_EQ(batch_ws.counters.gripper_poses - before, static_cast<uint64_t>(count));
    colliding_runs += expected == count;
    free_runs += expected == 0;
    mixed_runs += expected > 0 && expected < count;
  }
  EXPECT_GT(colliding_runs, 100);
  EXPECT_GT(free_runs, 100);
  EXPECT_GT(mixed_runs, 100);
  EXPECT_EQ(GripperPosesColliding(*model_, batch_ws, poses.data(), 0), 0);
}

// A capsule's or cylinder's axis deep inside a box is a collision for FCL every time, and the
// test catches a good share of the colliding pairs (the rest go to GJK).
TEST(SegmentSeparation, ASegmentInsideABoxIsACollisionForFcl) {
  Rng rng(31);
  fcl::CollisionRequestd request;
  request.gjk_solver_type = fcl::GST_INDEP;
  int colliding = 0, caught = 0;
  for (int trial = 0; trial < 20000; ++trial) {
    const Vec3 half(rng.Uniform(0.005, 0.2), rng.Uniform(0.005, 0.2), rng.Uniform(0.005, 0.2));
    const fcl::Boxd box(2 * half);
    const double radius = rng.Uniform(0.005, 0.06), length = rng.Uniform(0.01, 0.3);
    const fcl::Cylinderd cylinder(radius, length);
    const fcl::Capsuled capsule(radius, length);
    const fcl::CollisionGeometryd& shape =
        trial % 2 == 0 ? static_cast<const fcl::CollisionGeometryd&>(cylinder) : capsule;
    const LocalSegment segment = SegmentOf(shape);
    const fcl::Transform3d X_box = RandomFclPose(rng, 0.15), X_s = RandomFclPose(rng, 0.15);
    fcl::CollisionResultd result;
    const bool fcl_says = fcl::collide(&box, X_box, &shape, X_s, request, result) > 0;
    const bool inside = SegmentInsideBox(segment, X_s, half, X_box, 1e-3);
    if (inside) {
      EXPECT_TRUE(fcl_says) << "trial " << trial;
    }
    colliding += fcl_says;
    caught += inside;
  }
  EXPECT_GT(colliding, 3000);
  EXPECT_GT(caught, colliding / 4);
}

// The segment distance is the minimum over both segments: never above a dense sampling of
// them, and below it by no more than the sampling's spacing allows.
TEST(SegmentSeparation, SegmentDistanceIsTheMinimumOverBothSegments) {
  Rng rng(29);
  for (int trial = 0; trial < 1000; ++trial) {
    const Vec3 ca(rng.Uniform(-0.2, 0.2), rng.Uniform(-0.2, 0.2), rng.Uniform(-0.2, 0.2));
    const Vec3 cb(rng.Uniform(-0.2, 0.2), rng.Uniform(-0.2, 0.2), rng.Uniform(-0.2, 0.2));
    Vec3 aa = Vec3(rng.Uniform(-1, 1), rng.Uniform(-1, 1), rng.Uniform(-1, 1)).normalized();
    Vec3 ab = Vec3(rng.Uniform(-1, 1), rng.Uniform(-1, 1), rng.Uniform(-1, 1)).normalized();
    if (trial % 5 == 0) ab = trial % 10 == 0 ? aa : -aa;  // parallel axes too
    const double ha = rng.Uniform(0, 0.2), hb = rng.Uniform(0, 0.2);
    const double d = SegmentDistance(ca, aa, ha, cb, ab, hb);
    constexpr int kSamples = 400;
    double sampled = INFINITY;
    for (int i = 0; i <= kSamples; ++i) {
      const Vec3 p = ca + aa * (ha * (2.0 * i / kSamples - 1));
      for (int j = 0; j <= kSamples; j += 1) {
        sampled = std::min(sampled, (p - (cb + ab * (hb * (2.0 * j / kSamples - 1)))).norm());
      }
    }
    ASSERT_LE(d, sampled + 1e-12) << "trial " << trial;
    ASSERT_GE(d, sampled - (ha + hb) / kSamples - 1e-12) << "trial " << trial;
  }
}

// Capsules and cylinders the segment test declares apart are apart for FCL too, on poses
// crowded around contact; and the test does settle most of the pairs FCL finds apart.
TEST(SegmentSeparation, PairsDeclaredApartAreApartForFcl) {
  Rng rng(31);
  const std::vector<FclShape> shapes = {std::make_shared<fcl::Capsuled>(0.05, 0.3),
                                        std::make_shared<fcl::Cylinderd>(0.06, 0.25),
                                        std::make_shared<fcl::Capsuled>(0.02, 0.0),
                                        std::make_shared<fcl::Cylinderd>(0.1, 0.02)};
  fcl::CollisionRequestd request;
  request.gjk_solver_type = fcl::GST_INDEP;
  const double margin = 10 * request.gjk_tolerance;
  int apart = 0, settled = 0;
  for (const FclShape& a : shapes) {
    for (const FclShape& b : shapes) {
      const LocalSegment sa = SegmentOf(*a), sb = SegmentOf(*b);
      for (int trial = 0; trial < 3000; ++trial) {
        const fcl::Transform3d X_a = RandomFclPose(rng, 0.12), X_b = RandomFclPose(rng, 0.12);
        fcl::CollisionResultd result;
        const bool fcl_hit = fcl::collide(a.get(), X_a, b.get(), X_b, request, result) > 0;
        const bool declared_apart = SegmentsApart(sa, X_a, sb, X_b, margin);
        ASSERT_FALSE(declared_apart && fcl_hit) << "trial " << trial;
        apart += !fcl_hit;
        settled += declared_apart;
      }
    }
  }
  EXPECT_GT(apart, 3000);
  EXPECT_GT(settled, apart * 8 / 10);
}

// The box tree reports exactly the boxes a sphere meets, as a loop over every box would.
TEST(BoxTree, FindsEveryBoxASphereMeetsAndNoOther) {
  Rng rng(17);
  for (int num_boxes : {1, 2, 3, 7, 40, 300}) {
    std::vector<Vec3> lower, upper;
    std::vector<int> ids;
    for (int k = 0; k < num_boxes; ++k) {
      const Vec3 c(rng.Uniform(-1, 1), rng.Uniform(-1, 1), rng.Uniform(-1, 1));
      const Vec3 h(rng.Uniform(0, 0.3), rng.Uniform(0, 0.3), rng.Uniform(0, 0.05));
      lower.push_back(c - h);
      upper.push_back(c + h);
      ids.push_back(100 + k);
    }
    const BoxTree tree(lower, upper, ids);
    int met = 0;
    for (int q = 0; q < 2000; ++q) {
      const Vec3 c(rng.Uniform(-1.3, 1.3), rng.Uniform(-1.3, 1.3), rng.Uniform(-1.3, 1.3));
      const double r = rng.Uniform(0, 0.4);
      std::set<int> expected, found;
      for (int k = 0; k < num_boxes; ++k) {
        const Vec3 nearest = c.cwiseMax(lower[k]).cwiseMin(upper[k]);
        if ((c - nearest).squaredNorm() < r * r) expected.insert(ids[k]);
      }
      int visits = 0;
      EXPECT_FALSE(tree.Query(c, r, [&](int id) {
        ++visits;
        found.insert(id);
        return false;
      }));
      ASSERT_EQ(found, expected) << num_boxes << " boxes, query " << q;
      EXPECT_EQ(visits, static_cast<int>(found.size())) << "a box reported twice";
      met += !found.empty();
      // A visit that returns true ends the query there.
      if (!expected.empty()) {
        int calls = 0;
        EXPECT_TRUE(tree.Query(c, r, [&](int) { return ++calls == 1; }));
        EXPECT_EQ(calls, 1);
      }
    }
    EXPECT_GT(met, 0) << num_boxes << " boxes";
  }
}

// The arm's broad phase (group spheres, the box tree, the planes apart) only skips pairs that
// cannot touch: on each robot in the shelf, with and without the target held, the colliding
// pairs are those FCL finds when it is run on every pair of the model's lists, posed by
// mj_kinematics.
TEST_F(BroadPhase, ArmChecksAgreeWithEveryPairTestedByFcl) {
  struct Case {
    const char* robot;
    const char* gripper;
  };
  for (const Case& c : {Case{"iiwa14", "reflex"}, Case{"sda10f", "vacuum"}, Case{"baxter", "parallel"}}) {
    SceneRequest request;
    request.robot = c.robot;
    request.gripper = c.gripper;
    request.scene = "shelf";
    const Scene scene = BuildScene(request);
    const RobotModelPtr robot = RobotModel::FromComposition(scene.composed);
    const mjModel* m = robot->mj();
    CollisionSetup plain;
    plain.reference_qpos = robot->KeyframeQpos("start");
    CollisionSetup holding = plain;
    holding.attached_body = mj_name2id(m, mjOBJ_BODY, "target");
    ASSERT_GE(holding.attached_body, 0);
    holding.X_TO = MakeTransform(Vec3(0, 0, 0.08), Quat::Identity());
    for (const CollisionSetup& setup : {plain, holding}) {
      const CollisionModel model(robot, setup);
      EXPECT_LT(model.moving_groups().size(), model.moving().size()) << c.robot;
      CollisionWorkspace ws(model);
      MjDataPtr d(mj_makeData(m));
      fcl::CollisionRequestd fcl_request;
      fcl_request.gjk_solver_type = fcl::GST_INDEP;
      auto collide = [&](const CollisionModel::Geom& a, const fcl::Transform3d& X_a,
                         const CollisionModel::Geom& b, const fcl::Transform3d& X_b) {
        fcl::CollisionResultd result;
        return fcl::collide(a.shape.get(), X_a, b.shape.get(), X_b, fcl_request, result) > 0;
      };
      auto pose = [&](int g) { return FclTransform(d->geom_xpos + 3 * g, d->geom_xmat + 9 * g); };
      const VecX start = robot->ArmConfiguration(setup.reference_qpos);
      Rng rng(23);
      int free = 0;
      constexpr int kConfigurations = 1000;
      for (int trial = 0; trial < kConfigurations; ++trial) {
        // Half near the start (the planner's neighbourhood), half anywhere in the limits.
        VecX q = RandomConfiguration(*robot, rng);
        if (trial % 2 == 0) {
          for (int i = 0; i < q.size(); ++i) {
            q[i] = std::clamp(start[i] + rng.Uniform(-0.8, 0.8), robot->lower()[i], robot->upper()[i]);
          }
        }
        mju_copy(d->qpos, setup.reference_qpos.data(), m->nq);
        robot->SetArmConfiguration(q, d->qpos);
        mj_kinematics(m, d.get());
        const int t = robot->tcp_site();
        const fcl::Transform3d X_WT = FclTransform(d->site_xpos + 3 * t, d->site_xmat + 9 * t);
        std::set<GeomPair> expected;
        const auto& moving = model.moving();
        const auto& statics = model.statics();
        const auto& attached = model.attached();
        for (const auto& [i, j] : model.moving_static_pairs()) {
          if (collide(moving[i], pose(moving[i].mj_geom), statics[j], model.static_poses()[j])) {
            expected.insert(Ordered(moving[i].mj_geom, statics[j].mj_geom));
          }
        }
        for (const auto& [i, j] : model.self_pairs()) {
          if (collide(moving[i], pose(moving[i].mj_geom), moving[j], pose(moving[j].mj_geom))) {
            expected.insert(Ordered(moving[i].mj_geom, moving[j].mj_geom));
          }
        }
        for (const auto& [a, j] : model.attached_static_pairs()) {
          if (collide(attached[a], X_WT * model.X_TA()[a], statics[j], model.static_poses()[j])) {
            expected.insert(Ordered(attached[a].mj_geom, statics[j].mj_geom));
          }
        }
        for (const auto& [a, i] : model.attached_moving_pairs()) {
          if (collide(attached[a], X_WT * model.X_TA()[a], moving[i], pose(moving[i].mj_geom))) {
            expected.insert(Ordered(attached[a].mj_geom, moving[i].mj_geom));
          }
        }
        // The check first, on the last configuration's poses (see above).
        ASSERT_EQ(ConfigurationFree(model, ws, q), expected.empty()) << c.robot << ", configuration " << trial;
        std::set<GeomPair> found;
        for (const auto& [a, b] : CollidingGeomPairs(model, ws, q)) found.insert(Ordered(a, b));
        ASSERT_EQ(found, expected) << c.robot << ", configuration " << trial;
        free += expected.empty();
      }
      EXPECT_GT(free, kConfigurations / 10) << c.robot;
      EXPECT_LT(free, kConfigurations * 9 / 10) << c.robot;
    }
  }
}

class Threads : public testing::MujocoTest {};

TEST_F(Threads, ParallelChecksGiveTheSameVerdicts) {
  SceneRequest request;
  request.robot = "iiwa14";
  request.gripper = "parallel";
  request.scene = "shelf";
  const Scene scene = BuildScene(request);
  const RobotModelPtr robot = RobotModel::FromComposition(scene.composed);
  CollisionSetup setup;
  setup.reference_qpos = robot->KeyframeQpos("start");
  const CollisionModel model(robot, setup);
  Rng rng(9);
  std::vector<VecX> configurations;
  for (int i = 0; i < 3000; ++i) configurations.push_back(RandomConfiguration(*robot, rng));
  std::vector<char> serial(configurations.size());
  {
    CollisionWorkspace ws(model);
    for (size_t i = 0; i < configurations.size(); ++i) {
      serial[i] = ConfigurationFree(model, ws, configurations[i]);
    }
  }
  constexpr int kThreads = 4;
  std::vector<std::vector<char>> parallel(kThreads, std::vector<char>(configurations.size()));
  std::vector<std::thread> threads;
  for (int t = 0; t < kThreads; ++t) {
    threads.emplace_back([&, t] {
      CollisionWorkspace ws(model);
      // Each thread walks the list in its own order (a stride coprime with its length).
      constexpr size_t kStride[kThreads] = {1, 7, 11, 13};
      for (size_t k = 0; k < configurations.size(); ++k) {
        const size_t i = (k * kStride[t]) % configurations.size();
        parallel[t][i] = ConfigurationFree(model, ws, configurations[i]);
      }
    });
  }
  for (auto& thread : threads) thread.join();
  for (int t = 0; t < kThreads; ++t) EXPECT_EQ(parallel[t], serial) << "thread " << t;
  EXPECT_GT(std::count(serial.begin(), serial.end(), 0), 100);
  EXPECT_GT(std::count(serial.begin(), serial.end(), 1), 100);
}

}  // namespace
}  // namespace jist
