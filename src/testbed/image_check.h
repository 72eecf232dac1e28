// A verdict from images alone, beside the physics verdict: after the hold of a pick and the rest
// of a place, the scene's views and the end effector's wrist camera are rendered off-screen
// (RGB, depth, segmentation) and the target's pixels, back-projected with their depth, decide.
//
//   ImageChecker checker(problem, plan.goal_index, ImageCheckSettingsFor(execution_settings));
//   ExecutionReport report = Execute(problem, plan.path, plan.goal_index, {}, &checker);
//   const ImageCheck& check = checker.check();   // check.verdict, check.agrees, evidence
//
// Pick: the target is seen by the wrist camera within `hand_distance` of the TCP (between the
// fingers, or on the cup), it stayed in the hand (its centroid moved at most `max_slip` in the
// wrist camera's frame during the hold), and it rose at least `min_lift`. The rise is that of
// its points' centroid in the wrist camera from the grasp to the end of the hold (a held
// object shows the camera the same side both times); when the wrist camera did not see it
// both times, that of its lowest and highest points in the scene views from before the arm
// moved to the end, each only where both images show the object's own edge rather than
// something in front of it.
// Place: render and compare. Each camera's image of the target is compared with an image of
// the target alone at the placement, from that camera, with what the real image shows in front
// of it masked out. The centroid offset between the two point sets estimates the position
// error. The tilt comes from the offsets of the upper and the lower half. Apart from the
// gripper means no target point lies within `gripper_clearance` of a gripper point.
// Clutter: an object whose pixels, where neither image shows the robot or the target, overlap
// less than `moved_iou` between before and after is reported as moved.
// Occlusion is honest: when no camera sees what a decision needs, the verdict is "not_visible"
// and says which cameras saw what, rather than guessing.
//
// An ExecutionObserver: the simulator knows nothing of it, and it creates its OpenGL context
// only when the execution starts.
#pragma once

#include <limits>
#include <memory>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "manipulation/problem.h"
#include "render/renderer.h"
#include "sim/executor.h"

namespace jist {

struct ImageCheckSettings {
  int width = 640, height = 480;  ///< every camera image
  int min_pixels = 30;            ///< a camera sees an object with at least this many pixels
  /// Pick: the target rises at least this fraction of the TCP's lift (report.lift_height).
  double min_lift_fraction = 0.8;
  /// Pick: the target's nearest point to the TCP (m), at most; half the lift threshold, so a
  /// target left where it stood while the hand rose is farther.
  double hand_distance = 0.04;
  /// Pick: how far the target's centroid may move in the wrist camera's frame during the hold
  /// (m).
  double max_slip = 0.01;
  double place_position_tolerance = 0.01;           ///< place (m)
  double place_rotation_tolerance = 5 * M_PI / 180; ///< place: tilt (rad)
  double gripper_clearance = 0.01;  ///< place: target points to gripper points (m), at least
  /// Place: an expected target pixel counts as hidden when the real image shows something
  /// nearer than its expected depth by more than this (m).
  double occlusion_tolerance = 0.005;
  double moved_iou = 0.8;  ///< clutter: pixel overlap below this counts as moved
};

/// The image check's thresholds from the physics verdict's (min_lift_fraction, max_slip,
/// place tolerances).
ImageCheckSettings ImageCheckSettingsFor(const ExecutionSettings& execution);

enum class ImageVerdict { kSuccess, kFailure, kNotVisible };
/// "success", "failure", "not_visible".
const char* ImageVerdictName(ImageVerdict verdict);

constexpr double kNotMeasured = std::numeric_limits<double>::quiet_NaN();

/// What one camera image showed of the target. Moments: "start" (the scene views; pick: after
/// the scene settled; place: with the object secured in the hand), "grasp" and "lift" (pick:
/// the wrist camera once the gripper closed and at the end of the lift), "end" (after the hold
/// or the rest), "expected" (place: the target alone at the placement).
struct CameraEvidence {
  std::string camera;
  std::string moment;
  int target_pixels = 0;
  Vec3 centroid = Vec3::Constant(kNotMeasured);  ///< world (m), of the target's points
  double top = kNotMeasured;                     ///< highest target point's z (m)
};

/// Whether a clutter object moved, as the scene views saw it.
struct ClutterSeen {
  std::string name;
  bool visible = false;      ///< a scene view sees it, before or after
  double iou = kNotMeasured; ///< its pixels' overlap before and after (lowest over the views)
  bool moved = false;
};

struct ImageCheck {
  bool checked = false;  ///< images were rendered and judged
  Task task = Task::kPick;
  ImageVerdict verdict = ImageVerdict::kNotVisible;
  bool physics_success = false;
  /// The image verdict equals the physics verdict (false when not visible).
  bool agrees = false;
  std::string reason;  ///< one sentence, from the images' evidence

