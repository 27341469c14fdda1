#pragma once
// An outcome written as text ("inhand(X) -on(X Y)"), read with the variables of a given rule.
// A primitive file names its desired outcome this way; tuning writes its success rate into the
// rule outcome it names, and a physics trial checks the observed state against it.

#include <optional>
#include <string>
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

}  // namespace nidplan::relational::io
