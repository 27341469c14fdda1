// PRADA's factored-frontier inference against the exact marginals, obtained by enumerating every
// outcome of a fixed action sequence, and against Monte Carlo runs of the rule simulator.

#include <gtest/gtest.h>

#include <cmath>

#include "nidplan/planning/prada.h"
#include "nidplan/planning/prada_model.h"
#include "nidplan/planning/simulator.h"
#include "planning_fixtures.h"

using namespace nidplan;
using namespace nidplan::planning;
using nidplan::testing::actionIndex;
using nidplan::testing::atom;

namespace {

/// Exact P(atom holds) (or E[value]) after each step, by enumerating all outcome branches.
std::vector<std::vector<double>> exactMarginals(const PlanningTask& task, const State& s,
                                                const std::vector<std::size_t>& seq,
                                                const std::vector<relational::GroundAtom>& atoms,
                                                const std::vector<bool>& is_value) {
  const RuleSimulator sim(task);
  std::vector<std::vector<double>> out(seq.size() + 1, std::vector<double>(atoms.size(), 0.0));
  std::function<void(const State&, std::size_t, double)> walk = [&](const State& st, std::size_t t,
                                                                    double p) {
    for (std::size_t i = 0; i < atoms.size(); ++i)
      out[t][i] += p * (is_value[i] ? st.value(atoms[i]) : (st.holds(atoms[i]) ? 1.0 : 0.0));
    if (t == seq.size())
      return;
    for (const Transition& b : sim.branches(st, task.actions()[seq[t]]))
      walk(b.next, t + 1, p * b.probability);
  };
  walk(s, 0, 1.0);
  return out;
}

}  // namespace

TEST(PradaInference, EqualsExactMarginalsWhenLiteralsAreIndependent) {
  const relational::Domain d = nidplan::testing::loadProblem(nidplan::testing::dataPath("coins"));
  const PlanningTask task(d);
  const PradaModel model(task, d.state, PradaModel::Settings{});
  const std::vector<std::size_t> seq = {
      actionIndex(task, "flip(a)"), actionIndex(task, "flip(b)"),  actionIndex(task, "paint(a)"),
      actionIndex(task, "flip(a)"), actionIndex(task, "tally(a)"), actionIndex(task, "tally(a)"),
      actionIndex(task, "paint(c)")};
  const std::vector<relational::GroundAtom> atoms = {
      atom(d, "heads", {"a"}), atom(d, "heads", {"b"}), atom(d, "heads", {"c"}),
      atom(d, "red", {"a"}),   atom(d, "red", {"c"}),   atom(d, "count", {"a"})};
  const std::vector<bool> is_value = {false, false, false, false, false, true};
  const auto exact = exactMarginals(task, d.state, seq, atoms, is_value);
  const auto approx = model.propagate(d.state, seq);
  ASSERT_EQ(approx.size(), exact.size());
  for (std::size_t t = 0; t < exact.size(); ++t)
    for (std::size_t i = 0; i < atoms.size(); ++i)
      EXPECT_NEAR(model.probability(atoms[i], approx[t]), exact[t][i], 1e-12)
          << "t=" << t << " i=" << i;
  // a value the factored frontier must get: heads(a) after flip, paint, flip = 0.6 + 0.1 * 0.6
  EXPECT_NEAR(model.probability(atoms[0], approx[4]), 0.66, 1e-12);
  // count(a): starts at 1; tally adds 1 w.p. 0.7, resets w.p. 0.2: E' = 0.8 E + 0.7
  EXPECT_NEAR(model.probability(atoms[5], approx[5]), 1.5, 1e-12);
  EXPECT_NEAR(model.probability(atoms[5], approx[6]), 1.9, 1e-12);
}

