#include "nidplan/motion/kinematics.h"

#include <cmath>
#include <stdexcept>

namespace nidplan::motion {

Kinematics::Kinematics(const RobotModel& robot, const Eigen::Isometry3d& base)
    : robot_(&robot), base_(base), q_(Eigen::VectorXd::Zero(robot.dof())) {
  poses_.resize(robot.linkCount());
  axes_.resize(robot.dof());
  origins_.resize(robot.dof());
  update(q_);
}

namespace {

// The rotation by `angle` about the unit `axis` (Rodrigues' formula), with the products in
// the order of Eigen's AngleAxis::toRotationMatrix, so that poses stay bit for bit those of
// the AngleAxis form, without its temporaries.
Eigen::Matrix3d rotation(const Eigen::Vector3d& axis, double angle) {
  const Eigen::Vector3d sin_axis = std::sin(angle) * axis;
  const double c = std::cos(angle);
  const Eigen::Vector3d cos1_axis = (1.0 - c) * axis;
  Eigen::Matrix3d R;
  double t = cos1_axis.x() * axis.y();
  R(0, 1) = t - sin_axis.z();
  R(1, 0) = t + sin_axis.z();
  t = cos1_axis.x() * axis.z();
  R(0, 2) = t + sin_axis.y();
  R(2, 0) = t - sin_axis.y();
  t = cos1_axis.y() * axis.z();
  R(1, 2) = t - sin_axis.x();
  R(2, 1) = t + sin_axis.x();
  R.diagonal() = (cos1_axis.cwiseProduct(axis)).array() + c;
  return R;
}

}  // namespace

void Kinematics::update(const Eigen::VectorXd& q) {
  if (q.size() != robot_->dof())
    throw std::invalid_argument("Kinematics::update: q has " + std::to_string(q.size()) +
                                " entries, the robot has " + std::to_string(robot_->dof()) +
                                " joints");
  q_ = q;
  const std::vector<Link>& links = robot_->links();
  for (std::size_t i = 0; i < links.size(); ++i) {
    const Link& l = links[i];
    if (l.parent_joint < 0) {
      poses_[i] = base_;
      continue;
    }
    const Joint& j = robot_->joint(l.parent_joint);
    // parent * origin * motion, as rotation and translation (Isometry's 4 x 4 product does
    // twice the work).
    const Eigen::Isometry3d& parent = poses_[l.parent_link];
    Eigen::Isometry3d& pose = poses_[i];
    const Eigen::Matrix3d frame = parent.linear() * j.origin.linear();
    pose.translation() = parent.translation() + parent.linear() * j.origin.translation();
    switch (j.type) {
      case JointType::Revolute:
      case JointType::Continuous:
        pose.linear() = frame * rotation(j.axis, q[j.dof_index]);
        break;
      case JointType::Prismatic:
        pose.linear() = frame;
        pose.translation() += frame * (j.axis * q[j.dof_index]);
        break;
      case JointType::Fixed:
        pose.linear() = frame;
        break;
    }
    if (j.type != JointType::Fixed) {
      // The child frame of a joint sits on its axis, and the axis is fixed in that frame.
      axes_[j.dof_index] = pose.linear() * j.axis;
      origins_[j.dof_index] = pose.translation();
    }
  }
}

Eigen::Vector3d Kinematics::pointPosition(int link, const Eigen::Vector3d& local_point) const {
  return poses_[link] * local_point;
}

Eigen::MatrixXd Kinematics::positionJacobian(int link, const Eigen::Vector3d& p) const {
  Eigen::MatrixXd J;
  positionJacobian(link, p, J);
  return J;
}

void Kinematics::positionJacobian(int link, const Eigen::Vector3d& p, Eigen::MatrixXd& J) const {
  J.setZero(3, robot_->dof());
  for (int k : robot_->ancestorDofs(link)) {
    if (robot_->dofJoint(k).type == JointType::Prismatic)
      J.col(k) = axes_[k];
    else
      J.col(k) = axes_[k].cross(p - origins_[k]);
  }
}

void Kinematics::addDirectionalJacobian(int link, const Eigen::Vector3d& p,
                                        const Eigen::Vector3d& u, double scale,
                                        JacobianRow row) const {
  for (int k : robot_->ancestorDofs(link)) {
    // u . J_p's column, formed as positionJacobian forms it (the same rounding)
    if (robot_->dofJoint(k).type == JointType::Prismatic)
      row[k] += scale * u.dot(axes_[k]);
    else
      row[k] += scale * u.dot(axes_[k].cross(p - origins_[k]));
  }
}

Eigen::MatrixXd Kinematics::angularJacobian(int link) const {
  Eigen::MatrixXd J = Eigen::MatrixXd::Zero(3, robot_->dof());
  for (int k : robot_->ancestorDofs(link))
    if (robot_->dofJoint(k).type != JointType::Prismatic)
      J.col(k) = axes_[k];
  return J;
}

void Kinematics::addAngularJacobian(int link, const Eigen::Vector3d& u, double scale,
                                    JacobianRow row) const {
  for (int k : robot_->ancestorDofs(link))
    if (robot_->dofJoint(k).type != JointType::Prismatic)
      row[k] += scale * u.dot(axes_[k]);
}

}  // namespace nidplan::motion
