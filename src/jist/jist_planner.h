// JIST, the Jacobian Informed Search Tree (Kimmel et al. 2018, Algorithm 1), and its
// extensions beyond the paper (the direct sweep, the goal forest, shortcuts, re-targeting,
// refocusing):
//
//   result = SolveJist(problem, settings, termination, workspace, rng);
//
// An anytime tree of arm configurations grows from the start, guided by an MSMO A* over the
// end-effector roadmap (problem.roadmap) and steered by the Jacobian toward the poses it leads
// to. docs/jist.md describes the algorithm, each extension and every setting.
#pragma once

#include <vector>

#include "collision/collision_model.h"
#include "common/rng.h"
#include "jist/ee_heuristic.h"
#include "planning/path_retarget.h"
#include "planning/path_shortcut.h"
#include "planning/plan_result.h"
#include "planning/planner_info.h"
#include "planning/planning_problem.h"
#include "kinematics/steering.h"
#include "planning/termination.h"
#include "planning/weighted_sampler.h"

namespace jist {

/// Everything one search is told: the parameters of the algorithm and of its extensions.
/// `--set` reaches those declared in jist_planner.cc (`jist plan --help` lists them); the
/// others are fixed here.
struct JistSettings {
  int kappa = 0;                       ///< greedy target poses per node; 0: 2 ceil(log |V_ee|)
  double collision_resolution = 0.02;  ///< edge checks: largest joint change between checks (rad)
  /// Jacobian steering toward a target pose (a few roadmap edges away).
  SteeringSettings steering{.damping = 0.02,
                            .max_joint_step = 0.05,
                            .max_task_step = 0.03,
                            .rotation_scale = 0.15,
                            .position_tolerance = 0.001,
                            .rotation_tolerance = 0.01,
                            .max_steps = 40,
                            .min_progress = 0.01,
                            .limit_avoidance = 0.05};
  double random_duration_min = 0.1;    ///< fallback random controls: duration range (s)
  double random_duration_max = 0.5;
  double selection_power = 3;          ///< SearchSelection weight: (f_min / f)^power
  double uniform_selection = 0.1;      ///< probability of a uniform draw instead
  /// A node's weight is divided by (1 + failed expansions)^decay: a node in a dead end (a
  /// joint limit, a wall) gives way to others, and never reaches probability zero.
  double failure_decay = 0.0;
  bool branch_and_bound = true;
  /// A node whose expansions failed more than this many times keeps the collision-free
  /// part of an edge that collides part-way (RRT's extend) instead of dropping the edge (the
  /// paper's connect); -1: never.
  int truncate_after = 3;
  /// Probability per iteration of growing toward a goal configuration found by IK instead:
  /// the tree's nearest node (joint space) extends toward it as far as it is collision-free.
  double ik_goal_bias = 0.2;
  int ik_goal_pool = 8;      ///< IK goal configurations kept (one IK try per biased iteration)
  /// Once the pool is full, one more root per this many goal-forest iterations (0: never).
  int ik_goal_growth = 1000;
  double forest_step = 1.0;  ///< largest joint-space step (rad, Euclidean) of the goal forest
  /// Share of the forest's growth steps that steer a forest node's hand outward along R_ee
  /// (to a roadmap neighbour the A* reached farther from the goals: the heuristic's way in,
  /// walked backwards in the root's posture) instead of toward a random configuration, once
  /// the search has stalled.
  double forest_roadmap = 0.5;
  /// A search stalls when it has gone this many iterations without a solution: the tree's
  /// steering keeps an arm posture that does not reach the goals, so from then until a
  /// solution the goal forest (other postures), when there is one (ik_goal_bias > 0), takes
  /// stalled_ik_goal_bias of the iterations (at least ik_goal_bias) and grows along R_ee too
  /// (forest_roadmap).
  int stall_after = 1000;
  double stalled_ik_goal_bias = 0.5;
  /// A tree node whose straight edges toward the goal forest collided at their first waypoint
  /// this many times is no longer their source while one of the 16 nearest is fresher: the
  /// node nearest to a forest grown out of the clutter is often one pressed against it, and
  /// the same edges from it collide again and again (0: always the nearest).
  int connect_tries = 4;
  /// Share of the goal forest's IK tries seeded from a tree node (drawn as the tree draws the
  /// nodes it expands) instead of a random configuration: a root in the tree's arm posture,
  /// a short way from the tree, where the tree's own steering stalled short of the goal.
  double ik_seed_tree = 0.5;
  /// The forest's edges are checked at problem.solution_resolution as they grow (else at
  /// collision_resolution, and finely only when a graft of them ends in a solution): grown
  /// among the clutter near the goals, coarse-checked forest edges failed the fine check of
  /// nearly every graft of a stalled search, each failure one more branch lost.
  bool forest_fine = true;
  bool direct_connect = true;  ///< sweep the goals with straight edges from the root first
  /// Goals the sweep tries before the heuristic is computed (the nearest ones): a straight
  /// line that works is a first solution before the A* has begun.
  int direct_first = 8;
  /// Each new solution of the tree is also shortcut (random waypoint pairs joined straight
  /// when cheaper and free) and reported when that beats the best; the tree and its branch and
  /// bound go on with their own costs. attempts = 0: the paper's plain tree path.
  ShortcutSettings shortcut;
  /// Each new solution that ends in a grafted goal-forest branch is also re-targeted (the goal
  /// pose steered to again from waypoints still in the start's arm posture) and reported when
  /// that is cheaper; starts = 0: never.
  RetargetSettings retarget;
  /// Every this many iterations without a solution, when the goal forest has IK roots at
  /// some goals and none at others after refocus_tries tries each, the heuristic is computed
  /// again without the latter (and again when that set changes); 0: never.
  int refocus_after = 2000;
  int refocus_tries = 10;
  IkSettings ik{.restarts = 0};
  EeHeuristicSettings heuristic;
};

/// The settings for `--set name=value` overrides: defaults where a name is absent. Throws
/// InputError for a name that is not a setting and for a value outside its range.
JistSettings ParseJistSettings(const PlannerOptions& options);

/// What one JIST search keeps between iterations: the tree, its actions, the heuristic.
/// Reuse it across problems to avoid reallocating.
struct JistWorkspace {
  explicit JistWorkspace(const PlanningProblem& problem);

