// Writing measured success rates into the robot_table rules: read back with the new
// probabilities, everything else kept, and a failed write leaves the old file as it was.

#include "nidplan/tuning/success_rate_export.h"

#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>

#include "nidplan/relational/io/prada_files.h"
#include "nidplan/util/atomic_file.h"
#include "nidplan/util/error.h"
#include "support/libprada_checks.h"

namespace fs = std::filesystem;
using namespace nidplan;
using namespace nidplan::tuning;

namespace {
const std::string kDomain = std::string(NIDPLAN_SOURCE_DIR) + "/domains/robot_table/";
}

TEST(SuccessRateExport, ExportedRulesAreInTheFormLibpradaReads) {
  // rules written with their own names (the robot R, homing's context -home(R) robot(R)):
  // export-rules writes them with libPRADA's variables, negated context literals last
  const std::string own = std::string(NIDPLAN_TEST_DATA) + "/libprada/robot_table_own_names.dat";
  ASSERT_NE(nidplan::testing::pradaRulesProblems(util::readFile(own), false), "");
  const std::string out =
      ::testing::TempDir() + "nidplan-export-prada-" + std::to_string(::getpid()) + ".dat";
  exportSuccessRates(kDomain + "symbols.dat", own, {{"homing", "home(R)", 0.75}}, out);
  const std::string text = util::readFile(out);
  EXPECT_EQ(nidplan::testing::pradaRulesProblems(text, true), "") << text;
  EXPECT_NE(text.find("  robot(X) -home(X)\nOUTCOMES:\n  0.75 home(X)\n  0.25 <noise>\n"),
            std::string::npos)
      << text;
  std::remove(out.c_str());
}

TEST(SuccessRateExport, ExportedRulesReadBackWithTheMeasuredRates) {
  const std::string out =
      ::testing::TempDir() + "nidplan-export-" + std::to_string(::getpid()) + ".dat";
  exportSuccessRates(
      kDomain + "symbols.dat", kDomain + "rules.dat",
      {{"graspCylinder", "inhand(X) -on(X Y) -home(R)", 0.92}, {"homing", "home(R)", 0.89}}, out);
  const relational::SymbolTable symbols =
      relational::io::readSymbols(util::readFile(kDomain + "symbols.dat"), "symbols");
  relational::ObjectTable objects;
  const relational::RuleSet before =
      relational::io::readRules(util::readFile(kDomain + "rules.dat"), "before", symbols, objects);
  const relational::RuleSet after =
      relational::io::readRules(util::readFile(out), "after", symbols, objects);
  ASSERT_EQ(after.rules.size(), before.rules.size());
  EXPECT_EQ(after.rules[1].outcomes[0].probability, 0.92);
  EXPECT_NEAR(after.rules[1].noise_probability, 0.08, 1e-12);
  EXPECT_EQ(after.rules[3].outcomes[0].probability, 0.89);
  EXPECT_TRUE(after.rules[2] == before.rules[2]);  // placing: untouched
  EXPECT_TRUE(after.rules[0] == before.rules[0]);
  EXPECT_EQ(after.rules[1].comments, before.rules[1].comments);
  std::remove(out.c_str());
}

TEST(SuccessRateExport, FailedWriteLeavesTheOldFileIntact) {
  // the output's folder is read-only: the temporary file cannot be made, the old file stays
  const fs::path dir =
      fs::path(::testing::TempDir()) / ("nidplan-ro-" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const std::string file = (dir / "rules.dat").string();
  fs::copy_file(kDomain + "rules.dat", file, fs::copy_options::overwrite_existing);
  const std::string old = util::readFile(file);
  ::chmod(dir.c_str(), 0555);
  const bool root_bypasses = ::access(dir.c_str(), W_OK) == 0;  // root may write anyway
  if (!root_bypasses) {
    EXPECT_THROW(
        exportSuccessRates(kDomain + "symbols.dat", file, {{"homing", "home(R)", 0.5}}, file),
        util::IoError);
    EXPECT_EQ(util::readFile(file), old);
  }
  ::chmod(dir.c_str(), 0755);
  // and where the rename itself fails (the target is a non-empty folder), nothing changes
  const std::string busy = (dir / "busy").string();
  fs::create_directories(busy + "/x");
  EXPECT_THROW(
      exportSuccessRates(kDomain + "symbols.dat", file, {{"homing", "home(R)", 0.5}}, busy),
      util::IoError);
  EXPECT_EQ(util::readFile(file), old);
  EXPECT_EQ(std::distance(fs::directory_iterator(dir), fs::directory_iterator()),
            2);  // no temporary left
  fs::remove_all(dir);
}

TEST(SuccessRateExport, UnknownActionOrOutcomeIsAnError) {
  const relational::SymbolTable symbols =
      relational::io::readSymbols(util::readFile(kDomain + "symbols.dat"), "symbols");
  relational::ObjectTable objects;
  relational::RuleSet rules =
      relational::io::readRules(util::readFile(kDomain + "rules.dat"), "r", symbols, objects);
  EXPECT_THROW(applySuccessRates(rules, symbols, {{"fly", "home(R)", 0.5}}), util::InputError);
  EXPECT_THROW(applySuccessRates(rules, symbols, {{"homing", "inhand(R)", 0.5}}), util::InputError);
  EXPECT_THROW(applySuccessRates(rules, symbols, {{"homing", "home(R)", 1.5}}), util::InputError);
  EXPECT_EQ(
      applySuccessRates(rules, symbols, {{"placeCylinder", "on(X Y) -inhand(X) -home(R)", 0.68}}),
      (std::vector<std::size_t>{2}));
  EXPECT_EQ(rules.rules[2].outcomes[0].probability, 0.68);
}

// The rule of thesis tables 5.4 and 5.5: the action's rule alone, at the measured rate, in the
// rules file's format and on one line.
TEST(SuccessRateExport, TheActionsRuleAtARateAloneAndOnOneLine) {
  const relational::SymbolTable symbols =
      relational::io::readSymbols(util::readFile(kDomain + "symbols.dat"), "symbols");
  relational::ObjectTable objects;
  const relational::RuleSet rules =
      relational::io::readRules(util::readFile(kDomain + "rules.dat"), "rules", symbols, objects);
  const std::string text = rulesWithSuccessRate(
      rules, symbols, objects, {"placeCylinder", "on(X Y) -inhand(X) -home(R)", 0.68});
  EXPECT_NE(text.find("  0.68 on(X Y) -inhand(X) -home(V)\n"), std::string::npos) << text;
  // it reads back as one rule with the rate, the same rule as in the file otherwise
  relational::ObjectTable again;
  const relational::RuleSet one = relational::io::readRules(text, "one", symbols, again);
  ASSERT_EQ(one.rules.size(), 1u);
  EXPECT_EQ(one.rules[0].outcomes[0].probability, 0.68);
  EXPECT_NEAR(one.rules[0].noise_probability, 0.32, 1e-12);
  EXPECT_EQ(text.rfind('#'), 0u);  // the "#rules = 1" header, no comments
  EXPECT_EQ(ruleOnOneLine(text),
            "placeCylinder(X Y): inhand(X) on(Y Z) table(Z) cylinder(X) robot(V) -> "
            "0.68 on(X Y) -inhand(X) -home(V); 0.32 <noise>");
  EXPECT_EQ(ruleOnOneLine("ACTION:\n  homing()\nCONTEXT:\n  --\nOUTCOMES:\n  1 home(R)\n  0 "
                          "<noise>\n"),
            "homing():  -> 1.00 home(R); 0.00 <noise>");
}
