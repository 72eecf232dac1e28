// Plan files: JSON, "format": "jist-plan/1". The fields the planner issue fixes, plus the
// grasp each goal belongs to (the executor needs it), counters and the validation verdict.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "planning/plan_result.h"
#include "manipulation/problem.h"

namespace jist {

struct PlanFile {
  std::string scene;        ///< path of the scene MJCF, relative to the plan file
  /// robot, gripper, scene_name: what loads them again (an id of the shipped models and
  /// scenes, a menagerie: name, or an absolute path); flange: an imported robot's ("" found).
  std::string robot, gripper, arm, flange, scene_name, task, planner, status, message;
  uint64_t seed = 0;
  std::vector<std::string> joints;   ///< planning joints, in column order
  std::vector<VecX> path;            ///< waypoints; the first is the start keyframe's
  std::string tcp_site = "tcp";
  std::vector<Transform> goals;      ///< world frame
  std::vector<Transform> goal_finals;  ///< grasp / placement TCP pose per goal
  std::vector<double> goal_preshapes;
  std::vector<std::string> goal_kinds;
  int goal_index = -1;
  /// Place: the held body and its pose in the tcp frame.
  std::optional<std::string> attached_body;
  Transform X_TO = Transform::Identity();
  double cost = std::numeric_limits<double>::infinity();
  double time_to_first = -1;
  std::vector<Improvement> solutions;
  PlanCounters counters;
};

/// How a plan file names a robot, end effector or scene given as `name`: unchanged when it is
/// an id or a menagerie: name, else the file's absolute path.
std::string PortableName(const std::string& name);

/// The plan file of a result for a problem (scene_file: the MJCF path relative to the plan).
PlanFile MakePlanFile(const ManipulationProblem& problem, const PlanResult& result,
                      const std::string& planner, const std::string& scene_file);

/// The plan file's JSON document.
nlohmann::json PlanFileJson(const PlanFile& plan);

/// Writes it as JSON; throws InputError if the file cannot be written.
void WritePlanFile(const PlanFile& plan, const std::string& path);

/// Reads a plan file; throws InputError naming the field for a malformed one.
PlanFile ReadPlanFile(const std::string& path);

/// Every counter of a plan as a JSON object (the plan file's and `jist run --json`'s "counters").
nlohmann::json PlanCountersJson(const PlanCounters& counters);
/// The counters of such an object (absent ones 0); throws InputError for a count that is not a
/// whole number from 0 to 2^64 - 1, json::exception for a time that is not a number.
PlanCounters PlanCountersFromJson(const nlohmann::json& doc);

}  // namespace jist
