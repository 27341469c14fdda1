#pragma once
// The baseline: a uniformly random action among those a rule that changes something covers.

#include "nidplan/planning/planner.h"

namespace nidplan::planning {

class RandomPlanner : public Planner {
 public:
  explicit RandomPlanner(const PlanningTask& task) : Planner(task) {
    params_ = util::ParameterSet(name());
  }
  std::string name() const override { return "random"; }
  /// Uniformly one of the actions covered by a rule that changes something.
  Decision decide(const State& state, const Budget& budget) override;
};

}  // namespace nidplan::planning
