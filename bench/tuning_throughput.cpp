// Tuning speed. A scenario evaluation is one physics trial (sim::runTrial): the
// motion plan (AICO), its measures d, c, m, l, i, the Bullet execution, the observed states
// and, for a grasp, the grasp test g. This program measures, for each primitive on its six
// scenarios, where the time of an evaluation goes and how many evaluations a second one core
// and all cores give, for the expert precisions and for candidates drawn uniformly from the
// tuning box (what CMA-ES and Monte Carlo actually try). With --full it also times one whole
// tuning trial as thesis chapter V ran it: CMA(1+40), 2000 evaluations x 6 scenarios, for the
// grasp (the thesis: more than 12 hours on a laptop), with the reference motion layer and with
// the fast one (AICO's Gauss-Newton form on sphere-covered links) and the fast one with physics
// version 3, side by side in one run (--capping-only: the trials with adaptive capping alone).
// Last, the physics alone: each scenario's plan judged by the full run, by early stopping and
// by the full run with one settling step more (the noise floor), in turn (--physics-only: that
// table alone).
//
//   build/bench/tuning_throughput [--repeats N] [--threads N]
//                                 [--full [--capping-only] [--without-reference]]
//                                 [--physics-only] [--out DIR]

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <string>
#include <vector>

#include "bench_options.h"
#include "bench_output.h"
#include "bench_timing.h"
#include "nidplan/motion/motion_primitive.h"
#include "nidplan/motion/motion_report.h"
#include "nidplan/sim/primitive_trial.h"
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
  bool capping_only = false;
  bool without_reference = false;
  bool physics_only = false;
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

// The physics of a trial, old against new on the same plans: a variant sets the physics and
// execution settings of a trial made with the fast layer.
struct PhysicsVariant {
  std::string name;
  std::function<void(sim::TrialSettings&)> set;
};

std::vector<PhysicsVariant> physicsVariants() {
  return {
      {"full run (every settling step)", [](sim::TrialSettings& t) { t.execution.rest_steps = 0; }},
      {"early stopping (the default)", [](sim::TrialSettings&) {}},
      // the noise floor: a step more of resting changes the objects' poses in the last bits
      {"full run, one settling step more",
       [](sim::TrialSettings& t) {
         t.execution.rest_steps = 0;
         t.execution.settle_steps += 1;
       }},
      {"physics version 3", [](sim::TrialSettings& t) { t = sim::physicsVersion3(t); }}};
}

// What the early-stopping test compares (tests/sim/early_stopping_test.cpp).
bool sameOutcome(const sim::TrialResult& a, const sim::TrialResult& b) {
  if (a.success != b.success || a.g() != b.g() || !(a.observed_end == b.observed_end) ||
      a.execution.objects.size() != b.execution.objects.size())
    return false;
  for (std::size_t k = 0; k < a.execution.objects.size(); ++k) {
    const sim::ObjectOutcome &x = a.execution.objects[k], &y = b.execution.objects[k];
    if (x.moved != y.moved || x.knocked_over != y.knocked_over || x.unstable != y.unstable)
      return false;
  }
  return true;
}

struct PhysicsRow {
  std::string primitive, precisions, variant;
  std::size_t runs = 0, grasp_runs = 0;
  double execution_ms = 0, grasp_ms = 0, cpu_ms = 0;  // medians; the grasp test's of grasp runs
  double steps = 0;                                   // mean physics steps of an execution
  std::size_t same = 0;                               // runs ending as the first variant's
};

