#include "nidplan/sim/grasp_test.h"

#include <gtest/gtest.h>

#include "nidplan/util/error.h"
#include "sim/scene_builders.h"

namespace nidplan::sim {
namespace {

using testing::openHandAroundCylinder;

TEST(GraspTest, CylinderBetweenClosedFingersSurvivesAllJiggleSteps) {
  for (const double a6 : {0.0, 1.0}) {
    PhysicsWorld world(openHandAroundCylinder(a6));
    const GraspTestResult r = GraspTest().run(world, "a");
    EXPECT_EQ(r.closing.touching_fingers, 3) << "a6 = " << a6;
    EXPECT_EQ(r.g, 1000) << "a6 = " << a6;
    EXPECT_TRUE(r.held);
    EXPECT_LT(r.drift, 0.02);
  }
}

TEST(GraspTest, OpenHandDropsTheCylinderAtOnce) {
  for (const double a6 : {0.0, 1.0}) {
    PhysicsWorld world(openHandAroundCylinder(a6));
    GraspTestSettings open;
    open.close_fingers = false;
    const GraspTestResult r = GraspTest(open).run(world, "a");
    // falling 2 cm takes 0.064 s: about 7 steps of 10 ms
    EXPECT_LT(r.g, 20) << "a6 = " << a6;
    EXPECT_FALSE(r.held);
    EXPECT_GT(r.drift, 0.02);
    EXPECT_EQ(r.closing.configuration.size(), 0);
  }
}

TEST(GraspTest, FingersCloseUntilTheyTouchAndPressSlightly) {
  const motion::Scene scene = openHandAroundCylinder();
  PhysicsWorld world(scene);
  const FingerClosingResult c = closeFingers(world, "a");
  ASSERT_EQ(c.touching.size(), 3u);
  EXPECT_EQ(c.touching_fingers, 3);
  EXPECT_EQ(world.configuration(), c.configuration);
  const int a = world.objectIndex("a");
  for (const FingerSpec& f : sdhFingers()) {
    double closest = 1.0;
    for (const std::string& l : f.links)
      closest = std::min(closest, world.linkObjectDistance(scene.robot->linkIndex(l), a));
    // squeezed 1 mm deep, within one closing increment
    EXPECT_LE(closest, -0.001) << f.links[0];
    EXPECT_GT(closest, -0.003) << f.links[0];
    // closed further than open, but short of the limit
    const int proximal = scene.robot->dofIndex(f.joints[0]);
    EXPECT_GT(c.configuration[proximal], -0.4);
    EXPECT_LT(c.configuration[proximal], scene.robot->upperLimits()[proximal]);
  }
  // the arm did not move
  EXPECT_EQ(c.configuration.head(7), scene.start.head(7));
}

TEST(GraspTest, JiggleStartsFromRestAndStaysWithinItsAmplitude) {
  const GraspTest test;
  EXPECT_TRUE(test.jiggleRotation(0).isApprox(Eigen::Matrix3d::Identity()));
  for (int s = 0; s < 900; s += 7) {
    const Eigen::AngleAxisd turn(test.jiggleRotation(s));
    EXPECT_LE(std::abs(turn.angle()), 0.5 * std::sqrt(2.0) + 1e-9);
  }
  EXPECT_FALSE(test.jiggleRotation(25).isApprox(Eigen::Matrix3d::Identity()));
}

TEST(GraspTest, RejectsBadSettingsAndUnknownObjects) {
  GraspTestSettings s;
  s.hold_steps = 2000;
  EXPECT_THROW(GraspTest{s}, util::InputError);
  s = GraspTestSettings{};
  s.max_steps = 1000000;
  EXPECT_THROW(GraspTest{s}, util::InputError);
  s = GraspTestSettings{};
  s.position_threshold = 0.0;
  EXPECT_THROW(GraspTest{s}, util::InputError);
  PhysicsWorld world(openHandAroundCylinder());
  EXPECT_THROW(GraspTest().run(world, "nothing"), util::InputError);
  s = GraspTestSettings{};
  s.hand_root = "no_link";
  EXPECT_THROW(GraspTest(s).run(world, "a"), util::InputError);
  FingerClosingSettings bad;
  bad.angle_step = 0.0;
  EXPECT_THROW(closeFingers(world, "a", bad), util::InputError);
}

}  // namespace
}  // namespace nidplan::sim
