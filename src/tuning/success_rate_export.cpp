#include "nidplan/tuning/success_rate_export.h"

#include <algorithm>

#include "nidplan/relational/io/prada_files.h"
#include "nidplan/util/atomic_file.h"
#include "nidplan/util/error.h"

namespace nidplan::tuning {

using namespace relational;

namespace {

/// The outcome text as a rule with these variables would read it.
std::vector<Literal> parseOutcome(const std::string& text, const Rule& rule,
                                  const SymbolTable& symbols) {
  // Reuse the rules reader on a one-rule text so variables and syntax mean the same.
  std::string action = symbols[rule.action.symbol].name + "(";
  for (int i = 0; i < rule.action.arity; ++i) {
    const Term& t = rule.action.args[i];
    action += (i ? " " : "") + (t.variable ? rule.variable_names[t.index] : std::string("?"));
  }
  action += ")";
  std::string context;
  ObjectTable objects;
  for (const Literal& l : rule.context)
    context += " " + io::format(l, symbols, objects, rule.variable_names);
  const std::string probe = "ACTION:\n  " + action + "\nCONTEXT:\n " +
                            (context.empty() ? " --" : context) + "\nOUTCOMES:\n  1 " + text + "\n";
  const RuleSet one = io::readRules(probe, "outcome '" + text + "'", symbols, objects);
  return one.rules.at(0).outcomes.at(0).changes;
}

bool sameChanges(std::vector<Literal> a, std::vector<Literal> b) {
  if (a.size() != b.size())
    return false;
  return std::all_of(a.begin(), a.end(),
                     [&](const Literal& l) { return std::find(b.begin(), b.end(), l) != b.end(); });
}

}  // namespace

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
      const std::vector<Literal> want = parseOutcome(r.outcome, rule, symbols);
      auto it = std::find_if(rule.outcomes.begin(), rule.outcomes.end(),
                             [&](const Outcome& o) { return sameChanges(o.changes, want); });
      if (it == rule.outcomes.end())
        continue;
      if (rule.outcomes.size() != 1)
        throw util::InputError(rule.where, "the rule for " + r.action +
                                               " has outcomes besides the desired one and noise; "
                                               "cannot set its success rate alone");
      it->probability = r.s;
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
