#include "nidplan/agent/rule_export.h"

#include "nidplan/agent/primitive_folder.h"
#include "nidplan/relational/io/prada_files.h"
#include "nidplan/tuning/primitive_trials.h"
#include "nidplan/tuning/scenario_noise.h"
#include "nidplan/tuning/success_rate_export.h"
#include "nidplan/tuning/trial_inputs_key.h"
#include "nidplan/util/atomic_file.h"
#include "nidplan/util/error.h"
#include "nidplan/util/random.h"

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

}  // namespace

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
  // every primitive's scenarios loaded, and drawn under the noise, before the first trial
  std::vector<tuning::TrialContext> contexts;
  for (const FolderPrimitive& fp : primitives) {
    const motion::MotionPrimitive& p = fp.primitive;
    // the action's rule is the one in the domain folder, whatever domain the primitive names
    contexts.push_back(tuning::TrialContext::load(p, p.scenarioFiles(), s.domain, s.trial));
    util::checkNotAnInput(s.target, tuning::sceneFiles(p.scenarioFiles(), contexts.back()));
    tuning::checkNoiseLevel(contexts.back(), s.noise, samples,
                            util::Rng::derive(s.seed, fp.file_index));
  }
  std::vector<MeasuredRate> out;
  std::vector<tuning::SuccessRate> rates;
  for (std::size_t i = 0; i < primitives.size(); ++i) {
    const FolderPrimitive& fp = primitives[i];
    const motion::MotionPrimitive& p = fp.primitive;
    const tuning::SuccessCount c = tuning::measureSuccess(
        contexts[i], p, s.noise, samples, util::Rng::derive(s.seed, fp.file_index), s.threads);
    rates.push_back({p.action(), p.outcome(), c.rate()});
    out.push_back({p.action(), p.outcome(), c.runs, c.rate()});
    if (measured)
      measured(out.back());
  }
  if (rates.empty())
    throw util::InputError(s.primitives + ": no primitive executes an action of " + symbols_file);
  tuning::applySuccessRates(rules, symbols, rates);
  util::writeFileAtomically(s.target, relational::io::writeRules(rules, symbols, objects));
  return out;
}

}  // namespace nidplan::agent
