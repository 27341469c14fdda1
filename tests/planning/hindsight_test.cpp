// Determinization in hindsight on a small triangle tireworld (tests/data/ppddl), the domain
// built to trap planners that plan in one determinization: its optimal policy reaches the goal
// in every round, the short way only half the time.

#include "nidplan/planning/hindsight.h"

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

TrialSummary rounds(const std::string& planner, std::size_t n, std::uint64_t seed) {
  const PlanningTask task(tireworld().domain);
  auto p = makePlanner(planner, task);
  TrialSettings ts;
  ts.trials = n;
  ts.max_steps = 40;
  ts.seed = seed;
  return runTrials(task, *p, tireworld().domain.state, ts).summary;
}

}  // namespace

// 60 rounds: a planner that takes the short way even a fifth of the time would reach the goal in
// about 54 (90%) and fail the bound of 58 with probability above 0.95; the optimal policy never
// misses.
TEST(Hindsight, ReachesTheSmallTriangleTireworldGoalAtTheOptimalRate) {
  const TrialSummary h = rounds("hindsight", 60, 1234);
  EXPECT_GE(h.successes, 58u) << "of 60";
  // the single determinization takes the short way: about half
  const TrialSummary r = rounds("replan", 60, 1234);
  EXPECT_LE(r.successes, 45u) << "of 60";
  EXPECT_GE(r.successes, 15u) << "of 60";
}

TEST(Hindsight, AFutureIsDeterministicAndSolvedWithinItsDepth) {
  const PlanningTask task(tireworld().domain);
  HindsightPlanner p(task);
  const State& s = tireworld().domain.state;
  const auto a = p.solve(7, s, 40), b = p.solve(7, s, 40);
  ASSERT_TRUE(a.found);
  EXPECT_EQ(a.actions, b.actions);  // the same future, the same plan
  EXPECT_GE(a.actions.size(), 2u);  // the goal is two moves away at the least
  // no plan of one step: the goal is two moves away
  EXPECT_FALSE(p.solve(7, s, 1).found);
  // a future's plan avoids the drive to m, one of whose outcomes is a dead end ...
  for (std::uint64_t f = 1; f <= 40; ++f) {
    const auto plan = p.solve(f, s, 40);
    ASSERT_TRUE(plan.found) << f;  // the long way always works
    EXPECT_GT(plan.actions.size(), 2u) << f;
  }
  // ... unless told not to: then some futures flatten the tire at m, some do not
  p.parameters().set("avoid_dead_ends", 0);
  std::size_t short_way = 0;
  for (std::uint64_t f = 1; f <= 40; ++f) {
    const auto plan = p.solve(f, s, 40);
    ASSERT_TRUE(plan.found) << f;
    short_way += plan.actions.size() == 2 ? 1 : 0;
  }
  EXPECT_GT(short_way, 5u);
  EXPECT_LT(short_way, 35u);
}

TEST(Hindsight, DeclaresItsParametersWithRanges) {
  const PlanningTask task(tireworld().domain);
  HindsightPlanner p(task);
  for (const char* name : {"samples", "expansions", "heuristic", "max_horizon", "avoid_dead_ends",
                           "candidates", "dead_end_depth", "min_futures", "probe"})
    EXPECT_TRUE(p.parameters().has(name)) << name;
  EXPECT_THROW(p.parameters().setFromString("heuristic=2"), std::exception);
  EXPECT_THROW(p.parameters().setFromString("samples=0"), std::exception);
  EXPECT_THROW(p.parameters().setFromString("dead_end_depth=21"), std::exception);
  EXPECT_THROW(p.parameters().setFromString("min_futures=0"), std::exception);
}

