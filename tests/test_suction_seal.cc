// The suction cup's seal (sim/suction_seal.h) in MuJoCo physics: a box picked by its side face,
// the grasp where MuJoCo's adhesion alone lets the box swing and creep. The cup hangs from a
// vertical gantry with its flange pointing along +x, so the test isolates the seal from any arm.
#include <cmath>
#include <fstream>

#include <gtest/gtest.h>

#include "model/compose.h"
#include "model/mujoco_load.h"
#include "model/robot_model.h"
#include "sim/suction_seal.h"
#include "support/gantry.h"
#include "support/test_support.h"

namespace jist {
namespace {

// A box standing on the floor, its -x face 1 mm in front of the cup's lip (77.5 mm from the
// flange), the cup's axis 5 mm above the box's centre.
std::string BoxInFrontOfTheCup(double half_x, double half_z, double mass) {
  const double x = 0.0775 + 0.001 + half_x;
  return "<mujoco><worldbody><body name=\"box\" pos=\"" + std::to_string(x) + " 0 " +
         std::to_string(half_z) + "\"><freejoint name=\"box_free\"/><geom name=\"box_geom\" " +
         "type=\"box\" size=\"" + std::to_string(half_x) + " 0.03 " + std::to_string(half_z) +
         "\" mass=\"" + std::to_string(mass) +
         "\" condim=\"4\" friction=\"1 0.01 0.0005\" solref=\"0.005 1\"/></body></worldbody>"
         "</mujoco>";
}

class SuctionSealTest : public testing::MujocoTest {
 protected:
  void Build(double half_x, double half_z, double mass) {
    const std::string path = testing::TempDir() + "/side_gantry.xml";
    // The flange points along +x (z of the flange = +x of the world).
    std::ofstream(path) << testing::GantryMjcf(0.045, "-0.02 0.5", "0 1.5707963267948966 0");
    CompositionRequest request;
    request.robot = path;
    request.gripper = "vacuum";
    request.parts.push_back({"box", BoxInFrontOfTheCup(half_x, half_z, mass)});
    robot_ = RobotModel::FromComposition(Compose(request));
    model_.reset(mj_copyModel(nullptr, robot_->mj()));
    data_.reset(mj_makeData(model_.get()));
    mj_resetDataKeyframe(model_.get(), data_.get(), mj_name2id(model_.get(), mjOBJ_KEY, "home"));
    mj_forward(model_.get(), data_.get());
    seal_ = std::make_unique<SuctionSeal>(model_.get(), robot_->gripper().suction_actuator,
                                          SuctionSealSettings{});
    box_ = mj_name2id(model_.get(), mjOBJ_BODY, "box");
    gantry_ = mj_name2id(model_.get(), mjOBJ_ACTUATOR, "gantry_z_pos");
  }
  // Steps the way the executor does, the gantry ramping to `lift` (m) over half of `seconds`.
  void Run(double lift, double seconds, bool suction) {
    mjModel* m = model_.get();
    mjData* d = data_.get();
    const double start = d->ctrl[gantry_], t0 = d->time;
    while (d->time - t0 < seconds) {
      const double s = std::min(1.0, (d->time - t0) / (0.5 * seconds));
      d->ctrl[gantry_] = start + (lift - start) * (3 * s * s - 2 * s * s * s);
      d->ctrl[robot_->gripper().suction_actuator] = suction ? 1.0 : 0.0;
      mj_step1(m, d);
      seal_->Apply(d);
      mj_step2(m, d);
      seal_->AfterStep(d);
    }
    mj_forward(m, d);
  }
  Transform BodyPose(int b) const {
    return TransformFromPosMat(data_->xpos + 3 * b, data_->xmat + 9 * b);
  }
  Transform BoxPose() const { return BodyPose(box_); }
  Transform CupPose() const {
    const int cup = model_->actuator_trnid[2 * robot_->gripper().suction_actuator];
    return BodyPose(cup);
  }

  RobotModelPtr robot_;
  MjModelPtr model_;
  MjDataPtr data_;
  std::unique_ptr<SuctionSeal> seal_;
  int box_ = -1, gantry_ = -1;
};

TEST_F(SuctionSealTest, HoldsABoxByItsSideWithoutSwingOrSlip) {
  Build(0.02, 0.06, 0.2);  // 4 x 6 x 12 cm, 0.2 kg: the cup 1.5 cm above its centre of mass
  const Transform rest = BoxPose();
  Run(0.0, 1.0, true);  // suction on: the adhesion pulls the box onto the lip, the seal forms
  ASSERT_EQ(seal_->sealed_body(), box_);
  Run(0.1, 1.5, true);  // lift 10 cm
  const Transform X_CB_lifted = CupPose().inverse() * BoxPose();
  Run(0.1, 2.0, true);  // hold
  const Transform X_CB_held = CupPose().inverse() * BoxPose();
  EXPECT_GT(BoxPose().translation().z() - rest.translation().z(), 0.09);
  EXPECT_LT((X_CB_held.translation() - X_CB_lifted.translation()).norm(), 0.001)
      << "the box slipped against the cup";
  EXPECT_LT(RotationAngle(X_CB_held.linear(), X_CB_lifted.linear()), 0.01)
      << "the box swung on the cup";
  EXPECT_LT(RotationAngle(BoxPose().linear(), rest.linear()), 0.05) << "the box hangs tilted";
  EXPECT_NEAR(seal_->peak_force(), 0.2 * 9.81, 0.5) << "a held box weighs on the seal";
  EXPECT_FALSE(seal_->broken());
  Run(0.1, 1.0, false);  // suction off: the box falls
  EXPECT_EQ(seal_->sealed_body(), -1);
  EXPECT_LT(BoxPose().translation().z() - rest.translation().z(), 0.01);
  EXPECT_TRUE(DataWarnings(data_.get()).empty());
}

TEST_F(SuctionSealTest, ABoxHeavierThanTheSealHoldsTearsOff) {
  Build(0.02, 0.06, 2.5);  // 2.5 kg: 24.5 N, past the seal's 15 N
  const Transform rest = BoxPose();
  Run(0.0, 1.0, true);
  ASSERT_EQ(seal_->sealed_body(), box_) << "resting on the floor, the seal forms";
  Run(0.1, 1.5, true);
  Run(0.1, 1.0, true);
  EXPECT_TRUE(seal_->broken());
  EXPECT_EQ(seal_->sealed_body(), -1);
  EXPECT_LT(BoxPose().translation().z() - rest.translation().z(), 0.02)
      << "the adhesion alone cannot lift it either";
  EXPECT_TRUE(DataWarnings(data_.get()).empty());
}

}  // namespace
}  // namespace jist
