// Mesh objects and sized objects in scene files: a mesh's hull, units and resting pose; its
// grasps for the jaws, the ReFlex and suction; scene files that give the target's and the
// clutter's shapes; and clear errors for meshes and shapes that cannot be used.
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <limits>
#include <string>

#include <gtest/gtest.h>

#include "common/check.h"
#include "common/data_dir.h"
#include "common/rng.h"
#include "manipulation/mesh_grasps.h"
#include "manipulation/problem.h"
#include "scene/clutter.h"
#include "scene/mesh_shape.h"
#include "scene/objects.h"
#include "scene/scene_spec.h"
#include "support/test_support.h"

namespace jist {
namespace {

namespace fs = std::filesystem;

fs::path Objects() { return DataDir() / "scenes" / "objects"; }

std::string Write(const std::string& name, const std::string& text) {
  const std::string path = testing::TempDir() + "/" + name;
  std::ofstream(path) << text;
  return path;
}

// The table scene with the target (and, when given, the clutter) drawn from these shapes.
std::string TableWith(const std::string& target_shapes, const std::string& clutter_shapes = "",
                      const std::string& name = "scene.json") {
  const fs::path table = DataDir() / "scenes";
  return Write(name, StrCat(R"({"format": "jist-scene/1", "mjcf": ")", (table / "table.xml").string(),
                            R"(", "surfaces": {"top": {"z": 0.75, "centre": [0, 0], "half_size": [0.39, 0.59]}},
  "target": {"surface": "top", "centre": [0.05, 0], "half_size": [0.06, 0.1], "shapes": )",
                            target_shapes, R"(},
  "clutter": {"surface": "top", "centre": [-0.02, 0], "half_size": [0.36, 0.45], "count": 8,
              "clearance": 0.057, "front": [-1, 0], "corridor_half_width": 0.075)",
                            clutter_shapes.empty() ? "" : ", \"shapes\": " + clutter_shapes, R"(},
  "place": {"surface": "top", "centre": [-0.05, -0.35], "half_size": [0.1, 0.08]},
  "robots": {"iiwa14": {"base": [-0.6, 0, 0.75], "pedestal_height": 0.75}}})"));
}

std::string Mesh(const std::string& file, const std::string& extra = "") {
  return StrCat(R"({"type": "mesh", "file": ")", (Objects() / file).string(), "\"", extra, "}");
}

class MeshObjects : public testing::MujocoTest {};

TEST_F(MeshObjects, AMeshInMillimetresStandsAsTheFileHasIt) {
  const auto bottle = LoadMeshShape(Objects() / "bottle.obj", 0.001, "test");
  EXPECT_EQ(bottle->resting, "as in the file");
  EXPECT_NEAR(bottle->half_size.x(), 0.032, 1e-6);
  EXPECT_NEAR(bottle->half_size.y(), 0.032, 1e-6);
  EXPECT_NEAR(bottle->half_size.z(), 0.105, 1e-6);
  // Upright: the file's z stays up, its base (z = 0) goes to the bottom of the bounding box.
  EXPECT_TRUE(bottle->X_OF.linear().isApprox(Mat3::Identity(), 1e-9));
  EXPECT_NEAR(bottle->X_OF.translation().z(), -0.105, 1e-6);
  // The centre of mass of a bottle sits below the middle of its height.
  EXPECT_LT(bottle->com.z(), -0.01);
  EXPECT_NEAR(bottle->com.head<2>().norm(), 0.0, 1e-6);
  // Facets: the flat base, a ring of sides per profile segment, the flat top.
  int down = 0;
  for (const HullFacet& f : bottle->hull.facets) down += f.normal.z() < -0.9999;
  EXPECT_EQ(down, 1);
  // The same file at another scale is another shape.
  const auto big = LoadMeshShape(Objects() / "bottle.obj", 0.002, "test");
  EXPECT_NEAR(big->half_size.z(), 0.21, 1e-6);
}

