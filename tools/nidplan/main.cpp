// nidplan: a symbolic-planner-first task-and-motion planner. See README.md and docs/cli.md.

#include <CLI/CLI.hpp>
#include <exception>
#include <filesystem>
#include <iostream>
#include <string>

#include "commands.h"
#include "exit_codes.h"
#include "help_markdown.h"
#include "misspelt_option.h"
#include "nidplan/sim/physics_world.h"
#include "nidplan/util/error.h"
#include "nidplan/util/stop_request.h"
#include "nidplan/util/trial_executor.h"

namespace {

// Under mpirun every rank parses the same command line and reads the same inputs (from the file
// system all nodes share, docs/cluster.md), so their errors are rank 0's: a worker keeps them to
// itself and rank 0 says them once. What a rank meets alone (an internal error) each says, with
// its rank.
// (Both are asked while an error is reported: a build without MPI started by mpirun refuses
// to name a rank, and is then one process.)
bool saysInputErrors() {
  try {
    return !nidplan::util::isClusterWorker();
  } catch (const std::exception&) {
    return true;
  }
}

std::string rankPrefix() {
  try {
    if (nidplan::util::clusterSize() > 1)
      return "rank " + std::to_string(nidplan::util::clusterRank()) + ": ";
  } catch (const std::exception&) {
  }
  return std::string();
}

}  // namespace

int main(int argc, char** argv) {
  using namespace nidplan::cli;
  CLI::App app{"nidplan: plan with NID rules, execute with motion primitives"};
  app.require_subcommand(1);
  // the physics' version says which results a build reproduces (docs/chapter5, checkpoints)
  app.set_version_flag("--version", "nidplan 0.1.0, physics version " +
                                        std::to_string(nidplan::sim::kPhysicsVersion));
  const Subcommand commands[] = {
      addPlanCommand(app),        addConvertCommand(app),  addPlannersCommand(app),
      addIppcClientCommand(app),  addMotionCommand(app),   addTuneCommand(app),
      addExportRulesCommand(app), addEvaluateCommand(app), addRunCommand(app),
      addLearnCommand(app),       addViewCommand(app),     addHelpCommand(app)};
  if (const auto misspelt = misspeltOption(app, argc, argv)) {
    if (saysInputErrors()) {
      std::cerr << "nidplan: " << *misspelt << "\n";
      std::cerr << "Run with --help for more information.\n";
    }
    return kInputError;
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    if (saysInputErrors()) {
      std::cerr << "nidplan: " << e.what() << "\n";
      std::cerr << "Run with --help for more information.\n";
    }
    return kInputError;
  }
  try {
    for (const Subcommand& c : commands)
      if (c.app->parsed()) {
        // under mpirun the worker ranks serve the trials of tune, evaluate, export-rules and
        // run; another command would run once per rank and write its files from each
        const std::string name = c.app->get_name();
        if (nidplan::util::clusterSize() > 1 && name != "tune" && name != "evaluate" &&
            name != "export-rules" && name != "run") {
          if (!nidplan::util::isClusterWorker())
            std::cerr << "nidplan: " << c.app->get_name()
                      << " runs in one process: run it without mpirun (tune, evaluate, "
                         "export-rules and run spread their trials over mpirun's ranks, "
                         "docs/cluster.md)\n";
          return kInputError;
        }
        return c.run();
      }
    return kInputError;
  } catch (const nidplan::util::Interrupted& e) {
    std::cerr << "nidplan: " << e.what() << "\n";
    return kInterrupted;
  } catch (const nidplan::util::InputError& e) {
    if (saysInputErrors())
      std::cerr << e.what() << "\n";
    return kInputError;
  } catch (const nidplan::util::IoError& e) {
    if (saysInputErrors())
      std::cerr << "nidplan: " << e.what() << "\n";
    return kInputError;
  } catch (const std::filesystem::filesystem_error& e) {  // a path the user gave
    if (saysInputErrors())
      std::cerr << "nidplan: " << e.what() << "\n";
    return kInputError;
  } catch (const std::exception& e) {
    std::cerr << "nidplan: " << rankPrefix() << "internal error: " << e.what() << "\n";
    return kInternalError;
  }
}
