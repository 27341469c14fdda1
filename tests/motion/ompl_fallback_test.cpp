// The OMPL fallback: its motion resolution bound, and the case it exists for: AICO stuck on an
// obstacle in a local optimum while RRTConnect finds a collision-free path.

#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <string>

#include "nidplan/motion/aico.h"
#include "nidplan/motion/motion_planner.h"
#include "nidplan/motion/ompl_planner.h"
#include "nidplan/motion/position_task.h"
#include "nidplan/motion/proximity_task.h"
#include "nidplan/motion/trajectory_measures.h"
#include "nidplan/util/error.h"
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

TEST(OmplFallback, OptionsAreSetByNameWithinTheirRanges) {
  OmplOptions o;
  util::ParameterSet parameters = o.parameters();
  for (const util::Parameter& p : parameters) {
    EXPECT_LE(p.min, p.value()) << p.name;
    EXPECT_LE(p.value(), p.max) << p.name;
  }
  parameters.set("time_limit", 5.0);
  parameters.set("shortcut_attempts", 10);
  parameters.set("range", 0.3);
  parameters.set("via_points", 0);
  EXPECT_EQ(o.time_limit, 5.0);
  EXPECT_EQ(o.shortcut_attempts, 10);
  EXPECT_EQ(o.range, 0.3);
  EXPECT_FALSE(o.via_points);
  EXPECT_THROW(parameters.set("time_limit", 0.0), util::InputError);
  EXPECT_THROW(parameters.set("shortcut_attempts", 1.5), util::InputError);
  EXPECT_THROW(parameters.set("via_points", 2), util::InputError);
  EXPECT_THROW(parameters.set("seed", 1.0), util::InputError);  // not a planner setting
  EXPECT_EQ(o.time_limit, 5.0);                                 // a refused value changes nothing
}

