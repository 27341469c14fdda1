// nidplan tune PRIMITIVE --scenarios FILES...: the options of tuning::runTuneExperiment (thesis
// 4.4 and chapter V), its progress on stderr and table 5.2 on stdout; the report page
// (view::tuneReportPage) goes with the run's files unless --no-report.

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <utility>
#include <vector>

#include "commands.h"
#include "exit_codes.h"
#include "motion_settings.h"
#include "nidplan/tuning/tune_experiment.h"
#include "nidplan/util/stop_request.h"
#include "nidplan/util/stopwatch.h"
#include "nidplan/util/trial_executor.h"
#include "nidplan/view/tune_report.h"
#include "option_checks.h"

namespace nidplan::cli {

namespace {

struct TuneOptions {
  std::string primitive;
  std::vector<std::string> scenarios;
  std::string optimizer = "cma";
  std::size_t evaluations = 2000, restarts = 10, restarts_at_once = 1, threads = 0;
  int lambda = 40;
  std::uint64_t seed = 1;
  std::string out;
  std::string planner = "aico+ompl";  // as motion and run
  std::string domain;
  bool motion_only = false;
  bool resume = false;
  bool force = false;  // overwrite an earlier run's files in --out
  bool in_place = false;
  bool no_capping = false;
  double noise = 0.0;
  int samples = 1;
  std::string noise_handling;  // "": the default for the scenes (tuning::kDefaultNoiseHandling)
  std::vector<std::string> noise_settings;  // NAME=VALUE of tuning::NoiseHandlingSettings
  std::string objective = tuning::objectiveName(tuning::Objective::Gamma);
  bool no_report = false;
  MotionSettings motion;  // --aico, --ompl
};

std::string minutes(double seconds) {
  char buf[32];
  const long s = std::lround(std::max(seconds, 0.0));
  std::snprintf(buf, sizeof buf, "%ld:%02ld", s / 60, s % 60);
  return buf;
}

// The run's lines on stderr: what it does, its progress (on a terminal rewritten in place; into
// a log, as from nohup or a batch job, at most every 30 s and at the end of each restart), and
// what each optimizer's call did.
class ProgressLines : public tuning::TuneObserver {
 public:
  ProgressLines(const TuneOptions& o, bool motion_only)
      : o_(o), motion_only_(motion_only), tty_(::isatty(STDERR_FILENO) != 0) {}

  void started(const tuning::TuneExperimentPlan& p) override {
    handling_ = p.noise_handling;
    objective_ = tuning::objectiveName(p.objective);
    std::fprintf(stderr,
                 "nidplan tune %s: %zu precisions, %zu scenarios, %s (lambda %d), %zu evaluations "
                 "x %zu restarts; %s\n",
                 p.action.c_str(), p.precisions, p.scenarios, o_.optimizer.c_str(), o_.lambda,
                 o_.evaluations, o_.restarts,
                 motion_only_ ? "success from the trajectory alone (eq. 4.24)"
                 : p.grasp    ? "physics trials with the grasp test (eq. 4.23)"
                              : "physics trials (eq. 4.24)");
  }

  void optimizerStarted(tuning::OptimizerKind) override {
    clock_.restart();
    first_seen_ = 0;
    seen_ = false;
    last_line_ = -1e9;
  }

  void progress(tuning::OptimizerKind kind, const tuning::TuningProgress& p) override {
    const bool restart_done = p.evaluations >= o_.evaluations;
    if (!tty_ && !restart_done && clock_.seconds() - last_line_ < 30.0)
      return;
    last_line_ = clock_.seconds();
    // evaluations done in this call (a resumed run starts with some done already)
    const std::size_t now = p.done_evaluations;
    if (!seen_) {
      first_seen_ = now;
      seen_ = true;
    }
    // the first line of a call has no rate yet to estimate from
    const double done = static_cast<double>(now - first_seen_);
    const std::string left =
        done > 0 ? minutes(clock_.seconds() / done * static_cast<double>(total() - now)) : "?";
    std::fprintf(stderr,
                 "%s%s restart %zu/%zu  generation %zu  evaluations %zu/%zu  best %s %.4g  "
                 "best s %.2f  left %s%s",
                 tty_ ? "\r" : "", tuning::optimizerName(kind).c_str(), p.restart + 1, o_.restarts,
                 p.evaluations / static_cast<std::size_t>(o_.lambda), now, total(),
                 objective_.c_str(), p.best_gamma, p.best_success, left.c_str(),
                 tty_ ? "   " : "\n");
    if (!tty_)
      std::fflush(stderr);
  }

