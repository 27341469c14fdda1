#include "nidplan/motion/kinematic_world.h"

#include "nidplan/util/error.h"

namespace nidplan::motion {

KinematicWorld::KinematicWorld(std::shared_ptr<const RobotModel> robot,
                               const Eigen::Isometry3d& base, std::vector<SceneObject> objects)
    : robot_(std::move(robot)),
      objects_(std::move(objects)),
      kinematics_(*robot_, base),
      collisions_(std::make_unique<CollisionWorld>(*robot_, objects_)) {
  collisions_->update(kinematics_);
}

KinematicWorld::KinematicWorld(const Scene& scene)
    : KinematicWorld(scene.robot, scene.robot_base, scene.objects) {
  setConfiguration(scene.start);
  // the hand holds a held object by touching it
  for (const SceneObject& o : scene.objects)
    if (o.role == ObjectRole::Held)
      collisions_->ignoreCurrentContacts(o.name);
}

void KinematicWorld::setConfiguration(const Eigen::VectorXd& q) {
  kinematics_.update(q);
  collisions_->update(kinematics_);
}

const SceneObject& KinematicWorld::object(const std::string& name) const {
  for (const SceneObject& o : objects_)
    if (o.name == name)
      return o;
  throw util::InputError("the scene has no object '" + name + "'");
}

}  // namespace nidplan::motion
