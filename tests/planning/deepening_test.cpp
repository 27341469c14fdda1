// The deepening defaults: PRADA, A-PRADA and UCT look farther (up to the steps left) before they
// give up, and when they do, they say whether the goal is unreachable or merely not found.

#include <gtest/gtest.h>

#include "nidplan/planning/registry.h"
#include "nidplan/planning/trials.h"
#include "nidplan/relational/io/prada_files.h"
#include "planning_fixtures.h"

using namespace nidplan;
using namespace nidplan::planning;

namespace {

// tests/data/corridor: the goal is six rooms away and each step succeeds half the time
const relational::Domain& corridor() {
  static const relational::Domain d =
      nidplan::testing::loadProblem(nidplan::testing::dataPath("corridor"));
  return d;
}

TrialResults trials(const std::string& planner, std::vector<std::string> settings, std::size_t n) {
  const PlanningTask task(corridor());
  auto p = makePlanner(planner, task);
  for (const auto& s : settings)
    p->parameters().setFromString(s);
  TrialSettings ts;
  ts.trials = n;
  ts.max_steps = 50;
  return runTrials(task, *p, corridor().state, ts);
}

}  // namespace

TEST(Deepening, TheOldDefaultsRefuseTheCorridorAndTheNewOnesReachIt) {
  for (const std::string planner : {"prada", "aprada", "uct"}) {
    SCOPED_TRACE(planner);
    // a horizon of 4 sees no goal six steps away: the old defaults stopped at once (UCT's also
    // ran its episodes to the horizon, with no heuristic at their ends)
    const TrialResults old =
        trials(planner,
               planner == "uct" ? std::vector<std::string>{"deepen=0", "heuristic=0"}
                                : std::vector<std::string>{"deepen=0"},
               3);
    EXPECT_EQ(old.summary.successes, 0u);
    EXPECT_EQ(old.trials[0].end, "no-sensible-action");
    EXPECT_TRUE(old.trials[0].steps.empty());
    // the same horizon, deepened: the goal in every trial (it takes about 12 steps of the 50)
    const TrialResults deep = trials(planner, {}, 10);
    EXPECT_EQ(deep.summary.successes, 10u);
    EXPECT_GE(deep.summary.mean_steps, 6.0);
  }
}

TEST(Deepening, PradaLowersItsThresholdWhenNoRaiseReachesIt) {
  // a threshold no sequence of up to 16 steps can pass (six successes in 16 tries come with
  // probability 0.89): the best raise seen is taken at half its size instead of giving up
  // (3000 samples: with 500, a 16-step sequence that raises P(goal) at all is sometimes missed)
  for (const std::string planner : {"prada", "aprada"}) {
    const TrialResults r =
        trials(planner, {"reward_threshold=0.95", "max_horizon=16", "samples=3000"}, 3);
    EXPECT_EQ(r.summary.successes, 3u) << planner;
  }
  const TrialResults refused =
      trials("prada", {"reward_threshold=0.95", "max_horizon=16", "deepen=0"}, 1);
  EXPECT_EQ(refused.trials[0].end, "no-sensible-action");
}

TEST(Deepening, SaysWhenTheGoalIsUnreachable) {
  relational::Domain d = corridor();
  relational::ObjectTable objects = d.objects;
  // room r has no door
  d.goal = relational::io::readGoal("1\nat(r)\n", "goal", d.symbols, objects);
  const PlanningTask task(d);
  for (const std::string planner : {"prada", "aprada", "uct", "hindsight"}) {
    auto p = makePlanner(planner, task);
    Budget b;
    b.steps_left = 20;
    const Decision dec = p->decide(d.state, b);
    EXPECT_EQ(dec.status, DecisionStatus::NoSensibleAction) << planner;
    EXPECT_EQ(dec.reason.rfind("unreachable: ", 0), 0u) << planner << ": " << dec.reason;
  }
}

TEST(Deepening, SaysWhenTheGoalIsFartherThanTheStepsLeft) {
  const PlanningTask task(corridor());
  for (const std::string planner : {"prada", "uct", "hindsight"}) {
    auto p = makePlanner(planner, task);
    Budget b;
    b.steps_left = 5;  // six rooms away
    const Decision dec = p->decide(corridor().state, b);
    EXPECT_EQ(dec.status, DecisionStatus::NoSensibleAction) << planner;
    EXPECT_EQ(dec.reason.rfind("unreachable within 5 steps: every plan needs at least 6", 0), 0u)
        << planner << ": " << dec.reason;
    // with the steps to do it, it is done
    b.steps_left = 40;
    EXPECT_EQ(p->decide(corridor().state, b).status, DecisionStatus::Chosen) << planner;
  }
}
