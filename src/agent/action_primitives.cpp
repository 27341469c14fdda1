#include "nidplan/agent/action_primitives.h"

#include <algorithm>

#include "nidplan/sim/primitive_trial.h"
#include "nidplan/util/error.h"

namespace nidplan::agent {

ActionPrimitives::ActionPrimitives(std::vector<motion::MotionPrimitive> primitives,
                                   const relational::Domain& domain)
    : primitives_(std::move(primitives)) {
  // a primitive of an action no rule is about is never chosen: left out (learned rules may
  // lack an action the experience never showed)
  primitives_.erase(std::remove_if(primitives_.begin(), primitives_.end(),
                                   [&](const motion::MotionPrimitive& p) {
                                     const auto s = domain.symbols.find(p.action());
                                     return s && domain.symbols[*s].isAction() &&
                                            domain.rules.rulesFor(*s).empty();
                                   }),
                    primitives_.end());
  for (std::size_t i = 0; i < primitives_.size(); ++i) {
    const motion::MotionPrimitive& p = primitives_[i];
    const util::SourceLocation at{p.file(), 0, 0};
    const auto symbol = domain.symbols.find(p.action());
    if (!symbol || !domain.symbols[*symbol].isAction())
      throw util::InputError(at, "the domain has no action '" + p.action() + "'");
    const int arity = domain.symbols[*symbol].arity;
    if (static_cast<int>(p.arguments().size()) != arity)
      throw util::InputError(at, "the action " + p.action() + " takes " + std::to_string(arity) +
                                     (arity == 1 ? " argument" : " arguments") +
                                     ", the primitive names " +
                                     std::to_string(p.arguments().size()));
    try {
      desired_.push_back(sim::desiredRules(p, domain));
    } catch (const util::InputError& e) {
      const std::string message = e.what();  // an outcome that does not read names only itself
      if (message.find(p.file()) != std::string::npos)
        throw;
      throw util::InputError(at, message);
    }
    for (const auto& [index, changes] : desired_.back()) {
      const relational::Rule& rule = domain.rules.rules[index];
      for (int k = 0; k < rule.action.arity; ++k) {
        if (!rule.action.args[k].variable)
          continue;
        const std::string& name = rule.variable_names[rule.action.args[k].index];
        if (std::find(p.arguments().begin(), p.arguments().end(), name) == p.arguments().end())
          throw util::InputError(at, "the rule at " + rule.where.str() + " calls argument " +
                                         std::to_string(k + 1) + " of " + p.action() + " " + name +
                                         ", which is not one of the primitive's arguments");
      }
    }
    for (std::size_t j = 0; j < i; ++j)
      if (primitives_[j].action() == p.action())
        throw util::InputError(at, "a second primitive for " + p.action() + " (the first is " +
                                       primitives_[j].file() + ")");
  }
}

std::optional<std::size_t> ActionPrimitives::indexOf(const std::string& action) const {
  for (std::size_t i = 0; i < primitives_.size(); ++i)
    if (primitives_[i].action() == action)
      return i;
  return std::nullopt;
}

std::vector<std::string> ActionPrimitives::withoutPrimitive(
    const relational::Domain& domain) const {
  std::vector<std::string> out;
  for (relational::SymbolId s : domain.actionSymbols())
    if (!indexOf(domain.symbols[s].name))
      out.push_back(domain.symbols[s].name);
  std::sort(out.begin(), out.end());
  return out;
}

std::map<std::string, std::string> ActionPrimitives::bind(std::size_t primitive,
                                                          const relational::GroundAction& action,
                                                          const relational::Domain& domain) const {
  const relational::Rule& rule = domain.rules.rules[desired_[primitive].front().first];
  std::map<std::string, std::string> b;
  for (int k = 0; k < rule.action.arity && k < action.arity; ++k)
    if (rule.action.args[k].variable)
      b[rule.variable_names[rule.action.args[k].index]] = domain.objects.name(action.args[k]);
  return b;
}

}  // namespace nidplan::agent
