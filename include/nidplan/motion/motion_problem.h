#pragma once
// A trajectory optimisation problem: q_0 .. q_T from a fixed q_0, a step metric W, and tasks,
// each a task map with a target y*_t and a precision rho_t per time step (thesis eqs 4.2-4.5:
// the targets make Phi, the precisions alpha). Cost (Toussaint, ICML 2009):
//   sum_t (q_t - q_{t-1})^T W (q_t - q_{t-1}) + sum_t sum_i rho_{i,t} |phi_i(q_t) - y*_{i,t}|^2.

#include <Eigen/Core>
#include <memory>
#include <string>
#include <vector>

#include "nidplan/motion/kinematic_world.h"
#include "nidplan/motion/task_map.h"

namespace nidplan::motion {

struct Task {
  std::string name;
  std::shared_ptr<const TaskMap> map;
  Eigen::MatrixXd targets;     // (T + 1) x D; row t is y*_t
  Eigen::VectorXd precisions;  // T + 1; rho_t, 0 where the task is off
};

struct MotionProblem {
  int horizon = 0;  // T
  Eigen::VectorXd start;
  Eigen::MatrixXd step_metric;  // W, n x n, symmetric positive definite
  std::vector<Task> tasks;

  int dof() const { return static_cast<int>(start.size()); }
  /// std::invalid_argument if the sizes do not fit together.
  void check() const;
  /// sum_i rho_{i,t} |phi_i(q) - y*_{i,t}|^2, with the world set to q.
  double taskCost(KinematicWorld& world, int t, const Eigen::VectorXd& q) const;
  /// The whole cost of a (T + 1) x n trajectory (row 0 is q_0).
  double cost(KinematicWorld& world, const Eigen::MatrixXd& trajectory) const;
};

/// Precision schedules (docs/formats.md, "Primitive YAML") and target schedules; all T + 1 long.
namespace schedule {
/// `mid` for 0 < t < T, `end` at t = T, 0 at t = 0 (q_0 is fixed).
Eigen::VectorXd midEnd(int horizon, double mid, double end);
/// The same value for 0 < t <= T.
Eigen::VectorXd constant(int horizon, double value);
/// `value` in the last `fraction` of the steps (t >= T - fraction T), 0 before.
Eigen::VectorXd finalWindow(int horizon, double value, double fraction);
/// y* the same at every t.
Eigen::MatrixXd fixedTarget(int horizon, const Eigen::VectorXd& y);
/// y* linear from `from` at t = 0 to `to` at t = T.
Eigen::MatrixXd interpolatedTarget(int horizon, const Eigen::VectorXd& from,
                                   const Eigen::VectorXd& to);
}  // namespace schedule

}  // namespace nidplan::motion
