// Mesh files of robot descriptions: any format assimp reads (COLLADA with materials, units and
// node transforms), visuals converted per material with their colours, convex collision meshes
// kept as they are, and non-convex ones decomposed by CoACD into convex parts that leave the
// mesh's recesses free; decompositions come from the cache the second time; URDF import uses
// all of it.
#include <array>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <tinyxml2.h>

#include "common/check.h"
#include "common/pose.h"
#include "model/convex_decomposition.h"
#include "model/mesh_assets.h"
#include "model/mesh_io.h"
#include "model/mujoco_load.h"
#include "model/urdf_import.h"
#include "support/test_support.h"

namespace jist {
namespace {

namespace fs = std::filesystem;
using testing::MujocoTest;

std::string WriteFile(const fs::path& path, const std::string& text) {
  fs::create_directories(path.parent_path());
  std::ofstream(path, std::ios::binary) << text;
  return path.string();
}

// An axis-aligned box [lo, hi]: 8 vertices, 12 triangles counter-clockwise from outside.
TriangleMesh Box(const Vec3& lo, const Vec3& hi) {
  TriangleMesh m;
  for (int i = 0; i < 8; ++i) {
    m.vertices.emplace_back(i & 1 ? hi.x() : lo.x(), i & 2 ? hi.y() : lo.y(),
                            i & 4 ? hi.z() : lo.z());
  }
  m.triangles = {{0, 2, 1}, {1, 2, 3}, {4, 5, 6}, {5, 7, 6}, {0, 1, 4}, {1, 5, 4},
                 {2, 6, 3}, {3, 6, 7}, {0, 4, 2}, {2, 4, 6}, {1, 3, 5}, {3, 7, 5}};
  return m;
}

// A U-shaped channel: the outline (x, z) extruded along y from 0 to `depth`. Its notch, x in
// (w, 2w) and z above h, lies inside the convex hull but outside the solid.
TriangleMesh UChannel(double w, double h, double depth) {
  const std::vector<std::array<double, 2>> outline = {
      {0, 0}, {3 * w, 0}, {3 * w, h}, {3 * w, 3 * h}, {2 * w, 3 * h},
      {2 * w, h}, {w, h}, {w, 3 * h}, {0, 3 * h}, {0, h}};
  TriangleMesh m;
  const int n = static_cast<int>(outline.size());
  for (double y : {0.0, depth}) {
    for (const auto& p : outline) m.vertices.emplace_back(p[0], y, p[1]);
  }
  // The caps as three convex pieces of the outline: the base and the two posts.
  const std::vector<std::vector<int>> pieces = {{0, 1, 2, 5, 6, 9}, {9, 6, 7, 8}, {5, 2, 3, 4}};
  for (const auto& piece : pieces) {
    for (size_t k = 1; k + 1 < piece.size(); ++k) {
      m.triangles.push_back({piece[0], piece[k + 1], piece[k]});              // y = 0, facing -y
      m.triangles.push_back({n + piece[0], n + piece[k], n + piece[k + 1]});  // y = depth
    }
  }
  for (int i = 0; i < n; ++i) {
    const int j = (i + 1) % n;
    m.triangles.push_back({i, j, n + j});
    m.triangles.push_back({i, n + j, n + i});
  }
  if (EnclosedVolume(m) < 0) {
    for (auto& t : m.triangles) std::swap(t[1], t[2]);
  }
  return m;
}

// A COLLADA file in millimetres and Z_UP, with a node translation: a box of 20 x 40 x 60 mm
// whose first six triangles are red and the other six blue.
std::string BoxDae() {
  const TriangleMesh box = Box(Vec3(-10, -20, -30), Vec3(10, 20, 30));
  std::string positions, red, blue;
  for (const Vec3& v : box.vertices) positions += StrCat(v.x(), " ", v.y(), " ", v.z(), " ");
  for (size_t t = 0; t < box.triangles.size(); ++t) {
    std::string& p = t < 6 ? red : blue;
    for (int i : box.triangles[t]) p += StrCat(i, " ");
  }
  auto effect = [](const char* id, const char* colour) {
    return StrCat("<effect id=\"", id, "-fx\"><profile_COMMON><technique sid=\"common\"><phong>"
                  "<diffuse><color>", colour, "</color></diffuse></phong></technique>"
                  "</profile_COMMON></effect>");
  };
  return StrCat(
      R"(<?xml version="1.0" encoding="utf-8"?>
<COLLADA xmlns="http://www.collada.org/2005/11/COLLADASchema" version="1.4.1">
<asset><unit name="millimeter" meter="0.001"/><up_axis>Z_UP</up_axis></asset>
<library_effects>)", effect("red", "0.8 0.1 0.1 1"), effect("blue", "0.1 0.2 0.9 1"), R"(</library_effects>
<library_materials><material id="red" name="red"><instance_effect url="#red-fx"/></material>
<material id="blue" name="blue"><instance_effect url="#blue-fx"/></material></library_materials>
<library_geometries><geometry id="box" name="box"><mesh>
<source id="box-pos"><float_array id="box-pos-array" count="24">)", positions, R"(</float_array>
<technique_common><accessor source="#box-pos-array" count="8" stride="3"><param name="X" type="float"/>
<param name="Y" type="float"/><param name="Z" type="float"/></accessor></technique_common></source>
<vertices id="box-vtx"><input semantic="POSITION" source="#box-pos"/></vertices>
<triangles material="red" count="6"><input semantic="VERTEX" source="#box-vtx" offset="0"/><p>)", red, R"(</p></triangles>
<triangles material="blue" count="6"><input semantic="VERTEX" source="#box-vtx" offset="0"/><p>)", blue, R"(</p></triangles>
</mesh></geometry></library_geometries>
<library_visual_scenes><visual_scene id="scene"><node id="box-node">
<matrix>1 0 0 100 0 1 0 0 0 0 1 0 0 0 0 1</matrix>
<instance_geometry url="#box"><bind_material><technique_common>
<instance_material symbol="red" target="#red"/><instance_material symbol="blue" target="#blue"/>
</technique_common></bind_material></instance_geometry></node></visual_scene></library_visual_scenes>
<scene><instance_visual_scene url="#scene"/></scene>
</COLLADA>
)");
}

Vec3 Lower(const TriangleMesh& m) {
  Vec3 lo = m.vertices.front();
  for (const Vec3& v : m.vertices) lo = lo.cwiseMin(v);
  return lo;
}
Vec3 Upper(const TriangleMesh& m) {
  Vec3 hi = m.vertices.front();
  for (const Vec3& v : m.vertices) hi = hi.cwiseMax(v);
  return hi;
}

// True when p is inside the convex part (its triangles' half-spaces, oriented outward).
bool InsideConvex(const TriangleMesh& part, const Vec3& p) {
  const double sign = EnclosedVolume(part) < 0 ? -1 : 1;
  for (const auto& t : part.triangles) {
    const Vec3& a = part.vertices[t[0]];
    const Vec3 n = sign * (part.vertices[t[1]] - a).cross(part.vertices[t[2]] - a);
    if (n.dot(p - a) > 1e-9 * n.norm()) return false;
  }
  return true;
}

class MeshAssets : public MujocoTest {
 protected:
  // testing::TempDir() empties the test's folder: called once, here, before any file is made.
  void SetUp() override {
    MujocoTest::SetUp();
    dir_ = testing::TempDir();
  }
  MeshAssetOptions Options() const {
    MeshAssetOptions o;
    o.cache_dir = dir_ / "mesh_cache";
    return o;
  }
  fs::path dir_;
};

TEST_F(MeshAssets, ColladaIsReadInMetresByMaterialWithItsNodeTransformAndNoUpAxisTurn) {
  const std::string dae = WriteFile(dir_ / "box.dae", BoxDae());
  const std::vector<TriangleMesh> parts = ReadMeshFile(dae, MeshGrouping::kByMaterial);
  ASSERT_EQ(parts.size(), 2u);
  for (const TriangleMesh& p : parts) {
    EXPECT_EQ(p.triangles.size(), 6u);
    ASSERT_TRUE(p.rgba.has_value());
  }
  // One red, one blue, whichever order the importer numbers the materials in.
  const bool red_first = (*parts[0].rgba)[0] > 0.5;
  EXPECT_NEAR((*parts[red_first ? 0 : 1].rgba)[0], 0.8, 1e-6);
  EXPECT_NEAR((*parts[red_first ? 1 : 0].rgba)[2], 0.9, 1e-6);
  const std::vector<TriangleMesh> merged = ReadMeshFile(dae, MeshGrouping::kMerged);
  ASSERT_EQ(merged.size(), 1u);
  const TriangleMesh& m = merged.front();
  EXPECT_EQ(m.triangles.size(), 12u);
  // 100 mm along x from the node, 20 x 40 x 60 mm with z still the long axis.
  EXPECT_TRUE(Lower(m).isApprox(Vec3(0.09, -0.02, -0.03), 1e-6)) << Lower(m).transpose();
  EXPECT_TRUE(Upper(m).isApprox(Vec3(0.11, 0.02, 0.03), 1e-6)) << Upper(m).transpose();
  EXPECT_TRUE(IsClosed(m));
  EXPECT_NEAR(EnclosedVolume(m), 0.02 * 0.04 * 0.06, 1e-9);
  EXPECT_NEAR(HullVolume(m), 0.02 * 0.04 * 0.06, 1e-8);
}

TEST_F(MeshAssets, VolumesAndClosednessOfSimpleSolids) {
  const TriangleMesh u = UChannel(0.1, 0.1, 0.2);
  EXPECT_TRUE(IsClosed(u));
  // Three unit squares of the outline's 3 x 3 grid are missing from the hull's 9: 7 of 9 cells.
  EXPECT_NEAR(EnclosedVolume(u), 7 * 0.01 * 0.2, 1e-12);
  EXPECT_NEAR(HullVolume(u), 9 * 0.01 * 0.2, 1e-7);
  TriangleMesh open = u;
  open.triangles.pop_back();
  EXPECT_FALSE(IsClosed(open));
  TriangleMesh flipped = Box(Vec3::Zero(), Vec3::Ones());
  std::swap(flipped.triangles[0][1], flipped.triangles[0][2]);
  EXPECT_FALSE(IsClosed(flipped)) << "one triangle turned inside out";
}

TEST_F(MeshAssets, VisualMeshesMujocoReadsStayAndOthersBecomeObjPerMaterial) {
  const MeshAssetOptions options = Options();
  const fs::path& dir = dir_;
  const std::string stl = WriteFile(dir / "v.obj", ObjText(Box(Vec3::Zero(), Vec3::Ones())));
  std::vector<std::string> notes;
  const auto same = VisualMeshFiles(stl, options, &notes);
  ASSERT_EQ(same.size(), 1u);
  EXPECT_EQ(same[0].file, fs::path(stl));
  EXPECT_TRUE(notes.empty());
  const std::string dae = WriteFile(dir / "v.dae", BoxDae());
  const auto converted = VisualMeshFiles(dae, options, &notes);
  ASSERT_EQ(converted.size(), 2u);
  ASSERT_EQ(notes.size(), 1u);
  EXPECT_NE(notes[0].find("v.dae"), std::string::npos) << notes[0];
  for (const VisualMeshFile& f : converted) {
    EXPECT_EQ(f.file.extension(), ".obj");
    EXPECT_TRUE(f.file.string().rfind(options.cache_dir.string(), 0) == 0) << f.file;
    ASSERT_TRUE(f.rgba.has_value());
    const TriangleMesh back = ReadMeshFile(f.file, MeshGrouping::kMerged).front();
    EXPECT_EQ(back.triangles.size(), 6u);
  }
  EXPECT_NEAR((*converted[0].rgba)[2] + (*converted[1].rgba)[2], 1.0, 1e-6)
      << "red's blue 0.1 and blue's 0.9";
  const auto again = VisualMeshFiles(dae, options, nullptr);
  ASSERT_EQ(again.size(), 2u);
  for (int i = 0; i < 2; ++i) {
    EXPECT_EQ(again[i].file, converted[i].file);
    EXPECT_EQ(*again[i].rgba, *converted[i].rgba) << "the colours come back from the cache";
  }
}

TEST_F(MeshAssets, ConvexCollisionMeshesAreUsedAsTheyAre) {
  const MeshAssetOptions options = Options();
  const fs::path& dir = dir_;
  const std::string obj = WriteFile(dir / "c.obj", ObjText(Box(Vec3::Zero(), Vec3::Ones())));
  std::vector<std::string> notes;
  const auto files = CollisionMeshFiles(obj, options, &notes);
  ASSERT_EQ(files.size(), 1u);
  EXPECT_EQ(files[0], fs::path(obj));
  // The COLLADA box is convex too: one OBJ of it.
  const std::string dae = WriteFile(dir / "c.dae", BoxDae());
  const auto converted = CollisionMeshFiles(dae, options, &notes);
  ASSERT_EQ(converted.size(), 1u);
  EXPECT_EQ(converted[0].extension(), ".obj");
  EXPECT_EQ(ReadMeshFile(converted[0], MeshGrouping::kMerged).front().triangles.size(), 12u);
}

TEST_F(MeshAssets, NonConvexCollisionMeshesBecomeConvexPartsThatLeaveTheNotchFree) {
  ASSERT_TRUE(ConvexDecompositionAvailable()) << "CoACD (requirements.txt) is not loadable";
  const MeshAssetOptions options = Options();
  const TriangleMesh u = UChannel(0.1, 0.1, 0.2);
  const std::string obj = WriteFile(dir_ / "u.obj", ObjText(u));
  std::vector<std::string> notes;
  const auto files = CollisionMeshFiles(obj, options, &notes);
  ASSERT_GE(files.size(), 2u);
  ASSERT_EQ(notes.size(), 1u);
  EXPECT_NE(notes[0].find("not convex"), std::string::npos) << notes[0];
  EXPECT_NE(notes[0].find("CoACD"), std::string::npos) << notes[0];
  double volume = 0;
  const Vec3 notch(0.15, 0.1, 0.25), in_base(0.15, 0.1, 0.05), in_post(0.05, 0.1, 0.25);
  bool base_covered = false, post_covered = false;
  for (const fs::path& f : files) {
    const TriangleMesh part = ReadMeshFile(f, MeshGrouping::kMerged).front();
    const double hull = HullVolume(part);
    volume += hull;
    EXPECT_FALSE(InsideConvex(part, notch)) << f << " fills the notch";
    base_covered = base_covered || InsideConvex(part, in_base);
    post_covered = post_covered || InsideConvex(part, in_post);
  }
  EXPECT_TRUE(base_covered);
  EXPECT_TRUE(post_covered);
  // The parts' hulls cover the solid, not its hull (9 cells): within 15% of its 7 cells.
  EXPECT_NEAR(volume, EnclosedVolume(u), 0.15 * EnclosedVolume(u));
  // The second time from the cache, the same files.
  notes.clear();
  const auto cached = CollisionMeshFiles(obj, options, &notes);
  EXPECT_EQ(cached, files);
  ASSERT_EQ(notes.size(), 1u);
  EXPECT_NE(notes[0].find("from the cache"), std::string::npos) << notes[0];
  // Other settings are another entry.
  MeshAssetOptions finer = options;
  finer.decomposition.threshold = 0.03;
  const auto other = CollisionMeshFiles(obj, finer, nullptr);
  EXPECT_NE(other.front().parent_path(), files.front().parent_path());
}

TEST_F(MeshAssets, UnreadableMeshFilesAreInputErrorsNamingTheFile) {
  const fs::path& dir = dir_;
  const std::string junk = WriteFile(dir / "junk.dae", "<COLLADA><not really");
  const std::string message =
      testing::InputErrorMessage([&] { ReadMeshFile(junk, MeshGrouping::kMerged); });
  EXPECT_NE(message.find("junk.dae"), std::string::npos) << message;
  const std::string missing = testing::InputErrorMessage(
      [&] { ReadMeshFile(dir / "absent.stl", MeshGrouping::kMerged); });
  EXPECT_NE(missing.find("does not exist"), std::string::npos) << missing;
}

// A two-link URDF package: the link's visual is the COLLADA box, its collision the U channel.
std::string MeshyUrdf(const std::string& visual, const std::string& collision) {
  return StrCat(R"(<?xml version="1.0"?>
<robot name="meshy">
  <link name="base">
    <inertial><mass value="2"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial>
    <collision><geometry><cylinder radius="0.05" length="0.1"/></geometry></collision>
  </link>
  <joint name="j1" type="revolute">
    <parent link="base"/><child link="l1"/><origin xyz="0 0 0.1"/><axis xyz="0 0 1"/>
    <limit lower="-2" upper="2" effort="50" velocity="1.5"/>
  </joint>
  <link name="l1">
    <inertial><mass value="1"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial>
    <visual><geometry><mesh filename="package://meshy_description/meshes/)", visual, R"("/></geometry></visual>
    <collision><geometry><mesh filename="package://meshy_description/meshes/)", collision, R"("/></geometry></collision>
  </link>
</robot>
)");
}

TEST_F(MeshAssets, UrdfImportConvertsColladaVisualsAndDecomposesNonConvexCollisionMeshes) {
  ASSERT_TRUE(ConvexDecompositionAvailable());
  const fs::path pkg = dir_ / "meshy_description";
  WriteFile(pkg / "meshes" / "l1.dae", BoxDae());
  WriteFile(pkg / "meshes" / "l1_collision.obj", ObjText(UChannel(0.1, 0.1, 0.2)));
  const std::string urdf =
      WriteFile(pkg / "urdf" / "meshy.urdf", MeshyUrdf("l1.dae", "l1_collision.obj"));
  UrdfImportOptions options;
  options.meshes = Options();
  std::vector<std::string> notes;
  const std::string xml = UrdfFileToMjcf(urdf, options, &notes);
  tinyxml2::XMLDocument doc;
  ASSERT_EQ(doc.Parse(xml.c_str()), tinyxml2::XML_SUCCESS);
  int visual = 0, collision = 0;
  std::vector<std::string> colours;
  const tinyxml2::XMLElement* l1 = nullptr;
  for (auto* b = doc.RootElement()->FirstChildElement("worldbody")->FirstChildElement("body");
       b != nullptr && l1 == nullptr; b = b->FirstChildElement("body")) {
    if (std::string(b->Attribute("name")) == "meshy_l1") l1 = b;
  }
  ASSERT_NE(l1, nullptr) << xml;
  for (auto* g = l1->FirstChildElement("geom"); g != nullptr; g = g->NextSiblingElement("geom")) {
    const std::string cls = g->Attribute("class");
    EXPECT_STREQ(g->Attribute("type"), "mesh");
    if (cls == "meshy_visual") {
      ++visual;
      ASSERT_NE(g->Attribute("rgba"), nullptr);
      colours.push_back(g->Attribute("rgba"));
    } else {
      ++collision;
    }
  }
  EXPECT_EQ(visual, 2) << "one geom per material of the COLLADA file";
  EXPECT_GE(collision, 2) << "the U channel's convex parts";
  ASSERT_EQ(colours.size(), 2u);
  EXPECT_NE(colours[0], colours[1]);
  // It loads in MuJoCo, with a mesh per visual material and per convex part.
  MjModelPtr m = LoadModelFromXml(xml, "converted");
  EXPECT_EQ(m->nmesh, visual + collision);
  bool noted = false;
  for (const std::string& n : notes) noted = noted || n.find("CoACD made") != std::string::npos;
  EXPECT_TRUE(noted);
  // A mesh file that cannot be read names the link and the file.
  WriteFile(pkg / "meshes" / "broken.dae", "<COLLADA>");
  const std::string broken = WriteFile(pkg / "urdf" / "broken.urdf",
                                       MeshyUrdf("broken.dae", "l1_collision.obj"));
  const std::string message =
      testing::InputErrorMessage([&] { UrdfFileToMjcf(broken, options, nullptr); });
  EXPECT_NE(message.find("link 'l1' visual mesh"), std::string::npos) << message;
  EXPECT_NE(message.find("broken.dae"), std::string::npos) << message;
}

}  // namespace
}  // namespace jist
