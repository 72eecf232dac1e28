// Composition: every robot + end effector makes one standalone model that plain MuJoCo loads.
#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

#include "common/check.h"
#include "model/catalog.h"
#include "model/compose.h"
#include "model/mujoco_load.h"
#include "support/test_support.h"

namespace jist {
namespace {

using testing::MujocoTest;

class ComposeAll : public MujocoTest,
                   public ::testing::WithParamInterface<std::tuple<std::string, std::string>> {};

TEST_P(ComposeAll, WritesAStandaloneFileThatPlainMujocoLoads) {
  const auto& [robot, gripper] = GetParam();
  CompositionRequest request;
  request.robot = robot;
  request.gripper = gripper;
  const ComposedModel composed = Compose(request);
  const std::string path = testing::TempDir() + "/model.xml";
  std::ofstream(path) << composed.xml;
  const MjModelPtr m = LoadModelFromFile(path);  // throws on error or warning
  EXPECT_GE(mj_name2id(m.get(), mjOBJ_KEY, "home"), 0);
  EXPECT_GE(mj_name2id(m.get(), mjOBJ_SITE, "flange"), 0);
  EXPECT_GE(mj_name2id(m.get(), mjOBJ_SITE, "tcp"), 0);
}

std::vector<std::tuple<std::string, std::string>> AllCombinations() {
  std::vector<std::tuple<std::string, std::string>> out;
  for (const auto& r : RobotCatalog()) {
    for (const auto& g : GripperCatalog()) out.emplace_back(r.id, g.id);
  }
  return out;
}

INSTANTIATE_TEST_SUITE_P(Models, ComposeAll, ::testing::ValuesIn(AllCombinations()),
                         [](const auto& info) {
                           return std::get<0>(info.param) + "_" + std::get<1>(info.param);
                         });

// MuJoCo warns of an OBJ whose faces name texture coordinates it lacks, and reads the mesh
// without them: the model is what the file means, so it loads; other warnings stay errors.
TEST(Compose, AnObjWithoutItsTextureCoordinatesLoads) {
  const std::string obj = testing::TempDir() + "/no_texcoords.obj";
  std::ofstream(obj) << "v 0 0 0\nv 0.1 0 0\nv 0 0.1 0\nv 0 0 0.1\nvt 0 0\n"
                        "f 1/1 3/3 2/2\nf 1/1 2/2 4/4\nf 1/1 4/4 3/3\nf 2/2 3/3 4/4\n";
  const MjModelPtr m = LoadModelFromXml(
      "<mujoco><asset><mesh name=\"t\" file=\"" + obj +
          "\"/></asset><worldbody><geom type=\"mesh\" mesh=\"t\"/></worldbody></mujoco>",
      "a tetrahedron");
  EXPECT_EQ(m->nmeshvert, 4);
}

TEST(Compose, UnknownIdsListTheValidOnes) {
  CompositionRequest request;
  request.robot = "ur5";
  try {
    Compose(request);
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("unknown robot 'ur5'"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("iiwa14"), std::string::npos) << e.what();
  }
  request.robot = "iiwa14";
  request.gripper = "suction9";
  EXPECT_THROW(Compose(request), InputError);
  request.gripper = "vacuum";
  request.arm = "left";
  try {
    Compose(request);
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("no arm 'left'"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace jist
