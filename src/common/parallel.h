// A parallel loop over [0, n) on `threads` threads (0: all cores), in contiguous chunks. The
// body receives (begin, end, thread index) so each thread can keep its own workspace. Results
// must not depend on the thread count: write to per-index slots, draw randomness per index.
#pragma once

#include <algorithm>
#include <exception>
#include <functional>
#include <thread>
#include <vector>

namespace jist {

inline int ThreadCount(int requested) {
  if (requested > 0) return requested;
  return std::max(1u, std::thread::hardware_concurrency());
}

inline void ParallelFor(int n, int threads, const std::function<void(int, int, int)>& body) {
  threads = std::min(ThreadCount(threads), std::max(1, n));
  if (threads <= 1) {
    body(0, n, 0);
    return;
  }
  std::vector<std::thread> pool;
  std::vector<std::exception_ptr> errors(threads);
  const int chunk = (n + threads - 1) / threads;
  for (int t = 0; t < threads; ++t) {
    pool.emplace_back([&, t] {
      try {
        body(std::min(n, t * chunk), std::min(n, (t + 1) * chunk), t);
      } catch (...) {
        errors[t] = std::current_exception();
      }
    });
  }
  for (auto& thread : pool) thread.join();
  for (const auto& e : errors) {
    if (e) std::rethrow_exception(e);
  }
}

}  // namespace jist
