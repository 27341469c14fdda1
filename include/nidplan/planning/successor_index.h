#pragma once
// Which ground actions may be applicable in a state, without testing the coverage of every one.
// Each rule that may cover an action is watched by one ground atom its context requires (a
// positive literal over the action's arguments and constants): a rule whose watched atom is false
// cannot cover, so an action none of whose rules is watched by a fact of the state is covered by
// the default rule only, and is not applicable. This is the watched-literal idea of SAT solvers
// (Moskewicz et al., DAC 2001, "Chaff") used as a successor generator; it keeps the coverage
// semantics exact, since the actions it proposes are then tested as before.

#include <cstdint>
#include <unordered_map>
#include <vector>

#include "nidplan/relational/coverage.h"
#include "nidplan/relational/domain.h"

namespace nidplan::planning {

class SuccessorIndex {
 public:
  SuccessorIndex(const relational::Domain& domain, const relational::CoverageChecker& coverage,
                 const std::vector<relational::GroundAction>& actions);

  /// Indices (ascending, no repeats) of the actions some rule of which may cover in `s`: a
  /// superset of the applicable ones.
  std::vector<std::uint32_t> candidates(const relational::State& s) const;
  /// Actions with a rule that no atom can watch (always proposed).
  std::size_t unwatchedCount() const { return always_.size(); }

 private:
  std::unordered_map<relational::GroundAtom, std::vector<std::uint32_t>> watchers_;
  std::vector<std::uint32_t> always_;
};

}  // namespace nidplan::planning
