#pragma once
// UCT (Kocsis & Szepesvari 2006) over sampled rule outcomes, as libPRADA runs it: episodes from
// the current state to the horizon; untried actions first, then Q + c sqrt(ln N(s) / N(s,a));
// only actions covered by a non-default rule; the tree is rebuilt at every decision.

#include "nidplan/planning/planner.h"
#include "nidplan/planning/simulator.h"

namespace nidplan::planning {

class UctPlanner : public Planner {
 public:
  explicit UctPlanner(const PlanningTask& task);
  std::string name() const override { return "uct"; }
  Decision decide(const State& state, const Budget& budget) override;

 private:
  RuleSimulator sim_;
  int horizon_ = 4, samples_ = 2000;
  double c_ = 1.0, discount_ = 0.95, noise_scaling_ = 0.75;
};

}  // namespace nidplan::planning
