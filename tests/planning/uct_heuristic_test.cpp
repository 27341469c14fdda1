// UCT's heuristic=1 (MaxUCT with h_FF leaves over negation and derived axioms): from a state
// where random episodes never rebuild the tower, the heuristic's gradient leads to the goal.

#include <gtest/gtest.h>

#include "nidplan/planning/registry.h"
#include "nidplan/planning/trials.h"
#include "planning_fixtures.h"

using namespace nidplan;
using namespace nidplan::planning;
using nidplan::testing::atom;

namespace {

// desktop p10 with the ball 70 grabbed first: seven steps from the goal (put it down, then the
// tower 61 on 62 on 63 on 64), one sequence of about 10^6 random ones
TrialResults fromTheWrongGrab(const std::vector<std::string>& settings, std::size_t n) {
  static const relational::Domain d =
      nidplan::testing::loadProblem(nidplan::testing::domainPath("desktop/p10"));
  relational::State s = d.state;
  s.set(atom(d, "on", {"70", "60"}), false);
  s.set(atom(d, "inhand", {"70"}), true);
  s.derive(d.symbols);
  const PlanningTask task(d);
  auto p = makePlanner("uct", task);
  for (const auto& x : settings)
    p->parameters().setFromString(x);
  TrialSettings ts;
  ts.trials = n;
  ts.max_steps = 50;
  return runTrials(task, *p, s, ts);
}

}  // namespace

TEST(UctHeuristic, EpisodesToTheHorizonFindNoGoalAfterAWrongGrab) {
  // heuristic=0 (libPRADA's UCT): 2000 random episodes a horizon, deepened to the 50 steps
  const TrialResults old = fromTheWrongGrab({"heuristic=0"}, 2);
  EXPECT_EQ(old.summary.successes, 0u);
  EXPECT_EQ(old.trials[0].end, "no-sensible-action");
}

TEST(UctHeuristic, TheHeuristicLeavesRebuildTheTowerAfterAWrongGrab) {
  const TrialResults r = fromTheWrongGrab({}, 10);
  EXPECT_GE(r.summary.successes, 9u);
  // seven steps at the least; a trial that fails an outcome needs more
  EXPECT_GE(r.summary.mean_steps, 7.0);
  EXPECT_LE(r.summary.mean_steps, 20.0);
}
