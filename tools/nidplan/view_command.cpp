// nidplan view SCENARIO TRAJECTORY.csv --html FILE: the page of a trajectory written earlier
// (`motion -o`), optionally judged by a primitive and executed in Bullet.

#include <cstdio>
#include <map>
#include <optional>

#include "commands.h"
#include "exit_codes.h"
#include "motion_settings.h"
#include "nidplan/motion/motion_primitive.h"
#include "nidplan/motion/scene.h"
#include "nidplan/sim/execution.h"
#include "nidplan/sim/physics_world.h"
#include "nidplan/sim/primitive_trial.h"
#include "nidplan/util/atomic_file.h"
#include "nidplan/util/error.h"
#include "nidplan/view/trajectory_csv.h"
#include "nidplan/view/trajectory_page.h"

namespace nidplan::cli {

namespace {

struct ViewOptions {
  std::string scenario, trajectory, html, primitive;
  bool execute = false;
};

int run(const ViewOptions& o) {
  util::checkWritable(o.html);
  util::checkNotAnInput(o.html, {o.scenario, o.trajectory, o.primitive});
  const motion::Scene scene = motion::Scene::fromFile(o.scenario);
  motion::MotionPlan plan;
  plan.trajectory = view::readTrajectoryCsv(*scene.robot, o.trajectory);
  plan.planner = "none (" + o.trajectory + ")";
  if ((plan.trajectory.row(0).transpose() - scene.start).cwiseAbs().maxCoeff() > 1e-6)
    throw util::InputError({o.trajectory, 2, 0},
                           "the trajectory does not start at " + o.scenario +
                               "'s start configuration: is it of another scenario?");
  std::optional<motion::MotionPrimitive> primitive;
  std::map<std::string, std::string> bindings;
  if (!o.primitive.empty()) {
    primitive = motion::MotionPrimitive::fromFile(o.primitive);
    bindings = primitive->defaultBindings(scene);
    primitive->checkBound(scene, bindings);
    // judged as the planners judge theirs (eq. 4.20; no iterations)
    const motion::PrimitiveInstance inst = primitive->instantiate(scene, bindings);
    motion::KinematicWorld world(scene);
    motion::applyAllowedContacts(world, inst);
    plan.measures = motion::measureTrajectory(world, plan.trajectory, 0, inst.measures);
  }
  std::optional<sim::TrialResult> trial;
  if (o.execute) {
    sim::PhysicsWorld world(scene);
    // a grasp settles in full, as motion --execute does before its grasp test
    sim::ExecutionSettings settings;
    if (primitive && !sim::graspedObject(*primitive, bindings).empty())
      settings = sim::settlingInFull(settings);
    settings.record_every = view::kPageFrameSteps;
    trial.emplace();
    trial->plan = plan;
    trial->executed = true;
    trial->execution = sim::executeTrajectory(world, plan.trajectory, settings);
    for (const sim::ObjectOutcome& out : trial->execution.objects)
      if (out.knocked_over || out.moved)
        trial->failures.push_back(std::string(out.knocked_over ? "knocked over " : "moved ") +
                                  out.name);
    trial->success = trial->failures.empty();
  }
  const std::string verdict = trial ? (trial->success ? "executed: nothing moved or knocked over"
                                                      : "executed: objects were disturbed")
                                    : "";
  view::TrajectoryPageInput page;
  page.title = "nidplan view " + o.trajectory + " in " + o.scenario;
  page.scene = &scene;
  page.primitive = primitive ? &*primitive : nullptr;
  page.bindings = bindings;
  page.plan = &plan;
  page.measured = primitive.has_value();
  page.trial = trial ? &*trial : nullptr;
  page.verdict = verdict;
  view::writeTrajectoryPage(o.html, page);
  std::printf("wrote the page of %s (%d time steps) in %s to %s\n", o.trajectory.c_str(),
              static_cast<int>(plan.trajectory.rows()), o.scenario.c_str(), o.html.c_str());
  if (trial)
    for (const std::string& line : trial->execution.reportLines())
      std::printf("  %s\n", line.c_str());
  return kSolved;
}

}  // namespace

Subcommand addViewCommand(CLI::App& app) {
  auto o = std::make_shared<ViewOptions>();
  CLI::App* sub = app.add_subcommand(
      "view", "Write the 3D page of a trajectory CSV (motion -o) in its scenario");
  sub->add_option("SCENARIO", o->scenario, "scenario file (YAML) the trajectory was planned in")
      ->required();
  sub->add_option("TRAJECTORY", o->trajectory, "trajectory CSV, as motion -o writes it")
      ->required();
  sub->add_option("--html", o->html, "the page to write (docs/viewer.md)")->required();
  sub->add_option("--primitive", o->primitive,
                  "primitive file (YAML): its task targets are shown and its measures judge the "
                  "trajectory (its arguments bound to the scenario's objects by default)");
  addPackagePathOption(sub);
  sub->add_flag("--execute", o->execute,
                "run the trajectory in Bullet: the objects move as the physics moves them");
  return {sub, [o]() { return run(*o); }};
}

}  // namespace nidplan::cli
