// The OMPL fallback: its motion resolution bound, and the case it exists for: AICO stuck on an
// obstacle in a local optimum while RRTConnect finds a collision-free path.

#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <string>

#include "nidplan/motion/aico.h"
#include "nidplan/motion/ompl_planner.h"
#include "nidplan/motion/position_task.h"
#include "nidplan/motion/proximity_task.h"
#include "nidplan/motion/trajectory_measures.h"
#include "nidplan/util/random.h"

namespace nidplan::motion {
namespace {

const std::string kScenes = std::string(NIDPLAN_TEST_DATA) + "/scenes/";

TEST(OmplFallback, JointStepBoundsEveryPointsMotion) {
  Scene scene = Scene::fromFile(kScenes + "planar_wall.yaml");
  const RobotModel& robot = *scene.robot;
  // Reaches beyond j1, j2, j3: 1.23, 0.73 and 0.33 m (to the tip sphere's far side).
  const double step = jointStepForClearance(robot, 0.01);
  EXPECT_NEAR(step, 0.01 / std::sqrt(1.23 * 1.23 + 0.73 * 0.73 + 0.33 * 0.33), 1e-12);
  Kinematics a(robot), b(robot);
  util::Rng rng(3);
  const int tip = robot.linkIndex("tip");
  for (int trial = 0; trial < 200; ++trial) {
    Eigen::Vector3d q(rng.uniform(-3, 3), rng.uniform(-2.6, 2.6), rng.uniform(-2.6, 2.6));
    Eigen::Vector3d dq(rng.normal(), rng.normal(), rng.normal());
    a.update(q);
    b.update(q + dq.normalized() * step);
    // The farthest point: the tip sphere's surface.
    const Eigen::Vector3d p(0.03, 0, 0);
    EXPECT_LE((a.pointPosition(tip, p) - b.pointPosition(tip, p)).norm(), 0.01 + 1e-12);
  }
  EXPECT_DOUBLE_EQ(thinnestBody(CollisionWorld(robot, scene.objects)), 0.04);
}

struct BehindTheWall : ::testing::Test {
  Scene scene = Scene::fromFile(kScenes + "planar_wall.yaml");
  KinematicWorld world{scene};
  const int T = 40;
  const Eigen::Vector3d target{1.2 * std::cos(-M_PI / 3), 1.2 * std::sin(-M_PI / 3), 0.1};
  const Eigen::Vector3d goal{-M_PI / 3, 0, 0};  // the tip on the target

  MotionProblem reach() const {
    MotionProblem p;
    p.horizon = T;
    p.start = Eigen::Vector3d::Zero();
    p.step_metric = Eigen::Matrix3d::Identity();
    p.tasks.push_back({"position", std::make_shared<PositionTask>(scene.robot->linkIndex("tip")),
                       schedule::fixedTarget(T, target), schedule::midEnd(T, 1e-2, 1e3)});
    p.tasks.push_back({"collision", std::make_shared<ProximityTask>(0.05),
                       schedule::fixedTarget(T, Eigen::VectorXd::Zero(1)),
                       schedule::constant(T, 1e2)});
    return p;
  }
  MeasureSettings measures() const {
    MeasureSettings m;
    m.distance_link = scene.robot->linkIndex("tip");
    m.target = target;
    m.collision_margin = 0.01;
    m.max_distance = 0.05;
    return m;
  }
};

// AICO's costs see the states only: pulled at the target, its plan crosses the thin wall
// between two time steps (every state is free, so the thesis's c measure, taken at the states,
// does not notice). The fallback's segment check finds the crossing, and RRTConnect goes round
// by folding the arm inside the wall's end.
TEST_F(BehindTheWall, AicoCrossesTheWallBetweenStatesAndRrtConnectGoesRound) {
  AicoResult aico = Aico().solve(world, reach());
  const double step = jointStepForClearance(*scene.robot, 0.01);
  for (int t = 0; t <= T; ++t) {
    world.setConfiguration(aico.trajectory.row(t).transpose());
    EXPECT_FALSE(world.collisions().anyCollision()) << t;
  }
  EXPECT_FALSE(trajectoryIsFree(world, aico.trajectory, step));

  OmplOptions options;
  options.seed = 17;
  OmplResult rrt = planJointPath(world, Eigen::Vector3d::Zero(), goal, T, options);
  ASSERT_TRUE(rrt.solved) << rrt.message;
  ASSERT_EQ(rrt.trajectory.rows(), T + 1);
  EXPECT_EQ(rrt.trajectory.row(0), Eigen::RowVector3d::Zero());
  EXPECT_LT((rrt.trajectory.row(T) - goal.transpose()).norm(), 1e-12);
  TrajectoryMeasures om = measureTrajectory(world, rrt.trajectory, 0, measures());
  EXPECT_TRUE(om.s) << "d " << om.d << " c " << om.c << " " << om.worst_pair;
  // Free between the resampled states too, at a finer step than the planner's.
  EXPECT_TRUE(trajectoryIsFree(world, rrt.trajectory, 0.25 * step));
  // The same seed gives the same path.
  OmplResult again = planJointPath(world, Eigen::Vector3d::Zero(), goal, T, options);
  ASSERT_TRUE(again.solved);
  EXPECT_EQ(again.trajectory, rrt.trajectory);
}

TEST_F(BehindTheWall, CollidingGoalIsRefused) {
  OmplResult r =
      planJointPath(world, Eigen::Vector3d::Zero(), Eigen::Vector3d(-0.52, 0, 0), T, OmplOptions());
  EXPECT_FALSE(r.solved);
  EXPECT_NE(r.message.find("goal"), std::string::npos);
}

}  // namespace
}  // namespace nidplan::motion
