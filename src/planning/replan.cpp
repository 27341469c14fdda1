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
  params_.declare("matched_heuristic",
                  "1: the heuristic relaxes the determinization the search plans in (without the "
                  "outcomes below min_probability); 0: it relaxes every outcome",
                  &matched_heuristic_);
  params_.declare("preferred",
                  "1: the steps of helpful actions (those of h_FF's relaxed plan) also wait in a "
                  "second queue, taken in turn with the first and first after progress; 0: one "
                  "queue",
                  &preferred_);
  params_.declare(
      "resume",
      "1: the unfinished search with the most expansions is kept, and a later search from "
      "its state (the next round's first decision) goes on with it; 0: every search "
      "starts over",
      &resume_);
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

RelaxedHeuristic& ReplanPlanner::heuristicFor(const State& reference) {
  // the determinization's own relaxation, or (matched_heuristic=0) that of all outcomes
  const double p = matched_heuristic_ ? min_probability_ : 0.0;
  for (auto& [q, h] : heuristics_)
    if (q == p)
      return *h;
  heuristics_.emplace_back(p, std::make_unique<RelaxedHeuristic>(*task_, reference, p));
  return *heuristics_.back().second;
}

std::size_t ReplanPlanner::heuristicEvaluations() const {
  std::size_t n = 0;
  for (const auto& [p, h] : heuristics_)
    n += h->evaluations();
  return n;
}

namespace {

// The determinization's successors of s: every kept outcome of every applicable action that
// changes the state, conditional parts at their most likely outcomes; visit(action, next) returns
// false to stop.
template <class Visit>
void forEachSuccessor(const PlanningTask& task, const RuleSimulator& sim, const State& s,
                      double min_probability, Visit&& visit) {
  for (const PlanningTask::Applicable& ap : task.applicable(s)) {
    const Covering& c = ap.covering;
    const Rule& rule = task.domain().rules.rules[c.rule];
    for (std::size_t k = 0; k < rule.outcomes.size(); ++k) {
      const Outcome& o = rule.outcomes[k];
      if (o.probability <= 0.0 || (o.changes.empty() && rule.parts.empty()) ||
          o.probability < min_probability * rule.probabilityTotal())
        continue;  // the determinization's actions
      State next = rule.parts.empty() ? applyOutcome(s, o, c.sub, task.domain().symbols)
                                      : sim.apply(s, c, static_cast<int>(k)).next;
      if (next == s)
        continue;
      if (!visit(ap.action, std::move(next)))
        return;
    }
  }
}

// Whether the step from s to next adds an atom of the last hFF's G1 (a helpful action's step).
bool addsHelpful(const RelaxedHeuristic& h, const State& s, const State& next) {
  for (GroundAtom a : next.facts())
    if (!s.holds(a) && h.helpful(a))
      return true;
  return false;
}

}  // namespace

bool ReplanPlanner::endsSearch(const State& s) const {
  return task_->isGoal(s) || (waypoints_ && waypoints_->count(s) > 0);
}

// The open lists of a search, kept when its time runs out so that the next search from the same
// state (the next round's first decision) goes on where it stopped.
struct ReplanPlanner::Frontier {
  struct Node {
    State state;
    std::int64_t parent;
    std::size_t action;
  };
  using Entry = std::pair<double, std::size_t>;  // (h, node): ties by age, for determinism
  using Queue = std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>>;
  State start;
  double min_probability = 0.0;
  double h0 = 0.0, best_h = 0.0;
  std::vector<Node> nodes;
  std::vector<char> closed;
  std::unordered_map<State, std::size_t, StateHash> seen;
  Queue open, open_preferred;
  std::size_t boost = 0;
  bool turn_preferred = false;
  std::size_t expanded = 0;  // over the searches that went on with it
};

ReplanPlanner::~ReplanPlanner() = default;

