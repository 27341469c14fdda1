#include "nidplan/planning/successor_index.h"

#include <algorithm>
#include <optional>

namespace nidplan::planning {

using namespace relational;

namespace {

// Symbols some outcome changes: their atoms are true in fewer states than static facts, which
// makes them the better watch.
std::vector<char> changedSymbols(const Domain& d) {
  std::vector<char> changed(d.symbols.size(), 0);
  auto mark = [&](const std::vector<Outcome>& outcomes) {
    for (const Outcome& o : outcomes)
      for (const Literal& l : o.changes)
        changed[l.symbol] = 1;
  };
  for (const Rule& r : d.rules.rules) {
    mark(r.outcomes);
    for (const ConditionalPart& p : r.parts)
      mark(p.outcomes);
  }
  return changed;
}

// The atom that watches rule `rule` bound to an action by `sub`: a positive binary literal of
// its context over primitive symbols whose terms are all bound, a changed symbol's first, then the
// one with the most arguments (the most specific). None when no literal qualifies.
std::optional<GroundAtom> watchAtom(const Rule& rule, const Substitution& sub, const Domain& d,
                                    const std::vector<char>& changed) {
  std::optional<GroundAtom> best;
  int best_rank = -1;
  for (const Literal& l : rule.context) {
    if (l.relation != Relation::True || d.symbols[l.symbol].isDerived())
      continue;
    bool bound = true;
    for (int i = 0; i < l.arity; ++i)
      bound = bound && resolve(l.args[i], sub) != kUnbound;
    if (!bound)
      continue;  // a deictic reference: its atom is not known before matching
    const int rank = (changed[l.symbol] ? 16 : 0) + l.arity;
    if (rank > best_rank) {
      best_rank = rank;
      best = groundAtom(l, sub);
    }
  }
  return best;
}

}  // namespace

SuccessorIndex::SuccessorIndex(const Domain& domain, const CoverageChecker& coverage,
                               const std::vector<GroundAction>& actions) {
  const std::vector<char> changed = changedSymbols(domain);
  for (std::size_t a = 0; a < actions.size(); ++a) {
    const auto id = static_cast<std::uint32_t>(a);
    bool always = false;
    std::vector<GroundAtom> watches;
    for (std::size_t r : coverage.candidateRules(actions[a])) {
      Substitution sub;
      if (!coverage.bindAction(r, actions[a], sub))
        continue;  // cannot cover this action in any state
      const std::optional<GroundAtom> w = watchAtom(domain.rules.rules[r], sub, domain, changed);
      if (!w) {
        always = true;
        break;
      }
      watches.push_back(*w);
    }
    if (always) {
      always_.push_back(id);
      continue;
    }
    std::sort(watches.begin(), watches.end());
    watches.erase(std::unique(watches.begin(), watches.end()), watches.end());
    for (GroundAtom w : watches)
      watchers_[w].push_back(id);
  }
}

std::vector<std::uint32_t> SuccessorIndex::candidates(const State& s) const {
  std::vector<std::uint32_t> out = always_;
  for (GroundAtom f : s.facts()) {
    auto it = watchers_.find(f);
    if (it != watchers_.end())
      out.insert(out.end(), it->second.begin(), it->second.end());
  }
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

}  // namespace nidplan::planning
