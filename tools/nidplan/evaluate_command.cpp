// nidplan evaluate PRIMITIVE --scenarios FILES --noise FROM:TO:STEP: the options of
// tuning::evaluateUnderNoise (the generalisation experiment of thesis chapter V) and its table
// of success rates per noise level, with the rule at the --rules-at levels.

#include <cstdio>

#include "commands.h"
#include "exit_codes.h"
#include "motion_settings.h"
#include "nidplan/motion/motion_primitive.h"
#include "nidplan/tuning/noise_evaluation.h"
#include "option_checks.h"
#include "unstable_runs.h"

namespace nidplan::cli {

namespace {

struct EvaluateOptions {
  std::string primitive;
  std::vector<std::string> scenarios;
  std::string noise = "0:0.2:0.05";
  int samples = 1;
  std::string tuned;
  std::string planner = "aico";
  std::string domain;
  bool motion_only = false;
  std::uint64_t seed = 1;
  std::size_t threads = 0;
  std::vector<double> rules_at;
  std::string out;
  bool resume = false;
  MotionSettings motion;  // --aico, --ompl
};

int run(const EvaluateOptions& o) {
  tuning::NoiseEvaluationSettings s;
  s.primitive_file = o.primitive;
  const TunedOption tuned = parseTunedOption(o.tuned);
  if (!tuned.action.empty())
    checkTunedAction(tuned, motion::MotionPrimitive::fromFile(o.primitive).action(), o.primitive);
  s.tuned_file = tuned.file;
  s.scenarios = o.scenarios;
  s.domain = o.domain;
  s.planner = o.planner;
  s.trial = o.motion.trialSettings(o.planner, o.motion_only);
  s.noise = o.noise;
  s.samples = o.samples;
  s.seed = o.seed;
  s.threads = o.threads;
  s.rules_at = o.rules_at;
  s.out = o.out;
  s.resume = o.resume;
  // what this call runs, so that a resume is told from an evaluation started over
  const tuning::NoiseEvaluationResult r =
      tuning::evaluateUnderNoise(s, [](std::size_t to_run, std::size_t total) {
        std::fprintf(stderr, "nidplan evaluate: %zu of %zu noise levels to run in this call\n",
                     to_run, total);
      });
  // physics-unstable runs (expert/tuned) apart: a blow-up of the simulation, not of the motion
  std::printf("%8s %6s %8s %8s %9s\n", "noise", "runs", "expert", "tuned", "unstable");
  std::size_t runs = 0, unstable = 0;
  for (const tuning::NoiseLevelResult& l : r.levels) {
    const double re = l.expert.rate(), rt = l.tuned.rate();
    const std::string u =
        std::to_string(l.expert.unstable) + "/" + std::to_string(l.tuned.unstable);
    std::printf("%8.3f %6zu %8.3f %8.3f %9s\n", l.noise, l.expert.runs, re, rt, u.c_str());
    runs += l.expert.runs + l.tuned.runs;
    unstable += l.expert.unstable + l.tuned.unstable;
    for (const tuning::RuleAtNoise& rule : r.rules)
      if (rule.noise == l.noise)
        std::printf("  rule at noise %g: %s: %s  -> expert %.2f / tuned %.2f, noise %.2f / %.2f\n",
                    l.noise, r.action.c_str(), r.outcome.c_str(), re, rt, 1 - re, 1 - rt);
  }
  printUnstableRuns(unstable, runs, !o.motion_only);
  std::printf("wrote %s/success_by_noise.{csv,svg}%s (%s)\n", r.out.c_str(),
              r.rules_file ? " and rules.md" : "",
              o.motion_only ? "success from the trajectory's measures alone" : "physics trials");
  return kSolved;
}

}  // namespace

Subcommand addEvaluateCommand(CLI::App& app) {
  auto o = std::make_shared<EvaluateOptions>();
  CLI::App* sub =
      app.add_subcommand("evaluate", "Success rate of a primitive under noise on its scenarios");
  sub->add_option("PRIMITIVE", o->primitive, "primitive file (YAML)")->required();
  sub->add_option("--scenarios", o->scenarios, "scenario files, or folders of them")->required();
  addNoiseRangeOption(sub, &o->noise);
  sub->add_option("--samples", o->samples, "perturbed runs per scenario and level")
      ->capture_default_str();
  sub->add_option("--tuned", o->tuned,
                  "tuned precisions to compare with the expert's: ACTION=PRECISIONS_FILE (or the "
                  "file alone), e.g. from nidplan tune");
  sub->add_option("--planner,--motion-planner", o->planner, "aico, ompl or aico+ompl")
      ->capture_default_str();
  o->motion.addTo(sub);
  sub->add_option("--domain", o->domain,
                  "domain folder of the action's rule (default: the primitive's domain:)");
  sub->add_flag("--motion-only", o->motion_only,
                "success from the trajectory's measures alone: no physics, no grasp test");
  addSeedOption(sub, &o->seed, "random seed");
  addThreadsOption(sub, &o->threads,
                   "threads (0: all cores); the results are the same for any number");
  sub->add_option("--rules-at", o->rules_at,
                  "print the rule's probabilities at these noise levels");
  sub->add_option("--out", o->out, "output folder (default evaluate-PRIMITIVE)");
  sub->add_flag("--resume", o->resume,
                "continue from the checkpoint in --out; ends as an uninterrupted run would");
  return {sub, [o]() { return run(*o); }};
}

}  // namespace nidplan::cli
