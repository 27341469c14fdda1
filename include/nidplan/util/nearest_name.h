#pragma once
// "Did you mean": the known name a mistyped one most likely meant, for an unknown option or
// parameter.

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

namespace nidplan::util {

/// Levenshtein's edit distance: insertions, deletions and substitutions of one character.
std::size_t editDistance(const std::string& a, const std::string& b);

/// The name of `known` nearest to `name` if it is close enough to be a typo of it (at most two
/// edits, and not most of the word); nothing otherwise.
std::optional<std::string> nearestName(const std::string& name,
                                       const std::vector<std::string>& known);

/// The index of `name` in `choices`; otherwise util::InputError "OPTION is one of a, b, got
/// 'x'", with the choice meant for a typo of one.
std::size_t choiceIndex(const std::string& option, const std::string& name,
                        const std::vector<std::string>& choices);

}  // namespace nidplan::util
