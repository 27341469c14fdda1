// The objectives the tuner minimises: success-first orders by the success rate where gamma
// lets a lower one win, breaks ties by gamma, bounds itself from below for adaptive capping,
// and a checkpoint of one objective does not resume under the other.

#include "nidplan/tuning/objective.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "nidplan/tuning/tuning_run.h"
#include "nidplan/util/error.h"
#include "nidplan/util/random.h"
#include "synthetic_primitive.h"

using namespace nidplan;
using namespace nidplan::tuning;

namespace {

// A candidate that succeeds but moves far, and one that fails more but moves little.
Measures farButSuccessful() {
  Measures m;
  m.s = 0.8;
  m.d = 0.02;
  m.l = 120.0;
  m.i = 40.0;
  return m;
}
Measures shortButFailing() {
  Measures m = farButSuccessful();
  m.s = 0.75;
  m.l = 30.0;
  m.i = 10.0;
  return m;
}

// Scenario k of four succeeds once y[0] > 2 + k / 2, so a larger y[0] solves more of them, but
// the path is 10^(y[0] - 2) long: gamma is least where nothing succeeds and the path is short,
// success-first where all succeed (y[0] just above 3.5). y[1] moves the final distance.
Measures lengthForSuccess(const Eigen::VectorXd& y, std::size_t k, std::uint64_t) {
  Measures m;
  m.s = y[0] > 2.0 + 0.5 * static_cast<double>(k) ? 1.0 : 0.0;
  m.l = std::pow(10.0, y[0] - 2.0);
  m.d = 0.01 + std::fabs(y[1] - 1.0) / 100.0;
  return m;
}

TuningSettings fourScenarios(Objective objective) {
  TuningSettings s;
  s.lambda = 10;
  s.evaluations = 201;
  s.restarts = 2;
  s.scenarios = 4;
  s.seed = 5;
  s.objective = objective;
  return s;
}

SearchBox box2() {
  return {Eigen::VectorXd::Constant(2, -3.0), Eigen::VectorXd::Constant(2, 9.0)};
}

}  // namespace

TEST(Objective, SuccessFirstPrefersTheHigherSuccessRateWhereGammaDoesNot) {
  const Thresholds t;
  const Measures a = farButSuccessful(), b = shortButFailing();
  // the premise: gamma ranks the lower success rate first
  ASSERT_GT(gamma(a, t, false), gamma(b, t, false));
  EXPECT_EQ(objectiveValue(Objective::Gamma, a, t, false), gamma(a, t, false));
  EXPECT_LT(objectiveValue(Objective::SuccessFirst, a, t, false),
            objectiveValue(Objective::SuccessFirst, b, t, false));
}

TEST(Objective, SuccessFirstBreaksTiesByGamma) {
  const Thresholds t;
  Measures longer = farButSuccessful(), shorter = farButSuccessful();
  shorter.l = 60.0;
  ASSERT_LT(gamma(shorter, t, true), gamma(longer, t, true));
  EXPECT_LT(objectiveValue(Objective::SuccessFirst, shorter, t, true),
            objectiveValue(Objective::SuccessFirst, longer, t, true));
  // the tie term is below the weight, so it never reaches a success rate's step of 1 / 1000
  const double v = objectiveValue(Objective::SuccessFirst, longer, t, true);
  EXPECT_GT(v, 1.0 - longer.s);
  EXPECT_LT(v, 1.0 - longer.s + kSuccessFirstTieWeight);
  Measures perfect;
  perfect.s = 1.0;
  EXPECT_EQ(objectiveValue(Objective::SuccessFirst, perfect, t, false), 0.0);
}

TEST(Objective, SuccessFirstOutweighsAnyPathDifferenceBetweenOneMoreSuccessIn1000Runs) {
  const Thresholds t;
  Measures worse_path = farButSuccessful(), better_path = farButSuccessful();
  worse_path.l = 1e12;  // gamma near infinity
  worse_path.s = 0.801;
  better_path.l = 0.0;
  better_path.i = 0.0;
  better_path.d = 0.0;
  EXPECT_LT(objectiveValue(Objective::SuccessFirst, worse_path, t, false),
            objectiveValue(Objective::SuccessFirst, better_path, t, false));
}

