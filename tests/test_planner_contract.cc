// What every registered planner promises behind the planner interface (docs/adding-a-planner.md):
// it solves a small seeded problem within an iteration cap with a path that starts at the
// start, ends at a goal, passes MuJoCo's own contacts and costs what PathCost says; the same
// seed gives the same path; bad input, a spent budget and a cancel flag give the statuses every
// planner gives. And what the registry promises about each planner's settings: declared once,
// defaults inside their ranges, the help's defaults parsed back to the same settings.
#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdlib>
#include <iterator>
#include <map>
#include <memory>
#include <mutex>
#include <set>
#include <sstream>

#include <gtest/gtest.h>

#include "collision/checks.h"
#include "common/check.h"
#include "jist/ee_roadmap.h"
#include "kinematics/forward.h"
#include "kinematics/steering.h"
#include "manipulation/problem.h"
#include "planners/registry.h"
#include "planning/path_tools.h"
#include "support/test_support.h"

namespace jist {
namespace {

// JIST's end-effector roadmap for the problem below: small, so that building it (once per
// build tree, then cached) stays quick; the table's goals are in the open.
EeRoadmapPtr SmallRoadmap() {
  static const std::string dir = std::string(JIST_BINARY_DIR) + "/test-cache";
  CompositionRequest robot;
  robot.robot = "iiwa14";
  robot.gripper = "parallel";
  EeRoadmapSettings settings;
  settings.vertices = 1000;
  return LoadOrBuildRoadmap(robot, settings, dir, false);
}

// iiwa14 + parallel jaws, a pick on the table; with the roadmap for planners that need one, as
// `jist plan` and `jist bench` attach it. Built once per test program.
const PlanningProblem& EasyProblem(bool with_roadmap) {
  static std::mutex mutex;
  static std::map<bool, std::unique_ptr<PlanningProblem>> cache;
  std::lock_guard<std::mutex> lock(mutex);
  auto& slot = cache[with_roadmap];
  if (!slot) {
    SceneRequest r;
    r.robot = "iiwa14";
    r.gripper = "parallel";
    r.scene = "table";
    r.seed = 1;
    slot = std::make_unique<PlanningProblem>(MakePlanningProblem(MakeProblem(r, Task::kPick)));
    if (with_roadmap) slot->roadmap = SmallRoadmap();
  }
  return *slot;
}

struct PlannerCase {
  std::string name;
  uint64_t iterations;  // the cap for the easy problem
  // How far the reported cost may be from PathCost, relative: every planner reports PathCost
  // itself, whatever sums its search keeps.
  double cost_tolerance = 1e-12;
};
void PrintTo(const PlannerCase& c, std::ostream* os) { *os << c.name; }

class PlannerContract : public testing::MujocoTest,
                        public ::testing::WithParamInterface<PlannerCase> {
 protected:
  const PlannerInfo& Planner() const { return FindPlanner(GetParam().name); }
  const PlanningProblem& Easy() const { return EasyProblem(Planner().needs_roadmap); }
  PlanResult Solve(const PlanningProblem& p, uint64_t seed, const Termination& termination,
                   const PlannerOptions& options = {}) {
    Rng rng(seed);
    return Planner().solve(p, options, termination, rng);
  }
};

TEST_P(PlannerContract, SolvesAnEasyProblemWithAValidPathCostingWhatPathCostSays) {
  const PlanningProblem& p = Easy();
  ASSERT_FALSE(p.goals.empty());
  const PlanResult r = Solve(p, 1, Termination::AfterIterations(GetParam().iterations));
  ASSERT_EQ(r.status, PlanStatus::kSolved) << r.message;
  EXPECT_TRUE(r.message.empty());
  ASSERT_GE(r.path.size(), 2u);
  // Starts at the start, ends at a goal within the problem's tolerance.
  EXPECT_EQ(r.path.front(), p.q_start);
  Workspace kin(*p.robot);
  EXPECT_GE(r.goal_index, 0);
  EXPECT_EQ(ReachedGoal(p, kin, r.path.back()), r.goal_index);
  // Collision-free for our checker at the planners' resolution, and for MuJoCo at 5 mrad.
  CollisionWorkspace ws(*p.collision);
  for (size_t i = 1; i < r.path.size(); ++i) {
    EXPECT_TRUE(p.robot->WithinLimits(r.path[i]));
    EXPECT_TRUE(MotionFree(*p.collision, ws, r.path[i - 1], r.path[i], 0.02)) << "segment " << i;
  }
  const PathValidation v = ValidatePathWithMujoco(p, r.path);
  EXPECT_TRUE(v.valid) << v.reason;
  // Its cost is the DISP cost of the path; the history ends at it and only goes down.
  EXPECT_NEAR(r.cost, PathCost(p, kin, r.path), GetParam().cost_tolerance * r.cost);
  ASSERT_FALSE(r.history.empty());
  EXPECT_DOUBLE_EQ(r.history.back().cost, r.cost);
  EXPECT_DOUBLE_EQ(r.time_to_first, r.history.front().time);
  for (size_t i = 1; i < r.history.size(); ++i) {
    EXPECT_LT(r.history[i].cost, r.history[i - 1].cost);
    EXPECT_GE(r.history[i].time, r.history[i - 1].time);
    EXPECT_GE(r.history[i].iteration, r.history[i - 1].iteration);
  }
  // Counters.
  EXPECT_LE(r.counters.iterations, GetParam().iterations);
  EXPECT_GT(r.counters.iterations, 0u);
  EXPECT_GT(r.counters.configuration_checks, 0u);
  EXPECT_GT(r.counters.motion_checks, 0u);
  EXPECT_GT(r.counters.tree_size, 0u);
}

TEST_P(PlannerContract, TheSameSeedGivesTheSamePath) {
  const PlanningProblem& p = Easy();
  const uint64_t cap = GetParam().iterations / 2;
  const PlanResult a = Solve(p, 9, Termination::AfterIterations(cap));
  const PlanResult b = Solve(p, 9, Termination::AfterIterations(cap));
  ASSERT_EQ(a.status, b.status);
  ASSERT_EQ(a.path.size(), b.path.size());
  for (size_t i = 0; i < a.path.size(); ++i) EXPECT_EQ(a.path[i], b.path[i]) << "waypoint " << i;
  EXPECT_EQ(a.cost, b.cost);
  EXPECT_EQ(a.counters.iterations, b.counters.iterations);
  EXPECT_EQ(a.counters.configuration_checks, b.counters.configuration_checks);
  EXPECT_EQ(a.counters.tree_size, b.counters.tree_size);
  ASSERT_EQ(a.history.size(), b.history.size());
  for (size_t i = 0; i < a.history.size(); ++i) {
    EXPECT_EQ(a.history[i].cost, b.history[i].cost);
    EXPECT_EQ(a.history[i].iteration, b.history[i].iteration);
  }
}

TEST_P(PlannerContract, AnInvalidStartAndAnEmptyGoalSetAreStatuses) {
  PlanningProblem p = Easy();
  // Outside the joint limits.
  p.q_start[0] = p.robot->upper()[0] + 0.5;
  PlanResult r = Solve(p, 1, Termination::AfterIterations(100));
  EXPECT_EQ(r.status, PlanStatus::kInvalidStart);
  EXPECT_NE(r.message.find("outside"), std::string::npos) << r.message;
  EXPECT_TRUE(r.path.empty());
  // In collision: a configuration found by sampling.
  CollisionWorkspace ws(*p.collision);
  Rng rng(1);
  VecX q;
  do {
    q = RandomConfiguration(*p.robot, rng);
  } while (ConfigurationFree(*p.collision, ws, q));
  p.q_start = q;
  r = Solve(p, 1, Termination::AfterIterations(100));
  EXPECT_EQ(r.status, PlanStatus::kInvalidStart);
  EXPECT_NE(r.message.find("collision"), std::string::npos) << r.message;
  // No goal.
  p = Easy();
  p.goals.clear();
  r = Solve(p, 1, Termination::AfterIterations(100));
  EXPECT_EQ(r.status, PlanStatus::kNoGoal);
  EXPECT_TRUE(r.path.empty());
  // Wrong sizes.
  p = Easy();
  p.q_start = VecX::Zero(3);
  EXPECT_EQ(Solve(p, 1, Termination::AfterIterations(100)).status, PlanStatus::kInvalidInput);
}

TEST_P(PlannerContract, TheTerminationStopsItWithTheMatchingStatus) {
  const PlanningProblem& p = Easy();
  PlanResult r = Solve(p, 1, Termination::AfterIterations(0));
  EXPECT_EQ(r.status, PlanStatus::kIterationLimit);
  EXPECT_FALSE(r.message.empty());
  EXPECT_TRUE(r.path.empty());
  EXPECT_TRUE(r.history.empty());
  EXPECT_EQ(r.counters.iterations, 0u);
  std::atomic<bool> cancel{true};
  Termination cancelled;
  cancelled.SetCancelFlag(&cancel);
  r = Solve(p, 1, cancelled);
  EXPECT_EQ(r.status, PlanStatus::kCancelled);
  EXPECT_TRUE(r.path.empty());
}

TEST_P(PlannerContract, SettingsAreTypedAndUnknownNamesRejected) {
  const PlanningProblem& p = Easy();
  const std::string unknown =
      testing::InputErrorMessage([&] {
        Solve(p, 1, Termination::AfterIterations(10), {{"no_such_setting", "1"}});
      });
  EXPECT_NE(unknown.find("no_such_setting"), std::string::npos) << unknown;
  EXPECT_NE(unknown.find("resolution"), std::string::npos) << "lists the valid ones: " << unknown;
  const std::string range = testing::InputErrorMessage(
      [&] { Solve(p, 1, Termination::AfterIterations(10), {{"resolution", "-1"}}); });
  EXPECT_NE(range.find(GetParam().name + " setting resolution='-1'"), std::string::npos) << range;
  EXPECT_NE(range.find("a number in ["), std::string::npos) << "names the range: " << range;
  EXPECT_FALSE(testing::InputErrorMessage([&] {
                 Solve(p, 1, Termination::AfterIterations(10), {{"resolution", "fine"}});
               }).empty());
  // A valid value is taken.
  const PlanResult r = Solve(p, 1, Termination::AfterIterations(10), {{"resolution", "0.01"}});
  EXPECT_NE(r.status, PlanStatus::kInvalidInput);
}

const PlannerCase kPlanners[] = {
    {"jist", 1500},
    {"grasp-rrt", 3000},
    {"ik-birrt", 3000},
    {"rrtstar", 1500},
    {"chomp", 1500},
};

INSTANTIATE_TEST_SUITE_P(Planners, PlannerContract, ::testing::ValuesIn(kPlanners),
                         [](const auto& info) {
                           std::string name = info.param.name;
                           std::replace(name.begin(), name.end(), '-', '_');
                           return name;
                         });

// Every registered planner is in the suite above.
TEST(PlannerContractCoverage, EveryRegisteredPlannerIsInTheSuite) {
  for (const PlannerInfo& p : Planners()) {
    const bool listed = std::any_of(std::begin(kPlanners), std::end(kPlanners),
                                    [&](const PlannerCase& c) { return c.name == p.name; });
    EXPECT_TRUE(listed) << p.name << " is not in kPlanners, the PlannerContract suite";
  }
}

// --- the registry's settings -----------------------------------------------------------------

// "a=1, b=2" as options.
PlannerOptions OptionsOf(const std::string& list) {
  PlannerOptions options;
  std::stringstream in(list);
  std::string pair;
  while (std::getline(in, pair, ',')) {
    pair.erase(0, pair.find_first_not_of(' '));
    const size_t eq = pair.find('=');
    if (eq == std::string::npos) {
      ADD_FAILURE() << "'" << pair << "' in '" << list << "' is not name=value";
      continue;
    }
    options[pair.substr(0, eq)] = pair.substr(eq + 1);
  }
  return options;
}

PlannerOptions DefaultsOf(const PlannerInfo& p) {
  PlannerOptions options;
  for (const SettingInfo& s : p.settings) options[s.name] = s.default_value;
  return options;
}

TEST(PlannerSettings, EachIsNamedOnceWithADefaultInsideItsRangeAndAMeaning) {
  for (const PlannerInfo& p : Planners()) {
    SCOPED_TRACE(p.name);
    EXPECT_FALSE(p.description.empty());
    EXPECT_TRUE(static_cast<bool>(p.solve));
    ASSERT_TRUE(static_cast<bool>(p.resolve_settings)) << "settings without their parser";
    ASSERT_FALSE(p.settings.empty());
    std::set<std::string> names;
    for (const SettingInfo& s : p.settings) {
      SCOPED_TRACE(s.name);
      EXPECT_TRUE(names.insert(s.name).second) << "declared twice";
      EXPECT_FALSE(s.name.empty());
      EXPECT_EQ(s.name.find_first_of("=, :"), std::string::npos) << "not a --set name";
      EXPECT_FALSE(s.meaning.empty());
      if (s.kind == SettingKind::kFlag) {
        EXPECT_TRUE(s.default_value == "true" || s.default_value == "false") << s.default_value;
        continue;
      }
      char* end = nullptr;
      const double v = std::strtod(s.default_value.c_str(), &end);
      ASSERT_TRUE(!s.default_value.empty() && *end == '\0') << "'" << s.default_value << "'";
      EXPECT_LT(s.lo, s.hi);
      EXPECT_GE(v, s.lo) << "the default is below the range " << s.Accepts();
      EXPECT_LE(v, s.hi) << "the default is above the range " << s.Accepts();
      if (s.kind == SettingKind::kInteger) {
        EXPECT_EQ(v, std::floor(v));
        EXPECT_EQ(s.lo, std::floor(s.lo));
        EXPECT_EQ(s.hi, std::floor(s.hi));
      }
    }
  }
}

TEST(PlannerSettings, TheHelpsDefaultsParseBackToTheDefaults) {
  for (const PlannerInfo& p : Planners()) {
    SCOPED_TRACE(p.name);
    ASSERT_TRUE(static_cast<bool>(p.resolve_settings));
    const PlannerOptions defaults = DefaultsOf(p);
    EXPECT_EQ(p.resolve_settings({}), defaults) << "no options: every default";
    const std::string help = SettingsDefaults(p.settings);
    EXPECT_EQ(p.resolve_settings(OptionsOf(help)), defaults) << help;
  }
}

// A setting moves its own member and no other's: two names bound to one member, or a value
// written to the wrong one, show here.
TEST(PlannerSettings, EachSettingSetsItsOwnValueAndNoOther) {
  for (const PlannerInfo& p : Planners()) {
    SCOPED_TRACE(p.name);
    ASSERT_TRUE(static_cast<bool>(p.resolve_settings));
    const PlannerOptions defaults = DefaultsOf(p);
    for (const SettingInfo& s : p.settings) {
      SCOPED_TRACE(s.name);
      std::string value;
      if (s.kind == SettingKind::kFlag) {
        value = s.default_value == "true" ? "false" : "true";
      } else {
        const double v = std::strtod(s.default_value.c_str(), nullptr);
        value = FormatSettingValue(v == s.hi ? s.lo : s.hi);
      }
      PlannerOptions expected = defaults;
      expected[s.name] = value;
      EXPECT_EQ(p.resolve_settings({{s.name, value}}), expected);
    }
  }
}

TEST(PlannerSettings, BadValuesAndUnknownNamesAreInputErrorsThatSayWhatIsAllowed) {
  for (const PlannerInfo& p : Planners()) {
    SCOPED_TRACE(p.name);
    ASSERT_TRUE(static_cast<bool>(p.resolve_settings));
    const std::string unknown =
        testing::InputErrorMessage([&] { p.resolve_settings({{"no_such_setting", "1"}}); });
    EXPECT_NE(unknown.find(p.name + " has no setting 'no_such_setting'"), std::string::npos)
        << unknown;
    for (const SettingInfo& s : p.settings) {
      SCOPED_TRACE(s.name);
      EXPECT_NE(unknown.find(s.name), std::string::npos) << "lists every name: " << unknown;
      std::vector<std::string> bad = {"", "x"};
      if (s.kind != SettingKind::kFlag) {
        const double margin = std::max(1.0, std::abs(s.hi));
        bad.push_back(FormatSettingValue(s.hi + margin));
        bad.push_back(FormatSettingValue(s.lo - std::max(1.0, std::abs(s.lo))));
        bad.push_back("nan");
        if (s.kind == SettingKind::kInteger && s.lo + 0.5 < s.hi) {
          bad.push_back(FormatSettingValue(s.lo + 0.5));
        }
      } else {
        bad.push_back("2");
      }
      for (const std::string& value : bad) {
        const std::string what =
            testing::InputErrorMessage([&] { p.resolve_settings({{s.name, value}}); });
        EXPECT_NE(what.find(StrCat(p.name, " setting ", s.name, "='", value, "': expected ",
                                   s.Accepts())),
                  std::string::npos)
            << "'" << value << "': " << what;
      }
    }
  }
}

TEST(PlannerSettings, ValuesAreWrittenAsTheyParseBack) {
  for (double v : {0.02, 1e-4, 1e9, 1e6, 100000.0, 0.1, 1.1, 3.0, -1.0, 0.0, 1e-6, 2.5e-7}) {
    const std::string text = FormatSettingValue(v);
    EXPECT_EQ(std::strtod(text.c_str(), nullptr), v) << text;
  }
  EXPECT_EQ(FormatSettingValue(0.02), "0.02");
  EXPECT_EQ(FormatSettingValue(1e-4), "1e-4");
  EXPECT_EQ(FormatSettingValue(1e9), "1e9");
  EXPECT_EQ(FormatSettingValue(40.0), "40");
  EXPECT_EQ(FormatSettingValue(-1.0), "-1");
  EXPECT_EQ(FormatSettingValue(true), "true");
}

}  // namespace
}  // namespace jist
