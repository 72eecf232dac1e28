#include "benchmark/records.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <fstream>
#include <map>
#include <set>
#include <tuple>

#include "common/check.h"
#include "common/json_read.h"
#include "common/hash.h"

namespace jist::bench {
namespace {

using nlohmann::json;
using nlohmann::ordered_json;

std::string Hex16(uint64_t h) {
  char buf[17];
  std::snprintf(buf, sizeof(buf), "%016llx", static_cast<unsigned long long>(h));
  return buf;
}

// Non-finite numbers are null in JSON; they read back as `missing`.
ordered_json Num(double v) { return std::isfinite(v) ? ordered_json(v) : ordered_json(nullptr); }

// --- reading with errors that name the file and the field

struct Reader {
  const json& j;
  std::string where;
  // Every field asked for, present or not: the others are refused by OnlyFieldsAsked.
  mutable std::vector<std::string> asked;

  const json& At(const char* key) const {
    asked.emplace_back(key);
    if (!j.is_object() || !j.contains(key)) {
      throw InputError(StrCat(where, ": missing field '", key, "'"));
    }
    return j.at(key);
  }
  [[noreturn]] void Bad(const char* key, const char* expected) const {
    throw InputError(StrCat(where, ": field '", key, "' = ", JsonExcerpt(At(key)), ": expected ",
                            expected));
  }
  std::string Str(const char* key) const {
    const json& v = At(key);
    if (!v.is_string()) Bad(key, "a string");
    return v.get<std::string>();
  }
  double Real(const char* key, double missing) const {
    const json& v = At(key);
    if (v.is_null()) return missing;
    if (!v.is_number()) Bad(key, "a number or null");
    return v.get<double>();
  }
  /// As Real, and `missing` when the field is absent too.
  double OptionalReal(const char* key, double missing) const {
    asked.emplace_back(key);
    return j.is_object() && j.contains(key) ? Real(key, missing) : missing;
  }
  /// As Str, and `missing` when the field is absent.
  std::string OptionalStr(const char* key, const std::string& missing) const {
    asked.emplace_back(key);
    return j.is_object() && j.contains(key) ? Str(key) : missing;
  }
  int64_t Int(const char* key) const {
    const json& v = At(key);
    if (!v.is_number_integer()) Bad(key, "an integer");
    return v.get<int64_t>();
  }
  uint64_t UInt(const char* key) const {
    const json& v = At(key);
    if (!v.is_number_unsigned() && !(v.is_number_integer() && v.get<int64_t>() >= 0)) {
      Bad(key, "a non-negative integer");
    }
    return v.get<uint64_t>();
  }
  bool Bool(const char* key) const {
    const json& v = At(key);
    if (!v.is_boolean()) Bad(key, "true or false");
    return v.get<bool>();
  }
  Reader Sub(const char* key) const {
    const json& v = At(key);
    if (!v.is_object()) Bad(key, "an object");
    return Reader{v, StrCat(where, ".", key)};
  }
  const json& Array(const char* key) const {
    const json& v = At(key);
    if (!v.is_array()) Bad(key, "an array");
    return v;
  }
  // A field this format does not have is a misspelling or another program's file, not
  // something to ignore.
  void OnlyFieldsAsked(const char* what) const {
    if (!j.is_object()) return;
    for (const auto& item : j.items()) {
      if (std::find(asked.begin(), asked.end(), item.key()) != asked.end()) continue;
      throw InputError(StrCat(where, ": ", JsonExcerpt(json(item.key())), " is not a field of ",
                              what, DidYouMean(item.key(), asked)));
    }
  }
};

// Shortest text that reads back to the same double: the digest does not depend on printing.
void AppendNumber(std::string& out, double v) {
  char buf[64];
  auto r = std::to_chars(buf, buf + sizeof(buf), v);
  out.append(buf, r.ptr);
  out.push_back('|');
}
void AppendNumber(std::string& out, uint64_t v) {
  out += std::to_string(v);
  out.push_back('|');
}

}  // namespace

std::string SuiteFingerprint(const BenchSuite& suite) {
  return Hex16(Fnv1a(SuiteToJson(suite).dump()));
}

int64_t CanonicalIndex(const BenchSuite& suite, int setup_index, int trial, int planner_index) {
  const int64_t planners = static_cast<int64_t>(suite.planners.size());
  return (static_cast<int64_t>(setup_index) * suite.trials + trial) * planners + planner_index;
}

void SortCanonically(std::vector<TrialRecord>& records) {
  std::sort(records.begin(), records.end(), [](const TrialRecord& a, const TrialRecord& b) {
    return std::tie(a.setup_index, a.trial, a.planner_index) <
           std::tie(b.setup_index, b.trial, b.planner_index);
  });
}

double CostAt(const std::vector<Improvement>& history, CheckpointAxis axis, double checkpoint) {
  double best = std::numeric_limits<double>::infinity();
  for (const Improvement& imp : history) {
    // An improvement found in iteration i is there after i + 1 iterations.
    const double at = axis == CheckpointAxis::kTime ? imp.time : double(imp.iteration + 1);
    if (at <= checkpoint) best = std::min(best, imp.cost);
  }
  return best;
}

std::string DeterministicDigest(const std::vector<TrialRecord>& records) {
  std::vector<TrialRecord> sorted = records;
  SortCanonically(sorted);
  uint64_t h = Fnv1a("jist-bench-digest/1");
  std::string s;
  for (const TrialRecord& r : sorted) {
    s.clear();
    s += r.setup + "|" + r.planner + "|" + r.status + "|";
    AppendNumber(s, r.seed);
    AppendNumber(s, uint64_t(r.solved));
    AppendNumber(s, uint64_t(r.goals));
    AppendNumber(s, r.cost);
    for (double c : r.checkpoint_costs) AppendNumber(s, c);
    AppendNumber(s, uint64_t(r.first_iteration + 1));
    AppendNumber(s, r.counters.iterations);
    AppendNumber(s, r.counters.configuration_checks);
    AppendNumber(s, r.counters.gripper_checks);
    AppendNumber(s, r.counters.motion_checks);
    AppendNumber(s, r.counters.tree_size);
    AppendNumber(s, r.counters.astar_expansions);
    AppendNumber(s, uint64_t(r.waypoints));
    AppendNumber(s, r.clearance);
    AppendNumber(s, uint64_t(r.valid));
    for (const Improvement& imp : r.history) {
      AppendNumber(s, imp.cost);
      AppendNumber(s, imp.iteration);
    }
    s += r.execution;
    s.push_back('|');
    for (double v : {r.hold_slip, r.hold_turn, r.place_error, r.place_turn}) AppendNumber(s, v);
    s += r.image_check;
    s.push_back('|');
    h = Fnv1a(s, h);
  }
  return Hex16(h);
}

// --- suite

ordered_json SuiteToJson(const BenchSuite& s) {
  ordered_json j;
  j["name"] = s.name;
  j["trials"] = s.trials;
  j["seed_base"] = s.seed_base;
  j["time_limit"] = s.time_limit;
  j["iteration_limit"] = s.iteration_limit;
  j["checkpoint_axis"] = CheckpointAxisName(s.axis());
  j["checkpoints"] = s.checkpoints;
  j["roadmap_vertices"] = s.roadmap_vertices;
  j["follow_up"] = s.follow_up;
  j["planners"] = s.planners;
  ordered_json settings = ordered_json::object();
  for (const std::string& p : s.planners) {  // only the planners that run matter
    auto it = s.planner_settings.find(p);
    if (it == s.planner_settings.end() || it->second.empty()) continue;
    ordered_json o = ordered_json::object();
    for (const auto& [k, v] : it->second) o[k] = v;
    settings[p] = o;
  }
  j["planner_settings"] = settings;
  ordered_json setups = ordered_json::array();
  for (const BenchSetup& b : s.setups) {
    setups.push_back({{"id", b.id},
                      {"robot", b.robot},
                      {"gripper", b.gripper},
                      {"arm", b.arm},
                      {"scene", b.scene},
                      {"task", TaskName(b.task)},
                      {"objects", b.objects}});
  }
  j["setups"] = setups;
  return j;
}

BenchSuite SuiteFromJson(const json& j, const std::string& where) {
  const Reader r{j, where};
  BenchSuite s;
  s.name = r.Str("name");
  s.trials = static_cast<int>(r.Int("trials"));
  s.seed_base = r.UInt("seed_base");
  s.time_limit = r.Real("time_limit", 0);
  s.iteration_limit = r.UInt("iteration_limit");
  s.follow_up = j.contains("follow_up") && j["follow_up"].is_boolean() && j["follow_up"].get<bool>();
  for (const json& c : r.Array("checkpoints")) {
    if (!c.is_number()) r.Bad("checkpoints", "an array of numbers");
    s.checkpoints.push_back(c.get<double>());
  }
  s.roadmap_vertices = static_cast<int>(r.Int("roadmap_vertices"));
  for (const json& p : r.Array("planners")) {
    if (!p.is_string()) r.Bad("planners", "an array of names");
    s.planners.push_back(p.get<std::string>());
  }
  const Reader settings = r.Sub("planner_settings");
  for (const auto& [planner, options] : settings.j.items()) {
    if (!options.is_object()) settings.Bad(planner.c_str(), "an object of name: value strings");
    for (const auto& [k, v] : options.items()) {
      if (!v.is_string()) settings.Bad(planner.c_str(), "an object of name: value strings");
      s.planner_settings[planner][k] = v.get<std::string>();
    }
  }
  const json& setups = r.Array("setups");
  for (size_t i = 0; i < setups.size(); ++i) {
    const Reader b{setups[i], StrCat(where, ".setups[", i, "]")};
    BenchSetup setup;
    setup.id = b.Str("id");
    setup.robot = b.Str("robot");
    setup.gripper = b.Str("gripper");
    setup.arm = b.Str("arm");
    setup.scene = b.Str("scene");
    setup.task = ParseTask(b.Str("task"));
    setup.objects = static_cast<int>(b.Int("objects"));
    s.setups.push_back(setup);
  }
  if (r.Str("checkpoint_axis") != CheckpointAxisName(s.axis())) {
    r.Bad("checkpoint_axis", CheckpointAxisName(s.axis()));
  }
  return s;
}

// --- records

ordered_json RecordToJson(const TrialRecord& r) {
  ordered_json j;
  j["setup"] = r.setup;
  j["setup_index"] = r.setup_index;
  j["robot"] = r.robot;
  j["gripper"] = r.gripper;
  j["arm"] = r.arm;
  j["scene"] = r.scene;
  j["task"] = r.task;
  j["planner"] = r.planner;
  j["planner_index"] = r.planner_index;
  j["trial"] = r.trial;
  j["seed"] = r.seed;
  j["status"] = r.status;
  j["solved"] = r.solved;
  j["message"] = r.message;
  j["goals"] = r.goals;
  j["cost"] = Num(r.cost);
  ordered_json cps = ordered_json::array();
  for (double c : r.checkpoint_costs) cps.push_back(Num(c));
  j["checkpoint_costs"] = cps;
  j["first_iteration"] = r.first_iteration;
  const PlanCounters& c = r.counters;
  j["iterations"] = c.iterations;
  j["configuration_checks"] = c.configuration_checks;
  j["gripper_checks"] = c.gripper_checks;
  j["motion_checks"] = c.motion_checks;
  j["tree_size"] = c.tree_size;
  j["astar_expansions"] = c.astar_expansions;
  j["waypoints"] = r.waypoints;
  j["clearance"] = Num(r.clearance);
  j["valid"] = r.valid;
  j["validation"] = r.validation;
  j["execution"] = r.execution;
  j["execution_reason"] = r.execution_reason;
  j["hold_slip"] = Num(r.hold_slip);
  j["hold_turn"] = Num(r.hold_turn);
  j["place_error"] = Num(r.place_error);
  j["place_turn"] = Num(r.place_turn);
  j["image_check"] = r.image_check;
  j["image_reason"] = r.image_reason;
  ordered_json history = ordered_json::array();
  for (const Improvement& imp : r.history) {
    history.push_back({{"time", imp.time}, {"cost", imp.cost}, {"iteration", imp.iteration}});
  }
  j["history"] = history;
  j["time_to_first"] = r.time_to_first;
  j["time_astar"] = c.time_astar;
  j["time_tree"] = c.time_tree;
  j["time_total"] = c.time_total;
  j["time_problem"] = r.time_problem;
  j["time_validation"] = r.time_validation;
  return j;
}

TrialRecord RecordFromJson(const json& j, const std::string& where) {
  const Reader x{j, where};
  TrialRecord r;
  r.setup = x.Str("setup");
  r.setup_index = static_cast<int>(x.Int("setup_index"));
  r.robot = x.Str("robot");
  r.gripper = x.Str("gripper");
  r.arm = x.Str("arm");
  r.scene = x.Str("scene");
  r.task = x.Str("task");
  r.planner = x.Str("planner");
  r.planner_index = static_cast<int>(x.Int("planner_index"));
  r.trial = static_cast<int>(x.Int("trial"));
  r.seed = x.UInt("seed");
  r.status = x.Str("status");
  r.solved = x.Bool("solved");
  r.message = x.Str("message");
  r.goals = static_cast<int>(x.Int("goals"));
  const double inf = std::numeric_limits<double>::infinity();
  r.cost = x.Real("cost", inf);
  for (const json& c : x.Array("checkpoint_costs")) {
    if (!c.is_null() && !c.is_number()) x.Bad("checkpoint_costs", "numbers or null");
    r.checkpoint_costs.push_back(c.is_null() ? inf : c.get<double>());
  }
  r.first_iteration = x.Int("first_iteration");
  PlanCounters& c = r.counters;
  c.iterations = x.UInt("iterations");
  c.configuration_checks = x.UInt("configuration_checks");
  c.gripper_checks = x.UInt("gripper_checks");
  c.motion_checks = x.UInt("motion_checks");
  c.tree_size = x.UInt("tree_size");
  c.astar_expansions = x.UInt("astar_expansions");
  r.waypoints = static_cast<int>(x.Int("waypoints"));
  r.clearance = x.Real("clearance", std::numeric_limits<double>::quiet_NaN());
  r.valid = x.Bool("valid");
  r.validation = x.Str("validation");
  r.execution = x.Str("execution");
  r.execution_reason = x.OptionalStr("execution_reason", "");
  // Optional: a record of this format may lack the margins; they then read as not measured.
  const double nan = std::numeric_limits<double>::quiet_NaN();
  r.hold_slip = x.OptionalReal("hold_slip", nan);
  r.hold_turn = x.OptionalReal("hold_turn", nan);
  r.place_error = x.OptionalReal("place_error", nan);
  r.place_turn = x.OptionalReal("place_turn", nan);
  r.image_check = x.OptionalStr("image_check", "");
  if (r.image_check != "" && r.image_check != "success" && r.image_check != "failure" &&
      r.image_check != "not_visible") {
    x.Bad("image_check", "\"success\", \"failure\", \"not_visible\" or \"\"");
  }
  r.image_reason = x.OptionalStr("image_reason", "");
  const json& history = x.Array("history");
  for (size_t i = 0; i < history.size(); ++i) {
    const Reader h{history[i], StrCat(where, ".history[", i, "]")};
    r.history.push_back({h.Real("time", 0), h.Real("cost", inf), h.UInt("iteration")});
    h.OnlyFieldsAsked("a history entry");
  }
  r.time_to_first = x.Real("time_to_first", -1);
  c.time_astar = x.Real("time_astar", 0);
  c.time_tree = x.Real("time_tree", 0);
  c.time_total = x.Real("time_total", 0);
  r.time_problem = x.Real("time_problem", 0);
  r.time_validation = x.Real("time_validation", 0);
  x.OnlyFieldsAsked("a trial record");
  return r;
}

void WriteRecords(const BenchRecords& b, const std::filesystem::path& dir) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  ordered_json j;
  j["format"] = kRecordsFormat;
  j["fingerprint"] = b.fingerprint;
  j["suite"] = SuiteToJson(b.suite);
  ordered_json runs = ordered_json::array();
  for (const RunInfo& run : b.runs) {
    runs.push_back({{"shard", run.shard_index},
                    {"shards", run.shard_count},
                    {"host", run.host},
                    {"cpu", run.cpu},
                    {"started", run.started},
                    {"duration", run.duration},
                    {"threads", run.threads}});
  }
  j["runs"] = runs;
  ordered_json records = ordered_json::array();
  for (const TrialRecord& r : b.records) records.push_back(RecordToJson(r));
  j["records"] = records;
  const std::filesystem::path path = dir / "records.json";
  const std::filesystem::path partial = path.string() + ".partial";
  {
    std::ofstream out(partial);
    if (!out) throw InputError(StrCat("--out: cannot write '", partial.string(), "'"));
    out << j.dump(1) << "\n";
    if (!out) throw InputError(StrCat("--out: cannot write '", partial.string(), "'"));
  }
  std::filesystem::rename(partial, path, ec);
  if (ec) throw InputError(StrCat("--out: cannot write '", path.string(), "': ", ec.message()));
}

