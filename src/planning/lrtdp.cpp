#include "nidplan/planning/lrtdp.h"

#include <algorithm>
#include <cmath>

#include "nidplan/planning/simulator.h"

namespace nidplan::planning {

using namespace relational;

LrtdpPlanner::LrtdpPlanner(const PlanningTask& task) : Planner(task) {
  params_ = util::ParameterSet(name());
  params_.declare("samples", "trials per decision at most", &samples_, 1, 1e9);
  params_.declare("heuristic",
                  "the first value of a state on the all-outcomes determinization: 0: h_add, "
                  "1: h_FF",
                  &heuristic_choice_, 0, 1);
  params_.declare("dead_end_cost",
                  "D: the cost of giving a state up; a dead end (the goal unreachable in the "
                  "delete relaxation, or no applicable action) is worth D",
                  &dead_end_cost_, 1, 1e9);
  params_.declare("epsilon", "the Bellman residual below which a state may be labelled solved",
                  &epsilon_, 1e-9, 1e3);
  params_.declare("max_states",
                  "states the value table holds at most (past it the table is emptied and "
                  "filled again)",
                  &max_states_, 1000, 1e9);
  params_.declare("probe",
                  "1: until a dead end is met, take FF-Replan's step when no action applicable in "
                  "a state of its plan has a dead end among its outcomes, and keep its plans as a "
                  "policy keyed by state",
                  &probe_);
  params_.declare("probe_probability",
                  "the probe's determinization keeps the outcomes at least this likely (all, "
                  "when that finds no plan)",
                  &probe_probability_, 0, 1);
  params_.declare("probe_heuristic", "the probe's search: 0: h_add, 1: h_FF", &probe_heuristic_, 0,
                  1);
  params_.declare("probe_round_time",
                  "1: the probe's search may take the round's time left (up to the decision's "
                  "seconds); 0: the decision's share of it, as the trials",
                  &probe_round_time_);
  params_.declare("max_horizon",
                  "longest trial (0: the steps left in the trial or round, --max-steps)",
                  &max_horizon_, 0, 100000);
}

void LrtdpPlanner::beginRound(const Round& round) {
  // the table is kept: what the rounds before learned about the problem still holds
  round_clock_.restart();
  round_seconds_ = round.seconds_left / static_cast<double>(std::max<std::size_t>(1, round.left));
}

LrtdpPlanner::Slot* LrtdpPlanner::intern(const State& s) {
  auto it = table_.find(s);
  if (it != table_.end())
    return &*it;
  if (!heuristic_)
    heuristic_ = std::make_unique<RelaxedHeuristic>(*task_, s);
  Node n;
  if (task_->isGoal(s)) {
    n.solved = true;  // absorbing, worth nothing more
  } else {
    const double h = heuristic_choice_ ? heuristic_->hFF(s) : heuristic_->hAdd(s);
    n.v = std::min(h, dead_end_cost_);
    n.solved = h == RelaxedHeuristic::kInfinity;  // a dead end whatever the outcomes
    dead_end_met_ = dead_end_met_ || n.solved;
  }
  return &*table_.emplace(s, std::move(n)).first;
}

void LrtdpPlanner::expand(Slot* x) {
  Node& n = x->second;
  if (n.expanded)
    return;
  n.expanded = true;
  const RuleSimulator sim(*task_);
  for (const PlanningTask::Applicable& ap : task_->applicable(x->first)) {
    const Rule& rule = task_->domain().rules.rules[ap.covering.rule];
    Choice c{ap.action, {}};
    for (std::size_t k = 0; k < rule.outcomes.size(); ++k)
      if (rule.outcomes[k].probability > 0.0) {
        const Transition t = sim.apply(x->first, ap.covering, static_cast<int>(k));
        c.branches.push_back({t.probability, intern(t.next)});
      }
    if (rule.noise_probability > 0.0)  // the noise outcome keeps the state
      c.branches.push_back({rule.noise_probability / rule.probabilityTotal(), x});
    n.choices.push_back(std::move(c));
  }
  if (n.choices.empty()) {  // stuck: nothing applies
    n.v = dead_end_cost_;
    n.solved = true;
    dead_end_met_ = true;
  }
}

double LrtdpPlanner::q(const Choice& c) const {
  double sum = 1.0;  // unit cost per step
  for (const Branch& b : c.branches)
    sum += b.p * b.next->second.v;
  return sum;
}

std::size_t LrtdpPlanner::greedy(const Node& n) const {
  std::size_t best = 0;
  double best_q = q(n.choices[0]);
  for (std::size_t i = 1; i < n.choices.size(); ++i) {
    const double qi = q(n.choices[i]);
    if (qi < best_q) {  // ties to the first, in the order of task.actions()
      best_q = qi;
      best = i;
    }
  }
  return best;
}

double LrtdpPlanner::backup(Slot* x) {
  expand(x);
  Node& n = x->second;
  if (n.solved || n.choices.empty())
    return 0.0;
  // fSSPUDE: giving up at D caps every value
  const double v = std::min(dead_end_cost_, q(n.choices[greedy(n)]));
  const double residual = std::abs(v - n.v);
  n.v = v;
  return residual;
}

void LrtdpPlanner::trial(Slot* root, std::size_t depth) {
  std::vector<Slot*> visited;
  Slot* x = root;
  while (!x->second.solved && visited.size() < depth) {
    visited.push_back(x);
    backup(x);
    const Node& n = x->second;
    if (n.solved || n.choices.empty())
      break;
    const Choice& c = n.choices[greedy(n)];
    std::vector<double> w;
    w.reserve(c.branches.size());
    for (const Branch& b : c.branches)
      w.push_back(b.p);
    x = c.branches[rng_.categorical(w)].next;
    if (outOfTime())
      return;
  }
  while (!visited.empty()) {
    Slot* s = visited.back();
    visited.pop_back();
    if (outOfTime() || !checkSolved(s))
      break;
  }
}

bool LrtdpPlanner::checkSolved(Slot* x) {
  if (x->second.solved)
    return true;
  bool rv = true;
  std::vector<Slot*> open{x}, closed;
  std::unordered_map<const Slot*, char> seen{{x, 1}};
  while (!open.empty()) {
    if (outOfTime()) {
      rv = false;  // not proven: label nothing
      break;
    }
    Slot* s = open.back();
    open.pop_back();
    closed.push_back(s);
    if (backup(s) > epsilon_) {
      rv = false;
      continue;
    }
    const Node& n = s->second;
    if (n.solved || n.choices.empty())
      continue;
    for (const Branch& b : n.choices[greedy(n)].branches)
      if (!b.next->second.solved && seen.emplace(b.next, 1).second)
        open.push_back(b.next);
  }
  if (rv) {
    for (Slot* s : closed)
      s->second.solved = true;
  } else {
    for (auto it = closed.rbegin(); it != closed.rend(); ++it)
      backup(*it);
  }
  return rv;
}

double LrtdpPlanner::roundSecondsLeft(const Budget& budget) const {
  if (!std::isfinite(round_seconds_))
    return budget.seconds;
  return std::min(budget.seconds, std::max(round_seconds_ - round_clock_.seconds(), 1e-3));
}

double LrtdpPlanner::decisionSeconds(const Budget& budget, double v) const {
  if (!std::isfinite(round_seconds_))
    return budget.seconds;
  // the round's time left over the steps the value expects (the steps left where it knows none)
  const double left = round_seconds_ - round_clock_.seconds();
  double steps = budget.steps_left > 0 ? static_cast<double>(budget.steps_left) : 1.0;
  if (v < dead_end_cost_)
    steps = std::min(steps, std::max(1.0, v));
  return std::min(budget.seconds, std::max(left / steps, 1e-3));
}

bool LrtdpPlanner::planMeetsDeadEnd(const State& state, const Decision& plan) {
  const std::vector<State> expected = replan_->expectedStates();
  State s = state;
  for (std::size_t i = 0; i < plan.plan.size() && i < expected.size() && !outOfTime(); ++i) {
    expand(intern(s));  // values every outcome of every action here: dead ends show
    if (dead_end_met_)
      return true;
    s = expected[i];
  }
  return false;
}

std::optional<Decision> LrtdpPlanner::probe(const State& state, const Budget& budget) {
  Decision d;
  d.status = DecisionStatus::Chosen;
  if (auto it = policy_.find(state); it != policy_.end()) {
    d.action = task_->actions()[it->second];
    return d;
  }
  if (!replan_) {
    replan_ = std::make_unique<ReplanPlanner>(*task_);
    replan_->setWaypoints(&policy_);  // a plan back to the policy is enough (RFF)
  }
  Budget left = budget;
  left.seconds = seconds_;
  replan_->parameters().set("heuristic", probe_heuristic_);
  replan_->parameters().set("min_probability", probe_probability_);
  d = replan_->decide(state, left);
  if (d.status != DecisionStatus::Chosen && probe_probability_ > 0.0 && !outOfTime()) {
    replan_->parameters().set("min_probability", 0.0);
    left.seconds = seconds_ - clock_.seconds();
    d = replan_->decide(state, left);
  }
  if (d.status != DecisionStatus::Chosen || planMeetsDeadEnd(state, d))
    return std::nullopt;
  // the plan's steps become the policy where it has none yet
  const std::vector<State> expected = replan_->expectedStates();
  const std::vector<std::size_t> actions = replan_->plannedActions();
  State s = state;
  for (std::size_t i = 0; i < actions.size() && i < expected.size(); ++i) {
    policy_.emplace(s, actions[i]);
    s = expected[i];
  }
  return d;
}

double LrtdpPlanner::value(const State& s) {
  return intern(s)->second.v;
}

bool LrtdpPlanner::solved(const State& s) {
  return intern(s)->second.solved;
}

Decision LrtdpPlanner::decide(const State& state, const Budget& budget) {
  if (task_->isGoal(state))
    return Decision{DecisionStatus::GoalReached, {}, {}, 0, 0, "the goal holds"};
  if (table_.size() > static_cast<std::size_t>(max_states_))
    table_.clear();  // a bound on the memory: the values are learned again
  if (policy_.size() > static_cast<std::size_t>(max_states_))
    policy_.clear();
  clock_.restart();
  Slot* root = intern(state);
  expand(root);
  Decision d;
  if (root->second.choices.empty()) {
    d.status = DecisionStatus::NoApplicableAction;
    d.reason = "no action is covered by a rule that changes something";
    return d;
  }
  seconds_ = decisionSeconds(budget, root->second.v);
  if (probe_ && !dead_end_met_) {
    // a plan found serves the steps after this one too: its search may take the round's time
    // left (up to the decision's), not this step's share of it
    const double share = seconds_;
    if (probe_round_time_)
      seconds_ = roundSecondsLeft(budget);
    if (std::optional<Decision> planned = probe(state, budget))
      return *planned;
    seconds_ = std::max(0.0, share - clock_.seconds());
    clock_.restart();
  }
  const std::size_t depth = depthLimit(budget, max_horizon_);
  const std::size_t trials = sampleBudget(budget);
  std::size_t used = 0;
  while (!root->second.solved && used < trials && (used == 0 || !outOfTime())) {
    trial(root, depth);
    ++used;
  }
  backup(root);
  const Node& n = root->second;
  const Choice& best = n.choices[greedy(n)];
  d.status = DecisionStatus::Chosen;
  d.action = task_->actions()[best.action];
  d.value = q(best);
  d.samples = used;
  return d;
}

}  // namespace nidplan::planning
