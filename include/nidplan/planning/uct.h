#pragma once
// UCT (Kocsis & Szepesvari 2006) over sampled rule outcomes, as libPRADA runs it: episodes from
// the current state to the horizon; untried actions first, then Q + c sqrt(ln N(s) / N(s,a));
// only actions covered by a non-default rule; the tree is rebuilt at every decision. When no
// episode reaches the goal or a reward, the horizon is doubled, up to the steps left.
//
// With `heuristic=1` (the default) the search is trial-based heuristic tree search's MaxUCT
// (Keller & Helmert, ICAPS 2013): a state new to the tree ends its episode and is valued by the
// goal's reward discounted by h_FF steps of the all-outcomes determinization, with negative and
// derived literals relaxed (RelaxedHeuristic::Relaxation::negation_and_derived; 0 at a dead end
// or where h_max exceeds the steps left), and an action's value is its mean reward plus the
// discounted values of its successors, each weighed by how often it was sampled and valued by
// its best action. Random episodes of a tower's rebuilding reach its goal almost never, and
// averaged returns hide the one good continuation among many bad ones.

#include <memory>

#include "nidplan/planning/planner.h"
#include "nidplan/planning/relaxed_heuristic.h"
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

  // The same with heuristic=1: MaxUCT with h_FF at the leaves (uct_heuristic_search.cpp).
  Decision searchWithHeuristic(const State& state, const Budget& budget, int horizon,
                               bool& reward_seen);
  // Both searches' steps. UCB1 (Kocsis & Szepesvari 2006): the action of highest
  // Q + c sqrt(ln N(s) / N(s,a)), once every action has been tried.
  static std::size_t ucb1(const std::vector<double>& q, const std::vector<std::size_t>& n,
                          std::size_t visits, double c);
  // The root's most valued tried action; NoSensibleAction with `none` when nothing was tried or
  // no episode saw a reward.
  Decision rootDecision(const std::vector<std::size_t>& actions, const std::vector<double>& q,
                        const std::vector<std::size_t>& n, bool reward_seen,
                        const std::string& none) const;
  // The value of a leaf `steps_after` steps before the trial's end (0: no end known): goal
  // reward x discount^h_FF, 0 at a dead end or where h_max exceeds the steps.
  double leafValue(const State& s, std::size_t steps_after);

  RuleSimulator sim_;
  std::unique_ptr<RelaxedHeuristic> relaxed_;  // made at the first leaf
  int horizon_ = 4, samples_ = 2000, max_horizon_ = 0, heuristic_ = 1;
  bool deepen_ = true;
  double c_ = 1.0, discount_ = 0.95, noise_scaling_ = 0.75;
};

}  // namespace nidplan::planning