// Rule files print few digits, so a rule's probabilities may sum to 1.004: the simulator and
// PRADA both divide by the total, so they see one distribution (PRADA used the raw numbers).
TEST(PradaInference, RulesSummingNearOneAreNormalisedAlike) {
  relational::Domain d = nidplan::testing::loadProblem(nidplan::testing::dataPath("coins"));
  for (relational::Rule& r : d.rules.rules) {
    const double scale = 1.004 / r.probabilityTotal();
    for (relational::Outcome& o : r.outcomes)
      o.probability *= scale;
    r.noise_probability *= scale;
  }
  const PlanningTask task(d);
  const RuleSimulator sim(task);
  for (const char* a : {"flip(a)", "paint(a)", "tally(a)"}) {
    double total = 0.0;
    for (const Transition& b : sim.branches(d.state, task.actions()[actionIndex(task, a)]))
      total += b.probability;
    EXPECT_NEAR(total, 1.0, 1e-12) << a;
  }
  const PradaModel model(task, d.state, PradaModel::Settings{});
  const std::vector<std::size_t> seq = {actionIndex(task, "flip(a)"), actionIndex(task, "paint(a)"),
                                        actionIndex(task, "flip(a)"),
                                        actionIndex(task, "tally(a)")};
  const std::vector<relational::GroundAtom> atoms = {atom(d, "heads", {"a"}),
                                                     atom(d, "count", {"a"})};
  const auto exact = exactMarginals(task, d.state, seq, atoms, {false, true});
  const auto approx = model.propagate(d.state, seq);
  for (std::size_t t = 0; t < exact.size(); ++t)
    for (std::size_t i = 0; i < atoms.size(); ++i)
      EXPECT_NEAR(model.probability(atoms[i], approx[t]), exact[t][i], 1e-12)
          << "t=" << t << " i=" << i;
  EXPECT_NEAR(model.probability(atoms[0], approx[3]), 0.66, 1e-12);  // as with sums of exactly 1
}

TEST(PradaInference, WithinMonteCarloBandWhereContextsAreUncertain) {
  // desktop p4, the plan that builds the tower: every context after the first step depends on
  // uncertain literals (inhand, the derived clear and inhandNil), and the literals become
  // correlated (inhand(62) and on(62 63)), which the factored frontier ignores.
  // (Where a deictic reference has exclusive alternatives, e.g. grabbing 62 again from 63 or
  // from the table, PRADA's coverage product prod (1 - P(phi_r')) treats them as independent
  // and is off by far more than any band: an approximation of the method, not tested here.)
  const relational::Domain d =
      nidplan::testing::loadProblem(nidplan::testing::domainPath("desktop/p4"));
  const PlanningTask task(d);
  const std::vector<std::size_t> seq = {
      actionIndex(task, "grab(62)"), actionIndex(task, "puton(63)"), actionIndex(task, "grab(61)"),
      actionIndex(task, "puton(62)")};
  const std::vector<relational::GroundAtom> atoms = {
      atom(d, "inhand", {"62"}), atom(d, "on", {"62", "63"}), atom(d, "on", {"62", "60"}),
      atom(d, "inhand", {"61"}), atom(d, "on", {"61", "62"}), atom(d, "on", {"61", "60"}),
      atom(d, "clear", {"63"}),  atom(d, "clear", {"62"}),    atom(d, "inhandNil", {})};
  const std::vector<bool> is_value(atoms.size(), false);
  const auto exact = exactMarginals(task, d.state, seq, atoms, is_value);

  // Monte Carlo: 20000 simulated runs of the sequence
  const RuleSimulator sim(task);
  util::Rng rng(99);
  const int runs = 20000;
  std::vector<std::vector<double>> mc(seq.size() + 1, std::vector<double>(atoms.size(), 0.0));
  for (int r = 0; r < runs; ++r) {
    State s = d.state;
    for (std::size_t t = 0; t <= seq.size(); ++t) {
      for (std::size_t i = 0; i < atoms.size(); ++i)
        mc[t][i] += s.holds(atoms[i]) ? 1.0 : 0.0;
      if (t < seq.size())
        s = sim.sample(s, task.actions()[seq[t]], rng).next;
    }
  }
  auto band = [&](double p) { return 4.0 * std::sqrt(std::max(p * (1 - p), 1e-4) / runs); };
  for (std::size_t t = 0; t <= seq.size(); ++t)
    for (std::size_t i = 0; i < atoms.size(); ++i)
      EXPECT_NEAR(mc[t][i] / runs, exact[t][i], band(mc[t][i] / runs))
          << "simulator vs enumeration";

  PradaModel::Settings conditioned;
  conditioned.condition_on_context = true;
  const PradaModel libprada(task, d.state, PradaModel::Settings{});
  const PradaModel model(task, d.state, conditioned);
  const auto ff = model.propagate(d.state, seq);
  const auto ff_libprada = libprada.propagate(d.state, seq);
  double worst = 0.0, worst_libprada = 0.0;
  for (std::size_t t = 0; t <= seq.size(); ++t)
    for (std::size_t i = 0; i < atoms.size(); ++i) {
      const double p = mc[t][i] / runs;
      const double q = model.probability(atoms[i], ff[t]);
      // the first two steps have one uncertain literal each: the band alone
      const double slack = t <= 2 ? 0.0 : 0.05;
      EXPECT_NEAR(q, p, band(p) + slack) << "t=" << t << " atom " << i;
      worst = std::max(worst, std::fabs(q - exact[t][i]));
      worst_libprada = std::max(
          worst_libprada, std::fabs(libprada.probability(atoms[i], ff_libprada[t]) - exact[t][i]));
    }
  EXPECT_GT(worst, 1e-6);  // an approximation here, not exact
  // libPRADA's prior for the changed inhand(62) is its marginal, not 1: after put-on it says
  // 0.9 - 0.9 * 0.95 * 0.9 = 0.1305, where the truth is 0.9 * 0.05 = 0.045
  EXPECT_NEAR(libprada.probability(atoms[0], ff_libprada[2]), 0.1305, 1e-9);
  EXPECT_NEAR(exact[2][0], 0.045, 1e-12);
  EXPECT_NEAR(model.probability(atoms[0], ff[2]), 0.045, 1e-12);
  EXPECT_LT(worst, worst_libprada);
}

