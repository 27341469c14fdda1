#include "nidplan/agent/loop_trials.h"

#include <map>

#include "nidplan/tuning/primitive_trials.h"
#include "nidplan/tuning/scenario_noise.h"
#include "nidplan/util/error.h"
#include "nidplan/util/random.h"

namespace nidplan::agent {

namespace {

void checkNoise(double noise) {
  if (!(noise >= 0.0))
    throw util::InputError("the noise must be a non-negative number of metres");
}

}  // namespace

void checkLoopTrials(int trials, double noise, std::size_t resumed) {
  if (trials < 1)
    throw util::InputError("the loop needs at least one trial");
  checkNoise(noise);
  if (resumed > static_cast<std::size_t>(trials))
    throw util::InputError("more trials resumed (" + std::to_string(resumed) +
                           ") than the run has (" + std::to_string(trials) + ")");
}

LoopTrial runLoopTrial(planning::Planner& planner, const ActionPrimitives& primitives,
                       const motion::Scene& world, const LoopSettings& settings, double noise,
                       int k, const std::function<void(const LoopStep&)>& on_step) {
  checkNoise(noise);
  LoopTrial t;
  t.seed = util::Rng::derive(settings.seed, static_cast<std::uint64_t>(k));
  LoopSettings s = settings;
  s.seed = t.seed;
  // the world's noise draws from a stream of its own, apart from the planner's and OMPL's
  t.world =
      noise > 0.0 ? tuning::perturbScene(world, noise, util::Rng::derive(t.seed, 1u << 20)) : world;
  t.result = runIntegratedLoop(planner, primitives, t.world, s, on_step);
  return t;
}

std::vector<LoopTrial> runLoopTrials(planning::Planner& planner, const ActionPrimitives& primitives,
                                     const motion::Scene& world, const LoopSettings& settings,
                                     int trials, double noise,
                                     const std::function<void(const LoopTrial&, int)>& on_trial,
                                     const std::function<void(const LoopStep&, int)>& on_step,
                                     std::vector<LoopTrial> resumed) {
  checkLoopTrials(trials, noise, resumed.size());
  std::vector<LoopTrial> out = std::move(resumed);
  for (std::size_t k = 0; k < out.size(); ++k)
    if (on_trial)
      on_trial(out[k], static_cast<int>(k));
  for (int k = static_cast<int>(out.size()); k < trials; ++k) {
    out.push_back(
        runLoopTrial(planner, primitives, world, settings, noise, k, [&](const LoopStep& step) {
          if (on_step)
            on_step(step, k);
        }));
    if (on_trial)
      on_trial(out.back(), k);
  }
  return out;
}

LoopTrialsSummary summarize(const std::vector<LoopTrial>& trials,
                            const relational::Domain& domain) {
  LoopTrialsSummary s;
  s.trials = static_cast<int>(trials.size());
  std::map<std::string, ActionTally> tally;
  std::size_t actions = 0;
  for (const LoopTrial& t : trials) {
    s.goals += t.result.status == LoopStatus::GoalReached;
    actions += t.result.steps.size();
    for (const LoopStep& step : t.result.steps) {
      ActionTally& a = tally[domain.symbols[step.action.symbol].name];
      a.action = domain.symbols[step.action.symbol].name;
      ++a.taken;
      a.desired += step.succeeded();
      a.predicted += step.predicted_probability;  // a sum until divided below
    }
  }
  s.mean_actions = trials.empty() ? 0.0 : static_cast<double>(actions) / trials.size();
  for (auto& [name, a] : tally) {
    a.predicted /= a.taken;
    s.actions.push_back(a);
  }
  return s;
}

std::pair<double, double> ActionTally::interval() const {
  tuning::SuccessCount c;
  c.runs = static_cast<std::size_t>(taken);
  c.successes = static_cast<std::size_t>(desired);
  return c.wilson95();
}

int ActionTally::calibration() const {
  const auto [low, high] = interval();
  // a little slack for the rounding of the mean of the predicted probabilities
  return predicted < low - 1e-9 ? -1 : predicted > high + 1e-9 ? 1 : 0;
}

}  // namespace nidplan::agent
