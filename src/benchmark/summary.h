// summary.json (format "jist-bench-summary/1"): per setup and planner, the success rate, the
// success rate and mean best cost at each checkpoint (the anytime curves), final cost
// statistics, mean counters, clearance and validity; wall-clock figures sit apart under
// "measured" (time to first solution, A* vs tree split). "deterministic_digest" hashes every
// deterministic field of every record: equal digests, equal outcomes.
#pragma once

#include <filesystem>

#include <nlohmann/json.hpp>

#include "benchmark/records.h"

namespace jist::bench {

inline constexpr const char* kSummaryFormat = "jist-bench-summary/1";

nlohmann::ordered_json Summarize(const BenchRecords& records);

/// Writes dir/summary.json; throws InputError if it cannot.
void WriteSummary(const BenchRecords& records, const std::filesystem::path& dir);

}  // namespace jist::bench
