// Which things of a scene touch: objects by their shapes (exact FCL tests at known gaps), and
// objects against the robot at its start configuration.

#include "nidplan/motion/scene_contacts.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>

#include "nidplan/motion/kinematic_world.h"

namespace nidplan::motion {
namespace {

const std::string kScenarios = std::string(NIDPLAN_SOURCE_DIR) + "/primitives/scenarios/";

SceneObject object(CollisionShape::Kind kind, const Eigen::Vector3d& size,
                   const Eigen::Vector3d& at) {
  SceneObject o;
  o.shape.kind = kind;
  o.shape.size = size;
  o.shape.origin = Eigen::Isometry3d::Identity();
  o.shape.origin.translation() = at;
  return o;
}

TEST(SceneContacts, ObjectsTouchByTheirShapesNotByCirclesAboutThem) {
  // a 2 x 30 cm wall and a 10 cm box 4 cm beside it: centres 0.1 m apart, within the sum of
  // their footprints' circles (0.15 + 0.071), yet apart
  const SceneObject wall = object(CollisionShape::Kind::Box, {0.02, 0.3, 0.3}, {0.72, -0.12, 0.45});
  SceneObject box = object(CollisionShape::Kind::Box, {0.1, 0.1, 0.06}, {0.82, -0.2, 0.33});
  EXPECT_FALSE(objectsTouch(wall, box));
  box.shape.origin.translation().x() = 0.72 + 0.01 + 0.05 - 0.001;  // 1 mm into the wall
  EXPECT_TRUE(objectsTouch(wall, box));
  box.shape.origin.translation().x() = 0.72 + 0.01 + 0.05 + 0.001;  // 1 mm off it
  EXPECT_FALSE(objectsTouch(wall, box));
  // upright cylinders of radius 3 cm: apart at 6.1 cm between the axes, overlapping at 5.9
  const SceneObject a = object(CollisionShape::Kind::Cylinder, {0.03, 0.2, 0.0}, {0.7, 0, 0.4});
  EXPECT_FALSE(
      objectsTouch(a, object(CollisionShape::Kind::Cylinder, {0.03, 0.2, 0.0}, {0.7, 0.061, 0.4})));
  EXPECT_TRUE(
      objectsTouch(a, object(CollisionShape::Kind::Cylinder, {0.03, 0.2, 0.0}, {0.7, 0.059, 0.4})));
}

SceneObject& named(Scene& scene, const std::string& name) {
  for (SceneObject& o : scene.objects)
    if (o.name == name)
      return o;
  throw std::out_of_range(name);
}

// The hand's grasp centre at the start configuration.
Eigen::Vector3d graspCentre(const Scene& scene) {
  KinematicWorld world(scene.robot, scene.robot_base, scene.objects);
  world.setConfiguration(scene.start);
  return world.kinematics().linkPose(scene.robot->linkIndex("grasp_center")).translation();
}

TEST(SceneContacts, AnObjectInTheHandAtTheStartTouchesTheRobot) {
  Scene scene = Scene::fromFile(kScenarios + "home_4.yaml");
  EXPECT_EQ(objectTouchingRobot(scene), "");
  // cyl3 moved so that its axis passes through the hand's grasp centre
  SceneObject& cyl3 = named(scene, "cyl3");
  const Eigen::Vector3d c = graspCentre(scene);
  cyl3.shape.origin.translation().x() = c.x();
  cyl3.shape.origin.translation().y() = c.y();
  EXPECT_EQ(objectTouchingRobot(scene), "cyl3");
}

TEST(SceneContacts, AnObjectAgainstTheHeldCylinderTouchesTheRobotButTheTableDoesNot) {
  Scene scene = Scene::fromFile(kScenarios + "place_1.yaml");
  EXPECT_EQ(objectTouchingRobot(scene), "");  // the held cylinder and the table do not count
  // box1 moved under the held cylinder, up to its height
  SceneObject& box = named(scene, "box1");
  KinematicWorld world(scene.robot, scene.robot_base, scene.objects);
  world.setConfiguration(scene.start);
  const int held = world.collisions().linkBody("cyl0");
  ASSERT_GE(held, 0);
  box.shape.origin.translation() = world.collisions().bodyPose(held).translation();
  EXPECT_EQ(objectTouchingRobot(scene), "box1");
}

// The pairs left out for a held object are those that touch it at the scene's start. Here a
// ball in the hand touches the straight fingers of the zero configuration, and one finger is
// bent away from it at the start: that finger's pair with the ball stays checked.
TEST(SceneContacts, AHeldObjectsIgnoredPairsAreThoseTouchingAtTheStart) {
  const std::string file =
      ::testing::TempDir() + "nidplan-held-ball-" + std::to_string(::getpid()) + ".yaml";
  {
    std::ofstream f(file);
    f << "robot:\n  file: " << NIDPLAN_SOURCE_DIR << "/primitives/robots/lwr_sdh.urdf\n"
      << "  start: {a2: 0.3, a4: 1.6, a6: -0.6, finger1_proximal_joint: -0.8}\n"
      << "objects:\n  - {name: ball, shape: sphere, size: [0.05], role: held, "
         "link: grasp_center, position: [0, 0, 0]}\n";
  }
  const Scene scene = Scene::fromFile(file);
  std::filesystem::remove(file);
  const KinematicWorld world(scene);
  const CollisionWorld& cw = world.collisions();
  const int ball = cw.linkBody("ball");
  auto checked = [&](const std::string& link) {
    const int l = cw.linkBody(link);
    for (const BodyPair& p : cw.linkLinkPairs())
      if ((p.a == l && p.b == ball) || (p.a == ball && p.b == l))
        return true;
    return false;
  };
  EXPECT_TRUE(checked("finger1_distal"));   // bent away at the start
  EXPECT_FALSE(checked("finger2_distal"));  // straight, touching it
  EXPECT_FALSE(cw.anyCollision());
}

}  // namespace
}  // namespace nidplan::motion
