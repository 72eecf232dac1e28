#include "baselines/ik_birrt.h"

#include <ompl/base/PlannerData.h>
#include <ompl/geometric/PathSimplifier.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>

#include "baselines/ompl_glue.h"
#include "planning/path_tools.h"

namespace jist {

PlanResult SolveIkBiRrt(const PlanningProblem& problem, const IkBiRrtSettings& settings,
                        const Termination& termination, Rng& rng) {
  PlanResult result;
  CollisionWorkspace ws(*problem.collision);
  if (!ProblemUsable(problem, ws, &result)) return result;
  QuietOmplLogging();
  uint64_t iterations = 0;

  // 1. Goal-tree roots: collision-free IK solutions at the goal poses.
  GoalIkSolver ik(problem, ws, settings.ik, rng);
  if (!SolveGoalStates(problem, ik, rng, termination, ws, &iterations, &result)) return result;

  // 2. RRTConnect from the start to the goal states.
  OmplSpace space(problem, &ws, settings.collision_resolution, rng);
  ob::ProblemDefinitionPtr pdef = MakeGoalStatesProblem(space, problem.q_start, ik.solutions());
  auto planner = std::make_shared<Seeded<og::RRTConnect>>(static_cast<uint32_t>(rng.Next()),
                                                          space.si);
  if (settings.range > 0) planner->setRange(settings.range);
  planner->setProblemDefinition(pdef);
  planner->setup();
  const ob::PlannerTerminationCondition ptc = CountingTermination(termination, &iterations);
  const ob::PlannerStatus status = planner->solve(ptc);
  ob::PlannerData data(space.si);
  planner->getPlannerData(data);
  result.counters.tree_size = data.numVertices();

  if (status == ob::PlannerStatus::EXACT_SOLUTION) {
    auto* solution = pdef->getSolutionPath()->as<og::PathGeometric>();
    og::PathGeometric path(*solution);
    result.path = space.ToPath(path);
    if (!SolutionPathFree(problem, ws, result.path)) {
      // RRTConnect's path grazes an obstacle between its checked states: no solution.
      ++result.counters.rejected_solutions;
      result.path.clear();
      FinishResult(problem, termination, iterations, ws,
                   "the only path found failed the fine collision check", &result);
      return result;
    }
    result.history.push_back(
        {termination.Elapsed(), PathCost(problem, ws.kin, result.path), iterations});
    // 3. Shortcut it, minimising DISP, with our validity checker.
    if (settings.simplify) {
      auto objective = std::make_shared<DispObjective>(space.si, problem, &ws.kin);
      Seeded<og::PathSimplifier> simplifier(static_cast<uint32_t>(rng.Next()), space.si,
                                            ob::GoalPtr(), objective);
      simplifier.simplify(path, ptc);
      std::vector<VecX> shorter = space.ToPath(path);
      const double cost = PathCost(problem, ws.kin, shorter);
      if (cost < result.history.back().cost && ReachedGoal(problem, ws.kin, shorter.back()) >= 0 &&
          SolutionPathFree(problem, ws, shorter)) {
        result.path = std::move(shorter);
        result.history.push_back({termination.Elapsed(), cost, iterations});
      }
    }
  }
  FinishResult(problem, termination, iterations, ws,
               "the start tree did not meet a goal tree in time", &result);
  return result;
}

namespace {

using S = IkBiRrtSettings;

const SettingsSchema<IkBiRrtSettings>& Schema() {
  static const SettingsSchema<IkBiRrtSettings> schema("ik-birrt", {
      {"range", &S::range, 0, 100, "RRTConnect's step (rad); 0: OMPL's default, 0.2 x extent"},
      {"resolution", &S::collision_resolution, 1e-4, 0.5,
       "largest joint change between checked configurations (rad)"},
      {"simplify", &S::simplify, "shortcut the path (PathSimplifier, DISP)"},
      {"ik_per_goal", Member(&S::ik, &GoalIkSettings::per_goal), 1, 100,
       "goal-tree roots kept per goal pose"},
      {"ik_attempts", Member(&S::ik, &GoalIkSettings::attempts), 1, 10000,
       "IK descents per goal pose"},
  });
  return schema;
}

}  // namespace

IkBiRrtSettings ParseIkBiRrtSettings(const PlannerOptions& options) {
  return Schema().Parse(options);
}

PlannerInfo IkBiRrtPlannerInfo() {
  PlannerInfo info;
  info.name = "ik-birrt";
  info.description =
      "IK-BiRRT: OMPL RRTConnect from the start to IK solutions at the goal poses, then "
      "shortcut (PathSimplifier, DISP)";
  Schema().Describe(&info);
  info.solve = [](const PlanningProblem& problem, const PlannerOptions& options,
                  const Termination& termination, Rng& rng) {
    return SolveIkBiRrt(problem, ParseIkBiRrtSettings(options), termination, rng);
  };
  return info;
}

}  // namespace jist
