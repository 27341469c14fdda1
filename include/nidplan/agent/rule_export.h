#pragma once
// Rule export as one call (thesis chapter V, table 5.3): each primitive of a folder is tried on
// its scenarios (optionally perturbed by noise), and its measured success rate s is written
// into the rule of the action it executes: the desired outcome gets s, noise 1 - s.

#include <cstdint>
#include <functional>
#include <map>
#include <string>
#include <vector>

#include "nidplan/motion/motion_primitive.h"
#include "nidplan/motion/scene.h"
#include "nidplan/sim/primitive_trial.h"

namespace nidplan::agent {

struct RuleExportSettings {
  std::string domain;                        // folder with symbols.dat and rules.dat
  std::string primitives;                    // folder of primitive files
  std::map<std::string, std::string> tuned;  // action -> precisions file
  // A user's scenario files (or folders of them) instead of each primitive's own (its
  // `scenarios:`): each primitive is measured on those of them that are for it (scenarioIsFor).
  std::vector<std::string> scenarios;
  double noise = 0.0;  // U(-noise, noise) on the objects' x and y, in metres
  int samples = 0;     // runs per scenario; 0: 1 without noise, 10 with
  sim::TrialSettings trial;
  std::uint64_t seed = 1;
  std::size_t threads = 0;  // 0: all cores; the results are the same for any number
  std::string target;       // the rules file to write (the domain's own rules.dat: in place)
  bool resume = false;      // continue from exportCheckpoint(target)
};

/// The checkpoint an export writes after each primitive's measurement: TARGET.checkpoint.json,
/// removed once the rules are written.
std::string exportCheckpoint(const std::string& target);

struct MeasuredRate {
  std::string action, outcome;  // the primitive's action and its desired outcome
  std::size_t runs = 0;         // 0: none of settings.scenarios is for it; its rule is kept
  std::size_t unstable = 0;     // runs whose physics blew up (sim::TrialResult::unstable)
  double rate = 0.0;
};

/// Whether a scenario is for a primitive, as `scenarios` are shared out: its objects bind the
/// primitive's arguments exactly, an object in the hand if and only if the primitive has a held
/// argument, and as many objects of role target as its other arguments (a grasp: one target,
/// nothing in the hand; a place: one target and the held object; homing: no target, nothing in
/// the hand).
bool scenarioIsFor(const motion::MotionPrimitive& primitive, const motion::Scene& scene);

/// Measures every primitive of the domain's actions and writes the rules to settings.target
/// (atomically). `measured` is told each rate as it is known. Before the first trial:
/// util::InputError for bad inputs, a noise level the sampler cannot arrange, no primitive for
/// the domain, or one of settings.scenarios that no primitive is for (at its file); util::IoError
/// for a target that cannot be written or is one of the inputs (other than the domain's rules.dat).
/// With `resume`, the rates the checkpoint holds are taken as measured (util::InputError for a
/// checkpoint that is missing, damaged or of other settings); SIGINT, SIGTERM and SIGUSR1, when
/// util::installStopHandlers() made them ask for a stop, end it with util::Interrupted after the
/// next checkpoint.
std::vector<MeasuredRate> exportRules(
    const RuleExportSettings& settings,
    const std::function<void(const MeasuredRate&)>& measured = {});

}  // namespace nidplan::agent
