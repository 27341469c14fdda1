#pragma once
// Determinization in hindsight (FF-Hindsight, Yoon, Fern, Givan & Kambhampati, AAAI 2008): a
// "future" fixes, by a seeded hash of (future, state, step, action), the outcome every action
// has in every state at every step, which makes the problem deterministic; each future is solved by
// greedy best-first search with h_FF or h_add (as FF-Replan does), and an action is worth the share
// of futures in which a plan of at most the steps left reaches the goal after it, shorter plans
// breaking ties. The futures are the same for every action (common random numbers), so that the
// comparison is not blurred by sampling. The candidates are the first actions of the futures' plans
// from the current state: an action no future's plan starts with is not evaluated.
//
// Unlike a single determinization (FF-Replan), it sees that a route whose steps can fail with
// no way back is reached less often than a longer safe one (triangle tireworld). A future's
// search knows its outcomes in advance, which makes hindsight optimistic where many routes
// exist (each future finds the one its outcomes spare); so, by default, the plans inside a
// future avoid actions with an outcome that is a dead end even in the delete relaxation, unless
// no other plan is found (a plan's risky step is forbidden and the future solved again).

#include <memory>
#include <unordered_map>

#include "nidplan/planning/planner.h"
#include "nidplan/planning/relaxed_heuristic.h"

namespace nidplan::planning {

class HindsightPlanner : public Planner {
 public:
  explicit HindsightPlanner(const PlanningTask& task);
  std::string name() const override { return "hindsight"; }
  Decision decide(const State& state, const Budget& budget) override;

  /// The outcome of one future: whether its search reached the goal, and in how many steps.
  struct FuturePlan {
    bool found = false;
    std::vector<std::size_t> actions;  // indices into task.actions()
  };
  /// Solves the future `future` from `state`, which is step `offset` of it, with at most
  /// `depth` steps (public for tests).
  FuturePlan solve(std::uint64_t future, const State& state, std::size_t depth,
                   std::size_t offset = 0);

 private:
  // actions a future's search may not take in a state
  using Forbidden = std::unordered_map<State, std::vector<std::size_t>, relational::StateHash>;
  FuturePlan search(std::uint64_t future, const State& state, std::size_t depth, std::size_t offset,
                    const Forbidden* forbidden);
  // the goal unreachable from `s` in the delete relaxation
  bool deadEnd(const State& s);
  // some outcome of the covering rule leads to a dead end
  bool risky(const State& s, const relational::Covering& c);

  std::unordered_map<State, bool, relational::StateHash> dead_ends_;
  bool avoid_dead_ends_ = true;
  std::unique_ptr<RelaxedHeuristic> heuristic_;
  int samples_ = 16;          // futures per decision
  int expansions_ = 5000;     // node expansions allowed in one future's search
  int heuristic_choice_ = 1;  // 0: h_add, 1: h_FF
  int max_horizon_ = 0;
  int candidates_ = 8;  // most candidate actions evaluated, the most frequent first
};

}  // namespace nidplan::planning
