// plan_domain FOLDER PLANNER [NAME=VALUE...]: loads a problem from libPRADA's files in FOLDER
// (symbols.dat, rules.dat, state.dat, reward.dat), makes the planner PLANNER from the registry
// with the given parameters, runs closed-loop trials against the rules and prints the success
// rate.

#include <cstdio>
#include <exception>
#include <memory>
#include <string>

#include "nidplan/planning/registry.h"
#include "nidplan/planning/task.h"
#include "nidplan/planning/trials.h"
#include "nidplan/relational/io/domain_folder.h"

int main(int argc, char** argv) {
  if (argc < 3) {
    std::fprintf(stderr, "usage: %s FOLDER PLANNER [NAME=VALUE...]\nplanners: %s\n", argv[0],
                 nidplan::planning::plannerNames(", ").c_str());
    return 2;
  }
  try {
    const nidplan::relational::Domain domain = nidplan::relational::io::loadDomain(
        nidplan::relational::io::DomainFiles::inFolder(argv[1]));
    const nidplan::planning::PlanningTask task(domain);
    std::unique_ptr<nidplan::planning::Planner> planner =
        nidplan::planning::makePlanner(argv[2], task);
    for (int i = 3; i < argc; ++i)
      planner->parameters().setFromString(argv[i]);

    nidplan::planning::TrialSettings settings;
    settings.trials = 5;
    settings.max_steps = 30;
    const nidplan::planning::TrialResults results =
        nidplan::planning::runTrials(task, *planner, domain.state, settings);
    const nidplan::planning::TrialSummary& s = results.summary;
    std::printf("%s on %s: %zu objects, %zu ground actions\n", planner->name().c_str(), argv[1],
                domain.objects.size(), task.actions().size());
    std::printf("success rate: %zu/%zu = %.2f (mean steps %.1f)\n", s.successes, s.trials,
                s.success_rate, s.mean_steps);
    return 0;
  } catch (const std::exception& e) {
    // the library's errors name the file and line of bad input
    std::fprintf(stderr, "plan_domain: %s\n", e.what());
    return 1;
  }
}
