// Restarts side by side (TuningSettings::restarts_at_once): the same log, bests and result as
// one restart after another, for every optimiser and noise handling and any thread count; a
// run stopped with several restarts running leaves a version 2 checkpoint that resumes at any
// width, a version 1 checkpoint resumes side by side, and a damaged version 2 is refused.

#include <gtest/gtest.h>
#include <unistd.h>

#include <chrono>
#include <condition_variable>
#include <cstdio>
#include <fstream>
#include <mutex>
#include <nlohmann/json.hpp>
#include <sstream>

#include "nidplan/tuning/tuning_run.h"
#include "nidplan/util/atomic_file.h"
#include "nidplan/util/error.h"
#include "synthetic_primitive.h"

using namespace nidplan;
using namespace nidplan::tuning;

namespace {

// noise large enough that a noise handling has something to handle
Measures synthetic(const Eigen::VectorXd& y, std::size_t k, std::uint64_t seed) {
  return nidplan::tuning::testing::syntheticRun(y, k, seed, 0.02);
}

SearchBox box() {
  return nidplan::tuning::testing::syntheticBox();
}

TuningSettings settings() {
  TuningSettings s;
  s.lambda = 8;
  s.evaluations = 121;
  s.restarts = 3;
  s.scenarios = 3;
  s.seed = 5;
  s.thresholds.d = 0.05;
  return s;
}

std::string tempFile(const std::string& name) {
  return ::testing::TempDir() + "nidplan-at-once-" + name + "-" + std::to_string(::getpid()) +
         ".json";
}

std::string bytesOf(const std::string& path) {
  std::stringstream s;
  s << std::ifstream(path).rdbuf();
  return s.str();
}

// Everything a run's outputs are made of: the log and each restart's best.
std::string resultText(const TuningResult& r) {
  std::ostringstream out;
  out << logCsv(r);
  out.precision(17);
  for (const BestCandidate& b : r.restarts)
    out << b.y.transpose() << " " << b.gamma << " " << b.measures.s << "\n";
  return out.str();
}

// The synthetic evaluation, but the first `hold` calls wait for each other (at most 30 s): with
// one restart's first parent per `scenarios` calls, every restart has started before any goes
// on, so that a run stopped soon after has several running.
class HeldStart {
 public:
  explicit HeldStart(int hold) : hold_(hold) {}
  Measures operator()(const Eigen::VectorXd& y, std::size_t k, std::uint64_t seed) {
    std::unique_lock<std::mutex> lock(mutex_);
    if (arrived_ < hold_) {
      ++arrived_;
      arrived_cv_.notify_all();
      arrived_cv_.wait_for(lock, std::chrono::seconds(30), [&] { return arrived_ >= hold_; });
    }
    lock.unlock();
    return synthetic(y, k, seed);
  }

 private:
  const int hold_;
  int arrived_ = 0;
  std::mutex mutex_;
  std::condition_variable arrived_cv_;
};

}  // namespace

TEST(RestartsAtOnce, SideBySideGivesWhatOneAfterAnotherGives) {
  struct Case {
    const char* name;
    OptimizerKind optimizer;
    NoiseHandling handling;
    bool capping;
  };
  for (const Case& c : {Case{"cma capped", OptimizerKind::Cma, NoiseHandling::None, true},
                        Case{"cma uncapped", OptimizerKind::Cma, NoiseHandling::None, false},
                        Case{"mc", OptimizerKind::MonteCarlo, NoiseHandling::None, true},
                        Case{"uh-cma-es", OptimizerKind::Cma, NoiseHandling::UhCmaEs, false},
                        Case{"racing", OptimizerKind::Cma, NoiseHandling::Racing, false}}) {
    SCOPED_TRACE(c.name);
    TuningSettings one = settings();
    one.optimizer = c.optimizer;
    one.noise_handling = c.handling;
    one.capping = c.capping;
    one.threads = 1;
    const TuningResult expected = tune(synthetic, box(), one);
    ASSERT_TRUE(expected.finished);
    ASSERT_EQ(expected.restarts.size(), 3u);
    for (std::size_t at_once : {0u, 2u, 3u})
      for (std::size_t threads : {1u, 3u}) {
        SCOPED_TRACE("at once " + std::to_string(at_once) + ", threads " + std::to_string(threads));
        TuningSettings side = one;
        side.restarts_at_once = at_once;
        side.threads = threads;
        const TuningResult got = tune(synthetic, box(), side);
        EXPECT_TRUE(got.finished);
        EXPECT_EQ(resultText(got), resultText(expected));
        EXPECT_EQ(got.evaluations, expected.evaluations);
      }
  }
}

