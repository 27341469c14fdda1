// The rule simulator samples outcomes with the rule's probabilities (a chi-squared test).

#include "nidplan/planning/simulator.h"

#include <gtest/gtest.h>

#include "planning_fixtures.h"

using namespace nidplan;
using namespace nidplan::planning;

TEST(RuleSimulator, OutcomeFrequenciesMatchTheRule) {
  const relational::Domain d =
      nidplan::testing::loadProblem(nidplan::testing::domainPath("desktop/p4"));
  const PlanningTask task(d);
  const RuleSimulator sim(task);
  const GroundAction grab =
      task.actions()[nidplan::testing::actionIndex(task, "grab(64)")];  // a ball
  const std::vector<Transition> branches = sim.branches(d.state, grab);
  ASSERT_EQ(branches.size(), 3u);  // 0.7 grabbed, 0.2 no change, 0.1 noise
  util::Rng rng(5);
  const int n = 30000;
  std::vector<int> counts(3, 0);
  for (int i = 0; i < n; ++i) {
    const Transition t = sim.sample(d.state, grab, rng);
    ++counts[t.noise ? 2 : static_cast<std::size_t>(t.outcome)];
  }
  double chi2 = 0.0;
  for (int k = 0; k < 3; ++k) {
    const double e = n * branches[k].probability;
    chi2 += (counts[k] - e) * (counts[k] - e) / e;
  }
  EXPECT_LT(chi2, 13.8);  // 2 degrees of freedom, p = 0.001
  EXPECT_TRUE(branches[2].noise);
  EXPECT_TRUE(branches[2].next == d.state);
  EXPECT_TRUE(branches[0].next.holds(nidplan::testing::atom(d, "inhand", {"64"})));
}

TEST(RuleSimulator, UncoveredActionUsesTheDefaultRule) {
  const relational::Domain d =
      nidplan::testing::loadProblem(nidplan::testing::domainPath("desktop/p4"));
  const PlanningTask task(d);
  const RuleSimulator sim(task);
  // the hand is empty: puton(63) is covered by no rule
  util::Rng rng(1);
  const Transition t =
      sim.sample(d.state, task.actions()[nidplan::testing::actionIndex(task, "puton(63)")], rng);
  EXPECT_TRUE(t.covering.by_default);
  EXPECT_TRUE(t.next == d.state);
}
