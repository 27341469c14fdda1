// A robot's fingers read off its URDF: the lwr_sdh's three, and arm6_gripper's two slides,
// which the finger closing then closes onto a cylinder between them.

#include "nidplan/sim/robot_hand.h"

#include <gtest/gtest.h>

#include <memory>

#include "nidplan/sim/finger_closing.h"
#include "nidplan/util/error.h"

namespace nidplan::sim {
namespace {

const std::string kRobots = NIDPLAN_SOURCE_DIR "/primitives/robots/";

TEST(RobotHand, TheSdhKeepsItsOwnFingers) {
  const auto robot = motion::RobotModel::fromFile(kRobots + "lwr_sdh.urdf");
  const std::vector<FingerSpec> f = robotFingers(robot);
  ASSERT_EQ(f.size(), 3u);
  EXPECT_EQ(f[0].joints, sdhFingers()[0].joints);
  EXPECT_EQ(f[2].rates, (std::vector<double>{1.0, -1.0}));
}

TEST(RobotHand, AParallelGrippersSlidesCloseTowardsTheGraspCentre) {
  const auto robot = motion::RobotModel::fromFile(kRobots + "arm6_gripper.urdf");
  const std::vector<FingerSpec> f = robotFingers(robot);
  ASSERT_EQ(f.size(), 2u);
  EXPECT_EQ(f[0].joints, std::vector<std::string>{"finger_left"});
  EXPECT_EQ(f[0].links, std::vector<std::string>{"left_finger"});
  EXPECT_EQ(f[0].rates, std::vector<double>{-1.0});  // opening is +: closing is -
  EXPECT_EQ(f[1].joints, std::vector<std::string>{"finger_right"});
  EXPECT_EQ(f[1].rates, std::vector<double>{-1.0});
  EXPECT_THROW(robotFingers(robot, "grasp_center"), util::InputError);  // nothing below it
  EXPECT_THROW(robotFingers(robot, "no_such_link"), util::InputError);
}

TEST(RobotHand, TheGripperClosesOnACylinderBetweenItsFingers) {
  auto robot = std::make_shared<const motion::RobotModel>(
      motion::RobotModel::fromFile(kRobots + "arm6_gripper.urdf"));
  // the arm upright (q = 0): the grasp centre at 1.19 m over the base; a 3 cm cylinder there,
  // its axis along the palm's x
  motion::Kinematics kin(*robot);
  Eigen::VectorXd q = Eigen::VectorXd::Zero(robot->dof());
  q[robot->dofIndex("finger_left")] = q[robot->dofIndex("finger_right")] = 0.045;
  kin.update(q);
  motion::SceneObject cyl;
  cyl.name = "cyl";
  cyl.role = motion::ObjectRole::Target;
  cyl.shape.kind = motion::CollisionShape::Kind::Cylinder;
  cyl.shape.size = {0.03, 0.15, 0};
  cyl.shape.origin = kin.linkPose(robot->linkIndex("grasp_center"));
  cyl.shape.origin.linear() =
      cyl.shape.origin.linear() * Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitY()).matrix();
  PhysicsSettings no_gravity;
  no_gravity.gravity.setZero();
  PhysicsWorld world(robot, Eigen::Isometry3d::Identity(), {cyl}, no_gravity);
  world.resetConfiguration(q);
  world.resetConfiguration(q);
  const FingerClosingResult r = closeFingers(world, "cyl");
  EXPECT_EQ(r.touching_fingers, 2);
  // each pad stops at the cylinder: 3 cm from the middle, pressed in by the squeeze
  for (const char* j : {"finger_left", "finger_right"}) {
    EXPECT_NEAR(r.configuration[robot->dofIndex(j)], 0.03, 0.004) << j;
    EXPECT_LT(r.configuration[robot->dofIndex(j)], 0.0305) << j;
  }
}

TEST(RobotHand, LettingGoOpensEachFingerAgainstItsClosing) {
  const auto robot = motion::RobotModel::fromFile(kRobots + "arm6_gripper.urdf");
  Eigen::VectorXd q = Eigen::VectorXd::Zero(robot.dof());
  q[robot.dofIndex("finger_left")] = 0.028;
  q[robot.dofIndex("finger_right")] = 0.055;
  const auto open = openedFingers(robot, q);
  ASSERT_EQ(open.size(), 2u);
  EXPECT_NEAR(open.at("finger_left"), 0.038, 1e-12);
  EXPECT_NEAR(open.at("finger_right"), 0.06, 1e-12);  // at its limit
}

}  // namespace
}  // namespace nidplan::sim
