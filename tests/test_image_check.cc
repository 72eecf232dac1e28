// The image verdict against the physics verdict, on runs whose answer is known: picks that hold
// the target, a pick whose gripper opens during the lift, a place, a place pushed off its
// placement after the release, a clutter object pushed, and cameras that see nothing.
#include <cmath>
#include <filesystem>
#include <string>

#include <gtest/gtest.h>

#include "render/image.h"
#include "support/e2e_request.h"
#include "support/test_support.h"
#include "testbed/image_check.h"
#include "testbed/trial.h"

namespace jist {
namespace {

TrialRequest Request(const char* robot, const char* gripper, Task task) {
  TrialRequest r = testing::EndToEndRequest(robot, gripper, "table", 1, task, "image_check");
  r.image_check = true;
  return r;
}

// Opens the gripper (suction off) 0.3 s into the lift.
class OpenDuringLift : public ExecutionObserver {
 public:
  explicit OpenDuringLift(const RobotModel& robot) : robot_(robot) {}
  void OnControl(const mjModel*, mjData* d, double time, Phase phase) override {
    if (phase != Phase::kLift) return;
    if (lift_start_ < 0) lift_start_ = time;
    if (time - lift_start_ < 0.3) return;
    testing::OpenGripper(robot_, d);
  }

 private:
  const RobotModel& robot_;
  double lift_start_ = -1;
};

// Pushes a body horizontally with a force for `duration` seconds at the start of a phase.
class Push : public ExecutionObserver {
 public:
  Push(const mjModel* m, const char* body, Phase phase, Vec3 force, double duration)
      : body_(mj_name2id(m, mjOBJ_BODY, body)), phase_(phase), force_(force), duration_(duration) {}
  void OnControl(const mjModel*, mjData* d, double time, Phase phase) override {
    double* f = d->xfrc_applied + 6 * body_;
    f[0] = f[1] = f[2] = 0;
    if (phase != phase_) return;
    if (start_ < 0) start_ = time;
    if (time - start_ > duration_) return;
    f[0] = force_.x(), f[1] = force_.y(), f[2] = force_.z();
    pushed_ = true;
  }
  bool pushed_ = false;

