#pragma once
// Grounding the rules of a task: every rule bound to every ground action it is about, with every
// binding of its deictic references, pruned by the context literals over static symbols (those
// no outcome changes), which are the same in every reachable state. Used by the planners that
// work on ground models (PRADA's DBN, the determinizing replanner's operators).

#include <functional>
#include <vector>

#include "nidplan/planning/task.h"

namespace nidplan::planning {

/// Per symbol: primitive, not an action, and changed by no rule's outcome.
std::vector<char> staticSymbols(const relational::Domain& domain);

/// Calls visit(action index into task.actions(), rule index, full substitution) for every
/// grounding of a non-default rule whose static context literals hold in `reference`.
void forEachGroundRule(
    const PlanningTask& task, const State& reference, const std::vector<char>& statics,
    const std::function<void(std::size_t, std::size_t, const relational::Substitution&)>& visit);

}  // namespace nidplan::planning
