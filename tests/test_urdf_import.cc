// URDF import: the converted MJCF has the same kinematics, inertia and collision geometry as
// MuJoCo's own URDF importer reads from the same text, composes with an end effector into a
// stable model, and malformed input gives an InputError that names the element.
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <functional>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <tinyxml2.h>

#include "common/check.h"
#include "common/pose.h"
#include "common/rng.h"
#include "kinematics/forward.h"
#include "model/compose.h"
#include "model/robot_model.h"
#include "model/urdf_import.h"
#include "support/test_support.h"

namespace jist {
namespace {

namespace fs = std::filesystem;
using testing::MujocoTest;

// A 4-joint arm: revolute, prismatic, continuous and fixed joints with non-trivial rpy origins
// (one with pitch beyond pi/2), box, cylinder and sphere geometry with origins, inertials with
// rotated frames and off-diagonal terms.
const char* kArm = R"(<?xml version="1.0"?>
<robot name="testarm">
  <material name="blue"><color rgba="0.1 0.2 0.8 1"/></material>
  <link name="base">
    <inertial><origin xyz="0 0 0.05"/><mass value="3"/>
      <inertia ixx="0.02" ixy="0" ixz="0" iyy="0.02" iyz="0" izz="0.01"/></inertial>
    <collision><origin xyz="0 0 0.05"/><geometry><cylinder radius="0.08" length="0.1"/></geometry></collision>
    <visual><origin xyz="0 0 0.05"/><geometry><cylinder radius="0.08" length="0.1"/></geometry>
      <material name="blue"/></visual>
  </link>
  <joint name="j1" type="revolute">
    <parent link="base"/><child link="l1"/>
    <origin xyz="0 0 0.1" rpy="0 0 0.4"/><axis xyz="0 0 1"/>
    <limit lower="-2" upper="2" effort="100" velocity="1.5"/>
    <dynamics damping="0.5"/>
  </joint>
  <link name="l1">
    <inertial><origin xyz="0.01 0.02 0.15" rpy="0.3 -0.2 0.7"/><mass value="2"/>
      <inertia ixx="0.03" ixy="0.001" ixz="-0.002" iyy="0.025" iyz="0.003" izz="0.01"/></inertial>
    <collision><origin xyz="0 0 0.15" rpy="0.1 0.2 0.3"/><geometry><box size="0.1 0.12 0.3"/></geometry></collision>
    <visual><origin xyz="0 0 0.15" rpy="0.1 0.2 0.3"/><geometry><box size="0.1 0.12 0.3"/></geometry>
      <material name="orange"><color rgba="1 0.5 0 1"/></material></visual>
  </link>
  <joint name="j2" type="prismatic">
    <parent link="l1"/><child link="l2"/>
    <origin xyz="0.05 0 0.3" rpy="1.2 -0.5 2.0"/><axis xyz="0.6 0 0.8"/>
    <limit lower="-0.1" upper="0.2" effort="200" velocity="0.5"/>
  </joint>
  <link name="l2">
    <inertial><origin xyz="0 0 0.1"/><mass value="1.5"/>
      <inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.005"/></inertial>
    <collision><origin xyz="0 0.01 0.05"/><geometry><sphere radius="0.06"/></geometry></collision>
    <visual><geometry><sphere radius="0.06"/></geometry></visual>
  </link>
  <joint name="j3" type="continuous">
    <parent link="l2"/><child link="l3"/>
    <origin xyz="0 0.1 0.2" rpy="-0.7 0.3 0.1"/><axis xyz="1 0 0"/>
    <limit effort="50" velocity="2"/>
  </joint>
  <link name="l3">
    <inertial><origin xyz="0 0 0.05" rpy="0 1.5707963267948966 0"/><mass value="1"/>
      <inertia ixx="0.004" ixy="0" ixz="0" iyy="0.003" iyz="0" izz="0.002"/></inertial>
    <collision><origin xyz="0 0 0.05" rpy="1.5707963267948966 0 0"/><geometry><cylinder radius="0.04" length="0.12"/></geometry></collision>
  </link>
  <joint name="j4" type="fixed">
    <parent link="l3"/><child link="tool"/>
    <origin xyz="0 0.05 0.2" rpy="0.5 2.0 -1.0"/>
  </joint>
  <link name="tool">
    <inertial><mass value="0.2"/><inertia ixx="0.001" ixy="0" ixz="0" iyy="0.001" iyz="0" izz="0.001"/></inertial>
    <collision><geometry><box size="0.04 0.04 0.02"/></geometry></collision>
  </link>
</robot>
)";

// `text` with the first occurrence of `from` replaced (the defect-injection tool of the tests).
std::string Replace(std::string text, const std::string& from, const std::string& to) {
  const size_t at = text.find(from);
  EXPECT_NE(at, std::string::npos) << "test bug: '" << from << "' not in the URDF";
  if (at != std::string::npos) text.replace(at, from.size(), to);
  return text;
}

std::string WriteFile(const std::string& path, const std::string& text) {
  fs::create_directories(fs::path(path).parent_path());
  std::ofstream(path, std::ios::binary) << text;
  return path;
}

// MuJoCo's own URDF importer, reading a file (it takes a .urdf path directly).
MjModelPtr LoadUrdfWithMujoco(const std::string& path) {
  char error[1000] = "";
  MjModelPtr m(mj_loadXML(path.c_str(), nullptr, error, sizeof(error)));
  EXPECT_TRUE(m) << error;
  return m;
}

class UrdfImport : public MujocoTest {
 protected:
  std::string Convert(const std::string& urdf, UrdfImportOptions options = {}) {
    notes_.clear();
    return UrdfToMjcf(urdf, options, &notes_);
  }
  bool NoteContains(const std::string& text) const {
    for (const std::string& n : notes_) {
      if (n.find(text) != std::string::npos) return true;
    }
    return false;
  }
  // kArm converted, written as a robot file and composed with an end effector.
  RobotModelPtr ComposeTestArm(const std::string& gripper) {
    const std::string dir = testing::TempDir();
    WriteFile(dir + "/testarm.xml", Convert(kArm));
    CompositionRequest request;
    request.robot = dir + "/testarm.xml";
    request.gripper = gripper;
    return RobotModel::FromComposition(Compose(request));
  }
  std::vector<std::string> notes_;
};

// Sets each joint of `theirs` in both models to a random value in the range of our joint
// `prefix + name`, then compares every body both have (ours prefixed) within 1e-6. Returns the
// number of bodies compared.
int CompareKinematics(const mjModel* ours, const mjModel* theirs, int trials) {
  MjDataPtr d_ours(mj_makeData(ours)), d_theirs(mj_makeData(theirs));
  Rng rng(2024);
  int compared = 0;
  for (int trial = 0; trial < trials; ++trial) {
    for (int j = 0; j < theirs->njnt; ++j) {
      const std::string name = mj_id2name(theirs, mjOBJ_JOINT, j);
      const int k = mj_name2id(ours, mjOBJ_JOINT, ("testarm_" + name).c_str());
      EXPECT_GE(k, 0) << "joint " << name << " missing from the conversion";
      if (k < 0) continue;
      const double q = rng.Uniform(ours->jnt_range[2 * k], ours->jnt_range[2 * k + 1]);
      d_ours->qpos[ours->jnt_qposadr[k]] = q;
      d_theirs->qpos[theirs->jnt_qposadr[j]] = q;
    }
    mj_kinematics(ours, d_ours.get());
    mj_kinematics(theirs, d_theirs.get());
    compared = 0;
    for (int b = 1; b < theirs->nbody; ++b) {
      const std::string name = mj_id2name(theirs, mjOBJ_BODY, b);
      const int c = mj_name2id(ours, mjOBJ_BODY, ("testarm_" + name).c_str());
      if (c < 0) continue;
      ++compared;
      for (int i = 0; i < 3; ++i) {
        EXPECT_NEAR(d_ours->xpos[3 * c + i], d_theirs->xpos[3 * b + i], 1e-6)
            << name << " trial " << trial;
      }
      for (int i = 0; i < 9; ++i) {
        EXPECT_NEAR(d_ours->xmat[9 * c + i], d_theirs->xmat[9 * b + i], 1e-6)
            << name << " trial " << trial;
      }
    }
  }
  return compared;
}

TEST_F(UrdfImport, KinematicsMatchMujocosOwnUrdfImport) {
  const MjModelPtr ours = LoadModelFromXml(Convert(kArm), "converted");
  const std::string path = WriteFile(testing::TempDir() + "/arm.urdf", kArm);
  const MjModelPtr theirs = LoadUrdfWithMujoco(path);
  ASSERT_TRUE(theirs);
  EXPECT_EQ(ours->njnt, 3);
  EXPECT_EQ(theirs->njnt, 3);
  // MuJoCo fuses the fixed-joint bodies (base into the world, tool into l3): l1, l2, l3 remain.
  EXPECT_EQ(CompareKinematics(ours.get(), theirs.get(), 20), 3);
}

// With fusestatic off, MuJoCo's importer keeps every link as a body: compare all five, their
// inertia (mass, centre, tensor in the body frame) and their collision geoms.
TEST_F(UrdfImport, EveryLinkInertiaAndGeomMatchMujocoWithoutFusing) {
  const MjModelPtr ours = LoadModelFromXml(Convert(kArm), "converted");
  const std::string unfused = Replace(kArm, "<robot name=\"testarm\">",
                                      "<robot name=\"testarm\"><mujoco><compiler "
                                      "fusestatic=\"false\"/></mujoco>");
  const MjModelPtr theirs =
      LoadUrdfWithMujoco(WriteFile(testing::TempDir() + "/arm.urdf", unfused));
  ASSERT_TRUE(theirs);
  ASSERT_EQ(CompareKinematics(ours.get(), theirs.get(), 20), 5);

  MjDataPtr d_ours(mj_makeData(ours.get())), d_theirs(mj_makeData(theirs.get()));
  mj_kinematics(ours.get(), d_ours.get());
  mj_kinematics(theirs.get(), d_theirs.get());
  auto tensor = [](const mjModel* m, int b) {
    const Mat3 R = Quat(m->body_iquat[4 * b], m->body_iquat[4 * b + 1], m->body_iquat[4 * b + 2],
                        m->body_iquat[4 * b + 3])
                       .toRotationMatrix();
    return Mat3(R *
                Vec3(m->body_inertia[3 * b], m->body_inertia[3 * b + 1], m->body_inertia[3 * b + 2])
                    .asDiagonal() *
                R.transpose());
  };
  for (int b = 1; b < theirs->nbody; ++b) {
    const std::string name = mj_id2name(theirs.get(), mjOBJ_BODY, b);
    SCOPED_TRACE(name);
    const int c = mj_name2id(ours.get(), mjOBJ_BODY, ("testarm_" + name).c_str());
    ASSERT_GE(c, 0);
    EXPECT_NEAR(ours->body_mass[c], theirs->body_mass[b], 1e-12);
    for (int i = 0; i < 3; ++i)
      EXPECT_NEAR(ours->body_ipos[3 * c + i], theirs->body_ipos[3 * b + i], 1e-12);
    EXPECT_LT((tensor(ours.get(), c) - tensor(theirs.get(), b)).cwiseAbs().maxCoeff(), 1e-9);

    // Collision geoms (ours: group 3), in order; MuJoCo's importer drops visuals by default.
    std::vector<int> our_geoms, their_geoms;
    for (int g = 0; g < ours->ngeom; ++g) {
      if (ours->geom_bodyid[g] == c && ours->geom_group[g] == 3) our_geoms.push_back(g);
    }
    for (int g = 0; g < theirs->ngeom; ++g) {
      if (theirs->geom_bodyid[g] == b) their_geoms.push_back(g);
    }
    ASSERT_EQ(our_geoms.size(), their_geoms.size());
    for (size_t i = 0; i < our_geoms.size(); ++i) {
      const int g = our_geoms[i], h = their_geoms[i];
      EXPECT_EQ(ours->geom_type[g], theirs->geom_type[h]);
      EXPECT_EQ(ours->geom_contype[g], 1);
      EXPECT_EQ(ours->geom_conaffinity[g], 1);
      for (int k = 0; k < 3; ++k) {
        EXPECT_NEAR(ours->geom_size[3 * g + k], theirs->geom_size[3 * h + k], 1e-12);
        EXPECT_NEAR(d_ours->geom_xpos[3 * g + k], d_theirs->geom_xpos[3 * h + k], 1e-9);
      }
      for (int k = 0; k < 9; ++k) {
        EXPECT_NEAR(d_ours->geom_xmat[9 * g + k], d_theirs->geom_xmat[9 * h + k], 1e-9);
      }
    }
  }
}

TEST_F(UrdfImport, FollowsTheRobotFileConventions) {
  const std::string xml = Convert(kArm);
  tinyxml2::XMLDocument doc;
  ASSERT_EQ(doc.Parse(xml.c_str()), tinyxml2::XML_SUCCESS);
  const tinyxml2::XMLElement* root = doc.FirstChildElement("mujoco");
  ASSERT_NE(root, nullptr);
  const tinyxml2::XMLElement* compiler = root->FirstChildElement("compiler");
  ASSERT_NE(compiler, nullptr);
  EXPECT_STREQ(compiler->Attribute("angle"), "radian");
  EXPECT_STREQ(compiler->Attribute("eulerseq"), "XYZ");
  EXPECT_STREQ(compiler->Attribute("autolimits"), "true");
  EXPECT_STREQ(root->FirstChildElement("size")->Attribute("nuser_jnt"), "2");
  // Defaults only inside a named class, which the root body sets.
  const tinyxml2::XMLElement* defaults = root->FirstChildElement("default");
  ASSERT_NE(defaults, nullptr);
  for (const auto* e = defaults->FirstChildElement(); e; e = e->NextSiblingElement()) {
    EXPECT_STREQ(e->Name(), "default");
    EXPECT_NE(e->Attribute("class"), nullptr);
  }
  const tinyxml2::XMLElement* base =
      root->FirstChildElement("worldbody")->FirstChildElement("body");
  EXPECT_STREQ(base->Attribute("name"), "testarm_base");
  EXPECT_STREQ(base->Attribute("childclass"), "testarm");
  // euler is the URDF rpy, number for number.
  const tinyxml2::XMLElement* l2 = base->FirstChildElement("body")->FirstChildElement("body");
  EXPECT_STREQ(l2->Attribute("name"), "testarm_l2");
  EXPECT_STREQ(l2->Attribute("euler"), "1.2 -0.5 2");
  EXPECT_STREQ(l2->Attribute("pos"), "0.05 0 0.3");

  const MjModelPtr m = LoadModelFromXml(xml, "converted");
  const int j1 = mj_name2id(m.get(), mjOBJ_JOINT, "testarm_j1");
  const int j2 = mj_name2id(m.get(), mjOBJ_JOINT, "testarm_j2");
  const int j3 = mj_name2id(m.get(), mjOBJ_JOINT, "testarm_j3");
  ASSERT_GE(j1, 0);
  ASSERT_GE(j2, 0);
  ASSERT_GE(j3, 0);
  EXPECT_EQ(m->jnt_type[j2], mjJNT_SLIDE);
  EXPECT_NEAR(m->jnt_range[2 * j3], -M_PI, 1e-12);  // continuous: +-pi for planning
  EXPECT_NEAR(m->jnt_range[2 * j3 + 1], M_PI, 1e-12);
  ASSERT_EQ(m->nuser_jnt, 2);
  EXPECT_DOUBLE_EQ(m->jnt_user[2 * j1], 1.5);      // <limit velocity>
  EXPECT_DOUBLE_EQ(m->jnt_user[2 * j1 + 1], 3.0);  // 2 x velocity, an estimate
  EXPECT_DOUBLE_EQ(m->jnt_user[2 * j3 + 1], 4.0);
  EXPECT_DOUBLE_EQ(m->dof_armature[m->jnt_dofadr[j1]], 0.1);
  EXPECT_DOUBLE_EQ(m->dof_damping[m->jnt_dofadr[j1]], 0.5);
  // Visual geoms: no contacts, no mass; the material colour is kept.
  int visuals = 0;
  for (int g = 0; g < m->ngeom; ++g) {
    if (m->geom_group[g] != 2) continue;
    ++visuals;
    EXPECT_EQ(m->geom_contype[g], 0);
    EXPECT_EQ(m->geom_conaffinity[g], 0);
    if (m->geom_bodyid[g] == mj_name2id(m.get(), mjOBJ_BODY, "testarm_l1")) {
      EXPECT_FLOAT_EQ(m->geom_rgba[4 * g + 1], 0.5f);
    }
  }
  EXPECT_EQ(visuals, 3);
  // A flange site on the only leaf link, a home keyframe, two servos per joint.
  const int flange = mj_name2id(m.get(), mjOBJ_SITE, "arm_flange");
  ASSERT_GE(flange, 0);
  EXPECT_EQ(m->site_bodyid[flange], mj_name2id(m.get(), mjOBJ_BODY, "testarm_tool"));
  EXPECT_TRUE(NoteContains("only leaf link"));
  ASSERT_EQ(m->nkey, 1);
  EXPECT_STREQ(mj_id2name(m.get(), mjOBJ_KEY, 0), "home");
  EXPECT_EQ(m->nu, 6);
  const int pos1 = mj_name2id(m.get(), mjOBJ_ACTUATOR, "testarm_j1_pos");
  ASSERT_GE(pos1, 0);
  EXPECT_DOUBLE_EQ(m->actuator_gainprm[mjNGAIN * pos1], 2000);  // 20 x effort 100
  EXPECT_DOUBLE_EQ(m->actuator_forcerange[2 * pos1 + 1], 100);
  // The notes say what was estimated.
  EXPECT_TRUE(NoteContains("acceleration limits are estimates"));
  EXPECT_TRUE(NoteContains("2 x max velocity"));
  EXPECT_TRUE(NoteContains("continuous joints (j3)"));
  EXPECT_NE(xml.find("acceleration limits are estimates"), std::string::npos);  // in the file too
}

TEST_F(UrdfImport, HomeIsZerosClampedIntoTheLimitsOrTheValuesGiven) {
  const std::string shifted =
      Replace(kArm, "lower=\"-0.1\" upper=\"0.2\"", "lower=\"0.05\" upper=\"0.2\"");
  MjModelPtr m = LoadModelFromXml(Convert(shifted), "converted");
  ASSERT_EQ(m->nq, 3);
  EXPECT_DOUBLE_EQ(m->key_qpos[0], 0);
  EXPECT_DOUBLE_EQ(m->key_qpos[1], 0.05);  // zero clamped into [0.05, 0.2]
  EXPECT_DOUBLE_EQ(m->key_qpos[2], 0);
  EXPECT_DOUBLE_EQ(m->key_ctrl[1], 0.05);  // the servo holds it

  UrdfImportOptions options;
  options.home = {0.5, 0.1, -1};
  m = LoadModelFromXml(Convert(kArm, options), "converted");
  EXPECT_DOUBLE_EQ(m->key_qpos[0], 0.5);
  EXPECT_DOUBLE_EQ(m->key_qpos[1], 0.1);
  EXPECT_DOUBLE_EQ(m->key_qpos[2], -1);

  options.home = {0.5, 0.1};
  EXPECT_NE(testing::InputErrorMessage([&] { Convert(kArm, options); }).find("3 actuated joints: j1, j2, j3"),
            std::string::npos);
  options.home = {0.5, 0.3, 0};
  EXPECT_NE(testing::InputErrorMessage([&] { Convert(kArm, options); }).find("joint 'j2' is outside its range"),
            std::string::npos);
}

TEST_F(UrdfImport, ComposesWithAnEndEffectorIntoAStableModel) {
  const RobotModelPtr model = ComposeTestArm("vacuum");
  ASSERT_EQ(model->num_joints(), 3);
  EXPECT_EQ(model->joint_names(),
            (std::vector<std::string>{"testarm_j1", "testarm_j2", "testarm_j3"}));
  EXPECT_DOUBLE_EQ(model->max_velocity()[1], 0.5);
  EXPECT_DOUBLE_EQ(model->max_acceleration()[1], 1.0);
  EXPECT_DOUBLE_EQ(model->lower()[0], -2);
  EXPECT_DOUBLE_EQ(model->upper()[2], M_PI);

  // Hold a bent pose for 2 s at the composer's timestep: no instability, little sag.
  const mjModel* m = model->mj();
  EXPECT_DOUBLE_EQ(m->opt.timestep, 0.002);
  MjDataPtr d(mj_makeData(m));
  mj_resetDataKeyframe(m, d.get(), mj_name2id(m, mjOBJ_KEY, "home"));
  VecX q(3);
  q << 0.7, 0.1, 1.2;
  model->SetArmConfiguration(q, d->qpos);
  for (int a = 0; a < m->nu; ++a) {
    const char* name = mj_id2name(m, mjOBJ_ACTUATOR, a);
    for (int i = 0; i < 3; ++i) {
      if (std::string(name) == model->joint_names()[i] + "_pos") d->ctrl[a] = q[i];
    }
  }
  for (int step = 0; step < 1000; ++step) mj_step(m, d.get());
  EXPECT_TRUE(DataWarnings(d.get()).empty()) << JoinNames(DataWarnings(d.get()));
  const VecX reached = model->ArmConfiguration(Eigen::Map<const VecX>(d->qpos, m->nq));
  EXPECT_LT((reached - q).cwiseAbs().maxCoeff(), 0.01) << reached.transpose();
  for (int i = 0; i < m->nv; ++i) EXPECT_LT(std::abs(d->qvel[i]), 0.05);
}

// The imported arm's axes are tilted (0.6 0 0.8) and along x, off the +-z fast path of the
// folded chain: its Rodrigues turn agrees with mj_kinematics too.
TEST_F(UrdfImport, FoldedChainKinematicsMatchMujocoOnTiltedAxes) {
  const RobotModelPtr model = ComposeTestArm("parallel");
  ASSERT_FALSE(model->moving_collision_geoms().empty());
  const mjModel* m = model->kinematics_mj();
  Workspace ws(*model);
  MjDataPtr full(mj_makeData(m));
  Rng rng(5);
  for (int trial = 0; trial < 20; ++trial) {
    VecX q(3);
    for (int i = 0; i < 3; ++i) q[i] = rng.Uniform(model->lower()[i], model->upper()[i]);
    UpdateKinematics(*model, ws, q, Frames::kCollision);
    mju_copy(full->qpos, ws.data->qpos, m->nq);
    mj_kinematics(m, full.get());
    for (int g : model->moving_collision_geoms()) {
      for (int i = 0; i < 3; ++i) {
        EXPECT_NEAR(ws.data->geom_xpos[3 * g + i], full->geom_xpos[3 * g + i], 1e-12);
      }
      for (int i = 0; i < 9; ++i) {
        EXPECT_NEAR(ws.data->geom_xmat[9 * g + i], full->geom_xmat[9 * g + i], 1e-12);
      }
    }
    const int t = model->tcp_site();
    for (int i = 0; i < 3; ++i) {
      EXPECT_NEAR(ws.data->site_xpos[3 * t + i], full->site_xpos[3 * t + i], 1e-12);
    }
  }
}

// A tree with two tool links: a camera mount next to the tool.
std::string BranchedArm() {
  return Replace(kArm, "</robot>",
                 "<link name=\"camera\"/>\n<joint name=\"cam\" type=\"fixed\"><parent link=\"l1\"/>"
                 "<child link=\"camera\"/><origin xyz=\"0 0.1 0.1\"/></joint>\n</robot>");
}

TEST_F(UrdfImport, FlangeMustBeNamedWhenTheTreeHasSeveralLeaves) {
  const std::string message = testing::InputErrorMessage([&] { Convert(BranchedArm()); });
  EXPECT_NE(message.find("2 leaf links (tool, camera)"), std::string::npos) << message;

  UrdfImportOptions options;
  options.flanges = {"tool"};
  MjModelPtr m = LoadModelFromXml(Convert(BranchedArm(), options), "converted");
  EXPECT_GE(mj_name2id(m.get(), mjOBJ_SITE, "arm_flange"), 0);

  options.flanges = {"tool", "camera"};
  EXPECT_NE(testing::InputErrorMessage([&] { Convert(BranchedArm(), options); }).find("--arms"), std::string::npos);
  options.arms = {"left", "right"};
  m = LoadModelFromXml(Convert(BranchedArm(), options), "converted");
  EXPECT_EQ(m->site_bodyid[mj_name2id(m.get(), mjOBJ_SITE, "left_flange")],
            mj_name2id(m.get(), mjOBJ_BODY, "testarm_tool"));
  EXPECT_EQ(m->site_bodyid[mj_name2id(m.get(), mjOBJ_SITE, "right_flange")],
            mj_name2id(m.get(), mjOBJ_BODY, "testarm_camera"));

  options.flanges = {"wrist"};
  options.arms = {};
  EXPECT_NE(testing::InputErrorMessage([&] {
              Convert(BranchedArm(), options);
            }).find("flange link 'wrist' does not exist"),
            std::string::npos);
  options.flanges = {"base"};
  EXPECT_NE(testing::InputErrorMessage([&] { Convert(BranchedArm(), options); }).find("no moving joint"),
            std::string::npos);
}

TEST_F(UrdfImport, MimicJointsBecomeJointEqualities) {
  const std::string gripper = R"(<robot name="g">
    <link name="palm"><inertial><mass value="1"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial></link>
    <link name="left"><inertial><mass value="0.1"/><inertia ixx="1e-4" ixy="0" ixz="0" iyy="1e-4" iyz="0" izz="1e-4"/></inertial></link>
    <link name="right"><inertial><mass value="0.1"/><inertia ixx="1e-4" ixy="0" ixz="0" iyy="1e-4" iyz="0" izz="1e-4"/></inertial></link>
    <joint name="lj" type="prismatic"><parent link="palm"/><child link="left"/><axis xyz="0 1 0"/>
      <limit lower="0" upper="0.04" effort="20" velocity="0.1"/></joint>
    <joint name="rj" type="prismatic"><parent link="palm"/><child link="right"/><axis xyz="0 1 0"/>
      <limit lower="-0.04" upper="0.01"/><mimic joint="lj" multiplier="-1" offset="0.005"/></joint>
  </robot>)";
  UrdfImportOptions options;
  options.flanges = {"left"};
  const MjModelPtr m = LoadModelFromXml(Convert(gripper, options), "converted");
  ASSERT_EQ(m->neq, 1);
  EXPECT_EQ(m->eq_type[0], mjEQ_JOINT);
  EXPECT_EQ(m->eq_obj1id[0], mj_name2id(m.get(), mjOBJ_JOINT, "g_rj"));
  EXPECT_EQ(m->eq_obj2id[0], mj_name2id(m.get(), mjOBJ_JOINT, "g_lj"));
  EXPECT_DOUBLE_EQ(m->eq_data[0], 0.005);
  EXPECT_DOUBLE_EQ(m->eq_data[1], -1);
  EXPECT_EQ(m->nu, 2);  // servos on the master only
  // The follower's velocity limit is derived from the master's; home satisfies the constraint.
  const int rj = mj_name2id(m.get(), mjOBJ_JOINT, "g_rj");
  EXPECT_DOUBLE_EQ(m->jnt_user[2 * rj], 0.1);
  EXPECT_DOUBLE_EQ(m->key_qpos[m->jnt_qposadr[rj]], 0.005);
  EXPECT_TRUE(NoteContains("mimic joint rj = 0.005 + -1 x lj"));
}

