// The request every end-to-end test starts from: planning stops on an iteration cap (never
// on wall time), on a smaller roadmap than the paper's, cached per test program in the build.
#pragma once

#include <filesystem>
#include <string>

#include <gtest/gtest.h>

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

/// The outcome every end-to-end trial must have: solved, a valid path, executed, and the
/// verdict a success with no failure. Use as ASSERT_NO_FATAL_FAILURE(ExpectSucceeded(result)).
inline void ExpectSucceeded(const TrialResult& result) {
  ASSERT_TRUE(result.plan.solved()) << result.summary;
  EXPECT_TRUE(result.validation.valid) << result.validation.reason;
  ASSERT_TRUE(result.executed);
  EXPECT_TRUE(result.success) << result.summary;
  EXPECT_EQ(result.execution.failure, Failure::kNone) << result.execution.reason;
}

}  // namespace jist::testing
