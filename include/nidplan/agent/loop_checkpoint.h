#pragma once
// The checkpoint of the integrated loop's trials (`nidplan run --trials N --checkpoint FILE`):
// the key of what the trials depend on and, for each trial ended so far, what the run's outputs
// are made of. Written after each trial, atomically, so that a run killed at any moment resumes
// from the last trial that ended; trial k depends on (seed, k) alone (runLoopTrials), so the
// trials after it run as they would have, and the outputs end byte for byte as an
// uninterrupted run's.

#include <cstddef>
#include <string>
#include <vector>

#include "nidplan/agent/loop_trials.h"

namespace nidplan::agent {

/// A trial as the checkpoint keeps it. Read back, `trial` holds its seed, status, reason, start
/// and final states, start difference and unmapped objects, and each step's states, action,
/// action text, observed change, outcomes, predicted probability and seconds (decision, motion,
/// physics); not its world, trajectories, measures, execution or grasp. `extra` is the caller's
/// text kept beside it (run: the trial as --json prints it).
struct CheckpointedTrial {
  LoopTrial trial;
  std::string extra;
};

/// What the trials depend on: the planner and its parameters, the motion planner and its
/// settings, the physics version, max steps, the decision budget, the hold link, the noise, the
/// seed, the perturbation's version, and a hash of `files` (tuning::filesHash: the problem's
/// files, the world, its robot, the primitives and their tuned precisions). Not the number of
/// trials: a resumed run may ask for more.
std::string loopTrialsKey(const planning::Planner& planner, const LoopSettings& settings,
                          double noise, const std::vector<std::string>& files);

/// Replaces the checkpoint at `path` by `key` and `trials` (states and actions written in
/// `domain`'s names).
void writeLoopCheckpoint(const std::string& path, const std::string& key,
                         const std::vector<CheckpointedTrial>& trials,
                         const relational::Domain& domain);

/// One trial as the checkpoint writes it, and read back as resumedLoopTrials reads it
/// (util::InputError, naming `where`, for one that does not fit the domain): how a trial's
/// result comes back from the thread or rank that ran it (parallel_loop_trials.h), so that it is
/// what a resumed run reads.
std::string checkpointedTrialText(const CheckpointedTrial& trial, const relational::Domain& domain);
CheckpointedTrial readCheckpointedTrial(const std::string& text, const relational::Domain& domain,
                                        const std::string& where);

/// The trials of the checkpoint at `path`, at most `max`. util::InputError at the file if it is
/// missing, is not a checkpoint of run, holds another key (naming what differs), or is damaged
/// (a trial whose seed is not (settings.seed, k)'s, a state, action or outcome that does not
/// fit the domain).
std::vector<CheckpointedTrial> resumedLoopTrials(const std::string& path, const std::string& key,
                                                 const relational::Domain& domain,
                                                 const LoopSettings& settings, std::size_t max);

}  // namespace nidplan::agent
