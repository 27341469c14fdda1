#include "nidplan/tuning/success_rate_export.h"

#include <algorithm>

#include "nidplan/relational/io/outcome_text.h"
#include "nidplan/relational/io/prada_files.h"
#include "nidplan/util/atomic_file.h"
#include "nidplan/util/error.h"

namespace nidplan::tuning {

using namespace relational;

std::vector<std::size_t> applySuccessRates(RuleSet& rules, const SymbolTable& symbols,
                                           const std::vector<SuccessRate>& rates) {
  std::vector<std::size_t> changed;
  for (const SuccessRate& r : rates) {
    if (!(r.s >= 0.0 && r.s <= 1.0))
      throw util::InputError("success rate of " + r.action + " must lie in [0, 1], got " +
                             std::to_string(r.s));
    const auto sym = symbols.find(r.action);
    if (!sym || !symbols[*sym].isAction())
      throw util::InputError("no action symbol '" + r.action + "'");
    bool found = false;
    for (std::size_t i = 0; i < rules.rules.size(); ++i) {
      Rule& rule = rules.rules[i];
      if (rule.is_default || rule.action.symbol != *sym)
        continue;
      if (rule.action.arity > 0 && !rule.action.args[0].variable)
        continue;  // ground rules: skip
      const std::optional<std::size_t> o =
          io::findOutcome(rule, io::readOutcomeOf(rule, r.outcome, symbols));
      if (!o)
        continue;
      if (rule.outcomes.size() != 1)
        throw util::InputError(rule.where, "the rule for " + r.action +
                                               " has outcomes besides the desired one and noise; "
                                               "cannot set its success rate alone");
      rule.outcomes[*o].probability = r.s;
      rule.noise_probability = 1.0 - r.s;
      changed.push_back(i);
      found = true;
    }
    if (!found)
      throw util::InputError("no rule for " + r.action + " has the outcome '" + r.outcome + "'");
  }
  return changed;
}

void exportSuccessRates(const std::string& symbols_file, const std::string& rules_file,
                        const std::vector<SuccessRate>& rates, const std::string& out_file) {
  const SymbolTable symbols = io::readSymbols(util::readFile(symbols_file), symbols_file);
  ObjectTable objects;
  RuleSet rules = io::readRules(util::readFile(rules_file), rules_file, symbols, objects);
  applySuccessRates(rules, symbols, rates);
  util::writeFileAtomically(out_file, io::writeRules(rules, symbols, objects));
}

}  // namespace nidplan::tuning
