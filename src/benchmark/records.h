// What a benchmark run keeps: one record per trial and planner, the suite it ran, and where and
// when each slice ran. Records are written as `records.json` (format "jist-bench-records/1"),
// the input of `jist bench-merge`, and every other output (CSV, summary, OMPL logs, plots) is
// made from them, so a merged set of shards gives the same outputs as one run.
//
// Deterministic fields depend only on (setup, planner, seed) when the suite caps iterations:
// status, solved, cost, checkpoint costs, iterations, counters, path, clearance, validity,
// the history's costs and iterations. Fields named time_* (and the history's times) are
// wall-clock measurements and vary from run to run.
#pragma once

#include <cstdint>
#include <filesystem>
#include <limits>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "benchmark/suite.h"
#include "planning/plan_result.h"

namespace jist::bench {

inline constexpr const char* kRecordsFormat = "jist-bench-records/1";

/// Status of a trial whose problem could not be set up (MakeProblem rejected the seed, e.g. a
/// place with no post-grasp start); the planner did not run. Counts as a failure.
inline constexpr const char* kProblemErrorStatus = "problem_error";

struct TrialRecord {
  // --- which trial
  int setup_index = 0;    ///< into suite.setups
  int planner_index = 0;  ///< into suite.planners
  int trial = 0;          ///< 0 .. trials-1
  uint64_t seed = 0;      ///< clutter seed: suite.seed_base + trial
  std::string setup, robot, gripper, arm, scene, task, planner;

  // --- the outcome (deterministic under an iteration cap)
  std::string status;     ///< PlanStatusName or kProblemErrorStatus
  bool solved = false;
  std::string message;    ///< why not solved
  int goals = 0;          ///< size of the goal set
  double cost = std::numeric_limits<double>::infinity();  ///< final DISP cost (inf: none)
  /// Best cost at each of suite.checkpoints on suite.axis() (inf: none yet).
  std::vector<double> checkpoint_costs;
  int64_t first_iteration = -1;  ///< iteration of the first solution (-1: none)
  PlanCounters counters;  ///< its time_* members are measurements
  int waypoints = 0;
  double clearance = std::numeric_limits<double>::quiet_NaN();  ///< m, min over waypoints
  bool valid = false;     ///< ValidatePathWithMujoco (solved trials)
  std::string validation; ///< its reason when not valid
  std::string execution;  ///< the executor's verdict; empty when not executed
  std::string execution_reason;  ///< the executor's sentence on it
  /// The executor's margins (ExecutionOutcome): NaN when not executed or not reached.
  double hold_slip = std::numeric_limits<double>::quiet_NaN();   ///< m
  double hold_turn = std::numeric_limits<double>::quiet_NaN();   ///< rad
  double place_error = std::numeric_limits<double>::quiet_NaN(); ///< m
  double place_turn = std::numeric_limits<double>::quiet_NaN();  ///< rad
  /// The image check's verdict ("success", "failure", "not_visible"; empty when not executed)
  /// and its reason.
  std::string image_check;
  std::string image_reason;
  std::vector<Improvement> history;  ///< improvements (times are measurements)

  // --- measurements (wall clock, seconds)
  double time_to_first = -1;   ///< -1: none
  double time_problem = 0;     ///< MakeProblem for this trial
  double time_validation = 0;  ///< clearance + MuJoCo validation
};

/// Where and when one slice (or an unsharded run) ran.
struct RunInfo {
  int shard_index = 0, shard_count = 1;
  std::string host;
  std::string cpu;       ///< "Intel(R) Xeon(R) ... x 2"
  std::string started;   ///< UTC, "2024-05-01 12:00:00"
  double duration = 0;   ///< s, wall clock of the trials
  int threads = 1;
};

struct BenchRecords {
  BenchSuite suite;
  std::string fingerprint;         ///< SuiteFingerprint(suite)
  std::vector<RunInfo> runs;       ///< one per slice
  std::vector<TrialRecord> records;
};

/// A hash of everything a trial's outcome depends on (setups, seeds, budget, checkpoints,
/// roadmap size, planners and settings), as 16 hex digits.
std::string SuiteFingerprint(const BenchSuite& suite);

/// The canonical order of records: setup, then trial, then planner (suite order).
void SortCanonically(std::vector<TrialRecord>& records);
/// Position of (setup, trial, planner) in the canonical order of the whole suite.
int64_t CanonicalIndex(const BenchSuite& suite, int setup_index, int trial, int planner_index);

/// Cost of the best solution at `checkpoint` on `axis` from an improvement history (inf when
/// none was found by then).
double CostAt(const std::vector<Improvement>& history, CheckpointAxis axis, double checkpoint);

/// FNV-1a over the deterministic fields of all records in canonical order (16 hex digits):
/// equal digests mean equal outcomes.
std::string DeterministicDigest(const std::vector<TrialRecord>& records);

// --- JSON
nlohmann::ordered_json SuiteToJson(const BenchSuite& suite);
/// Throws InputError naming `where` and the field when the JSON is malformed.
BenchSuite SuiteFromJson(const nlohmann::json& j, const std::string& where);
nlohmann::ordered_json RecordToJson(const TrialRecord& record);
TrialRecord RecordFromJson(const nlohmann::json& j, const std::string& where);

/// Writes records.json into dir (created if needed). Throws InputError if it cannot.
void WriteRecords(const BenchRecords& records, const std::filesystem::path& dir);
/// Reads dir/records.json (or a records file given directly); throws InputError naming the
/// file and the field for a missing file, another format or malformed content.
BenchRecords ReadRecords(const std::filesystem::path& dir_or_file);

/// Merges slices of one run: same fingerprint required, no trial twice; the result is sorted
/// canonically. Unless `allow_partial`, every trial of the suite must be present. Throws
/// InputError naming the slice and what is wrong.
BenchRecords MergeRecords(const std::vector<BenchRecords>& slices,
                          const std::vector<std::string>& names, bool allow_partial);

}  // namespace jist::bench
