#pragma once
// Delete-relaxation heuristics over the all-outcomes determinization of the rules: every outcome
// of every ground rule is an operator whose preconditions are the rule's positive context
// literals and whose effects are the outcome's positive changes. h_add (Bonet & Geffner 2001)
// sums the relaxed costs of the goal atoms; h_FF (Hoffmann & Nebel 2001) counts the operators of
// a relaxed plan extracted from h_add's best supporters. Literals over derived symbols are not
// relaxed (they are dropped, which keeps both optimistic), nor are negative ones, unless
// `Relaxation::negation_and_derived` (below). With
// min_probability > 0 the operators are those of the determinization that keeps only the
// outcomes at least that likely (FF-Replan's search in it then gets the heuristic of the problem
// it searches: blocksworld's tower moves, which succeed 1 time in 10, are out of both).

#include <cstdint>
#include <limits>
#include <optional>
#include <unordered_map>
#include <vector>

#include "nidplan/planning/task.h"

namespace nidplan::planning {

class RelaxedHeuristic {
 public:
  static constexpr double kInfinity = std::numeric_limits<double>::infinity();

  struct Relaxation {
    /// The outcomes kept: those at least this likely (0: all, the all-outcomes determinization).
    double min_probability = 0.0;
    /// Leave out every operator that another one dominates (it needs no fewer atoms and adds no
    /// more; the values of h_add and h_max are the same without it, and h_FF's up to the choice
    /// among supporters of equal cost).
    bool prune_dominated = true;
    /// Relax negative literals and derived conjunctions instead of dropping them. A negative
    /// literal over a primitive symbol becomes an atom of its own, true where the positive one
    /// is false and added by every outcome that deletes it (as FF compiles negative
    /// preconditions, Hoffmann & Nebel 2001, sec. 2). A derived conjunction (`clear(X) <-- All Y
    /// -on(Y X)`) is reached by axioms of cost 0: one per binding of an existential definition's
    /// variables; a universal one needs, per binding of its quantified variables, that its body
    /// hold for some binding of the rest. h_FF then counts the blocks to take off a block
    /// before grabbing it and the object in the hand to put down before grabbing another. Other
    /// derived kinds (count, transitive closure) stay dropped.
    bool negation_and_derived = false;
  };

  RelaxedHeuristic(const PlanningTask& task, const State& reference, double min_probability = 0.0,
                   bool prune_dominated = true);
  RelaxedHeuristic(const PlanningTask& task, const State& reference, const Relaxation& relaxation);

  double hAdd(const State& s);
  double hFF(const State& s);
  /// h_add, with the helpful atoms of h_FF's relaxed plan marked (below).
  double hAddMarked(const State& s);
  /// After hFF(s) or hAddMarked(s): whether `a` is an atom the relaxed plan needs at relaxed cost 1
  /// (FF's G1, Hoffmann & Nebel 2001, sec. 4.2.2): an action applicable in s that adds it is
  /// helpful.
  bool helpful(relational::GroundAtom a) const;
  /// h_max: the costliest goal atom's relaxed cost, a lower bound on the length of any plan in
  /// the determinization (kInfinity: the goal is unreachable whatever the outcomes).
  double hMax(const State& s);
  std::size_t operatorCount() const { return ops_.size(); }
  /// How many times the relaxed costs were propagated (one per h_add, h_max or h_FF call).
  std::size_t evaluations() const { return evaluations_; }

  /// The determinization's operators over atom ids, the goal's atom ids and the id of an atom
  /// (none: an atom no operator or goal mentions), for tests that check the propagation.
  struct Op {
    std::vector<std::uint32_t> pre, add;
    bool axiom = false;  // a derived atom's axiom: cost 0, not an action of the relaxed plan
  };
  const std::vector<Op>& operators() const { return ops_; }
  const std::vector<std::uint32_t>& goalAtoms() const { return goal_; }
  std::optional<std::uint32_t> atomIndex(relational::GroundAtom a) const;
  /// With Relaxation::negation_and_derived: each atom a whose negation the operators need, and
  /// the id of `not a` (true, at cost 0, in a state where a does not hold).
  const std::vector<std::pair<relational::GroundAtom, std::uint32_t>>& negatedAtoms() const {
    return negated_;
  }
  std::size_t atomCount() const { return atom_count_; }

 private:
  // Generalized Dijkstra over the atoms (Bonet & Geffner 2001, eq. 2 and 3), stopped once every
  // goal atom has its final cost: the costs and best supporters it leaves are those of the whole
  // fixpoint on every atom the relaxed plan can need.
  void propagate(const State& s, bool max = false);
  void pruneDominated();
  // h_FF's relaxed plan from the last propagation's supporters: its size, its helpful atoms marked
  double relaxedPlan();
  std::uint32_t atomId(relational::GroundAtom a);
  // the atom `not a` (Relaxation::negation_and_derived)
  std::uint32_t negatedAtomId(relational::GroundAtom a);
  // an atom of the heuristic's own (a universal definition's inner existential)
  std::uint32_t freshAtomId();
  // the atom a literal of a context, a goal or a definition needs under `sub` (none: the
  // literal is dropped); static literals are the caller's
  std::optional<std::uint32_t> relaxedAtom(const relational::Literal& l,
                                           const relational::Substitution& sub,
                                           const relational::Domain& d);
  // the axioms of every derived conjunction atom reached from the rules and the goal
  void addAxioms(const PlanningTask& task, const State& reference,
                 const std::vector<char>& statics);

  std::unordered_map<relational::GroundAtom, std::uint32_t> ids_;
  std::uint32_t atom_count_ = 0;  // the atoms of ids_, negated_ids_ and the fresh ones
  // the outcomes of one ground rule share its preconditions: they are counted down once, as a
  // group, and fire together (in the order of ops_, so the best supporters do not change)
  struct Group {
    std::uint32_t pre_count, first, last;  // ops_[first, last)
    double cost = 1.0;                     // 0 for an axiom
  };
  std::vector<Op> ops_;
  std::vector<Group> groups_;
  std::vector<std::vector<std::uint32_t>> ops_needing_;  // atom -> groups with it as a precondition
  std::vector<std::uint32_t> pre_count_;                 // per group: its number of preconditions
  std::vector<std::uint32_t> no_pre_;                    // groups without preconditions
  std::vector<std::uint32_t> goal_;
  bool negation_ = false;
  std::unordered_map<relational::GroundAtom, std::uint32_t> negated_ids_;
  std::vector<std::pair<relational::GroundAtom, std::uint32_t>> negated_;  // (a, id of not a)
  std::vector<relational::GroundAtom> derived_open_;  // derived atoms whose axioms are to add
  std::vector<char> is_goal_;                         // per atom
  std::size_t goal_count_ = 0;                        // distinct goal atoms
  std::size_t evaluations_ = 0;
  // scratch of the last evaluation
  std::vector<double> cost_;
  std::vector<std::int64_t> supporter_;
  std::vector<std::uint32_t> remaining_;  // per group
  std::vector<double> sum_;               // per group
  std::vector<char> helpful_;             // per atom: G1 of the last hFF
  std::vector<std::uint32_t> helpful_atoms_;
  // the queue: unit operator costs make every cost a whole number, and an atom reached by firing
  // an operator costs more than the atom that fired it, so a bucket per cost, each sorted by atom
  // when its turn comes, pops in the order of a heap of (cost, atom)
  static constexpr std::size_t kBuckets = 1 << 16;  // costs beyond go to a heap
  std::vector<std::vector<std::uint32_t>> buckets_;
};

}  // namespace nidplan::planning
