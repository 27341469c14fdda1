// Why a placed cylinder does not stay on the 10 x 10 cm box (README, Physics): Bullet alone,
// without any nidplan code, lets a cylinder let go of upright 1.5 mm above a small box rock on
// its rim and walk off, while it stands on the table and a box of its size stands on the small
// box. Each row is one plain Bullet world (a static table, the support, the object; gravity;
// friction 0.8; 20 solver iterations), stepped for 60 s; the last row is nidplan's own
// sim::PhysicsWorld on the same scene, for comparison.
//
//   build/bench/bullet_cylinder_on_box [--out DIR]
//
// Markdown on stdout and in DIR/bullet_cylinder_on_box.md (default bench/results).
#include <btBulletDynamicsCommon.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "nidplan/motion/scene.h"
#include "nidplan/sim/physics_world.h"
#include "nidplan/util/atomic_file.h"

namespace {

const std::string kSource = NIDPLAN_SOURCE_DIR;
constexpr double kPi = 3.14159265358979323846;
constexpr double kRadius = 0.03, kHalfHeight = 0.075;  // the domain's cylinders
constexpr double kSeconds = 60.0;

struct Variant {
  std::string name;
  bool box_support = true;      // the small box under the object (else the table alone)
  bool static_support = false;  // the box is static (else dynamic, as b in the world)
  double support_half = 0.05;   // half the box's side
  enum class Object { Cylinder, Hull, Box } object = Object::Cylinder;
  bool polyhedral = false;  // Bullet's polyhedral contact clipping for the hull and the box
  bool split_impulse = true;
  double step = 0.01;  // s
  double friction = 0.8;
};

// The time the object's axis first tilts beyond 0.5 rad (nidplan's knocked-over threshold), or
// a negative number if it never does in kSeconds.
double fallTime(const Variant& v) {
  btDefaultCollisionConfiguration configuration;
  btCollisionDispatcher dispatcher(&configuration);
  btDbvtBroadphase broadphase;
  btSequentialImpulseConstraintSolver solver;
  btDiscreteDynamicsWorld world(&dispatcher, &broadphase, &solver, &configuration);
  world.setGravity(btVector3(0, 0, -9.81));
  world.getSolverInfo().m_numIterations = 20;
  world.getSolverInfo().m_splitImpulse = v.split_impulse ? 1 : 0;
  std::vector<std::unique_ptr<btCollisionShape>> shapes;
  std::vector<std::unique_ptr<btDefaultMotionState>> states;
  std::vector<std::unique_ptr<btRigidBody>> bodies;
  auto add = [&](std::unique_ptr<btCollisionShape> shape, double mass, const btVector3& at) {
    btVector3 inertia(0, 0, 0);
    if (mass > 0)
      shape->calculateLocalInertia(static_cast<btScalar>(mass), inertia);
    states.push_back(
        std::make_unique<btDefaultMotionState>(btTransform(btQuaternion::getIdentity(), at)));
    btRigidBody::btRigidBodyConstructionInfo info(static_cast<btScalar>(mass), states.back().get(),
                                                  shape.get(), inertia);
    info.m_friction = static_cast<btScalar>(v.friction);
    bodies.push_back(std::make_unique<btRigidBody>(info));
    if (mass > 0)
      bodies.back()->setActivationState(DISABLE_DEACTIVATION);
    world.addRigidBody(bodies.back().get());
    shapes.push_back(std::move(shape));
    return bodies.back().get();
  };
  const double density = 500.0;
  add(std::make_unique<btBoxShape>(btVector3(0.3, 0.45, 0.025)), 0.0, btVector3(0.75, 0, 0.275));
  double top = 0.3;
  if (v.box_support) {
    auto box = std::make_unique<btBoxShape>(btVector3(static_cast<btScalar>(v.support_half),
                                                      static_cast<btScalar>(v.support_half), 0.03));
    if (v.polyhedral)
      box->initializePolyhedralFeatures();
    const double mass =
        v.static_support ? 0.0 : density * 4 * v.support_half * v.support_half * 0.06;
    add(std::move(box), mass, btVector3(0.65, -0.25, 0.33));
    top = 0.36;
  }
  std::unique_ptr<btCollisionShape> object;
  double volume = kPi * kRadius * kRadius * 2 * kHalfHeight;
  switch (v.object) {
    case Variant::Object::Cylinder:
      object = std::make_unique<btCylinderShapeZ>(btVector3(kRadius, kRadius, kHalfHeight));
      break;
    case Variant::Object::Hull: {  // 24 sides, its margin inside the cylinder's outline
      auto hull = std::make_unique<btConvexHullShape>();
      const double m = 0.002;
      for (int k = 0; k < 24; ++k)
        for (double z : {-kHalfHeight + m, kHalfHeight - m})
          hull->addPoint(
              btVector3(static_cast<btScalar>((kRadius - m) * std::cos(2 * kPi * k / 24)),
                        static_cast<btScalar>((kRadius - m) * std::sin(2 * kPi * k / 24)),
                        static_cast<btScalar>(z)),
              false);
      hull->recalcLocalAabb();
      hull->setMargin(static_cast<btScalar>(m));
      if (v.polyhedral)
        hull->initializePolyhedralFeatures();
      object = std::move(hull);
      break;
    }
    case Variant::Object::Box:
      object = std::make_unique<btBoxShape>(btVector3(kRadius, kRadius, kHalfHeight));
      volume = 8 * kRadius * kRadius * kHalfHeight;
      break;
  }
  btRigidBody* body =
      add(std::move(object), density * volume,
          btVector3(0.65, -0.25, static_cast<btScalar>(top + kHalfHeight + 0.0015)));
  const int steps = static_cast<int>(std::lround(kSeconds / v.step));
  for (int k = 1; k <= steps; ++k) {
    world.stepSimulation(static_cast<btScalar>(v.step), 0, static_cast<btScalar>(v.step));
    const double up = body->getWorldTransform().getBasis().getColumn(2).z();
    if (std::acos(std::clamp(up, -1.0, 1.0)) > 0.5)
      return k * v.step;
  }
  return -1.0;
}

// The same with nidplan's sim::PhysicsWorld (its settings: 10 ms, no split impulse), in the
// world of `nidplan run` with a moved onto b as the bare-Bullet rows have it.
double nidplanFallTime() {
  nidplan::motion::Scene scene =
      nidplan::motion::Scene::fromFile(kSource + "/primitives/worlds/robot_table.yaml");
  const Eigen::Vector3d on_b =
      scene.object("b").pose().translation() + Eigen::Vector3d(0, 0, 0.03 + kHalfHeight + 0.0015);
  for (nidplan::motion::SceneObject& o : scene.objects)
    if (o.name == "a")
      o.shape.origin = Eigen::Translation3d(on_b) * Eigen::Isometry3d::Identity();
  nidplan::sim::PhysicsWorld world(scene);
  const int a = world.objectIndex("a");
  for (int k = 1; k <= static_cast<int>(kSeconds * 100); ++k) {
    world.step();
    const double up = world.objectPose(a).linear().col(2).z();
    if (std::acos(std::clamp(up, -1.0, 1.0)) > 0.5)
      return k * 0.01;
  }
  return -1.0;
}

std::string describe(double t) {
  char buf[64];
  if (t < 0)
    std::snprintf(buf, sizeof buf, "stands %.0f s", kSeconds);
  else
    std::snprintf(buf, sizeof buf, "falls after %.2f s", t);
  return buf;
}

}  // namespace

