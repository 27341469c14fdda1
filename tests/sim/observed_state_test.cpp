#include "nidplan/sim/observed_state.h"

#include <gtest/gtest.h>

#include "nidplan/relational/io/domain_folder.h"
#include "nidplan/relational/io/prada_files.h"
#include "nidplan/sim/finger_closing.h"
#include "nidplan/util/error.h"
#include "sim/scene_builders.h"
#include "support/drop_scene.h"

namespace nidplan::sim {
namespace {

using testing::robotOnlyScene;
using testing::standingCylinder;
using testing::table;

relational::Domain robotTable() {
  return relational::io::loadDomain(
      relational::io::DomainFiles::inFolder(NIDPLAN_SOURCE_DIR "/domains/robot_table"));
}

/// The state written as a state file, over the domain's objects.
relational::State expected(const relational::Domain& domain, const std::string& literals) {
  relational::ObjectTable objects = domain.objects;
  return relational::io::readState(literals, "expected", domain.symbols, objects,
                                   relational::io::NewObjects::Reject);
}

std::string written(const relational::Domain& domain, const relational::State& s) {
  return relational::io::writeState(s, domain.symbols, domain.objects);
}

ObservationSettings homeAt(const motion::Scene& scene) {
  ObservationSettings s;
  s.home_posture = scene.start;
  return s;
}

TEST(ObservedState, DroppedObjectsSettleAndStandOnTheTable) {
  const relational::Domain domain = robotTable();
  const motion::Scene scene = nidplan::testing::dropScene();
  PhysicsWorld world(scene);
  // falling, 5 cm above the table: on(a table) does not hold yet
  const ObservedState before = observeState(world, domain, homeAt(scene));
  EXPECT_EQ(written(domain, before.state),
            written(domain, expected(domain,
                                     "cylinder(a) table(table) robot(robot) "
                                     "home(robot)")));
  world.step(150);
  const ObservedState after = observeState(world, domain, homeAt(scene));
  EXPECT_EQ(after.state, expected(domain,
                                  "cylinder(a) table(table) robot(robot) home(robot) "
                                  "on(a table) on(b table)"));
  EXPECT_TRUE(after.unmapped_objects.empty());
}

TEST(ObservedState, StackedCylindersAndOffCentreOnes) {
  const relational::Domain domain = robotTable();
  motion::Scene scene = robotOnlyScene();
  const double top = 0.3;
  scene.objects.push_back(table(top));
  scene.objects.push_back(standingCylinder("b", {0.6, 0.0, top + 0.075}));
  scene.objects.push_back(standingCylinder("a", {0.6, 0.005, top + 0.15 + 0.075}));
  // c stands on the table but half beside b's top: c's centre is 5 cm from b's axis
  scene.objects.push_back(standingCylinder("c", {0.9, 0.25, top + 0.075}));
  scene.objects.push_back(standingCylinder("unknown", {0.9, -0.25, top + 0.075}));
  PhysicsWorld world(scene);
  const ObservedState s = observeState(world, domain, ObservationSettings{});
  EXPECT_EQ(s.state, expected(domain,
                              "cylinder(a) cylinder(b) cylinder(c) table(table) robot(robot) "
                              "on(a b) on(b table) on(c table)"));
  ASSERT_EQ(s.unmapped_objects.size(), 1u);
  EXPECT_EQ(s.unmapped_objects[0], "unknown");
}

TEST(ObservedState, EquationTwoOneWithTolerances) {
  ObservationSettings s;
  const motion::SceneObject b = standingCylinder("b", {0.0, 0.0, 0.075});
  const motion::SceneObject box = table(0.3, 0.0, 0.0);  // 0.6 x 0.9, top at 0.3
  auto at = [](double x, double y, double z) {
    Eigen::Isometry3d p = Eigen::Isometry3d::Identity();
    p.translation() = Eigen::Vector3d(x, y, z);
    return p;
  };
  const motion::CollisionShape cyl = b.shape;
  // on a cylinder: centre within r + xy_tolerance = 4 cm of its axis
  EXPECT_TRUE(standsOn(cyl, at(0.035, 0.0, 0.225), cyl, b.pose(), s));
  EXPECT_FALSE(standsOn(cyl, at(0.045, 0.0, 0.225), cyl, b.pose(), s));
  // heights: bottom within 1 cm of the top
  EXPECT_TRUE(standsOn(cyl, at(0.0, 0.0, 0.234), cyl, b.pose(), s));
  EXPECT_FALSE(standsOn(cyl, at(0.0, 0.0, 0.24), cyl, b.pose(), s));
  EXPECT_FALSE(standsOn(cyl, at(0.0, 0.0, 0.21), cyl, b.pose(), s));
  // not the other way round
  EXPECT_FALSE(standsOn(cyl, b.pose(), cyl, at(0.0, 0.0, 0.225), s));
  // on a table: anywhere over its top, up to its edge + 1 cm
  EXPECT_TRUE(standsOn(cyl, at(0.305, 0.4, 0.375), box.shape, box.pose(), s));
  EXPECT_FALSE(standsOn(cyl, at(0.32, 0.0, 0.375), box.shape, box.pose(), s));
  // a cylinder lying on the table: its lowest point is r below its centre
  Eigen::Isometry3d lying = at(0.0, 0.0, 0.33);
  lying.linear() = Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitX()).toRotationMatrix();
  EXPECT_TRUE(standsOn(cyl, lying, box.shape, box.pose(), s));
}

TEST(ObservedState, HomeFromTheConfigurationNearTheHomePosture) {
  const relational::Domain domain = robotTable();
  motion::Scene scene = robotOnlyScene();
  PhysicsWorld world(scene);
  ObservationSettings s = homeAt(scene);
  const auto home = *domain.symbols.find("home");
  const relational::ObjectIndex robot = *domain.objects.find("robot");
  auto isHome = [&] {
    return observeState(world, domain, s).state.holds(relational::makeAtom(home, &robot, 1));
  };
  EXPECT_TRUE(isHome());
  Eigen::VectorXd q = scene.start;
  q[scene.robot->dofIndex("a2")] += 0.04;
  world.resetConfiguration(q);
  EXPECT_TRUE(isHome());
  q[scene.robot->dofIndex("a2")] += 0.02;
  world.resetConfiguration(q);
  EXPECT_FALSE(isHome());
  // compared on the arm only, the fingers may be anywhere
  s.home_joints = {"a1", "a3"};
  EXPECT_TRUE(isHome());
  s.home_posture = Eigen::VectorXd();
  EXPECT_FALSE(isHome());
}

TEST(ObservedState, InhandFromFingersOnOppositeSides) {
  const relational::Domain domain = robotTable();
  motion::Scene scene = testing::openHandAroundCylinder();
  // a table right under the cylinder: held, it must not count as standing on it
  const double bottom = scene.objects[0].pose().translation().z() - 0.075;
  scene.objects.push_back(table(bottom, scene.objects[0].pose().translation().x(), 0.0));
  PhysicsWorld world(scene);
  EXPECT_EQ(observeState(world, domain, ObservationSettings{}).state,
            expected(domain, "cylinder(a) table(table) robot(robot)"));
  closeFingers(world, "a");
  world.refreshContacts();  // the fingers moved without a step
  EXPECT_TRUE(heldByFingers(world, world.objectIndex("a"), ObservationSettings{}));
  EXPECT_EQ(observeState(world, domain, ObservationSettings{}).state,
            expected(domain, "cylinder(a) table(table) robot(robot) inhand(a)"));
  // one finger alone does not hold it
  ObservationSettings thumb_only;
  thumb_only.fingers = {{"finger3_proximal", "finger3_distal"}};
  EXPECT_FALSE(heldByFingers(world, world.objectIndex("a"), thumb_only));
}

TEST(ObservedState, RejectsBadSettings) {
  const relational::Domain domain = robotTable();
  PhysicsWorld world(robotOnlyScene());
  ObservationSettings s;
  s.home_posture = Eigen::VectorXd::Zero(3);
  EXPECT_THROW(observeState(world, domain, s), util::InputError);
  s = ObservationSettings{};
  s.home_posture = Eigen::VectorXd::Zero(world.robot().dof());
  s.home_joints = {"no_such_joint"};
  EXPECT_THROW(observeState(world, domain, s), util::InputError);
  s = ObservationSettings{};
  s.fingers = {{"no_such_link"}};
  EXPECT_THROW(observeState(world, domain, s), util::InputError);
  s = ObservationSettings{};
  s.z_tolerance = -1.0;
  EXPECT_THROW(observeState(world, domain, s), util::InputError);
}

}  // namespace
}  // namespace nidplan::sim
