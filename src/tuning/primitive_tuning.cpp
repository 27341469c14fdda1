#include "nidplan/tuning/primitive_tuning.h"

#include <algorithm>
#include <cmath>
#include <map>

#include "nidplan/util/thread_pool.h"

namespace nidplan::tuning {

SearchBox searchBox(const util::ParameterSet& tunables) {
  const auto n = static_cast<Eigen::Index>(tunables.size());
  SearchBox box{Eigen::VectorXd(n), Eigen::VectorXd(n)};
  for (Eigen::Index i = 0; i < n; ++i) {
    box.lower[i] = std::log10(tunables[static_cast<std::size_t>(i)].min);
    box.upper[i] = std::log10(tunables[static_cast<std::size_t>(i)].max);
  }
  return box;
}

motion::MotionPrimitive withPrecisions(const motion::MotionPrimitive& base,
                                       const Eigen::VectorXd& y) {
  motion::MotionPrimitive p = base;
  const util::ParameterSet tunables = base.tunables();
  for (std::size_t i = 0; i < tunables.size(); ++i)
    p.setPrecision(tunables[i].name, std::clamp(std::pow(10.0, y[static_cast<Eigen::Index>(i)]),
                                                tunables[i].min, tunables[i].max));
  return p;
}

Eigen::VectorXd currentY(const motion::MotionPrimitive& primitive) {
  const util::ParameterSet tunables = primitive.tunables();
  Eigen::VectorXd y(static_cast<Eigen::Index>(tunables.size()));
  for (std::size_t i = 0; i < tunables.size(); ++i)
    y[static_cast<Eigen::Index>(i)] = std::log10(tunables[i].value());
  return y;
}

TuningSettings primitiveSettings(const motion::MotionPrimitive& base, const TrialContext& context) {
  TuningSettings s;
  s.scenarios = context.scenes.size();
  s.grasp = hasGraspTest(base, context);
  s.thresholds = thresholdsOf(base, context.scenes.front(), context.settings);
  return s;
}

ScenarioEvaluation scenarioEvaluation(const TrialContext& context,
                                      const motion::MotionPrimitive& base) {
  return [&context, &base](const Eigen::VectorXd& y, std::size_t k, std::uint64_t seed) {
    return measuresOf(runScenario(context, withPrecisions(base, y), k, 0.0, 0, seed));
  };
}

Measures meanMeasures(const TrialContext& context, const motion::MotionPrimitive& primitive,
                      std::uint64_t seed, std::size_t threads) {
  std::vector<Measures> runs;
  for (const ScenarioOutcome& o : scenarioOutcomes(context, primitive, seed, threads))
    runs.push_back(o.measures);
  return mean(runs);
}

TuningCurve meanCurve(const TuningResult& result) {
  std::map<std::size_t, std::pair<double, double>> sums;  // evaluation -> (gamma, s)
  std::map<std::size_t, int> count;
  for (const LogRow& row : result.log) {
    sums[row.evaluation].first += row.best_gamma;
    sums[row.evaluation].second += row.best_success;
    ++count[row.evaluation];
  }
  TuningCurve c;
  for (const auto& [e, v] : sums) {
    c.evaluations.push_back(static_cast<double>(e));
    c.gamma.push_back(v.first / count[e]);
    c.success.push_back(v.second / count[e]);
  }
  return c;
}

}  // namespace nidplan::tuning
