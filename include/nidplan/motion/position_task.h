#pragma once
// Position task map: the world position of a point on a link, e.g. the grasp centre in the
// middle of the hand (thesis figure 4.6); its target is the object's centre.

#include "nidplan/motion/task_map.h"

namespace nidplan::motion {

class PositionTask : public TaskMap {
 public:
  /// `point` is in the frame of `link`.
  PositionTask(int link, const Eigen::Vector3d& point = Eigen::Vector3d::Zero())
      : link_(link), point_(point) {}
  std::string kind() const override { return "position"; }
  int dimension() const override { return 3; }
  void evaluate(const KinematicWorld& world, Eigen::VectorXd& y, Eigen::MatrixXd& J) const override;

 private:
  int link_;
  Eigen::Vector3d point_;
};

}  // namespace nidplan::motion
