#include "nidplan/motion/aico_messages.h"

#include <Eigen/Cholesky>
#include <stdexcept>

namespace nidplan::motion {

double taskMessage(KinematicWorld& world, const MotionProblem& problem, int t,
                   const Eigen::VectorXd& q_hat, Eigen::MatrixXd& R, Eigen::VectorXd& r,
                   TaskScratch* scratch) {
  const int n = problem.dof();
  R.setZero(n, n);
  r.setZero(n);
  world.setConfiguration(q_hat);
  TaskScratch local;
  TaskScratch& s = scratch ? *scratch : local;
  s.y.resize(problem.tasks.size());
  s.J.resize(problem.tasks.size());
  s.nonzero.resize(n);
  double cost = 0.0;
  for (std::size_t i = 0; i < problem.tasks.size(); ++i) {
    const Task& task = problem.tasks[i];
    const double rho = task.precisions[t];
    if (rho <= 0)
      continue;
    Eigen::VectorXd& y = s.y[i];
    Eigen::MatrixXd& J = s.J[i];
    task.map->evaluate(world, y, J);
    // Row by row over the row's nonzero entries: posture Jacobians have one per row, and a
    // point on the hand does not move with the other fingers, so the dense J^T J would be
    // mostly products of zeros.
    for (int k = 0; k < J.rows(); ++k) {
      int m = 0;
      double predicted = 0.0;  // J q-hat, this row
      for (int j = 0; j < n; ++j) {
        if (J(k, j) != 0.0) {
          s.nonzero[m++] = j;
          predicted += J(k, j) * q_hat[j];
        }
      }
      const double error = task.targets(t, k) - y[k];
      cost += rho * error * error;
      const double target = rho * (error + predicted);
      for (int a = 0; a < m; ++a) {
        const int ja = s.nonzero[a];
        const double w = rho * J(k, ja);
        r[ja] += target * J(k, ja);
        for (int b = 0; b < m; ++b)
          R(s.nonzero[b], ja) += w * J(k, s.nonzero[b]);
      }
    }
  }
  return cost;
}

LinearisedChain linearise(KinematicWorld& world, const MotionProblem& problem,
                          const Eigen::MatrixXd& trajectory, double terminal_precision) {
  const int n = problem.dof(), T = problem.horizon;
  LinearisedChain chain;
  chain.start = problem.start;
  chain.step_metric = problem.step_metric;
  chain.R.assign(T + 1, Eigen::MatrixXd::Zero(n, n));
  chain.r.assign(T + 1, Eigen::VectorXd::Zero(n));
  for (int t = 1; t <= T; ++t)
    taskMessage(world, problem, t, trajectory.row(t).transpose(), chain.R[t], chain.r[t]);
  chain.terminal_precision = terminal_precision * Eigen::MatrixXd::Identity(n, n);
  chain.terminal_mean = trajectory.row(T).transpose();
  return chain;
}

MessagePasser::MessagePasser(const Eigen::MatrixXd& step_metric)
    : W_(step_metric),
      M_(step_metric.rows(), step_metric.cols()),
      Y_(step_metric.rows(), step_metric.cols()),
      g_(step_metric.rows()),
      llt_(static_cast<int>(step_metric.rows())) {}

void MessagePasser::pass(const Eigen::MatrixXd& P_prev, const Eigen::VectorXd& h_prev,
                         const Eigen::MatrixXd& R_prev, const Eigen::VectorXd& r_prev,
                         Eigen::MatrixXd& P, Eigen::VectorXd& h) {
  M_ = P_prev + R_prev + W_;
  llt_.compute(M_);
  if (llt_.info() != Eigen::Success)
    throw AicoBreakdown("AICO: message precision is not positive definite");
  // With L L^T = A + W and Y = L^-1 W: W (A + W)^-1 W = Y^T Y and W (A + W)^-1 = Y^T L^-1.
  Y_ = W_;
  llt_.matrixL().solveInPlace(Y_);
  P = W_;
  P.selfadjointView<Eigen::Lower>().rankUpdate(Y_.transpose(), -1.0);
  P.triangularView<Eigen::StrictlyUpper>() = P.transpose();
  g_ = h_prev + r_prev;
  llt_.matrixL().solveInPlace(g_);
  h.noalias() = Y_.transpose() * g_;
}

void MessagePasser::belief(const Eigen::MatrixXd& P_s, const Eigen::VectorXd& h_s,
                           const Eigen::MatrixXd& P_v, const Eigen::VectorXd& h_v,
                           const Eigen::MatrixXd& R, const Eigen::VectorXd& r, double damping,
                           const Eigen::VectorXd& b_ref, Eigen::VectorXd& b) {
  M_ = P_s + P_v + R;
  g_ = h_s + h_v + r;
  if (damping > 0) {
    M_.diagonal().array() += damping;
    g_ += damping * b_ref;
  }
  llt_.compute(M_);
  if (llt_.info() != Eigen::Success)
    throw AicoBreakdown("AICO: belief precision is not positive definite");
  b = llt_.solve(g_);
  if (!b.allFinite())
    throw AicoBreakdown("AICO: the belief's mean is not finite");
}

Eigen::MatrixXd solveByMessages(const LinearisedChain& chain) {
  const int n = chain.dof(), T = chain.horizon();
  MessagePasser passer(chain.step_metric);
  std::vector<Eigen::MatrixXd> P_s(T + 1), P_v(T + 1);
  std::vector<Eigen::VectorXd> h_s(T + 1), h_v(T + 1);
  // q_0 is known exactly: its forward message is a point mass, so S_1 = W^-1 around q_0.
  P_s[1] = chain.step_metric;
  h_s[1] = chain.step_metric * chain.start;
  for (int t = 2; t <= T; ++t)
    passer.pass(P_s[t - 1], h_s[t - 1], chain.R[t - 1], chain.r[t - 1], P_s[t], h_s[t]);
  P_v[T] = chain.terminal_precision;
  h_v[T] = chain.terminal_precision * chain.terminal_mean;
  for (int t = T - 1; t >= 1; --t)
    passer.pass(P_v[t + 1], h_v[t + 1], chain.R[t + 1], chain.r[t + 1], P_v[t], h_v[t]);
  Eigen::MatrixXd b(T + 1, n);
  b.row(0) = chain.start.transpose();
  Eigen::VectorXd mean;
  for (int t = 1; t <= T; ++t) {
    passer.belief(P_s[t], h_s[t], P_v[t], h_v[t], chain.R[t], chain.r[t], 0.0, chain.start, mean);
    b.row(t) = mean.transpose();
  }
  return b;
}

}  // namespace nidplan::motion
