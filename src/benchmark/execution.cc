#include "benchmark/execution.h"

#include "sim/executor.h"

namespace jist::bench {

ExecutionOutcome OutcomeOf(const ExecutionReport& report) {
  ExecutionOutcome o;
  o.verdict = report.success ? "success" : FailureName(report.failure);
  const Failure f = report.failure;
  // The margins only where the verdict was decided by them: a slip measured on a target that
  // fell out, or a placement error of an object still in the hand, means nothing.
  if (report.task == Task::kPick && (f == Failure::kNone || f == Failure::kSlipped)) {
    o.hold_slip = report.slip;
    o.hold_turn = report.hold_rotation;
  }
  if (report.task == Task::kPlace &&
      (f == Failure::kNone || f == Failure::kPlacementOff || f == Failure::kTipped)) {
    o.place_error = report.place_position_error;
    o.place_turn = report.place_rotation_error;
  }
  return o;
}

Executor SimulatedExecution() {
  return [](const ManipulationProblem& problem, const PlanningProblem&, const PlanResult& plan) {
    return OutcomeOf(Execute(problem, plan.path, plan.goal_index));
  };
}

}  // namespace jist::bench
