#include "nidplan/sim/physics_world.h"

#include <btBulletDynamicsCommon.h>

#include <algorithm>
#include <cmath>

#include "nidplan/util/error.h"
#include "support_contact.h"

namespace nidplan::sim {
namespace {

// Bullet's user index tells a link body from an object body; user index 2 is the number.
constexpr int kLinkBody = 1;
constexpr int kObjectBody = 2;
constexpr double kPi = 3.14159265358979323846;

btVector3 toBt(const Eigen::Vector3d& v) {
  return btVector3(static_cast<btScalar>(v.x()), static_cast<btScalar>(v.y()),
                   static_cast<btScalar>(v.z()));
}

Eigen::Vector3d fromBt(const btVector3& v) {
  return Eigen::Vector3d(v.x(), v.y(), v.z());
}

btTransform toBt(const Eigen::Isometry3d& t) {
  const Eigen::Quaterniond q(t.linear());
  return btTransform(btQuaternion(static_cast<btScalar>(q.x()), static_cast<btScalar>(q.y()),
                                  static_cast<btScalar>(q.z()), static_cast<btScalar>(q.w())),
                     toBt(Eigen::Vector3d(t.translation())));
}

Eigen::Isometry3d fromBt(const btTransform& t) {
  const btQuaternion q = t.getRotation();
  Eigen::Isometry3d out = Eigen::Isometry3d::Identity();
  out.linear() = Eigen::Quaterniond(q.w(), q.x(), q.y(), q.z()).normalized().toRotationMatrix();
  out.translation() = fromBt(t.getOrigin());
  return out;
}

// A mesh link as Bullet's convex hull of its hull's vertices. GJK meets a hull shape grown by
// its margin (Bullet's default, 4 cm, would hold objects off the fingers): 0.5 mm here.
constexpr double kLinkHullMargin = 0.0005;  // m

std::unique_ptr<btCollisionShape> makeHullShape(const motion::ConvexHull& hull) {
  auto shape = std::make_unique<btConvexHullShape>();
  shape->setMargin(static_cast<btScalar>(kLinkHullMargin));  // before the bounding box
  for (const Eigen::Vector3d& v : hull.mesh.vertices)
    shape->addPoint(toBt(v), false);
  shape->recalcLocalAabb();
  return shape;
}

std::unique_ptr<btCollisionShape> makeShape(const motion::CollisionShape& s) {
  using Kind = motion::CollisionShape::Kind;
  switch (s.kind) {
    case Kind::Box:
      return std::make_unique<btBoxShape>(toBt(Eigen::Vector3d(s.size * 0.5)));
    case Kind::Cylinder:  // URDF and scene cylinders stand along their local z
      return std::make_unique<btCylinderShapeZ>(btVector3(static_cast<btScalar>(s.size[0]),
                                                          static_cast<btScalar>(s.size[0]),
                                                          static_cast<btScalar>(s.size[1] * 0.5)));
    case Kind::Sphere:
      return std::make_unique<btSphereShape>(static_cast<btScalar>(s.size[0]));
    case Kind::Mesh:
      return makeHullShape(s.mesh->hull);
  }
  throw util::InputError("unknown collision shape kind");
}

// An object's shape for contacts with faces. GJK gives one contact point a step; a flat face
// resting on a box gets its points one at a time as it rocks, and a cylinder let go on a small
// box balances on a single point near the middle of its base, tips and walks off
// (bench/bullet_cylinder_on_box). Between two shapes with Bullet's polyhedral features the
// contact is the clipped polygon of the touching faces (btPolyhedralContactClipping), found at
// once; the separating axis test picks the faces. So a cylinder is a prism and a box gets the
// features. 16 sides: with 24 or more a cylinder dropped flat lands on a lopsided four of the
// manifold's points and tips by 0.1 rad or more; with 12 to 20 it lands flat (the same
// bench, dropped 5 cm).
constexpr int kCylinderSides = 16;
// Bullet clips faces on the hull's points alone but gives GJK (against the links) the points
// grown by the margin: the points lie half the margin inside the outline, so either sees the
// prism within 0.25 mm of it. (Bullet's initializePolyhedralFeatures(1), which would move the
// faces out by the margin, builds polyhedra that crash its clipping.)
constexpr double kHullMargin = 0.0005;  // m

std::unique_ptr<btCollisionShape> makeObjectShape(const motion::CollisionShape& s,
                                                  bool polyhedral) {
  using Kind = motion::CollisionShape::Kind;
  if (!polyhedral || s.kind == Kind::Sphere)
    return makeShape(s);
  if (s.kind == Kind::Box) {
    auto box = std::make_unique<btBoxShape>(toBt(Eigen::Vector3d(s.size * 0.5)));
    box->initializePolyhedralFeatures();  // a box's vertices include its margin
    return box;
  }
  // the polygon with the circle's area: its corners 1.3% outside the circle, its sides 0.6%
  // inside
  const double n = kCylinderSides;
  const double corner = s.size[0] * std::sqrt(2.0 * kPi / (n * std::sin(2.0 * kPi / n)));
  const double m = std::min(kHullMargin, 0.25 * std::min(s.size[0], 0.5 * s.size[1]));
  const double r = corner - 0.5 * m, h = 0.5 * s.size[1] - 0.5 * m;
  auto hull = std::make_unique<btConvexHullShape>();
  hull->setMargin(static_cast<btScalar>(m));  // before the bounding box, which includes it
  for (int k = 0; k < kCylinderSides; ++k) {
    const double a = 2.0 * kPi * k / n;
    for (double z : {-h, h})
      hull->addPoint(toBt(Eigen::Vector3d(r * std::cos(a), r * std::sin(a), z)), false);
  }
  hull->recalcLocalAabb();
  hull->initializePolyhedralFeatures();
  return hull;
}

double volume(const motion::CollisionShape& s) {
  using Kind = motion::CollisionShape::Kind;
  switch (s.kind) {
    case Kind::Box:
      return s.size[0] * s.size[1] * s.size[2];
    case Kind::Cylinder:
      return kPi * s.size[0] * s.size[0] * s.size[1];
    case Kind::Sphere:
      return 4.0 / 3.0 * kPi * s.size[0] * s.size[0] * s.size[0];
    case Kind::Mesh:
      return s.mesh->hull.mesh.volume();
  }
  return 0.0;
}

void checkSettings(const PhysicsSettings& s) {
  auto positive = [](double v) { return std::isfinite(v) && v > 0.0; };
  auto nonNegative = [](double v) { return std::isfinite(v) && v >= 0.0; };
  if (!positive(s.time_step) || s.time_step > 1.0)
    throw util::InputError("physics time step must be in (0, 1] s");
  if (!s.gravity.allFinite())
    throw util::InputError("gravity must be finite");
  if (!positive(s.object_density))
    throw util::InputError("object density must be positive");
  if (!nonNegative(s.object_friction) || !nonNegative(s.robot_friction) ||
      !nonNegative(s.table_friction) || !nonNegative(s.restitution))
    throw util::InputError("friction and restitution must be non-negative");
  if (s.solver_iterations < 1 || s.solver_iterations > 1000)
    throw util::InputError("solver iterations must be in 1..1000");
  if (s.substeps < 1 || s.substeps > 100)
    throw util::InputError("substeps must be in 1..100");
  if (!nonNegative(s.robot_contact_stiffness) || !nonNegative(s.robot_contact_damping))
    throw util::InputError("contact stiffness and damping must be non-negative");
}

struct DistanceCallback : btCollisionWorld::ContactResultCallback {
  double distance;
  explicit DistanceCallback(double cap) : distance(cap) {
    m_closestDistanceThreshold = static_cast<btScalar>(cap);
  }
  btScalar addSingleResult(btManifoldPoint& cp, const btCollisionObjectWrapper*, int, int,
                           const btCollisionObjectWrapper*, int, int) override {
    distance = std::min(distance, static_cast<double>(cp.getDistance()));
    return 0;
  }
};

/// Bullet's default pools hold 4096 contact manifolds and collision algorithms, allocated and
/// cleared with every world: most of the cost of a short-lived world such as the grasp test's.
/// A few dozen bodies need far fewer (Bullet allocates beyond the pools if it has to).
btDefaultCollisionConstructionInfo smallPools() {
  btDefaultCollisionConstructionInfo info;
  info.m_defaultMaxPersistentManifoldPoolSize = 256;
  info.m_defaultMaxCollisionAlgorithmPoolSize = 256;
  return info;
}

}  // namespace

struct PhysicsWorld::Bullet {
  btDefaultCollisionConfiguration configuration{smallPools()};
  btCollisionDispatcher dispatcher{&configuration};
  btDbvtBroadphase broadphase;
  btSequentialImpulseConstraintSolver solver;
  btDiscreteDynamicsWorld world{&dispatcher, &broadphase, &solver, &configuration};
  std::unique_ptr<SupportContacts> support_contacts;  // PhysicsSettings::plane_support_contacts

