// Off-screen rendering: the robot appears, framed and lit; images follow the state; ghosts,
// overlay text, PNG files and MP4 files.
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <thread>

#include <gtest/gtest.h>

#include "common/check.h"
#include "kinematics/forward.h"
#include "render/ghosts.h"
#include "render/image.h"
#include "render/renderer.h"
#include "render/video.h"
#include "support/test_support.h"

namespace jist {
namespace {

constexpr int kWidth = 200;
constexpr int kHeight = 150;

bool Differs(const uint8_t* a, const uint8_t* b, int threshold) {
  return std::abs(a[0] - b[0]) > threshold || std::abs(a[1] - b[1]) > threshold ||
         std::abs(a[2] - b[2]) > threshold;
}

// Fraction of the pixels in [x0, x1) x [y0, y1) whose colour differs by more than threshold.
double FractionDiffering(const Image& a, const Image& b, int x0, int y0, int x1, int y1,
                         int threshold = 25) {
  int count = 0;
  for (int y = y0; y < y1; ++y) {
    for (int x = x0; x < x1; ++x) count += Differs(a.pixel(x, y), b.pixel(x, y), threshold);
  }
  return static_cast<double>(count) / ((x1 - x0) * (y1 - y0));
}

double FractionDiffering(const Image& a, const Image& b, int threshold = 25) {
  EXPECT_EQ(a.width, b.width);
  EXPECT_EQ(a.height, b.height);
  return FractionDiffering(a, b, 0, 0, a.width, a.height, threshold);
}

// The same picture: Mesa's first frame in a new context can differ from later ones by an
// intensity level or two on the textured floor, so allow a little.
bool SamePicture(const Image& a, const Image& b) {
  return a.width == b.width && a.height == b.height && FractionDiffering(a, b, 3) == 0.0;
}

// The iiwa's orange (1, 0.42, 0) and white (0.86, 0.86, 0.84), lit or in partial shade.
bool IsOrange(const uint8_t* p) {
  return p[0] >= 120 && p[1] >= 0.25 * p[0] && p[1] <= 0.7 * p[0] && p[2] <= 0.35 * p[0];
}
bool IsWhite(const uint8_t* p) {
  const int lo = std::min({p[0], p[1], p[2]}), hi = std::max({p[0], p[1], p[2]});
  return lo >= 170 && hi - lo <= 30;
}

template <typename Predicate>
int CountPixels(const Image& image, int x0, int y0, int x1, int y1, Predicate is) {
  int count = 0;
  for (int y = y0; y < y1; ++y) {
    for (int x = x0; x < x1; ++x) count += is(image.pixel(x, y));
  }
  return count;
}

class RenderTest : public testing::MujocoTest {
 protected:
  void SetUp() override {
    robot_ = testing::ComposeRobot("iiwa14", "vacuum");
    m_ = robot_->mj();
    data_.reset(mj_makeData(m_));
    const int home = mj_name2id(m_, mjOBJ_KEY, "home");
    ASSERT_GE(home, 0);
    mj_resetDataKeyframe(m_, data_.get(), home);
    mj_forward(m_, data_.get());
  }

  // The same view with the visual geoms (group 2) hidden: floor and sky only.
  Image Background(Renderer& renderer) {
    renderer.option().geomgroup[2] = 0;
    Image background = renderer.Render(data_.get());
    renderer.option().geomgroup[2] = 1;
    return background;
  }

