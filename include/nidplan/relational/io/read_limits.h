#pragma once
// The sizes past which the readers refuse a file as too large to hold in memory: a refusal at
// the line where the bound is crossed (util::InputError, exit code 2), before the memory runs
// out, instead of a machine that swaps. bench/limits measures the readers at and past these
// bounds (docs/benchmarks.md, "Readers on very large inputs").

#include <cstddef>
#include <string>

namespace nidplan::relational::io {

/// Rules in one rules file (the default rule counts): bench/limits' rules (a context of up to
/// ten literals, two outcomes) reach 1.4 GB of memory at the bound.
inline constexpr std::size_t kMaxRules = 1000000;

/// Transitions (state, action, next state) in one file of learning data: bench/limits' (two
/// states of six literals, an action, a comment) reach 1.35 GB at the bound.
inline constexpr std::size_t kMaxTransitions = 2000000;

/// The message of a file refused at `bound` items of `what` ("rules", "transitions"), naming
/// the setting that raises it.
std::string beyondBoundMessage(std::size_t bound, const std::string& what,
                               const std::string& setting);

}  // namespace nidplan::relational::io
