#include "planners/solve.h"

#include "common/check.h"
#include "planners/registry.h"
#include "planning/termination.h"

namespace jist {

PlanResult Solve(const PlanningProblem& problem, const SolveRequest& request, Rng& rng) {
  const PlannerInfo& planner = FindPlanner(request.planner);
  JIST_DEMAND(!planner.needs_roadmap || problem.roadmap != nullptr, "planner ", request.planner,
              " needs an end-effector roadmap and the problem carries none");
  Termination termination;
  if (request.time_limit > 0) termination.SetTimeLimit(request.time_limit);
  if (request.iteration_limit > 0) termination.SetIterationLimit(request.iteration_limit);
  termination.SetStopAtFirstSolution(request.first_solution);
  if (request.cancel != nullptr) termination.SetCancelFlag(request.cancel);
  if (request.progress_iterations != nullptr) {
    termination.SetProgressCounter(request.progress_iterations);
  }
  return planner.solve(problem, request.options, termination, rng);
}

}  // namespace jist
