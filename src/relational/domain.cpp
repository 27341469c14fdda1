#include "nidplan/relational/domain.h"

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

std::vector<GroundAction> Domain::groundActions() const {
  std::vector<GroundAction> out;
  for (SymbolId s : actionSymbols()) {
    const int arity = symbols[s].arity;
    forEachTuple(objects.size(), arity, [&](const auto& args) {
      GroundAction a;
      a.symbol = s;
      a.arity = static_cast<std::uint8_t>(arity);
      a.args = args;
      out.push_back(a);
    });
  }
  return out;
}

}  // namespace nidplan::relational
