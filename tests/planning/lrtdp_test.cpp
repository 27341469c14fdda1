// Labelled RTDP with a value table kept across rounds, on the small triangle tireworld
// (tests/data/ppddl): the long way with spares reaches the goal every time, the short way through
// m (no spare there) half the time. Also the round hook that tells planners where a session
// stands, and the policy the probe keeps where no dead end is met.

#include "nidplan/planning/lrtdp.h"

#include <gtest/gtest.h>

#include "nidplan/planning/registry.h"
#include "nidplan/planning/trials.h"
#include "nidplan/relational/io/ppddl.h"
#include "nidplan/relational/io/ppddl_to_nid.h"
#include "planning_fixtures.h"

using namespace nidplan;
using namespace nidplan::planning;

namespace {

const relational::io::ConvertedProblem& tireworld() {
  return nidplan::testing::smallTriangleTireworld();
}

// the car at `place`, the tire as said, a spare carried or not; the spares as at the start
State at(const std::string& place, bool tire_ok, bool carrying) {
  const relational::Domain& d = tireworld().domain;
  State s = d.state;
  for (const std::string p : {"s", "m", "g", "a", "b", "c"})
    s.set(nidplan::testing::atom(d, "car_at", {p}), p == place);
  s.set(nidplan::testing::atom(d, "tire_ok", {}), tire_ok);
  s.set(nidplan::testing::atom(d, "carrying_spare", {}), carrying);
  s.derive(d.symbols);
  return s;
}

}  // namespace

// 60 rounds, the bound of hindsight_test: a planner that took the short way even a fifth of the
// time would fail it with probability above 0.95; the optimal policy never misses.
TEST(Lrtdp, ReachesTheSmallTriangleTireworldGoalAtTheOptimalRate) {
  const PlanningTask task(tireworld().domain);
  auto p = makePlanner("lrtdp", task);
  TrialSettings ts;
  ts.trials = 60;
  ts.max_steps = 40;
  ts.seed = 1234;
  const TrialResults r = runTrials(task, *p, tireworld().domain.state, ts);
  EXPECT_GE(r.summary.successes, 58u) << "of 60";
  // the first move of every round is the long way's
  for (const TrialRecord& t : r.trials)
    EXPECT_EQ(t.steps.front().action_name, "drive(s a)");
}

// A flat tire at m, where no spare lies, is a dead end: worth the cost of giving up, and solved
// on sight; the start is not, and is solved by the first decision (the problem is small).
TEST(Lrtdp, ValuesDeadEndsAtTheGiveUpCostAndSolvesTheStart) {
  const PlanningTask task(tireworld().domain);
  LrtdpPlanner p(task);
  p.parameters().set("dead_end_cost", 500);
  EXPECT_EQ(p.value(at("m", false, false)), 500.0);
  EXPECT_TRUE(p.solved(at("m", false, false)));
  EXPECT_FALSE(p.solved(at("m", false, true)));  // a spare carried: fit it, then drive on
  const State& start = tireworld().domain.state;
  const Decision d = p.decide(start, Budget{});
  ASSERT_EQ(d.status, DecisionStatus::Chosen);
  EXPECT_TRUE(p.solved(start));
  // the long way: four drives at least, and far less than a risk of the dead end would cost
  EXPECT_GE(p.value(start), 4.0);
  EXPECT_LT(p.value(start), 20.0);
  EXPECT_DOUBLE_EQ(d.value, p.value(start));
}

// The table kept across rounds gives the decisions that a planner computing them afresh gives:
// in every state the rounds met, a new planner run to convergence there chooses the same action;
// and a decision in a solved state runs no trial.
TEST(Lrtdp, KeptValuesDecideAsRecomputedOnes) {
  const PlanningTask task(tireworld().domain);
  LrtdpPlanner kept(task);
  TrialSettings ts;
  ts.trials = 30;
  ts.max_steps = 40;
  ts.seed = 77;
  const TrialResults r = runTrials(task, kept, tireworld().domain.state, ts);
  std::size_t checked = 0;
  const RuleSimulator sim(task);
  for (const TrialRecord& t : r.trials) {
    util::Rng world(util::Rng::derive(ts.seed, 2 * (&t - r.trials.data()) + 1));
    State s = tireworld().domain.state;
    for (const StepRecord& step : t.steps) {
      LrtdpPlanner fresh(task);
      const Decision again = fresh.decide(s, Budget{});
      ASSERT_EQ(again.status, DecisionStatus::Chosen);
      EXPECT_EQ(task.actionName(*again.action), step.action_name);
      const Decision cached = kept.decide(s, Budget{});
      EXPECT_EQ(cached.samples, 0u) << "a solved state runs no trial";
      EXPECT_EQ(task.actionName(*cached.action), step.action_name);
      ++checked;
      s = sim.sample(s, step.action, world).next;  // the world's draws as runTrials made them
    }
  }
  EXPECT_GT(checked, 120u);  // 30 rounds of at least four steps
  // the table holds the states met and their successors, no more than the problem has
  EXPECT_LE(kept.cachedStates(), 6u * 2u * 2u * 8u);
}

