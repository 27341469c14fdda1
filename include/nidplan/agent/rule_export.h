#pragma once
// Rule export as one call (thesis chapter V, table 5.3): each primitive of a folder is tried on
// its scenarios (optionally perturbed by noise), and its measured success rate s is written
// into the rule of the action it executes: the desired outcome gets s, noise 1 - s.

#include <cstdint>
#include <functional>
#include <map>
#include <string>

#include "nidplan/sim/primitive_trial.h"

namespace nidplan::agent {

struct RuleExportSettings {
  std::string domain;                        // folder with symbols.dat and rules.dat
  std::string primitives;                    // folder of primitive files
  std::map<std::string, std::string> tuned;  // action -> precisions file
  double noise = 0.0;                        // U(-noise, noise) on the objects' x and y, in metres
  int samples = 0;                           // runs per scenario; 0: 1 without noise, 10 with
  sim::TrialSettings trial;
  std::uint64_t seed = 1;
  std::size_t threads = 0;  // 0: all cores; the results are the same for any number
  std::string target;       // the rules file to write (the domain's own rules.dat: in place)
};

struct MeasuredRate {
  std::string action, outcome;  // the primitive's action and its desired outcome
  std::size_t runs = 0;
  double rate = 0.0;
};

/// Measures every primitive of the domain's actions and writes the rules to settings.target
/// (atomically). `measured` is told each rate as it is known. util::InputError, before the
/// first trial, for bad inputs, a target that is one of the inputs (other than the domain's
/// rules.dat), a noise level the sampler cannot arrange, or no primitive for the domain.
std::vector<MeasuredRate> exportRules(
    const RuleExportSettings& settings,
    const std::function<void(const MeasuredRate&)>& measured = {});

}  // namespace nidplan::agent
