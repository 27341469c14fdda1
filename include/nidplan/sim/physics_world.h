#pragma once
// A Bullet world built from a motion::Scene: the robot's links as kinematic bodies (their URDF
// collision primitives, posed by motion's forward kinematics), the scene objects as dynamic
// rigid bodies with mass and friction, support objects (the table) static, gravity, and a
// fixed step of 10 ms (thesis 4.3.1). Bullet stays behind this interface.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <memory>
#include <string>
#include <vector>

#include "nidplan/motion/kinematics.h"
#include "nidplan/motion/robot_model.h"
#include "nidplan/motion/scene.h"

namespace nidplan::sim {

/// Raised with every change to the physics that changes what a trial observes; tuning and
/// evaluation checkpoints name it, so that a run is not resumed across such a change.
/// 2: objects as polyhedra with whole-face contacts (PhysicsSettings::polyhedral_object_contacts).
/// Version 3, made for speed, is selected by settings (sim::physicsVersion3 in primitive_trial.h)
/// and named by physicsVersion() there; version 2 stays the default.
constexpr int kPhysicsVersion = 2;

struct PhysicsSettings {
  double time_step = 0.01;  // s; thesis 4.3.1: one simulator step is about 10 ms
  Eigen::Vector3d gravity = Eigen::Vector3d(0.0, 0.0, -9.81);
  double object_density = 500.0;  // kg/m^3: a 3 cm x 15 cm cylinder weighs about 0.2 kg
  double object_friction = 0.8;
  double robot_friction = 1.0;
  double table_friction = 0.8;
  double restitution = 0.0;
  int solver_iterations = 20;
  int substeps = 1;  // Bullet steps per step of time_step: finer contact resolution
  // Isotropic friction at each contact (see build()); the grasp test's free space turns it on.
  bool two_friction_directions = false;
  // Soft robot contacts (N/m, N s/m); 0: rigid. The grasp test uses soft fingertips.
  double robot_contact_stiffness = 0.0;
  double robot_contact_damping = 0.0;
  // Objects as convex polyhedra with whole-face contacts (a cylinder a 16-sided prism): a
  // cylinder stands on a small box. false: Bullet's own cylinders, which tip off it.
  bool polyhedral_object_contacts = true;
  // Physics version 3 (physicsVersion3()): an object's polyhedron standing within a box's top
  // face (the table's, a box object's) touches it at its face's vertices near the face's
  // plane, found without the separating axis test: the polygon version 2 finds
  // (src/sim/support_contact.h). Needs polyhedral_object_contacts.
  bool plane_support_contacts = false;
};

/// A link of the robot touching (or penetrating) a dynamic object, at one moment.
struct LinkObjectContact {
  int link = -1;                                     // index into the robot's links
  int object = -1;                                   // index into the world's objects
  double depth = 0.0;                                // penetration, >= 0 (0 when just touching)
  double impulse = 0.0;                              // the normal impulse of the last step (N s)
  Eigen::Vector3d point = Eigen::Vector3d::Zero();   // on the object, world
  Eigen::Vector3d normal = Eigen::Vector3d::Zero();  // the push on the object, world, unit
};

class PhysicsWorld {
 public:
  /// The scene's robot at its start configuration and all its objects; objects with role
  /// Support are static.
  explicit PhysicsWorld(const motion::Scene& scene, const PhysicsSettings& settings = {});
  /// A world of `robot` placed at `base` with the given objects; only the links listed in
  /// `links` get bodies (empty: all links). The robot starts at q = 0, clamped to the limits.
  PhysicsWorld(std::shared_ptr<const motion::RobotModel> robot, const Eigen::Isometry3d& base,
               const std::vector<motion::SceneObject>& objects,
               const PhysicsSettings& settings = {}, const std::vector<int>& links = {});
  ~PhysicsWorld();
  PhysicsWorld(const PhysicsWorld&) = delete;
  PhysicsWorld& operator=(const PhysicsWorld&) = delete;