TEST_F(MeshObjects, AnObjectTheFilePoseDoesNotHoldIsTurnedOntoAFace) {
  // A prism standing on an edge, apex down: it rests on its widest face, upside down.
  const std::string prism = Write("prism.obj",
                                  "v 0 0 0\nv -0.03 0 0.05\nv 0.03 0 0.05\n"
                                  "v 0 0.08 0\nv -0.03 0.08 0.05\nv 0.03 0.08 0.05\n"
                                  "f 1 3 2\nf 4 5 6\nf 1 2 5 4\nf 1 4 6 3\nf 2 3 6 5\n");
  const auto shape = LoadMeshShape(prism, 1.0, "test");
  EXPECT_NE(shape->resting.find("turned onto its face"), std::string::npos) << shape->resting;
  const HullFacet* base = nullptr;
  for (const HullFacet& f : shape->hull.facets) {
    if (f.normal.z() < -0.9999) base = &f;
  }
  ASSERT_NE(base, nullptr);
  // (MuJoCo keeps vertices in single precision.)
  EXPECT_NEAR(base->area, 0.06 * 0.08, 1e-8);
  EXPECT_NEAR(base->offset, shape->half_size.z(), 1e-7);  // the base is at z = -half height
  EXPECT_NEAR(shape->half_size.z(), 0.025, 1e-7);
  // Its centre of mass is nearer the base than the apex now.
  EXPECT_LT(shape->com.z(), 0);
}

// The other faces a place may set a mesh down on: steady ones only, each turned face down.
TEST_F(MeshObjects, ACartonRestsOnItsSidesAndABottleOnlyOnItsBase) {
  const auto carton = LoadMeshShape(Objects() / "carton.obj", 1.0, "test");
  ASSERT_GE(carton->other_rests.size(), 2u);
  for (const Mat3& R : carton->other_rests) {
    EXPECT_TRUE((R * R.transpose()).isApprox(Mat3::Identity(), 1e-9));
    // Some face of the hull turns to face straight down, and the centre of mass stands over
    // it, at least 10 degrees from tipping.
    bool face_down = false;
    for (const HullFacet& f : carton->hull.facets) face_down |= (R * f.normal).z() < -0.9999;
    EXPECT_TRUE(face_down);
    EXPECT_LT((R * Vec3::UnitZ()).z(), 0.9999) << "not the pose it stands in";
  }
  // The bottle's round side rolls and its neck is too narrow to stand on.
  const auto bottle = LoadMeshShape(Objects() / "bottle.obj", 0.001, "test");
  EXPECT_TRUE(bottle->other_rests.empty()) << bottle->other_rests.size();
}

// A place of a mesh target sets it down upright first and then on its other steady faces,
// each just above the surface and clear of the clutter.
TEST_F(MeshObjects, PlacementsOfACartonLayItOnItsSidesJustAboveTheTable) {
  SceneRequest request;
  request.robot = "iiwa14";
  request.gripper = "parallel";
  request.scene = TableWith(StrCat("[", Mesh("carton.obj"), "]"), "", "carton_place.json");
  request.seed = 1;
  const ManipulationProblem p = MakeProblem(request, Task::kPlace);
  const SceneObject& target = p.scene.target();
  ASSERT_EQ(target.shape.kind, ShapeKind::kMesh);
  int upright = 0, lying = 0;
  for (const GoalPose& g : p.goals) {
    const bool up = g.X_WO_final.linear()(2, 2) > 0.9999;
    (up ? upright : lying) += 1;
    double lowest = std::numeric_limits<double>::infinity();
    for (const Vec3& v : target.shape.mesh->hull.vertices) {
      lowest = std::min(lowest, (g.X_WO_final * v).z());
    }
    EXPECT_NEAR(lowest, 0.75 + 1e-3, 1e-6);
    SceneObject placed = target;
    placed.X_WO = g.X_WO_final;
    for (size_t i = 1; i < p.scene.objects.size(); ++i) {
      EXPECT_GE(FootprintGap(placed, p.scene.objects[i]), ProblemSettings{}.placement_gap - 1e-9);
    }
  }
  EXPECT_GT(upright, 0);
  EXPECT_GT(lying, 0);
  EXPECT_TRUE(p.goals.front().X_WO_final.linear()(2, 2) > 0.9999) << "upright placements first";
}