  // Pick.
  int wrist_pixels = 0;                ///< target pixels in the wrist camera after the hold
  double hand_distance = kNotMeasured; ///< m: nearest target point to the TCP
  /// m: how far the target's centroid moved in the wrist camera's frame during the hold (from
  /// the end of the lift to the end of the hold)
  double hand_shift = kNotMeasured;
  /// m: the rise judged: the wrist camera's when it saw the target at the grasp and at the
  /// end, else the scene views'
  double rise = kNotMeasured;
  double rise_wrist = kNotMeasured;    ///< m: of the target's centroid in the wrist camera
  double rise_scene = kNotMeasured;    ///< m: of its lowest and highest points, scene views
  int rise_views = 0;                  ///< scene views that measured rise_scene

  // Place.
  double position_error = kNotMeasured;  ///< m: centroid offset from the expected image's
  double tilt = kNotMeasured;            ///< rad
  double gripper_distance = kNotMeasured;///< m: nearest target point to a gripper point
  double overlap = kNotMeasured;         ///< pixel IoU with the expected images
  int place_views = 0;                   ///< cameras that see the target and its placement

  std::vector<CameraEvidence> cameras;
  std::vector<ClutterSeen> clutter;
  /// One line: the verdict and its main evidence.
  std::string Summary() const;
};

/// The check as JSON: verdict, agrees, reason, summary and the evidence (null where not
/// measured).
nlohmann::json ImageCheckJson(const ImageCheck& check);

class ImageChecker : public ExecutionObserver {
 public:
  /// Renders the problem's scene views (every model camera but "wrist" and the end effector's)
  /// and its "wrist" camera. Throws InputError for a goal index out of range or a bad size.
  ImageChecker(const ManipulationProblem& problem, int goal_index, ImageCheckSettings settings);
  ~ImageChecker() override;

  void OnKeyFrame(const char* name, const mjModel* m, mjData* d) override;
  void OnFinish(const ExecutionReport& report, const mjModel* m, mjData* d) override;

  const ImageCheck& check() const { return check_; }

  /// A PNG of every camera image the check used, one row each at half size (moment and camera
  /// written on the RGB): RGB, depth (near bright, nothing black) and a mask (target red,
  /// gripper blue, the rest of the robot grey, clutter yellow, the static scene dark). Throws
  /// InputError when nothing was rendered or the file cannot be written.
  void WriteContactSheet(const std::string& path) const;

  struct Capture;

 private:
  void CaptureAll(const mjModel* m, mjData* d, const char* moment, bool views, bool wrist);
  // Renders one camera's depth and segmentation of state d into captures_.
  void Take(const mjModel* m, mjData* d, const std::string& camera, const std::string& moment);
  void JudgePick(mjData* d);
  void JudgePlace(const mjModel* m, mjData* d);
  void JudgeClutter();

  const ManipulationProblem& problem_;
  Transform X_WO_goal_;
  ImageCheckSettings settings_;
  double min_rise_ = 0;             // pick: the rise the verdict needs (m), from the report
  std::vector<std::string> views_;  // scene view cameras
  std::unique_ptr<Renderer> renderer_;
  std::vector<int> role_;           // per geom
  std::vector<int> clutter_of_;     // per geom: index into problem.scene.objects, or -1
  std::vector<Capture> captures_;
  ImageCheck check_;
};

}  // namespace jist