TEST_F(UrdfImport, MissingVelocityOrEffortNeedsADefault) {
  const std::string no_velocity =
      Replace(kArm, "effort=\"100\" velocity=\"1.5\"", "effort=\"100\"");
  std::string message = testing::InputErrorMessage([&] { Convert(no_velocity); });
  EXPECT_NE(message.find("<joint name=\"j1\"> has no velocity limit"), std::string::npos)
      << message;
  EXPECT_NE(testing::InputErrorMessage([&] {
              Convert(Replace(kArm, "velocity=\"1.5\"", "velocity=\"0\""));
            }).find("<joint name=\"j1\"> has no velocity limit"),
            std::string::npos);
  UrdfImportOptions options;
  options.default_velocity = 1.25;
  const MjModelPtr m = LoadModelFromXml(Convert(no_velocity, options), "converted");
  EXPECT_DOUBLE_EQ(m->jnt_user[2 * mj_name2id(m.get(), mjOBJ_JOINT, "testarm_j1")], 1.25);
  EXPECT_TRUE(NoteContains("velocity limit 1.25 (the default given) for j1"));

  const std::string no_effort = Replace(kArm, "effort=\"50\" velocity=\"2\"", "velocity=\"2\"");
  message = testing::InputErrorMessage([&] { Convert(no_effort); });
  EXPECT_NE(message.find("<joint name=\"j3\"> has no effort limit"), std::string::npos) << message;
  options.default_effort = 30;
  EXPECT_NO_THROW(Convert(no_effort, options));
}

