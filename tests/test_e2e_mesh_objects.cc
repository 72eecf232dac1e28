// End to end with mesh targets: the table of scenes/table_objects.json with the target fixed to
// one of its meshes (a jar, a juice carton), among mesh and primitive clutter: scene, grasps
// on the mesh, JIST plan, execution in MuJoCo physics, verdict.
#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "common/data_dir.h"
#include "support/e2e_request.h"
#include "support/test_support.h"
#include "testbed/trial.h"

namespace jist {
namespace {

namespace fs = std::filesystem;

// scenes/table_objects.json with its target drawn from one mesh only, written next to the
// test's other files (its paths made absolute).
std::string SceneWithTarget(const std::string& mesh) {
  const fs::path scenes = DataDir() / "scenes";
  nlohmann::json scene = nlohmann::json::parse(std::ifstream(scenes / "table_objects.json"));
  scene["mjcf"] = (scenes / scene["mjcf"].get<std::string>()).string();
  for (auto& shape : scene["clutter"]["shapes"]) {
    if (shape.contains("file")) shape["file"] = (scenes / shape["file"].get<std::string>()).string();
  }
  scene["target"]["shapes"] = nlohmann::json::array(
      {{{"type", "mesh"}, {"file", (scenes / "objects" / mesh).string()}, {"mass", 0.3}}});
  const std::string path = testing::TempDir() + "/table_" + fs::path(mesh).stem().string() + ".json";
  std::ofstream(path) << scene.dump(2);
  return path;
}

struct Case {
  const char* gripper;
  const char* mesh;
  Task task;
  uint64_t seed;
};

class MeshTarget : public testing::MujocoTest, public ::testing::WithParamInterface<Case> {};

TEST_P(MeshTarget, PlansExecutesAndHoldsOrPlacesTheMesh) {
  const Case& c = GetParam();
  const TrialResult result = RunTrial(testing::EndToEndRequest(
      "iiwa14", c.gripper, SceneWithTarget(c.mesh), c.seed, c.task, "e2e_mesh_objects"));
  ASSERT_EQ(result.problem.scene.target().shape.kind, ShapeKind::kMesh);
  ASSERT_NO_FATAL_FAILURE(testing::ExpectSucceeded(result));
  const ExecutionReport& e = result.execution;
  if (c.task == Task::kPick) {
    EXPECT_GE(e.lift, 0.8 * e.lift_height) << result.summary;
    EXPECT_TRUE(e.in_hand);
    EXPECT_LT(e.slip, 0.01);
  } else {
    EXPECT_LT(e.place_position_error, 0.01);
    EXPECT_LT(e.place_tilt, 0.05);
  }
  EXPECT_TRUE(e.warnings.empty());
}

// A carton set down on another face: the place's goals restricted to the resting poses that
// lay it on a side, it ends lying as placed. The suction cup holds it by its roof, so the cup
// can lay it down; the jaws hold it from above, and a hand turned to lay it down meets the
// table.
class MeshOnItsSide : public testing::MujocoTest {};

TEST_F(MeshOnItsSide, ACartonPlacedOnItsSideRestsOnThatSide) {
  TrialResult result;
  result.request = testing::EndToEndRequest("iiwa14", "vacuum", SceneWithTarget("carton.obj"), 1,
                                            Task::kPlace, "e2e_mesh_objects");
  result.problem = PrepareTrial(result.request);
  ManipulationProblem& p = result.problem;
  std::vector<GoalPose> lying;
  for (const GoalPose& g : p.goals) {
    if (std::abs(g.X_WO_final.linear()(2, 2)) < 0.1) lying.push_back(g);
  }
  ASSERT_FALSE(lying.empty()) << "no placement lays the carton on a side among " << p.goals.size();
  ASSERT_LT(lying.size(), p.goals.size()) << "the upright placements come too";
  p.goals = lying;
  Rng rng(1);
  result.plan = PlanTrial(p, result.request, rng, &result.timings, &result.validation);
  ASSERT_TRUE(result.plan.solved()) << result.plan.message;
  ExecuteTrial(result);
  EXPECT_TRUE(result.success) << result.summary;
  const ExecutionReport& e = result.execution;
  EXPECT_LT(e.place_position_error, 0.01);
  EXPECT_LT(e.place_tilt, 5 * M_PI / 180) << "tilted from the face set down on";
  EXPECT_NE(e.reason.find("on the face it was set down on"), std::string::npos) << e.reason;
}

std::string Name(const ::testing::TestParamInfo<Case>& info) {
  return std::string(info.param.gripper) + "_" + fs::path(info.param.mesh).stem().string() + "_" +
         TaskName(info.param.task) + "_seed" + std::to_string(info.param.seed);
}

INSTANTIATE_TEST_SUITE_P(Table, MeshTarget,
                         ::testing::Values(Case{"parallel", "jar.obj", Task::kPick, 1},
                                           Case{"reflex", "jar.obj", Task::kPick, 2},
                                           Case{"vacuum", "carton.obj", Task::kPick, 3},
                                           Case{"parallel", "carton.obj", Task::kPlace, 1}),
                         Name);

}  // namespace
}  // namespace jist
