#pragma once
// NID rules (Pasula, Zettlemoyer & Kaelbling 2007): an action, a context, outcomes with
// probabilities, and the noise outcome. Thesis eq. 2.2.

#include <optional>
#include <string>
#include <vector>

#include "nidplan/relational/literal.h"
#include "nidplan/util/error.h"

namespace nidplan::relational {

struct Outcome {
  double probability = 0.0;
  std::vector<Literal> changes;  // empty: <no-change>
  std::optional<double> reward;  // libPRADA's "= REWARD x" line
};

/// An independent conditional part of a rule: a conditional effect kept factored (PPDDL's
/// `when`, converted where its conditions are too many to split into disjoint rules). When the
/// rule covers an action in a state where the part's context holds too, one of the part's
/// outcomes is drawn independently of the rule's outcome and of the other parts, and all their
/// changes apply together, deletes before adds (an atom both deleted and added is added, PDDL's
/// order); their rewards add up. A part never fires with the noise outcome.
struct ConditionalPart {
  std::vector<Literal> context;
  std::vector<Outcome> outcomes;  // probabilities summing to 1
};

struct Rule {
  /// The action literal. For the default rule, `is_default` is set and `action` is unused.
  Literal action;
  bool is_default = false;
  std::vector<Literal> context;
  std::vector<Outcome> outcomes;  // the non-noise outcomes
  double noise_probability = 0.0;
  /// Conditional parts (none in libPRADA's rules, which cannot write them).
  std::vector<ConditionalPart> parts;
  /// Names of variables by number (X Y Z V W U, then others as written).
  std::vector<std::string> variable_names;
  /// Comment lines just before the rule, kept so a rewritten file keeps them.
  std::vector<std::string> comments;
  util::SourceLocation where;

  /// Context variables that are not action arguments: the deictic references.
  std::vector<int> deicticVariables() const;
  /// Action arguments that are variables, in order.
  std::vector<int> actionVariables() const;
  /// Whether some outcome, or some outcome of a part, changes anything (the default rule's do
  /// not).
  bool changesSomething() const;
  /// The outcomes' probabilities plus the noise's. Files print few digits, so a rule may sum
  /// to 1 +- 0.005; planners divide by this so that every planner sees the same distribution.
  double probabilityTotal() const;
};

class RuleSet {
 public:
  std::vector<Rule> rules;
  /// Comment lines after the last rule.
  std::vector<std::string> trailing_comments;

  /// The default rule's index; RuleSet::ensureDefaultRule() makes sure there is one.
  std::size_t defaultRule() const { return default_rule_; }
  bool hasDefaultRule() const { return default_rule_ < rules.size(); }
  /// Finds the default rule, or puts a generated one first (outcomes: no change 1, noise 0).
  void ensureDefaultRule();
  /// Indices of the non-default rules for an action symbol.
  const std::vector<std::size_t>& rulesFor(SymbolId action) const;
  /// Rebuilds the per-action index; call after changing `rules`.
  void reindex();

 private:
  std::size_t default_rule_ = static_cast<std::size_t>(-1);
  std::vector<std::vector<std::size_t>> by_action_;
  std::vector<std::size_t> none_;
};

bool operator==(const Outcome& a, const Outcome& b);
/// Same action, context, outcomes, noise, variable names and comments (not the source location).
bool operator==(const Rule& a, const Rule& b);
inline bool operator!=(const Rule& a, const Rule& b) {
  return !(a == b);
}

/// The standard variable names: 0 = X, 1 = Y, 2 = Z, 3 = V, 4 = W, 5 = U.
const std::vector<std::string>& standardVariableNames();

}  // namespace nidplan::relational
