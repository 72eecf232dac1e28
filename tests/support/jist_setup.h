// Problems for the tests of the JIST planner (test_jist.cc, test_jist_search.cc): seeded
// scenes with their planning problem and a small R_ee cached for the build.
#pragma once

#include <string>

#include <gtest/gtest.h>

#include "jist/ee_roadmap.h"
#include "kinematics/forward.h"
#include "manipulation/problem.h"
#include "model/compose.h"
#include "planning/path_tools.h"
#include "planning/plan_result.h"
#include "planning/planning_problem.h"

namespace jist::testing {

inline constexpr int kRoadmapVertices = 2500;

inline CompositionRequest RobotAlone(const std::string& robot, const std::string& gripper) {
  CompositionRequest r;
  r.robot = robot;
  r.gripper = gripper;
  return r;
}

// Roadmaps for the tests, cached in one directory per build.
inline EeRoadmapPtr Roadmap(const std::string& robot, const std::string& gripper) {
  // Shared by the test processes of this build (ctest runs each test in its own process);
  // a roadmap is written atomically, so concurrent builders are harmless.
  static const std::string dir = std::string(JIST_BINARY_DIR) + "/test-cache";
  EeRoadmapSettings settings;
  settings.vertices = kRoadmapVertices;
  return LoadOrBuildRoadmap(RobotAlone(robot, gripper), settings, dir, false);
}

struct TestProblem {
  ManipulationProblem manipulation;
  PlanningProblem planning;
};

inline TestProblem MakeSetup(const std::string& robot, const std::string& gripper,
                             const std::string& scene, uint64_t seed, Task task = Task::kPick,
                             const ProblemSettings& settings = {}) {
  SceneRequest r;
  r.robot = robot;
  r.gripper = gripper;
  r.scene = scene;
  r.seed = seed;
  TestProblem s;
  s.manipulation = MakeProblem(r, task, settings);
  s.planning = MakePlanningProblem(s.manipulation);
  s.planning.roadmap = Roadmap(robot, gripper);
  return s;
}

// The SDA10F + vacuum table with the paper's goal test (the pre-grasp pose, no follow-up).
inline TestProblem MakeSda10fVacuumTablePaperGoals(uint64_t seed, Task task) {
  ProblemSettings paper_goal_test;
  paper_goal_test.check_follow_up = false;
  paper_goal_test.seed = seed;
  return MakeSetup("sda10f", "vacuum", "table", seed, task, paper_goal_test);
}

// A solution as every planner must return it: from the start to the goal it names, costing
// what PathCost says (within cost_tolerance), valid under MuJoCo's own contacts at 5 mrad.
inline void ExpectValidSolution(const TestProblem& s, const PlanResult& r, double cost_tolerance) {
  EXPECT_EQ((r.path.front() - s.planning.q_start).norm(), 0.0);
  Workspace kin(*s.planning.robot);
  EXPECT_EQ(ReachedGoal(s.planning, kin, r.path.back()), r.goal_index);
  EXPECT_NEAR(r.cost, PathCost(s.planning, kin, r.path), cost_tolerance);
  const PathValidation v = ValidatePathWithMujoco(s.planning, r.path);
  EXPECT_TRUE(v.valid) << v.reason;
}

}  // namespace jist::testing
