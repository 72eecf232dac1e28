// The planners this project ships. Each one's translation unit defines its Info function;
// BuiltinPlanners() lists them in order.
#pragma once

#include <vector>

#include "planning/planner_info.h"

namespace jist {

PlannerInfo JistPlannerInfo();      // jist/jist_planner.cc
PlannerInfo GraspRrtPlannerInfo();  // baselines/grasp_rrt.cc
PlannerInfo IkBiRrtPlannerInfo();   // baselines/ik_birrt.cc
PlannerInfo RrtStarPlannerInfo();   // baselines/rrtstar.cc
PlannerInfo ChompPlannerInfo();     // baselines/chomp.cc

std::vector<PlannerInfo> BuiltinPlanners();

}  // namespace jist
