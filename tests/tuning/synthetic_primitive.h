#pragma once
// A stand-in for "run the primitive on scenario k" in the tuning run's tests: the grasp centre
// ends at distance |y - target_k| / 10 from the object, plus seeded noise up to `noise`;
// success within 0.05. Searched in the box [-3, 9]^3 of log10(alpha).

#include <Eigen/Dense>
#include <cmath>
#include <cstdint>
#include <vector>

#include "nidplan/tuning/measures.h"
#include "nidplan/tuning/tuning_run.h"
#include "nidplan/util/random.h"

namespace nidplan::tuning::testing {

inline Measures syntheticRun(const Eigen::VectorXd& y, std::size_t k, std::uint64_t seed,
                             double noise) {
  Eigen::VectorXd target(3);
  target << 1.0 + 0.2 * static_cast<double>(k), 2.0, -0.5;
  util::Rng rng(seed);
  Measures m;
  m.d = (y - target).norm() / 10.0 + noise * rng.uniform();
  m.c = 0.3 + 0.1 * rng.uniform();
  m.l = 20.0;
  m.i = 10.0;
  m.s = m.d < 0.05 ? 1.0 : 0.0;
  return m;
}

/// n scenario runs with random measures, each succeeding or not: for the objectives' lower bounds.
inline std::vector<Measures> randomRuns(util::Rng& rng, std::size_t n) {
  std::vector<Measures> runs(n);
  for (Measures& m : runs) {
    m.d = 0.2 * rng.uniform();
    m.c = 2.0 * rng.uniform();
    m.m = 0.2 * rng.uniform();
    m.l = 20.0 * rng.uniform();
    m.i = 100.0 * rng.uniform();
    m.g = std::floor(1000.0 * rng.uniform());
    m.s = rng.uniform() < 0.5 ? 1.0 : 0.0;
  }
  return runs;
}

inline SearchBox syntheticBox() {
  return {Eigen::VectorXd::Constant(3, -3.0), Eigen::VectorXd::Constant(3, 9.0)};
}

}  // namespace nidplan::tuning::testing