/// Each scenario of the primitive planned once with the fast layer, then its plan judged
/// `repeats` times by every variant in turn (interleaved, so that the machine's load falls on
/// all alike).
std::vector<PhysicsRow> measurePhysics(const std::string& name, const std::string& precisions,
                                       const Options& o) {
  const std::string dir = std::string(NIDPLAN_SOURCE_DIR) + "/primitives/";
  motion::MotionPrimitive primitive = motion::MotionPrimitive::fromFile(dir + name + ".yaml");
  if (!precisions.empty())
    motion::applyPrecisionsFile(primitive, dir + precisions);
  sim::TrialSettings trial;
  trial.aico = fastLayer();
  const tuning::TrialContext context =
      tuning::TrialContext::load(primitive, primitive.scenarioFiles(), "", trial);
  const std::vector<PhysicsVariant> variants = physicsVariants();
  std::vector<PhysicsRow> rows(variants.size());
  std::vector<std::vector<double>> execution(variants.size()), grasp(variants.size()),
      cpu(variants.size());
  for (std::size_t v = 0; v < variants.size(); ++v) {
    rows[v].primitive = name;
    rows[v].precisions = precisions.empty() ? "expert" : precisions;
    rows[v].variant = variants[v].name;
  }
  for (const motion::Scene& scene : context.scenes) {
    const auto bindings = primitive.defaultBindings(scene);
    const motion::MotionPlan plan = trial.motionPlanner(1)->plan(primitive, scene, bindings);
    for (int r = 0; r < o.repeats; ++r) {
      sim::TrialResult first;
      for (std::size_t v = 0; v < variants.size(); ++v) {
        sim::TrialSettings settings = trial;
        variants[v].set(settings);
        const double c0 = bench::threadSeconds();
        sim::TrialResult t =
            sim::judgePlan(primitive, scene, bindings, context.domain, settings, plan);
        cpu[v].push_back(1e3 * (bench::threadSeconds() - c0));
        execution[v].push_back(1e3 * t.execution_seconds);
        if (t.grasp) {
          grasp[v].push_back(1e3 * t.grasp_seconds);
          ++rows[v].grasp_runs;
        }
        ++rows[v].runs;
        rows[v].steps += t.execution.steps;
        if (v == 0)
          first = std::move(t);
        rows[v].same += v == 0 || sameOutcome(first, t) ? 1 : 0;
      }
    }
  }
  for (std::size_t v = 0; v < variants.size(); ++v) {
    rows[v].execution_ms = median(execution[v]);
    rows[v].grasp_ms = median(grasp[v]);
    rows[v].cpu_ms = median(cpu[v]);
    rows[v].steps /= static_cast<double>(std::max<std::size_t>(rows[v].runs, 1));
  }
  return rows;
}

/// The physics table: old and new side by side, as markdown and CSV.
std::pair<std::string, std::string> physicsTables(const Options& o) {
  std::string md =
      "Physics of one scenario run on the same plan (fast layer), each variant in turn:\n\n"
      "| primitive | precisions | variant | runs | execution [ms] | grasp test [ms] | physics "
      "CPU [ms] | ratio | steps | same outcome |\n|---|---|---|---|---|---|---|---|---|---|\n";
  std::string csv =
      "primitive,precisions,variant,runs,execution_ms,grasp_ms,physics_cpu_ms,ratio,steps,same\n";
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"grasp_cylinder", ""},
      {"grasp_cylinder", "grasp_cylinder.tuned-by-hand.yaml"},
      {"place_cylinder", ""},
      {"homing", ""}};
  char line[1024];
  for (const auto& [name, precisions] : cases) {
    std::fprintf(stderr, "measuring the physics of %s (%s)\n", name.c_str(),
                 precisions.empty() ? "expert" : precisions.c_str());
    const std::vector<PhysicsRow> rows = measurePhysics(name, precisions, o);
    for (const PhysicsRow& r : rows) {
      const double ratio = rows.front().cpu_ms / r.cpu_ms;
      std::snprintf(line, sizeof line,
                    "| %s | %s | %s | %zu | %.2f | %.2f | %.2f | %.2f | %.0f | %zu of %zu |\n",
                    r.primitive.c_str(), r.precisions.c_str(), r.variant.c_str(), r.runs,
                    r.execution_ms, r.grasp_ms, r.cpu_ms, ratio, r.steps, r.same, r.runs);
      md += line;
      std::snprintf(line, sizeof line, "%s,%s,%s,%zu,%.4f,%.4f,%.4f,%.4f,%.1f,%zu\n",
                    r.primitive.c_str(), r.precisions.c_str(), r.variant.c_str(), r.runs,
                    r.execution_ms, r.grasp_ms, r.cpu_ms, ratio, r.steps, r.same);
      csv += line;
    }
  }
  md +=
      "\nExecution and grasp test: wall-clock medians of one run as the trial reports them (the "
      "grasp test's over the grasp runs); physics CPU: the thread's CPU time of judging the "
      "plan (world, execution, grasp test, observed states), median; ratio: the first "
      "variant's CPU time over this one's; steps: mean physics steps of an execution.\n";
  return {md, csv};
}

