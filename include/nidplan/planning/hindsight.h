#pragma once
// Determinization in hindsight (FF-Hindsight, Yoon, Fern, Givan & Kambhampati, AAAI 2008): a
// "future" fixes, by a seeded hash of (future, state, step, action), the outcome every action
// has in every state at every step, which makes the problem deterministic; each future is solved by
// greedy best-first search with h_FF or h_add (as FF-Replan does), and an action is worth the share
// of futures in which a plan of at most the steps left reaches the goal after it, shorter plans
// breaking ties. The futures are the same for every action (common random numbers), so that the
// comparison is not blurred by sampling. The candidates are the first actions of the futures' plans
// from the current state.
//
// Unlike a single determinization (FF-Replan), it sees that a route whose steps can fail with
// no way back is reached less often than a longer safe one (triangle tireworld). A future's
// search knows its outcomes in advance, which makes hindsight optimistic where many routes
// exist (each future finds the one its outcomes spare). So, by default, a future's plan avoids
// risky steps unless no other plan is found (a risky step is forbidden and the future solved
// again): a step is risky when one of its outcomes is a dead end of depth dead_end_depth, where a
// dead end of depth 0 is a state whose goal is unreachable in the delete relaxation and one of
// depth k a state in which every applicable action risks a dead end of depth k - 1 (a car at a
// place whose only road leads to a place without a spare, with no spare left). An action is
// ranked first by the share of futures with a plan without risk after it, then by the share with
// any plan; when no candidate is safe in every future, the other applicable actions are evaluated
// too (a safe detour no future's shortest plan takes). When the first min_futures futures all
// have plans without risk and the planner has met no dead end yet, their most frequent first step
// is taken without further evaluation (blocksworld, where nothing is a dead end). Before any
// future, by default (probe=1), FF-Replan plans in the all-outcomes determinization: when no step
// of its plan is risky and the planner has met no dead end of depth 0 yet, its step is taken
// without sampling futures (so it is FF-Replan in a domain without dead ends, blocksworld; the
// first dead end met turns the probe off for good, since deeper traps than dead_end_depth look safe
// to it: triangle tireworld). The decision's time limit is checked inside each search.

#include <limits>
#include <memory>
#include <optional>
#include <unordered_map>

#include "nidplan/planning/planner.h"
#include "nidplan/planning/relaxed_heuristic.h"
#include "nidplan/planning/replan.h"
#include "nidplan/util/stopwatch.h"

namespace nidplan::planning {

class HindsightPlanner : public Planner {
 public:
  explicit HindsightPlanner(const PlanningTask& task);
  std::string name() const override { return "hindsight"; }
  Decision decide(const State& state, const Budget& budget) override;

  /// The outcome of one future: whether its search reached the goal, and in how many steps.
  struct FuturePlan {
    bool found = false;
    bool risky = false;                // a step risks a dead end: no plan without one was found
    std::vector<std::size_t> actions;  // indices into task.actions()
  };
  /// Solves the future `future` from `state`, which is step `offset` of it, with at most
  /// `depth` steps (public for tests).
  FuturePlan solve(std::uint64_t future, const State& state, std::size_t depth,
                   std::size_t offset = 0);
  /// Whether `s` is a dead end of depth `level` (the class comment; public for tests).
  bool deadEnd(const State& s, int level);

 private:
  // actions a future's search may not take in a state
  using Forbidden = std::unordered_map<State, std::vector<std::size_t>, relational::StateHash>;
  FuturePlan search(std::uint64_t future, const State& state, std::size_t depth, std::size_t offset,
                    const Forbidden* forbidden);
  // one candidate action over the futures: in how many the goal is reached after it, without a
  // risky step, and in how many steps
  struct Score {
    std::size_t action = 0, tried = 0, reached = 0, clean = 0, steps = 0;
    double rate() const { return tried ? static_cast<double>(reached) / tried : 0.0; }
    double cleanRate() const { return tried ? static_cast<double>(clean) / tried : 0.0; }
    double length() const { return reached ? static_cast<double>(steps) / reached : 1e300; }
    bool better(const Score& o) const {
      if (cleanRate() != o.cleanRate())
        return cleanRate() > o.cleanRate();
      if (rate() != o.rate())
        return rate() > o.rate();
      return length() < o.length();
    }
  };
  Score evaluate(const State& state, const std::vector<PlanningTask::Applicable>& applicable,
                 std::size_t action, const std::vector<std::uint64_t>& seeds,
                 const std::vector<FuturePlan>& plans, std::size_t depth);

  // some outcome of the covering rule leads to a dead end
  bool risky(const State& s, const relational::Covering& c, int level);

  // FF-Replan's decision when no step of its plan is risky (else nothing)
  std::optional<Decision> safeReplan(const State& state, const Budget& budget);
  bool outOfTime() const { return clock_.seconds() > seconds_; }

  struct DeadEnd {
    std::int8_t dead_at = -1;   // the least depth at which the state is known to be a dead end
    std::int8_t clear_at = -1;  // the greatest depth at which it is known not to be one
  };
  std::unordered_map<State, DeadEnd, relational::StateHash> dead_ends_;
  int dead_end_depth_ = 3;
  int min_futures_ = 4;
  bool probe_ = true;
  bool dead_end_met_ = false;  // some state was a dead end of depth 0: the probe is off
  std::unique_ptr<ReplanPlanner> replan_;
  util::Stopwatch clock_;                                     // restarted by each decision
  double seconds_ = std::numeric_limits<double>::infinity();  // the decision's time limit
  bool avoid_dead_ends_ = true;
  std::unique_ptr<RelaxedHeuristic> heuristic_;
  int samples_ = 16;          // futures per decision
  int expansions_ = 5000;     // node expansions allowed in one future's search
  int heuristic_choice_ = 1;  // 0: h_add, 1: h_FF
  int max_horizon_ = 0;
  int candidates_ = 8;  // most candidate actions evaluated, the most frequent first
};

}  // namespace nidplan::planning
