#pragma once
// Checks for command-line numbers that CLI11's own would word badly (its PositiveNumber reports
// "not in range 0.000000 to 1.797...e308") or would let wrap (a negative count read into an
// unsigned integer).

#include <CLI/CLI.hpp>
#include <cstddef>
#include <cstdint>
#include <string>

namespace nidplan::cli {

/// A number greater than 0 ("--time-limit: must be a positive number, got 0").
extern const CLI::Validator kPositive;
/// A number of 0 or more.
extern const CLI::Validator kNonNegative;
/// A number in [0, 1]; NaN, which CLI::Range lets through, is none.
extern const CLI::Validator kUnitInterval;

/// --threads N: 0 for all cores, at most 1024; `what` is the help text.
CLI::Option* addThreadsOption(CLI::App* sub, std::size_t* threads, const std::string& what);

/// --seed N: a whole number from 0 to 2^64 - 1 (CLI11 alone would wrap -1 to 2^64 - 1).
CLI::Option* addSeedOption(CLI::App* sub, std::uint64_t* seed, const std::string& what);

}  // namespace nidplan::cli
