#include "testbed/recorder.h"

#include <cmath>
#include <cstdio>
#include <filesystem>

#include "common/check.h"
#include "render/image.h"

namespace jist {

Recorder::Recorder(const mjModel* m, RecorderSettings settings) : settings_(std::move(settings)) {
  if (settings_.video.empty() && settings_.frames_dir.empty()) {
    throw InputError("recorder: neither a video path nor a frames directory was given");
  }
  if (!(settings_.fps > 0 && settings_.fps <= 240)) {
    throw InputError(StrCat("recorder: fps ", settings_.fps, ": must be in (0, 240]"));
  }
  if (!settings_.frames_dir.empty()) {
    std::error_code error;
    std::filesystem::create_directories(settings_.frames_dir, error);
    if (error) {
      throw InputError(StrCat("frames directory '", settings_.frames_dir,
                              "': cannot be created (", error.message(), ")"));
    }
  }
  renderer_ = std::make_unique<Renderer>(m, settings_.width, settings_.height);
  renderer_->SetCamera(settings_.camera);
  if (!settings_.video.empty()) {
    const std::filesystem::path parent = std::filesystem::path(settings_.video).parent_path();
    if (!parent.empty()) {
      std::error_code error;
      std::filesystem::create_directories(parent, error);
    }
    video_ = std::make_unique<VideoWriter>(settings_.video, settings_.width, settings_.height,
                                           settings_.fps);
  }
}

Recorder::~Recorder() = default;

double Recorder::frame_interval() const { return video_ ? 1.0 / settings_.fps : 0.0; }

int Recorder::video_frames() const { return video_ ? video_->frames_written() : 0; }

void Recorder::Overlay(const std::string& phase, double time, const std::string& verdict) {
  std::vector<OverlayLine> lines = settings_.overlay;
  char t[32];
  std::snprintf(t, sizeof(t), "%.2f s", time);
  lines.push_back({"phase", phase});
  lines.push_back({"sim time", t});
  lines.push_back({"verdict", verdict});
  renderer_->SetOverlay(std::move(lines));
}

void Recorder::OnFrame(const mjModel*, mjData* d, double time, Phase phase) {
  if (!video_) return;
  Overlay(PhaseName(phase), time, verdict_);
  renderer_->Render(d, frame_);
  video_->AddFrame(frame_);
}

void Recorder::OnKeyFrame(const char* name, const mjModel*, mjData* d) {
  if (settings_.frames_dir.empty()) return;
  Overlay(name, d->time, verdict_);
  renderer_->Render(d, frame_);
  char file[64];
  std::snprintf(file, sizeof(file), "%02d_%s.png", key_index_++, name);
  const std::string path = (std::filesystem::path(settings_.frames_dir) / file).string();
  WritePng(frame_, path);
  key_frames_.push_back(path);
}

void Recorder::OnFinish(const ExecutionReport& report, const mjModel* m, mjData* d) {
  verdict_ = report.success ? "SUCCESS" : StrCat("FAILED (", FailureName(report.failure), ")");
  if (video_) {
    Overlay("done", d->time, verdict_);
    renderer_->Render(d, frame_);
    const int tail = static_cast<int>(std::lround(settings_.tail_seconds * settings_.fps));
    for (int i = 0; i < tail; ++i) video_->AddFrame(frame_);
  }
  OnKeyFrame("end", m, d);
}

void Recorder::Close() {
  if (video_) video_->Close();
}

ObserverList::ObserverList(std::vector<ExecutionObserver*> observers) {
  for (ExecutionObserver* o : observers) {
    if (o != nullptr) observers_.push_back(o);
  }
}

double ObserverList::frame_interval() const {
  for (const ExecutionObserver* o : observers_) {
    if (o->frame_interval() > 0) return o->frame_interval();
  }
  return 0;
}

void ObserverList::OnFrame(const mjModel* m, mjData* d, double time, Phase phase) {
  for (ExecutionObserver* o : observers_) o->OnFrame(m, d, time, phase);
}

void ObserverList::OnKeyFrame(const char* name, const mjModel* m, mjData* d) {
  for (ExecutionObserver* o : observers_) o->OnKeyFrame(name, m, d);
}

void ObserverList::OnControl(const mjModel* m, mjData* d, double time, Phase phase) {
  for (ExecutionObserver* o : observers_) o->OnControl(m, d, time, phase);
}

void ObserverList::OnFinish(const ExecutionReport& report, const mjModel* m, mjData* d) {
  for (ExecutionObserver* o : observers_) o->OnFinish(report, m, d);
}

}  // namespace jist
