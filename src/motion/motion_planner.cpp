#include "nidplan/motion/motion_planner.h"

#include <algorithm>

#include "nidplan/motion/via_points.h"
#include "nidplan/util/error.h"
#include "nidplan/util/random.h"
#include "nidplan/util/stopwatch.h"

namespace nidplan::motion {

PlannerChoice plannerChoiceFromName(const std::string& name) {
  if (name == "aico")
    return PlannerChoice::Aico;
  if (name == "ompl")
    return PlannerChoice::Ompl;
  if (name == "aico+ompl")
    return PlannerChoice::AicoThenOmpl;
  throw util::InputError("unknown planner '" + name + "' (aico, ompl or aico+ompl)");
}

MotionPlan planPrimitive(const MotionPrimitive& primitive, const Scene& scene,
                         const std::map<std::string, std::string>& bindings, PlannerChoice choice,
                         const AicoOptions& aico_options, const OmplOptions& ompl_options) {
  util::Stopwatch clock;
  const PrimitiveInstance inst = primitive.instantiate(scene, bindings);
  const MotionProblem& problem = inst.problem;
  KinematicWorld world(scene);
  applyAllowedContacts(world, inst);
  const double step = jointStepForClearance(
      world.robot(), 0.5 * (ompl_options.thinnest_obstacle > 0 ? ompl_options.thinnest_obstacle
                                                               : thinnestBody(world.collisions())));
  MotionPlan plan;
  plan.planner = "none";
  auto judge = [&](const Eigen::MatrixXd& trajectory, int iterations) {
    plan.trajectory = trajectory;
    plan.measures = measureTrajectory(world, trajectory, iterations, inst.measures);
    plan.collision_free = plan.measures.c < 1.0 && trajectoryIsFree(world, trajectory, step);
  };

  Eigen::VectorXd goal;
  bool have_goal = false;
  if (choice != PlannerChoice::Ompl) {
    plan.aico = Aico(aico_options).solve(world, problem);
    judge(plan.aico.trajectory, plan.aico.iterations);
    plan.planner = "aico";
    // A converged, free plan that misses the target is a local optimum: the fallback's case too.
    if (choice == PlannerChoice::Aico ||
        (plan.aico.converged && plan.collision_free && plan.measures.s)) {
      plan.seconds = clock.seconds();
      return plan;
    }
    // AICO's end is a good goal if it is free and reaches the target, both judged after it is
    // taken into the joint bounds (AICO's soft limit cost may overstep them a little).
    goal = clampToBounds(world.robot(), plan.aico.trajectory.row(problem.horizon).transpose());
    world.setConfiguration(goal);
    have_goal = !world.collisions().anyCollision() &&
                finalDistance(world, inst.measures) < inst.measures.max_distance;
  }
  // The path passes through the ends of the task windows (via_points.h). Each is solved from
  // AICO's state at that step when AICO's end is the goal (the same solution branch as the
  // goal), else from the via point before; one without a free solution is left out.
  const bool from_aico = have_goal;
  std::vector<Eigen::VectorXd> way{problem.start};
  std::vector<int> times{0};
  for (int t : ompl_options.via_points ? viaTimes(problem) : std::vector<int>{}) {
    const Eigen::VectorXd from =
        from_aico ? Eigen::VectorXd(plan.aico.trajectory.row(t).transpose()) : way.back();
    Eigen::VectorXd q;
    if (configurationAt(world, problem, t, from, aico_options, ompl_options.seed + t, 10, &q)) {
      way.push_back(q);
      times.push_back(t);
    }
  }
  constexpr int kGoalRestarts = 10;
  if (!have_goal)
    have_goal = configurationAt(world, problem, problem.horizon, way.back(), aico_options,
                                ompl_options.seed, kGoalRestarts, &goal);
  if (!have_goal) {
    // what was searched: "not found", not "none exists"
    plan.ompl.message =
        std::string("no collision-free end configuration found: ") +
        (choice == PlannerChoice::Ompl ? "" : "AICO's end collides or misses the target; ") +
        "inverse kinematics from " +
        (times.size() > 1 ? "the last via configuration" : "the start") + " and " +
        std::to_string(kGoalRestarts) + " seeded perturbations of it (seed " +
        std::to_string(ompl_options.seed) + ") all collide";
  } else {
    way.push_back(goal);
    times.push_back(problem.horizon);
    // through the via points, or straight to the goal if one cannot be reached
    plan.ompl = planJointPathThrough(world, way, times, ompl_options);
    if (plan.ompl.solved) {
      judge(plan.ompl.trajectory, 0);
      plan.planner = "ompl";
      if (choice == PlannerChoice::AicoThenOmpl) {
        // OMPL's path seeds AICO again; its result is kept only if it is as good.
        const MotionPlan kept = plan;
        AicoResult refined = Aico(aico_options).solve(world, problem, plan.ompl.trajectory);
        judge(refined.trajectory, refined.iterations);
        if (refined.converged && plan.collision_free && plan.measures.s) {
          plan.aico = refined;
          plan.planner = "ompl+aico";
        } else {
          plan = kept;
        }
      }
    }
  }
  plan.seconds = clock.seconds();
  return plan;
}

}  // namespace nidplan::motion