BenchRecords ReadRecords(const std::filesystem::path& dir_or_file) {
  const std::filesystem::path path = std::filesystem::is_directory(dir_or_file)
                                         ? dir_or_file / "records.json"
                                         : dir_or_file;
  const std::string where = path.string();
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) {
    throw InputError(StrCat("'", where, "': cannot read it (a benchmark output folder holds "
                            "records.json)"));
  }
  const json j = ReadJsonFile(path, StrCat("'", where, "'"));
  const Reader r{j, where};
  if (r.Str("format") != kRecordsFormat) r.Bad("format", StrCat("\"", kRecordsFormat, "\"").c_str());
  BenchRecords b;
  b.fingerprint = r.Str("fingerprint");
  b.suite = SuiteFromJson(r.Sub("suite").j, where + ".suite");
  if (SuiteFingerprint(b.suite) != b.fingerprint) {
    throw InputError(StrCat("'", where, "': field 'fingerprint' = ", b.fingerprint,
                            " does not match its suite (", SuiteFingerprint(b.suite),
                            "): the file was edited"));
  }
  const json& runs = r.Array("runs");
  for (size_t i = 0; i < runs.size(); ++i) {
    const Reader x{runs[i], StrCat(where, ".runs[", i, "]")};
    RunInfo run;
    run.shard_index = static_cast<int>(x.Int("shard"));
    run.shard_count = static_cast<int>(x.Int("shards"));
    run.host = x.Str("host");
    run.cpu = x.Str("cpu");
    run.started = x.Str("started");
    run.duration = x.Real("duration", 0);
    run.threads = static_cast<int>(x.Int("threads"));
    b.runs.push_back(run);
  }
  const json& records = r.Array("records");
  const int setups = static_cast<int>(b.suite.setups.size());
  const int planners = static_cast<int>(b.suite.planners.size());
  for (size_t i = 0; i < records.size(); ++i) {
    const std::string at = StrCat(where, ".records[", i, "]");
    TrialRecord rec = RecordFromJson(records[i], at);
    if (rec.setup_index < 0 || rec.setup_index >= setups ||
        b.suite.setups[rec.setup_index].id != rec.setup || rec.planner_index < 0 ||
        rec.planner_index >= planners || b.suite.planners[rec.planner_index] != rec.planner ||
        rec.trial < 0 || rec.trial >= b.suite.trials ||
        rec.checkpoint_costs.size() != b.suite.checkpoints.size()) {
      throw InputError(StrCat(at, ": setup '", rec.setup, "' planner '", rec.planner, "' trial ",
                              rec.trial, " is not a trial of the file's suite"));
    }
    b.records.push_back(std::move(rec));
  }
  return b;
}

