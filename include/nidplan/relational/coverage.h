#pragma once
// Which rule covers a ground action in a state: the unique-covering-rule semantics of NID rules
// (Lang & Toussaint, JAIR 2010; docs/planners.md). Matchers are compiled once per rule set.

#include <string>
#include <unordered_map>
#include <vector>

#include "nidplan/relational/matching.h"
#include "nidplan/relational/rule.h"

namespace nidplan::relational {

class SymbolTable;
class ObjectTable;

struct GroundAction {
  SymbolId symbol = 0;
  std::uint8_t arity = 0;
  std::array<ObjectIndex, kMaxArity> args{};

  bool operator==(const GroundAction& o) const;
  bool operator!=(const GroundAction& o) const { return !(*this == o); }
};

/// "grab(61)", with the objects' names.
std::string toString(const GroundAction& a, const SymbolTable& symbols, const ObjectTable& objects);

struct Covering {
  std::size_t rule = 0;    // index into the rule set (the default rule when none or several)
  Substitution sub;        // action arguments and deictic references
  bool by_default = true;  // no rule, or more than one, covers
  int candidates = 0;      // non-default rules whose context holds under a unique substitution
};

class CoverageChecker {
 public:
  /// `rules` must outlive the checker and have a default rule.
  explicit CoverageChecker(const RuleSet& rules);

  const RuleSet& rules() const { return *rules_; }
  /// The rule that covers `action` in `state`.
  Covering cover(const State& state, const GroundAction& action) const;
  /// Binds rule `r`'s action literal to `action`; false if they do not unify.
  bool bindAction(std::size_t r, const GroundAction& action, Substitution& sub) const;
  /// The non-default rules that may cover `action`: those about its symbol with variables in
  /// the action, and the ground ones (all arguments objects) about exactly this action.
  std::vector<std::size_t> candidateRules(const GroundAction& action) const;
  /// Number of deictic substitutions under which rule r's context holds (counting to `limit`).
  int contextMatches(std::size_t r, const State& state, const Substitution& action_binding,
                     int limit, Substitution* first = nullptr) const;

 private:
  template <class F>
  void forEachCandidate(const GroundAction& action, F&& f) const;

  const RuleSet* rules_;
  std::vector<Matcher> matchers_;
  // rules whose action has a variable, by symbol; ground rules by their ground action (a
  // converted PPDDL problem has thousands of ground rules per symbol)
  std::vector<std::vector<std::size_t>> lifted_;
  std::unordered_map<std::uint64_t, std::vector<std::size_t>> ground_;
};

/// The key of a ground action in hash maps.
std::uint64_t actionKey(const GroundAction& a);

/// The successor of `state` under outcome `o` of a rule bound by `sub`: its literal changes
/// applied, derived symbols recomputed.
State applyOutcome(const State& state, const Outcome& o, const Substitution& sub,
                   const SymbolTable& symbols);

/// Whether a conditional part's context holds in `state` under `sub`.
bool partFires(const ConditionalPart& part, const State& state, const Substitution& sub);

/// The successor under outcome `o` of a rule together with the outcomes its firing parts drew
/// (ConditionalPart: deletes before adds, then the function changes in order), derived symbols
/// recomputed.
State applyOutcomes(const State& state, const Outcome& o,
                    const std::vector<const Outcome*>& part_outcomes, const Substitution& sub,
                    const SymbolTable& symbols);

}  // namespace nidplan::relational
