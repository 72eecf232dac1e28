// `jist bench --execute`: each solved path is executed on MuJoCo physics by the simulator
// (sim/executor.h) and its verdict recorded: "success" or the failure's name ("dropped",
// "fingers_blocked", ...). Execution is deterministic, so the verdict is a deterministic field.
#pragma once

#include "benchmark/trial.h"

namespace jist::bench {

/// The executor that runs sim's Execute with default settings.
Executor SimulatedExecution();

}  // namespace jist::bench
