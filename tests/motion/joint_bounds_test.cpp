// The planner's joint bounds: a configuration outside them is named with its joint, clamped
// into them, and refused by the fallback with that name rather than with a time-out.

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "nidplan/motion/ompl_planner.h"

namespace nidplan::motion {
namespace {

const std::string kScenes = std::string(NIDPLAN_TEST_DATA) + "/scenes/";

TEST(JointBounds, OutsideIsNamedAndClamped) {
  const Scene scene = Scene::fromFile(kScenes + "planar_wall.yaml");
  const RobotModel& robot = *scene.robot;  // j1 within +-2.9671, j2 and j3 within +-2.618
  EXPECT_EQ(outsideBounds(robot, Eigen::Vector3d(2.9671, -2.618, 0)), "");
  const std::string outside = outsideBounds(robot, Eigen::Vector3d(0, 0, 2.7));
  EXPECT_EQ(outside.rfind("j3 = 2.7 outside [-2.618, 2.618]", 0), 0u) << outside;
  const Eigen::VectorXd clamped = clampToBounds(robot, Eigen::Vector3d(3.5, -2.7, 0.25));
  EXPECT_EQ(clamped, Eigen::Vector3d(2.9671, -2.618, 0.25));
  EXPECT_EQ(outsideBounds(robot, clamped), "");
  EXPECT_EQ(outsideBounds(robot, Eigen::Vector2d(0, 0)),
            "the configuration has 2 joints, the robot 3");
}

// A continuous joint has no limits: the planner samples it in [-pi, pi], and a value beyond is
// the same pose a turn away, wrapped rather than clamped.
TEST(JointBounds, ContinuousJointsWrapIntoHalfATurnEachWay) {
  const RobotModel robot =
      RobotModel::fromFile(std::string(NIDPLAN_TEST_DATA) + "/robots/mixed_joints.urdf");
  ASSERT_EQ(robot.dof(), 4);  // j_rev [-1.5, 1.5], j_pri [-0.2, 0.3], j_con, j_rev2 [-1.5, 1.5]
  ASSERT_EQ(robot.dofJoint(2).name, "j_con");
  const Eigen::Vector4d q(2.0, 0.5, 3.5, -0.25);
  const std::string outside = outsideBounds(robot, q);
  EXPECT_EQ(outside.rfind("j_rev = 2 outside [-1.5, 1.5]", 0), 0u) << outside;
  const Eigen::VectorXd in = clampToBounds(robot, q);
  EXPECT_EQ(in[0], 1.5);
  EXPECT_EQ(in[1], 0.3);
  EXPECT_NEAR(in[2], 3.5 - 2 * M_PI, 1e-15);
  EXPECT_EQ(in[3], -0.25);
  EXPECT_EQ(outsideBounds(robot, in), "");
  EXPECT_EQ(outsideBounds(robot, Eigen::Vector4d(0, 0, 3.5, 0)),
            "j_con = 3.5 outside [-3.14159, 3.14159]");
}

TEST(JointBounds, FallbackRefusesAGoalOutsideThemByName) {
  const Scene scene = Scene::fromFile(kScenes + "planar_wall.yaml");
  KinematicWorld world(scene);
  // Free of the wall (the arm folded back the other way) but beyond j2's limit.
  const OmplResult r =
      planJointPath(world, Eigen::Vector3d::Zero(), Eigen::Vector3d(0.5, 2.7, 0), 20, {});
  EXPECT_FALSE(r.solved);
  EXPECT_EQ(r.message,
            "the goal configuration is outside the joint bounds: j2 = 2.7 outside "
            "[-2.618, 2.618]");
  const OmplResult s =
      planJointPath(world, Eigen::Vector3d(-3.0, 0, 0), Eigen::Vector3d::Zero(), 20, {});
  EXPECT_FALSE(s.solved);
  EXPECT_NE(s.message.find("the start configuration is outside the joint bounds: j1"),
            std::string::npos)
      << s.message;
}

}  // namespace
}  // namespace nidplan::motion