TEST(Objective, LowerBoundNeverExceedsTheWholeObjective) {
  util::Rng rng(11);
  const Thresholds t;
  for (int trial = 0; trial < 500; ++trial) {
    const std::size_t n = 1 + static_cast<std::size_t>(rng.uniform() * 6.0);
    const std::vector<Measures> runs = nidplan::tuning::testing::randomRuns(rng, n);
    for (bool grasp : {false, true}) {
      const double whole = objectiveValue(Objective::SuccessFirst, tuning::mean(runs), t, grasp);
      Measures partial;
      for (std::size_t done = 1; done <= n; ++done) {
        add(partial, runs[done - 1]);
        EXPECT_LE(objectiveLowerBound(Objective::SuccessFirst, partial, done, n, t), whole)
            << "trial " << trial << (grasp ? ", grasp" : "");
      }
      if (!grasp) {  // all known and no grasp term: the bound is the value
        EXPECT_EQ(objectiveLowerBound(Objective::SuccessFirst, partial, n, n, t), whole);
      }
    }
  }
}

TEST(Objective, NamesReadBackAndATypoIsCaught) {
  for (const ObjectiveInfo& o : objectives())
    EXPECT_EQ(objectiveFromName(o.name), o.kind);
  try {
    objectiveFromName("succes-first");
    FAIL() << "an unknown objective was taken";
  } catch (const util::InputError& e) {
    EXPECT_NE(e.message().find("gamma, success-first"), std::string::npos) << e.message();
    EXPECT_NE(e.message().find("did you mean 'success-first'"), std::string::npos) << e.message();
  }
}

TEST(Objective, ATuningRunUnderSuccessFirstEndsWhereEverythingSucceeds) {
  const TuningResult by_gamma = tune(lengthForSuccess, box2(), fourScenarios(Objective::Gamma));
  const TuningResult first = tune(lengthForSuccess, box2(), fourScenarios(Objective::SuccessFirst));
  EXPECT_EQ(by_gamma.best().measures.s, 0.0);  // the short path that solves nothing
  EXPECT_EQ(first.best().measures.s, 1.0);
  // and, between the candidates that solve all four, the shorter paths: y[0] near 3.5
  EXPECT_GT(first.best().y[0], 3.5);
  EXPECT_LT(first.best().y[0], 4.0);
  // the value of the best is its objective's of its measures
  EXPECT_DOUBLE_EQ(first.best().gamma, objectiveValue(Objective::SuccessFirst,
                                                      first.best().measures, Thresholds{}, false));
}

TEST(Objective, CappingKeepsTheSearchUnderSuccessFirst) {
  TuningSettings capped = fourScenarios(Objective::SuccessFirst), full = capped;
  full.capping = false;
  const TuningResult a = tune(lengthForSuccess, box2(), capped);
  const TuningResult b = tune(lengthForSuccess, box2(), full);
  EXPECT_EQ(logCsv(a), logCsv(b));
  EXPECT_LT(a.scenario_runs, b.scenario_runs);  // capping skipped runs, and changed nothing
}

TEST(Objective, ACheckpointOfOneObjectiveIsRefusedUnderTheOther) {
  TuningSettings s = fourScenarios(Objective::SuccessFirst);
  s.checkpoint = ::testing::TempDir() + "nidplan-objective-" + std::to_string(::getpid()) + ".json";
  s.stop_after_generations = 2;
  tune(lengthForSuccess, box2(), s);
  s.stop_after_generations = 0;
  TuningSettings other = s;
  other.objective = Objective::Gamma;
  try {
    tune(lengthForSuccess, box2(), other, /*resume=*/true);
    FAIL() << "a success-first checkpoint resumed under gamma";
  } catch (const util::InputError& e) {
    EXPECT_NE(e.message().find("objective \"success-first\" in the checkpoint, none now"),
              std::string::npos)
        << e.message();
  }
  // under its own objective it resumes, to the uninterrupted run's log
  const TuningResult resumed = tune(lengthForSuccess, box2(), s, /*resume=*/true);
  TuningSettings whole = fourScenarios(Objective::SuccessFirst);
  EXPECT_EQ(logCsv(resumed), logCsv(tune(lengthForSuccess, box2(), whole)));
  std::remove(s.checkpoint.c_str());
}
