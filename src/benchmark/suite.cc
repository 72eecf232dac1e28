#include "benchmark/suite.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstring>
#include <set>

#include "common/check.h"
#include "jist/ee_roadmap.h"
#include "model/catalog.h"
#include "model/menagerie.h"
#include "planners/registry.h"
#include "scene/families.h"

namespace jist::bench {
namespace {

BenchSetup Setup(Task task, const std::string& robot, const std::string& gripper,
                 const std::string& scene) {
  BenchSetup s;
  std::string where = scene;
  std::replace(where.begin(), where.end(), ':', '_');  // family:cubbies -> family_cubbies
  s.id = StrCat(TaskName(task), "_", robot, "_", gripper, "_", where);
  s.robot = robot;
  s.gripper = gripper;
  s.scene = scene;
  s.task = task;
  return s;
}

std::vector<std::string> AllPlannerNames() {
  std::vector<std::string> names;
  for (const PlannerInfo& p : Planners()) names.push_back(p.name);
  return names;
}

}  // namespace

const char* CheckpointAxisName(CheckpointAxis axis) {
  return axis == CheckpointAxis::kTime ? "time" : "iterations";
}

std::vector<std::string> SuiteNames() { return {"paper", "quick", "tiny", "families"}; }

std::vector<BenchSetup> PaperSetups() {
  std::vector<BenchSetup> setups;
  // Picks (the paper's Fig. 4): four robot + end effector pairs, each on the table and shelf.
  const std::pair<const char*, const char*> picks[] = {
      {"iiwa14", "reflex"}, {"baxter", "parallel"}, {"sda10f", "reflex"}, {"sda10f", "vacuum"}};
  for (const auto& [robot, gripper] : picks) {
    for (const char* scene : {"table", "shelf"}) {
      setups.push_back(Setup(Task::kPick, robot, gripper, scene));
    }
  }
  // Places (Fig. 6): the SDA10F with the vacuum cup on both.
  for (const char* scene : {"table", "shelf"}) {
    setups.push_back(Setup(Task::kPlace, "sda10f", "vacuum", scene));
  }
  return setups;
}

std::vector<double> DefaultCheckpoints(CheckpointAxis axis, double budget) {
  static const double kFractions[] = {1.0 / 60, 1.0 / 30, 1.0 / 15, 1.0 / 6, 1.0 / 3, 2.0 / 3, 1.0};
  std::vector<double> out;
  for (double f : kFractions) {
    double c = f * budget;
    if (axis == CheckpointAxis::kIterations) {
      c = std::max(1.0, std::round(c));
    } else {
      c = std::round(c * 1e6) / 1e6;  // 0.5 rather than 0.49999999999999994
    }
    if (out.empty() || c > out.back()) out.push_back(c);
  }
  return out;
}

BenchSuite BuiltinSuite(const std::string& name) {
  BenchSuite s;
  s.name = name;
  s.planners = AllPlannerNames();
  s.planner_settings["jist"] = {{"kappa", "20"}};
  const std::vector<BenchSetup> paper = PaperSetups();
  if (name == "paper") {
    s.setups = paper;
    s.trials = 50;
    s.time_limit = 30;
    s.roadmap_vertices = 25000;
  } else if (name == "quick") {
    s.setups = {paper[0], paper[9]};  // iiwa14 pick on the table, sda10f place on the shelf
    s.trials = 5;
    s.time_limit = 2;
    s.roadmap_vertices = 5000;
  } else if (name == "families") {
    // Picks of the paper's robot + end effector pairs in every scene family, each trial's
    // furniture drawn by its seed.
    const std::pair<const char*, const char*> picks[] = {
        {"iiwa14", "reflex"}, {"baxter", "parallel"}, {"sda10f", "reflex"}, {"sda10f", "vacuum"}};
    for (const std::string& family : SceneFamilyNames()) {
      for (const auto& [robot, gripper] : picks) {
        s.setups.push_back(Setup(Task::kPick, robot, gripper, kFamilyPrefix + family));
      }
    }
    s.trials = 10;
    s.time_limit = 5;
    s.roadmap_vertices = 25000;
  } else if (name == "tiny") {
    s.setups = {paper[0], paper[8]};  // iiwa14 pick on the table, sda10f place on the table
    s.trials = 2;
    s.time_limit = 60;  // a safety deadline only: the iteration cap decides
    s.iteration_limit = 300;
    s.roadmap_vertices = 2000;
  } else {
    throw InputError(StrCat("--suite: unknown suite '", name, "'; valid suites: ",
                            JoinNames(SuiteNames())));
  }
  s.checkpoints = DefaultCheckpoints(
      s.axis(), s.axis() == CheckpointAxis::kTime ? s.time_limit : double(s.iteration_limit));
  return s;
}

void SelectSetups(BenchSuite& suite, const std::vector<std::string>& ids) {
  std::vector<std::string> valid;
  for (const BenchSetup& s : suite.setups) valid.push_back(s.id);
  for (const std::string& id : ids) {
    if (std::find(valid.begin(), valid.end(), id) == valid.end()) {
      throw InputError(StrCat("--setups: suite '", suite.name, "' has no setup '", id,
                              "'; its setups: ", JoinNames(valid)));
    }
  }
  std::vector<BenchSetup> kept;
  for (const BenchSetup& s : suite.setups) {
    if (std::find(ids.begin(), ids.end(), s.id) != ids.end()) kept.push_back(s);
  }
  suite.setups = std::move(kept);
}

namespace {

// The short name of a robot or end effector in a setup id: an id as it is, a file or a
// Menagerie model by its file's id (FileId: the stem, or the folder of a robot.xml), with
// anything but letters, digits, '-' and '_' as '_'.
std::string IdPart(const std::string& name) {
  std::string part = name;
  if (part.rfind(kMenageriePrefix, 0) == 0) part = part.substr(std::strlen(kMenageriePrefix));
  part = FileId(part);
  for (char& c : part) {
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '-' && c != '_') c = '_';
  }
  return part;
}

}  // namespace

