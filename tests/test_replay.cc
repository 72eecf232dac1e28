// The replay document and page (testbed/replay.h), fed by hand without a physics run: which
// geoms and bodies it keeps, their roles, the motion's layout and rounding, the verdict and its
// image check, and the page around the data. The page in a browser is tests/replay_test.sh.
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <set>
#include <string>

#include <gtest/gtest.h>

#include "support/test_support.h"
#include "testbed/replay.h"
#include "testbed/trial.h"

namespace jist {
namespace {

using nlohmann::json;

class Replay : public testing::MujocoTest {
 protected:
  void SetUp() override {
    TrialRequest request;
    request.robot = "iiwa14";
    request.gripper = "parallel";
    request.scene = "table";
    request.seed = 1;
    problem_ = PrepareTrial(request);
    m_ = problem_.robot->mj();
    d_.reset(mj_makeData(m_));
    mju_copy(d_->qpos, problem_.start_qpos.data(), m_->nq);
    mj_kinematics(m_, d_.get());
  }

  // Two frames, the arm's first joint turned between them, a key moment and the end.
  json Recorded(ReplayRecorder& replay, const json& trial = json::object()) {
    replay.OnFrame(m_, d_.get(), 0, Phase::kSettle);
    d_->time = 1.0 / 30;
    d_->qpos[problem_.robot->qpos_adr()[0]] += 0.5;
    mj_kinematics(m_, d_.get());
    replay.OnFrame(m_, d_.get(), d_->time, Phase::kTransit);
    d_->time = 0.05;
    replay.OnKeyFrame("pregrasp", m_, d_.get());
    ExecutionReport report;
    report.phases = {{Phase::kSettle, 0, 0.02}, {Phase::kTransit, 0.02, 0.05}};
    replay.OnFinish(report, m_, d_.get());
    return replay.Document(trial);
  }

  ReplaySettings Settings() const {
    ReplaySettings settings;
    settings.camera = SceneCameraSpec(problem_);
    settings.title = "a test";
    return settings;
  }

