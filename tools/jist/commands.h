// Each subcommand registers itself on the top-level app and runs when selected.
#pragma once

#include <CLI/CLI.hpp>

#include "common/rng.h"
#include "jist/plan_result.h"
#include "jist/planning_problem.h"
#include "manipulation/problem.h"
#include "scene/scene_builder.h"
#include "testbed/trial.h"

namespace jist::cli {

void RegisterModels(CLI::App& app);
void RegisterModel(CLI::App& app);
void RegisterRender(CLI::App& app);
void RegisterUrdf2Mjcf(CLI::App& app);
void RegisterScene(CLI::App& app);
void RegisterGrasps(CLI::App& app);
void RegisterDemo(CLI::App& app);
void RegisterPlan(CLI::App& app);
void RegisterRun(CLI::App& app);       // cmd_run.cc
void RegisterBench(CLI::App& app);     // cmd_bench.cc
void RegisterBenchMerge(CLI::App& app);  // cmd_bench.cc

/// The options that choose a scene (--robot --gripper --arm --scene --seed --objects
/// --clearance), shared by scene, grasps, plan and run.
void AddSceneOptions(CLI::App* cmd, SceneRequest& request);

/// How to plan: shared by plan and run.
struct PlanningOptions {
  std::string task = "pick";
  double time = 10.0;
  uint64_t iterations = 0;
  bool first_solution = false;
  std::string planner = "jist";
  std::vector<std::string> settings;
  int roadmap_vertices = 25000;
  std::string cache_dir;
};
void AddPlanningOptions(CLI::App* cmd, PlanningOptions& options);
/// --bench-seed: the planner seeded as `jist bench` seeds it (bench::PlannerSeed of --seed
/// and --planner); `replays` says what the flag, with the suite's settings, then replays.
void AddBenchSeedFlag(CLI::App* cmd, bool& flag, const std::string& replays);

/// Runs the chosen planner on the problem (building or loading the roadmap it needs).
PlanResult RunPlanner(const ManipulationProblem& problem, const PlanningOptions& options, Rng& rng,
                      PlanningProblem* planning = nullptr);

/// Thrown by a command whose job did not succeed (exit status 1, message already printed).
struct PlanNotSolved {};

/// The human summary of a trial: scene, plan, execution, renders, verdict (cmd_run.cc).
void PrintTrialSummary(const TrialResult& result);

}  // namespace jist::cli
