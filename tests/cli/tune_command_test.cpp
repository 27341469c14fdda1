// `nidplan tune` as a user runs it, on a small budget: the files it writes, that the tuned
// precisions load in `nidplan motion`, resuming a finished run, and bad input.

#include <gtest/gtest.h>
#include <unistd.h>

#include <fstream>
#include <sstream>

#include "support/run_nidplan.h"

namespace {
const std::string kPrimitives = std::string(NIDPLAN_SOURCE_DIR) + "/primitives/";
}  // namespace

TEST(TuneCommand, SmallRunWritesItsFilesAndResumesToTheSameResult) {
  const std::string out = ::testing::TempDir() + "nidplan-tune-" + std::to_string(::getpid());
  const std::string args =
      "tune " + kPrimitives + "homing.yaml --scenarios " + kPrimitives + "scenarios/home_1.yaml " +
      kPrimitives + "scenarios/home_2.yaml --evaluations 21 --restarts 2 --lambda 5 --out " + out;
  const auto r = nidplan::testing::runNidplan(args);
  ASSERT_TRUE(r.code == 0 || r.code == 1) << r.err;
  EXPECT_NE(r.out.find("expert"), std::string::npos);
  // the log: per restart the first parent and 4 generations of 5
  std::istringstream log(nidplan::testing::readText(out + "/log.csv"));
  std::string line;
  int rows = 0;
  while (std::getline(log, line))
    ++rows;
  EXPECT_EQ(rows, 1 + 2 * 5);
  EXPECT_NE(nidplan::testing::readText(out + "/gamma.svg").find("<svg"), std::string::npos);
  // resuming the finished run changes nothing
  const std::string precisions = nidplan::testing::readText(out + "/precisions.yaml");
  const auto again = nidplan::testing::runNidplan(args + " --resume");
  EXPECT_EQ(again.code, r.code) << again.err;
  EXPECT_EQ(nidplan::testing::readText(out + "/precisions.yaml"), precisions);
  // the tuned precisions load in nidplan motion
  const auto m = nidplan::testing::runNidplan(
      "motion " + kPrimitives + "homing.yaml " + kPrimitives +
      "scenarios/home_1.yaml --planner aico --precisions " + out + "/precisions.yaml --json");
  EXPECT_TRUE(m.code == 0 || m.code == 1) << m.err;
  EXPECT_NE(m.out.find("\"planner\": \"aico\""), std::string::npos) << m.out;
}

TEST(TuneCommand, BadInputIsAnInputError) {
  auto r = nidplan::testing::runNidplan("tune " + kPrimitives + "nothing.yaml --scenarios " +
                                        kPrimitives + "scenarios/home_1.yaml");
  EXPECT_EQ(r.code, 2);
  r = nidplan::testing::runNidplan("tune " + kPrimitives + "homing.yaml --scenarios " +
                                   kPrimitives +
                                   "scenarios/home_1.yaml --optimizer annealing --out " +
                                   ::testing::TempDir() + "nidplan-tune-bad");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("--optimizer is cma or mc"), std::string::npos) << r.err;
}
