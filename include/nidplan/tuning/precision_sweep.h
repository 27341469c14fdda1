#pragma once
// A primitive tried with many precision vectors on each of its scenarios: the expert's, given
// ones (a hand-tuned file, a tuner's result) and vectors drawn log-uniformly in the box the
// tuner searches (each tunable's bounds, as a restart's first parent is drawn). A scenario
// that none of them solves, and how their trials end there (tuning::endKind), is evidence
// beside the grasp pose search (sim/grasp_feasibility.h) that no precision solves it.

#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "nidplan/motion/motion_primitive.h"
#include "nidplan/tuning/primitive_trials.h"

namespace nidplan::tuning {

struct PrecisionVector {
  std::string label;                     // "expert", a file's name, "random 17"
  std::map<std::string, double> values;  // TASK.FIELD -> alpha; empty: the primitive's own
};

/// `count` vectors, each tunable precision 10^u with u uniform in log10 of its bounds; vector
/// i is drawn from (seed, i).
std::vector<PrecisionVector> randomPrecisions(const motion::MotionPrimitive& primitive, int count,
                                              std::uint64_t seed);

struct SweepScenario {
  std::string scenario;                // the file's name
  int runs = 0, successes = 0;         // one trial per vector
  std::vector<std::string> solved_by;  // the labels of the vectors that succeed
  std::map<std::string, int> ends;     // endKind of each run -> how many
  int best_g = 0;                      // the longest grasp test among the runs
};

/// Every vector on every scenario of `context`, one trial each (vector v on scenario k seeded
/// from (seed, v K + k)), on `threads` threads (0: all cores); the result does not depend on
/// the thread count. util::InputError for a precision the primitive does not declare or a
/// value outside its bounds.
std::vector<SweepScenario> sweepPrecisions(const TrialContext& context,
                                           const motion::MotionPrimitive& primitive,
                                           const std::vector<PrecisionVector>& vectors,
                                           std::uint64_t seed, std::size_t threads);

}  // namespace nidplan::tuning
