#include "nidplan/motion/aico.h"

#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "aico_gauss_newton.h"
#include "nidplan/motion/aico_messages.h"
#include "nidplan/motion/aico_warm_start.h"

namespace nidplan::motion {

namespace {

// The one declaration of AICO's settings, bound to `o` (an AicoOptions, or a const one for a
// read-only set).
template <typename Options>
util::ParameterSet aicoParameters(Options& o) {
  util::ParameterSet s("AICO");
  s.declare("max_iterations", "sweeps (or Gauss-Newton iterations) before giving up",
            &o.max_iterations, 1, 1000);
  s.declare("tolerance", "stop when no joint moves more than this in a sweep or step", &o.tolerance,
            1e-8, 1.0);
  s.declare("damping", "initial damping towards the last sweep's belief or trajectory", &o.damping,
            0.0, 1e3);
  s.declare("max_relocations", "relinearisations per step and sweep (the sweeps only)",
            &o.max_relocations, 0, 20);
  s.declare("max_step", "largest joint change of one relocation or Gauss-Newton step", &o.max_step,
            1e-3, 10.0);
  s.declare("terminal_precision", "precision of the regulariser at t = T (the sweeps only)",
            &o.terminal_precision, 1e-6, 1e3);
  s.declare("start_precision", "precision of q_0", &o.start_precision, 1e3, 1e12);
  s.declare("gauss_newton",
            "1: solve the whole linearised trajectory at once each iteration (Levenberg-Marquardt "
            "damping, no relocation); 0: the reference sweeps with relocation",
            &o.gauss_newton, 0, 1);
  s.declare("lm_decrease",
            "a kept Gauss-Newton step divides the damping by this (the sweeps: by 5)",
            &o.lm_decrease, 1.0, 100.0);
  s.declare("lm_increase",
            "a refused Gauss-Newton step multiplies the damping by this (the sweeps: by 10)",
            &o.lm_increase, 1.0, 1000.0);
  s.declare("proximity_spheres",
            "0: collision cost on the exact shapes (FCL); > 0: links covered by spheres sticking "
            "out at most this far (m), closed-form distances",
            &o.proximity_spheres, 0.0, 0.05);
  s.declare("warm_start",
            "1: start from the tasks solved by inverse kinematics at the ends of their windows "
            "and at T, joined by straight lines; 0: from q_0 held still",
            &o.warm_start, 0, 1);
  return s;
}

}  // namespace

util::ParameterSet AicoOptions::parameters() & {
  return aicoParameters(*this);
}

util::ParameterSet AicoOptions::parameters() const& {
  return aicoParameters(*this);
}

namespace {

// The state of one AICO run; t runs over 0 .. T, row 0 stays q_0. Messages are in canonical
// form: P_s = S^-1, h_s = S^-1 s forwards, P_v = V^-1, h_v = V^-1 v backwards.
struct Sweeper {
  KinematicWorld& world;
  const MotionProblem& problem;
  const AicoOptions& options;
  int n, T;
  MessagePasser passer;
  std::vector<Eigen::MatrixXd> P_s, P_v, R;
  std::vector<Eigen::VectorXd> h_s, h_v, r;
  Eigen::MatrixXd q_hat, b, b_ref;
  Eigen::VectorXd mean, q_t, ref_t;
  TaskScratch scratch;
  double damping;
  int evaluations = 0;  // task messages computed

  Sweeper(KinematicWorld& w, const MotionProblem& p, const AicoOptions& o)
      : world(w),
        problem(p),
        options(o),
        n(p.dof()),
        T(p.horizon),
        passer(p.step_metric),
        damping(o.damping) {
    P_s.assign(T + 1, Eigen::MatrixXd::Zero(n, n));
    P_v = R = P_s;
    h_s.assign(T + 1, Eigen::VectorXd::Zero(n));
    h_v = r = h_s;
    P_s[0] = o.start_precision * Eigen::MatrixXd::Identity(n, n);
    h_s[0] = o.start_precision * p.start;
  }

  void relinearise(int t) {
    ++evaluations;
    q_t = q_hat.row(t).transpose();
    taskMessage(world, problem, t, q_t, R[t], r[t], &scratch);
  }

  void updateBelief(int t) {
    ref_t = b_ref.row(t).transpose();
    passer.belief(P_s[t], h_s[t], P_v[t], h_v[t], R[t], r[t], damping, ref_t, mean);
    b.row(t) = mean.transpose();
  }

  // Relocation (docs/motion.md, "Kinematic AICO"): move the linearisation point to the belief,
  // clipped, and recompute the task message and the belief, while they differ.
  void relocate(int t, int max_relocations) {
    for (int k = 0; k < max_relocations; ++k) {
      Eigen::VectorXd d = (b.row(t) - q_hat.row(t)).transpose();
      if (d.cwiseAbs().maxCoeff() <= options.tolerance)
        break;
      d = d.cwiseMax(-options.max_step).cwiseMin(options.max_step);
      q_hat.row(t) += d.transpose();
      relinearise(t);
      updateBelief(t);
    }
  }

  void terminalMessage() {
    P_v[T] = options.terminal_precision * Eigen::MatrixXd::Identity(n, n);
    h_v[T] = options.terminal_precision * b.row(T).transpose();
  }