 private:
  int body_;
  Phase phase_;
  Vec3 force_;
  double duration_;
  double start_ = -1;
};

class ImageCheckOfADrop : public testing::MujocoTest {};
class ImageCheckOfAPlace : public testing::MujocoTest {};
class ImageCheckOfASlip : public testing::MujocoTest {};
class ImageCheckOfClutter : public testing::MujocoTest {};
class ImageCheckWithCamerasThatSeeNothing : public testing::MujocoTest {};
class ImageCheckContactSheet : public testing::MujocoTest {};

class PickSeen : public testing::MujocoTest, public ::testing::WithParamInterface<const char*> {};

TEST_P(PickSeen, AHeldTargetIsSeenInTheHandRisenAsFarAsThePhysicsSays) {
  const TrialResult result = RunTrial(Request("iiwa14", GetParam(), Task::kPick));
  ASSERT_NO_FATAL_FAILURE(testing::ExpectSucceeded(result));
  const ImageCheck& c = result.image_check;
  ASSERT_TRUE(c.checked);
  EXPECT_EQ(c.verdict, ImageVerdict::kSuccess) << c.reason;
  EXPECT_TRUE(c.agrees);
  EXPECT_GE(c.wrist_pixels, ImageCheckSettings{}.min_pixels);
  EXPECT_LE(c.hand_distance, ImageCheckSettings{}.hand_distance);
  // The same rise as the target's body, within a centimetre.
  EXPECT_NEAR(c.rise, result.execution.lift, 0.01) << c.reason;
  // Held still: the target barely moved in the wrist camera during the hold, as the physics'
  // slip says.
  EXPECT_LE(c.hand_shift, ImageCheckSettings{}.max_slip);
  EXPECT_NEAR(c.hand_shift, result.execution.slip, 0.005);
  // Every camera image is in the evidence: the scene views at the start and the end, the wrist
  // camera at the grasp, the lift and the end.
  int wrist = 0, views = 0;
  for (const CameraEvidence& e : c.cameras) (e.camera == "wrist" ? wrist : views) += 1;
  EXPECT_EQ(wrist, 3);
  EXPECT_EQ(views, 4);
}

INSTANTIATE_TEST_SUITE_P(EachGripper, PickSeen,
                         ::testing::Values("reflex", "parallel", "vacuum"));

TEST_F(ImageCheckOfADrop, IsAFailureThatAgrees) {
  TrialResult result = testing::PlannedTrial(Request("iiwa14", "parallel", Task::kPick));
  ASSERT_TRUE(result.plan.solved());
  OpenDuringLift fault(*result.problem.robot);
  result.request.observer = &fault;
  ExecuteTrial(result);
  ASSERT_FALSE(result.success) << result.summary;
  const ImageCheck& c = result.image_check;
  EXPECT_EQ(c.verdict, ImageVerdict::kFailure) << c.reason;
  EXPECT_TRUE(c.agrees);
  if (std::isfinite(c.rise)) {
    EXPECT_LT(c.rise, ImageCheckSettings{}.min_lift_fraction * result.execution.lift_height)
        << c.reason;
  }
}

TEST_F(ImageCheckOfASlip, SeesTheTargetMoveInTheHand) {
  TrialResult result = testing::PlannedTrial(Request("iiwa14", "parallel", Task::kPick));
  ASSERT_TRUE(result.plan.solved());
  // Pulled down through the jaws early in the hold (a little more than they hold by friction):
  // it slides a few centimetres but stays between them.
  Push push(result.problem.robot->mj(), "target", Phase::kHold, Vec3(0, 0, -65), 0.25);
  result.request.observer = &push;
  ExecuteTrial(result);
  ASSERT_TRUE(push.pushed_);
  ASSERT_EQ(result.execution.failure, Failure::kSlipped) << result.summary;
  const ImageCheck& c = result.image_check;
  EXPECT_EQ(c.verdict, ImageVerdict::kFailure) << c.reason;
  EXPECT_TRUE(c.agrees);
  EXPECT_GT(c.hand_shift, ImageCheckSettings{}.max_slip) << c.reason;
  EXPECT_NEAR(c.hand_shift, result.execution.slip, 0.005) << c.reason;
}

TEST_F(ImageCheckOfAPlace, SeesTheObjectAtThePlacementAndApartFromTheGripper) {
  const TrialResult result = RunTrial(Request("sda10f", "vacuum", Task::kPlace));
  ASSERT_NO_FATAL_FAILURE(testing::ExpectSucceeded(result));
  const ImageCheck& c = result.image_check;
  EXPECT_EQ(c.verdict, ImageVerdict::kSuccess) << c.reason;
  EXPECT_TRUE(c.agrees);
  EXPECT_GE(c.place_views, 1);
  // Render and compare finds the placement error the physics measures, to a few millimetres.
  EXPECT_NEAR(c.position_error, result.execution.place_position_error, 0.004) << c.reason;
  EXPECT_LT(c.tilt, 3 * M_PI / 180);
  EXPECT_GT(c.overlap, 0.8);
  EXPECT_GE(c.gripper_distance, ImageCheckSettings{}.gripper_clearance);
}

TEST_F(ImageCheckOfAPlace, SeesAnObjectPushedOffThePlacement) {
  TrialResult result = testing::PlannedTrial(Request("sda10f", "vacuum", Task::kPlace));
  ASSERT_TRUE(result.plan.solved());
  // Slid 3 to 6 cm across the table once the cup has let go.
  Push push(result.problem.robot->mj(), "target", Phase::kRest, Vec3(0, 6, 0), 0.15);
  result.request.observer = &push;
  ExecuteTrial(result);
  ASSERT_TRUE(push.pushed_);
  ASSERT_FALSE(result.success) << result.summary;
  ASSERT_GT(result.execution.place_position_error, 0.02) << result.summary;
  const ImageCheck& c = result.image_check;
  EXPECT_EQ(c.verdict, ImageVerdict::kFailure) << c.reason;
  EXPECT_TRUE(c.agrees);
  if (c.place_views > 0) {
    EXPECT_NEAR(c.position_error, result.execution.place_position_error, 0.01) << c.reason;
  }
}

TEST_F(ImageCheckOfClutter, ReportsTheObjectPushedAndNotTheOthers) {
  TrialResult result = testing::PlannedTrial(Request("iiwa14", "vacuum", Task::kPick));
  ASSERT_TRUE(result.plan.solved());
  ASSERT_GE(result.problem.scene.objects.size(), 3u);
  const std::string pushed = result.problem.scene.objects[1].name;
  Push push(result.problem.robot->mj(), pushed.c_str(), Phase::kHold, Vec3(0, 0, 40), 0.1);
  result.request.observer = &push;
  ExecuteTrial(result);
  ASSERT_TRUE(push.pushed_);
  const ImageCheck& c = result.image_check;
  ASSERT_EQ(c.clutter.size(), result.execution.clutter.size());
  bool seen_pushed = false;
  for (size_t i = 0; i < c.clutter.size(); ++i) {
    const ObjectMotion& physics = result.execution.clutter[i];
    const ClutterSeen& seen = c.clutter[i];
    ASSERT_EQ(seen.name, physics.name);
    if (!seen.visible) continue;
    if (physics.name == pushed) {
      ASSERT_GT(physics.displacement, 0.03) << pushed << " " << result.summary;
      EXPECT_TRUE(seen.moved) << seen.name << " IoU " << seen.iou;
      seen_pushed = true;
    } else if (physics.displacement < 0.001 && physics.rotation < 0.01) {
      EXPECT_FALSE(seen.moved) << seen.name << " IoU " << seen.iou;
    }
  }
  EXPECT_TRUE(seen_pushed) << pushed << " should be in view";
}

TEST_F(ImageCheckWithCamerasThatSeeNothing, IsNotVisibleAndAgreesWithNothing) {
  TrialResult result = testing::PlannedTrial(Request("iiwa14", "parallel", Task::kPick));
  ASSERT_TRUE(result.plan.solved());
  ImageCheckSettings blind;
  blind.width = blind.height = 32;
  blind.min_pixels = 32 * 32 + 1;  // more pixels than an image has
  ImageChecker checker(result.problem, result.plan.goal_index, blind);
  const ExecutionReport report =
      Execute(result.problem, result.plan.path, result.plan.goal_index, {}, &checker);
  ASSERT_TRUE(report.success) << report.reason;
  const ImageCheck& c = checker.check();
  EXPECT_EQ(c.verdict, ImageVerdict::kNotVisible) << c.reason;
  EXPECT_FALSE(c.agrees);
  EXPECT_TRUE(std::isnan(c.rise));
  const nlohmann::json j = ImageCheckJson(c);
  EXPECT_EQ(j["verdict"], "not_visible");
  EXPECT_TRUE(j["rise"].is_null());
  EXPECT_FALSE(j["success"].get<bool>());
}

TEST_F(ImageCheckContactSheet, HasARowPerCameraImageWithTheTargetInItsMask) {
  TrialRequest request = Request("sda10f", "vacuum", Task::kPlace);
  const auto dir = std::filesystem::path(JIST_BINARY_DIR) / "test_output" / "image_check";
  std::filesystem::create_directories(dir);
  request.image_sheet = (dir / "place_sheet.png").string();
  std::filesystem::remove(request.image_sheet);
  const TrialResult result = RunTrial(request);
  ASSERT_TRUE(result.image_check.checked);
  const Image sheet = ReadPng(request.image_sheet);
  const ImageCheckSettings s;
  const int rows = static_cast<int>(result.image_check.cameras.size());
  ASSERT_GE(rows, 5);  // two views at the start; views and wrist at the end; expected images
  const int w = s.width / 2, h = s.height / 2;  // half size
  EXPECT_EQ(sheet.width, 3 * w + 4 * 4);
  EXPECT_EQ(sheet.height, rows * h + (rows + 1) * 4);
  // The target's red in the mask column of the rows that saw it.
  int red = 0;
  for (int row = 0; row < rows; ++row) {
    if (result.image_check.cameras[row].target_pixels == 0) continue;
    const int x0 = 4 + 2 * (w + 4), y0 = 4 + row * (h + 4);
    for (int y = y0; y < y0 + h; ++y) {
      for (int x = x0; x < x0 + w; ++x) {
        const uint8_t* p = sheet.pixel(x, y);
        red += p[0] == 230 && p[1] == 40 && p[2] == 40;
      }
    }
  }
  EXPECT_GT(red, 100);
  // And in the run's JSON, beside the physics verdict.
  const nlohmann::json j = TrialJson(result);
  ASSERT_TRUE(j.contains("image_check"));
  EXPECT_EQ(j["image_check"]["agrees"].get<bool>(),
            (j["image_check"]["verdict"] == "success") == j["execution"]["success"].get<bool>());
  EXPECT_EQ(j["image_check"]["cameras"].size(), result.image_check.cameras.size());
}

}  // namespace
}  // namespace jist