struct Malformed {
  const char* what;
  std::string urdf;
  std::string expected;  // part of the message
};

// As ROS's parser reads it: a material a link defines with its colour serves the links after it
// (PyBullet's Panda description defines panda_white in link0 and names it in every link).
TEST_F(UrdfImport, AMaterialDefinedInALinkServesTheLinksAfterIt) {
  const std::string urdf = Replace(kArm, "<visual><geometry><sphere radius=\"0.06\"/></geometry></visual>",
                                   "<visual><geometry><sphere radius=\"0.06\"/></geometry>"
                                   "<material name=\"orange\"/></visual>");
  const MjModelPtr m = LoadModelFromXml(Convert(urdf), "converted");
  const int l2 = mj_name2id(m.get(), mjOBJ_BODY, "testarm_l2");
  int visuals = 0;
  for (int g = 0; g < m->ngeom; ++g) {
    if (m->geom_bodyid[g] != l2 || m->geom_contype[g] != 0) continue;
    ++visuals;
    EXPECT_NEAR(m->geom_rgba[4 * g], 1.0, 1e-6);
    EXPECT_NEAR(m->geom_rgba[4 * g + 1], 0.5, 1e-6);
    EXPECT_NEAR(m->geom_rgba[4 * g + 2], 0.0, 1e-6);
  }
  EXPECT_EQ(visuals, 1);
  // Named before the link that defines it: an error.
  const std::string early = Replace(urdf, "<material name=\"blue\"/>", "<material name=\"orange\"/>");
  EXPECT_NE(testing::InputErrorMessage([&] { Convert(early); })
                .find("uses <material name=\"orange\">, which has no <color> here and is not "
                      "defined under <robot> or in an earlier link"),
            std::string::npos);
}

