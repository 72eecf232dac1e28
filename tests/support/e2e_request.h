// The request every end-to-end test starts from: planning stops on an iteration cap (never
// on wall time), on a smaller roadmap than the paper's, cached per test program in the build.
#pragma once

#include <filesystem>
#include <string>

#include "testbed/trial.h"

namespace jist::testing {

inline TrialRequest EndToEndRequest(const std::string& robot, const std::string& gripper,
                                    const std::string& scene, uint64_t seed, Task task,
                                    const std::string& cache_name) {
  TrialRequest request;
  request.robot = robot;
  request.gripper = gripper;
  request.scene = scene;
  request.seed = seed;
  request.task = task;
  request.iterations = 3000;
  request.roadmap_vertices = 4000;
  request.cache_dir = std::filesystem::path(JIST_BINARY_DIR) / "test_cache" / cache_name;
  return request;
}

/// The scene and JIST's plan of `request`, not yet executed: a test sets an observer on
/// result.request and then calls ExecuteTrial(result).
inline TrialResult PlannedTrial(const TrialRequest& request) {
  TrialResult result;
  result.request = request;
  result.problem = PrepareTrial(request);
  Rng rng(request.seed);
  result.plan = PlanTrial(result.problem, request, rng, &result.timings, &result.validation);
  return result;
}

}  // namespace jist::testing
