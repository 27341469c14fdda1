// The noise evaluation as a library call: the levels of a range, the same perturbed scenes for
// both precisions, a resume that runs only what is left, and checkpoints of other settings.

#include "nidplan/tuning/noise_evaluation.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>

#include "nidplan/util/atomic_file.h"
#include "nidplan/util/error.h"
#include "support/temp_folder.h"

using namespace nidplan;

namespace {

const std::string kPrimitives = std::string(NIDPLAN_SOURCE_DIR) + "/primitives/";

tuning::NoiseEvaluationSettings smallEvaluation(const std::string& out) {
  tuning::NoiseEvaluationSettings s;
  s.primitive_file = kPrimitives + "homing.yaml";
  s.scenarios = {kPrimitives + "scenarios/home_1.yaml", kPrimitives + "scenarios/home_3.yaml"};
  s.trial.physics = false;
  s.noise = "0:0.1:0.05";
  s.samples = 2;
  s.threads = 2;
  s.out = out;
  return s;
}

}  // namespace

TEST(NoiseLevels, ARangeIsCountedFromItsStart) {
  const std::vector<double> l = tuning::noiseLevels("0:0.2:0.05");
  ASSERT_EQ(l.size(), 5u);
  EXPECT_EQ(l[0], 0.0);
  EXPECT_DOUBLE_EQ(l[3], 0.15);
  EXPECT_DOUBLE_EQ(l[4], 0.2);  // TO itself, though 0.05 steps add up to a little less
  EXPECT_EQ(tuning::noiseLevels("0.1:0.1:1").size(), 1u);
  for (const char* bad : {"0:0.2", "0.2:0.1:0.05", "0:1:0", "-0.1:0:0.1", "0:1:0.5x", "a:b:c",
                          "0:1:0.00001", "1e16:1.00000001e16:1"})
    EXPECT_THROW(tuning::noiseLevels(bad), util::InputError) << bad;
}

TEST(NoiseEvaluation, WithoutTunedPrecisionsBothColumnsAreTheExpertOnTheSameScenes) {
  const std::string out = nidplan::testing::freshTempFolder("noise-evaluation");
  std::size_t to_run = 99, total = 99;
  const tuning::NoiseEvaluationResult r =
      tuning::evaluateUnderNoise(smallEvaluation(out), [&](std::size_t a, std::size_t b) {
        to_run = a;
        total = b;
      });
  EXPECT_EQ(to_run, 3u);
  EXPECT_EQ(total, 3u);
  ASSERT_EQ(r.levels.size(), 3u);
  for (const tuning::NoiseLevelResult& l : r.levels) {
    EXPECT_EQ(l.expert.runs, 4u);  // 2 scenarios x 2 samples
    EXPECT_EQ(l.expert.runs, l.tuned.runs);
    EXPECT_EQ(l.expert.successes, l.tuned.successes);
  }
  const std::string csv = util::readFile(out + "/success_by_noise.csv");
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 4);
  EXPECT_FALSE(r.rules_file);  // no rules_at asked
  EXPECT_FALSE(std::filesystem::exists(out + "/rules.md"));

  // resumed from its finished checkpoint, it runs nothing and writes the same files
  tuning::NoiseEvaluationSettings again = smallEvaluation(out);
  again.resume = true;
  const tuning::NoiseEvaluationResult resumed =
      tuning::evaluateUnderNoise(again, [&](std::size_t a, std::size_t) { to_run = a; });
  EXPECT_EQ(to_run, 0u);
  ASSERT_EQ(resumed.levels.size(), r.levels.size());
  for (std::size_t i = 0; i < r.levels.size(); ++i)
    EXPECT_EQ(resumed.levels[i].expert.successes, r.levels[i].expert.successes);
  EXPECT_EQ(util::readFile(out + "/success_by_noise.csv"), csv);

  // a checkpoint of another seed is not resumed, and the message says what differs
  again.seed = 2;
  try {
    tuning::evaluateUnderNoise(again);
    ADD_FAILURE() << "resumed a checkpoint of another seed";
  } catch (const util::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("other settings"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("seed"), std::string::npos) << e.what();
  }
  std::filesystem::remove_all(out);
}

TEST(NoiseEvaluation, RulesAtLevelsNotMeasuredAreRefusedBeforeAnyTrial) {
  const std::string out = nidplan::testing::freshTempFolder("noise-evaluation-bad");
  tuning::NoiseEvaluationSettings s = smallEvaluation(out);
  s.rules_at = {0.07};
  bool started = false;
  EXPECT_THROW(tuning::evaluateUnderNoise(s, [&](std::size_t, std::size_t) { started = true; }),
               util::InputError);
  EXPECT_FALSE(started);
  s = smallEvaluation(out);
  s.samples = 0;
  EXPECT_THROW(tuning::evaluateUnderNoise(s), util::InputError);
  EXPECT_FALSE(std::filesystem::exists(out));
}
