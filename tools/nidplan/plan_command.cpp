// nidplan plan DOMAIN_DIR | domain.pddl [problem.pddl]: closed-loop trials of a planner.

#include <unistd.h>

#include <cstdio>
#include <iostream>
#include <nlohmann/json.hpp>

#include "commands.h"
#include "exit_codes.h"
#include "nidplan/planning/registry.h"
#include "nidplan/planning/trials.h"
#include "nidplan/relational/io/prada_files.h"
#include "option_checks.h"
#include "planner_options.h"
#include "problem_input.h"

namespace nidplan::cli {

namespace {

struct PlanOptions {
  ProblemInput input;
  PlannerOptions planner;
  double time_limit = 0;  // seconds per decision, 0: none
  std::size_t trials = 10;
  std::size_t max_steps = 50;
  std::uint64_t seed = 1234;
  bool json = false;
  bool quiet = false;
};

nlohmann::json toJson(const planning::TrialResults& r, const planning::Planner& planner,
                      const PlanOptions& o) {
  using nlohmann::json;
  json params = json::object();
  for (const auto& p : planner.parameters().all())
    params[p.name] = p.value();
  json trials = json::array();
  for (const auto& t : r.trials) {
    json steps = json::array();
    for (const auto& s : t.steps) {
      json step = {{"action", s.action_name},
                   {"rule", s.rule},
                   {"default_rule", s.default_rule},
                   // numbered from 1 as the text numbers it and the rules file lists them;
                   // null for the noise outcome
                   {"outcome", s.outcome >= 0 ? json(s.outcome + 1) : json(nullptr)},
                   {"noise", s.noise},
                   {"reward", s.reward},
                   {"value", s.value},
                   {"decision_seconds", s.decision_seconds}};
      if (!s.plan.empty())
        step["plan"] = s.plan;
      steps.push_back(step);
    }
    trials.push_back({{"seed", t.seed},
                      {"success", t.success},
                      {"end", t.end},
                      {"reason", t.reason},
                      {"reward", t.reward},
                      {"steps", steps}});
  }
  const auto& s = r.summary;
  return {{"problem", o.input.describe()},
          {"planner", planner.name()},
          {"parameters", params},
          {"seed", o.seed},
          {"max_steps", o.max_steps},
          {"trials", trials},
          {"summary",
           {{"trials", s.trials},
            {"successes", s.successes},
            {"success_rate", s.success_rate},
            {"mean_reward", s.mean_reward},
            {"mean_steps", s.mean_steps},
            {"mean_decision_seconds", s.mean_decision_seconds},
            {"max_decision_seconds", s.max_decision_seconds}}}};
}

void printTrial(const planning::TrialRecord& t, std::size_t k) {
  std::printf("trial %zu: %s after %zu step%s, reward %.4f", k + 1,
              t.success ? "goal reached" : "goal NOT reached", t.steps.size(),
              t.steps.size() == 1 ? "" : "s", t.reward);
  if (!t.success)
    std::printf(" (%s%s%s)", t.end.c_str(), t.reason.empty() ? "" : ": ", t.reason.c_str());
  std::printf("\n");
  for (std::size_t i = 0; i < t.steps.size(); ++i) {
    const auto& s = t.steps[i];
    std::string outcome = s.noise ? "noise" : "outcome " + std::to_string(s.outcome + 1);
    if (s.default_rule)
      outcome += " (default rule)";
    std::printf("  %3zu. %-24s %-22s %8.4f s\n", i + 1, s.action_name.c_str(), outcome.c_str(),
                s.decision_seconds);
  }
}

int run(const PlanOptions& o) {
  using namespace relational;
  const LoadedProblem loaded = loadProblem(o.input);
  const Domain& domain = loaded.domain;
  const planning::PlanningTask task(domain);
  auto planner = o.planner.make(task);
  util::ParameterSet& params = planner->parameters();

  planning::TrialSettings ts;
  ts.trials = o.trials;
  ts.max_steps = o.max_steps;
  ts.seed = o.seed;
  if (o.time_limit > 0)
    ts.budget.seconds = o.time_limit;
  if (params.has("discount"))
    ts.discount = params.get("discount");

  if (!o.json) {
    std::printf("nidplan plan %s: planner %s (", o.input.describe().c_str(),
                planner->name().c_str());
    bool first = true;
    for (const auto& p : params.all()) {
      std::printf("%s%s %g", first ? "" : ", ", p.name.c_str(), p.value());
      first = false;
    }
    std::printf("), %zu objects, %zu ground actions, %zu trials, seed %llu\n",
                domain.objects.size(), task.actions().size(), o.trials,
                static_cast<unsigned long long>(o.seed));
  }
  const bool progress = isatty(STDERR_FILENO) != 0;
  auto after = [&](const planning::TrialRecord& t, std::size_t k) {
    if (progress)
      std::fprintf(stderr, "\rtrial %zu/%zu ", k + 1, o.trials);
    if (!o.json && !o.quiet)
      printTrial(t, k);
  };
  const planning::TrialResults r = planning::runTrials(task, *planner, domain.state, ts, after);
  if (progress)
    std::fprintf(stderr, "\r%20s\r", "");

  if (o.json) {
    std::cout << toJson(r, *planner, o).dump(2) << "\n";
  } else {
    const auto& s = r.summary;
    std::printf("\n%-10s %8s %9s %12s %11s %16s %15s\n", "planner", "trials", "success",
                "mean reward", "mean steps", "mean s/decision", "max s/decision");
    std::printf("%-10s %8zu %8.1f%% %12.4f %11.2f %16.6f %15.6f\n", planner->name().c_str(),
                s.trials, 100.0 * s.success_rate, s.mean_reward, s.mean_steps,
                s.mean_decision_seconds, s.max_decision_seconds);
  }
  return r.summary.successes == r.summary.trials ? kSolved : kNotSolved;
}

}  // namespace

Subcommand addPlanCommand(CLI::App& app) {
  auto o = std::make_shared<PlanOptions>();
  CLI::App* sub = app.add_subcommand(
      "plan", "Run closed-loop trials of a planner on a relational problem (libPRADA files)");
  o->input.addTo(sub);
  o->planner.addTo(sub);
  sub->add_option("--time-limit", o->time_limit, "seconds per decision (default: no limit)")
      ->check(kPositive);
  sub->add_option("--trials", o->trials, "number of trials")
      ->capture_default_str()
      ->check(kPositive);
  sub->add_option("--max-steps", o->max_steps, "steps per trial before it counts as failed")
      ->capture_default_str()
      ->check(kPositive);
  addSeedOption(sub, &o->seed, "random seed");
  sub->add_flag("--json", o->json, "print the results as JSON");
  sub->add_flag("-q,--quiet", o->quiet, "print only the header line and the summary");
  return {sub, [o]() { return run(*o); }};
}

}  // namespace nidplan::cli
