// JIST's heuristic (Section IV-A, "online computation of distances to goal poses"): the goal
// poses and the start pose are attached to R_ee, a multi-start, multi-objective A* runs from
// every goal toward the start, checking only the free-flying end effector (and a held object)
// for collision, and its closed list with g2 values becomes a discrete navigation function:
// h(e) for a pose e is g2 of the nearest closed vertex plus the DISP to it.
#pragma once

#include <cstdint>
#include <vector>

#include "collision/collision_model.h"
#include "jist/ee_roadmap.h"
#include "planning/planning_problem.h"
#include "planning/kdtree.h"
#include "planning/msmo_astar.h"

namespace jist {

struct EeHeuristicSettings {
  int attach_neighbours = 0;  ///< roadmap vertices each goal and the start join; 0: ceil(log|V|)
  uint64_t max_expansions = std::numeric_limits<uint64_t>::max();
  /// Each goal also gets a corridor of poses backed off along its approach direction (the way
  /// the end effector enters: out of a bin, up from a table), joined in a chain and to the
  /// roadmap. R_ee is sampled without the scene and is sparse in narrow places like a bin;
  /// the corridor gives the search the free way in that a grasp's approach implies.
  int approach_steps = 8;
  double approach_step = 0.04;  ///< m between corridor poses
  /// The search checks every `check_stride`-th pose along an edge (the end always) and counts
  /// each colliding one for the poses it stands for: f1 is a guide for the tree, not a
  /// verdict. A stride of 2 halves the free-flying checks, which are most of the A*'s time,
  /// but changes the guide, and a coarser guide can lead the tree worse through a narrow
  /// passage such as a shelf; hence 1, every pose, the paper's.
  int check_stride = 1;
};

/// Per-problem search state; reusable for the next problem with the same roadmap.
class EeHeuristic {
 public:
  /// Attaches goals and start, runs the MSMO A*, indexes the closed list. Requires
  /// problem.roadmap. Free-flying checks use ws (and count there). With `goals` (one flag per
  /// problem goal, at least one set), the search starts from those goals only: h then guides
  /// toward them, and the others are not vertices the tree is steered to.
  void Compute(const PlanningProblem& problem, CollisionWorkspace& ws,
               const EeHeuristicSettings& settings, const std::vector<char>* goals = nullptr);

  // Vertex ids: [0, V) roadmap, [V, V + G) the goals, V + G the start, then the goals'
  // approach corridors.
  int num_vertices() const { return V_ + static_cast<int>(extra_pose_.size()); }
  int num_roadmap_vertices() const { return V_; }
  int goal_vertex(int g) const { return V_ + g; }
  int start_vertex() const { return V_ + G_; }
  bool is_goal(int v) const { return v >= V_ && v < V_ + G_; }
  /// The goals the search started from (all of them unless Compute was given a subset).
  const std::vector<int>& source_goals() const { return source_goals_; }
  int goal_index(int v) const { return v - V_; }

  bool closed(int v) const { return astar_.closed[v] != 0; }
  double g2(int v) const { return astar_.g2[v]; }
  int f1(int v) const { return astar_.f1[v]; }
  /// The next vertex toward the goals along the search tree (-1 at a goal).
  int predecessor(int v) const { return astar_.parent[v]; }
  const std::vector<int>& closed_list() const { return astar_.closed_order; }

  /// Stacked hull points (base frame) and the TCP pose (world) of vertex v.
  const double* hull(int v) const;
  Transform pose_world(int v) const;

  /// h at a pose given by its stacked hull points in the base frame: over the few nearest
  /// closed vertices, the least g2 + DISP. `nearest` gets the nearest closed vertex.
  double Value(const double* hull_base, int* nearest = nullptr) const;

  /// Calls f(w) for each neighbour w of v in the attached graph.
  template <class F>
  void ForEachNeighbour(int v, F&& f) const {
    if (v < V_) {
      for (int e = roadmap_->edge_begin(v); e < roadmap_->edge_end(v); ++e) f(roadmap_->edge_target(e));
    }
    for (int l : out_links_[v]) f(links_[l].to);
  }

  bool reached_start() const { return result_.reached; }
  int start_collisions() const { return result_.target_f1; }  ///< f1 at the start
  uint64_t expansions() const { return result_.expansions; }
  const EeRoadmap& roadmap() const { return *roadmap_; }
  const Transform& X_WB() const { return X_WB_; }

 private:
  // An edge joining a goal or the start to the roadmap (both directions are stored).
  struct Link {
    int from, to;
    double cost;  // DISP summed along its poses; < 0 until LinkCost computes it
    int steps;
  };
  class Graph;

  Transform pose(int v) const;  // base frame
  double LinkCost(int l);

  const EeRoadmap* roadmap_ = nullptr;
  Eigen::Matrix3Xd hull_T_;  // the problem's hull points, TCP frame
  Transform X_WB_ = Transform::Identity();
  int V_ = 0, G_ = 0, dim_ = 0;
  std::vector<double> extra_hull_;                // (G + 1) * dim: goals, then the start
  std::vector<Transform> extra_pose_;             // base frame
  std::vector<Link> links_;
  std::vector<std::vector<int>> out_links_;       // per vertex: link ids leaving it
  std::vector<int> collisions_;                   // per roadmap edge, then per link: -1 unknown
  AStarWorkspace astar_;
  AStarResult result_;
  KdTree<BlockMaxMetric> closed_index_{3};
  std::vector<int> closed_ids_;
  std::vector<int> source_goals_;
};

}  // namespace jist