  ManipulationProblem problem_;
  const mjModel* m_ = nullptr;
  MjDataPtr d_;
};

TEST_F(Replay, KeepsTheVisibleGeomsAndTellsTheRobotFromTheRest) {
  const std::vector<VecX> path = {problem_.q_start};
  ReplayRecorder replay(problem_, path, -1, Settings());
  const json doc = Recorded(replay);
  int visible = 0;
  for (int g = 0; g < m_->ngeom; ++g) {
    const float alpha = m_->geom_matid[g] >= 0 ? m_->mat_rgba[4 * m_->geom_matid[g] + 3]
                                              : m_->geom_rgba[4 * g + 3];
    visible += m_->geom_group[g] <= 2 && alpha > 0;
  }
  EXPECT_EQ(static_cast<int>(doc["geoms"].size()), visible);  // collision geoms (group 3) left out
  EXPECT_LT(visible, m_->ngeom);
  std::set<std::string> roles;
  for (const json& b : doc["bodies"]) roles.insert(b["role"].get<std::string>());
  EXPECT_EQ(roles, (std::set<std::string>{"robot", "target", "object", "scene"}));
  for (const json& b : doc["bodies"]) {
    const int id = mj_name2id(m_, mjOBJ_BODY, b["name"].get<std::string>().c_str());
    ASSERT_GE(id, 0) << b["name"];
    if (b["role"] == "robot") {
      EXPECT_TRUE(problem_.robot->BodyMovesWithArm(id) || m_->body_weldid[id] == 0) << b["name"];
    }
    // A body that never moves has one pose; the others are in the motion.
    const auto& moving = doc["motion"]["bodies"];
    const int index = static_cast<int>(&b - &doc["bodies"][0]);
    EXPECT_EQ(b.contains("pose"), std::find(moving.begin(), moving.end(), index) == moving.end())
        << b["name"];
  }
  bool plane = false;
  for (const json& g : doc["geoms"]) plane |= g["type"] == "plane" && g.contains("texture");
  EXPECT_TRUE(plane) << "the floor and its checker texture";
}

TEST_F(Replay, RecordsEachMomentOnceWithRoundedPoses) {
  ReplayRecorder replay(problem_, {problem_.q_start}, -1, Settings());
  const json doc = Recorded(replay);
  const json& motion = doc["motion"];
  // 0 and 1/30 s, the key moment at 0.05 s; the end at the same time adds no sample.
  EXPECT_EQ(motion["time"], json({0.0, 0.0333, 0.05}));
  const size_t n = motion["bodies"].size();
  ASSERT_EQ(motion["pose"].size(), 7 * n * 3);
  ASSERT_EQ(motion["tcp"].size(), 9u);
  for (const json& v : motion["pose"]) {
    const double x = v.get<double>();
    EXPECT_NEAR(x * 1e5, std::round(x * 1e5), 1e-6);
  }
  EXPECT_EQ(doc["keys"], json::parse(R"([{"name":"pregrasp","time":0.05},{"name":"end","time":0.05}])"));
  EXPECT_EQ(doc["phases"][1], json::parse(R"({"phase":"transit","start":0.02,"end":0.05})"));
  // The turned joint moved the arm's last moving body between the first two frames.
  size_t last = 0;
  for (size_t k = 0; k < n; ++k) {
    if (doc["bodies"][motion["bodies"][k].get<int>()]["role"] == "robot") last = k;
  }
  bool moved = false;
  for (int c = 0; c < 3; ++c) moved |= motion["pose"][7 * last + c] != motion["pose"][7 * (n + last) + c];
  EXPECT_TRUE(moved);
}

TEST_F(Replay, CarriesTheVerdictAndAnImageCheckWhenTheRunHasOne) {
  ReplayRecorder replay(problem_, {problem_.q_start}, -1, Settings());
  json trial = {{"success", false},
                {"summary", "failure (dropped, hold): the <target> fell"},
                {"execution", {{"failure", "dropped"}, {"failed_phase", "hold"},
                               {"reason", "the <target> fell"}}}};
  json doc = Recorded(replay, trial);
  EXPECT_EQ(doc["verdict"]["failure"], "dropped");
  EXPECT_FALSE(doc["verdict"].contains("image_check"));
  trial["image_check"] = {{"summary", "the target is in the hand in 3 of 3 key frames"}};
  doc = replay.Document(trial);
  EXPECT_EQ(doc["verdict"]["image_check"], trial["image_check"]);

  // In the page the data sit in one script element, and no '<' of theirs can end it.
  const std::string page = replay.Html(trial);
  const std::string open = R"(<script id="jist-replay-data" type="application/json">)";
  const size_t at = page.find(open);
  ASSERT_NE(at, std::string::npos);
  const size_t end = page.find("</script>", at);
  const std::string data = page.substr(at + open.size(), end - at - open.size());
  EXPECT_EQ(data.find('<'), std::string::npos);
  EXPECT_EQ(json::parse(data), doc);
  EXPECT_EQ(page.find("@JIST_REPLAY"), std::string::npos);
  EXPECT_EQ(page.find("http://"), page.find("http://www.w3.org/"));  // three.js's XML namespaces only
  EXPECT_EQ(page.find("https://"), std::string::npos);
}

TEST_F(Replay, PlansTheTcpPathAndDrawsTheGoals) {
  VecX q = problem_.q_start;
  q[0] += 0.19;
  ReplayRecorder replay(problem_, {problem_.q_start, q}, 0, Settings());
  const json doc = Recorded(replay);
  // 0.19 rad in steps of at most 0.02 rad: 10 segments, 11 points.
  EXPECT_EQ(doc["tcp_path"].size(), 33u);
  EXPECT_EQ(doc["goals"].size(), problem_.goals.size());
  EXPECT_EQ(doc["goal_index"], 0);
}

TEST_F(Replay, WritesTheFileAndRefusesBadSettings) {
  ReplayRecorder replay(problem_, {problem_.q_start}, -1, Settings());
  Recorded(replay);
  const std::string path = testing::TempDir() + "/run.html";
  const size_t bytes = replay.Write(path, json::object());
  EXPECT_EQ(std::filesystem::file_size(path), bytes);
  EXPECT_NE(testing::InputErrorMessage([&] { replay.Write(testing::TempDir(), json::object()); }),
            "");
  ReplaySettings missing = Settings();
  missing.camera.model_camera = "overhead";
  EXPECT_NE(testing::InputErrorMessage([&] { ReplayRecorder(problem_, {}, -1, missing); })
                .find("view_main"),
            std::string::npos);
  ReplaySettings fast = Settings();
  fast.fps = 0;
  EXPECT_NE(testing::InputErrorMessage([&] { ReplayRecorder(problem_, {}, -1, fast); }).find("fps"),
            std::string::npos);
}

}  // namespace
}  // namespace jist

namespace jist {
namespace {

// The scene's view_main camera is its preset free camera as a fixed one: the page starts from
// the same view either way.
TEST_F(Replay, StartsFromAModelCameraAsFromTheFreeCameraItWasMadeFrom) {
  ReplaySettings fixed = Settings();
  fixed.camera = CameraSpec{};
  fixed.camera.model_camera = "view_main";
  ReplayRecorder replay(problem_, {problem_.q_start}, -1, fixed);
  const json doc = Recorded(replay);
  const json& c = doc["camera"];
  const CameraSpec preset = ScenePresetCameraSpec(problem_);
  EXPECT_NEAR(std::remainder(c["azimuth"].get<double>() - preset.azimuth, 360.0), 0, 1e-3);
  EXPECT_NEAR(c["elevation"].get<double>(), preset.elevation, 1e-3);
  // The same line of sight: the look-at point lies on the preset's.
  const double az = preset.azimuth * M_PI / 180, el = preset.elevation * M_PI / 180;
  const Vec3 forward(std::cos(el) * std::cos(az), std::cos(el) * std::sin(az), std::sin(el));
  const Vec3 eye = preset.lookat - preset.distance * forward;
  const Vec3 lookat(c["lookat"][0].get<double>(), c["lookat"][1].get<double>(),
                    c["lookat"][2].get<double>());
  EXPECT_LT(((lookat - eye) - (lookat - eye).dot(forward) * forward).norm(), 1e-3);
  EXPECT_NEAR(c["fovy"].get<double>(), m_->cam_fovy[mj_name2id(m_, mjOBJ_CAMERA, "view_main")], 1e-3);
}

}  // namespace
}  // namespace jist
