// `jist bench --execute`: each solved path is executed on MuJoCo physics by the simulator
// (sim/executor.h) and its verdict recorded: "success" or the failure's name ("dropped",
// "fingers_blocked", ...), with its margins: the slip and turn of a held target, the error of
// a placement. Execution is deterministic, so they are deterministic fields. Beside it, the
// image check's verdict (testbed/image_check.h): what the scene's views and the wrist camera
// show after the hold or the rest.
#pragma once

#include <string>

#include "benchmark/trial.h"
#include "sim/executor.h"

namespace jist::bench {

/// The verdict and margins of an executor's report.
ExecutionOutcome OutcomeOf(const ExecutionReport& report);

/// The executor that runs sim's Execute with default settings and the image check. When
/// `sheets_dir` is not empty, each trial whose image verdict differs from the physics verdict
/// (or could not see) leaves a contact sheet of its camera images there, named
/// <setup>_seed<seed>_<planner>.png.
Executor SimulatedExecution(const std::string& sheets_dir = "");

}  // namespace jist::bench
