#include "planning/plan_result.h"

namespace jist {

const char* PlanStatusName(PlanStatus status) {
  switch (status) {
    case PlanStatus::kSolved: return "solved";
    case PlanStatus::kTimeout: return "timeout";
    case PlanStatus::kIterationLimit: return "iteration_limit";
    case PlanStatus::kCancelled: return "cancelled";
    case PlanStatus::kInvalidStart: return "invalid_start";
    case PlanStatus::kNoGoal: return "no_goal";
    case PlanStatus::kInvalidInput: return "invalid_input";
  }
  return "?";
}

}  // namespace jist