void UsePairs(BenchSuite& suite, const std::vector<RobotPair>& pairs) {
  if (pairs.empty()) throw InputError("--robots: no ROBOT+GRIPPER pair given");
  for (const RobotPair& p : pairs) {
    if (p.robot.empty() || p.gripper.empty()) {
      throw InputError(StrCat("--robots '", p.robot, "+", p.gripper,
                              "': expected ROBOT+GRIPPER, e.g. menagerie:universal_robots_ur5e+parallel"));
    }
  }
  std::vector<std::pair<Task, std::string>> places;  // (task, scene), in the suite's order
  for (const BenchSetup& s : suite.setups) {
    if (std::find(places.begin(), places.end(), std::make_pair(s.task, s.scene)) == places.end()) {
      places.emplace_back(s.task, s.scene);
    }
  }
  std::vector<BenchSetup> setups;
  for (const auto& [task, scene] : places) {
    for (const RobotPair& p : pairs) {
      BenchSetup s = Setup(task, IdPart(p.robot), IdPart(p.gripper), scene);
      s.robot = p.robot;
      s.gripper = p.gripper;
      setups.push_back(s);
    }
  }
  suite.setups = std::move(setups);
}

void ValidateSuite(const BenchSuite& s) {
  if (s.setups.empty()) throw InputError("--setups: the suite has no setups");
  std::set<std::string> ids;
  for (const BenchSetup& setup : s.setups) {
    if (setup.id.empty() || setup.id.find_first_of("/\\ ,") != std::string::npos) {
      throw InputError(StrCat("setup id '", setup.id, "': must be non-empty, without '/', "
                              "'\\', ',' or spaces"));
    }
    if (!ids.insert(setup.id).second) {
      throw InputError(StrCat("--setups: setup '", setup.id, "' is listed twice"));
    }
  }
  if (s.trials < 1 || s.trials > 1000000) {
    throw InputError(StrCat("--trials ", s.trials, ": expected 1 .. 1000000"));
  }
  if (!std::isfinite(s.time_limit) || s.time_limit < 0) {
    throw InputError(StrCat("--time ", s.time_limit, ": expected a non-negative number of seconds"));
  }
  if (s.time_limit == 0 && s.iteration_limit == 0) {
    throw InputError("--time 0: give a positive time or --iterations");
  }
  if (s.roadmap_vertices < 10 || s.roadmap_vertices > kMaxRoadmapVertices) {
    throw InputError(StrCat("--roadmap-vertices ", s.roadmap_vertices, ": expected 10 .. ",
                            kMaxRoadmapVertices));
  }
  if (s.checkpoints.empty()) throw InputError("--checkpoints: give at least one checkpoint");
  const double budget =
      s.axis() == CheckpointAxis::kTime ? s.time_limit : double(s.iteration_limit);
  for (size_t i = 0; i < s.checkpoints.size(); ++i) {
    const double c = s.checkpoints[i];
    if (!std::isfinite(c) || c <= 0 || c > budget * (1 + 1e-9) ||
        (i > 0 && c <= s.checkpoints[i - 1])) {
      throw InputError(StrCat("--checkpoints: value ", c, " (", CheckpointAxisName(s.axis()),
                              "): checkpoints must increase, be positive and within the budget ",
                              budget));
    }
  }
  if (s.planners.empty()) throw InputError("--planners: no planner given");
  std::set<std::string> names;
  for (const std::string& p : s.planners) {
    FindPlanner(p);  // throws, listing the registry's names
    if (!names.insert(p).second) {
      throw InputError(StrCat("--planners: planner '", p, "' is listed twice"));
    }
  }
  // The settings of the planners that run are checked here, before any trial runs, as each
  // trial's planner would check them (a suite's settings for a planner left out are unused).
  for (const auto& [planner, options] : s.planner_settings) {
    if (names.count(planner) == 0) continue;
    const PlannerInfo& info = FindPlanner(planner);
    if (info.resolve_settings) info.resolve_settings(options);
  }
}

Shard ParseShard(const std::string& text) {
  const auto bad = [&] {
    return InputError(StrCat("--shard '", text, "': expected I/N with 0 <= I < N, e.g. 0/4"));
  };
  const size_t slash = text.find('/');
  if (slash == std::string::npos) throw bad();
  const std::string a = text.substr(0, slash), b = text.substr(slash + 1);
  const auto all_digits = [](const std::string& t) {
    return !t.empty() && t.size() < 9 &&
           std::all_of(t.begin(), t.end(), [](char c) { return c >= '0' && c <= '9'; });
  };
  if (!all_digits(a) || !all_digits(b)) throw bad();
  Shard s{std::stoi(a), std::stoi(b)};
  if (s.count < 1 || s.index >= s.count) throw bad();
  return s;
}

}  // namespace jist::bench
