// Tuning speed. A scenario evaluation is one physics trial (sim::runTrial): the
// motion plan (AICO), its measures d, c, m, l, i, the Bullet execution, the observed states
// and, for a grasp, the grasp test g. This program measures, for each primitive on its six
// scenarios, where the time of an evaluation goes and how many evaluations a second one core
// and all cores give, for the expert precisions and for candidates drawn uniformly from the
// tuning box (what CMA-ES and Monte Carlo actually try). With --full it also times one whole
// tuning trial as thesis chapter V ran it: CMA(1+40), 2000 evaluations x 6 scenarios, for the
// grasp (the thesis: more than 12 hours on a laptop), with the reference motion layer and with
// the fast one (AICO's Gauss-Newton form on sphere-covered links), side by side in one run.
//
//   build/bench/tuning_throughput [--repeats N] [--threads N] [--full] [--out DIR]

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "bench_options.h"
#include "bench_output.h"
#include "bench_timing.h"
#include "nidplan/motion/motion_primitive.h"
#include "nidplan/tuning/primitive_tuning.h"
#include "nidplan/tuning/tuning_run.h"
#include "nidplan/util/random.h"
#include "nidplan/util/stopwatch.h"
#include "nidplan/util/thread_pool.h"

using namespace nidplan;

namespace {

struct Options {
  int repeats = 2;
  std::size_t threads = 0;
  bool full = false;
  std::string out = std::string(NIDPLAN_SOURCE_DIR) + "/bench/results";
};

// no times (a run without a grasp test has none of it): 0
double median(const std::vector<double>& v) {
  return v.empty() ? 0.0 : bench::median(v);
}

/// A candidate drawn uniformly in the primitive's tuning box (log10 space).
motion::MotionPrimitive randomCandidate(const motion::MotionPrimitive& base, util::Rng& rng) {
  const tuning::SearchBox box = tuning::searchBox(base.tunables());
  Eigen::VectorXd y(box.lower.size());
  for (Eigen::Index i = 0; i < y.size(); ++i)
    y[i] = rng.uniform(box.lower[i], box.upper[i]);
  return tuning::withPrecisions(base, y);
}

// The motion layers: the reference (AICO's sweeps on FCL's distances), and the fast one.
motion::AicoOptions fastLayer() {
  motion::AicoOptions a;
  a.gauss_newton = 1;
  a.proximity_spheres = 0.003;
  return a;
}

struct Row {
  std::string layer, primitive, candidates;
  std::size_t evaluations = 0;
  double plan_ms = 0, execution_ms = 0, grasp_ms = 0, total_ms = 0;  // medians
  double per_second_one = 0, per_second_all = 0;
  double success = 0;
};

Row measure(const std::string& layer, const motion::AicoOptions& aico, const std::string& name,
            bool random, const Options& o) {
  const std::string file = std::string(NIDPLAN_SOURCE_DIR) + "/primitives/" + name + ".yaml";
  const motion::MotionPrimitive base = motion::MotionPrimitive::fromFile(file);
  sim::TrialSettings trial;
  trial.aico = aico;
  const tuning::TrialContext context =
      tuning::TrialContext::load(base, base.scenarioFiles(), "", trial);
  const std::size_t n = context.scenes.size() * static_cast<std::size_t>(o.repeats);
  std::vector<motion::MotionPrimitive> candidates;
  util::Rng rng(7);
  for (std::size_t j = 0; j < n; ++j)
    candidates.push_back(random ? randomCandidate(base, rng) : base);

  Row row;
  row.layer = layer;
  row.primitive = name;
  row.candidates = random ? "uniform in the box" : "expert";
  row.evaluations = n;
  // one core: each phase's time
  std::vector<double> plan, execution, grasp, total;
  int successes = 0;
  util::Stopwatch one;
  for (std::size_t j = 0; j < n; ++j) {
    util::Stopwatch t;
    const sim::TrialResult r =
        tuning::runScenario(context, candidates[j], j % context.scenes.size(), 0.0, 0, j);
    total.push_back(1e3 * t.seconds());
    plan.push_back(1e3 * r.plan.seconds);
    execution.push_back(1e3 * r.execution_seconds);
    grasp.push_back(1e3 * r.grasp_seconds);
    successes += r.success ? 1 : 0;
  }
  row.per_second_one = static_cast<double>(n) / one.seconds();
  // all cores, the way tuning runs a generation
  util::ThreadPool pool(o.threads);
  util::Stopwatch all;
  pool.parallelFor(n, [&](std::size_t j) {
    tuning::runScenario(context, candidates[j], j % context.scenes.size(), 0.0, 0, j);
  });
  row.per_second_all = static_cast<double>(n) / all.seconds();
  row.plan_ms = median(plan);
  row.execution_ms = median(execution);
  row.grasp_ms = median(grasp);
  row.total_ms = median(total);
  row.success = static_cast<double>(successes) / static_cast<double>(n);
  return row;
}

struct FullTrial {
  double seconds = 0, best_gamma = 0, best_success = 0;
  std::size_t runs = 0;  // scenario runs made (12,000 without capping)
};

/// One tuning trial of the grasp as thesis chapter V: CMA(1+40), 2000 evaluations, 6 scenarios,
/// planned with `aico`, with or without adaptive capping.
FullTrial fullTrial(const Options& o, const motion::AicoOptions& aico, bool capping) {
  const std::string file = std::string(NIDPLAN_SOURCE_DIR) + "/primitives/grasp_cylinder.yaml";
  const motion::MotionPrimitive base = motion::MotionPrimitive::fromFile(file);
  sim::TrialSettings trial;
  trial.aico = aico;
  const tuning::TrialContext context =
      tuning::TrialContext::load(base, base.scenarioFiles(), "", trial);
  tuning::TuningSettings s = tuning::primitiveSettings(base, context);
  s.evaluations = 2000;
  s.restarts = 1;
  s.lambda = 40;
  s.threads = o.threads;
  s.capping = capping;
  const tuning::ScenarioEvaluation evaluate = tuning::scenarioEvaluation(context, base);
  const tuning::SearchBox box = tuning::searchBox(base.tunables());
  util::Stopwatch clock;
  const tuning::TuningResult r = tuning::tune(evaluate, box, s, false, [](const auto& p) {
    std::fprintf(stderr, "\r  full trial: %zu of %zu evaluations, best s %.2f   ", p.evaluations,
                 p.total_evaluations, p.best_success);
  });
  std::fprintf(stderr, "\n");
  return {clock.seconds(), r.best().gamma, r.best().measures.s, r.scenario_runs};
}

}  // namespace

