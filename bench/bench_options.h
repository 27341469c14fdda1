#pragma once
// The comparison programs' command lines, parsed with CLI11 as the nidplan program's are:
// --help on each, and an unknown option or a bad value is an error with exit code 2 (nidplan's
// code for a bad option) rather than something ignored.

#include <CLI/CLI.hpp>
#include <cstdio>
#include <optional>

#include "option_checks.h"  // the nidplan program's kPositive, kNonNegative, --threads

namespace nidplan::bench {

/// The exit code of a bad command line.
constexpr int kBadOptions = 2;

/// Parses argv into `app`'s options. nullopt: go on; else the program exits with the code
/// returned: 0 after --help, kBadOptions (the message on stderr) for a bad command line.
inline std::optional<int> parseOptions(CLI::App& app, int argc, char** argv) {
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::fprintf(stderr, "%s: %s\nRun with --help for more information.\n", app.get_name().c_str(),
                 e.what());
    return kBadOptions;
  }
  return std::nullopt;
}

}  // namespace nidplan::bench
