#include "nidplan/motion/position_task.h"

namespace nidplan::motion {

void PositionTask::evaluate(const KinematicWorld& world, Eigen::VectorXd& y,
                            Eigen::MatrixXd& J) const {
  const Kinematics& kin = world.kinematics();
  y = kin.pointPosition(link_, point_);
  kin.positionJacobian(link_, y, J);
}

}  // namespace nidplan::motion
