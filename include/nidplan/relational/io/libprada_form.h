#pragma once
// Rules in the form libPRADA's own reader takes. Its literal reader knows exactly six
// variable names, X Y Z V W U (its variables 0 to 5), and it halts on a context with a negated
// literal before a positive one. nidplan reads any capitalised name and any order, so every
// rules file it writes goes through this form first; the meaning is unchanged.

#include <string>

#include "nidplan/relational/rule.h"

namespace nidplan::relational::io {

/// How many variables libPRADA's reader can name.
constexpr int kPradaVariables = 6;

struct PradaRule {
  Rule rule;
  /// False when the rule has more than six variables: libPRADA cannot read it, so its
  /// variables keep their own names (the context is reordered all the same).
  bool fits = true;
};

/// The rule with every negated context literal after the positive ones (each group in its
/// order) and its variables renumbered 0, 1, ... (named X Y Z V W U) in order of first
/// appearance: the action's arguments, then the reordered context, then the outcomes.
PradaRule toPradaForm(const Rule& rule);

}  // namespace nidplan::relational::io
