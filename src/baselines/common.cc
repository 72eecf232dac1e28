#include "baselines/common.h"

#include <algorithm>
#include <numeric>

#include "collision/checks.h"
#include "planning/path_tools.h"

namespace jist {

GoalIkSolver::GoalIkSolver(const PlanningProblem& problem, CollisionWorkspace& ws,
                           const GoalIkSettings& settings, Rng& rng)
    : p_(problem), ws_(ws), s_(settings) {
  const int goals = static_cast<int>(problem.goals.size());
  order_.resize(goals);
  std::iota(order_.begin(), order_.end(), 0);
  // Fisher-Yates with our Rng (std::shuffle's algorithm is not specified).
  for (int i = goals - 1; i > 0; --i) {
    std::swap(order_[i], order_[rng.UniformIndex(static_cast<uint64_t>(i) + 1)]);
  }
  tried_.assign(goals, 0);
  found_.assign(goals, 0);
}

bool GoalIkSolver::GoalOpen(int goal) const {
  return found_[goal] < s_.per_goal && tried_[goal] < s_.attempts;
}

bool GoalIkSolver::Exhausted() const {
  if (solutions_.empty()) return order_.empty();
  for (int g : order_) {
    if (GoalOpen(g)) return false;
  }
  return true;
}

std::optional<GoalConfiguration> GoalIkSolver::Attempt(Rng& rng) {
  if (order_.empty()) return std::nullopt;
  // The next goal in turn that still wants solutions; without any solution at all, every
  // goal stays open.
  int goal = -1;
  for (size_t k = 0; k < order_.size(); ++k) {
    const int g = order_[(cursor_ + k) % order_.size()];
    if (GoalOpen(g) || (solutions_.empty() && found_[g] < s_.per_goal)) {
      goal = g;
      cursor_ = (cursor_ + k + 1) % order_.size();
      break;
    }
  }
  if (goal < 0) return std::nullopt;
  const RobotModel& robot = *p_.robot;
  VecX q = tried_[goal] == 0 ? p_.q_start : RandomConfiguration(robot, rng);
  ++tried_[goal];
  ++attempts_;
  const SteerResult r = SteerToPose(robot, ws_.kin, p_.goals[goal], s_.ik.steering, q);
  if (r.status != SteerStatus::kReached) return std::nullopt;
  if (!robot.WithinLimits(q, 0.0) || ReachedGoal(p_, ws_.kin, q) != goal) return std::nullopt;
  for (const GoalConfiguration& c : solutions_) {
    if (c.goal == goal && (c.q - q).cwiseAbs().maxCoeff() < s_.min_separation) return std::nullopt;
  }
  if (!ConfigurationFree(*p_.collision, ws_, q)) return std::nullopt;
  if (!FollowUpAt(p_, ws_, q, goal)) return std::nullopt;
  ++found_[goal];
  solutions_.push_back({q, goal});
  return solutions_.back();
}

void SolveGoalIk(GoalIkSolver& solver, Rng& rng, const Termination& termination,
                 uint64_t* iterations) {
  while (!solver.Exhausted() && !termination.Done(*iterations)) {
    ++*iterations;
    solver.Attempt(rng);
  }
}

bool SolveGoalStates(const PlanningProblem& problem, GoalIkSolver& solver, Rng& rng,
                     const Termination& termination, CollisionWorkspace& ws,
                     uint64_t* iterations, PlanResult* result) {
  SolveGoalIk(solver, rng, termination, iterations);
  if (!solver.solutions().empty()) return true;
  FinishResult(problem, termination, *iterations, ws,
               "no collision-free IK solution at any goal pose in time", result);
  return false;
}

void RecordImprovement(PlanResult* result, double time, double cost, uint64_t iteration) {
  if (!result->history.empty() && !(cost < result->history.back().cost)) return;
  result->history.push_back({time, cost, iteration});
}

void FinishResult(const PlanningProblem& problem, const Termination& termination,
                  uint64_t iterations, CollisionWorkspace& ws, const std::string& why,
                  PlanResult* result) {
  result->counters.iterations = iterations;
  result->counters.configuration_checks = ws.counters.configurations;
  result->counters.gripper_checks = ws.counters.gripper_poses;
  result->counters.motion_checks = ws.counters.motions;
  result->counters.time_total = termination.Elapsed();
  if (!result->path.empty()) {
    result->status = PlanStatus::kSolved;
    result->cost = PathCost(problem, ws.kin, result->path);
    result->goal_index = ReachedGoal(problem, ws.kin, result->path.back());
    if (!result->history.empty()) result->time_to_first = result->history.front().time;
    result->message.clear();
    return;
  }
  result->path.clear();
  if (termination.Cancelled()) {
    result->status = PlanStatus::kCancelled;
  } else if (termination.TimeUp()) {
    result->status = PlanStatus::kTimeout;
  } else {
    result->status = PlanStatus::kIterationLimit;
  }
  result->message = why;
}

}  // namespace jist
