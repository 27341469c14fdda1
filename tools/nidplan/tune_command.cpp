// nidplan tune PRIMITIVE --scenarios FILES...: tune a primitive's precisions (thesis 4.4).
//
// Until the physics module lands, a scenario run is measured by the motion layer alone: d, c, m,
// l, i and success s from the trajectory; the grasp test g is not run, so gamma is eq. 4.24
// (without f7) for every primitive, grasping included, and the command says so.

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>

#include "commands.h"
#include "exit_codes.h"
#include "nidplan/motion/motion_planner.h"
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
  bool resume = false;
};

std::vector<std::string> expandScenarios(const std::vector<std::string>& paths) {
  std::vector<std::string> out;
  for (const std::string& p : paths) {
    if (fs::is_directory(p)) {
      std::vector<std::string> in;
      for (const auto& e : fs::directory_iterator(p))
        if (e.path().extension() == ".yaml")
          in.push_back(e.path().string());
      std::sort(in.begin(), in.end());
      out.insert(out.end(), in.begin(), in.end());
    } else {
      out.push_back(p);
    }
  }
  if (out.empty())
    throw util::InputError("--scenarios names no scenario file");
  return out;
}

tuning::Measures measure(const motion::MotionPlan& plan) {
  const motion::TrajectoryMeasures& m = plan.measures;
  tuning::Measures b;
  b.d = m.d;
  b.c = m.c;
  b.m = m.m;
  b.l = m.l;
  b.i = m.i;
  b.s = m.s ? 1.0 : 0.0;
  return b;
}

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
  std::vector<motion::Scene> scenes;
  for (const std::string& f : expandScenarios(o.scenarios))
    scenes.push_back(motion::Scene::fromFile(f));
  const std::vector<motion::TunableParameter> tunables = base.tunables();
  if (tunables.empty())
    throw util::InputError(o.primitive + ": the primitive declares no tunable precision");
  const motion::PlannerChoice choice = motion::plannerChoiceFromName(o.planner);
  if (o.lambda < 1)
    throw util::InputError("--lambda must be at least 1");

  tuning::SearchBox box{Eigen::VectorXd(tunables.size()), Eigen::VectorXd(tunables.size())};
  for (std::size_t i = 0; i < tunables.size(); ++i) {
    box.lower[static_cast<Eigen::Index>(i)] = std::log10(tunables[i].min);
    box.upper[static_cast<Eigen::Index>(i)] = std::log10(tunables[i].max);
  }
  const motion::PrimitiveInstance first =
      base.instantiate(scenes[0], base.defaultBindings(scenes[0]));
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
  s.scenarios = scenes.size();
  s.grasp = false;  // no grasp test without the physics module: eq. 4.24
  s.thresholds.d = first.measures.max_distance;
  s.thresholds.c = first.measures.max_collision;
  s.thresholds.m = first.measures.max_limits;
  s.thresholds.i = first.measures.max_iterations;
  const std::string out = o.out.empty() ? "tune-" + fs::path(o.primitive).stem().string() : o.out;
  fs::create_directories(out);
  s.checkpoint = out + "/checkpoint.json";

  auto runOne = [&](const motion::MotionPrimitive& p, std::size_t k, std::uint64_t seed) {
    motion::OmplOptions ompl;
    ompl.seed = seed;
    return measure(
        motion::planPrimitive(p, scenes[k], p.defaultBindings(scenes[k]), choice, {}, ompl));
  };
  const tuning::ScenarioEvaluation evaluate = [&](const Eigen::VectorXd& y, std::size_t k,
                                                  std::uint64_t seed) {
    motion::MotionPrimitive p = base;
    for (std::size_t i = 0; i < tunables.size(); ++i)
      p.setPrecision(tunables[i].name, std::clamp(std::pow(10.0, y[static_cast<Eigen::Index>(i)]),
                                                  tunables[i].min, tunables[i].max));
    return runOne(p, k, seed);
  };

  std::fprintf(
      stderr,
      "nidplan tune %s: %zu precisions, %zu scenarios, %s (lambda %d), %zu evaluations x %zu "
      "restarts\n"
      "note: without the physics module the grasp test g is not run: gamma is eq. 4.24 and success "
      "uses the trajectory's measures only\n",
      base.action().c_str(), tunables.size(), scenes.size(), o.optimizer.c_str(), o.lambda,
      o.evaluations, o.restarts);
  // the expert: the primitive's own precisions
  std::vector<tuning::Measures> expert_runs;
  for (std::size_t k = 0; k < scenes.size(); ++k)
    expert_runs.push_back(runOne(base, k, o.seed));
  const tuning::Measures expert = tuning::mean(expert_runs);
  const double expert_gamma = tuning::gamma(expert, s.thresholds, false);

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
  sub->add_flag("--resume", o->resume, "continue an interrupted run from OUT/checkpoint.json");
  return {sub, [o]() { return run(*o); }};
}

}  // namespace nidplan::cli