TEST_F(UrdfImport, MalformedUrdfGivesAnInputErrorNamingTheElement) {
  const std::vector<Malformed> cases = {
      {"missing parent",
       Replace(kArm, "<parent link=\"l1\"/><child link=\"l2\"/>", "<child link=\"l2\"/>"),
       "URDF (text): <joint name=\"j2\"> has no <parent link=...>"},
      {"unknown link", Replace(kArm, "<child link=\"l3\"/>", "<child link=\"l9\"/>"),
       "joint 'j3' names child link 'l9', which does not exist"},
      {"not XML", "<robot name=\"x\"><link name=\"a\"></robot>", "not XML"},
      {"empty", "", "not XML"},
      {"not a robot", "<sdf version=\"1.6\"/>", "the root element is <sdf>, not <robot>"},
      {"revolute without limit",
       Replace(kArm, "<limit lower=\"-2\" upper=\"2\" effort=\"100\" velocity=\"1.5\"/>", ""),
       "<joint name=\"j1\"> is revolute but has no <limit"},
      {"empty range", Replace(kArm, "lower=\"-2\" upper=\"2\"", ""),
       "<joint name=\"j1\"> <limit> lower=\"0\" upper=\"0\": lower must be below upper"},
      {"floating joint", Replace(kArm, "type=\"prismatic\"", "type=\"floating\""),
       "<joint name=\"j2\"> is floating"},
      {"unknown type", Replace(kArm, "type=\"prismatic\"", "type=\"ball\""),
       "<joint name=\"j2\"> has type=\"ball\""},
      {"joint to itself",
       Replace(kArm, "<parent link=\"l3\"/><child link=\"tool\"/>",
               "<parent link=\"l3\"/><child link=\"l3\"/>"),
       "<joint name=\"j4\"> connects link 'l3' to itself"},
      {"two parents",
       Replace(kArm, "<parent link=\"l3\"/><child link=\"tool\"/>",
               "<parent link=\"l3\"/><child link=\"l2\"/>"),
       "link 'l2' is the child of both joint 'j2' and joint 'j4'"},
      {"separate trees", Replace(kArm, "</robot>", "<link name=\"loose\"/></robot>"),
       "2 separate trees (roots: base, loose)"},
      {"duplicate link", Replace(kArm, "<link name=\"tool\">", "<link name=\"l1\">"),
       "two <link name=\"l1\"> elements"},
      {"bad number", Replace(kArm, "xyz=\"0.05 0 0.3\"", "xyz=\"0.05 0\""),
       "<joint name=\"j2\"> <origin>: xyz=\"0.05 0\" is not 3 numbers"},
      {"not a number", Replace(kArm, "<mass value=\"1.5\"/>", "<mass value=\"heavy\"/>"),
       "<link name=\"l2\"> <inertial> <mass>: value=\"heavy\" is not a number"},
      {"box without size", Replace(kArm, "<box size=\"0.04 0.04 0.02\"/>", "<box/>"),
       "<link name=\"tool\"> <collision> #1 <box> has no size="},
      {"empty geometry",
       Replace(kArm, "<sphere radius=\"0.06\"/></geometry></collision>", "</geometry></collision>"),
       "<link name=\"l2\"> <collision> #1 <geometry> is empty"},
      {"negative radius", Replace(kArm, "radius=\"0.04\"", "radius=\"-0.04\""),
       "<link name=\"l3\"> <collision> #1 <cylinder>: radius must be positive"},
      {"undefined material", Replace(kArm, "<material name=\"blue\"/>", "<material name=\"red\"/>"),
       "uses <material name=\"red\">, which has no <color>"},
      {"inertia not positive definite", Replace(kArm, "izz=\"0.005\"", "izz=\"-0.005\""),
       "<link name=\"l2\"> <inertia> is not positive definite"},
      {"inertia triangle", Replace(kArm, "izz=\"0.005\"", "izz=\"0.05\""),
       "<link name=\"l2\"> <inertia> violates the triangle inequality"},
      {"axis without xyz", Replace(kArm, "<axis xyz=\"0 0 1\"/>", "<axis/>"),
       "<joint name=\"j1\"> <axis> has no xyz="},
      {"zero axis", Replace(kArm, "<axis xyz=\"0 0 1\"/>", "<axis xyz=\"0 0 1e-12\"/>"),
       "<joint name=\"j1\"> <axis xyz=\"0 0 1e-12\"> has no direction"},
      {"empty dynamics", Replace(kArm, "<dynamics damping=\"0.5\"/>", "<dynamics/>"),
       "<joint name=\"j1\"> <dynamics> has neither damping"},
      {"mimic of nothing", Replace(kArm, "<dynamics damping=\"0.5\"/>", "<mimic joint=\"j7\"/>"),
       "<joint name=\"j1\"> <mimic joint=\"j7\"> names a joint that does not exist"},
  };
  for (const Malformed& c : cases) {
    SCOPED_TRACE(c.what);
    const std::string message = testing::InputErrorMessage([&] { Convert(c.urdf); });
    EXPECT_NE(message.find(c.expected), std::string::npos) << message;
  }
}

