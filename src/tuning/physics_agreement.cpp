#include "nidplan/tuning/physics_agreement.h"

#include <time.h>

#include <algorithm>
#include <cmath>

#include "nidplan/tuning/scenario_noise.h"
#include "nidplan/util/error.h"
#include "nidplan/util/random.h"
#include "nidplan/util/thread_pool.h"

namespace nidplan::tuning {
namespace {

double threadSeconds() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

bool graspHeld(const sim::TrialResult& t, int min_steps) {
  return !t.grasp || t.grasp->g >= min_steps;
}

/// What one scene gave under each variant.
struct SceneRuns {
  bool drawn = false;
  std::vector<sim::TrialResult> results;
  std::vector<double> cpu;
};

SceneRuns runScene(const TrialContext& context, const motion::MotionPrimitive& primitive,
                   const std::vector<PhysicsVariant>& variants, const AgreementSettings& s,
                   std::size_t j) {
  SceneRuns out;
  util::Rng rng(util::Rng::derive(s.seed, j));
  const double noise = rng.uniform(s.noise_min, s.noise_max);
  const motion::Scene& base = context.scenes[j % context.scenes.size()];
  motion::Scene scene;
  try {
    scene = perturbScene(base, noise, util::Rng::derive(s.seed + 1, j));
  } catch (const util::InputError&) {
    return out;  // no arrangement at this noise
  }
  out.drawn = true;
  const auto bindings = primitive.defaultBindings(scene);
  const motion::MotionPlan plan = context.settings.motionPlanner(util::Rng::derive(s.seed + 2, j))
                                      ->plan(primitive, scene, bindings);
  for (const PhysicsVariant& v : variants) {
    const double c0 = threadSeconds();
    out.results.push_back(sim::judgePlan(primitive, scene, bindings, context.domain,
                                         v.apply(context.settings), plan));
    out.cpu.push_back(threadSeconds() - c0);
  }
  return out;
}

}  // namespace

double VariantTally::mcnemarP() const {
  const std::size_t n = only_reference + only_variant;
  if (n == 0)
    return 1.0;
  // P(X <= min) for X ~ Bin(n, 1/2), doubled, summed in logs to stay finite for large n
  const std::size_t k = std::min(only_reference, only_variant);
  double tail = 0.0;
  for (std::size_t i = 0; i <= k; ++i)
    tail += std::exp(std::lgamma(n + 1.0) - std::lgamma(i + 1.0) - std::lgamma(n - i + 1.0) -
                     static_cast<double>(n) * std::log(2.0));
  return std::min(1.0, 2.0 * tail);
}

bool samePhysicalOutcome(const sim::TrialResult& a, const sim::TrialResult& b, int g) {
  return graspHeld(a, g) == graspHeld(b, g) && a.outcome_observed == b.outcome_observed &&
         a.undisturbed == b.undisturbed;
}

AgreementResult comparePhysics(const TrialContext& context,
                               const motion::MotionPrimitive& primitive,
                               const std::vector<PhysicsVariant>& variants,
                               const AgreementSettings& s) {
  if (variants.empty())
    throw util::InputError("comparing physics needs at least one variant");
  if (s.scenes < 1)
    throw util::InputError("comparing physics needs at least one scene per scenario");
  if (!(s.noise_min >= 0.0) || !(s.noise_max >= s.noise_min) || !std::isfinite(s.noise_max))
    throw util::InputError("the noise range must satisfy 0 <= min <= max");
  const std::size_t n = context.scenes.size() * static_cast<std::size_t>(s.scenes);
  std::vector<SceneRuns> runs(n);
  util::ThreadPool pool(s.threads);
  pool.parallelFor(n,
                   [&](std::size_t j) { runs[j] = runScene(context, primitive, variants, s, j); });

  AgreementResult out;
  for (const PhysicsVariant& v : variants)
    out.variants.push_back({v.name, {}, 0, 0, 0, 0, {}});
  for (const SceneRuns& r : runs) {
    if (!r.drawn) {
      ++out.skipped;
      continue;
    }
    ++out.runs;
    const sim::TrialResult& reference = r.results.front();
    for (std::size_t v = 0; v < variants.size(); ++v) {
      VariantTally& t = out.variants[v];
      const sim::TrialResult& x = r.results[v];
      ++t.success.runs;
      t.success.successes += x.success ? 1 : 0;
      t.success.unstable += x.unstable() ? 1 : 0;
      t.same_success += x.success == reference.success ? 1 : 0;
      t.same_physics += samePhysicalOutcome(x, reference, context.settings.min_grasp_steps) ? 1 : 0;
      t.only_reference += reference.success && !x.success ? 1 : 0;
      t.only_variant += x.success && !reference.success ? 1 : 0;
      t.physics_cpu.push_back(r.cpu[v]);
    }
  }
  return out;
}

}  // namespace nidplan::tuning
