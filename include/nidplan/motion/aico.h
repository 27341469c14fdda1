#pragma once
// Kinematic AICO (Toussaint, "Robot trajectory optimization using approximate inference",
// ICML 2009), as Toussaint's group runs it: forward and backward sweeps of Gaussian
// messages, task messages relinearised at the belief (relocation), adaptive damping, a
// tolerance and an iteration limit.

#include <Eigen/Core>
#include <string>
#include <vector>

#include "nidplan/motion/kinematic_world.h"
#include "nidplan/motion/motion_problem.h"
#include "nidplan/util/parameters.h"

namespace nidplan::motion {

struct AicoOptions {
  int max_iterations = 100;         // sweeps
  double tolerance = 1e-2;          // on max_t |b_t - b_t(previous sweep)|, radians / metres
  double damping = 0.1;             // initial; 0 turns damping (and reverting) off
  int max_relocations = 5;          // per time step and sweep, after the first sweep
  double max_step = 0.5;            // clip of one relocation step, per joint
  double terminal_precision = 1.0;  // V_T^-1 at t = T
  double start_precision = 1e10;    // S_0^-1: q_0 is fixed
  // How the messages are solved: 0, the paper's sweeps with relocation; 1, the whole
  // linearised trajectory at once per iteration (aico_gauss_newton.h), without relocation.
  int gauss_newton = 0;
  // The Gauss-Newton form's Levenberg-Marquardt damping: a kept step divides lambda by
  // lm_decrease, a refused one multiplies it by lm_increase (the sweeps keep their 5 and 10).
  double lm_decrease = 4.0;
  double lm_increase = 15.0;
  // The geometry of the proximity task maps: 0, the exact shapes (FCL's GJK); > 0, the links
  // covered by spheres sticking out at most this far (m), with closed-form distances.
  double proximity_spheres = 0.0;
  // The first trajectory when the caller gives none: 0, q_0 held for all t; 1, the tasks solved
  // by inverse kinematics at the end of each task window and at T, joined by straight lines in
  // joint space (aico_warm_start.h).
  int warm_start = 0;

  /// The settings by name with their ranges, bound to this instance (which must outlive the
  /// set; not to a temporary): --aico NAME=VALUE and `nidplan planners` read them.
  util::ParameterSet parameters() &;
  /// The same, read-only.
  util::ParameterSet parameters() const&;
  util::ParameterSet parameters() && = delete;
  util::ParameterSet parameters() const&& = delete;
};

struct AicoResult {
  Eigen::MatrixXd trajectory;  // (T + 1) x n, row 0 = q_0
  int iterations = 0;          // sweeps done
  int task_evaluations = 0;    // task messages computed (relocations and after each sweep)
  bool converged = false;      // the step fell below the tolerance before the limit
  double cost = 0.0;
  std::vector<double> costs;  // after each sweep (of the kept trajectory)
  std::string breakdown;      // why the messages broke down (AicoBreakdown); empty if they did not
  // The Gauss-Newton form stopped where its steps no longer lowered the cost; the reference
  // sweeps then went on from there (their sweeps are counted in iterations).
  bool stalled = false;
};

class Aico {
 public:
  explicit Aico(AicoOptions options = {}) : options_(options) {}
  const AicoOptions& options() const { return options_; }

  /// Optimises from `initial` ((T + 1) x n), or from q_0 held for all t if it is empty.
  /// Leaves the world at the last evaluated configuration.
  AicoResult solve(KinematicWorld& world, const MotionProblem& problem,
                   const Eigen::MatrixXd& initial = Eigen::MatrixXd()) const;

 private:
  AicoOptions options_;
};

}  // namespace nidplan::motion
