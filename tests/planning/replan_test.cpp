// The determinizing replanner and its relaxation heuristics.

#include "nidplan/planning/replan.h"

#include <gtest/gtest.h>

#include "nidplan/planning/relaxed_heuristic.h"
#include "nidplan/planning/trials.h"
#include "nidplan/relational/io/prada_files.h"
#include "planning_fixtures.h"

using namespace nidplan;
using namespace nidplan::planning;

TEST(RelaxedHeuristic, KnownValuesOnTheDesktopTower) {
  const relational::Domain d =
      nidplan::testing::loadProblem(nidplan::testing::domainPath("desktop/p4"));
  const PlanningTask task(d);
  RelaxedHeuristic h(task, d.state);
  // on(62 63) needs inhand(62) (grab 62: 1) then puton(63): 2; on(61 62) likewise: 2
  EXPECT_EQ(h.hAdd(d.state), 4.0);
  EXPECT_EQ(h.hFF(d.state), 4.0);
  // with 62 already on 63, only on(61 62) is left
  relational::State s = d.state;
  s.set(nidplan::testing::atom(d, "on", {"62", "60"}), false);
  s.set(nidplan::testing::atom(d, "on", {"62", "63"}), true);
  s.derive(d.symbols);
  EXPECT_EQ(h.hAdd(s), 2.0);
  EXPECT_EQ(h.hFF(s), 2.0);
}

TEST(Replan, SolvesTheDesktopTowersAndReplansAfterSurprises) {
  for (const std::string problem : {"desktop/p6", "desktop/p10"}) {
    const relational::Domain d =
        nidplan::testing::loadProblem(nidplan::testing::domainPath(problem));
    const PlanningTask task(d);
    ReplanPlanner planner(task);
    TrialSettings ts;
    ts.trials = problem == "desktop/p6" ? 10 : 3;  // a p10 search takes a few tenths of a second
    const TrialResults r = runTrials(task, planner, d.state, ts);
    EXPECT_EQ(r.summary.successes, ts.trials) << problem;
    // a plan is followed step by step: some decisions carry the rest of the plan
    bool followed = false;
    for (const auto& t : r.trials)
      for (std::size_t i = 1; i < t.steps.size(); ++i)
        followed = followed || t.steps[i].plan.size() + 1 == t.steps[i - 1].plan.size();
    EXPECT_TRUE(followed);
  }
}

TEST(Replan, ReportsAnUnreachableGoal) {
  relational::Domain d = nidplan::testing::loadProblem(nidplan::testing::domainPath("desktop/p4"));
  // the hand holds one object at a time: both in hand can never hold
  relational::ObjectTable objects = d.objects;
  d.goal = relational::io::readGoal("1\ninhand(61)\ninhand(62)\n", "goal", d.symbols, objects);
  const PlanningTask task(d);
  ReplanPlanner planner(task);
  const Decision dec = planner.decide(d.state, Budget{});
  EXPECT_EQ(dec.status, DecisionStatus::NoSensibleAction);
  EXPECT_EQ(dec.reason, "no plan reaches the goal, even when every outcome can be chosen");
}

// min_probability leaves the unlikely outcomes out of the determinization: on the small triangle
// tireworld every drive keeps the tire with probability 1/2, so at 0.5 FF-Replan still drives,
// and above it no drive is left and no plan reaches the goal.
TEST(Replan, LeavesOutcomesBelowMinProbabilityOut) {
  const relational::io::ConvertedProblem& conv = nidplan::testing::smallTriangleTireworld();
  const PlanningTask task(conv.domain);
  ReplanPlanner planner(task);
  planner.parameters().set("min_probability", 0.5);
  const Decision kept = planner.decide(conv.domain.state, Budget{});
  ASSERT_EQ(kept.status, DecisionStatus::Chosen);
  EXPECT_EQ(kept.plan.size(), 2u);  // the short way: s, m, g
  ReplanPlanner strict(task);
  strict.parameters().set("min_probability", 0.6);
  const Decision none = strict.decide(conv.domain.state, Budget{});
  EXPECT_EQ(none.status, DecisionStatus::NoSensibleAction);
  EXPECT_NE(none.reason.find("at least"), std::string::npos) << none.reason;
}

// A search ends at a waypoint as at the goal: given the state after the first step of its own
// plan, FF-Replan plans that one step.
TEST(Replan, EndsItsSearchAtAWaypoint) {
  const relational::Domain d =
      nidplan::testing::loadProblem(nidplan::testing::domainPath("desktop/p4"));
  const PlanningTask task(d);
  ReplanPlanner planner(task);
  const Decision full = planner.decide(d.state, Budget{});
  ASSERT_EQ(full.status, DecisionStatus::Chosen);
  ASSERT_GE(full.plan.size(), 2u);
  const std::unordered_map<State, std::size_t, relational::StateHash> waypoints = {
      {planner.expectedStates().front(), 0}};
  ReplanPlanner short_of(task);
  short_of.setWaypoints(&waypoints);
  const Decision one = short_of.decide(d.state, Budget{});
  ASSERT_EQ(one.status, DecisionStatus::Chosen);
  EXPECT_EQ(one.plan.size(), 1u);
  EXPECT_EQ(*one.action, *full.action);
  EXPECT_EQ(short_of.expectedStates().back(), waypoints.begin()->first);
}
