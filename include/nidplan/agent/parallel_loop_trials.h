#pragma once
// The integrated loop's trials spread over the threads of this process or the ranks of an MPI
// job (util::TrialExecutor, docs/cluster.md). A trial is its number k in bytes and its result
// the trial as the checkpoint holds it (loop_checkpoint.h); trial k depends on (seed, k) alone
// (runLoopTrial), so it gives the same result on any thread and rank, and the results, handed
// on in trial order, make the outputs of one process running the trials one after another.

#include <functional>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "nidplan/agent/loop_checkpoint.h"
#include "nidplan/agent/loop_trials.h"
#include "nidplan/util/trial_executor.h"

namespace nidplan::agent {

/// A planner set as the run's, for one more thread: each thread plans with its own.
using PlannerFactory = std::function<std::unique_ptr<planning::Planner>()>;
/// The caller's text kept beside a trial (CheckpointedTrial::extra), made where the trial ran,
/// from the whole trial.
using TrialExtra = std::function<std::string(const LoopTrial&)>;

/// Runs the trials the executor's bytes ask for: the same on every rank, made from the same
/// command line. Everything given must outlive it; util::InputError for a negative noise.
class LoopTrialServer {
 public:
  LoopTrialServer(PlannerFactory planners, const relational::Domain& domain,
                  const ActionPrimitives& primitives, const motion::Scene& world,
                  const LoopSettings& settings, double noise, TrialExtra extra);

  double noise() const { return noise_; }

  /// The bytes that ask for trial k.
  static std::string request(int k);
  /// The executor's TrialFunction: trial `request` asks for, its result as bytes. A
  /// util::InputError of the trial (a primitive that cannot be instantiated, a noise level
  /// without an arrangement) travels in the result, so that read() throws it as one process does.
  std::string serve(const std::string& request) const;
  /// The trial the bytes of serve() hold, in checkpoint form.
  CheckpointedTrial read(const std::string& result) const;
  /// Trial k, here and whole (its world, motions and executions), with `on_step` after each
  /// action.
  CheckpointedTrial runHere(int k, const std::function<void(const LoopStep&)>& on_step) const;

 private:
  PlannerFactory planners_;
  const relational::Domain& domain_;
  const ActionPrimitives& primitives_;
  const motion::Scene& world_;
  const LoopSettings& settings_;
  double noise_;
  TrialExtra extra_;
  mutable std::mutex mutex_;
  mutable std::vector<std::unique_ptr<planning::Planner>> idle_;  // made, not planning now
};

/// What runLoopTrials on an executor reports, and how.
struct LoopTrialsReport {
  /// After each trial, in trial order, from one thread at a time: when trial k and every trial
  /// before it have ended. What it throws (util::Interrupted after a checkpoint) ends the run:
  /// no trial starts after it, and the trials under way are waited for and dropped.
  std::function<void(const CheckpointedTrial&, int)> on_trial;
  /// Trial 0 (unless resumed) runs in this process and comes back whole, `on_step` called as its
  /// actions end: for the outputs that show a trial's motions or every step. The other trials
  /// come back in checkpoint form.
  bool whole_first = false;
  std::function<void(const LoopStep&)> on_step;
};

/// runLoopTrials(planner, ...) through `executor`: trials resumed.size() to trials - 1 handed
/// out in trial order to whichever thread or rank is free (dynamic scheduling), their results
/// reported in trial order; `resumed` are trials 0, 1, ... of a checkpoint, reported first.
/// A trial that throws ends the run as it would one after another: the trials before it are
/// reported, then its exception is rethrown (util::InputError as it was thrown, another from a
/// worker rank as std::runtime_error naming the rank). util::InputError as checkLoopTrials.
std::vector<LoopTrial> runLoopTrials(util::TrialExecutor& executor, const LoopTrialServer& server,
                                     int trials, const LoopTrialsReport& report,
                                     std::vector<CheckpointedTrial> resumed = {});

}  // namespace nidplan::agent
