#pragma once
// The checkpoint of a run that measures success rates one after another (export-rules: one a
// primitive): the key of what the measurements depend on, and the counts measured so far.
// Written after each measurement, atomically, so that a run killed at any moment resumes from
// the last one.

#include <string>
#include <vector>

#include "nidplan/tuning/primitive_trials.h"

namespace nidplan::tuning {

/// Replaces the checkpoint at `path` (its folder made first) by `key` and `counts`.
void writeRateCheckpoint(const std::string& path, const std::string& command,
                         const std::string& key, const std::vector<SuccessCount>& counts);

/// The counts of the checkpoint at `path`, at most `max` of them, each with no more successes
/// or physics-unstable runs than runs. util::InputError at the file if it is missing, is not a
/// checkpoint of `command`, holds another key (naming what differs) or is damaged.
std::vector<SuccessCount> resumedRates(const std::string& path, const std::string& command,
                                       const std::string& key, std::size_t max);

}  // namespace nidplan::tuning
