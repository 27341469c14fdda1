#include "nidplan/relational/goal.h"

namespace nidplan::relational {

bool Goal::holds(const State& state) const {
  const Substitution none;
  for (const Literal& l : literals)
    if (!relational::holds(l, none, state))
      return false;
  return true;
}

}  // namespace nidplan::relational
