#pragma once
// Labelled RTDP (Bonet & Geffner, ICAPS 2003) over the ground rules, with a value table that lives
// as long as the planner: the states of one problem keep their values and labels from decision to
// decision and from round to round (Keller & Helmert's trial-based heuristic tree search, ICAPS
// 2013, names this RTDP's place among THTS algorithms: greedy action selection, outcomes sampled
// by probability, full Bellman backups, a transposition table).
//
// The objective is a stochastic shortest path with dead ends (Kolobov, Mausam & Weld's fSSPUDE,
// UAI 2012): every step costs 1, a state may be given up at the cost dead_end_cost, so that
// V(s) = min(D, min_a [1 + sum_s' P(s'|s,a) V(s')]) is finite everywhere and the value of a route
// is dominated by the probability of the dead ends it risks before its length (triangle
// tireworld: the long route with spares beats the short one). A state is first valued by h_FF
// or h_add on the all-outcomes determinization (relaxed_heuristic.h); where that is infinite the
// goal is unreachable whatever the outcomes, and the state is a dead end of value D, labelled
// solved at once. Outcome rewards are not part of the objective.
//
// A state is labelled solved (checkSolved, Bonet & Geffner's Algorithm 3) once every state its
// greedy policy reaches has a Bellman residual below epsilon; a decision in a solved state costs
// one look-up. Each decision runs trials from the current state until it is solved, the trials
// run out, or its time does: the decision's seconds, and, when the caller gives the session's
// time (Planner::beginRound), the round's share of it divided by the steps the value expects
// to go, so that early rounds, whose states are new, take the time the later ones save.
//
// Until the planner has met a dead end (probe=1), it first plans as FF-Replan does, in the
// determinization of the outcomes of probability at least probe_probability (then, if that finds
// nothing, of all outcomes), and takes the plan's step when no action applicable in a state of
// the plan has an outcome that is a dead end (each of those states is expanded); the plan's steps
// are kept as a policy keyed by state, which later decisions and rounds follow without searching,
// and a later search ends at the first state of the policy it generates, as at the goal (RFF's
// policy and its searches back to it, Teichteil-Koenigsbuch, Kuter & Infantes, AAMAS 2010). In a
// domain without dead ends (blocksworld) that is the whole planner: LRTDP's Bellman backups cost a
// heuristic evaluation per successor, too many there. The first dead end met (a state whose goal is
// unreachable in the relaxation, or where nothing applies) turns the probe off for good (triangle
// tireworld). The probe's search (h_add by default) may take the round's time left, up to the
// decision's, since its plan serves the steps after it; one stopped by its time goes on at the
// next decision from the same state (FF-Replan's resume), which is the next round's first.

#include <limits>
#include <memory>
#include <optional>
#include <unordered_map>
#include <vector>

#include "nidplan/planning/planner.h"
#include "nidplan/planning/relaxed_heuristic.h"
#include "nidplan/planning/replan.h"
#include "nidplan/util/stopwatch.h"

namespace nidplan::planning {

class LrtdpPlanner : public Planner {
 public:
  explicit LrtdpPlanner(const PlanningTask& task);
  std::string name() const override { return "lrtdp"; }
  Decision decide(const State& state, const Budget& budget) override;
  void beginRound(const Round& round) override;

  /// For tests and reports: the states valued so far, and a state's value and label (the
  /// heuristic's value for a state not yet met, unlabelled).
  std::size_t cachedStates() const { return table_.size(); }
  double value(const State& s);
  bool solved(const State& s);
  /// Whether a dead end has been met (the probe is then off), and the states of the policy that
  /// the probe's plans left.
  bool deadEndMet() const { return dead_end_met_; }
  std::size_t policyStates() const { return policy_.size(); }
  /// The probe's FF-Replan (nullptr before the first probe), for its counts.
  const ReplanPlanner* probePlanner() const { return replan_.get(); }
  /// The heuristic evaluations of the states the table valued (the probe's searches not included).
  std::size_t heuristicEvaluations() const { return heuristic_ ? heuristic_->evaluations() : 0; }

 private:
  struct Node;
  using Slot = std::pair<const State, Node>;  // a table entry: its address never changes
  struct Branch {
    double p;
    Slot* next;
  };
  struct Choice {
    std::size_t action;  // index into task.actions()
    std::vector<Branch> branches;
  };
  struct Node {
    double v = 0.0;
    bool solved = false;
    bool expanded = false;
    std::vector<Choice> choices;  // once expanded: the applicable actions and their outcomes
  };

  Slot* intern(const State& s);  // the state's entry, valued by the heuristic when new
  void expand(Slot* x);
  double q(const Choice& c) const;
  std::size_t greedy(const Node& n) const;  // index into n.choices (n expanded, with choices)
  double backup(Slot* x);                   // updates x's value; returns the residual
  void trial(Slot* root, std::size_t depth);
  bool checkSolved(Slot* x);
  bool outOfTime() const { return clock_.seconds() > seconds_; }
  double decisionSeconds(const Budget& budget, double v) const;
  double roundSecondsLeft(const Budget& budget) const;  // at most the decision's seconds
  // the probe: the policy's action, else an FF-Replan plan without a dead end among its outcomes
  std::optional<Decision> probe(const State& state, const Budget& budget);
  bool planMeetsDeadEnd(const State& state, const Decision& plan);

  std::unordered_map<State, Node, relational::StateHash> table_;
  std::unique_ptr<RelaxedHeuristic> heuristic_;
  util::Stopwatch clock_;  // restarted by each decision
  double seconds_ = std::numeric_limits<double>::infinity();
  util::Stopwatch round_clock_;  // restarted by beginRound
  double round_seconds_ = std::numeric_limits<double>::infinity();
  int samples_ = 10000;  // trials per decision at most
  int heuristic_choice_ = 1;
  double dead_end_cost_ = 1000.0;
  double epsilon_ = 1e-3;
  int max_states_ = 500000;
  int max_horizon_ = 0;
  bool probe_ = true;
  double probe_probability_ = 0.25;
  bool probe_round_time_ = true;
  int probe_heuristic_ = 0;
  bool dead_end_met_ = false;
  std::unique_ptr<ReplanPlanner> replan_;
  std::unordered_map<State, std::size_t, relational::StateHash> policy_;  // state -> action
};

}  // namespace nidplan::planning
