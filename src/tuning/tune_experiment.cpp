#include "nidplan/tuning/tune_experiment.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <utility>

#include "nidplan/motion/primitive_writer.h"
#include "nidplan/sim/physics_world.h"
#include "nidplan/tuning/primitive_tuning.h"
#include "nidplan/tuning/scenario_noise.h"
#include "nidplan/tuning/trial_inputs_key.h"
#include "nidplan/util/atomic_file.h"
#include "nidplan/util/error.h"
#include "nidplan/util/random.h"
#include "nidplan/util/svg_plot.h"
#include "nidplan/util/trial_executor.h"
#include "tune_trials.h"

namespace nidplan::tuning {

namespace {

namespace fs = std::filesystem;

using Files = std::vector<std::pair<std::string, std::string>>;  // (file, contents)

// The best candidate's precisions beside the expert's: alpha = 10^y as precisions.yaml has it.
std::vector<TunedPrecision> tunedPrecisions(const util::ParameterSet& tunables,
                                            const Eigen::VectorXd& best_y) {
  std::vector<TunedPrecision> out;
  for (std::size_t i = 0; i < tunables.size(); ++i)
    out.push_back({tunables[i].name, tunables[i].value(),
                   std::pow(10.0, best_y[static_cast<Eigen::Index>(i)]), tunables[i].min,
                   tunables[i].max});
  return out;
}

std::string precisionsYaml(const std::vector<TunedPrecision>& precisions) {
  std::string out = "# tuned precisions (alpha), for nidplan motion --precisions\n";
  char line[160];
  for (const TunedPrecision& p : precisions) {
    std::snprintf(line, sizeof line, "%s: %.17g\n", p.name.c_str(), p.best);
    out += line;
  }
  return out;
}

// ", AICO gauss_newton=1 proximity_spheres=0.003": the AICO settings of the trials that are not
// the defaults, so that a summary says which motion layer made it.
std::string changedAicoSettings(const motion::AicoOptions& aico) {
  const motion::AicoOptions default_options;
  const util::ParameterSet defaults = default_options.parameters();
  const util::ParameterSet now = aico.parameters();
  std::string out;
  for (std::size_t i = 0; i < now.size(); ++i) {
    if (now[i].value() == defaults[i].value())
      continue;
    char value[32];
    std::snprintf(value, sizeof value, "%g", now[i].value());
    out += (out.empty() ? ", AICO " : " ") + now[i].name + "=" + value;
  }
  return out;
}

// ", noise 0.02 m x 4 samples": the perturbed scenes the candidates were measured on.
std::string noiseText(const TuneExperimentSettings& s, NoiseHandling handling) {
  std::string out;
  if (s.noise > 0.0 || s.samples > 1) {
    char text[96];
    std::snprintf(text, sizeof text,
                  ", noise %g m x %d samples (the table by scenario: exact scenes)", s.noise,
                  s.samples);
    out = text;
  }
  if (handling != NoiseHandling::None)
    out += std::string(", noise handling ") + noiseHandlingName(handling);
  return out;
}

std::string contestantName(OptimizerKind kind, int lambda) {
  return kind == OptimizerKind::MonteCarlo ? "MC" : "CMA(1+" + std::to_string(lambda) + ")";
}

// Table 5.2; with another objective than gamma, its value beside gamma.
std::string summaryTable(const std::vector<Contestant>& rows, bool grasp, Objective objective) {
  const bool other = objective != Objective::Gamma;
  std::string out = std::string("| | gamma |") +
                    (other ? " " + std::string(objectiveName(objective)) + " |" : "") +
                    " s | d [m] | c | m | l [rad] | i |" + (grasp ? " g |" : "") + "\n|---|---|" +
                    (other ? "---|" : "") + "---|---|---|---|---|---|" + (grasp ? "---|" : "") +
                    "\n";
  char line[256];
  for (const Contestant& c : rows) {
    const Measures& b = c.measures;
    std::snprintf(line, sizeof line, "| %s | %.4g |", c.name.c_str(), c.gamma);
    out += line;
    if (other) {
      std::snprintf(line, sizeof line, " %.6f |", c.objective);
      out += line;
    }
    std::snprintf(line, sizeof line, " %.2f | %.4f | %.3f | %.3f | %.3f | %.1f |", b.s, b.d, b.c,
                  b.m, b.l, b.i);
    out += line;
    if (grasp) {
      std::snprintf(line, sizeof line, " %.0f |", b.g);
      out += line;
    }
    out += "\n";
  }
  return out;
}

// summary.md's table of the scenarios: how each ended with the tuned and the expert's precisions.
std::string scenarioTable(const std::vector<ScenarioOutcome>& tuned,
                          const std::vector<ScenarioOutcome>& expert, bool grasp) {
  std::string out = std::string("\n## By scenario\n\n| scenario | precisions | s | d [m] | c |") +
                    (grasp ? " g |" : "") + " first failure |\n|---|---|---|---|---|" +
                    (grasp ? "---|" : "") + "---|\n";
  char line[160];
  for (std::size_t k = 0; k < tuned.size(); ++k)
    for (const ScenarioOutcome* o : {&tuned[k], &expert[k]}) {
      std::snprintf(line, sizeof line, "| %s | %s | %.0f | %.4f | %.3f |", o->scenario.c_str(),
                    o == &tuned[k] ? "tuned" : "expert", o->measures.s, o->measures.d,
                    o->measures.c);
      out += line;
      if (grasp) {
        std::snprintf(line, sizeof line, " %.0f |", o->measures.g);
        out += line;
      }
      out += " " +
             (o->kind == "physics unstable" ? "physics unstable: " + o->failure : o->failure) +
             " |\n";
    }
  return out;
}

// One optimizer's finished run.
struct OptimizerRun {
  OptimizerKind kind;
  TuningResult result;
};

// The tables' line of means over the restarts (the thesis's tables give means; ours the best).
std::string meansLine(const std::vector<OptimizerRun>& runs, int lambda, Objective objective) {
  std::string means;
  for (const OptimizerRun& r : runs) {
    const TuningCurve c = meanCurve(r.result);
    if (c.evaluations.empty())
      continue;
    // the log holds the objective's values: gamma's, or the other's named, to more digits
    const bool other = objective != Objective::Gamma;
    char text[128];
    std::snprintf(text, sizeof text, "%s%s %s%s%.*f (s %.2f)", means.empty() ? "" : ", ",
                  contestantName(r.kind, lambda).c_str(), other ? objectiveName(objective) : "",
                  other ? " " : "", other ? 6 : 3, c.gamma.back(), c.success.back());
    means += text;
  }
  return "\nMeans over the restarts of each one's best, as the thesis's tables give them: " +
         means + ".\n";
}

// The curves of thesis figure 5.2, gamma and success against evaluations, the expert flat.
Files curvePlots(const std::vector<OptimizerRun>& runs, const Contestant& expert,
                 const TuneExperimentSettings& s, const std::string& action,
                 const std::string& out) {
  std::vector<util::PlotSeries> gamma_plot, success_plot;
  double last = 1.0;
  for (const OptimizerRun& r : runs) {
    const TuningCurve c = meanCurve(r.result);
    const std::string name = optimizerName(r.kind);
    gamma_plot.push_back({name, c.evaluations, c.gamma, false});
    success_plot.push_back({name, c.evaluations, c.success, false});
    if (!c.evaluations.empty())
      last = std::max(last, c.evaluations.back());
  }
  gamma_plot.push_back({"expert", {1.0, last}, {expert.objective, expert.objective}, true});
  success_plot.push_back({"expert", {1.0, last}, {expert.measures.s, expert.measures.s}, true});
  util::PlotOptions po;
  po.x_label = "evaluations";
  // gamma.svg plots what was minimised: gamma, or the other objective's value
  const std::string minimised = s.objective == Objective::Gamma
                                    ? "gamma"
                                    : objectiveName(s.objective) + std::string(" objective");
  po.title =
      action + ": best " + minimised + " (mean of " + std::to_string(s.restarts) + " restarts)";
  po.y_label = minimised;
  po.log_y = s.objective == Objective::Gamma;
  Files files;
  files.emplace_back(out + "/gamma.svg", util::renderLinePlot(gamma_plot, po));
  po.title = action + ": success rate of the best candidate";
  po.y_label = "success rate";
  po.log_y = false;
  files.emplace_back(out + "/success.svg", util::renderLinePlot(success_plot, po));
  return files;
}

std::string checkpointOf(const std::string& out, OptimizerKind kind) {
  return out + "/checkpoint-" + optimizerName(kind) + ".json";
}

// Every file the run writes, checked before its trials; an earlier run's results are not
// overwritten unless asked (resume continues it, force replaces it).
void checkOutputs(const TuneExperimentSettings& s, const std::string& out,
                  const std::string& tuned_file) {
  std::vector<std::string> outputs = {out + "/precisions.yaml", tuned_file, out + "/gamma.svg",
                                      out + "/success.svg", out + "/summary.md"};
  for (const TuneExtraOutput& extra : s.extra_outputs)
    outputs.push_back(out + "/" + extra.name);
  for (OptimizerKind kind : s.optimizers) {
    outputs.push_back(out + "/log-" + optimizerName(kind) + ".csv");
    outputs.push_back(checkpointOf(out, kind));
  }
  for (const std::string& f : outputs)
    util::checkWritable(f, !(s.in_place && f == tuned_file));  // out/ is made with a checkpoint
  if (!s.resume && !s.force)
    for (const std::string& f : outputs)
      if (f != tuned_file && fs::exists(f))
        throw util::InputError(out + " holds an earlier run (" + fs::path(f).filename().string() +
                               "): --resume continues it, --force overwrites it");
}

// Whether this optimizer's run continues from its checkpoint: with several, a later one's
// only once it has begun.
bool resumes(const TuneExperimentSettings& s, OptimizerKind kind, const std::string& out) {
  return s.resume && (kind == s.optimizers.front() || fs::exists(checkpointOf(out, kind)));
}

}  // namespace

std::vector<OptimizerKind> optimizersFromName(const std::string& name) {
  if (name == "cma")
    return {OptimizerKind::Cma};
  if (name == "mc")
    return {OptimizerKind::MonteCarlo};
  if (name == "both")
    return {OptimizerKind::Cma, OptimizerKind::MonteCarlo};
  throw util::InputError("--optimizer is cma, mc or both, got '" + name + "'");
}

std::string optimizerName(OptimizerKind kind) {
  return kind == OptimizerKind::MonteCarlo ? "mc" : "cma";
}

TuneExperimentResult runTuneExperiment(const TuneExperimentSettings& s, TuneObserver* observer) {
  TuneObserver silent;
  TuneObserver& tell = observer ? *observer : silent;
  const motion::MotionPrimitive base = motion::MotionPrimitive::fromFile(s.primitive_file);
  const TrialContext context = TrialContext::load(base, s.scenarios, s.domain, s.trial);
  // Every trial goes through the executor, so that under mpirun the worker ranks run them; a
  // worker rank serves rank 0's trials here and returns when rank 0 is done, without output.
  detail::TuneTrials trials(context, base, s.noise, s.samples);
  const std::unique_ptr<util::TrialExecutor> executor = util::makeTrialExecutor(
      s.threads, [&trials](const std::string& trial) { return trials.serve(trial); });
  if (!executor)
    return {};
  const util::ParameterSet tunables = base.tunables();
  if (tunables.empty())
    throw util::InputError(s.primitive_file + ": the primitive declares no tunable precision");
  if (s.optimizers.empty())
    throw util::InputError("no optimizer to tune with");
  // a generation's candidates are held at once: more than any population a CMA-ES is run
  // with is a typing error, not a run
  if (s.lambda < 1 || s.lambda > 10000)
    throw util::InputError("--lambda must be from 1 to 10000, got " + std::to_string(s.lambda));
  const std::string stem = fs::path(s.primitive_file).stem().string();
  TuneExperimentResult result;
  result.out = s.out.empty() ? "tune-" + stem : s.out;
  const std::string& out = result.out;
  result.tuned_file = s.in_place ? s.primitive_file : out + "/" + stem + ".tuned.yaml";
  checkOutputs(s, out, result.tuned_file);
  // The tuned file is the primitive's own text with new values in its `precision:` maps; a
  // file the writer cannot edit (a block-style map, say) is refused now, not after the run.
  (void)motion::tunedPrimitiveText(base, fs::path(result.tuned_file).parent_path().string());

  if (s.samples < 1 || s.noise < 0.0)
    throw util::InputError("--samples must be at least 1 and --noise at least 0");
  const bool noisy = s.noise > 0.0 || s.samples > 1;
  if (noisy)  // a level the sampler cannot arrange is found before any trial
    checkNoiseLevel(context, s.noise, s.samples, s.seed);
  TuningSettings ts = primitiveSettings(base, context);
  ts.lambda = s.lambda;
  ts.evaluations = s.evaluations;
  ts.restarts = s.restarts;
  ts.restarts_at_once = s.restarts_at_once;
  ts.seed = s.seed;
  ts.capping = s.capping;
  ts.threads = s.threads;
  ts.executor = executor.get();
  ts.scenarios = context.scenes.size() * static_cast<std::size_t>(s.samples);
  ts.noise_handling =
      s.noise_handling.value_or(noisy ? kDefaultNoiseHandling : NoiseHandling::None);
  ts.handling = s.handling;
  ts.objective = s.objective;
  ts.evaluation_key = trialInputsKey({s.planner, s.primitive_file, s.scenarios, s.domain, {}},
                                     s.trial, base, context);
  if (noisy) {
    // the shortest text that reads back as the same number: exact, and as the user wrote it
    char noise[32];
    const auto end = std::to_chars(noise, noise + sizeof noise, s.noise).ptr;
    ts.evaluation_key += ";noise " + std::string(noise, end) + ";samples " +
                         std::to_string(s.samples) + ";perturbation " +
                         std::to_string(kPerturbationVersion);
  }
  tell.started({base.action(), tunables.size(), context.scenes.size(), ts.grasp, out,
                result.tuned_file, ts.noise_handling, ts.objective});

  const SearchBox box = searchBox(tunables);
  // A run that cannot resume is refused before the expert's trials, which take a while.
  for (OptimizerKind kind : s.optimizers)
    if (resumes(s, kind, out)) {
      ts.optimizer = kind;
      ts.checkpoint = checkpointOf(out, kind);
      try {
        checkResumable(ts, box);
      } catch (const util::InputError& e) {
        const std::string hint = plannerHint(e.message());
        if (hint.empty())
          throw;
        throw util::InputError(e.where(), e.message() + hint);
      }
    }
  // The folder is made with the first checkpoint (tune() makes it): a run refused, failed or
  // killed before that leaves none behind, and nothing that a resume would refuse.

  result.expert_scenarios = trials.outcomes(*executor, nullptr, s.seed);
  std::vector<Measures> expert_runs;
  for (const ScenarioOutcome& o : result.expert_scenarios)
    expert_runs.push_back(o.measures);
  // on the exact scenes as meanMeasures gives it; with noise, on perturbed ones as candidates are
  const Measures expert_measures =
      noisy ? trials.noisyExpert(*executor, ts.scenarios, s.seed) : mean(expert_runs);
  const Contestant expert{"expert", gamma(expert_measures, ts.thresholds, ts.grasp),
                          objectiveValue(ts.objective, expert_measures, ts.thresholds, ts.grasp),
                          expert_measures};
  const ScenarioEvaluation evaluate = trials.evaluation(*executor);
  std::vector<OptimizerRun> runs;
  Eigen::VectorXd best_y = currentY(base);
  double best_objective = expert.objective;
  result.best = expert.measures;
  for (OptimizerKind kind : s.optimizers) {
    ts.optimizer = kind;
    ts.checkpoint = checkpointOf(out, kind);
    tell.optimizerStarted(kind);
    TuningResult r = tune(evaluate, box, ts, resumes(s, kind, out),
                          [&](const TuningProgress& p) { tell.progress(kind, p); });
    tell.optimizerDone(kind, r, trials.take());
    // each optimizer's log as soon as it is done: with both, CMA's while MC runs
    util::writeFileAtomically(out + "/log-" + optimizerName(kind) + ".csv",
                              logCsv(r, ts.objective));
    const BestCandidate& best = r.best();
    const double best_gamma = ts.objective == Objective::Gamma
                                  ? best.gamma
                                  : gamma(best.measures, ts.thresholds, ts.grasp, ts.constants);
    result.contestants.push_back(
        {contestantName(kind, s.lambda), best_gamma, best.gamma, best.measures});
    if (best.gamma < best_objective) {
      best_objective = best.gamma;
      best_y = best.y;
      result.best = best.measures;
    }
    runs.push_back({kind, std::move(r)});
  }
  result.contestants.push_back(expert);  // last, as in table 5.2

  // the tuned primitive: the best candidate over the optimizers (the expert if none is better)
  const motion::MotionPrimitive tuned = withPrecisions(base, best_y);
  result.tuned_scenarios = trials.outcomes(*executor, &best_y, s.seed);
  result.action = base.action();
  result.grasp = ts.grasp;
  result.precisions = tunedPrecisions(tunables, best_y);
  result.plots = curvePlots(runs, expert, s, base.action(), out);
  Files written;
  written.emplace_back(out + "/precisions.yaml", precisionsYaml(result.precisions));
  written.emplace_back(
      result.tuned_file,
      motion::tunedPrimitiveText(tuned, fs::path(result.tuned_file).parent_path().string()));
  written.insert(written.end(), result.plots.begin(), result.plots.end());
  result.objective = ts.objective;
  result.table = summaryTable(result.contestants, ts.grasp, ts.objective);
  result.means = meansLine(runs, s.lambda, ts.objective);
  written.emplace_back(
      out + "/summary.md",
      "# " + base.action() + ": " + std::to_string(context.scenes.size()) + " scenarios, " +
          std::to_string(s.evaluations) + " evaluations x " + std::to_string(s.restarts) +
          " restarts, " +
          (!s.trial.physics ? std::string("success from the trajectory alone")
                            : "physics version " + std::to_string(sim::physicsVersion(s.trial))) +
          changedAicoSettings(s.trial.aico) + noiseText(s, ts.noise_handling) +
          (ts.objective == Objective::Gamma
               ? ""
               : ", objective " + std::string(objectiveName(ts.objective))) +
          "\n\n" + result.table + result.means +
          scenarioTable(result.tuned_scenarios, result.expert_scenarios, ts.grasp));
  for (const TuneExtraOutput& extra : s.extra_outputs)
    written.emplace_back(out + "/" + extra.name, extra.contents(result));
  util::writeFilesAtomically(written);
  return result;
}

}  // namespace nidplan::tuning
