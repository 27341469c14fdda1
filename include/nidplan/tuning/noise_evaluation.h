#pragma once
// The generalisation experiment of thesis chapter V as one call: at each noise level delta,
// every scenario is perturbed (uniform noise U(-delta, delta) on each object's x and y, redrawn
// until no objects touch and all stay on the table) and tried (plan, physics, observed outcome)
// with the expert's and the tuned precisions, on the same perturbed scenes. Out: the success
// rate per level as CSV, an SVG plot (thesis figure 5.5) and the action's rule at chosen levels
// (thesis tables 5.4 and 5.5). A checkpoint after every level; each level is seeded from
// (seed, level) alone, so a resumed evaluation ends as an uninterrupted one.

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "nidplan/sim/primitive_trial.h"
#include "nidplan/tuning/primitive_trials.h"

namespace nidplan::tuning {

/// Noise levels FROM:TO:STEP in metres, 0 <= FROM <= TO, STEP > 0, counted from FROM (so that a
/// step below the rounding gap is refused rather than never reaching TO); util::InputError
/// naming --noise otherwise, or for more than 10,000 levels.
std::vector<double> noiseLevels(const std::string& range);

/// Precisions measured beside the expert's and the tuned ones, on the same perturbed scenes:
/// e.g. hand-tuned ones, or those of another tuning. `label` names them in the outputs.
struct ComparedPrecisions {
  std::string label;  // letters, digits, '_' and '-'; not "expert", "tuned" or "noise"
  std::string file;   // a precisions file, as tune writes it
};

struct NoiseEvaluationSettings {
  std::string primitive_file;
  std::string tuned_file;                    // precisions to compare with the expert's; "" for none
  std::vector<ComparedPrecisions> compared;  // more precisions, beside expert and tuned
  std::vector<std::string> scenarios;        // files, or folders of them
  std::string domain;                        // of the action's rule; "" for the primitive's own
  std::string planner = "aico";              // the motion planner's name, as the key records it
  sim::TrialSettings trial;
  std::string noise = "0:0.2:0.05";  // FROM:TO:STEP
  int samples = 1;                   // perturbed runs per scenario and level
  std::uint64_t seed = 1;
  std::size_t threads = 0;       // 0: all cores; the results are the same for any number
  std::vector<double> rules_at;  // levels (among the noise levels) to give the rule at
  std::string out;               // output folder; "" for evaluate-PRIMITIVE
  bool resume = false;           // continue from the checkpoint in out
};

struct NoiseLevelResult {
  double noise = 0.0;
  SuccessCount expert, tuned;
  std::vector<SuccessCount> compared;  // one per NoiseEvaluationSettings::compared
};

/// The action's rule with the success rates measured at one of the rules_at levels.
struct RuleAtNoise {
  double noise = 0.0;
  double expert_rate = 0.0, tuned_rate = 0.0;
  std::string expert_rule, tuned_rule;  // on one line; empty if the domain has no rules
  SuccessCount expert, tuned;           // what the rates are of (their intervals)
  std::vector<SuccessCount> compared;   // the compared precisions' counts
  std::vector<std::string> compared_rules;
};

struct NoiseEvaluationResult {
  std::string action, outcome;  // the primitive's action and its desired outcome
  std::vector<NoiseLevelResult> levels;
  std::vector<RuleAtNoise> rules;
  std::string out;
  bool rules_file = false;  // rules.md was written
};

/// The levels that the checkpoint of an evaluation into folder `out` holds, each checked: its
/// key must be `key` (what the runs depend on), and every level one of `levels` (the --noise
/// `range`) run exactly runs_per_level times for each precision (expert, tuned and `compared`
/// more). util::InputError at the checkpoint if it is missing, is not one, is of other
/// settings or is damaged.
std::vector<NoiseLevelResult> resumedNoiseLevels(const std::string& out, const std::string& key,
                                                 const std::vector<double>& levels,
                                                 std::size_t runs_per_level,
                                                 const std::string& range,
                                                 std::size_t compared = 0);

/// Runs (or resumes) the evaluation; `started(to_run, total)` is told how many levels this call
/// runs before the first. util::InputError, before any trial, for bad settings, a level the
/// sampler cannot arrange, or a checkpoint that is missing, damaged or of other settings.
NoiseEvaluationResult evaluateUnderNoise(
    const NoiseEvaluationSettings& settings,
    const std::function<void(std::size_t to_run, std::size_t total)>& started = {});

}  // namespace nidplan::tuning