// Spacing in numbers and text around <robot> that tinyxml2 accepts are fine, although
// urdfdom's own parser would refuse them.
TEST_F(UrdfImport, AcceptsLooseSpacingAndStrayText) {
  std::string loose = Replace(kArm, "effort=\"100\"", "effort=\" 100 \"");
  loose = Replace(loose, "xyz=\"0.05 0 0.3\"", "xyz=\"0.05\t0  0.3\n\"");
  loose = Replace(loose, "<?xml version=\"1.0\"?>", "<?xml version=\"1.0\"?>>");
  const MjModelPtr m = LoadModelFromXml(Convert(loose), "converted");
  const int b = mj_name2id(m.get(), mjOBJ_BODY, "testarm_l2");
  EXPECT_DOUBLE_EQ(m->body_pos[3 * b + 2], 0.3);
  EXPECT_DOUBLE_EQ(m->actuator_forcerange[1], 100);
}

// Bad input of any shape ends in a result or an InputError: never a crash or another exception.
TEST_F(UrdfImport, RandomlyDamagedUrdfGivesAResultOrAnInputError) {
  Rng rng(99);
  const std::string arm = kArm;
  int errors = 0;
  for (int trial = 0; trial < 300; ++trial) {
    std::string damaged = arm;
    const size_t at = rng.UniformIndex(damaged.size());
    switch (trial % 3) {
      case 0:
        damaged.erase(at, 1 + rng.UniformIndex(40));
        break;
      case 1:
        damaged[at] = "<>\"/= 0-x"[rng.UniformIndex(9)];
        break;
      default:
        damaged.insert(at, damaged.substr(rng.UniformIndex(damaged.size()), 60));
        break;
    }
    try {
      UrdfToMjcf(damaged, {}, nullptr);
    } catch (const InputError&) {
      ++errors;
    } catch (const std::exception& e) {
      ADD_FAILURE() << "trial " << trial << ": " << e.what() << "\n" << damaged;
    }
  }
  EXPECT_GT(errors, 100);  // most damage is detected
}

