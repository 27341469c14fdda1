// Why a cylinder did not stay on the 10 x 10 cm box, and what makes it stay (docs/physics.md).
// In Bullet alone, without any nidplan code, a cylinder let go of upright 1.5 mm above a small
// box gets one contact point a step from GJK, near the middle of its base: it balances on it,
// tips and walks off, while it stands on the table and a box of its size stands on the small
// box. A convex polyhedron with Bullet's polyhedral features and the separating axis test gets
// the face's whole contact polygon at once and stands. Each row is one plain Bullet world (a
// static table, the support, the object; gravity; friction 0.8; 20 solver iterations), stepped
// for 60 s; then the same objects dropped flat from 5 cm (the number of sides matters there);
// the last rows are nidplan's own sim::PhysicsWorld on the same scene, for comparison.
//
//   build/bench/bullet_cylinder_on_box [--out DIR]
//
// Markdown on stdout and in DIR/bullet_cylinder_on_box.md (default bench/results).
#include <btBulletDynamicsCommon.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "bench_options.h"
#include "bench_output.h"
#include "nidplan/motion/scene.h"
#include "nidplan/sim/physics_world.h"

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
  bool sat = false;  // the separating axis test, polyhedral features on every box (nidplan's)
  int sides = 24;    // of the hull
  double hull_margin = 0.002;
  double drop = 0.0015;  // m above the support when let go
};

struct Outcome {
  double fall_time = -1.0;  // s; negative: it never tilted beyond 0.5 rad
  double max_tilt = 0.0;    // rad
  double drift = 0.0;       // m, horizontally, at the end
  double us_per_step = 0.0;
};

// When the object's axis first tilts beyond 0.5 rad (nidplan's knocked-over threshold), its
// largest tilt before, and how far it moved.
Outcome simulate(const Variant& v) {
  btDefaultCollisionConfiguration configuration;
  btCollisionDispatcher dispatcher(&configuration);
  btDbvtBroadphase broadphase;
  btSequentialImpulseConstraintSolver solver;
  btDiscreteDynamicsWorld world(&dispatcher, &broadphase, &solver, &configuration);
  world.setGravity(btVector3(0, 0, -9.81));
  world.getSolverInfo().m_numIterations = 20;
  world.getSolverInfo().m_splitImpulse = v.split_impulse ? 1 : 0;
  world.getDispatchInfo().m_enableSatConvex = v.sat;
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
  auto table = std::make_unique<btBoxShape>(btVector3(0.3, 0.45, 0.025));
  if (v.sat)
    table->initializePolyhedralFeatures();
  add(std::move(table), 0.0, btVector3(0.75, 0, 0.275));
  double top = 0.3;
  if (v.box_support) {
    auto box = std::make_unique<btBoxShape>(btVector3(static_cast<btScalar>(v.support_half),
                                                      static_cast<btScalar>(v.support_half), 0.03));
    if (v.polyhedral || v.sat)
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
    case Variant::Object::Hull: {  // its margin inside the cylinder's outline
      auto hull = std::make_unique<btConvexHullShape>();
      const double m = v.hull_margin;
      for (int k = 0; k < v.sides; ++k)
        for (double z : {-kHalfHeight + m, kHalfHeight - m})
          hull->addPoint(
              btVector3(static_cast<btScalar>((kRadius - m) * std::cos(2 * kPi * k / v.sides)),
                        static_cast<btScalar>((kRadius - m) * std::sin(2 * kPi * k / v.sides)),
                        static_cast<btScalar>(z)),
              false);
      hull->setMargin(static_cast<btScalar>(m));  // before the bounding box, which includes it
      hull->recalcLocalAabb();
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
  const btVector3 start(0.65f, -0.25f, static_cast<btScalar>(top + kHalfHeight + v.drop));
  btRigidBody* body = add(std::move(object), density * volume, start);
  const int steps = static_cast<int>(std::lround(kSeconds / v.step));
  Outcome r;
  const auto t0 = std::chrono::steady_clock::now();
  int k = 1;
  for (; k <= steps; ++k) {
    world.stepSimulation(static_cast<btScalar>(v.step), 0, static_cast<btScalar>(v.step));
    const double tilt = std::acos(
        std::clamp(double{body->getWorldTransform().getBasis().getColumn(2).z()}, -1.0, 1.0));
    r.max_tilt = std::max(r.max_tilt, tilt);
    if (tilt > 0.5) {
      r.fall_time = k * v.step;
      break;
    }
  }
  r.us_per_step =
      std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - t0).count() /
      std::min(k, steps);
  const btVector3 moved = body->getWorldTransform().getOrigin() - start;
  r.drift = std::hypot(double{moved.x()}, double{moved.y()});
  return r;
}

// The same with nidplan's sim::PhysicsWorld (its settings: 10 ms, no split impulse), in the
// world of `nidplan run` with a moved onto b as the bare-Bullet rows have it.
Outcome nidplanOutcome(const nidplan::sim::PhysicsSettings& settings) {
  nidplan::motion::Scene scene =
      nidplan::motion::Scene::fromFile(kSource + "/primitives/worlds/robot_table.yaml");
  const Eigen::Vector3d on_b =
      scene.object("b").pose().translation() + Eigen::Vector3d(0, 0, 0.03 + kHalfHeight + 0.0015);
  for (nidplan::motion::SceneObject& o : scene.objects)
    if (o.name == "a")
      o.shape.origin = Eigen::Translation3d(on_b) * Eigen::Isometry3d::Identity();
  nidplan::sim::PhysicsWorld world(scene, settings);
  const int a = world.objectIndex("a");
  Outcome r;
  const auto t0 = std::chrono::steady_clock::now();
  int k = 1;
  for (; k <= static_cast<int>(kSeconds * 100); ++k) {
    world.step();
    const double tilt = std::acos(std::clamp(world.objectPose(a).linear().col(2).z(), -1.0, 1.0));
    r.max_tilt = std::max(r.max_tilt, tilt);
    if (tilt > 0.5) {
      r.fall_time = k * 0.01;
      break;
    }
  }
  r.us_per_step =
      std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - t0).count() /
      std::min(k, static_cast<int>(kSeconds * 100));
  r.drift = (world.objectPose(a).translation() - on_b).head<2>().norm();
  return r;
}

