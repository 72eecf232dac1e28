// Renders an execution: an MP4 of the whole run at a fixed frame rate (simulated time) with a
// small overlay, and PNGs of its key moments. An ExecutionObserver, so the simulator never
// renders and a run that asks for no images never creates an OpenGL context.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "render/renderer.h"
#include "render/video.h"
#include "sim/executor.h"

namespace jist {

struct RecorderSettings {
  std::string video;       ///< MP4 path; empty: no video
  std::string frames_dir;  ///< key-frame PNG directory; empty: none
  int width = 640, height = 480;
  double fps = 30;
  CameraSpec camera;
  /// Fixed overlay lines (robot, planner, planning time, cost); the phase, the simulated time
  /// and the verdict are added by the recorder.
  std::vector<OverlayLine> overlay;
  double tail_seconds = 1.0;  ///< still frames of the final state with the verdict
};

class Recorder : public ExecutionObserver {
 public:
  /// Creates the renderer (and starts ffmpeg for a video). Throws InputError for a bad size,
  /// camera or output, std::runtime_error when OSMesa fails.
  Recorder(const mjModel* m, RecorderSettings settings);
  ~Recorder() override;

  double frame_interval() const override;
  void OnFrame(const mjModel* m, mjData* d, double time, Phase phase) override;
  void OnKeyFrame(const char* name, const mjModel* m, mjData* d) override;
  void OnFinish(const ExecutionReport& report, const mjModel* m, mjData* d) override;

  /// Closes the video (throws InputError with ffmpeg's messages on failure).
  void Close();

  const std::vector<std::string>& key_frames() const { return key_frames_; }
  int video_frames() const;

 private:
  void Overlay(const std::string& phase, double time, const std::string& verdict);

  RecorderSettings settings_;
  std::unique_ptr<Renderer> renderer_;
  std::unique_ptr<VideoWriter> video_;
  Image frame_;
  std::string verdict_ = "-";
  std::vector<std::string> key_frames_;
  int key_index_ = 0;
};

/// Forwards every callback to each observer in turn (the frame interval of the first one that
/// asks for frames; observers must agree on it).
class ObserverList : public ExecutionObserver {
 public:
  explicit ObserverList(std::vector<ExecutionObserver*> observers);
  double frame_interval() const override;
  void OnFrame(const mjModel* m, mjData* d, double time, Phase phase) override;
  void OnKeyFrame(const char* name, const mjModel* m, mjData* d) override;
  void OnControl(const mjModel* m, mjData* d, double time, Phase phase) override;
  void OnFinish(const ExecutionReport& report, const mjModel* m, mjData* d) override;

 private:
  std::vector<ExecutionObserver*> observers_;
};

}  // namespace jist
