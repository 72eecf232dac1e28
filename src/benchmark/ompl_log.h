// Benchmark logs in the text format of ompl::tools::Benchmark::saveResultsToStream, one per
// setup (ompl/<setup>.log), so ompl_benchmark_statistics.py turns them into a database for
// Planner Arena:
//
//   JIST version 0.1.0
//   Experiment pick_iiwa14_reflex_table
//   6 experiment properties
//   trials INTEGER = 50
//   ...
//   Running on HOST
//   Starting at 2024-05-01 12:00:00
//   <<<|
//   setup description
//   |>>>
//   <<<|
//   CPU
//   |>>>
//   1 is the random seed
//   30 seconds per run
//   0 MB per run
//   50 runs per planner
//   1234.5 seconds spent to collect the data
//   1 enum type
//   status|Unknown status|Invalid start|...|Abort
//   2 planners
//   jist
//   1 common properties
//   kappa = 20
//   21 properties for each run
//   best cost REAL
//   ...
//   50 runs
//   3.25; 1; ...;
//   2 progress properties for each run      (time budgets only: the checkpoints)
//   time REAL
//   best cost REAL
//   50 runs
//   0.5,inf,;1,3.25,;...;
//   .
//
// Missing values (no solution) are empty fields; "best cost" in progress data is inf until
// the first solution (as OMPL's planners report it). Under an iteration cap the progress
// section is left out: OMPL's progress data are samples over time.
#pragma once

#include <filesystem>
#include <string>

#include "benchmark/records.h"

namespace jist::bench {

/// OMPL's status enum value for a record's status (EXACT_SOLUTION = 6, TIMEOUT = 4, ...).
int OmplStatus(const std::string& status);

/// The log of one setup.
std::string OmplLogText(const BenchRecords& records, int setup_index);

/// Writes dir/ompl/<setup>.log for every setup; throws InputError if it cannot.
void WriteOmplLogs(const BenchRecords& records, const std::filesystem::path& dir);

}  // namespace jist::bench
