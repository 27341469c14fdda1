#pragma once
// An outcome written as text ("inhand(X) -on(X Y)"), read with the variables of a given rule.
// A primitive file names its desired outcome this way; tuning writes its success rate into the
// rule outcome it names, and a physics trial checks the observed state against it.

#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "nidplan/relational/rule.h"
#include "nidplan/relational/symbol.h"

namespace nidplan::relational::io {

/// The literal changes of `text` as an outcome of `rule` would read them (the same syntax and
/// variable numbering as a rules file). util::InputError for bad text, naming `text`.
std::vector<Literal> readOutcomeOf(const Rule& rule, const std::string& text,
                                   const SymbolTable& symbols);

/// The index of the rule's outcome with exactly these changes (in any order), if any.
std::optional<std::size_t> findOutcome(const Rule& rule, const std::vector<Literal>& changes);

/// The rule's outcome that `text` names, with the changes read in the rule's variables. The
/// text's names for the action's arguments are the rule's; its other variables may name the
/// rule's deictic references differently, one to one (a learned rule calls the robot Z where a
/// primitive written for the hand-made rule says R): every renaming is tried, the first that
/// finds an outcome wins. Failing that, a learned rule may say less than the text: as many of
/// the text's other variables as the rule has references too few are left out with their
/// literals (a place learned without ever starting at home has no robot: -home(R) goes), and
/// changes the rule's context already makes true are dropped (-home(Z) where the context says
/// -home(Z)); what stays must be an outcome exactly, with a literal over the action's
/// arguments alone, and that outcome's changes are returned. util::InputError if a literal of
/// the text is malformed (every one is checked) or the text reads under no renaming.
std::optional<std::pair<std::size_t, std::vector<Literal>>> matchOutcome(
    const Rule& rule, const std::string& text, const SymbolTable& symbols);

}  // namespace nidplan::relational::io
