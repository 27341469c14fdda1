#include "nidplan/planning/trials.h"

#include <algorithm>

#include "nidplan/util/stopwatch.h"

namespace nidplan::planning {

TrialResults runTrials(const PlanningTask& task, Planner& planner, const State& start,
                       const TrialSettings& settings,
                       const std::function<void(const TrialRecord&, std::size_t)>& after_trial) {
  TrialResults out;
  const RuleSimulator sim(task);
  std::size_t decisions = 0;
  double decision_time = 0.0;
  const util::Stopwatch session_clock;
  const std::size_t session_rounds =
      std::max(settings.session_rounds, settings.first_round + settings.trials);
  for (std::size_t k = 0; k < settings.trials; ++k) {
    TrialRecord trial;
    trial.seed = util::Rng::derive(settings.seed, 2 * k);
    Round round;
    round.index = settings.first_round + k;
    round.left = session_rounds - round.index;
    round.seconds_left = settings.session_seconds - session_clock.seconds();
    planner.beginRound(round);
    planner.seed(trial.seed);
    util::Rng world(util::Rng::derive(settings.seed, 2 * k + 1));
    State s = start;
    double discount = 1.0;
    while (true) {
      if (task.isGoal(s)) {
        trial.success = true;
        trial.end = "goal";
        break;
      }
      if (trial.steps.size() >= settings.max_steps) {
        trial.end = "max-steps";
        break;
      }
      util::Stopwatch clock;
      Budget budget = settings.budget;
      budget.steps_left = settings.max_steps - trial.steps.size();
      const Decision d = planner.decide(s, budget);
      const double seconds = clock.seconds();
      ++decisions;
      decision_time += seconds;
      out.summary.max_decision_seconds = std::max(out.summary.max_decision_seconds, seconds);
      if (d.status != DecisionStatus::Chosen) {
        trial.end = toString(d.status);
        trial.reason = d.reason;
        break;
      }
      StepRecord step;
      step.action = *d.action;
      step.action_name = task.actionName(*d.action);
      step.decision_seconds = seconds;
      step.value = d.value;
      for (const GroundAction& a : d.plan)
        step.plan.push_back(task.actionName(a));
      Transition t = sim.sample(s, *d.action, world);
      const bool goal = task.isGoal(t.next);
      step.rule = t.covering.rule;
      step.default_rule = t.covering.by_default;
      step.outcome = t.outcome;
      step.noise = t.noise;
      step.reward = t.reward + (goal ? task.domain().goal.reward : 0.0);
      trial.reward += discount * step.reward;
      discount *= settings.discount;
      trial.steps.push_back(std::move(step));
      s = std::move(t.next);
    }
    if (after_trial)
      after_trial(trial, k);
    out.trials.push_back(std::move(trial));
  }
  TrialSummary& sum = out.summary;
  sum.trials = out.trials.size();
  double reward = 0.0, steps = 0.0;
  for (const TrialRecord& t : out.trials) {
    sum.successes += t.success ? 1 : 0;
    reward += t.reward;
    steps += static_cast<double>(t.steps.size());
  }
  if (sum.trials > 0) {
    const auto n = static_cast<double>(sum.trials);
    sum.success_rate = static_cast<double>(sum.successes) / n;
    sum.mean_reward = reward / n;
    sum.mean_steps = steps / n;
  }
  if (decisions > 0)
    sum.mean_decision_seconds = decision_time / static_cast<double>(decisions);
  return out;
}

}  // namespace nidplan::planning
