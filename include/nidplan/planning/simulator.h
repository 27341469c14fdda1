#pragma once
// The rule-based world simulator: samples a successor state from the rule that covers an action
// (NID rules' semantics, docs/planners.md), or lists the exact successor distribution.

#include <vector>

#include "nidplan/planning/task.h"
#include "nidplan/util/random.h"

namespace nidplan::planning {

struct Transition {
  State next;
  relational::Covering covering;
  int outcome = -1;          // index into the rule's outcomes; -1 for the noise outcome
  bool noise = false;        // the noise outcome: the state is kept, the step is flagged
  double reward = 0.0;       // the outcome's reward ("= REWARD x"), 0 if none
  double probability = 0.0;  // of this outcome under the covering rule
};

class RuleSimulator {
 public:
  explicit RuleSimulator(const PlanningTask& task) : task_(&task) {}

  Transition sample(const State& s, const GroundAction& a, util::Rng& rng) const;
  /// Every outcome of the covering rule with its probability (zero-probability ones left out).
  std::vector<Transition> branches(const State& s, const GroundAction& a) const;
  /// The successor for one branch (outcome index, or -1 for noise) of a known covering.
  Transition apply(const State& s, const relational::Covering& c, int outcome) const;

 private:
  const PlanningTask* task_;
};

}  // namespace nidplan::planning
