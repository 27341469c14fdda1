#include "nidplan/tuning/noise_evaluation.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <sstream>
#include <utility>

#include "checkpoint_file.h"
#include "nidplan/motion/motion_report.h"
#include "nidplan/tuning/scenario_noise.h"
#include "nidplan/tuning/success_rate_export.h"
#include "nidplan/tuning/trial_inputs_key.h"
#include "nidplan/util/atomic_file.h"
#include "nidplan/util/error.h"
#include "nidplan/util/json_integer.h"
#include "nidplan/util/key_difference.h"
#include "nidplan/util/random.h"
#include "nidplan/util/stop_request.h"
#include "nidplan/util/svg_plot.h"

namespace nidplan::tuning {

namespace {

namespace fs = std::filesystem;
using nlohmann::json;

bool sameLevel(double a, double b) {
  return std::fabs(a - b) < 1e-9;
}

// "0.67 [0.35, 0.88]": a rate with its Wilson 95% interval.
std::string rateText(const SuccessCount& c) {
  const auto [low, high] = c.wilson95();
  char text[48];
  std::snprintf(text, sizeof text, "%.2f [%.2f, %.2f]", c.rate(), low, high);
  return text;
}

detail::CheckpointFile checkpointFile(const std::string& out) {
  return {out + "/checkpoint-evaluate.json", "evaluate",
          "an evaluation stopped before its first level leaves none"};
}

// What the levels' runs depend on: the trials' inputs and the evaluation's own settings.
std::string evaluationKey(const NoiseEvaluationSettings& s, const motion::MotionPrimitive& expert,
                          const TrialContext& context) {
  std::vector<std::string> extra;
  if (!s.tuned_file.empty())
    extra.push_back(s.tuned_file);
  for (const ComparedPrecisions& c : s.compared)  // their files' contents, as the tuned one's
    extra.push_back(c.file);
  return trialInputsKey({s.planner, s.primitive_file, s.scenarios, s.domain, extra}, s.trial,
                        expert, context) +
         ";noise " + s.noise + ";samples " + std::to_string(s.samples) + ";seed " +
         std::to_string(s.seed) + ";perturbation " + std::to_string(kPerturbationVersion) +
         (s.compared.empty() ? "" : ";compared " + std::to_string(s.compared.size()));
}

void writeCheckpoint(const detail::CheckpointFile& file, const std::string& key,
                     const std::vector<NoiseLevelResult>& done) {
  json levels = json::array();
  for (const NoiseLevelResult& l : done) {
    json level = {l.expert.runs, l.expert.successes, l.expert.unstable,
                  l.tuned.runs,  l.tuned.successes,  l.tuned.unstable};
    for (const SuccessCount& c : l.compared)
      for (std::size_t v : {c.runs, c.successes, c.unstable})
        level.push_back(v);
    levels.push_back(std::move(level));
  }
  file.write(json{{"version", 2}, {"key", key}, {"levels", levels}});
}

// Thesis tables 5.4 and 5.5: the action's rule with the rates measured at each rules_at level.
std::vector<RuleAtNoise> rulesAtLevels(const NoiseEvaluationSettings& s,
                                       const NoiseEvaluationResult& r,
                                       const relational::Domain& domain) {
  std::vector<RuleAtNoise> out;
  auto rule = [&](double rate) {
    if (domain.rules.rules.empty())
      return std::string();
    return ruleOnOneLine(rulesWithSuccessRate(domain.rules, domain.symbols, domain.objects,
                                              {r.action, r.outcome, rate}));
  };
  for (const NoiseLevelResult& l : r.levels)
    for (double at : s.rules_at)
      if (sameLevel(at, l.noise)) {
        const double re = l.expert.rate(), rt = l.tuned.rate();
        RuleAtNoise at_level{l.noise,  re,      rt,         rule(re), rule(rt),
                             l.expert, l.tuned, l.compared, {}};
        for (const SuccessCount& c : l.compared)
          at_level.compared_rules.push_back(rule(c.rate()));
        out.push_back(std::move(at_level));
      }
  return out;
}

std::vector<std::pair<std::string, std::string>> outputFiles(const NoiseEvaluationSettings& s,
                                                             const NoiseEvaluationResult& r) {
  // each rate with its Wilson 95% interval; the compared precisions' columns after the others
  std::string csv =
      "noise,runs,expert_success,tuned_success,expert_low,expert_high,tuned_low,tuned_high";
  for (const ComparedPrecisions& c : s.compared)
    csv += "," + c.label + "_success," + c.label + "_low," + c.label + "_high";
  csv += "\n";
  std::vector<util::PlotSeries> series = {
      {"expert", {}, {}, true},
      {s.tuned_file.empty() ? "tuned (= expert)" : "tuned", {}, {}, false}};
  for (const ComparedPrecisions& c : s.compared)
    series.push_back({c.label, {}, {}, false});
  auto number = [](double v) {
    char text[32];
    std::snprintf(text, sizeof text, "%.6g", v);
    return std::string(text);
  };
  for (const NoiseLevelResult& l : r.levels) {
    const auto [el, eh] = l.expert.wilson95();
    const auto [tl, th] = l.tuned.wilson95();
    char line[192];
    std::snprintf(line, sizeof line, "%g,%zu,%.6g,%.6g,%.6g,%.6g,%.6g,%.6g", l.noise, l.expert.runs,
                  l.expert.rate(), l.tuned.rate(), el, eh, tl, th);
    csv += line;
    std::vector<const SuccessCount*> counts = {&l.expert, &l.tuned};
    for (const SuccessCount& c : l.compared) {
      const auto [low, high] = c.wilson95();
      csv += "," + number(c.rate()) + "," + number(low) + "," + number(high);
      counts.push_back(&c);
    }
    csv += "\n";
    for (std::size_t i = 0; i < series.size(); ++i) {
      const auto [low, high] = counts[i]->wilson95();
      series[i].x.push_back(l.noise);
      series[i].y.push_back(counts[i]->rate());
      series[i].low.push_back(low);
      series[i].high.push_back(high);
    }
  }
  util::PlotOptions po;
  po.title = r.action + ": success rate under noise (bands: Wilson 95%)";
  po.x_label = "noise delta [m]";
  po.y_label = "success rate";
  std::vector<std::pair<std::string, std::string>> files = {
      {r.out + "/success_by_noise.csv", csv},
      {r.out + "/success_by_noise.svg", util::renderLinePlot(series, po)}};
  std::string rows;
  for (const RuleAtNoise& rule : r.rules)
    if (!rule.expert_rule.empty()) {
      char level[32];
      std::snprintf(level, sizeof level, "%g", rule.noise);
      rows += std::string("| ") + level + " | " + rateText(rule.expert) + " | `" +
              rule.expert_rule + "` | " + rateText(rule.tuned) + " | `" + rule.tuned_rule + "` |";
      for (std::size_t i = 0; i < rule.compared.size(); ++i)
        rows += " " + rateText(rule.compared[i]) + " | `" + rule.compared_rules[i] + "` |";
      rows += "\n";
    }
  if (!rows.empty()) {
    std::string head =
        "| noise | expert s [95%] | with the expert's precisions | tuned s [95%] | "
        "with the tuned precisions |";
    std::string rule_line = "|---|---|---|---|---|";
    for (const ComparedPrecisions& c : s.compared) {
      head += " " + c.label + " s [95%] | with the " + c.label + " precisions |";
      rule_line += "---|---|";
    }
    files.emplace_back(r.out + "/rules.md", "# " + r.action +
                                                ": the rule at the measured success rates\n\n" +
                                                head + "\n" + rule_line + "\n" + rows);
  }
  return files;
}

// A compared set's label names CSV columns and plot lines: a plain word, unique.
void checkComparedLabels(const std::vector<ComparedPrecisions>& compared) {
  for (std::size_t i = 0; i < compared.size(); ++i) {
    const std::string& label = compared[i].label;
    const bool plain = !label.empty() && std::all_of(label.begin(), label.end(), [](char c) {
      return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-';
    });
    if (!plain)
      throw util::InputError("--compare LABEL=FILE: the label '" + label +
                             "' must be letters, digits, '_' or '-'");
    if (label == "expert" || label == "tuned" || label == "noise")
      throw util::InputError("--compare: the label '" + label + "' is taken by a column");
    for (std::size_t j = 0; j < i; ++j)
      if (compared[j].label == label)
        throw util::InputError("--compare: the label '" + label + "' is given twice");
  }
}

}  // namespace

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

std::vector<NoiseLevelResult> resumedNoiseLevels(const std::string& out, const std::string& key,
                                                 const std::vector<double>& levels,
                                                 std::size_t runs_per_level,
                                                 const std::string& range, std::size_t compared) {
  const detail::CheckpointFile file = checkpointFile(out);
  json cp;
  try {
    cp = file.read();
    if (util::jsonInteger<int>(cp["version"]) == 1)  // its levels lack the physics-unstable counts
      throw file.error(
          "a checkpoint of an earlier nidplan (version 1, without the counts of physics-unstable "
          "runs): run the evaluation again without --resume");
    if (util::jsonInteger<int>(cp["version"]) != 2 || !cp.contains("levels") ||
        !cp["levels"].is_array())
      throw file.error("not a checkpoint of nidplan evaluate");
    const std::string was = cp.value("key", std::string());
    if (was != key) {
      const std::string what = util::keyDifference(was, key);
      throw file.error("the checkpoint belongs to an evaluation with other settings" +
                       (what.empty() ? std::string() : ": " + what) + plannerHint(what));
    }
  } catch (const json::exception& e) {
    throw file.error(std::string("not a checkpoint: ") + e.what());
  }
  std::vector<NoiseLevelResult> done;
  for (const auto& level : cp.at("levels")) {
    const std::string at = "damaged checkpoint: level " + std::to_string(done.size() + 1);
    auto damaged = [&](const std::string& why) { throw file.error(at + " " + why); };
    if (done.size() >= levels.size())
      damaged("is beyond the " + std::to_string(levels.size()) + " levels of --noise " + range);
    const std::size_t sets = 2 + compared;  // expert, tuned, then the compared ones
    if (!level.is_array() || level.size() != 3 * sets ||
        !std::all_of(level.begin(), level.end(),
                     [](const json& v) { return v.is_number_unsigned(); }))
      damaged("is not [runs, successes, physics unstable] x " + std::to_string(sets) +
              " in counts");
    std::vector<SuccessCount> counts;
    for (std::size_t k = 0; k < sets; ++k)
      counts.push_back({util::jsonInteger<std::size_t>(level[3 * k]),
                        util::jsonInteger<std::size_t>(level[3 * k + 1]),
                        util::jsonInteger<std::size_t>(level[3 * k + 2])});
    for (const SuccessCount& c : counts) {
      if (c.runs != runs_per_level)
        damaged("holds " + std::to_string(c.runs) + " runs of a precision, not the " +
                std::to_string(runs_per_level) + " of its scenarios x samples");
      if (c.successes > runs_per_level)
        damaged("holds more successes than runs");
      if (c.unstable > runs_per_level)
        damaged("holds more physics-unstable runs than runs");
    }
    done.push_back({levels[done.size()], counts[0], counts[1],
                    std::vector<SuccessCount>(counts.begin() + 2, counts.end())});
  }
  return done;
}

NoiseEvaluationResult evaluateUnderNoise(
    const NoiseEvaluationSettings& s,
    const std::function<void(std::size_t to_run, std::size_t total)>& started) {
  const motion::MotionPrimitive expert = motion::MotionPrimitive::fromFile(s.primitive_file);
  motion::MotionPrimitive tuned = expert;
  if (!s.tuned_file.empty())
    motion::applyPrecisionsFile(tuned, s.tuned_file);
  const TrialContext context = TrialContext::load(expert, s.scenarios, s.domain, s.trial);
  // under mpirun the worker ranks serve the trials here and return when rank 0 is done
  checkComparedLabels(s.compared);
  std::vector<motion::MotionPrimitive> compared;
  for (const ComparedPrecisions& c : s.compared) {
    compared.push_back(expert);
    motion::applyPrecisionsFile(compared.back(), c.file);
  }
  SuccessTrials trials;
  trials.add(context, expert);
  trials.add(context, tuned);
  for (const motion::MotionPrimitive& c : compared)
    trials.add(context, c);
  const std::unique_ptr<util::TrialExecutor> executor = util::makeTrialExecutor(
      s.threads, [&trials](const std::string& trial) { return trials.serve(trial); });
  if (!executor)
    return {};
  if (s.samples < 1)
    throw util::InputError("--samples must be at least 1");
  const std::vector<double> levels = noiseLevels(s.noise);
  for (double at : s.rules_at)
    if (std::none_of(levels.begin(), levels.end(), [at](double l) { return sameLevel(at, l); }))
      throw util::InputError("--rules-at " + std::to_string(at) + " is not one of the --noise " +
                             "levels (" + s.noise + ")");
  NoiseEvaluationResult r;
  r.action = expert.action();
  r.outcome = expert.outcome();
  r.out = s.out.empty() ? "evaluate-" + fs::path(s.primitive_file).stem().string() : s.out;
  for (const char* name : {"/success_by_noise.csv", "/success_by_noise.svg", "/rules.md"})
    util::checkWritable(r.out + name, true);  // the folder is made at the end
  const detail::CheckpointFile checkpoint = checkpointFile(r.out);
  util::checkWritable(checkpoint.path(), true);

  const std::string key = evaluationKey(s, expert, context);
  if (s.resume)
    r.levels = resumedNoiseLevels(r.out, key, levels,
                                  context.scenes.size() * static_cast<std::size_t>(s.samples),
                                  s.noise, s.compared.size());
  if (started)
    started(levels.size() - r.levels.size(), levels.size());
  // a level the sampler cannot arrange is found before the trials of any
  for (std::size_t l = r.levels.size(); l < levels.size(); ++l)
    checkNoiseLevel(context, levels[l], s.samples, util::Rng::derive(s.seed, l));
  // every precision at every level, the same perturbed scenes for all (same seeds)
  for (std::size_t l = r.levels.size(); l < levels.size(); ++l) {
    const std::uint64_t seed = util::Rng::derive(s.seed, l);
    NoiseLevelResult level{levels[l],
                           trials.measure(*executor, 0, levels[l], s.samples, seed),
                           trials.measure(*executor, 1, levels[l], s.samples, seed),
                           {}};
    for (std::size_t c = 0; c < compared.size(); ++c)
      level.compared.push_back(trials.measure(*executor, 2 + c, levels[l], s.samples, seed));
    r.levels.push_back(std::move(level));
    writeCheckpoint(checkpoint, key, r.levels);
    util::stopIfAsked(checkpoint.path() + " holds " + std::to_string(r.levels.size()) + " of " +
                      std::to_string(levels.size()) +
                      " levels: the same command with --resume continues it");
  }
  r.rules = rulesAtLevels(s, r, context.domain);
  const auto files = outputFiles(s, r);
  r.rules_file = files.size() > 2;
  fs::create_directories(r.out);  // only now: a failed run leaves no empty folder
  util::writeFilesAtomically(files);
  return r;
}

}  // namespace nidplan::tuning
