#include "nidplan/motion/joint_limit_task.h"

#include <cmath>

namespace nidplan::motion {

void JointLimitTask::evaluate(const KinematicWorld& world, Eigen::VectorXd& y,
                              Eigen::MatrixXd& J) const {
  const RobotModel& robot = world.robot();
  const Eigen::VectorXd& q = world.configuration();
  y = Eigen::VectorXd::Zero(1);
  J = Eigen::MatrixXd::Zero(1, robot.dof());
  for (int i = 0; i < robot.dof(); ++i) {
    const Joint& j = robot.dofJoint(i);
    if (!std::isfinite(j.lower) || !std::isfinite(j.upper))
      continue;
    const double m = margin_ * (j.upper - j.lower);
    const double low = (j.lower + m - q[i]) / m;
    const double high = (q[i] - j.upper + m) / m;
    if (low > 0) {
      y[0] += low;
      J(0, i) -= 1.0 / m;
    }
    if (high > 0) {
      y[0] += high;
      J(0, i) += 1.0 / m;
    }
  }
}

}  // namespace nidplan::motion
