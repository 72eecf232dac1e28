// Shortcutting a finished path: a sub-path between two random waypoints is replaced by the
// straight joint-space segment between them when that segment costs less DISP and is
// collision-free at the problem's solution resolution. The path keeps its start and its end
// (the goal configuration, whose follow-up was already checked), so it stays a solution.
//
// JIST's tree edges follow the Jacobian steering's curves and a grafted forest branch its
// random extensions; both leave DISP a straight segment would not spend (the planners built
// on OMPL get the same from its PathSimplifier).
#pragma once

#include <vector>

#include "collision/collision_model.h"
#include "common/rng.h"
#include "planning/path_tools.h"
#include "planning/planning_problem.h"

namespace jist {

struct ShortcutSettings {
  int attempts = 100;              ///< random waypoint pairs tried
  double cost_resolution = 0.02;   ///< rad: joint step of the DISP sums (as PathCost)
  double check_resolution = 0.02;  ///< rad: a quick collision check before the fine one
};

/// Scratch of ShortcutPath, reused between calls (no allocation once sized).
struct ShortcutWorkspace {
  std::vector<double> cumulative;  ///< DISP from the start to each waypoint
  VecX q;
};

namespace internal {
void Cumulate(const PlanningProblem& problem, Workspace& kin, const std::vector<VecX>& path,
              double resolution, ShortcutWorkspace& scratch);
// One attempt; true when the path was shortened (scratch.cumulative then follows it).
bool TryShortcut(const PlanningProblem& problem, CollisionWorkspace& ws,
                 const ShortcutSettings& settings, Rng& rng, std::vector<VecX>& path,
                 ShortcutWorkspace& scratch);
}  // namespace internal

/// Shortens `path` in place; returns its DISP cost afterwards (PathCost at cost_resolution).
/// Stops early when stop() returns true (checked before each attempt); calls improved(cost)
/// after each attempt that shortened the path, with the path's cost then (an anytime planner
/// reports the path at once rather than after the last attempt).
template <class Stop, class Improved>
double ShortcutPath(const PlanningProblem& problem, CollisionWorkspace& ws,
                    const ShortcutSettings& settings, Rng& rng, std::vector<VecX>& path,
                    ShortcutWorkspace& scratch, Stop&& stop, Improved&& improved) {
  internal::Cumulate(problem, ws.kin, path, settings.cost_resolution, scratch);
  for (int a = 0; a < settings.attempts && path.size() > 2 && !stop(); ++a) {
    if (internal::TryShortcut(problem, ws, settings, rng, path, scratch)) {
      improved(scratch.cumulative.back());
    }
  }
  return scratch.cumulative.empty() ? 0.0 : scratch.cumulative.back();
}

template <class Stop>
double ShortcutPath(const PlanningProblem& problem, CollisionWorkspace& ws,
                    const ShortcutSettings& settings, Rng& rng, std::vector<VecX>& path,
                    ShortcutWorkspace& scratch, Stop&& stop) {
  return ShortcutPath(problem, ws, settings, rng, path, scratch, stop, [](double) {});
}

}  // namespace jist
