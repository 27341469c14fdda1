#pragma once
// `nidplan help [--markdown]`: the command-line reference, made from the options the
// subcommands declare, so that docs/cli.md cannot drift from the program
// (tests/cli/cli_reference_test.cpp compares them).

#include <CLI/CLI.hpp>
#include <string>

#include "commands.h"

namespace nidplan::cli {

/// Every subcommand of `app` with its description, positionals and options (value type,
/// default, meaning), then the exit codes, as Markdown.
std::string cliMarkdown(const CLI::App& app);

/// Registers `help` on `app`; it documents all of `app`'s subcommands, also those added later.
Subcommand addHelpCommand(CLI::App& app);

}  // namespace nidplan::cli
