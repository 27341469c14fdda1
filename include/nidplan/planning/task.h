#pragma once
// A planning task over NID rules: the domain, its ground actions, the coverage checker, and the
// reward: 1 on reaching the goal (goal states are absorbing), plus outcome rewards.

#include <vector>

#include "nidplan/planning/successor_index.h"
#include "nidplan/relational/coverage.h"
#include "nidplan/relational/domain.h"

namespace nidplan::planning {

using relational::GroundAction;
using relational::State;

class PlanningTask {
 public:
  /// `domain` must outlive the task. Throws util::InputError (at the rule) if a rule has a
  /// negative or non-finite probability, or probabilities that do not sum to a positive number.
  explicit PlanningTask(const relational::Domain& domain);

  const relational::Domain& domain() const { return *domain_; }
  const relational::CoverageChecker& coverage() const { return coverage_; }
  const std::vector<GroundAction>& actions() const { return actions_; }

  bool isGoal(const State& s) const { return domain_->goal.holds(s); }
  struct Applicable {
    std::size_t action;             // index into actions()
    relational::Covering covering;  // the rule that covers it in the state
  };
  /// The actions a non-default rule that changes something covers, with that covering (so
  /// callers that go on to apply an outcome need not look it up again), in the order of
  /// actions(). Tests only the actions the successor index proposes.
  std::vector<Applicable> applicable(const State& s) const;
  /// The same, by testing the coverage of every ground action (the reference for the index).
  std::vector<Applicable> applicableByScan(const State& s) const;
  const SuccessorIndex& successorIndex() const { return index_; }
  /// The same, the action indices only.
  std::vector<std::size_t> applicableActions(const State& s) const;
  std::string actionName(const GroundAction& a) const;

 private:
  const relational::Domain* domain_;
  relational::CoverageChecker coverage_;
  std::vector<GroundAction> actions_;
  SuccessorIndex index_;
};

}  // namespace nidplan::planning