struct FullTrial {
  double seconds = 0, best_gamma = 0, best_success = 0;
  std::size_t runs = 0;  // scenario runs made (12,000 without capping)
};

/// One tuning trial of the grasp as thesis chapter V: CMA(1+40), 2000 evaluations, 6 scenarios,
/// under `trial` (motion layer, physics), with or without adaptive capping.
FullTrial fullTrial(const Options& o, const sim::TrialSettings& trial, bool capping) {
  const std::string file = std::string(NIDPLAN_SOURCE_DIR) + "/primitives/grasp_cylinder.yaml";
  const motion::MotionPrimitive base = motion::MotionPrimitive::fromFile(file);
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
  app.add_flag(
      "--capping-only", o.capping_only,
      "with --full, only the trials with adaptive capping (one a motion layer and physics)");
  app.add_flag("--without-reference", o.without_reference,
               "with --full, no trial with the reference motion layer");
  app.add_flag("--physics-only", o.physics_only,
               "only the physics table (old and new physics on the same plans)");
  app.add_option("--out", o.out, "folder of tuning_throughput{.csv,.md}")->capture_default_str();
  if (const auto exit_code = bench::parseOptions(app, argc, argv))
    return *exit_code;
  const auto [physics_md, physics_csv] = physicsTables(o);
  if (o.physics_only) {
    std::printf("%s", physics_md.c_str());
    return bench::writeResults(
               "tuning_throughput", o.out,
               {{"physics_trials.md", physics_md}, {"physics_trials.csv", physics_csv}})
               ? 0
               : 1;
  }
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
    // With physics version 3 last (sim::physicsVersion3).
    struct Variant {
      std::string name;
      sim::TrialSettings trial;
      bool capping;
    };
    sim::TrialSettings reference, fast;
    fast.aico = fastLayer();
    const std::vector<Variant> all = {
        {"reference layer, adaptive capping (the default)", reference, true},
        {"fast layer (gauss_newton=1 proximity_spheres=0.003), every scenario run", fast, false},
        {"fast layer, adaptive capping", fast, true},
        {"fast layer, physics version 3, every scenario run", sim::physicsVersion3(fast), false},
        {"fast layer, physics version 3, adaptive capping", sim::physicsVersion3(fast), true}};
    std::vector<Variant> variants;
    for (const Variant& v : all)
      if ((v.capping || !o.capping_only) && (!o.without_reference || v.trial.aico.gauss_newton))
        variants.push_back(v);
    std::snprintf(line, sizeof line,
                  "\nOne full tuning trial (grasp, CMA(1+40), 2000 evaluations x 6 scenarios, "
                  "%zu threads; the thesis: more than 12 h):\n\n"
                  "| motion layer | scenario runs | wall time [s] | ratio | best gamma | its s |\n"
                  "|---|---|---|---|---|---|\n",
                  cores);
    md += line;
    double first = 0.0;
    for (const Variant& v : variants) {
      const FullTrial t = fullTrial(o, v.trial, v.capping);
      if (first == 0.0)
        first = t.seconds;
      std::snprintf(line, sizeof line, "| %s | %zu | %.0f | %.2f | %.3f | %.2f |\n", v.name.c_str(),
                    t.runs, t.seconds, first / t.seconds, t.best_gamma, t.best_success);
      md += line;
    }
  }
  md += "\n" + physics_md;
  std::printf("%s", md.c_str());
  return bench::writeResults("tuning_throughput", o.out,
                             {{"tuning_throughput.md", md},
                              {"tuning_throughput.csv", csv},
                              {"physics_trials.md", physics_md},
                              {"physics_trials.csv", physics_csv}})
             ? 0
             : 1;
}
