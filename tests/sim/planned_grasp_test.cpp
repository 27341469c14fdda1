// The grasp primitive executed in Bullet (thesis 4.3.1 and 5.1): with the hand-tuned precisions
// the hand comes in along its approach axis, leaves every object where it stood, two fingers
// close on the cylinder from opposite sides, and the grasp survives the whole jiggle test.

#include <gtest/gtest.h>

#include "nidplan/motion/motion_planner.h"
#include "nidplan/motion/motion_report.h"
#include "nidplan/sim/execution.h"
#include "nidplan/sim/grasp_test.h"
#include "nidplan/sim/observed_state.h"
#include "nidplan/sim/physics_world.h"

namespace nidplan::sim {
namespace {

const std::string kPrimitives = NIDPLAN_SOURCE_DIR "/primitives/";

// AICO alone: deterministic, and in grasp_1 it needs no fallback with these precisions.
motion::MotionPlan planTunedGrasp(const motion::Scene& scene) {
  motion::MotionPrimitive grasp =
      motion::MotionPrimitive::fromFile(kPrimitives + "grasp_cylinder.yaml");
  motion::applyPrecisionsFile(grasp, kPrimitives + "grasp_cylinder.tuned-by-hand.yaml");
  return motion::makeMotionPlanner("aico")->plan(grasp, scene, grasp.defaultBindings(scene));
}

TEST(PlannedGrasp, TunedGraspInGrasp1DisturbsNothingAndHolds) {
  const motion::Scene scene = motion::Scene::fromFile(kPrimitives + "scenarios/grasp_1.yaml");
  const motion::MotionPlan plan = planTunedGrasp(scene);
  ASSERT_TRUE(plan.measures.s) << "d " << plan.measures.d << " c " << plan.measures.c;

  PhysicsWorld world(scene);
  const ExecutionResult r = executeTrajectory(world, plan.trajectory);
  for (const ObjectOutcome& o : r.objects) {
    EXPECT_LT(o.max_displacement, 0.01) << o.name;
    EXPECT_FALSE(o.knocked_over) << o.name;
  }
  const GraspTestResult g = GraspTest().run(world, "cyl1");
  EXPECT_GE(g.closing.touching_fingers, 2);
  EXPECT_EQ(g.g, 1000);
  EXPECT_TRUE(g.held);
  // the closed hand in the scene: fingers press on the cylinder from opposite sides
  world.refreshContacts();
  EXPECT_TRUE(heldByFingers(world, world.objectIndex("cyl1"), ObservationSettings{}));
}

// The same grasp pose reached by swinging the arm in sideways (about a1) instead of along the
// palm axis: the open fingers sweep into the cylinder and push it away, out of the hand.
TEST(PlannedGrasp, SidewaysApproachToTheSamePosePushesTheCylinderAway) {
  const motion::Scene scene = motion::Scene::fromFile(kPrimitives + "scenarios/grasp_1.yaml");
  const motion::MotionPlan plan = planTunedGrasp(scene);
  ASSERT_GT(plan.trajectory.rows(), 0);
  const Eigen::VectorXd grasp = plan.trajectory.bottomRows(1).transpose();
  const int a1 = scene.robot->dofIndex("a1");
  Eigen::MatrixXd sweep(21, grasp.size());
  for (int t = 0; t <= 20; ++t) {
    sweep.row(t) = grasp.transpose();
    sweep(t, a1) -= 0.3 * (1.0 - t / 20.0);
  }
  motion::Scene from_side = scene;
  from_side.start = sweep.row(0).transpose();
  PhysicsWorld world(from_side);
  const ExecutionResult r = executeTrajectory(world, sweep);
  const ObjectOutcome& cyl = r.object("cyl1");
  EXPECT_TRUE(cyl.moved);
  EXPECT_GT(cyl.max_displacement, 0.05) << "tilted " << cyl.max_tilt;
  EXPECT_FALSE(GraspTest().run(world, "cyl1").held);
}

}  // namespace
}  // namespace nidplan::sim