  const PhysicsSettings& settings() const { return settings_; }
  const motion::RobotModel& robot() const { return *robot_; }
  std::shared_ptr<const motion::RobotModel> robotPointer() const { return robot_; }
  const std::vector<int>& bodyLinks() const { return body_links_; }

  /// Moves the kinematic link bodies to q (size dof, finite; util::InputError otherwise). The
  /// next step sees the motion as link velocities, so objects are pushed, not teleported.
  void setConfiguration(const Eigen::VectorXd& q);
  /// Places the robot at q with zero link velocity (a jump, e.g. before a trajectory starts).
  void resetConfiguration(const Eigen::VectorXd& q);
  /// Moves the robot's base (the whole robot rigidly), seen as velocity like setConfiguration.
  void setBase(const Eigen::Isometry3d& base);
  const Eigen::VectorXd& configuration() const { return kinematics_.q(); }
  const Eigen::Isometry3d& base() const { return base_; }
  /// World pose of a link at the current configuration and base.
  Eigen::Isometry3d linkPose(int link) const;

  /// Advances the world by `steps` fixed steps (0 <= steps <= 10^7).
  void step(int steps = 1);
  long stepCount() const { return step_count_; }

  int objectCount() const { return static_cast<int>(objects_.size()); }
  /// The object as built (its shape and start pose); `pose()` there is not updated, its
  /// held_by and held_offset are (hold()).
  const motion::SceneObject& object(int i) const { return objects_[i]; }
  /// util::InputError if there is no such object.
  int objectIndex(const std::string& name) const;
  bool isStatic(int object) const;
  /// A held object (scene role held) moves with its link, as kinematic as the link, and does
  /// not collide with the robot, until it is released.
  bool isHeld(int object) const;
  /// Lets go of a held object: from the next step on it is a dynamic body with its mass, at
  /// rest, colliding with everything. util::InputError if it is not held.
  void release(int object);
  /// Takes hold of a dynamic object (a grasp that held): from now on it moves with `link` at
  /// its present pose relative to it, as a held object of the scene does. util::InputError
  /// for a static or already held object, or an unknown link.
  void hold(int object, int link);
  double objectMass(int object) const;
  Eigen::Isometry3d objectPose(int object) const;
  Eigen::Vector3d objectLinearVelocity(int object) const;
  Eigen::Vector3d objectAngularVelocity(int object) const;  // rad/s, world axes
  /// Puts an object at `pose`, at rest.
  void setObjectPose(int object, const Eigen::Isometry3d& pose);

  /// The link-object pairs closer than `max_distance` (0: touching or penetrating) after the
  /// last step, one entry per contact point. Call refreshContacts() first if bodies were
  /// moved without stepping.
  std::vector<LinkObjectContact> linkObjectContacts(double max_distance = 0.0) const;
  /// Runs collision detection without stepping (the contacts of the current poses).
  void refreshContacts();
  /// The smallest signed distance between a link's shapes and an object (negative: depth),
  /// capped at `cap` when farther apart: an exact query for the current poses.
  double linkObjectDistance(int link, int object, double cap = 0.05) const;

 private:
  struct Bullet;
  void build(const std::vector<motion::SceneObject>& objects, const std::vector<int>& links);
  void moveLinks(bool with_velocity);
  void moveHeldObjects(bool with_velocity);

  PhysicsSettings settings_;
  std::shared_ptr<const motion::RobotModel> robot_;
  Eigen::Isometry3d base_ = Eigen::Isometry3d::Identity();
  motion::Kinematics kinematics_;  // with an identity base; base_ is applied on top
  std::vector<motion::SceneObject> objects_;
  std::vector<int> body_links_;  // links that have a body
  long step_count_ = 0;
  std::unique_ptr<Bullet> bullet_;
};

}  // namespace nidplan::sim
