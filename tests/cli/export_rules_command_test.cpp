// `nidplan export-rules`: measured success rates land in the rules, the result plans, and a bad
// call changes nothing.

#include <gtest/gtest.h>
#include <unistd.h>

#include <fstream>
#include <sstream>

#include "support/run_nidplan.h"

namespace {
const std::string kSource = std::string(NIDPLAN_SOURCE_DIR);
}  // namespace

TEST(ExportRulesCommand, MeasuredRatesPlan) {
  const std::string out =
      ::testing::TempDir() + "nidplan-export-" + std::to_string(::getpid()) + ".dat";
  const auto r = nidplan::testing::runNidplan("export-rules " + kSource +
                                              "/domains/robot_table --primitives " + kSource +
                                              "/primitives -o " + out);
  ASSERT_EQ(r.code, 0) << r.err;
  // one line per primitive with its runs and rate; the rules carry the rates
  for (const char* action : {"graspCylinder", "placeCylinder", "homing"})
    EXPECT_NE(r.out.find(action), std::string::npos) << r.out;
  const std::string rules = nidplan::testing::readText(out);
  EXPECT_EQ(rules.find("0.5 inhand(X)"), std::string::npos);  // the uninformed 0.5 is gone
  // the exported rules load and plan
  const auto p = nidplan::testing::runNidplan("plan " + kSource + "/domains/robot_table --rules " +
                                              out + " --trials 3 --json");
  EXPECT_TRUE(p.code == 0 || p.code == 1) << p.err;
  std::remove(out.c_str());
}

TEST(ExportRulesCommand, NeedsOneTarget) {
  const std::string rules = nidplan::testing::readText(kSource + "/domains/robot_table/rules.dat");
  const auto r = nidplan::testing::runNidplan(
      "export-rules " + kSource + "/domains/robot_table --primitives " + kSource + "/primitives");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("give either -o FILE or --in-place"), std::string::npos) << r.err;
  EXPECT_EQ(nidplan::testing::readText(kSource + "/domains/robot_table/rules.dat"), rules);
}
