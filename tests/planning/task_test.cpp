// A planning task refuses rules no planner could sample from: each divides a rule's
// probabilities by their sum, so a rule built in code with none positive would give NaN.

#include "nidplan/planning/task.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "planning_fixtures.h"

using namespace nidplan;
using namespace nidplan::planning;

namespace {

relational::Domain desktop() {
  return nidplan::testing::loadProblem(nidplan::testing::domainPath("desktop/p4"));
}

// The index of the first rule that is not the default one (messages count rules from 1).
std::size_t firstActionRule(const relational::Domain& d) {
  for (std::size_t i = 0; i < d.rules.rules.size(); ++i)
    if (!d.rules.rules[i].is_default)
      return i;
  throw std::runtime_error("no action rule");
}

std::string refusal(const relational::Domain& d) {
  try {
    const PlanningTask task(d);
  } catch (const util::InputError& e) {
    return e.message();
  }
  return "";
}

}  // namespace

TEST(PlanningTask, AcceptsTheShippedRules) {
  const relational::Domain d = desktop();
  EXPECT_EQ(refusal(d), "");
}

TEST(PlanningTask, RefusesARuleWhoseProbabilitiesSumToZero) {
  relational::Domain d = desktop();
  const std::size_t i = firstActionRule(d);
  for (relational::Outcome& o : d.rules.rules[i].outcomes)
    o.probability = 0.0;
  d.rules.rules[i].noise_probability = 0.0;
  EXPECT_EQ(refusal(d), "rule " + std::to_string(i + 1) +
                            "'s probabilities do not sum to a positive number: it has no "
                            "outcome to sample");
}

TEST(PlanningTask, RefusesNegativeAndNonFiniteProbabilities) {
  const std::string expected_tail = " has a negative or non-finite probability";
  for (double bad : {-0.1, std::nan(""), double(INFINITY)}) {
    relational::Domain d = desktop();
    const std::size_t i = firstActionRule(d);
    d.rules.rules[i].outcomes.front().probability = bad;
    EXPECT_EQ(refusal(d), "rule " + std::to_string(i + 1) + expected_tail) << bad;
  }
  relational::Domain d = desktop();
  const std::size_t i = firstActionRule(d);
  d.rules.rules[i].noise_probability = -1e-9;
  EXPECT_EQ(refusal(d), "rule " + std::to_string(i + 1) + expected_tail);
}

TEST(PlanningTask, AZeroOutcomeBesideAPositiveOneIsFine) {
  relational::Domain d = desktop();
  const std::size_t i = firstActionRule(d);
  relational::Rule& r = d.rules.rules[i];
  ASSERT_GE(r.outcomes.size(), 1u);
  r.outcomes.front().probability = 0.0;
  r.noise_probability = 1.0 - r.probabilityTotal() + r.noise_probability;
  EXPECT_EQ(refusal(d), "");
}
