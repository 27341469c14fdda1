// An outcome named as text (a primitive's `outcome:`) found among a rule's outcomes, with the
// rule's deictic references named differently (a learned rule's Z for the hand-made rule's R),
// or missing (a learned rule that says nothing of the robot).

#include "nidplan/relational/io/outcome_text.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "nidplan/relational/io/prada_files.h"
#include "nidplan/util/atomic_file.h"
#include "nidplan/util/error.h"

namespace nidplan::relational::io {
namespace {

// Rules in libPRADA's text over robot_table's symbols; `rules[k]` is the k-th rule that is
// not the default.
struct Rules {
  SymbolTable symbols = readSymbols(
      util::readFile(NIDPLAN_SOURCE_DIR "/domains/robot_table/symbols.dat"), "symbols.dat");
  ObjectTable objects;
  RuleSet set;
  std::vector<const Rule*> rules;

  explicit Rules(const std::string& text) : set(readRules(text, "rules.dat", symbols, objects)) {
    for (const Rule& r : set.rules)
      if (!r.is_default)
        rules.push_back(&r);
  }
  const Rule& rule(std::size_t k = 0) const { return *rules.at(k); }
};

// as `nidplan learn` writes it: the robot is Z, the table Y
const char* kLearnedGrasp =
    "ACTION:\n  graspCylinder(X)\nCONTEXT:\n  table(Y) home(Z)\nOUTCOMES:\n"
    "  0.6 -on(X Y) inhand(X) -home(Z)\n  0.4 -home(Z)\n  0 <noise>\n";

TEST(OutcomeText, MatchesUpToTheNamesOfReferences) {
  const Rules l(kLearnedGrasp);
  // the primitive's text, in the hand-made rule's variables (Y the table, R the robot)
  const auto m = matchOutcome(l.rule(), "inhand(X) -on(X Y) -home(R)", l.symbols);
  ASSERT_TRUE(m.has_value());
  EXPECT_EQ(m->first, 0u);
  EXPECT_EQ(m->second.size(), 3u);
  // the names may be swapped too: W for the table, V for the robot
  const auto swapped = matchOutcome(l.rule(), "-home(V) inhand(X) -on(X W)", l.symbols);
  ASSERT_TRUE(swapped.has_value());
  EXPECT_EQ(swapped->first, 0u);
  // the other outcome
  EXPECT_EQ(matchOutcome(l.rule(), "-home(R)", l.symbols)->first, 1u);
  // reads, but is no outcome of the rule
  EXPECT_FALSE(matchOutcome(l.rule(), "inhand(X)", l.symbols).has_value());
  // the action's argument keeps its name: X is the grasped cylinder, not a reference
  EXPECT_FALSE(matchOutcome(l.rule(), "inhand(Y) -on(Y X) -home(R)", l.symbols).has_value());
  // a broken text is an input error
  EXPECT_THROW(matchOutcome(l.rule(), "inhandd(X)", l.symbols), util::InputError);
}

TEST(OutcomeText, LeavesOutWhatALearnedRuleSaysNothingOf) {
  // as `nidplan learn` wrote them from the stacking experience: the arm never placed from home,
  // so the place rule has no robot at all; the grasp away from home keeps the robot away
  const Rules learned(
      "ACTION:\n  placeCylinder(X Y)\nCONTEXT:\n  --\nOUTCOMES:\n  1 on(X Y) -inhand(X)\n"
      "  0 <noise>\n\n"
      "ACTION:\n  graspCylinder(X)\nCONTEXT:\n  table(Y) robot(Z) -home(Z)\nOUTCOMES:\n"
      "  0.64 <no-change>\n  0.36 -on(X Y) inhand(X)\n  0 <noise>\n\n"
      "ACTION:\n  homing()\nCONTEXT:\n  --\nOUTCOMES:\n  1 <no-change>\n  0 <noise>\n");
  ASSERT_EQ(learned.rules.size(), 3u);
  const SymbolTable& symbols = learned.symbols;
  const std::vector<const Rule*>& rule = learned.rules;
  // the primitive's -home(R) is left out with R, which the place rule does not have
  const auto place = matchOutcome(*rule[0], "on(X Y) -inhand(X) -home(R)", symbols);
  ASSERT_TRUE(place.has_value());
  EXPECT_EQ(place->first, 0u);
  EXPECT_EQ(place->second.size(), 2u);  // the rule's changes, not the text's
  // R is left out, Y (the table) kept: the grasp, not the <no-change> outcome
  const auto grasp = matchOutcome(*rule[1], "inhand(X) -on(X Y) -home(R)", symbols);
  ASSERT_TRUE(grasp.has_value());
  EXPECT_EQ(grasp->first, 1u);
  EXPECT_EQ(grasp->second.size(), 2u);
  // nothing may be left of a text whose every literal is about references, else it would name
  // the <no-change> outcome
  EXPECT_FALSE(matchOutcome(*rule[2], "home(R)", symbols).has_value());
  // literals over the action's arguments are never left out
  EXPECT_FALSE(matchOutcome(*rule[0], "on(X Y) -inhand(X) inhand(Y) -home(R)", symbols));
  // a left-out literal is still checked: a misspelt symbol, a wrong arity, a broken literal
  EXPECT_THROW(matchOutcome(*rule[0], "on(X Y) -inhand(X) -hmoe(R)", symbols), util::InputError);
  EXPECT_THROW(matchOutcome(*rule[0], "on(X Y) -inhand(X) -home(R R)", symbols), util::InputError);
  EXPECT_THROW(matchOutcome(*rule[0], "on(X Y) -inhand(X) -home(R", symbols), util::InputError);
  // blanks inside a literal are the reader's: "- home(R)" is one negated literal
  EXPECT_EQ(matchOutcome(*rule[0], "on(X Y) - inhand(X) - home(R)", symbols)->first, 0u);
}

TEST(OutcomeText, DoesNotLeaveOutAReferenceTheRuleCanBind) {
  // Y and Z bind the table and the robot; the first outcome closes the hand on X but leaves it
  // on the table
  const Rules closed(
      "ACTION:\n  graspCylinder(X)\nCONTEXT:\n  on(X Y) table(Y) robot(Z) home(Z)\nOUTCOMES:\n"
      "  0.7 inhand(X) -home(Z)\n  0.3 -home(Z)\n  0 <noise>\n");
  // the primitive's -on(X Y) is not left out: Y is there to bind, and the rule does not lift X
  EXPECT_FALSE(
      matchOutcome(closed.rule(), "inhand(X) -on(X Y) -home(R)", closed.symbols).has_value());
}

}  // namespace
}  // namespace nidplan::relational::io
