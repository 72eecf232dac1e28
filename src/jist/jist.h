// The jist library in one include: models, scenes, problems, every planner, the executor and
// the testbed. Installed as <jist/jist.h>; link the CMake target jist::jist.
//
//   jist::TrialRequest request;              // testbed/trial.h
//   request.robot = "iiwa14";
//   request.scene = "shelf";
//   request.iterations = 3000;
//   const jist::TrialResult result = jist::RunTrial(request);
#pragma once

#include "common/check.h"
#include "common/data_dir.h"
#include "common/pose.h"
#include "common/rng.h"
#include "common/version.h"
#include "kinematics/disp.h"
#include "kinematics/forward.h"
#include "manipulation/grasps.h"
#include "manipulation/problem.h"
#include "model/compose.h"
#include "model/robot_model.h"
#include "planners/registry.h"
#include "planning/path_tools.h"
#include "planning/plan_file.h"
#include "planning/plan_result.h"
#include "planning/planner_info.h"
#include "planning/planning_problem.h"
#include "planning/termination.h"
#include "scene/scene_builder.h"
#include "scene/scene_spec.h"
#include "sim/executor.h"
#include "sim/trajectory.h"
#include "sim/trajectory_json.h"
#include "testbed/saved_plan.h"
#include "testbed/trajectory_file.h"
#include "testbed/trial.h"
