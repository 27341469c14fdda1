#pragma once
// Every planner in one place, with its name and documentation (as Fast Downward registers its
// search components): the CLI builds planners from here and lists them with their parameters.

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "nidplan/planning/planner.h"

namespace nidplan::planning {

struct PlannerEntry {
  std::string name;
  std::string summary;
  std::function<std::unique_ptr<Planner>(const PlanningTask&)> make;
};

const std::vector<PlannerEntry>& plannerRegistry();
/// The planner called `name`; util::InputError naming the known planners if there is none.
std::unique_ptr<Planner> makePlanner(const std::string& name, const PlanningTask& task);
/// "prada|aprada|uct|sst|replan|hindsight|lrtdp|random"
std::string plannerNames(const char* separator = "|");

}  // namespace nidplan::planning
