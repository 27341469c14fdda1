// AICO, OMPL (RRTConnect + shortcutting) and AICO with the OMPL fallback side by side, in one
// run, over the 18 shipped scenarios (6 each for grasping, placing, homing) with the expert
// precisions: success, planning time, trajectory length. Markdown table on stdout, CSV in
// bench/results/motion_planners.csv.
//
//   build/bench/motion_planners [--repeats K] [--out DIR]
//
// Each time is the median of K runs (same seed: the planners are deterministic given it).

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "nidplan/motion/motion_planner.h"
#include "nidplan/util/atomic_file.h"
#include "nidplan/util/stopwatch.h"

using namespace nidplan;

int main(int argc, char** argv) {
  int repeats = 3;
  std::string out = std::string(NIDPLAN_SOURCE_DIR) + "/bench/results";
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string a = argv[i];
    if (a == "--repeats")
      repeats = std::max(1, std::atoi(argv[i + 1]));
    else if (a == "--out")
      out = argv[i + 1];
  }
  const std::string dir = std::string(NIDPLAN_SOURCE_DIR) + "/primitives/";
  const std::vector<std::pair<std::string, std::string>> kinds = {
      {"grasp", "grasp_cylinder.yaml"}, {"place", "place_cylinder.yaml"}, {"home", "homing.yaml"}};
  const std::vector<std::pair<std::string, motion::PlannerChoice>> planners = {
      {"aico", motion::PlannerChoice::Aico},
      {"ompl", motion::PlannerChoice::Ompl},
      {"aico+ompl", motion::PlannerChoice::AicoThenOmpl}};
  struct Row {
    std::string scenario, planner, produced;
    bool success;
    double seconds, length;
  };
  std::vector<Row> rows;
  for (const auto& [kind, file] : kinds) {
    const motion::MotionPrimitive primitive = motion::MotionPrimitive::fromFile(dir + file);
    for (int k = 1; k <= 6; ++k) {
      const std::string name = kind + "_" + std::to_string(k);
      const motion::Scene scene = motion::Scene::fromFile(dir + "scenarios/" + name + ".yaml");
      for (const auto& [pname, choice] : planners) {
        std::vector<double> t;
        motion::MotionPlan plan;
        for (int r = 0; r < repeats; ++r) {
          motion::OmplOptions o;
          o.seed = 1;
          util::Stopwatch clock;
          plan = motion::planPrimitive(primitive, scene, primitive.defaultBindings(scene), choice,
                                       {}, o);
          t.push_back(clock.seconds());
        }
        std::sort(t.begin(), t.end());
        rows.push_back(
            {name, pname, plan.planner, plan.measures.s, t[t.size() / 2], plan.measures.l});
        std::fprintf(stderr, "%-8s %-10s %-10s %s %8.1f ms  l %.2f\n", name.c_str(), pname.c_str(),
                     plan.planner.c_str(), plan.measures.s ? "ok  " : "FAIL", 1e3 * t[t.size() / 2],
                     plan.measures.l);
      }
    }
  }
  std::printf(
      "| planner | success | median time | mean time | mean length (successes) "
      "|\n|---|---|---|---|---|\n");
  for (const auto& [pname, choice] : planners) {
    std::vector<double> t;
    int ok = 0;
    double len = 0.0;
    for (const Row& r : rows) {
      if (r.planner != pname)
        continue;
      t.push_back(r.seconds);
      if (r.success) {
        ++ok;
        len += r.length;
      }
    }
    std::vector<double> sorted = t;
    std::sort(sorted.begin(), sorted.end());
    double mean = 0.0;
    for (double x : t)
      mean += x;
    mean /= static_cast<double>(t.size());
    std::printf("| %s | %d/%zu | %.1f ms | %.1f ms | %.2f rad |\n", pname.c_str(), ok, t.size(),
                1e3 * sorted[sorted.size() / 2], 1e3 * mean, ok ? len / ok : 0.0);
  }
  std::string csv = "scenario,planner,produced_by,success,seconds,length\n";
  for (const Row& r : rows)
    csv += r.scenario + "," + r.planner + "," + r.produced + "," + (r.success ? "1" : "0") + "," +
           std::to_string(r.seconds) + "," + std::to_string(r.length) + "\n";
  try {
    util::writeFileAtomically(out + "/motion_planners.csv", csv);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return 1;
  }
  return 0;
}
