#include "planners/builtin_planners.h"

namespace jist {

std::vector<PlannerInfo> BuiltinPlanners() {
  return {JistPlannerInfo(), GraspRrtPlannerInfo(), IkBiRrtPlannerInfo(), RrtStarPlannerInfo(),
          ChompPlannerInfo()};
}

}  // namespace jist
