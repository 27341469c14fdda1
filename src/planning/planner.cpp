#include "nidplan/planning/planner.h"

namespace nidplan::planning {

const char* toString(DecisionStatus s) {
  switch (s) {
    case DecisionStatus::Chosen:
      return "chosen";
    case DecisionStatus::GoalReached:
      return "goal-reached";
    case DecisionStatus::NoApplicableAction:
      return "no-applicable-action";
    case DecisionStatus::NoSensibleAction:
      return "no-sensible-action";
    case DecisionStatus::OutOfTime:
      return "out-of-time";
  }
  return "?";
}

std::size_t Planner::sampleBudget(const Budget& b) const {
  if (b.samples > 0)
    return b.samples;
  return params_.has("samples") ? static_cast<std::size_t>(params_.get("samples")) : 1;
}

}  // namespace nidplan::planning
