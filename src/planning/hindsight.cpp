#include "nidplan/planning/hindsight.h"

#include <algorithm>
#include <map>
#include <queue>
#include <unordered_map>

#include "nidplan/planning/simulator.h"
#include "nidplan/util/stopwatch.h"

namespace nidplan::planning {

using namespace relational;

HindsightPlanner::HindsightPlanner(const PlanningTask& task) : Planner(task) {
  params_ = util::ParameterSet(name());
  params_.declare("samples", "sampled futures per decision", &samples_, 1, 1e6);
  params_.declare("expansions", "node expansions allowed in one future's search", &expansions_, 1,
                  1e9);
  params_.declare("heuristic", "0: h_add, 1: h_FF", &heuristic_choice_, 0, 1);
  params_.declare("max_horizon",
                  "longest plan in a future (0: the steps left in the trial, --max-steps)",
                  &max_horizon_, 0, 100000);
  params_.declare("avoid_dead_ends",
                  "1: a future's plan uses no action one of whose outcomes is a dead end (the "
                  "goal unreachable in the delete relaxation) unless there is no other plan",
                  &avoid_dead_ends_);
  params_.declare("probe",
                  "1: first plan as FF-Replan does, and take its step when no step of its plan is "
                  "risky",
                  &probe_);
  params_.declare("min_futures",
                  "futures solved before the sampling stops when each of them has a plan without "
                  "risk (the most frequent first step is then taken)",
                  &min_futures_, 1, 1e6);
  params_.declare("dead_end_depth",
                  "a dead end of depth k: the goal unreachable in the delete relaxation (k = 0), "
                  "or every applicable action has an outcome that is a dead end of depth k - 1; "
                  "the depth of the dead ends avoided",
                  &dead_end_depth_, 0, 20);
  params_.declare("candidates",
                  "most actions evaluated in every future, those the most futures' plans start "
                  "with first",
                  &candidates_, 1, 1e6);
}

namespace {

constexpr std::uint8_t kArrivals = 3;  // times one state may enter a future's search
constexpr int kRepairs = 16;           // searches again after forbidding a risky step

// The outcome a future gives action `a` in `s` at step `t`: a uniform number from the hash of
// all four picks one by the rule's probabilities, the noise outcome included, and seeds the
// draws of the rule's conditional parts. The step is in it so that an action that failed can
// succeed when tried again later, as in the world.
struct FutureDraw {
  int outcome = -1;
  PartDraw parts;
};
FutureDraw futureOutcome(std::uint64_t future, const State& s, std::size_t a, std::size_t t,
                         const Rule& rule) {
  const std::uint64_t h = util::Rng::derive(util::Rng::derive(future ^ s.hash(), t), a);
  const double u = static_cast<double>(h >> 11) * 0x1.0p-53 * rule.probabilityTotal();
  const PartDraw parts = PartDraw::seeded(util::Rng::derive(h, 1));
  double sum = 0.0;
  for (std::size_t k = 0; k < rule.outcomes.size(); ++k) {
    sum += rule.outcomes[k].probability;
    if (u < sum)
      return {static_cast<int>(k), parts};
  }
  return {-1, parts};  // noise
}

}  // namespace

bool HindsightPlanner::deadEnd(const State& s, int level) {
  if (task_->isGoal(s))
    return false;
  DeadEnd& known = dead_ends_[s];
  if (known.dead_at >= 0 && known.dead_at <= level)
    return true;
  if (known.clear_at >= level)
    return false;
  if (dead_ends_.size() > 1000000) {
    dead_ends_.clear();  // a bound on the memory; the entries are cheap to recompute
    return deadEnd(s, level);
  }
  if (!heuristic_)
    heuristic_ = std::make_unique<RelaxedHeuristic>(*task_, s);
  bool dead = heuristic_->hAdd(s) == RelaxedHeuristic::kInfinity;
  dead_end_met_ = dead_end_met_ || dead;
  if (!dead && level > 0) {
    // every action risks a dead end of the level below (none applies: stuck)
    dead = true;
    for (const PlanningTask::Applicable& ap : task_->applicable(s))
      if (!risky(s, ap.covering, level - 1)) {
        dead = false;
        break;
      }
  }
  DeadEnd& entry = dead_ends_[s];  // the recursion may have rehashed the map
  if (dead)
    entry.dead_at = static_cast<std::int8_t>(level);
  else
    entry.clear_at = static_cast<std::int8_t>(level);
  return dead;
}

bool HindsightPlanner::risky(const State& s, const Covering& c, int level) {
  const Rule& rule = task_->domain().rules.rules[c.rule];
  const RuleSimulator sim(*task_);
  for (std::size_t k = 0; k < rule.outcomes.size(); ++k)
    if (rule.outcomes[k].probability > 0.0 &&
        deadEnd(sim.apply(s, c, static_cast<int>(k)).next, level))
      return true;
  return false;
}

HindsightPlanner::FuturePlan HindsightPlanner::solve(std::uint64_t future, const State& start,
                                                     std::size_t depth, std::size_t offset) {
  const FuturePlan first = search(future, start, depth, offset, nullptr);
  if (!avoid_dead_ends_ || !first.found)
    return first;
  // Repair: a step of the plan that risks a dead end is forbidden there, and the future solved
  // again. Checking the plan's steps only (not every successor in the search) keeps domains
  // without dead ends at the price of one plain search.
  const RuleSimulator sim(*task_);
  Forbidden forbidden;
  FuturePlan plan = first;
  for (int repair = 0; repair < kRepairs && plan.found; ++repair) {
    State s = start;
    bool clean = true;
    for (std::size_t i = 0; i < plan.actions.size() && clean; ++i) {
      const std::size_t a = plan.actions[i];
      const Covering c = task_->coverage().cover(s, task_->actions()[a]);
      if (risky(s, c, dead_end_depth_)) {
        forbidden[s].push_back(a);
        clean = false;
        break;
      }
      const Rule& rule = task_->domain().rules.rules[c.rule];
      const FutureDraw draw = futureOutcome(future, s, a, offset + i, rule);
      s = sim.apply(s, c, draw.outcome, draw.parts).next;
    }
    if (clean)
      return plan;
    plan = search(future, start, depth, offset, &forbidden);
  }
  FuturePlan risky = first;  // no plan without a risky step was found: the risky one
  risky.risky = true;
  return risky;
}

HindsightPlanner::FuturePlan HindsightPlanner::search(std::uint64_t future, const State& start,
                                                      std::size_t depth, std::size_t offset,
                                                      const Forbidden* forbidden) {
  FuturePlan out;
  if (task_->isGoal(start)) {
    out.found = true;
    return out;
  }
  if (!heuristic_)
    heuristic_ = std::make_unique<RelaxedHeuristic>(*task_, start);
  const bool ff = heuristic_choice_ != 0;
  auto h = [&](const State& s) { return ff ? heuristic_->hFF(s) : heuristic_->hAdd(s); };
  const RuleSimulator sim(*task_);
  struct Node {
    State state;
    std::int64_t parent;
    std::size_t action, depth;
  };
  std::vector<Node> nodes;
  std::unordered_map<State, std::uint8_t, StateHash> seen;  // arrivals
  using Entry = std::pair<double, std::size_t>;             // ties by age, for determinism
  std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> open;
  const double h0 = h(start);
  if (h0 == RelaxedHeuristic::kInfinity || h0 > static_cast<double>(depth))
    return out;  // h_FF may overestimate, but a plan it rules out this way is rarely there
  nodes.push_back({start, -1, 0, 0});
  seen.emplace(start, 1);
  open.push({h0, 0});
  std::int64_t goal = -1;
  std::size_t expanded = 0;
  const auto limit = static_cast<std::size_t>(expansions_);
  while (!open.empty() && goal < 0 && expanded < limit) {
    if (expanded % 64 == 63 && outOfTime())
      break;
    const std::size_t id = open.top().second;
    open.pop();
    // deferred evaluation, as in replan: a node waits with its parent's h
    const double hs = id == 0 ? h0 : h(nodes[id].state);
    if (hs == RelaxedHeuristic::kInfinity || nodes[id].depth + 1 > depth)
      continue;
    ++expanded;
    const State s = nodes[id].state;  // copy: nodes may grow
    const std::size_t next_depth = nodes[id].depth + 1;
    for (const PlanningTask::Applicable& ap : task_->applicable(s)) {
      const Rule& rule = task_->domain().rules.rules[ap.covering.rule];
      if (forbidden) {
        auto it = forbidden->find(s);
        if (it != forbidden->end() &&
            std::find(it->second.begin(), it->second.end(), ap.action) != it->second.end())
          continue;
      }
      const FutureDraw draw = futureOutcome(future, s, ap.action, offset + nodes[id].depth, rule);
      Transition t = sim.apply(s, ap.covering, draw.outcome, draw.parts);
      // a state may be reached again later, where its actions have other outcomes (a retry),
      // but only a few times, so that the search stays within a few times the state space
      std::uint8_t& arrivals = seen[t.next];
      if (arrivals >= kArrivals)
        continue;
      ++arrivals;
      const bool is_goal = task_->isGoal(t.next);
      nodes.push_back({std::move(t.next), static_cast<std::int64_t>(id), ap.action, next_depth});
      if (is_goal) {
        goal = static_cast<std::int64_t>(nodes.size() - 1);
        break;
      }
      open.push({hs, nodes.size() - 1});
    }
  }
  if (goal < 0)
    return out;
  out.found = true;
  for (std::int64_t n = goal; nodes[n].parent >= 0; n = nodes[n].parent)
    out.actions.push_back(nodes[n].action);
  std::reverse(out.actions.begin(), out.actions.end());
  return out;
}

HindsightPlanner::Score HindsightPlanner::evaluate(
    const State& state, const std::vector<PlanningTask::Applicable>& applicable, std::size_t a,
    const std::vector<std::uint64_t>& seeds, const std::vector<FuturePlan>& plans,
    std::size_t depth) {
  Score sc;
  sc.action = a;
  const Covering* covering = nullptr;
  for (const auto& ap : applicable)
    if (ap.action == a)
      covering = &ap.covering;
  const Rule& rule = task_->domain().rules.rules[covering->rule];
  const RuleSimulator sim(*task_);
  const bool risky_first = avoid_dead_ends_ && risky(state, *covering, dead_end_depth_);
  for (std::size_t f = 0; f < plans.size(); ++f) {
    if (sc.tried > 0 && outOfTime())
      break;
    ++sc.tried;
    FuturePlan p;
    if (plans[f].found && !plans[f].actions.empty() && plans[f].actions.front() == a) {
      p = plans[f];  // the future's own plan starts with it
      p.actions.erase(p.actions.begin());
    } else {
      const FutureDraw draw = futureOutcome(seeds[f], state, a, 0, rule);
      const State next = sim.apply(state, *covering, draw.outcome, draw.parts).next;
      if (task_->isGoal(next))
        p.found = true;
      else if (depth > 1)
        p = solve(seeds[f], next, depth - 1, 1);
      // the first step itself may be the risk
      p.risky = p.risky || risky_first;
    }
    if (p.found) {
      ++sc.reached;
      sc.clean += p.risky ? 0 : 1;
      sc.steps += 1 + p.actions.size();
    }
  }
  return sc;
}

std::optional<Decision> HindsightPlanner::safeReplan(const State& state, const Budget& budget) {
  if (!replan_)
    replan_ = std::make_unique<ReplanPlanner>(*task_);
  if (!heuristic_)
    heuristic_ = std::make_unique<RelaxedHeuristic>(*task_, state);
  Decision d = replan_->decide(state, budget);
  if (d.status != DecisionStatus::Chosen || d.plan.size() > depthLimit(budget, max_horizon_))
    return std::nullopt;  // none, or longer than the steps left
  const std::vector<State> expected = replan_->expectedStates();
  State s = state;
  for (std::size_t i = 0; i < d.plan.size() && i < expected.size(); ++i) {
    if (outOfTime() || risky(s, task_->coverage().cover(s, d.plan[i]), dead_end_depth_))
      return std::nullopt;
    s = expected[i];
  }
  if (dead_end_met_)
    return std::nullopt;  // the domain has dead ends: a safe-looking plan may still lead to one
  d.value = 1.0;
  return d;
}

Decision HindsightPlanner::decide(const State& state, const Budget& budget) {
  if (task_->isGoal(state))
    return Decision{DecisionStatus::GoalReached, {}, {}, 0, 0, "the goal holds"};
  Decision d;
  const std::vector<PlanningTask::Applicable> applicable = task_->applicable(state);
  if (applicable.empty()) {
    d.status = DecisionStatus::NoApplicableAction;
    d.reason = "no action is covered by a rule that changes something";
    return d;
  }
  clock_.restart();
  seconds_ = budget.seconds;
  if (probe_ && avoid_dead_ends_ && !dead_end_met_)
    if (std::optional<Decision> safe = safeReplan(state, budget))
      return *safe;
  const std::size_t depth = depthLimit(budget, max_horizon_);
  const std::size_t futures = sampleBudget(budget);
  std::vector<std::uint64_t> seeds(futures);
  for (auto& f : seeds)
    f = rng_.next();

  // the futures' own plans from here name the candidates
  std::vector<FuturePlan> plans;
  std::map<std::size_t, std::size_t> starts;  // action -> futures whose plan starts with it
  bool all_clean = true;
  for (std::size_t f = 0; f < futures; ++f) {
    if (f > 0 && outOfTime())
      break;
    plans.push_back(solve(seeds[f], state, depth));
    const FuturePlan& p = plans.back();
    if (p.found && !p.actions.empty())
      ++starts[p.actions.front()];
    all_clean = all_clean && p.found && !p.risky;
    // every future so far has a plan without risk, and no dead end has been met (where there
    // are some, a trap may be deeper than dead_end_depth): more futures would only refine the
    // tie between safe plans
    if (all_clean && !dead_end_met_ && plans.size() >= static_cast<std::size_t>(min_futures_))
      break;
  }
  d.samples = plans.size();
  if (starts.empty()) {
    d.status = DecisionStatus::NoSensibleAction;
    d.reason = explainNoPlan(state, depth,
                             "no plan of up to " + std::to_string(depth) + " steps in " +
                                 std::to_string(plans.size()) + " sampled futures");
    return d;
  }
  std::vector<std::pair<std::size_t, std::size_t>> ranked;  // (futures, action)
  for (const auto& [a, n] : starts)
    ranked.push_back({n, a});
  std::sort(ranked.begin(), ranked.end(), [](const auto& x, const auto& y) {
    return x.first != y.first ? x.first > y.first : x.second < y.second;
  });
  if (ranked.size() > static_cast<std::size_t>(candidates_))
    ranked.resize(static_cast<std::size_t>(candidates_));

  std::vector<Score> scores;
  for (const auto& [n, a] : ranked) {
    if (ranked.size() == 1 || all_clean)
      break;  // nothing to compare, or every future safe with its own plan (below)
    scores.push_back(evaluate(state, applicable, a, seeds, plans, depth));
    if (outOfTime())
      break;
  }
  if (all_clean) {
    scores.push_back(Score{ranked.front().second, 1, 1, 1, 0});  // the most frequent first step
  } else if (ranked.size() == 1) {
    scores.push_back(evaluate(state, applicable, ranked.front().second, seeds, plans, depth));
  }
  // no candidate is safe in every future: the other actions may hold a safe detour
  auto safe = [&](const Score& sc) { return sc.tried > 0 && sc.clean == sc.tried; };
  if (std::none_of(scores.begin(), scores.end(), safe))
    for (const PlanningTask::Applicable& ap : applicable) {
      if (outOfTime() || scores.size() >= static_cast<std::size_t>(candidates_) + ranked.size())
        break;
      if (std::any_of(scores.begin(), scores.end(),
                      [&](const Score& sc) { return sc.action == ap.action; }))
        continue;
      scores.push_back(evaluate(state, applicable, ap.action, seeds, plans, depth));
    }
  const Score* best = &scores.front();
  for (const Score& sc : scores)
    if (sc.tried > 0 && sc.better(*best))
      best = &sc;
  d.status = DecisionStatus::Chosen;
  d.action = task_->actions()[best->action];
  d.value = best->rate();
  for (const FuturePlan& p : plans)
    if (p.found && !p.actions.empty() && p.actions.front() == best->action) {
      for (std::size_t a : p.actions)
        d.plan.push_back(task_->actions()[a]);
      break;
    }
  return d;
}

}  // namespace nidplan::planning
