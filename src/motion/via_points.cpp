#include "nidplan/motion/via_points.h"

#include <algorithm>
#include <stdexcept>
#include <string>

#include "nidplan/util/random.h"
#include "nidplan/util/stopwatch.h"
#include "safety_net.h"

namespace nidplan::motion {

std::vector<int> viaTimes(const MotionProblem& problem) {
  const int T = problem.horizon;
  std::vector<int> times;
  for (const Task& task : problem.tasks) {
    if (task.precisions[T] > 0)
      continue;
    for (int t = 1; t < T; ++t)
      if (task.precisions[t] > 0 && task.precisions[t + 1] <= 0)
        times.push_back(t);
  }
  std::sort(times.begin(), times.end());
  times.erase(std::unique(times.begin(), times.end()), times.end());
  return times;
}

MotionProblem stepProblem(const MotionProblem& problem, int t, const Eigen::VectorXd& from,
                          double metric_scale) {
  MotionProblem ik;
  ik.horizon = 1;
  ik.start = from;
  ik.step_metric = metric_scale * problem.step_metric;
  for (const Task& task : problem.tasks) {
    if (task.precisions[t] <= 0)
      continue;
    Task at = task;
    at.targets = task.targets.row(t).replicate(2, 1);
    at.precisions = Eigen::Vector2d(0.0, task.precisions[t]);
    ik.tasks.push_back(at);
  }
  return ik;
}

bool configurationAt(KinematicWorld& world, const MotionProblem& problem, int t,
                     const Eigen::VectorXd& from, const AicoOptions& options, std::uint64_t seed,
                     int restarts, Eigen::VectorXd* q) {
  // One step with the tasks of step t at its end, and a weak step metric.
  const MotionProblem ik = stepProblem(problem, t, from);
  AicoOptions o = options;
  o.max_iterations = std::max(o.max_iterations, 200);
  util::Rng rng(seed);
  const RobotModel& robot = world.robot();
  for (int attempt = 0; attempt <= restarts; ++attempt) {
    Eigen::MatrixXd init = from.transpose().replicate(2, 1);
    if (attempt > 0)
      for (int i = 0; i < robot.dof(); ++i)
        init(1, i) += rng.uniform(-0.5, 0.5);
    const AicoResult r = Aico(o).solve(world, ik, init);
    *q = clampToBounds(robot, r.trajectory.row(1).transpose());
    world.setConfiguration(*q);
    if (!world.collisions().anyCollision())
      return true;
  }
  return false;
}

OmplResult planJointPathVia(KinematicWorld& world,
                            const std::vector<Eigen::VectorXd>& configurations,
                            const std::vector<int>& times, const OmplOptions& options) {
  if (configurations.size() < 2 || times.size() != configurations.size() || times[0] != 0)
    throw std::invalid_argument("planJointPathVia: needs a start, a goal and a time for each");
  for (std::size_t k = 1; k < times.size(); ++k)
    if (times[k] <= times[k - 1])
      throw std::invalid_argument("planJointPathVia: the times must increase");
  util::Stopwatch clock;
  OmplResult result;
  result.trajectory.resize(times.back() + 1, configurations[0].size());
  result.trajectory.row(0) = configurations[0].transpose();
  const std::size_t stretches = configurations.size() - 1;
  // Each stretch after this one keeps a share of the limit, so that a hard early stretch
  // cannot leave the later ones no time at all.
  const double reserve = options.time_limit / (2.0 * static_cast<double>(stretches));
  const int check_reserve = options.checks / (2 * static_cast<int>(stretches));
  int checks_left = options.checks;
  for (std::size_t k = 1; k < configurations.size(); ++k) {
    OmplOptions o = options;
    o.seed = options.seed + (k - 1);
    const double left = options.time_limit - clock.seconds() / detail::kSafetyNetSlowdown;
    o.time_limit = std::max(0.0, left - reserve * static_cast<double>(stretches - k));
    o.checks = std::max(0, checks_left - check_reserve * static_cast<int>(stretches - k));
    const OmplResult stretch =
        planJointPath(world, configurations[k - 1], configurations[k], times[k] - times[k - 1], o);
    checks_left -= stretch.checks;
    result.checks += stretch.checks;
    if (!stretch.solved) {
      result.message = stretch.message;
      if (configurations.size() > 2)
        result.message +=
            " (steps " + std::to_string(times[k - 1]) + " to " + std::to_string(times[k]) + ")";
      result.trajectory.resize(0, 0);
      result.seconds = clock.seconds();
      return result;
    }
    result.trajectory.middleRows(times[k - 1], stretch.trajectory.rows()) = stretch.trajectory;
    result.waypoints += stretch.waypoints - (k > 1 ? 1 : 0);  // shared ends count once
  }
  result.via_times.assign(times.begin() + 1, times.end() - 1);
  result.solved = true;
  result.seconds = clock.seconds();
  return result;
}

OmplResult planJointPathThrough(KinematicWorld& world,
                                const std::vector<Eigen::VectorXd>& configurations,
                                const std::vector<int>& times, const OmplOptions& options) {
  OmplResult via = planJointPathVia(world, configurations, times, options);
  if (via.solved || configurations.size() <= 2)
    return via;
  OmplOptions rest = options;
  rest.time_limit = std::max(0.01, options.time_limit - via.seconds / detail::kSafetyNetSlowdown);
  rest.checks = std::max(0, options.checks - via.checks);
  OmplResult direct = planJointPathVia(world, {configurations.front(), configurations.back()},
                                       {0, times.back()}, rest);
  direct.seconds += via.seconds;
  direct.checks += via.checks;
  if (!direct.solved)
    direct.message = via.message + "; straight to the goal: " + direct.message;
  return direct;
}

}  // namespace nidplan::motion