TEST_F(UrdfImport, MissingFileIsAnInputError) {
  const std::string path = testing::TempDir() + "/nowhere/robot.urdf";
  const std::string message = testing::InputErrorMessage([&] { UrdfFileToMjcf(path, {}, nullptr); });
  EXPECT_NE(message.find(path), std::string::npos) << message;
}

// A binary STL of a tetrahedron with unit legs (MuJoCo 2.2.2 reads binary STL).
std::string TetrahedronStl() {
  const float v[4][3] = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  const int faces[4][3] = {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}};
  std::string stl(80, '\0');
  const uint32_t n = 4;
  stl.append(reinterpret_cast<const char*>(&n), 4);
  for (const auto& f : faces) {
    const float normal[3] = {0, 0, 0};
    stl.append(reinterpret_cast<const char*>(normal), 12);
    for (int i : f) stl.append(reinterpret_cast<const char*>(v[i]), 12);
    stl.append(2, '\0');
  }
  return stl;
}

TEST_F(UrdfImport, MeshesBecomeAssetsWithResolvedPaths) {
  // A ROS-style package: <pkg>/urdf/robot.urdf refers to package://<pkg>/meshes/....
  const std::string dir = testing::TempDir();
  const std::string stl = WriteFile(dir + "/arm_description/meshes/tet.stl", TetrahedronStl());
  const std::string meshy = Replace(
      Replace(kArm, "<visual><geometry><sphere radius=\"0.06\"/></geometry></visual>",
              "<visual><geometry><mesh filename=\"package://arm_description/meshes/tet.stl\" "
              "scale=\"0.1 0.1 0.1\"/></geometry></visual>"),
      "<box size=\"0.04 0.04 0.02\"/>",
      "<mesh filename=\"../meshes/tet.stl\" scale=\"0.1 0.1 0.1\"/>");
  const std::string urdf = WriteFile(dir + "/arm_description/urdf/robot.urdf", meshy);
  std::vector<std::string> notes;
  const std::string xml = UrdfFileToMjcf(urdf, {}, &notes);  // compiles it, meshes included
  tinyxml2::XMLDocument doc;
  ASSERT_EQ(doc.Parse(xml.c_str()), tinyxml2::XML_SUCCESS);
  const auto* mesh =
      doc.FirstChildElement("mujoco")->FirstChildElement("asset")->FirstChildElement("mesh");
  ASSERT_NE(mesh, nullptr);
  EXPECT_EQ(fs::path(mesh->Attribute("file")), fs::canonical(stl));
  EXPECT_STREQ(mesh->Attribute("scale"), "0.1 0.1 0.1");
  EXPECT_EQ(mesh->NextSiblingElement("mesh"), nullptr);  // both references share one asset
  // (Formats MuJoCo does not read, and non-convex collision meshes: test_mesh_assets.)

  // Composition copies the asset elsewhere: the absolute path keeps working.
  WriteFile(dir + "/out/testarm.xml", xml);
  CompositionRequest request;
  request.robot = dir + "/out/testarm.xml";
  request.gripper = "vacuum";
  const MjModelPtr composed = LoadModelFromXml(Compose(request).xml, "composed");
  EXPECT_EQ(composed->nmesh, 1);

  // An unknown package keeps the URDF filename and says so.
  notes.clear();
  const std::string lost =
      UrdfToMjcf(Replace(kArm, "<sphere radius=\"0.06\"/></geometry></visual>",
                         "<mesh filename=\"package://nopkg/l2.stl\"/></geometry></visual>"),
                 {}, &notes);
  EXPECT_NE(lost.find("file=\"package://nopkg/l2.stl\""), std::string::npos);
  bool lost_noted = false;
  for (const std::string& n : notes)
    lost_noted = lost_noted || n.find("package 'nopkg'") != std::string::npos;
  EXPECT_TRUE(lost_noted);
}

TEST_F(UrdfImport, PrefixKeepsNamesUniqueAcrossParts) {
  UrdfImportOptions options;
  options.prefix = "";
  MjModelPtr m = LoadModelFromXml(Convert(kArm, options), "converted");
  EXPECT_GE(mj_name2id(m.get(), mjOBJ_BODY, "l1"), 0);
  options.prefix = "r_";
  m = LoadModelFromXml(Convert(kArm, options), "converted");
  EXPECT_GE(mj_name2id(m.get(), mjOBJ_JOINT, "r_j1"), 0);
  EXPECT_GE(mj_name2id(m.get(), mjOBJ_ACTUATOR, "r_j1_vel"), 0);
  // Two URDF names that would collide once prefixed.
  const std::string clash = Replace(kArm, "<link name=\"tool\">", "<link name=\"r_l1\">");
  const std::string message = testing::InputErrorMessage([&] {
    Convert(Replace(clash, "<child link=\"tool\"/>", "<child link=\"r_l1\"/>"), options);
  });
  EXPECT_NE(message.find("'l1' and 'r_l1' would both be named 'r_l1'"), std::string::npos)
      << message;
}

}  // namespace
}  // namespace jist
