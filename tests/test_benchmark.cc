// The benchmark harness (src/benchmark): suites, sharding, records and their JSON, merging,
// the CSV / summary / OMPL-log writers, progress text, plots, and a real run of the tiny suite
// whose outcome must not depend on the thread count or the shard count.
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <set>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "benchmark/csv_writer.h"
#include "benchmark/execution.h"
#include "benchmark/ompl_log.h"
#include "benchmark/outputs.h"
#include "benchmark/plots.h"
#include "benchmark/progress.h"
#include "benchmark/records.h"
#include "benchmark/runner.h"
#include "benchmark/summary.h"
#include "benchmark/suite.h"
#include "benchmark/trial.h"
#include "common/check.h"
#include "planners/registry.h"
#include "scene/families.h"
#include "support/test_support.h"

namespace jist::bench {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// Expects `body` to throw InputError whose message contains every one of `parts`.
template <typename F>
void ExpectInputError(F body, const std::vector<std::string>& parts) {
  try {
    body();
    ADD_FAILURE() << "no InputError thrown; expected one mentioning " << parts.front();
  } catch (const InputError& e) {
    for (const std::string& p : parts) {
      EXPECT_NE(std::string(e.what()).find(p), std::string::npos)
          << "message '" << e.what() << "' lacks '" << p << "'";
    }
  }
}

std::string ReadFile(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

std::vector<std::string> Lines(const std::string& text) {
  std::vector<std::string> lines;
  std::stringstream s(text);
  std::string line;
  while (std::getline(s, line)) lines.push_back(line);
  return lines;
}

std::vector<std::string> Split(const std::string& s, const std::string& sep) {
  std::vector<std::string> out;
  size_t start = 0;
  for (size_t at; (at = s.find(sep, start)) != std::string::npos; start = at + sep.size()) {
    out.push_back(s.substr(start, at - start));
  }
  out.push_back(s.substr(start));
  return out;
}

// A small suite over the registry's jist planner, with synthetic records for the writers.
BenchSuite SyntheticSuite(CheckpointAxis axis) {
  BenchSuite s = BuiltinSuite("tiny");
  s.planners = {"jist"};
  s.trials = 3;
  if (axis == CheckpointAxis::kTime) {
    s.iteration_limit = 0;
    s.time_limit = 2;
    s.checkpoints = DefaultCheckpoints(CheckpointAxis::kTime, 2);
  }
  return s;
}

TrialRecord SyntheticRecord(const BenchSuite& s, int setup, int trial, int planner, bool solved) {
  TrialRecord r;
  r.setup_index = setup;
  r.planner_index = planner;
  r.trial = trial;
  r.seed = s.seed_base + trial;
  r.setup = s.setups[setup].id;
  r.robot = s.setups[setup].robot;
  r.gripper = s.setups[setup].gripper;
  r.scene = s.setups[setup].scene;
  r.task = TaskName(s.setups[setup].task);
  r.planner = s.planners[planner];
  r.goals = 10 + trial;
  r.counters.iterations = 300;
  r.counters.configuration_checks = 1000 + 7 * trial;
  r.counters.time_total = 0.5;
  r.counters.time_astar = 0.1;
  if (solved) {
    r.status = "solved";
    r.solved = true;
    r.history = {{0.2, 2.0 + trial, 3}, {0.9, 1.5 + trial, 40}};
    r.cost = 1.5 + trial;
    r.time_to_first = 0.2;
    r.first_iteration = 3;
    r.waypoints = 12;
    r.clearance = 0.01;
    r.valid = true;
    r.execution = "success";
    r.execution_reason = "picked \"as planned\"";  // a quote for the CSV quoting
    r.image_check = (setup + trial + planner) % 2 == 0 ? "success" : "not_visible";
    r.image_reason = "seen";
    if (r.task == "pick") {
      r.hold_slip = 0.001 * (trial + 1);
      r.hold_turn = 0.01 * (trial + 1);
    } else {
      r.place_error = 0.002 * (trial + 1);
      r.place_turn = 0.02 * (trial + 1);
    }
  } else {
    r.status = "iteration_limit";
    r.message = "no goal configuration reached, in time";  // a comma for the CSV quoting
  }
  for (double c : s.checkpoints) r.checkpoint_costs.push_back(CostAt(r.history, s.axis(), c));
  return r;
}

BenchRecords SyntheticRecords(CheckpointAxis axis) {
  BenchRecords b;
  b.suite = SyntheticSuite(axis);
  b.fingerprint = SuiteFingerprint(b.suite);
  b.runs.push_back({0, 1, "hostA", "Some CPU x 2", "2024-01-01 00:00:00", 3.5, 2});
  for (int s = 0; s < int(b.suite.setups.size()); ++s) {
    for (int t = 0; t < b.suite.trials; ++t) b.records.push_back(SyntheticRecord(b.suite, s, t, 0, t != 1));
  }
  return b;
}

// --- suites

TEST(BenchSuite, PaperSuiteIsThePapersSetups) {
  const BenchSuite s = BuiltinSuite("paper");
  ASSERT_EQ(s.setups.size(), 10u);
  std::vector<std::string> ids;
  for (const BenchSetup& b : s.setups) ids.push_back(b.id);
  const std::vector<std::string> expected = {
      "pick_iiwa14_reflex_table",  "pick_iiwa14_reflex_shelf",  "pick_baxter_parallel_table",
      "pick_baxter_parallel_shelf", "pick_sda10f_reflex_table",  "pick_sda10f_reflex_shelf",
      "pick_sda10f_vacuum_table",  "pick_sda10f_vacuum_shelf",  "place_sda10f_vacuum_table",
      "place_sda10f_vacuum_shelf"};
  EXPECT_EQ(ids, expected);
  EXPECT_EQ(s.trials, 50);
  EXPECT_EQ(s.time_limit, 30);
  EXPECT_EQ(s.iteration_limit, 0u);
  EXPECT_EQ(s.axis(), CheckpointAxis::kTime);
  EXPECT_EQ(s.roadmap_vertices, 25000);
  EXPECT_EQ(s.planner_settings.at("jist").at("kappa"), "20");
  EXPECT_EQ(s.checkpoints, (std::vector<double>{0.5, 1, 2, 5, 10, 20, 30}));
  // Every planner of the registry, in its order.
  ASSERT_EQ(s.planners.size(), Planners().size());
  for (size_t i = 0; i < s.planners.size(); ++i) EXPECT_EQ(s.planners[i], Planners()[i].name);
  EXPECT_NO_THROW(ValidateSuite(s));
}

TEST(BenchSuite, SmallSuitesAreSubsetsWithSmallerBudgets) {
  const BenchSuite quick = BuiltinSuite("quick"), tiny = BuiltinSuite("tiny");
  EXPECT_EQ(quick.setups.size(), 2u);
  EXPECT_LT(quick.time_limit, 30);
  EXPECT_LT(quick.roadmap_vertices, 25000);
  EXPECT_EQ(tiny.trials, 2);
  EXPECT_GT(tiny.iteration_limit, 0u);
  EXPECT_EQ(tiny.axis(), CheckpointAxis::kIterations);
  EXPECT_EQ(tiny.checkpoints.back(), double(tiny.iteration_limit));
  EXPECT_LE(tiny.roadmap_vertices, 2000);
  for (const BenchSuite* s : {&quick, &tiny}) EXPECT_NO_THROW(ValidateSuite(*s));
}

TEST(BenchSuite, DefaultCheckpointsAreFractionsOfTheBudget) {
  EXPECT_EQ(DefaultCheckpoints(CheckpointAxis::kIterations, 300),
            (std::vector<double>{5, 10, 20, 50, 100, 200, 300}));
  // Rounded iterations stay distinct and positive.
  EXPECT_EQ(DefaultCheckpoints(CheckpointAxis::kIterations, 3), (std::vector<double>{1, 2, 3}));
  const std::vector<double> t = DefaultCheckpoints(CheckpointAxis::kTime, 2);
  EXPECT_EQ(t.back(), 2);
  EXPECT_TRUE(std::is_sorted(t.begin(), t.end()));
}

TEST(BenchSuite, BadInputNamesTheFieldAndTheValue) {
  ExpectInputError([] { BuiltinSuite("huge"); }, {"--suite", "huge", "paper", "quick", "tiny"});
  ExpectInputError(
      [] {
        BenchSuite s = BuiltinSuite("paper");
        SelectSetups(s, {"pick_iiwa14_reflex_table", "pick_on_the_moon"});
      },
      {"--setups", "pick_on_the_moon", "pick_iiwa14_reflex_shelf"});
  const auto with = [](auto change) {
    BenchSuite s = BuiltinSuite("tiny");
    change(s);
    return [s] { ValidateSuite(s); };
  };
  ExpectInputError(with([](BenchSuite& s) { s.trials = 0; }), {"--trials", "0"});
  ExpectInputError(with([](BenchSuite& s) { s.planners = {"jist", "no-such-planner"}; }),
                   {"no-such-planner", "jist"});
  ExpectInputError(with([](BenchSuite& s) { s.planners = {"jist", "jist"}; }),
                   {"--planners", "twice"});
  ExpectInputError(with([](BenchSuite& s) { s.checkpoints = {10, 5}; }), {"--checkpoints", "5"});
  ExpectInputError(with([](BenchSuite& s) { s.checkpoints = {10, 301}; }),
                   {"--checkpoints", "301"});
  ExpectInputError(with([](BenchSuite& s) { s.time_limit = 0, s.iteration_limit = 0; }),
                   {"--time"});
  ExpectInputError(with([](BenchSuite& s) { s.time_limit = std::nan(""); }), {"--time"});
  // Planner settings are checked before any trial runs: name, value, and planner run.
  ExpectInputError(with([](BenchSuite& s) { s.planner_settings["jist"]["kapa"] = "20"; }),
                   {"kapa", "kappa"});
  ExpectInputError(with([](BenchSuite& s) { s.planner_settings["jist"]["kappa"] = "-3"; }),
                   {"kappa", "-3"});
  EXPECT_NO_THROW(with([](BenchSuite& s) { s.planner_settings["jist"]["kappa"] = "20"; })());
}

TEST(BenchSuite, SelectSetupsKeepsTheSuiteOrder) {
  BenchSuite s = BuiltinSuite("paper");
  SelectSetups(s, {"place_sda10f_vacuum_shelf", "pick_iiwa14_reflex_table"});
  ASSERT_EQ(s.setups.size(), 2u);
  EXPECT_EQ(s.setups[0].id, "pick_iiwa14_reflex_table");
  EXPECT_EQ(s.setups[1].id, "place_sda10f_vacuum_shelf");
  EXPECT_EQ(s.setups[1].task, Task::kPlace);
}

TEST(BenchSuite, PairsRemakeTheSetupsForEachTaskAndScene) {
  BenchSuite s = BuiltinSuite("families");
  const size_t scenes = SceneFamilyNames().size();
  UsePairs(s, {{"menagerie:universal_robots_ur5e", "parallel"},
               {"/x/my arm.urdf", "menagerie:robotiq_2f85"}});
  ASSERT_EQ(s.setups.size(), 2 * scenes);
  EXPECT_EQ(s.setups[0].id, "pick_universal_robots_ur5e_parallel_family_bookshelf");
  EXPECT_EQ(s.setups[0].robot, "menagerie:universal_robots_ur5e");
  EXPECT_EQ(s.setups[1].id, "pick_my_arm_robotiq_2f85_family_bookshelf");
  EXPECT_EQ(s.setups[1].robot, "/x/my arm.urdf");
  EXPECT_EQ(s.setups[1].gripper, "menagerie:robotiq_2f85");
  EXPECT_EQ(s.setups[2].scene, s.setups[3].scene);
  EXPECT_NE(s.setups[1].scene, s.setups[2].scene);
  EXPECT_NO_THROW(ValidateSuite(s));
  // Files named robot.xml (robosuite's arms) are told apart by their folders.
  BenchSuite two = BuiltinSuite("families");
  UsePairs(two, {{"robots/kinova3/robot.xml", "parallel"}, {"robots/xarm7/robot.xml", "parallel"}});
  EXPECT_EQ(two.setups[0].id, "pick_kinova3_parallel_family_bookshelf");
  EXPECT_EQ(two.setups[1].id, "pick_xarm7_parallel_family_bookshelf");
  EXPECT_NO_THROW(ValidateSuite(two));
  // The paper suite's picks and places, on both scenes: four (task, scene) pairs.
  BenchSuite paper = BuiltinSuite("paper");
  UsePairs(paper, {{"iiwa14", "vacuum"}});
  ASSERT_EQ(paper.setups.size(), 4u);
  EXPECT_EQ(paper.setups[0].id, "pick_iiwa14_vacuum_table");
  EXPECT_EQ(paper.setups.back().id, "place_iiwa14_vacuum_shelf");
  const std::string empty =
      testing::InputErrorMessage([&] { UsePairs(paper, {{"iiwa14", ""}}); });
  EXPECT_NE(empty.find("expected ROBOT+GRIPPER"), std::string::npos) << empty;
}

TEST(BenchSuite, FingerprintChangesWithWhatDecidesAnOutcome) {
  const BenchSuite a = BuiltinSuite("tiny");
  EXPECT_EQ(SuiteFingerprint(a), SuiteFingerprint(BuiltinSuite("tiny")));
  std::set<std::string> prints = {SuiteFingerprint(a)};
  BenchSuite b = a;
  b.seed_base = 7;
  prints.insert(SuiteFingerprint(b));
  b = a;
  b.iteration_limit = 301;
  prints.insert(SuiteFingerprint(b));
  b = a;
  b.planner_settings["jist"]["kappa"] = "8";
  prints.insert(SuiteFingerprint(b));
  b = a;
  b.roadmap_vertices = 2001;
  prints.insert(SuiteFingerprint(b));
  EXPECT_EQ(prints.size(), 5u);
  // Settings of planners that do not run do not matter.
  b = a;
  b.planner_settings["not-running"]["x"] = "1";
  EXPECT_EQ(SuiteFingerprint(b), SuiteFingerprint(a));
}

// --- shards

TEST(BenchShard, ParsesIOverN) {
  const Shard s = ParseShard("2/5");
  EXPECT_EQ(s.index, 2);
  EXPECT_EQ(s.count, 5);
  for (const char* bad : {"5/5", "1", "-1/3", "a/b", "1/0", "1/2/3", "/2", ""}) {
    ExpectInputError([bad] { ParseShard(bad); }, {"--shard", bad});
  }
}

TEST(BenchShard, ShardsPartitionTheTrialsInCanonicalOrder) {
  BenchSuite s = BuiltinSuite("paper");
  s.planners = {"jist", "jist2", "jist3"};  // names only: ShardTrials needs no registry
  s.trials = 7;
  const std::vector<TrialKey> all = ShardTrials(s, {0, 1});
  ASSERT_EQ(all.size(), s.setups.size() * 7 * s.planners.size());
  for (size_t i = 0; i < all.size(); ++i) {
    EXPECT_EQ(CanonicalIndex(s, all[i].setup_index, all[i].trial, all[i].planner_index),
              int64_t(i));
  }
  for (int n : {1, 2, 3, 7, 1000}) {
    std::set<int64_t> seen;
    size_t total = 0;
    for (int i = 0; i < n; ++i) {
      const std::vector<TrialKey> part = ShardTrials(s, {i, n});
      // Whole (setup, seed) units, every planner of a seed in one shard; balanced in units.
      const size_t planners = s.planners.size(), units = all.size() / planners;
      ASSERT_EQ(part.size() % planners, 0u);
      EXPECT_LE(part.size() / planners, (units + n - 1) / n);
      EXPECT_GE(part.size() / planners, units / n);
      for (size_t k = 0; k < part.size(); ++k) {
        EXPECT_EQ(part[k].planner_index, int(k % planners));
        EXPECT_EQ(part[k].trial, part[k - k % planners].trial);
        EXPECT_EQ(part[k].setup_index, part[k - k % planners].setup_index);
      }
      int64_t previous = -1;
      for (const TrialKey& k : part) {
        const int64_t c = CanonicalIndex(s, k.setup_index, k.trial, k.planner_index);
        EXPECT_GT(c, previous);
        previous = c;
        EXPECT_TRUE(seen.insert(c).second) << "trial " << c << " in two shards";
      }
      total += part.size();
    }
    EXPECT_EQ(total, all.size());
    EXPECT_EQ(seen.size(), all.size());
  }
}

// --- records

TEST(BenchRecords, CostAtReadsTheHistoryOnEitherAxis) {
  const std::vector<Improvement> h = {{0.5, 3.0, 9}, {1.5, 2.0, 99}, {4.0, 1.0, 499}};
  EXPECT_EQ(CostAt(h, CheckpointAxis::kTime, 0.4), kInf);
  EXPECT_EQ(CostAt(h, CheckpointAxis::kTime, 0.5), 3.0);
  EXPECT_EQ(CostAt(h, CheckpointAxis::kTime, 2.0), 2.0);
  EXPECT_EQ(CostAt(h, CheckpointAxis::kTime, 100), 1.0);
  // Found in iteration 9 (0-based): there after 10 iterations.
  EXPECT_EQ(CostAt(h, CheckpointAxis::kIterations, 9), kInf);
  EXPECT_EQ(CostAt(h, CheckpointAxis::kIterations, 10), 3.0);
  EXPECT_EQ(CostAt(h, CheckpointAxis::kIterations, 100), 2.0);
  EXPECT_EQ(CostAt(h, CheckpointAxis::kIterations, 500), 1.0);
  EXPECT_EQ(CostAt({}, CheckpointAxis::kIterations, 500), kInf);
}

TEST(BenchRecords, JsonRoundTripIsExact) {
  const BenchRecords b = SyntheticRecords(CheckpointAxis::kIterations);
  const std::string dir = testing::TempDir();
  WriteRecords(b, dir);
  const BenchRecords r = ReadRecords(dir);
  EXPECT_EQ(r.fingerprint, b.fingerprint);
  EXPECT_EQ(SuiteToJson(r.suite).dump(), SuiteToJson(b.suite).dump());
  ASSERT_EQ(r.records.size(), b.records.size());
  for (size_t i = 0; i < r.records.size(); ++i) {
    EXPECT_EQ(RecordToJson(r.records[i]).dump(), RecordToJson(b.records[i]).dump());
  }
  // Unsolved: cost inf and clearance NaN survive as null.
  EXPECT_EQ(r.records[1].cost, kInf);
  EXPECT_TRUE(std::isnan(r.records[1].clearance));
  EXPECT_EQ(r.records[1].checkpoint_costs.back(), kInf);
  EXPECT_EQ(DeterministicDigest(r.records), DeterministicDigest(b.records));
  EXPECT_EQ(r.records[0].hold_slip, b.records[0].hold_slip);
  EXPECT_TRUE(std::isnan(r.records[1].hold_slip));  // not executed: null
  ASSERT_EQ(r.runs.size(), 1u);
  EXPECT_EQ(r.runs[0].host, "hostA");
  EXPECT_EQ(r.runs[0].cpu, "Some CPU x 2");
}

TEST(BenchRecords, DigestSeesDeterministicFieldsOnly) {
  const BenchRecords b = SyntheticRecords(CheckpointAxis::kIterations);
  const std::string digest = DeterministicDigest(b.records);
  std::vector<TrialRecord> timing = b.records;
  timing[0].time_to_first = 99;
  timing[0].counters.time_tree = 42;
  timing[0].history[0].time = 7;
  EXPECT_EQ(DeterministicDigest(timing), digest);
  std::vector<TrialRecord> reordered(b.records.rbegin(), b.records.rend());
  EXPECT_EQ(DeterministicDigest(reordered), digest);
  std::vector<TrialRecord> changed = b.records;
  changed[0].counters.configuration_checks += 1;
  EXPECT_NE(DeterministicDigest(changed), digest);
  changed = b.records;
  changed[0].cost = std::nextafter(changed[0].cost, 10.0);
  EXPECT_NE(DeterministicDigest(changed), digest);
  changed = b.records;
  changed[0].hold_slip += 1e-6;  // execution is deterministic too
  EXPECT_NE(DeterministicDigest(changed), digest);
}

TEST(BenchRecords, RecordsWithoutExecutionMarginsStillRead) {
  // Records of the same format without the margins read them as not measured.
  const BenchRecords b = SyntheticRecords(CheckpointAxis::kIterations);
  const std::string dir = testing::TempDir() + "/old_records";
  std::filesystem::create_directories(dir);
  WriteRecords(b, dir);
  nlohmann::json j;
  std::ifstream(dir + "/records.json") >> j;
  for (auto& r : j["records"]) {
    for (const char* key : {"hold_slip", "hold_turn", "place_error", "place_turn"}) r.erase(key);
  }
  std::ofstream(dir + "/records.json") << j.dump();
  const BenchRecords r = ReadRecords(dir);
  ASSERT_EQ(r.records.size(), b.records.size());
  EXPECT_TRUE(std::isnan(r.records[0].hold_slip));
  EXPECT_EQ(r.records[0].execution, "success");
}

TEST(BenchRecords, TheImageCheckIsRecordedAndCheckedWhenRead) {
  const BenchRecords b = SyntheticRecords(CheckpointAxis::kIterations);
  const std::string dir = testing::TempDir() + "/image_records";
  std::filesystem::create_directories(dir);
  WriteRecords(b, dir);
  const BenchRecords r = ReadRecords(dir);
  ASSERT_EQ(r.records[0].image_check, b.records[0].image_check);
  EXPECT_EQ(r.records[0].image_reason, "seen");
  EXPECT_EQ(r.records[0].execution_reason, b.records[0].execution_reason);
  // Agreement in the summary: a not_visible check agrees with nothing.
  int executed = 0, agree = 0;
  for (const TrialRecord& t : b.records) {
    if (t.image_check.empty()) continue;
    ++executed;
    agree += t.image_check != "not_visible" && (t.image_check == "success") ==
                                                   (t.execution == "success");
  }
  ASSERT_GT(executed, agree);  // the synthetic set has both kinds
  const nlohmann::ordered_json summary = Summarize(b);
  int seen_executed = 0;
  double weighted = 0;
  for (const auto& setup : summary["setups"]) {
    for (const auto& [planner, g] : setup["planners"].items()) {
      if (!g.contains("image_agreement")) continue;
      int n = 0;
      for (const auto& [verdict, count] : g["image_checks"].items()) n += count.get<int>();
      seen_executed += n;
      weighted += n * g["image_agreement"].get<double>();
    }
  }
  EXPECT_EQ(seen_executed, executed);
  EXPECT_NEAR(weighted, agree, 1e-9);
  // An unknown verdict is refused, naming the field.
  nlohmann::json j;
  std::ifstream(dir + "/records.json") >> j;
  j["records"][0]["image_check"] = "probably";
  std::ofstream(dir + "/records.json") << j.dump();
  ExpectInputError([&] { ReadRecords(dir); }, {"image_check", "probably", "not_visible"});
}

TEST(BenchRecords, ReadingBadFilesNamesTheFileAndField) {
  const std::string dir = testing::TempDir();
  ExpectInputError([&] { ReadRecords(dir + "/nothing"); }, {"nothing", "records.json"});
  std::ofstream(dir + "/bad.json") << "{not json";
  ExpectInputError([&] { ReadRecords(dir + "/bad.json"); }, {"bad.json", "JSON"});
  std::ofstream(dir + "/other.json") << R"({"format": "jist-plan/1"})";
  ExpectInputError([&] { ReadRecords(dir + "/other.json"); },
                   {"other.json", "format", "jist-bench-records/1"});
  // A records file whose suite was edited no longer matches its fingerprint.
  const BenchRecords b = SyntheticRecords(CheckpointAxis::kIterations);
  WriteRecords(b, dir);
  std::string text = ReadFile(dir + "/records.json");
  const size_t at = text.find("\"seed_base\": 1");
  ASSERT_NE(at, std::string::npos);
  text.replace(at, 14, "\"seed_base\": 2");
  std::ofstream(dir + "/records.json") << text;
  ExpectInputError([&] { ReadRecords(dir); }, {"fingerprint"});
}

TEST(BenchRecords, MergeJoinsSlicesIntoTheCanonicalWhole) {
  const BenchRecords whole = SyntheticRecords(CheckpointAxis::kIterations);
  std::vector<BenchRecords> slices(3);
  for (int i = 0; i < 3; ++i) {
    slices[i].suite = whole.suite;
    slices[i].fingerprint = whole.fingerprint;
    slices[i].runs = {{i, 3, "host" + std::to_string(i), "cpu", "2024-01-01 00:00:0" + std::to_string(i), 1, 1}};
  }
  for (size_t k = 0; k < whole.records.size(); ++k) slices[(k * 7) % 3].records.push_back(whole.records[k]);
  // Given in any order, the merge is the whole, sorted.
  const BenchRecords merged = MergeRecords({slices[2], slices[0], slices[1]}, {"c", "a", "b"}, false);
  ASSERT_EQ(merged.records.size(), whole.records.size());
  for (size_t i = 0; i < merged.records.size(); ++i) {
    EXPECT_EQ(RecordToJson(merged.records[i]).dump(), RecordToJson(whole.records[i]).dump());
  }
  ASSERT_EQ(merged.runs.size(), 3u);
  EXPECT_EQ(merged.runs[0].shard_index, 0);
  EXPECT_EQ(CsvText(merged), CsvText(whole));
  EXPECT_EQ(Summarize(merged)["deterministic_digest"], Summarize(whole)["deterministic_digest"]);

  ExpectInputError([&] { MergeRecords({slices[0], slices[1]}, {"a", "b"}, false); },
                   {"missing", "--allow-partial"});
  EXPECT_EQ(MergeRecords({slices[0], slices[1]}, {"a", "b"}, true).records.size(),
            slices[0].records.size() + slices[1].records.size());
  ExpectInputError([&] { MergeRecords({slices[0], slices[1], slices[1]}, {"a", "b", "b2"}, false); },
                   {"'b'", "'b2'", "both"});
  BenchRecords other = slices[2];
  other.suite.seed_base = 9;
  other.fingerprint = SuiteFingerprint(other.suite);
  ExpectInputError([&] { MergeRecords({slices[0], slices[1], other}, {"a", "b", "z"}, false); },
                   {"'z'", "fingerprint", "one run"});
}

// --- writers

TEST(BenchCsv, OneRowPerRecordWithEmptyMissingValues) {
  const BenchRecords b = SyntheticRecords(CheckpointAxis::kIterations);
  const std::vector<std::string> lines = Lines(CsvText(b));
  ASSERT_EQ(lines.size(), b.records.size() + 1);
  const std::vector<std::string> header = Split(lines[0], ",");
  EXPECT_EQ(header, CsvColumns(b.suite));
  EXPECT_NE(std::find(header.begin(), header.end(), "cost_at_300it"), header.end());
  const auto column = [&](const std::string& name) {
    return size_t(std::find(header.begin(), header.end(), name) - header.begin());
  };
  // Row 2 is the unsolved trial: empty cost, quoted message with its comma.
  const std::string& unsolved = lines[2];
  EXPECT_NE(unsolved.find("\"no goal configuration reached, in time\""), std::string::npos);
  const std::vector<std::string> fields = Split(lines[1], ",");
  ASSERT_EQ(fields.size(), header.size());
  EXPECT_EQ(fields[column("planner")], "jist");
  EXPECT_EQ(fields[column("status")], "solved");
  EXPECT_EQ(std::stod(fields[column("cost")]), b.records[0].cost);
  // Found in iteration 3, so there after 4 iterations: the 5-iteration checkpoint has it.
  EXPECT_EQ(std::stod(fields[column("cost_at_5it")]), 2.0);
  EXPECT_EQ(std::stod(fields[column("cost_at_300it")]), 1.5);
  EXPECT_EQ(fields[column("execution_reason")], "\"picked \"\"as planned\"\"\"");
  EXPECT_EQ(fields[column("image_check")], b.records[0].image_check);
  EXPECT_EQ(std::stod(fields[column("hold_slip")]), b.records[0].hold_slip);
  EXPECT_EQ(fields[column("place_error")], "");  // a pick has no placement
  EXPECT_EQ(Split(lines[2], ",")[column("hold_slip")], "");  // not executed
  EXPECT_EQ(CheckpointColumn(CheckpointAxis::kTime, 0.5), "cost_at_0.5s");
  EXPECT_EQ(FormatNumber(kInf), "");
  EXPECT_EQ(std::stod(FormatNumber(0.1 + 0.2)), 0.1 + 0.2);  // exact round trip
}

TEST(BenchSummary, RatesAndCurvesPerSetupAndPlanner) {
  const BenchRecords b = SyntheticRecords(CheckpointAxis::kIterations);
  const nlohmann::ordered_json s = Summarize(b);
  EXPECT_EQ(s["format"], kSummaryFormat);
  ASSERT_EQ(s["setups"].size(), b.suite.setups.size());
  const auto& g = s["setups"][0]["planners"]["jist"];
  EXPECT_EQ(g["trials"], 3);
  EXPECT_EQ(g["solved"], 2);
  EXPECT_DOUBLE_EQ(g["success_rate"].get<double>(), 2.0 / 3);
  // Checkpoints 5 10 20 50 ...: the first solutions (iteration 3) count from 5 on.
  EXPECT_DOUBLE_EQ(g["success_at"][0].get<double>(), 2.0 / 3);
  // At 5 iterations the costs are 2.0 and 4.0; at 50, 1.5 and 3.5.
  EXPECT_DOUBLE_EQ(g["mean_cost_at"][0].get<double>(), 3.0);
  EXPECT_DOUBLE_EQ(g["mean_cost_at"][3].get<double>(), 2.5);
  EXPECT_DOUBLE_EQ(g["cost"]["min"].get<double>(), 1.5);
  EXPECT_DOUBLE_EQ(g["measured"]["first_solution_breakdown"]["astar"].get<double>(), 0.1);
  EXPECT_DOUBLE_EQ(g["measured"]["first_solution_breakdown"]["tree"].get<double>(), 0.1);
  EXPECT_EQ(s["deterministic_digest"], DeterministicDigest(b.records));
  // The executor's margins over the trials that have them (trials 0 and 2 of a pick).
  EXPECT_EQ(g["executions"]["success"], 2);
  EXPECT_DOUBLE_EQ(g["hold_slip"]["median"].get<double>(), 0.002);
  EXPECT_DOUBLE_EQ(g["hold_slip"]["max"].get<double>(), 0.003);
  EXPECT_DOUBLE_EQ(g["hold_turn"]["max"].get<double>(), 0.03);
  EXPECT_FALSE(g.contains("place_error"));
}

// Reads a log the way ompl_benchmark_statistics.py does and checks its structure.
void CheckOmplLog(const std::string& text, const BenchRecords& b, int setup, bool progress) {
  const std::vector<std::string> l = Lines(text);
  size_t i = 0;
  ASSERT_GT(l.size(), 20u);
  EXPECT_EQ(Split(l[i++], " ")[1], "version");
  EXPECT_EQ(l[i++], "Experiment " + b.suite.setups[setup].id);
  const int props = std::stoi(l[i]);
  EXPECT_NE(l[i++].find("experiment properties"), std::string::npos);
  for (int k = 0; k < props; ++k, ++i) {
    const std::vector<std::string> entry = Split(l[i], "=");
    ASSERT_EQ(entry.size(), 2u) << l[i];
    const std::vector<std::string> name_type = Split(entry[0], " ");
    ASSERT_GE(name_type.size(), 2u) << l[i];
    EXPECT_TRUE(name_type[1] == "INTEGER" || name_type[1] == "REAL") << l[i];
  }
  EXPECT_EQ(l[i++].rfind("Running on ", 0), 0u);
  EXPECT_EQ(l[i++].rfind("Starting at ", 0), 0u);
  for (int block = 0; block < 2; ++block) {
    EXPECT_EQ(l[i++], "<<<|");
    while (i < l.size() && l[i] != "|>>>") ++i;
    ASSERT_LT(i, l.size());
    ++i;
  }
  EXPECT_EQ(l[i++], StrCat(b.suite.seed_base, " is the random seed"));
  EXPECT_NE(l[i++].find(" seconds per run"), std::string::npos);
  EXPECT_NE(l[i++].find(" MB per run"), std::string::npos);
  EXPECT_EQ(l[i++], StrCat(b.suite.trials, " runs per planner"));
  EXPECT_NE(l[i++].find(" seconds spent to collect the data"), std::string::npos);
  EXPECT_EQ(l[i++], "1 enum type");
  const std::vector<std::string> statuses = Split(l[i++], "|");
  ASSERT_EQ(statuses.size(), 10u);
  EXPECT_EQ(statuses[0], "status");
  EXPECT_EQ(statuses[7], "Exact solution");
  EXPECT_EQ(l[i++], StrCat(b.suite.planners.size(), " planners"));
  for (size_t p = 0; p < b.suite.planners.size(); ++p) {
    EXPECT_EQ(l[i++], b.suite.planners[p]);
    const int common = std::stoi(l[i++]);
    i += common;
    const int n = std::stoi(l[i]);
    EXPECT_NE(l[i++].find("properties for each run"), std::string::npos);
    std::vector<std::string> names;
    for (int k = 0; k < n; ++k, ++i) {
      const std::vector<std::string> f = Split(l[i], " ");
      ASSERT_GE(f.size(), 2u);
      EXPECT_TRUE(f.back() == "INTEGER" || f.back() == "REAL" || f.back() == "BOOLEAN" ||
                  f.back() == "ENUM") << l[i];
      names.push_back(l[i]);
    }
    const size_t solved_at = std::find(names.begin(), names.end(), "solved BOOLEAN") - names.begin();
    const size_t status_at = std::find(names.begin(), names.end(), "status ENUM") - names.begin();
    ASSERT_LT(solved_at, names.size());
    ASSERT_LT(status_at, names.size());
    const int runs = std::stoi(l[i++]);
    int expected_runs = 0;
    for (const TrialRecord& r : b.records) expected_runs += r.setup_index == setup && r.planner_index == int(p);
    EXPECT_EQ(runs, expected_runs);
    int solved = 0;
    for (int k = 0; k < runs; ++k, ++i) {
      const std::vector<std::string> values = Split(l[i], "; ");
      ASSERT_EQ(values.size(), names.size() + 1) << l[i];
      EXPECT_EQ(values.back(), "");
      solved += values[solved_at] == "1";
      EXPECT_EQ(values[status_at], values[solved_at] == "1" ? "6" : "4");
    }
    int expected_solved = 0;
    for (const TrialRecord& r : b.records) {
      expected_solved += r.setup_index == setup && r.planner_index == int(p) && r.solved;
    }
    EXPECT_EQ(solved, expected_solved);
    if (progress) {
      EXPECT_EQ(l[i++], "2 progress properties for each run");
      EXPECT_EQ(l[i++], "time REAL");
      EXPECT_EQ(l[i++], "best cost REAL");
      EXPECT_EQ(std::stoi(l[i++]), runs);
      for (int k = 0; k < runs; ++k, ++i) {
        const std::vector<std::string> samples = Split(l[i], ";");
        ASSERT_EQ(samples.size(), b.suite.checkpoints.size() + 1) << l[i];
        for (size_t c = 0; c + 1 < samples.size(); ++c) {
          const std::vector<std::string> v = Split(samples[c], ",");
          ASSERT_EQ(v.size(), 3u);
          EXPECT_EQ(std::stod(v[0]), b.suite.checkpoints[c]);
          EXPECT_TRUE(v[1] == "inf" || std::isfinite(std::stod(v[1])));
        }
      }
    }
    EXPECT_EQ(l[i++], ".");
  }
  EXPECT_EQ(i, l.size());
}

TEST(BenchOmplLog, FollowsTheBenchmarkLogFormat) {
  for (CheckpointAxis axis : {CheckpointAxis::kTime, CheckpointAxis::kIterations}) {
    const BenchRecords b = SyntheticRecords(axis);
    for (int s = 0; s < int(b.suite.setups.size()); ++s) {
      SCOPED_TRACE(StrCat("axis ", CheckpointAxisName(axis), " setup ", s));
      CheckOmplLog(OmplLogText(b, s), b, s, axis == CheckpointAxis::kTime);
    }
  }
  EXPECT_EQ(OmplStatus("solved"), 6);
  EXPECT_EQ(OmplStatus("timeout"), 4);
  EXPECT_EQ(OmplStatus("invalid_start"), 1);
  EXPECT_EQ(OmplStatus(kProblemErrorStatus), 0);
}

TEST(BenchProgress, TextCountsAndEstimates) {
  EXPECT_EQ(ProgressLine::Text(0, 40, 1), "bench: 0/40 trials (0%), 1s elapsed");
  EXPECT_EQ(ProgressLine::Text(10, 40, 62), "bench: 10/40 trials (25%), 1m02s elapsed, ETA 3m06s");
  EXPECT_EQ(ProgressLine::Text(40, 40, 7300), "bench: 40/40 trials (100%), 2h01m elapsed");
  EXPECT_EQ(FormatDuration(3599.6), "1h00m");
}

TEST(BenchPlots, MissingPythonOrMatplotlibIsAClearError) {
  const BenchRecords b = SyntheticRecords(CheckpointAxis::kTime);
  const std::string dir = testing::TempDir();
  WriteRecords(b, dir);
  for (const char* python : {"/nonexistent/python3", "/bin/false"}) {
    PlotOptions o;
    o.python = python;
    try {
      MakePlots(dir, o);
      ADD_FAILURE() << python << ": no error";
    } catch (const std::runtime_error& e) {
      EXPECT_NE(std::string(e.what()).find("python3-matplotlib"), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find(python), std::string::npos) << e.what();
    }
  }
  PlotOptions o;
  o.script = dir + "/no_script.py";
  EXPECT_THROW(MakePlots(dir, o), std::runtime_error);
}

TEST(BenchPlots, DrawsThePngsFromTheRecords) {
  const BenchRecords b = SyntheticRecords(CheckpointAxis::kTime);
  const std::string dir = testing::TempDir();
  WriteOutputs(b, dir);  // with plots, by /usr/bin/python3
  for (const char* name : {"success_rate.png", "cost.png", "time_breakdown.png"}) {
    const std::string png = ReadFile(std::filesystem::path(dir) / "plots" / name);
    ASSERT_GT(png.size(), 1000u) << name;
    EXPECT_EQ(png.substr(1, 3), "PNG") << name;
  }
  for (const char* name : {"records.json", "trials.csv", "summary.json"}) {
    EXPECT_TRUE(std::filesystem::is_regular_file(std::filesystem::path(dir) / name)) << name;
  }
  for (const BenchSetup& s : b.suite.setups) {
    EXPECT_TRUE(std::filesystem::is_regular_file(std::filesystem::path(dir) / "ompl" / (s.id + ".log")));
  }
}

// --- real trials

// A planner of the test's own: "solves" after a seeded number of iterations with a seeded
// cost, then improves once; throws for a bad option like real planners do.
struct FakeSettings {
  int first = 0;
};

const SettingsSchema<FakeSettings>& FakeSchema() {
  static const SettingsSchema<FakeSettings> schema(
      "fake", {{"first", &FakeSettings::first, 0, 1e6, "its first solution's iteration; 0: drawn"}});
  return schema;
}

PlanResult FakeSolve(const PlanningProblem&, const PlannerOptions& options, const Termination& t,
                     Rng& rng) {
  const int first = FakeSchema().Parse(options).first;
  PlanResult r;
  const uint64_t at = first > 0 ? uint64_t(first) : 1 + rng.UniformIndex(40);
  const double cost = rng.Uniform(1, 2);
  uint64_t i = 0;
  for (; !t.Done(i); ++i) {
    if (i == at) r.history.push_back({t.Elapsed(), cost, i});
    if (i == 2 * at) r.history.push_back({t.Elapsed(), cost / 2, i});
  }
  r.counters.iterations = i;
  if (r.history.empty()) {
    r.status = PlanStatus::kIterationLimit;
    r.message = "fake: not yet";
    return r;
  }
  r.status = PlanStatus::kSolved;
  r.cost = r.history.back().cost;
  r.time_to_first = r.history.front().time;
  return r;  // no path: nothing to validate
}

void RegisterFakePlanner() {
  static bool done = false;
  if (done) return;
  done = true;
  PlannerInfo info;
  info.name = "fake";
  info.description = "test planner";
  FakeSchema().Describe(&info);
  info.solve = FakeSolve;
  RegisterPlanner(info);
}

TEST(BenchExecution, MarginsOnlyWhereTheyDecidedTheVerdict) {
  ExecutionReport pick;
  pick.task = Task::kPick;
  pick.success = true;
  pick.slip = 0.003;
  pick.hold_rotation = 0.04;
  ExecutionOutcome o = OutcomeOf(pick);
  EXPECT_EQ(o.verdict, "success");
  EXPECT_EQ(o.hold_slip, 0.003);
  EXPECT_EQ(o.hold_turn, 0.04);
  EXPECT_TRUE(std::isnan(o.place_error));
  pick.success = false;
  pick.failure = Failure::kSlipped;
  EXPECT_EQ(OutcomeOf(pick).verdict, "slipped");
  EXPECT_EQ(OutcomeOf(pick).hold_slip, 0.003);
  pick.failure = Failure::kDropped;  // a slip measured on a target that fell means nothing
  EXPECT_TRUE(std::isnan(OutcomeOf(pick).hold_slip));
  ExecutionReport place;
  place.task = Task::kPlace;
  place.failure = Failure::kTipped;
  place.place_position_error = 0.004;
  place.place_rotation_error = 0.3;
  o = OutcomeOf(place);
  EXPECT_EQ(o.verdict, "tipped");
  EXPECT_EQ(o.place_error, 0.004);
  EXPECT_EQ(o.place_turn, 0.3);
  EXPECT_TRUE(std::isnan(o.hold_slip));
  place.failure = Failure::kNotReleased;
  EXPECT_TRUE(std::isnan(OutcomeOf(place).place_error));
}

TEST(BenchRun, FakePlannerTrialsFollowTheirSeedsAndChecks) {
  RegisterFakePlanner();
  BenchSuite s = BuiltinSuite("tiny");
  SelectSetups(s, {"pick_iiwa14_reflex_table"});
  s.planners = {"fake"};
  s.iteration_limit = 100;
  s.checkpoints = {10, 50, 100};
  RunOptions o;
  o.threads = 2;
  o.progress = false;
  o.execute = [](const ManipulationProblem&, const PlanningProblem&, const PlanResult&,
                 const TrialRecord&) {
    ExecutionOutcome outcome;
    outcome.verdict = "fake-verdict";
    outcome.hold_slip = 0.004;
    outcome.hold_turn = 0.05;
    return outcome;
  };
  const BenchRecords b = RunBenchmark(s, o);
  ASSERT_EQ(b.records.size(), 2u);
  for (const TrialRecord& r : b.records) {
    SCOPED_TRACE(r.trial);
    EXPECT_EQ(r.seed, s.seed_base + r.trial);
    EXPECT_EQ(r.counters.iterations, 100u);
    EXPECT_GT(r.goals, 0);
    ASSERT_TRUE(r.solved);
    EXPECT_EQ(r.execution, "fake-verdict");
    EXPECT_EQ(r.hold_slip, 0.004);
    EXPECT_EQ(r.hold_turn, 0.05);
    EXPECT_TRUE(std::isnan(r.place_error));
    // The same numbers the planner's Rng gives for this seed.
    Rng rng(PlannerSeed(r.seed, "fake"));
    const uint64_t at = 1 + rng.UniformIndex(40);
    const double cost = rng.Uniform(1, 2);
    EXPECT_EQ(r.first_iteration, int64_t(at));
    EXPECT_EQ(r.cost, cost / 2);
    for (size_t c = 0; c < s.checkpoints.size(); ++c) {
      const double cp = s.checkpoints[c];
      const double expected = cp >= 2 * at + 1 ? cost / 2 : cp >= at + 1 ? cost : kInf;
      EXPECT_EQ(r.checkpoint_costs[c], expected) << "checkpoint " << cp;
    }
  }
  EXPECT_NE(PlannerSeed(1, "fake"), PlannerSeed(2, "fake"));
  EXPECT_NE(PlannerSeed(1, "fake"), PlannerSeed(1, "jist"));
  // A bad planner setting is the user's error, not a failed trial.
  s.planner_settings["fake"] = {{"nonsense", "1"}};
  ExpectInputError([&] { RunBenchmark(s, o); }, {"fake", "nonsense", "first"});
}

// The tiny suite's pick with JIST: solved, valid, and the same outcome whatever the thread
// count, the shard count, and whether the roadmap was built or loaded from the cache.
TEST(BenchRun, OutcomesDoNotDependOnThreadsOrShards) {
  RegisterFakePlanner();
  BenchSuite s = BuiltinSuite("tiny");
  SelectSetups(s, {"pick_iiwa14_reflex_table"});
  s.planners = {"jist", "fake"};  // two planners on each seed's one problem
  const std::string dir = testing::TempDir();
  RunOptions o;
  o.cache_dir = dir + "/cache";
  o.progress = false;
  o.threads = 1;
  const BenchRecords one = RunBenchmark(s, o);  // builds the roadmap
  ASSERT_EQ(one.records.size(), 4u);
  int solved = 0;
  for (const TrialRecord& r : one.records) {
    SCOPED_TRACE(StrCat(r.planner, " trial ", r.trial));
    EXPECT_EQ(r.counters.iterations, s.iteration_limit);
    EXPECT_GT(r.goals, 0);
    EXPECT_EQ(r.planner, s.planners[r.planner_index]);
    if (r.planner != "jist" || !r.solved) continue;
    ++solved;
    EXPECT_TRUE(r.valid) << r.validation;
    EXPECT_GT(r.waypoints, 1);
    EXPECT_GE(r.clearance, 0);
    EXPECT_LT(r.clearance, 1);
    EXPECT_GT(r.counters.configuration_checks, 0u);
    EXPECT_GE(r.counters.time_astar, 0);
    // The anytime curve never rises and ends at the final cost.
    for (size_t c = 1; c < r.checkpoint_costs.size(); ++c) {
      EXPECT_LE(r.checkpoint_costs[c], r.checkpoint_costs[c - 1]);
    }
    EXPECT_EQ(r.checkpoint_costs.back(), r.cost);
    EXPECT_GE(r.first_iteration, 0);
  }
  EXPECT_GE(solved, 1) << "JIST solved no tiny pick: the comparison below would be vacuous";

  o.threads = 2;
  const BenchRecords two = RunBenchmark(s, o);  // loads the roadmap
  std::vector<BenchRecords> shards;
  for (int i = 0; i < 3; ++i) {  // more shards than trials: one is empty
    o.shard = {i, 3};
    o.threads = 1;
    shards.push_back(RunBenchmark(s, o));
    const std::string slice = StrCat(dir, "/shard", i);
    WriteRecords(shards.back(), slice);
    shards.back() = ReadRecords(slice);  // through the file, as bench-merge does
  }
  const BenchRecords merged = MergeRecords(shards, {"0", "1", "2"}, false);
  for (const BenchRecords* other : {&two, &merged}) {
    EXPECT_EQ(DeterministicDigest(other->records), DeterministicDigest(one.records));
    ASSERT_EQ(other->records.size(), one.records.size());
    for (size_t i = 0; i < one.records.size(); ++i) {
      const TrialRecord &a = one.records[i], &b = other->records[i];
      EXPECT_EQ(a.status, b.status);
      EXPECT_EQ(a.cost, b.cost);
      EXPECT_EQ(a.checkpoint_costs, b.checkpoint_costs);
      EXPECT_EQ(a.counters.iterations, b.counters.iterations);
      EXPECT_EQ(a.counters.configuration_checks, b.counters.configuration_checks);
      EXPECT_EQ(a.counters.motion_checks, b.counters.motion_checks);
      EXPECT_EQ(a.counters.tree_size, b.counters.tree_size);
      // NaN (no path) on both sides is agreement too.
      EXPECT_TRUE(a.clearance == b.clearance ||
                  (std::isnan(a.clearance) && std::isnan(b.clearance)))
          << a.clearance << " vs " << b.clearance;
      EXPECT_EQ(a.valid, b.valid);
    }
  }
  // The CSV of the merge equals the unsharded CSV outside the measured columns.
  const auto deterministic_csv = [](const BenchRecords& b) {
    std::vector<std::string> rows;
    std::vector<size_t> keep;
    const std::vector<std::string> lines = Lines(CsvText(b));
    const std::vector<std::string> header = Split(lines[0], ",");
    for (size_t c = 0; c < header.size(); ++c) {
      if (header[c].rfind("time_", 0) != 0) keep.push_back(c);
    }
    for (const std::string& line : lines) {
      const std::vector<std::string> f = Split(line, ",");
      std::string row;
      for (size_t c : keep) row += (c < f.size() ? f[c] : "?") + ",";
      rows.push_back(row);
    }
    return rows;
  };
  EXPECT_EQ(deterministic_csv(merged), deterministic_csv(one));
}

}  // namespace
}  // namespace jist::bench
