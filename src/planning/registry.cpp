#include "nidplan/planning/registry.h"

#include "nidplan/planning/hindsight.h"
#include "nidplan/planning/lrtdp.h"
#include "nidplan/planning/prada.h"
#include "nidplan/planning/random_planner.h"
#include "nidplan/planning/replan.h"
#include "nidplan/planning/sst.h"
#include "nidplan/planning/uct.h"
#include "nidplan/util/error.h"

namespace nidplan::planning {

const std::vector<PlannerEntry>& plannerRegistry() {
  static const std::vector<PlannerEntry> registry = {
      {"prada",
       "PRADA (Lang & Toussaint 2010): samples action sequences in the grounded DBN, "
       "factored-frontier inference, best discounted goal probability",
       [](const PlanningTask& t) { return std::make_unique<PradaPlanner>(t, false); }},
      {"aprada", "A-PRADA: PRADA, then drops actions from the best plan while its value rises",
       [](const PlanningTask& t) { return std::make_unique<PradaPlanner>(t, true); }},
      {"uct", "UCT (Kocsis & Szepesvari 2006) over sampled rule outcomes",
       [](const PlanningTask& t) { return std::make_unique<UctPlanner>(t); }},
      {"sst", "sparse sampling trees (Kearns et al. 2002) over sampled rule outcomes",
       [](const PlanningTask& t) { return std::make_unique<SstPlanner>(t); }},
      {"replan",
       "FF-Replan (Yoon et al. 2007): greedy best-first search with h_FF in the all-outcomes "
       "determinization, replanning when an outcome leaves the plan",
       [](const PlanningTask& t) { return std::make_unique<ReplanPlanner>(t); }},
      {"hindsight",
       "FF-Hindsight (Yoon et al. 2008): sampled futures, each solved by greedy best-first "
       "search with h_FF; the action the most futures reach the goal after",
       [](const PlanningTask& t) { return std::make_unique<HindsightPlanner>(t); }},
      {"lrtdp",
       "Labelled RTDP (Bonet & Geffner 2003) on a stochastic shortest path with dead ends, "
       "values first from h_FF on the all-outcomes determinization, kept across decisions and "
       "rounds",
       [](const PlanningTask& t) { return std::make_unique<LrtdpPlanner>(t); }},
      {"random", "baseline: a uniformly random applicable action",
       [](const PlanningTask& t) { return std::make_unique<RandomPlanner>(t); }},
  };
  return registry;
}

std::string plannerNames(const char* separator) {
  std::string s;
  for (const PlannerEntry& e : plannerRegistry())
    s += (s.empty() ? "" : separator) + e.name;
  return s;
}

std::unique_ptr<Planner> makePlanner(const std::string& name, const PlanningTask& task) {
  for (const PlannerEntry& e : plannerRegistry())
    if (e.name == name)
      return e.make(task);
  throw util::InputError("unknown planner '" + name + "' (known: " + plannerNames(", ") + ")");
}

}  // namespace nidplan::planning