  void sweep(int iteration) {
    const int relocations =
        iteration == 0 ? std::min(1, options.max_relocations) : options.max_relocations;
    for (int t = 1; t <= T; ++t) {
      passer.pass(P_s[t - 1], h_s[t - 1], R[t - 1], r[t - 1], P_s[t], h_s[t]);
      if (t == T)
        terminalMessage();
      updateBelief(t);
      relocate(t, relocations);
    }
    for (int t = T; t >= 1; --t) {
      if (t == T)
        terminalMessage();
      else
        passer.pass(P_v[t + 1], h_v[t + 1], R[t + 1], r[t + 1], P_v[t], h_v[t]);
      updateBelief(t);
      relocate(t, relocations);
    }
  }

  // Relinearises every step at `trajectory` and returns its cost (as after each sweep: every
  // task message and the cost recomputed), evaluating each task once.
  double linearisedAt(const Eigen::MatrixXd& trajectory) {
    q_hat = trajectory;
    double cost = 0.0;
    for (int t = 1; t <= T; ++t) {
      const Eigen::VectorXd dq = (trajectory.row(t) - trajectory.row(t - 1)).transpose();
      cost += dq.dot(problem.step_metric * dq);
      q_t = q_hat.row(t).transpose();
      ++evaluations;
      cost += taskMessage(world, problem, t, q_t, R[t], r[t], &scratch);
    }
    return cost;
  }
};

// Sets the world's proximity geometry for one solve and puts the caller's back.
class ProximityGeometry {
 public:
  ProximityGeometry(KinematicWorld& world, double spheres)
      : world_(world), before_(world.proximitySpheres()) {
    world.setProximitySpheres(spheres);
  }
  ~ProximityGeometry() { world_.setProximitySpheres(before_); }
  ProximityGeometry(const ProximityGeometry&) = delete;
  ProximityGeometry& operator=(const ProximityGeometry&) = delete;

 private:
  KinematicWorld& world_;
  double before_;
};

}  // namespace

AicoResult Aico::solve(KinematicWorld& world, const MotionProblem& problem,
                       const Eigen::MatrixXd& initial) const {
  problem.check();
  ProximityGeometry geometry(world, options_.proximity_spheres);
  const int n = problem.dof(), T = problem.horizon;
  if (initial.size() == 0 && options_.warm_start) {
    const WarmStart warm = warmStart(world, problem, options_);
    AicoOptions cold = options_;
    cold.warm_start = 0;  // a warm start that collides: from q_0 held still
    AicoResult result = Aico(cold).solve(world, problem, warm.trajectory);
    result.task_evaluations += warm.evaluations;
    return result;
  }
  Eigen::MatrixXd start = initial.size() == 0
                              ? Eigen::MatrixXd(problem.start.transpose().replicate(T + 1, 1))
                              : initial;
  if (start.rows() != T + 1 || start.cols() != n)
    throw std::invalid_argument("AICO: the initial trajectory must be (T + 1) x n");
  start.row(0) = problem.start.transpose();
  if (options_.gauss_newton) {
    AicoResult fast = solveGaussNewton(world, problem, options_, start);
    if (!fast.stalled)
      return fast;
    // The sweeps relinearise step by step, each at its own belief, and get past such kinks.
    AicoOptions sweeps = options_;
    sweeps.gauss_newton = 0;
    sweeps.max_iterations = std::max(1, options_.max_iterations - fast.iterations);
    AicoResult rest = Aico(sweeps).solve(world, problem, fast.trajectory);
    rest.stalled = true;
    rest.iterations += fast.iterations;
    rest.task_evaluations += fast.task_evaluations;
    rest.costs.insert(rest.costs.begin(), fast.costs.begin(), fast.costs.end());
    return rest;
  }
  Sweeper sw(world, problem, options_);
  sw.b = start;
  sw.b_ref = start;
  AicoResult result;
  Eigen::MatrixXd best = start;
  double best_cost = sw.linearisedAt(start);
  std::vector<Eigen::MatrixXd> best_R = sw.R;
  std::vector<Eigen::VectorXd> best_r = sw.r;
  for (int k = 0; k < options_.max_iterations; ++k) {
    sw.b_ref = sw.b;
    try {
      sw.sweep(k);
    } catch (const AicoBreakdown& e) {
      // keep the best trajectory so far: every one before this sweep was a Gaussian's mean
      result.iterations = k + 1;
      result.breakdown = e.what();
      break;
    }
    const double step = (sw.b - sw.b_ref).cwiseAbs().maxCoeff();
    const double cost = sw.linearisedAt(sw.b);
    result.iterations = k + 1;
    if (options_.damping > 0 && k > 0 && cost > best_cost) {
      // Damped AICO: the sweep made things worse; go back and take smaller steps.
      sw.damping *= 10.0;
      sw.b = best;
      sw.q_hat = best;
      sw.R = best_R;
      sw.r = best_r;
      result.costs.push_back(best_cost);
      continue;
    }
    if (options_.damping > 0)
      sw.damping /= 5.0;
    best = sw.b;
    best_cost = cost;
    best_R = sw.R;
    best_r = sw.r;
    result.costs.push_back(cost);
    if (k > 0 && step < options_.tolerance) {
      result.converged = true;
      break;
    }
  }
  result.trajectory = best;
  result.cost = best_cost;
  result.task_evaluations = sw.evaluations;
  return result;
}

}  // namespace nidplan::motion
