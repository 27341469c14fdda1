#include "nidplan/sim/grasp_test.h"

#include <gtest/gtest.h>

#include <string>
#include <utility>

#include "nidplan/util/error.h"
#include "sim/scene_builders.h"

namespace nidplan::sim {
namespace {

using testing::openHandAroundCylinder;

// Whichever way the hand is turned (so gravity pulls along the cylinder, across it, or in
// between), the closed fingers hold it through the whole jiggle.
TEST(GraspTest, CylinderBetweenClosedFingersSurvivesAllJiggleSteps) {
  for (const double a6 : {-1.0, 0.0, 1.0}) {
    for (const double a7 : {0.0, 1.6}) {
      PhysicsWorld world(openHandAroundCylinder(a6, a7));
      const GraspTestResult r = GraspTest().run(world, "a");
      EXPECT_EQ(r.closing.touching_fingers, 3) << "a6 = " << a6 << ", a7 = " << a7;
      EXPECT_EQ(r.g, 1000) << "a6 = " << a6 << ", a7 = " << a7;
      EXPECT_TRUE(r.held);
      EXPECT_LT(r.drift, 0.02);
    }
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

// The jiggle is what tests the grasp: fingertips of little friction (0.2 or 0.3 against the
// SDH's 1.5) hold the cylinder at rest for all 1000 steps, but once the hand turns after the
// hold they lose it, so a test that never moved the hand would call such a grasp perfect.
TEST(GraspTest, ALooselyHeldCylinderHoldsAtRestAndFallsInTheJiggle) {
  for (const auto& [a6, friction] : {std::pair{0.0, 0.2}, std::pair{1.0, 0.3}}) {
    SCOPED_TRACE("a6 = " + std::to_string(a6) + ", friction " + std::to_string(friction));
    GraspTestSettings loose;
    loose.fingertip_friction = friction;
    GraspTestSettings at_rest = loose;
    at_rest.jiggle_amplitude = 0.0;  // the hand stays where it closed
    PhysicsWorld still(openHandAroundCylinder(a6));
    const GraspTestResult rest = GraspTest(at_rest).run(still, "a");
    EXPECT_EQ(rest.g, 1000);
    EXPECT_LT(rest.drift, 0.005);
    PhysicsWorld jiggled(openHandAroundCylinder(a6));
    const GraspTestResult r = GraspTest(loose).run(jiggled, "a");
    EXPECT_EQ(r.closing.touching_fingers, 3);
    EXPECT_GT(r.g, loose.hold_steps);  // held through the rest, as above
    EXPECT_LT(r.g, 1000);              // dropped while the hand turned
    EXPECT_FALSE(r.held);
    EXPECT_GT(r.drift, loose.position_threshold);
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
    // squeezed as deep as set, give or take one increment and Bullet's estimate of the depth
    // of a penetration (it jumps by up to 2 mm from one increment to the next)
    const double squeeze = FingerClosingSettings{}.squeeze_depth;
    EXPECT_LE(closest, -squeeze) << f.links[0];
    EXPECT_GT(closest, -squeeze - 0.003) << f.links[0];
    // closed further than open, but short of the limit, the distal link turned back by as
    // much (parallel closing: it stays parallel to the palm axis)
    const int proximal = scene.robot->dofIndex(f.joints[0]);
    const int distal = scene.robot->dofIndex(f.joints[1]);
    EXPECT_GT(c.configuration[proximal], scene.start[proximal]);
    EXPECT_LT(c.configuration[proximal], scene.robot->upperLimits()[proximal]);
    EXPECT_NEAR(c.configuration[proximal] + c.configuration[distal],
                scene.start[proximal] + scene.start[distal], 1e-9);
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
