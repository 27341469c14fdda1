// The open hand of the grasp primitive fits around the scenarios' cylinder (radius 3 cm): its
// fingers keep clear of it at the grasp point and all along a straight approach on the palm
// axis, so that only closing the fingers touches it.

#include <gtest/gtest.h>

#include "nidplan/motion/motion_primitive.h"
#include "nidplan/sim/physics_world.h"
#include "sim/scene_builders.h"

namespace nidplan::sim {
namespace {

using testing::linkPoseAt;
using testing::openHandAroundCylinder;

TEST(HandOpening, FixtureOpensTheHandAsThePrimitiveDoes) {
  const motion::MotionPrimitive grasp =
      motion::MotionPrimitive::fromFile(NIDPLAN_SOURCE_DIR "/primitives/grasp_cylinder.yaml");
  const motion::Scene scene = openHandAroundCylinder();
  bool found = false;
  for (const motion::TaskSpec& t : grasp.tasks()) {
    if (t.name != "open_hand")
      continue;
    found = true;
    ASSERT_EQ(t.joints.size(), t.target_values.size());
    for (std::size_t k = 0; k < t.joints.size(); ++k)
      EXPECT_DOUBLE_EQ(scene.start[scene.robot->dofIndex(t.joints[k])], t.target_values[k])
          << t.joints[k];
  }
  EXPECT_TRUE(found);
}

TEST(HandOpening, FingersClearTheCylinderAlongTheApproachAxis) {
  const motion::Scene scene = openHandAroundCylinder();
  PhysicsWorld world(scene);
  const int a = world.objectIndex("a");
  const Eigen::Isometry3d at_grasp = world.objectPose(a);
  const Eigen::Vector3d axis =
      linkPoseAt(scene, scene.start, "palm").linear().col(2);  // the approach direction
  std::vector<int> hand;
  for (const char* l : {"palm", "finger1_proximal", "finger1_distal", "finger2_proximal",
                        "finger2_distal", "finger3_proximal", "finger3_distal"})
    hand.push_back(scene.robot->linkIndex(l));
  // the cylinder 10 cm ahead of the grasp point, then closer and closer: as the hand sees it
  // while it moves in along its palm axis
  for (double ahead = 0.10; ahead >= 0.0; ahead -= 0.005) {
    Eigen::Isometry3d pose = at_grasp;
    pose.translation() += ahead * axis;
    world.setObjectPose(a, pose);
    for (int l : hand)
      EXPECT_GT(world.linkObjectDistance(l, a), 0.01)
          << scene.robot->link(l).name << " with the cylinder " << ahead << " m ahead";
  }
  // at the grasp point the fingers are about as far on both sides
  world.setObjectPose(a, at_grasp);
  const double thumb = world.linkObjectDistance(scene.robot->linkIndex("finger3_distal"), a);
  for (const char* l : {"finger1_distal", "finger2_distal"})
    EXPECT_NEAR(world.linkObjectDistance(scene.robot->linkIndex(l), a), thumb, 0.005) << l;
}

}  // namespace
}  // namespace nidplan::sim
