#pragma once
// Forward kinematics and Jacobians of a RobotModel at one configuration q.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <vector>

#include "nidplan/motion/robot_model.h"

namespace nidplan::motion {

/// A row of a Jacobian, e.g. J.row(k) of a column-major matrix.
using JacobianRow = Eigen::Ref<Eigen::RowVectorXd, 0, Eigen::InnerStride<>>;

/// The world poses of all links at one configuration. `base` places the root link in the world.
class Kinematics {
 public:
  explicit Kinematics(const RobotModel& robot,
                      const Eigen::Isometry3d& base = Eigen::Isometry3d::Identity());

  /// Recomputes every link pose for q (size robot.dof()).
  void update(const Eigen::VectorXd& q);

  const RobotModel& robot() const { return *robot_; }
  const Eigen::VectorXd& q() const { return q_; }
  const Eigen::Isometry3d& base() const { return base_; }
  const Eigen::Isometry3d& linkPose(int link) const { return poses_[link]; }
  const std::vector<Eigen::Isometry3d>& linkPoses() const { return poses_; }
  /// World position of a point given in the frame of `link`.
  Eigen::Vector3d pointPosition(int link, const Eigen::Vector3d& local_point) const;

  /// 3 x dof Jacobian of the world position of a point rigidly attached to `link`; the point is
  /// given in world coordinates (e.g. an FCL witness point).
  Eigen::MatrixXd positionJacobian(int link, const Eigen::Vector3d& world_point) const;
  /// The same into J (resized to 3 x dof; no allocation when it has that size already).
  void positionJacobian(int link, const Eigen::Vector3d& world_point, Eigen::MatrixXd& J) const;
  /// row += scale u^T J_p, for J_p the position Jacobian of the world point p fixed to `link`:
  /// the derivative of u . p, e.g. of a distance along its normal; touches only the link's
  /// ancestor joints and allocates nothing.
  void addDirectionalJacobian(int link, const Eigen::Vector3d& world_point,
                              const Eigen::Vector3d& u, double scale, JacobianRow row) const;
  /// 3 x dof angular-velocity Jacobian of `link`: omega = J qdot, in world coordinates. The
  /// derivative of a world vector v fixed in the link is omega x v.
  Eigen::MatrixXd angularJacobian(int link) const;
  /// row += scale u^T J_omega of `link`: the derivative of u . omega-integrated rotation, e.g.
  /// of an axis cosine; allocates nothing.
  void addAngularJacobian(int link, const Eigen::Vector3d& u, double scale, JacobianRow row) const;

 private:
  const RobotModel* robot_;
  Eigen::Isometry3d base_;
  Eigen::VectorXd q_;
  std::vector<Eigen::Isometry3d> poses_;
  // The joint axes and the child frames' origins in the world, per dof, from the last update:
  // the columns of every Jacobian.
  std::vector<Eigen::Vector3d> axes_, origins_;
};

}  // namespace nidplan::motion
