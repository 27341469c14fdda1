#pragma once
// Trials of the integrated loop (as `nidplan plan --trials` for the rule simulator): the loop
// run on the world, or on copies of it with the objects moved by uniform noise on x and y
// (thesis chapter V's perturbation, tuning::perturbScene), each trial seeded from (seed, k),
// and how often the goal was reached and each action had its desired outcome.

#include <cstddef>
#include <cstdint>
#include <functional>
#include <string>
#include <utility>
#include <vector>

#include "nidplan/agent/integrated_loop.h"

namespace nidplan::agent {

struct LoopTrial {
  std::uint64_t seed = 0;  // the trial's: its world, its planner and OMPL seeds derive from it
  motion::Scene world;     // the world it started in (perturbed with noise > 0)
  LoopResult result;
};

/// Per action symbol: how often it was taken and how often its desired outcome was observed,
/// the success rate the robot really had in these trials, beside the rate the rules predicted:
/// whether the rules tell the truth (calibration).
struct ActionTally {
  std::string action;
  int taken = 0;
  int desired = 0;
  /// The mean over the steps taken of LoopStep::predicted_probability.
  double predicted = 0.0;

  double rate() const { return taken ? static_cast<double>(desired) / taken : 0.0; }
  /// The Wilson 95% interval of rate() (tuning::SuccessCount::wilson95).
  std::pair<double, double> interval() const;
  /// -1: the rules predict less than the interval's low end, 1: more than its high end, 0:
  /// within it.
  int calibration() const;
};

struct LoopTrialsSummary {
  int trials = 0;
  int goals = 0;  // trials that ended with the goal reached
  double mean_actions = 0.0;
  std::vector<ActionTally> actions;  // sorted by action name
};

/// util::InputError for fewer than one trial, a negative noise, or more trials resumed than
/// `trials`: the checks of runLoopTrials before any trial.
void checkLoopTrials(int trials, double noise, std::size_t resumed);

/// Trial k of a run of `settings`: seeded from (settings.seed, k), on the world perturbed with
/// `noise` > 0 from a stream of that seed's own, the planner reseeded (util::InputError as
/// below). It depends on (seed, k) alone, so the trials of a run may run in any order.
LoopTrial runLoopTrial(planning::Planner& planner, const ActionPrimitives& primitives,
                       const motion::Scene& world, const LoopSettings& settings, double noise,
                       int k, const std::function<void(const LoopStep&)>& on_step = {});

/// Runs `trials` loops, one after another (parallel_loop_trials.h spreads them). With noise > 0
/// each trial's world is the given one perturbed by U(-noise, noise) on every object's x and y
/// (util::InputError if no admissible arrangement exists). `on_step` is called after each action
/// (with the trial's number), `on_trial` after each trial. The planner is reseeded for every trial.
/// `resumed` are trials 0, 1, ... of an earlier run with the same settings (read from its
/// checkpoint, loop_checkpoint.h): they are taken as they are, `on_trial` called for each in turn,
/// and the run goes on after them.
std::vector<LoopTrial> runLoopTrials(
    planning::Planner& planner, const ActionPrimitives& primitives, const motion::Scene& world,
    const LoopSettings& settings, int trials, double noise,
    const std::function<void(const LoopTrial&, int)>& on_trial = {},
    const std::function<void(const LoopStep&, int)>& on_step = {},
    std::vector<LoopTrial> resumed = {});

LoopTrialsSummary summarize(const std::vector<LoopTrial>& trials, const relational::Domain& domain);

}  // namespace nidplan::agent
