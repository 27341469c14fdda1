// The IPPC 2006/2008 problems under the competition's rules, planners side by side in one run:
// 30 rounds per problem, a turn limit per round, a dead end (no applicable action) or a planner
// that gives up ends the round as a failure, and a time budget per problem and planner after
// which the remaining rounds count as failures (IPPC-2008 allowed 15 minutes per problem).
//
//   build/bench/ippc_benchmark [--rounds 30] [--turns 100] [--budget SECONDS] [--decision SECONDS]
//                              [--only SUBSTRING] [--planners LIST] [--set NAME=VALUE]... [--out
//                              DIR]
//
// Planners, each at its defaults: prada and uct (which deepen their horizons up to the turns
// left), replan (FF-Replan), hindsight (FF-Hindsight), lrtdp (labelled RTDP), random. One planner
// object plays all the rounds of a problem, told before each where the session stands
// (Planner::beginRound: the round, the rounds left, the budget's seconds left). Writes a Markdown
// table to stdout (cells: success rate / mean total reward / seconds for the rounds / mean seconds
// a decision) and DIR/ippc.csv (default bench/results).

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include "bench_options.h"
#include "bench_output.h"
#include "nidplan/planning/registry.h"
#include "nidplan/planning/trials.h"
#include "nidplan/relational/io/ppddl_to_nid.h"
#include "nidplan/util/atomic_file.h"
#include "nidplan/util/stopwatch.h"
#include "support/ippc_problems.h"

using namespace nidplan;
namespace fs = std::filesystem;

namespace {

struct Contestant {
  std::string label, planner;
  std::vector<std::string> settings;
};

std::string domainFor(const std::string& problem) {
  const std::string text = util::readFile(problem);
  if (text.find("(define (domain") != std::string::npos)
    return problem;
  return (fs::path(problem).parent_path() / "domain.pddl").string();
}

}  // namespace

