#include "baselines/rrtstar.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <ompl/base/PlannerData.h>
#include <ompl/geometric/planners/rrt/RRTstar.h>

#include "baselines/ompl_glue.h"
#include "planning/path_tools.h"

namespace jist {
namespace {

// OMPL's RRT* with its RNG seeded, and the path to its current best goal motion (the
// intermediate-solution callback only passes the states in between).
class RrtStarWithPath : public Seeded<og::RRTstar> {
 public:
  using Seeded<og::RRTstar>::Seeded;
  std::vector<VecX> BestPath(const OmplSpace& space) const {
    std::vector<VecX> path;
    for (const Motion* m = bestGoalMotion_; m != nullptr; m = m->parent) {
      path.push_back(space.FromState(m->state));
    }
    std::reverse(path.begin(), path.end());
    return path;
  }
};

}  // namespace

PlanResult SolveRrtStar(const PlanningProblem& problem, const RrtStarSettings& settings,
                        const Termination& termination, Rng& rng) {
  PlanResult result;
  CollisionWorkspace ws(*problem.collision);
  if (!ProblemUsable(problem, ws, &result)) return result;
  QuietOmplLogging();
  uint64_t iterations = 0;

  // 1. Goal states: collision-free IK solutions at the goal poses.
  GoalIkSolver ik(problem, ws, settings.ik, rng);
  if (!SolveGoalStates(problem, ik, rng, termination, ws, &iterations, &result)) return result;

  // 2. RRT* on the DISP objective. Each new best solution RRT* reports is costed exactly
  // (PathCost); the best of them is the answer and each improvement enters the history.
  OmplSpace space(problem, &ws, settings.collision_resolution, rng);
  ob::ProblemDefinitionPtr pdef = MakeGoalStatesProblem(space, problem.q_start, ik.solutions());
  pdef->setOptimizationObjective(
      std::make_shared<DispObjective>(space.si, problem, &ws.kin, settings.cost_resolution));
  double best_cost = std::numeric_limits<double>::infinity();
  auto consider = [&](std::vector<VecX> path) {
    if (path.empty() || ReachedGoal(problem, ws.kin, path.back()) < 0) return;
    const double cost = PathCost(problem, ws.kin, path);
    if (cost < best_cost && !SolutionPathFree(problem, ws, path)) {
      ++result.counters.rejected_solutions;
      return;
    }
    if (cost < best_cost) {
      best_cost = cost;
      result.path = std::move(path);
      RecordImprovement(&result, termination.Elapsed(), cost, iterations);
    }
  };
  pdef->setIntermediateSolutionCallback(
      [&](const ob::Planner* planner, const std::vector<const ob::State*>&, const ob::Cost) {
        consider(static_cast<const RrtStarWithPath*>(planner)->BestPath(space));
      });
  auto planner = std::make_shared<RrtStarWithPath>(static_cast<uint32_t>(rng.Next()), space.si);
  if (settings.range > 0) planner->setRange(settings.range);
  planner->setGoalBias(settings.goal_bias);
  // k = rewire_factor e (1 + 1/d) log n neighbours: OMPL 1.5 computes its k from
  // 2^(d+1) e (1 + 1/d), so divide that factor out (see RrtStarSettings::rewire_factor).
  const double d = problem.robot->num_joints();
  planner->setRewireFactor(settings.rewire_factor / std::pow(2.0, d + 1));
  planner->setProblemDefinition(pdef);
  planner->setup();
  const ob::PlannerTerminationCondition ptc = CountingTermination(termination, &iterations);
  const ob::PlannerStatus status = planner->solve(ptc);
  ob::PlannerData data(space.si);
  planner->getPlannerData(data);
  result.counters.tree_size = data.numVertices();
  if (status == ob::PlannerStatus::EXACT_SOLUTION) {
    consider(space.ToPath(*pdef->getSolutionPath()->as<og::PathGeometric>()));
  }
  FinishResult(problem, termination, iterations, ws, "no goal state joined the tree in time",
               &result);
  return result;
}

namespace {

using S = RrtStarSettings;

const SettingsSchema<RrtStarSettings>& Schema() {
  static const SettingsSchema<RrtStarSettings> schema("rrtstar", {
      {"range", &S::range, 0, 100, "longest extension (rad); 0: OMPL's default, 0.2 x extent"},
      {"goal_bias", &S::goal_bias, 0, 1, "probability of extending toward a goal state"},
      {"rewire_factor", &S::rewire_factor, 0.1, 1000,
       "k-nearest rewiring: k = factor e (1 + 1/d) log n"},
      {"resolution", &S::collision_resolution, 1e-4, 0.5,
       "largest joint change between checked configurations (rad)"},
      {"cost_resolution", &S::cost_resolution, 0, 10,
       "joint step of the DISP objective along a motion (rad); 0: end poses only"},
      {"ik_per_goal", Member(&S::ik, &GoalIkSettings::per_goal), 1, 100,
       "goal states kept per goal pose"},
      {"ik_attempts", Member(&S::ik, &GoalIkSettings::attempts), 1, 10000,
       "IK descents per goal pose"},
  });
  return schema;
}

}  // namespace

RrtStarSettings ParseRrtStarSettings(const PlannerOptions& options) {
  return Schema().Parse(options);
}

PlannerInfo RrtStarPlannerInfo() {
  PlannerInfo info;
  info.name = "rrtstar";
  info.description =
      "RRT* (OMPL) to IK solutions at the goal poses, minimising DISP; anytime";
  Schema().Describe(&info);
  info.solve = [](const PlanningProblem& problem, const PlannerOptions& options,
                  const Termination& termination, Rng& rng) {
    return SolveRrtStar(problem, ParseRrtStarSettings(options), termination, rng);
  };
  return info;
}

}  // namespace jist
