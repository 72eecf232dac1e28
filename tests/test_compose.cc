// Composition: every robot + end effector makes one standalone model that plain MuJoCo loads.
#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

#include "common/check.h"
#include "model/catalog.h"
#include "model/compose.h"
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
