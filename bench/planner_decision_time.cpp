// Time per decision of PRADA, UCT and SST on the desktop world with 4, 6, 10 and 20 objects and
// 100, 500 and 2000 samples, all in one run: a Markdown table on stdout, CSV and an SVG plot.
//
//   build/bench/planner_decision_time [--repeats K] [--out DIR]
//
// "Samples" is each planner's own budget: PRADA sampled sequences, UCT episodes, SST branching
// factor b per action and node (SST merges samples that land on the same outcome, so its time
// hardly grows with b). Each cell is the median of K decisions from the start state, each with
// its own seed. Horizons are the libPRADA defaults (PRADA 4, UCT 4, SST 2).

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "bench_options.h"
#include "bench_output.h"
#include "nidplan/planning/registry.h"
#include "nidplan/relational/io/domain_folder.h"
#include "nidplan/util/stopwatch.h"
#include "nidplan/util/svg_plot.h"

using namespace nidplan;

int main(int argc, char** argv) {
  int repeats = 5;
  std::string out = std::string(NIDPLAN_SOURCE_DIR) + "/bench/results";
  CLI::App app{"Time per decision of PRADA, UCT and SST on the desktop problems",
               "planner_decision_time"};
  app.add_option("--repeats", repeats, "decisions per cell (the median is reported)")
      ->capture_default_str()
      ->check(cli::kPositive);
  app.add_option("--out", out, "folder of the CSV and SVG")->capture_default_str();
  if (const auto exit_code = bench::parseOptions(app, argc, argv))
    return *exit_code;
  const std::vector<std::pair<std::string, int>> problems = {
      {"desktop/p4", 4}, {"desktop/p6", 6}, {"desktop/p10", 10}, {"desktop/p20", 20}};
  const std::vector<std::string> planners = {"prada", "uct", "sst"};
  const std::vector<int> samples = {100, 500, 2000};

  struct Cell {
    std::string planner;
    int objects, samples;
    double median, min, max;
    std::string chose;
  };
  std::vector<Cell> cells;
  for (const auto& [problem, objects] : problems) {
    const relational::Domain d = relational::io::loadDomain(relational::io::DomainFiles::inFolder(
        std::string(NIDPLAN_SOURCE_DIR) + "/domains/" + problem));
    const planning::PlanningTask task(d);
    for (const std::string& name : planners)
      for (int n : samples) {
        auto planner = planning::makePlanner(name, task);
        planner->parameters().set("samples", n);
        std::vector<double> t;
        std::string chose;
        // one decision first to build cached state (PRADA's grounding), not timed
        planner->decide(d.state, {});
        for (int k = 0; k < repeats; ++k) {
          planner->seed(static_cast<std::uint64_t>(k + 1));
          util::Stopwatch clock;
          const planning::Decision dec = planner->decide(d.state, {});
          t.push_back(clock.seconds());
          chose = dec.action ? task.actionName(*dec.action) : planning::toString(dec.status);
        }
        std::sort(t.begin(), t.end());
        cells.push_back({name, objects, n, t[t.size() / 2], t.front(), t.back(), chose});
        std::fprintf(stderr, "%-6s %2d objects %5d samples: %10.6f s  (%s)\n", name.c_str(),
                     objects, n, t[t.size() / 2], chose.c_str());
      }
  }

  // Markdown table: rows planner x samples, columns objects
  std::printf("| planner | samples |");
  for (const auto& p : problems)
    std::printf(" %d objects |", p.second);
  std::printf("\n|---|---|");
  for (std::size_t i = 0; i < problems.size(); ++i)
    std::printf("---|");
  std::printf("\n");
  for (const std::string& name : planners)
    for (int n : samples) {
      std::printf("| %s | %d |", name.c_str(), n);
      for (const auto& p : problems)
        for (const Cell& c : cells)
          if (c.planner == name && c.samples == n && c.objects == p.second)
            std::printf(" %.2f ms |", 1e3 * c.median);
      std::printf("\n");
    }

  std::string csv = "planner,objects,samples,median_seconds,min_seconds,max_seconds,first_choice\n";
  for (const Cell& c : cells)
    csv += c.planner + "," + std::to_string(c.objects) + "," + std::to_string(c.samples) + "," +
           std::to_string(c.median) + "," + std::to_string(c.min) + "," + std::to_string(c.max) +
           "," + c.chose + "\n";
  std::vector<util::PlotSeries> series;
  for (const std::string& name : planners)
    for (int n : samples) {
      util::PlotSeries s{name + ", " + std::to_string(n) + " samples", {}, {}, name != "prada"};
      for (const Cell& c : cells)
        if (c.planner == name && c.samples == n) {
          s.x.push_back(c.objects);
          s.y.push_back(1e3 * c.median);
        }
      series.push_back(s);
    }
  util::PlotOptions o;
  o.title = "Time per decision on the desktop world (median of " + std::to_string(repeats) + ")";
  o.x_label = "objects";
  o.y_label = "milliseconds per decision";
  o.log_y = true;
  o.width = 820;
  if (!bench::writeResults(
          "planner_decision_time", out,
          {{"decision_time.csv", csv}, {"decision_time.svg", util::renderLinePlot(series, o)}}))
    return 1;
  std::fprintf(stderr, "wrote %s/decision_time.csv and .svg\n", out.c_str());
  return 0;
}
