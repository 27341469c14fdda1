// The successor index proposes the actions to test for coverage; what it proposes must leave
// the applicable actions, their covering rules and substitutions, and their order exactly as
// testing every ground action gives them, on every test domain.

#include "nidplan/planning/successor_index.h"

#include <gtest/gtest.h>

#include "planning_fixtures.h"
#include "planning_walks.h"
#include "support/ippc_problems.h"

using namespace nidplan;
using namespace nidplan::planning;

namespace {

// The number of states where the index proposed fewer actions than there are (so that a test
// on a domain where it proposes everything does not pass for the wrong reason).
std::size_t expectSameSuccessors(const relational::Domain& d, std::size_t states,
                                 const std::string& what) {
  const PlanningTask task(d);
  std::size_t pruned = 0;
  for (const relational::State& s : nidplan::testing::walkStates(task, d.state, states, 7)) {
    const auto fast = task.applicable(s), scan = task.applicableByScan(s);
    EXPECT_EQ(fast.size(), scan.size()) << what;
    if (fast.size() != scan.size())
      return pruned;
    for (std::size_t i = 0; i < fast.size(); ++i) {
      EXPECT_EQ(fast[i].action, scan[i].action) << what;
      EXPECT_EQ(fast[i].covering.rule, scan[i].covering.rule) << what;
      EXPECT_TRUE(fast[i].covering.sub == scan[i].covering.sub) << what;
    }
    pruned += task.successorIndex().candidates(s).size() < task.actions().size() ? 1 : 0;
  }
  return pruned;
}

}  // namespace

TEST(SuccessorIndex, GivesTheSuccessorsOfTheFullScanOnTheShippedDomains) {
  for (const std::string problem :
       {"desktop/p4", "desktop/p6", "desktop/p10", "desktop/p20", "robot_table"}) {
    const relational::Domain d =
        nidplan::testing::loadProblem(nidplan::testing::domainPath(problem));
    expectSameSuccessors(d, 300, problem);
  }
}

TEST(SuccessorIndex, GivesTheSuccessorsOfTheFullScanOnAConvertedProblem) {
  const auto conv = nidplan::testing::convertPpddl(
      nidplan::testing::dataPath("ppddl/small_triangle_tireworld.pddl"), "");
  // the car is at one place: the moves from every other place are never proposed
  EXPECT_EQ(expectSameSuccessors(conv.domain, 300, "small triangle tireworld"), 300u);
}

TEST(SuccessorIndex, GivesTheSuccessorsOfTheFullScanOnTheIppcBlocksWorlds) {
  NIDPLAN_SKIP_WITHOUT_IPPC();
  for (const std::string set : {"blocksworld", "ex-blocksworld"}) {
    const std::string dir = nidplan::testing::ippcFile("ippc2008/" + set + "/");
    const auto conv = nidplan::testing::convertPpddl(dir + "domain.pddl", dir + "p03.pddl");
    EXPECT_EQ(expectSameSuccessors(conv.domain, 300, set), 300u) << set;
  }
}

TEST(SuccessorIndex, ProposesEveryActionOfARuleWithoutAWatchableLiteral) {
  relational::Domain d = nidplan::testing::loadProblem(nidplan::testing::domainPath("desktop/p4"));
  // a rule whose context holds nothing positive over its action's arguments (only negations)
  for (relational::Rule& r : d.rules.rules)
    if (!r.is_default)
      r.context.erase(std::remove_if(r.context.begin(), r.context.end(),
                                     [](const relational::Literal& l) { return l.positive(); }),
                      r.context.end());
  const PlanningTask task(d);
  EXPECT_EQ(task.successorIndex().unwatchedCount(), task.actions().size());
  expectSameSuccessors(d, 100, "desktop/p4 without positive context literals");
}
