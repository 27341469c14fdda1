#pragma once
// The subcommands of the nidplan program. Each registers its options on the app and returns
// the function that runs it, which returns an exit code (exit_codes.h).

#include <CLI/CLI.hpp>
#include <functional>

namespace nidplan::cli {

struct Subcommand {
  CLI::App* app;
  std::function<int()> run;
};

Subcommand addPlanCommand(CLI::App& app);
Subcommand addPlannersCommand(CLI::App& app);
Subcommand addConvertCommand(CLI::App& app);
Subcommand addMotionCommand(CLI::App& app);
Subcommand addTuneCommand(CLI::App& app);
Subcommand addExportRulesCommand(CLI::App& app);
Subcommand addEvaluateCommand(CLI::App& app);
Subcommand addIppcClientCommand(CLI::App& app);
Subcommand addRunCommand(CLI::App& app);
Subcommand addLearnCommand(CLI::App& app);
Subcommand addViewCommand(CLI::App& app);

}  // namespace nidplan::cli
