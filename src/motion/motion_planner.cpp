#include "nidplan/motion/motion_planner.h"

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

bool endConfiguration(KinematicWorld& world, const MotionProblem& problem,
                      const AicoOptions& options, std::uint64_t seed, int restarts,
                      Eigen::VectorXd* q) {
  // One step, with the end precisions and targets, and a weak step metric: an IK solve.
  MotionProblem ik;
  ik.horizon = 1;
  ik.start = problem.start;
  ik.step_metric = 1e-3 * problem.step_metric;
  const int T = problem.horizon;
  for (const Task& task : problem.tasks) {
    Task end = task;
    end.targets = task.targets.row(T).replicate(2, 1);
    end.precisions = Eigen::Vector2d(0.0, task.precisions[T]);
    ik.tasks.push_back(end);
  }
  AicoOptions o = options;
  o.max_iterations = std::max(o.max_iterations, 200);
  util::Rng rng(seed);
  const RobotModel& robot = world.robot();
  for (int attempt = 0; attempt <= restarts; ++attempt) {
    Eigen::MatrixXd init = problem.start.transpose().replicate(2, 1);
    if (attempt > 0)
      for (int i = 0; i < robot.dof(); ++i)
        init(1, i) += rng.uniform(-0.5, 0.5);
    AicoResult r = Aico(o).solve(world, ik, init);
    *q = r.trajectory.row(1).transpose();
    const Eigen::VectorXd lo = robot.lowerLimits(), hi = robot.upperLimits();
    *q = q->cwiseMax(lo).cwiseMin(hi);
    world.setConfiguration(*q);
    if (!world.collisions().anyCollision())
      return true;
  }
  return false;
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
    // AICO's end is a good goal if it is free and reaches the target (taken into the joint
    // bounds, which AICO's soft limit cost may overstep a little).
    goal = clampToBounds(world.robot(), plan.aico.trajectory.row(problem.horizon).transpose());
    world.setConfiguration(goal);
    have_goal = !world.collisions().anyCollision() && plan.measures.d < inst.measures.max_distance;
  }
  if (!have_goal)
    have_goal = endConfiguration(world, problem, aico_options, ompl_options.seed, 10, &goal);
  if (!have_goal) {
    plan.ompl.message = "no collision-free end configuration";
  } else {
    plan.ompl = planJointPath(world, problem.start, goal, problem.horizon, ompl_options);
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