  RobotModelPtr robot_;
  const mjModel* m_ = nullptr;
  MjDataPtr data_;
};

TEST_F(RenderTest, RobotIsVisibleAtHome) {
  Renderer renderer(m_, kWidth, kHeight);
  renderer.FrameModel(data_.get());
  const Image image = renderer.Render(data_.get());
  ASSERT_EQ(image.width, kWidth);
  ASSERT_EQ(image.height, kHeight);
  ASSERT_EQ(image.rgb.size(), 3u * kWidth * kHeight);
  const Image background = Background(renderer);

  // The robot covers a substantial part of the picture.
  EXPECT_GT(FractionDiffering(image, background), 0.15);
  // Its colours appear in the central 60% of the image, and not in the background.
  const int x0 = kWidth / 5, x1 = kWidth - kWidth / 5, y0 = kHeight / 5, y1 = kHeight - kHeight / 5;
  const double area = (x1 - x0) * (y1 - y0);
  EXPECT_GT(CountPixels(image, x0, y0, x1, y1, IsOrange) / area, 0.02);
  EXPECT_GT(CountPixels(image, x0, y0, x1, y1, IsWhite) / area, 0.05);
  EXPECT_EQ(CountPixels(background, 0, 0, kWidth, kHeight, IsOrange), 0);
  // Lit: the image is neither black nor saturated on average.
  double mean = 0;
  for (uint8_t v : image.rgb) mean += v;
  mean /= image.rgb.size();
  EXPECT_GT(mean, 50);
  EXPECT_LT(mean, 220);
}

TEST_F(RenderTest, FramingFitsTheRobot) {
  Renderer renderer(m_, kWidth, kHeight);
  for (double azimuth : {145.0, 90.0, 200.0}) {
    SCOPED_TRACE(::testing::Message() << "azimuth " << azimuth);
    renderer.FrameModel(data_.get(), azimuth, -20);
    const Image image = renderer.Render(data_.get());
    const Image background = Background(renderer);
    // Rows containing the robot: the mask of pixels that differ from the background (the
    // robot's shadow falls on the floor, below and beside it, never above it).
    int top = kHeight, bottom = -1;
    for (int y = 0; y < kHeight; ++y) {
      if (FractionDiffering(image, background, 0, y, kWidth, y + 1) > 0.01) {
        top = std::min(top, y);
        bottom = std::max(bottom, y);
      }
    }
    EXPECT_GT(top, 0) << "the robot touches the top edge";
    EXPECT_LT(top, kHeight / 6) << "too much empty space above the robot";
    EXPECT_GT(bottom - top, kHeight / 2);
    EXPECT_TRUE(renderer.camera().lookat.allFinite());
    EXPECT_GT(renderer.camera().distance, 0.3);
    EXPECT_LT(renderer.camera().distance, 5.0);
  }
}

TEST_F(RenderTest, ImageFollowsTheConfiguration) {
  Renderer renderer(m_, kWidth, kHeight);
  renderer.FrameModel(data_.get());
  const Image home = renderer.Render(data_.get());
  // The same state gives the same picture.
  EXPECT_TRUE(SamePicture(renderer.Render(data_.get()), home));

  VecX q = robot_->ArmConfiguration(Eigen::Map<const VecX>(data_->qpos, m_->nq));
  q[0] += q[0] > 0 ? -1.0 : 1.0;
  q[3] += q[3] > 0 ? -0.5 : 0.5;
  ASSERT_TRUE(robot_->WithinLimits(q));
  robot_->SetArmConfiguration(q, data_->qpos);
  mj_forward(m_, data_.get());
  const Image moved = renderer.Render(data_.get());
  EXPECT_GT(FractionDiffering(home, moved), 0.05);
}

TEST_F(RenderTest, ModelCameraAndCameraChecks) {
  Renderer renderer(m_, kWidth, kHeight);
  CameraSpec camera;
  camera.model_camera = "no_such_camera";
  EXPECT_THROW(renderer.SetCamera(camera), InputError);
  CameraSpec bad;
  bad.distance = -1;
  EXPECT_THROW(renderer.SetCamera(bad), InputError);
  bad = CameraSpec{};
  bad.lookat.x() = NAN;
  EXPECT_THROW(renderer.SetCamera(bad), InputError);

  // A model with a camera of its own renders through it.
  MjModelPtr with_camera = LoadModelFromXml(R"(
    <mujoco>
      <worldbody>
        <camera name="overhead" pos="0 0 3" xyaxes="1 0 0 0 1 0"/>
        <light pos="0 0 4" dir="0 0 -1"/>
        <geom type="box" size="0.5 0.5 0.1" rgba="1 0 0 1"/>
      </worldbody>
    </mujoco>)", "a box under a camera");
  MjDataPtr d(mj_makeData(with_camera.get()));
  mj_forward(with_camera.get(), d.get());
  Renderer overhead(with_camera.get(), 64, 64);
  camera.model_camera = "overhead";
  overhead.SetCamera(camera);
  const Image image = overhead.Render(d.get());
  // The red box fills the centre of the view (lit from above: red with a white highlight).
  const uint8_t* centre = image.pixel(32, 32);
  EXPECT_GT(centre[0], 200);
  EXPECT_GT(centre[0] - centre[1], 80);
  EXPECT_NEAR(centre[1], centre[2], 10);
  // The corners are the empty background (the box spans about a third of the view).
  const uint8_t* corner = image.pixel(2, 2);
  EXPECT_LT(corner[0] - std::min(corner[1], corner[2]), 40);
}

TEST_F(RenderTest, SizeOutsideTheLimitsIsRejected) {
  EXPECT_THROW(Renderer(m_, Renderer::kMaxSize + 1, 100), InputError);
  EXPECT_THROW(Renderer(m_, 100, 0), InputError);
  // Larger than the model's <visual><global offwidth offheight> is fine: the renderer sizes
  // its own buffer.
  ASSERT_EQ(m_->vis.global.offwidth, 1920);
  Renderer wide(m_, 2000, 40);
  wide.FrameModel(data_.get());
  EXPECT_EQ(wide.Render(data_.get()).width, 2000);
}

TEST_F(RenderTest, GhostsShowTheGripperAtOtherPoses) {
  Renderer renderer(m_, kWidth, kHeight);
  renderer.FrameModel(data_.get());
  const Image plain = renderer.Render(data_.get());

  // A ghost exactly where the gripper is, placed by its TCP or by its mounting frame: the
  // same picture either way (frames are composed correctly).
  const Transform X_WT = TransformFromPosMat(data_->site_xpos + 3 * robot_->tcp_site(),
                                             data_->site_xmat + 9 * robot_->tcp_site());
  const int mount = robot_->gripper_mount_body();
  const Transform X_WM = TransformFromPosMat(data_->xpos + 3 * mount, data_->xmat + 9 * mount);
  renderer.SetGhosts({GripperGhosts(*robot_, {X_WT}, GripperFrame::kTcp)});
  const Image by_tcp = renderer.Render(data_.get());
  renderer.SetGhosts({GripperGhosts(*robot_, {X_WM}, GripperFrame::kMount)});
  const Image by_mount = renderer.Render(data_.get());
  EXPECT_TRUE(SamePicture(by_tcp, by_mount));

  // Two ghosts elsewhere (towards the middle of the view): semi-transparent green appears.
  Transform X_1 = X_WT, X_2 = X_WT;
  X_1.translation() += Vec3(0, 0, -0.3);
  X_2.translation() += Vec3(0.0, -0.25, -0.15);
  renderer.SetGhosts({GripperGhosts(*robot_, {X_1, X_2})});
  const Image ghosts = renderer.Render(data_.get());
  EXPECT_GT(FractionDiffering(plain, ghosts), 0.003);
  int greener = 0;
  for (int y = 0; y < kHeight; ++y) {
    for (int x = 0; x < kWidth; ++x) {
      const uint8_t* a = plain.pixel(x, y);
      const uint8_t* b = ghosts.pixel(x, y);
      greener += (b[1] - std::max(b[0], b[2])) - (a[1] - std::max(a[0], a[2])) > 20;
    }
  }
  EXPECT_GT(greener, 30);

  // Cleared: the plain picture again.
  renderer.ClearGhosts();
  EXPECT_TRUE(SamePicture(renderer.Render(data_.get()), plain));
}

TEST_F(RenderTest, ManyGhostsGrowTheScene) {
  // More ghost geoms than the scene's initial capacity (1000); the last 50 ghosts are apart
  // from the others: if the scene did not grow, they would be the ones missing.
  int visible_per_ghost = 0;
  for (int g = 0; g < m_->ngeom; ++g) {
    visible_per_ghost += robot_->BodyIsGripper(m_->geom_bodyid[g]) && m_->geom_group[g] <= 2;
  }
  ASSERT_GT(visible_per_ghost, 0);
  const int count = 1000 / visible_per_ghost + 50;
  Renderer renderer(m_, 80, 60);
  renderer.FrameModel(data_.get());
  const Transform X_WT = TransformFromPosMat(data_->site_xpos + 3 * robot_->tcp_site(),
                                             data_->site_xmat + 9 * robot_->tcp_site());
  std::vector<Transform> poses(count, X_WT);
  for (int i = count - 50; i < count; ++i) poses[i].translation().z() -= 0.3;
  renderer.SetGhosts({GripperGhosts(*robot_, poses)});
  const Image all = renderer.Render(data_.get());
  poses.resize(count - 50);
  renderer.SetGhosts({GripperGhosts(*robot_, poses)});
  const Image first = renderer.Render(data_.get());
  EXPECT_GT(FractionDiffering(all, first), 0.002);
}

TEST_F(RenderTest, OverlayTextStaysTopLeft) {
  Renderer renderer(m_, 320, 240);
  renderer.FrameModel(data_.get());
  const Image plain = renderer.Render(data_.get());
  renderer.SetOverlay({{"robot", "iiwa14"}, {"planner", "JIST"}, {"cost", "1.234"}});
  const Image text = renderer.Render(data_.get());
  EXPECT_GT(FractionDiffering(plain, text, 0, 0, 160, 60), 0.02);
  EXPECT_EQ(FractionDiffering(plain, text, 160, 120, 320, 240, 3), 0.0);
  renderer.SetOverlay({});
  EXPECT_TRUE(SamePicture(renderer.Render(data_.get()), plain));
}

TEST_F(RenderTest, RendersOnAnotherThreadAndBesideAnotherRenderer) {
  Renderer first(m_, kWidth, kHeight);
  first.FrameModel(data_.get());
  const Image reference = first.Render(data_.get());
  const CameraSpec camera = first.camera();

  Image elsewhere;
  std::thread worker([&] {
    MjDataPtr d(mj_makeData(m_));
    mj_resetDataKeyframe(m_, d.get(), mj_name2id(m_, mjOBJ_KEY, "home"));
    mj_forward(m_, d.get());
    Renderer renderer(m_, kWidth, kHeight);
    renderer.SetCamera(camera);
    elsewhere = renderer.Render(d.get());
  });
  worker.join();
  EXPECT_TRUE(SamePicture(reference, elsewhere));

  // A second renderer on this thread, then the first again: each binds its own context.
  Renderer second(m_, 100, 80);
  second.FrameModel(data_.get());
  EXPECT_EQ(second.Render(data_.get()).width, 100);
  EXPECT_TRUE(SamePicture(first.Render(data_.get()), reference));
}

TEST(Png, RoundTripsPixels) {
  // Odd width: rows of 3 * 101 bytes, not a multiple of 4.
  Image image(101, 37);
  for (int y = 0; y < image.height; ++y) {
    for (int x = 0; x < image.width; ++x) {
      uint8_t* p = image.pixel(x, y);
      p[0] = static_cast<uint8_t>(x * 2);
      p[1] = static_cast<uint8_t>(y * 7);
      p[2] = static_cast<uint8_t>((x * y) % 251);
    }
  }
  const std::string path = testing::TempDir() + "/pattern.png";
  WritePng(image, path);
  const Image back = ReadPng(path);
  EXPECT_EQ(back.width, image.width);
  EXPECT_EQ(back.height, image.height);
  EXPECT_EQ(back.rgb, image.rgb);
}

TEST(Png, ReportsBadFiles) {
  const std::string dir = testing::TempDir();
  EXPECT_THROW(ReadPng(dir + "/missing.png"), InputError);
  {
    std::FILE* f = std::fopen((dir + "/not.png").c_str(), "w");
    ASSERT_NE(f, nullptr);
    std::fputs("not a png", f);
    std::fclose(f);
  }
  EXPECT_THROW(ReadPng(dir + "/not.png"), InputError);
  EXPECT_THROW(WritePng(Image(4, 4), dir + "/no/such/dir/x.png"), InputError);
}

TEST(Image, FlipRowsReversesRowOrder) {
  Image image(3, 3);
  for (int y = 0; y < 3; ++y) image.pixel(0, y)[0] = static_cast<uint8_t>(y + 1);
  FlipRows(image);
  EXPECT_EQ(image.pixel(0, 0)[0], 3);
  EXPECT_EQ(image.pixel(0, 1)[0], 2);
  EXPECT_EQ(image.pixel(0, 2)[0], 1);
}

// ffprobe's "width,height,frames" of the first video stream.
std::string Probe(const std::string& path) {
  const std::string command =
      "ffprobe -v error -count_frames -select_streams v:0 -show_entries "
      "stream=nb_read_frames,width,height -of csv=p=0 '" + path + "'";
  std::FILE* pipe = popen(command.c_str(), "r");
  if (pipe == nullptr) return "popen failed";
  std::string out;
  char buffer[256];
  while (std::fgets(buffer, sizeof(buffer), pipe) != nullptr) out += buffer;
  pclose(pipe);
  while (!out.empty() && (out.back() == '\n' || out.back() == '\r')) out.pop_back();
  return out;
}

TEST_F(RenderTest, VideoHasTheFramesWritten) {
  ASSERT_TRUE(VideoWriter::FfmpegAvailable());
  const std::string path = testing::TempDir() + "/turn.mp4";
  Renderer renderer(m_, 320, 240);
  renderer.FrameModel(data_.get());
  VideoWriter video(path, 320, 240, 30);
  Image frame;
  for (int i = 0; i < 30; ++i) {
    CameraSpec camera = renderer.camera();
    camera.azimuth += 3;  // a slow turn around the robot
    renderer.SetCamera(camera);
    renderer.SetOverlay({{"frame", std::to_string(i)}});
    renderer.Render(data_.get(), frame);
    video.AddFrame(frame);
  }
  video.Close();
  EXPECT_EQ(video.frames_written(), 30);
  EXPECT_GT(std::filesystem::file_size(path), 1000u);
  EXPECT_EQ(Probe(path), "320,240,30");
}

TEST(Video, OddSizesAreMadeEven) {
  const std::string path = testing::TempDir() + "/odd.mp4";
  VideoWriter video(path, 161, 121, 24);
  EXPECT_EQ(video.video_width(), 160);
  EXPECT_EQ(video.video_height(), 120);
  for (int i = 0; i < 7; ++i) {
    video.AddFrame(Image(161, 121, static_cast<uint8_t>(30 * i), 100, 200));
  }
  video.Close();
  video.Close();  // a second Close does nothing
  EXPECT_EQ(Probe(path), "160,120,7");
}

TEST(Video, AnAbandonedVideoLeavesTheEarlierFileAndAClosedOneReplacesIt) {
  const std::filesystem::path dir = testing::TempDir();
  const std::string path = (dir / "kept.mp4").string();
  std::ofstream(path) << "an earlier video";
  {
    VideoWriter video(path, 64, 48, 30);
    for (int i = 0; i < 5; ++i) video.AddFrame(Image(64, 48));
  }  // not closed: an error unwound the run
  std::ifstream in(path);
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_EQ(text, "an earlier video");
  VideoWriter video(path, 64, 48, 30);
  for (int i = 0; i < 5; ++i) video.AddFrame(Image(64, 48));
  video.Close();
  EXPECT_EQ(Probe(path), "64,48,5");
  int files = 0;
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    ++files;
    EXPECT_EQ(entry.path().filename(), "kept.mp4") << "a partial file is left";
  }
  EXPECT_EQ(files, 1);
}

TEST(Video, FfmpegFailureIsAnError) {
  const std::string path = testing::TempDir() + "/no/such/dir/x.mp4";
  EXPECT_THROW(
      {
        VideoWriter video(path, 64, 48, 30);
        for (int i = 0; i < 20; ++i) video.AddFrame(Image(64, 48));
        video.Close();
      },
      InputError);
  EXPECT_THROW(VideoWriter(testing::TempDir() + "/x.mp4", 1, 48, 30), InputError);
  EXPECT_THROW(VideoWriter(testing::TempDir() + "/x.mp4", 64, 48, 0), InputError);
}

}  // namespace
}  // namespace jist
