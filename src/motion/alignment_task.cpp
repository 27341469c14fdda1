#include "nidplan/motion/alignment_task.h"

namespace nidplan::motion {

void AlignmentTask::evaluate(const KinematicWorld& world, Eigen::VectorXd& y,
                             Eigen::MatrixXd& J) const {
  const Kinematics& kin = world.kinematics();
  const Eigen::Vector3d z = kin.linkPose(link_).linear() * link_axis_;
  y.setConstant(1, z.dot(world_axis_));
  J.setZero(1, world.robot().dof());
  kin.addAngularJacobian(link_, z.cross(world_axis_), 1.0, J.row(0));
}

}  // namespace nidplan::motion