TEST_F(MeshObjects, RaysLeaveAndEnterTheHullAtItsFaces) {
  const auto carton = LoadMeshShape(Objects() / "carton.obj", 1.0, "test");
  double t;
  Vec3 n;
  ASSERT_TRUE(carton->hull.RayExit(Vec3::Zero(), Vec3::UnitX(), &t, &n));
  EXPECT_NEAR(t, 0.0275, 1e-7);
  EXPECT_TRUE(n.isApprox(Vec3::UnitX(), 1e-7));
  ASSERT_TRUE(carton->hull.RayEnter(Vec3(0, -1, 0), Vec3::UnitY(), &t, &n));
  EXPECT_NEAR(t, 1 - 0.0275, 1e-7);
  EXPECT_TRUE(n.isApprox(-Vec3::UnitY(), 1e-7));
  EXPECT_FALSE(carton->hull.RayEnter(Vec3(0, -1, 0.5), Vec3::UnitY(), &t, &n));
  EXPECT_FALSE(carton->hull.RayExit(Vec3(0, -1, 0), Vec3::UnitY(), &t, &n));  // not inside
  EXPECT_LT(carton->hull.PlaneDistance(Vec3::Zero()), 0);
  EXPECT_NEAR(carton->hull.PlaneDistance(Vec3(0.1, 0, 0)), 0.1 - 0.0275, 1e-7);
}

TEST_F(MeshObjects, MeshesThatCannotBeUsedAreClearErrors) {
  const std::string flat = Write("flat.obj", "v 0 0 0\nv 0.1 0 0\nv 0 0.1 0\nv 0.1 0.1 0\nf 1 2 4 3\n");
  const std::string garbage = Write("garbage.obj", "this is not a mesh\n");
  const std::string not_finite = Write("nan.obj", "v nan 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\n"
                                                  "f 1 2 3\nf 1 2 4\nf 1 3 4\nf 2 3 4\n");
  const std::string empty = Write("empty.obj", "");
  const std::string binary = Write("noise.stl", std::string(3000, '\x7f'));
  const std::string huge = (Objects() / "jar.obj").string();
  struct Bad {
    std::string file;
    double scale;
    std::string says;
  };
  for (const Bad& bad : {Bad{"/no/such/mug.obj", 1.0, "does not exist"},
                         Bad{flat, 1.0, "flat.obj"}, Bad{garbage, 1.0, "garbage.obj"},
                         Bad{not_finite, 1.0, "nan.obj"}, Bad{empty, 1.0, "empty.obj"},
                         Bad{binary, 1.0, "noise.stl"},
                         Bad{huge, 100.0, "objects are 5 mm to 2 m"},
                         Bad{huge, -1.0, "must be a positive number"}}) {
    const std::string error = testing::InputErrorMessage(
        [&] { LoadMeshShape(bad.file, bad.scale, "target.shapes[0]"); });
    EXPECT_NE(error.find(bad.says), std::string::npos) << error;
    EXPECT_NE(error.find("target.shapes[0]"), std::string::npos) << error;
  }
}

// Both contacts of a grasp lie on the hull, at the grasp's width, across its closing axis.
void ExpectOnTheHull(const MeshShape& mesh, const Grasp& g) {
  const Vec3 y = g.X_OG.linear().col(1);
  const Vec3 c = g.X_OG.translation();
  EXPECT_NEAR(mesh.hull.PlaneDistance(c + y * g.width / 2), 0.0, 1e-6);
  EXPECT_NEAR(mesh.hull.PlaneDistance(c - y * g.width / 2), 0.0, 1e-6);
}