// NAME=VALUE as the command line and the benchmark give settings.
TEST(OmplFallback, SettingsAreReadAsNameEqualsNumber) {
  OmplOptions o;
  util::ParameterSet parameters = o.parameters();
  parameters.setFromString("time_limit=2.5");
  parameters.setFromString("range=1e-2");
  parameters.setFromString("via_points=false");
  EXPECT_EQ(o.time_limit, 2.5);
  EXPECT_EQ(o.range, 0.01);
  EXPECT_FALSE(o.via_points);
  for (const char* bad : {"time_limit", "=2", "time_limit=", "time_limit=2s", "range=abc"})
    EXPECT_THROW(parameters.setFromString(bad), util::InputError) << bad;
  try {
    parameters.setFromString("range=abc");
  } catch (const util::InputError& e) {
    EXPECT_STREQ(e.what(), "parameter 'range' of OMPL: 'abc' is not a number");
  }
  EXPECT_EQ(o.range, 0.01);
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

// A thick wall between the stretched arm and the target (planar_thick_wall.yaml), and a reach
// whose costs keep AICO from jumping it (planar_reach_thick_wall.yaml): W = 200 per joint over
// 100 steps, end precision 1e2, collision precision 1e3 over a 12 cm margin. The states come
// down to the wall's face, where the collision cost holds them: the target pulls the tip
// almost straight into the face, so nothing slides it round the wall's end. The last state
// alone cannot jump to the target (planar_wall.yaml's case, with W = 1): that step of about
// 1.1 rad would cost W |dq|^2 ~ 260, more than the end error 1e2 d^2 ~ 77 it would remove. So
// AICO converges, free, in front of the wall: a local optimum. The fallback's goal is an IK
// solve of the end tasks, a single step with nothing in between, which lands behind the wall;
// RRTConnect folds the arm inside the wall's end to get there.
struct BeforeTheThickWall : ::testing::Test {
  Scene scene = Scene::fromFile(kScenes + "planar_thick_wall.yaml");
  MotionPrimitive reach = MotionPrimitive::fromFile(kScenes + "planar_reach_thick_wall.yaml");
  PrimitiveInstance inst = reach.instantiate(scene, {});
  KinematicWorld world{scene};
  const int tip = scene.robot->linkIndex("tip");
  const double step = jointStepForClearance(*scene.robot, 0.01);

  // The tip's distance from the wall's mid-plane, positive on the start's side.
  double tipSide(const Eigen::VectorXd& q) {
    world.setConfiguration(q);
    const Eigen::Vector3d p = world.kinematics().pointPosition(tip, Eigen::Vector3d::Zero());
    return (scene.object("wall").pose().inverse() * p).y();
  }
  double halfThickness() const { return 0.5 * scene.object("wall").shape.size.y(); }
  double collisionMargin() const {
    for (const Task& task : inst.problem.tasks)
      if (const auto* map = dynamic_cast<const ProximityTask*>(task.map.get()))
        return map->margin();
    return 0.0;
  }
};

TEST_F(BeforeTheThickWall, AicoStopsInFrontOfItInALocalOptimum) {
  const int T = inst.problem.horizon;
  ASSERT_EQ(T, 100);
  ASSERT_GT(tipSide(inst.problem.start), halfThickness());
  ASSERT_LT((scene.object("wall").pose().inverse() * inst.measures.target).y(), -halfThickness());

  AicoResult aico = Aico().solve(world, inst.problem);
  EXPECT_TRUE(aico.converged) << aico.iterations;
  for (int t = 0; t <= T; ++t) {
    world.setConfiguration(aico.trajectory.row(t).transpose());
    EXPECT_FALSE(world.collisions().anyCollision()) << t;
  }
  // It did not cross the wall between two states either.
  EXPECT_TRUE(trajectoryIsFree(world, aico.trajectory, step));
  TrajectoryMeasures m = measureTrajectory(world, aico.trajectory, aico.iterations, inst.measures);
  EXPECT_GT(m.d, 10 * inst.measures.max_distance);
  EXPECT_FALSE(m.s);
  // Its tip is still on the start's side, held within the collision margin of the wall.
  const Eigen::VectorXd end = aico.trajectory.row(T).transpose();
  EXPECT_GT(tipSide(end), halfThickness());
  world.setConfiguration(end);
  const int wall = world.collisions().objectBody("wall");
  bool held = false;
  for (const auto& [pair, p] : world.collisions().closePairs(collisionMargin())) {
    EXPECT_GT(p.distance, 0.0);
    held = held || pair.b == wall;
  }
  EXPECT_TRUE(held);

  // The wall is what stops it: without it, the same problem reaches the target.
  Scene open = scene;
  open.objects.clear();
  KinematicWorld free_world(open);
  AicoResult unblocked = Aico().solve(free_world, inst.problem);
  EXPECT_TRUE(unblocked.converged);
  EXPECT_LT(
      measureTrajectory(free_world, unblocked.trajectory, unblocked.iterations, inst.measures).d,
      inst.measures.max_distance);
}

TEST_F(BeforeTheThickWall, FallbackFindsAFreePathRoundIt) {
  OmplOptions options;
  options.seed = 17;
  MotionPlan plan =
      makeMotionPlanner("aico+ompl", {AicoOptions{}, options})->plan(reach, scene, {});
  EXPECT_GT(plan.aico.iterations, 0);  // AICO ran first
  EXPECT_TRUE(plan.planner == "ompl" || plan.planner == "ompl+aico") << plan.planner;
  ASSERT_TRUE(plan.ompl.solved) << plan.ompl.message;
  ASSERT_EQ(plan.trajectory.rows(), inst.problem.horizon + 1);
  EXPECT_TRUE(plan.collision_free);
  EXPECT_TRUE(plan.measures.s) << "d " << plan.measures.d << " c " << plan.measures.c << " "
                               << plan.measures.worst_pair;
  EXPECT_LT(plan.measures.d, inst.measures.max_distance);
  EXPECT_LT(plan.measures.c, 1.0);
  // Free between the states too, at a finer step than the planner's, and behind the wall.
  EXPECT_TRUE(trajectoryIsFree(world, plan.trajectory, 0.25 * step));
  EXPECT_LT(tipSide(plan.trajectory.row(inst.problem.horizon).transpose()), -halfThickness());
  // The same seed gives the same plan.
  MotionPlan again =
      makeMotionPlanner("aico+ompl", {AicoOptions{}, options})->plan(reach, scene, {});
  EXPECT_EQ(again.planner, plan.planner);
  EXPECT_EQ(again.trajectory, plan.trajectory);
}

}  // namespace
}  // namespace nidplan::motion
