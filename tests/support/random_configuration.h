#pragma once
// A configuration drawn uniformly within a robot's joint bounds, shrunk towards zero by
// `shrink` (joints without finite bounds in [-pi, pi]). Shared by the motion tests that probe
// task maps and distances at random postures.

#include <Eigen/Core>
#include <cmath>

#include "nidplan/motion/robot_model.h"
#include "nidplan/util/random.h"

namespace nidplan::testing {

inline Eigen::VectorXd randomConfiguration(const motion::RobotModel& robot, util::Rng& rng,
                                           double shrink = 1.0) {
  Eigen::VectorXd q(robot.dof());
  for (int i = 0; i < robot.dof(); ++i) {
    const motion::Joint& j = robot.dofJoint(i);
    const double lo = std::isfinite(j.lower) ? j.lower : -M_PI;
    const double hi = std::isfinite(j.upper) ? j.upper : M_PI;
    q[i] = shrink * rng.uniform(lo, hi);
  }
  return q;
}

}  // namespace nidplan::testing
