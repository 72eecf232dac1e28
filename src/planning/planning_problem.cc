#include "planning/planning_problem.h"

#include "manipulation/problem.h"

namespace jist {

PlanningProblem MakePlanningProblem(const ManipulationProblem& problem) {
  PlanningProblem p;
  p.robot = problem.robot;
  p.collision = problem.collision;
  p.q_start = problem.q_start;
  p.X_WB = problem.scene.X_WB;
  for (const GoalPose& goal : problem.goals) p.goals.push_back(goal.X_WG);
  p.follow_ups = problem.follow_ups;
  p.follow_up_ignore_body = problem.follow_up_ignore_body;
  return p;
}

}  // namespace jist
