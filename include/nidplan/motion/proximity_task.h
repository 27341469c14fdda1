#pragma once
// Collision proximity task map (target 0), as in Toussaint's group's code (docs/motion.md,
// "Task maps"): y = sum over pairs with d < margin of (1 - d / margin), over link-object pairs and
// non-adjacent link-link pairs; J = -(1 / margin) sum n^T (J_a - J_b) with n the unit normal
// from b to a and J_a, J_b the position Jacobians of the witness points. y >= 1 means contact.

#include "nidplan/motion/task_map.h"

namespace nidplan::motion {

class ProximityTask : public TaskMap {
 public:
  /// margin in metres (Toussaint's group uses 0.02 to 0.2).
  explicit ProximityTask(double margin, bool link_object = true, bool link_link = true)
      : margin_(margin), link_object_(link_object), link_link_(link_link) {}
  std::string kind() const override { return "proximity"; }
  int dimension() const override { return 1; }
  double margin() const { return margin_; }
  void evaluate(const KinematicWorld& world, Eigen::VectorXd& y, Eigen::MatrixXd& J) const override;

 private:
  double margin_;
  bool link_object_;
  bool link_link_;
};

}  // namespace nidplan::motion
