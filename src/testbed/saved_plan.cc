#include "testbed/saved_plan.h"

#include <cmath>

#include "common/check.h"

namespace jist {
namespace {

[[noreturn]] void Mismatch(const std::string& path, const std::string& field,
                           const std::string& what) {
  throw InputError(StrCat("plan file '", path, "': ", field, " ", what));
}

double PoseGap(const Transform& a, const Transform& b) {
  return (a.translation() - b.translation()).norm() +
         (a.linear() - b.linear()).norm();
}

}  // namespace

PlanResult PlanFromFile(const ManipulationProblem& problem, const PlanFile& f,
                        const std::string& path) {
  const RobotModel& robot = *problem.robot;
  if (f.status != PlanStatusName(PlanStatus::kSolved)) {
    Mismatch(path, "status", StrCat("is '", f.status, "': only a solved plan can be executed"));
  }
  auto same = [&](const char* field, const std::string& plan, const std::string& here) {
    if (plan != here) {
      Mismatch(path, field, StrCat("is '", plan, "', the problem's is '", here, "'"));
    }
  };
  const SceneRequest& request = problem.scene.request;
  same("robot", f.robot, PortableName(request.robot));
  same("gripper", f.gripper, PortableName(request.gripper));
  same("arm", f.arm, robot.arm());
  same("flange", f.flange, request.flange);
  same("task", f.task, TaskName(problem.task));
  same("scene_name", f.scene_name, PortableName(request.scene));
  same("tcp_site", f.tcp_site, "tcp");  // every composed end effector's tool frame
  if (f.seed != problem.scene.request.seed) {
    Mismatch(path, "seed", StrCat("is ", f.seed, ", the problem's is ", problem.scene.request.seed));
  }
  if (f.joints != robot.joint_names()) {
    Mismatch(path, "joints", StrCat("are ", JoinNames(f.joints, ", "), "; the robot plans with ",
                                    JoinNames(robot.joint_names(), ", ")));
  }
  if (f.path.size() < 2) Mismatch(path, "path", "has fewer than two waypoints");
  for (size_t i = 0; i < f.path.size(); ++i) {
    if (!f.path[i].allFinite()) Mismatch(path, StrCat("path[", i, "]"), "has a non-finite value");
    if (!robot.WithinLimits(f.path[i], 1e-6)) {
      for (int j = 0; j < robot.num_joints(); ++j) {
        const double q = f.path[i][j];
        if (q < robot.lower()[j] - 1e-6 || q > robot.upper()[j] + 1e-6) {
          Mismatch(path, StrCat("path[", i, "]"),
                   StrCat("has ", f.joints[j], " = ", q, ", outside its limits [", robot.lower()[j],
                          ", ", robot.upper()[j], "]"));
        }
      }
    }
  }
  if ((f.path.front() - problem.q_start).cwiseAbs().maxCoeff() > 1e-6) {
    Mismatch(path, "path[0]", "is not the problem's start configuration");
  }
  if (f.goals.size() != problem.goals.size()) {
    Mismatch(path, "goals", StrCat("has ", f.goals.size(), " poses, this scene ",
                                   problem.goals.size(), " (another scene, --objects or "
                                   "--clearance?)"));
  }
  for (size_t i = 0; i < f.goals.size(); ++i) {
    if (PoseGap(f.goals[i], problem.goals[i].X_WG) > 1e-6) {
      Mismatch(path, StrCat("goals[", i, "]"), "is not this scene's goal pose (another scene, "
                                               "--objects or --clearance?)");
    }
  }
  if (f.goal_index < 0 || f.goal_index >= static_cast<int>(problem.goals.size())) {
    Mismatch(path, "goal_index", StrCat("is ", f.goal_index, "; the goals are 0..",
                                        problem.goals.size() - 1));
  }
  PlanResult result;
  result.status = PlanStatus::kSolved;
  result.path = f.path;
  result.cost = f.cost;
  result.goal_index = f.goal_index;
  result.time_to_first = f.time_to_first;
  result.history = f.solutions;
  result.counters = f.counters;
  return result;
}

void UseSavedPlan(TrialResult& result, const PlanFile& plan, const std::string& path) {
  result.plan = PlanFromFile(result.problem, plan, path);
  result.timings.planning = result.plan.counters.time_total;
  result.validation = ValidatePathWithMujoco(MakePlanningProblem(result.problem), result.plan.path);
}

}  // namespace jist
