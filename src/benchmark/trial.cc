#include "benchmark/trial.h"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "collision/checks.h"
#include "common/check.h"
#include "common/hash.h"
#include "common/rng.h"
#include "planning/path_tools.h"
#include "planners/registry.h"
#include "planners/solve.h"
#include "planning/termination.h"

namespace jist::bench {
namespace {

double SecondsSince(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace

uint64_t PlannerSeed(uint64_t seed, const std::string& planner) {
  uint64_t h = Fnv1a(planner);
  h = Fnv1a(&seed, sizeof(seed), h);
  return Rng(h).Next();
}

SceneRequest SetupScene(const BenchSetup& setup, uint64_t seed) {
  SceneRequest request;
  request.robot = setup.robot;
  request.gripper = setup.gripper;
  request.arm = setup.arm;
  request.scene = setup.scene;
  request.seed = seed;
  request.objects = setup.objects;
  return request;
}

void RecordResult(const BenchSuite& suite, const PlanResult& result, TrialRecord& r) {
  r.status = PlanStatusName(result.status);
  r.solved = result.solved();
  r.message = result.solved() ? "" : result.message;
  r.cost = result.solved() ? result.cost : std::numeric_limits<double>::infinity();
  r.counters = result.counters;
  r.history = result.history;
  r.time_to_first = result.solved() ? result.time_to_first : -1;
  r.first_iteration = result.history.empty() ? -1 : int64_t(result.history.front().iteration);
  r.waypoints = static_cast<int>(result.path.size());
  r.checkpoint_costs.clear();
  for (double c : suite.checkpoints) r.checkpoint_costs.push_back(CostAt(r.history, suite.axis(), c));
}

TrialProblem MakeTrialProblem(const BenchSetup& setup, uint64_t seed, bool follow_up) {
  TrialProblem out;
  const auto t0 = std::chrono::steady_clock::now();
  try {
    ProblemSettings settings;
    settings.seed = seed;
    settings.check_follow_up = follow_up;
    out.problem = std::make_shared<const ManipulationProblem>(
        MakeProblem(SetupScene(setup, seed), setup.task, settings));
  } catch (const InputError& e) {
    out.error = e.what();
  }
  out.time = SecondsSince(t0);
  return out;
}

TrialRecord RunBenchTrial(const TrialContext& context, int setup_index, int trial,
                          int planner_index) {
  const BenchSuite& suite = *context.suite;
  const TrialProblem problem = MakeTrialProblem(
      suite.setups.at(setup_index), suite.seed_base + static_cast<uint64_t>(trial), suite.follow_up);
  return RunBenchTrial(context, problem, setup_index, trial, planner_index);
}

TrialRecord RunBenchTrial(const TrialContext& context, const TrialProblem& trial_problem,
                          int setup_index, int trial, int planner_index) {
  const BenchSuite& suite = *context.suite;
  const BenchSetup& setup = suite.setups.at(setup_index);
  TrialRecord r;
  r.setup_index = setup_index;
  r.planner_index = planner_index;
  r.trial = trial;
  r.seed = suite.seed_base + static_cast<uint64_t>(trial);
  r.setup = setup.id;
  r.robot = setup.robot;
  r.gripper = setup.gripper;
  r.arm = setup.arm;
  r.scene = setup.scene;
  r.task = TaskName(setup.task);
  r.planner = suite.planners.at(planner_index);
  r.checkpoint_costs.assign(suite.checkpoints.size(), std::numeric_limits<double>::infinity());

  // 1. The problem for this seed (the same for every planner).
  r.time_problem = trial_problem.time;
  if (trial_problem.problem == nullptr) {
    r.status = kProblemErrorStatus;
    r.message = trial_problem.error;
    return r;
  }
  const ManipulationProblem& problem = *trial_problem.problem;
  r.goals = static_cast<int>(problem.goals.size());
  PlanningProblem planning = MakePlanningProblem(problem);
  const PlannerInfo& planner = FindPlanner(r.planner);
  if (planner.needs_roadmap) {
    planning.roadmap = context.roadmaps.at(setup_index);
    JIST_DEMAND(planning.roadmap != nullptr, "setup ", setup.id, ": planner ", r.planner,
                " needs a roadmap and none was prepared");
  }

  // 2. Plan within the budget.
  SolveRequest solve{.planner = r.planner,
                     .time_limit = suite.time_limit,
                     .iteration_limit = suite.iteration_limit,
                     .cancel = context.cancel};
  if (auto it = suite.planner_settings.find(r.planner); it != suite.planner_settings.end()) {
    solve.options = it->second;
  }
  Rng rng(PlannerSeed(r.seed, r.planner));
  const PlanResult result = Solve(planning, solve, rng);
  RecordResult(suite, result, r);

  // 3. Check the path: clearance at its waypoints, MuJoCo's own contacts along it; then run it.
  if (result.solved() && !result.path.empty()) {
    const auto t1 = std::chrono::steady_clock::now();
    CollisionWorkspace ws(*planning.collision);
    double clearance = std::numeric_limits<double>::infinity();
    for (const VecX& q : result.path) {
      clearance = std::min(clearance, Clearance(*planning.collision, ws, q));
    }
    r.clearance = clearance;
    const PathValidation validation = ValidatePathWithMujoco(planning, result.path);
    r.valid = validation.valid;
    r.validation = validation.valid ? "" : validation.reason;
    r.time_validation = SecondsSince(t1);
  } else if (result.solved()) {
    r.validation = "the planner returned no waypoints";
  }
  if (result.solved() && context.execute) {
    const ExecutionOutcome outcome = context.execute(problem, planning, result, r);
    r.execution = outcome.verdict;
    r.execution_reason = outcome.reason;
    r.hold_slip = outcome.hold_slip;
    r.hold_turn = outcome.hold_turn;
    r.place_error = outcome.place_error;
    r.place_turn = outcome.place_turn;
    r.image_check = outcome.image_check;
    r.image_reason = outcome.image_reason;
  }
  return r;
}

}  // namespace jist::bench
