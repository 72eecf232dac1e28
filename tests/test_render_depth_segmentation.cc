// Depth in metres and per-geom segmentation from the off-screen renderer, against geometry
// whose answer is known: boxes at measured distances from a fixed camera.
#include <cmath>
#include <set>

#include <gtest/gtest.h>

#include "model/mujoco_load.h"
#include "render/renderer.h"
#include "support/test_support.h"

namespace jist {
namespace {

// A camera 3 m above the floor looking straight down on two boxes whose tops are at 1.0 m and
// 0.5 m (depths 2.0 m and 2.5 m), on a floor at depth 3 m; far plane beyond the floor.
constexpr const char* kBoxes = R"(
<mujoco>
  <statistic extent="2" center="0 0 0.5"/>
  <visual><map znear="0.05" zfar="5"/><quality offsamples="4"/></visual>
  <worldbody>
    <camera name="down" pos="0 0 3" xyaxes="1 0 0 0 1 0" fovy="60"/>
    <camera name="flat" pos="0 0 3" xyaxes="1 0 0 0 1 0" projection="orthographic" fovy="3"/>
    <geom name="floor" type="plane" size="5 5 0.1"/>
    <geom name="high" type="box" pos="-0.4 0 0.5" size="0.2 0.2 0.5" rgba="1 0 0 1"/>
    <geom name="low" type="box" pos="0.4 0 0.25" size="0.2 0.2 0.25" rgba="0 1 0 1"/>
  </worldbody>
</mujoco>)";

class DepthSegmentation : public testing::MujocoTest {
 protected:
  void SetUp() override {
    model_ = LoadModelFromXml(kBoxes, "boxes");
    data_.reset(mj_makeData(model_.get()));
    mj_forward(model_.get(), data_.get());
  }
  // Pixel of world point (x, y) on the plane z, seen by the perspective camera "down".
  static void Project(double x, double y, double z, int width, int height, int& px, int& py) {
    const double f = (height / 2.0) / std::tan(30.0 * M_PI / 180);
    px = static_cast<int>(std::lround(width / 2.0 + f * x / (3 - z)));
    py = static_cast<int>(std::lround(height / 2.0 - f * y / (3 - z)));
  }
  MjModelPtr model_;
  MjDataPtr data_;
};

TEST_F(DepthSegmentation, DepthIsTheDistanceAlongTheViewAxisInMetres) {
  Renderer renderer(model_.get(), 160, 120);
  renderer.SetCamera(CameraSpec{.model_camera = "down"});
  DepthImage depth;
  renderer.RenderDepth(data_.get(), depth);
  ASSERT_EQ(depth.width, 160);
  ASSERT_EQ(depth.metres.size(), 160u * 120u);
  int x, y;
  Project(-0.4, 0, 1.0, 160, 120, x, y);
  EXPECT_NEAR(depth.at(x, y), 2.0, 2e-3);
  Project(0.4, 0, 0.5, 160, 120, x, y);
  EXPECT_NEAR(depth.at(x, y), 2.5, 2e-3);
  Project(0, 0.6, 0, 160, 120, x, y);
  EXPECT_NEAR(depth.at(x, y), 3.0, 3e-3);  // the floor
}

TEST_F(DepthSegmentation, OrthographicDepthIsLinearInTheBuffer) {
  Renderer renderer(model_.get(), 90, 90);
  renderer.SetCamera(CameraSpec{.model_camera = "flat"});
  DepthImage depth;
  SegmentationImage seg;
  renderer.RenderDepth(data_.get(), depth);
  renderer.RenderSegmentation(data_.get(), seg);
  // Every pixel of each box top is at that top's depth.
  const int high = mj_name2id(model_.get(), mjOBJ_GEOM, "high");
  const int low = mj_name2id(model_.get(), mjOBJ_GEOM, "low");
  int high_pixels = 0, low_pixels = 0;
  for (int y = 0; y < 90; ++y) {
    for (int x = 0; x < 90; ++x) {
      if (seg.at(x, y) == high) {
        ++high_pixels;
        EXPECT_NEAR(depth.at(x, y), 2.0, 2e-3) << x << "," << y;
      } else if (seg.at(x, y) == low) {
        ++low_pixels;
        EXPECT_NEAR(depth.at(x, y), 2.5, 2e-3) << x << "," << y;
      }
    }
  }
  EXPECT_GT(high_pixels, 50);
  EXPECT_GT(low_pixels, 50);
  EXPECT_EQ(high_pixels, low_pixels) << "an orthographic camera shows equal tops equally large";
}

TEST_F(DepthSegmentation, NothingWithinTheFarPlaneIsInfinite) {
  Renderer renderer(model_.get(), 80, 60);
  CameraSpec up;  // looking up at the sky from below the floor's plane
  up.lookat = Vec3(0, 0, 10);
  up.distance = 1;
  up.elevation = 89;
  renderer.SetCamera(up);
  DepthImage depth;
  renderer.RenderDepth(data_.get(), depth);
  EXPECT_TRUE(std::isinf(depth.at(40, 30)));
}

TEST_F(DepthSegmentation, EveryPixelIsOneGeomOrBackgroundAndTheBoxesAreWhereTheyStand) {
  Renderer renderer(model_.get(), 160, 120);
  renderer.SetCamera(CameraSpec{.model_camera = "down"});
  SegmentationImage seg;
  renderer.RenderSegmentation(data_.get(), seg);
  const int floor = mj_name2id(model_.get(), mjOBJ_GEOM, "floor");
  const int high = mj_name2id(model_.get(), mjOBJ_GEOM, "high");
  const int low = mj_name2id(model_.get(), mjOBJ_GEOM, "low");
  std::set<int> seen(seg.geom.begin(), seg.geom.end());
  for (int id : seen) EXPECT_TRUE(id == floor || id == high || id == low) << id;
  int x, y;
  Project(-0.4, 0, 1.0, 160, 120, x, y);
  EXPECT_EQ(seg.at(x, y), high);
  Project(0.4, 0, 0.5, 160, 120, x, y);
  EXPECT_EQ(seg.at(x, y), low);
  Project(0, 0.6, 0, 160, 120, x, y);
  EXPECT_EQ(seg.at(x, y), floor);
  // The high box's top, 0.4 m square at 2 m: its pixel count matches the projection.
  const double f = 60 / std::tan(30.0 * M_PI / 180);
  const double expected = std::pow(0.4 * f / 2.0, 2);
  const auto count = std::count(seg.geom.begin(), seg.geom.end(), high);
  EXPECT_NEAR(static_cast<double>(count), expected, 0.15 * expected);  // edge pixels
}

TEST_F(DepthSegmentation, ColourRenderingIsUnchangedAfterASegmentation) {
  Renderer renderer(model_.get(), 80, 60);
  renderer.SetCamera(CameraSpec{.model_camera = "down"});
  const Image before = renderer.Render(data_.get());
  SegmentationImage seg;
  renderer.RenderSegmentation(data_.get(), seg);
  const Image after = renderer.Render(data_.get());
  EXPECT_EQ(before.rgb, after.rgb);
}

}  // namespace
}  // namespace jist
