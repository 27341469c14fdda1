// nidplan export-rules DOMAIN_DIR --primitives DIR: the options of agent::exportRules (each
// primitive's measured success rate written into its action's rule, thesis table 5.3) and the
// rates as they are measured.

#include <cstdio>

#include "commands.h"
#include "exit_codes.h"
#include "motion_settings.h"
#include "nidplan/agent/primitive_folder.h"
#include "nidplan/agent/rule_export.h"
#include "nidplan/util/error.h"
#include "nidplan/util/stop_request.h"
#include "nidplan/util/trial_executor.h"
#include "option_checks.h"
#include "unstable_runs.h"

namespace nidplan::cli {

namespace {

// The export's own settings bound straight to their options; what the command resolves before
// the call (the --tuned pairs, the trial settings, the target) beside them.
struct ExportOptions {
  agent::RuleExportSettings s;
  std::vector<std::string> tuned;     // ACTION=PRECISIONS_FILE
  std::string planner = "aico+ompl";  // as motion and run
  bool motion_only = false;
  std::string out;
  bool in_place = false;
  MotionSettings motion;  // --aico, --ompl
};

int run(const ExportOptions& o) {
  if (o.in_place == !o.out.empty())
    throw util::InputError("give either -o FILE or --in-place");
  agent::RuleExportSettings s = o.s;
  s.tuned = agent::parseTunedOptions(o.tuned);
  s.trial = o.motion.trialSettings(o.planner, o.motion_only);
  s.target = o.in_place ? s.domain + "/rules.dat" : o.out;
  bool header = false;
  std::size_t runs = 0, unstable = 0;
  util::installStopHandlers();  // SIGINT, SIGTERM, SIGUSR1: stop at the next checkpoint
  agent::exportRules(s, [&](const agent::MeasuredRate& r) {
    if (!header)
      std::printf("%-16s %-36s %8s %6s %9s\n", "action", "desired outcome", "runs", "s",
                  "unstable");
    header = true;
    if (r.runs == 0) {
      std::printf("%-16s %-36s %8s   (no --scenarios scenario is for it: its rule is kept)\n",
                  r.action.c_str(), r.outcome.c_str(), "-");
      return;
    }
    std::printf("%-16s %-36s %8zu %6.3f %9zu\n", r.action.c_str(), r.outcome.c_str(), r.runs,
                r.rate, r.unstable);
    runs += r.runs;
    unstable += r.unstable;
  });
  if (util::isClusterWorker())
    return kSolved;  // it ran rank 0's trials; rank 0 prints and writes (docs/cluster.md)
  printUnstableRuns(unstable, runs, !o.motion_only);
  std::printf("wrote %s (noise %g; %s)\n", s.target.c_str(), s.noise,
              o.motion_only ? "success from the trajectory's measures alone" : "physics trials");
  return kSolved;
}

}  // namespace

Subcommand addExportRulesCommand(CLI::App& app) {
  auto o = std::make_shared<ExportOptions>();
  CLI::App* sub = app.add_subcommand(
      "export-rules", "Measure primitives' success rates and write them into the rules");
  sub->add_option("DOMAIN_DIR", o->s.domain, "folder with symbols.dat and rules.dat")->required();
  sub->add_option("--primitives", o->s.primitives, "folder of primitive files")->required();
  addNoiseLevelOption(sub, &o->s.noise, "uniform noise on the objects' x and y in each run");
  sub->add_option("--samples", o->s.samples, "runs per scenario (default 1, or 10 with noise)")
      ->check(kNonNegative);
  sub->add_option("--scenarios", o->s.scenarios,
                  "measure on these scenario files (or folders of them) instead of each "
                  "primitive's own: each primitive on those whose targets and held object bind its "
                  "arguments");
  sub->add_option("--tuned", o->tuned,
                  "use tuned precisions for an action: ACTION=PRECISIONS_FILE");
  sub->add_option("--planner,--motion-planner", o->planner, "aico, ompl or aico+ompl")
      ->capture_default_str();
  o->motion.addTo(sub);
  addSeedOption(sub, &o->s.seed, "random seed (noise and the OMPL fallback)");
  addThreadsOption(sub, &o->s.threads,
                   "threads (0: all cores); the results are the same for any number");
  sub->add_flag("--motion-only", o->motion_only,
                "success from the trajectory's measures alone: no physics, no grasp test");
  sub->add_option("-o,--out", o->out, "write the rules here");
  sub->add_flag("--in-place", o->in_place, "replace DOMAIN_DIR/rules.dat (atomically)");
  sub->add_flag("--resume", o->s.resume,
                "continue an interrupted export from TARGET.checkpoint.json (written after each "
                "primitive, removed with the rules written)");
  return {sub, [o]() { return run(*o); }};
}

}  // namespace nidplan::cli
