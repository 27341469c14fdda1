#include "nidplan/relational/goal.h"

namespace nidplan::relational {

bool Goal::holds(const State& state) const {
  const Substitution none;
  for (const Literal& l : literals)
    if (!relational::holds(l, none, state))
      return false;
  return true;
}

std::size_t Goal::satisfied(const State& state) const {
  const Substitution none;
  std::size_t n = 0;
  for (const Literal& l : literals)
    n += relational::holds(l, none, state) ? 1 : 0;
  return n;
}

}  // namespace nidplan::relational