BenchRecords MergeRecords(const std::vector<BenchRecords>& slices,
                          const std::vector<std::string>& names, bool allow_partial) {
  JIST_DEMAND(slices.size() == names.size(), "one name per slice");
  if (slices.empty()) throw InputError("bench-merge: give at least one folder to merge");
  BenchRecords merged;
  merged.suite = slices[0].suite;
  merged.fingerprint = slices[0].fingerprint;
  std::map<int64_t, std::string> seen;  // canonical index -> slice that has it
  for (size_t i = 0; i < slices.size(); ++i) {
    const BenchRecords& s = slices[i];
    if (s.fingerprint != merged.fingerprint) {
      throw InputError(StrCat("bench-merge: '", names[i], "' ran another suite (fingerprint ",
                              s.fingerprint, ", suite '", s.suite.name, "') than '", names[0],
                              "' (fingerprint ", merged.fingerprint, ", suite '",
                              merged.suite.name, "'): only slices of one run merge"));
    }
    for (const RunInfo& run : s.runs) merged.runs.push_back(run);
    for (const TrialRecord& r : s.records) {
      const int64_t key = CanonicalIndex(merged.suite, r.setup_index, r.trial, r.planner_index);
      auto [it, inserted] = seen.emplace(key, names[i]);
      if (!inserted) {
        throw InputError(StrCat("bench-merge: trial ", r.trial, " of setup '", r.setup,
                                "' with planner '", r.planner, "' is in both '", it->second,
                                "' and '", names[i], "'"));
      }
      merged.records.push_back(r);
    }
  }
  const int64_t total = CanonicalIndex(merged.suite, int(merged.suite.setups.size()), 0, 0);
  if (!allow_partial && static_cast<int64_t>(seen.size()) != total) {
    std::string first_missing;
    for (int64_t k = 0; k < total; ++k) {
      if (!seen.count(k)) {
        const int64_t planners = static_cast<int64_t>(merged.suite.planners.size());
        const int64_t p = k % planners, t = (k / planners) % merged.suite.trials,
                      s = k / planners / merged.suite.trials;
        first_missing = StrCat("trial ", t, " of setup '", merged.suite.setups[s].id,
                               "' with planner '", merged.suite.planners[p], "'");
        break;
      }
    }
    throw InputError(StrCat("bench-merge: ", total - static_cast<int64_t>(seen.size()), " of ",
                            total, " trials are missing (first: ", first_missing,
                            "); merge every shard, or pass --allow-partial"));
  }
  std::sort(merged.runs.begin(), merged.runs.end(), [](const RunInfo& a, const RunInfo& b) {
    return std::tie(a.shard_count, a.shard_index, a.started) <
           std::tie(b.shard_count, b.shard_index, b.started);
  });
  SortCanonically(merged.records);
  return merged;
}

}  // namespace jist::bench
