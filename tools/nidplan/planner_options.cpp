#include "planner_options.h"

#include <cstdio>

#include "nidplan/planning/registry.h"
#include "nidplan/util/error.h"
#include "nidplan/util/trial_executor.h"
#include "option_checks.h"

namespace nidplan::cli {

void PlannerOptions::addTo(CLI::App* sub) {
  sub->add_option("--planner", planner, "planner: " + planning::plannerNames("|"))
      ->capture_default_str();
  sub->add_option("--horizon", horizon, "planning horizon (default: the planner's)")
      ->check(kPositive);
  sub->add_option("--samples", samples,
                  "PRADA: sampled sequences; UCT: episodes; SST: branching factor; replan: "
                  "expansions; hindsight: futures")
      ->check(kPositive);
  sub->add_option("--discount", discount, "discount factor in [0, 1]")->check(kUnitInterval);
  sub->add_option("--set", sets, "any planner parameter, NAME=VALUE (see `nidplan planners`)");
}

std::unique_ptr<planning::Planner> PlannerOptions::make(const planning::PlanningTask& task,
                                                        bool noted) const {
  auto p = planning::makePlanner(planner, task);
  util::ParameterSet& params = p->parameters();
  // The common options reach every planner that has the setting; one that has not says so and
  // goes on, so that one command line can compare planners (--set stays strict: it names a
  // parameter of one planner).
  auto setIf = [&](const char* name, double v, const char* option) {
    if (!params.has(name)) {
      if (!noted || util::isClusterWorker())
        return;
      std::fprintf(stderr, "nidplan: planner '%s' has no %s setting: %s ignored\n", planner.c_str(),
                   name, option);
      return;
    }
    params.set(name, v);
  };
  if (horizon > 0)
    setIf("horizon", horizon, "--horizon");
  if (samples > 0)
    setIf("samples", static_cast<double>(samples), "--samples");
  if (discount >= 0)
    setIf("discount", discount, "--discount");
  for (const std::string& s : sets)
    params.setFromString(s);
  return p;
}

}  // namespace nidplan::cli