TEST(PradaInference, SequenceValueRewardsDroppingAUselessAction) {
  const relational::Domain d =
      nidplan::testing::loadProblem(nidplan::testing::domainPath("desktop/p4"));
  const PlanningTask task(d);
  PradaPlanner planner(task, true);
  const std::vector<std::size_t> plan = {
      actionIndex(task, "grab(62)"), actionIndex(task, "puton(63)"), actionIndex(task, "grab(61)"),
      actionIndex(task, "puton(62)")};
  std::vector<std::size_t> detour = plan;
  detour.insert(detour.begin() + 2, actionIndex(task, "grab(64)"));  // a detour: grabs the ball
  const double v = planner.sequenceValue(d.state, plan);
  const double w = planner.sequenceValue(d.state, detour);
  EXPECT_GT(v, w);
  // the plan's value: sum over t of gamma^t P(goal at t), goal only reachable at t = 4
  const auto m = planner.model(d.state).propagate(d.state, plan);
  const double p4 = planner.model(d.state).probability(atom(d, "on", {"61", "62"}), m[4]) *
                    planner.model(d.state).probability(atom(d, "on", {"62", "63"}), m[4]);
  EXPECT_NEAR(v, std::pow(0.95, 4) * p4, 1e-9);
}

// PRADA keeps its grounded network while the static part of the state stays; a static function
// (desktop's size, which the put-on rules compare) is part of it, so a changed size rebuilds.
TEST(PradaInference, ModelIsStaleWhenAStaticFunctionChanges) {
  const relational::Domain d =
      nidplan::testing::loadProblem(nidplan::testing::domainPath("desktop/p4"));
  const PlanningTask task(d);
  const PradaModel model(task, d.state, PradaModel::Settings{});
  EXPECT_TRUE(model.sameStatics(d.state));
  State resized = d.state;
  const relational::GroundAtom size61 = atom(d, "size", {"61"});
  ASSERT_TRUE(resized.hasValue(size61));
  resized.setValue(size61, resized.value(size61) == 1.0 ? 2.0 : 1.0);
  EXPECT_FALSE(model.sameStatics(resized));
  State moved = d.state;  // a fluent change keeps the network
  moved.set(atom(d, "inhand", {"61"}), !moved.holds(atom(d, "inhand", {"61"})));
  EXPECT_TRUE(model.sameStatics(moved));
}

// PRADA holds an integer_set value as a distribution over the range, so a value outside it (a
// missing one reads as 0, as the simulator takes it) has no representation: refused by name
// rather than planned with a distribution that is zero everywhere.
TEST(PradaInference, RefusesAFluentValueOutsideItsRange) {
  const relational::Domain d = nidplan::testing::loadProblem(nidplan::testing::dataPath("levels"));
  const PlanningTask task(d);
  try {
    const PradaModel model(task, d.state, PradaModel::Settings{});
    model.propagate(d.state, {});
    FAIL() << "level(b) has no value and PRADA went on";
  } catch (const util::InputError& e) {
    EXPECT_EQ(e.message(),
              "PRADA needs every value of 'level' inside its range, but level(b) is missing "
              "(read as 0): give it a value in the state file");
    EXPECT_EQ(e.where().file, nidplan::testing::dataPath("levels") + "/state.dat");
  }
  State full = d.state;
  full.setValue(atom(d, "level", {"b"}), 1.0);
  const PradaModel model(task, full, PradaModel::Settings{});
  const std::vector<std::size_t> raise_b = {actionIndex(task, "raise(b)")};
  const auto m = model.propagate(full, raise_b);
  EXPECT_NEAR(model.probability(atom(d, "level", {"b"}), m[1]), 0.9 * 2 + 0.1 * 1, 1e-12);
}
