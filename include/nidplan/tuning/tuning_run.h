#pragma once
// A tuning run (thesis 4.4 and chapter V): independent restarts, each searching log10(alpha) in
// a box with the elitist CMA-ES (or Monte Carlo) for a budget of evaluations; one evaluation is
// a candidate run on all K scenarios, its measures averaged (eq. 4.11) and mapped to gamma.
// The scenario runs of a generation go to a thread pool, and adaptive capping skips those that
// cannot change the search (TuningSettings::capping); every random choice is seeded from
// (seed, restart, evaluation, scenario), so the log is the same for any thread count and for
// restarts run one after another or side by side. After every generation the state is written
// to a checkpoint, from which an interrupted run resumes to the same result as an uninterrupted
// one.

#include <Eigen/Dense>
#include <functional>
#include <string>
#include <vector>

#include "nidplan/tuning/gamma.h"
#include "nidplan/tuning/measures.h"
#include "nidplan/tuning/noise_handling.h"
#include "nidplan/tuning/objective.h"
#include "nidplan/util/trial_executor.h"

namespace nidplan::tuning {

/// The measures of the primitive with precisions alpha = 10^y on scenario `scenario`.
using ScenarioEvaluation =
    std::function<Measures(const Eigen::VectorXd& y, std::size_t scenario, std::uint64_t seed)>;

enum class OptimizerKind { Cma, MonteCarlo };

struct TuningSettings {
  OptimizerKind optimizer = OptimizerKind::Cma;
  int lambda = 40;
  std::size_t evaluations = 2000;  // per restart, the first parent's included
  std::size_t restarts = 10;
  /// How many restarts run side by side, their generations' trials in flight together (each a
  /// thread that waits on the executor); 0: all. The restarts are independent, so the log, the
  /// bests and the result are the same for any value; more keeps more threads and ranks busy
  /// (a generation has only lambda x scenarios trials, fewer still with capping). The
  /// checkpoint holds every restart in progress (its version 2 once several are).
  std::size_t restarts_at_once = 1;
  std::uint64_t seed = 1;
  std::size_t threads = 0;  // 0: all cores
  /// Runs the scenario runs' loops (its threads, and the ranks of mpirun whose trials the
  /// evaluation sends it: util::TrialExecutor::run); null: a thread pool of `threads`. The
  /// same search and log either way.
  util::TrialExecutor* executor = nullptr;
  std::size_t scenarios = 1;
  Thresholds thresholds;
  bool grasp = false;
  GammaConstants constants;
  /// What is minimised (objective.h); the log's and the bests' "gamma" fields hold its value.
  Objective objective = Objective::Gamma;
  double sigma0 = 0.25;      // initial step size, as a fraction of the box's widest side
  double box_penalty = 1.0;  // gamma penalty per squared decade outside the box
  // File written after every generation (its folder made with the first); empty: none.
  std::string checkpoint;
  // What the evaluations depend on beyond these settings (e.g. the planner's options), kept in
  // the checkpoint so that --resume refuses a run evaluated otherwise; empty: nothing.
  std::string evaluation_key;
  /// Stop (as if interrupted) after this many generations in this call, over all restarts;
  /// 0: run to the end.
  std::size_t stop_after_generations = 0;
  /// Adaptive capping: skip a candidate's remaining scenarios once those already run prove it
  /// worse than the optimiser's parent or best. The same search, log and result either way
  /// (a NaN or infinite gamma counts as the largest finite value in both); fewer runs.
  bool capping = true;
  /// For a noisy objective (perturbed scenes, a randomised planner), anything but None: the
  /// seeds a generation's runs get are common to its candidates (common random numbers: the
  /// same scenes for all), and the incumbent (CMA's parent, MC's best) is measured again on
  /// them with its offspring, so that a lucky measurement does not keep it for ever
  /// (noise_handling.h: what each handling does then). Measurements beyond each candidate's
  /// first count as scenario runs and re-measurements, not as evaluations of the budget. UH-CMA-ES
  /// and racing need every candidate's exact value, so they run without capping.
  NoiseHandling noise_handling = NoiseHandling::None;
  NoiseHandlingSettings handling;
};

struct SearchBox {
  Eigen::VectorXd lower, upper;  // in log10(alpha), e.g. [-3, 9] (thesis chapter V)
};

struct LogRow {
  std::size_t restart = 0;
  std::size_t evaluation = 0;  // evaluations so far in this restart
  double best_gamma = 0.0;
  double best_success = 0.0;
};

struct BestCandidate {
  Eigen::VectorXd y;  // log10(alpha), inside the box
  double gamma = 0.0;
  Measures measures;
};

struct TuningResult {
  std::vector<LogRow> log;
  std::vector<BestCandidate> restarts;  // the best of each finished restart
  bool finished = false;
  /// Evaluations (candidates, the first parents included) made by this call: a resumed call
  /// makes only those its checkpoint had not.
  std::size_t evaluations = 0;
  /// Scenario runs made by this call (with capping, fewer than candidates x scenarios).
  std::size_t scenario_runs = 0;
  /// Measurements beyond the candidates' first made by this call (TuningSettings::
  /// noise_handling): the incumbent's again, UH-CMA-ES's and the races' repeats.
  std::size_t reevaluations = 0;
  /// The best over the finished restarts (lowest gamma).
  const BestCandidate& best() const;
};

/// A restart's generation done: the restart, its evaluations so far, the run's budget, its best
/// so far, and the evaluations of all restarts so far (a resumed run's included).
struct TuningProgress {
  std::size_t restart, evaluations, total_evaluations;
  double best_gamma, best_success;
  std::size_t done_evaluations;
};

/// util::InputError unless settings.checkpoint holds a checkpoint of a run with these settings,
/// whole and undamaged (what tune() with `resume` checks first; a caller can check before
/// costlier work).
void checkResumable(const TuningSettings& settings, const SearchBox& box);

/// Runs (or, with `resume`, continues from settings.checkpoint) a tuning run.
TuningResult tune(const ScenarioEvaluation& evaluate, const SearchBox& box,
                  const TuningSettings& settings, bool resume = false,
                  const std::function<void(const TuningProgress&)>& progress = {});

/// "restart,evaluation,best_gamma,best_success" rows; the third column named for the objective
/// the run minimised (best_success_first).
std::string logCsv(const TuningResult& r, Objective objective = Objective::Gamma);

}  // namespace nidplan::tuning
