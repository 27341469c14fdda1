#pragma once
// What physics (or motion-only) trials depend on beyond a command's own settings, as one
// string: a checkpoint records it, and --resume refuses a run whose trials would differ.

#include <string>
#include <vector>

#include "nidplan/motion/motion_primitive.h"
#include "nidplan/sim/primitive_trial.h"
#include "nidplan/tuning/primitive_trials.h"

namespace nidplan::tuning {

struct TrialInputs {
  std::string planner;  // the --planner name
  std::string primitive_file;
  std::vector<std::string> scenario_paths;  // files or folders, as given
  std::string domain_option;                // --domain; "" for the primitive's own
  std::vector<std::string> extra_files;     // read by the command too, e.g. --tuned
};

/// The scenario files the paths name (folders expanded), the robot files of the context's
/// scenes and their mesh files, each once, in that order: what trials read besides the
/// primitive and the domain.
std::vector<std::string> sceneFiles(const std::vector<std::string>& scenario_paths,
                                    const TrialContext& context);

/// The planner and all its settings by value, in declared order (so that a changed default is
/// noticed too), and an FNV-1a hash of every file the trials read (each file's length, then its
/// bytes): the primitive, the scenarios, their robots, the extra files and, for physics trials,
/// the domain whose rule judges the outcome.
std::string trialInputsKey(const TrialInputs& inputs, const sim::TrialSettings& trial,
                           const motion::MotionPrimitive& primitive, const TrialContext& context);

/// An FNV-1a hash of the files, each file's length and then its bytes, as 16 hex digits (the
/// "inputs" of a trial key).
std::string filesHash(const std::vector<std::string>& files);

/// What to add to a refused resume whose keys differ as `difference` says (util::keyDifference's
/// words): a checkpoint whose key names no planner was made with AICO alone (which records
/// none), so resuming it with another planner is told to pass --motion-planner aico; "" for
/// any other difference.
std::string plannerHint(const std::string& difference);

}  // namespace nidplan::tuning
