// The precision sweep: vectors drawn in the tuner's box, and each vector's trial on each
// scenario counted where a known answer exists (the grasp of a cylinder alone on the table
// succeeds with the expert's precisions; one walled in 1 cm away is never grasped).

#include "nidplan/tuning/precision_sweep.h"

#include <gtest/gtest.h>

#include <cmath>

namespace nidplan::tuning {
namespace {

const std::string kPrimitives = NIDPLAN_SOURCE_DIR "/primitives/";
const std::string kData = NIDPLAN_SOURCE_DIR "/tests/data/sim/";

TEST(PrecisionSweep, RandomVectorsLieInTheBoxAndRepeatWithTheSeed) {
  const motion::MotionPrimitive grasp =
      motion::MotionPrimitive::fromFile(kPrimitives + "grasp_cylinder.yaml");
  const std::vector<PrecisionVector> a = randomPrecisions(grasp, 20, 7);
  ASSERT_EQ(a.size(), 20u);
  EXPECT_EQ(a.front().label, "random 1");
  const util::ParameterSet box = grasp.tunables();
  int below_middle = 0;
  for (const PrecisionVector& v : a) {
    ASSERT_EQ(v.values.size(), box.size());
    for (const util::Parameter& p : box) {
      const double x = v.values.at(p.name);
      EXPECT_GE(x, p.min);
      EXPECT_LE(x, p.max);
      // log-uniform: below the geometric middle about half the time
      below_middle += std::log10(x) < 0.5 * (std::log10(p.min) + std::log10(p.max));
    }
  }
  const int draws = 20 * static_cast<int>(box.size());
  EXPECT_GT(below_middle, draws / 4);
  EXPECT_LT(below_middle, 3 * draws / 4);
  EXPECT_EQ(randomPrecisions(grasp, 20, 7)[5].values, a[5].values);
  EXPECT_NE(randomPrecisions(grasp, 20, 8)[5].values, a[5].values);
}

TEST(PrecisionSweep, CountsEachScenarioAndDoesNotDependOnTheThreads) {
  const motion::MotionPrimitive grasp =
      motion::MotionPrimitive::fromFile(kPrimitives + "grasp_cylinder.yaml");
  sim::TrialSettings trial;
  trial.planner = "aico";  // deterministic and quick; the sweep is the same for any planner
  const TrialContext context = TrialContext::load(
      grasp, {kData + "grasp_free.yaml", kData + "grasp_enclosed.yaml"}, "", trial);
  const std::vector<PrecisionVector> vectors = {{"expert", {}},
                                                {"weak reach", {{"reach.end", 1.0}}}};
  const std::vector<SweepScenario> one = sweepPrecisions(context, grasp, vectors, 3, 1);
  ASSERT_EQ(one.size(), 2u);
  EXPECT_EQ(one[0].scenario, "grasp_free.yaml");
  EXPECT_EQ(one[0].runs, 2);
  // the expert grasps the free cylinder; a reach precision of 1 stops the hand short of it
  ASSERT_FALSE(one[0].solved_by.empty());
  EXPECT_EQ(one[0].solved_by.front(), "expert");
  EXPECT_EQ(one[0].ends.at("success"), one[0].successes);
  EXPECT_EQ(one[0].best_g, 1000);
  EXPECT_EQ(one[1].successes, 0);
  int ends = 0;
  for (const auto& [kind, n] : one[1].ends)
    ends += n;
  EXPECT_EQ(ends, 2);

  const std::vector<SweepScenario> two = sweepPrecisions(context, grasp, vectors, 3, 2);
  for (std::size_t k = 0; k < 2; ++k) {
    EXPECT_EQ(two[k].solved_by, one[k].solved_by);
    EXPECT_EQ(two[k].ends, one[k].ends);
    EXPECT_EQ(two[k].best_g, one[k].best_g);
  }
}

TEST(PrecisionSweep, APrecisionOutsideItsBoundsIsRefused) {
  const motion::MotionPrimitive grasp =
      motion::MotionPrimitive::fromFile(kPrimitives + "grasp_cylinder.yaml");
  sim::TrialSettings trial;
  trial.physics = false;
  const TrialContext context = TrialContext::load(grasp, {kData + "grasp_free.yaml"}, "", trial);
  EXPECT_THROW(sweepPrecisions(context, grasp, {{"too strong", {{"reach.end", 1e9}}}}, 1, 1),
               util::InputError);
}

}  // namespace
}  // namespace nidplan::tuning
