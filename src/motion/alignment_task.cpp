#include "nidplan/motion/alignment_task.h"

namespace nidplan::motion {

void AlignmentTask::evaluate(const KinematicWorld& world, Eigen::VectorXd& y,
                             Eigen::MatrixXd& J) const {
  const Kinematics& kin = world.kinematics();
  const Eigen::Vector3d z = kin.linkPose(link_).linear() * link_axis_;
  y = Eigen::VectorXd::Constant(1, z.dot(world_axis_));
  J = z.cross(world_axis_).transpose() * kin.angularJacobian(link_);
}

}  // namespace nidplan::motion
