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

/// --noise LEVEL: one noise level in metres (uniform noise on the objects' x and y), 0 or more;
/// `what` says where the noise goes. Every subcommand that takes one level takes it so.
CLI::Option* addNoiseLevelOption(CLI::App* sub, double* noise, const std::string& what);

/// --noise FROM:TO:STEP: a range of levels in metres, the one syntax of a range (evaluate).
CLI::Option* addNoiseRangeOption(CLI::App* sub, std::string* range);

/// --tuned for a subcommand of one primitive, in the form export-rules and run take:
/// ACTION=PRECISIONS_FILE, or the file alone (a value that names an existing file is a file,
/// even with a '=' in its name).
struct TunedOption {
  std::string action;  // "" if not given
  std::string file;
};
TunedOption parseTunedOption(const std::string& value);

/// util::InputError unless the tuned option's action (if it names one) is `action`, the action
/// of the primitive `primitive_file`.
void checkTunedAction(const TunedOption& tuned, const std::string& action,
                      const std::string& primitive_file);

}  // namespace nidplan::cli
