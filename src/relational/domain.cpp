#include "nidplan/relational/domain.h"

#include <algorithm>
#include <unordered_set>

#include "nidplan/relational/derivation.h"

namespace nidplan::relational {

std::vector<SymbolId> Domain::actionSymbols() const {
  std::vector<SymbolId> out;
  for (std::size_t s = 0; s < symbols.size(); ++s) {
    const auto id = static_cast<SymbolId>(s);
    if (symbols[id].isAction() && !rules.rulesFor(id).empty())
      out.push_back(id);
  }
  return out;
}

// A symbol with a lifted rule: every injective tuple. One with ground rules only (a converted
// PPDDL problem): the actions those rules name, which grounding found reachable; in the
// tuples' order, so that planners see them as they would among all tuples.
std::vector<GroundAction> Domain::groundActions() const {
  std::vector<GroundAction> out;
  for (SymbolId s : actionSymbols()) {
    const int arity = symbols[s].arity;
    std::vector<GroundAction> named;
    bool lifted = false;
    for (std::size_t r : rules.rulesFor(s)) {
      const Rule& rule = rules.rules[r];
      lifted = lifted || !rule.actionVariables().empty();
      GroundAction a;
      a.symbol = s;
      a.arity = static_cast<std::uint8_t>(arity);
      for (int k = 0; k < arity && !lifted; ++k)
        a.args[k] = rule.action.args[k].index;
      named.push_back(a);
    }
    if (lifted) {
      forEachTuple(objects.size(), arity, [&](const auto& args) {
        GroundAction a;
        a.symbol = s;
        a.arity = static_cast<std::uint8_t>(arity);
        a.args = args;
        out.push_back(a);
      });
      continue;
    }
    std::sort(named.begin(), named.end(),
              [](const GroundAction& x, const GroundAction& y) { return x.args < y.args; });
    named.erase(std::unique(named.begin(), named.end()), named.end());
    out.insert(out.end(), named.begin(), named.end());
  }
  return out;
}

void checkArgumentWidths(const SymbolTable& symbols, std::size_t object_count) {
  for (const Symbol& s : symbols.all()) {
    const std::size_t fit = maxObjectsForArity(s.arity);
    if (object_count > fit)
      throw util::InputError(s.where, "symbol '" + s.name + "' has " + std::to_string(s.arity) +
                                          " arguments: at that arity nidplan names at most " +
                                          std::to_string(fit) + " objects, and there are " +
                                          std::to_string(object_count));
  }
}

}  // namespace nidplan::relational