Decision ReplanPlanner::search(const State& start, const Budget& budget) {
  RelaxedHeuristic& heuristic = heuristicFor(start);
  const double heuristic_probability = matched_heuristic_ ? min_probability_ : 0.0;
  ++searches_;
  const bool ff = heuristic_choice_ != 0;
  const std::size_t limit = sampleBudget(budget);
  util::Stopwatch clock;
  const bool prefer = preferred_;
  auto h = [&](const State& s) {
    return ff ? heuristic.hFF(s) : prefer ? heuristic.hAddMarked(s) : heuristic.hAdd(s);
  };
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
  std::unique_ptr<Frontier> f;
  if (pending_ && pending_->start == start && pending_->min_probability == min_probability_) {
    f = std::move(pending_);  // the search stopped here before: go on
    ++resumed_;
  } else {
    if (!resume_)
      pending_.reset();
    f = std::make_unique<Frontier>();
    f->start = start;
    f->min_probability = min_probability_;
    f->h0 = f->best_h = h(start);
    if (f->h0 == RelaxedHeuristic::kInfinity) {
      d.status = DecisionStatus::NoSensibleAction;
      d.reason = "the goal is unreachable even in the delete relaxation of the determinization";
      if (heuristic_probability > 0.0)
        d.reason +=
            " with the outcomes of probability at least " + std::to_string(heuristic_probability);
      return d;
    }
    f->nodes.push_back({start, -1, 0});
    f->closed.push_back(0);
    f->seen.emplace(start, 0);
    f->open.push({f->h0, 0});
  }
  std::size_t expanded = 0;
  // helpful actions' steps (FF's, Hoffmann & Nebel 2001) wait in a second queue too, which is
  // taken in turn with the first and, after each expansion that lowers the best h, for
  // kPreferredBoost expansions in a row (Fast Downward's preferred operators with its boost,
  // Richter & Helmert, ICAPS 2009)
  std::int64_t goal = -1;
  while ((!f->open.empty() || !f->open_preferred.empty()) && goal < 0) {
    if (expanded >= limit || (expanded > 0 && clock.seconds() > budget.seconds))
      break;
    const bool from_preferred =
        !f->open_preferred.empty() && (f->open.empty() || f->boost > 0 || f->turn_preferred);
    Frontier::Queue& queue = from_preferred ? f->open_preferred : f->open;
    f->turn_preferred = !f->turn_preferred;
    f->boost -= f->boost > 0 && from_preferred ? 1 : 0;
    const std::size_t id = queue.top().second;
    queue.pop();
    if (f->closed[id])
      continue;  // met in the other queue first
    f->closed[id] = 1;
    // deferred evaluation (as in Fast Downward's lazy search): a node waits in the queue with
    // its parent's h and gets its own when it is expanded, so h runs once per expansion rather
    // than once per successor (and the helpful atoms marked are this node's)
    const State s = f->nodes[id].state;        // copy: nodes may grow
    const double hs = id == 0 ? f->h0 : h(s);  // the start's was the last evaluation
    if (hs == RelaxedHeuristic::kInfinity)
      continue;  // a dead end, even relaxed
    if (hs < f->best_h) {
      f->best_h = hs;
      f->boost += prefer ? kPreferredBoost : 0;
    }
    ++expanded;
    forEachSuccessor(*task_, sim, s, min_probability_, [&](std::size_t a, State next) {
      if (f->seen.count(next))
        return true;
      const bool is_goal = endsSearch(next);
      const bool helpful = prefer && !is_goal && addsHelpful(heuristic, s, next);
      f->nodes.push_back({next, static_cast<std::int64_t>(id), a});
      f->closed.push_back(0);
      f->seen.emplace(std::move(next), f->nodes.size() - 1);
      if (is_goal) {
        goal = static_cast<std::int64_t>(f->nodes.size() - 1);
        return false;
      }
      f->open.push({hs, f->nodes.size() - 1});
      if (helpful)
        f->open_preferred.push({hs, f->nodes.size() - 1});
      return true;
    });
  }
  if (goal < 0) {
    expansions_ += expanded;
    d.samples = expanded;
    d.status = DecisionStatus::NoSensibleAction;
    const bool exhausted = f->open.empty() && f->open_preferred.empty();
    d.reason = exhausted
                   ? (min_probability_ > 0.0
                          ? "no plan reaches the goal with the outcomes of probability at least " +
                                std::to_string(min_probability_)
                          : "no plan reaches the goal, even when every outcome can be chosen")
                   : "the search stopped after " + std::to_string(expanded) + " expansions";
    // the one kept is the one with the most expansions in it (the first decision's of a round,
    // which may take the round's time, not the short searches of the steps after it)
    f->expanded += expanded;
    if (!exhausted && resume_ && (!pending_ || pending_->expanded < f->expanded))
      pending_ = std::move(f);
    return d;
  }
  for (std::int64_t n = goal; f->nodes[n].parent >= 0; n = f->nodes[n].parent) {
    plan_.push_back(f->nodes[n].action);
    expected_.push_back(f->nodes[n].state);
  }
  std::reverse(plan_.begin(), plan_.end());
  std::reverse(expected_.begin(), expected_.end());
  return planned(expanded);
}

Decision ReplanPlanner::planned(std::size_t expanded) {
  expansions_ += expanded;
  Decision d;
  d.samples = expanded;
  d.status = DecisionStatus::Chosen;
  d.action = task_->actions()[plan_.front()];
  for (std::size_t a : plan_)
    d.plan.push_back(task_->actions()[a]);
  d.value = -static_cast<double>(plan_.size());
  next_ = 1;
  return d;
}

}  // namespace nidplan::planning
