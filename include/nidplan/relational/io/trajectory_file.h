#pragma once
// libPRADA's learning data: one trajectory, the form its learning demo reads. Each state is a
// line of literals (the state file's syntax), preceded by a `# t=k` comment and followed by
// the action taken in it; the last state has no action. There is no object list: the objects
// are the ones the literals name. Each (state, action, next state) of the trajectory is one
// experience, as nidplan's own experience file holds them (experience_file.h).

#include <string>
#include <vector>

#include "nidplan/relational/io/experience_file.h"

namespace nidplan::relational::io {

/// The experiences of one trajectory, in order; their comments are "t=k", the time of the state
/// (counted from the first `# t=k`, or from 0 without any).
/// util::InputError with FILE:LINE:COL for a malformed literal, an unknown symbol, a state
/// where an action belongs (or the reverse), an object list, a `# t=k` that does not count the
/// states, a trajectory that ends with an action, or one of more than `max_transitions` actions
/// (read_limits.h).
std::vector<Experience> readTrajectory(const std::string& text, const std::string& file,
                                       const SymbolTable& symbols, ObjectTable& objects,
                                       std::size_t max_transitions = kMaxTransitions);

/// One trajectory in libPRADA's form: the experiences of consecutive steps (each one's `after`
/// the next one's `before`; std::invalid_argument otherwise), each state preceded by `# t=k`,
/// written with `objects`' names (libPRADA reads numbers: pass numberedObjects(...)).
std::string writeTrajectory(const std::vector<Experience>& steps, const SymbolTable& symbols,
                            const ObjectTable& objects);

/// The two forms of learning data `nidplan learn` reads.
enum class LearningDataForm { Experience, Trajectory };

/// Which form a file is in, by its first lines: a `# t=k` comment before any other line is a
/// trajectory; anything else (an object list `[...]`, other comments) nidplan's experience file.
LearningDataForm detectLearningDataForm(const std::string& text);

/// Reads a file of either form (detectLearningDataForm unless `form` is given).
std::vector<Experience> readLearningData(const std::string& text, const std::string& file,
                                         const SymbolTable& symbols, ObjectTable& objects,
                                         const LearningDataForm* form = nullptr,
                                         std::size_t max_transitions = kMaxTransitions);

}  // namespace nidplan::relational::io
