#include "jist/baseline_rrtstar.h"

#include <ompl/base/PlannerData.h>
#include <ompl/geometric/planners/rrt/RRTstar.h>

#include "jist/baseline_ompl.h"
#include "jist/path_tools.h"

namespace jist {

PlanResult SolveRrtStar(const PlanningProblem& problem, const RrtStarSettings& settings,
                        const Termination& termination, Rng& rng) {
  PlanResult result;
  CollisionWorkspace ws(*problem.collision);
  std::string message;
  const PlanStatus check = CheckProblem(problem, ws, &message);
  if (check != PlanStatus::kSolved) {
    result.status = check;
    result.message = message;
    return result;
  }
  QuietOmplLogging();
  uint64_t iterations = 0;

  // 1. Goal states: collision-free IK solutions at the goal poses.
  GoalIkSolver ik(problem, ws, settings.ik, rng);
  SolveGoalIk(ik, rng, termination, &iterations);
  if (ik.solutions().empty()) {
    FinishResult(problem, termination, iterations, ws,
                 "no collision-free IK solution at any goal pose in time", &result);
    return result;
  }

  // 2. RRT* on the DISP objective, recording every improvement.
  OmplSpace space(problem, &ws, settings.collision_resolution, rng);
  ob::ProblemDefinitionPtr pdef = MakeGoalStatesProblem(space, problem.q_start, ik.solutions());
  pdef->setOptimizationObjective(std::make_shared<DispObjective>(space.si, problem, &ws.kin));
  pdef->setIntermediateSolutionCallback(
      [&](const ob::Planner*, const std::vector<const ob::State*>&, const ob::Cost cost) {
        RecordImprovement(&result, termination.Elapsed(), cost.value(), iterations);
      });
  auto planner = std::make_shared<Seeded<og::RRTstar>>(static_cast<uint32_t>(rng.Next()),
                                                       space.si);
  if (settings.range > 0) planner->setRange(settings.range);
  planner->setGoalBias(settings.goal_bias);
  planner->setRewireFactor(settings.rewire_factor);
  planner->setProblemDefinition(pdef);
  planner->setup();
  const ob::PlannerTerminationCondition ptc = CountingTermination(termination, &iterations);
  const ob::PlannerStatus status = planner->solve(ptc);
  ob::PlannerData data(space.si);
  planner->getPlannerData(data);
  result.counters.tree_size = data.numVertices();

  if (status == ob::PlannerStatus::EXACT_SOLUTION) {
    result.path = space.ToPath(*pdef->getSolutionPath()->as<og::PathGeometric>());
  } else {
    result.history.clear();
  }
  FinishResult(problem, termination, iterations, ws, "no goal state joined the tree in time",
               &result);
  return result;
}

RrtStarSettings ParseRrtStarSettings(const PlannerOptions& options) {
  RrtStarSettings s;
  OptionReader r(options, "rrtstar");
  s.range = r.Number("range", s.range, 0, 100);
  s.goal_bias = r.Number("goal_bias", s.goal_bias, 0, 1);
  s.rewire_factor = r.Number("rewire_factor", s.rewire_factor, 1.0, 10);
  s.collision_resolution = r.Number("resolution", s.collision_resolution, 1e-4, 0.5);
  s.ik.per_goal = r.Integer("ik_per_goal", s.ik.per_goal, 1, 100);
  s.ik.attempts = r.Integer("ik_attempts", s.ik.attempts, 1, 10000);
  r.Finish();
  return s;
}

PlannerInfo RrtStarPlannerInfo() {
  PlannerInfo info;
  info.name = "rrtstar";
  info.description =
      "RRT* (OMPL) to IK solutions at the goal poses, minimising DISP; anytime. Settings: "
      "range=1, goal_bias=0.05, rewire_factor=1.1, resolution=0.02, ik_per_goal=2, "
      "ik_attempts=8";
  info.solve = [](const PlanningProblem& problem, const PlannerOptions& options,
                  const Termination& termination, Rng& rng) {
    return SolveRrtStar(problem, ParseRrtStarSettings(options), termination, rng);
  };
  return info;
}

}  // namespace jist
