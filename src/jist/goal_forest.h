// JIST's goal forest: a forest in joint space rooted at goal configurations found by IK (other
// arm postures at the goals than the one the tree's Jacobian steering keeps), grown toward
// random configurations or, once the search has stalled, along R_ee out of the clutter, and
// met by the tree in RRT-Connect steps; a connection grafts the forest branch, down to its
// root, onto the tree. Not API.
#pragma once

#include <cstdint>
#include <vector>

#include "jist/search_context.h"
#include "jist/search_tree.h"
#include "planning/kdtree.h"

namespace jist::detail {

class GoalForest {
 public:
  GoalForest(SearchContext& context, SearchTree& tree, ForestEdgeVerdicts& verdicts);

  // One step of RRT-Connect between the tree and the forest, after an IK try for a new root
  // while the pool wants one; returns the last node added to the tree or -1. `stalled`: the
  // search has gone without a solution for long, and the forest also grows along R_ee. Sets
  // *stop when the search should end.
  int Step(bool stalled, bool* stop);

  // The parts of a step.
  //
  // One try of IK at a random goal pose from a random configuration, or from a tree node
  // (ik_seed_tree); a collision-free result whose follow-up is free becomes a root, whose
  // index is returned (else -1).
  int TryIkRoot();
  // Adds a root at q, a goal configuration; returns its index.
  int AddRoot(const Eigen::Ref<const VecX>& q);
  // Extends the forest's nearest node toward a random configuration by up to forest_step, as
  // far as the motion is free; the new forest node or -1.
  int GrowTowardRandom();
  // Steers a random forest node's hand to a neighbour of its nearest R_ee vertex that lies
  // farther from the goals (the A*'s way to the goals, walked backwards), and extends the
  // node toward the configuration reached; the new forest node or -1. Needs the heuristic.
  int GrowAlongRoadmap();
  // Whether the way from forest node f to its root has an edge known to collide: such a
  // branch is neither grafted nor grown again.
  bool Blocked(int f);
  // The tree node a straight edge toward the forest node at q starts from: the nearest one,
  // unless connect_tries edges from it collided at once; then the nearest of the 16 nearest
  // that has not, else the one of them with the fewest such failures.
  int ConnectionSource(const Eigen::Ref<const VecX>& q);

  int size() const { return static_cast<int>(parent_.size()); }
  int parent(int f) const { return parent_[f]; }  // -1 for a root
  Eigen::Map<const VecX> configuration(int f) const { return {nodes_.point(f), ws_.n}; }
  // The forest's IK roots found, and IK tries made, per goal (refocusing reads them).
  const std::vector<int>& roots_at_goal() const { return roots_at_goal_; }
  const std::vector<int>& tries_at_goal() const { return tries_at_goal_; }

 private:
  // The forest's edge from node `from` toward ws.q_c: the straight line as far as it is free
  // (at least two of the tree's coarse steps); the new forest node or -1.
  int Extend(int from);
  // The forest's edges are checked at the fine resolution of solutions (forest_fine): grown
  // near the goals, among the clutter, they are the edges that graze something.
  double Resolution() const;
  void RandomConfigurationInto(VecX& q);
  Eigen::Map<const VecX> Q(int f) const { return configuration(f); }

  SearchContext& c_;
  const PlanningProblem& p_;
  const JistSettings& s_;
  JistWorkspace& ws_;
  Rng& rng_;
  SearchTree& tree_;
  // n values and a parent per node, roots first-come.
  KdTree<EuclideanMetric> nodes_{1};
  std::vector<int> parent_;
  // The fine check's verdict per forest edge, shared with the tree's grafted copies.
  ForestEdgeVerdicts& verdicts_;
  std::vector<uint8_t> blocked_;  // 1: the way to the root has a colliding edge
  std::vector<int> walk_;         // scratch of Blocked
  int roots_ = 0;
  std::vector<int> roots_at_goal_;
  std::vector<int> tries_at_goal_;
  uint64_t steps_ = 0;  // calls of Step
  // The tree's configurations for the connection's nearest-node queries, brought up to date
  // when queried.
  KdTree<EuclideanMetric> tree_index_{1};
  std::vector<double> hull_;  // a forest node's hull points (base frame), for R_ee
};

}  // namespace jist::detail