  void optimizerDone(tuning::OptimizerKind kind, const tuning::TuningResult& r,
                     const tuning::RunCounts& ends) override {
    if (tty_)
      std::fprintf(stderr, "\n");
    // what this call did, so that a resume is told from a run started over
    std::fprintf(stderr,
                 "%s: %zu of the run's %zu evaluations and %zu scenario runs in this call%s\n",
                 tuning::optimizerName(kind).c_str(), r.evaluations, total(), r.scenario_runs,
                 runsNote(r).c_str());
    // how those runs ended, most often first: what the search fought against
    std::vector<std::pair<std::size_t, std::string>> by_count;
    for (const auto& [end, count] : ends)
      by_count.emplace_back(count, end);
    std::stable_sort(by_count.begin(), by_count.end(),
                     [](const auto& a, const auto& b) { return a.first > b.first; });
    std::string line;
    for (const auto& [count, end] : by_count)
      line += (line.empty() ? "" : ", ") + std::to_string(count) + " " + end;
    if (!line.empty())
      std::fprintf(stderr, "%s: how this call's runs ended: %s\n",
                   tuning::optimizerName(kind).c_str(), line.c_str());
  }

 private:
  std::size_t total() const { return o_.evaluations * o_.restarts; }

  // What the scenario runs hold beyond one measurement of each candidate on all its scenes.
  std::string runsNote(const tuning::TuningResult& r) const {
    std::vector<std::string> parts;
    if (handling_ != tuning::NoiseHandling::None)
      parts.push_back(std::string("noise handling ") + tuning::noiseHandlingName(handling_) + ": " +
                      std::to_string(r.reevaluations) + " measurements again");
    if (!o_.no_capping && handling_ != tuning::NoiseHandling::UhCmaEs &&
        handling_ != tuning::NoiseHandling::Racing)
      parts.emplace_back("capping skipped the runs that could not change the search");
    std::string note;
    for (const std::string& p : parts)
      note += (note.empty() ? " (" : "; ") + p;
    return note.empty() ? note : note + ")";
  }

