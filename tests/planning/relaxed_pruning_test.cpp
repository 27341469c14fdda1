// The relaxation's operators: dominated ones left out without changing h_add or h_max, the
// determinization without its unlikely outcomes, and the helpful atoms of h_FF's relaxed plan.

#include <gtest/gtest.h>

#include "nidplan/planning/relaxed_heuristic.h"
#include "planning_fixtures.h"
#include "planning_walks.h"

using namespace nidplan;
using namespace nidplan::planning;

namespace {

const relational::io::ConvertedProblem& blocks() {
  return nidplan::testing::smallBlocksworld();
}

}  // namespace

// Setting a tower down on a block (likely: on the table) is dominated by setting it down on the
// table: it goes, and h_add and h_max keep their values in every state of a walk.
TEST(RelaxedPruning, LeavesDominatedOperatorsOutWithTheSameValues) {
  const relational::Domain& d = blocks().domain;
  const PlanningTask task(d);
  RelaxedHeuristic all(task, d.state, 0.0, false), pruned(task, d.state, 0.0, true);
  EXPECT_LT(pruned.operatorCount(), all.operatorCount());
  std::size_t finite = 0;
  for (const relational::State& s : nidplan::testing::walkStates(task, d.state, 300, 3)) {
    EXPECT_EQ(pruned.hAdd(s), all.hAdd(s));
    EXPECT_EQ(pruned.hMax(s), all.hMax(s));
    finite += pruned.hAdd(s) < RelaxedHeuristic::kInfinity ? 1 : 0;
  }
  EXPECT_EQ(finite, 300u);  // no dead ends in blocksworld
  EXPECT_EQ(all.evaluations(), 600u);
  EXPECT_EQ(pruned.evaluations(), 900u);
}

// Without the outcomes below 1/4 the tower moves are gone: fewer operators, and relaxed costs
// that can only rise; lifting a tower of two at once was the relaxation's shortcut.
TEST(RelaxedPruning, RelaxesOnlyTheOutcomesOfTheDeterminization) {
  const relational::Domain& d = blocks().domain;
  const PlanningTask task(d);
  RelaxedHeuristic all(task, d.state, 0.0), likely(task, d.state, 0.25);
  EXPECT_LT(likely.operatorCount(), all.operatorCount());
  bool higher = false;
  for (const relational::State& s : nidplan::testing::walkStates(task, d.state, 200, 5)) {
    EXPECT_GE(likely.hAdd(s), all.hAdd(s));
    higher = higher || likely.hAdd(s) > all.hAdd(s);
  }
  EXPECT_TRUE(higher);
  // above every outcome's probability nothing is left: the goal is unreachable
  RelaxedHeuristic none(task, d.state, 1.0);
  EXPECT_EQ(none.hAdd(d.state), RelaxedHeuristic::kInfinity);
}

// desktop p4: on(62 63) needs inhand(62) first (relaxed cost 1), so inhand(62) is in G1 and a
// grab of 62 is helpful; on(62 63) itself (cost 2) is not, nor is an atom the plan does not need.
TEST(RelaxedPruning, MarksTheRelaxedPlansAtomsOfCostOne) {
  const relational::Domain d =
      nidplan::testing::loadProblem(nidplan::testing::domainPath("desktop/p4"));
  const PlanningTask task(d);
  RelaxedHeuristic h(task, d.state);
  ASSERT_EQ(h.hFF(d.state), 4.0);
  EXPECT_TRUE(h.helpful(nidplan::testing::atom(d, "inhand", {"62"})));
  EXPECT_TRUE(h.helpful(nidplan::testing::atom(d, "inhand", {"61"})));
  EXPECT_FALSE(h.helpful(nidplan::testing::atom(d, "on", {"62", "63"})));
  EXPECT_FALSE(h.helpful(nidplan::testing::atom(d, "inhand", {"63"})));
  // with 62 on 63 already, only 61 is left to grab
  relational::State s = d.state;
  s.set(nidplan::testing::atom(d, "on", {"62", "60"}), false);
  s.set(nidplan::testing::atom(d, "on", {"62", "63"}), true);
  s.derive(d.symbols);
  ASSERT_EQ(h.hFF(s), 2.0);
  EXPECT_FALSE(h.helpful(nidplan::testing::atom(d, "inhand", {"62"})));
  EXPECT_TRUE(h.helpful(nidplan::testing::atom(d, "inhand", {"61"})));
  // h_add marks the same atoms when asked to
  EXPECT_EQ(h.hAddMarked(d.state), 4.0);
  EXPECT_TRUE(h.helpful(nidplan::testing::atom(d, "inhand", {"62"})));
}
