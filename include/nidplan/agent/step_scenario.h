#pragma once
// The scene a step's primitive met in the integrated loop, as a scenario for that primitive:
// what `run --scenes` keeps, so that a primitive is tuned (`tune --scenarios`) and its success
// rate measured (`export-rules --scenarios`) in the situations the robot is really in.

#include <map>
#include <string>
#include <utility>
#include <vector>

#include "nidplan/agent/loop_trials.h"
#include "nidplan/motion/motion_primitive.h"
#include "nidplan/motion/scene.h"

namespace nidplan::agent {

/// `met` with the roles a scenario of `primitive` gives them: the objects bound to its
/// arguments other than the held one become targets, first and in the arguments' order (a
/// scenario's targets bind them in that order: MotionPrimitive::defaultBindings); the object
/// in the hand stays held; every other target becomes an obstacle; supports stay. Its
/// overlap_tolerance is motion::kRecordedOverlapTolerance.
motion::Scene stepScenario(const motion::Scene& met, const motion::MotionPrimitive& primitive,
                           const std::map<std::string, std::string>& bindings);

struct StepScenarioFiles {
  std::vector<std::pair<std::string, std::string>> files;  // (DIR/name.yaml, its text)
  /// Steps whose scene the scenario reader refuses (objects left inside each other by the
  /// physics, say), each "trial K, step S, ACTION: the reason"; and steps without a scene (of
  /// a trial resumed from a checkpoint written before the loop kept them).
  std::vector<std::string> refused;
  std::size_t without_scene = 0;
};

/// Every step's LoopStep::scenario as a file in `dir`: trial-KK-step-S-ACTION.yaml (K as wide
/// as the number of trials, at least 2 digits), the robot's path relative to `dir`, a comment
/// naming the step and whether its desired outcome was observed; each read back as fromFile
/// would read it, so that no file is kept that a scenario reader refuses.
StepScenarioFiles stepScenarioFiles(const std::vector<LoopTrial>& trials, const std::string& dir);

}  // namespace nidplan::agent
