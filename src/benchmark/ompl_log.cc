#include "benchmark/ompl_log.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <functional>
#include <set>

#include "benchmark/csv_writer.h"
#include "common/check.h"
#include "common/version.h"

namespace jist::bench {
namespace {

// The project's version as the log's library line reports it (Planner Arena shows it).

// ompl::base::PlannerStatus::StatusType, in order, with asString()'s texts.
constexpr const char* kOmplStatusNames[] = {
    "Unknown status", "Invalid start",  "Invalid goal", "Unrecognized goal type", "Timeout",
    "Approximate solution", "Exact solution", "Crash", "Abort"};

std::string Int(int64_t v) { return std::to_string(v); }
std::string UInt(uint64_t v) { return std::to_string(v); }
std::string Bool(bool v) { return v ? "1" : "0"; }

// One run property: its name with its SQL type, and how to read it from a record.
struct Property {
  const char* name;
  std::function<std::string(const TrialRecord&)> value;
};

const std::vector<Property>& RunProperties() {
  static const std::vector<Property> properties = {
      {"approximate solution BOOLEAN", [](const TrialRecord&) { return std::string("0"); }},
      {"astar expansions INTEGER", [](const TrialRecord& r) { return UInt(r.counters.astar_expansions); }},
      {"best cost REAL", [](const TrialRecord& r) { return FormatNumber(r.cost); }},
      {"configuration checks INTEGER", [](const TrialRecord& r) { return UInt(r.counters.configuration_checks); }},
      {"correct solution BOOLEAN", [](const TrialRecord& r) { return Bool(r.solved && r.valid); }},
      {"execution hold slip REAL", [](const TrialRecord& r) { return FormatNumber(r.hold_slip); }},
      {"execution hold turn REAL", [](const TrialRecord& r) { return FormatNumber(r.hold_turn); }},
      {"execution place error REAL", [](const TrialRecord& r) { return FormatNumber(r.place_error); }},
      {"execution place turn REAL", [](const TrialRecord& r) { return FormatNumber(r.place_turn); }},
      {"first iteration INTEGER", [](const TrialRecord& r) { return r.first_iteration >= 0 ? Int(r.first_iteration) : std::string(); }},
      {"goals INTEGER", [](const TrialRecord& r) { return Int(r.goals); }},
      {"graph states INTEGER", [](const TrialRecord& r) { return UInt(r.counters.tree_size); }},
      {"gripper checks INTEGER", [](const TrialRecord& r) { return UInt(r.counters.gripper_checks); }},
      {"iterations INTEGER", [](const TrialRecord& r) { return UInt(r.counters.iterations); }},
      {"motion checks INTEGER", [](const TrialRecord& r) { return UInt(r.counters.motion_checks); }},
      {"seed INTEGER", [](const TrialRecord& r) { return UInt(r.seed); }},
      {"solution clearance REAL", [](const TrialRecord& r) { return FormatNumber(r.clearance); }},
      {"solution segments INTEGER", [](const TrialRecord& r) { return r.waypoints > 0 ? Int(r.waypoints - 1) : std::string(); }},
      {"solved BOOLEAN", [](const TrialRecord& r) { return Bool(r.solved); }},
      {"status ENUM", [](const TrialRecord& r) { return Int(OmplStatus(r.status)); }},
      {"time REAL", [](const TrialRecord& r) { return FormatNumber(r.counters.time_total); }},
      {"time astar REAL", [](const TrialRecord& r) { return FormatNumber(r.counters.time_astar); }},
      {"time first solution REAL", [](const TrialRecord& r) { return r.time_to_first >= 0 ? FormatNumber(r.time_to_first) : std::string(); }},
      {"time tree REAL", [](const TrialRecord& r) { return FormatNumber(r.counters.time_tree); }},
      {"trial INTEGER", [](const TrialRecord& r) { return Int(r.trial); }},
  };
  return properties;
}

// Planner Arena's log readers split on whitespace; keep one token.
std::string Token(std::string s) {
  std::replace_if(s.begin(), s.end(), [](char c) { return c == ' ' || c == '\t' || c == '\n'; },
                  '_');
  return s.empty() ? "unknown" : s;
}

}  // namespace

int OmplStatus(const std::string& status) {
  if (status == "solved") return 6;                                   // EXACT_SOLUTION
  if (status == "timeout" || status == "iteration_limit") return 4;   // TIMEOUT
  if (status == "cancelled") return 8;                                // ABORT
  if (status == "invalid_start") return 1;                            // INVALID_START
  if (status == "no_goal") return 2;                                  // INVALID_GOAL
  return 0;                                                           // UNKNOWN
}

std::string OmplLogText(const BenchRecords& b, int setup_index) {
  const BenchSuite& s = b.suite;
  const BenchSetup& setup = s.setups.at(setup_index);
  std::vector<std::vector<const TrialRecord*>> runs(s.planners.size());
  double total = 0;
  for (const TrialRecord& r : b.records) {
    if (r.setup_index != setup_index) continue;
    runs.at(r.planner_index).push_back(&r);
    total += r.counters.time_total + r.time_problem + r.time_validation;
  }
  std::set<std::string> hosts, cpus;
  std::string started;
  for (const RunInfo& run : b.runs) {
    hosts.insert(Token(run.host));
    cpus.insert(run.cpu);
    if (started.empty() || run.started < started) started = run.started;
  }
  std::string o;
  const auto line = [&o](const std::string& text) { o += text + "\n"; };
  line(StrCat("JIST version ", kVersion));
  line(StrCat("Experiment ", setup.id));
  double goals = 0;
  int trials_seen = 0;
  for (const auto& per_planner : runs) {
    for (const TrialRecord* r : per_planner) goals += r->goals, ++trials_seen;
  }
  const std::vector<std::pair<std::string, std::string>> experiment = {
      {"trials INTEGER", StrCat(s.trials)},
      {"seed_base INTEGER", StrCat(s.seed_base)},
      {"iteration_limit INTEGER", StrCat(s.iteration_limit)},
      {"roadmap_vertices INTEGER", StrCat(s.roadmap_vertices)},
      {"checkpoints INTEGER", StrCat(s.checkpoints.size())},
      {"goals_mean REAL", trials_seen > 0 ? FormatNumber(goals / trials_seen) : "0"},
  };
  line(StrCat(experiment.size(), " experiment properties"));
  for (const auto& [name, value] : experiment) line(StrCat(name, " = ", value));
  line(StrCat("Running on ", hosts.empty() ? "unknown" : JoinNames({hosts.begin(), hosts.end()}, ",")));
  line(StrCat("Starting at ", started.empty() ? "unknown" : started));
  line("<<<|");
  line(StrCat("jist bench suite ", s.name, " (fingerprint ", b.fingerprint, "), setup ", setup.id,
              ": ", TaskName(setup.task), " with ", setup.robot, " + ", setup.gripper,
              setup.arm.empty() ? "" : " (arm " + setup.arm + ")", " in the ", setup.scene,
              " scene; clutter seeds ", s.seed_base, " .. ", s.seed_base + s.trials - 1));
  line(StrCat("budget: ", s.time_limit > 0 ? StrCat(s.time_limit, " s") : "no time limit",
              s.iteration_limit > 0 ? StrCat(", ", s.iteration_limit, " iterations") : "",
              "; cost: DISP; times: wall clock, measured"));
  line("|>>>");
  line("<<<|");
  for (const std::string& cpu : cpus) line(cpu);
  line("|>>>");
  line(StrCat(s.seed_base, " is the random seed"));
  line(StrCat(s.time_limit, " seconds per run"));
  line("0 MB per run");
  line(StrCat(s.trials, " runs per planner"));
  line(StrCat(FormatNumber(total).empty() ? "0" : FormatNumber(total),
              " seconds spent to collect the data"));
  line("1 enum type");
  line(StrCat("status|", JoinNames({std::begin(kOmplStatusNames), std::end(kOmplStatusNames)}, "|")));
  line(StrCat(s.planners.size(), " planners"));
  for (size_t p = 0; p < s.planners.size(); ++p) {
    line(s.planners[p]);
    PlannerOptions settings;
    if (auto it = s.planner_settings.find(s.planners[p]); it != s.planner_settings.end()) {
      settings = it->second;
    }
    line(StrCat(settings.size(), " common properties"));
    for (const auto& [k, v] : settings) line(StrCat(k, " = ", v));
    line(StrCat(RunProperties().size(), " properties for each run"));
    for (const Property& prop : RunProperties()) line(prop.name);
    line(StrCat(runs[p].size(), " runs"));
    for (const TrialRecord* r : runs[p]) {
      std::string row;
      for (const Property& prop : RunProperties()) row += prop.value(*r) + "; ";
      line(row);
    }
    if (s.axis() == CheckpointAxis::kTime) {
      line("2 progress properties for each run");
      line("time REAL");
      line("best cost REAL");
      line(StrCat(runs[p].size(), " runs"));
      for (const TrialRecord* r : runs[p]) {
        std::string row;
        for (size_t i = 0; i < s.checkpoints.size(); ++i) {
          const double c = i < r->checkpoint_costs.size() ? r->checkpoint_costs[i] : INFINITY;
          row += FormatNumber(s.checkpoints[i]) + "," + (std::isfinite(c) ? FormatNumber(c) : "inf") +
                 ",;";
        }
        line(row);
      }
    }
    line(".");
  }
  return o;
}

void WriteOmplLogs(const BenchRecords& b, const std::filesystem::path& dir) {
  const std::filesystem::path folder = dir / "ompl";
  std::error_code ec;
  std::filesystem::create_directories(folder, ec);
  for (size_t i = 0; i < b.suite.setups.size(); ++i) {
    const std::filesystem::path path = folder / (b.suite.setups[i].id + ".log");
    std::ofstream out(path);
    if (!out) throw InputError(StrCat("--out: cannot write '", path.string(), "'"));
    out << OmplLogText(b, static_cast<int>(i));
    if (!out) throw InputError(StrCat("--out: cannot write '", path.string(), "'"));
  }
}

}  // namespace jist::bench
