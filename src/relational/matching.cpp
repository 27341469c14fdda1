#include "nidplan/relational/matching.h"

#include <algorithm>

namespace nidplan::relational {

Matcher::Matcher(const std::vector<Literal>& literals, const std::vector<int>& bound,
                 const std::vector<int>& free)
    : literals_(literals), bound_(bound), free_(free), checks_(free.size() + 1) {
  for (std::size_t i = 0; i < literals_.size(); ++i) {
    std::vector<int> vars;
    collectVariables(literals_[i], vars);
    std::size_t depth = 0;
    for (int v : vars) {
      auto it = std::find(free_.begin(), free_.end(), v);
      if (it != free_.end())
        depth = std::max(depth, static_cast<std::size_t>(it - free_.begin()) + 1);
    }
    checks_[depth].push_back(static_cast<int>(i));
  }
}

bool Matcher::checks(std::size_t depth, const State& state, const Substitution& sub) const {
  for (int i : checks_[depth])
    if (!holds(literals_[i], sub, state))
      return false;
  return true;
}

int Matcher::count(const State& state, const Substitution& sub, int limit) const {
  int n = 0;
  forEach(state, sub, [&](const Substitution&) { return ++n < limit; });
  return n;
}

}  // namespace nidplan::relational
