// CHOMP (Ratliff, Zucker, Bagnell, Srinivasa 2009), the JIST paper's trajectory-optimisation
// baseline, with randomised restarts (the paper's CHOMP-HMC).
//
// A trajectory of `waypoints` interior configurations between q_start and a goal
// configuration (a collision-free IK solution of a goal pose, drawn at random across
// restarts; the endpoint stays fixed) descends covariantly on
//   U = smoothness * 1/2 |A xi + b|^2 + obstacle * F_obs,
// A the finite-difference (velocity) matrix, the update  xi -= learning_rate * K^-1 grad U
// with K = A^T A (so each step is smooth and leaves the ends alone), clamped to
// max_update rad per joint and to the joint limits. F_obs is Ratliff's functional: for spheres
// covering the arm, the end effector and a held object (MakeBodySpheres), the cost c(d) of
// their signed distance d to the static scene (SceneSdf, analytic for primitives; c = 0 beyond
// epsilon, quadratic inside epsilon, linear in penetration), weighted by the sphere's
// workspace speed, with the gradient J^T |x'| [(I - x^ x^T) grad c - c kappa] through point
// Jacobians (mj_jac). Every check_every steps, and as soon as no sphere is within epsilon, the
// trajectory is checked with the collision checker (MotionFree on every segment at the
// resolution); only a trajectory that passes is a solution, and each better one (DISP,
// PathCost) enters the history. A restart begins when the trajectory converged, or after
// `iterations` steps: a new goal configuration, and a smooth random perturbation drawn from
// N(0, K^-1) (the covariant momentum distribution of CHOMP-HMC) scaled to `perturbation` rad.
// The search goes on until the termination (anytime).
#pragma once

#include "baselines/common.h"
#include "planning/plan_result.h"
#include "planning/planner_info.h"
#include "planning/planning_problem.h"

namespace jist {

struct ChompSettings {
  int waypoints = 40;                  ///< interior configurations of the trajectory
  int iterations = 150;                ///< gradient steps per restart at most
  double learning_rate = 0.05;         ///< step size (1/eta)
  double smoothness = 1.0;             ///< weight of the smoothness term
  double obstacle = 20.0;              ///< weight of the obstacle term
  double epsilon = 0.04;               ///< m: clearance below which obstacles cost
  double max_update = 0.1;             ///< rad: largest joint change per step
  double perturbation = 0.4;           ///< rad: size of the random restarts' perturbation
  int check_every = 5;                 ///< steps between collision checks of the trajectory
  double collision_resolution = 0.02;  ///< rad: largest joint change between checked configurations
  GoalIkSettings ik;                   ///< the goal configurations
};

/// The settings for `--set name=value` overrides (`jist plan --help` lists them): defaults
/// where a name is absent; InputError for a name that is not a setting or a value out of range.
ChompSettings ParseChompSettings(const PlannerOptions& options);

/// Iterations: one per gradient step and one per IK attempt.
PlanResult SolveChomp(const PlanningProblem& problem, const ChompSettings& settings,
                      const Termination& termination, Rng& rng);

PlannerInfo ChompPlannerInfo();

}  // namespace jist
