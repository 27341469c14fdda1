#include "nidplan/agent/loop_checkpoint.h"

#include <cstdio>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "nidplan/relational/io/prada_files.h"
#include "nidplan/tuning/scenario_noise.h"
#include "nidplan/tuning/trial_inputs_key.h"
#include "nidplan/util/atomic_file.h"
#include "nidplan/util/error.h"
#include "nidplan/util/json_integer.h"
#include "nidplan/util/key_difference.h"
#include "nidplan/util/random.h"

namespace nidplan::agent {

namespace {

using nlohmann::json;

constexpr int kVersion = 1;

util::InputError checkpointError(const std::string& path, const std::string& message) {
  return util::InputError(util::SourceLocation{path, 0, 0}, message);
}

json actionJson(const relational::GroundAction& a) {
  json out = json::array({a.symbol});
  for (std::size_t i = 0; i < a.arity; ++i)
    out.push_back(a.args[i]);
  return out;
}

json stepJson(const LoopStep& s, const relational::Domain& d) {
  return {{"before", relational::io::writeStateLiterals(s.before, d.symbols, d.objects)},
          {"action", actionJson(s.action)},
          {"action_text", s.action_text},
          {"after", relational::io::writeStateLiterals(s.after, d.symbols, d.objects)},
          {"observed_change", s.observed_change},
          {"observed_outcome", s.observed_outcome},
          {"desired_outcome", s.desired_outcome},
          {"predicted_probability", s.predicted_probability},
          {"decision_seconds", s.decision_seconds},
          {"motion_seconds", s.plan.seconds},
          {"physics_seconds", s.physics_seconds},
          {"scenario", s.scenario}};
}

json trialJson(const CheckpointedTrial& c, const relational::Domain& d) {
  const LoopResult& r = c.trial.result;
  json steps = json::array();
  for (const LoopStep& s : r.steps)
    steps.push_back(stepJson(s, d));
  return {{"seed", c.trial.seed},
          {"status", static_cast<int>(r.status)},
          {"reason", r.reason},
          {"start", relational::io::writeStateLiterals(r.start, d.symbols, d.objects)},
          {"final", relational::io::writeStateLiterals(r.final_state, d.symbols, d.objects)},
          {"start_difference", r.start_difference},
          {"unmapped_objects", r.unmapped_objects},
          {"steps", steps},
          {"extra", c.extra}};
}

// Reads the parts of a checkpointed trial back; nlohmann's exceptions for a wrong type.
class TrialReader {
 public:
  TrialReader(const std::string& path, const relational::Domain& domain)
      : path_(path), domain_(domain), objects_(domain.objects) {}

  CheckpointedTrial read(const json& t, const std::string& at) {
    CheckpointedTrial c;
    c.trial.seed = util::jsonInteger<std::uint64_t>(t.at("seed"));
    const int status = util::jsonInteger<int>(t.at("status"));
    if (status < 0 || status > static_cast<int>(LoopStatus::PlannerStopped))
      throw checkpointError(path_, at + " has no status " + std::to_string(status));
    LoopResult& r = c.trial.result;
    r.status = static_cast<LoopStatus>(status);
    r.reason = t.at("reason").get<std::string>();
    r.start = state(t.at("start"));
    r.final_state = state(t.at("final"));
    r.start_difference = t.at("start_difference").get<std::string>();
    r.unmapped_objects = t.at("unmapped_objects").get<std::vector<std::string>>();
    for (const json& s : t.at("steps"))
      r.steps.push_back(step(s, at + ", step " + std::to_string(r.steps.size() + 1)));
    c.extra = t.at("extra").get<std::string>();
    return c;
  }

 private:
  relational::State state(const json& text) {
    return relational::io::readState(text.get<std::string>(), path_, domain_.symbols, objects_,
                                     relational::io::NewObjects::Reject);
  }

  relational::GroundAction action(const json& a, const std::string& at) const {
    relational::GroundAction g;
    const std::size_t arity = a.size() - 1;
    g.symbol = util::jsonInteger<relational::SymbolId>(a.at(0));
    if (g.symbol >= domain_.symbols.size() ||
        domain_.symbols[g.symbol].kind != relational::SymbolKind::Action ||
        static_cast<std::size_t>(domain_.symbols[g.symbol].arity) != arity)
      throw checkpointError(path_, at + ": its action is not one of the domain's");
    g.arity = static_cast<std::uint8_t>(arity);
    for (std::size_t i = 0; i < arity; ++i) {
      g.args[i] = util::jsonInteger<relational::ObjectIndex>(a.at(i + 1));
      if (g.args[i] >= domain_.objects.size())
        throw checkpointError(path_, at + ": its action names no object of the domain");
    }
    return g;
  }

