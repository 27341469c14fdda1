// nidplan planners: every registered planner with its parameters, defaults and ranges, and
// the motion planners' settings.

#include <cstdio>
#include <iostream>
#include <memory>

#include "commands.h"
#include "exit_codes.h"
#include "nidplan/motion/aico.h"
#include "nidplan/motion/ompl_planner.h"
#include "nidplan/planning/registry.h"

namespace nidplan::cli {

namespace {

void printParameter(const std::string& name, double value, double min, double max, bool integer,
                    const std::string& doc) {
  char line[256];
  std::snprintf(line, sizeof line, "    %-21s default %-7g range [%g, %g]%s  ", name.c_str(), value,
                min, max, integer ? " integer" : "");
  std::cout << line << doc << "\n";
}

void printMotion(const char* heading, const std::vector<motion::TunableParameter>& declared) {
  std::cout << heading << "\n";
  for (const motion::TunableParameter& p : declared)
    printParameter(p.name, p.value, p.min, p.max, p.integer, p.doc);
}

}  // namespace

Subcommand addPlannersCommand(CLI::App& app) {
  CLI::App* sub = app.add_subcommand("planners", "List the planners and their parameters");
  return {sub, []() {
            relational::Domain empty;
            empty.rules.ensureDefaultRule();
            const planning::PlanningTask task(empty);
            for (const planning::PlannerEntry& e : planning::plannerRegistry()) {
              std::cout << e.name << ": " << e.summary << "\n";
              const auto planner = e.make(task);
              for (const planning::Parameter& p : planner->parameters().all())
                printParameter(p.name, p.value, p.min, p.max, p.integer, p.doc);
            }
            std::cout << "\nmotion planners (nidplan motion, tune, evaluate, export-rules):\n";
            printMotion("aico: kinematic AICO (Toussaint 2009); --aico NAME=VALUE",
                        motion::AicoOptions::declared());
            printMotion(
                "ompl: the fallback, RRTConnect (Kuffner & LaValle 2000) and shortcuts; --ompl "
                "NAME=VALUE",
                motion::OmplOptions::declared());
            return kSolved;
          }};
}

}  // namespace nidplan::cli
