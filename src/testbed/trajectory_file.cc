#include "testbed/trajectory_file.h"

#include "common/check.h"
#include "common/files.h"
#include "model/compose.h"

namespace jist {

nlohmann::json PlanTrajectoryJson(const RobotModel& robot, const std::vector<VecX>& path,
                                  const TimingSettings& timing, double rate) {
  if (path.empty()) throw InputError("trajectory: the plan has no path (it was not solved)");
  for (size_t i = 0; i < path.size(); ++i) {
    if (path[i].size() != robot.num_joints()) {
      throw InputError(StrCat("trajectory: waypoint ", i, " has ", path[i].size(),
                              " values; the robot has ", robot.num_joints(), " planning joints"));
    }
  }
  const JointTrajectory trajectory =
      TimeParameterise(path, robot.max_velocity(), robot.max_acceleration(), timing);
  return TrajectoryJson(trajectory, robot.joint_names(), rate, timing);
}

nlohmann::json PlanTrajectoryJson(const TrialRequest& request, const std::vector<VecX>& path,
                                  double rate) {
  CompositionRequest c;
  c.robot = request.robot;
  c.flange = request.flange;
  c.gripper = request.gripper;
  c.arm = request.arm;
  // Joint limits do not depend on which body pairs touch: skip that sampling.
  c.exclude_always_touching = false;
  const RobotModelPtr robot = RobotModel::FromComposition(Compose(c));
  return PlanTrajectoryJson(*robot, path, request.execution.transit, rate);
}

void WriteTrajectoryFile(const nlohmann::json& trajectory, const std::string& file,
                         const std::string& what) {
  WriteFileReplacing(file, trajectory.dump(1) + "\n", what);
}

}  // namespace jist
