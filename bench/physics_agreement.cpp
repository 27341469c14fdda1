// Physics version 3 judged against version 2 by statistics (docs/physics.md, "Physics version
// 3"): for each primitive and precisions, many perturbed scenes (the sampler of `evaluate`,
// each scene's noise uniform in a range), each planned once with the fast motion layer and
// judged by version 2, by version 2 with one settling step more (the noise floor) and by
// version 3. Prints per variant the success rate with its 95% Wilson interval, McNemar's exact
// p against version 2, the per-run agreement with version 2 and the physics' CPU time.
//
//   build/bench/physics_agreement [--scenes N] [--noise-min M] [--noise-max M] [--seed S]
//                                 [--threads N] [--out DIR]

#include "nidplan/tuning/physics_agreement.h"

#include <cstdio>
#include <string>
#include <vector>

#include "bench_options.h"
#include "bench_output.h"
#include "bench_timing.h"
#include "nidplan/motion/motion_report.h"

using namespace nidplan;

namespace {

struct Options {
  tuning::AgreementSettings agreement;
  std::string out = std::string(NIDPLAN_SOURCE_DIR) + "/bench/results";
};

std::vector<tuning::PhysicsVariant> variants() {
  return {{"version 2 (the default)", [](sim::TrialSettings t) { return t; }},
          {"version 2, one settling step more",
           [](sim::TrialSettings t) {
             t.execution.settle_steps += 1;
             t.execution.rest_steps = 0;  // the step more must run
             return t;
           }},
          {"version 3", [](sim::TrialSettings t) { return sim::physicsVersion3(t); }}};
}

struct Case {
  std::string primitive, precisions;  // precisions: a file under primitives/, or expert
};

std::string row(const Case& c, const tuning::AgreementResult& r, const tuning::VariantTally& t,
                bool csv) {
  const auto [lo, hi] = t.success.wilson95();
  const tuning::VariantTally& ref = r.variants.front();
  const double cpu = 1e3 * bench::median(t.physics_cpu);
  const double ratio = bench::median(ref.physics_cpu) / bench::median(t.physics_cpu);
  const std::string precisions = c.precisions.empty() ? "expert" : c.precisions;
  char line[1024];
  if (csv)
    std::snprintf(line, sizeof line,
                  "%s,%s,%s,%zu,%zu,%.4f,%.4f,%.4f,%zu,%zu,%zu,%zu,%.4f,%.4f,%.4f\n",
                  c.primitive.c_str(), precisions.c_str(), t.name.c_str(), t.success.runs,
                  t.success.successes, t.success.rate(), lo, hi, t.same_success, t.same_physics,
                  t.only_reference, t.only_variant, t.mcnemarP(), cpu, ratio);
  else
    std::snprintf(line, sizeof line,
                  "| %s | %s | %s | %zu | %.3f [%.3f, %.3f] | %zu / %zu | %.2f | %zu (%.1f%%) | "
                  "%zu (%.1f%%) | %.2f | %.2f |\n",
                  c.primitive.c_str(), precisions.c_str(), t.name.c_str(), t.success.runs,
                  t.success.rate(), lo, hi, t.only_reference, t.only_variant, t.mcnemarP(),
                  t.same_success, 100.0 * t.same_success / t.success.runs, t.same_physics,
                  100.0 * t.same_physics / t.success.runs, cpu, ratio);
  return line;
}

}  // namespace

int main(int argc, char** argv) {
  Options o;
  tuning::AgreementSettings& a = o.agreement;
  CLI::App app{"Physics version 3 against version 2 on perturbed scenes", "physics_agreement"};
  app.add_option("--scenes", a.scenes, "perturbed scenes per scenario")
      ->capture_default_str()
      ->check(cli::kPositive);
  app.add_option("--noise-min", a.noise_min, "smallest noise delta (m)")
      ->capture_default_str()
      ->check(cli::kNonNegative);
  app.add_option("--noise-max", a.noise_max, "largest noise delta (m)")
      ->capture_default_str()
      ->check(cli::kNonNegative);
  app.add_option("--seed", a.seed, "seed of the scenes and the plans")->capture_default_str();
  cli::addThreadsOption(&app, &a.threads, "threads (0: all cores)");
  app.add_option("--out", o.out, "folder of physics_agreement{.csv,.md}")->capture_default_str();
  if (const auto exit_code = bench::parseOptions(app, argc, argv))
    return *exit_code;
  if (a.noise_max < a.noise_min) {
    std::fprintf(stderr, "physics_agreement: --noise-max must not be below --noise-min\n");
    return 2;
  }

  const std::vector<Case> cases = {{"grasp_cylinder", ""},
                                   {"grasp_cylinder", "grasp_cylinder.tuned-by-hand.yaml"},
                                   {"place_cylinder", ""},
                                   {"homing", ""}};
  std::string md =
      "| primitive | precisions | physics | runs | success [95% Wilson] | only v2 / only this | "
      "McNemar p | same success | same physical outcome | physics CPU [ms] | speed-up |\n"
      "|---|---|---|---|---|---|---|---|---|---|---|\n";
  std::string csv =
      "primitive,precisions,physics,runs,successes,rate,wilson_lo,wilson_hi,same_success,"
      "same_physics,only_reference,only_variant,mcnemar_p,physics_cpu_ms,speed_up\n";
  const std::string dir = std::string(NIDPLAN_SOURCE_DIR) + "/primitives/";
  for (const Case& c : cases) {
    std::fprintf(stderr, "judging %s (%s)\n", c.primitive.c_str(),
                 c.precisions.empty() ? "expert" : c.precisions.c_str());
    motion::MotionPrimitive primitive =
        motion::MotionPrimitive::fromFile(dir + c.primitive + ".yaml");
    if (!c.precisions.empty())
      motion::applyPrecisionsFile(primitive, dir + c.precisions);
    sim::TrialSettings trial;
    trial.aico.gauss_newton = 1;  // the fast motion layer
    trial.aico.proximity_spheres = 0.003;
    const tuning::TrialContext context =
        tuning::TrialContext::load(primitive, primitive.scenarioFiles(), "", trial);
    const tuning::AgreementResult r = tuning::comparePhysics(context, primitive, variants(), a);
    for (const tuning::VariantTally& t : r.variants) {
      md += row(c, r, t, false);
      csv += row(c, r, t, true);
    }
    if (r.skipped)
      std::fprintf(stderr, "  %zu scenes without an arrangement skipped\n", r.skipped);
  }
  char notes[1024];
  std::snprintf(notes, sizeof notes,
                "\n%d perturbed scenes per scenario (6 scenarios), noise delta uniform in [%.2f, "
                "%.2f] m per scene, seed %llu; each scene planned once (fast layer) and judged by "
                "each physics in turn. Same success / physical outcome: runs agreeing with "
                "version 2 (physical outcome: grasp held, outcome observed, nothing disturbed). "
                "Physics CPU: median thread CPU time of judging a run; speed-up: version 2's over "
                "this one's.\n",
                a.scenes, a.noise_min, a.noise_max, static_cast<unsigned long long>(a.seed));
  md += notes;
  std::printf("%s", md.c_str());
  return bench::writeResults("physics_agreement", o.out,
                             {{"physics_agreement.md", md}, {"physics_agreement.csv", csv}})
             ? 0
             : 1;
}
