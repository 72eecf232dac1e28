// jist bench: the planning benchmark (suites x seeds x planners), and jist bench-merge: the
// outputs of a run that was split into shards (e.g. a Slurm array, tools/slurm/).
#include <cmath>
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "benchmark/execution.h"
#include "benchmark/outputs.h"
#include "benchmark/records.h"
#include "benchmark/runner.h"
#include "benchmark/suite.h"
#include "benchmark/summary.h"
#include "commands.h"
#include "common/check.h"
#include "model/catalog.h"
#include "planners/registry.h"

namespace jist::cli {
namespace {

struct BenchOptions {
  std::string suite = "paper";
  int trials = 0;
  double time = -1;
  int64_t iterations = -1;
  std::vector<double> checkpoints;
  std::vector<std::string> planners;
  std::vector<std::string> setups;
  std::vector<std::string> robots;  // ROBOT+GRIPPER
  int64_t seed_base = -1;
  int roadmap_vertices = 0;
  std::vector<std::string> settings;  // PLANNER:name=value
  int threads = 0;
  std::string shard = "0/1";
  std::string cache_dir;
  std::string out;
  bool no_plots = false;
  bool execute = false;
  std::string image_sheets;
  bool follow_up = false;
  bool quiet = false;
  bool list = false;
  bool prepare = false;
};

// The suite after the command line's overrides.
bench::BenchSuite MakeSuite(const BenchOptions& o, const CLI::App& cmd) {
  bench::BenchSuite s = bench::BuiltinSuite(o.suite);
  if (cmd.count("--robots") > 0) {
    std::vector<bench::RobotPair> pairs;
    for (const std::string& text : o.robots) {
      const size_t plus = text.rfind('+');
      bench::RobotPair pair;
      if (plus != std::string::npos) {
        pair.robot = text.substr(0, plus);
        pair.gripper = text.substr(plus + 1);
      }
      if (pair.robot.empty() || pair.gripper.empty()) {
        throw InputError(StrCat("--robots '", text, "': expected ROBOT+GRIPPER, e.g. "
                                "menagerie:universal_robots_ur5e+parallel"));
      }
      // Resolved now, so a wrong name fails before any trial runs.
      try {
        ResolveRobot(pair.robot, "");
        ResolveGripper(pair.gripper);
      } catch (const InputError& e) {
        throw InputError(StrCat("--robots '", text, "': ", e.what()));
      }
      pairs.push_back(pair);
    }
    bench::UsePairs(s, pairs);
  }
  if (cmd.count("--setups") > 0) bench::SelectSetups(s, o.setups);
  if (cmd.count("--planners") > 0) s.planners = o.planners;
  if (cmd.count("--trials") > 0) s.trials = o.trials;
  if (cmd.count("--seed-base") > 0) {
    if (o.seed_base < 0) throw InputError(StrCat("--seed-base ", o.seed_base, ": expected >= 0"));
    s.seed_base = static_cast<uint64_t>(o.seed_base);
  }
  const bool budget_changed = cmd.count("--time") > 0 || cmd.count("--iterations") > 0;
  if (cmd.count("--time") > 0) s.time_limit = o.time;
  if (cmd.count("--iterations") > 0) {
    if (o.iterations < 0) {
      throw InputError(StrCat("--iterations ", o.iterations, ": expected >= 0 (0: no cap)"));
    }
    s.iteration_limit = static_cast<uint64_t>(o.iterations);
  }
  if (s.time_limit == 0 && s.iteration_limit == 0) {
    throw InputError("--time 0 with no --iterations: give a positive time or an iteration cap");
  }
  if (o.follow_up) s.follow_up = true;
  if (cmd.count("--checkpoints") > 0) {
    s.checkpoints = o.checkpoints;
  } else if (budget_changed) {
    s.checkpoints = bench::DefaultCheckpoints(
        s.axis(),
        s.axis() == bench::CheckpointAxis::kTime ? s.time_limit : double(s.iteration_limit));
  }
  if (cmd.count("--roadmap-vertices") > 0) s.roadmap_vertices = o.roadmap_vertices;
  for (const std::string& kv : o.settings) {
    const size_t colon = kv.find(':'), eq = kv.find('=');
    if (colon == std::string::npos || colon == 0 || eq == std::string::npos || eq < colon + 2) {
      throw InputError(StrCat("--set '", kv, "': expected PLANNER:name=value, e.g. jist:kappa=20"));
    }
    const std::string planner = kv.substr(0, colon);
    FindPlanner(planner);  // a misspelt name fails here, listing the planners
    if (std::find(s.planners.begin(), s.planners.end(), planner) == s.planners.end()) {
      throw InputError(StrCat("--set '", kv, "': the run does not include planner '", planner,
                              "' (its planners: ", JoinNames(s.planners), ")"));
    }
    s.planner_settings[planner][kv.substr(colon + 1, eq - colon - 1)] = kv.substr(eq + 1);
  }
  bench::ValidateSuite(s);
  return s;
}

void PrintSuite(const bench::BenchSuite& s) {
  std::printf("suite %s: %zu setups x %d trials x %zu planners (fingerprint %s)\n",
              s.name.c_str(), s.setups.size(), s.trials, s.planners.size(),
              bench::SuiteFingerprint(s).c_str());
  std::printf("  budget: %s%s; checkpoints (%s):", 
              s.time_limit > 0 ? StrCat(s.time_limit, " s").c_str() : "no time limit",
              s.iteration_limit > 0 ? StrCat(", ", s.iteration_limit, " iterations").c_str() : "",
              bench::CheckpointAxisName(s.axis()));
  for (double c : s.checkpoints) std::printf(" %g", c);
  std::printf("\n  clutter seeds %llu .. %llu; R_ee %d vertices\n",
              static_cast<unsigned long long>(s.seed_base),
              static_cast<unsigned long long>(s.seed_base + s.trials - 1), s.roadmap_vertices);
  std::printf("  planners:");
  for (const std::string& p : s.planners) {
    std::printf(" %s", p.c_str());
    if (auto it = s.planner_settings.find(p); it != s.planner_settings.end()) {
      for (const auto& [k, v] : it->second) std::printf(" [%s=%s]", k.c_str(), v.c_str());
    }
  }
  std::printf("\n  setups:\n");
  for (const bench::BenchSetup& b : s.setups) {
    std::printf("    %-30s %s + %s, %s on the %s\n", b.id.c_str(), b.robot.c_str(),
                b.gripper.c_str(), TaskName(b.task), b.scene.c_str());
  }
}

// An executed run's column of one setup and planner: the executions that succeeded, and the
// largest margin (a pick's slip in the hold, a place's distance from the placement).
std::string ExecutionColumn(const nlohmann::ordered_json& g) {
  int done = 0, succeeded = 0;
  if (g.contains("executions")) {
    for (const auto& [verdict, count] : g["executions"].items()) {
      done += count.get<int>();
      if (verdict == "success") succeeded += count.get<int>();
    }
  }
  char margin[32] = "-";
  if (g.contains("hold_slip")) {
    std::snprintf(margin, sizeof(margin), "slip %.1f mm", 1e3 * g["hold_slip"]["max"].get<double>());
  } else if (g.contains("place_error")) {
    std::snprintf(margin, sizeof(margin), "off %.1f mm", 1e3 * g["place_error"]["max"].get<double>());
  }
  char images[32] = "";
  if (g.contains("image_agreement")) {
    std::snprintf(images, sizeof(images), "   %5.1f%%", 100 * g["image_agreement"].get<double>());
  }
  char column[96];
  std::snprintf(column, sizeof(column), "   %4d/%-4d  %-14s%s", succeeded, done, margin, images);
  return column;
}

// One line per setup and planner: success, cost, time to first solution, and with --execute
// the ExecutionColumn.
void PrintTable(const bench::BenchRecords& records) {
  const nlohmann::ordered_json summary = bench::Summarize(records);
  bool executed = false;
  for (const auto& setup : summary["setups"]) {
    for (const auto& [planner, g] : setup["planners"].items()) executed |= g.contains("executions");
  }
  std::printf("%-30s %-10s %9s %10s %12s%s\n", "setup", "planner", "success", "mean cost",
              "first (s)", executed ? "   executed  largest margin   images agree" : "");
  for (const auto& setup : summary["setups"]) {
    for (const auto& [planner, g] : setup["planners"].items()) {
      const auto num = [](const nlohmann::ordered_json& v) {
        return v.is_number() ? StrCat(std::round(v.get<double>() * 1000) / 1000) : "-";
      };
      std::printf("%-30s %-10s %4d/%-4d %10s %12s%s\n", setup["id"].get<std::string>().c_str(),
                  planner.c_str(), g["solved"].get<int>(), g["trials"].get<int>(),
                  num(g["cost"]["mean"]).c_str(),
                  num(g["measured"]["time_to_first"]["mean"]).c_str(),
                  executed ? ExecutionColumn(g).c_str() : "");
    }
  }
  std::printf("deterministic digest %s\n", summary["deterministic_digest"].get<std::string>().c_str());
}

bench::OutputOptions DataOnly() {
  bench::OutputOptions o;
  o.plots = false;
  return o;
}

void PrintWritten(const std::string& out, bool plots) {
  std::printf("wrote %s/: records.json trials.csv summary.json ompl/*.log%s\n", out.c_str(),
              plots ? " plots/*.png" : "");
}

}  // namespace

void RegisterBench(CLI::App& app) {
  CLI::App* cmd = app.add_subcommand(
      "bench", "Run the planning benchmark: setups x clutter seeds x planners, in parallel");
  cmd->footer(
      "Suites: paper (the paper's 10 setups: picks with iiwa14+reflex, baxter+parallel,\n"
      "sda10f+reflex, sda10f+vacuum on the table and the shelf, places with sda10f+vacuum on\n"
      "both; 50 trials of 30 s, R_ee 25,000, kappa 20), quick (2 setups x 5 trials x 2 s), tiny\n"
      "(2 setups x 2 trials, 300 iterations: deterministic), families (the paper's 4 pick\n"
      "pairs in each of the 5 scene families, 10 trials of 5 s, the furniture drawn by each\n"
      "trial's seed). Trial k of every setup uses clutter\n"
      "seed seed-base + k for every planner; its planner's random numbers depend only on the\n"
      "seed and the planner, so outcomes do not depend on --threads or --shard. Under an\n"
      "iteration cap every outcome field is deterministic; times are always measurements.\n"
      "\n"
      "Outputs in --out: records.json (every trial; the input of bench-merge), trials.csv (a row\n"
      "per trial and planner), summary.json, ompl/SETUP.log (OMPL benchmark logs for\n"
      "ompl_benchmark_statistics.py and Planner Arena), plots/*.png (success rate and cost over\n"
      "time per setup, the A*/tree time breakdown; drawn by tools/bench_plots.py with\n"
      "/usr/bin/python3 and matplotlib). A shard (--shard I/N, N > 1) writes its slice's data\n"
      "without plots; `jist bench-merge` joins the slices. Progress (trials done, ETA) goes to\n"
      "stderr. Exit status: 0 done, 1 plots failed, 2 bad input.");
  auto o = std::make_shared<BenchOptions>();
  cmd->add_option("--suite", o->suite, "paper | quick | tiny | families")->capture_default_str();
  cmd->add_option("--trials", o->trials, "Trials per setup and planner (each a clutter seed)");
  cmd->add_option("--time", o->time, "Seconds per trial (anytime planners use all of it)");
  cmd->add_option("--iterations", o->iterations,
                  "Iteration cap per trial (0: none); with a cap the anytime curve is read at "
                  "iteration checkpoints and outcomes are deterministic");
  cmd->add_option("--checkpoints", o->checkpoints,
                  "Where the best cost is read: seconds, or iterations under a cap (default: "
                  "1/60 1/30 1/15 1/6 1/3 2/3 1 of the budget)")
      ->delimiter(',');
  cmd->add_option("--planners", o->planners, "Comma-separated planner names (default: all)")
      ->delimiter(',');
  cmd->add_option("--setups", o->setups, "Comma-separated setup ids of the suite (see --list)")
      ->delimiter(',');
  cmd->add_option("--robots", o->robots,
                  "Comma-separated ROBOT+GRIPPER pairs (ids, menagerie:NAME or paths, as "
                  "`jist run` takes them): the suite's tasks and scenes, each once per pair, "
                  "instead of its own pairs; e.g. --suite families --robots "
                  "menagerie:universal_robots_ur5e+parallel")
      ->delimiter(',');
  cmd->add_option("--seed-base", o->seed_base, "Clutter seed of trial 0 (default 1)");
  cmd->add_option("--roadmap-vertices", o->roadmap_vertices, "Size of JIST's roadmap R_ee");
  cmd->add_option("--set", o->settings,
                  "A planner setting PLANNER:name=value (repeatable), e.g. jist:kappa=20");
  cmd->add_option("--threads", o->threads, "Trials run at once (0: one per hardware thread)")
      ->capture_default_str();
  cmd->add_option("--shard", o->shard, "Run slice I of N (0 <= I < N) of the suite's trials")
      ->capture_default_str();
  cmd->add_option("--cache-dir", o->cache_dir,
                  "Where roadmaps are cached (default $JIST_CACHE_DIR or ~/.cache/jist)");
  cmd->add_option("--out", o->out, "Output folder");
  cmd->add_flag("--no-plots", o->no_plots, "Skip the plots (no Python needed)");
  cmd->add_flag("--execute", o->execute,
                "Execute every solved path on MuJoCo physics and record the verdict and its "
                "margins: a pick's slip and turn in the hand during the hold (hold_slip m, "
                "hold_turn rad), a place's distance and rotation from the placement "
                "(place_error m, place_turn rad); and the image check's verdict beside it "
                "(image_check: what the scene's views and the wrist camera show)");
  cmd->add_option("--image-sheets", o->image_sheets,
                  "With --execute: a contact sheet (PNG of the camera images: RGB, depth, mask) "
                  "in this folder for every trial whose image verdict differs from the physics "
                  "verdict");
  cmd->add_flag("--follow-up", o->follow_up,
                "Goal test of the executor: a goal configuration counts only when the approach "
                "and the lift from it are collision-free (default: the paper's, the pre-grasp "
                "pose)");
  cmd->add_flag("--quiet", o->quiet, "No progress on stderr");
  cmd->add_flag("--list", o->list, "Print the suite (setups, planners, budget) and exit");
  cmd->add_flag("--prepare", o->prepare,
                "Only build (or load) the roadmaps the suite needs into the cache, then exit");
  cmd->callback([o, cmd] {
    const bench::BenchSuite suite = MakeSuite(*o, *cmd);
    if (o->list) {
      PrintSuite(suite);
      return;
    }
    bench::RunOptions run;
    run.threads = o->threads;
    run.shard = bench::ParseShard(o->shard);
    run.cache_dir = o->cache_dir;
    run.progress = !o->quiet;
    if (o->threads < 0) throw InputError(StrCat("--threads ", o->threads, ": expected >= 0"));
    if (o->prepare) {
      bench::PrepareRoadmaps(suite, bench::ShardTrials(suite, {}), run.cache_dir, o->threads,
                             true);
      std::printf("roadmaps ready for suite %s\n", suite.name.c_str());
      return;
    }
    if (o->out.empty()) throw InputError("--out: give the output folder");
    bench::CheckOutputFolder(o->out);
    if (!o->image_sheets.empty() && !o->execute) {
      throw InputError("--image-sheets needs --execute: the sheets show executions");
    }
    if (o->execute) run.execute = bench::SimulatedExecution(o->image_sheets);
    const bench::BenchRecords records = bench::RunBenchmark(suite, run);
    const bool sharded = run.shard.count > 1;
    const bool plots = !o->no_plots && !sharded;
    // The data first, so a plotting failure leaves them in place.
    bench::WriteOutputs(records, o->out, DataOnly());
    PrintTable(records);
    if (plots) bench::MakePlots(o->out);
    PrintWritten(o->out, plots);
    if (sharded) {
      std::printf("shard %d/%d: merge every shard with `jist bench-merge DIR... --out DIR`\n",
                  run.shard.index, run.shard.count);
    }
  });
}

void RegisterBenchMerge(CLI::App& app) {
  CLI::App* cmd = app.add_subcommand(
      "bench-merge", "Merge the outputs of `jist bench --shard I/N` runs into one set of outputs");
  cmd->footer(
      "Reads DIR/records.json of every slice (all must come from the same suite and options:\n"
      "their fingerprints must match), checks that no trial is there twice and that none is\n"
      "missing, sorts them canonically and writes the same outputs as an unsharded run:\n"
      "records.json trials.csv summary.json ompl/*.log plots/*.png. Exit status: 0 done, 1 plots\n"
      "failed, 2 bad input.");
  auto dirs = std::make_shared<std::vector<std::string>>();
  auto out = std::make_shared<std::string>();
  auto allow_partial = std::make_shared<bool>(false);
  auto no_plots = std::make_shared<bool>(false);
  cmd->add_option("dirs", *dirs, "Output folders of the shards")->required();
  cmd->add_option("--out", *out, "Merged output folder")->required();
  cmd->add_flag("--allow-partial", *allow_partial, "Merge even when some trials are missing");
  cmd->add_flag("--no-plots", *no_plots, "Skip the plots (no Python needed)");
  cmd->callback([=] {
    bench::CheckOutputFolder(*out);
    std::vector<bench::BenchRecords> slices;
    for (const std::string& d : *dirs) slices.push_back(bench::ReadRecords(d));
    const bench::BenchRecords merged = bench::MergeRecords(slices, *dirs, *allow_partial);
    bench::WriteOutputs(merged, *out, DataOnly());
    std::printf("merged %zu slices: %zu trial records of suite %s\n", slices.size(),
                merged.records.size(), merged.suite.name.c_str());
    PrintTable(merged);
    if (!*no_plots) bench::MakePlots(*out);
    PrintWritten(*out, !*no_plots);
  });
}

}  // namespace jist::cli
