// FF-Replan's search: the plan it keeps (a search only after a deviation), the helpful actions'
// queue, and a search stopped by its budget that the next search from the same state goes on with.

#include <gtest/gtest.h>

#include "nidplan/planning/replan.h"
#include "nidplan/planning/simulator.h"
#include "planning_fixtures.h"
#include "planning_walks.h"

using namespace nidplan;
using namespace nidplan::planning;

namespace {

const relational::io::ConvertedProblem& blocks() {
  return nidplan::testing::smallBlocksworld();
}

// Each step of the last plan leads, by one outcome of its action, to the state the plan expects,
// and the last of them is the goal.
void expectValidPlan(const PlanningTask& task, const ReplanPlanner& p, const State& start) {
  const RuleSimulator sim(task);
  const std::vector<std::size_t> actions = p.plannedActions();
  const std::vector<State> expected = p.expectedStates();
  ASSERT_EQ(actions.size(), expected.size());
  ASSERT_FALSE(actions.empty());
  State s = start;
  for (std::size_t i = 0; i < actions.size(); ++i) {
    bool reached = false;
    for (const Transition& t : sim.branches(s, task.actions()[actions[i]]))
      reached = reached || t.next == expected[i];
    ASSERT_TRUE(reached) << "step " << i;
    s = expected[i];
  }
  EXPECT_TRUE(task.isGoal(s));
}

}  // namespace

// The plan is kept while the world does what it expects: over trials, the searches are the
// first decision of each trial plus one per outcome the plan did not expect, no more.
TEST(ReplanSearch, SearchesOnlyAfterADeviation) {
  const relational::Domain& d = blocks().domain;
  const PlanningTask task(d);
  ReplanPlanner p(task);
  const RuleSimulator sim(task);
  util::Rng world(7);
  std::size_t deviations = 0, decisions = 0, trials = 0, expected_searches = 0;
  for (; trials < 5; ++trials) {
    State s = d.state;
    bool planned = false;  // whether the last decision's plan goes on past this state
    for (std::size_t step = 0; step < 60 && !task.isGoal(s); ++step) {
      const std::size_t before = p.searches();
      const Decision dec = p.decide(s, Budget{});
      ASSERT_EQ(dec.status, DecisionStatus::Chosen);
      ++decisions;
      expected_searches += planned ? 0 : 1;
      EXPECT_EQ(p.searches() - before, planned ? 0u : 1u) << "trial " << trials << " step " << step;
      const std::vector<State> expected = p.expectedStates();
      s = sim.sample(s, *dec.action, world).next;
      const bool as_planned = s == expected.front();
      deviations += as_planned ? 0 : 1;
      planned = as_planned && expected.size() > 1;
    }
    EXPECT_TRUE(task.isGoal(s));
  }
  EXPECT_EQ(p.searches(), expected_searches);
  EXPECT_GT(deviations, 0u);           // the 1/4 outcomes happen
  EXPECT_LT(p.searches(), decisions);  // some steps follow a plan without a search
}

// On a deterministic domain (desktop p6 with each rule's likeliest outcome made certain) the
// world always does what the plan expects: one search, and the steps taken are its plan's.
TEST(ReplanSearch, FollowsItsOnePlanOnADeterministicDomain) {
  relational::Domain d = nidplan::testing::loadProblem(nidplan::testing::domainPath("desktop/p6"));
  for (relational::Rule& r : d.rules.rules)
    if (!r.is_default) {
      std::size_t best = 0;
      for (std::size_t k = 1; k < r.outcomes.size(); ++k)
        best = r.outcomes[k].probability > r.outcomes[best].probability ? k : best;
      r.outcomes = {r.outcomes[best]};
      r.outcomes[0].probability = 1.0;
      r.noise_probability = 0.0;
    }
  const PlanningTask task(d);
  const RuleSimulator sim(task);
  util::Rng world(1);
  ReplanPlanner kept(task);
  State s = d.state;
  std::vector<GroundAction> plan, taken;
  for (std::size_t step = 0; step < 30 && !task.isGoal(s); ++step) {
    const Decision dec = kept.decide(s, Budget{});
    ASSERT_EQ(dec.status, DecisionStatus::Chosen);
    if (step == 0)
      plan = dec.plan;
    taken.push_back(*dec.action);
    s = sim.sample(s, *dec.action, world).next;
  }
  EXPECT_TRUE(task.isGoal(s));
  EXPECT_GT(taken.size(), 1u);
  EXPECT_EQ(taken, plan);
  EXPECT_EQ(kept.searches(), 1u);
}

// Both queues give plans that reach the goal in the determinization; the helpful actions' queue
// reaches it with fewer expansions on the small blocksworld, in both determinizations.
TEST(ReplanSearch, PreferredQueueFindsValidPlansWithFewerExpansions) {
  const relational::Domain& d = blocks().domain;
  const PlanningTask task(d);
  for (const double min_probability : {0.0, 0.25}) {
    for (const int heuristic : {0, 1}) {
      std::size_t expansions[2] = {0, 0};
      for (const bool preferred : {false, true}) {
        ReplanPlanner p(task);
        p.parameters().set("min_probability", min_probability);
        p.parameters().set("heuristic", heuristic);
        p.parameters().set("preferred", preferred);
        ASSERT_EQ(p.decide(d.state, Budget{}).status, DecisionStatus::Chosen);
        expectValidPlan(task, p, d.state);
        expansions[preferred] = p.expansions();
      }
      EXPECT_LT(expansions[1], expansions[0])
          << "min_probability " << min_probability << " heuristic " << heuristic;
    }
  }
}

// A search stopped by its expansion budget is resumed by the next one from the same state: the
// searches, 5 expansions each, end with the plan one search without a bound finds, after as many
// expansions in all. Without resume, each starts over and none gets there.
TEST(ReplanSearch, ResumesASearchStoppedByItsBudget) {
  const relational::Domain& d = blocks().domain;
  const PlanningTask task(d);
  ReplanPlanner whole(task);
  ASSERT_EQ(whole.decide(d.state, Budget{}).status, DecisionStatus::Chosen);
  ASSERT_GT(whole.expansions(), 10u);  // more than two budgets of 5
  Budget five;
  five.samples = 5;
  ReplanPlanner resumed(task);
  Decision dec;
  std::size_t calls = 0;
  while (calls < 1000) {
    ++calls;
    dec = resumed.decide(d.state, five);
    if (dec.status == DecisionStatus::Chosen)
      break;
    EXPECT_NE(dec.reason.find("stopped after 5 expansions"), std::string::npos) << dec.reason;
  }
  ASSERT_EQ(dec.status, DecisionStatus::Chosen);
  EXPECT_EQ(resumed.plannedActions(), whole.plannedActions());
  EXPECT_EQ(resumed.expansions(), whole.expansions());
  EXPECT_EQ(resumed.resumedSearches(), calls - 1);
  EXPECT_EQ(calls, (whole.expansions() + 4) / 5);
  ReplanPlanner over(task);
  over.parameters().set("resume", false);
  for (std::size_t i = 0; i < calls; ++i)
    EXPECT_NE(over.decide(d.state, five).status, DecisionStatus::Chosen);
  EXPECT_EQ(over.resumedSearches(), 0u);
}

TEST(ReplanSearch, DeclaresItsParameters) {
  const PlanningTask task(blocks().domain);
  ReplanPlanner p(task);
  for (const char* name :
       {"heuristic", "samples", "min_probability", "matched_heuristic", "preferred", "resume"})
    EXPECT_TRUE(p.parameters().has(name)) << name;
  EXPECT_THROW(p.parameters().setFromString("preferred=2"), std::exception);
}
