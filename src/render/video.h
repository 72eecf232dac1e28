// MP4 video files: raw RGB frames piped to the `ffmpeg` program (H.264, yuv420p).
#pragma once

#include <cstdio>
#include <string>

#include "render/image.h"

namespace jist {

/// Writes frames of one size to an MP4 file through an `ffmpeg` child process:
///   ffmpeg -y -f rawvideo -pix_fmt rgb24 -s WxH -r FPS -i - -c:v libx264 -pix_fmt yuv420p
///          -crf 23 -f mp4 PATH.partial-PID    (renamed to PATH by Close)
/// yuv420p needs an even width and height, so an odd last column or row of every frame is
/// dropped (the video is width & ~1 by height & ~1). Nothing is started until a VideoWriter
/// is constructed. Not thread-safe; use from one thread.
class VideoWriter {
 public:
  /// Starts ffmpeg. Throws InputError when `ffmpeg` is not on PATH, for a size below 2x2 or a
  /// frame rate outside (0, 240], and when the process cannot be started.
  VideoWriter(const std::string& path, int width, int height, double fps = 30);
  /// A video not closed is abandoned: ffmpeg is stopped and its partial file removed, and a
  /// file that was at the path before is left as it was.
  ~VideoWriter();
  VideoWriter(const VideoWriter&) = delete;
  VideoWriter& operator=(const VideoWriter&) = delete;

  /// Appends one frame; it must be width x height (the constructor's size). Throws
  /// InputError when ffmpeg has stopped reading (its messages are included).
  void AddFrame(const Image& frame);
  /// Ends the stream, waits for ffmpeg and renames the finished video (written beside the
  /// path) over the path. Throws InputError with ffmpeg's messages when it failed (e.g. the
  /// folder cannot be written). Calling it again does nothing.
  void Close();

  int frames_written() const { return frames_; }
  int video_width() const { return width_ & ~1; }
  int video_height() const { return height_ & ~1; }
  const std::string& path() const { return path_; }

  /// True when an executable `ffmpeg` is on PATH.
  static bool FfmpegAvailable();

 private:
  std::string FfmpegMessages() const;

  std::string path_, partial_path_, log_path_;
  int width_, height_;
  double fps_;
  std::FILE* pipe_ = nullptr;
  int frames_ = 0;
  std::string row_buffer_;  // an even-sized copy of a frame when the width is odd
};

}  // namespace jist
