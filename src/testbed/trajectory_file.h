// The trajectory the executor follows along a plan, exported for other tools: `jist plan
// --trajectory`, `jist run --trajectory` and Python's PlanResult.trajectory().
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "common/pose.h"
#include "model/robot_model.h"
#include "sim/trajectory.h"
#include "sim/trajectory_json.h"
#include "testbed/trial.h"

namespace jist {

/// Samples per second of an exported trajectory unless a rate is given.
inline constexpr double kDefaultTrajectoryRate = 50;

/// The planned path time-parameterised as the executor's transit (`timing`, within the robot's
/// joint limits), as a jist-trajectory/1 document. InputError for an empty path, a waypoint of
/// the wrong size or a rate out of range.
nlohmann::json PlanTrajectoryJson(const RobotModel& robot, const std::vector<VecX>& path,
                                  const TimingSettings& timing, double rate);

/// The same for the robot of a request (robot, gripper, arm and flange; no scene is built).
nlohmann::json PlanTrajectoryJson(const TrialRequest& request, const std::vector<VecX>& path,
                                  double rate);

/// Writes the document to `file`, replacing an earlier file only once complete; `what` names
/// the option in errors.
void WriteTrajectoryFile(const nlohmann::json& trajectory, const std::string& file,
                         const std::string& what);

}  // namespace jist
