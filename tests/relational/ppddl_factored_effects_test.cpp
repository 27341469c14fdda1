// PPDDL: conditional effects over many independent conditions (a SysAdmin ring, each computer
// failing or recovering by its own state and its neighbour's) kept factored as conditional
// parts of the rules: the same successor distribution as the flat conversion where that one is
// possible, parts sampled independently, rules that grow with the ring (not 2^n), and the
// planners on rings of 10 and 30 computers, which the flat conversion refuses.

#include <gtest/gtest.h>

#include <cmath>
#include <map>

#include "nidplan/planning/registry.h"
#include "nidplan/planning/simulator.h"
#include "nidplan/planning/trials.h"
#include "nidplan/relational/io/ppddl.h"
#include "nidplan/relational/io/ppddl_to_nid.h"
#include "nidplan/relational/io/prada_files.h"
#include "nidplan/util/error.h"
#include "ppddl_reference_semantics.h"

using namespace nidplan;
using namespace nidplan::relational;
using namespace nidplan::relational::io;

namespace {

const std::string kData = std::string(NIDPLAN_TEST_DATA) + "/ppddl/";

struct Ring {
  ppddl::Domain d;
  ppddl::Problem p;
};

Ring readRing(int n) {
  auto [d, p] = ppddl::readPpddl(kData + "sysadmin_domain.pddl",
                                 kData + "sysadmin_ring" + std::to_string(n) + ".pddl");
  return {std::move(d), std::move(p)};
}

ConvertedProblem convertRing(const Ring& r, std::size_t factor_above) {
  ConversionLimits limits;
  limits.factor_above = factor_above;
  return convertToNid(r.d, r.p, limits);
}

// The state of `dom` in which exactly the computers of `up_mask` are up.
State ringState(const Domain& dom, int n, unsigned up_mask) {
  State s = dom.state;
  const SymbolId up = *dom.symbols.find("up");
  for (int i = 0; i < n; ++i) {
    const ObjectIndex o = *dom.objects.find("c" + std::to_string(i));
    s.set(makeAtom(up, &o, 1), (up_mask >> i) & 1);
  }
  s.derive(dom.symbols);
  return s;
}

// The successor distribution, keyed by the successor's facts and the step's reward.
std::map<std::pair<std::vector<GroundAtom>, double>, double> distribution(
    const planning::RuleSimulator& sim, const State& s, const GroundAction& a) {
  std::map<std::pair<std::vector<GroundAtom>, double>, double> out;
  for (const planning::Transition& t : sim.branches(s, a))
    out[{t.next.facts(), t.reward}] += t.probability;
  return out;
}

std::size_t partCount(const ConvertedProblem& c) {
  std::size_t n = 0;
  for (const Rule& r : c.domain.rules.rules)
    n += r.parts.size();
  return n;
}

}  // namespace

TEST(PpddlFactoredEffects, SameDistributionAsTheFlatConversion) {
  // four computers: nine conditions per reboot, which the flat conversion splits into rules
  const Ring ring = readRing(4);
  const ConvertedProblem flat = convertRing(ring, 16);
  const ConvertedProblem factored = convertRing(ring, 0);
  EXPECT_EQ(partCount(flat), 0u);
  EXPECT_EQ(partCount(factored), 4u * 3u * 3u);  // per reboot: three parts per other computer
  ASSERT_EQ(flat.domain.groundActions(), factored.domain.groundActions());
  planning::PlanningTask flat_task(flat.domain), factored_task(factored.domain);
  const planning::RuleSimulator flat_sim(flat_task), factored_sim(factored_task);
  std::size_t compared = 0;
  for (unsigned mask = 0; mask < 16; ++mask) {
    const State fs = ringState(flat.domain, 4, mask);
    const State gs = ringState(factored.domain, 4, mask);
    ASSERT_EQ(fs.facts(), gs.facts());
    for (const GroundAction& a : flat.domain.groundActions()) {
      SCOPED_TRACE(toString(a, flat.domain.symbols, flat.domain.objects) + " in state " +
                   std::to_string(mask));
      const auto expected = distribution(flat_sim, fs, a);
      const auto got = distribution(factored_sim, gs, a);
      ASSERT_EQ(got.size(), expected.size());
      for (const auto& [key, p] : expected) {
        ASSERT_TRUE(got.count(key));
        EXPECT_NEAR(got.at(key), p, 1e-12);
      }
      compared += factored_task.coverage().cover(gs, a).by_default ? 0 : 1;
    }
  }
  EXPECT_EQ(compared, 32u);  // each state with k computers down has k reboots: 4 * 2^3
}

