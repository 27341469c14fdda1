#pragma once
// The trials of a tune experiment (runTuneExperiment) as bytes: a candidate's (or the
// expert's) run of the evaluation, and a scenario's trial for the table of scenarios, so that
// they run on any rank of mpirun (util::TrialExecutor) and give there what they give here.

#include <Eigen/Dense>
#include <cstdint>
#include <mutex>
#include <string>
#include <vector>

#include "nidplan/motion/motion_primitive.h"
#include "nidplan/tuning/primitive_trials.h"
#include "nidplan/tuning/tune_experiment.h"
#include "nidplan/tuning/tuning_run.h"
#include "nidplan/util/trial_executor.h"

namespace nidplan::tuning::detail {

class TuneTrials {
 public:
  /// With noise, run j of the evaluation is scenario j / samples perturbed (the seed split into
  /// the scene's and the trial's); without, run k is scenario k as it is.
  TuneTrials(const TrialContext& context, const motion::MotionPrimitive& base, double noise,
             int samples)
      : context_(context), base_(base), noise_(noise), samples_(samples) {}

  /// A trial's bytes run here: what every rank's executor is made with.
  std::string serve(const std::string& trial) const;

  /// The runs of tune() on `executor`, counted by how they ended.
  ScenarioEvaluation evaluation(util::TrialExecutor& executor);
  /// The counts so far, which start again from none.
  RunCounts take();

  /// The expert's mean measures over the evaluation's `count` runs, seeded apart from the
  /// search's.
  Measures noisyExpert(util::TrialExecutor& executor, std::size_t count, std::uint64_t seed);
  /// Each scenario's trial as it is, seeded by `seed`: with precisions 10^y, or the expert's
  /// when y is null.
  std::vector<ScenarioOutcome> outcomes(util::TrialExecutor& executor, const Eigen::VectorXd* y,
                                        std::uint64_t seed);

 private:
  struct Ended {
    Measures measures;
    std::string kind, failure;
  };
  Ended remote(util::TrialExecutor& executor, bool outcome, const Eigen::VectorXd* y,
               std::size_t index, std::uint64_t seed) const;
  sim::TrialResult runOf(const motion::MotionPrimitive& primitive, std::size_t j,
                         std::uint64_t seed) const;

  const TrialContext& context_;
  const motion::MotionPrimitive& base_;
  const double noise_;
  const int samples_;
  std::mutex mutex_;
  RunCounts ends_;
};

}  // namespace nidplan::tuning::detail
