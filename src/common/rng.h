// The one source of randomness. Every random choice in the library draws from an Rng passed in
// by the caller, so the same seed gives the same result on every run and every machine (the
// generator and the distributions are implemented here, not taken from <random>, whose
// distributions differ between standard libraries).
#pragma once

#include <cstdint>

namespace jist {

/// xoshiro256** seeded through splitmix64.
class Rng {
 public:
  explicit Rng(uint64_t seed);

  /// Next raw 64-bit value.
  uint64_t Next();
  /// Uniform in [0, 1).
  double Uniform01();
  /// Uniform in [lo, hi).
  double Uniform(double lo, double hi) { return lo + (hi - lo) * Uniform01(); }
  /// Uniform integer in [0, n); requires n > 0.
  uint64_t UniformIndex(uint64_t n);
  /// Standard normal (Box–Muller, no cached second value so the stream stays simple).
  double Normal();
  /// True with probability p.
  bool Bernoulli(double p) { return Uniform01() < p; }
  /// An independent generator derived from this one's seed and a stream index, e.g. one per
  /// thread or per trial. Does not advance this generator.
  Rng Stream(uint64_t index) const;

  uint64_t seed() const { return seed_; }

 private:
  uint64_t seed_;
  uint64_t s_[4];
};

}  // namespace jist
