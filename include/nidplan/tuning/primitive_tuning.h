#pragma once
// Tuning one motion primitive (thesis 4.4 and chapter V): its tunable precisions alpha
// searched as y = log10(alpha) in their declared bounds, each candidate measured by physics
// trials on the scenarios (eq. 4.11) and scored by gamma (eq. 4.23 for a grasp, else 4.24);
// the expert (the file's own precisions) as the baseline; the curves of thesis figure 5.2.

#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "nidplan/motion/motion_primitive.h"
#include "nidplan/tuning/primitive_trials.h"
#include "nidplan/tuning/tuning_run.h"

namespace nidplan::tuning {

/// The box of y = log10(alpha): each tunable precision's declared bounds.
SearchBox searchBox(const util::ParameterSet& tunables);

/// `base` with alpha = 10^y, clamped into the bounds (y in base.tunables() order).
motion::MotionPrimitive withPrecisions(const motion::MotionPrimitive& base,
                                       const Eigen::VectorXd& y);

/// y of the primitive's current precisions.
Eigen::VectorXd currentY(const motion::MotionPrimitive& primitive);

/// Settings for tuning `base` on the context's scenarios: the scenario count, the grasp term
/// (eq. 4.23 when the trials test a grasp) and the thresholds theta; the search itself
/// (optimizer, lambda, budget, restarts, seed, threads) keeps TuningSettings' defaults.
TuningSettings primitiveSettings(const motion::MotionPrimitive& base, const TrialContext& context);

/// tune()'s evaluation: the physics trial of withPrecisions(base, y) on scenario k.
ScenarioEvaluation scenarioEvaluation(const TrialContext& context,
                                      const motion::MotionPrimitive& base);

/// The mean measures (eq. 4.11) of `primitive` over the scenarios, trial k seeded by seed,
/// on `threads` threads (0: all cores).
Measures meanMeasures(const TrialContext& context, const motion::MotionPrimitive& primitive,
                      std::uint64_t seed, std::size_t threads);

/// The mean over restarts of the best gamma and success rate so far, by evaluations: the
/// curves of thesis figure 5.2.
struct TuningCurve {
  std::vector<double> evaluations, gamma, success;
};
TuningCurve meanCurve(const TuningResult& result);

}  // namespace nidplan::tuning
