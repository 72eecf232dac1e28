// The polishing of each new solution of JIST's tree: re-targeting, for a solution that ends in
// a grafted goal-forest branch, then shortcuts. What they find is reported, never grown from,
// and the shortcuts draw from a random stream of their own, so the tree grows the same with or
// without them. Not API.
#pragma once

#include <vector>

#include "common/rng.h"
#include "jist/search_context.h"
#include "planning/path_retarget.h"
#include "planning/path_shortcut.h"

namespace jist::detail {

class SolutionPolisher {
 public:
  // Takes the shortcuts' stream from the search's own at once, before anything else draws.
  explicit SolutionPolisher(SearchContext& context);

  // Whether a new solution gets polished at all (`grafted`: it ends in a grafted branch).
  bool Wanted(bool grafted) const;
  // Polishes the tree's new solution `path` (to goal `goal`, at cost `cost`) and reports each
  // cheaper version as it lands.
  void Polish(std::vector<VecX> path, int goal, double cost, bool grafted);

 private:
  SearchContext& c_;
  RetargetSettings retarget_settings_;  // the tree's steering, with room for a whole approach
  RetargetWorkspace retarget_;
  ShortcutWorkspace shortcut_;
  Rng shortcut_rng_;
  std::vector<VecX> candidate_;
};

}  // namespace jist::detail
