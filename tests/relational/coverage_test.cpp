// The unique-covering-rule semantics: deictic references must bind uniquely, and a ground action
// that two rules cover falls to the default rule.

#include "nidplan/relational/coverage.h"

#include <gtest/gtest.h>

#include "nidplan/relational/io/prada_files.h"
#include "nidplan/util/atomic_file.h"

using namespace nidplan::relational;
using namespace nidplan::relational::io;

namespace {

const char* kSymbols =
    "grab 1 action binary\nputon 1 action binary\non 2 primitive binary\n"
    "inhand 1 primitive binary\nblock 1 primitive binary\ntable 1 primitive binary\n"
    "clear 1 conjunction binary <-- All Y -on(Y X)\n";

const char* kRules =
    "ACTION:\n default()\nCONTEXT:\n --\nOUTCOMES:\n 1 <no-change>\n"
    // 1: grab a clear block from whatever it stands on (Y is a deictic reference)
    "ACTION:\n grab(X)\nCONTEXT:\n on(X Y) clear(X) block(X)\nOUTCOMES:\n 0.9 inhand(X) -on(X Y)\n "
    "0.1 <noise>\n"
    // 2: put what is in the hand (Y deictic) on the table X
    "ACTION:\n puton(X)\nCONTEXT:\n inhand(Y) table(X)\nOUTCOMES:\n 1 on(Y X) -inhand(Y)\n"
    // 3: put it on a block
    "ACTION:\n puton(X)\nCONTEXT:\n inhand(Y) block(X)\nOUTCOMES:\n 0.5 on(Y X) -inhand(Y)\n 0.5 "
    "<noise>\n"
    // 4: put it on anything clear: overlaps rule 3 on clear blocks
    "ACTION:\n puton(X)\nCONTEXT:\n inhand(Y) clear(X)\nOUTCOMES:\n 0.7 on(Y X) -inhand(Y)\n 0.3 "
    "<noise>\n";

struct Fixture {
  SymbolTable symbols = readSymbols(kSymbols, "symbols");
  ObjectTable objects;
  RuleSet rules;
  State state;

  explicit Fixture(const std::string& state_text) {
    state = readState(state_text, "state", symbols, objects);
    rules = readRules(kRules, "rules", symbols, objects, NewObjects::Reject);
  }
  GroundAction action(const std::string& name, const std::string& arg) const {
    GroundAction a;
    a.symbol = *symbols.find(name);
    a.arity = 1;
    a.args[0] = *objects.find(arg);
    return a;
  }
  ObjectIndex o(const std::string& n) const { return *objects.find(n); }
};

}  // namespace

TEST(Coverage, DeicticReferenceBindsUniquely) {
  Fixture f("[t a b]\ntable(t) block(a) block(b) on(a t) on(b a)\n");
  const CoverageChecker cc(f.rules);
  const Covering c = cc.cover(f.state, f.action("grab", "b"));
  EXPECT_FALSE(c.by_default);
  EXPECT_EQ(c.rule, 1u);
  EXPECT_EQ(c.sub.object[0], f.o("b"));  // X
  EXPECT_EQ(c.sub.object[1], f.o("a"));  // Y, the deictic reference: what b stands on
  // a is not clear: no rule covers grab(a)
  const Covering d = cc.cover(f.state, f.action("grab", "a"));
  EXPECT_TRUE(d.by_default);
  EXPECT_EQ(d.rule, f.rules.defaultRule());
  EXPECT_EQ(d.candidates, 0);
}

TEST(Coverage, AmbiguousDeicticReferenceDoesNotCover) {
  // two objects in the hand: inhand(Y) binds two ways, so rule 2 does not cover puton(t)
  Fixture f("[t a b c]\ntable(t) block(a) block(b) block(c) inhand(a) inhand(b) on(c t)\n");
  const CoverageChecker cc(f.rules);
  Substitution sub;
  ASSERT_TRUE(cc.bindAction(2, f.action("puton", "t"), sub));
  EXPECT_EQ(cc.contextMatches(2, f.state, sub, 5), 2);
  EXPECT_TRUE(cc.cover(f.state, f.action("puton", "t")).by_default);
  // with one object in the hand it does
  Fixture g("[t a b c]\ntable(t) block(a) block(b) block(c) inhand(a) on(b t) on(c t)\n");
  const CoverageChecker cg(g.rules);
  const Covering c = cg.cover(g.state, g.action("puton", "t"));
  EXPECT_FALSE(c.by_default);
  EXPECT_EQ(c.rule, 2u);
  EXPECT_EQ(c.sub.object[1], g.o("a"));
}

TEST(Coverage, TwoCoveringRulesGiveTheDefaultRule) {
  // puton(c): c is a clear block, so rules 3 and 4 both cover it -> the default rule
  Fixture f("[t a b c]\ntable(t) block(a) block(b) block(c) inhand(a) on(b t) on(c t)\n");
  const CoverageChecker cc(f.rules);
  const Covering c = cc.cover(f.state, f.action("puton", "c"));
  EXPECT_TRUE(c.by_default);
  EXPECT_EQ(c.candidates, 2);
  EXPECT_EQ(c.rule, f.rules.defaultRule());
  // puton(b): b is a clear block too
  EXPECT_EQ(cc.cover(f.state, f.action("puton", "b")).candidates, 2);
  // puton(t): only rule 2 (t is the table, and not clear)
  EXPECT_EQ(cc.cover(f.state, f.action("puton", "t")).rule, 2u);
}

TEST(Coverage, DistinctVariablesStandForDistinctObjects) {
  // holding a, puton(a) would bind X and Y to the same object: no rule covers it
  Fixture f("[t a b]\ntable(t) block(a) block(b) inhand(a) on(b t)\n");
  const CoverageChecker cc(f.rules);
  EXPECT_TRUE(cc.cover(f.state, f.action("puton", "a")).by_default);
}

TEST(Coverage, ApplyingAnOutcomeRecomputesDerivedSymbols) {
  Fixture f("[t a b]\ntable(t) block(a) block(b) on(a t) on(b a)\n");
  const CoverageChecker cc(f.rules);
  const Covering c = cc.cover(f.state, f.action("grab", "b"));
  const State next = applyOutcome(f.state, f.rules.rules[c.rule].outcomes[0], c.sub, f.symbols);
  const SymbolId on = *f.symbols.find("on"), inhand = *f.symbols.find("inhand"),
                 clear = *f.symbols.find("clear");
  const ObjectIndex ba[2] = {f.o("b"), f.o("a")};
  const ObjectIndex a = f.o("a"), b = f.o("b");
  EXPECT_FALSE(next.holds(makeAtom(on, ba, 2)));
  EXPECT_TRUE(next.holds(makeAtom(inhand, &b, 1)));
  EXPECT_TRUE(next.holds(makeAtom(clear, &a, 1)));
  EXPECT_FALSE(f.state.holds(makeAtom(clear, &a, 1)));
}
