#include "jist/solution_polish.h"

#include <utility>

namespace jist::detail {

SolutionPolisher::SolutionPolisher(SearchContext& context)
    : c_(context), retarget_settings_(context.settings.retarget),
      shortcut_rng_(context.rng.Next()) {
  retarget_settings_.steering = context.settings.steering;
  retarget_settings_.steering.max_steps = context.settings.retarget.max_steps;
}

bool SolutionPolisher::Wanted(bool grafted) const {
  return (grafted && c_.settings.retarget.starts > 0) || c_.settings.shortcut.attempts > 0;
}

void SolutionPolisher::Polish(std::vector<VecX> path, int goal, double cost, bool grafted) {
  const JistSettings& s = c_.settings;
  const Termination& term = c_.termination;
  auto report = [&](double reported, bool keep_candidate) {
    if (keep_candidate) {
      c_.incumbent.path = candidate_;
    } else {
      std::swap(c_.incumbent.path, candidate_);
    }
    c_.Reported(reported, goal);
  };
  candidate_ = std::move(path);
  // Re-targeting first: a path that swings the arm into another posture is not worth
  // shortcutting when the same goal pose is reached in the start's.
  if (grafted && s.retarget.starts > 0 && !term.TimeUp() && !term.Cancelled()) {
    ++c_.result.counters.retargets;
    const double r = RetargetPath(c_.problem, c_.ws.collision, retarget_settings_, goal, cost,
                                  candidate_, retarget_);
    if (r < cost) {
      ++c_.result.counters.retargeted;
      if (r < c_.incumbent.cost) report(r, s.shortcut.attempts > 0);
    }
  }
  if (s.shortcut.attempts > 0) {
    // Each shortening is reported as it lands: the path after the first few attempts holds
    // most of the gain, and the fine checks of all of them take a while.
    const double r = ShortcutPath(
        c_.problem, c_.ws.collision, s.shortcut, shortcut_rng_, candidate_, shortcut_,
        [&term] { return term.TimeUp() || term.Cancelled(); },
        [&](double shorter) {
          if (shorter < c_.incumbent.cost) report(shorter, true);
        });
    ++c_.result.counters.shortcuts;
    if (r < c_.incumbent.cost) report(r, false);
  }
}

}  // namespace jist::detail
