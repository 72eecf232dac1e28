// JIST's direct sweep: each goal once, nearest (DISP from the start) first, IK seeded at the
// start and the straight joint-space edge from the root to the configuration found. On an open
// table that line is the cheapest way to a goal, which the tree's steering, aiming at the goal
// pose rather than at the cheapest goal configuration, does not find. Not API.
#pragma once

#include <cstddef>
#include <vector>

#include "jist/search_context.h"
#include "jist/search_tree.h"

namespace jist::detail {

class DirectSweep {
 public:
  DirectSweep(SearchContext& context, SearchTree& tree);

  // Whether the settings sweep at all (direct_connect, and ik_goal_bias > 0).
  bool enabled() const;
  // Orders the goals for the sweep, when it is enabled.
  void OrderGoals();
  bool has_next() const { return next_ < order_.size(); }
  // The next goal's straight edge from the root; the node added or -1. Sets *stop when the
  // search should end.
  int ConnectNext(bool* stop);
  // Starts the sweep over after its first goals, tried before the A*: their turns pass without
  // redoing them (their verdict cannot change), so the search after such an early sweep makes
  // the same draws, and grows the same tree, as one without it.
  void StartOver();

 private:
  SearchContext& c_;
  SearchTree& tree_;
  std::vector<int> order_;  // goal indices, nearest first
  size_t next_ = 0;
  size_t known_ = 0;  // goals tried before the A*
};

}  // namespace jist::detail
