// A held object (a place action's start): carried with its link, in the hand in the observed
// state, and let go of at the end of an execution, after which it falls where physics says.

#include <gtest/gtest.h>

#include "nidplan/relational/io/domain_folder.h"
#include "nidplan/sim/execution.h"
#include "nidplan/sim/observed_state.h"
#include "nidplan/sim/physics_world.h"
#include "nidplan/sim/primitive_trial.h"
#include "nidplan/sim/world_scene.h"
#include "nidplan/util/error.h"
#include "support/state_literals.h"

namespace nidplan::sim {
namespace {

motion::Scene heldUpright() {
  return motion::Scene::fromFile(NIDPLAN_TEST_DATA "/sim/held_upright.yaml");
}

relational::Domain robotTable(const motion::Scene& scene) {
  return sceneDomain(relational::io::loadDomain(relational::io::DomainFiles::inFolder(
                         NIDPLAN_SOURCE_DIR "/domains/robot_table")),
                     scene, "robot");
}

using nidplan::testing::holds;

TEST(HeldObject, MovesWithItsLinkWithoutFallingAndIsInTheHand) {
  const motion::Scene scene = heldUpright();
  PhysicsWorld world(scene);
  const int cyl = world.objectIndex("cyl0");
  const int link = scene.object("cyl0").held_by;
  EXPECT_TRUE(world.isHeld(cyl));
  EXPECT_FALSE(world.isStatic(cyl));
  Eigen::VectorXd q = scene.start;
  q[scene.robot->dofIndex("a1")] = 0.3;
  for (int k = 0; k < 50; ++k) {
    world.setConfiguration(q);
    world.step();
  }
  // still exactly where the hand carries it, gravity notwithstanding
  const Eigen::Isometry3d expected = world.linkPose(link) * scene.object("cyl0").held_offset;
  EXPECT_TRUE(world.objectPose(cyl).isApprox(expected, 1e-5));  // Bullet works in float
  const relational::Domain d = robotTable(scene);
  const ObservedState obs = observeState(world, d, ObservationSettings{});
  EXPECT_TRUE(holds(d, obs.state, "inhand", {"cyl0"}));
  EXPECT_FALSE(holds(d, obs.state, "on", {"cyl0", "box1"}));
  EXPECT_THROW(world.release(world.objectIndex("box1")), util::InputError);
}

TEST(HeldObject, LetGoOfAboveABoxItStandsOnTheBox) {
  const motion::Scene scene = heldUpright();
  PhysicsWorld world(scene);
  const Eigen::MatrixXd stay = scene.start.transpose();
  const ExecutionResult r = executeTrajectory(world, stay);
  const ObjectOutcome& cyl = r.object("cyl0");
  EXPECT_TRUE(cyl.held);
  EXPECT_FALSE(cyl.moved);  // carried by design
  EXPECT_FALSE(cyl.knocked_over);
  EXPECT_LT(cyl.max_displacement, 0.02);  // the 1 cm drop, counted from where it was let go
  EXPECT_FALSE(r.object("box1").moved);
  EXPECT_FALSE(world.isHeld(world.objectIndex("cyl0")));
  // it rests on the box's top face: 0.481 + 0.075
  EXPECT_NEAR(world.objectPose(world.objectIndex("cyl0")).translation().z(), 0.556, 0.003);
  const relational::Domain d = robotTable(scene);
  const ObservedState obs = observeState(world, d, ObservationSettings{});
  EXPECT_TRUE(holds(d, obs.state, "on", {"cyl0", "box1"}));
  EXPECT_FALSE(holds(d, obs.state, "inhand", {"cyl0"}));
}

TEST(HeldObject, LetGoOfInTheAirItFallsToTheTable) {
  motion::Scene scene = heldUpright();
  scene.objects.erase(scene.objects.begin() + 1);  // no box: an 18 cm fall
  PhysicsWorld world(scene);
  ExecutionSettings s;
  s.settle_steps = 150;
  const ExecutionResult r = executeTrajectory(world, scene.start.transpose(), s);
  EXPECT_GT(r.object("cyl0").max_displacement, 0.15);  // from 0.566 m to the table's 0.3 m
  EXPECT_LT(world.objectPose(world.objectIndex("cyl0")).translation().z(), 0.4);
}

TEST(HeldObject, TakenHoldOfItKeepsItsOffsetAndTheSceneOfTheWorldHoldsIt) {
  motion::Scene scene = heldUpright();
  PhysicsWorld world(scene);
  const int cyl = world.objectIndex("cyl0"), box = world.objectIndex("box1");
  executeTrajectory(world, scene.start.transpose());  // lets go of cyl0 onto the box
  ASSERT_FALSE(world.isHeld(cyl));
  const int link = scene.robot->linkIndex("grasp_center");
  const Eigen::Isometry3d offset = world.linkPose(link).inverse() * world.objectPose(cyl);
  world.hold(cyl, link);
  EXPECT_TRUE(world.isHeld(cyl));
  EXPECT_THROW(world.hold(cyl, link), util::InputError);                         // held already
  EXPECT_THROW(world.hold(world.objectIndex("table"), link), util::InputError);  // static
  EXPECT_THROW(world.hold(box, scene.robot->linkCount()), util::InputError);     // no link
  Eigen::VectorXd q = world.configuration();
  q[scene.robot->dofIndex("a1")] += 0.4;  // swing the arm: the cylinder comes along
  for (int k = 1; k <= 40; ++k) {
    world.setConfiguration(world.configuration() + (q - world.configuration()) / (41 - k));
    world.step();
  }
  EXPECT_TRUE(world.objectPose(cyl).isApprox(world.linkPose(link) * offset, 1e-4));
  EXPECT_GT((world.objectPose(cyl).translation() - world.objectPose(box).translation()).norm(),
            0.2);

  const motion::Scene now = sceneOfWorld(world, scene);
  EXPECT_TRUE(now.start.isApprox(world.configuration()));
  EXPECT_EQ(now.object("cyl0").role, motion::ObjectRole::Held);
  EXPECT_EQ(now.object("cyl0").held_by, link);
  EXPECT_TRUE(now.object("cyl0").held_offset.isApprox(offset, 1e-4));
  EXPECT_TRUE(now.object("box1").pose().isApprox(world.objectPose(box)));
  world.release(cyl);
  EXPECT_EQ(sceneOfWorld(world, scene).object("cyl0").role, motion::ObjectRole::Target);
  motion::Scene other = scene;
  other.objects.pop_back();
  EXPECT_THROW(sceneOfWorld(world, other), util::InputError);
}

}  // namespace
}  // namespace nidplan::sim
