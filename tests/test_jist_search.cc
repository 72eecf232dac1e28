// The mechanisms of JIST's search, each on a situation built by hand from the search's parts
// (src/jist/search_tree.h, goal_forest.h, jist_search.h): what a graft brings onto the tree,
// how the fine check's verdict is kept per edge and shared with the forest, where a connection
// starts, how IK roots are seeded, how the forest's edges are checked as they grow, which goals
// refocusing keeps, and the forest's share of the iterations once a search stalls. Each holds
// whatever the draws; the seeds only fix them.
#include <algorithm>
#include <cmath>
#include <vector>

#include <gtest/gtest.h>

#include "collision/checks.h"
#include "common/pose.h"
#include "jist/goal_forest.h"
#include "jist/jist_planner.h"
#include "jist/jist_search.h"
#include "jist/search_context.h"
#include "jist/search_tree.h"
#include "kinematics/disp.h"
#include "kinematics/forward.h"
#include "kinematics/steering.h"
#include "planning/path_tools.h"
#include "support/jist_setup.h"
#include "support/test_support.h"

namespace jist {
namespace {

using testing::MakeSetup;
using testing::TestProblem;

// The parts of one search, wired as SolveJist wires them, for a situation built by hand.
struct Parts {
  Parts(const PlanningProblem& problem, const JistSettings& s, uint64_t seed)
      : settings(s), ws(problem), rng(seed), context(problem, settings, termination, ws, rng),
        tree(context, verdicts), forest(context, tree, verdicts) {
    tree.AddRoot();
  }

