#include "nidplan/sim/grasp_feasibility.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <memory>
#include <set>

#include "nidplan/motion/aico.h"
#include "nidplan/motion/alignment_task.h"
#include "nidplan/motion/kinematic_world.h"
#include "nidplan/motion/via_points.h"
#include "nidplan/util/error.h"
#include "nidplan/util/random.h"
#include "nidplan/util/thread_pool.h"

namespace nidplan::sim {

namespace {

constexpr double kPi = 3.14159265358979323846;

// Two unit vectors perpendicular to the cylinder's axis; azimuth 0 lies along the world x
// axis's part across it (for a standing cylinder: from the robot's side outwards).
std::pair<Eigen::Vector3d, Eigen::Vector3d> acrossAxis(const Eigen::Vector3d& axis) {
  Eigen::Vector3d e1 = Eigen::Vector3d::UnitX() - axis.dot(Eigen::Vector3d::UnitX()) * axis;
  if (e1.norm() < 1e-6)
    e1 = Eigen::Vector3d::UnitY() - axis.dot(Eigen::Vector3d::UnitY()) * axis;
  e1.normalize();
  return {e1, axis.cross(e1)};
}

// The primitive's problem with the grasp fixed to one pose: the position tasks whose target is
// an object moved by `offset` (the grasp point, and with it the pre-grasp points, along the
// axis), and a task that turns the approach axis to `direction` from the first step on.
motion::MotionProblem poseProblem(const motion::MotionPrimitive& primitive,
                                  const motion::PrimitiveInstance& inst,
                                  const Eigen::Vector3d& offset, const Eigen::Vector3d& direction,
                                  const GraspPoseSettings& settings) {
  std::set<std::string> on_object;
  for (const motion::TaskSpec& spec : primitive.tasks())
    if (spec.type == "position" && !spec.target_object.empty())
      on_object.insert(spec.name);
  motion::MotionProblem problem = inst.problem;
  for (motion::Task& task : problem.tasks)
    if (on_object.count(task.name))
      task.targets.rowwise() += offset.transpose();
  const int T = problem.horizon;
  motion::Task approach;
  approach.name = "approach direction";
  approach.map = std::make_shared<motion::AlignmentTask>(inst.measures.distance_link,
                                                         settings.approach_axis, direction);
  approach.targets = motion::schedule::fixedTarget(T, Eigen::VectorXd::Ones(1));
  approach.precisions = motion::schedule::constant(T, settings.approach_precision);
  problem.tasks.push_back(approach);
  return problem;
}

// The first position or alignment task of a one-step problem that the world's configuration
// misses by more than the tolerances, as "IK misses reach by 0.023 m"; empty if all are met.
// `moving`: tasks whose target moves along the way (interpolated), no part of a pose before T.
std::string missedTask(const motion::KinematicWorld& world, const motion::MotionProblem& ik,
                       const std::set<std::string>& moving, const GraspPoseSettings& settings) {
  Eigen::VectorXd y;
  Eigen::MatrixXd J;
  char text[160];
  for (const motion::Task& task : ik.tasks) {
    const std::string kind = task.map->kind();
    if ((kind != "position" && kind != "alignment") || moving.count(task.name))
      continue;
    task.map->evaluate(world, y, J);
    const Eigen::VectorXd target = task.targets.row(1).transpose();
    if (kind == "position" && (y - target).norm() > settings.position_tolerance) {
      std::snprintf(text, sizeof text, "IK misses %s by %.3f m", task.name.c_str(),
                    (y - target).norm());
      return text;
    }
    const auto angle = [](double c) { return std::acos(std::clamp(c, -1.0, 1.0)); };
    if (kind == "alignment" &&
        std::abs(angle(y[0]) - angle(target[0])) > settings.angle_tolerance) {
      std::snprintf(text, sizeof text, "IK misses %s by %.2f rad", task.name.c_str(),
                    std::abs(angle(y[0]) - angle(target[0])));
      return text;
    }
  }
  return "";
}

// The first colliding pair at the world's configuration, "finger1_distal - cyl2"; empty if none.
std::string collidingPair(motion::KinematicWorld& world) {
  const motion::CollisionWorld& cw = world.collisions();
  for (const auto* pairs : {&cw.linkObjectPairs(), &cw.linkLinkPairs()})
    for (const motion::BodyPair& p : *pairs)
      if (cw.inCollision(p))
        return cw.body(p.a).name + " - " + cw.body(p.b).name;
  return "";
}

struct Solve {
  bool reached = false, free = false;
  Eigen::VectorXd q;
  std::string why;  // of the first attempt that failed at the furthest stage
};

// The tasks at step t solved from q, in rounds: the weak step metric holds a far pose back, so
// each round solves again from the last one's solution, until the pose is met or the solution
// stays where it is. Returns the task missed ("" if none); q becomes the solution.
std::string solveRounds(motion::KinematicWorld& world, const motion::MotionProblem& problem, int t,
                        const std::set<std::string>& moving, const motion::AicoOptions& aico,
                        const GraspPoseSettings& settings, Eigen::VectorXd& q) {
  std::string missed = "no IK round";
  for (int round = 0; round < settings.ik_rounds; ++round) {
    const motion::MotionProblem ik = motion::stepProblem(problem, t, q);
    const Eigen::VectorXd next = motion::clampToBounds(
        world.robot(),
        motion::Aico(aico).solve(world, ik, q.transpose().replicate(2, 1)).trajectory.row(1));
    const double moved = (next - q).norm();
    q = next;
    world.setConfiguration(q);
    missed =
        missedTask(world, ik, t < problem.horizon ? moving : std::set<std::string>{}, settings);
    if (missed.empty() || moved < 1e-4)
      break;
  }
  return missed;
}

// The tasks at step t solved from `from` as via_points.h's configurationAt does (one step, a
// weak step metric, restarts from seeded perturbations), in two passes that tell apart a pose
// the arm cannot reach from one it reaches only in collision: first without the collision cost
// (the kinematics alone), then, where that solution collides, with the primitive's collision
// cost from there, whose solution must still meet the pose.
Solve solveAt(motion::KinematicWorld& world, const motion::MotionProblem& problem, int t,
              const Eigen::VectorXd& from, const std::set<std::string>& moving,
              const motion::AicoOptions& aico, std::uint64_t seed,
              const GraspPoseSettings& settings) {
  motion::MotionProblem kinematic = problem;
  kinematic.tasks.erase(
      std::remove_if(kinematic.tasks.begin(), kinematic.tasks.end(),
                     [](const motion::Task& task) { return task.map->kind() == "proximity"; }),
      kinematic.tasks.end());
  motion::AicoOptions o = aico;
  o.max_iterations = std::max(o.max_iterations, 200);
  util::Rng rng(seed);
  const motion::RobotModel& robot = world.robot();
  Solve best;
  for (int attempt = 0; attempt <= settings.ik_restarts; ++attempt) {
    Eigen::VectorXd q = from;
    if (attempt > 0)
      for (int i = 0; i < robot.dof(); ++i)
        q[i] += rng.uniform(-0.5, 0.5);
    const std::string missed = solveRounds(world, kinematic, t, moving, o, settings, q);
    if (!missed.empty()) {
      if (best.why.empty())
        best.why = missed;
      continue;
    }
    std::string pair = collidingPair(world);
    if (!pair.empty() && kinematic.tasks.size() < problem.tasks.size()) {
      Eigen::VectorXd away = q;
      if (solveRounds(world, problem, t, moving, o, settings, away).empty() &&
          collidingPair(world).empty()) {
        q = away;
        pair.clear();
      }
    }
    if (!best.reached || pair.empty()) {
      best.q = q;
      best.why = pair.empty() ? "" : "collides: " + pair;
    }
    best.reached = true;
    if (pair.empty()) {
      best.free = true;
      return best;
    }
  }
  return best;
}

// One pose, from its inverse kinematics to the physics trial.
GraspPoseResult tryPose(const motion::MotionPrimitive& primitive, const motion::Scene& scene,
                        const std::map<std::string, std::string>& bindings,
                        const relational::Domain& domain, const TrialSettings& trial,
                        const GraspPoseSettings& settings, const Eigen::Vector3d& axis,
                        std::uint64_t seed, GraspPoseResult pose) {
  const motion::PrimitiveInstance inst = primitive.instantiate(scene, bindings);
  motion::KinematicWorld world(scene);
  motion::applyAllowedContacts(world, inst);
  const auto [e1, e2] = acrossAxis(axis);
  const Eigen::Vector3d direction = std::cos(pose.azimuth) * e1 + std::sin(pose.azimuth) * e2;
  const motion::MotionProblem problem =
      poseProblem(primitive, inst, pose.height * axis, direction, settings);
  const int T = problem.horizon;
  std::set<std::string> moving;
  for (const motion::TaskSpec& spec : primitive.tasks())
    if (spec.interpolate)
      moving.insert(spec.name);

  const Solve goal = solveAt(world, problem, T, problem.start, moving, trial.aico, seed, settings);
  pose.why = goal.why;
  if (!goal.reached)
    return pose;
  pose.stage = GraspStage::Solved;
  pose.configuration = goal.q;
  if (!goal.free)
    return pose;
  pose.stage = GraspStage::Free;

  // the pre-grasp poses, each solved from the one after it (the goal's solution branch); one
  // without a free solution is left out, as the fallback leaves it out
  const std::vector<int> vias = motion::viaTimes(problem);
  std::vector<Eigen::VectorXd> way{goal.q};
  std::vector<int> times{T};
  pose.pregrasp_free = true;
  for (auto t = vias.rbegin(); t != vias.rend(); ++t) {
    const Solve via =
        solveAt(world, problem, *t, way.front(), moving, trial.aico, seed + *t, settings);
    pose.pregrasp_free = pose.pregrasp_free && via.free;
    if (via.free) {
      way.insert(way.begin(), via.q);
      times.insert(times.begin(), *t);
    }
  }
  way.insert(way.begin(), problem.start);
  times.insert(times.begin(), 0);
  motion::OmplOptions ompl = trial.ompl;
  ompl.seed = seed;
  motion::MotionPlan plan;
  plan.ompl = motion::planJointPathThrough(world, way, times, ompl);
  if (!plan.ompl.solved) {
    pose.why = "OMPL: " + plan.ompl.message;
    return pose;
  }
  pose.stage = GraspStage::Path;

  // judged as the motion planners judge a plan, then in Bullet as a trial
  plan.planner = "ompl";
  motion::judgeTrajectory(world, inst.measures, motion::collisionCheckStep(world, trial.ompl),
                          plan.ompl.trajectory, 0, plan);
  const bool measured = plan.measures.s && plan.collision_free;
  const TrialResult result = judgePlan(primitive, scene, bindings, domain, trial, std::move(plan));
  pose.g = result.g();
  pose.why = result.failures.empty() ? (measured ? "" : "collides between two states")
                                     : result.failures.front();
  if (!measured)
    return pose;
  pose.stage = GraspStage::Measures;
  if (!result.grasp || result.grasp->g < trial.min_grasp_steps)
    return pose;
  pose.stage = GraspStage::Held;
  if (result.success)
    pose.stage = GraspStage::Success;
  return pose;
}

}  // namespace

const char* toString(GraspStage stage) {
  switch (stage) {
    case GraspStage::Sampled:
      return "sampled";
    case GraspStage::Solved:
      return "IK solved";
    case GraspStage::Free:
      return "collision-free";
    case GraspStage::Path:
      return "path found";
    case GraspStage::Measures:
      return "eq. 4.20";
    case GraspStage::Held:
      return "grasp held";
    case GraspStage::Success:
      return "success";
  }
  return "?";
}

std::vector<int> GraspFeasibility::counts() const {
  std::vector<int> n(kGraspStages, 0);
  for (const GraspPoseResult& p : poses)
    for (int s = 0; s <= static_cast<int>(p.stage); ++s)
      ++n[s];
  return n;
}

std::string GraspFeasibility::mainStop() const {
  // the stage after which most poses stopped, and its most frequent reason
  std::vector<int> stopped(kGraspStages, 0);
  for (const GraspPoseResult& p : poses)
    ++stopped[static_cast<int>(p.stage)];
  const int last = kGraspStages - 1;
  const int stage =
      static_cast<int>(std::max_element(stopped.begin(), stopped.begin() + last) - stopped.begin());
  if (stopped[stage] == 0)
    return "every pose succeeds";
  // reasons counted without their figures ("IK misses reach by N m"; names keep their digits)
  std::map<std::string, int> why;
  for (const GraspPoseResult& p : poses)
    if (static_cast<int>(p.stage) == stage) {
      std::string kind;
      bool figure = false;
      for (char c : p.why) {
        const bool digit = std::isdigit(static_cast<unsigned char>(c)) || c == '.';
        figure = digit && (figure || kind.empty() || kind.back() == ' ');
        if (!figure)
          kind += c;
        else if (kind.empty() || kind.back() != 'N')
          kind += 'N';
      }
      ++why[kind];
    }
  const auto top = std::max_element(
      why.begin(), why.end(), [](const auto& a, const auto& b) { return a.second < b.second; });
  return std::to_string(stopped[stage]) + " of " + std::to_string(poses.size()) +
         " poses get no further than " + toString(static_cast<GraspStage>(stage)) + " (" +
         std::to_string(top->second) + ": " + top->first + ")";
}

GraspFeasibility searchGraspPoses(const motion::MotionPrimitive& primitive,
                                  const motion::Scene& scene,
                                  const std::map<std::string, std::string>& bindings,
                                  const relational::Domain& domain, const TrialSettings& trial,
                                  const GraspPoseSettings& settings) {
  GraspFeasibility out;
  out.target = graspedObject(primitive, bindings);
  const auto object =
      std::find_if(scene.objects.begin(), scene.objects.end(),
                   [&](const motion::SceneObject& o) { return o.name == out.target; });
  if (object == scene.objects.end() || object->shape.kind != motion::CollisionShape::Kind::Cylinder)
    throw util::InputError(util::SourceLocation{primitive.file(), 0, 0},
                           "a grasp search needs a primitive whose outcome puts a cylinder of the "
                           "scene in the hand (" +
                               scene.file + " has none bound to it)");
  if (settings.azimuths < 1 || settings.heights < 1)
    throw util::InputError("a grasp search needs at least one azimuth and one height");
  desiredRules(primitive, domain);  // bad input before any trial
  const Eigen::Vector3d axis = object->axis();
  const int n = settings.azimuths * settings.heights;
  out.poses.resize(n);
  util::ThreadPool pool(settings.threads);
  pool.parallelFor(n, [&](std::size_t k) {
    GraspPoseResult pose;
    const int i = static_cast<int>(k) / settings.heights,
              j = static_cast<int>(k) % settings.heights;
    pose.azimuth = settings.first_azimuth + 2.0 * kPi * i / settings.azimuths;
    pose.height =
        settings.heights == 1 ? 0.0 : settings.height * (-1.0 + 2.0 * j / (settings.heights - 1));
    out.poses[k] = tryPose(primitive, scene, bindings, domain, trial, settings, axis,
                           util::Rng::derive(settings.seed, k), pose);
  });
  return out;
}

}  // namespace nidplan::sim