  CollisionWorkspace collision;
  EeHeuristic heuristic;

  enum class ActionKind : uint8_t { kPose, kRandom, kGoalConfiguration };
  struct Action {
    ActionKind kind;
    double h;     ///< heuristic of the pose it leads to (for the argmin)
    int target;   ///< kPose: heuristic vertex; kGoalConfiguration: tree node
  };
  enum class Candidates : uint8_t { kNone, kSome, kExhausted };

  // The tree, one entry per node (parents as indices, configurations and edge waypoints in
  // flat arrays).
  int n = 0;                      ///< joints
  int hull_dim = 0;
  std::vector<double> q;          ///< n per node
  std::vector<double> hull;       ///< stacked hull points (base frame) per node
  std::vector<int> parent;
  std::vector<double> g, h;
  std::vector<int> edge_begin, edge_count;  ///< waypoints of the edge from the parent
  std::vector<double> waypoints;            ///< n per waypoint
  std::vector<Candidates> candidates;
  std::vector<int> action_begin, action_count;
  std::vector<Action> actions;
  WeightedSampler selection;
  std::vector<int> goal_nodes;    ///< nodes at a goal (Q_goal)
  std::vector<int> goal_of_node;  ///< goal index per node, -1 if none
  std::vector<uint64_t> node_iteration;  ///< the iteration that added each node
  std::vector<int> failures;      ///< failed expansions per node
  /// Straight edges toward the goal forest that collided at once, per node.
  std::vector<int> connect_failures;
  /// The edge from the parent under the fine check of solutions (problem.solution_resolution):
  /// 0 not checked yet, 1 free, -1 colliding. Each edge is checked once, however many
  /// solutions pass through it.
  std::vector<int8_t> fine;
  /// For an edge copied from the goal forest, the forest node whose edge to its parent it is
  /// (the verdict of the fine check is shared with the forest's), else -1.
  std::vector<int> forest_edge;

  // Scratch, reused every iteration.
  std::vector<double> steer;      ///< waypoints of the edge being tried
  std::vector<int> chain;         ///< nodes of a path whose edges are to be checked
  /// TCP poses at the first steer_poses.size() of them, when the steering computed them.
  std::vector<Transform> steer_poses;
  VecX q_a, q_b, q_c;

  void Clear();
  int size() const { return static_cast<int>(parent.size()); }
  Eigen::Map<const VecX> Q(int node) const { return {q.data() + static_cast<size_t>(node) * n, n}; }
};

PlanResult SolveJist(const PlanningProblem& problem, const JistSettings& settings,
                     const Termination& termination, JistWorkspace& workspace, Rng& rng);

}  // namespace jist
