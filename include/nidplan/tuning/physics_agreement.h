#pragma once
// Judging a changed physics by its statistics. The physics is chaotic at the margin: one
// settling step more changes about a third of the grasp runs' outcomes, so identical runs
// cannot be asked of a physics made differently. Instead each physics variant judges the same
// plans on many perturbed scenes (the sampler of `evaluate`, noise drawn per scene in a range),
// and the variants are compared with the first one (the reference physics):
// - the success rate, with its 95% Wilson interval (SuccessCount::wilson95);
// - McNemar's exact test on the paired runs (McNemar, Psychometrika 12, 1947): of the runs on
//   which the two differ, how many succeed with the reference only and how many with the
//   variant only, and the two-sided binomial p of so lopsided a split;
// - the per-run agreement of the physical outcome (the grasp held, the desired outcome
//   observed, nothing disturbed), to be set against that of the reference with one settling
//   step more: the noise floor.

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "nidplan/motion/motion_primitive.h"
#include "nidplan/sim/primitive_trial.h"
#include "nidplan/tuning/primitive_trials.h"

namespace nidplan::tuning {

struct PhysicsVariant {
  std::string name;
  std::function<sim::TrialSettings(sim::TrialSettings)> apply;  // the context's settings changed
};

struct AgreementSettings {
  int scenes = 50;                            // perturbed scenes per scenario
  double noise_min = 0.05, noise_max = 0.25;  // m: each scene's delta is uniform in this range
  std::uint64_t seed = 1;
  std::size_t threads = 0;  // 0: all cores
};

struct VariantTally {
  std::string name;
  SuccessCount success;
  std::size_t same_success = 0;  // runs whose success is the reference's
  std::size_t same_physics = 0;  // runs whose physical outcome is the reference's
  std::size_t only_reference = 0, only_variant = 0;  // successes of the one and not the other
  std::vector<double> physics_cpu;  // s of CPU judging each run (world, execution, grasp test)
  /// McNemar's exact two-sided p (1 when the two never differ in success).
  double mcnemarP() const;
};

struct AgreementResult {
  std::size_t runs = 0;
  std::size_t skipped = 0;             // scenes the sampler found no arrangement for
  std::vector<VariantTally> variants;  // the first is the reference
};

/// Whether the two agree in what the physics decides of a trial: the grasp held for
/// min_grasp_steps (or there was none), the desired outcome observed, nothing disturbed.
bool samePhysicalOutcome(const sim::TrialResult& a, const sim::TrialResult& b, int min_grasp_steps);

/// Plans each perturbed scene once with the context's settings (scene j: scenario j mod K,
/// noise and trial seeded from (seed, j)) and judges the plan with every variant in turn, on
/// `threads` threads; the result does not depend on the thread count. util::InputError for no
/// variant, fewer than one scene or a bad noise range.
AgreementResult comparePhysics(const TrialContext& context,
                               const motion::MotionPrimitive& primitive,
                               const std::vector<PhysicsVariant>& variants,
                               const AgreementSettings& settings);

}  // namespace nidplan::tuning