int main(int argc, char** argv) {
  std::size_t rounds = 30, turns = 100;
  double budget = 60.0, decision = 1.0;
  std::string only, out = std::string(NIDPLAN_SOURCE_DIR) + "/bench/results";
  CLI::App app{"The IPPC 2006/2008 problems under the competition's rules", "ippc_benchmark"};
  app.add_option("--rounds", rounds, "rounds per problem")
      ->capture_default_str()
      ->check(cli::kPositive);
  app.add_option("--turns", turns, "turn limit per round")
      ->capture_default_str()
      ->check(cli::kPositive);
  app.add_option("--budget", budget, "seconds per problem and planner")
      ->capture_default_str()
      ->check(cli::kPositive);
  app.add_option("--decision", decision, "seconds per decision")
      ->capture_default_str()
      ->check(cli::kPositive);
  app.add_option("--only", only, "the problems whose path contains SUBSTRING");
  std::string planners;
  app.add_option("--planners", planners,
                 "comma-separated subset of prada,uct,replan,hindsight,lrtdp,random (default: all)")
      ->check([](const std::string& v) {
        std::size_t from = 0;
        while (from <= v.size()) {
          const std::size_t to = std::min(v.find(',', from), v.size());
          const std::string name = v.substr(from, to - from);
          if (name != "prada" && name != "uct" && name != "replan" && name != "hindsight" &&
              name != "lrtdp" && name != "random")
            return "unknown planner '" + name + "'";
          from = to + 1;
        }
        return std::string();
      });
  std::vector<std::string> sets;
  app.add_option("--set", sets,
                 "NAME=VALUE for every planner that has the parameter NAME (repeatable)");
  app.add_option("--out", out, "folder of ippc.csv")->capture_default_str();
  if (const auto exit_code = bench::parseOptions(app, argc, argv))
    return *exit_code;
  const std::string root = nidplan::testing::ippcDir();
  if (!nidplan::testing::ippcAvailable()) {
    std::fprintf(stderr, "ippc_benchmark: %s\n", nidplan::testing::ippcMissingMessage().c_str());
    return 2;
  }
  std::vector<std::string> problems;
  for (const auto& e : fs::recursive_directory_iterator(root))
    if (e.path().extension() == ".pddl" && e.path().filename() != "domain.pddl" &&
        e.path().string().find(only) != std::string::npos)
      problems.push_back(e.path().string());
  std::sort(problems.begin(), problems.end());
  std::vector<Contestant> contestants = {{"prada", "prada", {}},   {"uct", "uct", {}},
                                         {"replan", "replan", {}}, {"hindsight", "hindsight", {}},
                                         {"lrtdp", "lrtdp", {}},   {"random", "random", {}}};
  if (!planners.empty()) {
    std::vector<Contestant> chosen;
    for (const Contestant& c : contestants)
      if (("," + planners + ",").find("," + c.label + ",") != std::string::npos)
        chosen.push_back(c);
    contestants = chosen;
  }

  std::string csv =
      "problem,planner,rounds,successes,success_rate,mean_reward,mean_turns,seconds,"
      "seconds_per_decision\n";
  std::printf("| problem |");
  for (const auto& c : contestants)
    std::printf(" %s |", c.label.c_str());
  std::printf("\n|---|");
  for (std::size_t i = 0; i < contestants.size(); ++i)
    std::printf("---|");
  std::printf("\n");
  for (const std::string& file : problems) {
    const std::string name = fs::path(file).parent_path().parent_path().filename().string() + "/" +
                             fs::path(file).parent_path().filename().string() + "/" +
                             fs::path(file).stem().string();
    std::string row = "| " + name + " |";
    try {
      const auto [d, p] = relational::io::ppddl::readPpddl(domainFor(file), file);
      const relational::io::ConvertedProblem conv = relational::io::convertToNid(d, p);
      const planning::PlanningTask task(conv.domain);
      for (const Contestant& c : contestants) {
        auto planner = planning::makePlanner(c.planner, task);
        for (const auto& s : c.settings)
          planner->parameters().setFromString(s);
        for (const auto& s : sets)
          if (planner->parameters().has(s.substr(0, s.find('='))))
            planner->parameters().setFromString(s);
        planning::TrialSettings ts;
        ts.trials = 1;
        ts.max_steps = turns;
        ts.budget.seconds = decision;
        ts.discount = 1.0;  // the competition's metric: total reward
        util::Stopwatch clock;
        std::size_t done = 0, successes = 0;
        double reward = 0.0, steps = 0.0, decision_seconds = 0.0;
        std::size_t decisions = 0;
        for (std::size_t r = 0; r < rounds; ++r) {
          if (clock.seconds() > budget)
            break;  // out of time: the rest are failures
          ts.seed = util::Rng::derive(1234, r);
          ts.first_round = r;  // the planner keeps its knowledge across the rounds
          ts.session_rounds = rounds;
          ts.session_seconds = budget - clock.seconds();
          const planning::TrialResults tr =
              planning::runTrials(task, *planner, conv.domain.state, ts);
          ++done;
          successes += tr.summary.successes;
          reward += tr.trials[0].reward;
          steps += static_cast<double>(tr.trials[0].steps.size());
          for (const auto& st : tr.trials[0].steps)
            decision_seconds += st.decision_seconds;
          decisions += tr.trials[0].steps.size();
        }
        const double secs = clock.seconds();
        const double rate = static_cast<double>(successes) / static_cast<double>(rounds);
        const double per_decision =
            decisions ? decision_seconds / static_cast<double>(decisions) : 0.0;
        char cell[128];
        std::snprintf(cell, sizeof cell, " %.0f%% / %.1f / %.1f s / %.3f s%s |", 100.0 * rate,
                      reward / static_cast<double>(rounds), secs, per_decision,
                      done < rounds ? " (t)" : "");
        row += cell;
        char line[256];
        std::snprintf(line, sizeof line, "%s,%s,%zu,%zu,%.4f,%.4f,%.2f,%.2f,%.5f\n", name.c_str(),
                      c.label.c_str(), done, successes, rate, reward / static_cast<double>(rounds),
                      done ? steps / static_cast<double>(done) : 0.0, secs, per_decision);
        csv += line;
        std::fprintf(stderr, "%s %s: %zu/%zu in %.1f s\n", name.c_str(), c.label.c_str(), successes,
                     rounds, secs);
      }
    } catch (const std::exception& e) {
      row += std::string(" error: ") + e.what() + " |";
    }
    std::printf("%s\n", row.c_str());
    std::fflush(stdout);
  }
  return bench::writeResults("ippc_benchmark", out, {{"ippc.csv", csv}}) ? 0 : 1;
}
