#pragma once
// Hand-built scenes for the sim tests: the lwr_sdh arm with objects put where a test needs them.

#include <Eigen/Geometry>
#include <string>

#include "nidplan/motion/kinematics.h"
#include "nidplan/motion/scene.h"

namespace nidplan::sim::testing {

inline motion::Scene robotOnlyScene() {
  return motion::Scene::fromFile(NIDPLAN_TEST_DATA "/sim/robot_only.yaml");
}

inline motion::SceneObject cylinder(const std::string& name, const Eigen::Isometry3d& pose,
                                    double radius = 0.03, double height = 0.15) {
  motion::SceneObject o;
  o.name = name;
  o.role = motion::ObjectRole::Obstacle;
  o.shape.kind = motion::CollisionShape::Kind::Cylinder;
  o.shape.size = Eigen::Vector3d(radius, height, 0.0);
  o.shape.origin = pose;
  return o;
}

/// A standing cylinder with its centre at `centre`.
inline motion::SceneObject standingCylinder(const std::string& name, const Eigen::Vector3d& centre,
                                            double radius = 0.03, double height = 0.15) {
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.translation() = centre;
  return cylinder(name, pose, radius, height);
}

/// A static table 0.05 m thick whose top is at height `top`, centred at (x, y).
inline motion::SceneObject table(double top, double x = 0.75, double y = 0.0) {
  motion::SceneObject o;
  o.name = "table";
  o.role = motion::ObjectRole::Support;
  o.shape.kind = motion::CollisionShape::Kind::Box;
  o.shape.size = Eigen::Vector3d(0.6, 0.9, 0.05);
  o.shape.origin = Eigen::Isometry3d::Identity();
  o.shape.origin.translation() = Eigen::Vector3d(x, y, top - 0.025);
  return o;
}

/// The world pose of a link of the scene's robot at q.
inline Eigen::Isometry3d linkPoseAt(const motion::Scene& scene, const Eigen::VectorXd& q,
                                    const std::string& link) {
  motion::Kinematics kin(*scene.robot, scene.robot_base);
  kin.update(q);
  return kin.linkPose(scene.robot->linkIndex(link));
}

/// The open hand of primitives/grasp_cylinder.yaml: knuckle 0, fingers 1 and 2 at proximal
/// -0.5 and distal 0.5 (the distal links parallel to the palm axis), the thumb at -0.3 / 0.3.
inline void openHand(const motion::RobotModel& r, Eigen::VectorXd& q) {
  q[r.dofIndex("knuckle")] = 0.0;
  for (const char* f : {"finger1", "finger2", "finger3"}) {
    const double open = std::string(f) == "finger3" ? 0.3 : 0.5;
    q[r.dofIndex(std::string(f) + "_proximal_joint")] = -open;
    q[r.dofIndex(std::string(f) + "_distal_joint")] = open;
  }
}

/// The cylinder where grasp_cylinder.yaml puts it in the hand at q: its centre at the grasp
/// point, 2 cm beyond grasp_center along the palm axis, its axis along the palm's y axis.
inline motion::SceneObject cylinderInHand(const motion::Scene& scene, const Eigen::VectorXd& q,
                                          const std::string& name = "a", double radius = 0.03,
                                          double height = 0.15) {
  const Eigen::Isometry3d centre = linkPoseAt(scene, q, "grasp_center");
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.translation() = centre * Eigen::Vector3d(0.0, 0.0, 0.02);
  // the cylinder's z along the palm's y; its x along the palm's z
  pose.linear().col(2) = centre.linear().col(1);
  pose.linear().col(0) = centre.linear().col(2);
  pose.linear().col(1) = centre.linear().col(0);
  return cylinder(name, pose, radius, height);
}

/// The arm reaching forward and down (a2 = a4 = 1, a6, a7 as given), the hand open as
/// grasp_cylinder.yaml opens it, and a cylinder of the scenarios' size (radius 0.03 m, 0.15 m)
/// at the grasp point: what a grasp trajectory leaves before the fingers close. No table.
inline motion::Scene openHandAroundCylinder(double a6 = 0.0, double a7 = 0.0) {
  motion::Scene scene = robotOnlyScene();
  const motion::RobotModel& r = *scene.robot;
  Eigen::VectorXd q = Eigen::VectorXd::Zero(r.dof());
  q[r.dofIndex("a2")] = 1.0;
  q[r.dofIndex("a4")] = 1.0;
  q[r.dofIndex("a6")] = a6;
  q[r.dofIndex("a7")] = a7;
  openHand(r, q);
  scene.start = q;
  scene.objects.push_back(cylinderInHand(scene, q));
  return scene;
}

}  // namespace nidplan::sim::testing
