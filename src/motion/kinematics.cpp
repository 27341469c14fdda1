#include "nidplan/motion/kinematics.h"

#include <stdexcept>

namespace nidplan::motion {

Kinematics::Kinematics(const RobotModel& robot, const Eigen::Isometry3d& base)
    : robot_(&robot), base_(base), q_(Eigen::VectorXd::Zero(robot.dof())) {
  poses_.resize(robot.linkCount());
  update(q_);
}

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
    Eigen::Isometry3d motion = Eigen::Isometry3d::Identity();
    switch (j.type) {
      case JointType::Revolute:
      case JointType::Continuous:
        motion.linear() = Eigen::AngleAxisd(q[j.dof_index], j.axis).toRotationMatrix();
        break;
      case JointType::Prismatic:
        motion.translation() = j.axis * q[j.dof_index];
        break;
      case JointType::Fixed:
        break;
    }
    poses_[i] = poses_[l.parent_link] * j.origin * motion;
  }
}

Eigen::Vector3d Kinematics::pointPosition(int link, const Eigen::Vector3d& local_point) const {
  return poses_[link] * local_point;
}

Eigen::MatrixXd Kinematics::positionJacobian(int link, const Eigen::Vector3d& p) const {
  Eigen::MatrixXd J = Eigen::MatrixXd::Zero(3, robot_->dof());
  for (int k : robot_->ancestorDofs(link)) {
    const Joint& j = robot_->dofJoint(k);
    // The child frame of a joint sits on its axis, and the axis is fixed in that frame.
    const Eigen::Isometry3d& frame = poses_[j.child_link];
    const Eigen::Vector3d axis = frame.linear() * j.axis;
    if (j.type == JointType::Prismatic)
      J.col(k) = axis;
    else
      J.col(k) = axis.cross(p - frame.translation());
  }
  return J;
}

Eigen::MatrixXd Kinematics::angularJacobian(int link) const {
  Eigen::MatrixXd J = Eigen::MatrixXd::Zero(3, robot_->dof());
  for (int k : robot_->ancestorDofs(link)) {
    const Joint& j = robot_->dofJoint(k);
    if (j.type != JointType::Prismatic)
      J.col(k) = poses_[j.child_link].linear() * j.axis;
  }
  return J;
}

}  // namespace nidplan::motion
