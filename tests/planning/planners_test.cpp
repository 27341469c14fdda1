// Closed-loop performance of the planners on the desktop world, and their reproducibility.

#include <gtest/gtest.h>

#include "nidplan/planning/prada.h"
#include "nidplan/planning/registry.h"
#include "nidplan/planning/trials.h"
#include "planning_fixtures.h"

using namespace nidplan;
using namespace nidplan::planning;

namespace {

TrialResults run(const std::string& problem, const std::string& planner_name, std::size_t trials,
                 std::vector<std::string> settings = {}, std::uint64_t seed = 1234) {
  static std::map<std::string, relational::Domain> domains;
  auto it = domains.find(problem);
  if (it == domains.end())
    it = domains
             .emplace(problem, nidplan::testing::loadProblem(nidplan::testing::domainPath(problem)))
             .first;
  const PlanningTask task(it->second);
  auto planner = makePlanner(planner_name, task);
  for (const std::string& s : settings)
    planner->parameters().setFromString(s);
  TrialSettings ts;
  ts.trials = trials;
  ts.max_steps = 50;
  ts.seed = seed;
  return runTrials(task, *planner, it->second.state, ts);
}

}  // namespace

TEST(Planners, PradaReachesTheSixObjectTowerInNineOfTenTrials) {
  // 4 steps among 6 objects: about 1 in 550 sampled sequences hits the goal at the first
  // decision, so this takes 2000 samples (libPRADA's demo value 500 finds it about half the time).
  const TrialResults r = run("desktop/p6", "prada", 50, {"samples=2000"});
  EXPECT_GE(r.summary.success_rate, 0.9) << r.summary.successes << " of 50";
}

TEST(Planners, AdaptivePradaSolvesTheFourObjectTower) {
  const TrialResults r = run("desktop/p4", "aprada", 20);
  EXPECT_GE(r.summary.success_rate, 0.9);
}

TEST(Planners, UctSolvesTheFourObjectTower) {
  const TrialResults r = run("desktop/p4", "uct", 20);
  EXPECT_GE(r.summary.success_rate, 0.9);
}

TEST(Planners, SstSolvesTheFourObjectTowerWithAHorizonThatReachesIt) {
  const TrialResults r = run("desktop/p4", "sst", 20, {"horizon=4"});
  EXPECT_GE(r.summary.success_rate, 0.9);
  // libPRADA's SST horizon 2 cannot see a goal 4 steps away: it says so instead of guessing
  const TrialResults short_sighted = run("desktop/p4", "sst", 3);
  EXPECT_EQ(short_sighted.summary.successes, 0u);
  EXPECT_EQ(short_sighted.trials[0].end, "no-sensible-action");
}

TEST(Planners, RandomBaselineDoesMarkedlyWorse) {
  const TrialResults prada = run("desktop/p6", "prada", 30, {"samples=2000"});
  const TrialResults random = run("desktop/p6", "random", 30);
  EXPECT_LE(random.summary.success_rate, prada.summary.success_rate - 0.4);
  // and where it succeeds, it needs far more steps
  double prada_steps = 0, random_steps = 0;
  std::size_t np = 0, nr = 0;
  for (const auto& t : prada.trials) {
    if (!t.success)
      continue;
    prada_steps += static_cast<double>(t.steps.size());
    ++np;
  }
  for (const auto& t : random.trials) {
    if (!t.success)
      continue;
    random_steps += static_cast<double>(t.steps.size());
    ++nr;
  }
  if (nr > 0) {
    EXPECT_GT(random_steps / nr, 2.0 * prada_steps / np);
  }
}