  std::vector<std::unique_ptr<btCollisionShape>> shapes;  // children before compounds
  std::vector<std::unique_ptr<btDefaultMotionState>> motion_states;
  std::vector<std::unique_ptr<btRigidBody>> link_bodies;  // by robot link; null: no shapes
  std::vector<std::unique_ptr<btRigidBody>> object_bodies;
  std::vector<double> object_masses;
  std::vector<btVector3> object_inertias;  // of the dynamic body, for a held one when released
  std::vector<bool> held;                  // kinematic, attached to its link

  ~Bullet() {
    // The world still refers to its bodies until they are removed.
    for (auto& b : link_bodies)
      if (b)
        world.removeRigidBody(b.get());
    for (auto& b : object_bodies)
      world.removeRigidBody(b.get());
  }
};

PhysicsWorld::PhysicsWorld(const motion::Scene& scene, const PhysicsSettings& settings)
    : PhysicsWorld(scene.robot, scene.robot_base, scene.objects, settings) {
  resetConfiguration(scene.start);
}

PhysicsWorld::PhysicsWorld(std::shared_ptr<const motion::RobotModel> robot,
                           const Eigen::Isometry3d& base,
                           const std::vector<motion::SceneObject>& objects,
                           const PhysicsSettings& settings, const std::vector<int>& links)
    : settings_(settings),
      robot_(robot ? std::move(robot)
                   : throw util::InputError("a physics world needs a robot model")),
      base_(base),
      kinematics_(*robot_),
      objects_(objects) {
  checkSettings(settings_);
  build(objects, links);
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(robot_->dof());
  resetConfiguration(zero.cwiseMax(robot_->lowerLimits()).cwiseMin(robot_->upperLimits()));
}

PhysicsWorld::~PhysicsWorld() = default;

void PhysicsWorld::build(const std::vector<motion::SceneObject>& objects,
                         const std::vector<int>& links) {
  bullet_ = std::make_unique<Bullet>();
  Bullet& b = *bullet_;
  b.world.setGravity(toBt(settings_.gravity));
  b.world.getSolverInfo().m_numIterations = settings_.solver_iterations;
  // Without split impulse a squeezing finger's penetration becomes a normal impulse, so
  // friction can hold a grasped object (with it, the push-out carries no friction).
  b.world.getSolverInfo().m_splitImpulse = 0;
  // the separating axis test for polyhedra with features (the objects, see makeObjectShape)
  b.world.getDispatchInfo().m_enableSatConvex = settings_.polyhedral_object_contacts;
  if (settings_.polyhedral_object_contacts && settings_.plane_support_contacts)
    b.support_contacts = std::make_unique<SupportContacts>(b.dispatcher, b.configuration);
  // Bullet's default friction acts along one direction per contact (that of the sliding
  // velocity), so a held object creeps sideways; two fixed directions per contact make the
  // friction cone isotropic, which a grasp needs to hold at one solver step per 10 ms.
  if (settings_.two_friction_directions)
    b.world.getSolverInfo().m_solverMode |= SOLVER_USE_2_FRICTION_DIRECTIONS |
                                            SOLVER_ENABLE_FRICTION_DIRECTION_CACHING |
                                            SOLVER_DISABLE_VELOCITY_DEPENDENT_FRICTION_DIRECTION;

  std::vector<bool> wanted(robot_->linkCount(), links.empty());
  for (int l : links) {
    if (l < 0 || l >= robot_->linkCount())
      throw util::InputError("link index " + std::to_string(l) + " out of range");
    wanted[l] = true;
  }
  b.link_bodies.resize(robot_->linkCount());
  for (int l = 0; l < robot_->linkCount(); ++l) {
    const motion::Link& link = robot_->link(l);
    if (!wanted[l] || link.shapes.empty())
      continue;
    auto compound = std::make_unique<btCompoundShape>();
    for (const motion::CollisionShape& s : link.shapes) {
      b.shapes.push_back(makeShape(s));
      compound->addChildShape(toBt(s.origin), b.shapes.back().get());
    }
    b.motion_states.push_back(std::make_unique<btDefaultMotionState>());
    btRigidBody::btRigidBodyConstructionInfo info(0, b.motion_states.back().get(), compound.get());
    info.m_friction = static_cast<btScalar>(settings_.robot_friction);
    info.m_restitution = static_cast<btScalar>(settings_.restitution);
    auto body = std::make_unique<btRigidBody>(info);
    b.shapes.push_back(std::move(compound));
    body->setCollisionFlags(body->getCollisionFlags() | btCollisionObject::CF_KINEMATIC_OBJECT);
    // Soft contacts for the robot's links (stiffness > 0): a finger pressing into an
    // object pushes with a force that grows with the depth, instead of pushing it out.
    if (settings_.robot_contact_stiffness > 0.0)
      body->setContactStiffnessAndDamping(static_cast<btScalar>(settings_.robot_contact_stiffness),
                                          static_cast<btScalar>(settings_.robot_contact_damping));
    body->setActivationState(DISABLE_DEACTIVATION);
    body->setUserIndex(kLinkBody);
    body->setUserIndex2(l);
    b.world.addRigidBody(body.get());
    b.link_bodies[l] = std::move(body);
    body_links_.push_back(l);
  }

  for (std::size_t i = 0; i < objects.size(); ++i) {
    const motion::SceneObject& o = objects[i];
    for (std::size_t j = 0; j < i; ++j)
      if (objects[j].name == o.name)
        throw util::InputError("two objects are named '" + o.name + "'");
    if (!o.shape.size.allFinite() || (o.shape.size.array() < 0.0).any() || volume(o.shape) <= 0)
      throw util::InputError("object '" + o.name + "' has a bad size");
    const bool fixed = o.role == motion::ObjectRole::Support;
    const bool held = o.role == motion::ObjectRole::Held;
    if (held && (o.held_by < 0 || o.held_by >= robot_->linkCount()))
      throw util::InputError("held object '" + o.name + "' names no link of the robot");
    const double mass = fixed ? 0.0 : settings_.object_density * volume(o.shape);
    b.shapes.push_back(makeObjectShape(o.shape, settings_.polyhedral_object_contacts));
    btCollisionShape* shape = b.shapes.back().get();
    // the inertia of Bullet's own shape of that outline (a hull's would be its bounding box's)
    btVector3 inertia(0, 0, 0);
    if (!fixed)
      makeShape(o.shape)->calculateLocalInertia(static_cast<btScalar>(mass), inertia);
    b.motion_states.push_back(std::make_unique<btDefaultMotionState>(toBt(o.pose())));
    // A held object is kinematic until released: it moves with its link, as the hand's grip
    // would carry it, and the hand's own links do not collide with it.
    btRigidBody::btRigidBodyConstructionInfo info(static_cast<btScalar>(held ? 0.0 : mass),
                                                  b.motion_states.back().get(), shape,
                                                  held ? btVector3(0, 0, 0) : inertia);
    info.m_friction =
        static_cast<btScalar>(fixed ? settings_.table_friction : settings_.object_friction);
    info.m_restitution = static_cast<btScalar>(settings_.restitution);
    auto body = std::make_unique<btRigidBody>(info);
    // Objects never sleep: a sleeping object would not notice a link pushing it.
    if (!fixed)
      body->setActivationState(DISABLE_DEACTIVATION);

    if (held) {
      body->setCollisionFlags(body->getCollisionFlags() | btCollisionObject::CF_KINEMATIC_OBJECT);
      body->setActivationState(DISABLE_DEACTIVATION);
      for (const auto& link : b.link_bodies)
        if (link)
          body->setIgnoreCollisionCheck(link.get(), true);
    }
    body->setUserIndex(kObjectBody);
    body->setUserIndex2(static_cast<int>(i));
    b.world.addRigidBody(body.get());
    b.object_bodies.push_back(std::move(body));
    b.object_masses.push_back(mass);
    b.object_inertias.push_back(inertia);
    b.held.push_back(held);
  }
}

namespace {

/// Puts a kinematic body at `t`. Bullet reads the motion state at the next step and derives
/// the body's velocity from the interpolation transform (the pose of the last step) to it;
/// without velocity the body jumps there at rest.
void placeKinematic(btRigidBody& body, const btTransform& t, bool with_velocity) {
  body.getMotionState()->setWorldTransform(t);
  body.setWorldTransform(t);
  if (!with_velocity) {
    body.setInterpolationWorldTransform(t);
    body.setLinearVelocity(btVector3(0, 0, 0));
    body.setAngularVelocity(btVector3(0, 0, 0));
  }
}

}  // namespace

void PhysicsWorld::moveLinks(bool with_velocity) {
  for (int l : body_links_)
    placeKinematic(*bullet_->link_bodies[l],
                   toBt(Eigen::Isometry3d(base_ * kinematics_.linkPose(l))), with_velocity);
}

void PhysicsWorld::moveHeldObjects(bool with_velocity) {
  for (std::size_t i = 0; i < objects_.size(); ++i)
    if (bullet_->held[i])
      placeKinematic(*bullet_->object_bodies[i],
                     toBt(Eigen::Isometry3d(base_ * kinematics_.linkPose(objects_[i].held_by) *
                                            objects_[i].held_offset)),
                     with_velocity);
}

bool PhysicsWorld::isHeld(int object) const {
  return bullet_->held.at(static_cast<std::size_t>(object));
}

void PhysicsWorld::release(int object) {
  if (!isHeld(object))
    throw util::InputError("object '" + objects_.at(object).name + "' is not held");
  Bullet& b = *bullet_;
  btRigidBody& body = *b.object_bodies[object];
  // Bullet takes a body's mass and flags when it is added: out, made dynamic, back in.
  b.world.removeRigidBody(&body);
  body.setCollisionFlags(body.getCollisionFlags() & ~btCollisionObject::CF_KINEMATIC_OBJECT);
  body.setMassProps(static_cast<btScalar>(b.object_masses[object]), b.object_inertias[object]);
  body.updateInertiaTensor();
  for (const auto& link : b.link_bodies)
    if (link)
      body.setIgnoreCollisionCheck(link.get(), false);
  body.setLinearVelocity(btVector3(0, 0, 0));
  body.setAngularVelocity(btVector3(0, 0, 0));
  body.clearForces();
  b.world.addRigidBody(&body);
  body.activate(true);
  b.held[object] = false;
}

void PhysicsWorld::hold(int object, int link) {
  if (object < 0 || object >= objectCount())
    throw util::InputError("no object " + std::to_string(object) + " to hold");
  if (link < 0 || link >= robot_->linkCount())
    throw util::InputError("the robot has no link " + std::to_string(link) + " to hold with");
  if (isHeld(object) || isStatic(object))
    throw util::InputError("object '" + objects_[object].name +
                           "' cannot be taken hold of: it is " +
                           (isHeld(object) ? "held already" : "static"));
  Bullet& b = *bullet_;
  btRigidBody& body = *b.object_bodies[object];
  objects_[object].held_by = link;
  objects_[object].held_offset =
      (base_ * kinematics_.linkPose(link)).inverse() * objectPose(object);
  // as release() in reverse: out, made kinematic and massless, back in
  b.world.removeRigidBody(&body);
  body.setCollisionFlags(body.getCollisionFlags() | btCollisionObject::CF_KINEMATIC_OBJECT);
  body.setMassProps(0, btVector3(0, 0, 0));
  body.updateInertiaTensor();
  body.setLinearVelocity(btVector3(0, 0, 0));
  body.setAngularVelocity(btVector3(0, 0, 0));
  body.clearForces();
  for (const auto& l : b.link_bodies)
    if (l)
      body.setIgnoreCollisionCheck(l.get(), true);
  b.world.addRigidBody(&body);
  b.held[object] = true;
  moveHeldObjects(false);
}

void PhysicsWorld::setConfiguration(const Eigen::VectorXd& q) {
  if (q.size() != robot_->dof() || !q.allFinite())
    throw util::InputError("a configuration needs " + std::to_string(robot_->dof()) +
                           " finite values, got " + std::to_string(q.size()));
  kinematics_.update(q);
  moveLinks(true);
  moveHeldObjects(true);
}

void PhysicsWorld::resetConfiguration(const Eigen::VectorXd& q) {
  setConfiguration(q);
  moveLinks(false);
  moveHeldObjects(false);
}

void PhysicsWorld::setBase(const Eigen::Isometry3d& base) {
  if (!base.matrix().allFinite())
    throw util::InputError("the robot base pose must be finite");
  base_ = base;
  moveLinks(true);
  moveHeldObjects(true);
}

Eigen::Isometry3d PhysicsWorld::linkPose(int link) const {
  if (link < 0 || link >= robot_->linkCount())
    throw util::InputError("link index " + std::to_string(link) + " out of range");
  return base_ * kinematics_.linkPose(link);
}

void PhysicsWorld::step(int steps) {
  if (steps < 0 || steps > 10000000)
    throw util::InputError("step count must be in 0..10^7");
  const auto dt = static_cast<btScalar>(settings_.time_step);
  for (int i = 0; i < steps; ++i) {
    // maxSubSteps = 0: exactly one step of dt; otherwise `substeps` internal steps of dt / n.
    if (settings_.substeps == 1)
      bullet_->world.stepSimulation(dt, 0);
    else
      bullet_->world.stepSimulation(dt, settings_.substeps, dt / settings_.substeps);
    ++step_count_;
  }
}

int PhysicsWorld::objectIndex(const std::string& name) const {
  for (std::size_t i = 0; i < objects_.size(); ++i)
    if (objects_[i].name == name)
      return static_cast<int>(i);
  throw util::InputError("the physics world has no object '" + name + "'");
}

bool PhysicsWorld::isStatic(int object) const {
  // a held object has no mass until released, but is not part of the static world
  return !bullet_->held.at(object) && bullet_->object_bodies.at(object)->isStaticObject();
}

double PhysicsWorld::objectMass(int object) const {
  return bullet_->object_masses.at(object);
}

Eigen::Isometry3d PhysicsWorld::objectPose(int object) const {
  return fromBt(bullet_->object_bodies.at(object)->getWorldTransform());
}

Eigen::Vector3d PhysicsWorld::objectLinearVelocity(int object) const {
  return fromBt(bullet_->object_bodies.at(object)->getLinearVelocity());
}

Eigen::Vector3d PhysicsWorld::objectAngularVelocity(int object) const {
  return fromBt(bullet_->object_bodies.at(object)->getAngularVelocity());
}

void PhysicsWorld::setObjectPose(int object, const Eigen::Isometry3d& pose) {
  if (!pose.matrix().allFinite())
    throw util::InputError("an object pose must be finite");
  btRigidBody& body = *bullet_->object_bodies.at(object);
  const btTransform t = toBt(pose);
  body.setWorldTransform(t);
  body.setInterpolationWorldTransform(t);
  body.getMotionState()->setWorldTransform(t);
  body.setLinearVelocity(btVector3(0, 0, 0));
  body.setAngularVelocity(btVector3(0, 0, 0));
  body.clearForces();
}

void PhysicsWorld::refreshContacts() {
  bullet_->world.performDiscreteCollisionDetection();
}

std::vector<LinkObjectContact> PhysicsWorld::linkObjectContacts(double max_distance) const {
  std::vector<LinkObjectContact> out;
  btCollisionDispatcher& dispatcher = bullet_->dispatcher;
  for (int m = 0; m < dispatcher.getNumManifolds(); ++m) {
    const btPersistentManifold* manifold = dispatcher.getManifoldByIndexInternal(m);
    const btCollisionObject* a = manifold->getBody0();
    const btCollisionObject* b = manifold->getBody1();
    const bool link_first = a->getUserIndex() == kLinkBody && b->getUserIndex() == kObjectBody;
    const bool object_first = a->getUserIndex() == kObjectBody && b->getUserIndex() == kLinkBody;
    if (!link_first && !object_first)
      continue;
    for (int p = 0; p < manifold->getNumContacts(); ++p) {
      const btManifoldPoint& cp = manifold->getContactPoint(p);
      if (cp.getDistance() > max_distance)
        continue;
      LinkObjectContact c;
      c.link = (link_first ? a : b)->getUserIndex2();
      c.object = (link_first ? b : a)->getUserIndex2();
      c.depth = std::max(0.0, -static_cast<double>(cp.getDistance()));
      c.impulse = cp.getAppliedImpulse();
      // m_normalWorldOnB points from body 1 towards body 0.
      const Eigen::Vector3d n = fromBt(cp.m_normalWorldOnB);
      c.normal = link_first ? Eigen::Vector3d(-n) : n;
      c.point = fromBt(link_first ? cp.getPositionWorldOnB() : cp.getPositionWorldOnA());
      out.push_back(c);
    }
  }
  return out;
}

double PhysicsWorld::linkObjectDistance(int link, int object, double cap) const {
  if (link < 0 || link >= robot_->linkCount() || !bullet_->link_bodies[link])
    throw util::InputError("link " + std::to_string(link) + " has no body in this world");
  if (object < 0 || object >= objectCount())
    throw util::InputError("object index " + std::to_string(object) + " out of range");
  DistanceCallback callback(cap);
  bullet_->world.contactPairTest(bullet_->link_bodies[link].get(),
                                 bullet_->object_bodies[object].get(), callback);
  return callback.distance;
}

}  // namespace nidplan::sim
