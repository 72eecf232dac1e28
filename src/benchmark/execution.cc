#include "benchmark/execution.h"

#include <filesystem>

#include "benchmark/records.h"
#include "common/check.h"
#include "sim/executor.h"
#include "testbed/image_check.h"

namespace jist::bench {

ExecutionOutcome OutcomeOf(const ExecutionReport& report) {
  ExecutionOutcome o;
  o.verdict = report.success ? "success" : FailureName(report.failure);
  o.reason = report.reason;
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

Executor SimulatedExecution(const std::string& sheets_dir) {
  return [sheets_dir](const ManipulationProblem& problem, const PlanningProblem&,
                      const PlanResult& plan, const TrialRecord& trial) {
    const ExecutionSettings settings;
    ImageChecker checker(problem, plan.goal_index, ImageCheckSettingsFor(settings));
    ExecutionOutcome outcome =
        OutcomeOf(Execute(problem, plan.path, plan.goal_index, settings, &checker));
    const ImageCheck& check = checker.check();
    outcome.image_check = ImageVerdictName(check.verdict);
    outcome.image_reason = check.reason;
    if (!sheets_dir.empty() && !check.agrees) {
      std::filesystem::create_directories(sheets_dir);
      checker.WriteContactSheet(
          (std::filesystem::path(sheets_dir) /
           StrCat(trial.setup, "_seed", trial.seed, "_", trial.planner, ".png"))
              .string());
    }
    return outcome;
  };
}

}  // namespace jist::bench
