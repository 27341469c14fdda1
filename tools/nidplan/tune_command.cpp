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

#include "commands.h"
#include "exit_codes.h"
#include "nidplan/motion/motion_planner.h"
#include "nidplan/tuning/primitive_trials.h"
#include "nidplan/tuning/tuning_run.h"
#include "nidplan/util/atomic_file.h"
#include "nidplan/util/error.h"
#include "nidplan/util/svg_plot.h"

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
};

std::string precisionsYaml(const std::vector<motion::TunableParameter>& tunables,
                           const Eigen::VectorXd& y) {
  std::string out = "# tuned precisions (alpha), for nidplan motion --precisions\n";
  char line[160];
  for (std::size_t i = 0; i < tunables.size(); ++i) {
    std::snprintf(line, sizeof line, "%s: %.17g\n", tunables[i].name.c_str(),
                  std::pow(10.0, y[static_cast<Eigen::Index>(i)]));
    out += line;
  }
  return out;
}

int run(const TuneOptions& o) {
  const motion::MotionPrimitive base = motion::MotionPrimitive::fromFile(o.primitive);
  sim::TrialSettings trial;
  trial.planner = motion::plannerChoiceFromName(o.planner);
  trial.physics = !o.motion_only;
  const tuning::TrialContext context =
      tuning::TrialContext::load(base, o.scenarios, o.domain, trial);
  const std::vector<motion::TunableParameter> tunables = base.tunables();
  if (tunables.empty())
    throw util::InputError(o.primitive + ": the primitive declares no tunable precision");
  if (o.lambda < 1)
    throw util::InputError("--lambda must be at least 1");

  tuning::SearchBox box{Eigen::VectorXd(tunables.size()), Eigen::VectorXd(tunables.size())};
  for (std::size_t i = 0; i < tunables.size(); ++i) {
    box.lower[static_cast<Eigen::Index>(i)] = std::log10(tunables[i].min);
    box.upper[static_cast<Eigen::Index>(i)] = std::log10(tunables[i].max);
  }
  tuning::TuningSettings s;
  s.optimizer =
      o.optimizer == "mc" ? tuning::OptimizerKind::MonteCarlo : tuning::OptimizerKind::Cma;
  if (o.optimizer != "mc" && o.optimizer != "cma")
    throw util::InputError("--optimizer is cma or mc");
  s.lambda = o.lambda;
  s.evaluations = o.evaluations;
  s.restarts = o.restarts;
  s.seed = o.seed;
  s.threads = o.threads;
  s.scenarios = context.scenes.size();
  s.grasp = tuning::hasGraspTest(base, context);  // eq. 4.23 with f7(g), else 4.24
  s.thresholds = tuning::thresholdsOf(base, context.scenes.front(), trial);
  const std::string out = o.out.empty() ? "tune-" + fs::path(o.primitive).stem().string() : o.out;
  fs::create_directories(out);
  s.checkpoint = out + "/checkpoint.json";

  auto runOne = [&](const motion::MotionPrimitive& p, std::size_t k, std::uint64_t seed) {
    return tuning::measuresOf(tuning::runScenario(context, p, k, 0.0, 0, seed));
  };
  const tuning::ScenarioEvaluation evaluate = [&](const Eigen::VectorXd& y, std::size_t k,
                                                  std::uint64_t seed) {
    motion::MotionPrimitive p = base;
    for (std::size_t i = 0; i < tunables.size(); ++i)
      p.setPrecision(tunables[i].name, std::clamp(std::pow(10.0, y[static_cast<Eigen::Index>(i)]),
                                                  tunables[i].min, tunables[i].max));
    return runOne(p, k, seed);
  };

  std::fprintf(stderr,
               "nidplan tune %s: %zu precisions, %zu scenarios, %s (lambda %d), %zu evaluations x "
               "%zu restarts; %s\n",
               base.action().c_str(), tunables.size(), context.scenes.size(), o.optimizer.c_str(),
               o.lambda, o.evaluations, o.restarts,
               o.motion_only ? "success from the trajectory alone (eq. 4.24)"
               : s.grasp     ? "physics trials with the grasp test (eq. 4.23)"
                             : "physics trials (eq. 4.24)");
  // the expert: the primitive's own precisions
  std::vector<tuning::Measures> expert_runs;
  for (std::size_t k = 0; k < context.scenes.size(); ++k)
    expert_runs.push_back(runOne(base, k, o.seed));
  const tuning::Measures expert = tuning::mean(expert_runs);
  const double expert_gamma = tuning::gamma(expert, s.thresholds, s.grasp);

  const bool tty = ::isatty(STDERR_FILENO) != 0;
  auto progress = [&](const tuning::TuningProgress& p) {
    if (tty)
      std::fprintf(
          stderr, "\rrestart %zu/%zu  evaluations %5zu/%zu  best gamma %10.4f  best s %.2f   ",
          p.restart + 1, o.restarts, p.evaluations, o.evaluations, p.best_gamma, p.best_success);
  };
  const tuning::TuningResult r = tuning::tune(evaluate, box, s, o.resume, progress);
  if (tty)
    std::fprintf(stderr, "\n");

  // outputs: log, tuned precisions, plots (mean over restarts of the best so far), summary
  util::writeFileAtomically(out + "/log.csv", tuning::logCsv(r));
  const tuning::BestCandidate& best = r.best();
  util::writeFileAtomically(out + "/precisions.yaml", precisionsYaml(tunables, best.y));
  std::map<std::size_t, std::pair<double, double>> curve;  // evaluation -> sums of (gamma, s)
  std::map<std::size_t, int> count;
  for (const tuning::LogRow& row : r.log) {
    curve[row.evaluation].first += row.best_gamma;
    curve[row.evaluation].second += row.best_success;
    ++count[row.evaluation];
  }
  util::PlotSeries g{o.optimizer, {}, {}, false}, sr{o.optimizer, {}, {}, false};
  for (const auto& [e, v] : curve) {
    g.x.push_back(static_cast<double>(e));
    g.y.push_back(v.first / count[e]);
    sr.x.push_back(static_cast<double>(e));
    sr.y.push_back(v.second / count[e]);
  }
  const double last = g.x.empty() ? 1.0 : g.x.back();
  util::PlotOptions po;
  po.x_label = "evaluations";
  po.title = base.action() + ": gamma (mean of " + std::to_string(r.restarts.size()) + " restarts)";
  po.y_label = "gamma";
  po.log_y = true;
  util::writeFileAtomically(
      out + "/gamma.svg",
      util::renderLinePlot({g, {"expert", {1.0, last}, {expert_gamma, expert_gamma}, true}}, po));
  po.title = base.action() + ": success rate";
  po.y_label = "success rate";
  po.log_y = false;
  util::writeFileAtomically(
      out + "/success.svg",
      util::renderLinePlot({sr, {"expert", {1.0, last}, {expert.s, expert.s}, true}}, po));
  std::printf("%-10s %10s %8s %8s %8s %8s %8s %8s\n", "", "gamma", "s", "d", "c", "m", "l", "i");
  auto row = [](const char* name, double gm, const tuning::Measures& b) {
    std::printf("%-10s %10.4f %8.2f %8.4f %8.4f %8.4f %8.3f %8.1f\n", name, gm, b.s, b.d, b.c, b.m,
                b.l, b.i);
  };
  row(o.optimizer == "mc" ? "mc" : "cma", best.gamma, best.measures);
  row("expert", expert_gamma, expert);
  std::printf("wrote %s/{log.csv,precisions.yaml,gamma.svg,success.svg,checkpoint.json}\n",
              out.c_str());
  return best.measures.s >= 1.0 ? kSolved : kNotSolved;
}

}  // namespace