std::string describe(const Outcome& o) {
  char buf[96];
  if (o.fall_time < 0)
    std::snprintf(buf, sizeof buf, "stands %.0f s | %.3f | %.1f", kSeconds, o.max_tilt,
                  o.us_per_step);
  else
    std::snprintf(buf, sizeof buf, "falls after %.2f s | | %.1f", o.fall_time, o.us_per_step);
  return buf;
}

std::string describeDrop(const Outcome& o) {
  char buf[96];
  std::snprintf(buf, sizeof buf, "%.3f | %.1f mm%s", o.max_tilt, o.drift * 1000.0,
                o.fall_time < 0 ? "" : " (falls)");
  return buf;
}

}  // namespace

int main(int argc, char** argv) {
  std::string out = kSource + "/bench/results";
  CLI::App app{"Why a cylinder did not stay on the small box: Bullet alone, and nidplan's world",
               "bullet_cylinder_on_box"};
  app.add_option("--out", out, "folder of bullet_cylinder_on_box.md")->capture_default_str();
  if (const auto exit_code = nidplan::bench::parseOptions(app, argc, argv))
    return *exit_code;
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
  Variant sat{"16-sided hull (0.5 mm margin) on the small box, polyhedral clipping and SAT"};
  sat.object = O::Hull;
  sat.polyhedral = true;
  sat.sat = true;
  sat.sides = 16;
  sat.hull_margin = 0.0005;
  Variant no_sat = sat;
  no_sat.name = "16-sided hull (0.5 mm margin) on the small box, polyhedral clipping, no SAT";
  no_sat.sat = false;
  variants.push_back(sat);
  variants.push_back(no_sat);
  Variant sat_static = sat;
  sat_static.name = "16-sided hull with SAT, the small box static, friction 0";
  sat_static.static_support = true;
  sat_static.friction = 0.0;
  variants.push_back(sat_static);
  variants.push_back({"cylinder on a static 30 x 30 cm box", true, true, 0.15});
  variants.push_back({"6 x 6 x 15 cm box on the small box", true, false, 0.05, O::Box});
  std::string md =
      "# A cylinder on a small box in Bullet\n\n```\nbuild/bench/bullet_cylinder_on_box\n```\n\n"
      "Let go of upright 1.5 mm above its support (a cylinder of radius 3 cm and height 15 cm, "
      "density 500 kg/m^3; the small box 10 x 10 x 6 cm on a static table); plain Bullet " +
      std::to_string(BT_BULLET_VERSION / 100) + "." + std::to_string(BT_BULLET_VERSION % 100) +
      " (friction 0.8, 20 solver iterations, 10 ms steps unless said), 60 s; \"falls\": its "
      "axis tilts beyond 0.5 rad. A hull's points lie its margin (2 mm, or 0.5 mm) inside the "
      "cylinder's outline, and its inertia is Bullet's (that of its bounding box); SAT: the "
      "separating axis test, and polyhedral features on every box. nidplan's own prism has the "
      "circle's area and the cylinder's inertia. Time per step: of this small world, on one "
      "core.\n\n"
      "| object and support | result | largest tilt (rad) | us per step |\n|---|---|---|---|\n";
  for (const Variant& v : variants) {
    md += "| " + v.name + " | " + describe(simulate(v)) + " |\n";
    std::fprintf(stderr, "%s\n", v.name.c_str());
  }
  nidplan::sim::PhysicsSettings bullet_cylinders;
  bullet_cylinders.polyhedral_object_contacts = false;
  md += "| nidplan's sim::PhysicsWorld, primitives/worlds/robot_table.yaml with a on b | " +
        describe(nidplanOutcome({})) + " |\n";
  md +=
      "| the same with `polyhedral_object_contacts = false` (Bullet's cylinders; nidplan before "
      "physics version 2) | " +
      describe(nidplanOutcome(bullet_cylinders)) + " |\n";

  md +=
      "\nDropped flat from 5 cm onto the table, with SAT and polyhedral features (nidplan's "
      "settings but split impulse), 60 s: the hull's sides against its largest tilt and how "
      "far it moved.\n\n| object | largest tilt (rad) | moved |\n|---|---|---|\n";
  Variant cylinder_drop{"Bullet's cylinder", false};
  cylinder_drop.drop = 0.05;
  md += "| " + cylinder_drop.name + " | " + describeDrop(simulate(cylinder_drop)) + " |\n";
  for (int sides : {12, 16, 20, 24, 32, 48}) {
    Variant d = sat;
    d.box_support = false;
    d.sides = sides;
    d.drop = 0.05;
    md += "| " + std::to_string(sides) + "-sided hull | " + describeDrop(simulate(d)) + " |\n";
  }
  std::printf("%s", md.c_str());
  return nidplan::bench::writeResults("bullet_cylinder_on_box", out,
                                      {{"bullet_cylinder_on_box.md", md}})
             ? 0
             : 1;
}
