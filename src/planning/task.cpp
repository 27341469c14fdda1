#include "nidplan/planning/task.h"

namespace nidplan::planning {

PlanningTask::PlanningTask(const relational::Domain& domain)
    : domain_(&domain), coverage_(domain.rules), actions_(domain.groundActions()) {}

std::vector<PlanningTask::Applicable> PlanningTask::applicable(const State& s) const {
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
