// `jist bench --execute`: each solved path is executed on MuJoCo physics by the simulator
// (sim/executor.h) and its verdict recorded: "success" or the failure's name ("dropped",
// "fingers_blocked", ...), with its margins: the slip and turn of a held target, the error of
// a placement. Execution is deterministic, so they are deterministic fields.
#pragma once

#include "benchmark/trial.h"
#include "sim/executor.h"

namespace jist::bench {

/// The verdict and margins of an executor's report.
ExecutionOutcome OutcomeOf(const ExecutionReport& report);

/// The executor that runs sim's Execute with default settings.
Executor SimulatedExecution();

}  // namespace jist::bench
