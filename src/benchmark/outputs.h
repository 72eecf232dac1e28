// Every output of a benchmark run (or of merged shards) in one folder:
//
//   records.json     every trial with its history (the input of bench-merge)
//   trials.csv       one row per trial and planner
//   summary.json     per setup and planner: success, anytime cost, counters, time split
//   ompl/SETUP.log   OMPL benchmark logs (ompl_benchmark_statistics.py, Planner Arena)
//   plots/*.png      success rate and cost over time per setup, the time breakdown
//
// All are functions of the records alone, so merged shards give the same files as one run.
#pragma once

#include <filesystem>

#include "benchmark/plots.h"
#include "benchmark/records.h"

namespace jist::bench {

struct OutputOptions {
  bool plots = true;  ///< run the plot script (needs python3-matplotlib)
  PlotOptions plot;
};

/// Throws InputError unless `dir` can take a benchmark's outputs: a folder that does not exist
/// yet (under one that does), an empty folder, or the outputs of an earlier run and nothing
/// else. Commands call it before the long work, so a bad --out fails at once.
void CheckOutputFolder(const std::filesystem::path& dir);

/// Writes the data files, then the plots, into a fresh folder beside `dir` that then replaces
/// it whole: a failure leaves an earlier run's outputs as they were, and no file of an earlier
/// run (an old plot) stays beside new records. Throws InputError when `dir` fails
/// CheckOutputFolder or a file cannot be written, and std::runtime_error when the plots cannot
/// be drawn (the data files are in place by then).
void WriteOutputs(const BenchRecords& records, const std::filesystem::path& dir,
                  const OutputOptions& options = {});

}  // namespace jist::bench
