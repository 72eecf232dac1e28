// What the parts of one JIST search share (the tree, the goal forest, the direct sweep and the
// loop that runs them, jist_search.h): the problem and settings, the workspace, the random
// stream, the result being filled in, and the best solution so far. Not API: users call
// SolveJist (jist_planner.h).
#pragma once

#include <cstdint>
#include <limits>
#include <vector>

#include "common/rng.h"
#include "jist/jist_planner.h"
#include "model/robot_model.h"
#include "planning/path_tools.h"
#include "planning/plan_result.h"
#include "planning/planning_problem.h"
#include "planning/termination.h"

namespace jist::detail {

inline constexpr double kInf = std::numeric_limits<double>::infinity();

// The best solution so far, in two versions: the tree's own path, whose cost bounds the tree
// (branch and bound), and the one reported, which polishing may have made cheaper. The tree
// goes on from its own: a polished path is not made of its nodes. Both costs are the search's
// own sums, which decide what counts as cheaper.
struct Incumbent {
  double tree_cost = kInf;
  int tree_node = -1;  // -1: no solution yet
  std::vector<VecX> path;
  double cost = kInf;
  int goal = -1;

  bool found() const { return tree_node >= 0; }
};

// The best solution as the result reports it: costed with PathCost, as every planner costs
// its path, so that planners compare on one measure. The tree sums DISP over its edges' own
// steps, which differs slightly from PathCost's resampling; a path the search takes as cheaper
// is reported only when PathCost agrees, so the history only goes down.
struct ReportedSolution {
  std::vector<VecX> path;
  double cost = kInf;
  int goal = -1;
};

struct SearchContext {
  SearchContext(const PlanningProblem& problem, const JistSettings& settings,
                const Termination& termination, JistWorkspace& ws, Rng& rng)
      : problem(problem), settings(settings), termination(termination), ws(ws), rng(rng),
        robot(*problem.robot), X_BW(problem.X_WB.inverse()), cost_kin(*problem.robot) {}

  const PlanningProblem& problem;
  const JistSettings& settings;
  const Termination& termination;
  JistWorkspace& ws;
  // Every part draws from this one stream, in the loop's order: under an iteration cap the
  // same seed gives the same search.
  Rng& rng;
  const RobotModel& robot;
  const Transform X_BW;  // world to the robot's base, where R_ee and the hull stacks live
  // The counters and the history of improvements fill in as the search goes.
  PlanResult result;
  Incumbent incumbent;
  ReportedSolution reported;
  // Kinematics for PathCost alone, so costing a report leaves the search's state as it was.
  Workspace cost_kin;
  // The loop's iteration: stamped on new nodes and on improvements.
  uint64_t iteration = 0;

  // Branch and bound: a path that costs g already is no better than the tree's best solution.
  bool Bounded(double g) const { return settings.branch_and_bound && g >= incumbent.tree_cost; }
  // Takes a path the search found cheaper, already in incumbent.path at the search's own
  // `cost`, and reports it as an improvement if its PathCost is lower than the last report's.
  void Reported(double cost, int goal) {
    incumbent.cost = cost;
    incumbent.goal = goal;
    const double found_at = termination.Elapsed();
    const double path_cost = PathCost(problem, cost_kin, incumbent.path);
    if (!(path_cost < reported.cost)) return;
    reported.path = incumbent.path;
    reported.cost = path_cost;
    reported.goal = goal;
    result.history.push_back({found_at, path_cost, iteration});
  }
};

}  // namespace jist::detail
