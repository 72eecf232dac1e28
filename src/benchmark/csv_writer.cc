#include "benchmark/csv_writer.h"

#include <charconv>
#include <cmath>
#include <fstream>

#include "common/check.h"

namespace jist::bench {
namespace {

std::string Quote(const std::string& s) {
  if (s.find_first_of(",\"\n\r") == std::string::npos) return s;
  std::string out = "\"";
  for (char c : s) {
    if (c == '"') out += '"';
    out += c;
  }
  return out + "\"";
}

}  // namespace

std::string FormatNumber(double v) {
  if (!std::isfinite(v)) return "";
  char buf[64];
  auto r = std::to_chars(buf, buf + sizeof(buf), v);
  return std::string(buf, r.ptr);
}

std::string CheckpointColumn(CheckpointAxis axis, double checkpoint) {
  return StrCat("cost_at_", FormatNumber(checkpoint), axis == CheckpointAxis::kTime ? "s" : "it");
}

std::vector<std::string> CsvColumns(const BenchSuite& suite) {
  std::vector<std::string> c = {"setup", "robot", "gripper", "arm", "scene", "task", "planner",
                                "trial", "seed", "status", "solved", "goals", "cost"};
  for (double cp : suite.checkpoints) c.push_back(CheckpointColumn(suite.axis(), cp));
  for (const char* name :
       {"first_iteration", "iterations", "configuration_checks", "gripper_checks",
        "motion_checks", "tree_size", "astar_expansions", "waypoints", "clearance", "valid",
        "execution", "hold_slip", "hold_turn", "place_error", "place_turn", "execution_reason",
        "image_check", "image_reason", "time_to_first",
        "time_astar", "time_tree", "time_total", "time_problem", "time_validation", "message",
        "validation"}) {
    c.push_back(name);
  }
  return c;
}

std::string CsvText(const BenchRecords& b) {
  std::string out = JoinNames(CsvColumns(b.suite), ",") + "\n";
  for (const TrialRecord& r : b.records) {
    std::vector<std::string> f = {Quote(r.setup), r.robot, r.gripper, r.arm, r.scene, r.task,
                                  Quote(r.planner), std::to_string(r.trial),
                                  std::to_string(r.seed), r.status, r.solved ? "1" : "0",
                                  std::to_string(r.goals), FormatNumber(r.cost)};
    for (double c : r.checkpoint_costs) f.push_back(FormatNumber(c));
    const PlanCounters& c = r.counters;
    f.push_back(std::to_string(r.first_iteration));
    f.push_back(std::to_string(c.iterations));
    f.push_back(std::to_string(c.configuration_checks));
    f.push_back(std::to_string(c.gripper_checks));
    f.push_back(std::to_string(c.motion_checks));
    f.push_back(std::to_string(c.tree_size));
    f.push_back(std::to_string(c.astar_expansions));
    f.push_back(std::to_string(r.waypoints));
    f.push_back(FormatNumber(r.clearance));
    f.push_back(r.valid ? "1" : "0");
    f.push_back(Quote(r.execution));
    for (double v : {r.hold_slip, r.hold_turn, r.place_error, r.place_turn}) {
      f.push_back(FormatNumber(v));
    }
    f.push_back(Quote(r.execution_reason));
    f.push_back(r.image_check);
    f.push_back(Quote(r.image_reason));
    f.push_back(r.time_to_first >= 0 ? FormatNumber(r.time_to_first) : "");
    f.push_back(FormatNumber(c.time_astar));
    f.push_back(FormatNumber(c.time_tree));
    f.push_back(FormatNumber(c.time_total));
    f.push_back(FormatNumber(r.time_problem));
    f.push_back(FormatNumber(r.time_validation));
    f.push_back(Quote(r.message));
    f.push_back(Quote(r.validation));
    out += JoinNames(f, ",") + "\n";
  }
  return out;
}

void WriteCsv(const BenchRecords& records, const std::filesystem::path& dir) {
  const std::filesystem::path path = dir / "trials.csv";
  std::ofstream out(path);
  if (!out) throw InputError(StrCat("--out: cannot write '", path.string(), "'"));
  out << CsvText(records);
  if (!out) throw InputError(StrCat("--out: cannot write '", path.string(), "'"));
}

}  // namespace jist::bench
