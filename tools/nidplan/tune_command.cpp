// nidplan tune PRIMITIVE --scenarios FILES...: tune a primitive's precisions (thesis 4.4). A
// scenario run is a physics trial (sim::runTrial): the motion's measures d, c, m, l, i, the
// grasp test g for a grasping action, and success s, which also needs the desired outcome
// observed and nothing disturbed. --motion-only measures the trajectory alone (eq. 4.24).

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <vector>

#include "commands.h"
#include "exit_codes.h"
#include "motion_settings.h"
#include "nidplan/motion/motion_planner.h"
#include "nidplan/motion/primitive_writer.h"
#include "nidplan/sim/physics_world.h"
#include "nidplan/tuning/primitive_tuning.h"
#include "nidplan/tuning/tuning_run.h"
#include "nidplan/util/atomic_file.h"
#include "nidplan/util/error.h"
#include "nidplan/util/stopwatch.h"
#include "nidplan/util/svg_plot.h"
#include "option_checks.h"
#include "trial_inputs_key.h"

namespace nidplan::cli {

namespace {

namespace fs = std::filesystem;

struct TuneOptions {
  std::string primitive;
  std::vector<std::string> scenarios;
  std::string optimizer = "cma";
  std::size_t evaluations = 2000, restarts = 10, threads = 0;
  int lambda = 40;
  std::uint64_t seed = 1;
  std::string out;
  std::string planner = "aico";
  std::string domain;
  bool motion_only = false;
  bool resume = false;
  bool force = false;  // overwrite an earlier run's files in --out
  bool in_place = false;
  bool no_capping = false;
  MotionSettings motion;  // --aico, --ompl
};

std::string precisionsYaml(const util::ParameterSet& tunables, const Eigen::VectorXd& y) {
  std::string out = "# tuned precisions (alpha), for nidplan motion --precisions\n";
  char line[160];
  for (std::size_t i = 0; i < tunables.size(); ++i) {
    std::snprintf(line, sizeof line, "%s: %.17g\n", tunables[i].name.c_str(),
                  std::pow(10.0, y[static_cast<Eigen::Index>(i)]));
    out += line;
  }
  return out;
}

std::string minutes(double seconds) {
  char buf[32];
  const long s = std::lround(std::max(seconds, 0.0));
  std::snprintf(buf, sizeof buf, "%ld:%02ld", s / 60, s % 60);
  return buf;
}

// One contestant of thesis table 5.2: its gamma and mean measures.
struct Contestant {
  std::string name;
  double gamma = 0.0;
  tuning::Measures measures;
};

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

std::string summaryTable(const std::vector<Contestant>& rows, bool grasp) {
  std::string out = std::string("| | gamma | s | d [m] | c | m | l [rad] | i |") +
                    (grasp ? " g |\n|---|---|---|---|---|---|---|---|---|\n"
                           : "\n|---|---|---|---|---|---|---|---|\n");
  char line[256];
  for (const Contestant& c : rows) {
    const tuning::Measures& b = c.measures;
    std::snprintf(line, sizeof line, "| %s | %.4g | %.2f | %.4f | %.3f | %.3f | %.3f | %.1f |",
                  c.name.c_str(), c.gamma, b.s, b.d, b.c, b.m, b.l, b.i);
    out += line;
    if (grasp) {
      std::snprintf(line, sizeof line, " %.0f |", b.g);
      out += line;
    }
    out += "\n";
  }
  return out;
}

int run(const TuneOptions& o) {
  const motion::MotionPrimitive base = motion::MotionPrimitive::fromFile(o.primitive);
  const sim::TrialSettings trial = o.motion.trialSettings(o.planner, o.motion_only);
  const tuning::TrialContext context =
      tuning::TrialContext::load(base, o.scenarios, o.domain, trial);
  const util::ParameterSet tunables = base.tunables();
  if (tunables.empty())
    throw util::InputError(o.primitive + ": the primitive declares no tunable precision");
  std::vector<std::string> optimizers;
  if (o.optimizer == "cma" || o.optimizer == "mc")
    optimizers = {o.optimizer};
  else if (o.optimizer == "both")
    optimizers = {"cma", "mc"};
  else
    throw util::InputError("--optimizer is cma, mc or both, got '" + o.optimizer + "'");
  // a generation's candidates are held at once: more than any population a CMA-ES is run
  // with is a typing error, not a run
  if (o.lambda < 1 || o.lambda > 10000)
    throw util::InputError("--lambda must be from 1 to 10000, got " + std::to_string(o.lambda));
  const std::string out = o.out.empty() ? "tune-" + fs::path(o.primitive).stem().string() : o.out;
  const std::string tuned_file =
      o.in_place ? o.primitive : out + "/" + fs::path(o.primitive).stem().string() + ".tuned.yaml";
  // Every file the run writes, checked before its trials. The checkpoints go as the run goes,
  // each optimizer's log when it is done, the rest together at the end (writeFilesAtomically).
  std::vector<std::string> outputs = {out + "/precisions.yaml", tuned_file, out + "/gamma.svg",
                                      out + "/success.svg", out + "/summary.md"};
  for (const std::string& name : optimizers) {
    outputs.push_back(out + "/log-" + name + ".csv");
    outputs.push_back(out + "/checkpoint-" + name + ".json");
  }
  for (const std::string& f : outputs)
    util::checkWritable(f, !(o.in_place && f == tuned_file));  // out/ is made with a checkpoint
  // An earlier run's results are not overwritten unless asked: --resume continues it, --force
  // replaces it.
  if (!o.resume && !o.force)
    for (const std::string& f : outputs)
      if (f != tuned_file && fs::exists(f))
        throw util::InputError(out + " holds an earlier run (" + fs::path(f).filename().string() +
                               "): --resume continues it, --force overwrites it");
  // The tuned file is the primitive's own text with new values in its `precision:` maps; a
  // file the writer cannot edit (a block-style map, say) is refused now, not after the run.
  (void)motion::tunedPrimitiveText(base, fs::path(tuned_file).parent_path().string());

  tuning::TuningSettings s = tuning::primitiveSettings(base, context);
  s.lambda = o.lambda;
  s.evaluations = o.evaluations;
  s.restarts = o.restarts;
  s.seed = o.seed;
  s.capping = !o.no_capping;
  s.threads = o.threads;
  s.evaluation_key =
      trialInputsKey({o.planner, o.primitive, o.scenarios, o.domain, {}}, trial, base, context);
  std::fprintf(stderr,
               "nidplan tune %s: %zu precisions, %zu scenarios, %s (lambda %d), %zu evaluations x "
               "%zu restarts; %s\n",
               base.action().c_str(), tunables.size(), context.scenes.size(), o.optimizer.c_str(),
               o.lambda, o.evaluations, o.restarts,
               o.motion_only ? "success from the trajectory alone (eq. 4.24)"
               : s.grasp     ? "physics trials with the grasp test (eq. 4.23)"
                             : "physics trials (eq. 4.24)");

  const tuning::SearchBox box = tuning::searchBox(tunables);
  // A run that cannot resume is refused before the expert's trials, which take a while: every
  // checkpoint it would resume (with `both`, MC's only once it has begun).
  if (o.resume)
    for (const std::string& name : optimizers) {
      s.optimizer = name == "mc" ? tuning::OptimizerKind::MonteCarlo : tuning::OptimizerKind::Cma;
      s.checkpoint = out + "/checkpoint-" + name + ".json";
      if (name == optimizers.front() || fs::exists(s.checkpoint))
        tuning::checkResumable(s, box);
    }
  // The folder is made with the first checkpoint (tune() makes it): a run refused, failed or
  // killed before that leaves none behind, and nothing that --resume would refuse.

  // the expert: the primitive's own precisions
  std::vector<Contestant> rows;
  {
    const tuning::Measures expert = tuning::meanMeasures(context, base, o.seed, o.threads);
    rows.push_back({"expert", tuning::gamma(expert, s.thresholds, s.grasp), expert});
  }
  const tuning::ScenarioEvaluation evaluate = tuning::scenarioEvaluation(context, base);
  const bool tty = ::isatty(STDERR_FILENO) != 0;
  const std::size_t total = o.evaluations * o.restarts;
  std::vector<std::pair<std::string, tuning::TuningResult>> results;
  std::vector<std::pair<std::string, std::string>> written;  // (file, contents), at the end
  Eigen::VectorXd best_y = tuning::currentY(base);
  double best_gamma = rows.front().gamma;
  tuning::Measures best_measures = rows.front().measures;
  for (const std::string& name : optimizers) {
    s.optimizer = name == "mc" ? tuning::OptimizerKind::MonteCarlo : tuning::OptimizerKind::Cma;
    s.checkpoint = out + "/checkpoint-" + name + ".json";
    util::Stopwatch clock;
    std::size_t first_seen = 0;
    bool started = false;
    double last_line = -1e9;  // when the last progress line went to a log (not a terminal)
    auto progress = [&](const tuning::TuningProgress& p) {
      // On a terminal the line is rewritten in place; into a log (nohup, a batch job) a line
      // goes at most every 30 s and at the end of each restart.
      const bool restart_done = p.evaluations >= o.evaluations;
      if (!tty && !restart_done && clock.seconds() - last_line < 30.0)
        return;
      last_line = clock.seconds();
      // evaluations done in this call (a resumed run starts with some done already)
      const std::size_t now = p.restart * o.evaluations + p.evaluations;
      if (!started) {
        first_seen = now;
        started = true;
      }
      // the first line of a call has no rate yet to estimate from
      const double done = static_cast<double>(now - first_seen);
      const std::string left =
          done > 0 ? minutes(clock.seconds() / done * static_cast<double>(total - now)) : "?";
      std::fprintf(stderr,
                   "%s%s restart %zu/%zu  generation %zu  evaluations %zu/%zu  best gamma %.4g  "
                   "best s %.2f  left %s%s",
                   tty ? "\r" : "", name.c_str(), p.restart + 1, o.restarts,
                   p.evaluations / static_cast<std::size_t>(o.lambda), now, total, p.best_gamma,
                   p.best_success, left.c_str(), tty ? "   " : "\n");
      if (!tty)
        std::fflush(stderr);
    };
    // --resume: continue this optimizer's run if it has begun (with `both`, MC may not have)
    const bool resume = o.resume && (name == optimizers.front() || fs::exists(s.checkpoint));
    tuning::TuningResult r = tuning::tune(evaluate, box, s, resume, progress);
    if (tty)
      std::fprintf(stderr, "\n");
    // what this call did, so that a resume is told from a run started over
    std::fprintf(stderr,
                 "%s: %zu of the run's %zu evaluations and %zu scenario runs in this call%s\n",
                 name.c_str(), r.evaluations, total, r.scenario_runs,
                 s.capping ? " (capping skipped the runs that could not change the search)" : "");
    // each optimizer's log as soon as it is done: with `both`, CMA's while MC runs
    util::writeFileAtomically(out + "/log-" + name + ".csv", tuning::logCsv(r));
    const tuning::BestCandidate& best = r.best();
    rows.push_back({name == "mc" ? "MC" : "CMA(1+" + std::to_string(o.lambda) + ")", best.gamma,
                    best.measures});
    if (best.gamma < best_gamma) {
      best_gamma = best.gamma;
      best_y = best.y;
      best_measures = best.measures;
    }
    results.emplace_back(name, std::move(r));
  }

  // the tuned primitive: the best candidate over the optimizers (the expert if none is better)
  const motion::MotionPrimitive tuned = tuning::withPrecisions(base, best_y);
  written.emplace_back(out + "/precisions.yaml", precisionsYaml(tunables, best_y));
  written.emplace_back(
      tuned_file, motion::tunedPrimitiveText(tuned, fs::path(tuned_file).parent_path().string()));

  // the curves of thesis figure 5.2, and table 5.2
  std::vector<util::PlotSeries> gamma_plot, success_plot;
  double last = 1.0;
  // the table gives each search's best restart; the thesis's tables give the mean over them
  std::string means;
  for (const auto& [name, r] : results) {
    const tuning::TuningCurve c = tuning::meanCurve(r);
    gamma_plot.push_back({name, c.evaluations, c.gamma, false});
    success_plot.push_back({name, c.evaluations, c.success, false});
    if (!c.evaluations.empty()) {
      last = std::max(last, c.evaluations.back());
      char text[96];
      std::snprintf(text, sizeof text, "%s%s %.3f (s %.2f)", means.empty() ? "" : ", ",
                    name == "mc" ? "MC" : ("CMA(1+" + std::to_string(o.lambda) + ")").c_str(),
                    c.gamma.back(), c.success.back());
      means += text;
    }
  }
  means =
      "\nMeans over the restarts of each one's best, as the thesis's tables give them: " + means +
      ".\n";
  gamma_plot.push_back({"expert", {1.0, last}, {rows.front().gamma, rows.front().gamma}, true});
  success_plot.push_back(
      {"expert", {1.0, last}, {rows.front().measures.s, rows.front().measures.s}, true});
  util::PlotOptions po;
  po.x_label = "evaluations";
  po.title = base.action() + ": best gamma (mean of " + std::to_string(o.restarts) + " restarts)";
  po.y_label = "gamma";
  po.log_y = true;
  written.emplace_back(out + "/gamma.svg", util::renderLinePlot(gamma_plot, po));
  po.title = base.action() + ": success rate of the best candidate";
  po.y_label = "success rate";
  po.log_y = false;
  written.emplace_back(out + "/success.svg", util::renderLinePlot(success_plot, po));
  std::rotate(rows.begin(), rows.begin() + 1, rows.end());  // the expert last, as table 5.2
  const std::string table = summaryTable(rows, s.grasp);
  written.emplace_back(
      out + "/summary.md",
      "# " + base.action() + ": " + std::to_string(context.scenes.size()) + " scenarios, " +
          std::to_string(o.evaluations) + " evaluations x " + std::to_string(o.restarts) +
          " restarts, " +
          (o.motion_only ? std::string("success from the trajectory alone")
                         : "physics version " + std::to_string(sim::kPhysicsVersion)) +
          changedAicoSettings(trial.aico) + "\n\n" + table + means);
  util::writeFilesAtomically(written);
  std::printf("%s%s", table.c_str(), means.c_str());
  std::printf("wrote %s, and %s/{precisions.yaml,summary.md,gamma.svg,success.svg,log-*.csv}\n",
              tuned_file.c_str(), out.c_str());
  return best_measures.s >= 1.0 ? kSolved : kNotSolved;
}

}  // namespace

Subcommand addTuneCommand(CLI::App& app) {
  auto o = std::make_shared<TuneOptions>();
  CLI::App* sub = app.add_subcommand(
      "tune", "Tune a motion primitive's precisions (elitist CMA-ES or Monte Carlo)");
  sub->add_option("PRIMITIVE", o->primitive, "primitive file (YAML)")->required();
  sub->add_option("--scenarios", o->scenarios, "scenario files, or folders of them")->required();
  sub->add_option("--optimizer", o->optimizer,
                  "cma (elitist (1+lambda)-CMA-ES), mc (Monte Carlo) or both (thesis table 5.2)")
      ->capture_default_str();
  sub->add_option("--evaluations", o->evaluations, "evaluations per restart")
      ->capture_default_str()
      ->check(kPositive);
  sub->add_option("--restarts", o->restarts, "independent restarts")
      ->capture_default_str()
      ->check(kPositive);
  sub->add_option("--lambda", o->lambda, "offspring per generation")
      ->capture_default_str()
      ->check(kPositive);
  addSeedOption(sub, &o->seed, "random seed");
  addThreadsOption(sub, &o->threads, "threads (0: all cores); the log is the same for any number");
  // OMPL alone would ignore the precisions being tuned (but for its IK goal).
  sub->add_option("--planner", o->planner, "aico or aico+ompl")
      ->check(CLI::IsMember({"aico", "aico+ompl"}))
      ->capture_default_str();
  o->motion.addTo(sub);
  sub->add_option("--out", o->out, "output folder (default tune-PRIMITIVE)");
  sub->add_option("--domain", o->domain,
                  "domain folder of the action's rule (default: the primitive's domain:)");
  sub->add_flag("--motion-only", o->motion_only,
                "success from the trajectory's measures alone: no physics, no grasp test");
  sub->add_flag("--resume", o->resume,
                "continue an interrupted run from OUT/checkpoint-OPTIMIZER.json");
  sub->add_flag("--force", o->force, "overwrite an earlier run's files in OUT");
  sub->add_flag(
      "--no-capping", o->no_capping,
      "run every candidate on every scenario (the same search and result, more runs; "
      "capping skips a candidate's last scenarios once it cannot beat the parent or best)");
  sub->add_flag("--in-place", o->in_place,
                "write the tuned precisions into PRIMITIVE itself (atomically), not "
                "OUT/PRIMITIVE.tuned.yaml");
  return {sub, [o]() { return run(*o); }};
}

}  // namespace nidplan::cli
