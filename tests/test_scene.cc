// Scenes: deterministic, standalone, collision-free at the start, physically stable clutter at
// the requested density, and clear errors for broken scene files.
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <utility>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "common/check.h"
#include "common/data_dir.h"
#include "model/mujoco_load.h"
#include "scene/scene_builder.h"
#include "support/test_support.h"

namespace jist {
namespace {

class Scenes : public testing::MujocoTest {};

SceneRequest Request(const std::string& robot, const std::string& scene, uint64_t seed) {
  SceneRequest r;
  r.robot = robot;
  r.gripper = "parallel";
  r.scene = scene;
  r.seed = seed;
  return r;
}

TEST_F(Scenes, TheSameSeedWritesTheSameFile) {
  const Scene a = BuildScene(Request("iiwa14", "table", 42));
  const Scene b = BuildScene(Request("iiwa14", "table", 42));
  const Scene c = BuildScene(Request("iiwa14", "table", 43));
  EXPECT_EQ(a.composed.xml, b.composed.xml);
  EXPECT_NE(a.composed.xml, c.composed.xml);
}

// A seed draws the same scene whatever compiler built the project. The values are the draws
// (GCC 12, x86-64) of table seed 1, the target and every clutter object's position and yaw,
// and of table seed 2, whose target is a box. The clang build of the sanitizer stage runs this
// test too, so a draw whose order is left to the compiler (two draws among one call's
// arguments) fails it.
TEST_F(Scenes, ASeedDrawsTheSameSceneUnderEveryCompiler) {
  const double drawn[][3] = {  // x, y (m), yaw (rad)
      {0.0072286444093323451, 0.039435683311992299, -0.67380059895957989},
      {0.29159634480166285, 0.41149635019597469, 1.0624664178468002},
      {-0.21866958863797997, -0.10630792477047643, -0.022155954404275313},
      {-0.28532178899338612, -0.19586072763448106, 3.030039777707108},
      {-0.16180614686147879, 0.20296249291355303, 2.1203652505994395},
      {-0.23498333554817599, 0.25052549095952908, 1.1912330265425846},
      {0.22012257711223515, 0.057123086879586352, 0.10015165026111152},
      {-0.33759216418540017, 0.1662365997531004, -0.5053174706899447},
      {-0.1219110503371689, -0.20774189498231435, -1.3072857420153181},
      {0.046572786238910688, -0.38438866276423611, -2.6348230550148282},
      {0.2041027250527721, -0.37875618691703455, -1.882215447269729},
      {-0.10708124901140742, -0.11974616221844384, -1.0914865032849601},
      {-0.32165150784819924, 0.36000734365332915, 0.026810829270397907},
  };
  const Scene one = BuildScene(Request("iiwa14", "table", 1));
  ASSERT_EQ(one.objects.size(), std::size(drawn));
  for (size_t i = 0; i < one.objects.size(); ++i) {
    const Transform& X = one.objects[i].X_WO;
    EXPECT_NEAR(X.translation().x(), drawn[i][0], 1e-12) << one.objects[i].name;
    EXPECT_NEAR(X.translation().y(), drawn[i][1], 1e-12) << one.objects[i].name;
    EXPECT_NEAR(std::atan2(X.linear()(1, 0), X.linear()(0, 0)), drawn[i][2], 1e-12)
        << one.objects[i].name;
  }
  const Scene two = BuildScene(Request("iiwa14", "table", 2));
  const SceneObject& box = two.target();
  EXPECT_NEAR(box.shape.half_size.x(), 0.025608891721030144, 1e-12);
  EXPECT_NEAR(box.shape.half_size.y(), 0.024339624454734084, 1e-12);
  EXPECT_NEAR(box.shape.half_size.z(), 0.068137932212878893, 1e-12);
  EXPECT_NEAR(box.X_WO.translation().x(), 0.067655013693578542, 1e-12);
  EXPECT_NEAR(box.X_WO.translation().y(), -0.052802637647007392, 1e-12);
}

TEST_F(Scenes, EveryRobotStandsInEverySceneAndPlainMujocoLoadsIt) {
  for (const std::string robot : {"iiwa14", "baxter", "sda10f"}) {
    for (const std::string& scene_id : SceneIds()) {
      const Scene scene = BuildScene(Request(robot, scene_id, 7));
      const std::string path = testing::TempDir() + "/" + robot + "_" + scene_id + ".xml";
      std::ofstream(path) << scene.composed.xml;
      const MjModelPtr m = LoadModelFromFile(path);
      ASSERT_GE(mj_name2id(m.get(), mjOBJ_KEY, "start"), 0);
      ASSERT_GE(mj_name2id(m.get(), mjOBJ_BODY, "target"), 0);
      MjDataPtr d(mj_makeData(m.get()));
      mj_resetDataKeyframe(m.get(), d.get(), mj_name2id(m.get(), mjOBJ_KEY, "start"));
      mj_forward(m.get(), d.get());
      for (int c = 0; c < d->ncon; ++c) {
        EXPECT_GT(d->contact[c].dist, -1e-4) << robot << " at the " << scene_id;
      }
      // Objects are free bodies, so the executor can push and lift them.
      const int target = mj_name2id(m.get(), mjOBJ_BODY, "target");
      EXPECT_EQ(m->jnt_type[m->body_jntadr[target]], mjJNT_FREE);
    }
  }
}

TEST_F(Scenes, ClutterRespectsTheClearanceAndStaysOnItsSurface) {
  for (const double clearance : {0.02, 0.057, 0.1}) {
    SceneRequest r = Request("iiwa14", "table", 11);
    r.clearance = clearance;
    r.objects = 12;
    const Scene scene = BuildScene(r);
    ASSERT_GE(scene.objects.size(), 2u);
    const Surface& surface = scene.spec.surfaces.at(scene.spec.clutter.surface);
    for (size_t i = 1; i < scene.objects.size(); ++i) {
      const SceneObject& o = scene.objects[i];
      EXPECT_GE(FootprintGap(scene.target(), o), clearance - 1e-9) << o.name;
      EXPECT_NEAR(o.X_WO.translation().z() - o.shape.half_size.z(), surface.z, 1e-3) << o.name;
      EXPECT_LE(o.shape.height(), surface.max_height);
      for (size_t j = 1; j < i; ++j) EXPECT_GT(FootprintGap(o, scene.objects[j]), 0.0);
    }
  }
}

TEST_F(Scenes, DensityControlsHowCloseClutterComes) {
  auto nearest = [](const Scene& s) {
    double best = 1e9;
    for (size_t i = 1; i < s.objects.size(); ++i) best = std::min(best, FootprintGap(s.target(), s.objects[i]));
    return best;
  };
  double dense = 0, sparse = 0;
  for (uint64_t seed = 1; seed <= 5; ++seed) {
    SceneRequest r = Request("iiwa14", "table", seed);
    r.clearance = 0.02;
    dense += nearest(BuildScene(r));
    r.clearance = 0.12;
    sparse += nearest(BuildScene(r));
  }
  EXPECT_LT(dense, sparse);
}

TEST_F(Scenes, TheShelfTargetSitsDeepInItsBinBehindClutter) {
  const Scene scene = BuildScene(Request("iiwa14", "shelf", 3));
  const Vec3 t = scene.target().X_WO.translation();
  EXPECT_GT(t.x(), 0.25) << "deep in the 0.40 m bin";
  int in_front = 0;
  for (size_t i = 1; i < scene.objects.size(); ++i) {
    in_front += scene.objects[i].X_WO.translation().x() < t.x();
  }
  EXPECT_GE(in_front, 1);
}

TEST_F(Scenes, ClutterStaysPutUnderPhysics) {
  // The start state is physically at rest: a second of simulation with the robot holding its
  // pose moves no object by more than 5 mm.
  for (const std::string scene_id : {"table", "shelf"}) {
    const Scene scene = BuildScene(Request("sda10f", scene_id, 5));
    const MjModelPtr m = LoadModelFromXml(scene.composed.xml, "scene");
    MjDataPtr d(mj_makeData(m.get()));
    mj_resetDataKeyframe(m.get(), d.get(), mj_name2id(m.get(), mjOBJ_KEY, "start"));
    mj_forward(m.get(), d.get());
    std::vector<Vec3> before;
    for (const SceneObject& o : scene.objects) {
      const int b = mj_name2id(m.get(), mjOBJ_BODY, o.name.c_str());
      before.emplace_back(d->xpos[3 * b], d->xpos[3 * b + 1], d->xpos[3 * b + 2]);
    }
    for (int i = 0; i < 500; ++i) mj_step(m.get(), d.get());
    for (size_t k = 0; k < scene.objects.size(); ++k) {
      const int b = mj_name2id(m.get(), mjOBJ_BODY, scene.objects[k].name.c_str());
      const Vec3 after(d->xpos[3 * b], d->xpos[3 * b + 1], d->xpos[3 * b + 2]);
      EXPECT_LT((after - before[k]).norm(), 0.005) << scene.objects[k].name << " at the " << scene_id;
    }
  }
}

// --- bad input ---

class SceneFiles : public testing::MujocoTest {
 protected:
  // A copy of the table scene with `edit` applied to its JSON text, written next to a copy of
  // its MJCF.
  std::string EditedTable(const std::function<void(std::string&)>& edit) {
    const std::string dir = testing::TempDir();
    const std::filesystem::path scenes = DataDir() / "scenes";
    std::filesystem::copy_file(scenes / "table.xml", dir + "/table.xml",
                               std::filesystem::copy_options::overwrite_existing);
    std::ifstream in(scenes / "table.json");
    std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    edit(text);
    const std::string path = dir + "/edited.json";
    std::ofstream(path) << text;
    return path;
  }

