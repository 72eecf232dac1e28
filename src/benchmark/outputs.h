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

/// Writes the data files, then the plots. Throws InputError when a file cannot be written and
/// std::runtime_error when the plots cannot be drawn (the data files are written by then).
void WriteOutputs(const BenchRecords& records, const std::filesystem::path& dir,
                  const OutputOptions& options = {});

}  // namespace jist::bench