TEST_F(MeshObjects, JawGraspsOfTheJarAreAntipodalAndNeverFromBelow) {
  const auto jar = LoadMeshShape(Objects() / "jar.obj", 1.0, "test");
  const GraspGeometry g;
  const std::vector<Grasp> grasps = MeshGrasps(GripperKind::kParallel, *jar, g);
  ASSERT_GE(grasps.size(), 40u);
  bool side = false, top = false;
  for (const Grasp& grasp : grasps) {
    EXPECT_EQ(grasp.kind, "antipodal");
    EXPECT_LE(grasp.width + 2 * g.finger_clearance, g.parallel_open_gap);
    EXPECT_GE(grasp.width, g.parallel_closed_gap + 0.003);
    const Vec3 approach = grasp.X_OG.linear().col(2);
    EXPECT_LE(approach.z(), 0.25 + 1e-9);
    side = side || std::abs(approach.z()) < 1e-6;
    top = top || approach.z() < -0.999;
    ExpectOnTheHull(*jar, grasp);
    // Neither contact in the 5 mm above the support.
    EXPECT_GE(grasp.X_OG.translation().z() - std::abs(grasp.X_OG.linear()(2, 1)) * grasp.width / 2,
              -jar->half_size.z() + 0.005 - 1e-9);
  }
  EXPECT_TRUE(side);
  EXPECT_TRUE(top);
  // The kept grasps cover the jar's side from low to high.
  double low = 1, high = -1;
  for (const Grasp& grasp : grasps) {
    low = std::min(low, grasp.X_OG.translation().z());
    high = std::max(high, grasp.X_OG.translation().z());
  }
  EXPECT_LT(low, -jar->half_size.z() / 2);
  EXPECT_GT(high, jar->half_size.z() / 2);
}

TEST_F(MeshObjects, TheMugIsTooWideForTheJaws) {
  const auto mug = LoadMeshShape(Objects() / "mug.obj", 1.0, "test");
  EXPECT_TRUE(MeshGrasps(GripperKind::kParallel, *mug, GraspGeometry{}).empty());
}

TEST_F(MeshObjects, SuctionGoesOnlyWhereTheFaceIsFlatUnderTheLip) {
  const GraspGeometry g;
  // The carton: its four sides and its flat gable ends are wide enough; never its base.
  const auto carton = LoadMeshShape(Objects() / "carton.obj", 1.0, "test");
  const std::vector<Grasp> carton_grasps = MeshGrasps(GripperKind::kVacuum, *carton, g);
  ASSERT_FALSE(carton_grasps.empty());
  int sides = 0;
  for (const Grasp& grasp : carton_grasps) {
    const Vec3 normal = -grasp.X_OG.linear().col(2);
    EXPECT_GT(normal.z(), -0.3);
    sides += std::abs(normal.z()) < 1e-6;
    // The cup stands off the face by the stand-off.
    EXPECT_NEAR(carton->hull.PlaneDistance(grasp.X_OG.translation()), g.vacuum_standoff, 1e-6);
  }
  EXPECT_GE(sides, 8);
  // The jar: its curved side does not seal; only the flat lid, from above.
  const auto jar = LoadMeshShape(Objects() / "jar.obj", 1.0, "test");
  const std::vector<Grasp> jar_grasps = MeshGrasps(GripperKind::kVacuum, *jar, g);
  ASSERT_FALSE(jar_grasps.empty());
  for (const Grasp& grasp : jar_grasps) EXPECT_LT(grasp.X_OG.linear()(2, 2), -0.999);
}

TEST_F(MeshObjects, ReflexPowerGraspsKeepEveryFingerOnTheObject) {
  const GraspGeometry g;
  const auto jar = LoadMeshShape(Objects() / "jar.obj", 1.0, "test");
  const std::vector<Grasp> grasps = MeshGrasps(GripperKind::kReflex, *jar, g);
  ASSERT_FALSE(grasps.empty());
  const double c = jar->half_size.z();
  for (const Grasp& grasp : grasps) {
    ASSERT_EQ(grasp.kind, "power");  // 5.2 cm is too wide to pinch
    const Vec3 approach = grasp.X_OG.linear().col(2);
    if (std::abs(approach.z()) < 0.3) {
      EXPECT_LE(grasp.X_OG.translation().z(), c / 3 + 0.01 + 1e-9);
    } else {
      EXPECT_LT(approach.z(), -0.9);
    }
  }
}

