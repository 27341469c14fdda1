#include "nidplan/sim/physics_world.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "nidplan/motion/kinematics.h"
#include "nidplan/motion/scene.h"
#include "nidplan/util/error.h"
#include "support/drop_scene.h"

namespace nidplan::sim {
namespace {

using nidplan::testing::dropScene;

TEST(PhysicsWorld, BuildsOneBodyPerShapedLinkAndObject) {
  const motion::Scene scene = dropScene();
  PhysicsWorld world(scene);
  int shaped = 0;
  for (const motion::Link& l : scene.robot->links())
    shaped += l.shapes.empty() ? 0 : 1;
  EXPECT_EQ(static_cast<int>(world.bodyLinks().size()), shaped);
  ASSERT_EQ(world.objectCount(), 3);  // a, b and the table
  EXPECT_TRUE(world.isStatic(world.objectIndex("table")));
  EXPECT_FALSE(world.isStatic(world.objectIndex("a")));
  // mass from the density: 500 kg/m^3 * pi r^2 h
  EXPECT_NEAR(world.objectMass(world.objectIndex("a")), 500.0 * M_PI * 0.03 * 0.03 * 0.15, 1e-9);
  EXPECT_NEAR(world.objectMass(world.objectIndex("b")), 500.0 * 0.06 * 0.06 * 0.1, 1e-9);
}

TEST(PhysicsWorld, DroppedObjectsSettleOnTheTable) {
  PhysicsWorld world(dropScene());
  world.step(150);
  EXPECT_EQ(world.stepCount(), 150);
  const double top = 0.3;
  const Eigen::Isometry3d a = world.objectPose(world.objectIndex("a"));
  const Eigen::Isometry3d b = world.objectPose(world.objectIndex("b"));
  EXPECT_NEAR(a.translation().z(), top + 0.075, 0.004);
  EXPECT_NEAR(b.translation().z(), top + 0.05, 0.004);
  EXPECT_NEAR(a.translation().x(), 0.65, 0.002);
  EXPECT_NEAR(a.translation().y(), 0.0, 0.002);
  EXPECT_GT(a.linear().col(2).z(), std::cos(0.02));  // still upright
  EXPECT_LT(world.objectLinearVelocity(world.objectIndex("a")).norm(), 0.01);
  EXPECT_LT(world.objectLinearVelocity(world.objectIndex("b")).norm(), 0.01);
  // the table does not move
  EXPECT_NEAR(world.objectPose(world.objectIndex("table")).translation().z(), 0.275, 1e-6);
}

// The world of `nidplan run` with cylinder a let go upright 1.5 mm above box b (10 x 10 cm),
// stepped 10 s: how far a's axis tilted, and where it ended against where it was let go.
struct Settled {
  double tilt = 0.0;  // rad, the largest
  Eigen::Vector3d moved = Eigen::Vector3d::Zero();
};

Settled cylinderOnTheSmallBox(const PhysicsSettings& settings) {
  motion::Scene scene =
      motion::Scene::fromFile(NIDPLAN_SOURCE_DIR "/primitives/worlds/robot_table.yaml");
  const Eigen::Vector3d on_b =
      scene.object("b").pose().translation() + Eigen::Vector3d(0, 0, 0.03 + 0.075 + 0.0015);
  for (motion::SceneObject& o : scene.objects)
    if (o.name == "a")
      o.shape.origin = Eigen::Translation3d(on_b) * Eigen::Isometry3d::Identity();
  PhysicsWorld world(scene, settings);
  const int a = world.objectIndex("a");
  Settled r;
  for (int k = 0; k < 1000; ++k) {
    world.step();
    r.tilt = std::max(r.tilt, std::acos(std::min(1.0, world.objectPose(a).linear()(2, 2))));
  }
  r.moved = world.objectPose(a).translation() - on_b;
  return r;
}

TEST(PhysicsWorld, ACylinderStandsOnTheSmallBoxOnItsWholeBase) {
  const Settled s = cylinderOnTheSmallBox({});
  EXPECT_LT(s.tilt, 0.01);
  EXPECT_LT(s.moved.head<2>().norm(), 0.002);
  // it rests on b's top at its full height: the 1.5 mm it was let go above it, no more
  EXPECT_NEAR(s.moved.z(), -0.0015, 0.0004);
  // Bullet's own cylinder balances on one contact point near the middle of its base, tips and
  // falls off (Bullet 3.24; bench/bullet_cylinder_on_box)
  PhysicsSettings bullet_cylinder;
  bullet_cylinder.polyhedral_object_contacts = false;
  EXPECT_GT(cylinderOnTheSmallBox(bullet_cylinder).tilt, 0.5);
}

TEST(PhysicsWorld, LinkPosesFollowForwardKinematics) {
  const motion::Scene scene = dropScene();
  PhysicsWorld world(scene);
  Eigen::VectorXd q = Eigen::VectorXd::Zero(scene.robot->dof());
  q[1] = 0.4;
  q[3] = -0.7;
  world.setConfiguration(q);
  motion::Kinematics kin(*scene.robot, scene.robot_base);
  kin.update(q);
  const int palm = scene.robot->linkIndex("palm");
  EXPECT_LT((world.linkPose(palm).matrix() - kin.linkPose(palm).matrix()).norm(), 1e-9);
  EXPECT_EQ(world.configuration(), q);
}

TEST(PhysicsWorld, SqueezedFingerTouchesObject) {
  const motion::Scene scene = dropScene();
  PhysicsWorld world(scene);
  const int palm = scene.robot->linkIndex("palm");
  const int a = world.objectIndex("a");
  // put the object into the palm: a contact of depth about 1 cm
  Eigen::Isometry3d pose = world.linkPose(palm);
  pose.translation() += pose.linear() * Eigen::Vector3d(0.07, 0, 0.035);
  world.setObjectPose(a, pose);
  EXPECT_LT(world.linkObjectDistance(palm, a), -0.005);
  world.refreshContacts();
  bool found = false;
  for (const LinkObjectContact& c : world.linkObjectContacts())
    if (c.link == palm && c.object == a)
      found = true;
  EXPECT_TRUE(found);
  pose.translation() += Eigen::Vector3d(0, 0, 0.5);
  world.setObjectPose(a, pose);
  EXPECT_DOUBLE_EQ(world.linkObjectDistance(palm, a, 0.05), 0.05);  // capped
}

TEST(PhysicsWorld, RejectsBadInput) {
  const motion::Scene scene = dropScene();
  PhysicsWorld world(scene);
  EXPECT_THROW(world.setConfiguration(Eigen::VectorXd::Zero(3)), util::InputError);
  Eigen::VectorXd q = Eigen::VectorXd::Zero(scene.robot->dof());
  q[0] = std::nan("");
  EXPECT_THROW(world.setConfiguration(q), util::InputError);
  EXPECT_THROW(world.objectIndex("nothing"), util::InputError);
  EXPECT_THROW(world.step(-1), util::InputError);
  PhysicsSettings bad;
  bad.time_step = 0.0;
  EXPECT_THROW((PhysicsWorld{scene, bad}), util::InputError);
  motion::Scene no_robot = scene;
  no_robot.robot.reset();
  EXPECT_THROW(PhysicsWorld{no_robot}, util::InputError);
}

}  // namespace
}  // namespace nidplan::sim
