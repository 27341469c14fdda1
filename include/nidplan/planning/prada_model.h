#pragma once
// PRADA's grounded dynamic Bayesian network (Lang & Toussaint, JAIR 2010, section 4): one
// random variable per ground atom, the ground rules of every ground action, and approximate
// inference by the factored frontier: marginals are propagated slice by slice for a sequence
// of actions (the factored frontier: Murphy & Weiss, UAI 2001).

#include <vector>

#include "nidplan/planning/task.h"

namespace nidplan::planning {

/// The marginals of one time slice: P(v = true) for binary variables, a distribution over
/// the range for integer-set functions, the expectation for other functions.
using Marginals = std::vector<double>;

class PradaModel {
 public:
  struct Settings {
    double context_cutoff = 0.03;  // P(phi) and P(psi) below this count as 0 (libPRADA)
    /// libPRADA's update takes the prior of a changed variable as its marginal P_t(v), even
    /// when the rule's context fixes it (inhand(X) before a put-down). With this set, such a
    /// variable's prior under the rule is the value its context literal gives it; see advance().
    bool condition_on_context = false;
  };

  /// Grounds the rules of `task`. Static atoms (that no outcome changes) are read from
  /// `reference` and used to prune ground rules whose context cannot hold.
  PradaModel(const PlanningTask& task, const State& reference, Settings settings);

  /// Deterministic marginals of a known state (derived variables computed).
  Marginals initial(const State& s) const;

  /// The per-slice quantities PRADA needs, computed from `m`.
  struct Slice {
    std::vector<double> action_weight;  // sum of P(psi_r) over a's rules that change something
    std::vector<double> psi;            // P(psi_r) per ground rule
    double goal_probability = 0.0;      // product of the goal literals' marginals
    std::vector<double> phi, suffix;    // scratch: P(phi_r) per ground rule, kept to reuse memory
  };
  void evaluate(const Marginals& m, Slice& slice) const;
  /// Factored-frontier update of `m` for action `a` (index into task.actions()) given the
  /// slice computed from `m`. Returns the expected outcome reward of the step.
  double advance(Marginals& m, const Slice& slice, std::size_t a) const;

  /// Marginals after each action of a fixed sequence: result[0] = initial(s).
  std::vector<Marginals> propagate(const State& s, const std::vector<std::size_t>& actions) const;
  /// P(atom holds) in a slice; for a function atom, its expectation.
  double probability(relational::GroundAtom atom, const Marginals& m) const;
  /// Whether static atoms of `s` equal those the model was built with.
  bool sameStatics(const State& s) const;

  std::size_t groundRuleCount() const { return rules_.size(); }
  const PlanningTask& task() const { return *task_; }

 private:
  struct GroundLiteral {
    std::uint32_t slot;  // offset into the marginals
    relational::SymbolId symbol;
    relational::Relation relation;
    double value;
  };
  struct Effect {
    std::uint32_t slot;
    relational::SymbolId symbol;
    relational::Relation relation;  // True, False, Equal (set), Increase
    double value;
    double context_value;  // 1 or 0 if a binary context literal of the rule fixes it, else -1
  };
  struct GroundOutcome {
    double probability;
    double reward;
    std::vector<Effect> effects;
  };
  struct GroundRule {
    std::size_t action;
    std::vector<GroundLiteral> context;
    std::vector<GroundOutcome> outcomes;
    bool changes;
  };

  std::uint32_t slotOf(relational::GroundAtom atom) const;
  GroundLiteral groundLiteral(const relational::Literal& l,
                              const relational::Substitution& sub) const;
  double literalProbability(const GroundLiteral& l, const Marginals& m) const;
  void derive(Marginals& m) const;
  void deriveSymbol(relational::SymbolId s, Marginals& m) const;
  bool isStatic(relational::SymbolId s) const { return static_[s]; }

  const PlanningTask* task_;
  Settings settings_;
  std::size_t n_;                     // objects
  std::vector<std::uint32_t> base_;   // first slot of each symbol
  std::vector<std::uint32_t> width_;  // slots per ground atom of each symbol
  std::size_t slots_ = 0;
  std::vector<char> static_;                   // per symbol
  std::vector<relational::SymbolId> derived_;  // needed derived symbols, derivation order
  std::vector<relational::GroundAtom> static_facts_;
  std::vector<std::pair<relational::GroundAtom, double>> static_values_;
  std::vector<GroundRule> rules_;
  std::vector<std::vector<std::size_t>> rules_of_action_;
  std::vector<GroundLiteral> goal_;
};

}  // namespace nidplan::planning
