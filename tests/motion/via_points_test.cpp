// Via points of the OMPL fallback: where the task windows end, the inverse kinematics at such a
// step, the path through them, and a grasp whose fallback path keeps the pre-grasp approach.

#include "nidplan/motion/via_points.h"

#include <gtest/gtest.h>

#include <memory>
#include <string>

#include "nidplan/motion/motion_planner.h"
#include "nidplan/motion/motion_report.h"
#include "nidplan/motion/position_task.h"
#include "nidplan/motion/posture_task.h"

namespace nidplan::motion {
namespace {

const std::string kScenes = std::string(NIDPLAN_TEST_DATA) + "/scenes/";
const std::string kPrimitives = std::string(NIDPLAN_SOURCE_DIR) + "/primitives/";

Task withPrecisions(const Eigen::VectorXd& rho) {
  const int T = static_cast<int>(rho.size()) - 1;
  return {"posture", std::make_shared<PostureTask>(std::vector<int>{0, 1, 2}, 3),
          schedule::fixedTarget(T, Eigen::Vector3d::Zero()), rho};
}

TEST(ViaTimes, AreTheLastStepsOfWindowsThatEndBeforeTheHorizon) {
  MotionProblem p;
  p.horizon = 10;
  p.start = Eigen::Vector3d::Zero();
  p.step_metric = Eigen::Matrix3d::Identity();
  Eigen::VectorXd two_windows = Eigen::VectorXd::Zero(11);
  two_windows.segment(2, 3).setConstant(1.0);  // steps 2..4
  two_windows[7] = 5.0;                        // step 7 alone
  Eigen::VectorXd late = Eigen::VectorXd::Zero(11);
  late.segment(3, 2).setConstant(1.0);  // steps 3..4: ends where the first window does
  p.tasks = {withPrecisions(two_windows), withPrecisions(late),
             withPrecisions(schedule::midEnd(10, 1e-2, 1e3)),
             withPrecisions(schedule::finalWindow(10, 1.0, 0.3))};
  EXPECT_EQ(viaTimes(p), (std::vector<int>{4, 7}));
  // A window that reaches the horizon is an end task, not a via point.
  p.tasks = {withPrecisions(schedule::finalWindow(10, 1.0, 0.3))};
  EXPECT_TRUE(viaTimes(p).empty());
}

TEST(ViaTimes, OfTheGraspAreTheEndsOfItsTwoApproachWindows) {
  const MotionPrimitive grasp = MotionPrimitive::fromFile(kPrimitives + "grasp_cylinder.yaml");
  const Scene scene = Scene::fromFile(kPrimitives + "scenarios/grasp_1.yaml");
  const PrimitiveInstance inst = grasp.instantiate(scene, grasp.defaultBindings(scene));
  // approach: from 0.6 to 0.75 of T = 100; approach_near: from 0.85 to 0.9.
  EXPECT_EQ(viaTimes(inst.problem), (std::vector<int>{75, 90}));
}

struct PlanarVia : ::testing::Test {
  Scene scene = Scene::fromFile(kScenes + "planar_free.yaml");
  KinematicWorld world{scene};
};

TEST_F(PlanarVia, PathReachesEachConfigurationAtItsStep) {
  const std::vector<Eigen::VectorXd> way{Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(0.4, 0.3, 0),
                                         Eigen::Vector3d(0.8, -0.2, 0.3)};
  OmplOptions o;
  o.seed = 3;
  const OmplResult r = planJointPathVia(world, way, {0, 7, 20}, o);
  ASSERT_TRUE(r.solved) << r.message;
  ASSERT_EQ(r.trajectory.rows(), 21);
  EXPECT_EQ(r.via_times, (std::vector<int>{7}));
  for (int k : {0, 1, 2}) {
    const int t = std::vector<int>{0, 7, 20}[k];
    EXPECT_TRUE(r.trajectory.row(t).transpose().isApprox(way[k], 1e-12)) << "t " << t;
  }
  // Within a stretch the states are evenly spaced in joint space (a free straight line).
  const double first = (r.trajectory.row(1) - r.trajectory.row(0)).norm();
  EXPECT_NEAR((r.trajectory.row(7) - r.trajectory.row(6)).norm(), first, 1e-9);
  EXPECT_NEAR(first, (way[1] - way[0]).norm() / 7, 1e-9);
  EXPECT_NEAR((r.trajectory.row(20) - r.trajectory.row(19)).norm(), (way[2] - way[1]).norm() / 13,
              1e-9);
}

TEST_F(PlanarVia, FailingStretchIsNamedAndBadTimesAreRefused) {
  // The middle configuration is outside joint 2's limits.
  const std::vector<Eigen::VectorXd> way{Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(0, 9, 0),
                                         Eigen::Vector3d(0.5, 0, 0)};
  const OmplResult r = planJointPathVia(world, way, {0, 5, 10}, {});
  EXPECT_FALSE(r.solved);
  EXPECT_EQ(r.trajectory.size(), 0);
  EXPECT_NE(r.message.find("goal configuration is outside the joint bounds"), std::string::npos)
      << r.message;
  EXPECT_NE(r.message.find("(steps 0 to 5)"), std::string::npos) << r.message;
  EXPECT_THROW(planJointPathVia(world, way, {0, 5, 5}, {}), std::invalid_argument);
  EXPECT_THROW(planJointPathVia(world, way, {1, 5, 9}, {}), std::invalid_argument);
  EXPECT_THROW(planJointPathVia(world, way, {0, 5}, {}), std::invalid_argument);
}

TEST_F(PlanarVia, ConfigurationAtSolvesTheTasksOfThatStep) {
  MotionProblem p;
  p.horizon = 10;
  p.start = Eigen::Vector3d::Zero();
  p.step_metric = Eigen::Matrix3d::Identity();
  Eigen::VectorXd window = Eigen::VectorXd::Zero(11);
  window.segment(3, 3).setConstant(1e3);
  Eigen::MatrixXd targets = schedule::fixedTarget(10, Eigen::Vector3d(0.3, -0.2, 0.4));
  targets.row(10) = Eigen::RowVector3d(9, 9, 9);  // not the target at step 5
  p.tasks = {
      {"posture", std::make_shared<PostureTask>(std::vector<int>{0, 1, 2}, 3), targets, window}};
  Eigen::VectorXd q;
  ASSERT_TRUE(configurationAt(world, p, 5, p.start, {}, 1, 0, &q));
  EXPECT_TRUE(q.isApprox(Eigen::Vector3d(0.3, -0.2, 0.4), 1e-3)) << q.transpose();
  // At step 8 no task is on: the solution stays where it starts.
  ASSERT_TRUE(configurationAt(world, p, 8, Eigen::Vector3d(0.1, 0.1, 0.1), {}, 1, 0, &q));
  EXPECT_TRUE(q.isApprox(Eigen::Vector3d(0.1, 0.1, 0.1), 1e-9)) << q.transpose();
}

// A via configuration that is free but cannot be reached: the stretched arm's tip in a cage
// that only link3, thinner than the tip, enters. The path through it fails, and the direct one
// to the goal is taken with the collision checks left.
TEST(ViaPoints, UnreachableViaConfigurationFallsBackToTheDirectPath) {
  const Scene scene = Scene::fromFile(kScenes + "planar_tip_cage.yaml");
  KinematicWorld world(scene);
  const Eigen::Vector3d start(1.0, 0, 0), caged(0, 0, 0), goal(2.0, 0, 0);
  world.setConfiguration(caged);
  ASSERT_FALSE(world.collisions().anyCollision());  // free, in a free pocket of its own
  OmplOptions o;
  o.checks = 20000;
  const OmplResult via = planJointPathVia(world, {start, caged, goal}, {0, 10, 20}, o);
  EXPECT_FALSE(via.solved);
  EXPECT_NE(via.message.find("(steps 0 to 10)"), std::string::npos) << via.message;
  // The first stretch keeps half a stretch's share back for the second, and stops at its
  // budget, whatever the machine's speed: within one RRTConnect iteration of it.
  EXPECT_NE(via.message.find("within 15000 collision checks"), std::string::npos) << via.message;
  EXPECT_GE(via.checks, 15000);
  EXPECT_LT(via.checks, 15000 + 200);
  EXPECT_EQ(planJointPathVia(world, {start, caged, goal}, {0, 10, 20}, o).checks, via.checks);
  const OmplResult r = planJointPathThrough(world, {start, caged, goal}, {0, 10, 20}, o);
  ASSERT_TRUE(r.solved) << r.message;
  EXPECT_LE(r.checks, o.checks + 200);  // the direct path had what the stretches left
  EXPECT_TRUE(r.via_times.empty());
  ASSERT_EQ(r.trajectory.rows(), 21);
  EXPECT_TRUE(r.trajectory.row(20).transpose().isApprox(goal, 1e-12));
}

// OMPL alone on a grasp: its path passes the pre-grasp points at the ends of their windows, and
// so the hand comes in along its axis instead of sweeping sideways into the cylinder.
TEST(ViaPoints, GraspFallbackPathPassesThePreGraspPoints) {
  const MotionPrimitive grasp = MotionPrimitive::fromFile(kPrimitives + "grasp_cylinder.yaml");
  const Scene scene = Scene::fromFile(kPrimitives + "scenarios/grasp_1.yaml");
  const PrimitiveInstance inst = grasp.instantiate(scene, grasp.defaultBindings(scene));
  OmplOptions ompl;
  ompl.time_limit = 30;  // RRTConnect takes well under a second; room for a loaded machine
  const MotionPlan plan = makeMotionPlanner("ompl", {AicoOptions{}, ompl})
                              ->plan(grasp, scene, grasp.defaultBindings(scene));
  ASSERT_EQ(plan.planner, "ompl") << plan.ompl.message;
  EXPECT_EQ(plan.ompl.via_times, (std::vector<int>{75, 90}));
  EXPECT_TRUE(plan.collision_free);
  EXPECT_LT(plan.measures.d, 0.05);
  KinematicWorld world(scene);
  const int hand = scene.robot->linkIndex("grasp_center");
  const Eigen::Vector3d target = inst.measures.target;
  // The grasp point 8 cm back at t = 75, 3 cm back at t = 90 (the approach tasks' points).
  for (const auto& [t, back] : {std::pair<int, double>{75, 0.10}, {90, 0.05}}) {
    world.setConfiguration(plan.trajectory.row(t).transpose());
    const Eigen::Vector3d p = world.kinematics().pointPosition(hand, Eigen::Vector3d(0, 0, back));
    EXPECT_LT((p - target).norm(), 0.01) << "t " << t;
  }
  EXPECT_NE(measuresJson(plan).find("\"via_times\": [75, 90]"), std::string::npos);
}

}  // namespace
}  // namespace nidplan::motion
