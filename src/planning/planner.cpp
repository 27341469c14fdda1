#include "nidplan/planning/planner.h"

#include <algorithm>

#include "nidplan/planning/relaxed_heuristic.h"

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

std::size_t Planner::depthLimit(const Budget& b, int max_horizon) {
  const std::size_t cap = max_horizon > 0 ? static_cast<std::size_t>(max_horizon) : kDefaultDepth;
  if (b.steps_left > 0)
    return max_horizon > 0 ? std::min(cap, b.steps_left) : b.steps_left;
  return cap;
}

std::string Planner::explainNoPlan(const State& state, std::size_t steps,
                                   const std::string& searched) const {
  // h_max over the delete relaxation of the all-outcomes determinization is a lower bound on
  // the length of every plan that some sequence of outcomes could follow
  RelaxedHeuristic h(*task_, state);
  const double bound = h.hMax(state);
  if (bound == RelaxedHeuristic::kInfinity)
    return "unreachable: no sequence of outcomes reaches the goal, even in the delete "
           "relaxation of the all-outcomes determinization";
  if (bound > static_cast<double>(steps))
    return "unreachable within " + std::to_string(steps) + " steps: every plan needs at least " +
           std::to_string(static_cast<long long>(bound)) +
           " (the all-outcomes determinization's relaxed bound)";
  return "not found: " + searched + " (the goal may be reachable: the all-outcomes " +
         "determinization's relaxed bound is " + std::to_string(static_cast<long long>(bound)) +
         " steps; more time, --samples or --planner hindsight may find it)";
}

}  // namespace nidplan::planning
