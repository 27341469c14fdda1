#pragma once
// Finding the substitutions of free variables under which a conjunction of literals holds.
// Distinct variables stand for distinct objects (Pasula et al. 2007; libPRADA does the same).

#include <vector>

#include "nidplan/relational/literal.h"
#include "nidplan/relational/state.h"

namespace nidplan::relational {

/// A compiled search: binds `free` in order, checking each literal as soon as its variables
/// are bound, so most dead ends are cut at the first variable.
class Matcher {
 public:
  /// `bound` are the variables bound before matching (their objects come with the call).
  Matcher(const std::vector<Literal>& literals, const std::vector<int>& bound,
          const std::vector<int>& free);

  /// Calls `visit(sub)` for every injective extension of `sub` over the free variables under
  /// which all literals hold; stops early when visit returns false. Returns the number visited.
  template <class Visit>
  int forEach(const State& state, Substitution sub, Visit&& visit) const;

  /// Number of matches, counting at most `limit` (coverage needs only 0, 1 or "more").
  int count(const State& state, const Substitution& sub, int limit) const;

  const std::vector<int>& freeVariables() const { return free_; }

 private:
  template <class Visit>
  bool search(const State& state, Substitution& sub, std::size_t depth, int& visited,
              Visit& visit) const;
  bool checks(std::size_t depth, const State& state, const Substitution& sub) const;

  std::vector<Literal> literals_;
  std::vector<int> bound_;
  std::vector<int> free_;
  std::vector<std::vector<int>>
      checks_;  // literals to test after binding depth d (d=0: none bound)
};

template <class Visit>
int Matcher::forEach(const State& state, Substitution sub, Visit&& visit) const {
  int visited = 0;
  if (!checks(0, state, sub))
    return 0;
  search(state, sub, 0, visited, visit);
  return visited;
}

template <class Visit>
bool Matcher::search(const State& state, Substitution& sub, std::size_t depth, int& visited,
                     Visit& visit) const {
  if (depth == free_.size()) {
    ++visited;
    return visit(static_cast<const Substitution&>(sub));
  }
  const int v = free_[depth];
  const auto n = static_cast<ObjectIndex>(state.objectCount());
  for (ObjectIndex o = 0; o < n; ++o) {
    bool taken = false;
    for (int b : bound_)
      taken = taken || sub.object[b] == o;
    for (std::size_t d = 0; d < depth && !taken; ++d)
      taken = sub.object[free_[d]] == o;
    if (taken)
      continue;
    sub.object[v] = o;
    if (checks(depth + 1, state, sub) && !search(state, sub, depth + 1, visited, visit)) {
      sub.object[v] = kUnbound;
      return false;
    }
  }
  sub.object[v] = kUnbound;
  return true;
}

}  // namespace nidplan::relational
