#include "nidplan/motion/kinematic_world.h"

#include <cmath>
#include <stdexcept>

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
      collisions().ignoreCurrentContacts(o.name);  // at the start: the FCL bodies follow first
}

void KinematicWorld::setConfiguration(const Eigen::VectorXd& q) {
  kinematics_.update(q);
  collisions_stale_ = true;
}

const CollisionWorld& KinematicWorld::collisions() const {
  if (collisions_stale_) {
    collisions_->update(kinematics_);
    collisions_stale_ = false;
  }
  return *collisions_;
}

CollisionWorld& KinematicWorld::collisions() {
  static_cast<const KinematicWorld&>(*this).collisions();
  return *collisions_;
}

void KinematicWorld::setProximitySpheres(double error) {
  if (!(error >= 0.0) || !std::isfinite(error))
    throw std::invalid_argument("proximity spheres: the error must be finite and not negative");
  sphere_error_ = error;
  if (error > 0.0 && (!spheres_ || spheres_->error() != error))
    spheres_ = std::make_unique<SphereProximity>(*collisions_, error);
}

void KinematicWorld::closePairs(double margin,
                                std::vector<std::pair<BodyPair, Proximity>>& close) const {
  if (sphere_error_ > 0.0)
    spheres_->closePairs(kinematics_, margin, close);
  else
    close = collisions().closePairs(margin);
}

const SceneObject& KinematicWorld::object(const std::string& name) const {
  for (const SceneObject& o : objects_)
    if (o.name == name)
      return o;
  throw util::InputError("the scene has no object '" + name + "'");
}

}  // namespace nidplan::motion
