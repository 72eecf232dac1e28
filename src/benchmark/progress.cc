#include "benchmark/progress.h"

#include <unistd.h>

#include <cmath>

#include "common/check.h"

namespace jist::bench {

std::string FormatDuration(double s) {
  if (!std::isfinite(s) || s < 0) return "?";
  const long total = std::lround(s);
  char buf[32];
  if (total < 60) {
    std::snprintf(buf, sizeof(buf), "%lds", total);
  } else if (total < 3600) {
    std::snprintf(buf, sizeof(buf), "%ldm%02lds", total / 60, total % 60);
  } else {
    std::snprintf(buf, sizeof(buf), "%ldh%02ldm", total / 3600, (total % 3600) / 60);
  }
  return buf;
}

ProgressLine::ProgressLine(int total, bool enabled, std::FILE* out, double interval)
    : total_(total),
      enabled_(enabled),
      tty_(enabled && isatty(fileno(out))),
      out_(out),
      interval_(interval),
      start_(std::chrono::steady_clock::now()),
      last_print_(start_) {}

std::string ProgressLine::Text(int done, int total, double elapsed) {
  std::string text = StrCat("bench: ", done, "/", total, " trials (",
                            total > 0 ? 100 * done / total : 100, "%), ",
                            FormatDuration(elapsed), " elapsed");
  if (done > 0 && done < total) {
    text += ", ETA " + FormatDuration(elapsed / done * (total - done));
  }
  return text;
}

void ProgressLine::Update(int done) {
  if (!enabled_ || done == last_done_) return;
  const auto now = std::chrono::steady_clock::now();
  const double since = std::chrono::duration<double>(now - last_print_).count();
  if (!tty_ && since < interval_ && last_done_ >= 0) return;
  last_done_ = done;
  last_print_ = now;
  const double elapsed = std::chrono::duration<double>(now - start_).count();
  const std::string text = Text(done, total_, elapsed);
  if (tty_) {
    std::fprintf(out_, "\r%-78s", text.c_str());
  } else {
    std::fprintf(out_, "%s\n", text.c_str());
  }
  std::fflush(out_);
}

void ProgressLine::Finish(int done) {
  if (!enabled_) return;
  const double elapsed =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  const std::string text = Text(done, total_, elapsed);
  std::fprintf(out_, tty_ ? "\r%-78s\n" : "%s\n", text.c_str());
  std::fflush(out_);
}

}  // namespace jist::bench
