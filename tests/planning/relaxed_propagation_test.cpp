// The relaxed costs propagate through a bucket per cost and stop once the goal atoms are
// settled; h_add, h_max and h_FF must equal what a heap over every atom gives (the generalized
// Dijkstra of Bonet & Geffner 2001 run to its fixpoint, ties by atom id), so that the searches
// built on them expand the same nodes and find the same plans.

#include <gtest/gtest.h>

#include <functional>
#include <queue>

#include "nidplan/planning/relaxed_heuristic.h"
#include "planning_fixtures.h"
#include "planning_walks.h"
#include "support/ippc_problems.h"

using namespace nidplan;
using namespace nidplan::planning;

namespace {

constexpr double kInf = RelaxedHeuristic::kInfinity;

// The reference: every operator on its own, a heap of (cost, atom), run until it is empty.
struct Reference {
  std::vector<double> cost;
  std::vector<std::int64_t> supporter;

  Reference(const RelaxedHeuristic& h, const relational::State& s, bool max) {
    const auto& ops = h.operators();
    cost.assign(h.atomCount(), kInf);
    supporter.assign(h.atomCount(), -1);
    std::vector<std::vector<std::size_t>> needing(h.atomCount());
    std::vector<std::size_t> remaining(ops.size());
    std::vector<double> sum(ops.size(), 0.0);
    for (std::size_t i = 0; i < ops.size(); ++i) {
      remaining[i] = ops[i].pre.size();
      for (std::uint32_t p : ops[i].pre)
        needing[p].push_back(i);
    }
    using Item = std::pair<double, std::uint32_t>;
    std::priority_queue<Item, std::vector<Item>, std::greater<Item>> queue;
    for (relational::GroundAtom a : s.facts())
      if (auto id = h.atomIndex(a)) {
        cost[*id] = 0.0;
        queue.push({0.0, *id});
      }
    for (const auto& [a, id] : h.negatedAtoms())
      if (!s.holds(a)) {
        cost[id] = 0.0;
        queue.push({0.0, id});
      }
    auto fire = [&](std::size_t i) {
      const double c = sum[i] + (ops[i].axiom ? 0.0 : 1.0);
      for (std::uint32_t a : ops[i].add)
        if (c < cost[a]) {
          cost[a] = c;
          supporter[a] = static_cast<std::int64_t>(i);
          queue.push({cost[a], a});
        }
    };
    for (std::size_t i = 0; i < ops.size(); ++i)
      if (remaining[i] == 0)
        fire(i);
    while (!queue.empty()) {
      const auto [c, a] = queue.top();
      queue.pop();
      if (c > cost[a])
        continue;
      for (std::size_t i : needing[a]) {
        sum[i] = max ? std::max(sum[i], c) : sum[i] + c;
        if (--remaining[i] == 0)
          fire(i);
      }
    }
  }

  double hFF(const RelaxedHeuristic& h) const {
    std::vector<char> used(h.operators().size(), 0), seen(cost.size(), 0);
    std::vector<std::uint32_t> open;
    for (std::uint32_t g : h.goalAtoms()) {
      if (cost[g] == kInf)
        return kInf;
      open.push_back(g);
    }
    double count = 0.0;
    while (!open.empty()) {
      const std::uint32_t a = open.back();
      open.pop_back();
      if (seen[a] || cost[a] == 0.0)
        continue;
      seen[a] = 1;
      const std::int64_t op = supporter[a];
      if (op < 0 || used[op])
        continue;
      used[op] = 1;
      count += h.operators()[op].axiom ? 0.0 : 1.0;
      for (std::uint32_t p : h.operators()[op].pre)
        open.push_back(p);
    }
    return count;
  }
};

// The number of states the reference found the goal reachable in (so that a domain where every
// state is a dead end does not pass for the wrong reason).
std::size_t expectSameHeuristics(const relational::Domain& d, std::size_t states,
                                 const std::string& what,
                                 const RelaxedHeuristic::Relaxation& relaxation = {}) {
  const PlanningTask task(d);
  RelaxedHeuristic h(task, d.state, relaxation);
  std::size_t finite = 0;
  for (const relational::State& s : nidplan::testing::walkStates(task, d.state, states, 11)) {
    const Reference add(h, s, false), max(h, s, true);
    double h_add = 0.0, h_max = 0.0;
    for (std::uint32_t g : h.goalAtoms()) {
      h_add += add.cost[g];
      h_max = std::max(h_max, max.cost[g]);
    }
    EXPECT_EQ(h.hAdd(s), h_add) << what;
    EXPECT_EQ(h.hMax(s), h_max) << what;
    EXPECT_EQ(h.hFF(s), add.hFF(h)) << what;
    finite += h_add < kInf ? 1 : 0;
  }
  return finite;
}

}  // namespace

TEST(RelaxedPropagation, EqualsTheFullHeapOnTheShippedDomains) {
  for (const std::string problem : {"desktop/p4", "desktop/p10", "desktop/p20", "robot_table"}) {
    const relational::Domain d =
        nidplan::testing::loadProblem(nidplan::testing::domainPath(problem));
    EXPECT_GT(expectSameHeuristics(d, 200, problem), 100u) << problem;
  }
}

TEST(RelaxedPropagation, EqualsTheFullHeapWithNegationAndDerivedAxioms) {
  // the axioms of clear and inhandNil cost 0: they settle in the bucket that reaches them
  RelaxedHeuristic::Relaxation relaxation;
  relaxation.negation_and_derived = true;
  for (const std::string problem : {"desktop/p4", "desktop/p10", "desktop/p20", "robot_table"}) {
    const relational::Domain d =
        nidplan::testing::loadProblem(nidplan::testing::domainPath(problem));
    EXPECT_GT(expectSameHeuristics(d, 200, problem, relaxation), 100u) << problem;
  }
}

TEST(RelaxedPropagation, EqualsTheFullHeapWithDeadEnds) {
  const auto conv = nidplan::testing::convertPpddl(
      nidplan::testing::dataPath("ppddl/small_triangle_tireworld.pddl"), "");
  // a flat tire without a spare is a dead end, even relaxed: some states have h = infinity
  const std::size_t finite = expectSameHeuristics(conv.domain, 300, "small triangle tireworld");
  EXPECT_GT(finite, 0u);
  EXPECT_LT(finite, 300u);
}

TEST(RelaxedPropagation, EqualsTheFullHeapOnTheIppcProblems) {
  NIDPLAN_SKIP_WITHOUT_IPPC();
  for (const std::string file :
       {"ippc2008/blocksworld/p05", "ippc2008/ex-blocksworld/p04", "ippc2006/tireworld/p05"}) {
    const std::string path = nidplan::testing::ippcFile(file + ".pddl");
    const std::string domain =
        nidplan::testing::ippcFile(file.substr(0, file.rfind('/')) + "/domain.pddl");
    const auto conv = nidplan::testing::convertPpddl(domain, path);
    EXPECT_GT(expectSameHeuristics(conv.domain, 200, file), 0u) << file;
  }
}
