// nidplan export-rules DOMAIN_DIR --primitives DIR: measure each primitive's success rate on its
// scenarios (optionally perturbed by noise, thesis chapter V) and write it into the rule of the
// action it executes: the desired outcome gets s, noise 1 - s (thesis table 5.3).

#include <cstdio>
#include <map>

#include "commands.h"
#include "exit_codes.h"
#include "motion_settings.h"
#include "nidplan/motion/motion_report.h"
#include "nidplan/relational/io/prada_files.h"
#include "nidplan/tuning/primitive_trials.h"
#include "nidplan/tuning/success_rate_export.h"
#include "nidplan/util/atomic_file.h"
#include "nidplan/util/error.h"
#include "nidplan/util/random.h"
#include "option_checks.h"
#include "primitive_folder.h"
#include "trial_inputs_key.h"

namespace nidplan::cli {

namespace {

struct ExportOptions {
  std::string domain;
  std::string primitives;
  double noise = 0.0;
  int samples = 0;                 // runs per scenario; 0: 1 without noise, 10 with
  std::vector<std::string> tuned;  // ACTION=PRECISIONS_FILE
  std::string planner = "aico";
  std::uint64_t seed = 1;
  std::size_t threads = 0;
  bool motion_only = false;
  std::string out;
  bool in_place = false;
  MotionSettings motion;  // --aico, --ompl
};

int run(const ExportOptions& o) {
  if (o.in_place == !o.out.empty())
    throw util::InputError("give either -o FILE or --in-place");
  const std::string symbols_file = o.domain + "/symbols.dat", rules_file = o.domain + "/rules.dat";
  const relational::SymbolTable symbols =
      relational::io::readSymbols(util::readFile(symbols_file), symbols_file);
  relational::ObjectTable objects;
  relational::RuleSet rules =
      relational::io::readRules(util::readFile(rules_file), rules_file, symbols, objects);
  const std::map<std::string, std::string> tuned = parseTunedOptions(o.tuned);
  const sim::TrialSettings trial = o.motion.trialSettings(o.planner, o.motion_only);
  const int samples = o.samples > 0 ? o.samples : (o.noise > 0.0 ? 10 : 1);
  const std::string target = o.in_place ? rules_file : o.out;
  util::checkWritable(target);  // before the trials, which take a while
  const std::vector<FolderPrimitive> primitives = loadPrimitiveFolder(o.primitives, tuned, symbols);
  // -o the domain's rules.dat is --in-place; its other files, a primitive, a precisions file,
  // a scenario or a robot are not rules (the scenarios' files are known once they are read)
  std::vector<std::string> inputs = primitiveInputFiles(primitives, tuned);
  inputs.insert(inputs.end(), {symbols_file, o.domain + "/state.dat", o.domain + "/reward.dat",
                               o.domain + "/objects.dat"});
  util::checkNotAnInput(target, inputs);
  // every primitive's scenarios loaded, and drawn under the noise, before the first trial
  std::vector<tuning::TrialContext> contexts;
  for (const FolderPrimitive& fp : primitives) {
    const motion::MotionPrimitive& p = fp.primitive;
    // the action's rule is the one in DOMAIN_DIR, whatever domain the primitive names
    contexts.push_back(tuning::TrialContext::load(p, p.scenarioFiles(), o.domain, trial));
    util::checkNotAnInput(target, sceneFiles(p.scenarioFiles(), contexts.back()));
    tuning::checkNoiseLevel(contexts.back(), o.noise, samples,
                            util::Rng::derive(o.seed, fp.file_index));
  }
  std::vector<tuning::SuccessRate> rates;
  std::printf("%-16s %-36s %8s %6s\n", "action", "desired outcome", "runs", "s");
  for (std::size_t i = 0; i < primitives.size(); ++i) {
    const FolderPrimitive& fp = primitives[i];
    const motion::MotionPrimitive& p = fp.primitive;
    const tuning::SuccessCount c = tuning::measureSuccess(
        contexts[i], p, o.noise, samples, util::Rng::derive(o.seed, fp.file_index), o.threads);
    rates.push_back({p.action(), p.outcome(), c.rate()});
    std::printf("%-16s %-36s %8zu %6.3f\n", p.action().c_str(), p.outcome().c_str(), c.runs,
                c.rate());
  }
  if (rates.empty())
    throw util::InputError(o.primitives + ": no primitive executes an action of " + symbols_file);
  tuning::applySuccessRates(rules, symbols, rates);
  util::writeFileAtomically(target, relational::io::writeRules(rules, symbols, objects));
  std::printf("wrote %s (noise %g; %s)\n", target.c_str(), o.noise,
              o.motion_only ? "success from the trajectory's measures alone" : "physics trials");
  return kSolved;
}

}  // namespace

Subcommand addExportRulesCommand(CLI::App& app) {
  auto o = std::make_shared<ExportOptions>();
  CLI::App* sub = app.add_subcommand(
      "export-rules", "Measure primitives' success rates and write them into the rules");
  sub->add_option("DOMAIN_DIR", o->domain, "folder with symbols.dat and rules.dat")->required();
  sub->add_option("--primitives", o->primitives, "folder of primitive files")->required();
  sub->add_option("--noise", o->noise, "uniform noise on objects' x and y, in metres")
      ->capture_default_str()
      ->check(kNonNegative);
  sub->add_option("--samples", o->samples, "runs per scenario (default 1, or 10 with noise)")
      ->check(kNonNegative);
  sub->add_option("--tuned", o->tuned,
                  "use tuned precisions for an action: ACTION=PRECISIONS_FILE");
  sub->add_option("--planner", o->planner, "aico, ompl or aico+ompl")->capture_default_str();
  o->motion.addTo(sub);
  addSeedOption(sub, &o->seed, "random seed (noise and the OMPL fallback)");
  addThreadsOption(sub, &o->threads,
                   "threads (0: all cores); the results are the same for any number");
  sub->add_flag("--motion-only", o->motion_only,
                "success from the trajectory's measures alone: no physics, no grasp test");
  sub->add_option("-o,--out", o->out, "write the rules here");
  sub->add_flag("--in-place", o->in_place, "replace DOMAIN_DIR/rules.dat (atomically)");
  return {sub, [o]() { return run(*o); }};
}

}  // namespace nidplan::cli
