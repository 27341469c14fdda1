#include "nidplan/motion/aico_warm_start.h"

#include <utility>
#include <vector>

#include "nidplan/motion/ompl_planner.h"
#include "nidplan/motion/via_points.h"

namespace nidplan::motion {

namespace {

// Straight lines know nothing of obstacles: one through a body starts the optimiser on the far
// side of a contact. Measured over the 18 shipped scenarios: with no contact allowed the
// warm-started grasp_3 (0.7 mm) starts cold and fails; allowing 6 mm, home_4 (1.4 mm) takes 27
// iterations instead of 20.
bool entersABody(KinematicWorld& world, const Eigen::MatrixXd& trajectory, int from, int to) {
  std::vector<std::pair<BodyPair, Proximity>> contacts;
  for (int t = from; t <= to; ++t) {
    world.setConfiguration(trajectory.row(t).transpose());
    world.closePairs(-kWarmStartDepth, contacts);
    if (!contacts.empty())
      return true;
  }
  return false;
}

}  // namespace

WarmStart warmStart(KinematicWorld& world, const MotionProblem& problem,
                    const AicoOptions& options) {
  const int T = problem.horizon;
  std::vector<int> times = viaTimes(problem);
  times.push_back(T);
  AicoOptions ik = options;
  ik.warm_start = 0;
  WarmStart out;
  out.trajectory.resize(T + 1, problem.dof());
  out.trajectory.row(0) = problem.start.transpose();
  Eigen::VectorXd from = problem.start;
  int t_from = 0;
  for (int t : times) {
    const AicoResult r =
        Aico(ik).solve(world, stepProblem(problem, t, from), from.transpose().replicate(2, 1));
    out.evaluations += r.task_evaluations;
    // AICO's limit cost is soft: the solution may overstep a bound a little
    const Eigen::VectorXd to = clampToBounds(world.robot(), r.trajectory.row(1).transpose());
    for (int s = t_from + 1; s <= t; ++s) {
      const double f = static_cast<double>(s - t_from) / (t - t_from);
      out.trajectory.row(s) = ((1.0 - f) * from + f * to).transpose();
    }
    // a stretch through a body refuses the whole, before the next solve
    if (entersABody(world, out.trajectory, t_from + 1, t)) {
      out.trajectory.resize(0, 0);
      return out;
    }
    from = to;
    t_from = t;
  }
  return out;
}

}  // namespace nidplan::motion
