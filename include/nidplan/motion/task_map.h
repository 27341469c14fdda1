#pragma once
// A task map phi: q -> y in R^D with its Jacobian (Toussaint 2009; thesis eq 4.1).

#include <Eigen/Core>
#include <string>

#include "nidplan/motion/kinematic_world.h"

namespace nidplan::motion {

class TaskMap {
 public:
  virtual ~TaskMap() = default;
  /// The kind of map, for logs ("position", "alignment", ...).
  virtual std::string kind() const = 0;
  virtual int dimension() const = 0;
  /// y = phi(q) and J = d phi / d q (dimension() x dof) at the world's configuration.
  virtual void evaluate(const KinematicWorld& world, Eigen::VectorXd& y,
                        Eigen::MatrixXd& J) const = 0;
};

}  // namespace nidplan::motion
