#include "nidplan/tuning/precision_sweep.h"

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "nidplan/util/random.h"
#include "nidplan/util/thread_pool.h"

namespace nidplan::tuning {

std::vector<PrecisionVector> randomPrecisions(const motion::MotionPrimitive& primitive, int count,
                                              std::uint64_t seed) {
  const util::ParameterSet box = primitive.tunables();
  std::vector<PrecisionVector> out;
  for (int i = 0; i < count; ++i) {
    util::Rng rng(util::Rng::derive(seed, static_cast<std::uint64_t>(i)));
    PrecisionVector v{"random " + std::to_string(i + 1), {}};
    for (const util::Parameter& p : box)
      v.values[p.name] = std::pow(10.0, rng.uniform(std::log10(p.min), std::log10(p.max)));
    out.push_back(std::move(v));
  }
  return out;
}

std::vector<SweepScenario> sweepPrecisions(const TrialContext& context,
                                           const motion::MotionPrimitive& primitive,
                                           const std::vector<PrecisionVector>& vectors,
                                           std::uint64_t seed, std::size_t threads) {
  // each vector's primitive made (and its values checked) before any trial
  std::vector<motion::MotionPrimitive> primitives(vectors.size(), primitive);
  for (std::size_t v = 0; v < vectors.size(); ++v)
    for (const auto& [name, value] : vectors[v].values)
      primitives[v].setPrecision(name, value);
  const std::size_t K = context.scenes.size();
  std::vector<sim::TrialResult> trials(vectors.size() * K);
  util::ThreadPool pool(threads);
  pool.parallelFor(trials.size(), [&](std::size_t j) {
    trials[j] = runScenario(context, primitives[j / K], j % K, 0.0, 0, util::Rng::derive(seed, j));
  });
  std::vector<SweepScenario> out(K);
  for (std::size_t k = 0; k < K; ++k) {
    SweepScenario& s = out[k];
    s.scenario = std::filesystem::path(context.scenes[k].file).filename().string();
    for (std::size_t v = 0; v < vectors.size(); ++v) {
      const sim::TrialResult& t = trials[v * K + k];
      ++s.runs;
      ++s.ends[endKind(t)];
      s.best_g = std::max(s.best_g, t.g());
      if (t.success) {
        ++s.successes;
        s.solved_by.push_back(vectors[v].label);
      }
    }
  }
  return out;
}

}  // namespace nidplan::tuning
