// The measures of thesis 4.3.1 on hand-made trajectories of the planar arm with known answers.

#include "nidplan/motion/trajectory_measures.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

namespace nidplan::motion {
namespace {

const std::string kScenes = std::string(NIDPLAN_TEST_DATA) + "/scenes/";

struct Measures : ::testing::Test {
  Scene scene = Scene::fromFile(kScenes + "planar_objects.yaml");
  KinematicWorld world{scene};
  MeasureSettings settings;
  void SetUp() override {
    settings.distance_link = scene.robot->linkIndex("tip");
    settings.target = scene.object("ball").pose().translation();
    settings.collision_margin = 0.2;
    settings.max_distance = 0.4;
  }
};

TEST_F(Measures, StraightTrajectoryExactValues) {
  // j2 turns from 0 to 0.3 in three equal steps: length 0.3.
  Eigen::MatrixXd q = Eigen::MatrixXd::Zero(4, 3);
  q.col(1) << 0.0, 0.1, 0.2, 0.3;
  TrajectoryMeasures m = measureTrajectory(world, q, 7, settings);
  EXPECT_NEAR(m.l, 0.3, 1e-12);
  EXPECT_EQ(m.i, 7);
  EXPECT_DOUBLE_EQ(m.m, 0.0);
  world.setConfiguration(q.row(3).transpose());
  const Eigen::Vector3d tip = world.kinematics().linkPose(settings.distance_link).translation();
  EXPECT_NEAR(m.d, (tip - settings.target).norm(), 1e-12);
  EXPECT_NEAR(m.d, std::hypot(1.4 - 0.5 - 0.7 * std::cos(0.3), 0.7 * std::sin(0.3)), 1e-12);
  // At t = 0 the tip sphere is 0.12 from the ball, the closest of all pairs at all times.
  EXPECT_NEAR(m.c, 1.0 - 0.12 / 0.2, 1e-9);
  EXPECT_EQ(m.worst_pair, "tip - ball");
  EXPECT_TRUE(m.s);
}

TEST_F(Measures, CollisionAndLimitsFail) {
  Eigen::MatrixXd q = Eigen::MatrixXd::Zero(3, 3);
  q.row(1) << 0.5, 0, 0;  // link2 in the crate
  q.row(2) << scene.robot->dofJoint(0).upper, 0, 0;
  TrajectoryMeasures m = measureTrajectory(world, q, 1, settings);
  EXPECT_GE(m.c, 1.0);
  EXPECT_NE(m.worst_pair.find("crate"), std::string::npos) << m.worst_pair;
  EXPECT_NEAR(m.m, 1.0, 1e-12);  // at the limit exactly
  EXPECT_FALSE(m.s);
}

// Each broken threshold named with its value and its limit, in the order d, c, m, i; none when
// the measures succeed.
TEST(BrokenThresholds, NameEachBrokenLimitWithItsValue) {
  TrajectoryMeasures m;
  m.thresholds.max_distance = 0.05;
  m.thresholds.max_collision = 1.0;
  m.thresholds.max_limits = 1.0;
  m.thresholds.max_iterations = 100;
  m.d = 0.0116;
  m.c = 2.2571;
  m.m = 0.5;
  m.i = 27;
  EXPECT_EQ(m.brokenThresholds(), std::vector<std::string>{"c = 2.257 >= max_collision 1"});
  m.d = 0.07;
  m.m = 1.0;  // at the threshold: eq. 4.20 wants m < theta_m
  m.i = 100;
  EXPECT_EQ(
      m.brokenThresholds(),
      (std::vector<std::string>{"d = 0.0700 m >= max_distance 0.05", "c = 2.257 >= max_collision 1",
                                "m = 1.000 >= max_limits 1", "i = 100 >= max_iterations 100"}));
  EXPECT_EQ(m.brokenText(),
            "d = 0.0700 m >= max_distance 0.05, c = 2.257 >= max_collision 1, m = 1.000 >= "
            "max_limits 1, i = 100 >= max_iterations 100");
  m.d = m.c = m.m = 0.0;
  m.i = 3;
  EXPECT_TRUE(m.brokenThresholds().empty());
}

// measureTrajectory keeps the thresholds it decided s with.
TEST_F(Measures, KeepTheirThresholds) {
  const TrajectoryMeasures m = measureTrajectory(world, Eigen::MatrixXd::Zero(4, 3), 5, settings);
  EXPECT_EQ(m.thresholds.max_distance, 0.4);
  EXPECT_EQ(m.s, m.brokenThresholds().empty());
}

TEST(LimitMeasure, HingeInsideTheMargin) {
  Joint j;
  j.type = JointType::Revolute;
  j.lower = -1.0;
  j.upper = 1.0;
  EXPECT_DOUBLE_EQ(limitMeasure(j, 0.0, 0.1), 0.0);
  EXPECT_NEAR(limitMeasure(j, 0.9, 0.1), 0.5, 1e-12);  // mr = 0.2: (0.9 - 1 + 0.2) / 0.2
  EXPECT_NEAR(limitMeasure(j, -1.1, 0.1), 1.5, 1e-12);
  j.lower = -INFINITY;
  j.upper = INFINITY;
  EXPECT_DOUBLE_EQ(limitMeasure(j, 100.0, 0.1), 0.0);
}

}  // namespace
}  // namespace nidplan::motion
