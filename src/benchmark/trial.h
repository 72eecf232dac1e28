// One benchmark trial: (setup, clutter seed, planner) -> a TrialRecord.
//
//   problem = MakeProblem(scene of the setup with this seed, task)   // deterministic per seed
//   rng     = Rng(PlannerSeed(seed, planner))
//   result  = planner.solve(problem, settings, time limit + iteration cap, rng)
//   record  = outcome, checkpoint costs, counters, clearance, MuJoCo validity, [execution]
//
// A trial creates its own problem and workspaces; what it shares (the suite, the roadmaps) is
// immutable, so trials run on any thread in any order with the same outcome.
#pragma once

#include <atomic>
#include <functional>
#include <string>
#include <vector>

#include "benchmark/records.h"
#include "benchmark/suite.h"
#include "jist/ee_roadmap.h"
#include "jist/plan_result.h"
#include "jist/planning_problem.h"
#include "manipulation/problem.h"

namespace jist::bench {

/// Executes a solved plan and returns its verdict (e.g. "grasped", "dropped"); optional.
using Executor = std::function<std::string(const ManipulationProblem&, const PlanningProblem&,
                                           const PlanResult&)>;

/// What every trial of a run shares (immutable while trials run).
struct TrialContext {
  const BenchSuite* suite = nullptr;
  /// Per setup: JIST's end-effector roadmap, null when no planner of the suite needs one.
  std::vector<EeRoadmapPtr> roadmaps;
  /// Set to stop running trials early (their records are then not valid outcomes).
  const std::atomic<bool>* cancel = nullptr;
  Executor execute;  ///< empty: not executed
};

/// The seed of a trial's planner Rng: a function of the clutter seed and the planner's name
/// only, so the same trial draws the same numbers in every run, shard and thread.
uint64_t PlannerSeed(uint64_t seed, const std::string& planner);

/// The scene request of a setup for one clutter seed.
SceneRequest SetupScene(const BenchSetup& setup, uint64_t seed);

/// Runs one trial. A problem MakeProblem rejects (InputError) is recorded with status
/// kProblemErrorStatus; an InputError from the planner (bad settings) propagates.
TrialRecord RunTrial(const TrialContext& context, int setup_index, int trial, int planner_index);

/// Fills the record's outcome fields from a planner's result (checkpoint costs from its
/// history), without the path checks; exposed for tests.
void RecordResult(const BenchSuite& suite, const PlanResult& result, TrialRecord& record);

}  // namespace jist::bench