TEST(PpddlFactoredEffects, SamplesDrawEachPartIndependently) {
  // chi-squared of sampled successors against the exact joint distribution (p = 1e-4)
  const ConvertedProblem c = convertRing(readRing(4), 0);
  planning::PlanningTask task(c.domain);
  const planning::RuleSimulator sim(task);
  const State s = ringState(c.domain, 4, 0b1010);  // c1 and c3 up
  for (const GroundAction& a : c.domain.groundActions()) {
    if (task.coverage().cover(s, a).by_default)
      continue;
    SCOPED_TRACE(toString(a, c.domain.symbols, c.domain.objects));
    const auto exact = distribution(sim, s, a);
    std::map<std::pair<std::vector<GroundAtom>, double>, double> counts;
    util::Rng rng(5);
    const int n = 40000;
    for (int i = 0; i < n; ++i) {
      const planning::Transition t = sim.sample(s, a, rng);
      counts[{t.next.facts(), t.reward}] += 1;
    }
    double chi2 = 0.0;
    for (const auto& [key, p] : exact)
      chi2 += std::pow(counts[key] - n * p, 2) / (n * p);
    EXPECT_EQ(counts.size(), exact.size());  // nothing sampled outside the distribution
    const double k = static_cast<double>(exact.size() - 1), z = 3.719;
    EXPECT_LT(chi2, k * std::pow(1.0 - 2.0 / (9.0 * k) + z * std::sqrt(2.0 / (9.0 * k)), 3.0));
  }
}

TEST(PpddlFactoredEffects, TenComputersSampleLikeThePpddlSemantics) {
  // marginals of each computer and the joint of two neighbours after reboot(c2), from the rules'
  // sampler and from a direct interpreter of PPDDL (five standard errors)
  const Ring ring = readRing(10);
  const ConvertedProblem c = convertToNid(ring.d, ring.p);
  ASSERT_GT(partCount(c), 0u);
  planning::PlanningTask task(c.domain);
  const planning::RuleSimulator sim(task);
  const nidplan::testing::PpddlInterpreter ref(ring.d, ring.p);
  GroundAction reboot;
  for (const GroundAction& a : c.domain.groundActions())
    if (toString(a, c.domain.symbols, c.domain.objects) == "reboot(c2)")
      reboot = a;
  const int n = 20000;
  std::vector<double> rules_up(10, 0.0), ref_up(10, 0.0);
  double rules_both = 0.0, ref_both = 0.0;  // c7 and c8 both down
  util::Rng rng(9), ref_rng(10);
  const SymbolId up = *c.domain.symbols.find("up");
  for (int i = 0; i < n; ++i) {
    const State next = sim.sample(c.domain.state, reboot, rng).next;
    const auto ref_next = ref.sample(ref.initial(), *ref.action("reboot"), {"c2"}, ref_rng).first;
    for (int k = 0; k < 10; ++k) {
      const ObjectIndex o = *c.domain.objects.find("c" + std::to_string(k));
      rules_up[k] += next.holds(makeAtom(up, &o, 1)) ? 1 : 0;
      ref_up[k] += ref_next.count("up c" + std::to_string(k)) ? 1 : 0;
    }
    const ObjectIndex c7 = *c.domain.objects.find("c7"), c8 = *c.domain.objects.find("c8");
    rules_both += !next.holds(makeAtom(up, &c7, 1)) && !next.holds(makeAtom(up, &c8, 1)) ? 1 : 0;
    ref_both += !ref_next.count("up c7") && !ref_next.count("up c8") ? 1 : 0;
  }
  auto close = [&](double a, double b) {
    const double p = (a + b) / (2.0 * n);
    return std::fabs(a - b) / n <= 5.0 * std::sqrt(2.0 * p * (1.0 - p) / n) + 1e-9;
  };
  for (int k = 0; k < 10; ++k)
    EXPECT_TRUE(close(rules_up[k], ref_up[k]))
        << "c" << k << ": " << rules_up[k] / n << " vs " << ref_up[k] / n;
  EXPECT_TRUE(close(rules_both, ref_both)) << rules_both / n << " vs " << ref_both / n;
  EXPECT_EQ(rules_up[2], n);  // the rebooted computer is up
  // c6 is down and recovers on its own with 0.05; c7 follows it, so it fails with 0.2
  EXPECT_NEAR(rules_up[6] / n, 0.05, 0.01);
  EXPECT_NEAR(rules_up[7] / n, 0.8, 0.02);
}

