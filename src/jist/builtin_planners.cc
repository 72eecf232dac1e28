#include "jist/builtin_planners.h"

namespace jist {

std::vector<PlannerInfo> BuiltinPlanners() {
  return {JistPlannerInfo()};
}

}  // namespace jist
