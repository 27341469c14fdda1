// nidplan evaluate PRIMITIVE --scenarios FILES --noise FROM:TO:STEP: the generalisation
// experiment of thesis chapter V. For each noise level delta, every scenario is perturbed
// (uniform noise U(-delta, delta) on each object's x and y, redrawn until no objects touch and
// all stay on the table) and tried (plan, physics, observed outcome) with the expert and the
// tuned precisions: the success rate
// per level, as CSV, an SVG plot (thesis figure 5.5) and the rule with the measured
// probabilities at chosen levels (thesis table 5.3).

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <sstream>

#include "commands.h"
#include "exit_codes.h"
#include "motion_settings.h"
#include "nidplan/motion/motion_report.h"
#include "nidplan/tuning/primitive_trials.h"
#include "nidplan/tuning/scenario_noise.h"
#include "nidplan/tuning/success_rate_export.h"
#include "nidplan/util/atomic_file.h"
#include "nidplan/util/error.h"
#include "nidplan/util/key_difference.h"
#include "nidplan/util/random.h"
#include "nidplan/util/svg_plot.h"
#include "option_checks.h"
#include "trial_inputs_key.h"

namespace nidplan::cli {

namespace {

namespace fs = std::filesystem;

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

std::vector<double> noiseLevels(const std::string& spec) {
  double from = 0, to = 0, step = 0;
  char c1 = 0, c2 = 0;
  std::istringstream in(spec);
  if (!(in >> from >> c1 >> to >> c2 >> step) || c1 != ':' || c2 != ':' || step <= 0 || to < from ||
      from < 0 || !std::isfinite(to) || (in >> std::ws, !in.eof()))
    throw util::InputError("--noise takes FROM:TO:STEP with 0 <= FROM <= TO and STEP > 0, got '" +
                           spec + "'");
  constexpr int kMaxLevels = 10000;  // each level is a whole experiment
  const double count = std::floor((to - from + 1e-9) / step) + 1;
  if (count > kMaxLevels)
    throw util::InputError("--noise " + spec + " gives more than " + std::to_string(kMaxLevels) +
                           " levels");
  // counted, not stepped until past TO: a step below the rounding gap at FROM never gets there
  std::vector<double> out;
  for (int k = 0; k < static_cast<int>(count); ++k)
    out.push_back(from + k * step);
  if (out.size() > 1 && out[1] == out[0])
    throw util::InputError("--noise " + spec + ": the step is lost in rounding at " +
                           std::to_string(from));
  return out;
}

// The levels of an evaluation with this key, from its checkpoint; util::InputError if it is
// missing, damaged or of an evaluation with other settings.
nlohmann::json readCheckpoint(const std::string& file, const std::string& key) {
  const util::SourceLocation at{file, 0, 0};
  if (!fs::exists(file))
    throw util::InputError(at,
                           "no checkpoint to resume (an evaluation stopped before its first level "
                           "leaves none: start it again without --resume)");
  try {
    const nlohmann::json cp = nlohmann::json::parse(util::readFile(file));
    if (!cp.is_object() || cp.value("version", 0) != 1 || !cp.contains("levels") ||
        !cp["levels"].is_array())
      throw util::InputError(at, "not a checkpoint of nidplan evaluate");
    const std::string was = cp.value("key", std::string());
    if (was != key) {
      const std::string what = util::keyDifference(was, key);
      throw util::InputError(at, "the checkpoint belongs to an evaluation with other settings" +
                                     (what.empty() ? std::string() : ": " + what));
    }
    return cp;
  } catch (const nlohmann::json::exception& e) {
    throw util::InputError(at, std::string("not a checkpoint: ") + e.what());
  }
}

int run(const EvaluateOptions& o) {
  const motion::MotionPrimitive expert = motion::MotionPrimitive::fromFile(o.primitive);
  motion::MotionPrimitive tuned = expert;
  if (!o.tuned.empty())
    motion::applyPrecisionsFile(tuned, o.tuned);
  const sim::TrialSettings trial = o.motion.trialSettings(o.planner, o.motion_only);
  const tuning::TrialContext context =
      tuning::TrialContext::load(expert, o.scenarios, o.domain, trial);
  if (o.samples < 1)
    throw util::InputError("--samples must be at least 1");
  const std::vector<double> levels = noiseLevels(o.noise);
  for (double at : o.rules_at)
    if (std::none_of(levels.begin(), levels.end(),
                     [at](double l) { return std::fabs(at - l) < 1e-9; }))
      throw util::InputError("--rules-at " + std::to_string(at) + " is not one of the --noise " +
                             "levels (" + o.noise + ")");
  const std::string out =
      o.out.empty() ? "evaluate-" + fs::path(o.primitive).stem().string() : o.out;
  util::checkWritable(out + "/success_by_noise.csv", true);  // the folder is made at the end
  util::checkWritable(out + "/success_by_noise.svg", true);
  util::checkWritable(out + "/rules.md", true);
  const std::string checkpoint = out + "/checkpoint-evaluate.json";
  util::checkWritable(checkpoint, true);

  // A checkpoint after every level; --resume takes the levels it holds. Each level's runs are
  // seeded from (seed, level) alone, so a resumed evaluation ends as an uninterrupted one.
  std::vector<std::string> extra;
  if (!o.tuned.empty())
    extra.push_back(o.tuned);
  const std::string key = trialInputsKey({o.planner, o.primitive, o.scenarios, o.domain, extra},
                                         trial, expert, context) +
                          ";noise " + o.noise + ";samples " + std::to_string(o.samples) + ";seed " +
                          std::to_string(o.seed) + ";perturbation " +
                          std::to_string(tuning::kPerturbationVersion);
  std::vector<tuning::SuccessCount> by_expert, by_tuned;
  if (o.resume) {
    const nlohmann::json cp = readCheckpoint(checkpoint, key);
    // the key fixed the scenarios and samples, so every level ran exactly this many times
    const std::size_t runs = context.scenes.size() * static_cast<std::size_t>(o.samples);
    for (const auto& level : cp.at("levels")) {
      const std::string at = "damaged checkpoint: level " + std::to_string(by_expert.size() + 1);
      auto damaged = [&](const std::string& why) {
        throw util::InputError(util::SourceLocation{checkpoint, 0, 0}, at + " " + why);
      };
      if (by_expert.size() >= levels.size())
        damaged("is beyond the " + std::to_string(levels.size()) + " levels of --noise " + o.noise);
      if (!level.is_array() || level.size() != 4 ||
          !std::all_of(level.begin(), level.end(),
                       [](const nlohmann::json& v) { return v.is_number_unsigned(); }))
        damaged("is not [runs, successes] x 2 in counts");
      const tuning::SuccessCount e{level[0].get<std::size_t>(), level[1].get<std::size_t>()},
          t{level[2].get<std::size_t>(), level[3].get<std::size_t>()};
      if (e.runs != runs || t.runs != runs)
        damaged("holds " + std::to_string(e.runs) + " and " + std::to_string(t.runs) +
                " runs, not the " + std::to_string(runs) + " of its scenarios x samples");
      if (e.successes > runs || t.successes > runs)
        damaged("holds more successes than runs");
      by_expert.push_back(e);
      by_tuned.push_back(t);
    }
  }
  // what this call runs, so that a resume is told from an evaluation started over
  std::fprintf(stderr, "nidplan evaluate: %zu of %zu noise levels to run in this call\n",
               levels.size() - by_expert.size(), levels.size());
  // a level the sampler cannot arrange is found before the trials of any
  for (std::size_t l = by_expert.size(); l < levels.size(); ++l)
    tuning::checkNoiseLevel(context, levels[l], o.samples, util::Rng::derive(o.seed, l));
  // both precisions at every level, the same perturbed scenes for both (same seeds)
  for (std::size_t l = by_expert.size(); l < levels.size(); ++l) {
    const std::uint64_t seed = util::Rng::derive(o.seed, l);
    by_expert.push_back(
        tuning::measureSuccess(context, expert, levels[l], o.samples, seed, o.threads));
    by_tuned.push_back(
        tuning::measureSuccess(context, tuned, levels[l], o.samples, seed, o.threads));
    nlohmann::json done = nlohmann::json::array();
    for (std::size_t k = 0; k < by_expert.size(); ++k)
      done.push_back(
          {by_expert[k].runs, by_expert[k].successes, by_tuned[k].runs, by_tuned[k].successes});
    fs::create_directories(out);
    util::writeFileAtomically(
        checkpoint, nlohmann::json{{"version", 1}, {"key", key}, {"levels", done}}.dump());
  }
  std::string csv = "noise,runs,expert_success,tuned_success\n";
  const relational::Domain& domain = context.domain;
  std::string rules_md;  // rows of the rules table, for the --rules-at levels
  util::PlotSeries se{"expert", {}, {}, true},
      st{o.tuned.empty() ? "tuned (= expert)" : "tuned", {}, {}, false};
  std::printf("%8s %6s %8s %8s\n", "noise", "runs", "expert", "tuned");
  for (std::size_t l = 0; l < levels.size(); ++l) {
    const std::size_t per_level = by_expert[l].runs;
    const double re = by_expert[l].rate(), rt = by_tuned[l].rate();
    char line[128];
    std::snprintf(line, sizeof line, "%g,%zu,%.6g,%.6g\n", levels[l], per_level, re, rt);
    csv += line;
    std::printf("%8.3f %6zu %8.3f %8.3f\n", levels[l], per_level, re, rt);
    se.x.push_back(levels[l]);
    se.y.push_back(re);
    st.x.push_back(levels[l]);
    st.y.push_back(rt);
    for (double at : o.rules_at)
      if (std::fabs(at - levels[l]) < 1e-9) {
        std::printf("  rule at noise %g: %s: %s  -> expert %.2f / tuned %.2f, noise %.2f / %.2f\n",
                    levels[l], expert.action().c_str(), expert.outcome().c_str(), re, rt, 1 - re,
                    1 - rt);
        if (!domain.rules.rules.empty()) {
          // thesis tables 5.4 and 5.5: the action's rule with the rates measured at this level
          auto rule = [&](double rate) {
            return tuning::ruleOnOneLine(
                tuning::rulesWithSuccessRate(domain.rules, domain.symbols, domain.objects,
                                             {expert.action(), expert.outcome(), rate}));
          };
          char level[32];
          std::snprintf(level, sizeof level, "%g", levels[l]);
          rules_md += std::string("| ") + level + " | `" + rule(re) + "` | `" + rule(rt) + "` |\n";
        }
      }
  }
  util::PlotOptions po;
  po.title = expert.action() + ": success rate under noise";
  po.x_label = "noise delta [m]";
  po.y_label = "success rate";
  std::vector<std::pair<std::string, std::string>> files = {
      {out + "/success_by_noise.csv", csv},
      {out + "/success_by_noise.svg", util::renderLinePlot({se, st}, po)}};
  if (!rules_md.empty())
    files.emplace_back(
        out + "/rules.md",
        "# " + expert.action() + ": the rule at the measured success rates\n\n" +
            "| noise | with the expert's precisions | with the tuned precisions |\n" +
            "|---|---|---|\n" + rules_md);
  fs::create_directories(out);  // only now: a failed run leaves no empty folder
  util::writeFilesAtomically(files);
  std::printf("wrote %s/success_by_noise.{csv,svg}%s (%s)\n", out.c_str(),
              rules_md.empty() ? "" : " and rules.md",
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
  sub->add_option("--noise", o->noise, "noise levels FROM:TO:STEP in metres")
      ->capture_default_str();
  sub->add_option("--samples", o->samples, "perturbed runs per scenario and level")
      ->capture_default_str();
  sub->add_option("--tuned", o->tuned,
                  "tuned precisions (from nidplan tune) to compare with the expert's");
  sub->add_option("--planner", o->planner, "aico, ompl or aico+ompl")->capture_default_str();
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
