#include "nidplan/tuning/primitive_trials.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <memory>
#include <stdexcept>

#include "nidplan/tuning/scenario_noise.h"
#include "nidplan/util/bytes.h"
#include "nidplan/util/error.h"
#include "nidplan/util/random.h"
#include "nidplan/util/thread_pool.h"

namespace nidplan::tuning {

namespace fs = std::filesystem;

std::vector<std::string> expandScenarioPaths(const std::vector<std::string>& paths) {
  std::vector<std::string> out;
  for (const std::string& p : paths) {
    if (!fs::is_directory(p)) {
      out.push_back(p);
      continue;
    }
    std::vector<std::string> in;
    for (const auto& e : fs::directory_iterator(p))
      if (e.path().extension() == ".yaml")
        in.push_back(e.path().string());
    if (in.empty())
      throw util::InputError(util::SourceLocation{p, 0, 0},
                             "the folder holds no scenario file (*.yaml)");
    std::sort(in.begin(), in.end());
    out.insert(out.end(), in.begin(), in.end());
  }
  return out;
}

TrialContext TrialContext::load(const motion::MotionPrimitive& primitive,
                                const std::vector<std::string>& scenario_paths,
                                const std::string& domain_folder,
                                const sim::TrialSettings& settings) {
  TrialContext c;
  c.settings = settings;
  for (const std::string& f : expandScenarioPaths(scenario_paths)) {
    c.scenes.push_back(motion::Scene::fromFile(f));
    // The primitive must bind to every scenario: find out now, not in the middle of a run.
    const std::map<std::string, std::string> bindings = primitive.defaultBindings(c.scenes.back());
    primitive.checkBound(c.scenes.back(), bindings);  // names the scenario itself
    try {
      primitive.instantiate(c.scenes.back(), bindings);
    } catch (const util::InputError& e) {
      throw util::InputError(e.where(), e.message() + " (in scenario " + f + ")");
    }
  }
  if (c.scenes.empty())
    throw util::InputError("no scenario file given for " + primitive.file());
  // motion-only trials read a domain when one is named (its symbols); physics trials need one
  if (settings.physics || !domain_folder.empty() || !primitive.domainFolder().empty())
    c.domain = sim::actionDomain(primitive, domain_folder);
  return c;
}

Measures measuresOf(const sim::TrialResult& trial) {
  const motion::TrajectoryMeasures& m = trial.plan.measures;
  Measures b;
  b.d = m.d;
  b.c = m.c;
  b.m = m.m;
  b.l = m.l;
  b.i = m.i;
  b.g = trial.g();
  b.s = trial.success ? 1.0 : 0.0;
  return b;
}

Thresholds thresholdsOf(const motion::MotionPrimitive& primitive, const motion::Scene& scene,
                        const sim::TrialSettings& settings) {
  const motion::PrimitiveInstance first =
      primitive.instantiate(scene, primitive.defaultBindings(scene));
  Thresholds t;
  t.d = first.measures.max_distance;
  t.c = first.measures.max_collision;
  t.m = first.measures.max_limits;
  t.i = first.measures.max_iterations;
  t.g = settings.min_grasp_steps;
  return t;
}

bool hasGraspTest(const motion::MotionPrimitive& primitive, const TrialContext& context) {
  return context.settings.physics &&
         !sim::graspedObject(primitive, primitive.defaultBindings(context.scenes.front())).empty();
}

std::pair<double, double> SuccessCount::wilson95() const {
  if (runs == 0)
    return {0.0, 1.0};
  const double z = 1.959963984540054, n = static_cast<double>(runs), p = rate();
  const double centre = (p + z * z / (2 * n)) / (1 + z * z / n);
  const double half = z / (1 + z * z / n) * std::sqrt(p * (1 - p) / n + z * z / (4 * n * n));
  return {std::max(0.0, centre - half), std::min(1.0, centre + half)};
}

std::string endKind(const sim::TrialResult& trial) {
  if (trial.unstable())
    return "physics unstable";
  return trial.success ? "success" : trial.failure_kind;
}

std::vector<ScenarioOutcome> scenarioOutcomes(const TrialContext& context,
                                              const motion::MotionPrimitive& primitive,
                                              std::uint64_t seed, std::size_t threads) {
  std::vector<ScenarioOutcome> out(context.scenes.size());
  util::ThreadPool pool(threads);
  pool.parallelFor(out.size(), [&](std::size_t k) {
    const sim::TrialResult t = runScenario(context, primitive, k, 0.0, 0, seed);
    out[k] = {std::filesystem::path(context.scenes[k].file).filename().string(), measuresOf(t),
              t.failures.empty() ? std::string() : t.failures.front(), endKind(t)};
  });
  return out;
}

sim::TrialResult runScenario(const TrialContext& context, const motion::MotionPrimitive& primitive,
                             std::size_t k, double noise, std::uint64_t noise_seed,
                             std::uint64_t trial_seed) {
  const motion::Scene& base = context.scenes.at(k);
  if (noise > 0.0) {
    const motion::Scene s = perturbScene(base, noise, noise_seed);
    return sim::runTrial(primitive, s, primitive.defaultBindings(s), context.domain,
                         context.settings, trial_seed);
  }
  return sim::runTrial(primitive, base, primitive.defaultBindings(base), context.domain,
                       context.settings, trial_seed);
}

SuccessCount measureSuccess(const TrialContext& context, const motion::MotionPrimitive& primitive,
                            double noise, int samples, std::uint64_t seed, std::size_t threads) {
  SuccessTrials trials;
  trials.add(context, primitive);
  const std::unique_ptr<util::TrialExecutor> pool = util::makeLocalExecutor(
      threads, [&trials](const std::string& trial) { return trials.serve(trial); });
  // this process's threads, whatever the launcher: the trials are not sent anywhere
  return trials.measure(*pool, 0, noise, samples, seed);
}

std::string SuccessTrials::serve(const std::string& trial) const {
  util::ByteReader r(trial);
  const Entry& e = entries_.at(static_cast<std::size_t>(r.get<std::uint64_t>()));
  const double noise = r.get<double>();
  const auto per = static_cast<std::size_t>(r.get<std::uint64_t>());
  const auto j = static_cast<std::size_t>(r.get<std::uint64_t>());
  const auto seed = r.get<std::uint64_t>();
  const sim::TrialResult t =
      runScenario(*e.context, *e.primitive, j / per, noise, util::Rng::derive(seed, j),
                  util::Rng::derive(seed + 1, j));
  return {static_cast<char>(t.success), static_cast<char>(t.unstable())};
}

SuccessCount SuccessTrials::measure(util::TrialExecutor& executor, std::size_t index, double noise,
                                    int samples, std::uint64_t seed) const {
  if (samples < 1)
    throw util::InputError("at least one sample per scenario is needed");
  const std::size_t per = static_cast<std::size_t>(samples),
                    n = entries_.at(index).context->scenes.size() * per;
  std::vector<char> ok(n, 0), unstable(n, 0);
  executor.parallelFor(n, [&](std::size_t j) {
    util::ByteWriter w;
    w.put(static_cast<std::uint64_t>(index)).put(noise).put(static_cast<std::uint64_t>(per));
    w.put(static_cast<std::uint64_t>(j)).put(seed);
    const std::string result = executor.run(w.bytes());
    if (result.size() != 2)
      throw std::runtime_error("a success trial's result is not two bytes");
    ok[j] = result[0];
    unstable[j] = result[1];
  });
  SuccessCount c;
  c.runs = n;
  c.successes = static_cast<std::size_t>(std::count(ok.begin(), ok.end(), 1));
  c.unstable = static_cast<std::size_t>(std::count(unstable.begin(), unstable.end(), 1));
  return c;
}

void checkNoiseLevel(const TrialContext& context, double noise, int samples, std::uint64_t seed) {
  if (noise <= 0.0)
    return;
  for (std::size_t k = 0; k < context.scenes.size(); ++k)
    (void)perturbScene(context.scenes[k], noise,
                       util::Rng::derive(seed, k * static_cast<std::size_t>(samples)));
}

}  // namespace nidplan::tuning
