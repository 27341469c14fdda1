#include "nidplan/agent/rule_export.h"

#include <cstdio>
#include <filesystem>
#include <memory>
#include <optional>

#include "nidplan/agent/primitive_folder.h"
#include "nidplan/relational/io/prada_files.h"
#include "nidplan/tuning/primitive_trials.h"
#include "nidplan/tuning/rate_checkpoint.h"
#include "nidplan/tuning/scenario_noise.h"
#include "nidplan/tuning/success_rate_export.h"
#include "nidplan/tuning/trial_inputs_key.h"
#include "nidplan/util/atomic_file.h"
#include "nidplan/util/error.h"
#include "nidplan/util/random.h"
#include "nidplan/util/stop_request.h"

namespace nidplan::agent {

namespace {

// The files the export reads, which its target must not replace: the primitives, their tuned
// precisions and the domain's files but rules.dat (writing that is the export in place).
std::vector<std::string> inputFiles(const RuleExportSettings& s,
                                    const std::vector<FolderPrimitive>& primitives) {
  std::vector<std::string> inputs = primitiveInputFiles(primitives, s.tuned);
  inputs.insert(inputs.end(), {s.domain + "/symbols.dat", s.domain + "/state.dat",
                               s.domain + "/reward.dat", s.domain + "/objects.dat"});
  return inputs;
}

// What a scene offers a primitive's arguments: its targets, and whether the hand holds one.
struct SceneArguments {
  std::size_t targets = 0;
  bool holds = false;
};

SceneArguments argumentsOf(const motion::Scene& scene) {
  SceneArguments a;
  for (const motion::SceneObject& o : scene.objects) {
    a.targets += o.role == motion::ObjectRole::Target;
    a.holds = a.holds || o.role == motion::ObjectRole::Held;
  }
  return a;
}

// Each primitive's scenario files: its own, or those of the user's that are for it. A user's
// scenario no primitive is for is refused: it would be measured for nothing, in silence.
std::vector<std::vector<std::string>> scenariosOfPrimitives(
    const RuleExportSettings& s, const std::vector<FolderPrimitive>& primitives) {
  std::vector<std::vector<std::string>> out;
  if (s.scenarios.empty()) {
    for (const FolderPrimitive& fp : primitives)
      out.push_back(fp.primitive.scenarioFiles());
    return out;
  }
  out.resize(primitives.size());
  for (const std::string& file : tuning::expandScenarioPaths(s.scenarios)) {
    const motion::Scene scene = motion::Scene::fromFile(file);
    bool used = false;
    for (std::size_t i = 0; i < primitives.size(); ++i)
      if (scenarioIsFor(primitives[i].primitive, scene)) {
        out[i].push_back(file);
        used = true;
      }
    if (!used) {
      std::string actions;
      for (const FolderPrimitive& fp : primitives)
        actions += (actions.empty() ? "" : ", ") + fp.primitive.action() + " (" +
                   std::to_string(fp.primitive.arguments().size() -
                                  (fp.primitive.heldArgument().empty() ? 0 : 1)) +
                   (fp.primitive.heldArgument().empty() ? " targets, nothing in the hand)"
                                                        : " targets and an object in the hand)");
      const SceneArguments a = argumentsOf(scene);
      throw util::InputError(util::SourceLocation{file, 0, 0},
                             "no primitive of " + s.primitives + " is for this scenario: it has " +
                                 std::to_string(a.targets) + " targets and " +
                                 (a.holds ? "an object" : "nothing") + " in the hand; " + actions);
    }
  }
  return out;
}

// What the measurements depend on: each primitive's trials' inputs (none for a primitive that
// no scenario is for), the noise, the samples and the seed.
std::string exportKey(const RuleExportSettings& s, const std::vector<FolderPrimitive>& primitives,
                      const std::vector<std::vector<std::string>>& scenarios,
                      const std::vector<std::optional<tuning::TrialContext>>& contexts,
                      int samples) {
  std::string key;
  for (std::size_t i = 0; i < primitives.size(); ++i) {
    const motion::MotionPrimitive& p = primitives[i].primitive;
    if (!contexts[i]) {
      key += "primitive " + p.action() + " unmeasured;";
      continue;
    }
    std::vector<std::string> extra;
    if (const auto tuned = s.tuned.find(p.action()); tuned != s.tuned.end())
      extra.push_back(tuned->second);
    key += tuning::trialInputsKey({s.trial.planner, p.file(), scenarios[i], s.domain, extra},
                                  s.trial, p, *contexts[i]) +
           ";";
  }
  char rest[160];
  std::snprintf(rest, sizeof rest, "noise %.17g;samples %d;seed %llu;perturbation %d", s.noise,
                samples, static_cast<unsigned long long>(s.seed), tuning::kPerturbationVersion);
  return key + rest;
}

}  // namespace

std::string exportCheckpoint(const std::string& target) {
  return target + ".checkpoint.json";
}

bool scenarioIsFor(const motion::MotionPrimitive& primitive, const motion::Scene& scene) {
  const SceneArguments a = argumentsOf(scene);
  const bool held = !primitive.heldArgument().empty();
  return a.holds == held && a.targets + (held ? 1 : 0) == primitive.arguments().size();
}

std::vector<MeasuredRate> exportRules(const RuleExportSettings& s,
                                      const std::function<void(const MeasuredRate&)>& measured) {
  const std::string symbols_file = s.domain + "/symbols.dat", rules_file = s.domain + "/rules.dat";
  const relational::SymbolTable symbols =
      relational::io::readSymbols(util::readFile(symbols_file), symbols_file);
  relational::ObjectTable objects;
  relational::RuleSet rules =
      relational::io::readRules(util::readFile(rules_file), rules_file, symbols, objects);
  const int samples = s.samples > 0 ? s.samples : (s.noise > 0.0 ? 10 : 1);
  util::checkWritable(s.target);  // before the trials, which take a while
  const std::vector<FolderPrimitive> primitives =
      loadPrimitiveFolder(s.primitives, s.tuned, symbols);
  util::checkNotAnInput(s.target, inputFiles(s, primitives));
  if (primitives.empty())
    throw util::InputError(s.primitives + ": no primitive executes an action of " + symbols_file);
  // every primitive's scenarios loaded, and drawn under the noise, before the first trial
  const std::vector<std::vector<std::string>> scenarios = scenariosOfPrimitives(s, primitives);
  std::vector<std::optional<tuning::TrialContext>> contexts;
  for (std::size_t i = 0; i < primitives.size(); ++i) {
    const FolderPrimitive& fp = primitives[i];
    const motion::MotionPrimitive& p = fp.primitive;
    contexts.emplace_back();
    if (scenarios[i].empty())
      continue;  // none of the user's scenarios is for it
    // the action's rule is the one in the domain folder, whatever domain the primitive names
    contexts.back() = tuning::TrialContext::load(p, scenarios[i], s.domain, s.trial);
    util::checkNotAnInput(s.target, tuning::sceneFiles(scenarios[i], *contexts.back()));
    tuning::checkNoiseLevel(*contexts.back(), s.noise, samples,
                            util::Rng::derive(s.seed, fp.file_index));
  }
  // under mpirun the worker ranks serve the trials here and return when rank 0 is done
  tuning::SuccessTrials trials;
  std::vector<std::size_t> index(primitives.size(), 0);
  for (std::size_t i = 0; i < primitives.size(); ++i)
    if (contexts[i]) {
      index[i] = trials.size();
      trials.add(*contexts[i], primitives[i].primitive);
    }
  const std::unique_ptr<util::TrialExecutor> executor = util::makeTrialExecutor(
      s.threads, [&trials](const std::string& trial) { return trials.serve(trial); });
  if (!executor)
    return {};
  const std::string checkpoint = exportCheckpoint(s.target);
  util::checkWritable(checkpoint);
  const std::string key = exportKey(s, primitives, scenarios, contexts, samples);
  std::vector<tuning::SuccessCount> counts;
  if (s.resume)
    counts = tuning::resumedRates(checkpoint, "export-rules", key, primitives.size());
  std::vector<MeasuredRate> out;
  std::vector<tuning::SuccessRate> rates;
  for (std::size_t i = 0; i < primitives.size(); ++i) {
    const FolderPrimitive& fp = primitives[i];
    const motion::MotionPrimitive& p = fp.primitive;
    const std::size_t runs =
        contexts[i] ? contexts[i]->scenes.size() * static_cast<std::size_t>(samples) : 0;
    if (i < counts.size() && counts[i].runs != runs)
      throw util::InputError(util::SourceLocation{checkpoint, 0, 0},
                             "damaged checkpoint: " + std::to_string(counts[i].runs) + " runs of " +
                                 p.action() + ", not its " + std::to_string(runs));
    if (i >= counts.size()) {
      counts.push_back(contexts[i] ? trials.measure(*executor, index[i], s.noise, samples,
                                                    util::Rng::derive(s.seed, fp.file_index))
                                   : tuning::SuccessCount{});
      tuning::writeRateCheckpoint(checkpoint, "export-rules", key, counts);
      util::stopIfAsked(checkpoint + " holds the rates of " + std::to_string(counts.size()) +
                        " of " + std::to_string(primitives.size()) +
                        " primitives: the same command with --resume continues it");
    }
    const tuning::SuccessCount& c = counts[i];
    if (contexts[i])
      rates.push_back({p.action(), p.outcome(), c.rate()});
    out.push_back({p.action(), p.outcome(), c.runs, c.unstable, c.rate()});
    if (measured)
      measured(out.back());
  }
  tuning::applySuccessRates(rules, symbols, rates);
  util::writeFileAtomically(s.target, relational::io::writeRules(rules, symbols, objects));
  std::filesystem::remove(checkpoint);  // the rules hold what it did
  return out;
}

}  // namespace nidplan::agent
