#pragma once

#include <cstdint>
#include <random>

namespace eiha::core {

/// The engine's seeded random generator. Draws are derived from
/// std::mt19937_64 bits by fixed arithmetic (not by std:: distributions, whose
/// algorithms differ between standard libraries), so a seed gives the same
/// sequence everywhere.
class Random {
 public:
  explicit Random(uint64_t seed = 1) : engine_(seed) {}

  void seed(uint64_t seed) { engine_.seed(seed); }
  /// Uniform in [0, 1) with 53 random bits.
  double uniform() { return static_cast<double>(engine_() >> 11) * 0x1.0p-53; }
  /// Uniform in [lo, hi).
  double uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }
  /// Uniform integer in [0, n), n > 0 (rejection sampling, no modulo bias).
  uint64_t below(uint64_t n) {
    const uint64_t limit = UINT64_MAX - UINT64_MAX % n;
    uint64_t r;
    do r = engine_(); while (r >= limit);
    return r % n;
  }
  /// Normal(mean, sd) by Box-Muller on uniform().
  double normal(double mean, double sd);
  /// True with probability p.
  bool chance(double p) { return uniform() < p; }
  /// A new independent generator seeded from this one (for sub-modules).
  Random split() { return Random(engine_() ^ 0x9E3779B97F4A7C15ull); }

 private:
  std::mt19937_64 engine_;
  bool hasSpare_ = false;
  double spare_ = 0.0;
};

/// Derives the seed of stream `stream` (e.g. trial index) from a master seed (SplitMix64).
uint64_t deriveSeed(uint64_t master, uint64_t stream);

}  // namespace eiha::core
