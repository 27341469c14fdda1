#pragma once
// The Gaussian messages of kinematic AICO (Toussaint, ICML 2009; thesis eqs 2.7-2.13;
// docs/motion.md), in canonical form, and the exact solve of a problem whose task messages are held
// fixed: one forward and one backward pass give the MAP trajectory of that linearisation.

#include <Eigen/Cholesky>
#include <Eigen/Core>
#include <stdexcept>
#include <vector>

#include "nidplan/motion/kinematic_world.h"
#include "nidplan/motion/motion_problem.h"

namespace nidplan::motion {

/// A problem with every task replaced by its quadratic message at a linearisation point:
/// exp(-1/2 q^T R_t q + r_t^T q), plus transitions of precision W from q_0 and, at t = T, a
/// regulariser of precision `terminal_precision` around `terminal_mean` (AICO's V_T).
struct LinearisedChain {
  Eigen::VectorXd start;
  Eigen::MatrixXd step_metric;
  std::vector<Eigen::MatrixXd> R;  // t = 0 .. T; R[0] is unused (q_0 is fixed)
  std::vector<Eigen::VectorXd> r;
  Eigen::MatrixXd terminal_precision;
  Eigen::VectorXd terminal_mean;

  int horizon() const { return static_cast<int>(R.size()) - 1; }
  int dof() const { return static_cast<int>(start.size()); }
};

/// Buffers for taskMessage, kept between calls so that a sweep does not allocate them anew.
struct TaskScratch {
  std::vector<Eigen::VectorXd> y;  // per task
  std::vector<Eigen::MatrixXd> J;
  std::vector<int> nonzero;
};

/// Task message at q-hat (thesis eqs 2.12-2.13): R = sum_i rho J^T J,
/// r = sum_i rho J^T (y* - phi(q-hat) + J q-hat). Sets the world to q-hat. Returns the task
/// cost there, sum_i rho |phi_i(q-hat) - y*|^2, which comes for free.
double taskMessage(KinematicWorld& world, const MotionProblem& problem, int t,
                   const Eigen::VectorXd& q_hat, Eigen::MatrixXd& R, Eigen::VectorXd& r,
                   TaskScratch* scratch = nullptr);

/// The chain of task messages at every row of `trajectory` (rows 0 .. T).
LinearisedChain linearise(KinematicWorld& world, const MotionProblem& problem,
                          const Eigen::MatrixXd& trajectory, double terminal_precision);

/// A message or belief that is no Gaussian any more (a precision not positive definite, a mean
/// not finite): precisions and step metrics far beyond any task's scale overflow. AICO stops
/// and reports that it did not converge.
struct AicoBreakdown : std::runtime_error {
  using std::runtime_error::runtime_error;
};

/// The forward and backward messages and the belief, in canonical form: a Gaussian message is
/// kept as its precision P = S^-1 and P s (canonical form: multiplying messages adds them).
/// Holds the step metric W and scratch space, so a sweep allocates nothing.
class MessagePasser {
 public:
  explicit MessagePasser(const Eigen::MatrixXd& step_metric);

  /// One step of the forward (or, mirrored, backward) message (Toussaint, ICML 2009):
  /// Sbar = (S_prev^-1 + R_prev)^-1, s = Sbar (S_prev^-1 s_prev + r_prev), S = W^-1 + Sbar.
  /// With A = P_prev + R_prev, Woodbury's identity gives P = (W^-1 + A^-1)^-1 =
  /// W - W (A + W)^-1 W and P s = W (A + W)^-1 (h_prev + r_prev): one Cholesky factor of A + W
  /// and no explicit inverse. Takes and returns (P, h = P s).
  void pass(const Eigen::MatrixXd& P_prev, const Eigen::VectorXd& h_prev,
            const Eigen::MatrixXd& R_prev, const Eigen::VectorXd& r_prev, Eigen::MatrixXd& P,
            Eigen::VectorXd& h);

  /// The belief mean: B^-1 = P_s + P_v + R + damping I, b = B (h_s + h_v + r + damping b_ref),
  /// by Cholesky. std::runtime_error if B^-1 is not positive definite.
  void belief(const Eigen::MatrixXd& P_s, const Eigen::VectorXd& h_s, const Eigen::MatrixXd& P_v,
              const Eigen::VectorXd& h_v, const Eigen::MatrixXd& R, const Eigen::VectorXd& r,
              double damping, const Eigen::VectorXd& b_ref, Eigen::VectorXd& b);

 private:
  Eigen::MatrixXd W_;
  Eigen::MatrixXd M_, Y_;  // scratch: the matrix to factorise, L^-1 W
  Eigen::VectorXd g_;
  Eigen::LLT<Eigen::MatrixXd> llt_;
};

/// The MAP trajectory ((T + 1) x n, row 0 = q_0) of a fixed linearisation, by one forward and
/// one backward pass of messages.
Eigen::MatrixXd solveByMessages(const LinearisedChain& chain);

}  // namespace nidplan::motion
