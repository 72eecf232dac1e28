// Glue between OMPL (1.5) and this project, shared by the OMPL-based baselines (IK-BiRRT and
// RRT*): a RealVectorStateSpace over the arm's joint limits whose states are checked by our
// FCL CollisionModel (a StateValidityChecker and a MotionValidator at our resolution), a state
// sampler drawing from jist::Rng, a DISP optimisation objective, and a PlannerTermination-
// Condition over jist::Termination that counts iterations.
//
// Determinism. OMPL's global seed (ompl::RNG::setSeed) can only be set once per process,
// before any RNG exists, so it is not used. Instead every source of randomness an OMPL
// planner call touches is seeded from the jist::Rng passed in:
//   - uniform / near / Gaussian state samples come from JistStateSampler, which draws from a
//     jist::Rng (installed with StateSpace::setStateSamplerAllocator);
//   - the planners' and the path simplifier's own RNG members (protected `rng_`: RRT*'s goal
//     bias, the simplifier's shortcut choices) are re-seeded with RNG::setLocalSeed from a
//     seed drawn from the jist::Rng (the Seeded<> wrappers below);
//   - GoalStates hands out its states round robin (no randomness);
//   - the nearest-neighbour structure (GNAT) picks its pivots with an unseeded RNG, which
//     changes its internal layout but not its answers: queries are exact, so the neighbours
//     (sorted by distance) are the same for every layout.
// Iteration caps are deterministic because the termination condition counts its own
// evaluations, which the planners make once per iteration on the calling thread.
// Same seed, same path (tests/test_baselines.cc checks it).
#pragma once

#include <cstdint>
#include <memory>
#include <vector>

#include <ompl/base/MotionValidator.h>
#include <ompl/base/OptimizationObjective.h>
#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/base/StateSampler.h>
#include <ompl/base/StateValidityChecker.h>
#include <ompl/geometric/PathGeometric.h>

#include "collision/collision_model.h"
#include "common/rng.h"
#include "baselines/common.h"
#include "planning/planning_problem.h"
#include "planning/termination.h"

namespace jist {

namespace ob = ompl::base;
namespace og = ompl::geometric;

/// Uniform, near and Gaussian samples within the joint limits, drawn from a jist::Rng.
class JistStateSampler : public ob::StateSampler {
 public:
  JistStateSampler(const ob::StateSpace* space, Rng* rng) : ob::StateSampler(space), rng_(rng) {}
  void sampleUniform(ob::State* state) override;
  void sampleUniformNear(ob::State* state, const ob::State* near, double distance) override;
  void sampleGaussian(ob::State* state, const ob::State* mean, double std_dev) override;

 private:
  Rng* rng_;
};

/// ConfigurationFree on our collision model.
class CollisionValidityChecker : public ob::StateValidityChecker {
 public:
  CollisionValidityChecker(const ob::SpaceInformationPtr& si, const CollisionModel& model,
                           CollisionWorkspace* ws)
      : ob::StateValidityChecker(si), model_(model), ws_(ws) {}
  bool isValid(const ob::State* state) const override;

 private:
  const CollisionModel& model_;
  CollisionWorkspace* ws_;
};

/// MotionFree on our collision model at a resolution (largest joint change between checked
/// configurations); the start state is assumed valid, as OMPL's contract says.
class CollisionMotionValidator : public ob::MotionValidator {
 public:
  CollisionMotionValidator(const ob::SpaceInformationPtr& si, const CollisionModel& model,
                           CollisionWorkspace* ws, double resolution)
      : ob::MotionValidator(si), model_(model), ws_(ws), resolution_(resolution) {}
  bool checkMotion(const ob::State* s1, const ob::State* s2) const override;
  /// Walks from s1 toward s2 in resolution steps; on a collision, lastValid gets the last free
  /// configuration and its fraction of the motion.
  bool checkMotion(const ob::State* s1, const ob::State* s2,
                   std::pair<ob::State*, double>& last_valid) const override;

 private:
  const CollisionModel& model_;
  CollisionWorkspace* ws_;
  double resolution_;
};

/// The DISP path cost (eq. 2) as an OMPL objective: a motion costs the DISP summed along the
/// straight joint-space segment, discretised so that no joint moves more than `resolution`
/// between evaluated TCP poses (0: the DISP between the two end poses only, a metric and a
/// lower bound). At PathCost's resolution (0.02) the cost of an OMPL path is exactly the
/// PathCost of its waypoints; coarser is cheaper (FK dominates) and a lower bound. States cost
/// nothing. FK on the workspace (its folded chain, the same as PathCost's).
class DispObjective : public ob::OptimizationObjective {
 public:
  DispObjective(const ob::SpaceInformationPtr& si, const PlanningProblem& problem, Workspace* ws,
                double resolution = 0.02);
  ob::Cost stateCost(const ob::State*) const override { return identityCost(); }
  ob::Cost motionCost(const ob::State* s1, const ob::State* s2) const override;

 private:
  const PlanningProblem& problem_;
  Workspace* ws_;
  double resolution_;
};

/// An OMPL planner (or path simplifier) whose own RNG is seeded: OMPL keeps it in a protected
/// member `rng_`, which RNG::setLocalSeed re-seeds.
template <class Base>
class Seeded : public Base {
 public:
  template <class... Args>
  explicit Seeded(uint32_t seed, Args&&... args) : Base(std::forward<Args>(args)...) {
    this->rng_.setLocalSeed(seed);
  }
};

/// One planning call's OMPL set-up over a problem: the space (joint limits), sampler,
/// validity checker and motion validator on `ws` (which must outlive it; one thread).
struct OmplSpace {
  OmplSpace(const PlanningProblem& problem, CollisionWorkspace* ws, double resolution, Rng& rng);
  OmplSpace(const OmplSpace&) = delete;  // the sampler allocator points at sampler_rng
  OmplSpace& operator=(const OmplSpace&) = delete;

  ob::SpaceInformationPtr si;
  Rng sampler_rng;  ///< the samplers draw from this (seeded from the caller's Rng)

  void ToState(const VecX& q, ob::State* state) const;
  VecX FromState(const ob::State* state) const;
  std::vector<VecX> ToPath(const og::PathGeometric& path) const;
};

/// The problem definition: start q_start, goal = the IK solutions as ob::GoalStates (handed
/// out round robin; a state within 1e-9 of one satisfies the goal).
ob::ProblemDefinitionPtr MakeGoalStatesProblem(const OmplSpace& space, const VecX& q_start,
                                               const std::vector<GoalConfiguration>& goals);

/// A termination condition that evaluates jist::Termination, counting each evaluation that
/// lets the planner go on as one iteration (*iterations, which must outlive it). No thread.
ob::PlannerTerminationCondition CountingTermination(const Termination& termination,
                                                    uint64_t* iterations);

/// Silences OMPL's informational console output (warnings and errors still show); once per
/// process.
void QuietOmplLogging();

}  // namespace jist
