// Solving a planning problem with a planner chosen by name, within a budget: the one entry the
// testbed, the benchmark, the command line and Python plan through.
#pragma once

#include <atomic>
#include <cstdint>
#include <string>

#include "common/rng.h"
#include "planning/plan_result.h"
#include "planning/planner_info.h"
#include "planning/planning_problem.h"

namespace jist {

struct SolveRequest {
  std::string planner = "jist";  ///< a name from Planners()
  PlannerOptions options;        ///< its settings, "name" -> "value"
  double time_limit = 0;         ///< seconds; 0: no deadline
  uint64_t iteration_limit = 0;  ///< 0: no cap
  bool first_solution = false;   ///< stop at the first solution instead of improving it
  /// Planning stops soon after *cancel becomes true (from any thread); not owned.
  const std::atomic<bool>* cancel = nullptr;
  /// The planner's current iteration, for another thread to follow; not owned.
  std::atomic<uint64_t>* progress_iterations = nullptr;
};

/// Runs the named planner on `problem` with a termination built from the request. Throws
/// InputError for an unknown planner or bad settings; a planner that needs an end-effector
/// roadmap must find one in problem.roadmap.
PlanResult Solve(const PlanningProblem& problem, const SolveRequest& request, Rng& rng);

}  // namespace jist