namespace {

// tests/data/ppddl/deep_trap_tireworld.pddl, and its states written by their atoms
struct DeepTrap {
  relational::io::ConvertedProblem conv = [] {
    auto [d, pr] = relational::io::ppddl::readPpddl(
        nidplan::testing::dataPath("ppddl/deep_trap_tireworld.pddl"), "");
    return relational::io::convertToNid(d, pr);
  }();
  // the car at `place`, the tire as said, a spare carried or not, t's spare there or taken
  State at(const std::string& place, bool tire_ok, bool carrying, bool spare_at_t) const {
    const relational::Domain& d = conv.domain;
    State s = d.state;
    for (const std::string p : {"s", "t", "u", "g", "a", "b", "c"})
      s.set(nidplan::testing::atom(d, "car_at", {p}), p == place);
    s.set(nidplan::testing::atom(d, "tire_ok", {}), tire_ok);
    s.set(nidplan::testing::atom(d, "carrying_spare", {}), carrying);
    s.set(nidplan::testing::atom(d, "spare_at", {"t"}), spare_at_t);
    s.derive(d.symbols);
    return s;
  }
};

}  // namespace

// Each depth of dead end in the trap, from the flat tire at u (unreachable goal, depth 0) back
// to the flat tire at t with its spare still there (depth 3), and the start, which is none.
TEST(Hindsight, FindsDeadEndsOfEachDepth) {
  const DeepTrap trap;
  const PlanningTask task(trap.conv.domain);
  HindsightPlanner p(task);
  const State flat_at_u = trap.at("u", false, false, false);
  const State stuck_at_t = trap.at("t", true, false, false);     // only the road to u is left
  const State carrying_at_t = trap.at("t", false, true, false);  // only fitting it is left
  const State flat_at_t = trap.at("t", false, false, true);      // only picking t's spare is left
  EXPECT_TRUE(p.deadEnd(flat_at_u, 0));
  EXPECT_FALSE(p.deadEnd(stuck_at_t, 0));
  EXPECT_TRUE(p.deadEnd(stuck_at_t, 1));
  EXPECT_FALSE(p.deadEnd(carrying_at_t, 1));
  EXPECT_TRUE(p.deadEnd(carrying_at_t, 2));
  EXPECT_FALSE(p.deadEnd(flat_at_t, 2));
  EXPECT_TRUE(p.deadEnd(flat_at_t, 3));
  EXPECT_TRUE(p.deadEnd(flat_at_t, 5));  // a dead end of depth 3 is one of every greater depth
  EXPECT_FALSE(p.deadEnd(trap.conv.domain.state, 5));
  // a spare carried into t makes the flat tire there harmless
  EXPECT_FALSE(p.deadEnd(trap.at("t", false, true, true), 5));
}

// FF-Replan takes the way through t (one move shorter than the long way), which fails about half
// the time; hindsight at its defaults sees the trap and takes the long way, which reaches the
// goal every time.
TEST(Hindsight, AvoidsATrapDeeperThanOneStep) {
  const DeepTrap trap;
  const PlanningTask task(trap.conv.domain);
  TrialSettings ts;
  ts.trials = 40;
  ts.max_steps = 30;
  ts.seed = 99;
  auto h = makePlanner("hindsight", task), r = makePlanner("replan", task);
  EXPECT_EQ(runTrials(task, *h, trap.conv.domain.state, ts).summary.successes, 40u);
  EXPECT_LE(runTrials(task, *r, trap.conv.domain.state, ts).summary.successes, 30u);
}

// Where nothing is a dead end, hindsight's probe takes FF-Replan's steps: the same trials.
TEST(Hindsight, IsFfReplanWithoutDeadEnds) {
  const relational::Domain d =
      nidplan::testing::loadProblem(nidplan::testing::domainPath("desktop/p6"));
  const PlanningTask task(d);
  TrialSettings ts;
  ts.trials = 5;
  ts.seed = 5;
  auto h = makePlanner("hindsight", task), r = makePlanner("replan", task);
  const TrialResults a = runTrials(task, *h, d.state, ts), b = runTrials(task, *r, d.state, ts);
  ASSERT_EQ(a.trials.size(), b.trials.size());
  for (std::size_t t = 0; t < a.trials.size(); ++t) {
    ASSERT_EQ(a.trials[t].steps.size(), b.trials[t].steps.size()) << t;
    for (std::size_t i = 0; i < a.trials[t].steps.size(); ++i)
      EXPECT_EQ(a.trials[t].steps[i].action, b.trials[t].steps[i].action) << t << " " << i;
  }
  EXPECT_EQ(a.summary.successes, ts.trials);
}
