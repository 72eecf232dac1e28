#include "benchmark/execution.h"

#include "sim/executor.h"

namespace jist::bench {

Executor SimulatedExecution() {
  return [](const ManipulationProblem& problem, const PlanningProblem&, const PlanResult& plan) {
    const ExecutionReport report = Execute(problem, plan.path, plan.goal_index);
    return std::string(report.success ? "success" : FailureName(report.failure));
  };
}

}  // namespace jist::bench
