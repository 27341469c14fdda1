// Derived symbols computed from primitive ones on hand-built states, checked literal by literal.

#include <gtest/gtest.h>

#include "nidplan/relational/io/prada_files.h"
#include "nidplan/util/atomic_file.h"

using namespace nidplan::relational;
using namespace nidplan::relational::io;

namespace {

struct World {
  SymbolTable symbols;
  ObjectTable objects;
  State state;

  explicit World(const std::string& state_text) {
    const std::string f = std::string(NIDPLAN_TEST_DATA) + "/libprada/symbols.dat";
    symbols = readSymbols(nidplan::util::readFile(f), f);
    state = readState(state_text, "state", symbols, objects);
  }
  GroundAtom atom(const std::string& sym, std::vector<std::string> args) const {
    std::vector<ObjectIndex> ids;
    for (const auto& a : args)
      ids.push_back(*objects.find(a));
    return makeAtom(*symbols.find(sym), ids.data(), static_cast<int>(ids.size()));
  }
  bool holds(const std::string& sym, std::vector<std::string> args) const {
    return state.holds(atom(sym, std::move(args)));
  }
  double value(const std::string& sym, std::vector<std::string> args) const {
    return state.value(atom(sym, std::move(args)));
  }
};

}  // namespace

TEST(Derivation, ClearInhandNilAboveHeight) {
  // 62 on 61 on 60 (the table); 63 on 60; 64 in the hand.
  World w(
      "[60 61 62 63 64]\ntable(60) block(61) block(62) block(63) ball(64) "
      "on(61 60) on(62 61) on(63 60) inhand(64)\n");
  EXPECT_TRUE(w.holds("clear", {"62"}));
  EXPECT_TRUE(w.holds("clear", {"63"}));
  EXPECT_TRUE(w.holds("clear", {"64"}));
  EXPECT_FALSE(w.holds("clear", {"61"}));
  EXPECT_FALSE(w.holds("clear", {"60"}));
  EXPECT_FALSE(w.holds("inhandNil", {}));

  EXPECT_TRUE(w.holds("above", {"62", "61"}));
  EXPECT_TRUE(w.holds("above", {"62", "60"}));  // through 61
  EXPECT_TRUE(w.holds("above", {"61", "60"}));
  EXPECT_FALSE(w.holds("above", {"61", "62"}));
  EXPECT_FALSE(w.holds("above", {"63", "61"}));
  std::size_t above = 0;
  for (GroundAtom a : w.state.facts())
    above += atomSymbol(a) == *w.symbols.find("above") ? 1 : 0;
  EXPECT_EQ(above, 4u);  // 62>61, 62>60, 61>60, 63>60

  EXPECT_EQ(w.value("height", {"62"}), 2.0);
  EXPECT_EQ(w.value("height", {"61"}), 1.0);
  EXPECT_EQ(w.value("height", {"63"}), 1.0);
  EXPECT_EQ(w.value("height", {"60"}), 0.0);
  EXPECT_EQ(w.value("total", {}), 4.0);    // Sum height
  EXPECT_EQ(w.value("tallest", {}), 2.0);  // Max height

  EXPECT_TRUE(w.holds("onBlock", {"62"}));  // Ex Y on(X Y) block(Y)
  EXPECT_FALSE(w.holds("onBlock", {"61"}));
}

TEST(Derivation, EmptyHandAndDerivedStatesAreRecomputedAfterChanges) {
  World w("[60 61 62]\ntable(60) block(61) block(62) on(61 60) on(62 61)\n");
  EXPECT_TRUE(w.holds("inhandNil", {}));
  State s = w.state;
  s.set(w.atom("on", {"62", "61"}), false);
  s.set(w.atom("inhand", {"62"}), true);
  s.derive(w.symbols);
  EXPECT_TRUE(s.holds(w.atom("clear", {"61"})));
  EXPECT_FALSE(s.holds(w.atom("inhandNil", {})));
  EXPECT_FALSE(s.holds(w.atom("above", {"62", "60"})));
  EXPECT_EQ(s.value(w.atom("height", {"62"})), 0.0);
  // the primitive part is what a state file holds
  EXPECT_EQ(s.primitivePart(w.symbols).facts().size(), 5u);
}

TEST(Derivation, ATallerTowerCountsEveryObjectBelow) {
  World w("[60 61 62 63 64]\ntable(60) on(61 60) on(62 61) on(63 62) on(64 63)\n");
  EXPECT_EQ(w.value("height", {"64"}), 4.0);
  EXPECT_EQ(w.value("tallest", {}), 4.0);
  EXPECT_EQ(w.value("total", {}), 1.0 + 2.0 + 3.0 + 4.0);
  EXPECT_TRUE(w.holds("above", {"64", "60"}));
}
