// One benchmark trial: (setup, clutter seed, planner) -> a TrialRecord.
//
//   problem = MakeProblem(scene of the setup with this seed, task)   // deterministic per seed
//   rng     = Rng(PlannerSeed(seed, planner))
//   result  = planner.solve(problem, settings, time limit + iteration cap, rng)
//   record  = outcome, checkpoint costs, counters, clearance, MuJoCo validity, [execution]
//
// A trial creates its own workspaces; what it shares (the suite, the roadmaps, its seed's
// problem) is immutable, so trials run on any thread in any order with the same outcome.
#pragma once

#include <atomic>
#include <functional>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "benchmark/records.h"
#include "benchmark/suite.h"
#include "jist/ee_roadmap.h"
#include "planning/plan_result.h"
#include "planning/planning_problem.h"
#include "manipulation/problem.h"

namespace jist::bench {

/// What executing a solved plan gave: the verdict and, where the run got that far, its
/// margins (how close a success came to failing).
struct ExecutionOutcome {
  std::string verdict;  ///< "success" or the failure's name ("dropped", "fingers_blocked", ...)
  std::string reason;   ///< the executor's one sentence on it
  /// Pick, when the hold decided the verdict: how far the grasp point slid from the TCP (m)
  /// and how far the object turned in the gripper (rad) during the hold. NaN otherwise.
  double hold_slip = std::numeric_limits<double>::quiet_NaN();
  double hold_turn = std::numeric_limits<double>::quiet_NaN();
  /// Place, when the object came to rest: its distance (m) and rotation (rad; a cylinder's
  /// tilt) from the placement. NaN otherwise.
  double place_error = std::numeric_limits<double>::quiet_NaN();
  double place_turn = std::numeric_limits<double>::quiet_NaN();
  /// The image check's verdict beside the physics verdict ("success", "failure",
  /// "not_visible"; empty when not checked) and its one-sentence reason.
  std::string image_check;
  std::string image_reason;
};

struct TrialRecord;

/// Executes a solved plan; optional. The record names the trial (setup, seed, planner).
using Executor = std::function<ExecutionOutcome(const ManipulationProblem&,
                                                const PlanningProblem&, const PlanResult&,
                                                const TrialRecord&)>;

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

/// The problem of one (setup, seed): built once and shared, read-only, by the trials of every
/// planner on that seed (MakeProblem is deterministic per seed).
struct TrialProblem {
  std::shared_ptr<const ManipulationProblem> problem;  ///< null when MakeProblem rejected it
  std::string error;  ///< MakeProblem's InputError message, when it did
  double time = 0;    ///< s, measured
};
TrialProblem MakeTrialProblem(const BenchSetup& setup, uint64_t seed, bool follow_up);

/// Runs one trial on its seed's problem. A problem MakeProblem rejected is recorded with
/// status kProblemErrorStatus (the planner does not run); an InputError from the planner (bad
/// settings) propagates.
TrialRecord RunBenchTrial(const TrialContext& context, const TrialProblem& problem,
                          int setup_index, int trial, int planner_index);
/// The same, making the problem first.
TrialRecord RunBenchTrial(const TrialContext& context, int setup_index, int trial,
                          int planner_index);

/// Fills the record's outcome fields from a planner's result (checkpoint costs from its
/// history), without the path checks; exposed for tests.
void RecordResult(const BenchSuite& suite, const PlanResult& result, TrialRecord& record);

}  // namespace jist::bench
