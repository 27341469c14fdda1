#include "nidplan/relational/io/outcome_text.h"

#include <algorithm>

#include "nidplan/relational/io/prada_files.h"

namespace nidplan::relational::io {

std::vector<Literal> readOutcomeOf(const Rule& rule, const std::string& text,
                                   const SymbolTable& symbols) {
  // The rules reader on a one-rule text, so that variables and syntax mean the same as in the
  // rule itself.
  std::string action = symbols[rule.action.symbol].name + "(";
  for (int i = 0; i < rule.action.arity; ++i) {
    const Term& t = rule.action.args[i];
    action += (i ? " " : "") + (t.variable ? rule.variable_names[t.index] : std::string("?"));
  }
  action += ")";
  std::string context;
  ObjectTable objects;
  for (const Literal& l : rule.context)
    context += " " + format(l, symbols, objects, rule.variable_names);
  const std::string probe = "ACTION:\n  " + action + "\nCONTEXT:\n " +
                            (context.empty() ? " --" : context) + "\nOUTCOMES:\n  1 " + text + "\n";
  const RuleSet one = readRules(probe, "outcome '" + text + "'", symbols, objects);
  return one.rules.at(0).outcomes.at(0).changes;
}

std::optional<std::size_t> findOutcome(const Rule& rule, const std::vector<Literal>& changes) {
  for (std::size_t i = 0; i < rule.outcomes.size(); ++i) {
    const std::vector<Literal>& have = rule.outcomes[i].changes;
    if (have.size() == changes.size() &&
        std::all_of(have.begin(), have.end(), [&](const Literal& l) {
          return std::find(changes.begin(), changes.end(), l) != changes.end();
        }))
      return i;
  }
  return std::nullopt;
}

}  // namespace nidplan::relational::io
