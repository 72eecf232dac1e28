// The progress line of a long run on stderr: "bench: 12/40 trials (30%), 1m02s elapsed, ETA
// 2m25s". On a terminal the line is redrawn in place; into a file (a Slurm log) a line is
// written at most every `interval` seconds and at the end.
#pragma once

#include <chrono>
#include <cstdio>
#include <string>

namespace jist::bench {

/// "45s", "3m07s", "2h05m".
std::string FormatDuration(double seconds);

class ProgressLine {
 public:
  ProgressLine(int total, bool enabled, std::FILE* out = stderr, double interval = 10);
  /// Reports `done` of the total finished (call from one thread).
  void Update(int done);
  /// The last line, with the total time.
  void Finish(int done);

  /// The text of the line for `done` after `elapsed` seconds (no I/O; for tests).
  static std::string Text(int done, int total, double elapsed);

 private:
  int total_;
  bool enabled_, tty_;
  std::FILE* out_;
  double interval_;
  int last_done_ = -1;
  std::chrono::steady_clock::time_point start_, last_print_;
};

}  // namespace jist::bench
