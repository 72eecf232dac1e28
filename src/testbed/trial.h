// The testbed in one call: a scene (ids or a scene file), a plan, its execution in MuJoCo
// physics, the verdict, and optional renders. Users' own end-to-end tests are written with
// this; so are the project's.
//
//   jist::TrialRequest request;
//   request.robot = "iiwa14";
//   request.gripper = "reflex";
//   request.scene = "shelf";              // or "path/to/my_scene.json"
//   request.seed = 3;
//   request.iterations = 3000;            // deterministic; or planning_time = 5 (seconds)
//   request.video = "pick.mp4";           // optional: MP4 of the run (and frames_dir: PNGs)
//   const jist::TrialResult result = jist::RunTrial(request);
//   EXPECT_TRUE(result.success) << result.summary;
//
// The steps are also available one by one (PrepareTrial, PlanTrial, ExecuteTrial) for tests
// that change the problem before planning or disturb the execution.
#pragma once

#include <atomic>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "planning/path_tools.h"
#include "planning/plan_result.h"
#include "planning/planner_info.h"
#include "manipulation/problem.h"
#include "render/camera.h"
#include "sim/executor.h"
#include "testbed/image_check.h"

namespace jist {

struct TrialRequest {
  // The scene.
  std::string robot = "iiwa14";    ///< robot id or MJCF path
  std::string gripper = "reflex";  ///< end-effector id or MJCF path
  std::string arm;                 ///< dual-arm robots: "left" or "right" (default right)
  std::string flange;              ///< an imported robot's flange site or body (empty: found)
  std::string scene = "table";     ///< scene id or path to a scene JSON file
  uint64_t seed = 1;               ///< clutter and planner seed
  Task task = Task::kPick;
  int objects = -1;                ///< clutter objects; -1: the scene's default
  double clearance = -1;           ///< gap around the target (m); -1: the scene's default
  ProblemSettings problem;         ///< goal-set settings (its seed is set from `seed`)

  // Planning.
  std::string planner = "jist";    ///< a name from Planners()
  PlannerOptions planner_options;  ///< "name" -> "value" planner settings
  double planning_time = 0;        ///< seconds (0: no deadline)
  uint64_t iterations = 0;         ///< iteration cap (0: none); tests use this, not time
  bool first_solution = false;     ///< stop at the first solution instead of improving it
  /// Planning stops soon after *cancel becomes true (from any thread); not owned.
  const std::atomic<bool>* cancel = nullptr;
  /// The planner's current iteration, for another thread to follow; not owned.
  std::atomic<uint64_t>* progress_iterations = nullptr;
  int roadmap_vertices = 25000;    ///< JIST's end-effector roadmap size (built once, cached)
  std::filesystem::path cache_dir; ///< roadmap cache; empty: CacheDir()
  bool verbose = false;            ///< progress of a roadmap build on stderr

  // Execution.
  bool execute = true;             ///< false: plan only
  ExecutionSettings execution;
  /// Sees (and may disturb) the execution, besides the renderer; not owned.
  ExecutionObserver* observer = nullptr;

  // Renders: nothing is rendered (no OpenGL context is created) unless one of these is set.
  std::string video;               ///< MP4 path (H.264, 30 fps)
  std::string frames_dir;          ///< key-frame PNGs: start, pregrasp/preplace, grasp/placed, lift/release, end
  /// One self-contained HTML page that plays the run in 3-D in a browser (testbed/replay.h);
  /// it needs no OpenGL context.
  std::string replay;
  std::optional<CameraSpec> camera;///< default: the scene's camera
  /// A verdict from images alone beside the physics verdict (testbed/image_check.h): the
  /// scene's views and the wrist camera rendered after the hold or the rest.
  bool image_check = false;
  /// A PNG contact sheet of the image check's camera images (RGB, depth, mask); implies
  /// image_check.
  std::string image_sheet;
  int width = 640, height = 480;
  double fps = 30;
};

struct TrialTimings {
  double scene = 0;      ///< s: scene composition and goal set
  double roadmap = 0;    ///< s: loading or building the roadmap
  double planning = 0;   ///< s: the planner's call
  double execution = 0;  ///< s: physics (and rendering, when asked for)
  double total = 0;
};

struct TrialResult {
  TrialRequest request;
  ManipulationProblem problem;
  PlanResult plan;
  PathValidation validation;    ///< MuJoCo's independent check of the plan
  bool executed = false;
  ExecutionReport execution;
  /// The plan was solved and its execution succeeded.
  bool success = false;
  /// One line: "success: picked ..." or "failure (reason): ...".
  std::string summary;
  TrialTimings timings;
  std::vector<std::string> key_frames;  ///< PNG files written
  int video_frames = 0;                 ///< frames in the MP4 (0: none)
  size_t replay_bytes = 0;              ///< size of the replay page written (0: none)
  ImageCheck image_check;               ///< checked when the request asked for it
};

/// The scene fields of a request as a SceneRequest, and back (the other fields unchanged).
SceneRequest TrialScene(const TrialRequest& request);
void SetTrialScene(TrialRequest& request, const SceneRequest& scene);

/// The manipulation problem of the request (scene, goals). Throws InputError for bad ids,
/// files or values, naming the field.
ManipulationProblem PrepareTrial(const TrialRequest& request);

/// Plans the problem with the request's planner (loading or building the roadmap JIST needs)
/// and checks the path with MuJoCo. Throws InputError for an unknown planner, a bad option,
/// or no termination (neither planning_time nor iterations).
PlanResult PlanTrial(const ManipulationProblem& problem, const TrialRequest& request, Rng& rng,
                     TrialTimings* timings = nullptr, PathValidation* validation = nullptr);

/// Executes a solved plan (renders when the request asks for it) and fills the result's
/// execution, success, summary, key frames and video fields.
void ExecuteTrial(TrialResult& result);

/// Everything: PrepareTrial, PlanTrial (rng seeded with request.seed), ExecuteTrial.
TrialResult RunTrial(const TrialRequest& request);

/// Every figure of the result as JSON (format "jist-trial/1"): the request, the plan's
/// figures (status, cost, times, history, counters, validation), the execution report (verdict,
/// failure, tracking errors, lift, slip, placement errors, clutter pushed, phases), the image
/// check when there is one ("image_check", ImageCheckJson), timings.
nlohmann::json TrialJson(const TrialResult& result);
/// Writes TrialJson; throws InputError when the file cannot be written.
void WriteTrialJson(const TrialResult& result, const std::string& path);

/// The scene's preset view (scene JSON "camera") as a renderer camera, as it is.
CameraSpec ScenePresetCameraSpec(const ManipulationProblem& problem);

/// The scene's default view as a renderer camera: the scene's preset, or, when the static
/// scene or the robot at its start hides the target from it (TargetHidden), that view
/// mirrored to the robot's side and turned toward the robot's approach until the target shows,
/// from 20 and then 40 degrees higher when the robot is in the way of every such view.
CameraSpec SceneCameraSpec(const ManipulationProblem& problem);

/// True when the first thing on the line from the camera to the target's centre, at the start
/// state, is the static scene or the robot (an object in front counts as seen: it is the
/// clutter the scene is about).
bool TargetHidden(const ManipulationProblem& problem, const CameraSpec& camera);

}  // namespace jist
