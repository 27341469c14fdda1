// nidplan motion PRIMITIVE SCENARIO: plan one motion primitive in one scenario, print its
// measures (thesis 4.3.1), write the trajectory (CSV) and the measures (JSON).

#include <algorithm>
#include <cstdio>
#include <iostream>
#include <map>
#include <optional>
#include <set>
#include <stdexcept>

#include "commands.h"
#include "exit_codes.h"
#include "motion_settings.h"
#include "nidplan/motion/motion_planner.h"
#include "nidplan/motion/motion_report.h"
#include "nidplan/relational/io/prada_files.h"
#include "nidplan/sim/primitive_trial.h"
#include "nidplan/util/atomic_file.h"
#include "nidplan/util/error.h"
#include "nidplan/view/trajectory_page.h"
#include "option_checks.h"

namespace nidplan::cli {

namespace {

struct MotionOptions {
  std::string primitive, scenario;
  std::string planner = "aico+ompl";
  std::string precisions;
  std::uint64_t seed = 1;
  double time_limit = motion::OmplOptions{}.time_limit;
  std::vector<std::string> binds;
  std::string out;
  std::string html;  // the trajectory page
  bool json = false;
  bool execute = false;
  std::string domain;     // for the observed state
  MotionSettings motion;  // --aico, --ompl
};

// The physics trial's report: contacts, disturbed objects, the grasp test, the observed
// states, and why the action failed.
void printTrial(const sim::TrialResult& t) {
  if (!t.executed) {
    std::printf("execute: no trajectory to execute\n");
  } else {
    std::printf("executed in Bullet: %d steps of 10 ms\n", t.execution.steps);
    const std::vector<std::string> lines = t.execution.reportLines();
    for (const std::string& line : lines)
      std::printf("  %s\n", line.c_str());
    if (lines.empty())
      std::printf("  no contact, nothing moved\n");
    if (t.grasp)
      std::printf("grasp test on %s: g = %d steps%s\n", t.grasp_object.c_str(), t.grasp->g,
                  t.grasp->held ? " (held to the end)" : "");
    // each state on its own line, which a failure below ("... in the observed start state")
    // refers to
    std::printf("observed start: %s\n", relational::io::writeStateLiterals(
                                            t.observed_start, t.domain.symbols, t.domain.objects)
                                            .c_str());
    std::printf("observed end:   %s\n", relational::io::writeStateLiterals(
                                            t.observed_end, t.domain.symbols, t.domain.objects)
                                            .c_str());
  }
  std::printf("action %s\n", t.success ? "succeeded" : "failed:");
  for (const std::string& f : t.failures)
    std::printf("  %s\n", f.c_str());
}

int run(const MotionOptions& o) {
  if (o.execute && o.json)
    throw util::InputError("--execute prints a report for people: leave out --json");
  motion::MotionPrimitive primitive = motion::MotionPrimitive::fromFile(o.primitive);
  if (!o.precisions.empty()) {
    const TunedOption tuned = parseTunedOption(o.precisions);
    checkTunedAction(tuned, primitive.action(), o.primitive);
    motion::applyPrecisionsFile(primitive, tuned.file);
  }
  const motion::Scene scene = motion::Scene::fromFile(o.scenario);
  std::map<std::string, std::string> bindings = primitive.defaultBindings(scene);
  std::set<std::string> bound_by_option;
  for (const std::string& b : o.binds) {
    const auto eq = b.find('=');
    if (eq == std::string::npos || eq == 0)
      throw util::InputError("--bind takes ARGUMENT=OBJECT, got '" + b + "'");
    const std::string argument = b.substr(0, eq), object = b.substr(eq + 1);
    const std::vector<std::string>& arguments = primitive.arguments();
    if (std::find(arguments.begin(), arguments.end(), argument) == arguments.end()) {
      std::string list;
      for (const std::string& a : arguments)
        list += (list.empty() ? "" : ", ") + a;
      throw util::InputError("--bind " + b + ": " + o.primitive + " has no argument '" + argument +
                             "' (its arguments: " + (list.empty() ? "none" : list) + ")");
    }
    if (!scene.hasObject(object))
      throw util::InputError("--bind " + b + ": " + o.scenario + " has no object '" + object + "'");
    if (!bound_by_option.insert(argument).second)
      throw util::InputError("--bind " + b + ": " + argument + " is bound twice");
    if (argument == primitive.heldArgument() &&
        scene.object(object).role != motion::ObjectRole::Held)
      throw util::InputError("--bind " + b + ": " + argument +
                             " is the object in the hand (held: " + argument + " in " +
                             o.primitive + "), and " + o.scenario + " does not hold " + object);
    bindings[argument] = object;
  }
  // an action's arguments are distinct objects, as the planner grounds them
  auto how = [&](const std::string& a) {
    return bound_by_option.count(a) ? std::string()
           : a == primitive.heldArgument()
               ? " (" + a + " by default: the object in the hand)"
               : " (" + a + " by default: the scenario's targets in order)";
  };
  for (const auto& [a, object] : bindings)
    for (const auto& [other, other_object] : bindings)
      if (a < other && object == other_object)
        throw util::InputError("--bind: " + a + " and " + other + " are both bound to '" + object +
                               "'" + how(a) + how(other) +
                               "; an action's arguments are distinct objects");
  primitive.checkBound(scene, bindings);
  // -o FILE[.csv]: FILE.csv and FILE.json, checked before the planning
  std::string base = o.out;
  if (base.size() > 4 && base.compare(base.size() - 4, 4, ".csv") == 0)
    base.resize(base.size() - 4);
  if (!o.out.empty()) {
    if (base.empty() || base.back() == '/')  // FILE.csv or FILE.json a folder: checked below
      throw util::InputError("-o " + o.out +
                             ": give a file name, FILE or FILE.csv (FILE.json goes beside it)");
    util::checkWritable(base + ".csv");
    util::checkWritable(base + ".json");
  }
  if (!o.html.empty()) {
    util::checkWritable(o.html);
    util::checkNotAnInput(o.html, {o.primitive, o.scenario});
  }
  motion::OmplOptions ompl;
  ompl.seed = o.seed;
  try {  // the same range as --ompl time_limit=: beyond it OMPL's timer overflows
    ompl.parameters().set("time_limit", o.time_limit);
  } catch (const util::InputError& e) {
    throw util::InputError(std::string("--time-limit: ") + e.what());
  }
  motion::AicoOptions aico;
  o.motion.applyTo(aico, ompl);
  const auto planner = motion::makeMotionPlanner(o.planner, {aico, ompl});
  std::optional<sim::TrialResult> trial;
  if (o.execute) {
    const relational::Domain domain = sim::actionDomain(primitive, o.domain);
    sim::TrialSettings settings;
    settings.planner = o.planner;
    settings.ompl = ompl;
    settings.aico = aico;
    if (!o.html.empty())
      settings.execution.record_every = view::kPageFrameSteps;
    trial = sim::runTrial(primitive, scene, bindings, domain, settings, o.seed);
  }
  const motion::MotionPlan plan = trial ? trial->plan : planner->plan(primitive, scene, bindings);
  const std::string json = motion::measuresJson(plan);
  std::vector<std::pair<std::string, std::string>> files;
  if (!o.out.empty()) {
    files.push_back({base + ".csv", motion::trajectoryCsv(*scene.robot, plan.trajectory)});
    files.push_back({base + ".json", json + "\n"});
  }
  if (!o.html.empty()) {
    view::TrajectoryPageInput page;
    page.title = "nidplan motion " + primitive.action() + " in " + o.scenario +
                 (trial ? " (executed in Bullet)" : "");
    page.scene = &scene;
    page.primitive = &primitive;
    page.bindings = bindings;
    page.plan = &plan;
    page.trial = trial ? &*trial : nullptr;
    files.push_back({o.html, view::trajectoryPage(page)});
  }
  util::writeFilesAtomically(files);  // all or none
  if (o.json) {
    std::cout << json << "\n";
  } else {
    const motion::TrajectoryMeasures& m = plan.measures;
    std::printf("nidplan motion %s in %s: planner %s (asked %s), %.3f s\n",
                primitive.action().c_str(), o.scenario.c_str(), plan.planner.c_str(),
                o.planner.c_str(), plan.seconds);
    // eq. 4.20 on the measures alone; with --execute the trial's verdict follows below
    std::printf("%-10s %10s %10s %10s %10s %6s %10s %8s\n", "eq. 4.20", "d [m]", "c", "m",
                "l [rad]", "i", "converged", "free");
    std::printf("%-10s %10.4f %10.4f %10.4f %10.4f %6d %10s %8s\n", m.s ? "yes" : "no", m.d, m.c,
                m.m, m.l, m.i, plan.aico.converged ? "yes" : "no",
                plan.collision_free ? "yes" : "no");
    for (const std::string& b : m.brokenThresholds())
      std::printf("eq. 4.20 fails: %s\n", b.c_str());
    if (!m.worst_pair.empty())
      std::printf("closest pair: %s\n", m.worst_pair.c_str());
    // The fallback ran and gave nothing better: say why, so the user knows what to change.
    if (plan.planner == "aico" && !plan.ompl.solved && !plan.ompl.message.empty())
      std::printf("OMPL fallback: %s\n", plan.ompl.message.c_str());
    // No planner produced a trajectory: the row above is of nothing; say why.
    if (plan.planner == "none")
      std::printf("no trajectory: OMPL: %s\n",
                  plan.ompl.message.empty() ? "no path" : plan.ompl.message.c_str());
    if (plan.ompl.solved && !plan.ompl.via_times.empty()) {
      std::printf("%s via the task windows' ends at t =",
                  plan.planner == "ompl" ? "OMPL path" : "OMPL path (AICO's seed)");
      for (int t : plan.ompl.via_times)
        std::printf(" %d", t);
      std::printf("\n");
    }
    if (!o.out.empty())
      std::printf("wrote the trajectory and the measures beside %s\n", o.out.c_str());
    if (!o.html.empty())
      std::printf("wrote the trajectory page %s\n", o.html.c_str());
  }
  if (trial) {
    printTrial(*trial);
    return trial->success ? kSolved : kNotSolved;
  }
  return plan.measures.s ? kSolved : kNotSolved;
}

}  // namespace

Subcommand addMotionCommand(CLI::App& app) {
  auto o = std::make_shared<MotionOptions>();
  CLI::App* sub =
      app.add_subcommand("motion", "Plan a motion primitive in a scenario (AICO, OMPL fallback)");
  sub->add_option("PRIMITIVE", o->primitive,
                  "primitive file (YAML), e.g. primitives/grasp_cylinder.yaml")
      ->required();
  sub->add_option("SCENARIO", o->scenario,
                  "scenario file (YAML), e.g. primitives/scenarios/grasp_1.yaml")
      ->required();
  sub->add_option("--planner,--motion-planner", o->planner,
                  "motion planner: " + motion::motionPlannerNames("|"))
      ->capture_default_str();
  o->motion.addTo(sub);
  sub->add_option("--tuned,--precisions", o->precisions,
                  "tuned precisions: ACTION=PRECISIONS_FILE (or the file alone; YAML: "
                  "TASK.FIELD: value)");
  sub->add_option("--bind", o->binds, "bind a primitive argument to a scene object, ARG=OBJECT");
  addSeedOption(sub, &o->seed, "seed of the OMPL fallback");
  sub->add_option("--time-limit", o->time_limit,
                  "seconds for RRTConnect, a safety net behind its budget of collision checks "
                  "(--ompl checks=N)")
      ->capture_default_str()
      ->check(kPositive);
  sub->add_option("-o,--out", o->out,
                  "write FILE.csv (trajectory, a row per time step) and FILE.json (measures)");
  sub->add_option("--html", o->html,
                  "write FILE: a page that shows the motion in 3D (with --execute: the physics "
                  "execution), self-contained, for any browser (docs/viewer.md)");
  sub->add_flag("--json", o->json, "print the measures as JSON");
  sub->add_flag(
      "--execute", o->execute,
      "run the trajectory in Bullet: contacts, moved objects, the grasp test, the observed state");
  sub->add_option(
      "--domain", o->domain,
      "with --execute: the domain folder of the action's rule (default: the primitive's domain:)");
  return {sub, [o]() { return run(*o); }};
}

}  // namespace nidplan::cli
