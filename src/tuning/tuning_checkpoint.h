#pragma once
// A tuning run's checkpoint (tuning_run.h): each restart as the run left it (waiting, running
// with its search's state, or finished with its best), read and checked whole before any trial,
// and written back as version 1 while the restarts are one after another (the finished ones
// first, at most one running: what a run of one restart at a time leaves) and as version 2,
// every restart on its own, once several run at once.

#include <Eigen/Dense>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "checkpoint_file.h"
#include "measurement_pool.h"
#include "nidplan/tuning/tuning_run.h"

namespace nidplan::tuning::detail {

/// One restart of a tuning run as a checkpoint holds it.
struct RestartState {
  enum class Phase { Waiting, Running, Finished };
  Phase phase = Phase::Waiting;
  std::vector<LogRow> log;      // its rows, the first parent's included
  std::size_t evaluations = 0;  // running: made so far
  BestCandidate best;           // finished: its best; running: its best so far
  std::string search;           // running: the optimiser's state
  Pool incumbent;               // running, with a pooling noise handling
  Uncertainty uncertain;        // running, with UH-CMA-ES
};

/// The settings a checkpoint must have been written with to be resumed by this run.
nlohmann::json settingsJson(const TuningSettings& s, const SearchBox& box);

/// The file tune() checkpoints to.
CheckpointFile checkpointFile(const TuningSettings& s);

/// settings.checkpoint's restarts (s.restarts of them), checked: util::InputError unless the
/// file is a checkpoint of a run with these settings, whole and undamaged.
std::vector<RestartState> readCheckpoint(const TuningSettings& s, const SearchBox& box);

/// The checkpoint of a run with `settings` (settingsJson) whose restarts are `restarts`.
nlohmann::json checkpointJson(const nlohmann::json& settings,
                              const std::vector<RestartState>& restarts, const TuningSettings& s);

}  // namespace nidplan::tuning::detail
