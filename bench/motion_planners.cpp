// AICO, OMPL (RRTConnect + shortcutting) and AICO with the OMPL fallback side by side, in one
// run, over the 18 shipped scenarios (6 each for grasping, placing, homing) with the expert
// precisions: success, planning time, trajectory length; each with two motion layers, the
// reference (AICO's sweeps with relocation, FCL's distances in the collision cost) and the fast
// one (the whole-trajectory Gauss-Newton form, warm-started, and the sphere-covered links). Beside
// them, for the ratio target, RRTConnect + shortcutting alone from the start to AICO's own
// final configuration (the same goal, the same validity checker and motion resolution), where that
// configuration is free. Markdown on stdout and in bench/results/motion_planners.md, CSV in
// bench/results/motion_planners.csv.
//
//   build/bench/motion_planners [--repeats K] [--out DIR] [--only PREFIX]
//                               [--aico NAME=VALUE]... [--ompl NAME=VALUE]... [--planners aico]
//                               [--layers reference|fast|both] [--robot lwr_sdh|arm6_gripper]
//                               [--variant LABEL:NAME=VALUE[,NAME=VALUE...]]...
//
// --robot arm6_gripper runs the mesh robot's primitives and scenarios (primitives/arm6/: 2
// grasps, 1 place, 2 homings; docs/robots.md) instead of the lwr_sdh's 18.
//
// --aico and --ompl set a planner option (nidplan planners lists them) on top of each layer's
// own; --planners aico runs AICO alone. --variant adds a layer: the fast one with the AICO
// settings given changed (e.g. cold:warm_start=0, the fast layer before its warm start), so that
// old and new run side by side in one run.
// Runs with either write their files only to an --out given with them.
//
// Each time is the median of K runs (same seed: the planners are deterministic given it), as
// wall-clock time and as the thread's CPU time (one core; the machine is shared with builds,
// which stretch the wall clock but not the CPU time). --only runs the scenarios whose name
// starts with PREFIX (e.g. grasp_1, for profiling) and writes no files.

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include "bench_options.h"
#include "bench_output.h"
#include "bench_timing.h"
#include "nidplan/motion/motion_planner.h"
#include "nidplan/util/error.h"
#include "nidplan/util/stopwatch.h"

using namespace nidplan;
using bench::median;
using bench::timeMedian;
using bench::Timing;

namespace {

std::string ms(double seconds) {
  if (std::isnan(seconds))
    return "-";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.1f ms", 1e3 * seconds);
  return buf;
}

std::string number(double x, const char* format) {
  if (std::isnan(x))
    return "-";
  char buf[32];
  std::snprintf(buf, sizeof buf, format, x);
  return buf;
}

}  // namespace

