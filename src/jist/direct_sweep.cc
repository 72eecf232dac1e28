#include "jist/direct_sweep.h"

#include <algorithm>
#include <utility>

#include "kinematics/disp.h"
#include "kinematics/forward.h"
#include "kinematics/steering.h"

namespace jist::detail {

DirectSweep::DirectSweep(SearchContext& context, SearchTree& tree) : c_(context), tree_(tree) {}

bool DirectSweep::enabled() const {
  return c_.settings.direct_connect && c_.settings.ik_goal_bias > 0;
}

void DirectSweep::OrderGoals() {
  order_.clear();
  next_ = known_ = 0;
  if (!enabled()) return;
  const PlanningProblem& p = c_.problem;
  const Transform X_start = TcpPoseAt(c_.robot, c_.ws.collision.kin, p.q_start);
  std::vector<std::pair<double, int>> by_distance;
  for (size_t g = 0; g < p.goals.size(); ++g) {
    by_distance.emplace_back(Disp(p.hull(), X_start, p.goals[g]), static_cast<int>(g));
  }
  std::sort(by_distance.begin(), by_distance.end());
  for (const auto& [d, g] : by_distance) order_.push_back(g);
}

void DirectSweep::StartOver() {
  known_ = next_;
  next_ = 0;
}

int DirectSweep::ConnectNext(bool* stop) {
  if (next_ < known_) {
    ++next_;
    return -1;
  }
  const PlanningProblem& p = c_.problem;
  JistWorkspace& ws = c_.ws;
  const int goal = order_[next_++];
  ws.q_c = p.q_start;
  ++c_.result.counters.ik_attempts;
  if (SteerToPose(c_.robot, ws.collision.kin, p.goals[goal], c_.settings.ik.steering, ws.q_c)
          .status != SteerStatus::kReached) {
    return -1;
  }
  if (!tree_.StraightEdge(p.q_start, ws.q_c)) return -1;
  // The cost first: in clutter most straight edges collide, but most are also dearer than the
  // best solution once there is one.
  const double g = tree_.EdgeCostAndEnd(0);
  if (c_.Bounded(g)) return -1;
  if (!tree_.EdgeFree(0)) {
    ++c_.result.counters.rejected_collision;
    return -1;
  }
  return tree_.AddEdgeNode(0, g, stop);
}

}  // namespace jist::detail
