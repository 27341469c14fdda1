#include "nidplan/motion/motion_planner.h"

#include <algorithm>

#include "nidplan/motion/via_points.h"
#include "nidplan/util/error.h"
#include "nidplan/util/random.h"
#include "nidplan/util/stopwatch.h"

namespace nidplan::motion {

namespace {

// One primitive in one scene: its problem, the world it is planned in, and how a trajectory
// is judged there. The stages below share it, so that aico+ompl builds the world once.
struct Attempt {
  Attempt(const MotionPrimitive& primitive, const Scene& scene,
          const std::map<std::string, std::string>& bindings, const OmplOptions& ompl)
      : inst(primitive.instantiate(scene, bindings)), problem(inst.problem), world(scene) {
    applyAllowedContacts(world, inst);
    step = collisionCheckStep(world, ompl);
  }

  void judge(MotionPlan& plan, const Eigen::MatrixXd& trajectory, int iterations) {
    judgeTrajectory(world, inst.measures, step, trajectory, iterations, plan);
  }

  util::Stopwatch clock;
  const PrimitiveInstance inst;
  const MotionProblem& problem;
  KinematicWorld world;
  double step = 0.0;
};

bool succeeded(const MotionPlan& plan) {
  return plan.collision_free && plan.measures.s;
}

// AICO from the start held still.
MotionPlan aicoStage(Attempt& a, const AicoOptions& aico) {
  MotionPlan plan;
  plan.aico = Aico(aico).solve(a.world, a.problem);
  a.judge(plan, plan.aico.trajectory, plan.aico.iterations);
  plan.planner = "aico";
  return plan;
}

// RRTConnect to a goal configuration through the via points. `after_aico`: the plan holds
// AICO's result, whose end is the goal if it is free and reaches the target (judged after it
// is taken into the joint bounds: AICO's soft limit cost may overstep them a little), and
// whose states at the via times seed their configurations. Leaves `plan` as it was (but for
// plan.ompl) when no path is found.
void omplStage(Attempt& a, const MotionPlannerSettings& s, MotionPlan& plan, bool after_aico) {
  const MotionProblem& problem = a.problem;
  KinematicWorld& world = a.world;
  Eigen::VectorXd goal;
  bool have_goal = false;
  if (after_aico) {
    goal = clampToBounds(world.robot(), plan.aico.trajectory.row(problem.horizon).transpose());
    world.setConfiguration(goal);
    have_goal = !world.collisions().anyCollision() &&
                finalDistance(world, a.inst.measures) < a.inst.measures.max_distance;
  }
  // The path passes through the ends of the task windows (via_points.h). Each is solved from
  // AICO's state at that step when AICO's end is the goal (the same solution branch as the
  // goal), else from the via point before; one without a free solution is left out.
  const bool from_aico = have_goal;
  std::vector<Eigen::VectorXd> way{problem.start};
  std::vector<int> times{0};
  for (int t : s.ompl.via_points ? viaTimes(problem) : std::vector<int>{}) {
    const Eigen::VectorXd from =
        from_aico ? Eigen::VectorXd(plan.aico.trajectory.row(t).transpose()) : way.back();
    Eigen::VectorXd q;
    if (configurationAt(world, problem, t, from, s.aico, s.ompl.seed + t, 10, &q)) {
      way.push_back(q);
      times.push_back(t);
    }
  }
  constexpr int kGoalRestarts = 10;
  if (!have_goal)
    have_goal = configurationAt(world, problem, problem.horizon, way.back(), s.aico, s.ompl.seed,
                                kGoalRestarts, &goal);
  if (!have_goal) {
    // what was searched: "not found", not "none exists"
    plan.ompl.message = std::string("no collision-free end configuration found: ") +
                        (after_aico ? "AICO's end collides or misses the target; " : "") +
                        "inverse kinematics from " +
                        (times.size() > 1 ? "the last via configuration" : "the start") + " and " +
                        std::to_string(kGoalRestarts) + " seeded perturbations of it (seed " +
                        std::to_string(s.ompl.seed) + ") all collide";
    return;
  }
  way.push_back(goal);
  times.push_back(problem.horizon);
  // through the via points, or straight to the goal if one cannot be reached
  plan.ompl = planJointPathThrough(world, way, times, s.ompl);
  if (plan.ompl.solved) {
    a.judge(plan, plan.ompl.trajectory, 0);
    plan.planner = "ompl";
  }
}

// OMPL's path seeds AICO again; its result is kept only if it converges, is free and succeeds.
void refineStage(Attempt& a, const AicoOptions& aico, MotionPlan& plan) {
  const MotionPlan kept = plan;
  AicoResult refined = Aico(aico).solve(a.world, a.problem, plan.ompl.trajectory);
  a.judge(plan, refined.trajectory, refined.iterations);
  if (refined.converged && succeeded(plan)) {
    plan.aico = refined;
    plan.planner = "ompl+aico";
  } else {
    plan = kept;
  }
}

MotionPlan finished(const Attempt& a, MotionPlan plan) {
  plan.seconds = a.clock.seconds();
  return plan;
}

class AicoPlanner : public MotionPlanner {
 public:
  explicit AicoPlanner(const MotionPlannerSettings& s) : MotionPlanner("aico", s) {
    params_ = settings_.aico.parameters();
  }
  MotionPlan plan(const MotionPrimitive& primitive, const Scene& scene,
                  const std::map<std::string, std::string>& bindings) const override {
    Attempt a(primitive, scene, bindings, settings_.ompl);
    return finished(a, aicoStage(a, settings_.aico));
  }
};

class OmplPlanner : public MotionPlanner {
 public:
  explicit OmplPlanner(const MotionPlannerSettings& s) : MotionPlanner("ompl", s) {
    params_ = settings_.ompl.parameters();
  }
  MotionPlan plan(const MotionPrimitive& primitive, const Scene& scene,
                  const std::map<std::string, std::string>& bindings) const override {
    Attempt a(primitive, scene, bindings, settings_.ompl);
    MotionPlan plan;
    plan.planner = "none";
    omplStage(a, settings_, plan, false);
    return finished(a, plan);
  }
};

// aico, then where it fails ompl from AICO's result, then aico again from OMPL's path.
class AicoOmplPlanner : public MotionPlanner {
 public:
  explicit AicoOmplPlanner(const MotionPlannerSettings& s) : MotionPlanner("aico+ompl", s) {
    params_ = util::ParameterSet("aico+ompl");
    params_.add(settings_.aico.parameters());
    params_.add(settings_.ompl.parameters());
  }
  MotionPlan plan(const MotionPrimitive& primitive, const Scene& scene,
                  const std::map<std::string, std::string>& bindings) const override {
    Attempt a(primitive, scene, bindings, settings_.ompl);
    MotionPlan plan = aicoStage(a, settings_.aico);
    // A converged, free plan that misses the target is a local optimum: the fallback's case too.
    if (plan.aico.converged && succeeded(plan))
      return finished(a, plan);
    omplStage(a, settings_, plan, true);
    if (plan.ompl.solved)
      refineStage(a, settings_.aico, plan);
    return finished(a, plan);
  }
};

}  // namespace

double collisionCheckStep(const KinematicWorld& world, const OmplOptions& ompl) {
  return jointStepForClearance(
      world.robot(), 0.5 * (ompl.thinnest_obstacle > 0 ? ompl.thinnest_obstacle
                                                       : thinnestBody(world.collisions())));
}

void judgeTrajectory(KinematicWorld& world, const MeasureSettings& measures, double step,
                     const Eigen::MatrixXd& trajectory, int iterations, MotionPlan& plan) {
  plan.trajectory = trajectory;
  plan.measures = measureTrajectory(world, trajectory, iterations, measures);
  plan.collision_free = plan.measures.c < 1.0 && trajectoryIsFree(world, trajectory, step);
}

const std::vector<MotionPlannerEntry>& motionPlannerRegistry() {
  static const std::vector<MotionPlannerEntry> registry = {
      {"aico", "kinematic AICO (Toussaint 2009); --aico NAME=VALUE",
       [](const MotionPlannerSettings& s) { return std::make_unique<AicoPlanner>(s); }},
      {"ompl", "the fallback, RRTConnect (Kuffner & LaValle 2000) and shortcuts; --ompl NAME=VALUE",
       [](const MotionPlannerSettings& s) { return std::make_unique<OmplPlanner>(s); }},
      {"aico+ompl",
       "AICO, and where it fails OMPL, whose path seeds AICO again; the settings of both",
       [](const MotionPlannerSettings& s) { return std::make_unique<AicoOmplPlanner>(s); }},
  };
  return registry;
}

std::string motionPlannerNames(const char* separator) {
  std::string s;
  for (const MotionPlannerEntry& e : motionPlannerRegistry())
    s += (s.empty() ? "" : separator) + e.name;
  return s;
}

std::unique_ptr<MotionPlanner> makeMotionPlanner(const std::string& name,
                                                 const MotionPlannerSettings& settings) {
  for (const MotionPlannerEntry& e : motionPlannerRegistry())
    if (e.name == name)
      return e.make(settings);
  throw util::InputError("unknown motion planner '" + name + "' (known: " + motionPlannerNames() +
                         ")");
}

}  // namespace nidplan::motion
