#include "planning/path_retarget.h"

#include <algorithm>

#include "collision/checks.h"
#include "planning/path_tools.h"
#include "kinematics/disp.h"
#include "kinematics/forward.h"

namespace jist {

double RetargetPath(const PlanningProblem& problem, CollisionWorkspace& ws,
                    const RetargetSettings& settings, int goal, double cost,
                    std::vector<VecX>& path, RetargetWorkspace& scratch) {
  const int count = static_cast<int>(path.size());
  if (settings.starts <= 0 || count < 2 || goal < 0 ||
      goal >= static_cast<int>(problem.goals.size())) {
    return cost;
  }
  const RobotModel& robot = *problem.robot;
  const Eigen::Matrix3Xd& hull = problem.hull();
  const int n = robot.num_joints();
  scratch.cumulative.assign(path.size(), 0.0);
  for (int i = 1; i < count; ++i) {
    scratch.cumulative[i] =
        scratch.cumulative[i - 1] + SegmentCost(problem, ws.kin, path[i - 1], path[i],
                                                settings.cost_resolution, scratch.scratch);
  }
  if (static_cast<int>(scratch.tails.size()) < settings.starts) scratch.tails.resize(settings.starts);
  scratch.order.clear();
  std::vector<Transform>& poses = scratch.poses;
  int previous_start = -1;
  for (int k = 0; k < settings.starts; ++k) {
    const int i = static_cast<int>(static_cast<long>(k) * (count - 1) / settings.starts);
    if (i == previous_start) continue;
    previous_start = i;
    if (!(scratch.cumulative[i] < cost)) break;  // later starts only cost more
    std::vector<double>& tail = scratch.tails[k];
    tail.clear();
    poses.clear();
    scratch.q = path[i];
    if (SteerToPose(robot, ws.kin, problem.goals[goal], settings.steering, scratch.q, &tail,
                    &poses)
            .status != SteerStatus::kReached ||
        tail.empty()) {
      continue;
    }
    // A lower bound of the tail's DISP (the metric's triangle inequality): the steps between
    // the steering's own poses; the exact sum, interpolated as PathCost does, comes later.
    double bound = scratch.cumulative[i] + Disp(hull, TcpPoseAt(robot, ws.kin, path[i]), poses[0]);
    for (size_t s = 1; s < poses.size(); ++s) bound += Disp(hull, poses[s - 1], poses[s]);
    if (bound < cost) scratch.order.emplace_back(bound, k);
  }
  std::sort(scratch.order.begin(), scratch.order.end());

  std::vector<VecX>& candidate = scratch.candidate;
  for (const auto& [bound, k] : scratch.order) {
    const int i = static_cast<int>(static_cast<long>(k) * (count - 1) / settings.starts);
    const std::vector<double>& tail = scratch.tails[k];
    candidate.assign(path.begin(), path.begin() + i + 1);
    for (size_t w = 0; w < tail.size(); w += n) {
      candidate.emplace_back(Eigen::Map<const VecX>(tail.data() + w, n));
    }
    double c = scratch.cumulative[i];
    for (size_t w = i + 1; w < candidate.size() && c < cost; ++w) {
      c += SegmentCost(problem, ws.kin, candidate[w - 1], candidate[w], settings.cost_resolution,
                       scratch.scratch);
    }
    if (!(c < cost)) continue;
    // End first: most candidates run the hand into the clutter near the goal.
    const bool free = WaypointsFreeEndFirst(
        *problem.collision, ws, static_cast<int>(candidate.size()) - i - 1,
        [&](int w) -> const VecX& { return candidate[i + 1 + w]; }, problem.solution_resolution);
    if (!free || !FollowUpAt(problem, ws, candidate.back(), goal)) continue;
    path.swap(candidate);
    return c;
  }
  return cost;
}

}  // namespace jist
