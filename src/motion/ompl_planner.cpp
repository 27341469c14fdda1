#include "nidplan/motion/ompl_planner.h"

#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/datastructures/NearestNeighborsLinear.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/util/Console.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>

#include "nidplan/util/random.h"
#include "nidplan/util/stopwatch.h"
#include "safety_net.h"

namespace nidplan::motion {
namespace {

namespace ob = ompl::base;
namespace og = ompl::geometric;

// OMPL's uniform sampler with its own seed instead of the process-wide one.
class SeededSampler : public ob::RealVectorStateSampler {
 public:
  SeededSampler(const ob::StateSpace* space, std::uint64_t seed)
      : ob::RealVectorStateSampler(space) {
    rng_.setLocalSeed(static_cast<std::uint_fast32_t>(seed));
  }
};

// The bounding radius of a shape about its link's origin.
double shapeReach(const CollisionShape& s) {
  return s.origin.translation().norm() + boundingRadius(s);
}

// Joint bounds for OMPL: the limits, or half a turn each way for continuous joints.
std::pair<double, double> bounds(const Joint& j) {
  if (!std::isfinite(j.lower) || !std::isfinite(j.upper))
    return {-M_PI, M_PI};
  return {j.lower, j.upper};
}

Eigen::VectorXd toVector(const ob::State* s, int n) {
  const auto* rv = s->as<ob::RealVectorStateSpace::StateType>();
  Eigen::VectorXd q(n);
  for (int i = 0; i < n; ++i)
    q[i] = rv->values[i];
  return q;
}

bool configurationIsFree(KinematicWorld& world, const Eigen::VectorXd& q) {
  world.setConfiguration(q);
  return !world.collisions().anyCollision();
}

}  // namespace

namespace {

// The one declaration of the fallback's settings, bound to `o` (const: read-only).
template <typename Options>
util::ParameterSet omplParameters(Options& o) {
  util::ParameterSet s("OMPL");
  // beyond 600 s OMPL's timer overflows into an instant time-out
  s.declare("checks",
            "collision checks RRTConnect may make (the budget that decides: the same result on "
            "any machine and load)",
            &o.checks, 1, 1e8);
  s.declare("time_limit", "seconds for RRTConnect, a safety net behind checks", &o.time_limit, 0.01,
            600);
  s.declare("shortcut_attempts", "random shortcuts on the path", &o.shortcut_attempts, 0, 10000);
  s.declare("range", "RRTConnect step in joint space (0: OMPL's default)", &o.range, 0.0, 10.0);
  s.declare("via_points",
            "pass the ends of the task windows, e.g. a pre-grasp (0: straight to the goal)",
            &o.via_points);
  return s;
}

}  // namespace

util::ParameterSet OmplOptions::parameters() & {
  return omplParameters(*this);
}

util::ParameterSet OmplOptions::parameters() const& {
  return omplParameters(*this);
}

double jointStepForClearance(const RobotModel& robot, double clearance) {
  // reach[l]: the farthest any body beyond link l's frame can be from it, along the tree.
  std::vector<double> reach(robot.linkCount(), 0.0);
  for (int l = robot.linkCount() - 1; l >= 0; --l) {
    for (const CollisionShape& s : robot.link(l).shapes)
      reach[l] = std::max(reach[l], shapeReach(s));
    const Link& link = robot.link(l);
    if (link.parent_link >= 0) {
      const double offset = robot.joint(link.parent_joint).origin.translation().norm();
      reach[link.parent_link] = std::max(reach[link.parent_link], offset + reach[l]);
    }
  }
  double sum = 0.0;
  for (int k = 0; k < robot.dof(); ++k) {
    const Joint& j = robot.dofJoint(k);
    const double r = j.type == JointType::Prismatic ? 1.0 : reach[j.child_link];
    sum += r * r;
  }
  return clearance / std::max(std::sqrt(sum), 1e-9);
}

double thinnestBody(const CollisionWorld& world) {
  double thin = INFINITY;
  for (int i = 0; i < world.bodyCount(); ++i) {
    const CollisionShape& s = world.body(i).shape;
    // a mesh: the diameter of a ball inside its hull, a lower bound of its thinnest width
    const double d = s.kind == CollisionShape::Kind::Box ? s.size.minCoeff()
                     : s.kind == CollisionShape::Kind::Cylinder
                         ? std::min(2 * s.size.x(), s.size.y())
                     : s.kind == CollisionShape::Kind::Mesh ? 2 * s.mesh->inner_radius
                                                            : 2 * s.size.x();
    thin = std::min(thin, d);
  }
  return thin;
}

bool segmentIsFree(KinematicWorld& world, const Eigen::VectorXd& a, const Eigen::VectorXd& b,
                   double max_step) {
  const int steps = std::max(1, static_cast<int>(std::ceil((b - a).norm() / max_step)));
  for (int i = 0; i <= steps; ++i)
    if (!configurationIsFree(world, a + (b - a) * (static_cast<double>(i) / steps)))
      return false;
  return true;
}

bool trajectoryIsFree(KinematicWorld& world, const Eigen::MatrixXd& trajectory, double max_step) {
  for (int t = 1; t < trajectory.rows(); ++t)
    if (!segmentIsFree(world, trajectory.row(t - 1).transpose(), trajectory.row(t).transpose(),
                       max_step))
      return false;
  return true;
}

std::string outsideBounds(const RobotModel& robot, const Eigen::VectorXd& q) {
  if (q.size() != robot.dof())
    return "the configuration has " + std::to_string(q.size()) + " joints, the robot " +
           std::to_string(robot.dof());
  for (int i = 0; i < robot.dof(); ++i) {
    const auto [lo, hi] = bounds(robot.dofJoint(i));
    if (q[i] < lo || q[i] > hi) {
      char buf[160];
      std::snprintf(buf, sizeof buf, "%s = %.6g outside [%.6g, %.6g]",
                    robot.dofJoint(i).name.c_str(), q[i], lo, hi);
      return buf;
    }
  }
  return "";
}

Eigen::VectorXd clampToBounds(const RobotModel& robot, Eigen::VectorXd q) {
  for (int i = 0; i < std::min<int>(robot.dof(), static_cast<int>(q.size())); ++i) {
    const Joint& j = robot.dofJoint(i);
    if (j.type == JointType::Continuous) {
      q[i] = std::remainder(q[i], 2 * M_PI);  // the same pose, in [-pi, pi]
      continue;
    }
    const auto [lo, hi] = bounds(j);
    q[i] = std::clamp(q[i], lo, hi);
  }
  return q;
}

OmplResult planJointPath(KinematicWorld& world, const Eigen::VectorXd& start,
                         const Eigen::VectorXd& goal, int horizon, const OmplOptions& options) {
  util::Stopwatch clock;
  OmplResult result;
  const RobotModel& robot = world.robot();
  const int n = robot.dof();
  const double thin =
      options.thinnest_obstacle > 0 ? options.thinnest_obstacle : thinnestBody(world.collisions());
  const double max_step = jointStepForClearance(robot, 0.5 * thin);

  // Outside the bounds RRTConnect cannot sample its trees' roots; say so rather than time out.
  for (const char* which : {"start", "goal"}) {
    const std::string outside = outsideBounds(robot, which[0] == 's' ? start : goal);
    if (!outside.empty()) {
      result.message =
          std::string("the ") + which + " configuration is outside the joint bounds: " + outside;
      return result;
    }
  }
  if (!configurationIsFree(world, start)) {
    result.message = "the start configuration collides";
    return result;
  }
  if (!configurationIsFree(world, goal)) {
    result.message = "the goal configuration collides";
    return result;
  }

  ompl::msg::setLogLevel(ompl::msg::LOG_ERROR);
  auto space = std::make_shared<ob::RealVectorStateSpace>(n);
  ob::RealVectorBounds b(n);
  for (int i = 0; i < n; ++i) {
    auto [lo, hi] = bounds(robot.dofJoint(i));
    b.setLow(i, lo);
    b.setHigh(i, hi);
  }
  space->setBounds(b);
  const std::uint64_t seed = options.seed;
  space->setStateSamplerAllocator([seed](const ob::StateSpace* s) -> ob::StateSamplerPtr {
    return std::make_shared<SeededSampler>(s, seed);
  });
  auto si = std::make_shared<ob::SpaceInformation>(space);
  int checks = 0;
  si->setStateValidityChecker([&world, n, &si, &checks](const ob::State* s) {
    ++checks;
    return si->satisfiesBounds(s) && configurationIsFree(world, toVector(s, n));
  });
  // OMPL checks motions at steps of this fraction of the space's extent.
  si->setStateValidityCheckingResolution(
      std::min(0.5, max_step / std::max(space->getMaximumExtent(), 1e-9)));
  si->setup();

  auto pdef = std::make_shared<ob::ProblemDefinition>(si);
  ob::ScopedState<> s0(space), s1(space);
  for (int i = 0; i < n; ++i) {
    s0[i] = start[i];
    s1[i] = goal[i];
  }
  pdef->setStartAndGoalStates(s0, s1);
  auto planner = std::make_shared<og::RRTConnect>(si);
  // OMPL's default nearest-neighbour structure (GNAT) picks pivots with a generator seeded
  // from the process-wide one: a linear scan keeps the result a function of our seed alone.
  planner->setNearestNeighbors<ompl::NearestNeighborsLinear>();
  if (options.range > 0)
    planner->setRange(options.range);
  planner->setProblemDefinition(pdef);
  planner->setup();
  // RRTConnect reads the condition once an iteration; an iteration's checks are a function of
  // the seed, so the budget ends it at the same iteration on any machine.
  const int budget = options.checks;
  const ob::PlannerStatus status = planner->solve(ob::plannerOrTerminationCondition(
      ob::PlannerTerminationCondition([&checks, budget] { return checks >= budget; }),
      ob::timedPlannerTerminationCondition(options.time_limit * detail::kSafetyNetSlowdown)));
  result.checks = checks;
  if (status != ob::PlannerStatus::EXACT_SOLUTION || !pdef->hasExactSolution()) {
    result.message = checks >= budget ? "RRTConnect found no exact path within " +
                                            std::to_string(budget) + " collision checks"
                                      : "RRTConnect found no exact path within the time limit";
    result.seconds = clock.seconds();
    return result;
  }
  auto* path = pdef->getSolutionPath()->as<og::PathGeometric>();
  std::vector<Eigen::VectorXd> way;
  for (std::size_t i = 0; i < path->getStateCount(); ++i)
    way.push_back(toVector(path->getState(i), n));
  if (way.size() < 2)
    way = {start, goal};

  // Shortcuts with our own seeded generator (OMPL's simplifier draws from the global one).
  util::Rng rng(util::Rng::derive(options.seed, 1));
  for (int k = 0; k < options.shortcut_attempts && way.size() > 2; ++k) {
    const std::size_t i = rng.below(way.size() - 2);
    const std::size_t j = i + 2 + rng.below(way.size() - i - 2);
    if (segmentIsFree(world, way[i], way[j], max_step))
      way.erase(way.begin() + static_cast<long>(i) + 1, way.begin() + static_cast<long>(j));
  }
  result.waypoints = static_cast<int>(way.size());

  // Resample by arc length in joint space to T + 1 states.
  std::vector<double> arc(way.size(), 0.0);
  for (std::size_t i = 1; i < way.size(); ++i)
    arc[i] = arc[i - 1] + (way[i] - way[i - 1]).norm();
  result.trajectory.resize(horizon + 1, n);
  std::size_t seg = 0;
  for (int t = 0; t <= horizon; ++t) {
    const double s = arc.back() * t / horizon;
    while (seg + 2 < way.size() && arc[seg + 1] < s)
      ++seg;
    const double len = arc[seg + 1] - arc[seg];
    const double u = len > 0 ? std::clamp((s - arc[seg]) / len, 0.0, 1.0) : 1.0;
    result.trajectory.row(t) = (way[seg] + u * (way[seg + 1] - way[seg])).transpose();
  }
  result.trajectory.row(0) = start.transpose();
  result.trajectory.row(horizon) = goal.transpose();
  result.solved = true;
  result.seconds = clock.seconds();
  return result;
}

}  // namespace nidplan::motion
