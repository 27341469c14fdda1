// The integrated loop on noisy worlds (`nidplan run --trials --noise`): how many actions the
// robot needs to stack the cylinder a on the box b (domains/robot_table, goal on(a b); with
// --goal full, the domain's own goal, on(a b) and home(robot)), and
// how often each grasp it tries holds, with the expert grasp precisions, the hand-tuned ones
// and the CMA-ES ones of docs/chapter5 (the thesis's budget). Replanning recovers from failed
// grasps, so a weaker primitive shows as more actions, not only as fewer goals: the thesis's
// point that better primitives make the symbolic plans more feasible, measured in the loop.
//
//   build/bench/integrated_loop [--trials N] [--noise a,b,...] [--variant NAME=PRECISIONS]...
//                               [--goal stack|full] [--layer reference|fast] [--out DIR]
//
// Writes DIR/integrated_loop{.csv,.md,_actions.svg,_grasps.svg} (integrated_loop_full* for
// --goal full; with "_fast" for --layer fast: AICO's Gauss-Newton form on sphere-covered
// links).

#include <cstdio>
#include <cstdlib>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "bench_options.h"
#include "bench_output.h"
#include "nidplan/agent/loop_trials.h"
#include "nidplan/motion/motion_report.h"
#include "nidplan/planning/registry.h"
#include "nidplan/relational/io/domain_folder.h"
#include "nidplan/util/error.h"
#include "nidplan/util/stopwatch.h"
#include "nidplan/util/svg_plot.h"

using namespace nidplan;

namespace {

const std::string kSource = NIDPLAN_SOURCE_DIR;

struct Options {
  int trials = 20;
  std::vector<double> noise = {0.0, 0.02, 0.04, 0.06};
  std::string out = kSource + "/bench/results";
  bool full_goal = false;   // the domain's reward.dat instead of reward-stack.dat
  bool fast_layer = false;  // --layer fast
  std::vector<std::pair<std::string, std::string>> variants;  // more grasp precisions to try
};

struct Variant {
  std::string name;
  std::string grasp_precisions;  // empty: the expert's
};

struct Row {
  std::string variant;
  double noise = 0;
  agent::LoopTrialsSummary summary;
  double seconds = 0;
};

std::vector<double> parseList(const std::string& text) {
  std::vector<double> out;
  std::stringstream in(text);
  std::string item;
  while (std::getline(in, item, ',')) {
    std::size_t used = 0;
    out.push_back(std::stod(item, &used));
    if (used != item.size())
      throw std::invalid_argument(item);
  }
  if (out.empty())
    throw std::invalid_argument(text);
  return out;
}

const agent::ActionTally* tally(const agent::LoopTrialsSummary& s, const std::string& action) {
  for (const agent::ActionTally& a : s.actions)
    if (a.action == action)
      return &a;
  return nullptr;
}

double graspRate(const agent::LoopTrialsSummary& s) {
  const agent::ActionTally* g = tally(s, "graspCylinder");
  return g && g->taken ? static_cast<double>(g->desired) / g->taken : 0.0;
}

}  // namespace

