// The plan file reader (jist-plan/1, `jist run --plan`): any bytes give a PlanFile or an
// InputError, and a plan that reads is written back as JSON without error.
#include "common/check.h"
#include "fuzz_input.h"
#include "planning/plan_file.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string path = jist::fuzz::WriteInput("plan.json", data, size).string();
  try {
    const jist::PlanFile plan = jist::ReadPlanFile(path);
    (void)jist::PlanFileJson(plan).dump();
  } catch (const jist::InputError&) {
  }
  return 0;
}
