#pragma once
// The robot's kinematics and its collision world at one configuration: what task maps read.

#include <Eigen/Core>
#include <memory>
#include <vector>

#include "nidplan/motion/collision_world.h"
#include "nidplan/motion/kinematics.h"
#include "nidplan/motion/robot_model.h"
#include "nidplan/motion/scene.h"

namespace nidplan::motion {

class KinematicWorld {
 public:
  /// Keeps `robot` alive; the objects are copied.
  KinematicWorld(std::shared_ptr<const RobotModel> robot, const Eigen::Isometry3d& base,
                 std::vector<SceneObject> objects);
  /// The robot, base and objects of a scenario, at its start configuration.
  explicit KinematicWorld(const Scene& scene);

  /// Forward kinematics and collision bodies at q.
  void setConfiguration(const Eigen::VectorXd& q);
  const Eigen::VectorXd& configuration() const { return kinematics_.q(); }

  const RobotModel& robot() const { return *robot_; }
  const Kinematics& kinematics() const { return kinematics_; }
  const CollisionWorld& collisions() const { return *collisions_; }
  CollisionWorld& collisions() { return *collisions_; }
  const std::vector<SceneObject>& objects() const { return objects_; }
  /// util::InputError if there is no such object.
  const SceneObject& object(const std::string& name) const;

 private:
  std::shared_ptr<const RobotModel> robot_;
  std::vector<SceneObject> objects_;
  Kinematics kinematics_;
  std::unique_ptr<CollisionWorld> collisions_;
};

}  // namespace nidplan::motion