int main(int argc, char** argv) {
  Options o;
  std::string noise_option, goal_option = "stack", layer_option = "reference";
  std::vector<std::string> variant_options;
  CLI::App app{"The integrated loop on noisy worlds: actions to stack a on b, grasps that hold",
               "integrated_loop"};
  app.add_option("--trials", o.trials, "trials per variant and noise level")
      ->capture_default_str()
      ->check(cli::kPositive);
  app.add_option("--noise", noise_option, "noise levels a,b,... [m] (default 0,0.02,0.04,0.06)")
      ->check(CLI::Validator(
          [](std::string& text) {
            try {
              (void)parseList(text);
              return std::string();
            } catch (const std::exception&) {
              return "not a list of numbers a,b,...: " + text;
            }
          },
          "a,b,..."));
  app.add_option("--variant", variant_options,
                 "more grasp precisions to try, NAME=PRECISIONS (a precisions or primitive file)")
      ->allow_extra_args(false)
      ->check(CLI::Validator(
          [](std::string& text) {
            const std::size_t eq = text.find('=');
            if (eq == std::string::npos || eq == 0)
              return "not NAME=PRECISIONS: " + text;
            // checked before any trial runs: a missing file would otherwise end a long run
            std::string file = text.substr(eq + 1);
            return CLI::ExistingFile(file);
          },
          "NAME=PRECISIONS"));
  app.add_option("--goal", goal_option, "stack: on(a b); full: the domain's own goal")
      ->capture_default_str()
      ->check(CLI::IsMember({"stack", "full"}));
  app.add_option("--layer", layer_option, "the motion layer")
      ->capture_default_str()
      ->check(CLI::IsMember({"reference", "fast"}));
  app.add_option("--out", o.out, "folder of the results")->capture_default_str();
  if (const auto exit_code = bench::parseOptions(app, argc, argv))
    return *exit_code;
  if (!noise_option.empty())
    o.noise = parseList(noise_option);
  o.full_goal = goal_option == "full";
  o.fast_layer = layer_option == "fast";
  for (const std::string& v : variant_options)
    o.variants.emplace_back(v.substr(0, v.find('=')), v.substr(v.find('=') + 1));
  try {
    relational::io::DomainFiles files =
        relational::io::DomainFiles::inFolder(kSource + "/domains/robot_table");
    files.reward =
        kSource + "/domains/robot_table/" + (o.full_goal ? "reward.dat" : "reward-stack.dat");
    const std::string goal = o.full_goal ? "on(a b) and home(robot)" : "on(a b)";
    const std::string stem = std::string(o.full_goal ? "integrated_loop_full" : "integrated_loop") +
                             (o.fast_layer ? "_fast" : "");
    const relational::Domain domain = relational::io::loadDomain(files);
    const planning::PlanningTask task(domain);
    auto planner = planning::makePlanner("prada", task);
    const motion::Scene world =
        motion::Scene::fromFile(kSource + "/primitives/worlds/robot_table.yaml");
    agent::LoopSettings settings;
    settings.trial.planner = "aico+ompl";
    if (o.fast_layer) {
      settings.trial.aico.gauss_newton = 1;
      settings.trial.aico.proximity_spheres = 0.003;
    }
    settings.max_steps = 8;

    std::vector<Variant> variants = {
        {"expert", ""},
        {"hand-tuned grasp", kSource + "/primitives/grasp_cylinder.tuned-by-hand.yaml"},
        {"CMA grasp", kSource + "/docs/chapter5/grasp_cylinder/tune/precisions.yaml"}};
    for (const auto& [name, precisions] : o.variants)
      variants.push_back({name, precisions});
    std::vector<Row> rows;
    for (const Variant& v : variants) {
      motion::MotionPrimitive grasp =
          motion::MotionPrimitive::fromFile(kSource + "/primitives/grasp_cylinder.yaml");
      if (!v.grasp_precisions.empty())
        motion::applyPrecisionsFile(grasp, v.grasp_precisions);
      const agent::ActionPrimitives primitives(
          {grasp, motion::MotionPrimitive::fromFile(kSource + "/primitives/place_cylinder.yaml"),
           motion::MotionPrimitive::fromFile(kSource + "/primitives/homing.yaml")},
          domain);
      for (double noise : o.noise) {
        util::Stopwatch clock;
        const auto trials =
            agent::runLoopTrials(*planner, primitives, world, settings, o.trials, noise);
        rows.push_back({v.name, noise, agent::summarize(trials, domain), clock.seconds()});
        const Row& r = rows.back();
        std::fprintf(stderr, "%-26s noise %.2f: goal %d/%d, %.2f actions, grasp rate %.2f\n",
                     v.name.c_str(), noise, r.summary.goals, r.summary.trials,
                     r.summary.mean_actions, graspRate(r.summary));
      }
    }

    std::string csv = "variant,noise,trials,goals,mean_actions,grasps_taken,grasps_held,seconds\n";
    std::string md = "Integrated loop, goal " + goal + " in primitives/worlds/robot_table.yaml, " +
                     std::to_string(o.trials) +
                     " trials per cell (PRADA, AICO with the OMPL fallback, at most 8 actions; "
                     "`build/bench/integrated_loop" +
                     std::string(o.full_goal ? " --goal full" : "") +
                     std::string(o.fast_layer ? " --layer fast" : "") +
                     "`). CMA grasp: the precisions of "
                     "docs/chapter5/grasp_cylinder (10 restarts of 2000 evaluations).";
    // each --variant's file, relative to the source tree when inside it
    for (const auto& [name, precisions] : o.variants) {
      std::string file = precisions;
      if (file.rfind(kSource + "/", 0) == 0)
        file = file.substr(kSource.size() + 1);
      md += " " + name + ": " + file + ".";
    }
    md +=
        "\n\n"
        "| grasp precisions | noise (m) | goal reached | mean actions | grasps held / tried |\n"
        "|---|---|---|---|---|\n";
    std::vector<util::PlotSeries> actions_plot, rate_plot;
    for (const Variant& v : variants) {
      actions_plot.push_back({v.name, {}, {}, false});
      rate_plot.push_back({v.name, {}, {}, false});
    }
    for (const Row& r : rows) {
      const agent::ActionTally* g = tally(r.summary, "graspCylinder");
      const int taken = g ? g->taken : 0, held = g ? g->desired : 0;
      char line[256];
      std::snprintf(line, sizeof line, "%s,%g,%d,%d,%.4f,%d,%d,%.1f\n", r.variant.c_str(), r.noise,
                    r.summary.trials, r.summary.goals, r.summary.mean_actions, taken, held,
                    r.seconds);
      csv += line;
      std::snprintf(line, sizeof line, "| %s | %.2f | %d/%d | %.2f | %d/%d (%.2f) |\n",
                    r.variant.c_str(), r.noise, r.summary.goals, r.summary.trials,
                    r.summary.mean_actions, held, taken, graspRate(r.summary));
      md += line;
      for (std::size_t k = 0; k < variants.size(); ++k)
        if (variants[k].name == r.variant) {
          actions_plot[k].x.push_back(r.noise);
          actions_plot[k].y.push_back(r.summary.mean_actions);
          rate_plot[k].x.push_back(r.noise);
          rate_plot[k].y.push_back(graspRate(r.summary));
        }
    }
    util::PlotOptions actions_options{"Integrated loop: actions to reach " + goal, "noise (m)",
                                      "mean actions per trial"};
    util::PlotOptions rate_options{"Integrated loop: grasps that held", "noise (m)",
                                   "held / tried"};
    std::printf("%s", md.c_str());
    if (!bench::writeResults(
            "integrated_loop", o.out,
            {{stem + ".csv", csv},
             {stem + ".md", md},
             {stem + "_actions.svg", util::renderLinePlot(actions_plot, actions_options)},
             {stem + "_grasps.svg", util::renderLinePlot(rate_plot, rate_options)}}))
      return 1;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "integrated_loop: %s\n", e.what());
    return 2;
  }
  return 0;
}
