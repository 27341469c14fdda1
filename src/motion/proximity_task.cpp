#include "nidplan/motion/proximity_task.h"

#include <utility>
#include <vector>

namespace nidplan::motion {

void ProximityTask::evaluate(const KinematicWorld& world, Eigen::VectorXd& y,
                             Eigen::MatrixXd& J) const {
  // Kept between calls (one per thread, since task maps are shared): a plan asks for the close
  // pairs thousands of times.
  thread_local std::vector<std::pair<BodyPair, Proximity>> close;
  world.closePairs(margin_, close);
  const Kinematics& kin = world.kinematics();
  y.setZero(1);
  J.setZero(1, world.robot().dof());
  thread_local Eigen::RowVectorXd dd;
  for (const auto& [pair, p] : close) {
    const bool link_link = world.body(pair.b).link >= 0;
    if ((link_link && !link_link_) || (!link_link && !link_object_))
      continue;
    y[0] += 1.0 - p.distance / margin_;
    // d(distance)/dq = n^T (J_a - J_b): moving the witness point of a along n separates.
    dd.setZero(J.cols());
    kin.addDirectionalJacobian(world.body(pair.a).link, p.point_a, p.normal, 1.0, dd);
    if (link_link)
      kin.addDirectionalJacobian(world.body(pair.b).link, p.point_b, p.normal, -1.0, dd);
    J.row(0) -= dd / margin_;
  }
}

}  // namespace nidplan::motion
