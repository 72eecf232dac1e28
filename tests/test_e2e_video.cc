// Renders of a run: the MP4 has the expected frame count, size, codec and rate (ffprobe), and
// the key-frame PNGs show the robot (they differ from the same view with the robot hidden
// exactly where the robot is).
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <memory>
#include <string>

#include <gtest/gtest.h>

#include "render/image.h"
#include "render/renderer.h"
#include "render/video.h"
#include "support/e2e_request.h"
#include "support/test_support.h"
#include "testbed/trial.h"

namespace jist {
namespace {

// ffprobe's key=value lines for the first video stream.
std::map<std::string, std::string> Probe(const std::string& path) {
  const std::string command =
      "ffprobe -v error -count_frames -select_streams v:0 -show_entries "
      "stream=codec_name,width,height,nb_read_frames,r_frame_rate "
      "-of default=noprint_wrappers=1 '" + path + "'";
  std::map<std::string, std::string> values;
  std::FILE* pipe = popen(command.c_str(), "r");
  if (pipe == nullptr) return values;
  char line[256];
  while (std::fgets(line, sizeof(line), pipe) != nullptr) {
    std::string s(line);
    while (!s.empty() && (s.back() == '\n' || s.back() == '\r')) s.pop_back();
    const size_t eq = s.find('=');
    if (eq != std::string::npos) values[s.substr(0, eq)] = s.substr(eq + 1);
  }
  pclose(pipe);
  return values;
}

// Share of pixels (outside the overlay's top-left corner) that differ by more than 40 in some
// channel.
double DifferentShare(const Image& a, const Image& b) {
  EXPECT_EQ(a.width, b.width);
  EXPECT_EQ(a.height, b.height);
  int different = 0, total = 0;
  for (int y = 0; y < a.height; ++y) {
    for (int x = 0; x < a.width; ++x) {
      if (x < 270 && y < 200) continue;  // the overlay
      ++total;
      const uint8_t* p = a.pixel(x, y);
      const uint8_t* q = b.pixel(x, y);
      for (int c = 0; c < 3; ++c) {
        if (std::abs(int(p[c]) - int(q[c])) > 40) {
          ++different;
          break;
        }
      }
    }
  }
  return static_cast<double>(different) / total;
}

class Renders : public testing::MujocoTest {};

TEST_F(Renders, VideoAndKeyFramesOfAPick) {
  ASSERT_TRUE(VideoWriter::FfmpegAvailable());
  const std::string dir = testing::TempDir();
  TrialRequest request;
  request.robot = "iiwa14";
  request.gripper = "parallel";
  request.scene = "table";
  request.seed = 1;
  request.iterations = 3000;
  request.roadmap_vertices = 4000;
  request.cache_dir = std::filesystem::path(JIST_BINARY_DIR) / "test_cache" / "e2e_video";
  request.video = dir + "/pick.mp4";
  request.frames_dir = dir + "/frames";
  const TrialResult result = RunTrial(request);
  ASSERT_TRUE(result.executed) << result.summary;
  EXPECT_TRUE(result.success) << result.summary;

  // The video: H.264, 640 x 480, 30 fps, one frame per 1/30 s of simulated time plus one
  // second of the final state with the verdict.
  const auto probe = Probe(request.video);
  EXPECT_EQ(probe.count("codec_name") ? probe.at("codec_name") : "", "h264");
  EXPECT_EQ(probe.count("width") ? probe.at("width") : "", "640");
  EXPECT_EQ(probe.count("height") ? probe.at("height") : "", "480");
  EXPECT_EQ(probe.count("r_frame_rate") ? probe.at("r_frame_rate") : "", "30/1");
  ASSERT_TRUE(probe.count("nb_read_frames"));
  const int frames = std::stoi(probe.at("nb_read_frames"));
  EXPECT_EQ(frames, result.video_frames);
  const int expected = static_cast<int>(std::floor(result.execution.sim_time * 30)) + 1 + 30;
  EXPECT_NEAR(frames, expected, 1) << "sim time " << result.execution.sim_time << " s";

  // The key frames, in order.
  ASSERT_EQ(result.key_frames.size(), 5u);
  const char* names[] = {"start", "pregrasp", "grasp", "lift", "end"};
  for (int i = 0; i < 5; ++i) {
    EXPECT_NE(result.key_frames[i].find(names[i]), std::string::npos) << result.key_frames[i];
    const Image png = ReadPng(result.key_frames[i]);
    EXPECT_EQ(png.width, 640);
    EXPECT_EQ(png.height, 480);
  }

  // The start frame shows the robot: against the same view of the start state it barely
  // differs, against that view with the robot hidden it differs in many pixels.
  const ManipulationProblem& p = result.problem;
  const Image start = ReadPng(result.key_frames[0]);
  MjModelPtr hidden(mj_copyModel(nullptr, p.robot->mj()));
  const int base = mj_name2id(hidden.get(), mjOBJ_BODY, "robot_base");
  ASSERT_GE(base, 0);
  for (int g = 0; g < hidden->ngeom; ++g) {
    const int b = hidden->geom_bodyid[g];
    if (hidden->body_rootid[b] == hidden->body_rootid[base]) hidden->geom_rgba[4 * g + 3] = 0;
  }
  auto render = [&](const mjModel* m) {
    MjDataPtr d(mj_makeData(m));
    mju_copy(d->qpos, p.start_qpos.data(), m->nq);
    mj_forward(m, d.get());
    Renderer renderer(m, 640, 480);
    renderer.SetCamera(SceneCameraSpec(p));
    return renderer.Render(d.get());
  };
  const double same = DifferentShare(start, render(p.robot->mj()));
  const double without_robot = DifferentShare(start, render(hidden.get()));
  EXPECT_LT(same, 0.01);
  EXPECT_GT(without_robot, 0.02) << "the robot should cover part of the image";
  EXPECT_GT(without_robot, 5 * same);
}

// On the SDA10F + ReFlex shelf the scene's preset view meets the shelf's side before the
// target, and the views turned toward the robot's approach meet its idle left arm or torso:
// key frames from them would show an arm and nothing of the grasp. The default view counts the
// robot as in the way and looks from higher up until the target shows.
TEST_F(Renders, TheDefaultViewSeesTheTargetPastTheRobot) {
  int hidden_by_preset = 0;
  for (uint64_t seed = 1; seed <= 6; ++seed) {
    const TrialRequest request =
        testing::EndToEndRequest("sda10f", "reflex", "shelf", seed, Task::kPick, "e2e_view");
    const ManipulationProblem p = PrepareTrial(request);
    hidden_by_preset += TargetHidden(p, ScenePresetCameraSpec(p));
    EXPECT_FALSE(TargetHidden(p, SceneCameraSpec(p))) << "seed " << seed;
  }
  EXPECT_GT(hidden_by_preset, 0);  // the case this is about
}

}  // namespace
}  // namespace jist
