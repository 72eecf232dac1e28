// When a planner must stop: a deadline, an iteration cap and a cancel flag, whichever comes
// first. Tests use iteration caps (deterministic); users and benchmarks use deadlines.
#pragma once

#include <atomic>
#include <chrono>
#include <cstdint>
#include <limits>

namespace jist {

class Termination {
 public:
  using Clock = std::chrono::steady_clock;

  /// No limit at all (combine with the setters below).
  Termination() : start_(Clock::now()) {}

  /// Stop after `seconds` of wall time from now.
  static Termination After(double seconds) {
    Termination t;
    t.SetTimeLimit(seconds);
    return t;
  }
  /// Stop after `iterations` planner iterations.
  static Termination AfterIterations(uint64_t iterations) {
    Termination t;
    t.max_iterations_ = iterations;
    return t;
  }

  /// A budget beyond what the clock can count (about 292 years, or infinite) plans as long as
  /// asked: it becomes a deadline of a billion seconds instead of overflowing.
  void SetTimeLimit(double seconds) {
    const double kLongest = 1e9;
    if (!(seconds < kLongest)) seconds = kLongest;
    deadline_ = start_ + std::chrono::duration_cast<Clock::duration>(
                             std::chrono::duration<double>(seconds));
    has_deadline_ = true;
  }
  void SetIterationLimit(uint64_t iterations) { max_iterations_ = iterations; }
  /// The planner stops soon after *flag becomes true (from any thread).
  void SetCancelFlag(const std::atomic<bool>* flag) { cancel_ = flag; }
  /// Done() stores the iteration it is asked about in *counter, so another thread can follow
  /// the planner's progress.
  void SetProgressCounter(std::atomic<uint64_t>* counter) { progress_ = counter; }
  /// Anytime planners stop at their first solution instead of improving it.
  void SetStopAtFirstSolution(bool stop = true) { stop_at_first_ = stop; }
  bool stop_at_first_solution() const { return stop_at_first_; }

  bool TimeUp() const { return has_deadline_ && Clock::now() >= deadline_; }
  bool IterationsUp(uint64_t iteration) const { return iteration >= max_iterations_; }
  bool Cancelled() const { return cancel_ != nullptr && cancel_->load(std::memory_order_relaxed); }
  bool Done(uint64_t iteration) const {
    if (progress_ != nullptr) progress_->store(iteration, std::memory_order_relaxed);
    return IterationsUp(iteration) || Cancelled() || TimeUp();
  }
  /// Seconds since this termination was created (the planner's clock for its history).
  double Elapsed() const {
    return std::chrono::duration<double>(Clock::now() - start_).count();
  }
  uint64_t max_iterations() const { return max_iterations_; }
  bool has_deadline() const { return has_deadline_; }

 private:
  Clock::time_point start_;
  Clock::time_point deadline_{};
  bool has_deadline_ = false;
  uint64_t max_iterations_ = std::numeric_limits<uint64_t>::max();
  const std::atomic<bool>* cancel_ = nullptr;
  std::atomic<uint64_t>* progress_ = nullptr;
  bool stop_at_first_ = false;
};

}  // namespace jist
