#pragma once
// A long option the command does not have, found before CLI11 parses, so that a typo gets
// "did you mean" instead of being hidden behind a required option it made missing
// (`tune --scenario` would otherwise be reported as "--scenarios is required").

#include <CLI/CLI.hpp>
#include <optional>
#include <string>

namespace nidplan::cli {

/// The message for the first `--name` (or `--name=value`) among the arguments of the
/// subcommand given that neither it nor the program declares: "unknown option --trails for
/// nidplan run (did you mean --trials?)"; nothing when every long option is known. Stops at a
/// lone "--".
std::optional<std::string> misspeltOption(const CLI::App& app, int argc, const char* const* argv);

}  // namespace nidplan::cli
