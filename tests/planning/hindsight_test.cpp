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
  static const relational::io::ConvertedProblem p = [] {
    const std::string file = nidplan::testing::dataPath("ppddl/small_triangle_tireworld.pddl");
    auto [d, pr] = relational::io::ppddl::readPpddl(file, "");
    return relational::io::convertToNid(d, pr);
  }();
  return p;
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
  for (const char* name :
       {"samples", "expansions", "heuristic", "max_horizon", "avoid_dead_ends", "candidates"})
    EXPECT_TRUE(p.parameters().has(name)) << name;
  EXPECT_THROW(p.parameters().setFromString("heuristic=2"), std::exception);
  EXPECT_THROW(p.parameters().setFromString("samples=0"), std::exception);
}
