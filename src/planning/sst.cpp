#include "nidplan/planning/sst.h"

#include <cmath>

namespace nidplan::planning {

SstPlanner::SstPlanner(const PlanningTask& task) : Planner(task), sim_(task) {
  params_ = util::ParameterSet(name());
  params_.declare("horizon", "depth of the sampling tree", &horizon_, 1, 100);
  params_.declare("samples", "branching factor b: successors sampled per action and node",
                  &samples_, 1, 1e9);
  params_.declare("discount", "discount factor gamma", &gamma_, 0, 1);
  params_.declare("noise_scaling", "factor on the value of a noise successor", &noise_scaling_, 0,
                  1);
}

double SstPlanner::qValue(const State& s, const relational::Covering& c, int depth) {
  const relational::Rule& rule = task_->domain().rules.rules[c.rule];
  std::vector<double> w;
  for (const auto& o : rule.outcomes)
    w.push_back(o.probability);
  w.push_back(rule.noise_probability);
  std::vector<std::size_t> counts(w.size(), 0);
  for (std::size_t i = 0; i < branching_; ++i)
    ++counts[rng_.categorical(w)];
  samples_used_ += branching_;
  double q = 0.0;
  for (std::size_t k = 0; k < counts.size(); ++k) {
    if (counts[k] == 0)
      continue;
    const int outcome = k + 1 == w.size() ? -1 : static_cast<int>(k);
    // the successors sampled for one outcome share one draw of the rule's conditional parts
    const Transition t = rule.parts.empty()
                             ? sim_.apply(s, c, outcome)
                             : sim_.apply(s, c, outcome, PartDraw::seeded(rng_.next()));
    double v = t.reward;
    reward_seen_ = reward_seen_ || t.reward > 0.0;
    if (task_->isGoal(t.next)) {
      v += task_->domain().goal.reward;  // absorbing goal
      reward_seen_ = true;
    } else {
      v += gamma_ * (t.noise ? noise_scaling_ : 1.0) * value(t.next, depth - 1);
    }
    q += static_cast<double>(counts[k]) / static_cast<double>(branching_) * v;
  }
  return q;
}

double SstPlanner::value(const State& s, int depth) {
  if (depth <= 0 || out_of_time_)
    return 0.0;
  if (clock_.seconds() > deadline_) {
    out_of_time_ = true;
    return 0.0;
  }
  // a state where nothing applies (a dead end) is worth nothing from here on
  double best = -INFINITY;
  for (const PlanningTask::Applicable& a : task_->applicable(s))
    best = std::max(best, qValue(s, a.covering, depth));
  return std::isfinite(best) ? best : 0.0;
}

Decision SstPlanner::decide(const State& state, const Budget& budget) {
  Decision d;
  if (task_->isGoal(state))
    return Decision{DecisionStatus::GoalReached, {}, {}, 0, 0, "the goal holds"};
  const int horizon = horizon_;
  branching_ = sampleBudget(budget);
  clock_.restart();
  deadline_ = budget.seconds;
  out_of_time_ = false;
  samples_used_ = 0;

  std::vector<PlanningTask::Applicable> actions = task_->applicable(state);
  if (actions.empty()) {
    d.status = DecisionStatus::NoApplicableAction;
    d.reason = "no action is covered by a rule that changes something";
    return d;
  }
  for (std::size_t i = actions.size(); i > 1; --i)
    std::swap(actions[i - 1], actions[rng_.below(i)]);
  double best = -INFINITY;
  std::size_t evaluated = 0;
  reward_seen_ = false;
  for (const PlanningTask::Applicable& a : actions) {
    const double q = qValue(state, a.covering, horizon);
    if (out_of_time_)
      break;
    ++evaluated;
    if (q > best) {
      best = q;
      d.action = task_->actions()[a.action];
    }
  }
  d.samples = samples_used_;
  d.value = best;
  if (evaluated == 0) {
    d.action.reset();
    d.status = DecisionStatus::OutOfTime;
    d.reason = "the time budget ran out before one action was evaluated";
  } else if (!reward_seen_) {
    d.action.reset();
    d.status = DecisionStatus::NoSensibleAction;
    d.reason = "no sampled successor within " + std::to_string(horizon) +
               " steps reaches the goal or earns a reward";
  } else {
    d.status = DecisionStatus::Chosen;
  }
  return d;
}

}  // namespace nidplan::planning
