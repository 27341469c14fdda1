#pragma once
// UCT (Kocsis & Szepesvari 2006) over sampled rule outcomes, as libPRADA runs it: episodes from
// the current state to the horizon; untried actions first, then Q + c sqrt(ln N(s) / N(s,a));
// only actions covered by a non-default rule; the tree is rebuilt at every decision. When no
// episode reaches the goal or a reward, the horizon is doubled, up to the steps left.

#include "nidplan/planning/planner.h"
#include "nidplan/planning/simulator.h"

namespace nidplan::planning {

class UctPlanner : public Planner {
 public:
  explicit UctPlanner(const PlanningTask& task);
  std::string name() const override { return "uct"; }
  Decision decide(const State& state, const Budget& budget) override;

 private:
  // One search of `horizon` steps; `reward_seen` says whether an episode reached a reward.
  Decision search(const State& state, const Budget& budget, int horizon, bool& reward_seen);

  RuleSimulator sim_;
  int horizon_ = 4, samples_ = 2000, max_horizon_ = 0;
  bool deepen_ = true;
  double c_ = 1.0, discount_ = 0.95, noise_scaling_ = 0.75;
};

}  // namespace nidplan::planning
