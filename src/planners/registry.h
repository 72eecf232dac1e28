// Every planner behind one interface, by name: `jist plan --planner NAME`, the benchmarks and
// users' own code choose them the same way.
#pragma once

#include <string>
#include <vector>

#include "planning/planner_info.h"

namespace jist {

/// All planners, in the order `jist plan --help` lists them.
const std::vector<PlannerInfo>& Planners();

/// The planner of that name; throws InputError listing the valid names.
const PlannerInfo& FindPlanner(const std::string& name);

/// Adds a planner of the user's own (a name already taken is an InputError).
void RegisterPlanner(PlannerInfo info);

}  // namespace jist
