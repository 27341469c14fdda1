#pragma once
// Seeded random numbers. Every stochastic part of nidplan takes one of these, so the same seed
// gives the same result on every machine: the distributions below are written out here rather
// than taken from <random>, whose distributions differ between standard libraries.

#include <cstdint>
#include <random>
#include <vector>

namespace nidplan::util {

class Rng {
 public:
  explicit Rng(std::uint64_t seed = 1234) : engine_(seed) {}

  void seed(std::uint64_t s) { engine_.seed(s); }
  std::uint64_t next() { return engine_(); }

  /// Uniform in [0, 1), 53 random bits.
  double uniform() { return static_cast<double>(engine_() >> 11) * 0x1.0p-53; }
  double uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }
  /// Uniform integer in [0, n); n > 0; unbiased.
  std::uint64_t below(std::uint64_t n);
  /// Standard normal, by the polar Box-Muller method.
  double normal();
  /// Index drawn with probability weights[i] / sum(weights); weights >= 0, sum > 0.
  std::size_t categorical(const std::vector<double>& weights);

  /// A seed for an independent stream, derived from this seed and a stream number
  /// (SplitMix64 mixing); lets parallel work stay reproducible.
  static std::uint64_t derive(std::uint64_t seed, std::uint64_t stream);

 private:
  std::mt19937_64 engine_;
  bool has_spare_ = false;
  double spare_ = 0.0;
};

}  // namespace nidplan::util
