#include "nidplan/tuning/success_rate_export.h"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <sstream>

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
      const auto match = io::matchOutcome(rule, r.outcome, symbols);
      if (!match)
        continue;
      const std::optional<std::size_t> o = match->first;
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

std::string rulesWithSuccessRate(const RuleSet& rules, const SymbolTable& symbols,
                                 const ObjectTable& objects, const SuccessRate& rate) {
  RuleSet changed = rules;
  RuleSet only;
  for (std::size_t i : applySuccessRates(changed, symbols, {rate})) {
    only.rules.push_back(changed.rules[i]);
    only.rules.back().comments.clear();
  }
  only.reindex();
  return io::writeRules(only, symbols, objects);
}

std::string ruleOnOneLine(const std::string& rule_text) {
  // Sections ACTION:, CONTEXT:, OUTCOMES:, each followed by indented lines.
  std::string action, context, outcomes, *section = nullptr;
  std::istringstream in(rule_text);
  for (std::string line; std::getline(in, line);) {
    const std::size_t first = line.find_first_not_of(" \t");
    if (first == std::string::npos || line[first] == '#')
      continue;
    const std::string text = line.substr(first);
    if (text == "ACTION:")
      section = &action;
    else if (text == "CONTEXT:")
      section = &context;
    else if (text == "OUTCOMES:")
      section = &outcomes;
    else if (section == &outcomes) {
      // the probability with two decimals, as the thesis's tables give it
      char p[32];
      std::snprintf(p, sizeof p, "%.2f", std::strtod(text.c_str(), nullptr));
      const std::size_t space = text.find(' ');
      outcomes += (outcomes.empty() ? "" : "; ") + std::string(p) +
                  (space == std::string::npos ? "" : text.substr(space));
    } else if (section) {
      *section += (section->empty() ? "" : " ") + text;
    }
  }
  return action + ": " + (context == "--" ? "" : context) + " -> " + outcomes;
}

}  // namespace nidplan::tuning
