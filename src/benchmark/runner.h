// Runs a suite, or one shard of it: builds (or loads) JIST's roadmaps once per robot + end
// effector in this process, then runs the shard's trials on a pool of worker threads, one
// (setup, seed) at a time per worker (its problem built once for all planners), with a
// progress line (trials done, ETA) on stderr.
//
//   BenchRecords records = RunBenchmark(BuiltinSuite("quick"), {.threads = 2});
//   WriteOutputs(records, "bench-out", {});
//
// The records come back in canonical order and each depends only on its (setup, planner,
// seed): neither the thread count nor the shard count changes an outcome.
#pragma once

#include <cstdint>
#include <filesystem>
#include <vector>

#include "benchmark/records.h"
#include "benchmark/suite.h"
#include "benchmark/trial.h"
#include "jist/ee_roadmap.h"

namespace jist::bench {

struct RunOptions {
  int threads = 0;                  ///< worker threads; 0: the hardware's
  Shard shard;                      ///< which slice (default: everything)
  std::filesystem::path cache_dir;  ///< roadmap cache; empty: CacheDir()
  bool progress = true;             ///< progress lines on stderr
  Executor execute;                 ///< optional verdict per solved trial
};

/// A trial of the suite: indices into setups, trials and planners.
struct TrialKey {
  int setup_index = 0, trial = 0, planner_index = 0;
};

/// The trials of a shard, in canonical order. The unit of work is one (setup, seed) with every
/// planner on it (its problem is built once): unit u = setup * trials + trial belongs to shard
/// (u mod count), so every shard gets a mix of setups and seeds.
std::vector<TrialKey> ShardTrials(const BenchSuite& suite, const Shard& shard);

/// Per setup, the roadmap its planners need (null where none needs one, or the setup has no
/// trial in `trials`); each robot + end effector + arm is built or loaded once.
std::vector<EeRoadmapPtr> PrepareRoadmaps(const BenchSuite& suite,
                                          const std::vector<TrialKey>& trials,
                                          const std::filesystem::path& cache_dir, int threads,
                                          bool verbose);

/// Runs the shard's trials. Throws InputError for an invalid suite or planner settings.
BenchRecords RunBenchmark(const BenchSuite& suite, const RunOptions& options);

}  // namespace jist::bench
