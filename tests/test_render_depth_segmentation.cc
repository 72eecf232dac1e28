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
// 0.5 m (depths 2.0 m and 2.5 m), on a floor at depth 3 m; far plane beyond the floor. A ball
// to one side, and a camera looking at it obliquely.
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
    <body name="ball" pos="0.2 -0.7 0.6"><geom name="ball" type="sphere" size="0.2"/></body>
    <camera name="oblique" pos="1.6 -1.2 2.2" xyaxes="0.6 0.8 0 -0.45 0.34 0.83" fovy="50"/>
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
  const int ball = mj_name2id(model_.get(), mjOBJ_GEOM, "ball");
  std::set<int> seen(seg.geom.begin(), seg.geom.end());
  for (int id : seen) EXPECT_TRUE(id == floor || id == high || id == low || id == ball) << id;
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

// Every pixel of the ball, back-projected with its depth, lies on the ball's surface; every
// world point projects back into the pixel it came from. From an oblique camera and a wide
// image, so a wrong aspect ratio, axis or frustum shows.
TEST_F(DepthSegmentation, BackProjectedPixelsLieOnTheSurfaceTheyShow) {
  for (const char* camera : {"down", "oblique"}) {
    Renderer renderer(model_.get(), 200, 90);
    renderer.SetCamera(CameraSpec{.model_camera = camera});
    DepthImage depth;
    SegmentationImage seg;
    renderer.RenderDepthAndSegmentation(data_.get(), depth, seg);
    const ViewGeometry& view = renderer.view();
    const int ball = mj_name2id(model_.get(), mjOBJ_GEOM, "ball");
    const Vec3 centre(0.2, -0.7, 0.6);
    int pixels = 0;
    for (int y = 0; y < seg.height; ++y) {
      for (int x = 0; x < seg.width; ++x) {
        if (seg.at(x, y) != ball) continue;
        ++pixels;
        const Vec3 p = view.BackProject(x, y, depth.at(x, y));
        // Silhouette pixels graze the sphere: their centre's ray may pass just outside it.
        EXPECT_NEAR((p - centre).norm(), 0.2, 0.012) << camera << " " << x << "," << y;
        double px, py, z;
        ASSERT_TRUE(view.Project(p, px, py, z));
        EXPECT_NEAR(px, x + 0.5, 1e-3);
        EXPECT_NEAR(py, y + 0.5, 1e-3);
        EXPECT_NEAR(z, depth.at(x, y), 1e-4);
      }
    }
    EXPECT_GT(pixels, 100) << camera;
  }
}

TEST_F(DepthSegmentation, OneDrawingGivesTheSameDepthAndSegmentationAsTwo) {
  Renderer renderer(model_.get(), 120, 90);
  renderer.SetCamera(CameraSpec{.model_camera = "oblique"});
  DepthImage depth1, depth2;
  SegmentationImage seg1, seg2;
  renderer.RenderDepth(data_.get(), depth1);
  renderer.RenderSegmentation(data_.get(), seg1);
  renderer.RenderDepthAndSegmentation(data_.get(), depth2, seg2);
  EXPECT_EQ(depth1.metres, depth2.metres);
  EXPECT_EQ(seg1.geom, seg2.geom);
}

// A body filter draws those bodies' geoms as if nothing else were there: the ball's pixels
// are the unfiltered ones plus those the boxes hid, never fewer.
TEST_F(DepthSegmentation, ABodyFilterDrawsOnlyThoseBodies) {
  Renderer renderer(model_.get(), 160, 120);
  renderer.SetCamera(CameraSpec{.model_camera = "oblique"});
  DepthImage depth_all, depth_ball;
  SegmentationImage seg_all, seg_ball;
  renderer.RenderDepthAndSegmentation(data_.get(), depth_all, seg_all);
  const int ball = mj_name2id(model_.get(), mjOBJ_GEOM, "ball");
  renderer.SetBodyFilter({mj_name2id(model_.get(), mjOBJ_BODY, "ball")});
  renderer.RenderDepthAndSegmentation(data_.get(), depth_ball, seg_ball);
  int all = 0, alone = 0;
  for (size_t i = 0; i < seg_all.geom.size(); ++i) {
    EXPECT_TRUE(seg_ball.geom[i] == ball || seg_ball.geom[i] == -1);
    if (seg_all.geom[i] == ball) {
      ++all;
      EXPECT_EQ(seg_ball.geom[i], ball);
      EXPECT_FLOAT_EQ(depth_ball.metres[i], depth_all.metres[i]);
    }
    if (seg_ball.geom[i] == ball) ++alone;
    if (seg_ball.geom[i] == -1) {
      EXPECT_TRUE(std::isinf(depth_ball.metres[i]));
    }
  }
  EXPECT_GT(all, 100);
  EXPECT_GE(alone, all);
  renderer.SetBodyFilter({});
  SegmentationImage seg_again;
  renderer.RenderSegmentation(data_.get(), seg_again);
  EXPECT_EQ(seg_again.geom, seg_all.geom);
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
