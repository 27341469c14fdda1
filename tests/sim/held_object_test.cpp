// A held object (a place action's start): carried with its link, in the hand in the observed
// state, and let go of at the end of an execution, after which it falls where physics says.

#include <gtest/gtest.h>

#include "nidplan/relational/io/domain_folder.h"
#include "nidplan/sim/execution.h"
#include "nidplan/sim/observed_state.h"
#include "nidplan/sim/physics_world.h"
#include "nidplan/sim/primitive_trial.h"
#include "nidplan/util/error.h"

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

bool holds(const relational::Domain& d, const relational::State& s, const char* symbol,
           std::vector<const char*> args) {
  std::vector<relational::ObjectIndex> o;
  for (const char* a : args)
    o.push_back(*d.objects.find(a));
  return s.holds(
      relational::makeAtom(*d.symbols.find(symbol), o.data(), static_cast<int>(o.size())));
}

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

}  // namespace
}  // namespace nidplan::sim