// Where no dead end is met (desktop p6), the probe plans as FF-Replan and keeps its plans as a
// policy keyed by state: a second round in the same world follows it, with the same actions and
// no search, and the policy does not grow.
TEST(Lrtdp, FollowsTheKeptPolicyWhereNoDeadEndIsMet) {
  const relational::Domain d =
      nidplan::testing::loadProblem(nidplan::testing::domainPath("desktop/p6"));
  const PlanningTask task(d);
  LrtdpPlanner p(task);
  TrialSettings ts;
  ts.trials = 1;
  ts.seed = 5;
  const TrialResults first = runTrials(task, p, d.state, ts);
  ASSERT_EQ(first.summary.successes, 1u);
  EXPECT_FALSE(p.deadEndMet());
  const std::size_t policy = p.policyStates();
  EXPECT_GE(policy, first.trials[0].steps.size());
  const TrialResults second = runTrials(task, p, d.state, ts);
  ASSERT_EQ(second.trials[0].steps.size(), first.trials[0].steps.size());
  for (std::size_t i = 0; i < first.trials[0].steps.size(); ++i)
    EXPECT_EQ(second.trials[0].steps[i].action, first.trials[0].steps[i].action) << i;
  EXPECT_EQ(p.policyStates(), policy);
  // on the triangle the first plan's outcomes hold a dead end: the probe is off from there on
  const PlanningTask triangle(tireworld().domain);
  LrtdpPlanner q(triangle);
  q.decide(tireworld().domain.state, Budget{});
  EXPECT_TRUE(q.deadEndMet());
}

namespace {

// records what runTrials tells it at each round, then takes the first applicable action
class RoundRecorder : public Planner {
 public:
  explicit RoundRecorder(const PlanningTask& t) : Planner(t) {}
  std::string name() const override { return "recorder"; }
  Decision decide(const State& s, const Budget& b) override {
    (void)b;
    Decision d;
    const auto actions = task_->applicableActions(s);
    if (actions.empty())
      return d;  // NoApplicableAction
    d.status = DecisionStatus::Chosen;
    d.action = task_->actions()[actions.front()];
    return d;
  }
  void beginRound(const Round& r) override { rounds.push_back(r); }
  std::vector<Round> rounds;
};

}  // namespace

TEST(Lrtdp, RunTrialsTellsThePlannerWhereTheSessionStands) {
  const PlanningTask task(tireworld().domain);
  RoundRecorder p(task);
  TrialSettings ts;
  ts.trials = 3;
  ts.max_steps = 2;
  ts.first_round = 4;
  ts.session_rounds = 10;
  ts.session_seconds = 1e6;
  runTrials(task, p, tireworld().domain.state, ts);
  ASSERT_EQ(p.rounds.size(), 3u);
  for (std::size_t k = 0; k < 3; ++k) {
    EXPECT_EQ(p.rounds[k].index, 4 + k);
    EXPECT_EQ(p.rounds[k].left, 6 - k);
    EXPECT_LE(p.rounds[k].seconds_left, 1e6);
    EXPECT_GT(p.rounds[k].seconds_left, 1e6 - 60);
  }
  // without a session: trial k of n is round k, n - k left, no time limit
  RoundRecorder q(task);
  ts.first_round = 0;
  ts.session_rounds = 0;
  ts.session_seconds = std::numeric_limits<double>::infinity();
  runTrials(task, q, tireworld().domain.state, ts);
  ASSERT_EQ(q.rounds.size(), 3u);
  EXPECT_EQ(q.rounds[2].index, 2u);
  EXPECT_EQ(q.rounds[2].left, 1u);
  EXPECT_TRUE(std::isinf(q.rounds[2].seconds_left));
}

// A probe search that its budget (5 expansions a decision here, where a plan from the start
// takes about 20) stops before a plan is kept, and a later decision from the same state (the
// next round's first) goes on with it until it has a plan, which the policy keeps.
TEST(Lrtdp, ProbeSearchGoesOnAcrossRounds) {
  const relational::io::ConvertedProblem& conv = nidplan::testing::smallBlocksworld();
  const PlanningTask task(conv.domain);
  TrialSettings ts;
  ts.trials = 1;
  ts.max_steps = 60;
  ts.budget.samples = 5;
  LrtdpPlanner p(task);
  std::size_t successes = 0;
  for (std::size_t round = 0; round < 40; ++round) {
    ts.seed = round;
    ts.first_round = round;
    successes += runTrials(task, p, conv.domain.state, ts).summary.successes;
  }
  ASSERT_NE(p.probePlanner(), nullptr);
  EXPECT_FALSE(p.deadEndMet());
  EXPECT_GT(p.probePlanner()->resumedSearches(), 0u);
  EXPECT_GT(p.policyStates(), 0u);
  EXPECT_GE(successes, 36u);
}

TEST(Lrtdp, DeclaresItsParametersWithRanges) {
  const PlanningTask task(tireworld().domain);
  LrtdpPlanner p(task);
  for (const char* name :
       {"samples", "heuristic", "dead_end_cost", "epsilon", "max_states", "max_horizon", "probe",
        "probe_probability", "probe_heuristic", "probe_round_time"})
    EXPECT_TRUE(p.parameters().has(name)) << name;
  EXPECT_THROW(p.parameters().setFromString("heuristic=2"), std::exception);
  EXPECT_THROW(p.parameters().setFromString("dead_end_cost=0"), std::exception);
  EXPECT_THROW(p.parameters().setFromString("samples=0"), std::exception);
  EXPECT_THROW(p.parameters().setFromString("probe_probability=1.5"), std::exception);
  EXPECT_THROW(p.parameters().setFromString("probe_heuristic=2"), std::exception);
}