TEST(PpddlFactoredEffects, RulesGrowWithTheRingAndTheFlatFormIsRefused) {
  for (int n : {10, 30}) {
    SCOPED_TRACE(n);
    const Ring ring = readRing(n);
    const ConvertedProblem c = convertToNid(ring.d, ring.p);
    // a rule per reboot (and the default rule), three parts per other computer
    EXPECT_EQ(c.ground_actions, static_cast<std::size_t>(n));
    EXPECT_EQ(c.domain.rules.rules.size(), static_cast<std::size_t>(n + 1));
    EXPECT_EQ(partCount(c), static_cast<std::size_t>(n * 3 * (n - 1)));
    // the flat form would need a rule per assignment to 3(n - 1) conditions
    try {
      convertRing(ring, 1000);
      ADD_FAILURE() << "the flat conversion was not refused";
    } catch (const util::InputError& e) {
      EXPECT_EQ(std::string(e.what()),
                kData +
                    "sysadmin_domain.pddl:10:3: more than 16 distinct conditions in one "
                    "ground action: too many to split into rules");
    }
    // libPRADA's rule files cannot hold conditional parts: refused, not written half
    EXPECT_THROW(writeRules(c.domain.rules, c.domain.symbols, c.domain.objects), util::InputError);
  }
}

TEST(PpddlFactoredEffects, ThePlannersPlanTheRings) {
  for (int n : {10, 30}) {
    const Ring ring = readRing(n);
    const ConvertedProblem c = convertToNid(ring.d, ring.p);
    planning::PlanningTask task(c.domain);
    planning::TrialSettings settings;
    settings.trials = 3;
    settings.max_steps = 40;
    for (const std::string name : {"replan", "hindsight", "uct"}) {
      SCOPED_TRACE(name + " on " + std::to_string(n) + " computers");
      auto planner = planning::makePlanner(name, task);
      if (name == "hindsight")
        planner->parameters().set("samples", 8);
      if (name == "uct")
        planner->parameters().set("samples", 200);
      const planning::TrialResults r =
          planning::runTrials(task, *planner, c.domain.state, settings);
      for (const planning::TrialRecord& t : r.trials) {
        EXPECT_TRUE(t.end == "goal" || t.end == "max-steps") << t.end << ": " << t.reason;
        for (const planning::StepRecord& s : t.steps)
          EXPECT_EQ(s.action_name.rfind("reboot(", 0), 0u);
      }
      // rebooting what is down: the replanners reach the goal every time
      if (name != "uct") {
        EXPECT_EQ(r.summary.successes, 3u);
      }
    }
  }
}
