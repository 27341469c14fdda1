#include "nidplan/planning/prada.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "nidplan/util/stopwatch.h"

namespace nidplan::planning {

namespace {

// Why PRADA chose nothing, with the figures it saw and what would let it choose: a threshold
// below the best raise seen, more samples, a longer horizon, another planner.
std::string noSensibleActionReason(std::size_t horizon, double threshold, std::size_t samples,
                                   double best_raise, double best_gain) {
  char line[512];
  std::snprintf(line, sizeof line,
                "no sampled sequence of %zu steps raises P(goal) or the reward by more than the "
                "reward_threshold %g (%zu samples; the best raised P(goal) by %.3g and the reward "
                "by %.3g)",
                horizon, threshold, samples, best_raise, best_gain);
  std::string reason = line;
  const double best = std::max(best_raise, best_gain);
  if (best > 0.0) {
    std::snprintf(line, sizeof line, "; --set reward_threshold=%.2g would take the best",
                  0.5 * best);
    reason += line;
  }
  return reason + "; more --samples or a longer --horizon may find one, or --planner uct";
}

}  // namespace

PradaPlanner::PradaPlanner(const PlanningTask& task, bool adaptive)
    : Planner(task), adaptive_(adaptive) {
  // libPRADA's demo settings (docs/planners.md, "The planners")
  params_ = util::ParameterSet(name());
  params_.declare("horizon", "length of the sampled action sequences", &horizon_, 1, 1000);
  params_.declare("samples", "number of sampled action sequences per decision", &samples_, 1, 1e8);
  params_.declare("discount", "discount factor gamma of the reward sum", &discount_, 0, 1);
  params_.declare("reward_threshold",
                  "a plan must raise P(goal) above its value at t = 0 by more than this",
                  &reward_threshold_, 0, 1);
  params_.declare("context_cutoff", "rule context and coverage probabilities below this count as 0",
                  &context_cutoff_, 0, 1);
  params_.declare("context_conditioning",
                  "1: a changed variable's prior under a rule is what its context says (exact for "
                  "one uncertain step); 0: libPRADA's marginal prior",
                  &context_conditioning_);
  params_.declare("noop_weight",
                  "sampling weight of 'do nothing' after the first step (0: never sampled)",
                  &noop_weight_, 0, 1e6);
  params_.declare("deepen",
                  "1: when no sequence passes the threshold, double the horizon up to "
                  "max_horizon, then lower the threshold to half the best raise; 0: give up",
                  &deepen_);
  params_.declare("max_horizon",
                  "deepest horizon when deepening (0: the steps left in the trial, --max-steps)",
                  &max_horizon_, 0, 1000);
  if (adaptive_)
    params_.declare("rounds", "A-PRADA: PRADA runs until a plan's first action is covered",
                    &rounds_, 1, 100);
}

const PradaModel& PradaPlanner::model(const State& state) {
  PradaModel::Settings s;
  s.context_cutoff = context_cutoff_;
  s.condition_on_context = context_conditioning_;
  if (!model_ || s.context_cutoff != model_settings_.context_cutoff ||
      s.condition_on_context != model_settings_.condition_on_context ||
      !model_->sameStatics(state)) {
    model_ = std::make_unique<PradaModel>(*task_, state, s);
    model_settings_ = s;
  }
  return *model_;
}

Decision PradaPlanner::decide(const State& state, const Budget& budget) {
  if (task_->isGoal(state))
    return Decision{DecisionStatus::GoalReached, {}, {}, 0, 0, "the goal holds"};
  const util::Stopwatch clock;
  const std::size_t first = static_cast<std::size_t>(horizon_);
  const std::size_t limit = deepen_ ? std::max(first, depthLimit(budget, max_horizon_)) : first;
  auto left = [&]() {
    Budget b = budget;
    b.seconds = budget.seconds - clock.seconds();
    return b;
  };
  struct Restore {
    std::size_t& depth;
    ~Restore() { depth = 0; }
  } restore{depth_};
  // the sequences of the horizon that raised P(goal) the most, for the lowered threshold
  Raising kept;
  std::size_t kept_depth = first, samples = 0;
  Decision d;
  for (depth_ = first;; depth_ = std::min(limit, 2 * depth_)) {
    Raising raising;
    d = attempt(state, left(), raising);
    samples += d.samples;
    if (d.status != DecisionStatus::NoSensibleAction || !deepen_)
      return d;
    if (raising.best > kept.best) {
      kept = std::move(raising);
      kept_depth = depth_;
    }
    if (depth_ >= limit || clock.seconds() > budget.seconds)
      break;
  }
  d.samples = samples;
  if (kept.best > 0.0) {
    // the threshold lowered to half the best raise: the best value among the sequences above
    const Sequence* best = nullptr;
    for (const Sequence& seq : kept.sequences)
      if (seq.raise > 0.5 * kept.best && (!best || seq.value > best->value))
        best = &seq;
    Decision lowered;
    lowered.status = DecisionStatus::Chosen;
    lowered.value = best->value;
    lowered.samples = samples;
    for (std::size_t a : best->actions)
      lowered.plan.push_back(task_->actions()[a]);
    lowered.action = lowered.plan.front();
    depth_ = kept_depth;  // A-PRADA's drops value the plan at the horizon it was sampled at
    return adaptive_ ? prune(state, lowered, clock, budget.seconds) : lowered;
  }
  d.reason = explainNoPlan(state, budget.steps_left > 0 ? budget.steps_left : limit,
                           "no sampled sequence of up to " + std::to_string(limit) +
                               " steps raised P(goal) (" + std::to_string(samples) + " samples)");
  return d;
}

Decision PradaPlanner::attempt(const State& state, const Budget& budget, Raising& raising) {
  if (!adaptive_)
    return prada(state, budget, raising);
  // The time budget is the whole decision's: the rounds and their drops share it.
  const util::Stopwatch clock;
  Decision last;
  const int rounds = rounds_;
  for (int round = 0; round < rounds; ++round) {
    if (round > 0 && clock.seconds() > budget.seconds)
      return last;
    Budget left = budget;
    left.seconds = budget.seconds - clock.seconds();
    raising = Raising{};  // the last round's
    Decision d = prada(state, left, raising);
    if (d.status != DecisionStatus::Chosen)
      return d;
    last = d;
    Decision pruned = prune(state, d, clock, budget.seconds);
    const relational::Covering c = task_->coverage().cover(state, *pruned.action);
    if (!c.by_default)
      return pruned;
  }
  return last;
}

Decision PradaPlanner::prada(const State& state, const Budget& budget, Raising& raising) {
  const PradaModel& m = model(state);
  const std::size_t horizon = depth_ > 0 ? depth_ : static_cast<std::size_t>(horizon_);
  const std::size_t samples = sampleBudget(budget);
  const double gamma = discount_;
  const double threshold = reward_threshold_;
  const double noop = noop_weight_;
  const double goal_reward = task_->domain().goal.reward;
  util::Stopwatch clock;

  const Marginals m0 = m.initial(state);
  PradaModel::Slice slice0;
  m.evaluate(m0, slice0);
  double total0 = 0.0;
  for (double w : slice0.action_weight)
    total0 += w;
  Decision d;
  if (total0 <= 0.0) {
    d.status = DecisionStatus::NoApplicableAction;
    d.reason = "no action is covered by a rule that changes something";
    return d;
  }

  Sequence best;
  best.value = -INFINITY;
  Marginals mt;
  PradaModel::Slice slice;
  std::vector<double> weights;
  std::size_t used = 0;
  // the largest raise of P(goal) and of the outcomes' reward any sample reached, for the
  // message when none reaches the threshold
  double best_raise = 0.0, best_gain = 0.0;
  for (; used < samples; ++used) {
    if (used > 0 && clock.seconds() > budget.seconds)
      break;
    mt = m0;
    Sequence seq;
    // value = sum_{t=0..T} gamma^t (G P(goal at t) + expected outcome reward of step t)
    const double r0 = slice0.goal_probability;
    double value = goal_reward * r0, discount = 1.0, best_r = r0, reward_gain = 0.0;
    bool stopped = false;
    bool changed = false;  // mt moved since `slice` was computed (t = 0 always acts)
    auto refresh = [&]() {
      if (!changed)
        return;  // "do nothing" or a stopped sequence: the last slice still holds
      m.evaluate(mt, slice);
      changed = false;
    };
    for (std::size_t t = 0; t < horizon; ++t) {
      const PradaModel::Slice& sl = t == 0 ? slice0 : slice;
      if (t > 0) {
        refresh();
        value += discount * goal_reward * slice.goal_probability;
        best_r = std::max(best_r, slice.goal_probability);
      }
      if (!stopped) {
        weights = sl.action_weight;
        if (t > 0)
          weights.push_back(noop);
        double total = 0.0;
        for (double w : weights)
          total += w;
        if (total <= 0.0) {
          stopped = true;  // nothing applies: the padded steps keep this slice's reward
        } else {
          const std::size_t a = rng_.categorical(weights);
          if (a < sl.action_weight.size()) {
            seq.actions.push_back(a);
            const double r = m.advance(mt, sl, a);
            value += discount * r;
            reward_gain += r;
            changed = true;
          }
        }
      }
      discount *= gamma;
    }
    refresh();  // the final slice
    value += discount * goal_reward * slice.goal_probability;
    best_r = std::max(best_r, slice.goal_probability);
    seq.value = value;
    seq.sensible = !seq.actions.empty() && (best_r - r0 > threshold || reward_gain > threshold);
    if (!seq.actions.empty()) {
      best_raise = std::max(best_raise, best_r - r0);
      best_gain = std::max(best_gain, reward_gain);
      seq.raise = std::max(best_r - r0, reward_gain);
      if (seq.raise > 0.0 && deepen_)
        raising.sequences.push_back(seq);
    }
    if (seq.sensible && seq.value > best.value)
      best = std::move(seq);
  }
  d.samples = used;
  raising.best = std::max(best_raise, best_gain);
  if (!best.sensible) {
    d.status = DecisionStatus::NoSensibleAction;
    d.reason = noSensibleActionReason(horizon, threshold, used, best_raise, best_gain);
    return d;
  }
  d.status = DecisionStatus::Chosen;
  d.value = best.value;
  for (std::size_t a : best.actions)
    d.plan.push_back(task_->actions()[a]);
  d.action = d.plan.front();
  return d;
}

std::vector<std::size_t> PradaPlanner::indices(const std::vector<GroundAction>& plan) const {
  std::vector<std::size_t> out;
  const auto& actions = task_->actions();
  for (const GroundAction& g : plan)
    for (std::size_t i = 0; i < actions.size(); ++i)
      if (actions[i] == g) {
        out.push_back(i);
        break;
      }
  return out;
}

double PradaPlanner::sequenceValue(const State& state, const std::vector<std::size_t>& actions) {
  const PradaModel& m = model(state);
  const std::size_t horizon = std::max<std::size_t>(
      depth_ > 0 ? depth_ : static_cast<std::size_t>(horizon_), actions.size());
  const double gamma = discount_;
  Marginals mt = m.initial(state);
  PradaModel::Slice slice;
  double value = 0.0, discount = 1.0;
  for (std::size_t t = 0; t <= horizon; ++t) {
    m.evaluate(mt, slice);
    value += discount * task_->domain().goal.reward * slice.goal_probability;
    if (t < actions.size())
      value += discount * m.advance(mt, slice, actions[t]);
    discount *= gamma;
  }
  return value;
}

Decision PradaPlanner::prune(const State& state, Decision d, const util::Stopwatch& clock,
                             double seconds) {
  std::vector<std::size_t> plan = indices(d.plan);
  double value = sequenceValue(state, plan);
  // out of time: the drops so far stand (each kept the sequence's value or raised it)
  for (std::size_t i = 0; i < plan.size() && plan.size() > 1 && clock.seconds() <= seconds;) {
    std::vector<std::size_t> shorter = plan;
    shorter.erase(shorter.begin() + static_cast<std::ptrdiff_t>(i));
    const double v = sequenceValue(state, shorter);
    if (v > value) {
      plan = std::move(shorter);
      value = v;
    } else {
      ++i;
    }
  }
  d.plan.clear();
  for (std::size_t a : plan)
    d.plan.push_back(task_->actions()[a]);
  d.action = d.plan.front();
  d.value = value;
  return d;
}

}  // namespace nidplan::planning
