// trials.csv: one row per trial and planner, in canonical order (setup, trial, planner).
// Columns: the trial (setup robot gripper arm scene task planner trial seed), the outcome
// (status solved goals cost cost_at_<checkpoint>... first_iteration iterations
// configuration_checks gripper_checks motion_checks tree_size astar_expansions waypoints
// clearance valid execution), then the measurements (time_to_first time_astar time_tree
// time_total time_problem time_validation, seconds), then message and validation text.
// Numbers are written in their shortest exact form; a missing value (no solution) is empty.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "benchmark/records.h"

namespace jist::bench {

/// Column name of a checkpoint's cost: "cost_at_0.5s" (time) or "cost_at_100it" (iterations).
std::string CheckpointColumn(CheckpointAxis axis, double checkpoint);

/// The header line's columns.
std::vector<std::string> CsvColumns(const BenchSuite& suite);

/// The whole file as text.
std::string CsvText(const BenchRecords& records);

/// Writes dir/trials.csv; throws InputError if it cannot.
void WriteCsv(const BenchRecords& records, const std::filesystem::path& dir);

/// Shortest text that reads back to the same double ("" for inf and NaN).
std::string FormatNumber(double v);

}  // namespace jist::bench
