#include "baselines/ompl_glue.h"

#include <algorithm>
#include <cmath>
#include <mutex>

#include <ompl/base/goals/GoalStates.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/util/Console.h>

#include "collision/checks.h"
#include "common/check.h"
#include "kinematics/disp.h"
#include "kinematics/forward.h"

namespace jist {
namespace {

using RealState = ob::RealVectorStateSpace::StateType;

double* Values(ob::State* s) { return s->as<RealState>()->values; }
const double* Values(const ob::State* s) { return s->as<RealState>()->values; }

}  // namespace

// --- sampler -------------------------------------------------------------------------------

void JistStateSampler::sampleUniform(ob::State* state) {
  const auto& b = space_->as<ob::RealVectorStateSpace>()->getBounds();
  double* v = Values(state);
  for (size_t i = 0; i < b.low.size(); ++i) v[i] = rng_->Uniform(b.low[i], b.high[i]);
}

void JistStateSampler::sampleUniformNear(ob::State* state, const ob::State* near,
                                         double distance) {
  const auto& b = space_->as<ob::RealVectorStateSpace>()->getBounds();
  double* v = Values(state);
  const double* c = Values(near);
  for (size_t i = 0; i < b.low.size(); ++i) {
    v[i] = rng_->Uniform(std::max(b.low[i], c[i] - distance), std::min(b.high[i], c[i] + distance));
  }
}

void JistStateSampler::sampleGaussian(ob::State* state, const ob::State* mean, double std_dev) {
  const auto& b = space_->as<ob::RealVectorStateSpace>()->getBounds();
  double* v = Values(state);
  const double* c = Values(mean);
  for (size_t i = 0; i < b.low.size(); ++i) {
    v[i] = std::clamp(c[i] + std_dev * rng_->Normal(), b.low[i], b.high[i]);
  }
}

// --- collision checks ----------------------------------------------------------------------

bool CollisionValidityChecker::isValid(const ob::State* state) const {
  const int n = model_.robot().num_joints();
  return ConfigurationFree(model_, *ws_, Eigen::Map<const VecX>(Values(state), n));
}

bool CollisionMotionValidator::checkMotion(const ob::State* s1, const ob::State* s2) const {
  const int n = model_.robot().num_joints();
  const bool free = MotionFree(model_, *ws_, Eigen::Map<const VecX>(Values(s1), n),
                               Eigen::Map<const VecX>(Values(s2), n), resolution_);
  if (free) {
    ++valid_;
  } else {
    ++invalid_;
  }
  return free;
}

bool CollisionMotionValidator::checkMotion(const ob::State* s1, const ob::State* s2,
                                           std::pair<ob::State*, double>& last_valid) const {
  const int n = model_.robot().num_joints();
  const Eigen::Map<const VecX> a(Values(s1), n), b(Values(s2), n);
  ++ws_->counters.motions;
  const double largest = (b - a).cwiseAbs().maxCoeff();
  const int steps = std::max(1, static_cast<int>(std::ceil(largest / resolution_)));
  for (int i = 1; i <= steps; ++i) {
    const double t = static_cast<double>(i) / steps;
    const VecX q = a + (b - a) * t;
    if (!ConfigurationFree(model_, *ws_, q)) {
      const double t_last = static_cast<double>(i - 1) / steps;
      if (last_valid.first != nullptr) {
        const VecX q_last = a + (b - a) * t_last;
        std::copy(q_last.data(), q_last.data() + n, Values(last_valid.first));
      }
      last_valid.second = t_last;
      ++invalid_;
      return false;
    }
  }
  ++valid_;
  return true;
}

// --- DISP objective ------------------------------------------------------------------------

DispObjective::DispObjective(const ob::SpaceInformationPtr& si, const PlanningProblem& problem,
                             Workspace* ws, double resolution)
    : ob::OptimizationObjective(si), problem_(problem), ws_(ws), resolution_(resolution) {
  JIST_DEMAND(problem.robot->num_joints() <= 32, "DispObjective supports up to 32 joints");
  description_ = "DISP path cost";
  // Never "good enough": RRT* keeps improving until the termination.
  setCostThreshold(ob::Cost(0.0));
}

ob::Cost DispObjective::motionCost(const ob::State* s1, const ob::State* s2) const {
  const RobotModel& robot = *problem_.robot;
  const int n = robot.num_joints();
  const Eigen::Map<const VecX> a(Values(s1), n), b(Values(s2), n);
  const double largest = (b - a).cwiseAbs().maxCoeff();
  const int steps =
      resolution_ > 0 ? std::max(1, static_cast<int>(std::ceil(largest / resolution_))) : 1;
  // Interpolated configurations in a fixed-capacity buffer: no allocation per evaluation.
  Eigen::Matrix<double, Eigen::Dynamic, 1, 0, 32, 1> q(n);
  q = a;
  Transform previous = TcpPoseAt(robot, *ws_, q);
  double cost = 0;
  for (int s = 1; s <= steps; ++s) {
    q.noalias() = a + (b - a) * (double(s) / steps);
    const Transform X = TcpPoseAt(robot, *ws_, q);
    cost += Disp(problem_.hull(), previous, X);
    previous = X;
  }
  return ob::Cost(cost);
}

// --- space ---------------------------------------------------------------------------------

OmplSpace::OmplSpace(const PlanningProblem& problem, CollisionWorkspace* ws, double resolution,
                     Rng& rng)
    : sampler_rng(rng.Next()) {
  const RobotModel& robot = *problem.robot;
  const int n = robot.num_joints();
  auto space = std::make_shared<ob::RealVectorStateSpace>(n);
  ob::RealVectorBounds bounds(n);
  for (int i = 0; i < n; ++i) {
    bounds.setLow(i, robot.lower()[i]);
    bounds.setHigh(i, robot.upper()[i]);
  }
  space->setBounds(bounds);
  Rng* sampler = &sampler_rng;
  space->setStateSamplerAllocator([sampler](const ob::StateSpace* s) -> ob::StateSamplerPtr {
    return std::make_shared<JistStateSampler>(s, sampler);
  });
  si = std::make_shared<ob::SpaceInformation>(space);
  si->setStateValidityChecker(
      std::make_shared<CollisionValidityChecker>(si, *problem.collision, ws));
  si->setMotionValidator(
      std::make_shared<CollisionMotionValidator>(si, *problem.collision, ws, resolution));
  si->setup();
}

void OmplSpace::ToState(const VecX& q, ob::State* state) const {
  std::copy(q.data(), q.data() + q.size(), Values(state));
}

VecX OmplSpace::FromState(const ob::State* state) const {
  const int n = static_cast<int>(si->getStateDimension());
  return Eigen::Map<const VecX>(Values(state), n);
}

std::vector<VecX> OmplSpace::ToPath(const og::PathGeometric& path) const {
  std::vector<VecX> out;
  out.reserve(path.getStateCount());
  for (size_t i = 0; i < path.getStateCount(); ++i) out.push_back(FromState(path.getState(i)));
  return out;
}

ob::ProblemDefinitionPtr MakeGoalStatesProblem(const OmplSpace& space, const VecX& q_start,
                                               const std::vector<GoalConfiguration>& goals) {
  auto pdef = std::make_shared<ob::ProblemDefinition>(space.si);
  ob::State* state = space.si->allocState();
  space.ToState(q_start, state);
  pdef->addStartState(state);
  auto goal = std::make_shared<ob::GoalStates>(space.si);
  for (const GoalConfiguration& g : goals) {
    space.ToState(g.q, state);
    goal->addState(state);
  }
  goal->setThreshold(1e-9);
  space.si->freeState(state);
  pdef->setGoal(goal);
  return pdef;
}

ob::PlannerTerminationCondition CountingTermination(const Termination& termination,
                                                    uint64_t* iterations) {
  return ob::PlannerTerminationCondition([&termination, iterations] {
    if (termination.Done(*iterations)) return true;
    ++*iterations;
    return false;
  });
}

void QuietOmplLogging() {
  static std::once_flag once;
  std::call_once(once, [] { ompl::msg::setLogLevel(ompl::msg::LOG_WARN); });
}

}  // namespace jist
