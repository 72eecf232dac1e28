#include "jist/planner_registry.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>

#include "common/check.h"
#include "jist/builtin_planners.h"

namespace jist {
namespace {

// Built on first use from an explicit list: self-registering static objects would be dropped
// by the linker from a static library.
std::vector<PlannerInfo>& Registry() {
  static std::vector<PlannerInfo> planners = BuiltinPlanners();
  return planners;
}

}  // namespace

void RegisterPlanner(PlannerInfo info) {
  for (const PlannerInfo& p : Registry()) {
    if (p.name == info.name) throw InputError(StrCat("planner '", info.name, "' already exists"));
  }
  Registry().push_back(std::move(info));
}

const std::vector<PlannerInfo>& Planners() { return Registry(); }

const PlannerInfo& FindPlanner(const std::string& name) {
  for (const PlannerInfo& p : Registry()) {
    if (p.name == name) return p;
  }
  std::vector<std::string> names;
  for (const PlannerInfo& p : Registry()) names.push_back(p.name);
  throw InputError(StrCat("planner: unknown planner '", name, "'; valid planners: ",
                          JoinNames(names)));
}

double OptionReader::Number(const std::string& name, double fallback, double lo, double hi) {
  known_.push_back(name);
  auto it = options_.find(name);
  if (it == options_.end()) return fallback;
  char* end = nullptr;
  const double value = std::strtod(it->second.c_str(), &end);
  if (end == it->second.c_str() || *end != '\0' || !std::isfinite(value) || value < lo ||
      value > hi) {
    throw InputError(StrCat(planner_, " setting ", name, "='", it->second,
                            "': expected a number in [", lo, ", ", hi, "]"));
  }
  return value;
}

int OptionReader::Integer(const std::string& name, int fallback, int lo, int hi) {
  const double v = Number(name, fallback, lo, hi);
  if (v != std::floor(v)) {
    throw InputError(StrCat(planner_, " setting ", name, "=", v, ": expected an integer"));
  }
  return static_cast<int>(v);
}

bool OptionReader::Flag(const std::string& name, bool fallback) {
  known_.push_back(name);
  auto it = options_.find(name);
  if (it == options_.end()) return fallback;
  if (it->second == "1" || it->second == "true" || it->second == "on") return true;
  if (it->second == "0" || it->second == "false" || it->second == "off") return false;
  throw InputError(StrCat(planner_, " setting ", name, "='", it->second,
                          "': expected true or false"));
}

void OptionReader::Finish() const {
  for (const auto& [name, value] : options_) {
    if (std::find(known_.begin(), known_.end(), name) == known_.end()) {
      throw InputError(StrCat(planner_, " has no setting '", name, "'; its settings: ",
                              JoinNames(known_)));
    }
  }
}

}  // namespace jist
