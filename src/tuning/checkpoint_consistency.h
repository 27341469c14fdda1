#pragma once
// The parts of a tuning checkpoint checked against each other and against the run's settings:
// a checkpoint is written whole by one run, so parts that disagree (a log of another length
// than its evaluation count, a gamma the objective cannot give for its measures) are damage,
// which a resume would otherwise carry into the result in silence.

#include <cstddef>
#include <optional>
#include <vector>

#include "nidplan/tuning/tuning_run.h"

namespace nidplan::tuning::detail {

struct CheckpointBody {
  const std::vector<LogRow>& log;
  const std::vector<BestCandidate>& restarts;  // the finished restarts' bests, from `first` on
  std::size_t restart = 0, evaluations = 0;    // the running restart and its evaluations
  const BestCandidate* current = nullptr;      // its best so far; null between restarts
  // The restored search's parent fitness (CMA-ES) or best fitness (Monte Carlo), which the run
  // keeps equal to current's gamma; and for the CMA-ES its generation count.
  std::optional<double> search_fitness;
  std::optional<std::size_t> generations;
  // The body's first restart: 0 for a whole run's; a restart's own for one of a run whose
  // restarts run at once (its log rows are then those of restarts first .. restart only).
  std::size_t first = 0;
};

/// std::runtime_error naming the first disagreement; nothing if the body is one that a run
/// with these settings writes.
void checkConsistent(const CheckpointBody& body, const TuningSettings& s, const SearchBox& box);

}  // namespace nidplan::tuning::detail
