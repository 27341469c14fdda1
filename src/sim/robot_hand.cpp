#include "nidplan/sim/robot_hand.h"

#include <algorithm>
#include <cmath>

#include "nidplan/motion/kinematics.h"
#include "nidplan/util/error.h"

namespace nidplan::sim {
namespace {

bool hasJoints(const motion::RobotModel& robot, const std::vector<FingerSpec>& fingers) {
  const std::vector<std::string> names = robot.dofNames();
  for (const FingerSpec& f : fingers)
    for (const std::string& j : f.joints)
      if (std::find(names.begin(), names.end(), j) == names.end())
        return false;
  return true;
}

// Whether `link` is `root` or hangs from it through fixed joints only.
bool fixedTo(const motion::RobotModel& robot, int link, int root) {
  while (link != root) {
    const int j = robot.link(link).parent_joint;
    if (j < 0 || robot.joint(j).type != motion::JointType::Fixed)
      return false;
    link = robot.link(link).parent_link;
  }
  return true;
}

// Whether `link` lies in the subtree of `top` (top included).
bool below(const motion::RobotModel& robot, int link, int top) {
  for (; link >= 0; link = robot.link(link).parent_link)
    if (link == top)
      return true;
  return false;
}

// The mean distance of the links' origins from the pivot's at q.
double spread(motion::Kinematics& kin, const Eigen::VectorXd& q, const std::vector<int>& links,
              int pivot) {
  kin.update(q);
  double d = 0.0;
  for (int l : links)
    d += (kin.linkPose(l).translation() - kin.linkPose(pivot).translation()).norm();
  return d / static_cast<double>(links.size());
}

}  // namespace

std::vector<FingerSpec> robotFingers(const motion::RobotModel& robot, const std::string& hand_link,
                                     const std::string& pivot_link) {
  if (hasJoints(robot, sdhFingers()))
    return sdhFingers();
  const int hand = robot.linkIndex(hand_link), pivot = robot.linkIndex(pivot_link);
  // the middle of each joint's range, where the closing direction is read
  Eigen::VectorXd mid(robot.dof());
  for (int i = 0; i < robot.dof(); ++i) {
    const motion::Joint& j = robot.dofJoint(i);
    mid[i] = std::isfinite(j.lower) && std::isfinite(j.upper) ? 0.5 * (j.lower + j.upper) : 0.0;
  }
  motion::Kinematics kin(robot);
  std::vector<FingerSpec> fingers;
  for (const motion::Joint& start : robot.joints()) {
    if (start.dof_index < 0 || !fixedTo(robot, start.parent_link, hand))
      continue;
    FingerSpec f;
    std::vector<int> links, dofs;
    for (int l = 0; l < robot.linkCount(); ++l) {
      if (!below(robot, l, start.child_link))
        continue;
      if (!robot.link(l).shapes.empty()) {
        f.links.push_back(robot.link(l).name);
        links.push_back(l);
      }
      const int j = robot.link(l).parent_joint;
      if (robot.joint(j).dof_index >= 0) {
        f.joints.push_back(robot.joint(j).name);
        dofs.push_back(robot.joint(j).dof_index);
      }
    }
    if (links.empty())
      continue;
    const double base = spread(kin, mid, links, pivot);
    for (int dof : dofs) {
      Eigen::VectorXd q = mid;
      q[dof] += 1e-4;
      f.rates.push_back(spread(kin, q, links, pivot) > base ? -1.0 : 1.0);
    }
    fingers.push_back(f);
  }
  if (fingers.empty())
    throw util::InputError(util::SourceLocation{robot.fileName(), 0, 0},
                           "robot '" + robot.name() +
                               "': no moving joint with shaped links below "
                               "its hand link '" +
                               hand_link + "' (its fingers)");
  return fingers;
}

std::map<std::string, double> openedFingers(const motion::RobotModel& robot,
                                            const Eigen::VectorXd& q, double slide, double turn) {
  std::map<std::string, double> posture;
  for (const FingerSpec& f : robotFingers(robot))
    for (std::size_t k = 0; k < f.joints.size(); ++k) {
      const int i = robot.dofIndex(f.joints[k]);
      const motion::Joint& j = robot.dofJoint(i);
      const double by = j.type == motion::JointType::Prismatic ? slide : turn;
      posture[f.joints[k]] = std::clamp(q[i] - f.rates[k] * by, j.lower, j.upper);
    }
  return posture;
}

}  // namespace nidplan::sim
