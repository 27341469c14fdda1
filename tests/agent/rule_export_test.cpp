// Rule export as a library call: each primitive's measured rate written into its action's rule
// (desired outcome s, noise 1 - s), told as measured, and a target that is an input refused
// with nothing written.

#include "nidplan/agent/rule_export.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>

#include "nidplan/relational/io/prada_files.h"
#include "nidplan/util/atomic_file.h"
#include "nidplan/util/error.h"

using namespace nidplan;

namespace {

const std::string kSource = NIDPLAN_SOURCE_DIR;

agent::RuleExportSettings motionOnlyExport(const std::string& target) {
  agent::RuleExportSettings s;
  s.domain = kSource + "/domains/robot_table";
  s.primitives = kSource + "/primitives";
  s.trial.physics = false;  // the trajectory's measures alone: fast
  s.threads = 2;
  s.target = target;
  return s;
}

}  // namespace

TEST(RuleExport, EachActionsRuleGetsItsMeasuredRate) {
  const std::string target =
      ::testing::TempDir() + "rule-export-" + std::to_string(::getpid()) + ".dat";
  std::vector<std::string> told;
  const std::vector<agent::MeasuredRate> rates = agent::exportRules(
      motionOnlyExport(target), [&](const agent::MeasuredRate& r) { told.push_back(r.action); });
  ASSERT_EQ(rates.size(), 3u);  // grasp, homing, place: the robot_table actions
  ASSERT_EQ(told.size(), rates.size());
  for (std::size_t i = 0; i < rates.size(); ++i)
    EXPECT_EQ(told[i], rates[i].action);

  const std::string symbols_file = kSource + "/domains/robot_table/symbols.dat";
  const relational::SymbolTable symbols =
      relational::io::readSymbols(util::readFile(symbols_file), symbols_file);
  relational::ObjectTable objects;
  const relational::RuleSet rules =
      relational::io::readRules(util::readFile(target), target, symbols, objects);
  for (const agent::MeasuredRate& m : rates) {
    EXPECT_GT(m.runs, 0u) << m.action;
    const auto id = symbols.find(m.action);
    ASSERT_TRUE(id) << m.action;
    const std::vector<std::size_t>& of_action = rules.rulesFor(*id);
    ASSERT_EQ(of_action.size(), 1u) << m.action;
    const relational::Rule& rule = rules.rules[of_action[0]];
    ASSERT_EQ(rule.outcomes.size(), 1u) << m.action;
    EXPECT_NEAR(rule.outcomes[0].probability, m.rate, 1e-12) << m.action;
    EXPECT_NEAR(rule.noise_probability, 1.0 - m.rate, 1e-12) << m.action;
  }
  std::filesystem::remove(target);
}

TEST(RuleExport, ATargetThatIsAnInputIsRefusedAndLeftAsItWas) {
  const std::string primitive = kSource + "/primitives/homing.yaml";
  const std::string before = util::readFile(primitive);
  bool measured = false;
  EXPECT_THROW(agent::exportRules(motionOnlyExport(primitive),
                                  [&](const agent::MeasuredRate&) { measured = true; }),
               util::IoError);
  EXPECT_FALSE(measured);
  EXPECT_EQ(util::readFile(primitive), before);
  agent::RuleExportSettings s = motionOnlyExport(::testing::TempDir() + "never-written.dat");
  s.tuned = {{"flyAway", kSource + "/primitives/homing.yaml"}};  // no primitive executes it
  EXPECT_THROW(agent::exportRules(s), util::InputError);
  EXPECT_FALSE(std::filesystem::exists(s.target));
}
