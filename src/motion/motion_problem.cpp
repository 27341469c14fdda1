#include "nidplan/motion/motion_problem.h"

#include <cmath>
#include <stdexcept>

namespace nidplan::motion {

void MotionProblem::check() const {
  const int n = dof();
  if (horizon < 1)
    throw std::invalid_argument("MotionProblem: horizon T must be at least 1");
  if (step_metric.rows() != n || step_metric.cols() != n)
    throw std::invalid_argument("MotionProblem: W must be n x n");
  for (const Task& task : tasks) {
    if (!task.map)
      throw std::invalid_argument("MotionProblem: task '" + task.name + "' has no map");
    if (task.targets.rows() != horizon + 1 || task.targets.cols() != task.map->dimension())
      throw std::invalid_argument("MotionProblem: task '" + task.name +
                                  "' needs (T + 1) x D targets");
    if (task.precisions.size() != horizon + 1)
      throw std::invalid_argument("MotionProblem: task '" + task.name + "' needs T + 1 precisions");
  }
}

double MotionProblem::taskCost(KinematicWorld& world, int t, const Eigen::VectorXd& q) const {
  world.setConfiguration(q);
  double c = 0.0;
  Eigen::VectorXd y;
  Eigen::MatrixXd J;
  for (const Task& task : tasks) {
    const double rho = task.precisions[t];
    if (rho <= 0)
      continue;
    task.map->evaluate(world, y, J);
    c += rho * (y - task.targets.row(t).transpose()).squaredNorm();
  }
  return c;
}

double MotionProblem::cost(KinematicWorld& world, const Eigen::MatrixXd& trajectory) const {
  double c = 0.0;
  for (int t = 1; t <= horizon; ++t) {
    const Eigen::VectorXd dq = (trajectory.row(t) - trajectory.row(t - 1)).transpose();
    c += dq.dot(step_metric * dq) + taskCost(world, t, trajectory.row(t).transpose());
  }
  return c;
}

namespace schedule {

Eigen::VectorXd midEnd(int horizon, double mid, double end) {
  Eigen::VectorXd p = Eigen::VectorXd::Constant(horizon + 1, mid);
  p[0] = 0.0;
  p[horizon] = end;
  return p;
}

Eigen::VectorXd constant(int horizon, double value) {
  return midEnd(horizon, value, value);
}

Eigen::VectorXd finalWindow(int horizon, double value, double fraction) {
  Eigen::VectorXd p = Eigen::VectorXd::Zero(horizon + 1);
  const int from = std::max(1, static_cast<int>(std::floor(horizon * (1.0 - fraction))));
  for (int t = from; t <= horizon; ++t)
    p[t] = value;
  return p;
}

Eigen::MatrixXd fixedTarget(int horizon, const Eigen::VectorXd& y) {
  return y.transpose().replicate(horizon + 1, 1);
}

Eigen::MatrixXd interpolatedTarget(int horizon, const Eigen::VectorXd& from,
                                   const Eigen::VectorXd& to) {
  Eigen::MatrixXd m(horizon + 1, from.size());
  for (int t = 0; t <= horizon; ++t)
    m.row(t) = (from + (to - from) * (static_cast<double>(t) / horizon)).transpose();
  return m;
}

}  // namespace schedule
}  // namespace nidplan::motion
