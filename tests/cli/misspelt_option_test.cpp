// A long option the command does not have is refused before anything runs, with the nearest
// option it does have when the name is a likely typo; before CLI11 would report a required
// option the typo left missing.

#include <gtest/gtest.h>

#include <string>

#include "support/run_nidplan.h"

namespace {

const std::string kSource = std::string(NIDPLAN_SOURCE_DIR);

TEST(MisspeltOption, ATypoGetsTheNearestOptionAndExitTwo) {
  const auto r = nidplan::testing::runNidplan(
      "run " + kSource + "/domains/robot_table --world " + kSource +
      "/primitives/worlds/robot_table.yaml --primitives " + kSource + "/primitives --trails 3");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("unknown option --trails for nidplan run (did you mean --trials?)"),
            std::string::npos)
      << r.err;
  EXPECT_EQ(r.out, "");  // nothing ran
}

TEST(MisspeltOption, ATypoOfARequiredOptionIsNamedNotReportedAsMissing) {
  const auto r =
      nidplan::testing::runNidplan("tune " + kSource + "/primitives/homing.yaml --scenario " +
                                   kSource + "/primitives/scenarios/home_1.yaml");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("unknown option --scenario for nidplan tune (did you mean --scenarios?)"),
            std::string::npos)
      << r.err;
  EXPECT_EQ(r.err.find("required"), std::string::npos) << r.err;
}

TEST(MisspeltOption, AFarOffNameGetsNoSuggestionAndKnownFormsPass) {
  const std::string plan = "plan " + kSource + "/domains/robot_table";
  auto r = nidplan::testing::runNidplan(plan + " --frobnicate 3");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("unknown option --frobnicate for nidplan plan\n"), std::string::npos)
      << r.err;
  // --name=value and the program's own options are known
  r = nidplan::testing::runNidplan(plan + " --trials=1 --max-steps=3 -q");
  EXPECT_NE(r.code, 2) << r.err;
  EXPECT_EQ(r.err.find("unknown option"), std::string::npos) << r.err;
}

}  // namespace
