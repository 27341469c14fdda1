// nidplan motion PRIMITIVE SCENARIO: plan one motion primitive in one scenario, print its
// measures (thesis 4.3.1), write the trajectory (CSV) and the measures (JSON).

#include <cstdio>
#include <iostream>
#include <map>

#include "commands.h"
#include "exit_codes.h"
#include "nidplan/motion/motion_planner.h"
#include "nidplan/motion/motion_report.h"
#include "nidplan/relational/io/domain_folder.h"
#include "nidplan/relational/io/prada_files.h"
#include "nidplan/sim/execution.h"
#include "nidplan/sim/grasp_test.h"
#include "nidplan/sim/observed_state.h"
#include "nidplan/sim/physics_world.h"
#include "nidplan/util/atomic_file.h"
#include "nidplan/util/error.h"

namespace nidplan::cli {

namespace {

struct MotionOptions {
  std::string primitive, scenario;
  std::string planner = "aico+ompl";
  std::string precisions;
  std::uint64_t seed = 1;
  double time_limit = 2.0;
  std::vector<std::string> binds;
  std::string out;
  bool json = false;
  bool execute = false;
  std::string domain;  // for the observed state
};

// Runs the plan in Bullet: contacts, disturbed objects, the grasp test for a primitive whose
// desired outcome holds something in the hand, and the state read off the geometry.
void execute(const MotionOptions& o, const motion::MotionPrimitive& primitive,
             const motion::Scene& scene, const std::map<std::string, std::string>& bindings,
             const motion::MotionPlan& plan) {
  if (plan.trajectory.rows() == 0) {
    std::printf("execute: no trajectory to execute\n");
    return;
  }
  sim::PhysicsWorld world(scene);
  const sim::ExecutionResult r = sim::executeTrajectory(world, plan.trajectory);
  std::printf("executed in Bullet: %d steps of 10 ms\n", r.steps);
  for (const std::string& line : r.reportLines())
    std::printf("  %s\n", line.c_str());
  if (r.reportLines().empty())
    std::printf("  no contact, nothing moved\n");
  if (primitive.outcome().find("inhand(") != std::string::npos && !primitive.arguments().empty()) {
    const std::string target = bindings.at(primitive.arguments().front());
    const sim::GraspTestResult g = sim::GraspTest().run(world, target);
    std::printf("grasp test on %s: g = %d of %d steps%s\n", target.c_str(), g.g, 1000,
                g.held ? " (held)" : "");
  }
  if (!o.domain.empty()) {
    const relational::Domain d =
        relational::io::loadDomain(relational::io::DomainFiles::inFolder(o.domain));
    const sim::ObservedState obs = sim::observeState(world, d, sim::ObservationSettings{});
    std::printf("observed state: %s",
                relational::io::writeState(obs.state, d.symbols, d.objects).c_str());
    for (const std::string& u : obs.unmapped_objects)
      std::printf("  (scene object %s is not in the domain)\n", u.c_str());
  }
}

int run(const MotionOptions& o) {
  if (o.execute && o.json)
    throw util::InputError("--execute prints a report for people: leave out --json");
  motion::MotionPrimitive primitive = motion::MotionPrimitive::fromFile(o.primitive);
  if (!o.precisions.empty())
    motion::applyPrecisionsFile(primitive, o.precisions);
  const motion::Scene scene = motion::Scene::fromFile(o.scenario);
  std::map<std::string, std::string> bindings = primitive.defaultBindings(scene);
  for (const std::string& b : o.binds) {
    const auto eq = b.find('=');
    if (eq == std::string::npos || eq == 0)
      throw util::InputError("--bind takes ARGUMENT=OBJECT, got '" + b + "'");
    bindings[b.substr(0, eq)] = b.substr(eq + 1);
  }
  motion::OmplOptions ompl;
  ompl.seed = o.seed;
  ompl.time_limit = o.time_limit;
  const motion::MotionPlan plan =
      motion::planPrimitive(primitive, scene, bindings, motion::plannerChoiceFromName(o.planner),
                            motion::AicoOptions{}, ompl);
  const std::string json = motion::measuresJson(plan);
  if (!o.out.empty()) {
    std::string base = o.out;
    if (base.size() > 4 && base.compare(base.size() - 4, 4, ".csv") == 0)
      base.resize(base.size() - 4);
    util::writeFileAtomically(base + ".csv", motion::trajectoryCsv(*scene.robot, plan.trajectory));
    util::writeFileAtomically(base + ".json", json + "\n");
  }
  if (o.json) {
    std::cout << json << "\n";
  } else {
    const motion::TrajectoryMeasures& m = plan.measures;
    std::printf("nidplan motion %s in %s: planner %s (asked %s), %.3f s\n",
                primitive.action().c_str(), o.scenario.c_str(), plan.planner.c_str(),
                o.planner.c_str(), plan.seconds);
    std::printf("%-10s %10s %10s %10s %10s %6s %10s %8s\n", "success", "d [m]", "c", "m", "l [rad]",
                "i", "converged", "free");
    std::printf("%-10s %10.4f %10.4f %10.4f %10.4f %6d %10s %8s\n", m.s ? "yes" : "no", m.d, m.c,
                m.m, m.l, m.i, plan.aico.converged ? "yes" : "no",
                plan.collision_free ? "yes" : "no");
    if (!m.worst_pair.empty())
      std::printf("closest pair: %s\n", m.worst_pair.c_str());
    if (!o.out.empty())
      std::printf("wrote the trajectory and the measures beside %s\n", o.out.c_str());
  }
  if (o.execute)
    execute(o, primitive, scene, bindings, plan);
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
  sub->add_option("--planner", o->planner, "aico, ompl or aico+ompl")->capture_default_str();
  sub->add_option("--precisions", o->precisions, "tuned precisions (YAML: TASK.FIELD: value)");
  sub->add_option("--bind", o->binds, "bind a primitive argument to a scene object, ARG=OBJECT");
  sub->add_option("--seed", o->seed, "seed of the OMPL fallback")->capture_default_str();
  sub->add_option("--time-limit", o->time_limit, "seconds for RRTConnect")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  sub->add_option("-o,--out", o->out,
                  "write FILE.csv (trajectory, a row per time step) and FILE.json (measures)");
  sub->add_flag("--json", o->json, "print the measures as JSON");
  sub->add_flag(
      "--execute", o->execute,
      "run the trajectory in Bullet: contacts, moved objects, the grasp test, the observed state");
  sub->add_option("--domain", o->domain,
                  "with --execute: the domain folder whose objects the observed state uses");
  return {sub, [o]() { return run(*o); }};
}

}  // namespace nidplan::cli
