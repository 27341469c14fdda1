#include "tune_trials.h"

#include <filesystem>
#include <utility>

#include "nidplan/tuning/primitive_tuning.h"
#include "nidplan/util/bytes.h"
#include "nidplan/util/random.h"

namespace nidplan::tuning::detail {

namespace {

// A trial's bytes: what it is, whose precisions, which run, its seed.
std::string trialBytes(bool outcome, const Eigen::VectorXd* y, std::size_t index,
                       std::uint64_t seed) {
  util::ByteWriter w;
  w.put(std::uint8_t{outcome}).put(std::uint8_t{y == nullptr});
  w.put(static_cast<std::uint64_t>(y ? y->size() : 0));
  for (Eigen::Index i = 0; y && i < y->size(); ++i)
    w.put((*y)[i]);
  w.put(static_cast<std::uint64_t>(index)).put(seed);
  return w.bytes();
}

}  // namespace

sim::TrialResult TuneTrials::runOf(const motion::MotionPrimitive& primitive, std::size_t j,
                                   std::uint64_t seed) const {
  if (noise_ <= 0.0 && samples_ == 1)
    return runScenario(context_, primitive, j, 0.0, 0, seed);
  return runScenario(context_, primitive, j / static_cast<std::size_t>(samples_), noise_,
                     util::Rng::derive(seed, 0), util::Rng::derive(seed, 1));
}

std::string TuneTrials::serve(const std::string& trial) const {
  util::ByteReader r(trial);
  const bool outcome = r.get<std::uint8_t>() != 0, expert = r.get<std::uint8_t>() != 0;
  Eigen::VectorXd y(static_cast<Eigen::Index>(r.get<std::uint64_t>()));
  for (Eigen::Index i = 0; i < y.size(); ++i)
    y[i] = r.get<double>();
  const auto index = static_cast<std::size_t>(r.get<std::uint64_t>());
  const auto seed = r.get<std::uint64_t>();
  const motion::MotionPrimitive primitive = expert ? base_ : withPrecisions(base_, y);
  // the table of scenarios has each one as it is; the evaluation's runs may be perturbed
  const sim::TrialResult t = outcome ? runScenario(context_, primitive, index, 0.0, 0, seed)
                                     : runOf(primitive, index, seed);
  const Measures m = measuresOf(t);
  util::ByteWriter w;
  for (double v : {m.d, m.c, m.m, m.l, m.i, m.g, m.s})
    w.put(v);
  w.put(endKind(t)).put(t.failures.empty() ? std::string() : t.failures.front());
  return w.bytes();
}

TuneTrials::Ended TuneTrials::remote(util::TrialExecutor& executor, bool outcome,
                                     const Eigen::VectorXd* y, std::size_t index,
                                     std::uint64_t seed) const {
  const std::string bytes = executor.run(trialBytes(outcome, y, index, seed));
  util::ByteReader r(bytes);
  Ended e;
  for (double* v : {&e.measures.d, &e.measures.c, &e.measures.m, &e.measures.l, &e.measures.i,
                    &e.measures.g, &e.measures.s})
    *v = r.get<double>();
  e.kind = r.text();
  e.failure = r.text();
  return e;
}

ScenarioEvaluation TuneTrials::evaluation(util::TrialExecutor& executor) {
  return [this, &executor](const Eigen::VectorXd& y, std::size_t j, std::uint64_t seed) {
    const Ended e = remote(executor, false, &y, j, seed);
    {
      std::lock_guard<std::mutex> lock(mutex_);
      ++ends_[e.kind];
    }
    return e.measures;
  };
}

RunCounts TuneTrials::take() {
  std::lock_guard<std::mutex> lock(mutex_);
  return std::exchange(ends_, {});
}

Measures TuneTrials::noisyExpert(util::TrialExecutor& executor, std::size_t count,
                                 std::uint64_t seed) {
  std::vector<Measures> all(count);
  executor.parallelFor(count, [&](std::size_t j) {
    all[j] = remote(executor, false, nullptr, j, util::Rng::derive(seed ^ 0xE8E87, j)).measures;
  });
  return mean(all);
}

std::vector<ScenarioOutcome> TuneTrials::outcomes(util::TrialExecutor& executor,
                                                  const Eigen::VectorXd* y, std::uint64_t seed) {
  std::vector<ScenarioOutcome> out(context_.scenes.size());
  executor.parallelFor(out.size(), [&](std::size_t k) {
    Ended e = remote(executor, true, y, k, seed);
    out[k] = {std::filesystem::path(context_.scenes[k].file).filename().string(), e.measures,
              std::move(e.failure), std::move(e.kind)};
  });
  return out;
}

}  // namespace nidplan::tuning::detail
