#pragma once
// The options that choose and configure a planner, shared by the subcommands that plan
// (plan, ippc-client): --planner, --horizon, --samples, --discount, --set.

#include <CLI/CLI.hpp>
#include <memory>
#include <string>
#include <vector>

#include "nidplan/planning/planner.h"

namespace nidplan::cli {

struct PlannerOptions {
  std::string planner = "prada";
  int horizon = 0;       // 0: the planner's default
  long samples = 0;      // 0: the planner's default
  double discount = -1;  // < 0: the planner's default
  std::vector<std::string> sets;

  /// Registers the options on a subcommand.
  void addTo(CLI::App* sub);
  /// The planner with the options applied; util::InputError for an unknown planner, a --set
  /// parameter the planner does not have, or a value outside its range. --horizon, --samples
  /// and --discount that the planner has no setting for are ignored, with a note on stderr
  /// (unless `noted` is false: a planner made again; and by rank 0 alone under mpirun).
  std::unique_ptr<planning::Planner> make(const planning::PlanningTask& task,
                                          bool noted = true) const;
};

}  // namespace nidplan::cli
