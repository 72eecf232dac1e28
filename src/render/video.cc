#include "render/video.h"

#include <csignal>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <pthread.h>
#include <sys/wait.h>
#include <unistd.h>

#include "common/check.h"

namespace jist {
namespace {

// Quotes a string for /bin/sh.
std::string ShellQuote(const std::string& s) {
  std::string quoted = "'";
  for (char c : s) {
    if (c == '\'') {
      quoted += "'\\''";
    } else {
      quoted += c;
    }
  }
  return quoted + "'";
}

// While alive, a write to a pipe whose reader has exited fails with EPIPE on this thread
// instead of killing the process with SIGPIPE; a SIGPIPE raised meanwhile is discarded.
class SigpipeBlock {
 public:
  SigpipeBlock() {
    sigemptyset(&set_);
    sigaddset(&set_, SIGPIPE);
    sigset_t pending;
    sigpending(&pending);
    was_pending_ = sigismember(&pending, SIGPIPE) == 1;
    pthread_sigmask(SIG_BLOCK, &set_, &old_);
  }
  ~SigpipeBlock() {
    if (!was_pending_) {
      sigset_t pending;
      sigpending(&pending);
      if (sigismember(&pending, SIGPIPE) == 1) {
        const timespec zero = {0, 0};
        sigtimedwait(&set_, nullptr, &zero);
      }
    }
    pthread_sigmask(SIG_SETMASK, &old_, nullptr);
  }

 private:
  sigset_t set_, old_;
  bool was_pending_ = false;
};

}  // namespace

bool VideoWriter::FfmpegAvailable() {
  const char* path = std::getenv("PATH");
  std::stringstream dirs(path ? path : "/usr/bin:/bin");
  std::string dir;
  while (std::getline(dirs, dir, ':')) {
    const std::filesystem::path candidate =
        std::filesystem::path(dir.empty() ? std::string(".") : dir) / "ffmpeg";
    if (::access(candidate.c_str(), X_OK) == 0 && !std::filesystem::is_directory(candidate)) {
      return true;
    }
  }
  return false;
}

VideoWriter::VideoWriter(const std::string& path, int width, int height, double fps)
    : path_(path), width_(width), height_(height), fps_(fps) {
  // Stages: check the request, make a log file for ffmpeg's messages, start ffmpeg.
  if (width < 2 || height < 2) {
    throw InputError(StrCat("video size ", width, "x", height, ": needs at least 2x2 pixels"));
  }
  if (!(fps > 0 && fps <= 240)) {
    throw InputError(StrCat("video frame rate ", fps, ": must be in (0, 240] frames per second"));
  }
  if (!FfmpegAvailable()) {
    throw InputError(StrCat("cannot write video '", path,
                            "': the `ffmpeg` program is not on PATH (Debian: apt-get install "
                            "ffmpeg)"));
  }
  std::string log_template =
      (std::filesystem::temp_directory_path() / "jist_ffmpeg_XXXXXX").string();
  const int fd = ::mkstemp(log_template.data());
  if (fd < 0) throw InputError(StrCat("cannot create a temporary file: ", std::strerror(errno)));
  ::close(fd);
  log_path_ = log_template;
  // ffmpeg writes beside the destination; Close renames the finished video over it, so a run
  // that fails or stops midway leaves an earlier file at `path` as it was.
  partial_path_ = StrCat(path_, ".partial-", ::getpid());

  const std::string command =
      StrCat("ffmpeg -hide_banner -loglevel error -y -f rawvideo -pix_fmt rgb24 -s ",
             video_width(), "x", video_height(), " -r ", fps_,
             " -i - -c:v libx264 -pix_fmt yuv420p -crf 23 -f mp4 ", ShellQuote(partial_path_),
             " 2>", ShellQuote(log_path_));
  pipe_ = ::popen(command.c_str(), "w");
  if (pipe_ == nullptr) {
    std::filesystem::remove(log_path_);
    throw InputError(StrCat("cannot start ffmpeg for '", path_, "': ", std::strerror(errno)));
  }
}

VideoWriter::~VideoWriter() {
  if (pipe_ == nullptr) return;
  // Not closed: the video was abandoned (an error unwinding the run); it is not kept.
  {
    SigpipeBlock block;
    ::pclose(pipe_);
  }
  std::error_code ignored;
  std::filesystem::remove(partial_path_, ignored);
  std::filesystem::remove(log_path_, ignored);
}

void VideoWriter::AddFrame(const Image& frame) {
  JIST_DEMAND(pipe_ != nullptr, "AddFrame after Close on '", path_, "'");
  JIST_DEMAND(frame.width == width_ && frame.height == height_, "frame of ", frame.width, "x",
              frame.height, " for a ", width_, "x", height_, " video");
  SigpipeBlock block;
  const size_t row_bytes = 3 * static_cast<size_t>(video_width());
  bool ok = true;
  if (video_width() == width_) {
    const size_t bytes = row_bytes * video_height();
    ok = std::fwrite(frame.rgb.data(), 1, bytes, pipe_) == bytes;
  } else {
    for (int y = 0; y < video_height() && ok; ++y) {
      ok = std::fwrite(frame.pixel(0, y), 1, row_bytes, pipe_) == row_bytes;
    }
  }
  if (!ok) {
    const std::string messages = FfmpegMessages();
    ::pclose(pipe_);
    pipe_ = nullptr;
    std::error_code ignored;
    std::filesystem::remove(log_path_, ignored);
    std::filesystem::remove(partial_path_, ignored);
    throw InputError(StrCat("ffmpeg stopped reading frames for '", path_, "' after ", frames_,
                            " frames", messages.empty() ? "" : ": ", messages));
  }
  ++frames_;
}

void VideoWriter::Close() {
  if (pipe_ == nullptr) return;
  int status;
  {
    SigpipeBlock block;
    status = ::pclose(pipe_);
  }
  pipe_ = nullptr;
  const std::string messages = FfmpegMessages();
  std::error_code ignored;
  std::filesystem::remove(log_path_, ignored);
  if (status == -1 || !WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    std::filesystem::remove(partial_path_, ignored);
    throw InputError(StrCat("ffmpeg failed writing '", path_, "' (",
                            WIFEXITED(status) ? StrCat("exit status ", WEXITSTATUS(status))
                                              : std::string("killed"),
                            ")", messages.empty() ? "" : ": ", messages));
  }
  std::error_code ec;
  std::filesystem::rename(partial_path_, path_, ec);
  if (ec) {
    std::filesystem::remove(partial_path_, ignored);
    throw InputError(StrCat("cannot write video '", path_, "': ", ec.message()));
  }
}

std::string VideoWriter::FfmpegMessages() const {
  std::ifstream log(log_path_);
  std::string text((std::istreambuf_iterator<char>(log)), std::istreambuf_iterator<char>());
  while (!text.empty() && (text.back() == '\n' || text.back() == ' ')) text.pop_back();
  if (text.size() > 2000) text = "..." + text.substr(text.size() - 2000);
  return text;
}

}  // namespace jist
