#include "nidplan/planning/grounding.h"

#include "nidplan/relational/matching.h"

namespace nidplan::planning {

using namespace relational;

std::vector<char> staticSymbols(const Domain& d) {
  std::vector<char> statics(d.symbols.size(), 0);
  for (std::size_t s = 0; s < d.symbols.size(); ++s) {
    const Symbol& sym = d.symbols[static_cast<SymbolId>(s)];
    statics[s] = !sym.isAction() && !sym.isDerived();
  }
  auto unmark = [&](const std::vector<Outcome>& outcomes) {
    for (const Outcome& o : outcomes)
      for (const Literal& l : o.changes)
        statics[l.symbol] = 0;
  };
  for (const Rule& r : d.rules.rules) {
    unmark(r.outcomes);
    for (const ConditionalPart& p : r.parts)
      unmark(p.outcomes);
  }
  return statics;
}

void forEachGroundRule(
    const PlanningTask& task, const State& reference, const std::vector<char>& statics,
    const std::function<void(std::size_t, std::size_t, const Substitution&)>& visit) {
  const Domain& d = task.domain();
  std::vector<Matcher> static_match;
  static_match.reserve(d.rules.rules.size());
  for (const Rule& rule : d.rules.rules) {
    std::vector<Literal> fixed;
    for (const Literal& l : rule.context)
      if (statics[l.symbol])
        fixed.push_back(l);
    static_match.emplace_back(fixed, rule.actionVariables(), rule.deicticVariables());
  }
  const auto& actions = task.actions();
  for (std::size_t a = 0; a < actions.size(); ++a)
    for (std::size_t r : task.coverage().candidateRules(actions[a])) {
      Substitution sub;
      if (!task.coverage().bindAction(r, actions[a], sub))
        continue;
      static_match[r].forEach(reference, sub, [&](const Substitution& full) {
        visit(a, r, full);
        return true;
      });
    }
}

}  // namespace nidplan::planning