  const TuneOptions& o_;
  const bool motion_only_, tty_;
  tuning::NoiseHandling handling_ = tuning::NoiseHandling::None;
  std::string objective_ = "gamma";  // what the progress lines' "best" value is
  util::Stopwatch clock_;
  std::size_t first_seen_ = 0;
  bool seen_ = false;
  double last_line_ = -1e9;  // when the last progress line went to a log (not a terminal)
};

int run(const TuneOptions& o) {
  tuning::TuneExperimentSettings s;
  s.primitive_file = o.primitive;
  s.scenarios = o.scenarios;
  s.domain = o.domain;
  s.optimizers = tuning::optimizersFromName(o.optimizer);
  s.evaluations = o.evaluations;
  s.restarts = o.restarts;
  s.restarts_at_once = o.restarts_at_once;
  s.lambda = o.lambda;
  s.seed = o.seed;
  s.threads = o.threads;
  s.capping = !o.no_capping;
  s.noise = o.noise;
  s.samples = o.samples;
  if (!o.noise_handling.empty())
    s.noise_handling = tuning::noiseHandlingFromName(o.noise_handling);
  s.objective = tuning::objectiveFromName(o.objective);
  util::ParameterSet handling = s.handling.parameters();
  for (const std::string& assignment : o.noise_settings)
    handling.setFromString(assignment);
  s.planner = o.planner;
  s.trial = o.motion.trialSettings(o.planner, o.motion_only);
  s.out = o.out;
  s.in_place = o.in_place;
  s.resume = o.resume;
  s.force = o.force;
  if (!o.no_report)  // made from the finished run, written with its other files
    s.extra_outputs.push_back({"report.html", [&s](const tuning::TuneExperimentResult& r) {
                                 return view::tuneReportPage(s, r);
                               }});
  ProgressLines lines(o, o.motion_only);
  util::installStopHandlers();  // SIGINT, SIGTERM, SIGUSR1: stop at the next checkpoint
  const tuning::TuneExperimentResult r = tuning::runTuneExperiment(s, &lines);
  if (util::isClusterWorker())
    return kSolved;  // it ran rank 0's trials; rank 0 prints and writes (docs/cluster.md)
  std::printf("%s%s", r.table.c_str(), r.means.c_str());
  std::printf("wrote %s, and %s/{precisions.yaml,summary.md,gamma.svg,success.svg,log-*.csv%s}\n",
              r.tuned_file.c_str(), r.out.c_str(), o.no_report ? "" : ",report.html");
  return r.best.s >= 1.0 ? kSolved : kNotSolved;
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
  sub->add_option("--restarts-at-once", o->restarts_at_once,
                  "restarts run side by side (0: all), their trials in flight together: for more "
                  "threads or ranks than a generation keeps busy; the same results for any value")
      ->capture_default_str();
  sub->add_option("--lambda", o->lambda, "offspring per generation")
      ->capture_default_str()
      ->check(kPositive);
  addSeedOption(sub, &o->seed, "random seed");
  addThreadsOption(sub, &o->threads, "threads (0: all cores); the log is the same for any number");
  // OMPL alone would ignore the precisions being tuned (but for its IK goal).
  sub->add_option("--planner,--motion-planner", o->planner, "aico or aico+ompl")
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
  addNoiseLevelOption(sub, &o->noise,
                      "tune on perturbed copies of the scenarios (uniform noise on the objects' x "
                      "and y), the same for every candidate of a generation");
  sub->add_option("--samples", o->samples, "perturbed copies of each scenario a candidate runs on")
      ->capture_default_str()
      ->check(kPositive);
  std::string handlings;
  for (const tuning::NoiseHandlingInfo& h : tuning::noiseHandlings())
    handlings += std::string(handlings.empty() ? "" : "; ") + h.name + ": " + h.meaning;
  std::vector<std::string> names;
  for (const tuning::NoiseHandlingInfo& h : tuning::noiseHandlings())
    names.emplace_back(h.name);
  sub->add_option("--noise-handling", o->noise_handling,
                  std::string("how a noisy fitness is handled (default: ") +
                      tuning::noiseHandlingName(tuning::kDefaultNoiseHandling) +
                      " with --noise or --samples, else none): " + handlings)
      ->check(CLI::IsMember(names));
  std::string objectives;
  std::vector<std::string> objective_names;
  for (const tuning::ObjectiveInfo& j : tuning::objectives()) {
    objectives += std::string(objectives.empty() ? "" : "; ") + j.name + ": " + j.meaning;
    objective_names.emplace_back(j.name);
  }
  sub->add_option("--objective", o->objective, "what the search minimises: " + objectives)
      ->capture_default_str()
      ->check(CLI::IsMember(objective_names));
  sub->add_option("--noise-setting", o->noise_settings,
                  "a noise handling's setting, NAME=VALUE, e.g. max_measurements=4 (see "
                  "docs/tuning.md)");
  sub->add_flag("--no-report", o->no_report,
                "do not write OUT/report.html (the curves, the precisions, and each scenario's "
                "trial with the best and the expert's precisions, for a browser)");
  sub->add_flag("--in-place", o->in_place,
                "write the tuned precisions into PRIMITIVE itself (atomically), not "
                "OUT/PRIMITIVE.tuned.yaml");
  return {sub, [o]() { return run(*o); }};
}

}  // namespace nidplan::cli
