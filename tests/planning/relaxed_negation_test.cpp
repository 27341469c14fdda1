// Relaxation::negation_and_derived: negative literals become atoms of their own and derived
// conjunctions are reached by axioms of cost 0, so h_FF counts what the tower's derived
// preconditions cost (clearing a block, emptying the hand). Worked out by hand on desktop p10
// (goal: 61 on 62 on 63 on 64; every block starts on the table 60).

#include <gtest/gtest.h>

#include "nidplan/planning/relaxed_heuristic.h"
#include "planning_fixtures.h"

using namespace nidplan;
using namespace nidplan::planning;
using nidplan::testing::atom;

namespace {

struct Desktop {
  relational::Domain d = nidplan::testing::loadProblem(nidplan::testing::domainPath("desktop/p10"));
  PlanningTask task{d};

  // the initial state with `on` atoms moved and the hand's content set, derived again
  relational::State with(const std::vector<std::pair<std::string, std::string>>& on_moved,
                         const std::string& in_hand = "") const {
    relational::State s = d.state;
    for (const auto& [x, y] : on_moved) {
      s.set(atom(d, "on", {x, "60"}), false);
      s.set(atom(d, "on", {x, y}), true);
    }
    if (!in_hand.empty()) {
      s.set(atom(d, "on", {in_hand, "60"}), false);
      s.set(atom(d, "inhand", {in_hand}), true);
    }
    s.derive(d.symbols);
    return s;
  }
};

RelaxedHeuristic::Relaxation withNegation() {
  RelaxedHeuristic::Relaxation r;
  r.negation_and_derived = true;
  return r;
}

}  // namespace

TEST(RelaxedNegation, TheInitialTowerCostsItsSixMovesEitherWay) {
  const Desktop w;
  RelaxedHeuristic plain(w.task, w.d.state), negation(w.task, w.d.state, withNegation());
  // grab and put 63 on 64, 62 on 63, 61 on 62: nothing to clear, the hand empty
  EXPECT_EQ(plain.hFF(w.d.state), 6.0);
  EXPECT_EQ(negation.hFF(w.d.state), 6.0);
}

TEST(RelaxedNegation, CountsPuttingDownWhatTheHandHolds) {
  const Desktop w;
  const relational::State holding = w.with({}, "70");
  RelaxedHeuristic plain(w.task, w.d.state), negation(w.task, w.d.state, withNegation());
  // without negation inhandNil (All X -inhand(X)) is dropped: the ball in the hand costs nothing;
  // with it, one puton deletes inhand(70) and so adds not inhand(70)
  EXPECT_EQ(plain.hFF(holding), 6.0);
  EXPECT_EQ(negation.hFF(holding), 7.0);
}

TEST(RelaxedNegation, CountsClearingTheBlockBeneath) {
  const Desktop w;
  // 62 on 63 already: 63 cannot be grabbed before 62 is taken off it (its true cost is 8: 62
  // off and down, 63 onto 64, 62 back, 61 on top)
  const relational::State wrong_order = w.with({{"62", "63"}});
  RelaxedHeuristic plain(w.task, w.d.state), negation(w.task, w.d.state, withNegation());
  // plain: on(62 63) holds; 63 onto 64 and 61 onto 62, two moves each
  EXPECT_EQ(plain.hFF(wrong_order), 4.0);
  // with negation: grab(62) adds not on(62 63), so clear(63); then grab 63 and put it on 64
  // (the relaxation keeps on(62 63), so 62 need not go back), grab 61 and put it on 62
  EXPECT_EQ(negation.hFF(wrong_order), 5.0);
  EXPECT_LE(negation.hMax(wrong_order), negation.hFF(wrong_order));
}

TEST(RelaxedNegation, TheGoalCostsNothingAndTheAxiomsAreNoActions) {
  const Desktop w;
  const relational::State tower = w.with({{"63", "64"}, {"62", "63"}, {"61", "62"}});
  ASSERT_TRUE(w.task.isGoal(tower));
  RelaxedHeuristic negation(w.task, w.d.state, withNegation());
  EXPECT_EQ(negation.hFF(tower), 0.0);
  EXPECT_EQ(negation.hAdd(tower), 0.0);
  std::size_t axioms = 0;
  for (const auto& op : negation.operators())
    axioms += op.axiom ? 1 : 0;
  // clear(X) of the 11 objects (the rules ask it of every block), inhandNil once
  EXPECT_GE(axioms, 8u);
  EXPECT_FALSE(negation.negatedAtoms().empty());
}
