// Physics version 3's contacts of a polyhedron with a box's top face (src/sim/support_contact.h):
// they are the points version 2's separating axis test and clipping give, so that objects
// resting on the table, dropped onto it or standing over its edge move as under version 2, bit
// for bit, and a cylinder stands on a box object as under version 2.

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "nidplan/motion/scene.h"
#include "nidplan/sim/physics_world.h"
#include "nidplan/sim/primitive_trial.h"
#include "sim/scene_builders.h"
#include "support/drop_scene.h"

namespace nidplan::sim {
namespace {

PhysicsSettings versionThree() {
  PhysicsSettings s;
  s.plane_support_contacts = true;
  return s;
}

/// Every dynamic object's pose after each of `steps` steps.
std::vector<Eigen::Matrix4d> trace(const motion::Scene& scene, const PhysicsSettings& settings,
                                   int steps) {
  PhysicsWorld world(scene, settings);
  std::vector<Eigen::Matrix4d> out;
  for (int k = 0; k < steps; ++k) {
    world.step();
    for (int o = 0; o < world.objectCount(); ++o)
      if (!world.isStatic(o))
        out.push_back(world.objectPose(o).matrix());
  }
  return out;
}

void expectSameMotion(const motion::Scene& scene, int steps) {
  const std::vector<Eigen::Matrix4d> v2 = trace(scene, {}, steps);
  const std::vector<Eigen::Matrix4d> v3 = trace(scene, versionThree(), steps);
  ASSERT_EQ(v2.size(), v3.size());
  for (std::size_t k = 0; k < v2.size(); ++k)
    ASSERT_EQ(v2[k], v3[k]) << "pose " << k;
}

TEST(SupportContact, ObjectsRestingOnTheTableMoveAsUnderVersionTwo) {
  // two cylinders let go on the table at its top: the last bits of their creep are version 2's
  expectSameMotion(motion::Scene::fromFile(NIDPLAN_SOURCE_DIR "/primitives/scenarios/grasp_1.yaml"),
                   450);
}

TEST(SupportContact, ObjectsDroppedOntoTheTableLandAsUnderVersionTwo) {
  // a cylinder and a box dropped 5 cm: the cylinder's landing on its base's rim and rocking
  expectSameMotion(nidplan::testing::dropScene(), 300);
}

TEST(SupportContact, ACylinderOnABoxObjectStandsAsUnderVersionTwo) {
  motion::Scene scene =
      motion::Scene::fromFile(NIDPLAN_SOURCE_DIR "/primitives/worlds/robot_table.yaml");
  const Eigen::Vector3d on_b =
      scene.object("b").pose().translation() + Eigen::Vector3d(0, 0, 0.03 + 0.075 + 0.0015);
  for (motion::SceneObject& o : scene.objects)
    if (o.name == "a")  // let go 1.5 mm above the small box b, which stands on the table
      o.shape.origin.translation() = on_b;
  // a comes before b in the scene: version 2 clips b's face against a's there, and gives the
  // same polygon in another order; the cylinder stands on its whole base either way
  for (const PhysicsSettings& s : {PhysicsSettings(), versionThree()}) {
    PhysicsWorld world(scene, s);
    world.step(500);
    const Eigen::Isometry3d a = world.objectPose(world.objectIndex("a"));
    EXPECT_GT(a.linear()(2, 2), std::cos(0.01));
    EXPECT_LT((a.translation() - on_b).head<2>().norm(), 0.002);
    EXPECT_NEAR(a.translation().z() - on_b.z(), -0.0015, 0.0004);
  }
}

TEST(SupportContact, ACylinderOverTheTablesEdgeFallsAsUnderVersionTwo) {
  // its centre 2 cm beyond the edge: Bullet's own algorithm decides, and the cylinder tips
  // over the edge
  motion::Scene scene = testing::robotOnlyScene();
  scene.objects = {testing::table(0.3),
                   testing::standingCylinder("c", Eigen::Vector3d(0.75, 0.47, 0.3 + 0.075))};
  expectSameMotion(scene, 300);
  PhysicsWorld world(scene, versionThree());
  world.step(300);
  EXPECT_LT(world.objectPose(world.objectIndex("c")).linear()(2, 2), 0.5);  // tipped over
}

TEST(SupportContact, TheVersionOfTrialSettings) {
  TrialSettings t;
  EXPECT_EQ(physicsVersion(t), kPhysicsVersion);
  EXPECT_EQ(physicsVersion(physicsVersion3(t)), 3);
  EXPECT_TRUE(physicsVersion3(t).world.plane_support_contacts);
  t.world.polyhedral_object_contacts = false;
  EXPECT_EQ(physicsVersion(t), 1);
  EXPECT_EQ(physicsVersion(physicsVersion3(t)), 3);  // version 3 builds on polyhedra
}

}  // namespace
}  // namespace nidplan::sim
