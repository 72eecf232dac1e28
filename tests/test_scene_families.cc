// Scene families: every family gives per seed furniture of other dimensions within its ranges,
// the same for the same seed, standing clear of the robot placed by the rule, with the target
// on its surface, and a goal some arm configuration reaches without collision.
#include <set>
#include <string>

#include <gtest/gtest.h>

#include "common/check.h"
#include "manipulation/problem.h"
#include "scene/families.h"
#include "scene/scene_builder.h"
#include "support/test_support.h"

namespace jist {
namespace {

class SceneFamilies : public testing::MujocoTest {};

TEST_F(SceneFamilies, EachSeedIsOtherFurnitureAndTheSameSeedTheSame) {
  for (const std::string& name : SceneFamilyNames()) {
    const std::string id = kFamilyPrefix + name;
    std::set<std::string> texts;
    for (uint64_t seed = 1; seed <= 4; ++seed) texts.insert(FamilySceneSpec(id, seed).mjcf_text);
    EXPECT_EQ(texts.size(), 4u) << name;
    EXPECT_EQ(FamilySceneSpec(id, 3).mjcf_text, FamilySceneSpec(id, 3).mjcf_text) << name;
    const SceneSpec spec = FamilySceneSpec(id, 2);
    EXPECT_EQ(spec.id, name);
    EXPECT_TRUE(spec.robots.empty()) << "a family places every robot by the rule";
    // The regions lie on their surfaces.
    for (const SurfaceRegion* r : {&spec.target, &spec.clutter, &spec.place}) {
      const Surface& s = spec.surfaces.at(r->surface);
      EXPECT_TRUE(s.extent.Contains(r->centre)) << name << " " << r->surface;
    }
  }
}

TEST_F(SceneFamilies, UnknownFamiliesListTheValidOnes) {
  const std::string error =
      testing::InputErrorMessage([] { FamilySceneSpec("family:igloo", 1); });
  EXPECT_NE(error.find("unknown scene family 'igloo'"), std::string::npos) << error;
  EXPECT_NE(error.find("cubbies"), std::string::npos) << error;
  EXPECT_NE(testing::InputErrorMessage([] { LoadSceneSpec("igloo"); }).find("family:cubbies"),
            std::string::npos);
}

// Every family, with the iiwa14 and the ReFlex: a scene plain MuJoCo loads with the robot
// clear of the furniture, the target on its surface, and a collision-free goal configuration.
TEST_F(SceneFamilies, ARobotPlacedByTheRuleReachesAGoalInEveryFamily) {
  for (const std::string& name : SceneFamilyNames()) {
    SceneRequest request;
    request.robot = "iiwa14";
    request.gripper = "reflex";
    request.scene = kFamilyPrefix + name;
    request.seed = 5;
    const ManipulationProblem p = MakeProblem(request, Task::kPick);
    EXPECT_GT(p.q_feasible_goal.size(), 0) << name << ": " << JoinNames(p.notes, "; ");
    const SceneObject& target = p.scene.target();
    const Surface& surface = p.scene.spec.surfaces.at(p.scene.spec.target.surface);
    EXPECT_NEAR(target.X_WO.translation().z() - target.shape.half_size.z(), surface.z, 1e-3)
        << name;
    EXPECT_LE(target.shape.height(), surface.max_height) << name;
    const mjModel* m = p.robot->mj();
    MjDataPtr d(mj_makeData(m));
    mj_resetDataKeyframe(m, d.get(), mj_name2id(m, mjOBJ_KEY, "start"));
    mj_forward(m, d.get());
    auto geom = [m](int g) {
      const char* n = mj_id2name(m, mjOBJ_GEOM, g);
      return std::string(n ? n : "(unnamed)");
    };
    for (int c = 0; c < d->ncon; ++c) {
      EXPECT_GT(d->contact[c].dist, -1e-4)
          << name << ": " << geom(d->contact[c].geom[0]) << " / " << geom(d->contact[c].geom[1]);
    }
  }
}

}  // namespace
}  // namespace jist
