#include "nidplan/planning/replan.h"

#include <algorithm>
#include <queue>
#include <unordered_map>

#include "nidplan/planning/simulator.h"
#include "nidplan/util/stopwatch.h"

namespace nidplan::planning {

using namespace relational;

ReplanPlanner::ReplanPlanner(const PlanningTask& task) : Planner(task) {
  params_ = util::ParameterSet(name());
  params_.declare("heuristic", "0: h_add, 1: h_FF", &heuristic_choice_, 0, 1);
  params_.declare("samples", "node expansions allowed in one search", &samples_, 1, 1e9);
  params_.declare("min_probability",
                  "outcomes less likely than this are left out of the determinization (0: all "
                  "outcomes)",
                  &min_probability_, 0, 1);
}

Decision ReplanPlanner::decide(const State& state, const Budget& budget) {
  if (task_->isGoal(state))
    return Decision{DecisionStatus::GoalReached, {}, {}, 0, 0, "the goal holds"};
  // follow the plan while the world did what it expected
  if (next_ > 0 && next_ < plan_.size() && state == expected_[next_ - 1]) {
    Decision d;
    d.status = DecisionStatus::Chosen;
    d.action = task_->actions()[plan_[next_]];
    for (std::size_t i = next_; i < plan_.size(); ++i)
      d.plan.push_back(task_->actions()[plan_[i]]);
    ++next_;
    return d;
  }
  return search(state, budget);
}

Decision ReplanPlanner::search(const State& start, const Budget& budget) {
  if (!heuristic_)
    heuristic_ = std::make_unique<RelaxedHeuristic>(*task_, start);
  const bool ff = heuristic_choice_ != 0;
  const std::size_t limit = sampleBudget(budget);
  util::Stopwatch clock;
  auto h = [&](const State& s) { return ff ? heuristic_->hFF(s) : heuristic_->hAdd(s); };

  struct Node {
    State state;
    std::int64_t parent;
    std::size_t action;
  };
  std::vector<Node> nodes;
  std::unordered_map<State, std::size_t, StateHash> seen;
  using Entry = std::pair<double, std::size_t>;  // (h, node): ties by age, for determinism
  std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> open;
  plan_.clear();
  expected_.clear();
  next_ = 0;
  Decision d;
  if (task_->applicableActions(start).empty()) {
    d.status = DecisionStatus::NoApplicableAction;
    d.reason = "no action is covered by a rule that changes something";
    return d;
  }
  const RuleSimulator sim(*task_);
  const double h0 = h(start);
  if (h0 == RelaxedHeuristic::kInfinity) {
    d.status = DecisionStatus::NoSensibleAction;
    d.reason = "the goal is unreachable even in the delete relaxation of the determinization";
    return d;
  }
  nodes.push_back({start, -1, 0});
  seen.emplace(start, 0);
  open.push({h0, 0});
  std::int64_t goal = -1;
  std::size_t expanded = 0;
  while (!open.empty() && goal < 0) {
    if (expanded >= limit || (expanded > 0 && clock.seconds() > budget.seconds))
      break;
    const std::size_t id = open.top().second;
    open.pop();
    // deferred evaluation (as in Fast Downward's lazy search): a node waits in the queue with
    // its parent's h and gets its own when it is expanded, so h runs once per expansion rather
    // than once per successor
    const double hs = id == 0 ? h0 : h(nodes[id].state);
    if (hs == RelaxedHeuristic::kInfinity)
      continue;  // a dead end, even relaxed
    ++expanded;
    const State s = nodes[id].state;  // copy: nodes may grow
    for (const PlanningTask::Applicable& ap : task_->applicable(s)) {
      const std::size_t a = ap.action;
      const Covering& c = ap.covering;
      const Rule& rule = task_->domain().rules.rules[c.rule];
      for (std::size_t k = 0; k < rule.outcomes.size(); ++k) {
        const Outcome& o = rule.outcomes[k];
        if (o.probability <= 0.0 || (o.changes.empty() && rule.parts.empty()) ||
            o.probability < min_probability_ * rule.probabilityTotal())
          continue;  // the determinization's actions
        // conditional parts at their most likely outcomes
        State next = rule.parts.empty() ? applyOutcome(s, o, c.sub, task_->domain().symbols)
                                        : sim.apply(s, c, static_cast<int>(k)).next;
        if (next == s)
          continue;
        if (seen.count(next))
          continue;
        const bool is_goal = task_->isGoal(next) || (waypoints_ && waypoints_->count(next) > 0);
        nodes.push_back({next, static_cast<std::int64_t>(id), a});
        seen.emplace(std::move(next), nodes.size() - 1);
        if (is_goal) {
          goal = static_cast<std::int64_t>(nodes.size() - 1);
          break;
        }
        open.push({hs, nodes.size() - 1});
      }
      if (goal >= 0)
        break;
    }
  }
  d.samples = expanded;
  if (goal < 0) {
    d.status = DecisionStatus::NoSensibleAction;
    d.reason = open.empty()
                   ? (min_probability_ > 0.0
                          ? "no plan reaches the goal with the outcomes of probability at least " +
                                std::to_string(min_probability_)
                          : "no plan reaches the goal, even when every outcome can be chosen")
                   : "the search stopped after " + std::to_string(expanded) + " expansions";
    return d;
  }
  for (std::int64_t n = goal; nodes[n].parent >= 0; n = nodes[n].parent) {
    plan_.push_back(nodes[n].action);
    expected_.push_back(nodes[n].state);
  }
  std::reverse(plan_.begin(), plan_.end());
  std::reverse(expected_.begin(), expected_.end());
  d.status = DecisionStatus::Chosen;
  d.action = task_->actions()[plan_.front()];
  for (std::size_t a : plan_)
    d.plan.push_back(task_->actions()[a]);
  d.value = -static_cast<double>(plan_.size());
  next_ = 1;
  return d;
}

}  // namespace nidplan::planning
