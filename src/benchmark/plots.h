// The plots of a benchmark output folder, drawn by tools/bench_plots.py with matplotlib
// (Debian's python3-matplotlib, run with /usr/bin/python3, not whatever python3 is first on
// PATH): plots/success_rate.png and plots/cost.png (one panel per setup, one line per planner:
// the paper's Figs. 4 and 6) and plots/time_breakdown.png (A* vs tree until the first
// solution: Fig. 5).
#pragma once

#include <filesystem>
#include <string>

namespace jist::bench {

struct PlotOptions {
  /// The interpreter; empty: $JIST_PYTHON, else /usr/bin/python3.
  std::string python;
  /// The script; empty: $JIST_BENCH_PLOTS, else tools/bench_plots.py in the data directory.
  std::filesystem::path script;
};

/// The interpreter and script MakePlots would use.
std::string PlotPython(const PlotOptions& options);
std::filesystem::path PlotScript(const PlotOptions& options);

/// Draws the plots of `dir` (which holds records.json) into dir/plots. Throws
/// std::runtime_error saying what to install when the interpreter, matplotlib or the script
/// is missing, and when the script fails.
void MakePlots(const std::filesystem::path& dir, const PlotOptions& options = {});

}  // namespace jist::bench
