// The link between the two worlds: each shipped primitive names a robot_table action and that
// action's desired outcome exactly as the rules file has it, so its measured success rate can
// be written into the rule.

#include <gtest/gtest.h>

#include "nidplan/motion/motion_primitive.h"
#include "nidplan/relational/io/prada_files.h"
#include "nidplan/tuning/success_rate_export.h"
#include "nidplan/util/atomic_file.h"

using namespace nidplan;

TEST(PrimitiveRuleLink, EveryPrimitiveFindsItsRule) {
  const std::string d = std::string(NIDPLAN_SOURCE_DIR) + "/domains/robot_table/";
  const relational::SymbolTable symbols =
      relational::io::readSymbols(util::readFile(d + "symbols.dat"), "symbols");
  relational::ObjectTable objects;
  relational::RuleSet rules =
      relational::io::readRules(util::readFile(d + "rules.dat"), "rules", symbols, objects);
  double s = 0.7;
  for (const char* f : {"grasp_cylinder.yaml", "place_cylinder.yaml", "homing.yaml"}) {
    const motion::MotionPrimitive p =
        motion::MotionPrimitive::fromFile(std::string(NIDPLAN_SOURCE_DIR) + "/primitives/" + f);
    const auto changed = tuning::applySuccessRates(rules, symbols, {{p.action(), p.outcome(), s}});
    ASSERT_EQ(changed.size(), 1u) << f;
    EXPECT_EQ(rules.rules[changed[0]].outcomes[0].probability, s) << f;
    s += 0.1;
  }
}
