// --seed on every command: a negative or fractional seed is refused at parsing (exit 2), not
// wrapped into a huge unsigned seed.

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "support/run_nidplan.h"

namespace {

const std::string kSource = std::string(NIDPLAN_SOURCE_DIR);

std::vector<std::string> commandsWithSeed() {
  std::vector<std::string> calls = {"plan " + kSource + "/domains/robot_table",
                                    "ippc-client --problem p"};
  const std::string primitive = kSource + "/primitives/homing.yaml";
  const std::string scenario = " --scenarios " + kSource + "/primitives/scenarios/home_1.yaml";
  calls.push_back("motion " + primitive + " " + kSource + "/primitives/scenarios/home_1.yaml");
  calls.push_back("tune " + primitive + scenario);
  calls.push_back("evaluate " + primitive + scenario);
  calls.push_back("export-rules " + kSource + "/domains/robot_table --primitives " + kSource +
                  "/primitives");
  calls.push_back("run " + kSource + "/domains/robot_table --world " + kSource +
                  "/primitives/worlds/robot_table.yaml --primitives " + kSource + "/primitives");
  calls.push_back("learn " + kSource +
                  "/tests/data/experience/robot_table_stacking.dat --symbols " + kSource +
                  "/domains/robot_table/symbols.dat -o /nonexistent/never-written.dat");
  return calls;
}

TEST(SeedOption, EveryCommandRefusesANegativeSeed) {
  for (const std::string& call : commandsWithSeed()) {
    const auto r = nidplan::testing::runNidplan(call + " --seed -1");
    EXPECT_EQ(r.code, 2) << call << "\n" << r.out << r.err;
    EXPECT_NE(
        r.err.find("--seed: must be a whole number from 0 to 2^64 - 1 (no leading zeros), got -1"),
        std::string::npos)
        << call << "\n"
        << r.err;
  }
}

TEST(SeedOption, AFractionalSeedIsRefusedAndAWholeOneTaken) {
  const std::string plan = "plan " + kSource + "/domains/robot_table --trials 1 -q";
  auto r = nidplan::testing::runNidplan(plan + " --seed 2.5");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("got 2.5"), std::string::npos) << r.err;
  // CLI11 would read 010 as octal 8: leading zeros are refused, 0 itself taken
  r = nidplan::testing::runNidplan(plan + " --seed 010");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("got 010"), std::string::npos) << r.err;
  r = nidplan::testing::runNidplan(plan + " --seed 0 --json");
  EXPECT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("\"seed\": 0,"), std::string::npos) << r.out;
  r = nidplan::testing::runNidplan(plan + " --seed 18446744073709551616");  // 2^64
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("got 18446744073709551616"), std::string::npos) << r.err;
  r = nidplan::testing::runNidplan(plan + " --seed 18446744073709551615 --json");  // 2^64 - 1
  EXPECT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("18446744073709551615"), std::string::npos) << r.out;
}

}  // namespace
