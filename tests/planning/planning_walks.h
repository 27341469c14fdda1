#pragma once
// States for tests that compare two ways of computing the same thing: the ones a seeded random
// walk of the rule simulator visits from a problem's start, restarting at the goal or a dead end.

#include <string>
#include <vector>

#include "nidplan/planning/simulator.h"
#include "nidplan/relational/io/ppddl.h"
#include "nidplan/relational/io/ppddl_to_nid.h"
#include "nidplan/util/random.h"

namespace nidplan::testing {

inline std::vector<relational::State> walkStates(const planning::PlanningTask& task,
                                                 const relational::State& start, std::size_t n,
                                                 std::uint64_t seed) {
  std::vector<relational::State> out;
  util::Rng rng(seed);
  const planning::RuleSimulator sim(task);
  relational::State s = start;
  while (out.size() < n) {
    out.push_back(s);
    const auto applicable = task.applicableByScan(s);
    if (applicable.empty() || task.isGoal(s)) {
      s = start;
      continue;
    }
    const auto& a = applicable[rng.below(applicable.size())];
    s = sim.sample(s, task.actions()[a.action], rng).next;
  }
  return out;
}

/// A PPDDL problem converted into NID rules (the domain from the problem's folder when the file
/// defines none).
inline relational::io::ConvertedProblem convertPpddl(const std::string& domain_file,
                                                     const std::string& problem_file) {
  auto [d, p] = relational::io::ppddl::readPpddl(domain_file, problem_file);
  return relational::io::convertToNid(d, p);
}

}  // namespace nidplan::testing