TEST_F(MeshObjects, SceneFilesGiveTheTargetsAndTheCluttersShapes) {
  const SceneSpec spec = LoadSceneSpec(TableWith(
      R"([{"type": "cylinder", "size": [0.06, 0.06, 0.14], "label": "can", "mass": 0.4}])",
      StrCat("[", Mesh("mug.obj", R"(, "label": "mug")"),
             R"(, {"type": "box", "size": [0.05, 0.05, 0.1]}])")));
  ASSERT_EQ(spec.target_shapes.size(), 1u);
  EXPECT_EQ(spec.target_shapes[0].label, "can");
  ASSERT_EQ(spec.clutter_shapes.size(), 2u);
  EXPECT_EQ(spec.clutter_shapes[0].shape.kind, ShapeKind::kMesh);
  EXPECT_EQ(spec.clutter_shapes[1].label, "box");
  Rng rng(3);
  const ClutterResult clutter = GenerateClutter(spec, {8, 0.057}, rng);
  const SceneObject& target = clutter.objects.front();
  EXPECT_EQ(target.shape.kind, ShapeKind::kCylinder);
  EXPECT_DOUBLE_EQ(target.shape.half_size.x(), 0.03);
  EXPECT_DOUBLE_EQ(target.shape.half_size.z(), 0.07);
  EXPECT_DOUBLE_EQ(target.mass, 0.4);
  EXPECT_NEAR(target.X_WO.translation().z(), 0.75 + 0.07, 1e-3);
  ASSERT_GE(clutter.placed, 4);
  for (size_t i = 1; i < clutter.objects.size(); ++i) {
    const std::string& label = clutter.objects[i].label;
    EXPECT_TRUE(label == "mug" || label == "box") << label;
  }
}

TEST_F(MeshObjects, ShapesThatCannotBeUsedAreClearErrors) {
  struct Bad {
    std::string target;
    std::string says;
  };
  for (const Bad& bad : {
           Bad{R"([{"type": "cylinder", "size": [0.06, 0.05, 0.14]}])",
               "a cylinder's size is [diameter, diameter, height]"},
           Bad{R"([{"type": "box", "size": [0.06, 0, 0.14]}])", "must be positive"},
           Bad{R"([{"type": "cone", "size": [0.06, 0.06, 0.14]}])", "valid types: box, cylinder, mesh"},
           Bad{R"([{"type": "box", "size": [0.06, 0.06, 1.4]}])", "taller than the 1 m"},
           Bad{StrCat("[", Mesh("jar.obj", R"(, "size": [1, 1, 1])"), "]"), "a mesh's size is"},
           Bad{R"([{"type": "box", "size": [0.06, 0.06, 0.1], "file": "x.obj"}])", "is for type"},
           Bad{R"([{"type": "mesh", "file": "no_such.obj"}])", "does not exist"},
           Bad{R"([{"type": "mesh", "file": "x.obj", "scale": 0}])", "scale is 0; it must be in (0, 10000]"},
           Bad{R"([{"type": "box", "size": [0.06, 0.06, 0.1], "label": 3}])", "must be a string"},
           Bad{"[]", "must be a non-empty array"}}) {
    const std::string error =
        testing::InputErrorMessage([&] { LoadSceneSpec(TableWith(bad.target)); });
    EXPECT_NE(error.find(bad.says), std::string::npos) << bad.target << "\n" << error;
    EXPECT_NE(error.find("target.shapes"), std::string::npos) << error;
  }
}

TEST_F(MeshObjects, ATargetNoGraspFitsSaysWhy) {
  SceneRequest request;
  request.robot = "iiwa14";
  request.gripper = "parallel";
  request.scene = TableWith(StrCat("[", Mesh("mug.obj"), "]"));
  request.seed = 1;
  const ManipulationProblem p = MakeProblem(request, Task::kPick);
  EXPECT_TRUE(p.goals.empty());
  bool said = false;
  for (const std::string& note : p.notes) {
    said = said || (note.find("no grasp of the target, a mesh mug.obj") != std::string::npos &&
                    note.find("its jaws hold a width of") != std::string::npos);
  }
  EXPECT_TRUE(said) << (p.notes.empty() ? "(no notes)" : p.notes.front());
}

}  // namespace
}  // namespace jist
