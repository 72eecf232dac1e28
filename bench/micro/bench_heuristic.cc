// Cost of JIST's heuristic on the paper's shelf pick (seed 1) of each robot with the ReFlex
// hand, and on the SDA10F + vacuum shelf pick and place (where the A* is most of the time to a
// first solution): attaching the goals and the start to R_ee (25,000 vertices, built once into
// the roadmap cache) and the MSMO A* from the goals to the start, per run and per closed vertex.
#include <cmath>

#include <benchmark/benchmark.h>

#include "bench_setup.h"
#include "common/data_dir.h"
#include "jist/ee_heuristic.h"
#include "jist/ee_roadmap.h"
#include "manipulation/problem.h"

namespace jist {
namespace {

struct HeuristicSetup {
  ManipulationProblem manipulation;
  PlanningProblem planning;
};

struct ShelfCase {
  std::string robot, gripper;
  Task task;
};

void MakeShelfProblem(const ShelfCase& c, HeuristicSetup& s) {
  ProblemSettings settings;
  settings.seed = 1;
  SceneRequest scene = bench::ShelfWithReflex(c.robot);
  scene.gripper = c.gripper;
  s.manipulation = MakeProblem(scene, c.task, settings);
  s.planning = MakePlanningProblem(s.manipulation);
  CompositionRequest composition;
  composition.robot = c.robot;
  composition.gripper = c.gripper;
  s.planning.roadmap = LoadOrBuildRoadmap(composition, {}, CacheDir(), false);
}

void BM_HeuristicCompute(benchmark::State& state, const ShelfCase& c) {
  const std::string key = c.robot + "/" + c.gripper + "/" + (c.task == Task::kPick ? "pick" : "place");
  const HeuristicSetup& s = bench::OncePerRobot<HeuristicSetup>(
      key, [&](const std::string&, HeuristicSetup& out) { MakeShelfProblem(c, out); });
  CollisionWorkspace ws(*s.planning.collision);
  EeHeuristic heuristic;
  uint64_t closed = 0;
  for (auto _ : state) {
    heuristic.Compute(s.planning, ws, EeHeuristicSettings{});
    closed += heuristic.expansions();
  }
  state.counters["closed_vertices"] = static_cast<double>(heuristic.expansions());
  state.counters["goals"] = static_cast<double>(s.planning.goals.size());
  state.counters["per_closed_vertex"] = benchmark::Counter(
      static_cast<double>(closed), benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
  state.counters["gripper_checks_per_run"] =
      static_cast<double>(ws.counters.gripper_poses) / state.iterations();
}

// The attachment's nearest-neighbour query in R_ee (DISP over stacked hull points): the
// ceil(log |V|) nearest roadmap vertices of one pose, for the roadmap vertices themselves
// taken in turn (the goals and corridors of a problem lie among them).
void BM_RoadmapNearest(benchmark::State& state, const ShelfCase& c) {
  const std::string key = c.robot + "/" + c.gripper + "/" + (c.task == Task::kPick ? "pick" : "place");
  const HeuristicSetup& s = bench::OncePerRobot<HeuristicSetup>(
      key, [&](const std::string&, HeuristicSetup& out) { MakeShelfProblem(c, out); });
  const EeRoadmap& roadmap = *s.planning.roadmap;
  const int k = static_cast<int>(std::ceil(std::log(double(roadmap.num_vertices()))));
  std::vector<int> ids(k);
  std::vector<double> dists(k);
  int v = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(roadmap.index().Nearest(roadmap.hull(v), k, ids.data(), dists.data()));
    v = (v + 7919) % roadmap.num_vertices();
  }
  state.counters["dim"] = roadmap.dim();
  state.counters["k"] = k;
}

BENCHMARK_CAPTURE(BM_HeuristicCompute, iiwa14, ShelfCase{"iiwa14", "reflex", Task::kPick})
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_HeuristicCompute, baxter, ShelfCase{"baxter", "reflex", Task::kPick})
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_HeuristicCompute, sda10f, ShelfCase{"sda10f", "reflex", Task::kPick})
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_HeuristicCompute, sda10f_vacuum_pick, ShelfCase{"sda10f", "vacuum", Task::kPick})
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_HeuristicCompute, sda10f_vacuum_place,
                  ShelfCase{"sda10f", "vacuum", Task::kPlace})
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_RoadmapNearest, sda10f_reflex, ShelfCase{"sda10f", "reflex", Task::kPick});
BENCHMARK_CAPTURE(BM_RoadmapNearest, sda10f_vacuum, ShelfCase{"sda10f", "vacuum", Task::kPick});

}  // namespace
}  // namespace jist
