// A benchmark suite: which setups (robot + end effector + scene + task), how many trials (each
// a different clutter seed, the same seeds for every planner), the budget of each trial (a
// time limit, an iteration cap, or both), the checkpoints at which the anytime cost is read,
// the planners and their settings, and the size of JIST's end-effector roadmap.
//
//   BenchSuite suite = BuiltinSuite("paper");       // the paper's 10 setups, 50 x 30 s
//   SelectSetups(suite, {"pick_iiwa14_reflex_table"});
//
// Everything a trial's outcome depends on is in the suite, so its fingerprint identifies a
// run: shards of one run carry the same fingerprint and only those merge.
#pragma once

#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "planning/planner_info.h"
#include "manipulation/problem.h"

namespace jist::bench {

/// One benchmark setup: a robot with an end effector in a scene, doing a pick or a place.
struct BenchSetup {
  std::string id;       ///< "pick_iiwa14_reflex_table"
  std::string robot;    ///< catalog id
  std::string gripper;  ///< catalog id
  std::string arm;      ///< empty: the robot's default arm
  std::string scene;    ///< scene id
  Task task = Task::kPick;
  int objects = -1;     ///< clutter objects; -1: the scene's default
};

/// The axis the anytime curve is read on: seconds (a time budget) or planner iterations (an
/// iteration cap; deterministic, for tests and reproducible comparisons).
enum class CheckpointAxis { kTime, kIterations };
const char* CheckpointAxisName(CheckpointAxis axis);  ///< "time" or "iterations"

struct BenchSuite {
  std::string name;                 ///< "paper", "quick", "tiny"
  std::vector<BenchSetup> setups;   ///< in the order of every output
  int trials = 50;                  ///< per setup and planner
  uint64_t seed_base = 1;           ///< trial k uses clutter seed seed_base + k
  double time_limit = 30;           ///< seconds per trial; 0: none (then iteration_limit > 0)
  uint64_t iteration_limit = 0;     ///< iterations per trial; 0: none
  /// Where the best cost is read, on axis(): seconds or iterations, increasing.
  std::vector<double> checkpoints;
  int roadmap_vertices = 25000;     ///< |V_ee| of JIST's roadmap
  /// The goal test: false, the paper's (the TCP at a pre-grasp pose); true, also the
  /// executor's approach and lift collision-free from the goal configuration
  /// (ProblemSettings::check_follow_up).
  bool follow_up = false;
  std::vector<std::string> planners;  ///< registry names, in output order
  /// Settings per planner ("jist" -> {"kappa": "20"}); planners not run are ignored.
  std::map<std::string, PlannerOptions> planner_settings;

  /// kIterations when there is an iteration cap, else kTime.
  CheckpointAxis axis() const {
    return iteration_limit > 0 ? CheckpointAxis::kIterations : CheckpointAxis::kTime;
  }
};

/// "paper", "quick", "tiny".
std::vector<std::string> SuiteNames();

/// The built-in suite of that name, with every planner in Planners() and default checkpoints;
/// throws InputError listing the suite names.
///  - paper: picks with iiwa14+reflex, baxter+parallel, sda10f+reflex, sda10f+vacuum on the
///    table and the shelf, places with sda10f+vacuum on both (10 setups); 50 trials of 30 s;
///    R_ee 25,000 vertices; kappa 20.
///  - quick: 2 setups x 5 trials x 2 s, R_ee 5,000 (a look in a few minutes).
///  - tiny: 2 setups x 2 trials, an iteration cap of 300 (deterministic) with a 60 s safety
///    deadline, R_ee 2,000 (tests, the Slurm check).
BenchSuite BuiltinSuite(const std::string& name);

/// The paper's setups (every suite's setups are a subset).
std::vector<BenchSetup> PaperSetups();

/// Default checkpoints for a budget: fractions 1/60, 1/30, 1/15, 1/6, 1/3, 2/3, 1 of it (for
/// 30 s: 0.5, 1, 2, 5, 10, 20, 30 s); iterations are rounded and kept distinct.
std::vector<double> DefaultCheckpoints(CheckpointAxis axis, double budget);

/// Keeps only the named setups (in the suite's order); throws InputError naming an unknown id
/// and listing the suite's.
void SelectSetups(BenchSuite& suite, const std::vector<std::string>& ids);

/// A robot and the end effector on it, as `jist run` names them (ids, menagerie:NAME, paths).
struct RobotPair {
  std::string robot, gripper;
};

/// Makes the suite's setups again for these pairs: each task and scene of the suite once per
/// pair, in the suite's order of tasks and scenes, then the pairs' order. Setup ids name the
/// robot and end effector by their file's stem ("pick_ur5e_robotiq_2f85_family_cage"). Throws
/// InputError for an empty list or a pair with an empty part.
void UsePairs(BenchSuite& suite, const std::vector<RobotPair>& pairs);

/// Checks the suite (trials, budget, checkpoints, planners known to the registry, names
/// unique); throws InputError naming the field and the value.
void ValidateSuite(const BenchSuite& suite);

/// One slice of a run: trial i of the canonical order belongs to shard (i mod count).
struct Shard {
  int index = 0;  ///< 0-based, < count
  int count = 1;
};
/// "I/N" with 0 <= I < N; throws InputError naming --shard and the value.
Shard ParseShard(const std::string& text);

}  // namespace jist::bench
