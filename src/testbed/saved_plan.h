// A saved plan (jist-plan/1) as the testbed's plan of a problem, so a plan made earlier, by
// `jist plan` or Python, is executed as if it had just been planned (`jist run --plan`).
#pragma once

#include <string>

#include "planning/path_tools.h"
#include "planning/plan_file.h"
#include "planning/plan_result.h"
#include "manipulation/problem.h"
#include "testbed/trial.h"

namespace jist {

/// The plan file's path as a solved PlanResult of `problem`. Throws InputError, naming the
/// file (`path`) and the field, when the plan holds no solved path or was not made for this
/// problem: another robot, gripper, arm, task or seed, other planning joints, a first waypoint
/// other than the start, or goals other than this scene's (another scene, --objects or
/// --clearance).
PlanResult PlanFromFile(const ManipulationProblem& problem, const PlanFile& plan,
                        const std::string& path);

/// The saved plan as the result's plan (PlanFromFile, for result.problem), with MuJoCo's
/// independent check of its path and, as the planning time, the planner's when it was made.
void UseSavedPlan(TrialResult& result, const PlanFile& plan, const std::string& path);

}  // namespace jist
