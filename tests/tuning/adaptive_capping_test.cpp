// Adaptive capping in the tuning run: skipping a candidate's last scenarios once they cannot
// make it the parent (CMA-ES) or the best (Monte Carlo) changes nothing but the number of runs,
// and gamma's lower bound from the runs made so far is a bound.

#include <gtest/gtest.h>
#include <unistd.h>

#include <atomic>
#include <cstdio>
#include <fstream>
#include <sstream>

#include "nidplan/tuning/gamma.h"
#include "nidplan/tuning/tuning_run.h"
#include "nidplan/util/random.h"
#include "synthetic_primitive.h"

using namespace nidplan;
using namespace nidplan::tuning;

namespace {

// Scenario k is reached from a y of its own; far from it the distance and the collisions grow,
// so a candidate that misses the first scenarios badly cannot be good on average.
Measures sixScenarios(const Eigen::VectorXd& y, std::size_t k, std::uint64_t seed) {
  Eigen::VectorXd target(3);
  target << 1.0 + 0.3 * static_cast<double>(k), 2.0 - 0.1 * static_cast<double>(k), -0.5;
  util::Rng rng(seed);
  Measures m;
  m.d = (y - target).norm() / 20.0 + 0.002 * rng.uniform();
  m.c = 0.2 + 0.05 * (y - target).squaredNorm() * rng.uniform();
  m.l = 10.0 + 5.0 * rng.uniform();
  m.i = 5.0 + static_cast<double>(k);
  m.g = m.d < 0.05 ? 1000.0 : 300.0;
  m.s = m.d < 0.05 && m.c < 1.0 ? 1.0 : 0.0;
  // a diverged plan in one corner of the box, on the last scenario only: without capping its
  // gamma is NaN, with capping it may be cut off before; both must count it as the worst value
  if (k == 5 && y[0] > 6.0)
    m.l = NAN;
  return m;
}

bool sameMeasures(const Measures& a, const Measures& b) {
  return a.d == b.d && a.c == b.c && a.m == b.m && a.l == b.l && a.i == b.i && a.g == b.g &&
         a.s == b.s;
}

TuningSettings settings(OptimizerKind kind, std::size_t threads, bool capping) {
  TuningSettings s;
  s.optimizer = kind;
  s.lambda = 12;
  s.evaluations = 241;
  s.restarts = 2;
  s.scenarios = 6;
  s.seed = 5;
  s.grasp = true;
  s.threads = threads;
  s.capping = capping;
  return s;
}

SearchBox box() {
  return {Eigen::VectorXd::Constant(3, -3.0), Eigen::VectorXd::Constant(3, 9.0)};
}

std::string readAll(const std::string& path) {
  std::stringstream text;
  text << std::ifstream(path).rdbuf();
  return text.str();
}

}  // namespace

TEST(AdaptiveCapping, SameRunWithFewerScenarioRuns) {
  for (const OptimizerKind kind : {OptimizerKind::Cma, OptimizerKind::MonteCarlo}) {
    SCOPED_TRACE(kind == OptimizerKind::Cma ? "cma" : "mc");
    std::atomic<std::size_t> calls{0};
    auto counted = [&calls](const Eigen::VectorXd& y, std::size_t k, std::uint64_t seed) {
      ++calls;
      return sixScenarios(y, k, seed);
    };
    TuningSettings all = settings(kind, 1, false);
    const TuningResult every = tune(counted, box(), all);
    EXPECT_EQ(every.scenario_runs, 241u * 2u * 6u);
    EXPECT_EQ(calls.load(), every.scenario_runs);
    for (const std::size_t threads : {1u, 2u}) {
      calls = 0;
      TuningSettings s = settings(kind, threads, true);
      // a checkpoint in the middle of the second restart holds the whole search state
      s.checkpoint = ::testing::TempDir() + "nidplan-capping-" + std::to_string(::getpid());
      all.checkpoint = s.checkpoint + "-all";
      s.stop_after_generations = all.stop_after_generations = 27;
      tune(sixScenarios, box(), all);
      tune(sixScenarios, box(), s);
      EXPECT_EQ(readAll(s.checkpoint), readAll(all.checkpoint));
      // and a capped run resumed from there ends as the run with every scenario
      s.stop_after_generations = all.stop_after_generations = 0;
      const TuningResult resumed = tune(sixScenarios, box(), s, true);
      EXPECT_EQ(logCsv(resumed), logCsv(every));
      EXPECT_EQ(resumed.best().y, every.best().y);
      std::remove(s.checkpoint.c_str());
      std::remove(all.checkpoint.c_str());
      all.checkpoint.clear();
      s.checkpoint.clear();

      const TuningResult capped = tune(counted, box(), s);
      EXPECT_EQ(logCsv(capped), logCsv(every));
      ASSERT_EQ(capped.restarts.size(), every.restarts.size());
      for (std::size_t r = 0; r < capped.restarts.size(); ++r) {
        EXPECT_EQ(capped.restarts[r].y, every.restarts[r].y);
        EXPECT_EQ(capped.restarts[r].gamma, every.restarts[r].gamma);
        EXPECT_TRUE(sameMeasures(capped.restarts[r].measures, every.restarts[r].measures));
      }
      EXPECT_EQ(calls.load(), capped.scenario_runs);
      // the search here moves towards the scenarios' targets, so most candidates are worse
      // than the parent and many of them provably so after a few scenarios
      EXPECT_LT(capped.scenario_runs, every.scenario_runs * 3 / 4);
    }
  }
}

TEST(AdaptiveCapping, LowerBoundKnownValue) {
  // one of two runs known: d = 0.1 sums to a mean of at least 0.05 = theta_d, so f2 >= 1; the
  // other run may succeed, s <= 0.5, f1 >= 10 (1 - 0.5 + 0.2) = 7
  Measures partial;
  partial.d = 0.1;
  Thresholds t;
  t.d = 0.05;
  EXPECT_DOUBLE_EQ(gammaLowerBound(partial, 1, 2, t), 7.0);
  // all runs known: gamma without the grasp term
  Measures whole;
  whole.d = 0.02;
  whole.c = 0.5;
  whole.l = 7.0;
  whole.i = 11.0;
  whole.s = 1.0;
  Measures mean = whole;
  mean.d /= 2;
  mean.c /= 2;
  mean.l /= 2;
  mean.i /= 2;
  mean.s /= 2;
  EXPECT_EQ(gammaLowerBound(whole, 2, 2, t), gamma(mean, t, false));
}

TEST(AdaptiveCapping, LowerBoundNeverExceedsTheWholeGamma) {
  util::Rng rng(3);
  Thresholds t;
  for (int trial = 0; trial < 500; ++trial) {
    const std::size_t n = 1 + static_cast<std::size_t>(rng.uniform() * 6.0);
    const std::vector<Measures> runs = nidplan::tuning::testing::randomRuns(rng, n);
    // against gamma without the grasp term, so no slack hides a bound above it
    const double whole = gamma(tuning::mean(runs), t, false);
    Measures partial;
    for (std::size_t done = 1; done <= n; ++done) {
      add(partial, runs[done - 1]);
      EXPECT_LE(gammaLowerBound(partial, done, n, t), whole) << "trial " << trial;
    }
    EXPECT_EQ(gammaLowerBound(partial, n, n, t), whole) << "trial " << trial;
  }
}