TEST(RestartsAtOnce, AStopWithSeveralRunningLeavesVersion2WhichResumesAtAnyWidth) {
  TuningSettings whole = settings();
  whole.checkpoint = tempFile("whole");
  const TuningResult uninterrupted = tune(synthetic, box(), whole);
  const std::string final_checkpoint = bytesOf(whole.checkpoint);
  ASSERT_EQ(nlohmann::json::parse(final_checkpoint).at("version"), 1);

  for (std::size_t width : {1u, 2u, 0u}) {
    SCOPED_TRACE("resumed with restarts at once " + std::to_string(width));
    TuningSettings part = settings();
    part.checkpoint = tempFile("part");
    part.restarts_at_once = 0;
    part.threads = 10;  // every first parent's scenario runs at once, held until all came
    part.stop_after_generations = 6;
    HeldStart held(3 * 3);
    const TuningResult first = tune(std::ref(held), box(), part);
    EXPECT_FALSE(first.finished);
    const nlohmann::json cp = nlohmann::json::parse(bytesOf(part.checkpoint));
    ASSERT_EQ(cp.at("version"), 2);
    ASSERT_EQ(cp.at("restarts").size(), 3u);
    for (const auto& r : cp.at("restarts"))
      EXPECT_EQ(r.at("state"), "running");

    part.restarts_at_once = width;
    part.threads = 2;
    part.stop_after_generations = 0;
    const TuningResult resumed = tune(synthetic, box(), part, true);
    EXPECT_TRUE(resumed.finished);
    EXPECT_EQ(resultText(resumed), resultText(uninterrupted));
    // finished, the checkpoint is version 1 again, byte for byte the uninterrupted run's
    EXPECT_EQ(bytesOf(part.checkpoint), final_checkpoint);
    std::remove(part.checkpoint.c_str());
  }
  std::remove(whole.checkpoint.c_str());
}

TEST(RestartsAtOnce, AVersion1CheckpointResumesSideBySide) {
  TuningSettings whole = settings();
  const TuningResult uninterrupted = tune(synthetic, box(), whole);
  TuningSettings part = settings();
  part.checkpoint = tempFile("v1");
  part.stop_after_generations = 20;  // into the second restart, one at a time
  tune(synthetic, box(), part);
  const nlohmann::json cp = nlohmann::json::parse(bytesOf(part.checkpoint));
  ASSERT_EQ(cp.at("version"), 1);
  ASSERT_EQ(cp.at("restart"), 1);
  part.stop_after_generations = 0;
  part.restarts_at_once = 0;
  const TuningResult resumed = tune(synthetic, box(), part, true);
  EXPECT_EQ(resultText(resumed), resultText(uninterrupted));
  std::remove(part.checkpoint.c_str());
}

TEST(RestartsAtOnce, ADamagedVersion2CheckpointIsRefusedBeforeAnyTrial) {
  TuningSettings part = settings();
  part.checkpoint = tempFile("damaged");
  part.restarts_at_once = 0;
  part.threads = 10;
  part.stop_after_generations = 6;
  HeldStart held(3 * 3);
  tune(std::ref(held), box(), part);
  const nlohmann::json good = nlohmann::json::parse(bytesOf(part.checkpoint));
  ASSERT_EQ(good.at("version"), 2);
  part.stop_after_generations = 0;

  auto refusal = [&](const nlohmann::json& cp) {
    util::writeFileAtomically(part.checkpoint, cp.dump());
    int trials = 0;
    try {
      tune(
          [&](const Eigen::VectorXd& y, std::size_t k, std::uint64_t seed) {
            ++trials;
            return synthetic(y, k, seed);
          },
          box(), part, true);
    } catch (const util::InputError& e) {
      EXPECT_EQ(trials, 0);
      return std::string(e.what());
    }
    return std::string("not refused");
  };
  nlohmann::json cp = good;
  cp["restarts"][1]["state"] = "paused";
  EXPECT_NE(refusal(cp).find("restart 2: \"paused\", not waiting, running or finished"),
            std::string::npos);
  cp = good;
  cp["restarts"].erase(2);
  EXPECT_NE(refusal(cp).find("not one entry for each of the 3 restarts"), std::string::npos);
  cp = good;
  cp["restarts"][0]["log"].erase(1);
  EXPECT_NE(refusal(cp).find("damaged checkpoint: restart 1: the log has"), std::string::npos);
  cp = good;
  cp["restarts"][2]["log"][0][0] = 1;  // a row of another restart
  EXPECT_NE(refusal(cp).find("damaged checkpoint: restart 3: "), std::string::npos);
  cp = good;
  cp["version"] = 3;
  EXPECT_NE(refusal(cp).find("version 3"), std::string::npos);
  std::remove(part.checkpoint.c_str());
}
