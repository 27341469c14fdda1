// nidplan planners: every registered planner with its parameters, defaults and ranges.

#include <cstdio>
#include <iostream>
#include <memory>

#include "commands.h"
#include "exit_codes.h"
#include "nidplan/planning/registry.h"

namespace nidplan::cli {

Subcommand addPlannersCommand(CLI::App& app) {
  CLI::App* sub = app.add_subcommand("planners", "List the planners and their parameters");
  return {sub, []() {
            relational::Domain empty;
            empty.rules.ensureDefaultRule();
            const planning::PlanningTask task(empty);
            for (const planning::PlannerEntry& e : planning::plannerRegistry()) {
              std::cout << e.name << ": " << e.summary << "\n";
              const auto planner = e.make(task);
              for (const planning::Parameter& p : planner->parameters().all()) {
                char line[256];
                std::snprintf(line, sizeof line, "    %-21s default %-7g range [%g, %g]%s  ",
                              p.name.c_str(), p.value, p.min, p.max, p.integer ? " integer" : "");
                std::cout << line << p.doc << "\n";
              }
            }
            return kSolved;
          }};
}

}  // namespace nidplan::cli