  LoopStep step(const json& s, const std::string& at) {
    LoopStep out;
    out.before = state(s.at("before"));
    out.action = action(s.at("action"), at);
    out.action_text = s.at("action_text").get<std::string>();
    out.after = state(s.at("after"));
    out.observed_change = s.at("observed_change").get<std::string>();
    out.observed_outcome = util::jsonInteger<int>(s.at("observed_outcome"));
    out.desired_outcome = util::jsonInteger<int>(s.at("desired_outcome"));
    out.predicted_probability = s.at("predicted_probability").get<double>();
    out.decision_seconds = s.at("decision_seconds").get<double>();
    out.plan.seconds = s.at("motion_seconds").get<double>();
    out.physics_seconds = s.at("physics_seconds").get<double>();
    // absent from checkpoints written before the loop kept its scenes
    out.scenario = s.value("scenario", std::string());
    return out;
  }

  const std::string& path_;
  const relational::Domain& domain_;
  relational::ObjectTable objects_;  // the domain's: readState takes them to extend
};

}  // namespace

std::string loopTrialsKey(const planning::Planner& planner, const LoopSettings& settings,
                          double noise, const std::vector<std::string>& files) {
  std::string key = "planner " + planner.name() + ";";
  auto add = [&key](const std::string& owner, const util::ParameterSet& set) {
    for (const util::Parameter& p : set) {
      char item[160];
      std::snprintf(item, sizeof item, "%s %s=%.17g;", owner.c_str(), p.name.c_str(), p.value());
      key += item;
    }
  };
  add(planner.name(), planner.parameters());
  key += "motion " + settings.trial.planner + ";physics " +
         std::to_string(sim::physicsVersion(settings.trial)) + ";";
  add("aico", settings.trial.aico.parameters());
  add("ompl", settings.trial.ompl.parameters());
  char rest[200];
  std::snprintf(rest, sizeof rest,
                "max steps %d;decision seconds %.17g;samples %zu;noise %.17g;seed %llu;"
                "perturbation %d;",
                settings.max_steps, settings.budget.seconds, settings.budget.samples, noise,
                static_cast<unsigned long long>(settings.seed), tuning::kPerturbationVersion);
  return key + rest + "hold " + settings.hold_link + ";inputs " + tuning::filesHash(files);
}

void writeLoopCheckpoint(const std::string& path, const std::string& key,
                         const std::vector<CheckpointedTrial>& trials,
                         const relational::Domain& domain) {
  json all = json::array();
  for (const CheckpointedTrial& c : trials)
    all.push_back(trialJson(c, domain));
  const std::filesystem::path folder = std::filesystem::path(path).parent_path();
  if (!folder.empty())
    std::filesystem::create_directories(folder);
  util::writeFileAtomically(path,
                            json{{"version", kVersion}, {"key", key}, {"trials", all}}.dump());
}

std::string checkpointedTrialText(const CheckpointedTrial& trial,
                                  const relational::Domain& domain) {
  return trialJson(trial, domain).dump();
}

CheckpointedTrial readCheckpointedTrial(const std::string& text, const relational::Domain& domain,
                                        const std::string& where) {
  try {
    return TrialReader(where, domain).read(json::parse(text), "a trial's result");
  } catch (const json::exception& e) {
    throw checkpointError(where, std::string("a trial's result: ") + e.what());
  }
}

std::vector<CheckpointedTrial> resumedLoopTrials(const std::string& path, const std::string& key,
                                                 const relational::Domain& domain,
                                                 const LoopSettings& settings, std::size_t max) {
  if (!std::filesystem::exists(path))
    throw checkpointError(path,
                          "no checkpoint to resume (a run stopped before its first trial ended "
                          "leaves none: start it again without --resume)");
  json cp;
  try {
    cp = json::parse(util::readFile(path));
  } catch (const json::exception& e) {
    throw checkpointError(path, std::string("not a checkpoint: ") + e.what());
  }
  if (!cp.is_object() || cp.value("version", 0) != kVersion || !cp.contains("key") ||
      !cp["key"].is_string() || !cp.contains("trials") || !cp["trials"].is_array())
    throw checkpointError(path, "not a checkpoint of nidplan run");
  const std::string was = cp["key"].get<std::string>();
  if (was != key) {
    const std::string what = util::keyDifference(was, key);
    throw checkpointError(path, "the checkpoint belongs to a run with other settings" +
                                    (what.empty() ? std::string() : ": " + what));
  }
  std::vector<CheckpointedTrial> out;
  TrialReader reader(path, domain);
  for (const json& t : cp["trials"]) {
    const std::string at = "damaged checkpoint: trial " + std::to_string(out.size() + 1);
    if (out.size() >= max)
      throw checkpointError(path, at + " is beyond the run's " + std::to_string(max));
    try {
      out.push_back(reader.read(t, at));
    } catch (const json::exception& e) {
      throw checkpointError(path, at + ": " + e.what());
    }
    if (out.back().trial.seed != util::Rng::derive(settings.seed, out.size() - 1))
      throw checkpointError(path, at + " has another seed than the run's trial");
  }
  return out;
}

}  // namespace nidplan::agent
