#pragma once
// FF-Replan (Yoon, Fern & Givan, ICAPS 2007; the winner of IPPC 2004): plan in the all-outcomes
// determinization (every outcome of a rule becomes a deterministic action) by greedy best-first
// search with h_FF or h_add (lazy: a node is evaluated when expanded; with h_FF the steps of FF's
// helpful actions are preferred, in a second queue), follow the plan while the world does what the
// plan expected, and plan again from wherever an unexpected outcome leads.
// With min_probability > 0 the determinization keeps only the outcomes at least that likely
// (min_probability 0.5 is most-likely-outcome determinization where one outcome is above half),
// and so does the heuristic's relaxation. A search stopped by its budget is kept, and the next
// search from the same state (the next round's first decision) goes on with it.

#include <memory>
#include <unordered_map>
#include <utility>
#include <vector>

#include "nidplan/planning/planner.h"
#include "nidplan/planning/relaxed_heuristic.h"

namespace nidplan::planning {

class ReplanPlanner : public Planner {
 public:
  explicit ReplanPlanner(const PlanningTask& task);
  ~ReplanPlanner() override;
  std::string name() const override { return "replan"; }
  Decision decide(const State& state, const Budget& budget) override;
  /// The states the rest of the last decision's plan expects after each of its steps (the
  /// first: after the step just chosen).
  /// The indices into task.actions() of the rest of the last decision's plan, the step just chosen
  /// first (the actions expectedStates() expects to lead to its states).
  std::vector<std::size_t> plannedActions() const {
    return next_ == 0 ? std::vector<std::size_t>{}
                      : std::vector<std::size_t>(plan_.begin() + static_cast<long>(next_ - 1),
                                                 plan_.end());
  }
  /// States from which a plan is already known (a policy's, as RFF keeps one): a search ends at
  /// the first one it generates as it ends at the goal, and its plan leads there. nullptr: none.
  /// The map must outlive the searches that use it.
  void setWaypoints(const std::unordered_map<State, std::size_t, relational::StateHash>* w) {
    waypoints_ = w;
  }
  /// For tests and reports: the searches run, the nodes they expanded and the heuristic's
  /// evaluations, over the planner's life.
  std::size_t searches() const { return searches_; }
  std::size_t expansions() const { return expansions_; }
  std::size_t resumedSearches() const { return resumed_; }
  std::size_t heuristicEvaluations() const;
  std::vector<State> expectedStates() const {
    return next_ == 0 ? std::vector<State>{}
                      : std::vector<State>(expected_.begin() + static_cast<long>(next_ - 1),
                                           expected_.end());
  }

 private:
  struct Frontier;
  Decision search(const State& state, const Budget& budget);
  bool endsSearch(const State& s) const;   // the goal or a waypoint
  Decision planned(std::size_t expanded);  // the decision for plan_, counted
  RelaxedHeuristic& heuristicFor(const State& reference);

  // one relaxation per determinization searched (by its min_probability)
  std::vector<std::pair<double, std::unique_ptr<RelaxedHeuristic>>> heuristics_;
  std::vector<std::size_t> plan_;  // action indices
  std::vector<State> expected_;    // the state each step of the plan should lead to
  std::size_t next_ = 0;           // the plan step to take next
  int heuristic_choice_ = 1;       // 0: h_add, 1: h_FF
  int samples_ = 100000;
  double min_probability_ = 0.0;  // outcomes below it are not in the determinization
  bool matched_heuristic_ = true;
  bool preferred_ = true;
  bool resume_ = true;
  std::unique_ptr<Frontier> pending_;  // the last search, when it stopped unfinished
  std::size_t resumed_ = 0;
  static constexpr std::size_t kPreferredBoost = 1000;  // Fast Downward's boost
  const std::unordered_map<State, std::size_t, relational::StateHash>* waypoints_ = nullptr;
  std::size_t searches_ = 0, expansions_ = 0;
};

}  // namespace nidplan::planning
