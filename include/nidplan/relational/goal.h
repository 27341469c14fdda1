#pragma once
// Goals: a conjunction of ground literals (libPRADA's literal and literal-list rewards).
// A literal may be negated or compare a function value (height(61) >= 3).

#include <vector>

#include "nidplan/relational/literal.h"
#include "nidplan/relational/state.h"

namespace nidplan::relational {

struct Goal {
  /// libPRADA's reward-file type code: 0 = one literal, 1 = a list of literals.
  enum class Kind { Literal = 0, LiteralList = 1 };
  Kind kind = Kind::LiteralList;
  std::vector<Literal> literals;  // ground: every argument is an object
  /// Paid once on reaching the goal (PPDDL's :goal-reward); 1 for libPRADA's rewards.
  double reward = 1.0;

  bool holds(const State& state) const;
};

}  // namespace nidplan::relational