  const JistSettings settings;
  const Termination termination;
  JistWorkspace ws;
  Rng rng;
  detail::SearchContext context;
  detail::ForestEdgeVerdicts verdicts;
  detail::SearchTree tree;
  detail::GoalForest forest;
};

// Adds a tree node at q by a straight edge from node `from`, unchecked; returns the node.
int AddTreeNode(Parts& parts, int from, const VecX& q, detail::EdgeOrigin origin = {}) {
  EXPECT_TRUE(parts.tree.StraightEdge(parts.ws.Q(from), q));
  const double g = parts.ws.g[from] + parts.tree.EdgeCostAndEnd(from);
  bool stop = false;
  return parts.tree.AddEdgeNode(from, g, &stop, origin);
}

// The problem with a single goal, the TCP pose of q, and the paper's goal test.
PlanningProblem WithGoalAt(const PlanningProblem& problem, const VecX& q) {
  PlanningProblem p = problem;
  Workspace kin(*p.robot);
  p.goals = {TcpPoseAt(*p.robot, kin, q)};
  p.follow_ups.clear();
  return p;
}

// A random collision-free configuration that the start reaches in a straight line passing
// every check a tree edge gets (coarse, end first, and the fine check of solutions).
VecX StraightlyReachable(const PlanningProblem& p, uint64_t seed) {
  Parts parts(p, JistSettings{}, 1);
  Rng rng(seed);
  CollisionWorkspace cws(*p.collision);
  for (int attempt = 0; attempt < 1000; ++attempt) {
    const VecX q = p.q_start + 0.6 * (RandomConfiguration(*p.robot, rng) - p.q_start);
    if (!ConfigurationFree(*p.collision, cws, q)) continue;
    if (!parts.tree.StraightEdge(p.q_start, q)) continue;
    const int waypoints = static_cast<int>(parts.ws.steer.size()) / parts.ws.n;
    if (parts.tree.FreePrefix(0) == waypoints && parts.tree.EdgeFree(0) &&
        parts.tree.EdgeFreeFine(0)) {
      return q;
    }
  }
  ADD_FAILURE() << "no configuration in a free straight line from the start";
  return p.q_start;
}

class JistGraft : public testing::MujocoTest {};

// A forest root the tree reaches in a free straight line: the forest step connects to it (its
// growth is kept from succeeding) and grafts it, and the tree's new node is that very root, a
// solution whose path is the straight line, found without any IK.
TEST_F(JistGraft, AConnectedRootBecomesTheTreesSolution) {
  TestProblem s = MakeSetup("iiwa14", "reflex", "table", 1);
  const VecX root = StraightlyReachable(s.planning, 3);
  const PlanningProblem p = WithGoalAt(s.planning, root);
  JistSettings settings;
  settings.ik_goal_pool = 1;      // the given root fills it
  settings.forest_step = 1e-9;    // no growth: the step connects to the root
  settings.shortcut.attempts = 0;
  settings.retarget.starts = 0;
  Parts parts(p, settings, 1);
  parts.forest.AddRoot(root);
  bool stop = false;
  parts.forest.Step(false, &stop);
  const detail::Incumbent& best = parts.context.incumbent;
  ASSERT_TRUE(best.found());
  EXPECT_EQ(parts.ws.size(), 2);
  EXPECT_EQ(best.tree_node, 1);
  EXPECT_LT((parts.ws.Q(1) - root).norm(), 1e-12);
  EXPECT_EQ(parts.ws.goal_of_node[1], 0);
  EXPECT_EQ(parts.ws.fine[1], 1);  // the connection passed the fine check before the graft
  EXPECT_EQ(parts.context.result.counters.ik_attempts, 0u);
  ASSERT_GE(best.path.size(), 2u);
  EXPECT_EQ(best.path.front(), p.q_start);
  EXPECT_LT((best.path.back() - root).norm(), 1e-12);
  const VecX d = root - p.q_start;
  for (const VecX& q : best.path) {
    const double t = (q - p.q_start).dot(d) / d.squaredNorm();
    EXPECT_LT((q - (p.q_start + t * d)).norm(), 1e-9);
  }
}

// Whatever the forest grows and the tree connects to, a graft copies the forest branch: each
// tree node whose edge copies forest edge f (f -> its parent) sits at that parent's
// configuration, and the copies end at a root.
TEST_F(JistGraft, AGraftCopiesTheForestBranchDownToItsRoot) {
  TestProblem s = MakeSetup("iiwa14", "reflex", "table", 1);
  const VecX root = StraightlyReachable(s.planning, 3);
  const PlanningProblem p = WithGoalAt(s.planning, root);
  JistSettings settings;
  settings.ik_goal_pool = 1;
  settings.shortcut.attempts = 0;
  settings.retarget.starts = 0;
  settings.branch_and_bound = false;  // every graft is added whole
  Parts parts(p, settings, 2);
  parts.forest.AddRoot(root);
  bool stop = false;
  int copies = 0;
  for (int step = 0; step < 300; ++step) parts.forest.Step(false, &stop);
  for (int v = 0; v < parts.ws.size(); ++v) copies += parts.ws.forest_edge[v] >= 0;
  ASSERT_GT(copies, 0);
  for (int v = 0; v < parts.ws.size(); ++v) {
    const int f = parts.ws.forest_edge[v];
    if (f < 0) continue;
    const int up = parts.forest.parent(f);
    ASSERT_GE(up, 0);
    EXPECT_LT((parts.ws.Q(v) - parts.forest.configuration(up)).norm(), 1e-12) << "tree node " << v;
    if (parts.forest.parent(up) < 0) {
      EXPECT_GE(parts.ws.goal_of_node[v], 0) << "tree node " << v;
    }
  }
}

class JistFineCheck : public testing::MujocoTest {};

// The fine check of solutions keeps its verdict per edge and shares it with the forest edge a
// grafted tree edge copies. A solution through a copy of a forest edge known to collide is
// rejected without a check, through one known to be free accepted without one; an unchecked
// copy is checked, and its verdict goes back to the forest's edge.
TEST_F(JistFineCheck, TheVerdictOfAnEdgeIsKeptAndSharedWithTheForestEdgeItCopies) {
  TestProblem s = MakeSetup("iiwa14", "reflex", "table", 1);
  const VecX q = StraightlyReachable(s.planning, 3);
  const PlanningProblem p = WithGoalAt(s.planning, q);
  JistSettings unpolished;  // polishing checks motions of its own
  unpolished.shortcut.attempts = 0;
  unpolished.retarget.starts = 0;
  for (const int8_t verdict : {int8_t{-1}, int8_t{1}, int8_t{0}}) {
    Parts parts(p, unpolished, 1);
    parts.verdicts = {1, verdict};  // of a forest of two nodes: the tree's edge copies 1 -> 0
    const uint64_t motions = parts.ws.collision.counters.motions;
    const int node = AddTreeNode(parts, 0, q, {.grafted = true, .forest_edge = 1});
    ASSERT_EQ(parts.ws.goal_of_node[node], 0);
    const detail::Incumbent& best = parts.context.incumbent;
    if (verdict < 0) {
      EXPECT_FALSE(best.found());
      EXPECT_EQ(parts.context.result.counters.rejected_solutions, 1u);
      EXPECT_EQ(parts.ws.fine[node], -1);
    } else {
      EXPECT_TRUE(best.found());
      EXPECT_EQ(parts.ws.fine[node], 1);
      EXPECT_EQ(parts.verdicts[1], 1);
    }
    if (verdict == 0) {
      EXPECT_GT(parts.ws.collision.counters.motions, motions);
    } else {
      EXPECT_EQ(parts.ws.collision.counters.motions, motions);
    }
  }
}

// An edge that fails the fine check of solutions leaves the nodes below it undrawable: a goal
// node reached through a configuration in collision is rejected, its edge's verdict is kept,
// and the selection never draws it; the node above, on a free edge, stays drawable.
TEST_F(JistFineCheck, NodesBelowAnEdgeThatFailsItAreNeverDrawnAgain) {
  TestProblem s = MakeSetup("iiwa14", "reflex", "table", 1);
  const VecX free = StraightlyReachable(s.planning, 3);
  CollisionWorkspace cws(*s.planning.collision);
  Rng rng(5);
  VecX colliding;
  do {
    colliding = RandomConfiguration(*s.planning.robot, rng);
  } while (ConfigurationFree(*s.planning.collision, cws, colliding));
  const PlanningProblem p = WithGoalAt(s.planning, colliding);
  Parts parts(p, JistSettings{}, 1);
  const int above = AddTreeNode(parts, 0, free);
  const int below = AddTreeNode(parts, above, colliding);
  ASSERT_EQ(parts.ws.goal_of_node[below], 0);
  EXPECT_FALSE(parts.context.incumbent.found());
  EXPECT_EQ(parts.context.result.counters.rejected_solutions, 1u);
  EXPECT_EQ(parts.ws.fine[below], -1);
  EXPECT_EQ(parts.ws.selection.weight(below), 0.0);
  EXPECT_EQ(parts.ws.fine[above], 0);  // not needed yet: the edge below failed first
  EXPECT_GT(parts.ws.selection.weight(above), 0.0);
  for (int draw = 0; draw < 200; ++draw) EXPECT_NE(parts.tree.SelectNext(-1), below);
}

class JistGoalForest : public testing::MujocoTest {};

// A forest edge whose fine check failed blocks its branch: the nodes below it are neither grown
// from nor connected to, and every graft avoids them; the rest of the forest is not blocked.
TEST_F(JistGoalForest, ABranchThatFailedTheFineCheckIsNeitherGrownNorGrafted) {
  TestProblem s = MakeSetup("iiwa14", "reflex", "table", 1);
  const VecX root = StraightlyReachable(s.planning, 3);
  const PlanningProblem p = WithGoalAt(s.planning, root);
  JistSettings settings;
  settings.ik_goal_pool = 1;
  settings.branch_and_bound = false;
  Parts parts(p, settings, 4);
  parts.forest.AddRoot(root);
  for (int i = 0; i < 400 && parts.forest.size() < 12; ++i) parts.forest.GrowTowardRandom();
  ASSERT_GE(parts.forest.size(), 3);
  const int failed = 1;  // the first grown node: its edge to the root
  parts.verdicts[failed] = -1;
  auto below = [&](int f) {
    for (int v = f; v >= 0; v = parts.forest.parent(v)) {
      if (v == failed) return true;
    }
    return false;
  };
  for (int f = 0; f < parts.forest.size(); ++f) EXPECT_EQ(parts.forest.Blocked(f), below(f)) << f;
  const int before = parts.forest.size();
  for (int i = 0; i < 200; ++i) parts.forest.GrowTowardRandom();
  for (int f = before; f < parts.forest.size(); ++f) EXPECT_FALSE(below(f)) << f;
  bool stop = false;
  for (int i = 0; i < 200; ++i) parts.forest.Step(false, &stop);
  for (int v = 0; v < parts.ws.size(); ++v) {
    const int f = parts.ws.forest_edge[v];
    if (f >= 0) {
      EXPECT_FALSE(below(f)) << "tree node " << v;
    }
  }
}

// With forest_fine the forest's edges are checked at the solutions' resolution as they grow:
// each is free there, and its verdict is known (free) from the start, so a graft of it is not
// checked again. Checked at the tree's resolution instead, an edge is left to the fine check
// of the solutions that graft it.
TEST_F(JistGoalForest, ForestEdgesGrownFinelyArePassedByTheFineCheck) {
  TestProblem s = MakeSetup("iiwa14", "reflex", "shelf", 1);
  const VecX root = s.manipulation.q_feasible_goal;
  ASSERT_EQ(root.size(), s.planning.q_start.size());
  for (const bool fine : {true, false}) {
    JistSettings settings;
    settings.forest_fine = fine;
    Parts parts(s.planning, settings, 6);
    parts.ws.heuristic.Compute(s.planning, parts.ws.collision, settings.heuristic);
    parts.forest.AddRoot(root);
    for (int i = 0; i < 300; ++i) {
      parts.forest.GrowTowardRandom();
      parts.forest.GrowAlongRoadmap();
    }
    ASSERT_GE(parts.forest.size(), 20);
    CollisionWorkspace cws(*s.planning.collision);
    for (int f = 1; f < parts.forest.size(); ++f) {
      EXPECT_EQ(parts.verdicts[f], fine ? 1 : 0);
      const VecX a = parts.forest.configuration(parts.forest.parent(f));
      const VecX b = parts.forest.configuration(f);
      if (fine) {
        EXPECT_TRUE(MotionFree(*s.planning.collision, cws, a, b, s.planning.solution_resolution))
            << "forest edge " << f;
      }
    }
  }
}

// A root deep in the shelf, the hand among the objects: random straight steps from it nearly
// all collide at once. Grown along R_ee instead, the hand steered toward roadmap vertices the
// A* reached farther from the goals, the forest finds many times the free steps, and they
// walk the heuristic's way in backwards: each new node's hand has a higher heuristic than its
// parent's, nearly always here.
TEST_F(JistGoalForest, GrowingAlongTheRoadmapFindsTheWayOutOfTheShelf) {
  TestProblem s = MakeSetup("iiwa14", "reflex", "shelf", 1);
  const PlanningProblem& p = s.planning;
  const VecX root = s.manipulation.q_feasible_goal;
  ASSERT_EQ(root.size(), p.q_start.size());
  Parts roadmap(p, JistSettings{}, 6), random(p, JistSettings{}, 6);
  roadmap.ws.heuristic.Compute(p, roadmap.ws.collision, JistSettings{}.heuristic);
  roadmap.forest.AddRoot(root);
  random.forest.AddRoot(root);
  for (int i = 0; i < 300; ++i) {
    roadmap.forest.GrowAlongRoadmap();
    random.forest.GrowTowardRandom();
  }
  const int grown = roadmap.forest.size() - 1;
  EXPECT_GT(grown, 4 * (random.forest.size() - 1));
  EXPECT_LT(random.forest.size() - 1, 100);
  Workspace kin(*p.robot);
  std::vector<double> hull(3 * p.hull().cols());
  auto heuristic = [&](int f) {
    const VecX q = roadmap.forest.configuration(f);
    StackHullPoints(p.hull(), p.X_WB.inverse() * TcpPoseAt(*p.robot, kin, q), hull.data());
    return roadmap.ws.heuristic.Value(hull.data());
  };
  int outward = 0;
  for (int f = 1; f <= grown; ++f) outward += heuristic(f) > heuristic(roadmap.forest.parent(f));
  EXPECT_GT(outward, 0.9 * grown);
}

class JistConnection : public testing::MujocoTest {};

// A connection toward the forest starts at the tree's nearest node, unless connect_tries edges
// from it collided at once: then at the nearest of the 16 nearest that has failed fewer times,
// and when all have, at the one with the fewest failures. connect_tries = 0: the nearest always.
TEST_F(JistConnection, ANodeWhoseEdgesCollideAtOnceGivesWayToANeighbour) {
  TestProblem s = MakeSetup("iiwa14", "reflex", "table", 1);
  const PlanningProblem& p = s.planning;
  VecX direction = VecX::Zero(p.q_start.size());
  direction[0] = 1;
  JistSettings settings;
  settings.connect_tries = 4;
  Parts parts(p, settings, 1);
  // A chain of nodes 0.01 rad apart along the first joint, and a target beyond its end: the
  // nearest to it is node 20, then node 19, and so on.
  for (int i = 1; i <= 20; ++i) AddTreeNode(parts, i - 1, p.q_start + 0.01 * i * direction);
  const VecX target = p.q_start + 0.5 * direction;
  std::vector<int>& failures = parts.ws.connect_failures;
  EXPECT_EQ(parts.forest.ConnectionSource(target), 20);
  failures[20] = 3;
  EXPECT_EQ(parts.forest.ConnectionSource(target), 20);
  failures[20] = 4;
  EXPECT_EQ(parts.forest.ConnectionSource(target), 19);
  failures[19] = 9;
  EXPECT_EQ(parts.forest.ConnectionSource(target), 18);
  // All 16 nearest (nodes 5..20) failed: the one with the fewest failures.
  for (int v = 5; v <= 20; ++v) failures[v] = 10 + v;
  failures[12] = 5;
  EXPECT_EQ(parts.forest.ConnectionSource(target), 12);
  JistSettings nearest = settings;
  nearest.connect_tries = 0;
  Parts always(p, nearest, 1);
  for (int i = 1; i <= 20; ++i) AddTreeNode(always, i - 1, p.q_start + 0.01 * i * direction);
  always.ws.connect_failures[20] = 1000;
  EXPECT_EQ(always.forest.ConnectionSource(target), 20);
}

// A connection whose straight edge collides at its first waypoint counts against its source
// node; after connect_tries of them the node gives way. The situation: a tree node just clear
// of an obstacle, and a root beyond the obstacle, nearer that node than any other.
TEST_F(JistConnection, AnEdgeThatCollidesAtOnceCountsAgainstItsSource) {
  TestProblem s = MakeSetup("iiwa14", "reflex", "shelf", 1);
  const PlanningProblem& shelf = s.planning;
  CollisionWorkspace cws(*shelf.collision);
  Rng rng(7);
  for (int attempt = 0; attempt < 200; ++attempt) {
    const VecX far = RandomConfiguration(*shelf.robot, rng);
    if (ConfigurationFree(*shelf.collision, cws, far)) continue;
    // A free configuration on the way from the start to `far` within 1e-4 of the way of a
    // colliding one.
    double lo = 0, hi = 1;
    while (hi - lo > 1e-4) {
      const double mid = 0.5 * (lo + hi);
      const VecX q = shelf.q_start + mid * (far - shelf.q_start);
      (ConfigurationFree(*shelf.collision, cws, q) ? lo : hi) = mid;
    }
    const VecX clear = shelf.q_start + lo * (far - shelf.q_start);
    const double reach = std::min(1.0, 0.3 / (far - clear).cwiseAbs().maxCoeff());
    const VecX root = clear + reach * (far - clear);
    const PlanningProblem p = WithGoalAt(shelf, root);
    JistSettings settings;
    settings.ik_goal_pool = 1;
    settings.forest_step = 1e-9;  // no growth: every step connects to the root
    Parts parts(p, settings, 1);
    const int node = AddTreeNode(parts, 0, clear);
    ASSERT_TRUE(parts.tree.StraightEdge(parts.ws.Q(node), root));
    if (parts.tree.FreePrefix(node) != 0 || parts.forest.ConnectionSource(root) != node) continue;
    parts.forest.AddRoot(root);
    bool stop = false;
    for (int step = 1; step <= settings.connect_tries; ++step) {
      EXPECT_EQ(parts.forest.Step(false, &stop), -1);
      EXPECT_EQ(parts.ws.connect_failures[node], step);
    }
    EXPECT_EQ(parts.ws.size(), 2);
    EXPECT_EQ(parts.context.result.counters.rejected_collision,
              static_cast<uint64_t>(settings.connect_tries));
    EXPECT_NE(parts.forest.ConnectionSource(root), node);
    return;
  }
  FAIL() << "no tree node found just clear of an obstacle";
}

class JistIkRoots : public testing::MujocoTest {};

// IK seeded from the tree (ik_seed_tree = 1) starts from a node the tree draws: with the tree
// just its root, every root found is the one IK finds from the start at that goal, the tree's
// own arm posture.
TEST_F(JistIkRoots, IkSeededFromTheTreeStartsAtATreeNode) {
  TestProblem s = MakeSetup("iiwa14", "reflex", "table", 1);
  const PlanningProblem& p = s.planning;
  JistSettings settings;
  settings.ik_seed_tree = 1;
  Parts parts(p, settings, 1);
  Workspace kin(*p.robot);
  std::vector<int> roots_before = parts.forest.roots_at_goal();
  int found = 0;
  for (int i = 0; i < 200 && found < 5; ++i) {
    const int f = parts.forest.TryIkRoot();
    const std::vector<int>& roots = parts.forest.roots_at_goal();
    if (f < 0) {
      EXPECT_EQ(roots, roots_before);
      continue;
    }
    ++found;
    int goal = -1;
    for (size_t g = 0; g < roots.size(); ++g) {
      if (roots[g] != roots_before[g]) goal = static_cast<int>(g);
    }
    ASSERT_GE(goal, 0);
    VecX from_start = p.q_start;
    ASSERT_EQ(SteerToPose(*p.robot, kin, p.goals[goal], settings.ik.steering, from_start).status,
              SteerStatus::kReached);
    EXPECT_EQ(parts.forest.configuration(f), from_start) << "goal " << goal;
    roots_before = roots;
  }
  EXPECT_GE(found, 3);
}

// Refocusing keeps the goals with IK roots and those with fewer than refocus_tries tries, and
// nothing while no goal has a root.
TEST(JistRefocusGoals, KeepTheGoalsWithRootsAndThoseTriedTooLittle) {
  EXPECT_TRUE(detail::FocusedGoals({0, 0, 0}, {20, 3, 0}, 10).empty());
  EXPECT_EQ(detail::FocusedGoals({1, 0, 0, 2}, {1, 10, 9, 30}, 10),
            (std::vector<char>{1, 0, 1, 1}));
  EXPECT_EQ(detail::FocusedGoals({0, 1}, {50, 50}, 10), (std::vector<char>{0, 1}));
  EXPECT_EQ(detail::FocusedGoals({3}, {3}, 10), std::vector<char>{1});
  EXPECT_TRUE(detail::FocusedGoals({}, {}, 10).empty());
}

class JistRefocus : public testing::MujocoTest {};

// A heuristic computed again from other goals resets the tree to it: every node off the goals
// takes the new heuristic's value, loses the actions of the old one, and is given new ones,
// target poses of the new A*'s closed list and goal poses of the goals kept.
TEST_F(JistRefocus, ANewHeuristicResetsEveryNodesHeuristicAndActions) {
  TestProblem s = MakeSetup("iiwa14", "reflex", "shelf", 1);
  const PlanningProblem& p = s.planning;
  ASSERT_GE(p.goals.size(), 2u);
  JistSettings settings;
  settings.ik_goal_bias = 0;
  Parts parts(p, settings, 1);
  JistWorkspace& ws = parts.ws;
  ws.heuristic.Compute(p, ws.collision, settings.heuristic);
  parts.tree.UseHeuristic();
  bool stop = false;
  int latest = -1;
  for (int i = 0; i < 300; ++i) latest = parts.tree.Expand(parts.tree.SelectNext(latest), &stop);
  ASSERT_GT(ws.size(), 20);
  ASSERT_FALSE(ws.actions.empty());
  std::vector<char> first_only(p.goals.size(), 0);
  first_only[0] = 1;
  ws.heuristic.Compute(p, ws.collision, settings.heuristic, &first_only);
  parts.tree.ResetToHeuristic();
  EXPECT_TRUE(ws.actions.empty());
  const EeHeuristic& eh = ws.heuristic;
  for (int v = 0; v < ws.size(); ++v) {
    EXPECT_EQ(ws.candidates[v], JistWorkspace::Candidates::kNone) << v;
    EXPECT_EQ(ws.action_count[v], 0) << v;
    if (ws.goal_of_node[v] >= 0) continue;
    EXPECT_EQ(ws.h[v], eh.Value(ws.hull.data() + static_cast<size_t>(v) * ws.hull_dim)) << v;
  }
  for (int i = 0; i < 50; ++i) latest = parts.tree.Expand(parts.tree.SelectNext(latest), &stop);
  ASSERT_FALSE(ws.actions.empty());
  for (const JistWorkspace::Action& a : ws.actions) {
    if (a.kind != JistWorkspace::ActionKind::kPose) continue;
    ASSERT_TRUE(eh.closed(a.target));
    if (a.h != eh.g2(a.target)) {
      EXPECT_EQ(a.h, 0.0);
      EXPECT_EQ(a.target, eh.goal_vertex(0));
    }
  }
}

class JistStall : public testing::MujocoTest {};

// The forest's share of the iterations: ik_goal_bias, and stalled_ik_goal_bias from stall_after
// iterations without a solution on. The goal lies beyond the arm's reach, so IK never finds a
// root and every forest iteration makes one IK try: the tries count the forest's iterations.
// Their number is binomial; the bounds are five standard deviations or more from the share.
TEST_F(JistStall, AStalledSearchGivesTheForestItsLargerShareOfTheIterations) {
  TestProblem s = MakeSetup("iiwa14", "reflex", "table", 1);
  PlanningProblem p = s.planning;
  p.goals = {MakeTransform(Vec3(4, 0, 1), Quat::Identity())};
  p.follow_ups.clear();
  constexpr uint64_t kIterations = 2000;
  auto forest_iterations = [&](const PlanningProblem& problem, int stall_after) {
    JistSettings settings;
    settings.direct_connect = false;
    settings.ik_goal_pool = 100000;  // never full: every forest iteration tries IK
    settings.stall_after = stall_after;
    JistWorkspace ws(problem);
    Rng rng(1);
    const PlanResult r =
        SolveJist(problem, settings, Termination::AfterIterations(kIterations), ws, rng);
    EXPECT_EQ(r.counters.iterations, kIterations);
    return static_cast<double>(r.counters.ik_attempts);
  };
  JistSettings none;
  none.ik_goal_bias = 0;  // the paper's tree alone
  JistWorkspace ws(p);
  Rng rng(1);
  EXPECT_EQ(SolveJist(p, none, Termination::AfterIterations(kIterations), ws, rng)
                .counters.ik_attempts,
            0u);
  const double usual = forest_iterations(p, 1000000);   // 0.2 throughout: about 400
  const double stalled = forest_iterations(p, 0);       // 0.5 throughout: about 1000
  const double halfway = forest_iterations(p, 1000);    // 0.2, then 0.5: about 700
  EXPECT_NEAR(usual, 400, 100);
  EXPECT_NEAR(stalled, 1000, 120);
  EXPECT_NEAR(halfway, 700, 110);
  // A search solved from its start never stalls: its goal is the start's own pose.
  PlanningProblem solved = WithGoalAt(s.planning, s.planning.q_start);
  solved.goals.push_back(p.goals[0]);
  EXPECT_NEAR(forest_iterations(solved, 0), 400, 100);
}

}  // namespace
}  // namespace jist
