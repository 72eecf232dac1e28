#include "jist/jist_planner.h"

#include "jist/jist_search.h"

namespace jist {

JistWorkspace::JistWorkspace(const PlanningProblem& problem)
    : collision(*problem.collision), n(problem.robot->num_joints()) {
  q_a.resize(n);
  q_b.resize(n);
  q_c.resize(n);
}

void JistWorkspace::Clear() {
  q.clear();
  hull.clear();
  parent.clear();
  g.clear();
  h.clear();
  edge_begin.clear();
  edge_count.clear();
  waypoints.clear();
  candidates.clear();
  action_begin.clear();
  action_count.clear();
  actions.clear();
  selection = WeightedSampler();
  goal_nodes.clear();
  goal_of_node.clear();
  node_iteration.clear();
  failures.clear();
  connect_failures.clear();
  fine.clear();
  forest_edge.clear();
  chain.clear();
  steer.clear();
  steer_poses.clear();
}

PlanResult SolveJist(const PlanningProblem& problem, const JistSettings& settings,
                     const Termination& termination, JistWorkspace& workspace, Rng& rng) {
  return detail::Search(problem, settings, termination, workspace, rng).Run();
}

namespace {

using S = JistSettings;

// The `--set` names, in the order `jist plan --help` and docs/jist.md list them.
const SettingsSchema<JistSettings>& Schema() {
  static const SettingsSchema<JistSettings> schema("jist", {
      {"kappa", &S::kappa, 0, 1000, "greedy target poses per node; 0: 2 ceil(ln |V_ee|)"},
      {"resolution", &S::collision_resolution, 1e-4, 0.5,
       "tree edges: largest joint change between checked configurations (rad)"},
      {"steer_steps", Member(&S::steering, &SteeringSettings::max_steps), 1, 10000,
       "step limit of one Jacobian steering"},
      {"joint_step", Member(&S::steering, &SteeringSettings::max_joint_step), 1e-4, 1,
       "largest joint change per steering step and per waypoint of straight edges (rad)"},
      {"selection_power", &S::selection_power, 0, 20,
       "exponent of the SearchSelection weight (f_ref / f)^p"},
      {"uniform_selection", &S::uniform_selection, 0, 1,
       "probability of a uniform node draw instead"},
      {"failure_decay", &S::failure_decay, 0, 10,
       "a node's weight is divided by (1 + failed expansions)^d"},
      {"limit_avoidance", Member(&S::steering, &SteeringSettings::limit_avoidance), 0, 10,
       "gain of the null-space pull away from joint limits while steering"},
      {"bab", &S::branch_and_bound, "branch and bound against the best solution"},
      {"truncate_after", &S::truncate_after, -1, 1e6,
       "failed expansions after which a colliding edge keeps its free prefix; -1: never"},
      {"ik_goal_bias", &S::ik_goal_bias, 0, 1,
       "share of iterations for the goal forest and the direct sweep; 0: neither"},
      {"ik_goal_pool", &S::ik_goal_pool, 1, 10000,
       "IK roots of the goal forest kept (grown further by ik_goal_growth)"},
      {"ik_goal_growth", &S::ik_goal_growth, 0, 1e9,
       "forest iterations per extra root once the pool is full; 0: never"},
      {"forest_step", &S::forest_step, 1e-3, 100,
       "largest step of a forest extension (rad, Euclidean)"},
      {"forest_roadmap", &S::forest_roadmap, 0, 1,
       "share of the forest's growth steps along R_ee, once stalled"},
      {"stall_after", &S::stall_after, 0, 1e9,
       "iterations without a solution after which the search counts as stalled"},
      {"stalled_ik_goal_bias", &S::stalled_ik_goal_bias, 0, 1,
       "the forest's share of the iterations while stalled"},
      {"connect_tries", &S::connect_tries, 0, 1e9,
       "immediate connection failures before a node gives way to a neighbour; 0: always the "
       "nearest"},
      {"ik_seed_tree", &S::ik_seed_tree, 0, 1,
       "share of the forest's IK tries seeded from a tree node"},
      {"forest_fine", &S::forest_fine,
       "check forest edges at the solution resolution as they grow"},
      {"direct_connect", &S::direct_connect, "the direct sweep of straight edges to IK goals"},
      {"direct_first", &S::direct_first, 0, 1e6, "goals the sweep tries before the A*"},
      {"shortcut", Member(&S::shortcut, &ShortcutSettings::attempts), 0, 1e6,
       "shortcut attempts on each new solution; 0: none"},
      {"retarget", Member(&S::retarget, &RetargetSettings::starts), 0, 100000,
       "waypoints a solution ending in a grafted forest branch is re-targeted from; 0: none"},
      {"refocus", &S::refocus_after, 0, 1e9,
       "iterations without a solution between refocus checks; 0: never"},
      {"refocus_tries", &S::refocus_tries, 1, 1e6,
       "IK tries at a goal without a root before refocusing leaves it out"},
      {"astar_stride", Member(&S::heuristic, &EeHeuristicSettings::check_stride), 1, 1000,
       "the A* checks every k-th pose along a roadmap edge; 1: every pose, the paper's"},
  });
  return schema;
}

}  // namespace

JistSettings ParseJistSettings(const PlannerOptions& options) { return Schema().Parse(options); }

PlannerInfo JistPlannerInfo() {
  PlannerInfo info;
  info.name = "jist";
  info.description =
      "Jacobian Informed Search Tree (Kimmel et al. 2018): MSMO A* over the end-effector "
      "roadmap guides a Jacobian-steered anytime tree; beyond the paper, a direct sweep of "
      "straight edges to IK goals and a goal forest (ik_goal_bias=0 is the paper's JIST)";
  info.needs_roadmap = true;
  Schema().Describe(&info);
  info.solve = [](const PlanningProblem& problem, const PlannerOptions& options,
                  const Termination& termination, Rng& rng) {
    const JistSettings settings = ParseJistSettings(options);
    JistWorkspace workspace(problem);
    return SolveJist(problem, settings, termination, workspace, rng);
  };
  return info;
}

}  // namespace jist
