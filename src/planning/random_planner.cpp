#include "nidplan/planning/random_planner.h"

namespace nidplan::planning {

Decision RandomPlanner::decide(const State& state, const Budget&) {
  Decision d;
  if (task_->isGoal(state))
    return Decision{DecisionStatus::GoalReached, {}, {}, 0, 0, "the goal holds"};
  const std::vector<std::size_t> actions = task_->applicableActions(state);
  if (actions.empty()) {
    d.status = DecisionStatus::NoApplicableAction;
    d.reason = "no action is covered by a rule that changes something";
    return d;
  }
  d.status = DecisionStatus::Chosen;
  d.action = task_->actions()[actions[rng_.below(actions.size())]];
  d.samples = 1;
  return d;
}

}  // namespace nidplan::planning
