// Each subcommand registers itself on the top-level app and runs when selected.
#pragma once

#include <CLI/CLI.hpp>

#include "common/rng.h"
#include "planning/plan_result.h"
#include "planning/planning_problem.h"
#include "manipulation/problem.h"
#include "scene/scene_builder.h"
#include "testbed/trajectory_file.h"
#include "testbed/trial.h"

namespace jist::cli {

/// The `jist` command line: parses argv, runs the subcommand, prints errors. Returns the exit
/// status: 0 success, 1 the job did not succeed, 2 bad input (a command-line error too). With
/// throw_input_errors, bad input throws InputError (its message) instead of being printed.
int Main(int argc, const char* const* argv, bool throw_input_errors = false);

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

/// Checks a whole number's text before CLI11 converts it, which would wrap "-1" into an
/// unsigned and saturate past 2^64: digits only, at most `max`. `note` ends the message.
CLI::Validator WholeNumberText(const std::string& name, uint64_t max, const std::string& note);
/// A seed: a whole number in 0 .. 2^64 - 1.
extern const CLI::Validator kSeedText;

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

/// --trajectory FILE and --trajectory-rate HZ: the plan's time-parameterised trajectory
/// (jist-trajectory/1, ROS JointTrajectory-shaped), shared by plan and run.
struct TrajectoryOptions {
  std::string file;
  double rate = 50;
};
void AddTrajectoryOptions(CLI::App* cmd, TrajectoryOptions& options);
/// Writes it when asked and the plan is solved (prints what it wrote; a note when unsolved).
void WriteTrajectoryIfAsked(const TrajectoryOptions& options, const RobotModel& robot,
                            const PlanResult& plan, const TimingSettings& timing);

/// The testbed request of the scene and planning options (--set parsed, the budget checked).
TrialRequest MakeTrialRequest(const SceneRequest& scene, const PlanningOptions& options);

/// Thrown by a command whose job did not succeed (exit status 1, message already printed).
struct PlanNotSolved {};

/// The human summary of a trial: scene, plan, execution, renders, verdict (cmd_run.cc).
void PrintTrialSummary(const TrialResult& result);

}  // namespace jist::cli
