// nidplan export-rules DOMAIN_DIR --primitives DIR: measure each primitive's success rate on its
// scenarios (optionally perturbed by noise, thesis chapter V) and write it into the rule of the
// action it executes: the desired outcome gets s, noise 1 - s (thesis table 5.3).

#include <cstdio>

#include "commands.h"
#include "exit_codes.h"
#include "motion_settings.h"
#include "nidplan/agent/primitive_folder.h"
#include "nidplan/agent/rule_export.h"
#include "nidplan/util/error.h"
#include "option_checks.h"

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
  agent::RuleExportSettings s;
  s.domain = o.domain;
  s.primitives = o.primitives;
  s.tuned = agent::parseTunedOptions(o.tuned);
  s.noise = o.noise;
  s.samples = o.samples;
  s.trial = o.motion.trialSettings(o.planner, o.motion_only);
  s.seed = o.seed;
  s.threads = o.threads;
  s.target = o.in_place ? o.domain + "/rules.dat" : o.out;
  bool header = false;
  agent::exportRules(s, [&header](const agent::MeasuredRate& r) {
    if (!header)
      std::printf("%-16s %-36s %8s %6s\n", "action", "desired outcome", "runs", "s");
    header = true;
    std::printf("%-16s %-36s %8zu %6.3f\n", r.action.c_str(), r.outcome.c_str(), r.runs, r.rate);
  });
  std::printf("wrote %s (noise %g; %s)\n", s.target.c_str(), o.noise,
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
