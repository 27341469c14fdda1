#pragma once
// The robot's kinematics and its collision world at one configuration: what task maps read.

#include <Eigen/Core>
#include <memory>
#include <vector>

#include "nidplan/motion/collision_world.h"
#include "nidplan/motion/kinematics.h"
#include "nidplan/motion/robot_model.h"
#include "nidplan/motion/scene.h"
#include "nidplan/motion/sphere_proximity.h"

namespace nidplan::motion {

class KinematicWorld {
 public:
  /// Keeps `robot` alive; the objects are copied.
  KinematicWorld(std::shared_ptr<const RobotModel> robot, const Eigen::Isometry3d& base,
                 std::vector<SceneObject> objects);
  /// The robot, base and objects of a scenario, at its start configuration.
  explicit KinematicWorld(const Scene& scene);

  /// Forward kinematics at q; the FCL bodies follow when collisions() is next asked for.
  void setConfiguration(const Eigen::VectorXd& q);
  const Eigen::VectorXd& configuration() const { return kinematics_.q(); }

  const RobotModel& robot() const { return *robot_; }
  const Kinematics& kinematics() const { return kinematics_; }
  /// The exact collision world, its link bodies at the current configuration.
  const CollisionWorld& collisions() const;
  CollisionWorld& collisions();
  /// Collision body i (its link or object and shape), without moving the FCL bodies.
  const Body& body(int i) const { return collisions_->body(i); }

  /// The geometry the proximity cost reads (closePairs): 0 for the exact shapes through FCL;
  /// a positive error for the links covered by spheres that stick out at most that far (m),
  /// with closed-form distances (SphereProximity). The exact world serves everything else.
  void setProximitySpheres(double error);
  double proximitySpheres() const { return sphere_error_; }
  /// The pairs closer than `margin` in that geometry, into `close`.
  void closePairs(double margin, std::vector<std::pair<BodyPair, Proximity>>& close) const;
  const std::vector<SceneObject>& objects() const { return objects_; }
  /// util::InputError if there is no such object.
  const SceneObject& object(const std::string& name) const;

 private:
  std::shared_ptr<const RobotModel> robot_;
  std::vector<SceneObject> objects_;
  Kinematics kinematics_;
  std::unique_ptr<CollisionWorld> collisions_;
  mutable bool collisions_stale_ = false;  // the link bodies are not yet at the configuration
  double sphere_error_ = 0.0;
  std::unique_ptr<SphereProximity> spheres_;  // made for the first positive error
};

}  // namespace nidplan::motion
