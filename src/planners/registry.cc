#include "planners/registry.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>

#include "common/check.h"
#include "planners/builtin_planners.h"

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

}  // namespace jist
