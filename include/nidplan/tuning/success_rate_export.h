#pragma once
// Writing a measured success rate into the rules the planner owns (thesis table 5.3): the rule
// for the primitive's action whose outcome is the primitive's desired outcome gets probability
// s for that outcome and 1 - s for noise. Every other rule, comment and the order stay as they
// are; the file is replaced atomically, so a failure leaves the old one intact.

#include <string>
#include <vector>

#include "nidplan/relational/object.h"
#include "nidplan/relational/rule.h"
#include "nidplan/relational/symbol.h"

namespace nidplan::tuning {

struct SuccessRate {
  std::string action;   // the action symbol, e.g. graspCylinder
  std::string outcome;  // the desired outcome's literals as in a rules file: "inhand(X) -on(X Y)"
  double s = 0.0;       // measured success rate in [0, 1]
};

/// Applies the rates in memory. util::InputError when no rule of the action has that outcome,
/// when the matching rule has outcomes besides the desired one and noise (they would have to
/// be given probabilities too), or when s is outside [0, 1]. Returns the indices of the rules
/// changed.
std::vector<std::size_t> applySuccessRates(relational::RuleSet& rules,
                                           const relational::SymbolTable& symbols,
                                           const std::vector<SuccessRate>& rates);

/// Reads `rules_file`, applies the rates and writes the result to `out_file` (which may be the
/// same file) atomically.
void exportSuccessRates(const std::string& symbols_file, const std::string& rules_file,
                        const std::vector<SuccessRate>& rates, const std::string& out_file);

/// The rules a rate changes, with it applied, as a rules file holds them (libPRADA's format,
/// without comments): what the planner would believe of the action at that success rate.
std::string rulesWithSuccessRate(const relational::RuleSet& rules,
                                 const relational::SymbolTable& symbols,
                                 const relational::ObjectTable& objects, const SuccessRate& rate);

/// A rule in that format on one line, probabilities with two decimals, as thesis tables 5.4
/// and 5.5 show them: "placeCylinder(X Y): inhand(X) ... -> 0.67 on(X Y) ...; 0.33 <noise>".
std::string ruleOnOneLine(const std::string& rule_text);

}  // namespace nidplan::tuning