TEST(Planners, SameSeedSameTrialsDifferentSeedDifferentTrials) {
  for (const std::string p : {"prada", "uct", "random"}) {
    const TrialResults a = run("desktop/p4", p, 4, {}, 7);
    const TrialResults b = run("desktop/p4", p, 4, {}, 7);
    const TrialResults c = run("desktop/p4", p, 4, {}, 8);
    bool differs = false;
    for (std::size_t k = 0; k < a.trials.size(); ++k) {
      ASSERT_EQ(a.trials[k].steps.size(), b.trials[k].steps.size()) << p;
      for (std::size_t i = 0; i < a.trials[k].steps.size(); ++i) {
        EXPECT_EQ(a.trials[k].steps[i].action_name, b.trials[k].steps[i].action_name) << p;
        EXPECT_EQ(a.trials[k].steps[i].outcome, b.trials[k].steps[i].outcome) << p;
      }
      differs = differs || a.trials[k].steps.size() != c.trials[k].steps.size() ||
                a.trials[k].reward != c.trials[k].reward;
    }
    EXPECT_TRUE(differs) << p;
  }
}

TEST(Planners, ReportWhyNothingWasChosen) {
  const relational::Domain d =
      nidplan::testing::loadProblem(nidplan::testing::domainPath("desktop/p4"));
  const PlanningTask task(d);
  // a state where the hand is empty and every object is covered: nothing applies
  relational::State stuck(d.objects.size());
  stuck.set(nidplan::testing::atom(d, "table", {"60"}), true);
  stuck.derive(d.symbols);
  for (const PlannerEntry& e : plannerRegistry()) {
    auto p = e.make(task);
    const Decision dec = p->decide(stuck, Budget{});
    EXPECT_EQ(dec.status, DecisionStatus::NoApplicableAction) << e.name;
    EXPECT_FALSE(dec.action.has_value());
    EXPECT_FALSE(dec.reason.empty());
  }
  // the goal already holds
  relational::State done = d.state;
  done.set(nidplan::testing::atom(d, "on", {"61", "60"}), false);
  done.set(nidplan::testing::atom(d, "on", {"62", "60"}), false);
  done.set(nidplan::testing::atom(d, "on", {"61", "62"}), true);
  done.set(nidplan::testing::atom(d, "on", {"62", "63"}), true);
  done.derive(d.symbols);
  for (const PlannerEntry& e : plannerRegistry())
    EXPECT_EQ(e.make(task)->decide(done, Budget{}).status, DecisionStatus::GoalReached) << e.name;
}

TEST(Planners, PradaReturnsItsWholePlan) {
  const relational::Domain d =
      nidplan::testing::loadProblem(nidplan::testing::domainPath("desktop/p4"));
  const PlanningTask task(d);
  PradaPlanner prada(task);
  prada.parameters().set("samples", 2000);
  const Decision dec = prada.decide(d.state, Budget{});
  ASSERT_EQ(dec.status, DecisionStatus::Chosen);
  std::vector<std::string> plan;
  for (const auto& a : dec.plan)
    plan.push_back(task.actionName(a));
  EXPECT_EQ(plan, (std::vector<std::string>{"grab(62)", "puton(63)", "grab(61)", "puton(62)"}));
  EXPECT_EQ(dec.samples, 2000u);
}

// A-PRADA's time budget covers its drops too: out of time, it keeps PRADA's plan as sampled.
// The state is one puton(62) from the goal (61 in the hand, 62 on 63), so a sampled plan often
// reaches the goal late and a drop brings it forward.
TEST(Planners, AdaptivePradaOutOfTimeKeepsThePlanUndropped) {
  const relational::Domain d =
      nidplan::testing::loadProblem(nidplan::testing::domainPath("desktop/p4"));
  const PlanningTask task(d);
  using nidplan::testing::atom;
  relational::State near = d.state;
  near.set(atom(d, "on", {"61", "60"}), false);
  near.set(atom(d, "inhand", {"61"}), true);
  near.set(atom(d, "on", {"62", "60"}), false);
  near.set(atom(d, "on", {"62", "63"}), true);
  near.derive(d.symbols);
  Budget none;
  none.seconds = 0.0;  // every planner still draws one sample
  int chosen = 0, dropped = 0;
  for (std::uint64_t seed = 1; seed <= 30; ++seed) {
    SCOPED_TRACE(seed);
    PradaPlanner prada(task, false), aprada(task, true), timed(task, true);
    for (PradaPlanner* p : {&prada, &aprada, &timed}) {
      p->parameters().set("horizon", 5);
      p->seed(seed);
    }
    timed.parameters().set("samples", 1);  // the same one sample, and time to drop it
    timed.parameters().set("rounds", 1);
    const Decision once = prada.decide(near, none), a = aprada.decide(near, none),
                   with_time = timed.decide(near, Budget{});
    ASSERT_EQ(a.status, once.status);
    if (once.status != DecisionStatus::Chosen)
      continue;
    ++chosen;
    EXPECT_EQ(a.plan, once.plan);
    EXPECT_EQ(a.samples, 1u);
    if (with_time.plan.size() < once.plan.size())
      ++dropped;
  }
  EXPECT_GT(chosen, 0);
  EXPECT_GT(dropped, 0);  // with time, the drops happen: without it they were skipped
}