  // A copy of a shipped scene with `edit` applied to its JSON document.
  std::string EditedJson(const std::string& scene, const std::function<void(nlohmann::json&)>& edit) {
    const std::string dir = testing::TempDir();
    const std::filesystem::path scenes = DataDir() / "scenes";
    std::filesystem::copy_file(scenes / (scene + ".xml"), dir + "/" + scene + ".xml",
                               std::filesystem::copy_options::overwrite_existing);
    std::ifstream in(scenes / (scene + ".json"));
    nlohmann::json doc = nlohmann::json::parse(in);
    edit(doc);
    const std::string path = dir + "/edited_" + scene + ".json";
    std::ofstream(path) << doc.dump(1);
    return path;
  }

  std::string ErrorOf(const std::string& scene_path, const std::string& robot = "iiwa14") {
    SceneRequest r = Request(robot, scene_path, 1);
    try {
      BuildScene(r);
    } catch (const InputError& e) {
      return e.what();
    }
    return "";
  }
};

void Replace(std::string& text, const std::string& from, const std::string& to) {
  const size_t at = text.find(from);
  ASSERT_NE(at, std::string::npos) << from;
  text.replace(at, from.size(), to);
}

TEST_F(SceneFiles, AnUnknownSceneListsTheValidOnes) {
  const std::string error = ErrorOf("kitchen");
  EXPECT_NE(error.find("unknown scene 'kitchen'"), std::string::npos) << error;
  EXPECT_NE(error.find("shelf"), std::string::npos) << error;
  EXPECT_NE(error.find("table"), std::string::npos) << error;
}

TEST_F(SceneFiles, AMissingFieldIsNamed) {
  const std::string path = EditedJson("table", [](nlohmann::json& d) { d.erase("place"); });
  const std::string error = ErrorOf(path);
  EXPECT_NE(error.find("place is missing"), std::string::npos) << error;
}

// A misspelt field would otherwise leave its default in place without a word.
TEST_F(SceneFiles, UnknownAndMisspeltFieldsAreNamedWithTheNearestValidOne) {
  struct Case {
    std::function<void(nlohmann::json&)> edit;
    std::string expected;
  };
  const std::vector<Case> cases = {
      {[](nlohmann::json& d) { d["plaice"] = d["place"]; },
       "plaice is not a field of a scene (did you mean 'place'?)"},
      {[](nlohmann::json& d) { d["clutter"]["cuont"] = 3; },
       "clutter.cuont is not a field of clutter (did you mean 'count'?)"},
      {[](nlohmann::json& d) { d["target"]["yaww"] = 0.1; },
       "target.yaww is not a field of target (did you mean 'yaw'?)"},
      {[](nlohmann::json& d) { d["place"]["yaw"] = 0.1; }, "place.yaw is not a field of place"},
      {[](nlohmann::json& d) { d["surfaces"]["table_top"]["max_heigth"] = 0.3; },
       "surfaces.table_top.max_heigth is not a field of surfaces.table_top (did you mean "
       "'max_height'?)"},
      {[](nlohmann::json& d) { d["robots"]["iiwa14"]["pedestal_hieght"] = 0.5; },
       "robots.iiwa14.pedestal_hieght is not a field of robots.iiwa14 (did you mean "
       "'pedestal_height'?)"},
      {[](nlohmann::json& d) { d["camera"]["distnce"] = 2; },
       "camera.distnce is not a field of camera (did you mean 'distance'?)"},
      {[](nlohmann::json& d) {
         d["views"] = {{{"name", "v"}, {"lookat", {0, 0, 1}}, {"distance", 2}, {"azimuth", 0},
                        {"elevation", -20}, {"fov", 45}}};
       },
       "views[0].fov is not a field of views[0]"},
      {[](nlohmann::json& d) {
         d["clutter"]["shapes"] = {{{"type", "box"}, {"size", {0.05, 0.05, 0.1}}, {"mas", 0.2}}};
       },
       "clutter.shapes[0].mas is not a field of clutter.shapes[0] (did you mean 'mass'?)"},
      {[](nlohmann::json& d) {
         d["objects"] = {{{"type", "box"}, {"size", {0.05, 0.05, 0.1}}, {"surface", "table_top"},
                          {"position", {0.3, 0.4}}, {"colour", "red"}}};
       },
       "objects[0].colour is not a field of objects[0]; its fields: name, label, type"},
  };
  for (const Case& c : cases) {
    const std::string error = ErrorOf(EditedJson("table", c.edit));
    EXPECT_NE(error.find(c.expected), std::string::npos) << c.expected << "\n  got: " << error;
  }
  // A field far from every valid name gets the list, no guess.
  const std::string error =
      ErrorOf(EditedJson("table", [](nlohmann::json& d) { d["xyzzy_unrelated"] = 1; }));
  EXPECT_EQ(error.find("did you mean"), std::string::npos) << error;
  EXPECT_NE(error.find("its fields: format, title, mjcf"), std::string::npos) << error;
}

// Numbers that parse but cannot describe a scene: far coordinates, sizes and masses beyond an
// object, a camera behind its target, a start joint past its limit.
TEST_F(SceneFiles, NumbersOutsideWhatAFieldMeansAreNamed) {
  struct Case {
    std::string scene;
    std::function<void(nlohmann::json&)> edit;
    std::string expected;
  };
  const nlohmann::json big_box = {{"type", "box"}, {"size", {1e300, 0.05, 0.1}}};
  const std::vector<Case> cases = {
      {"table", [](nlohmann::json& d) { d["target"]["half_size"] = {1e300, 0.1}; },
       "target.half_size has 1e+300; scene coordinates and extents are within +-100 m"},
      {"table", [](nlohmann::json& d) { d["surfaces"]["table_top"]["z"] = 1e6; },
       "surfaces.table_top.z is 1e+06; it must be in -100 .. 100 m"},
      {"table", [](nlohmann::json& d) { d["camera"]["distance"] = -2.6; },
       "camera.distance is -2.6; it must be in (0, 100] m"},
      {"table", [](nlohmann::json& d) { d["camera"]["elevation"] = 95; },
       "camera.elevation is 95; it must be within (-90, 90) degrees"},
      {"table", [&](nlohmann::json& d) { d["clutter"]["shapes"] = nlohmann::json::array({big_box}); },
       "clutter.shapes[0].size has 1e+300; scene coordinates and extents are within +-100 m"},
      {"table",
       [](nlohmann::json& d) {
         d["clutter"]["shapes"] = {{{"type", "box"}, {"size", {3, 0.05, 0.1}}}};
       },
       "clutter.shapes[0].size is [3, 0.05, 0.1]; objects measure 5 mm to 2 m"},
      {"table",
       [](nlohmann::json& d) {
         d["target"]["shapes"] = {{{"type", "box"}, {"size", {0.05, 0.05, 0.1}}, {"mass", 1e9}}};
       },
       "target.shapes[0].mass is 1e+09; it must be in (0, 100] kg"},
      {"table", [](nlohmann::json& d) { d["robots"]["iiwa14"]["pedestal_height"] = -1; },
       "robots.iiwa14.pedestal_height is -1; it must be in 0 .. 100 m"},
      {"table", [](nlohmann::json& d) { d["clutter"]["corridor_half_width"] = -0.1; },
       "clutter.corridor_half_width is -0.1; it must be in 0 .. 100 m"},
      {"shelf", [](nlohmann::json& d) { d["robots"]["iiwa14"]["start"]["iiwa_joint_1"] = 100; },
       "robots.iiwa14.start: joint 'iiwa_joint_1' = 100 is outside its range"},
      {"shelf", [](nlohmann::json& d) { d["robots"]["iiwa14"]["start"]["iiwa_joint_l"] = 0.1; },
       "robots.iiwa14.start names joint 'iiwa_joint_l', which the composed model does not have "
       "(did you mean 'iiwa_joint_1'?)"},
  };
  for (const Case& c : cases) {
    const std::string error = ErrorOf(EditedJson(c.scene, c.edit));
    EXPECT_NE(error.find(c.expected), std::string::npos) << c.expected << "\n  got: " << error;
  }
}

// A hostile file nests arrays far deeper than any scene; printing or converting it must not
// exhaust the stack.
TEST_F(SceneFiles, DeepNestingIsRefusedBeforeParsing) {
  const std::string path = testing::TempDir() + "/deep.json";
  std::ofstream(path) << std::string(200000, '[') << std::string(200000, ']');
  const std::string error = ErrorOf(path);
  EXPECT_NE(error.find("nests arrays and objects more than 64 deep (at byte 64)"),
            std::string::npos)
      << error;
}

TEST_F(SceneFiles, AMalformedFieldNamesFieldAndValue) {
  const std::string path = EditedTable([](std::string& t) {
    Replace(t, "\"centre\": [0.05, 0.0]", "\"centre\": [0.05]");
  });
  const std::string error = ErrorOf(path);
  EXPECT_NE(error.find("target.centre must be an array of 2 numbers"), std::string::npos) << error;
}

// A count that is not a whole number or would take the generator very long, and a clearance
// that is negative or beyond any clutter region, from the file or from the request.
TEST_F(SceneFiles, ClutterCountsAndClearancesOutOfRangeAreNamed) {
  std::ifstream in(DataDir() / "scenes" / "table.json");
  const nlohmann::json table = nlohmann::json::parse(in);
  const std::string count = StrCat("\"count\": ", table["clutter"]["count"].dump());
  const std::string clearance = StrCat("\"clearance\": ", table["clutter"]["clearance"].dump());
  for (const char* bad : {"1.7", "-1", "65", "2e9", "1e10"}) {
    const std::string path = EditedTable([&](std::string& t) {
      Replace(t, count, StrCat("\"count\": ", bad));
    });
    const std::string error = ErrorOf(path);
    EXPECT_NE(error.find("clutter.count"), std::string::npos) << bad << ": " << error;
    EXPECT_NE(error.find("whole number in 0 .. 64"), std::string::npos) << bad << ": " << error;
  }
  for (const char* bad : {"-0.01", "1e6"}) {
    const std::string path = EditedTable([&](std::string& t) {
      Replace(t, clearance, StrCat("\"clearance\": ", bad));
    });
    const std::string error = ErrorOf(path);
    EXPECT_NE(error.find("clutter.clearance"), std::string::npos) << bad << ": " << error;
  }
  SceneRequest r = Request("iiwa14", "table", 1);
  const auto error_of = [](const SceneRequest& request) -> std::string {
    try {
      BuildScene(request);
    } catch (const InputError& e) {
      return e.what();
    }
    return "";
  };
  for (int objects : {-5, -2, 65, 100000}) {
    r.objects = objects;
    const std::string error = error_of(r);
    EXPECT_NE(error.find(StrCat("objects ", objects, ": expected 0 .. 64")), std::string::npos)
        << error;
  }
  r.objects = -1;
  for (double c : {-0.5, 0.51, std::nan(""), 1e300}) {
    r.clearance = c;
    const std::string error = error_of(r);
    EXPECT_NE(error.find("clearance"), std::string::npos) << c << ": " << error;
    EXPECT_NE(error.find("0 .. 0.5 m"), std::string::npos) << c << ": " << error;
  }
}

TEST_F(SceneFiles, AnUnknownObjectTypeListsTheValidTypes) {
  const std::string path = EditedTable([](std::string& t) {
    Replace(t, "\"camera\":", "\"objects\": [{\"type\": \"sphere\", \"size\": [0.05, 0.05, 0.05], "
                              "\"surface\": \"table_top\", \"position\": [0.3, 0.4]}],\n  \"camera\":");
  });
  const std::string error = ErrorOf(path);
  EXPECT_NE(error.find("unknown object type 'sphere'"), std::string::npos) << error;
  EXPECT_NE(error.find("box, cylinder"), std::string::npos) << error;
}

TEST_F(SceneFiles, AnObjectInsideAnotherIsNamed) {
  const std::string path = EditedTable([](std::string& t) {
    Replace(t, "\"camera\":",
            "\"objects\": [{\"name\": \"jar\", \"type\": \"cylinder\", \"size\": [0.08, 0.08, 0.1], "
            "\"surface\": \"table_top\", \"position\": [0.3, 0.4]}, {\"name\": \"tin\", "
            "\"type\": \"box\", \"size\": [0.06, 0.06, 0.06], \"surface\": \"table_top\", "
            "\"position\": [0.32, 0.41]}],\n  \"camera\":");
  });
  const std::string error = ErrorOf(path);
  EXPECT_NE(error.find("('tin') is placed inside object 'jar'"), std::string::npos) << error;
}

TEST_F(SceneFiles, ARobotBaseInsideTheTableIsAnError) {
  const std::string path = EditedTable([](std::string& t) {
    Replace(t, "\"sda10f\": {\"base\": [-0.62, 0.0, 0.0]}", "\"sda10f\": {\"base\": [0.0, 0.0, 0.0]}");
  });
  const std::string error = ErrorOf(path, "sda10f");
  EXPECT_NE(error.find("the robot is placed inside the environment"), std::string::npos) << error;
}

TEST_F(SceneFiles, NotJsonIsAnError) {
  const std::string path = EditedTable([](std::string& t) { t = "{ this is not json"; });
  EXPECT_NE(ErrorOf(path).find("is not valid JSON"), std::string::npos);
}

// --- cameras ---

TEST_F(SceneFiles, EveryComposedSceneHasItsViewsAndAWristCameraAlongTheApproach) {
  const Scene scene = BuildScene(Request("iiwa14", "table", 1));
  const MjModelPtr m = LoadModelFromXml(scene.composed.xml, "the scene");
  for (const char* name : {"view_main", "view_side", "wrist"}) {
    EXPECT_GE(mj_name2id(m.get(), mjOBJ_CAMERA, name), 0) << name;
  }
  MjDataPtr d(mj_makeData(m.get()));
  mj_resetDataKeyframe(m.get(), d.get(), mj_name2id(m.get(), mjOBJ_KEY, "start"));
  mj_forward(m.get(), d.get());
  const int wrist = mj_name2id(m.get(), mjOBJ_CAMERA, "wrist");
  const int tcp = mj_name2id(m.get(), mjOBJ_SITE, "tcp");
  EXPECT_EQ(m->cam_bodyid[wrist], m->site_bodyid[tcp]) << "the camera moves with the hand";
  const Vec3 look(-d->cam_xmat[9 * wrist + 2], -d->cam_xmat[9 * wrist + 5],
                  -d->cam_xmat[9 * wrist + 8]);
  const Vec3 approach(d->site_xmat[9 * tcp + 2], d->site_xmat[9 * tcp + 5],
                      d->site_xmat[9 * tcp + 8]);
  EXPECT_GT(look.dot(approach), 0.85) << "looks along the approach";
  // The two views look at the scene's lookat from different directions.
  const int main = mj_name2id(m.get(), mjOBJ_CAMERA, "view_main");
  const int side = mj_name2id(m.get(), mjOBJ_CAMERA, "view_side");
  const Vec3 main_look(-d->cam_xmat[9 * main + 2], -d->cam_xmat[9 * main + 5],
                       -d->cam_xmat[9 * main + 8]);
  const Vec3 side_look(-d->cam_xmat[9 * side + 2], -d->cam_xmat[9 * side + 5],
                       -d->cam_xmat[9 * side + 8]);
  EXPECT_LT(main_look.dot(side_look), std::cos(40 * M_PI / 180));
  const SceneCamera& c = scene.spec.camera;
  const Vec3 eye(d->cam_xpos[3 * main], d->cam_xpos[3 * main + 1], d->cam_xpos[3 * main + 2]);
  EXPECT_NEAR((eye - c.lookat).norm(), c.distance, 1e-4);
  EXPECT_NEAR((c.lookat - eye).normalized().dot(main_look), 1.0, 1e-6);
}

TEST_F(SceneFiles, TheFilesViewsReplaceTheDefaultsAndBadOnesAreNamed) {
  const std::string views = R"("views": [
    {"name": "over_table", "lookat": [0, 0, 0.75], "distance": 1.5, "azimuth": 180, "elevation": -60},
    {"name": "low", "lookat": [0, 0, 0.8], "distance": 1.2, "azimuth": 90, "elevation": -5}],
  "camera":)";
  const std::string path = EditedTable([&](std::string& t) { Replace(t, "\"camera\":", views); });
  const Scene scene = BuildScene(Request("iiwa14", path, 1));
  const MjModelPtr m = LoadModelFromXml(scene.composed.xml, "the scene");
  EXPECT_GE(mj_name2id(m.get(), mjOBJ_CAMERA, "over_table"), 0);
  EXPECT_GE(mj_name2id(m.get(), mjOBJ_CAMERA, "low"), 0);
  EXPECT_LT(mj_name2id(m.get(), mjOBJ_CAMERA, "view_main"), 0);
  for (const auto& [bad, words] : std::vector<std::pair<std::string, std::string>>{
           {R"("views": [{"name": "wrist", "lookat": [0,0,1], "distance": 1, "azimuth": 0, "elevation": -10}], "camera":)",
            "views[0].name 'wrist'"},
           {R"("views": [{"name": "a b", "lookat": [0,0,1], "distance": 1, "azimuth": 0, "elevation": -10}], "camera":)",
            "views[0].name 'a b'"},
           {R"("views": [{"name": "v", "lookat": [0,0,1], "distance": 0, "azimuth": 0, "elevation": -10}], "camera":)",
            "views[0].distance is 0; it must be in (0, 100] m"},
           {R"("views": [{"name": "v", "lookat": [0,0,1], "distance": 1, "azimuth": 0, "elevation": -90}], "camera":)",
            "views[0].elevation is -90; it must be within (-90, 90) degrees"},
           {R"("views": [], "camera":)", "views must be a non-empty array"}}) {
    const std::string edited = EditedTable([&b = bad](std::string& t) { Replace(t, "\"camera\":", b); });
    const std::string error = ErrorOf(edited);
    EXPECT_NE(error.find(words), std::string::npos) << error;
  }
}

}  // namespace
}  // namespace jist
