#pragma once
// Forward kinematics and Jacobians of a RobotModel at one configuration q.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <vector>

#include "nidplan/motion/robot_model.h"

namespace nidplan::motion {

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
  /// 3 x dof angular-velocity Jacobian of `link`: omega = J qdot, in world coordinates. The
  /// derivative of a world vector v fixed in the link is omega x v.
  Eigen::MatrixXd angularJacobian(int link) const;

 private:
  const RobotModel* robot_;
  Eigen::Isometry3d base_;
  Eigen::VectorXd q_;
  std::vector<Eigen::Isometry3d> poses_;
};

}  // namespace nidplan::motion