// PRADA's value of fixed sequences, worked out by hand on the coins (every context static, so
// each rule applies with certainty): the goal heads(a) red(a) with reward 1, the discounted sum
// over t = 0..4 (horizon 4, discount 0.95) of P(heads(a)) P(red(a)). flip(a) makes heads(a)
// with 0.6 and tails with 0.3 (0.1 noise), paint(a) makes red(a) with 0.5: from P(heads) = 0,
// one flip gives 0.6 and a second 0.6 + 0.6 (1 - 0.6) + 0.3 (0 - 0.6) = 0.66.
TEST(Planners, PradaValuesFixedSequencesAsWorkedOutByHand) {
  const relational::Domain d = nidplan::testing::loadProblem(nidplan::testing::dataPath("coins"));
  const PlanningTask task(d);
  PradaPlanner prada(task);
  using nidplan::testing::actionIndex;
  const std::size_t flip = actionIndex(task, "flip(a)"), paint = actionIndex(task, "paint(a)"),
                    tally = actionIndex(task, "tally(a)");
  // P(goal) = 0.6 x 0.5 from t = 2 on: 0.3 (0.95^2 + 0.95^3 + 0.95^4)
  EXPECT_NEAR(prada.sequenceValue(d.state, {flip, paint}), 0.3 * (0.9025 + 0.857375 + 0.81450625),
              1e-12);
  // 0.66 x 0.5 from t = 3 on
  EXPECT_NEAR(prada.sequenceValue(d.state, {flip, flip, paint}), 0.33 * (0.857375 + 0.81450625),
              1e-12);
  // a tally changes neither heads nor red: it only delays the goal by one step
  EXPECT_NEAR(prada.sequenceValue(d.state, {flip, tally, flip, paint}), 0.33 * 0.81450625, 1e-12);
  // three flips: 0.66 + 0.6 (1 - 0.66) + 0.3 (0 - 0.66) = 0.666, then paint: 0.333 at t = 4
  EXPECT_NEAR(prada.sequenceValue(d.state, {flip, flip, flip, paint}), 0.333 * 0.81450625, 1e-12);
  // five actions stretch the horizon to 5: the same 0.333 at t = 5, 0.95^5 = 0.7737809375
  EXPECT_NEAR(prada.sequenceValue(d.state, {flip, flip, flip, tally, paint}), 0.333 * 0.7737809375,
              1e-12);
}

TEST(Planners, RegistryKnowsEveryPlannerAndRejectsOthers) {
  EXPECT_EQ(plannerNames(), "prada|aprada|uct|sst|replan|hindsight|lrtdp|random");
  const relational::Domain d =
      nidplan::testing::loadProblem(nidplan::testing::domainPath("desktop/p4"));
  const PlanningTask task(d);
  EXPECT_THROW(makePlanner("astar", task), util::InputError);
  for (const PlannerEntry& e : plannerRegistry())
    EXPECT_EQ(e.make(task)->name(), e.name);
}
