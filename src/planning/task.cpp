#include "nidplan/planning/task.h"

#include <cmath>
#include <string>

#include "nidplan/util/error.h"

namespace nidplan::planning {

namespace {

// Every planner divides a rule's probabilities by their sum (Rule::probabilityTotal()); the
// readers refuse sums far from 1, but a rule set built or changed in code is checked here, once.
void checkProbabilities(const relational::RuleSet& rules) {
  for (std::size_t i = 0; i < rules.rules.size(); ++i) {
    const relational::Rule& r = rules.rules[i];
    bool ok = std::isfinite(r.noise_probability) && r.noise_probability >= 0.0;
    for (const relational::Outcome& o : r.outcomes)
      ok = ok && std::isfinite(o.probability) && o.probability >= 0.0;
    const std::string which =
        "rule " + std::to_string(i + 1) + (r.is_default ? " (the default)" : "");
    if (!ok)
      throw util::InputError(r.where, which + " has a negative or non-finite probability");
    const double total = r.probabilityTotal();
    if (!(total > 0.0) || !std::isfinite(total))
      throw util::InputError(
          r.where,
          which + "'s probabilities do not sum to a positive number: it has no outcome to sample");
  }
}

}  // namespace

PlanningTask::PlanningTask(const relational::Domain& domain)
    : domain_(&domain),
      coverage_(domain.rules),
      actions_(domain.groundActions()),
      index_(domain, coverage_, actions_) {
  checkProbabilities(domain.rules);
}

std::vector<PlanningTask::Applicable> PlanningTask::applicable(const State& s) const {
  std::vector<Applicable> out;
  for (std::uint32_t i : index_.candidates(s)) {
    relational::Covering c = coverage_.cover(s, actions_[i]);
    if (!c.by_default && domain_->rules.rules[c.rule].changesSomething())
      out.push_back({i, std::move(c)});
  }
  return out;
}

std::vector<PlanningTask::Applicable> PlanningTask::applicableByScan(const State& s) const {
  std::vector<Applicable> out;
  for (std::size_t i = 0; i < actions_.size(); ++i) {
    relational::Covering c = coverage_.cover(s, actions_[i]);
    if (!c.by_default && domain_->rules.rules[c.rule].changesSomething())
      out.push_back({i, std::move(c)});
  }
  return out;
}

std::vector<std::size_t> PlanningTask::applicableActions(const State& s) const {
  std::vector<std::size_t> out;
  for (const Applicable& a : applicable(s))
    out.push_back(a.action);
  return out;
}

std::string PlanningTask::actionName(const GroundAction& a) const {
  return relational::toString(a, domain_->symbols, domain_->objects);
}

}  // namespace nidplan::planning
