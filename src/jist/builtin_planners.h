// The planners this project ships. Each one's translation unit defines its Info function;
// BuiltinPlanners() lists them in order.
#pragma once

#include <vector>

#include "jist/planner_registry.h"

namespace jist {

PlannerInfo JistPlannerInfo();      // jist/jist_planner.cc
PlannerInfo GraspRrtPlannerInfo();  // jist/baseline_grasp_rrt.cc
PlannerInfo IkBiRrtPlannerInfo();   // jist/baseline_ik_birrt.cc
PlannerInfo RrtStarPlannerInfo();   // jist/baseline_rrtstar.cc
PlannerInfo ChompPlannerInfo();     // jist/baseline_chomp.cc

std::vector<PlannerInfo> BuiltinPlanners();

}  // namespace jist
