// A replay of an execution as one self-contained HTML page: the scene's visible geometry, every
// moving body's pose at a fixed rate of simulated time, the phases, the key moments, the planned
// TCP path, the goal poses and the verdict, played in 3-D by three.js bundled into the page
// (replay/player.js). The page opens offline and makes no request.
//
//   ReplayRecorder replay(problem, plan.path, plan.goal_index, settings);
//   Execute(problem, plan.path, plan.goal_index, {}, &replay);
//   replay.Write("run.html", TrialJson(result));
//
// An ExecutionObserver, like the Recorder: the simulator knows nothing of it.
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "manipulation/problem.h"
#include "render/camera.h"
#include "sim/executor.h"

namespace jist {

struct ReplaySettings {
  double fps = 30;      ///< poses recorded per second of simulated time
  /// The page's first view (the renders' view): a free camera, or a camera of the model, taken
  /// at its start pose and turned level (the orbiting page keeps the world's z up).
  CameraSpec camera;
  std::string title;    ///< first line of the page's panel
};

/// What a body is in the replay, so the page can show one kind alone ("robot": the robot and
/// its end effector, everything under the body robot_base; "target"; "object": the clutter;
/// "scene": everything else, static or not).
std::string ReplayBodyRole(const ManipulationProblem& problem, int body);

class ReplayRecorder : public ExecutionObserver {
 public:
  /// Takes the geometry from the problem's model and the planned TCP path from the path (a
  /// joint-space polyline, drawn through its forward kinematics). Throws InputError for an fps
  /// outside (0, 240] or a camera the model does not have.
  ReplayRecorder(const ManipulationProblem& problem, const std::vector<VecX>& path,
                 int goal_index, ReplaySettings settings);

  double frame_interval() const override { return 1.0 / settings_.fps; }
  void OnFrame(const mjModel* m, mjData* d, double time, Phase phase) override;
  void OnKeyFrame(const char* name, const mjModel* m, mjData* d) override;
  void OnFinish(const ExecutionReport& report, const mjModel* m, mjData* d) override;

  /// The replay document (format "jist-replay/1"): geometry, motion, phases, key moments,
  /// plan, verdict. `trial` is the run's TrialJson: its summary and verdict fields, and its
  /// `image_check` when present, are shown. Numbers keep 5 significant digits.
  nlohmann::json Document(const nlohmann::json& trial) const;
  /// The page: the player template with Document(trial) in it.
  std::string Html(const nlohmann::json& trial) const;
  /// Writes Html(trial) to `path` (replacing a file only once complete); returns its size in
  /// bytes. Throws InputError naming the path when it cannot be written.
  size_t Write(const std::string& path, const nlohmann::json& trial) const;

  int frames() const { return static_cast<int>(times_.size()); }

 private:
  void Sample(const mjData* d);

  ReplaySettings settings_;
  nlohmann::json geometry_;            // bodies, geoms, meshes, lights, sky
  std::vector<int> moving_;            // replay body indices whose pose changes
  std::vector<int> moving_model_;      // their model body ids
  std::vector<int> listed_model_;      // model body id per replay body
  int tcp_site_ = -1;
  std::vector<double> times_;
  std::vector<double> poses_;          // per sample, 7 per moving body: x y z qw qx qy qz
  std::vector<double> tcp_;            // per sample, the TCP's position
  std::vector<std::pair<std::string, double>> keys_;
  std::vector<double> tcp_path_;       // the planned path's TCP curve, 3 per point
  nlohmann::json goals_;
  int goal_index_ = -1;
  std::vector<PhaseSpan> phases_;
  bool static_poses_done_ = false;
};

}  // namespace jist
