#pragma once
// Closed-loop trials: the planner decides, the rule simulator samples the outcome, repeat until
// the goal holds, the step limit is reached, or the planner chooses nothing.

#include <functional>
#include <limits>
#include <string>
#include <vector>

#include "nidplan/planning/planner.h"
#include "nidplan/planning/simulator.h"

namespace nidplan::planning {

struct TrialSettings {
  std::size_t trials = 10;
  std::size_t max_steps = 50;
  std::uint64_t seed = 1234;
  Budget budget;
  /// Discount of the reported reward: sum_t gamma^t r_t, with r = 1 on reaching the goal plus
  /// the outcomes' rewards.
  double discount = 0.95;
  /// The session these trials are part of (Planner::beginRound): trial k is round
  /// first_round + k of max(session_rounds, first_round + trials), and the session has
  /// session_seconds left when the first trial begins.
  std::size_t first_round = 0;
  std::size_t session_rounds = 0;
  double session_seconds = std::numeric_limits<double>::infinity();
};

struct StepRecord {
  GroundAction action;
  std::string action_name;
  std::size_t rule = 0;  // index of the covering rule in the rule set
  bool default_rule = false;
  int outcome = -1;  // -1: noise
  bool noise = false;
  double reward = 0.0;
  double decision_seconds = 0.0;
  double value = 0.0;             // the planner's estimate
  std::vector<std::string> plan;  // the planner's whole plan, where it makes one
};

struct TrialRecord {
  std::uint64_t seed = 0;
  bool success = false;
  double reward = 0.0;
  std::vector<StepRecord> steps;
  /// "goal", "max-steps", or the planner's DecisionStatus when it chose nothing.
  std::string end;
  std::string reason;
};

struct TrialSummary {
  std::size_t trials = 0;
  std::size_t successes = 0;
  double success_rate = 0.0;
  double mean_reward = 0.0;
  double mean_steps = 0.0;
  double mean_decision_seconds = 0.0;
  double max_decision_seconds = 0.0;
};

struct TrialResults {
  std::vector<TrialRecord> trials;
  TrialSummary summary;
};

/// Runs the trials from `start`. Trial k seeds the planner with Rng::derive(seed, 2k) and the
/// world with Rng::derive(seed, 2k + 1), so each trial is reproducible on its own.
/// Before trial k, planner.beginRound() is told where it stands in the session (TrialSettings).
/// `after_trial` (optional) is called after each trial, e.g. for progress.
TrialResults runTrials(
    const PlanningTask& task, Planner& planner, const State& start, const TrialSettings& settings,
    const std::function<void(const TrialRecord&, std::size_t)>& after_trial = {});

}  // namespace nidplan::planning
