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
  double probability = 0.0;  // of this outcome under the covering rule (and its parts' draws)
  /// Per conditional part of the covering rule (relational::ConditionalPart): the outcome it
  /// drew, -1 where its context does not hold or the outcome is the noise.
  std::vector<int> parts;
};

/// How apply() chooses the outcomes of a rule's conditional parts: each firing part's most
/// likely outcome (the determinization the replanners search), or each drawn independently
/// from its own stream of `seed` (a sample; the same seed, the same draws).
struct PartDraw {
  bool most_likely = true;
  std::uint64_t seed = 0;

  static PartDraw seeded(std::uint64_t s) { return {false, s}; }
};

class RuleSimulator {
 public:
  explicit RuleSimulator(const PlanningTask& task) : task_(&task) {}

  Transition sample(const State& s, const GroundAction& a, util::Rng& rng) const;
  /// Every outcome of the covering rule with its probability (zero-probability ones left out);
  /// with conditional parts, every combination of the firing parts' outcomes (as many as the
  /// product of their outcome counts: for tests and small problems).
  std::vector<Transition> branches(const State& s, const GroundAction& a) const;
  /// The successor for one branch (outcome index, or -1 for noise) of a known covering, the
  /// rule's conditional parts drawn as `parts` says.
  Transition apply(const State& s, const relational::Covering& c, int outcome,
                   PartDraw parts = {}) const;
  /// The same with each part's outcome given (Transition::parts' form).
  Transition applyWithParts(const State& s, const relational::Covering& c, int outcome,
                            const std::vector<int>& part_outcomes) const;

 private:
  const PlanningTask* task_;
};

}  // namespace nidplan::planning
