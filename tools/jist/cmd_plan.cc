#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <limits>

#include "benchmark/trial.h"
#include "commands.h"
#include "common/check.h"
#include "common/data_dir.h"
#include "common/files.h"
#include "jist/ee_roadmap.h"
#include "planning/path_tools.h"
#include "planning/plan_file.h"
#include "planners/registry.h"
#include "manipulation/problem.h"

namespace jist::cli {

void AddBenchSeedFlag(CLI::App* cmd, bool& flag, const std::string& replays) {
  cmd->add_flag("--bench-seed", flag,
                "Seed the planner as `jist bench` does on this clutter seed (from --seed and "
                "--planner) instead of with --seed itself; with the suite's settings (--set "
                "kappa=20 for jist) " + replays);
}

void AddTrajectoryOptions(CLI::App* cmd, TrajectoryOptions& o) {
  cmd->add_option("--trajectory", o.file,
                  "Also write the plan's time-parameterised trajectory, as the executor follows "
                  "it, in the shape of ROS's JointTrajectory (joint_names; points with "
                  "positions, velocities, accelerations, time_from_start)");
  cmd->add_option("--trajectory-rate", o.rate, "Samples per second of --trajectory")
      ->check(CLI::Range(kMinTrajectoryRate, kMaxTrajectoryRate))
      ->capture_default_str();
}

void WriteTrajectoryIfAsked(const TrajectoryOptions& o, const RobotModel& robot,
                            const PlanResult& plan, const TimingSettings& timing) {
  if (o.file.empty()) return;
  if (!plan.solved()) {
    std::printf("  no trajectory written: the plan is not solved\n");
    return;
  }
  const nlohmann::json doc = PlanTrajectoryJson(robot, plan.path, timing, o.rate);
  WriteTrajectoryFile(doc, o.file, "--trajectory");
  std::printf("  wrote %s (%zu points, %.2f s)\n", o.file.c_str(), doc["points"].size(),
              doc["duration"].get<double>());
}

namespace {

// Each planner's description, then one line per setting: the settings' own declarations.
std::string PlannersHelp() {
  std::string help;
  for (const PlannerInfo& p : Planners()) {
    help += "\n    " + p.name + ": " + p.description;
    size_t width = 0;
    for (const SettingInfo& s : p.settings) {
      width = std::max(width, s.name.size() + 1 + s.default_value.size());
    }
    for (const SettingInfo& s : p.settings) {
      const std::string pair = s.name + "=" + s.default_value;
      help += "\n      " + pair + std::string(width + 2 - pair.size(), ' ') + s.meaning + "; " +
              s.Accepts();
    }
  }
  return help;
}

}  // namespace

void AddPlanningOptions(CLI::App* cmd, PlanningOptions& o) {
  cmd->add_option("--task", o.task, "pick (reach a pre-grasp) or place (reach a pre-placement "
                                    "with the object in hand)")->capture_default_str();
  cmd->add_option("--time", o.time, "Planning time in seconds (anytime planners use all of it)")
      ->capture_default_str();
  cmd->add_option("--iterations", o.iterations, "Stop after this many iterations instead (0: no cap)")
      ->check(WholeNumberText("N", std::numeric_limits<uint64_t>::max(), ""))
      ->capture_default_str();
  cmd->add_flag("--first-solution", o.first_solution,
                "Stop at the first solution instead of improving it until --time");
  cmd->add_option("--planner", o.planner,
                  "Planner, each with its --set settings (name=default, meaning; allowed values):" +
                      PlannersHelp())
      ->capture_default_str();
  cmd->add_option("--set", o.settings,
                  "Planner setting name=value (repeatable), e.g. kappa=20; --planner lists them");
  cmd->add_option("--roadmap-vertices", o.roadmap_vertices,
                  "Size of JIST's end-effector roadmap R_ee (built once, then cached)")
      ->capture_default_str();
  cmd->add_option("--cache-dir", o.cache_dir,
                  "Where roadmaps are cached (default $JIST_CACHE_DIR or ~/.cache/jist)");
}

TrialRequest MakeTrialRequest(const SceneRequest& scene, const PlanningOptions& o) {
  TrialRequest r;
  SetTrialScene(r, scene);
  r.task = ParseTask(o.task);
  r.planner = o.planner;
  for (const std::string& kv : o.settings) {
    const size_t eq = kv.find('=');
    if (eq == std::string::npos || eq == 0) {
      throw InputError(StrCat("--set '", kv, "': expected name=value"));
    }
    r.planner_options[kv.substr(0, eq)] = kv.substr(eq + 1);
  }
  // A wrong planner or setting fails here, before the scene, its goals and a roadmap are built.
  const PlannerInfo& planner = FindPlanner(r.planner);
  if (planner.resolve_settings) planner.resolve_settings(r.planner_options);
  if (!(o.time > 0) && o.iterations == 0) {
    throw InputError(StrCat("--time ", o.time, ": give a positive time or --iterations"));
  }
  r.planning_time = o.time > 0 ? o.time : 0;
  r.iterations = o.iterations;
  r.first_solution = o.first_solution;
  r.roadmap_vertices = o.roadmap_vertices;
  r.cache_dir = o.cache_dir;
  return r;
}

namespace {

// PLAN.scene.xml is jist's to write only when it is absent or an earlier composed scene:
// `--out notes.json` must not overwrite a user's notes.scene.xml.
void CheckSceneBesidePlan(const std::filesystem::path& scene_path) {
  CheckOutputPath(scene_path, "--out");
  std::error_code ec;
  if (!std::filesystem::exists(scene_path, ec)) return;
  std::ifstream in(scene_path);
  std::string head(512, '\0');
  in.read(head.data(), static_cast<std::streamsize>(head.size()));
  head.resize(static_cast<size_t>(in.gcount()));
  if (head.find("composed by jist") == std::string::npos) {
    throw InputError(StrCat("--out: '", scene_path.string(), "', where the plan's scene goes, "
                            "exists and was not written by jist; move it or choose another "
                            "--out"));
  }
}

}  // namespace

void RegisterPlan(CLI::App& app) {
  CLI::App* cmd = app.add_subcommand(
      "plan", "Plan a pick or a place in a scene and write the plan (JSON) and the scene (MJCF)");
  cmd->footer(
      "Writes PLAN.json (format jist-plan/1) and, next to it, PLAN.scene.xml: the composed scene\n"
      "whose keyframe 'start' is the start state. The path's waypoints are joint values of the\n"
      "planning joints (\"joints\"); straight joint-space segments between them are the motion.\n"
      "A trial of `jist bench --suite paper` again, as a plan file (trial k: clutter seed k + 1):\n"
      "  jist plan --robot iiwa14 --gripper reflex --scene shelf --seed 43 --paper-goal-test\n"
      "    --bench-seed --set kappa=20 --time 5 --out trial43.json\n"
      "Exit status: 0 solved, 1 not solved (timeout, no goal, invalid start), 2 bad input.");
  auto request = std::make_shared<SceneRequest>();
  auto o = std::make_shared<PlanningOptions>();
  auto out = std::make_shared<std::string>();
  auto paper_goal_test = std::make_shared<bool>(false);
  auto bench_seed = std::make_shared<bool>(false);
  AddSceneOptions(cmd, *request);
  AddPlanningOptions(cmd, *o);
  cmd->add_flag("--paper-goal-test", *paper_goal_test,
                "The paper's goal test, as `jist bench` uses it unless --follow-up: the TCP at a "
                "pre-grasp / pre-placement pose, without also requiring a collision-free "
                "approach and lift from it");
  AddBenchSeedFlag(cmd, *bench_seed,
                   "and --paper-goal-test this is the benchmark's trial, the same search "
                   "iteration by iteration");
  cmd->add_option("--out", *out, "Output plan file (JSON)")->required();
  auto trajectory = std::make_shared<TrajectoryOptions>();
  AddTrajectoryOptions(cmd, *trajectory);
  cmd->callback([=] {
    CheckOutputPath(*out, "--out");
    // The scene next to the plan, named after it.
    const std::filesystem::path plan_path(*out);
    const std::filesystem::path scene_path =
        plan_path.parent_path() / (plan_path.stem().string() + ".scene.xml");
    CheckSceneBesidePlan(scene_path);
    if (!trajectory->file.empty()) CheckOutputPath(trajectory->file, "--trajectory");
    TrialRequest trial = MakeTrialRequest(*request, *o);
    trial.problem.check_follow_up = !*paper_goal_test;
    const ManipulationProblem problem = PrepareTrial(trial);
    std::printf("%s + %s at the %s (seed %llu), %s: %zu goals; planning with %s for %.1f s\n",
                problem.robot->robot_id().c_str(), problem.robot->gripper_id().c_str(),
                problem.scene.spec.id.c_str(), static_cast<unsigned long long>(request->seed),
                o->task.c_str(), problem.goals.size(), o->planner.c_str(), o->time);
    Rng rng(*bench_seed ? bench::PlannerSeed(request->seed, o->planner) : request->seed);
    PathValidation validation;
    const PlanResult result = PlanTrial(problem, trial, rng, nullptr, &validation);
    // An unsolved run does not replace a plan that is there: it may be the solved one.
    std::error_code ec;
    const bool keep_earlier = !result.solved() && std::filesystem::exists(plan_path, ec);
    if (!keep_earlier) {
      WriteFileReplacing(scene_path, problem.scene.composed.xml, "--out");
      WritePlanFile(MakePlanFile(problem, result, o->planner, scene_path.filename().string()),
                    *out);
    }
    std::printf("  status: %s", PlanStatusName(result.status));
    if (result.solved()) {
      std::printf(", cost %.3f (DISP), first solution after %.3f s, %zu improvements, %zu "
                  "waypoints\n", result.cost, result.time_to_first, result.history.size(),
                  result.path.size());
    } else {
      std::printf(" (%s)\n", result.message.c_str());
    }
    if (result.solved()) {
      std::printf("  MuJoCo check at 5 mrad: %s (%d configurations, deepest contact %.2f mm, "
                  "end %.2f mm / %.2f deg from the goal)\n",
                  validation.valid ? "valid" : ("INVALID: " + validation.reason).c_str(),
                  validation.checked_configurations, validation.deepest_penetration * 1000,
                  validation.goal_position_error * 1000,
                  validation.goal_rotation_error * 180 / M_PI);
    }
    const PlanCounters& c = result.counters;
    std::printf("  %llu iterations, tree %llu nodes, A* %llu expansions (%.3f s), tree %.3f s, "
                "%llu configuration checks\n",
                static_cast<unsigned long long>(c.iterations),
                static_cast<unsigned long long>(c.tree_size),
                static_cast<unsigned long long>(c.astar_expansions), c.time_astar, c.time_tree,
                static_cast<unsigned long long>(c.configuration_checks));
    if (c.ik_attempts > 0) {
      std::printf("  %llu IK tries (direct edges from the start, goal forest), %llu goal "
                  "configurations in the forest\n",
                  static_cast<unsigned long long>(c.ik_attempts),
                  static_cast<unsigned long long>(c.ik_goals));
    }
    if (c.shortcuts > 0) {
      std::printf("  %llu solutions of the tree shortcut\n",
                  static_cast<unsigned long long>(c.shortcuts));
    }
    if (c.retargets > 0) {
      std::printf("  %llu grafted solutions re-targeted, %llu of them made cheaper\n",
                  static_cast<unsigned long long>(c.retargets),
                  static_cast<unsigned long long>(c.retargeted));
    }
    if (c.refocuses > 0) {
      std::printf("  the heuristic recomputed %llu times for the goals the arm can take (IK "
                  "roots)\n",
                  static_cast<unsigned long long>(c.refocuses));
    }
    if (c.rejected_follow_up > 0) {
      std::printf("  %llu configurations at a goal pose rejected: the approach or the lift from "
                  "them collides\n",
                  static_cast<unsigned long long>(c.rejected_follow_up));
    }
    if (keep_earlier) {
      std::printf("not solved: %s is kept as it was\n", out->c_str());
    } else {
      std::printf("wrote %s and %s\n", out->c_str(), scene_path.string().c_str());
    }
    WriteTrajectoryIfAsked(*trajectory, *problem.robot, result, trial.execution.transit);
    if (!result.solved()) throw PlanNotSolved();
  });
}

}  // namespace jist::cli
