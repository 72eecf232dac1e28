#include "testbed/request_json.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include <nlohmann/json.hpp>

#include "common/check.h"

namespace jist {
namespace {

using nlohmann::json;

const std::vector<std::string>& FieldNames() {
  static const std::vector<std::string> names = {
      "robot",          "gripper",    "arm",          "flange",     "scene",      "seed",
      "task",           "objects",    "clearance",    "planner",    "settings",
      "time",           "iterations", "first_solution", "paper_goal_test",
      "roadmap_vertices", "cache_dir", "execute",     "video",      "frames_dir",
      "replay",         "image_check", "image_sheet", "width",      "height",
      "verbose"};
  return names;
}

size_t EditDistance(const std::string& a, const std::string& b) {
  std::vector<size_t> row(b.size() + 1);
  for (size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (size_t i = 1; i <= a.size(); ++i) {
    size_t diagonal = row[0];
    row[0] = i;
    for (size_t j = 1; j <= b.size(); ++j) {
      const size_t up = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] != b[j - 1])});
      diagonal = up;
    }
  }
  return row[b.size()];
}

[[noreturn]] void Bad(const std::string& field, const json& value, const std::string& allowed) {
  throw InputError(StrCat("request field '", field, "': ", value.dump(), " ", allowed));
}

std::string String(const json& doc, const std::string& field, const std::string& fallback) {
  if (!doc.contains(field)) return fallback;
  const json& v = doc[field];
  if (!v.is_string()) Bad(field, v, "is not a string");
  return v.get<std::string>();
}

bool Bool(const json& doc, const std::string& field, bool fallback) {
  if (!doc.contains(field)) return fallback;
  const json& v = doc[field];
  if (!v.is_boolean()) Bad(field, v, "is not true or false");
  return v.get<bool>();
}

double Number(const json& doc, const std::string& field, double fallback, double lo, double hi) {
  if (!doc.contains(field)) return fallback;
  const json& v = doc[field];
  if (!v.is_number()) Bad(field, v, "is not a number");
  const double x = v.get<double>();
  if (!(x >= lo && x <= hi)) Bad(field, v, StrCat("is outside ", lo, "..", hi));
  return x;
}

// An integer field: a JSON integer (or a float with no fraction) within lo..hi.
uint64_t Unsigned(const json& doc, const std::string& field, uint64_t fallback, uint64_t lo,
                  uint64_t hi) {
  if (!doc.contains(field)) return fallback;
  const json& v = doc[field];
  if (v.is_number_unsigned()) {
    const uint64_t x = v.get<uint64_t>();
    if (x < lo || x > hi) Bad(field, v, StrCat("is outside ", lo, "..", hi));
    return x;
  }
  Bad(field, v, StrCat("is not a whole number in ", lo, "..", hi));
}

int Int(const json& doc, const std::string& field, int fallback, int lo, int hi) {
  if (!doc.contains(field)) return fallback;
  const json& v = doc[field];
  if (!v.is_number_integer()) Bad(field, v, StrCat("is not a whole number in ", lo, "..", hi));
  const int64_t x = v.get<int64_t>();
  if (x < lo || x > hi) Bad(field, v, StrCat("is outside ", lo, "..", hi));
  return static_cast<int>(x);
}

}  // namespace

TrialRequest TrialRequestFromJson(const std::string& text) {
  json doc;
  try {
    doc = json::parse(text);
  } catch (const json::exception& e) {
    throw InputError(StrCat("the request is not valid JSON: ", e.what()));
  }
  if (!doc.is_object()) throw InputError("the request must be a JSON object");
  for (const auto& [key, value] : doc.items()) {
    const auto& names = FieldNames();
    if (std::find(names.begin(), names.end(), key) != names.end()) continue;
    // An init-capture: clang before 16 cannot capture a structured binding itself.
    const auto nearest = std::min_element(names.begin(), names.end(), [&k = key](const auto& a, const auto& b) {
      return EditDistance(k, a) < EditDistance(k, b);
    });
    throw InputError(StrCat("request field '", key, "' is unknown (did you mean '", *nearest,
                            "'?); the fields are ", JoinNames(names, ", ")));
  }
  TrialRequest r;
  r.robot = String(doc, "robot", r.robot);
  r.gripper = String(doc, "gripper", r.gripper);
  r.arm = String(doc, "arm", r.arm);
  r.flange = String(doc, "flange", r.flange);
  r.scene = String(doc, "scene", r.scene);
  r.seed = Unsigned(doc, "seed", r.seed, 0, std::numeric_limits<uint64_t>::max());
  r.task = ParseTask(String(doc, "task", "pick"));
  r.objects = Int(doc, "objects", r.objects, -1, 1000);
  if (doc.contains("clearance") && doc["clearance"].is_number() && doc["clearance"].get<double>() == -1) {
    r.clearance = -1;
  } else {
    r.clearance = Number(doc, "clearance", r.clearance, 0, 1);
  }
  r.planner = String(doc, "planner", r.planner);
  if (doc.contains("settings")) {
    const json& s = doc["settings"];
    if (!s.is_object()) Bad("settings", s, "is not an object of name: value");
    for (const auto& [name, value] : s.items()) {
      if (value.is_string()) {
        r.planner_options[name] = value.get<std::string>();
      } else if (value.is_number() || value.is_boolean()) {
        r.planner_options[name] = value.is_boolean() ? (value.get<bool>() ? "1" : "0") : value.dump();
      } else {
        Bad("settings." + name, value, "is not a number, a string or true/false");
      }
    }
  }
  r.planning_time = Number(doc, "time", 10.0, 0, std::numeric_limits<double>::infinity());
  r.iterations = Unsigned(doc, "iterations", 0, 0, std::numeric_limits<uint64_t>::max());
  if (!(r.planning_time > 0) && r.iterations == 0) {
    throw InputError("request: give a positive time or an iteration cap (iterations)");
  }
  r.first_solution = Bool(doc, "first_solution", false);
  r.problem.check_follow_up = !Bool(doc, "paper_goal_test", false);
  r.roadmap_vertices = Int(doc, "roadmap_vertices", r.roadmap_vertices, 100, 10000000);
  r.cache_dir = String(doc, "cache_dir", "");
  r.execute = Bool(doc, "execute", true);
  r.video = String(doc, "video", "");
  r.frames_dir = String(doc, "frames_dir", "");
  r.replay = String(doc, "replay", "");
  r.image_check = Bool(doc, "image_check", false);
  r.image_sheet = String(doc, "image_sheet", "");
  r.width = Int(doc, "width", r.width, 640, 7680);
  r.height = Int(doc, "height", r.height, 480, 4320);
  r.verbose = Bool(doc, "verbose", false);
  return r;
}

}  // namespace jist
