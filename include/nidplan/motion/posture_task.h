#pragma once
// Posture task map: y = q, or a subset of q (e.g. the finger joints to open or close the hand);
// J is a selection matrix.

#include <vector>

#include "nidplan/motion/task_map.h"

namespace nidplan::motion {

class PostureTask : public TaskMap {
 public:
  /// All joints.
  explicit PostureTask(int dof);
  /// The joints at these indices of q, in this order.
  explicit PostureTask(std::vector<int> indices, int dof);
  std::string kind() const override { return "posture"; }
  int dimension() const override { return static_cast<int>(indices_.size()); }
  const std::vector<int>& indices() const { return indices_; }
  void evaluate(const KinematicWorld& world, Eigen::VectorXd& y, Eigen::MatrixXd& J) const override;

 private:
  std::vector<int> indices_;
  int dof_;
};

}  // namespace nidplan::motion
