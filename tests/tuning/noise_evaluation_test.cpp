// The noise evaluation as a library call: the levels of a range, the same perturbed scenes for
// both precisions, a resume that runs only what is left, and checkpoints of other settings.

#include "nidplan/tuning/noise_evaluation.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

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

// Compared precisions run on the scenes the expert and the tuned precisions run on: the same
// file twice gives the same counts at every level, and loose precisions fewer successes.
TEST(NoiseEvaluation, ComparedPrecisionsRunOnTheSameScenes) {
  const std::string out = nidplan::testing::freshTempFolder("noise-evaluation-compared");
  std::filesystem::create_directories(out + "/files");
  const std::string loose = out + "/files/loose.yaml";
  std::ofstream(loose) << "home.end: 0.1\nhome.mid: 0.0001\n";  // the arm stops short
  tuning::NoiseEvaluationSettings s = smallEvaluation(out + "/run");
  s.tuned_file = loose;
  // a primitive file as tune writes it gives its precisions: here the expert's own
  s.compared = {{"again", loose}, {"expert-file", kPrimitives + "homing.yaml"}};
  const tuning::NoiseEvaluationResult r = tuning::evaluateUnderNoise(s);
  ASSERT_EQ(r.levels.size(), 3u);
  std::size_t expert = 0, tuned = 0;
  for (const tuning::NoiseLevelResult& l : r.levels) {
    ASSERT_EQ(l.compared.size(), 2u);
    EXPECT_EQ(l.compared[0].runs, 4u);
    EXPECT_EQ(l.compared[0].successes, l.tuned.successes);   // the same file
    EXPECT_EQ(l.compared[1].successes, l.expert.successes);  // the expert's precisions
    expert += l.expert.successes;
    tuned += l.tuned.successes;
  }
  EXPECT_LT(tuned, expert);  // the loose precisions were applied
  const std::string csv = util::readFile(out + "/run/success_by_noise.csv");
  EXPECT_EQ(
      csv.substr(0, csv.find('\n')),
      "noise,runs,expert_success,tuned_success,expert_low,expert_high,tuned_low,tuned_high,"
      "again_success,again_low,again_high,expert-file_success,expert-file_low,expert-file_high");
  EXPECT_NE(util::readFile(out + "/run/success_by_noise.svg").find(">again<"), std::string::npos);

  // the checkpoint holds the compared counts: a resume writes the same files
  tuning::NoiseEvaluationSettings again = s;
  again.resume = true;
  tuning::evaluateUnderNoise(again);
  EXPECT_EQ(util::readFile(out + "/run/success_by_noise.csv"), csv);
  // ... and is of other settings without them
  again.compared.pop_back();
  EXPECT_THROW(tuning::evaluateUnderNoise(again), util::InputError);

  // labels that would break the columns are refused before any trial
  for (const char* bad : {"", "a b", "expert", "tuned", "x,y"}) {
    tuning::NoiseEvaluationSettings b = smallEvaluation(out + "/bad");
    b.compared = {{bad, loose}};
    EXPECT_THROW(tuning::evaluateUnderNoise(b), util::InputError) << bad;
  }
  tuning::NoiseEvaluationSettings twice = smallEvaluation(out + "/bad");
  twice.compared = {{"a", loose}, {"a", loose}};
  EXPECT_THROW(tuning::evaluateUnderNoise(twice), util::InputError);
  EXPECT_FALSE(std::filesystem::exists(out + "/bad"));
  std::filesystem::remove_all(out);
}
