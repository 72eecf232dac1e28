// End effectors in MuJoCo physics: they open and close, and each one really lifts a free box.
// The grippers hang from a one-axis gantry (a robot file written here, composed like a user's
// robot), so the test isolates the end effector from any arm.
#include <cmath>
#include <fstream>

#include <gtest/gtest.h>

#include "model/compose.h"
#include "model/robot_model.h"
#include "support/gantry.h"
#include "support/test_support.h"

namespace jist {
namespace {

// A free box resting on the floor at the origin.
std::string BoxPart(double sx, double sy, double sz, double mass) {
  return "<mujoco><worldbody><body name=\"box\" pos=\"0 0 " + std::to_string(sz) +
         "\"><freejoint name=\"box_free\"/><geom name=\"box_geom\" type=\"box\" size=\"" +
         std::to_string(sx) + " " + std::to_string(sy) + " " + std::to_string(sz) +
         "\" mass=\"" + std::to_string(mass) +
         "\" condim=\"4\" friction=\"1 0.01 0.0005\" rgba=\"0.2 0.6 0.3 1\"/></body>"
         "</worldbody></mujoco>";
}

struct Rig {
  RobotModelPtr model;
  MjDataPtr data;
  int gantry_actuator;
  int box_body;
};

Rig MakeRig(const std::string& gripper, const std::string& box_part) {
  const std::string path = testing::TempDir() + "/gantry.xml";
  // The flange points down (z of the flange = -z of the world).
  std::ofstream(path) << testing::GantryMjcf(0.6, "-0.5 0.3", "3.141592653589793 0 0");
  CompositionRequest request;
  request.robot = path;
  request.gripper = gripper;
  if (!box_part.empty()) request.parts.push_back({"box", box_part});
  Rig rig;
  rig.model = RobotModel::FromComposition(Compose(request));
  const mjModel* m = rig.model->mj();
  rig.data.reset(mj_makeData(m));
  mj_resetDataKeyframe(m, rig.data.get(), mj_name2id(m, mjOBJ_KEY, "home"));
  mj_forward(m, rig.data.get());
  rig.gantry_actuator = mj_name2id(m, mjOBJ_ACTUATOR, "gantry_z_pos");
  rig.box_body = mj_name2id(m, mjOBJ_BODY, "box");
  return rig;
}

void SetGripper(Rig& rig, bool closed) {
  const GripperCommands& g = rig.model->gripper();
  for (size_t i = 0; i < g.actuators.size(); ++i) {
    rig.data->ctrl[g.actuators[i]] = closed ? g.closed_ctrl[i] : g.open_ctrl[i];
  }
}

// Moves the flange to height z (world) along a smooth ramp over the first half of `seconds`,
// then holds it there for the rest.
void MoveFlangeTo(Rig& rig, double z, double seconds) {
  const mjModel* m = rig.model->mj();
  const double from = rig.data->ctrl[rig.gantry_actuator];
  const double to = z - 0.6;
  const int steps = static_cast<int>(seconds / m->opt.timestep);
  for (int i = 0; i < steps; ++i) {
    const double s = std::min(1.0, 2.0 * i / steps);
    rig.data->ctrl[rig.gantry_actuator] = from + (to - from) * (3 * s * s - 2 * s * s * s);
    mj_step(m, rig.data.get());
  }
}

double JointValue(const Rig& rig, const char* joint) {
  const mjModel* m = rig.model->mj();
  const int j = mj_name2id(m, mjOBJ_JOINT, joint);
  EXPECT_GE(j, 0) << joint;
  return rig.data->qpos[m->jnt_qposadr[j]];
}

double BoxHeight(const Rig& rig) { return rig.data->xpos[3 * rig.box_body + 2]; }

class Grippers : public testing::MujocoTest {};

TEST_F(Grippers, ParallelJawsCloseAndOpenToTheirLimits) {
  Rig rig = MakeRig("parallel", "");
  SetGripper(rig, true);
  MoveFlangeTo(rig, 0.6, 1.0);
  EXPECT_NEAR(JointValue(rig, "parallel_left"), 0.0, 1e-3);
  EXPECT_NEAR(JointValue(rig, "parallel_right"), 0.0, 1e-3);
  SetGripper(rig, false);
  MoveFlangeTo(rig, 0.6, 1.0);
  EXPECT_NEAR(JointValue(rig, "parallel_left"), 0.020833, 1e-3);
  EXPECT_NEAR(JointValue(rig, "parallel_right"), -0.020833, 1e-3);
  EXPECT_TRUE(DataWarnings(rig.data.get()).empty());
}

TEST_F(Grippers, ReflexFingersCurlToTheirLimitsAndOpen) {
  Rig rig = MakeRig("reflex", "");
  SetGripper(rig, true);
  MoveFlangeTo(rig, 0.6, 2.0);
  for (const char* finger : {"reflex_flex_1", "reflex_flex_2", "reflex_flex_3"}) {
    EXPECT_NEAR(JointValue(rig, finger), 1.0, 0.03) << finger;
  }
  for (const char* tip : {"reflex_distal_1", "reflex_distal_2", "reflex_distal_3"}) {
    EXPECT_NEAR(JointValue(rig, tip), 1.3, 0.03) << tip;
  }
  SetGripper(rig, false);
  MoveFlangeTo(rig, 0.6, 2.0);
  for (const char* finger : {"reflex_flex_1", "reflex_flex_2", "reflex_flex_3"}) {
    EXPECT_NEAR(JointValue(rig, finger), 0.0, 0.03) << finger;
  }
  EXPECT_TRUE(DataWarnings(rig.data.get()).empty());
}

TEST_F(Grippers, ReflexPreshapeTurnsBothSwivelsTogether) {
  Rig rig = MakeRig("reflex", "");
  SetGripper(rig, false);
  rig.data->ctrl[rig.model->gripper().preshape_actuator] = 1.57;
  MoveFlangeTo(rig, 0.6, 2.0);
  EXPECT_NEAR(JointValue(rig, "reflex_preshape_1"), 1.57, 0.03);
  EXPECT_NEAR(JointValue(rig, "reflex_preshape_2"), 1.57, 0.03);
}

TEST_F(Grippers, VacuumLiftsABoxWhenOnAndDropsItWhenOff) {
  // Box 6 x 6 x 8 cm, 0.25 kg; the cup's tip is 80 mm below the flange.
  Rig rig = MakeRig("vacuum", BoxPart(0.03, 0.03, 0.04, 0.25));
  MoveFlangeTo(rig, 0.3, 0.5);
  const double rest = BoxHeight(rig);
  MoveFlangeTo(rig, 0.08 + 0.08 + 0.001, 1.0);  // cup lip 1 mm above the box top
  rig.data->ctrl[rig.model->gripper().suction_actuator] = 1.0;
  MoveFlangeTo(rig, 0.08 + 0.08 + 0.001, 0.5);
  MoveFlangeTo(rig, 0.08 + 0.08 + 0.101, 1.5);  // lift 10 cm
  EXPECT_GT(BoxHeight(rig) - rest, 0.08) << "the cup should hold the box";
  rig.data->ctrl[rig.model->gripper().suction_actuator] = 0.0;
  MoveFlangeTo(rig, 0.08 + 0.08 + 0.101, 1.5);
  EXPECT_LT(BoxHeight(rig) - rest, 0.01) << "the box should drop when suction is off";
}

TEST_F(Grippers, VacuumOffDoesNotLift) {
  Rig rig = MakeRig("vacuum", BoxPart(0.03, 0.03, 0.04, 0.25));
  const double rest = BoxHeight(rig);
  MoveFlangeTo(rig, 0.161, 1.0);
  MoveFlangeTo(rig, 0.261, 1.5);
  EXPECT_LT(BoxHeight(rig) - rest, 0.005);
}

TEST_F(Grippers, ParallelJawsLiftABox) {
  // Box 4 x 4 x 10 cm, 0.2 kg, its centre at the pads (tcp 142.7 mm below the flange).
  Rig rig = MakeRig("parallel", BoxPart(0.02, 0.02, 0.05, 0.2));
  SetGripper(rig, false);
  MoveFlangeTo(rig, 0.4, 0.5);
  const double rest = BoxHeight(rig);
  MoveFlangeTo(rig, 0.05 + 0.1427, 1.5);
  SetGripper(rig, true);
  MoveFlangeTo(rig, 0.05 + 0.1427, 1.0);
  MoveFlangeTo(rig, 0.05 + 0.1427 + 0.1, 2.0);
  EXPECT_GT(BoxHeight(rig) - rest, 0.08);
  SetGripper(rig, false);
  MoveFlangeTo(rig, 0.05 + 0.1427 + 0.1, 1.5);
  EXPECT_LT(BoxHeight(rig) - rest, 0.01);
}

TEST_F(Grippers, ReflexPowerGraspLiftsABox) {
  // Box 5 x 5 x 12 cm, 0.2 kg, centred on the tcp (150 mm below the flange, 15 mm along x).
  Rig rig = MakeRig("reflex", BoxPart(0.025, 0.025, 0.06, 0.2));
  SetGripper(rig, false);
  MoveFlangeTo(rig, 0.45, 0.5);
  const double rest = BoxHeight(rig);
  // The flange is turned pi about x, so the tcp's x offset stays +x in the world: shift the
  // box instead of the gantry by starting it under the tcp.
  const mjModel* m = rig.model->mj();
  const int box_joint = mj_name2id(m, mjOBJ_JOINT, "box_free");
  rig.data->qpos[m->jnt_qposadr[box_joint]] = 0.015;
  MoveFlangeTo(rig, 0.06 + 0.15, 1.5);
  SetGripper(rig, true);
  MoveFlangeTo(rig, 0.06 + 0.15, 1.5);
  MoveFlangeTo(rig, 0.06 + 0.15 + 0.1, 2.0);
  EXPECT_GT(BoxHeight(rig) - rest, 0.08);
}

}  // namespace
}  // namespace jist
