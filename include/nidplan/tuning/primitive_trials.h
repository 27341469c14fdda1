#pragma once
// What tuning, evaluation and rule export measure a primitive on (thesis chapter V): its
// scenarios and the domain of its action, and how one trial runs (sim::runTrial: motion,
// physics, grasp test, observed outcome). Every trial is seeded from (seed, index), and the
// noise of the generalisation experiment from another stream, so results are the same for
// any number of threads.

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "nidplan/motion/motion_primitive.h"
#include "nidplan/motion/scene.h"
#include "nidplan/relational/domain.h"
#include "nidplan/sim/primitive_trial.h"
#include "nidplan/tuning/measures.h"
#include "nidplan/util/trial_executor.h"

namespace nidplan::tuning {

struct TrialContext {
  std::vector<motion::Scene> scenes;
  relational::Domain domain;
  sim::TrialSettings settings;

  /// Reads the scenario files (folders: their *.yaml, sorted) and the domain folder (empty:
  /// the primitive's `domain:`). util::InputError if there is no scenario, or no domain while
  /// settings.physics is set (the observed outcome needs the action's rule).
  static TrialContext load(const motion::MotionPrimitive& primitive,
                           const std::vector<std::string>& scenario_paths,
                           const std::string& domain_folder, const sim::TrialSettings& settings);
};

/// Scenario files: each path as is, or a folder's *.yaml files in name order.
std::vector<std::string> expandScenarioPaths(const std::vector<std::string>& paths);

/// beta of one trial (eq. 4.22): the trajectory's d, c, m, l, i, the grasp test's g and s.
Measures measuresOf(const sim::TrialResult& trial);

/// The thresholds theta of eq. 4.20 as the primitive (instantiated in `scene`) and the trial
/// settings give them.
Thresholds thresholdsOf(const motion::MotionPrimitive& primitive, const motion::Scene& scene,
                        const sim::TrialSettings& settings);

/// Whether the primitive's trials include the grasp test (gamma is then eq. 4.23, else 4.24).
bool hasGraspTest(const motion::MotionPrimitive& primitive, const TrialContext& context);

/// A trial of `primitive` on scenario `k`, perturbed by `noise` (U(-noise, noise) on objects'
/// x and y; 0: as is) drawn from noise_seed, the trial itself seeded by trial_seed.
sim::TrialResult runScenario(const TrialContext& context, const motion::MotionPrimitive& primitive,
                             std::size_t k, double noise, std::uint64_t noise_seed,
                             std::uint64_t trial_seed);

/// How one scenario's trial ended, for a table of the scenarios.
struct ScenarioOutcome {
  std::string scenario;  // the scenario file's name
  Measures measures;
  std::string failure;  // the first failure's line; empty for a success
  std::string kind;     // "success", "physics unstable" or the first failure's kind
};

/// The kind of end of a trial, as runs are counted by it: "success", "physics unstable" when
/// an object blew up (whatever else failed), else the first failure's kind.
std::string endKind(const sim::TrialResult& trial);

/// Each scenario's trial of `primitive`, trial k seeded by seed (as meanMeasures runs them), on
/// `threads` threads (0: all cores).
std::vector<ScenarioOutcome> scenarioOutcomes(const TrialContext& context,
                                              const motion::MotionPrimitive& primitive,
                                              std::uint64_t seed, std::size_t threads);

struct SuccessCount {
  std::size_t runs = 0, successes = 0;
  std::size_t unstable = 0;  // runs whose physics blew up (sim::TrialResult::unstable)
  double rate() const { return runs ? static_cast<double>(successes) / runs : 0.0; }
  /// The Wilson score interval of the rate at 95% (Wilson, JASA 22, 1927; z = 1.959964): unlike
  /// the normal approximation it stays inside [0, 1] and is not empty at 0 or all successes.
  /// [0, 1] with no runs.
  std::pair<double, double> wilson95() const;
};

/// `samples` trials on every scenario at noise level `noise`, on `threads` threads (0: all
/// cores); run j (scenario j / samples) is seeded from (seed, j).
SuccessCount measureSuccess(const TrialContext& context, const motion::MotionPrimitive& primitive,
                            double noise, int samples, std::uint64_t seed, std::size_t threads);

/// measureSuccess's runs as trials of a util::TrialExecutor (bytes that name the primitive by
/// its index here), so that under mpirun they run on every rank: each rank adds the same
/// primitives in the same order (from the same command line) and serves with serve().
class SuccessTrials {
 public:
  /// Primitive `primitive` on the scenarios of `context`, as the next index; both must outlive
  /// this.
  void add(const TrialContext& context, const motion::MotionPrimitive& primitive) {
    entries_.push_back({&context, &primitive});
  }
  std::size_t size() const { return entries_.size(); }
  /// One run's bytes run here: success and unstable, one byte each.
  std::string serve(const std::string& trial) const;
  /// measureSuccess(context, primitive, noise, samples, seed) of the `index`-th, on `executor`.
  SuccessCount measure(util::TrialExecutor& executor, std::size_t index, double noise, int samples,
                       std::uint64_t seed) const;

 private:
  struct Entry {
    const TrialContext* context;
    const motion::MotionPrimitive* primitive;
  };
  std::vector<Entry> entries_;
};

/// Draws the scene of each scenario's first run of measureSuccess(..., noise, samples, seed),
/// no trial: the sampler's util::InputError (no arrangement at this noise) before the trials
/// of any level rather than after those of the levels below it. A level that passes may still
/// fail at a later draw, but only by chance.
void checkNoiseLevel(const TrialContext& context, double noise, int samples, std::uint64_t seed);

}  // namespace nidplan::tuning
