// Fault test: SIGTERM or SIGINT stops tune and evaluate at their next checkpoint, with exit
// code 4 and a message that names the checkpoint and says how to resume; the final outputs are
// not written, and the resumed run continues from the checkpoint.

#include <gtest/gtest.h>
#include <signal.h>
#include <unistd.h>

#include <filesystem>
#include <regex>
#include <string>

#include "support/background_nidplan.h"
#include "support/run_nidplan.h"

namespace {

namespace fs = std::filesystem;
const std::string kPrimitives = std::string(NIDPLAN_SOURCE_DIR) + "/primitives/";

std::string folder(const std::string& name) {
  return ::testing::TempDir() + "nidplan-stop-" + name + "-" + std::to_string(::getpid());
}

// Starts `args --out out`, waits for its first checkpoint, sends `signal`: the run stops with
// exit code 4, naming the checkpoint and --resume, and leaves `final_output` unwritten.
void expectStopAtCheckpoint(const std::string& args, const std::string& out,
                            const std::string& checkpoint, const std::string& final_output,
                            int signal, const std::string& signal_name) {
  fs::remove_all(out);
  nidplan::testing::BackgroundNidplan run(args + " --out " + out);
  ASSERT_TRUE(run.waitForFile(out + "/" + checkpoint)) << run.err();
  const int code = run.stop(signal);
  EXPECT_EQ(code, 4) << run.err();
  EXPECT_NE(run.err().find("nidplan: stopped by " + signal_name + ": " + out + "/" + checkpoint +
                           " holds "),
            std::string::npos)
      << run.err();
  EXPECT_NE(run.err().find("the same command with --resume continues it"), std::string::npos)
      << run.err();
  EXPECT_TRUE(fs::exists(out + "/" + checkpoint));
  EXPECT_FALSE(fs::exists(out + "/" + final_output));
  for (const auto& e : fs::directory_iterator(out))
    EXPECT_EQ(e.path().filename().string().find(".tmp."), std::string::npos) << e.path();
}

}  // namespace

TEST(StopSignal, SigtermStopsTuneAtItsCheckpointAndResumeFinishesIt) {
  const std::string out = folder("tune");
  const std::string args = "tune " + kPrimitives + "homing.yaml --scenarios " + kPrimitives +
                           "scenarios/home_1.yaml --evaluations 41 --restarts 2 --lambda 5 "
                           "--planner aico --threads 1 --no-report";
  expectStopAtCheckpoint(args, out, "checkpoint-cma.json", "precisions.yaml", SIGTERM, "SIGTERM");
  // the resumed run makes fewer than the run's 82 evaluations: it continues from the checkpoint
  const auto resumed = nidplan::testing::runNidplan(args + " --out " + out + " --resume");
  EXPECT_TRUE(resumed.code == 0 || resumed.code == 1) << resumed.err;
  std::smatch m;
  ASSERT_TRUE(
      std::regex_search(resumed.err, m, std::regex("cma: ([0-9]+) of the run's 82 evaluations")))
      << resumed.err;
  EXPECT_LT(std::stoi(m[1].str()), 82) << resumed.err;
  EXPECT_TRUE(fs::exists(out + "/precisions.yaml"));
  fs::remove_all(out);
}

TEST(StopSignal, SigintStopsEvaluateAtALevelAndResumeRunsTheRest) {
  const std::string out = folder("evaluate");
  const std::string args = "evaluate " + kPrimitives + "homing.yaml --scenarios " + kPrimitives +
                           "scenarios/home_1.yaml --noise 0:0.2:0.01 --samples 2 --planner aico "
                           "--threads 1";
  expectStopAtCheckpoint(args, out, "checkpoint-evaluate.json", "success_by_noise.csv", SIGINT,
                         "SIGINT");
  const auto resumed = nidplan::testing::runNidplan(args + " --out " + out + " --resume");
  EXPECT_EQ(resumed.code, 0) << resumed.err;
  std::smatch m;
  ASSERT_TRUE(std::regex_search(resumed.err, m,
                                std::regex("([0-9]+) of 21 noise levels to run in this call")))
      << resumed.err;
  EXPECT_LT(std::stoi(m[1].str()), 21) << resumed.err;
  EXPECT_TRUE(fs::exists(out + "/success_by_noise.csv"));
  fs::remove_all(out);
}

// A second signal ends the program at once, as the signal's default action does.
TEST(StopSignal, ASecondSignalEndsTheRunAtOnce) {
  const std::string out = folder("twice");
  nidplan::testing::BackgroundNidplan run(
      "tune " + kPrimitives + "homing.yaml --scenarios " + kPrimitives +
      "scenarios/home_1.yaml --evaluations 400 --restarts 2 --lambda 40 --planner aico "
      "--threads 1 --no-report --out " +
      out);
  ASSERT_TRUE(run.waitForFile(out + "/checkpoint-cma.json")) << run.err();
  ::kill(run.pid(), SIGTERM);
  ASSERT_TRUE(run.waitForText("nidplan: stopping at the next checkpoint")) << run.err();
  EXPECT_EQ(run.stop(SIGINT), -1) << "ended by the second signal: " << run.err();
  fs::remove_all(out);
}
