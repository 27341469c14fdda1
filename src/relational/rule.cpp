#include "nidplan/relational/rule.h"

#include <algorithm>

namespace nidplan::relational {

const std::vector<std::string>& standardVariableNames() {
  static const std::vector<std::string> names = {"X", "Y", "Z", "V", "W", "U"};
  return names;
}

std::vector<int> Rule::actionVariables() const {
  std::vector<int> vars;
  if (!is_default)
    collectVariables(action, vars);
  return vars;
}

std::vector<int> Rule::deicticVariables() const {
  const std::vector<int> args = actionVariables();
  std::vector<int> vars;
  for (const Literal& l : context)
    collectVariables(l, vars);
  std::vector<int> out;
  for (int v : vars)
    if (std::find(args.begin(), args.end(), v) == args.end())
      out.push_back(v);
  return out;
}

namespace {
bool someChange(const std::vector<Outcome>& outcomes) {
  for (const Outcome& o : outcomes)
    if (!o.changes.empty() && o.probability > 0.0)
      return true;
  return false;
}
}  // namespace

bool Rule::changesSomething() const {
  if (someChange(outcomes))
    return true;
  for (const ConditionalPart& p : parts)
    if (someChange(p.outcomes))
      return true;
  return false;
}

double Rule::probabilityTotal() const {
  double total = noise_probability;
  for (const Outcome& o : outcomes)
    total += o.probability;
  return total;
}

bool operator==(const Outcome& a, const Outcome& b) {
  return a.probability == b.probability && a.changes == b.changes && a.reward == b.reward;
}

bool operator==(const Rule& a, const Rule& b) {
  if (a.is_default != b.is_default)
    return false;
  if (!a.is_default && a.action != b.action)
    return false;
  auto sameParts = [&] {
    if (a.parts.size() != b.parts.size())
      return false;
    for (std::size_t i = 0; i < a.parts.size(); ++i)
      if (a.parts[i].context != b.parts[i].context || a.parts[i].outcomes != b.parts[i].outcomes)
        return false;
    return true;
  };
  return a.context == b.context && a.outcomes == b.outcomes &&
         a.noise_probability == b.noise_probability && a.variable_names == b.variable_names &&
         a.comments == b.comments && sameParts();
}

void RuleSet::ensureDefaultRule() {
  reindex();
  if (hasDefaultRule())
    return;
  Rule d;
  d.is_default = true;
  d.outcomes.push_back(Outcome{1.0, {}, std::nullopt});
  d.noise_probability = 0.0;
  d.variable_names = standardVariableNames();
  rules.insert(rules.begin(), std::move(d));
  reindex();
}

void RuleSet::reindex() {
  default_rule_ = static_cast<std::size_t>(-1);
  by_action_.clear();
  for (std::size_t i = 0; i < rules.size(); ++i) {
    const Rule& r = rules[i];
    if (r.is_default) {
      if (!hasDefaultRule())
        default_rule_ = i;
      continue;
    }
    if (by_action_.size() <= r.action.symbol)
      by_action_.resize(r.action.symbol + 1);
    by_action_[r.action.symbol].push_back(i);
  }
}

const std::vector<std::size_t>& RuleSet::rulesFor(SymbolId action) const {
  return action < by_action_.size() ? by_action_[action] : none_;
}

}  // namespace nidplan::relational