int main(int argc, char** argv) {
  std::string out = kSource + "/bench/results";
  for (int i = 1; i < argc; ++i) {
    if (std::string(argv[i]) == "--out" && i + 1 < argc) {
      out = argv[++i];
    } else {
      std::fprintf(stderr, "usage: bullet_cylinder_on_box [--out DIR]\n");
      return 2;
    }
  }
  using O = Variant::Object;
  std::vector<Variant> variants;
  variants.push_back({"cylinder on the table", false});
  variants.push_back({"cylinder on the small box (dynamic, as b)"});
  variants.push_back({"cylinder on the small box, static", true, true});
  variants.push_back({"cylinder on the small box, no split impulse", true, false, 0.05, O::Cylinder,
                      false, false});
  variants.push_back({"cylinder on the small box, static, 4.2 ms steps", true, true, 0.05,
                      O::Cylinder, false, true, 1.0 / 240});
  variants.push_back({"cylinder on the small box, static, 1 ms steps", true, true, 0.05,
                      O::Cylinder, false, true, 0.001});
  variants.push_back({"cylinder on the small box, static, friction 0", true, true, 0.05,
                      O::Cylinder, false, true, 0.01, 0.0});
  variants.push_back({"24-sided hull on the small box", true, false, 0.05, O::Hull});
  variants.push_back(
      {"24-sided hull on the small box, polyhedral clipping", true, false, 0.05, O::Hull, true});
  variants.push_back({"cylinder on a static 30 x 30 cm box", true, true, 0.15});
  variants.push_back({"6 x 6 x 15 cm box on the small box", true, false, 0.05, O::Box});
  std::string md =
      "# A cylinder on a small box in Bullet\n\n```\nbuild/bench/bullet_cylinder_on_box\n```\n\n"
      "Let go of upright 1.5 mm above its support (a cylinder of radius 3 cm and height 15 cm, "
      "density 500 kg/m^3; the small box 10 x 10 x 6 cm on a static table); plain Bullet " +
      std::to_string(BT_BULLET_VERSION / 100) + "." + std::to_string(BT_BULLET_VERSION % 100) +
      " (friction 0.8, 20 solver iterations, 10 ms steps unless said), 60 s; \"falls\": its "
      "axis tilts beyond 0.5 rad.\n\n| object and support | result |\n|---|---|\n";
  for (const Variant& v : variants) {
    md += "| " + v.name + " | " + describe(fallTime(v)) + " |\n";
    std::fprintf(stderr, "%s\n", v.name.c_str());
  }
  md += "| nidplan's sim::PhysicsWorld, primitives/worlds/robot_table.yaml with a on b | " +
        describe(nidplanFallTime()) + " |\n";
  nidplan::util::writeFilesAtomically({{out + "/bullet_cylinder_on_box.md", md}});
  std::printf("%s", md.c_str());
  return 0;
}
