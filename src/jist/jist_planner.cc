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

JistSettings ParseJistSettings(const PlannerOptions& options) {
  JistSettings s;
  OptionReader r(options, "jist");
  s.kappa = r.Integer("kappa", s.kappa, 0, 1000);
  s.collision_resolution = r.Number("resolution", s.collision_resolution, 1e-4, 0.5);
  s.steering.max_steps = r.Integer("steer_steps", s.steering.max_steps, 1, 10000);
  s.steering.max_joint_step = r.Number("joint_step", s.steering.max_joint_step, 1e-4, 1.0);
  s.selection_power = r.Number("selection_power", s.selection_power, 0, 20);
  s.uniform_selection = r.Number("uniform_selection", s.uniform_selection, 0, 1);
  s.failure_decay = r.Number("failure_decay", s.failure_decay, 0, 10);
  s.steering.limit_avoidance = r.Number("limit_avoidance", s.steering.limit_avoidance, 0, 10);
  s.branch_and_bound = r.Flag("bab", s.branch_and_bound);
  s.truncate_after = r.Integer("truncate_after", s.truncate_after, -1, 1000000);
  s.ik_goal_bias = r.Number("ik_goal_bias", s.ik_goal_bias, 0, 1);
  s.ik_goal_pool = r.Integer("ik_goal_pool", s.ik_goal_pool, 1, 10000);
  s.ik_goal_growth = r.Integer("ik_goal_growth", s.ik_goal_growth, 0, 1000000000);
  s.forest_step = r.Number("forest_step", s.forest_step, 1e-3, 100);
  s.forest_roadmap = r.Number("forest_roadmap", s.forest_roadmap, 0, 1);
  s.stall_after = r.Integer("stall_after", s.stall_after, 0, 1000000000);
  s.stalled_ik_goal_bias = r.Number("stalled_ik_goal_bias", s.stalled_ik_goal_bias, 0, 1);
  s.ik_seed_tree = r.Number("ik_seed_tree", s.ik_seed_tree, 0, 1);
  s.forest_fine = r.Flag("forest_fine", s.forest_fine);
  s.connect_tries = r.Integer("connect_tries", s.connect_tries, 0, 1000000000);
  s.direct_connect = r.Flag("direct_connect", s.direct_connect);
  s.direct_first = r.Integer("direct_first", s.direct_first, 0, 1000000);
  s.shortcut.attempts = r.Integer("shortcut", s.shortcut.attempts, 0, 1000000);
  s.retarget.starts = r.Integer("retarget", s.retarget.starts, 0, 100000);
  s.refocus_after = r.Integer("refocus", s.refocus_after, 0, 1000000000);
  s.refocus_tries = r.Integer("refocus_tries", s.refocus_tries, 1, 1000000);
  s.heuristic.check_stride = r.Integer("astar_stride", s.heuristic.check_stride, 1, 1000);
  r.Finish();
  return s;
}

PlannerInfo JistPlannerInfo() {
  PlannerInfo info;
  info.name = "jist";
  info.description =
      "Jacobian Informed Search Tree (Kimmel et al. 2018): MSMO A* over the end-effector "
      "roadmap guides a Jacobian-steered anytime tree. Settings: kappa=0 (2 ceil(log|V_ee|)), "
      "resolution=0.02, steer_steps=40, joint_step=0.05, selection_power=3, "
      "uniform_selection=0.1, failure_decay=0, limit_avoidance=0.05, truncate_after=3, bab=true, "
      "ik_goal_bias=0.2 (share of iterations spent on RRT-Connect with a forest rooted at IK "
      "goal configurations, after a sweep of straight edges from the start to IK goals; 0 is the "
      "paper's JIST), ik_goal_pool=8, ik_goal_growth=1000 (goal-forest iterations per extra "
      "IK root once the pool is full; 0: never), forest_step=1.0, forest_roadmap=0.5 (share of "
      "the forest's growth steps that steer its hand outward along the A*'s roadmap instead of "
      "toward a random configuration, once the search stalled: stall_after=1000 iterations "
      "without a solution), stalled_ik_goal_bias=0.5 (the forest's share of the iterations "
      "then, until a solution), connect_tries=4 (straight edges toward the forest that may "
      "collide at once from a tree node before one of its 16 nearest neighbours is tried "
      "instead; 0: always the nearest), ik_seed_tree=0.5 (share of the forest's IK tries "
      "seeded from a tree node instead of a random configuration), forest_fine=true (the "
      "forest's edges checked at the solutions' resolution as they grow), "
      "direct_connect=true (that sweep), direct_first=8 (goals it "
      "tries before the heuristic's A*), astar_stride=1 (the A* checks every k-th pose along a roadmap edge; "
      "1: every pose, the paper's), "
      "shortcut=100 (shortcut attempts on each new solution; 0: none, as in the paper), "
      "retarget=16 (waypoints a solution ending in a grafted forest branch steers to its goal "
      "pose again from; 0: none), refocus=2000 (iterations without a solution after which the "
      "heuristic is computed again without the goals IK found no root at in refocus_tries=10 "
      "tries while others have roots; 0: never)";
  info.needs_roadmap = true;
  info.solve = [](const PlanningProblem& problem, const PlannerOptions& options,
                  const Termination& termination, Rng& rng) {
    const JistSettings settings = ParseJistSettings(options);
    JistWorkspace workspace(problem);
    return SolveJist(problem, settings, termination, workspace, rng);
  };
  return info;
}

}  // namespace jist
