// The pieces of the baseline planners (Grasp-RRT, IK-BiRRT, RRT*, CHOMP): the DISP objective
// against PathCost, the IK goal configurations, CHOMP's analytic signed distances against FCL
// and its body spheres; and their own properties (RRT* improves, CHOMP returns only what the
// checker passes). What every planner promises is in test_planner_contract.cc.
#include <algorithm>
#include <map>
#include <memory>
#include <mutex>

#include <gtest/gtest.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>

#include "collision/checks.h"
#include "common/check.h"
#include "baselines/chomp.h"
#include "baselines/common.h"
#include "baselines/ompl_glue.h"
#include "baselines/signed_distance.h"
#include "planning/path_tools.h"
#include "planners/registry.h"
#include "kinematics/disp.h"
#include "kinematics/forward.h"
#include "kinematics/steering.h"
#include "manipulation/problem.h"
#include "support/test_support.h"

namespace jist {
namespace {

// Problems are built once per test program (composition and goal sets take a second each).
const PlanningProblem& Problem(const std::string& robot, const std::string& gripper,
                               const std::string& scene, uint64_t seed, Task task = Task::kPick) {
  static std::mutex mutex;
  static std::map<std::string, std::unique_ptr<PlanningProblem>> cache;
  const std::string key = robot + "/" + gripper + "/" + scene + "/" + std::to_string(seed) + "/" +
                          TaskName(task);
  std::lock_guard<std::mutex> lock(mutex);
  auto& slot = cache[key];
  if (!slot) {
    SceneRequest r;
    r.robot = robot;
    r.gripper = gripper;
    r.scene = scene;
    r.seed = seed;
    slot = std::make_unique<PlanningProblem>(MakePlanningProblem(MakeProblem(r, task)));
  }
  return *slot;
}

const PlanningProblem& EasyProblem() { return Problem("iiwa14", "parallel", "table", 1); }

// --- DISP objective ------------------------------------------------------------------------

class DispObjectiveTest : public testing::MujocoTest {};

TEST_F(DispObjectiveTest, EqualsPathCostAtItsResolutionAndBoundsItBelowWhenCoarser) {
  const PlanningProblem& p = EasyProblem();
  CollisionWorkspace ws(*p.collision);
  Rng rng(5);
  OmplSpace space(p, &ws, 0.02, rng);
  const DispObjective fine(space.si, p, &ws.kin, 0.02);
  const DispObjective coarse(space.si, p, &ws.kin, 0.1);
  const DispObjective ends(space.si, p, &ws.kin, 0.0);
  ob::State* a = space.si->allocState();
  ob::State* b = space.si->allocState();
  for (int i = 0; i < 20; ++i) {
    const VecX qa = RandomConfiguration(*p.robot, rng);
    const VecX qb = qa + 0.5 * (RandomConfiguration(*p.robot, rng) - qa);
    space.ToState(qa, a);
    space.ToState(qb, b);
    const double exact = PathCost(p, ws.kin, {qa, qb});
    EXPECT_NEAR(fine.motionCost(a, b).value(), exact, 1e-9 * exact);
    EXPECT_NEAR(fine.motionCost(b, a).value(), exact, 1e-9 * exact) << "symmetric";
    EXPECT_LE(coarse.motionCost(a, b).value(), exact + 1e-12);
    const double direct =
        Disp(p.hull(), TcpPoseAt(*p.robot, ws.kin, qa), TcpPoseAt(*p.robot, ws.kin, qb));
    EXPECT_NEAR(ends.motionCost(a, b).value(), direct, 1e-9);
    EXPECT_LE(direct, coarse.motionCost(a, b).value() + 1e-12);
  }
  space.si->freeState(a);
  space.si->freeState(b);
}

// --- IK goal configurations ----------------------------------------------------------------

class GoalIk : public testing::MujocoTest {};

TEST_F(GoalIk, SolutionsReachTheirGoalCollisionFreeWithinLimitsAndPerGoalQuota) {
  const PlanningProblem& p = EasyProblem();
  CollisionWorkspace ws(*p.collision);
  GoalIkSettings settings;
  settings.per_goal = 2;
  settings.attempts = 6;
  Rng rng(11);
  GoalIkSolver solver(p, ws, settings, rng);
  uint64_t iterations = 0;
  SolveGoalIk(solver, rng, Termination(), &iterations);
  EXPECT_TRUE(solver.Exhausted());
  ASSERT_FALSE(solver.solutions().empty());
  EXPECT_EQ(iterations, solver.attempts());
  EXPECT_LE(solver.attempts(), static_cast<uint64_t>(settings.attempts) * p.goals.size());
  std::map<int, int> per_goal;
  for (const GoalConfiguration& c : solver.solutions()) {
    EXPECT_EQ(ReachedGoal(p, ws.kin, c.q), c.goal);
    EXPECT_TRUE(p.robot->WithinLimits(c.q));
    EXPECT_TRUE(ConfigurationFree(*p.collision, ws, c.q));
    ++per_goal[c.goal];
  }
  for (const auto& [goal, count] : per_goal) EXPECT_LE(count, settings.per_goal) << goal;
  // The iteration cap bounds the attempts.
  Rng rng2(11);
  GoalIkSolver capped(p, ws, settings, rng2);
  uint64_t few = 0;
  SolveGoalIk(capped, rng2, Termination::AfterIterations(5), &few);
  EXPECT_EQ(few, 5u);
  EXPECT_EQ(capped.attempts(), 5u);
}

// --- signed distances ----------------------------------------------------------------------

class Sdf : public testing::MujocoTest {};

struct Primitive {
  int mj_type;
  Vec3 size;
  std::shared_ptr<fcl::CollisionGeometryd> fcl;
};

std::vector<Primitive> Primitives() {
  return {
      {mjGEOM_SPHERE, Vec3(0.1, 0, 0), std::make_shared<fcl::Sphered>(0.1)},
      {mjGEOM_CAPSULE, Vec3(0.05, 0.1, 0), std::make_shared<fcl::Capsuled>(0.05, 0.2)},
      {mjGEOM_CYLINDER, Vec3(0.06, 0.12, 0), std::make_shared<fcl::Cylinderd>(0.06, 0.24)},
      {mjGEOM_BOX, Vec3(0.1, 0.05, 0.2), std::make_shared<fcl::Boxd>(0.2, 0.1, 0.4)},
  };
}

TEST_F(Sdf, AnalyticDistancesMatchFclOnPrimitives) {
  Rng rng(7);
  const double probe = 0.02;  // radius of the sphere measured against the shape
  fcl::DistanceRequestd distance_request;
  distance_request.gjk_solver_type = fcl::GST_INDEP;
  const fcl::Sphered sphere(probe);
  int outside = 0, inside = 0;
  for (const Primitive& shape : Primitives()) {
    for (int i = 0; i < 600; ++i) {
      // A random pose of the shape and a random probe centre around it.
      const Quat R = Quat(rng.Normal(), rng.Normal(), rng.Normal(), rng.Normal()).normalized();
      fcl::Transform3d X_WG = fcl::Transform3d::Identity();
      X_WG.linear() = R.toRotationMatrix();
      X_WG.translation() = Vec3(rng.Uniform(-1, 1), rng.Uniform(-1, 1), rng.Uniform(-1, 1));
      const Vec3 p_G(rng.Uniform(-0.3, 0.3), rng.Uniform(-0.3, 0.3), rng.Uniform(-0.3, 0.3));
      const Vec3 p_W = X_WG * p_G;
      double d;
      Vec3 grad;
      ASSERT_TRUE(PrimitiveSignedDistance(shape.mj_type, shape.size, p_G, &d, &grad));
      const double clearance = d - probe;
      fcl::Transform3d X_WS = fcl::Transform3d::Identity();
      X_WS.translation() = p_W;
      if (clearance > 1e-3) {
        fcl::DistanceResultd result;
        const double fcl_d =
            fcl::distance(&sphere, X_WS, shape.fcl.get(), X_WG, distance_request, result);
        EXPECT_NEAR(clearance, fcl_d, 1e-6) << "type " << shape.mj_type;
        ++outside;
      } else if (clearance < -1e-3) {
        fcl::CollisionRequestd request;
        fcl::CollisionResultd result;
        EXPECT_GT(fcl::collide(&sphere, X_WS, shape.fcl.get(), X_WG, request, result), 0u)
            << "type " << shape.mj_type;
        ++inside;
      }
      // The gradient is the derivative (away from the medial axis where it jumps).
      const double h = 1e-6;
      Vec3 numeric;
      bool smooth = true;
      for (int k = 0; k < 3; ++k) {
        Vec3 e = Vec3::Zero();
        e[k] = h;
        double dp, dm;
        Vec3 gp, gm;
        PrimitiveSignedDistance(shape.mj_type, shape.size, p_G + e, &dp, &gp);
        PrimitiveSignedDistance(shape.mj_type, shape.size, p_G - e, &dm, &gm);
        numeric[k] = (dp - dm) / (2 * h);
        smooth = smooth && (gp - gm).norm() < 1e-3;
      }
      if (smooth) {
        EXPECT_LT((numeric - grad).norm(), 1e-5) << "type " << shape.mj_type;
      }
    }
  }
  EXPECT_GT(outside, 1200);
  EXPECT_GT(inside, 50);
  // The plane: the half-space below z = 0.
  double d;
  Vec3 grad;
  ASSERT_TRUE(PrimitiveSignedDistance(mjGEOM_PLANE, Vec3::Zero(), Vec3(0.3, -2, 0.25), &d, &grad));
  EXPECT_DOUBLE_EQ(d, 0.25);
  EXPECT_EQ(grad, Vec3::UnitZ());
  ASSERT_TRUE(PrimitiveSignedDistance(mjGEOM_PLANE, Vec3::Zero(), Vec3(0, 0, -0.1), &d, &grad));
  EXPECT_DOUBLE_EQ(d, -0.1);
  EXPECT_FALSE(PrimitiveSignedDistance(mjGEOM_ELLIPSOID, Vec3::Ones(), Vec3::Zero(), &d, &grad));
}

TEST_F(Sdf, TheSceneFieldAgreesWithFclOnTheStaticGeomsOfAScene) {
  // At random points, the field's distance from a sphere to each static geom equals FCL's
  // sphere-shape distance (when clear), and the broad phase's bound is below it.
  const PlanningProblem& p = EasyProblem();
  const CollisionModel& model = *p.collision;
  const SceneSdf sdf(model);
  ASSERT_EQ(sdf.size(), static_cast<int>(model.statics().size()));
  fcl::DistanceRequestd request;
  request.gjk_solver_type = fcl::GST_INDEP;
  Rng rng(2);
  int compared = 0;
  for (int i = 0; i < 300; ++i) {
    const Vec3 p_W(rng.Uniform(-1, 1), rng.Uniform(-1, 1), rng.Uniform(0, 1.5));
    const double r = 0.03;
    const fcl::Sphered sphere(r);
    fcl::Transform3d X = fcl::Transform3d::Identity();
    X.translation() = p_W;
    for (int j = 0; j < sdf.size(); ++j) {
      Vec3 grad;
      const double d = sdf.Distance(j, p_W, r, &grad);
      EXPECT_LE(sdf.LowerBound(j, p_W, r), d + 1e-9);
      if (d < 1e-3) continue;
      const int type = model.robot().mj()->geom_type[model.statics()[j].mj_geom];
      if (type == mjGEOM_PLANE) continue;  // FCL's half-space distance is not a Euclidean one
      fcl::DistanceResultd result;
      const double expected = fcl::distance(&sphere, X, model.statics()[j].shape.get(),
                                            model.static_poses()[j], request, result);
      EXPECT_NEAR(d, expected, 1e-6) << "static geom " << j;
      ++compared;
    }
  }
  EXPECT_GT(compared, 1000);
}

TEST_F(Sdf, BodySpheresCoverEveryMovingGeomAndStayNearIt) {
  const PlanningProblem& p = Problem("iiwa14", "reflex", "table", 1);
  const CollisionModel& model = *p.collision;
  const mjModel* m = model.robot().mj();
  const std::vector<BodySphere> spheres = MakeBodySpheres(model);
  Rng rng(4);
  for (size_t i = 0; i < model.moving().size(); ++i) {
    const int g = model.moving()[i].mj_geom;
    const Vec3 size(m->geom_size[3 * g], m->geom_size[3 * g + 1], m->geom_size[3 * g + 2]);
    std::vector<const BodySphere*> mine;
    for (const BodySphere& s : spheres) {
      if (!s.attached && s.geom == static_cast<int>(i)) mine.push_back(&s);
    }
    ASSERT_FALSE(mine.empty()) << "geom " << g;
    double d;
    Vec3 grad;
    for (const BodySphere* s : mine) {
      EXPECT_EQ(s->mj_body, m->geom_bodyid[g]);
      // Centres inside the geom, radii no larger than the geom's bounding sphere.
      ASSERT_TRUE(PrimitiveSignedDistance(m->geom_type[g], size, s->centre_G, &d, &grad));
      EXPECT_LE(d, 1e-12);
      EXPECT_LE(s->radius, m->geom_rbound[g] + 1e-12);
    }
    // Every point of the geom is inside some sphere.
    const double r = m->geom_rbound[g];
    int tested = 0;
    for (int k = 0; k < 2000; ++k) {
      const Vec3 q(rng.Uniform(-r, r), rng.Uniform(-r, r), rng.Uniform(-r, r));
      PrimitiveSignedDistance(m->geom_type[g], size, q, &d, &grad);
      if (d > 0) continue;
      ++tested;
      bool covered = false;
      for (const BodySphere* s : mine) covered = covered || (q - s->centre_G).norm() <= s->radius + 1e-9;
      ASSERT_TRUE(covered) << "geom " << g << " point " << q.transpose();
    }
    EXPECT_GT(tested, 0);
  }
  // Each sphere is tested against the static geoms its geom is paired with.
  for (const BodySphere& s : spheres) {
    for (int j : s.statics) {
      bool paired = false;
      for (const auto& [a, b] : model.moving_static_pairs()) paired = paired || (a == s.geom && b == j);
      EXPECT_TRUE(paired);
    }
  }
}

// --- per-planner properties ----------------------------------------------------------------

class RrtStar : public testing::MujocoTest {};

TEST_F(RrtStar, KeepsImprovingAndItsAnytimeCostsNeverIncrease) {
  const PlanningProblem& p = EasyProblem();
  Rng rng(1);
  const PlanResult r =
      FindPlanner("rrtstar").solve(p, {}, Termination::AfterIterations(3000), rng);
  ASSERT_TRUE(r.solved()) << r.message;
  ASSERT_GE(r.history.size(), 2u) << "RRT* improved on its first solution";
  for (size_t i = 1; i < r.history.size(); ++i) {
    EXPECT_LT(r.history[i].cost, r.history[i - 1].cost);
  }
  EXPECT_DOUBLE_EQ(r.history.back().cost, r.cost);
  // Anytime: it used the whole budget.
  EXPECT_EQ(r.counters.iterations, 3000u);
}

class Chomp : public testing::MujocoTest {};

TEST_F(Chomp, ReturnsItsTrajectoryOnlyWhenTheCheckerPassesIt) {
  const PlanningProblem& p = EasyProblem();
  ChompSettings settings;
  settings.waypoints = 25;
  Rng rng(2);
  const PlanResult r = SolveChomp(p, settings, Termination::AfterIterations(600), rng);
  ASSERT_TRUE(r.solved()) << r.message;
  ASSERT_EQ(r.path.size(), 27u) << "start, the waypoints, the goal configuration";
  CollisionWorkspace ws(*p.collision);
  for (size_t i = 1; i < r.path.size(); ++i) {
    EXPECT_TRUE(MotionFree(*p.collision, ws, r.path[i - 1], r.path[i], settings.collision_resolution));
  }
  // Without an obstacle term and without restarts' perturbation, the optimum is the straight
  // line to the goal configuration, which the smoothness steps approach.
  settings.obstacle = 0;
  settings.perturbation = 0;
  Rng rng2(2);
  const PlanResult straight = SolveChomp(p, settings, Termination::AfterIterations(300), rng2);
  if (straight.solved()) {
    const VecX& a = straight.path.front();
    const VecX& b = straight.path.back();
    for (size_t t = 1; t + 1 < straight.path.size(); ++t) {
      const VecX line = a + (b - a) * (double(t) / (straight.path.size() - 1));
      EXPECT_LT((straight.path[t] - line).cwiseAbs().maxCoeff(), 1e-6);
    }
  }
}

TEST_F(Chomp, PlansAPlaceWithTheHeldObjectAmongItsSpheres) {
  const PlanningProblem& p = Problem("iiwa14", "parallel", "table", 2, Task::kPlace);
  ASSERT_FALSE(p.collision->attached().empty());
  const std::vector<BodySphere> spheres = MakeBodySpheres(*p.collision);
  int attached = 0;
  for (const BodySphere& s : spheres) attached += s.attached ? 1 : 0;
  EXPECT_GT(attached, 0);
  ChompSettings settings;
  Rng rng(3);
  const PlanResult r = SolveChomp(p, settings, Termination::AfterIterations(1500), rng);
  ASSERT_TRUE(r.solved()) << r.message;
  const PathValidation v = ValidatePathWithMujoco(p, r.path);
  EXPECT_TRUE(v.valid) << v.reason;
}

}  // namespace
}  // namespace jist
