#include "jist/jist_search.h"

#include <algorithm>
#include <chrono>
#include <utility>

#include "planning/path_tools.h"

namespace jist::detail {

// The tree is made first: its polisher takes the shortcuts' random stream from rng before
// anything else draws from it.
Search::Search(const PlanningProblem& problem, const JistSettings& settings,
               const Termination& termination, JistWorkspace& ws, Rng& rng)
    : c_(problem, settings, termination, ws, rng), tree_(c_, forest_verdicts_), sweep_(c_, tree_),
      forest_(c_, tree_, forest_verdicts_), focus_(problem.goals.size(), 1) {}

std::vector<char> FocusedGoals(const std::vector<int>& roots_at_goal,
                               const std::vector<int>& tries_at_goal, int refocus_tries) {
  std::vector<char> focus(roots_at_goal.size(), 0);
  bool some = false;
  for (size_t g = 0; g < focus.size(); ++g) {
    some = some || roots_at_goal[g] > 0;
    focus[g] = roots_at_goal[g] > 0 || tries_at_goal[g] < refocus_tries;
  }
  if (!some) focus.clear();
  return focus;
}

void Search::Refocus() {
  // The A* checks the free-flying hand only, so it also leads to goal poses that the arm
  // cannot take (a top grasp under a shelf board): the tree then crowds the hand just short of
  // such a goal for good. The forest's IK tells them apart: only the goals the arm can take
  // get roots. A goal is left out only after refocus_tries tries without one: with many goals
  // and a small pool of roots, most goals have had no try at all.
  const JistSettings& s = c_.settings;
  const std::vector<char> focus =
      FocusedGoals(forest_.roots_at_goal(), forest_.tries_at_goal(), s.refocus_tries);
  if (focus.empty() || focus == focus_) return;
  const bool all = std::all_of(focus.begin(), focus.end(), [](char kept) { return kept != 0; });
  const auto t0 = std::chrono::steady_clock::now();
  c_.ws.heuristic.Compute(c_.problem, c_.ws.collision, s.heuristic, all ? nullptr : &focus);
  ++c_.result.counters.refocuses;
  c_.result.counters.astar_expansions += c_.ws.heuristic.expansions();
  focus_ = focus;
  tree_.ResetToHeuristic();
  refocus_time_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

PlanResult Search::Run() {
  using Clock = std::chrono::steady_clock;
  const JistSettings& s = c_.settings;
  const Termination& term = c_.termination;
  JistWorkspace& ws = c_.ws;
  PlanCounters& counters = c_.result.counters;
  const auto t0 = Clock::now();
  if (!ProblemUsable(c_.problem, ws.collision, &c_.result)) return std::move(c_.result);

  // 1. The tree's root, at the start (its heuristic comes with the A* below).
  tree_.AddRoot();

  // 2. The nearest goals' straight lines first: on an open table the first solution is there,
  // found before the heuristic would even be computed. Like the A* below, this is work before
  // the first iteration, so a termination already done (cancelled, out of time, no iterations
  // allowed) skips it.
  sweep_.OrderGoals();
  bool stopped_early = false;
  for (int k = 0;
       k < s.direct_first && sweep_.has_next() && !stopped_early && !term.Done(0); ++k) {
    sweep_.ConnectNext(&stopped_early);
  }

  // 3. The heuristic: MSMO A* over R_ee from the goals toward the start; then the nodes the
  // sweep added get their selection weights.
  const auto t_astar = Clock::now();
  if (!stopped_early && !term.Done(0)) {
    sweep_.StartOver();
    ws.heuristic.Compute(c_.problem, ws.collision, s.heuristic);
    heuristic_computed_ = true;
    counters.astar_expansions = ws.heuristic.expansions();
    tree_.UseHeuristic();
  }
  uint64_t next_refocus = s.refocus_after;
  counters.time_astar = std::chrono::duration<double>(Clock::now() - t_astar).count();

  // 4. The loop: a tree expansion, or a step of the goal forest or the direct sweep.
  uint64_t iteration = 0;
  int new_node = -1;
  for (; !stopped_early && !term.Done(iteration); ++iteration) {
    c_.iteration = iteration;
    if (iteration == next_refocus && s.refocus_after > 0 && !c_.incumbent.found()) {
      next_refocus += s.refocus_after;
      Refocus();
    }
    // The node is selected before the iteration's part is drawn, so every iteration draws
    // from the stream in the same order.
    const int sel = tree_.SelectNext(new_node);
    new_node = -1;
    // A search that stalls is one whose Jacobian steering keeps the tree in an arm posture
    // that cannot reach the goals (a joint at its limit): the forest brings the others.
    if (!stalled_ && !c_.incumbent.found() && iteration >= static_cast<uint64_t>(s.stall_after)) {
      stalled_ = true;
    }
    const double ik_goal_bias = s.ik_goal_bias > 0 && stalled_ && !c_.incumbent.found()
                                    ? std::max(s.ik_goal_bias, s.stalled_ik_goal_bias)
                                    : s.ik_goal_bias;
    bool stop = false;
    if (ik_goal_bias > 0 && c_.rng.Bernoulli(ik_goal_bias)) {
      // While the sweep has goals left, it takes every other one of these iterations.
      if (sweep_.has_next() && forest_iterations_++ % 2 == 0) {
        sweep_.ConnectNext(&stop);
      } else {
        forest_.Step(stalled_, &stop);
      }
    } else {
      new_node = tree_.Expand(sel, &stop);
    }
    if (stop) {
      ++iteration;
      break;
    }
  }
  counters.iterations = iteration;

  // 5. The result.
  Finish(std::chrono::duration<double>(Clock::now() - t0).count());
  return std::move(c_.result);
}

void Search::Finish(double seconds) {
  PlanResult& result = c_.result;
  PlanCounters& counters = result.counters;
  const JistWorkspace& ws = c_.ws;
  counters.time_astar += refocus_time_;
  counters.time_tree = seconds - counters.time_astar;
  counters.time_total = seconds;
  counters.tree_size = ws.size();
  counters.configuration_checks = ws.collision.counters.configurations;
  counters.gripper_checks = ws.collision.counters.gripper_poses;
  counters.motion_checks = ws.collision.counters.motions;
  const Termination& term = c_.termination;
  if (c_.incumbent.found()) {
    result.status = PlanStatus::kSolved;
    result.path = std::move(c_.reported.path);
    result.cost = c_.reported.cost;
    result.goal_index = c_.reported.goal;
    result.time_to_first = result.history.front().time;
  } else if (term.Cancelled()) {
    result.status = PlanStatus::kCancelled;
  } else if (term.TimeUp()) {
    result.status = PlanStatus::kTimeout;
  } else {
    result.status = PlanStatus::kIterationLimit;
  }
  if (!result.solved()) {
    if (!heuristic_computed_) {
      result.message = "stopped before the search began";
    } else if (ws.heuristic.reached_start()) {
      result.message = "no goal configuration reached in time";
    } else {
      result.message = "no goal configuration reached; the end effector's roadmap search "
                       "found no way from the goals to the start";
    }
  }
}

}  // namespace jist::detail
