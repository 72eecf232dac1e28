// The planners this project ships. Each one's translation unit defines its Info function;
// BuiltinPlanners() lists them in order.
#pragma once

#include <vector>

#include "jist/planner_registry.h"

namespace jist {

PlannerInfo JistPlannerInfo();  // jist/jist_planner.cc

std::vector<PlannerInfo> BuiltinPlanners();

}  // namespace jist
