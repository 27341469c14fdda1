#pragma once
// Alignment task map: y = z_link . z_ref, the cosine between an axis fixed in a link (e.g. the
// hand's) and a fixed world axis (a standing cylinder's axis, world up). Target 1: parallel,
// 0: perpendicular, -1: opposed. J = (z_link x z_ref)^T J_omega, since dz_link = omega x z_link.

#include "nidplan/motion/task_map.h"

namespace nidplan::motion {

class AlignmentTask : public TaskMap {
 public:
  /// `link_axis` in the frame of `link`, `world_axis` in the world; both are normalised.
  AlignmentTask(int link, const Eigen::Vector3d& link_axis, const Eigen::Vector3d& world_axis)
      : link_(link), link_axis_(link_axis.normalized()), world_axis_(world_axis.normalized()) {}
  std::string kind() const override { return "alignment"; }
  int dimension() const override { return 1; }
  void evaluate(const KinematicWorld& world, Eigen::VectorXd& y, Eigen::MatrixXd& J) const override;

 private:
  int link_;
  Eigen::Vector3d link_axis_;
  Eigen::Vector3d world_axis_;
};

}  // namespace nidplan::motion
