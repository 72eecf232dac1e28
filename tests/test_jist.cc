// The JIST planner: the end-effector roadmap and its cache, the MSMO A* heuristic, and the
// planner's properties on seeded problems for every robot (solved within an iteration cap,
// valid under MuJoCo's contacts, anytime, branch and bound, deterministic), plus bad input.
#include <cstring>
#include <filesystem>
#include <fstream>
#include <initializer_list>
#include <iterator>
#include <map>
#include <sstream>
#include <tuple>

#include <gtest/gtest.h>

#include "collision/checks.h"
#include "common/check.h"
#include "planners/builtin_planners.h"
#include "jist/ee_heuristic.h"
#include "jist/ee_roadmap.h"
#include "jist/jist_planner.h"
#include "planning/path_retarget.h"
#include "planning/path_tools.h"
#include "planning/plan_file.h"
#include "kinematics/disp.h"
#include "kinematics/forward.h"
#include "kinematics/steering.h"
#include "manipulation/problem.h"
#include "support/jist_setup.h"
#include "support/test_support.h"

namespace jist {
namespace {

using testing::ExpectValidSolution;
using testing::kRoadmapVertices;
using testing::MakeSda10fVacuumTablePaperGoals;
using testing::MakeSetup;
using testing::Roadmap;
using testing::RobotAlone;
using testing::TestProblem;

// JIST under an iteration cap, stopping at its first solution.
PlanResult SolveToFirstSolution(const TestProblem& s, const JistSettings& settings,
                                uint64_t seed, uint64_t iterations) {
  JistWorkspace ws(s.planning);
  Rng rng(seed);
  Termination termination = Termination::AfterIterations(iterations);
  termination.SetStopAtFirstSolution(true);
  return SolveJist(s.planning, settings, termination, ws, rng);
}

// JIST with its default settings solves each seed's pick to a valid first solution within
// 10,000 iterations (the planner seeded with the scene's seed).
void ExpectSolvedWithin10000Iterations(const std::string& robot, const std::string& gripper,
                                       const std::string& scene,
                                       std::initializer_list<uint64_t> seeds) {
  for (const uint64_t seed : seeds) {
    TestProblem s = MakeSetup(robot, gripper, scene, seed);
    const PlanResult r = SolveToFirstSolution(s, JistSettings{}, seed, 10000);
    ASSERT_TRUE(r.solved()) << scene << " seed " << seed << ": " << r.message;
    ExpectValidSolution(s, r, 0.02 * r.cost);
  }
}

class Roadmaps : public testing::MujocoTest {};

TEST_F(Roadmaps, TheBuildIsDeterministicAcrossThreadCounts) {
  const ComposedModel composed = Compose(RobotAlone("iiwa14", "parallel"));
  EeRoadmapSettings one, two;
  one.vertices = two.vertices = 600;
  one.threads = 1;
  two.threads = 2;
  const EeRoadmapPtr a = EeRoadmap::Build(composed, one);
  const EeRoadmapPtr b = EeRoadmap::Build(composed, two);
  ASSERT_EQ(a->num_vertices(), b->num_vertices());
  ASSERT_EQ(a->num_edges(), b->num_edges());
  for (int v = 0; v < a->num_vertices(); ++v) {
    for (int i = 0; i < a->dim(); ++i) ASSERT_EQ(a->hull(v)[i], b->hull(v)[i]);
  }
  for (int e = 0; e < a->num_edges(); ++e) {
    ASSERT_EQ(a->edge_target(e), b->edge_target(e));
    ASSERT_EQ(a->edge_cost(e), b->edge_cost(e));
  }
}

TEST_F(Roadmaps, EdgesJoinNearNeighboursAndCostAtLeastTheirDisp) {
  const EeRoadmapPtr r = Roadmap("iiwa14", "reflex");
  ASSERT_EQ(r->num_vertices(), kRoadmapVertices);
  const int k = static_cast<int>(std::ceil(std::log(double(kRoadmapVertices))));
  const RobotModelPtr robot = testing::ComposeRobot("iiwa14", "reflex");
  for (int u = 0; u < r->num_vertices(); ++u) {
    ASSERT_GE(r->edge_end(u) - r->edge_begin(u), k);
    for (int e = r->edge_begin(u); e < r->edge_end(u); ++e) {
      const int v = r->edge_target(e);
      const double direct = DispStacked(r->hull(u), r->hull(v), r->hull_points());
      ASSERT_GE(r->edge_cost(e), direct - 1e-12);
      // Interpolated poses move points on arcs, so an edge costs more than its endpoints'
      // DISP, but not much more for near neighbours.
      ASSERT_LE(r->edge_cost(e), direct * 2.0 + 1e-9);
      ASSERT_GE(r->edge_steps(e), static_cast<int>(std::ceil(direct / 0.02 - 1e-9)));
    }
  }
  // Vertices are TCP poses of self-collision-free configurations.
  Workspace ws(*robot);
  for (int v = 0; v < 50; ++v) {
    const VecX q = Eigen::Map<const VecX>(r->configuration(v), r->dof());
    const Transform X = TcpPoseAt(*robot, ws, q);
    EXPECT_LT((X.translation() - r->pose(v).translation()).norm(), 1e-9);
  }
}

TEST_F(Roadmaps, TheCacheRoundTripsAndDetectsCorruptAndStaleFiles) {
  const ComposedModel composed = Compose(RobotAlone("iiwa14", "vacuum"));
  EeRoadmapSettings settings;
  settings.vertices = 400;
  const EeRoadmapPtr built = EeRoadmap::Build(composed, settings);
  const std::string dir = testing::TempDir();
  const std::string file = dir + "/roadmap.bin";
  built->Save(file);
  std::string why;
  const EeRoadmapPtr loaded = EeRoadmap::Load(file, built->model_hash(), settings, &why);
  ASSERT_NE(loaded, nullptr) << why;
  ASSERT_EQ(loaded->num_edges(), built->num_edges());
  for (int e = 0; e < built->num_edges(); ++e) ASSERT_EQ(loaded->edge_cost(e), built->edge_cost(e));
  // Another model: stale.
  EXPECT_EQ(EeRoadmap::Load(file, built->model_hash() + 1, settings, &why), nullptr);
  EXPECT_NE(why.find("stale"), std::string::npos) << why;
  // Other settings: stale.
  EeRoadmapSettings other = settings;
  other.pose_resolution = 0.03;
  EXPECT_EQ(EeRoadmap::Load(file, built->model_hash(), other, &why), nullptr);
  EXPECT_NE(why.find("stale"), std::string::npos) << why;
  // A flipped byte in the payload: corrupt.
  {
    std::fstream f(file, std::ios::in | std::ios::out | std::ios::binary);
    f.seekp(2000);
    char c;
    f.read(&c, 1);
    f.seekp(2000);
    c ^= 0x5a;
    f.write(&c, 1);
  }
  EXPECT_EQ(EeRoadmap::Load(file, built->model_hash(), settings, &why), nullptr);
  EXPECT_NE(why.find("corrupt"), std::string::npos) << why;
  // Truncated: corrupt.
  std::filesystem::resize_file(file, 100);
  EXPECT_EQ(EeRoadmap::Load(file, built->model_hash(), settings, &why), nullptr);
  EXPECT_NE(why.find("corrupt"), std::string::npos) << why;
  // LoadOrBuild writes the cache, reads it back, and replaces a corrupt one.
  const EeRoadmapPtr first = LoadOrBuildRoadmap(RobotAlone("iiwa14", "vacuum"), settings, dir, false);
  const std::string cached = dir + "/roadmap_iiwa14_vacuum_arm_v400.bin";
  ASSERT_TRUE(std::filesystem::exists(cached));
  const EeRoadmapPtr second = LoadOrBuildRoadmap(RobotAlone("iiwa14", "vacuum"), settings, dir, false);
  EXPECT_EQ(second->num_edges(), first->num_edges());
  EXPECT_EQ(second->model_hash(), first->model_hash());
  std::filesystem::resize_file(cached, 1000);
  const EeRoadmapPtr third = LoadOrBuildRoadmap(RobotAlone("iiwa14", "vacuum"), settings, dir, false);
  EXPECT_EQ(third->num_edges(), first->num_edges());
  EXPECT_NE(EeRoadmap::Load(cached, first->model_hash(), settings, &why), nullptr) << why;
}

// Each count of the header, damaged to a value the range check alone lets through: the file's
// size gives it away before anything is allocated, and LoadOrBuild rebuilds.
TEST_F(Roadmaps, ADamagedHeaderCountIsCorruptAndAllocatesNothing) {
  EeRoadmapSettings settings;
  settings.vertices = 100;
  const std::string dir = testing::TempDir() + "/damaged_header";
  std::filesystem::create_directories(dir);
  const EeRoadmapPtr built = LoadOrBuildRoadmap(RobotAlone("iiwa14", "vacuum"), settings, dir, false);
  const std::string cached = dir + "/roadmap_iiwa14_vacuum_arm_v100.bin";
  ASSERT_TRUE(std::filesystem::exists(cached));
  std::string good;
  {
    std::ifstream in(cached, std::ios::binary);
    good.assign(std::istreambuf_iterator<char>(in), {});
  }
  // Offsets after the magic (8), version (4), model hash (8) and settings hash (8).
  const std::vector<std::pair<std::string, std::pair<int, int32_t>>> damage = {
      {"vertices", {28, 100000000}},
      {"hull points", {32, 1 << 30}},
      {"joints", {36, 1 << 30}},
      {"edges", {40, 2000000000}},
      {"hull points, one more", {32, built->hull_points() + 1}},
  };
  for (const auto& [what, at] : damage) {
    std::string bytes = good;
    std::memcpy(bytes.data() + at.first, &at.second, sizeof(at.second));
    {
      std::ofstream out(cached, std::ios::binary | std::ios::trunc);
      out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
    }
    std::string why;
    EXPECT_EQ(EeRoadmap::Load(cached, built->model_hash(), settings, &why), nullptr) << what;
    EXPECT_NE(why.find("size does not match its header (corrupt)"), std::string::npos)
        << what << ": " << why;
    const EeRoadmapPtr rebuilt =
        LoadOrBuildRoadmap(RobotAlone("iiwa14", "vacuum"), settings, dir, false);
    EXPECT_EQ(rebuilt->num_edges(), built->num_edges()) << what;
    EXPECT_EQ(rebuilt->hull_points(), built->hull_points()) << what;
  }
}

class Heuristic : public testing::MujocoTest {};

TEST_F(Heuristic, TheSearchRunsFromTheGoalsToTheStart) {
  TestProblem s = MakeSetup("iiwa14", "reflex", "table", 1);
  CollisionWorkspace ws(*s.planning.collision);
  EeHeuristic h;
  h.Compute(s.planning, ws, {});
  ASSERT_TRUE(h.reached_start());
  ASSERT_GT(h.expansions(), 0u);
  for (int g = 0; g < static_cast<int>(s.planning.goals.size()); ++g) {
    EXPECT_EQ(h.g2(h.goal_vertex(g)), 0.0);
  }
  // Along the predecessors toward a goal, g2 falls to zero, each step by the edge's cost.
  int v = h.start_vertex();
  int steps = 0;
  while (h.predecessor(v) >= 0) {
    const int u = h.predecessor(v);
    EXPECT_LT(h.g2(u), h.g2(v));
    EXPECT_TRUE(h.closed(u));
    v = u;
    ASSERT_LT(++steps, 10000);
  }
  EXPECT_TRUE(h.is_goal(v));
  // The heuristic is zero at a closed goal's pose (the search stops once it reaches the start,
  // so a goal far from it may stay open: which ones depends on the roadmap's last bits, e.g.
  // the compiler's) and at most the start's cost-to-go at the start (a closed neighbour may
  // offer a shorter estimate through a straight DISP hop).
  ASSERT_TRUE(h.closed(v));
  EXPECT_NEAR(h.Value(h.hull(v)), 0.0, 1e-12);
  EXPECT_LE(h.Value(h.hull(h.start_vertex())), h.g2(h.start_vertex()) + 1e-9);
  EXPECT_GT(h.Value(h.hull(h.start_vertex())), 0.0);
}

// The A* checking every second pose along an edge (astar_stride=2) makes half the free-flying
// checks or fewer of every pose (the default, the paper's), and on the shelf it still finds
// the collision-free way to the start. A stride below 1 is bad input.
TEST_F(Heuristic, CheckingEverySecondPoseHalvesTheChecksAndStillReachesTheStart) {
  TestProblem s = MakeSetup("iiwa14", "reflex", "shelf", 1);
  auto compute = [&](int stride, EeHeuristic& h) {
    CollisionWorkspace ws(*s.planning.collision);
    EeHeuristicSettings settings;
    settings.check_stride = stride;
    h.Compute(s.planning, ws, settings);
    return ws.counters.gripper_poses;
  };
  EeHeuristic every, second;
  const uint64_t checks_every = compute(1, every);
  const uint64_t checks_second = compute(2, second);
  ASSERT_TRUE(every.reached_start());
  ASSERT_TRUE(second.reached_start());
  EXPECT_EQ(every.start_collisions(), 0);
  EXPECT_EQ(second.start_collisions(), 0);
  EXPECT_LT(checks_second, 0.6 * checks_every);
  EeHeuristic bad;
  EXPECT_THROW(compute(0, bad), InputError);
}

// With a subset of the goals the A* starts from those only: h is zero at their poses and
// positive at the others', and the tree's goal targets are theirs.
TEST_F(Heuristic, ASearchFromSomeGoalsLeadsToThoseOnly) {
  TestProblem s = MakeSetup("iiwa14", "reflex", "shelf", 1);
  const int goals = static_cast<int>(s.planning.goals.size());
  ASSERT_GE(goals, 2);
  CollisionWorkspace ws(*s.planning.collision);
  EeHeuristic all, some;
  all.Compute(s.planning, ws, {});
  std::vector<char> first_only(goals, 0);
  first_only[0] = 1;
  some.Compute(s.planning, ws, {}, &first_only);
  ASSERT_TRUE(some.reached_start());
  EXPECT_EQ(all.source_goals().size(), static_cast<size_t>(goals));
  EXPECT_EQ(some.source_goals(), std::vector<int>{0});
  EXPECT_NEAR(some.Value(some.hull(some.goal_vertex(0))), 0.0, 1e-12);
  int compared = 0;
  for (int g = 1; g < goals; ++g) {
    const double apart = DispStacked(some.hull(some.goal_vertex(g)), some.hull(some.goal_vertex(0)),
                                     static_cast<int>(s.planning.hull().cols()));
    if (apart < 1e-3) continue;  // the same pose as goal 0
    ++compared;
    EXPECT_NEAR(all.Value(all.hull(all.goal_vertex(g))), 0.0, 1e-12) << "goal " << g;
    EXPECT_GT(some.Value(some.hull(some.goal_vertex(g))), 1e-3) << "goal " << g;
  }
  EXPECT_GT(compared, 0);
}

struct PlanCase {
  std::string robot, gripper, scene;
  uint64_t seed;
};
void PrintTo(const PlanCase& c, std::ostream* os) {
  *os << c.robot << "+" << c.gripper << "@" << c.scene << "#" << c.seed;
}

class JistSolves : public testing::MujocoTest, public ::testing::WithParamInterface<PlanCase> {};

TEST_P(JistSolves, AValidPathWithinAnIterationCap) {
  const PlanCase& c = GetParam();
  TestProblem s = MakeSetup(c.robot, c.gripper, c.scene, c.seed);
  ASSERT_FALSE(s.planning.goals.empty());
  JistWorkspace ws(s.planning);
  Rng rng(c.seed);
  // Without shortcuts and re-targeting, so that every improvement is a path of the tree
  // (branch and bound prunes against those; ShortcutsLowerTheCostAndLeaveTheTreeAsItWas and
  // ReTargetingAGraftedSolutionReachesItsGoalForLess cover the rest).
  JistSettings settings;
  settings.shortcut.attempts = 0;
  settings.retarget.starts = 0;
  const PlanResult r = SolveJist(s.planning, settings, Termination::AfterIterations(6000), ws, rng);
  ASSERT_EQ(r.status, PlanStatus::kSolved) << r.message;
  // Starts at the start, ends at a goal, valid under MuJoCo's own contacts at 5 mrad.
  EXPECT_EQ((r.path.front() - s.planning.q_start).norm(), 0.0);
  Workspace kin(*s.planning.robot);
  EXPECT_GE(ReachedGoal(s.planning, kin, r.path.back()), 0);
  EXPECT_EQ(ReachedGoal(s.planning, kin, r.path.back()), r.goal_index);
  const PathValidation v = ValidatePathWithMujoco(s.planning, r.path);
  EXPECT_TRUE(v.valid) << v.reason;
  // Its cost is the DISP cost of the path.
  EXPECT_NEAR(r.cost, PathCost(s.planning, kin, r.path), 0.02 * r.cost);
  // Anytime: every improvement lowers the cost; branch and bound: no node was added that cost
  // as much as the best solution known when it was added.
  for (size_t i = 1; i < r.history.size(); ++i) {
    EXPECT_LT(r.history[i].cost, r.history[i - 1].cost);
    EXPECT_GE(r.history[i].time, r.history[i - 1].time);
  }
  EXPECT_DOUBLE_EQ(r.history.back().cost, r.cost);
  for (int node = 0; node < ws.size(); ++node) {
    double best = std::numeric_limits<double>::infinity();
    for (const Improvement& imp : r.history) {
      if (imp.iteration < ws.node_iteration[node]) best = std::min(best, imp.cost);
    }
    EXPECT_LT(ws.g[node], best) << "node " << node;
  }
  EXPECT_GT(r.counters.astar_expansions, 0u);
  EXPECT_GT(r.counters.configuration_checks, 0u);
  // A pick's goal configuration can carry on: the approach and the lift are collision-free.
  if (s.planning.follow_ups.empty()) return;
  CollisionWorkspace cws(*s.planning.collision);
  EXPECT_TRUE(FollowUpAt(s.planning, cws, r.path.back(), r.goal_index));
  EXPECT_EQ(AcceptedGoal(s.planning, cws, r.path.back()), r.goal_index);
}

INSTANTIATE_TEST_SUITE_P(
    Robots, JistSolves,
    ::testing::Values(PlanCase{"iiwa14", "reflex", "table", 1}, PlanCase{"iiwa14", "parallel", "shelf", 2},
                      PlanCase{"baxter", "parallel", "table", 1}, PlanCase{"baxter", "vacuum", "shelf", 3},
                      PlanCase{"sda10f", "reflex", "table", 3}, PlanCase{"sda10f", "vacuum", "shelf", 2}),
    [](const auto& info) {
      return info.param.robot + "_" + info.param.gripper + "_" + info.param.scene;
    });

class Jist : public testing::MujocoTest {};

// JIST on the goal forest alone (no tree steering, no sweep), re-targeting from `starts`
// waypoints; `ws`, when given, keeps the search's tree.
PlanResult SolveOnTheForest(const TestProblem& s, int starts, uint64_t seed, uint64_t iterations,
                            JistWorkspace* ws = nullptr) {
  JistSettings settings;
  settings.ik_goal_bias = 1.0;
  settings.direct_connect = false;
  settings.ik_seed_tree = 0;  // RRT-Connect's own roots: IK from random configurations
  settings.retarget.starts = starts;
  JistWorkspace own(s.planning);
  Rng rng(seed);
  return SolveJist(s.planning, settings, Termination::AfterIterations(iterations),
                   ws ? *ws : own, rng);
}

// Every iteration on the goal forest (RRT-Connect between the tree and IK goal
// configurations): the grafted branches form a valid path that ends at a goal posture IK found.
TEST_F(Jist, TheGoalForestAloneGraftsAValidPath) {
  TestProblem s = MakeSetup("iiwa14", "reflex", "table", 1);
  const JistSettings settings;
  const PlanResult r = SolveOnTheForest(s, settings.retarget.starts, 1, 4000);
  ASSERT_TRUE(r.solved()) << r.message;
  EXPECT_GT(r.counters.ik_goals, 0u);
  EXPECT_GE(r.counters.ik_attempts, r.counters.ik_goals);
  EXPECT_LE(r.counters.ik_goals,
            static_cast<uint64_t>(settings.ik_goal_pool + 4000 / settings.ik_goal_growth));
  ExpectValidSolution(s, r, 0.02 * r.cost);
}

// The forest's pool of IK roots stops at ik_goal_pool without growth, and with it gains one
// more root per ik_goal_growth forest iterations at most (here every iteration is one).
TEST_F(Jist, TheGoalForestsPoolGrowsOneRootPerGrowthPeriod) {
  TestProblem s = MakeSetup("iiwa14", "reflex", "table", 1);
  auto solve = [&](int growth) {
    JistSettings settings;
    settings.ik_goal_bias = 1.0;
    settings.direct_connect = false;
    settings.ik_goal_pool = 1;
    settings.ik_goal_growth = growth;
    JistWorkspace ws(s.planning);
    Rng rng(1);
    return SolveJist(s.planning, settings, Termination::AfterIterations(3000), ws, rng);
  };
  const PlanResult fixed = solve(0);
  EXPECT_EQ(fixed.counters.ik_goals, 1u);
  const PlanResult growing = solve(100);
  EXPECT_GT(growing.counters.ik_goals, 5u);
  EXPECT_LE(growing.counters.ik_goals, 1u + 3000u / 100u);
  EXPECT_GT(growing.counters.ik_attempts, fixed.counters.ik_attempts);
}

// An improvement that is reported, not grown from (shortcuts, re-targeting): both runs solve,
// the tree is the same with and without it, and each reported cost is below the one before.
void ExpectReportedNotGrownFrom(const PlanResult& plain, const PlanResult& improved) {
  ASSERT_TRUE(plain.solved()) << plain.message;
  ASSERT_TRUE(improved.solved()) << improved.message;
  EXPECT_EQ(improved.counters.tree_size, plain.counters.tree_size);
  EXPECT_EQ(improved.counters.iterations, plain.counters.iterations);
  for (size_t i = 1; i < improved.history.size(); ++i) {
    EXPECT_LT(improved.history[i].cost, improved.history[i - 1].cost);
  }
}

// Shortcuts are reported, not grown from: the tree (its own random stream untouched) is the
// same with and without them, and the reported path is no dearer, here at least 1% cheaper, and
// still valid and ending at the same kind of goal.
TEST_F(Jist, ShortcutsLowerTheCostAndLeaveTheTreeAsItWas) {
  TestProblem s = MakeSetup("iiwa14", "reflex", "shelf", 1);
  auto solve = [&](int attempts) {
    JistSettings settings;
    settings.shortcut.attempts = attempts;
    JistWorkspace ws(s.planning);
    Rng rng(1);
    return SolveJist(s.planning, settings, Termination::AfterIterations(6000), ws, rng);
  };
  const PlanResult plain = solve(0);
  const PlanResult shortcut = solve(100);
  ExpectReportedNotGrownFrom(plain, shortcut);
  if (HasFatalFailure()) return;
  EXPECT_EQ(plain.counters.shortcuts, 0u);
  EXPECT_GT(shortcut.counters.shortcuts, 0u);
  EXPECT_LT(shortcut.cost, 0.99 * plain.cost);
  EXPECT_LT(shortcut.path.size(), plain.path.size());
  EXPECT_DOUBLE_EQ(shortcut.history.back().cost, shortcut.cost);
  ExpectValidSolution(s, shortcut, 1e-9);
  CollisionWorkspace cws(*s.planning.collision);
  EXPECT_EQ(AcceptedGoal(s.planning, cws, shortcut.path.back()), shortcut.goal_index);
}

// Each shortening of a solution is reported as it lands, not after the hundredth attempt:
// the history holds, after the tree's solution at some iteration, several cheaper paths of
// that same iteration (without re-targeting, the old report gave at most one), the last of
// them the path ShortcutPath returns.
TEST_F(Jist, ShortcutsAreReportedAsTheyLand) {
  TestProblem s = MakeSetup("iiwa14", "reflex", "shelf", 1);
  JistSettings settings;
  settings.retarget.starts = 0;
  JistWorkspace ws(s.planning);
  Rng rng(1);
  const PlanResult r =
      SolveJist(s.planning, settings, Termination::AfterIterations(3000), ws, rng);
  ASSERT_TRUE(r.solved()) << r.message;
  std::map<uint64_t, int> per_iteration;
  for (const Improvement& imp : r.history) ++per_iteration[imp.iteration];
  int most = 0;
  for (const auto& [iteration, count] : per_iteration) most = std::max(most, count);
  EXPECT_GE(most, 3);
  for (size_t i = 1; i < r.history.size(); ++i) {
    EXPECT_LT(r.history[i].cost, r.history[i - 1].cost);
    EXPECT_GE(r.history[i].time, r.history[i - 1].time);
  }
  // ShortcutPath's own calls: decreasing costs, the last one its result.
  std::vector<VecX> path = r.path;
  std::vector<double> seen;
  ShortcutWorkspace scratch;
  CollisionWorkspace cws(*s.planning.collision);
  Rng shortcut_rng(7);
  ShortcutSettings shortcut;
  shortcut.attempts = 200;
  // A detour through the start and back doubles the path: there is something to cut.
  std::vector<VecX> detour = path;
  detour.insert(detour.end(), path.rbegin() + 1, path.rend());
  detour.insert(detour.end(), path.begin() + 1, path.end());
  const double cost = ShortcutPath(
      s.planning, cws, shortcut, shortcut_rng, detour, scratch, [] { return false; },
      [&](double c) { seen.push_back(c); });
  ASSERT_FALSE(seen.empty());
  EXPECT_DOUBLE_EQ(seen.back(), cost);
  for (size_t i = 1; i < seen.size(); ++i) EXPECT_LT(seen[i], seen[i - 1]);
}

// Re-targeting is reported, not grown from, like shortcuts: on the goal forest alone (every
// solution a grafted branch that ends in the posture IK found from a random start) the tree is
// the same with and without it, and the reported path reaches the goal pose again from a
// waypoint in the start's posture for less (how much less depends on the posture IK found),
// still valid with a free follow-up.
TEST_F(Jist, ReTargetingAGraftedSolutionReachesItsGoalForLess) {
  TestProblem s = MakeSetup("iiwa14", "reflex", "table", 4);
  const PlanResult plain = SolveOnTheForest(s, 0, 4, 1500);
  const PlanResult retargeted = SolveOnTheForest(s, 16, 4, 1500);
  ExpectReportedNotGrownFrom(plain, retargeted);
  if (HasFatalFailure()) return;
  EXPECT_EQ(plain.counters.retargets, 0u);
  EXPECT_GT(retargeted.counters.retargets, 0u);
  EXPECT_GT(retargeted.counters.retargeted, 0u);
  EXPECT_LE(retargeted.counters.retargeted, retargeted.counters.retargets);
  EXPECT_LT(retargeted.cost, plain.cost);
  ExpectValidSolution(s, retargeted, 0.02 * retargeted.cost);
  CollisionWorkspace cws(*s.planning.collision);
  EXPECT_EQ(AcceptedGoal(s.planning, cws, retargeted.path.back()), retargeted.goal_index);
}

// RetargetPath keeps a path it cannot beat: with a bound below any path's cost nothing changes.
TEST_F(Jist, ReTargetingKeepsAPathItCannotBeat) {
  TestProblem s = MakeSetup("iiwa14", "reflex", "table", 4);
  const PlanResult r = SolveOnTheForest(s, 0, 4, 1500);
  ASSERT_TRUE(r.solved()) << r.message;
  std::vector<VecX> path = r.path;
  RetargetWorkspace scratch;
  CollisionWorkspace cws(*s.planning.collision);
  EXPECT_EQ(RetargetPath(s.planning, cws, RetargetSettings{}, r.goal_index, 1e-6, path, scratch),
            1e-6);
  ASSERT_EQ(path.size(), r.path.size());
  for (size_t i = 0; i < path.size(); ++i) EXPECT_EQ(path[i], r.path[i]);
  // With the path's own cost as the bound, a re-targeted path is cheaper or there is none.
  const double c = RetargetPath(s.planning, cws, RetargetSettings{}, r.goal_index, r.cost, path,
                                scratch);
  EXPECT_LE(c, r.cost);
  Workspace kin(*s.planning.robot);
  EXPECT_NEAR(PathCost(s.planning, kin, path), c, 1e-9);
}

// The direct sweep (every IK iteration, first solution): on the open table a goal posture IK
// finds from the start is reached by one straight, collision-free joint-space edge from the
// root, a valid path ending at the goal it reports.
TEST_F(Jist, TheDirectSweepConnectsTheRootToAnIkGoalInAStraightLine) {
  TestProblem s = MakeSda10fVacuumTablePaperGoals(1, Task::kPlace);
  JistSettings settings;
  settings.ik_goal_bias = 1.0;
  const PlanResult r = SolveToFirstSolution(s, settings, 1, 200);
  ASSERT_TRUE(r.solved()) << r.message;
  EXPECT_EQ(r.counters.ik_goals, 0u);  // no forest root was needed
  EXPECT_EQ(r.counters.tree_size, 2u);  // the root and the goal
  const VecX& a = s.planning.q_start;
  const VecX d = r.path.back() - a;
  ASSERT_GT(d.norm(), 0.1);
  for (const VecX& q : r.path) {
    const double t = (q - a).dot(d) / d.squaredNorm();
    EXPECT_LT((q - (a + t * d)).norm(), 1e-9);
  }
  ExpectValidSolution(s, r, 0.02 * r.cost);
}

// The sweep's first goals come before the heuristic: on the open table the first solution is
// a straight line from the start found without running the A* at all.
TEST_F(Jist, TheSweepBeforeTheHeuristicSolvesTheOpenTableWithoutTheAStar) {
  TestProblem s = MakeSda10fVacuumTablePaperGoals(1, Task::kPlace);
  auto solve = [&](int direct_first) {
    JistSettings settings;
    settings.direct_first = direct_first;
    return SolveToFirstSolution(s, settings, 1, 200);
  };
  const PlanResult first = solve(8);
  ASSERT_TRUE(first.solved()) << first.message;
  EXPECT_EQ(first.counters.astar_expansions, 0u);
  EXPECT_EQ(first.counters.iterations, 0u);
  EXPECT_EQ(first.counters.tree_size, 2u);
  EXPECT_LE(first.counters.ik_attempts, 8u);
  ExpectValidSolution(s, first, 0.02 * first.cost);
  const PlanResult later = solve(0);  // the A* first, as before
  ASSERT_TRUE(later.solved()) << later.message;
  EXPECT_GT(later.counters.astar_expansions, 0u);
}

// Where the straight lines fail (the shelf), trying them before the A* changes nothing after
// it: the loop's turns for those goals pass, so the tree makes the same draws and the same
// path as without the early sweep, solved or not.
TEST_F(Jist, ASweepBeforeTheHeuristicThatFailsLeavesTheSearchAsItWas) {
  TestProblem s = MakeSetup("iiwa14", "reflex", "shelf", 1);
  auto solve = [&](int direct_first) {
    JistSettings settings;
    settings.direct_first = direct_first;
    JistWorkspace ws(s.planning);
    Rng rng(3);
    return SolveJist(s.planning, settings, Termination::AfterIterations(3000), ws, rng);
  };
  const PlanResult early = solve(8);
  const PlanResult late = solve(0);
  EXPECT_GT(early.counters.astar_expansions, 0u);  // the early sweep did not solve it
  EXPECT_EQ(early.status, late.status);
  EXPECT_EQ(early.counters.iterations, late.counters.iterations);
  EXPECT_EQ(early.counters.tree_size, late.counters.tree_size);
  EXPECT_EQ(early.counters.ik_attempts, late.counters.ik_attempts);
  EXPECT_EQ(early.cost, late.cost);
  EXPECT_EQ(early.path, late.path);
  ASSERT_EQ(early.history.size(), late.history.size());
  for (size_t i = 0; i < early.history.size(); ++i) {
    EXPECT_EQ(early.history[i].iteration, late.history[i].iteration);
  }
}

// Regression test of one search pair: it pins iiwa14 + ReFlex shelf seed 13 and the draws of
// seed 13, so a legitimate change of the search may need another seed (one that refocusing
// solves and the search without it does not). There the hand gets near goal poses the arm
// cannot take, and stays there, while IK finds roots at other goals only: without refocusing
// the search has no solution in 8,000 iterations, with it (from iteration 2,000) it has one.
// The mechanism itself: JistRefocus* in test_jist_search.cc.
TEST_F(Jist, RegressionRefocusingSolvesTheIiwa14ShelfSeed13) {
  TestProblem s = MakeSetup("iiwa14", "reflex", "shelf", 13);
  JistSettings refocus;
  refocus.forest_roadmap = 0;  // refocusing alone
  refocus.stalled_ik_goal_bias = 0;
  JistSettings never = refocus;
  never.refocus_after = 0;
  const PlanResult without = SolveToFirstSolution(s, never, 13, 8000);
  const PlanResult with = SolveToFirstSolution(s, refocus, 13, 8000);
  EXPECT_FALSE(without.solved());
  EXPECT_EQ(without.counters.refocuses, 0u);
  ASSERT_TRUE(with.solved()) << with.message;
  EXPECT_GE(with.counters.refocuses, 1u);
  EXPECT_GE(with.history.front().iteration, 2000u);  // the two searches are the same till then
  ExpectValidSolution(s, with, 0.02 * with.cost);
}

// Regression test of the default settings on three searches: it pins SDA10F + ReFlex shelf
// seeds 31, 33 and 35 with their draws, so a legitimate change of the search may need other
// seeds. There the goal forest's random steps from the IK roots, the hand among the objects,
// hardly leave the goals, and its growth along R_ee once the search stalls is what solves each
// of them, validly, within 10,000 iterations. The mechanism itself:
// JistGoalForest.GrowingAlongTheRoadmapFindsTheWayOutOfTheShelf in test_jist_search.cc.
TEST_F(Jist, RegressionTheForestGrownAlongTheRoadmapSolvesSda10fShelfSeeds31To35) {
  ExpectSolvedWithin10000Iterations("sda10f", "reflex", "shelf", {31, 33, 35});
}

// Regression test of the placement rule's room to reach in (scenes/README.md). From a stand
// where the arm only just reaches the target, folded against its elbow's limit, JIST seldom
// finds a way into a cubby; from the stand the rule chooses, with room for the hand to come
// 12 cm straight in, it solves the iiwa14's picks in cubby rows 1, 2 and 6 within 10,000
// iterations, validly.
TEST_F(Jist, RegressionTheIiwa14ReachesIntoTheCubbiesFromTheRulesStand) {
  ExpectSolvedWithin10000Iterations("iiwa14", "reflex", "family:cubbies", {1, 2, 6});
}

TEST_F(Jist, TheSameSeedGivesTheSamePath) {
  TestProblem s = MakeSetup("iiwa14", "parallel", "table", 4);
  auto solve = [&](uint64_t seed) {
    JistWorkspace ws(s.planning);
    Rng rng(seed);
    return SolveJist(s.planning, JistSettings{}, Termination::AfterIterations(3000), ws, rng);
  };
  const PlanResult a = solve(9), b = solve(9);
  ASSERT_TRUE(a.solved());
  ASSERT_EQ(a.path.size(), b.path.size());
  for (size_t i = 0; i < a.path.size(); ++i) EXPECT_EQ(a.path[i], b.path[i]);
  EXPECT_EQ(a.cost, b.cost);
  EXPECT_EQ(a.counters.tree_size, b.counters.tree_size);
}

TEST_F(Jist, PlansAPlaceWithTheObjectInTheHand) {
  TestProblem s = MakeSetup("sda10f", "vacuum", "table", 2, Task::kPlace);
  ASSERT_FALSE(s.planning.collision->attached().empty());
  JistWorkspace ws(s.planning);
  Rng rng(2);
  const PlanResult r = SolveJist(s.planning, JistSettings{}, Termination::AfterIterations(6000), ws, rng);
  ASSERT_TRUE(r.solved()) << r.message;
  const PathValidation v = ValidatePathWithMujoco(s.planning, r.path);
  EXPECT_TRUE(v.valid) << v.reason;
}

TEST_F(Jist, BadProblemsGetTheirStatus) {
  TestProblem s = MakeSetup("iiwa14", "reflex", "table", 1);
  auto solve = [&](const PlanningProblem& p) {
    JistWorkspace ws(p);
    Rng rng(1);
    return SolveJist(p, JistSettings{}, Termination::AfterIterations(500), ws, rng);
  };
  // A start in collision.
  {
    PlanningProblem p = s.planning;
    CollisionWorkspace cws(*p.collision);
    Rng rng(3);
    do {
      p.q_start = RandomConfiguration(*p.robot, rng);
    } while (ConfigurationFree(*p.collision, cws, p.q_start));
    const PlanResult r = solve(p);
    EXPECT_EQ(r.status, PlanStatus::kInvalidStart);
    EXPECT_NE(r.message.find("collision"), std::string::npos) << r.message;
    EXPECT_TRUE(r.path.empty());
  }
  // An empty goal set.
  {
    PlanningProblem p = s.planning;
    p.goals.clear();
    EXPECT_EQ(solve(p).status, PlanStatus::kNoGoal);
  }
  // A goal outside the workspace: no path within the cap, never a wrong one.
  {
    PlanningProblem p = s.planning;
    p.goals = {MakeTransform(Vec3(4, 0, 1), Quat::Identity())};
    const PlanResult r = solve(p);
    EXPECT_EQ(r.status, PlanStatus::kIterationLimit);
    EXPECT_TRUE(r.path.empty());
  }
  // Not-a-number inputs.
  {
    PlanningProblem p = s.planning;
    p.q_start[2] = std::nan("");
    EXPECT_EQ(solve(p).status, PlanStatus::kInvalidStart);
    p = s.planning;
    p.goals[0].translation().x() = std::nan("");
    EXPECT_EQ(solve(p).status, PlanStatus::kInvalidInput);
  }
  // A start outside the joint limits names the joint.
  {
    PlanningProblem p = s.planning;
    p.q_start[0] = p.robot->upper()[0] + 0.5;
    const PlanResult r = solve(p);
    EXPECT_EQ(r.status, PlanStatus::kInvalidStart);
    EXPECT_NE(r.message.find("iiwa_joint_1"), std::string::npos) << r.message;
  }
}

TEST_F(Jist, SettingsRejectUnknownNamesAndBadValues) {
  EXPECT_EQ(ParseJistSettings({{"kappa", "12"}}).kappa, 12);
  try {
    ParseJistSettings({{"kapa", "12"}});
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("kappa"), std::string::npos) << e.what();
  }
  EXPECT_THROW(ParseJistSettings({{"kappa", "-3"}}), InputError);
  EXPECT_THROW(ParseJistSettings({{"resolution", "fast"}}), InputError);
  EXPECT_EQ(ParseJistSettings({{"truncate_after", "-1"}}).truncate_after, -1);
  EXPECT_THROW(ParseJistSettings({{"truncate_after", "-2"}}), InputError);
  EXPECT_EQ(ParseJistSettings({{"ik_goal_bias", "0"}}).ik_goal_bias, 0.0);
  EXPECT_FALSE(ParseJistSettings({{"direct_connect", "false"}}).direct_connect);
  EXPECT_THROW(ParseJistSettings({{"direct_connect", "maybe"}}), InputError);
  EXPECT_EQ(ParseJistSettings({{"astar_stride", "2"}}).heuristic.check_stride, 2);
  EXPECT_THROW(ParseJistSettings({{"astar_stride", "0"}}), InputError);
  EXPECT_EQ(ParseJistSettings({{"direct_first", "3"}}).direct_first, 3);
  EXPECT_THROW(ParseJistSettings({{"direct_first", "-1"}}), InputError);
  EXPECT_EQ(ParseJistSettings({{"shortcut", "0"}}).shortcut.attempts, 0);
  EXPECT_THROW(ParseJistSettings({{"shortcut", "-1"}}), InputError);
  EXPECT_EQ(ParseJistSettings({{"retarget", "0"}}).retarget.starts, 0);
  EXPECT_EQ(ParseJistSettings({}).retarget.starts, 16);
  EXPECT_THROW(ParseJistSettings({{"retarget", "-1"}}), InputError);
  EXPECT_EQ(ParseJistSettings({{"forest_roadmap", "0"}}).forest_roadmap, 0.0);
  EXPECT_EQ(ParseJistSettings({}).forest_roadmap, 0.5);
  EXPECT_THROW(ParseJistSettings({{"forest_roadmap", "1.5"}}), InputError);
  EXPECT_EQ(ParseJistSettings({{"stall_after", "0"}}).stall_after, 0);
  EXPECT_EQ(ParseJistSettings({{"stalled_ik_goal_bias", "0.9"}}).stalled_ik_goal_bias, 0.9);
  EXPECT_EQ(ParseJistSettings({{"connect_tries", "0"}}).connect_tries, 0);
  EXPECT_EQ(ParseJistSettings({}).connect_tries, 4);
  EXPECT_THROW(ParseJistSettings({{"connect_tries", "-1"}}), InputError);
  EXPECT_EQ(ParseJistSettings({{"ik_seed_tree", "0"}}).ik_seed_tree, 0.0);
  EXPECT_EQ(ParseJistSettings({}).ik_seed_tree, 0.5);
  EXPECT_THROW(ParseJistSettings({{"ik_seed_tree", "2"}}), InputError);
  EXPECT_FALSE(ParseJistSettings({{"forest_fine", "false"}}).forest_fine);
  EXPECT_TRUE(ParseJistSettings({}).forest_fine);
  EXPECT_EQ(ParseJistSettings({{"refocus", "0"}}).refocus_after, 0);
  EXPECT_EQ(ParseJistSettings({}).refocus_after, 2000);
  EXPECT_EQ(ParseJistSettings({{"refocus_tries", "25"}}).refocus_tries, 25);
  EXPECT_THROW(ParseJistSettings({{"refocus_tries", "0"}}), InputError);
  EXPECT_THROW(ParseJistSettings({{"ik_goal_bias", "1.5"}}), InputError);
  EXPECT_THROW(ParseJistSettings({{"ik_goal_pool", "0"}}), InputError);
  EXPECT_EQ(ParseJistSettings({{"ik_goal_growth", "0"}}).ik_goal_growth, 0);
  EXPECT_THROW(ParseJistSettings({{"ik_goal_growth", "-1"}}), InputError);
}

// docs/jist.md's table of settings is the one jist_planner.cc declares: a setting added,
// renamed, or given another default, range or meaning in one and not the other fails here,
// which prints the table as the declarations give it.
TEST(JistSettingsDocs, TheDocsTableIsTheDeclaredOne) {
  auto markdown = [](const std::string& text) {
    std::string out;
    for (char c : text) {
      if (c == '|' || c == '*') out += '\\';
      out += c;
    }
    return out;
  };
  std::string table = "| name | default | range | meaning |\n|---|---|---|---|\n";
  for (const SettingInfo& s : JistPlannerInfo().settings) {
    const std::string range =
        s.kind == SettingKind::kFlag
            ? "flag"
            : StrCat(s.kind == SettingKind::kInteger ? "integer " : "", FormatSettingValue(s.lo),
                     "–", FormatSettingValue(s.hi));
    table += StrCat("| `", s.name, "` | ", s.default_value, " | ", range, " | ",
                    markdown(s.meaning), " |\n");
  }
  std::ifstream in(std::string(JIST_SOURCE_DIR) + "/docs/jist.md");
  ASSERT_TRUE(in.good());
  std::stringstream docs;
  docs << in.rdbuf();
  EXPECT_NE(docs.str().find(table), std::string::npos)
      << "docs/jist.md's settings table should read:\n" << table;
}

TEST_F(Jist, PlanFilesRoundTrip) {
  TestProblem s = MakeSetup("iiwa14", "reflex", "table", 1);
  JistWorkspace ws(s.planning);
  Rng rng(1);
  const PlanResult r = SolveJist(s.planning, JistSettings{}, Termination::AfterIterations(3000), ws, rng);
  ASSERT_TRUE(r.solved());
  const std::string path = testing::TempDir() + "/plan.json";
  WritePlanFile(MakePlanFile(s.manipulation, r, "jist", "plan.scene.xml"), path);
  const PlanFile f = ReadPlanFile(path);
  EXPECT_EQ(f.status, "solved");
  EXPECT_EQ(f.joints, s.planning.robot->joint_names());
  ASSERT_EQ(f.path.size(), r.path.size());
  EXPECT_LT((f.path.back() - r.path.back()).norm(), 1e-12);
  EXPECT_EQ(f.goals.size(), s.planning.goals.size());
  EXPECT_FALSE(f.attached_body.has_value());
  EXPECT_DOUBLE_EQ(f.cost, r.cost);
  EXPECT_EQ(f.solutions.size(), r.history.size());
  std::ofstream(path) << "{\"format\": \"jist-plan/9\"}";
  EXPECT_THROW(ReadPlanFile(path), InputError);
}

// The fields of a plan file that are not what they must be, each an InputError naming the
// file and the field, never a crash: found by fuzzing the reader (tests/fuzz/fuzz_plan.cc).
TEST(PlanFiles, MalformedValuesAreInputErrorsNamingTheField) {
  const std::string path = testing::TempDir() + "/malformed_plan.json";
  auto error_of = [&](const std::string& text) {
    std::ofstream(path) << text;
    try {
      ReadPlanFile(path);
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("no InputError");
  };
  // A plan `jist plan` wrote (the fuzz seed), with one field changed at a time.
  nlohmann::json good;
  std::ifstream(std::string(JIST_SOURCE_DIR) + "/tests/fuzz/corpus/fuzz_plan/plan_pick_small.json") >> good;
  ASSERT_EQ(error_of(good.dump()), "no InputError");
  const std::vector<std::tuple<std::string, nlohmann::json, std::string>> bad = {
      // Floats out of the integer's range: converting them was undefined behaviour.
      {"seed", 1e300, "seed is 1e+300; it must be a whole number from 0 to 18446744073709551615"},
      {"seed", -1, "seed is -1"},
      {"seed", 2.5, "seed is 2.5"},
      {"goal_index", -1e300, "goal_index is -1e+300; it must be a whole number"},
      {"goal_index", 2, "goal_index is 2; it must be -1 (none) or the index of one of the 2 goals"},
      {"goal_finals", nlohmann::json::array(), "goal_finals must be an array of one pose per goal (2)"},
      {"counters", nlohmann::json::object({{"iterations", 1e300}}), "counters 'iterations' is 1e+300"},
  };
  for (const auto& [field, value, message] : bad) {
    nlohmann::json doc = good;
    doc[field] = value;
    const std::string error = error_of(doc.dump());
    EXPECT_NE(error.find("malformed_plan.json"), std::string::npos) << error;
    EXPECT_NE(error.find(message), std::string::npos) << field << ": " << error;
  }
  // Without goal_finals (optional), each goal is its own final pose: the goals' arrays agree,
  // so writing the plan back reads no element past their end.
  nlohmann::json doc = good;
  doc.erase("goal_finals");
  std::ofstream(path) << doc.dump();
  const PlanFile f = ReadPlanFile(path);
  ASSERT_EQ(f.goal_finals.size(), f.goals.size());
  EXPECT_EQ(PlanFileJson(f)["goal_finals"].size(), f.goals.size());
  EXPECT_TRUE(f.goal_finals[1].translation().isApprox(f.goals[1].translation()));
}

}  // namespace
}  // namespace jist
