#include "nidplan/motion/posture_task.h"

#include <numeric>
#include <stdexcept>

namespace nidplan::motion {

PostureTask::PostureTask(int dof) : indices_(dof), dof_(dof) {
  std::iota(indices_.begin(), indices_.end(), 0);
}

PostureTask::PostureTask(std::vector<int> indices, int dof)
    : indices_(std::move(indices)), dof_(dof) {
  for (int i : indices_)
    if (i < 0 || i >= dof)
      throw std::invalid_argument("PostureTask: joint index out of range");
}

void PostureTask::evaluate(const KinematicWorld& world, Eigen::VectorXd& y,
                           Eigen::MatrixXd& J) const {
  const Eigen::VectorXd& q = world.configuration();
  y.resize(dimension());
  J = Eigen::MatrixXd::Zero(dimension(), dof_);
  for (int k = 0; k < dimension(); ++k) {
    y[k] = q[indices_[k]];
    J(k, indices_[k]) = 1.0;
  }
}

}  // namespace nidplan::motion
