#include "planning/plan_file.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <limits>
#include <optional>

#include <nlohmann/json.hpp>

#include "common/check.h"
#include "common/json_read.h"
#include "common/json_integer.h"
#include "model/catalog.h"

namespace jist {
namespace {

using nlohmann::json;

json PoseJson(const Transform& X) {
  double q[4];
  QuatWxyz(X, q);
  return {{"pos", {X.translation().x(), X.translation().y(), X.translation().z()}},
          {"quat", {q[0], q[1], q[2], q[3]}}};
}

// JSON has no infinity: an unsolved plan's cost is null.
json Number(double v) { return std::isfinite(v) ? json(v) : json(nullptr); }

[[noreturn]] void Bad(const std::string& path, const std::string& field, const std::string& what) {
  throw InputError(StrCat("plan file '", path, "': ", field, " ", what));
}

const json& Field(const json& doc, const char* name, const std::string& path) {
  auto it = doc.find(name);
  if (it == doc.end()) Bad(path, name, "is missing");
  return *it;
}

// A whole number of the field, in T's range.
template <class T>
T Integer(const json& j, const std::string& path, const std::string& field) {
  if (const std::optional<T> v = JsonInteger<T>(j)) return *v;
  Bad(path, field, StrCat("is ", JsonExcerpt(j), "; it must be a whole number from ",
                          +std::numeric_limits<T>::lowest(), " to ", +std::numeric_limits<T>::max()));
}

Transform ReadPose(const json& j, const std::string& path, const std::string& field) {
  if (!j.is_object() || !j.contains("pos") || !j.contains("quat") || !j["pos"].is_array() ||
      j["pos"].size() != 3 || !j["quat"].is_array() || j["quat"].size() != 4) {
    Bad(path, field, "must be {\"pos\": [x, y, z], \"quat\": [w, x, y, z]}");
  }
  double p[3], q[4];
  for (int i = 0; i < 3; ++i) p[i] = j["pos"][i].get<double>();
  for (int i = 0; i < 4; ++i) q[i] = j["quat"][i].get<double>();
  return TransformFromPosQuat(p, q);
}

}  // namespace

std::string PortableName(const std::string& name) {
  const std::filesystem::path path(name);
  if (name.rfind("menagerie:", 0) == 0 ||
      (name.find('/') == std::string::npos && path.extension().empty())) {
    return name;
  }
  return std::filesystem::absolute(path).lexically_normal().string();
}

PlanFile MakePlanFile(const ManipulationProblem& problem, const PlanResult& result,
                      const std::string& planner, const std::string& scene_file) {
  PlanFile f;
  const SceneRequest& request = problem.scene.request;
  f.scene = scene_file;
  f.robot = PortableName(request.robot);
  f.gripper = PortableName(request.gripper);
  f.arm = problem.robot->arm();
  f.flange = request.flange;
  f.scene_name = PortableName(request.scene);
  f.task = TaskName(problem.task);
  f.seed = problem.scene.request.seed;
  f.planner = planner;
  f.status = PlanStatusName(result.status);
  f.message = result.message;
  f.joints = problem.robot->joint_names();
  f.path = result.path;
  for (const GoalPose& g : problem.goals) {
    f.goals.push_back(g.X_WG);
    f.goal_finals.push_back(g.X_WG_final);
    f.goal_preshapes.push_back(g.grasp.preshape);
    f.goal_kinds.push_back(g.grasp.kind);
  }
  f.goal_index = result.goal_index;
  if (problem.attached_body >= 0) {
    f.attached_body = mj_id2name(problem.robot->mj(), mjOBJ_BODY, problem.attached_body);
    f.X_TO = problem.X_TO;
  }
  f.cost = result.cost;
  f.time_to_first = result.time_to_first;
  f.solutions = result.history;
  f.counters = result.counters;
  return f;
}

json PlanFileJson(const PlanFile& f) {
  json doc;
  doc["format"] = "jist-plan/1";
  doc["scene"] = f.scene;
  doc["robot"] = f.robot;
  doc["gripper"] = f.gripper;
  doc["arm"] = f.arm;
  if (!f.flange.empty()) doc["flange"] = f.flange;
  doc["scene_name"] = f.scene_name;
  doc["task"] = f.task;
  doc["seed"] = f.seed;
  doc["planner"] = f.planner;
  doc["status"] = f.status;
  if (!f.message.empty()) doc["message"] = f.message;
  doc["joints"] = f.joints;
  json waypoints = json::array();
  for (const VecX& q : f.path) waypoints.push_back(std::vector<double>(q.data(), q.data() + q.size()));
  doc["path"] = waypoints;
  doc["tcp_site"] = f.tcp_site;
  json goals = json::array(), finals = json::array();
  for (size_t i = 0; i < f.goals.size(); ++i) {
    goals.push_back(PoseJson(f.goals[i]));
    json g = PoseJson(f.goal_finals[i]);
    g["preshape"] = f.goal_preshapes[i];
    g["kind"] = f.goal_kinds[i];
    finals.push_back(g);
  }
  doc["goals"] = goals;
  doc["goal_finals"] = finals;
  doc["goal_index"] = f.goal_index;
  if (f.attached_body) {
    json a = PoseJson(f.X_TO);
    a["body"] = *f.attached_body;
    doc["attached"] = a;
  } else {
    doc["attached"] = nullptr;
  }
  doc["cost"] = Number(f.cost);
  doc["time_to_first"] = f.time_to_first >= 0 ? json(f.time_to_first) : json(nullptr);
  json solutions = json::array();
  for (const Improvement& s : f.solutions) {
    solutions.push_back({{"time", s.time}, {"cost", s.cost}, {"iteration", s.iteration}});
  }
  doc["solutions"] = solutions;
  doc["counters"] = PlanCountersJson(f.counters);
  return doc;
}

void WritePlanFile(const PlanFile& f, const std::string& path) {
  // Written beside the destination and renamed over it, so a failed write leaves what was there.
  const std::string partial = path + ".partial";
  {
    std::ofstream out(partial);
    if (!out) throw InputError(StrCat("--out: cannot write '", path, "'"));
    out << PlanFileJson(f).dump(1) << "\n";
    if (!out.flush()) {
      std::remove(partial.c_str());
      throw InputError(StrCat("--out: cannot write '", path, "'"));
    }
  }
  if (std::rename(partial.c_str(), path.c_str()) != 0) {
    std::remove(partial.c_str());
    throw InputError(StrCat("--out: cannot write '", path, "'"));
  }
}

PlanFile ReadPlanFile(const std::string& path) {
  const json doc = ReadJsonFile(path, StrCat("plan file '", path, "'"));
  if (!doc.is_object()) Bad(path, "the document", "must be a JSON object");
  const json& format = Field(doc, "format", path);
  if (format != "jist-plan/1") {
    Bad(path, "format", StrCat("is ", JsonExcerpt(format), "; this version reads \"jist-plan/1\""));
  }
  static const std::vector<std::string> kFields = {
      "format", "scene", "robot", "gripper", "arm", "flange", "scene_name", "task", "seed",
      "planner", "status", "message", "joints", "tcp_site", "path", "goals", "goal_finals",
      "goal_index", "attached", "cost", "time_to_first", "solutions", "counters"};
  for (const auto& [key, value] : doc.items()) {
    if (std::find(kFields.begin(), kFields.end(), key) == kFields.end()) {
      Bad(path, key.size() > 64 ? key.substr(0, 64) + "..." : key,
          StrCat("is not a field of jist-plan/1", DidYouMean(key, kFields)));
    }
  }
  PlanFile f;
  std::string field;  // the field being read, for the message of a type error
  const auto get = [&](const char* name) -> const json& {
    field = name;
    return Field(doc, name, path);
  };
  try {
    f.scene = get("scene").get<std::string>();
    f.robot = get("robot").get<std::string>();
    f.gripper = get("gripper").get<std::string>();
    f.arm = get("arm").get<std::string>();
    if (doc.contains("flange")) f.flange = get("flange").get<std::string>();
    f.scene_name = get("scene_name").get<std::string>();
    f.task = get("task").get<std::string>();
    f.seed = Integer<uint64_t>(get("seed"), path, "seed");
    f.planner = get("planner").get<std::string>();
    f.status = get("status").get<std::string>();
    f.joints = get("joints").get<std::vector<std::string>>();
    f.tcp_site = get("tcp_site").get<std::string>();
    for (const json& w : get("path")) {
      const std::vector<double> q = w.get<std::vector<double>>();
      if (q.size() != f.joints.size()) {
        Bad(path, "path", StrCat("has a waypoint of ", q.size(), " values for ", f.joints.size(),
                                 " joints"));
      }
      f.path.push_back(Eigen::Map<const VecX>(q.data(), static_cast<int>(q.size())));
    }
    const json& goals = get("goals");
    for (size_t i = 0; i < goals.size(); ++i) f.goals.push_back(ReadPose(goals[i], path, StrCat("goals[", i, "]")));
    // One final pose per goal, so the goals' arrays always have one size; a file without
    // them gives each goal its own pose, preshape 0 and no kind.
    if (doc.contains("goal_finals")) {
      field = "goal_finals";
      const json& finals = doc["goal_finals"];
      if (!finals.is_array() || finals.size() != f.goals.size()) {
        Bad(path, "goal_finals", StrCat("must be an array of one pose per goal (", f.goals.size(), ")"));
      }
      for (size_t i = 0; i < finals.size(); ++i) {
        const json& g = finals[i];
        f.goal_finals.push_back(ReadPose(g, path, StrCat("goal_finals[", i, "]")));
        f.goal_preshapes.push_back(g.value("preshape", 0.0));
        f.goal_kinds.push_back(g.value("kind", std::string()));
      }
    } else {
      f.goal_finals = f.goals;
      f.goal_preshapes.assign(f.goals.size(), 0.0);
      f.goal_kinds.assign(f.goals.size(), std::string());
    }
    field = "goal_index";
    f.goal_index = doc.contains("goal_index") ? Integer<int>(doc["goal_index"], path, "goal_index") : -1;
    if (f.goal_index < -1 || f.goal_index >= static_cast<int>(f.goals.size())) {
      Bad(path, "goal_index", StrCat("is ", f.goal_index, "; it must be -1 (none) or the index of "
                                     "one of the ", f.goals.size(), " goals"));
    }
    const json& attached = get("attached");
    if (!attached.is_null()) {
      f.attached_body = attached.at("body").get<std::string>();
      f.X_TO = ReadPose(attached, path, "attached");
    }
    const json& cost = get("cost");
    f.cost = cost.is_null() ? std::numeric_limits<double>::infinity() : cost.get<double>();
    const json& ttf = get("time_to_first");
    f.time_to_first = ttf.is_null() ? -1 : ttf.get<double>();
    for (const json& s : get("solutions")) {
      const uint64_t iteration =
          s.contains("iteration") ? Integer<uint64_t>(s["iteration"], path, "solutions[].iteration") : 0;
      f.solutions.push_back({s.at("time").get<double>(), s.at("cost").get<double>(), iteration});
    }
    if (doc.contains("counters")) {
      try {
        f.counters = PlanCountersFromJson(get("counters"));
      } catch (const InputError& e) {
        Bad(path, "counters", e.what());
      }
    }
  } catch (const json::exception& e) {
    // nlohmann's text after its "[json.exception.type_error.302] " tag.
    const std::string what = e.what();
    const size_t tag = what.find("] ");
    throw InputError(StrCat("plan file '", path, "': field '", field, "' has the wrong type: ",
                            tag == std::string::npos ? what : what.substr(tag + 2)));
  }
  return f;
}

namespace {

// Every counter, once: its name in the files and its member.
struct CounterField {
  const char* name;
  uint64_t PlanCounters::*count;
  double PlanCounters::*seconds;
};
constexpr CounterField kCounterFields[] = {
    {"iterations", &PlanCounters::iterations, nullptr},
    {"configuration_checks", &PlanCounters::configuration_checks, nullptr},
    {"gripper_checks", &PlanCounters::gripper_checks, nullptr},
    {"motion_checks", &PlanCounters::motion_checks, nullptr},
    {"tree_size", &PlanCounters::tree_size, nullptr},
    {"rejected_collision", &PlanCounters::rejected_collision, nullptr},
    {"rejected_bound", &PlanCounters::rejected_bound, nullptr},
    {"rejected_follow_up", &PlanCounters::rejected_follow_up, nullptr},
    {"rejected_solutions", &PlanCounters::rejected_solutions, nullptr},
    {"steer_failures", &PlanCounters::steer_failures, nullptr},
    {"astar_expansions", &PlanCounters::astar_expansions, nullptr},
    {"ik_attempts", &PlanCounters::ik_attempts, nullptr},
    {"ik_goals", &PlanCounters::ik_goals, nullptr},
    {"shortcuts", &PlanCounters::shortcuts, nullptr},
    {"retargets", &PlanCounters::retargets, nullptr},
    {"retargeted", &PlanCounters::retargeted, nullptr},
    {"refocuses", &PlanCounters::refocuses, nullptr},
    {"time_astar", nullptr, &PlanCounters::time_astar},
    {"time_tree", nullptr, &PlanCounters::time_tree},
    {"time_total", nullptr, &PlanCounters::time_total},
};

}  // namespace

nlohmann::json PlanCountersJson(const PlanCounters& c) {
  json doc = json::object();
  for (const CounterField& f : kCounterFields) {
    if (f.count != nullptr) {
      doc[f.name] = c.*f.count;
    } else {
      doc[f.name] = c.*f.seconds;
    }
  }
  return doc;
}

PlanCounters PlanCountersFromJson(const nlohmann::json& doc) {
  PlanCounters c;
  if (!doc.is_object()) return c;
  for (const CounterField& f : kCounterFields) {
    if (!doc.contains(f.name)) continue;
    if (f.count != nullptr) {
      const std::optional<uint64_t> count = JsonInteger<uint64_t>(doc[f.name]);
      if (!count) {
        throw InputError(StrCat("'", f.name, "' is ", doc[f.name].dump(),
                                "; it must be a whole number from 0 to 2^64 - 1"));
      }
      c.*f.count = *count;
    } else {
      c.*f.seconds = doc[f.name].get<double>();
    }
  }
  return c;
}

}  // namespace jist
