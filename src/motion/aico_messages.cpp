#include "nidplan/motion/aico_messages.h"

#include <Eigen/Cholesky>
#include <stdexcept>

namespace nidplan::motion {

double taskMessage(KinematicWorld& world, const MotionProblem& problem, int t,
                   const Eigen::VectorXd& q_hat, Eigen::MatrixXd& R, Eigen::VectorXd& r) {
  const int n = problem.dof();
  R = Eigen::MatrixXd::Zero(n, n);
  r = Eigen::VectorXd::Zero(n);
  world.setConfiguration(q_hat);
  double cost = 0.0;
  Eigen::VectorXd y;
  Eigen::MatrixXd J;
  for (const Task& task : problem.tasks) {
    const double rho = task.precisions[t];
    if (rho <= 0)
      continue;
    task.map->evaluate(world, y, J);
    const Eigen::VectorXd error = task.targets.row(t).transpose() - y;
    R.noalias() += rho * J.transpose() * J;
    r.noalias() += rho * J.transpose() * (error + J * q_hat);
    cost += rho * error.squaredNorm();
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

void passMessage(const Eigen::MatrixXd& S_prev_inv, const Eigen::VectorXd& s_prev,
                 const Eigen::MatrixXd& R_prev, const Eigen::VectorXd& r_prev,
                 const Eigen::MatrixXd& W_inv, Eigen::MatrixXd& S_inv, Eigen::VectorXd& s) {
  const int n = static_cast<int>(s_prev.size());
  Eigen::LLT<Eigen::MatrixXd> bar(S_prev_inv + R_prev);
  const Eigen::MatrixXd S_bar = bar.solve(Eigen::MatrixXd::Identity(n, n));
  s = bar.solve(S_prev_inv * s_prev + r_prev);
  Eigen::LLT<Eigen::MatrixXd> S(W_inv + S_bar);
  S_inv = S.solve(Eigen::MatrixXd::Identity(n, n));
}

Eigen::VectorXd beliefMean(const Eigen::MatrixXd& S_inv, const Eigen::VectorXd& s,
                           const Eigen::MatrixXd& V_inv, const Eigen::VectorXd& v,
                           const Eigen::MatrixXd& R, const Eigen::VectorXd& r, double damping,
                           const Eigen::VectorXd& b_ref) {
  Eigen::MatrixXd B_inv = S_inv + V_inv + R;
  Eigen::VectorXd h = S_inv * s + V_inv * v + r;
  if (damping > 0) {
    B_inv.diagonal().array() += damping;
    h += damping * b_ref;
  }
  Eigen::LLT<Eigen::MatrixXd> llt(B_inv);
  if (llt.info() != Eigen::Success)
    throw std::runtime_error("AICO: belief precision is not positive definite");
  return llt.solve(h);
}

Eigen::MatrixXd solveByMessages(const LinearisedChain& chain) {
  const int n = chain.dof(), T = chain.horizon();
  const Eigen::MatrixXd W_inv = chain.step_metric.llt().solve(Eigen::MatrixXd::Identity(n, n));
  std::vector<Eigen::MatrixXd> S_inv(T + 1), V_inv(T + 1);
  std::vector<Eigen::VectorXd> s(T + 1), v(T + 1);
  // q_0 is known exactly: its forward message is a point mass, so S_1 = W^-1 around q_0.
  S_inv[1] = chain.step_metric;
  s[1] = chain.start;
  for (int t = 2; t <= T; ++t)
    passMessage(S_inv[t - 1], s[t - 1], chain.R[t - 1], chain.r[t - 1], W_inv, S_inv[t], s[t]);
  V_inv[T] = chain.terminal_precision;
  v[T] = chain.terminal_mean;
  for (int t = T - 1; t >= 1; --t)
    passMessage(V_inv[t + 1], v[t + 1], chain.R[t + 1], chain.r[t + 1], W_inv, V_inv[t], v[t]);
  Eigen::MatrixXd b(T + 1, n);
  b.row(0) = chain.start.transpose();
  for (int t = 1; t <= T; ++t)
    b.row(t) =
        beliefMean(S_inv[t], s[t], V_inv[t], v[t], chain.R[t], chain.r[t], 0.0, s[t]).transpose();
  return b;
}

}  // namespace nidplan::motion