int main(int argc, char** argv) {
  Options o;
  CLI::App app{"Tuning speed: where an evaluation's time goes, evaluations per second",
               "tuning_throughput"};
  app.add_option("--repeats", o.repeats, "evaluations per scenario timed in each row")
      ->capture_default_str()
      ->check(cli::kPositive);
  cli::addThreadsOption(&app, &o.threads, "threads of the all-cores rate (0: all cores)");
  app.add_flag("--full", o.full, "also time one whole tuning trial of the thesis (hours)");
  app.add_option("--out", o.out, "folder of tuning_throughput{.csv,.md}")->capture_default_str();
  if (const auto exit_code = bench::parseOptions(app, argc, argv))
    return *exit_code;
  const std::size_t cores = util::ThreadPool(o.threads).size();
  std::vector<Row> rows;
  const std::vector<std::pair<std::string, motion::AicoOptions>> layers = {
      {"reference", motion::AicoOptions()}, {"fast", fastLayer()}};
  for (const auto& [layer, aico] : layers)
    for (const char* p : {"grasp_cylinder", "place_cylinder", "homing"})
      for (bool random : {false, true}) {
        std::fprintf(stderr, "measuring %s, %s layer (%s)\n", p, layer.c_str(),
                     random ? "random candidates" : "expert");
        rows.push_back(measure(layer, aico, p, random, o));
      }

  std::string md =
      "| layer | primitive | candidates | scenario runs | plan [ms] | execution [ms] | grasp test "
      "[ms] | total [ms] | per s, 1 core | per s, " +
      std::to_string(cores) +
      " threads | success |\n|---|---|---|---|---|---|---|---|---|---|---|\n";
  std::string csv =
      "layer,primitive,candidates,scenario_runs,plan_ms,execution_ms,grasp_ms,total_ms,per_second_"
      "one,"
      "per_second_all,threads,success\n";
  char line[1024];
  for (const Row& r : rows) {
    std::snprintf(line, sizeof line,
                  "| %s | %s | %s | %zu | %.1f | %.1f | %.1f | %.1f | %.1f | %.1f | %.2f |\n",
                  r.layer.c_str(), r.primitive.c_str(), r.candidates.c_str(), r.evaluations,
                  r.plan_ms, r.execution_ms, r.grasp_ms, r.total_ms, r.per_second_one,
                  r.per_second_all, r.success);
    md += line;
    std::snprintf(line, sizeof line, "%s,%s,%s,%zu,%.3f,%.3f,%.3f,%.3f,%.3f,%.3f,%zu,%.4f\n",
                  r.layer.c_str(), r.primitive.c_str(), r.candidates.c_str(), r.evaluations,
                  r.plan_ms, r.execution_ms, r.grasp_ms, r.total_ms, r.per_second_one,
                  r.per_second_all, cores, r.success);
    csv += line;
  }
  md +=
      "\nTimes are medians of one scenario run (one scenario, one candidate) on one core; the "
      "rates count scenario runs.\n";
  if (o.full) {
    // The reference layer with adaptive capping (the default; the same search), then the fast
    // layer with every scenario run and with capping, one after the other in this run.
    struct Variant {
      std::string name;
      motion::AicoOptions aico;
      bool capping;
    };
    const std::vector<Variant> variants = {
        {"reference layer, adaptive capping (the default)", motion::AicoOptions(), true},
        {"fast layer (gauss_newton=1 proximity_spheres=0.003), every scenario run", fastLayer(),
         false},
        {"fast layer, adaptive capping", fastLayer(), true}};
    std::snprintf(line, sizeof line,
                  "\nOne full tuning trial (grasp, CMA(1+40), 2000 evaluations x 6 scenarios, "
                  "%zu threads; the thesis: more than 12 h):\n\n"
                  "| motion layer | scenario runs | wall time [s] | ratio | best gamma | its s |\n"
                  "|---|---|---|---|---|---|\n",
                  cores);
    md += line;
    double first = 0.0;
    for (const Variant& v : variants) {
      const FullTrial t = fullTrial(o, v.aico, v.capping);
      if (first == 0.0)
        first = t.seconds;
      std::snprintf(line, sizeof line, "| %s | %zu | %.0f | %.2f | %.3f | %.2f |\n", v.name.c_str(),
                    t.runs, t.seconds, first / t.seconds, t.best_gamma, t.best_success);
      md += line;
    }
  }
  std::printf("%s", md.c_str());
  return bench::writeResults("tuning_throughput", o.out,
                             {{"tuning_throughput.md", md}, {"tuning_throughput.csv", csv}})
             ? 0
             : 1;
}
