#pragma once
// The tuning experiment of thesis chapter V as one call: the expert (the primitive's own
// precisions) measured on the scenarios, then each optimizer's restarts (tune()), the best
// candidate written as a tuned primitive, and the summary of thesis table 5.2 with the curves
// of figure 5.2. Every output file is checked writable before the first trial; the
// checkpoints go as the run goes, each optimizer's log when it is done, the rest at the end.

#include <cstdint>
#include <functional>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "nidplan/sim/primitive_trial.h"
#include "nidplan/tuning/measures.h"
#include "nidplan/tuning/primitive_trials.h"
#include "nidplan/tuning/tuning_run.h"

namespace nidplan::tuning {

/// The handling `tune --noise` uses unless told otherwise, chosen by measurement
/// (docs/tuning.md, bench/noisy_fitness.cpp).
inline constexpr NoiseHandling kDefaultNoiseHandling = NoiseHandling::UhCmaEs;

/// "cma", "mc" or "both" (CMA then MC, thesis table 5.2); util::InputError otherwise.
std::vector<OptimizerKind> optimizersFromName(const std::string& name);
/// "cma" or "mc": the name in file names (log-cma.csv) and progress lines.
std::string optimizerName(OptimizerKind kind);

struct TuneExperimentResult;

/// A file the caller makes from the finished run (tune's report.html): checked writable and
/// counted as an earlier run's with the run's own files before any trial, and written with
/// them at the end, all renamed together.
struct TuneExtraOutput {
  std::string name;  // its file name in the output folder
  std::function<std::string(const TuneExperimentResult&)> contents;
};

struct TuneExperimentSettings {
  std::string primitive_file;
  std::vector<std::string> scenarios;  // files, or folders of them
  std::string domain;                  // of the action's rule; "" for the primitive's own
  std::vector<OptimizerKind> optimizers = {OptimizerKind::Cma};
  std::size_t evaluations = 2000;  // per restart
  std::size_t restarts = 10;
  std::size_t restarts_at_once = 1;  // TuningSettings::restarts_at_once
  int lambda = 40;                   // 1 to 10000
  std::uint64_t seed = 1;
  std::size_t threads = 0;  // 0: all cores; the results are the same for any number
  bool capping = true;
  /// Robust tuning: each candidate measured on `samples` copies of each scenario, perturbed by
  /// U(-noise, noise) on the objects' x and y (the sampler of evaluate), the same scenes for
  /// every candidate of a generation.
  double noise = 0.0;
  int samples = 1;
  /// How the noisy fitness is handled (noise_handling.h); unset: kDefaultNoiseHandling when
  /// noise or samples are given, none otherwise. A handling other than none on exact scenes is
  /// for a randomised planner (aico+ompl).
  std::optional<NoiseHandling> noise_handling;
  NoiseHandlingSettings handling;
  Objective objective = Objective::Gamma;  // what the search minimises (objective.h)
  std::string planner = "aico";  // the motion planner's name, as its trials' key records it
  sim::TrialSettings trial;      // how one scenario run is made (planner, physics, settings)
  std::string out;               // output folder; "" for tune-PRIMITIVE
  bool in_place = false;         // the tuned precisions into primitive_file itself
  bool resume = false;           // continue from the checkpoints in out
  bool force = false;            // replace an earlier run's files in out
  std::vector<TuneExtraOutput> extra_outputs;
};

/// What the run is about to do, once its inputs are read and checked.
struct TuneExperimentPlan {
  std::string action;
  std::size_t precisions = 0, scenarios = 0;
  bool grasp = false;  // gamma with the grasp test (eq. 4.23), else eq. 4.24
  std::string out, tuned_file;
  NoiseHandling noise_handling = NoiseHandling::None;  // as resolved from the settings
  Objective objective = Objective::Gamma;
};

/// Scenario runs counted by how they ended (tuning::endKind: "success", "physics unstable", or
/// the kind of the first failure).
using RunCounts = std::map<std::string, std::size_t>;

/// What the caller is told as the run goes (a command line prints it); every call is made on
/// the thread that called runTuneExperiment.
class TuneObserver {
 public:
  virtual ~TuneObserver() = default;
  virtual void started(const TuneExperimentPlan&) {}
  virtual void optimizerStarted(OptimizerKind) {}
  virtual void progress(OptimizerKind, const TuningProgress&) {}
  /// `ends`: this call's scenario runs of the optimizer by how they ended.
  virtual void optimizerDone(OptimizerKind, const TuningResult&, const RunCounts& /*ends*/) {}
};

/// One row of table 5.2: an optimizer's best candidate, or the expert.
struct Contestant {
  std::string name;        // "CMA(1+40)", "MC", "expert"
  double gamma = 0.0;      // of its measures (eqs. 4.23, 4.24)
  double objective = 0.0;  // what the search minimised: gamma, or success-first's value
  Measures measures;
};

/// A tunable precision (alpha) of the tuned primitive beside the expert's, with its range.
struct TunedPrecision {
  std::string name;
  double expert = 0.0, best = 0.0;  // best: as precisions.yaml gives it
  double min = 0.0, max = 0.0;
};

struct TuneExperimentResult {
  std::string action;
  bool grasp = false;  // gamma with the grasp test (eq. 4.23), else eq. 4.24
  Objective objective = Objective::Gamma;
  std::vector<Contestant> contestants;  // the optimizers' best in run order, the expert last
  std::string table;                    // summary.md's table (Markdown)
  std::string means;                    // its line of the means over the restarts
  std::string out, tuned_file;          // where the files went
  Measures best;  // of the tuned primitive: the best candidate, or the expert if none is better
  /// Each scenario's trial with the tuned and with the expert's precisions (summary.md's table
  /// of scenarios), seeded as the expert's mean is.
  std::vector<ScenarioOutcome> tuned_scenarios, expert_scenarios;
  std::vector<TunedPrecision> precisions;  // in the primitive's order
  /// gamma.svg and success.svg (file, SVG): the curves of figure 5.2.
  std::vector<std::pair<std::string, std::string>> plots;
};

/// Runs the experiment. util::InputError (before any trial) for bad inputs, an earlier run in
/// `out` without resume or force, or a checkpoint that cannot be resumed.
TuneExperimentResult runTuneExperiment(const TuneExperimentSettings& settings,
                                       TuneObserver* observer = nullptr);

}  // namespace nidplan::tuning
