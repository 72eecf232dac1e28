#include "planning/path_shortcut.h"

#include <algorithm>
#include <cmath>

#include "collision/checks.h"

namespace jist {

namespace internal {

void Cumulate(const PlanningProblem& problem, Workspace& kin, const std::vector<VecX>& path,
              double resolution, ShortcutWorkspace& scratch) {
  scratch.cumulative.assign(path.size(), 0.0);
  for (size_t i = 1; i < path.size(); ++i) {
    scratch.cumulative[i] = scratch.cumulative[i - 1] +
                            SegmentCost(problem, kin, path[i - 1], path[i], resolution, scratch.q);
  }
}

bool TryShortcut(const PlanningProblem& problem, CollisionWorkspace& ws,
                 const ShortcutSettings& settings, Rng& rng, std::vector<VecX>& path,
                 ShortcutWorkspace& scratch) {
  const int n = static_cast<int>(path.size());
  int i = static_cast<int>(rng.UniformIndex(n));
  int j = static_cast<int>(rng.UniformIndex(n));
  if (i > j) std::swap(i, j);
  if (j - i < 2) return false;
  const double current = scratch.cumulative[j] - scratch.cumulative[i];
  const double straight =
      SegmentCost(problem, ws.kin, path[i], path[j], settings.cost_resolution, scratch.q);
  if (!(straight < current - 1e-9)) return false;
  // Most segments that collide do so at the coarse resolution already.
  if (!MotionFree(*problem.collision, ws, path[i], path[j], settings.check_resolution)) {
    return false;
  }
  if (!MotionFree(*problem.collision, ws, path[i], path[j], problem.solution_resolution)) {
    return false;
  }
  path.erase(path.begin() + i + 1, path.begin() + j);
  // The DISP sums after the segment drop by what it saved; no forward kinematics again.
  std::vector<double>& cumulative = scratch.cumulative;
  const double saved = current - straight;
  cumulative.erase(cumulative.begin() + i + 1, cumulative.begin() + j);
  cumulative[i + 1] = cumulative[i] + straight;
  for (size_t k = i + 2; k < cumulative.size(); ++k) cumulative[k] -= saved;
  return true;
}

}  // namespace internal
}  // namespace jist