Subcommand addTuneCommand(CLI::App& app) {
  auto o = std::make_shared<TuneOptions>();
  CLI::App* sub = app.add_subcommand(
      "tune", "Tune a motion primitive's precisions (elitist CMA-ES or Monte Carlo)");
  sub->add_option("PRIMITIVE", o->primitive, "primitive file (YAML)")->required();
  sub->add_option("--scenarios", o->scenarios, "scenario files, or folders of them")->required();
  sub->add_option("--optimizer", o->optimizer,
                  "cma (elitist (1+lambda)-CMA-ES) or mc (Monte Carlo)")
      ->capture_default_str();
  sub->add_option("--evaluations", o->evaluations, "evaluations per restart")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  sub->add_option("--restarts", o->restarts, "independent restarts")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  sub->add_option("--lambda", o->lambda, "offspring per generation")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  sub->add_option("--seed", o->seed, "random seed")->capture_default_str();
  sub->add_option("--threads", o->threads,
                  "threads (0: all cores); the log is the same for any number")
      ->capture_default_str();
  sub->add_option("--planner", o->planner, "aico or aico+ompl")->capture_default_str();
  sub->add_option("--out", o->out, "output folder (default tune-PRIMITIVE)");
  sub->add_option("--domain", o->domain,
                  "domain folder of the action's rule (default: the primitive's domain:)");
  sub->add_flag("--motion-only", o->motion_only,
                "success from the trajectory's measures alone: no physics, no grasp test");
  sub->add_flag("--resume", o->resume, "continue an interrupted run from OUT/checkpoint.json");
  return {sub, [o]() { return run(*o); }};
}

}  // namespace nidplan::cli
