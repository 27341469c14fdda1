#pragma once
// A relational planning problem as libPRADA's four files describe it: symbols, rules, a start
// state and a goal (reward), over one set of objects.

#include <vector>

#include "nidplan/relational/coverage.h"
#include "nidplan/relational/goal.h"
#include "nidplan/relational/object.h"
#include "nidplan/relational/rule.h"
#include "nidplan/relational/state.h"
#include "nidplan/relational/symbol.h"
#include "nidplan/util/error.h"

namespace nidplan::relational {

struct Domain {
  SymbolTable symbols;
  ObjectTable objects;
  RuleSet rules;
  State state;                       // the start state, derived symbols computed
  util::SourceLocation state_where;  // the start state's file, when it was read from one
  Goal goal;

  /// Action symbols that some non-default rule is about.
  std::vector<SymbolId> actionSymbols() const;
  /// The actions rules are about: every injective grounding of a symbol that a rule with
  /// variables is about, and the actions that ground rules name (which may repeat an object).
  std::vector<GroundAction> groundActions() const;
};

/// Throws util::InputError (at the symbol's declaration) when a symbol of more than
/// kFullWidthArity arguments has more objects to name than its ground atoms hold
/// (maxObjectsForArity).
void checkArgumentWidths(const SymbolTable& symbols, std::size_t object_count);

}  // namespace nidplan::relational
