// IK-BiRRT, the IK-based variant of CBiRRT the JIST paper compares against: inverse kinematics
// at the goal poses gives collision-free goal configurations, which root the goal tree of a
// bidirectional RRT (OMPL's RRTConnect, on a state space and validity checker built on this
// project's collision checker, see ompl_glue.h); when the start tree meets a goal tree the
// path is shortcut (OMPL's PathSimplifier with the DISP objective and our validity) and
// returned. Not anytime: the raw path and the shortcut one are the two entries of the history.
#pragma once

#include "baselines/common.h"
#include "planning/plan_result.h"
#include "planning/planner_info.h"
#include "planning/planning_problem.h"

namespace jist {

struct IkBiRrtSettings {
  double range = 0;                    ///< rad: RRTConnect's step; 0 = OMPL's default (0.2 x extent)
  double collision_resolution = 0.02;  ///< rad: largest joint change between checked configurations
  bool simplify = true;                ///< shortcut the path (PathSimplifier::simplify)
  GoalIkSettings ik;                   ///< the goal tree's roots
};

/// The settings for `--set name=value` overrides (`jist plan --help` lists them): defaults
/// where a name is absent; InputError for a name that is not a setting or a value out of range.
IkBiRrtSettings ParseIkBiRrtSettings(const PlannerOptions& options);

/// Iterations: one per IK attempt, one per RRTConnect iteration, one per simplifier round.
PlanResult SolveIkBiRrt(const PlanningProblem& problem, const IkBiRrtSettings& settings,
                        const Termination& termination, Rng& rng);

PlannerInfo IkBiRrtPlannerInfo();

}  // namespace jist
