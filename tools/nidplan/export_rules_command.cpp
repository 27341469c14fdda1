// nidplan export-rules DOMAIN_DIR --primitives DIR: measure each primitive's success rate on its
// scenarios (optionally perturbed by noise, thesis chapter V) and write it into the rule of the
// action it executes: the desired outcome gets s, noise 1 - s (thesis table 5.3).

#include <glob.h>
#include <yaml-cpp/yaml.h>

#include <cstdio>
#include <filesystem>
#include <map>

#include "commands.h"
#include "exit_codes.h"
#include "nidplan/motion/motion_planner.h"
#include "nidplan/motion/motion_report.h"
#include "nidplan/relational/io/prada_files.h"
#include "nidplan/tuning/scenario_noise.h"
#include "nidplan/tuning/success_rate_export.h"
#include "nidplan/util/atomic_file.h"
#include "nidplan/util/error.h"
#include "nidplan/util/random.h"

namespace nidplan::cli {

namespace {

namespace fs = std::filesystem;

struct ExportOptions {
  std::string domain;
  std::string primitives;
  double noise = 0.0;
  int samples = 0;                 // runs per scenario; 0: 1 without noise, 10 with
  std::vector<std::string> tuned;  // ACTION=PRECISIONS_FILE
  std::string planner = "aico";
  std::uint64_t seed = 1;
  std::string out;
  bool in_place = false;
};

std::vector<std::string> scenariosOf(const std::string& primitive_file) {
  std::string relative;
  try {
    const YAML::Node root = YAML::LoadFile(primitive_file);
    if (!root["scenarios"])
      throw util::InputError(primitive_file +
                             ": names no scenarios (scenarios: \"scenarios/grasp_*.yaml\")");
    relative = root["scenarios"].as<std::string>();
  } catch (const YAML::Exception& e) {
    throw util::InputError(util::SourceLocation{primitive_file, e.mark.line + 1, e.mark.column + 1},
                           "scenarios: expected a file pattern (" + e.msg + ")");
  }
  const std::string pattern = (fs::path(primitive_file).parent_path() / relative).string();
  glob_t g{};
  std::vector<std::string> out;
  if (::glob(pattern.c_str(), 0, nullptr, &g) == 0)
    for (std::size_t i = 0; i < g.gl_pathc; ++i)
      out.emplace_back(g.gl_pathv[i]);
  ::globfree(&g);
  if (out.empty())
    throw util::InputError(primitive_file + ": no scenario matches " + pattern);
  return out;
}

int run(const ExportOptions& o) {
  if (o.in_place == !o.out.empty())
    throw util::InputError("give either -o FILE or --in-place");
  const std::string symbols_file = o.domain + "/symbols.dat", rules_file = o.domain + "/rules.dat";
  const relational::SymbolTable symbols =
      relational::io::readSymbols(util::readFile(symbols_file), symbols_file);
  relational::ObjectTable objects;
  relational::RuleSet rules =
      relational::io::readRules(util::readFile(rules_file), rules_file, symbols, objects);
  std::map<std::string, std::string> tuned;
  for (const std::string& t : o.tuned) {
    const auto eq = t.find('=');
    if (eq == std::string::npos || eq == 0)
      throw util::InputError("--tuned takes ACTION=PRECISIONS_FILE, got '" + t + "'");
    tuned[t.substr(0, eq)] = t.substr(eq + 1);
  }
  const motion::PlannerChoice choice = motion::plannerChoiceFromName(o.planner);
  const int samples = o.samples > 0 ? o.samples : (o.noise > 0.0 ? 10 : 1);

  std::vector<std::string> files;
  for (const auto& e : fs::directory_iterator(o.primitives))
    if (e.path().extension() == ".yaml")
      files.push_back(e.path().string());
  std::sort(files.begin(), files.end());
  std::vector<tuning::SuccessRate> rates;
  std::printf("%-16s %-36s %8s %6s\n", "action", "desired outcome", "runs", "s");
  for (const std::string& f : files) {
    motion::MotionPrimitive p = motion::MotionPrimitive::fromFile(f);
    if (!symbols.find(p.action()))
      continue;  // a primitive of another domain
    if (tuned.count(p.action()))
      motion::applyPrecisionsFile(p, tuned.at(p.action()));
    int runs = 0, successes = 0;
    std::uint64_t k = 0;
    for (const std::string& sf : scenariosOf(f)) {
      const motion::Scene scene = motion::Scene::fromFile(sf);
      for (int n = 0; n < samples; ++n, ++k) {
        const motion::Scene s = tuning::perturbScene(scene, o.noise, util::Rng::derive(o.seed, k));
        motion::OmplOptions ompl;
        ompl.seed = util::Rng::derive(o.seed + 1, k);
        const motion::MotionPlan plan =
            motion::planPrimitive(p, s, p.defaultBindings(s), choice, {}, ompl);
        ++runs;
        successes += plan.measures.s ? 1 : 0;
      }
    }
    const double rate = static_cast<double>(successes) / runs;
    rates.push_back({p.action(), p.outcome(), rate});
    std::printf("%-16s %-36s %8d %6.3f\n", p.action().c_str(), p.outcome().c_str(), runs, rate);
  }
  if (rates.empty())
    throw util::InputError(o.primitives + ": no primitive executes an action of " + symbols_file);
  tuning::applySuccessRates(rules, symbols, rates);
  const std::string target = o.in_place ? rules_file : o.out;
  util::writeFileAtomically(target, relational::io::writeRules(rules, symbols, objects));
  std::printf(
      "wrote %s (noise %g, the grasp test g not yet measured: success from the trajectory's "
      "measures)\n",
      target.c_str(), o.noise);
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
      ->check(CLI::NonNegativeNumber);
  sub->add_option("--samples", o->samples, "runs per scenario (default 1, or 10 with noise)");
  sub->add_option("--tuned", o->tuned,
                  "use tuned precisions for an action: ACTION=PRECISIONS_FILE");
  sub->add_option("--planner", o->planner, "aico or aico+ompl")->capture_default_str();
  sub->add_option("--seed", o->seed, "random seed (noise and the OMPL fallback)")
      ->capture_default_str();
  sub->add_option("-o,--out", o->out, "write the rules here");
  sub->add_flag("--in-place", o->in_place, "replace DOMAIN_DIR/rules.dat (atomically)");
  return {sub, [o]() { return run(*o); }};
}

}  // namespace nidplan::cli
