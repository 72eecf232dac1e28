// Costs of a configuration check, an edge (motion) check and a free-flying end-effector check
// on each robot in the shelf, plus forward kinematics and MuJoCo's Jacobian.
#include <map>
#include <memory>

#include <benchmark/benchmark.h>

#include "collision/checks.h"
#include "kinematics/forward.h"
#include "kinematics/steering.h"
#include "bench_setup.h"
#include "scene/scene_builder.h"

namespace jist {
namespace {

struct Setup {
  RobotModelPtr robot;
  std::unique_ptr<CollisionModel> collision;
  std::vector<VecX> configurations;  // random, within limits
  std::vector<VecX> near_start;      // small motions around the start (mostly free)
  std::vector<Transform> tcp_poses;  // end-effector poses around the target
};

void MakeSetup(const std::string& robot_id, Setup& s) {
  const Scene scene = BuildScene(bench::ShelfWithReflex(robot_id));
  s.robot = RobotModel::FromComposition(scene.composed);
  CollisionSetup setup;
  setup.reference_qpos = s.robot->KeyframeQpos("start");
  s.collision = std::make_unique<CollisionModel>(s.robot, setup);
  Rng rng(1);
  const VecX start = s.robot->ArmConfiguration(setup.reference_qpos);
  for (int i = 0; i < 1024; ++i) {
    s.configurations.push_back(RandomConfiguration(*s.robot, rng));
    VecX q = start;
    for (int j = 0; j < q.size(); ++j) q[j] += rng.Uniform(-0.15, 0.15);
    s.near_start.push_back(q);
    const Vec3 p = scene.target().X_WO.translation() +
                   Vec3(rng.Uniform(-0.3, 0.05), rng.Uniform(-0.1, 0.1), rng.Uniform(-0.05, 0.1));
    s.tcp_poses.push_back(MakeTransform(
        p, Quat(Eigen::AngleAxisd(M_PI / 2, Vec3::UnitY())) *
               Quat(Eigen::AngleAxisd(rng.Uniform(-0.3, 0.3), Vec3::UnitX()))));
  }
}

const Setup& SetupFor(const std::string& robot_id) {
  return bench::OncePerRobot<Setup>(robot_id, MakeSetup);
}

void BM_ConfigurationCheck(benchmark::State& state, const std::string& robot) {
  const Setup& s = SetupFor(robot);
  CollisionWorkspace ws(*s.collision);
  size_t i = 0, free = 0;
  for (auto _ : state) {
    free += ConfigurationFree(*s.collision, ws, s.configurations[i++ % s.configurations.size()]);
  }
  state.counters["free_fraction"] = static_cast<double>(free) / state.iterations();
  state.counters["narrowphase_per_check"] =
      static_cast<double>(ws.counters.narrowphase) / ws.counters.configurations;
}

void BM_EdgeCheck(benchmark::State& state, const std::string& robot) {
  // A motion of about 0.15 rad per joint from near the start, at 0.02 rad resolution.
  const Setup& s = SetupFor(robot);
  CollisionWorkspace ws(*s.collision);
  size_t i = 0;
  for (auto _ : state) {
    const VecX& a = s.near_start[i % s.near_start.size()];
    const VecX& b = s.near_start[(i + 1) % s.near_start.size()];
    benchmark::DoNotOptimize(MotionFree(*s.collision, ws, a, b, 0.02));
    ++i;
  }
  state.counters["configurations_per_edge"] =
      static_cast<double>(ws.counters.configurations) / state.iterations();
}

void BM_FreeGripperCheck(benchmark::State& state, const std::string& robot) {
  const Setup& s = SetupFor(robot);
  CollisionWorkspace ws(*s.collision);
  size_t i = 0, free = 0;
  for (auto _ : state) free += GripperPoseFree(*s.collision, ws, s.tcp_poses[i++ % s.tcp_poses.size()]);
  state.counters["free_fraction"] = static_cast<double>(free) / state.iterations();
}

void BM_ForwardKinematics(benchmark::State& state, const std::string& robot) {
  const Setup& s = SetupFor(robot);
  Workspace ws(*s.robot);
  size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(TcpPoseAt(*s.robot, ws, s.configurations[i++ % s.configurations.size()]));
  }
}

// What Jacobian steering does per step: the TCP's chain of bodies, then the Jacobian from the
// joint axes.
void BM_TcpJacobian(benchmark::State& state, const std::string& robot) {
  const Setup& s = SetupFor(robot);
  Workspace ws(*s.robot);
  ArmJacobian J(6, s.robot->num_joints());
  size_t i = 0;
  for (auto _ : state) {
    UpdateKinematics(*s.robot, ws, s.configurations[i++ % s.configurations.size()], Frames::kTcp);
    TcpJacobian(*s.robot, ws, J);
    benchmark::DoNotOptimize(J.data());
  }
}

// MuJoCo's general route: every moving frame, mj_comPos, mj_jacSite.
void BM_Jacobian(benchmark::State& state, const std::string& robot) {
  const Setup& s = SetupFor(robot);
  Workspace ws(*s.robot);
  ArmJacobian J(6, s.robot->num_joints());
  size_t i = 0;
  for (auto _ : state) {
    UpdateKinematicsAndJacobians(*s.robot, ws, s.configurations[i++ % s.configurations.size()]);
    SiteJacobian(*s.robot, ws, s.robot->tcp_site(), J);
    benchmark::DoNotOptimize(J.data());
  }
}

#define JIST_BENCH_ROBOTS(fn)                          \
  BENCHMARK_CAPTURE(fn, iiwa14, std::string("iiwa14")); \
  BENCHMARK_CAPTURE(fn, baxter, std::string("baxter")); \
  BENCHMARK_CAPTURE(fn, sda10f, std::string("sda10f"))

JIST_BENCH_ROBOTS(BM_ConfigurationCheck);
JIST_BENCH_ROBOTS(BM_EdgeCheck);
JIST_BENCH_ROBOTS(BM_FreeGripperCheck);
JIST_BENCH_ROBOTS(BM_ForwardKinematics);
JIST_BENCH_ROBOTS(BM_TcpJacobian);
JIST_BENCH_ROBOTS(BM_Jacobian);

}  // namespace
}  // namespace jist
