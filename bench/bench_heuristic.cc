// Cost of JIST's heuristic on the paper's shelf pick (seed 1) of each robot with the ReFlex
// hand: attaching the goals and the start to R_ee (25,000 vertices, built once into the roadmap
// cache) and the MSMO A* from the goals to the start, per run and per closed vertex.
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

void MakeShelfPick(const std::string& robot, HeuristicSetup& s) {
  ProblemSettings settings;
  settings.seed = 1;
  s.manipulation = MakeProblem(bench::ShelfWithReflex(robot), Task::kPick, settings);
  s.planning = MakePlanningProblem(s.manipulation);
  CompositionRequest composition;
  composition.robot = robot;
  composition.gripper = "reflex";
  s.planning.roadmap = LoadOrBuildRoadmap(composition, {}, CacheDir(), false);
}

void BM_HeuristicCompute(benchmark::State& state, const std::string& robot) {
  const HeuristicSetup& s = bench::OncePerRobot<HeuristicSetup>(robot, MakeShelfPick);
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

BENCHMARK_CAPTURE(BM_HeuristicCompute, iiwa14, std::string("iiwa14"))->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_HeuristicCompute, baxter, std::string("baxter"))->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_HeuristicCompute, sda10f, std::string("sda10f"))->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace jist
