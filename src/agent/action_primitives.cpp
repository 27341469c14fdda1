#include "nidplan/agent/action_primitives.h"

#include <algorithm>

#include "nidplan/sim/primitive_trial.h"
#include "nidplan/util/error.h"

namespace nidplan::agent {

ActionPrimitives::ActionPrimitives(std::vector<motion::MotionPrimitive> primitives,
                                   const relational::Domain& domain)
    : primitives_(std::move(primitives)) {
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

std::map<std::string, std::string> ActionPrimitives::bind(const motion::MotionPrimitive& primitive,
                                                          const relational::GroundAction& action,
                                                          const relational::Domain& domain) {
  std::map<std::string, std::string> b;
  const std::vector<std::string>& args = primitive.arguments();
  for (std::size_t i = 0; i < args.size() && static_cast<int>(i) < action.arity; ++i)
    b[args[i]] = domain.objects.name(action.args[i]);
  return b;
}

}  // namespace nidplan::agent
