#include "nidplan/motion/proximity_task.h"

namespace nidplan::motion {

void ProximityTask::evaluate(const KinematicWorld& world, Eigen::VectorXd& y,
                             Eigen::MatrixXd& J) const {
  const CollisionWorld& cw = world.collisions();
  const Kinematics& kin = world.kinematics();
  y = Eigen::VectorXd::Zero(1);
  J = Eigen::MatrixXd::Zero(1, world.robot().dof());
  for (const auto& [pair, p] : cw.closePairs(margin_)) {
    const bool link_link = cw.body(pair.b).link >= 0;
    if ((link_link && !link_link_) || (!link_link && !link_object_))
      continue;
    y[0] += 1.0 - p.distance / margin_;
    // d(distance)/dq = n^T (J_a - J_b): moving the witness point of a along n separates.
    Eigen::MatrixXd dd =
        p.normal.transpose() * kin.positionJacobian(cw.body(pair.a).link, p.point_a);
    if (link_link)
      dd -= p.normal.transpose() * kin.positionJacobian(cw.body(pair.b).link, p.point_b);
    J -= dd / margin_;
  }
}

}  // namespace nidplan::motion
