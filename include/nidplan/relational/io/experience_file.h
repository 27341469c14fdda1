#pragma once
// Experience data for rule learning (Pasula et al. 2007; libPRADA's learner reads it): triples
// of a state, the action taken in it and the state that followed, as the integrated loop
// observed them. The file: an object list `[a b c]` first, then for each triple a `#` comment
// line, the state's literals on one line, the ground action on the next and the successor's
// literals on the third (the state file's literal syntax; derived symbols are left out and
// recomputed on reading).

#include <string>
#include <vector>

#include "nidplan/relational/coverage.h"
#include "nidplan/relational/io/read_limits.h"
#include "nidplan/relational/object.h"
#include "nidplan/relational/state.h"
#include "nidplan/relational/symbol.h"

namespace nidplan::relational::io {

struct Experience {
  State before;
  GroundAction action;
  State after;
  std::string comment;  // one line, e.g. "trial 1, step 2"
};

std::string writeExperiences(const std::vector<Experience>& experiences, const SymbolTable& symbols,
                             const ObjectTable& objects);

/// util::InputError with FILE:LINE:COL for a malformed line, an unknown object or symbol, a
/// non-action where the action belongs, a triple cut short, or a triple beyond the first
/// `max_transitions` (read_limits.h).
std::vector<Experience> readExperiences(const std::string& text, const std::string& file,
                                        const SymbolTable& symbols, ObjectTable& objects,
                                        std::size_t max_transitions = kMaxTransitions);

}  // namespace nidplan::relational::io
