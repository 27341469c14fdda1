// nidplan evaluate PRIMITIVE --scenarios FILES --noise FROM:TO:STEP: the options of
// tuning::evaluateUnderNoise (the generalisation experiment of thesis chapter V) and its table
// of success rates per noise level, with the rule at the --rules-at levels.

#include <cstdio>

#include "commands.h"
#include "exit_codes.h"
#include "motion_settings.h"
#include "nidplan/motion/motion_primitive.h"
#include "nidplan/tuning/noise_evaluation.h"
#include "nidplan/util/error.h"
#include "nidplan/util/stop_request.h"
#include "nidplan/util/trial_executor.h"
#include "option_checks.h"
#include "unstable_runs.h"

namespace nidplan::cli {

namespace {

// The evaluation's own settings bound straight to their options; what the command resolves
// before the call (the --tuned form, the trial settings) beside them.
struct EvaluateOptions {
  tuning::NoiseEvaluationSettings s;
  std::string tuned;                  // ACTION=PRECISIONS_FILE, or the file alone
  std::vector<std::string> compared;  // LABEL=PRECISIONS_FILE
  bool motion_only = false;
  MotionSettings motion;  // --aico, --ompl
};

int run(const EvaluateOptions& o) {
  tuning::NoiseEvaluationSettings s = o.s;
  const TunedOption tuned = parseTunedOption(o.tuned);
  if (!tuned.action.empty())
    checkTunedAction(tuned, motion::MotionPrimitive::fromFile(s.primitive_file).action(),
                     s.primitive_file);
  s.tuned_file = tuned.file;
  for (const std::string& c : o.compared) {
    const std::size_t eq = c.find('=');
    if (eq == std::string::npos || eq == 0 || eq + 1 == c.size())
      throw util::InputError("--compare takes LABEL=PRECISIONS_FILE, got '" + c + "'");
    s.compared.push_back({c.substr(0, eq), c.substr(eq + 1)});
  }
  s.trial = o.motion.trialSettings(s.planner, o.motion_only);
  util::installStopHandlers();  // SIGINT, SIGTERM, SIGUSR1: stop at the next checkpoint
  // what this call runs, so that a resume is told from an evaluation started over
  const tuning::NoiseEvaluationResult r =
      tuning::evaluateUnderNoise(s, [](std::size_t to_run, std::size_t total) {
        std::fprintf(stderr, "nidplan evaluate: %zu of %zu noise levels to run in this call\n",
                     to_run, total);
      });
  if (util::isClusterWorker())
    return kSolved;  // it ran rank 0's trials; rank 0 prints and writes (docs/cluster.md)
  // physics-unstable runs (expert/tuned) apart: a blow-up of the simulation, not of the motion
  std::printf("%8s %6s %8s %8s", "noise", "runs", "expert", "tuned");
  for (const tuning::ComparedPrecisions& c : s.compared)
    std::printf(" %8s", c.label.c_str());
  std::printf(" %9s\n", "unstable");
  std::size_t runs = 0, unstable = 0;
  for (const tuning::NoiseLevelResult& l : r.levels) {
    const double re = l.expert.rate(), rt = l.tuned.rate();
    std::string u = std::to_string(l.expert.unstable) + "/" + std::to_string(l.tuned.unstable);
    std::printf("%8.3f %6zu %8.3f %8.3f", l.noise, l.expert.runs, re, rt);
    runs += l.expert.runs + l.tuned.runs;
    unstable += l.expert.unstable + l.tuned.unstable;
    for (const tuning::SuccessCount& c : l.compared) {
      std::printf(" %8.3f", c.rate());
      u += "/" + std::to_string(c.unstable);
      runs += c.runs;
      unstable += c.unstable;
    }
    std::printf(" %9s\n", u.c_str());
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
  o->s.planner = "aico+ompl";  // as motion and run (the library's default is AICO alone)
  CLI::App* sub =
      app.add_subcommand("evaluate", "Success rate of a primitive under noise on its scenarios");
  sub->add_option("PRIMITIVE", o->s.primitive_file, "primitive file (YAML)")->required();
  sub->add_option("--scenarios", o->s.scenarios, "scenario files, or folders of them")->required();
  addNoiseRangeOption(sub, &o->s.noise);
  sub->add_option("--samples", o->s.samples, "perturbed runs per scenario and level")
      ->capture_default_str();
  sub->add_option("--tuned", o->tuned,
                  "tuned precisions to compare with the expert's: ACTION=PRECISIONS_FILE (or the "
                  "file alone), e.g. from nidplan tune");
  sub->add_option("--compare", o->compared,
                  "more precisions measured on the same scenes, each LABEL=PRECISIONS_FILE "
                  "(repeatable): a column, a line of the plot and of the rules table each");
  sub->add_option("--planner,--motion-planner", o->s.planner, "aico, ompl or aico+ompl")
      ->capture_default_str();
  o->motion.addTo(sub);
  sub->add_option("--domain", o->s.domain,
                  "domain folder of the action's rule (default: the primitive's domain:)");
  sub->add_flag("--motion-only", o->motion_only,
                "success from the trajectory's measures alone: no physics, no grasp test");
  addSeedOption(sub, &o->s.seed, "random seed");
  addThreadsOption(sub, &o->s.threads,
                   "threads (0: all cores); the results are the same for any number");
  sub->add_option("--rules-at", o->s.rules_at,
                  "print the rule's probabilities at these noise levels");
  sub->add_option("--out", o->s.out, "output folder (default evaluate-PRIMITIVE)");
  sub->add_flag("--resume", o->s.resume,
                "continue from the checkpoint in --out; ends as an uninterrupted run would");
  return {sub, [o]() { return run(*o); }};
}

}  // namespace nidplan::cli
