#pragma once
// Closed-world relational states: the ground binary atoms that hold, and the values of the
// ground function atoms. Derived symbols are computed from the primitive ones (derive()).

#include <cstddef>
#include <utility>
#include <vector>

#include "nidplan/relational/literal.h"

namespace nidplan::relational {

class SymbolTable;

class State {
 public:
  State() = default;
  explicit State(std::size_t object_count) : object_count_(object_count) {}

  std::size_t objectCount() const { return object_count_; }
  void setObjectCount(std::size_t n) { object_count_ = n; }

  bool holds(GroundAtom a) const;
  void set(GroundAtom a, bool value);
  /// A function's value; 0 where none was set (libPRADA's convention).
  double value(GroundAtom a) const;
  bool hasValue(GroundAtom a) const;
  void setValue(GroundAtom a, double v);

  /// Sorted ground atoms that hold / sorted (atom, value) pairs.
  const std::vector<GroundAtom>& facts() const { return facts_; }
  const std::vector<std::pair<GroundAtom, double>>& values() const { return values_; }

  /// Removes every derived atom and value, then recomputes them in derivation order.
  void derive(const SymbolTable& symbols);
  /// The state without derived atoms (what a state file holds).
  State primitivePart(const SymbolTable& symbols) const;

  bool operator==(const State& o) const {
    return object_count_ == o.object_count_ && facts_ == o.facts_ && values_ == o.values_;
  }
  bool operator!=(const State& o) const { return !(*this == o); }
  std::size_t hash() const;

 private:
  std::size_t object_count_ = 0;
  std::vector<GroundAtom> facts_;
  std::vector<std::pair<GroundAtom, double>> values_;
};

struct StateHash {
  std::size_t operator()(const State& s) const { return s.hash(); }
};

/// Whether a literal holds in `state` under `sub` (all its variables bound). Binary literals
/// by closed world; function literals compare the atom's value.
bool holds(const Literal& lit, const Substitution& sub, const State& state);

}  // namespace nidplan::relational