int main(int argc, char** argv) {
  int repeats = 3;
  std::string out = std::string(NIDPLAN_SOURCE_DIR) + "/bench/results";
  std::string only;
  motion::AicoOptions aico;
  std::vector<std::string> aico_settings;  // NAME=VALUE, applied over each layer's own
  motion::OmplOptions ompl;
  ompl.seed = 1;
  std::string planners_option;
  std::string layers = "both";
  std::string robot = "lwr_sdh";
  std::vector<std::string> aico_assignments, ompl_assignments;
  CLI::App app{"AICO, OMPL and AICO with the OMPL fallback over the 18 shipped scenarios",
               "motion_planners"};
  app.add_option("--repeats", repeats, "runs per time (the median is reported)")
      ->capture_default_str()
      ->check(cli::kPositive);
  CLI::Option* out_option =
      app.add_option("--out", out, "folder of motion_planners{.csv,.md}")->capture_default_str();
  app.add_option("--only", only, "the scenarios whose name starts with PREFIX; no files");
  app.add_option("--aico", aico_assignments, "an AICO option NAME=VALUE over each layer's own")
      ->allow_extra_args(false);
  app.add_option("--ompl", ompl_assignments, "an OMPL option NAME=VALUE")->allow_extra_args(false);
  std::vector<std::string> variant_texts;
  app.add_option("--variant", variant_texts,
                 "LABEL:NAME=VALUE[,NAME=VALUE...]: the fast layer with these AICO settings "
                 "changed, as one more layer (repeatable)")
      ->allow_extra_args(false);
  app.add_option("--planners", planners_option, "aico: AICO alone")->check(CLI::IsMember({"aico"}));
  app.add_option("--layers", layers, "the motion layers compared")
      ->capture_default_str()
      ->check(CLI::IsMember({"reference", "fast", "both"}));
  app.add_option("--robot", robot, "whose primitives and scenarios")
      ->capture_default_str()
      ->check(CLI::IsMember({"lwr_sdh", "arm6_gripper"}));
  if (const auto exit_code = bench::parseOptions(app, argc, argv))
    return *exit_code;
  const bool aico_only = !planners_option.empty();
  const bool out_given = out_option->count() > 0;
  // settings other than the defaults
  bool custom = aico_only || layers != "both" || robot != "lwr_sdh";
  // a setting's value is checked as the option would be used: in the order given
  const auto applySettings = [&](const char* option, const std::vector<std::string>& texts) {
    for (const std::string& text : texts) {
      try {
        if (option[2] == 'a') {
          aico.parameters().setFromString(text);
          aico_settings.push_back(text);
        } else
          ompl.parameters().setFromString(text);
      } catch (const util::InputError& e) {
        std::fprintf(stderr, "%s %s: %s\n", option, text.c_str(), e.what());
        return false;
      }
      custom = true;
    }
    return true;
  };
  if (!applySettings("--aico", aico_assignments) || !applySettings("--ompl", ompl_assignments))
    return bench::kBadOptions;
  std::vector<std::pair<std::string, std::vector<std::string>>> variants;
  for (const std::string& text : variant_texts) {
    const std::size_t colon = text.find(':');
    std::vector<std::string> settings;
    for (std::size_t from = colon + 1; colon != std::string::npos && from <= text.size();) {
      const std::size_t comma = std::min(text.find(',', from), text.size());
      settings.push_back(text.substr(from, comma - from));
      from = comma + 1;
    }
    motion::AicoOptions check;
    try {
      if (colon == 0 || colon == std::string::npos)
        throw util::InputError("expected LABEL:NAME=VALUE[,NAME=VALUE...]");
      for (const std::string& s : settings)
        check.parameters().setFromString(s);
    } catch (const util::InputError& e) {
      std::fprintf(stderr, "--variant %s: %s\n", text.c_str(), e.what());
      return bench::kBadOptions;
    }
    variants.push_back({text.substr(0, colon), settings});
    custom = true;
  }
  // the command as run, for the results' heading
  std::string command = "build/bench/motion_planners";
  for (int i = 1; i < argc; ++i)
    command += std::string(" ") + argv[i];
  // The committed results are of the defaults: a run with other settings writes only to --out.
  const bool write_files = only.empty() && (!custom || out_given);
  const std::string dir =
      std::string(NIDPLAN_SOURCE_DIR) + (robot == "lwr_sdh" ? "/primitives/" : "/primitives/arm6/");
  const std::vector<std::pair<std::string, std::string>> kinds = {
      {"grasp", "grasp_cylinder.yaml"}, {"place", "place_cylinder.yaml"}, {"home", "homing.yaml"}};
  // The fast layer's settings over the reference's; --aico settings apply to both.
  std::vector<std::pair<std::string, motion::AicoOptions>> layer_options;
  if (layers != "fast")
    layer_options.push_back({"reference", aico});
  if (layers != "reference") {
    motion::AicoOptions fast;
    fast.gauss_newton = 1;
    fast.proximity_spheres = 0.003;
    fast.warm_start = 1;
    for (const std::string& s : aico_settings)
      fast.parameters().setFromString(s);
    layer_options.push_back({"fast", fast});
    // each variant: the fast layer with some settings changed, for old against new in one run
    for (const auto& [label, settings] : variants) {
      motion::AicoOptions v = fast;
      for (const std::string& s : settings)
        v.parameters().setFromString(s);
      layer_options.push_back({label, v});
    }
  }
  struct Row {
    std::string layer, scenario, planner, produced;
    bool success;
    Timing time;
    double length;
    int iterations;
    int evaluations;  // task messages of plan.aico (the seeded run for "ompl+aico")
  };
  struct SameGoal {
    std::string layer, scenario;
    Timing aico, rrt;  // rrt: NaN if AICO's end collides or RRTConnect fails
  };
  std::vector<Row> rows;
  std::vector<SameGoal> same_goal;
  for (const auto& [layer, layer_aico] : layer_options)
    for (const auto& [kind, file] : kinds) {
      const motion::MotionPrimitive primitive = motion::MotionPrimitive::fromFile(dir + file);
      for (int k = 1; k <= 6; ++k) {
        const std::string name = kind + "_" + std::to_string(k);
        if (name.compare(0, only.size(), only) != 0 ||
            !std::filesystem::exists(dir + "scenarios/" + name + ".yaml"))
          continue;
        const motion::Scene scene = motion::Scene::fromFile(dir + "scenarios/" + name + ".yaml");
        const auto bindings = primitive.defaultBindings(scene);
        Eigen::MatrixXd aico_trajectory;
        for (const motion::MotionPlannerEntry& entry : motion::motionPlannerRegistry()) {
          const std::string& pname = entry.name;
          if (aico_only && pname != "aico")
            continue;
          const auto planner = entry.make({layer_aico, ompl});
          motion::MotionPlan plan;
          const Timing t =
              timeMedian(repeats, [&] { plan = planner->plan(primitive, scene, bindings); });
          if (pname == "aico") {
            aico_trajectory = plan.aico.trajectory;
            same_goal.push_back({layer, name, t, {}});
          }
          rows.push_back({layer, name, pname, plan.planner, plan.measures.s, t, plan.measures.l,
                          plan.measures.i, plan.aico.task_evaluations});
          std::fprintf(stderr, "%-9s %-8s %-10s %-10s %s %8.1f ms (cpu %6.1f)  l %.2f  i %d\n",
                       layer.c_str(), name.c_str(), pname.c_str(), plan.planner.c_str(),
                       plan.measures.s ? "ok  " : "FAIL", 1e3 * t.wall, 1e3 * t.cpu,
                       plan.measures.l, plan.measures.i);
        }
        // RRTConnect + shortcutting to AICO's final configuration, in the world the planners
        // build (the primitive's allowed contacts applied).
        const motion::PrimitiveInstance inst = primitive.instantiate(scene, bindings);
        motion::KinematicWorld world(scene);
        motion::applyAllowedContacts(world, inst);
        const Eigen::VectorXd goal = aico_trajectory.row(inst.problem.horizon).transpose();
        world.setConfiguration(goal);
        if (!world.collisions().anyCollision()) {
          motion::OmplResult r;
          const Timing t = timeMedian(repeats, [&] {
            r = motion::planJointPath(world, inst.problem.start, goal, inst.problem.horizon, ompl);
          });
          if (r.solved)
            same_goal.back().rrt = t;
        }
        const SameGoal& g = same_goal.back();
        std::fprintf(stderr, "%-9s %-8s rrt to aico's goal %s (cpu %s), ratio %s\n", layer.c_str(),
                     name.c_str(), ms(g.rrt.wall).c_str(), ms(g.rrt.cpu).c_str(),
                     number(g.rrt.cpu / g.aico.cpu, "%.1f").c_str());
      }
    }
  if (rows.empty()) {
    std::fprintf(stderr, "no scenario starts with '%s'\n", only.c_str());
    return 1;
  }

  std::string md = "# Motion planners over the " +
                   std::to_string(same_goal.size() / layer_options.size()) + " scenarios of " +
                   robot + "\n\n```\n" + command + "\n```\n\nMedians of " +
                   std::to_string(repeats) +
                   " runs per scenario; wall-clock and the thread's CPU time.\n\n"
                   "| layer | planner | success | median time | median CPU | mean time | median "
                   "time, grasps | median CPU, grasps | mean length (successes) |\n"
                   "|---|---|---|---|---|---|---|---|---|\n";
  for (const auto& [layer, layer_aico] : layer_options)
    for (const motion::MotionPlannerEntry& pl : motion::motionPlannerRegistry()) {
      std::vector<double> wall, cpu, grasp, grasp_cpu;
      int ok = 0;
      double len = 0.0, mean = 0.0;
      for (const Row& r : rows) {
        if (r.planner != pl.name || r.layer != layer)
          continue;
        wall.push_back(r.time.wall);
        cpu.push_back(r.time.cpu);
        mean += r.time.wall;
        if (r.scenario.rfind("grasp", 0) == 0) {
          grasp.push_back(r.time.wall);
          grasp_cpu.push_back(r.time.cpu);
        }
        if (r.success) {
          ++ok;
          len += r.length;
        }
      }
      if (wall.empty())
        continue;
      mean /= static_cast<double>(wall.size());
      md += "| " + layer + " | " + pl.name + " | " + std::to_string(ok) + "/" +
            std::to_string(wall.size()) + " | " + ms(median(wall)) + " | " + ms(median(cpu)) +
            " | " + ms(mean) + " | " + ms(median(grasp)) + " | " + ms(median(grasp_cpu)) + " | " +
            number(ok ? len / ok : 0.0, "%.2f") + " rad |\n";
    }
  md +=
      "\nRRTConnect + shortcutting from the start to AICO's final configuration (where it is "
      "free), against the AICO planner of each layer (ratio = RRTConnect time / AICO time, the "
      "thread's CPU time, which a shared machine stretches less than the wall clock):\n\n"
      "| layer | scenario | AICO, CPU | RRTConnect to the same goal, CPU | ratio |\n"
      "|---|---|---|---|---|\n";
  std::string summary;
  for (const auto& [layer, layer_aico] : layer_options) {
    std::vector<double> ratios, grasp_ratios;
    for (const SameGoal& g : same_goal) {
      if (g.layer != layer)
        continue;
      const double ratio = g.rrt.cpu / g.aico.cpu;
      if (!std::isnan(ratio)) {
        ratios.push_back(ratio);
        if (g.scenario.rfind("grasp", 0) == 0)
          grasp_ratios.push_back(ratio);
      }
      md += "| " + layer + " | " + g.scenario + " | " + ms(g.aico.cpu) + " | " + ms(g.rrt.cpu) +
            " | " + number(ratio, "%.1f") + " |\n";
    }
    // Where AICO's time goes: the reference sweep relinearises each step while its belief moves
    // (up to max_relocations times on the way forward and again on the way back) and every step
    // once after the sweep; the Gauss-Newton form every step once per iteration.
    std::vector<double> sweeps, evaluations, per_evaluation, grasp_sweeps, grasp_evaluations;
    for (const Row& r : rows)
      if (r.layer == layer && r.planner == "aico" && r.evaluations > 0) {
        sweeps.push_back(r.iterations);
        evaluations.push_back(r.evaluations);
        per_evaluation.push_back(r.time.cpu / r.evaluations);
        if (r.scenario.rfind("grasp", 0) == 0) {
          grasp_sweeps.push_back(r.iterations);
          grasp_evaluations.push_back(r.evaluations);
        }
      }
    summary += "\n" + layer +
               ": AICO, medians over the scenarios: " + number(median(sweeps), "%.0f") +
               " iterations, " + number(median(evaluations), "%.0f") +
               " task evaluations (grasps: " + number(median(grasp_sweeps), "%.0f") +
               " iterations, " + number(median(grasp_evaluations), "%.0f") +
               " task evaluations), " + number(1e6 * median(per_evaluation), "%.1f") +
               " us of CPU per task evaluation (all of the plan's time, messages, measures and "
               "checks included). Median ratio RRTConnect / AICO: " +
               number(median(ratios), "%.1f") + " over " + std::to_string(ratios.size()) +
               " scenarios; grasps: " + number(median(grasp_ratios), "%.1f") + " over " +
               std::to_string(grasp_ratios.size()) + ".\n";
  }
  md += summary + "\nPer scenario:\n\n```\n";
  for (const Row& r : rows) {
    char line[192];
    std::snprintf(line, sizeof line,
                  "%-9s %-8s %-10s %-10s %s %8.1f ms  cpu %8.1f ms  l %.2f  i %d  evaluations %d\n",
                  r.layer.c_str(), r.scenario.c_str(), r.planner.c_str(), r.produced.c_str(),
                  r.success ? "ok  " : "FAIL", 1e3 * r.time.wall, 1e3 * r.time.cpu, r.length,
                  r.iterations, r.evaluations);
    md += line;
  }
  md += "```\n";
  std::printf("%s", md.c_str());
  if (!write_files)
    return 0;

  std::string csv =
      "layer,scenario,planner,produced_by,success,seconds,length,cpu_seconds,iterations,"
      "evaluations\n";
  for (const Row& r : rows)
    csv += r.layer + "," + r.scenario + "," + r.planner + "," + r.produced + "," +
           (r.success ? "1" : "0") + "," + std::to_string(r.time.wall) + "," +
           std::to_string(r.length) + "," + std::to_string(r.time.cpu) + "," +
           std::to_string(r.iterations) + "," + std::to_string(r.evaluations) + "\n";
  for (const SameGoal& g : same_goal)
    if (!std::isnan(g.rrt.wall))
      csv += g.layer + "," + g.scenario + ",rrt_to_aico_goal,ompl,1," + std::to_string(g.rrt.wall) +
             ",," + std::to_string(g.rrt.cpu) + ",,\n";
  return bench::writeResults("motion_planners", out,
                             {{"motion_planners.csv", csv}, {"motion_planners.md", md}})
             ? 0
             : 1;
}
