#pragma once
// Joint limit task map (target 0), as in Toussaint's group's code: with m = margin (hi - lo),
// y = sum over joints of max(0, (lo + m - q) / m) + max(0, (q - hi + m) / m); J = -1/m or +1/m
// where a term is active. Continuous joints have no limits and add nothing.

#include "nidplan/motion/task_map.h"

namespace nidplan::motion {

class JointLimitTask : public TaskMap {
 public:
  /// margin: a fraction of each joint's range (about 0.1).
  explicit JointLimitTask(double margin) : margin_(margin) {}
  std::string kind() const override { return "limits"; }
  int dimension() const override { return 1; }
  void evaluate(const KinematicWorld& world, Eigen::VectorXd& y, Eigen::MatrixXd& J) const override;

 private:
  double margin_;
};

}  // namespace nidplan::motion
