// FCL distances against exact values at known poses, witness points and normals, collision
// checks pair by pair behind the cull, and which link pairs are excluded.

#include "nidplan/motion/collision_world.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "nidplan/motion/kinematics.h"
#include "nidplan/motion/scene.h"
#include "nidplan/util/random.h"

namespace nidplan::motion {
namespace {

const std::string kScenes = std::string(NIDPLAN_TEST_DATA) + "/scenes/";

struct PlanarWorld : ::testing::Test {
  Scene scene = Scene::fromFile(kScenes + "planar_objects.yaml");
  Kinematics kin{*scene.robot, scene.robot_base};
  CollisionWorld world{*scene.robot, scene.objects};
  void SetUp() override {
    world.setDistanceTolerance(1e-9);  // exact values below
    kin.update(Eigen::Vector3d::Zero());
    world.update(kin);
  }
  BodyPair pair(const std::string& link, const std::string& object) const {
    return {world.linkBody(link), world.objectBody(object)};
  }
};

TEST_F(PlanarWorld, SphereSphereDistanceWitnessPointsAndNormal) {
  Proximity p = world.distance(pair("tip", "ball"));
  EXPECT_NEAR(p.distance, 1.4 - 0.05 - 1.2 - 0.03, 1e-9);
  EXPECT_LT((p.point_a - Eigen::Vector3d(1.23, 0, 0.1)).norm(), 1e-9);
  EXPECT_LT((p.point_b - Eigen::Vector3d(1.35, 0, 0.1)).norm(), 1e-9);
  EXPECT_LT((p.normal - Eigen::Vector3d(-1, 0, 0)).norm(), 1e-9);
  EXPECT_FALSE(world.inCollision(pair("tip", "ball")));
}

TEST_F(PlanarWorld, CylinderBoxAndCylinderCylinderDistances) {
  // link2: a cylinder of radius 0.03 from x = 0.5 to 0.9; the crate's face is at y = 0.4.
  Proximity p = world.distance(pair("link2", "crate"));
  EXPECT_NEAR(p.distance, 0.37, 1e-6);
  EXPECT_NEAR(p.point_b.y(), 0.4, 1e-6);
  EXPECT_LT((p.normal - Eigen::Vector3d(0, -1, 0)).norm(), 1e-5);
  // link1 ends at x = 0.5, the crate begins at x = 0.6: the edge of the end disc to the edge.
  EXPECT_NEAR(world.distance(pair("link1", "crate")).distance, std::hypot(0.1, 0.37), 1e-6);
  // Perpendicular cylinders, axes 0.6 apart.
  EXPECT_NEAR(world.distance(pair("link1", "post")).distance, 0.6 - 0.03 - 0.04, 1e-6);
}

// The count of narrow-phase queries, which bench/fcl_distance reads: the cull spares the pairs
// it proves farther than the margin, and passes on every pair under a large one.
TEST_F(PlanarWorld, DistanceQueriesAreCountedAndTheCullSparesFarPairs) {
  EXPECT_EQ(world.distanceQueries(), 0u);
  world.distance(pair("tip", "ball"));
  world.distance(pair("link2", "crate"));
  EXPECT_EQ(world.distanceQueries(), 2u);
  EXPECT_TRUE(world.closePairs(1e-3).empty());  // the nearest pair is 0.12 m apart
  EXPECT_EQ(world.distanceQueries(), 2u);
  const std::size_t pairs = world.linkObjectPairs().size() + world.linkLinkPairs().size();
  EXPECT_EQ(world.closePairs(100.0).size(), pairs);
  EXPECT_EQ(world.distanceQueries(), 2u + pairs);
}

TEST_F(PlanarWorld, WitnessPointsAreInTheWorldFrameAfterMoving) {
  kin.update(Eigen::Vector3d(M_PI / 2, 0, 0));  // the arm points along +y, tip at (0, 1.2)
  world.update(kin);
  Proximity p = world.distance(pair("tip", "ball"));
  EXPECT_NEAR(p.distance, std::hypot(1.4, 1.2) - 0.08, 1e-9);
  EXPECT_NEAR((p.point_a - Eigen::Vector3d(0, 1.2, 0.1)).norm(), 0.03, 1e-9);
  EXPECT_NEAR(p.distance, (p.point_a - p.point_b).norm(), 1e-9);
}

TEST_F(PlanarWorld, PenetrationGivesNegativeDistanceAndCollision) {
  EXPECT_FALSE(world.anyCollision());
  kin.update(Eigen::Vector3d(0.5, 0, 0));  // link2 swings into the crate
  world.update(kin);
  Proximity p = world.distance(pair("link2", "crate"));
  EXPECT_LT(p.distance, 0);
  EXPECT_TRUE(world.inCollision(pair("link2", "crate")));
  EXPECT_TRUE(world.anyCollision());
  // The normal still points so that moving link2 along it separates the bodies: towards -y.
  EXPECT_LT(p.normal.y(), -0.5);
}

TEST_F(PlanarWorld, SelfCollisionThroughLinkLinkPairs) {
  kin.update(Eigen::Vector3d(0, 2.6, 2.6));  // folded back onto itself
  world.update(kin);
  EXPECT_TRUE(world.anyCollision());
}

TEST_F(PlanarWorld, AdjacentLinksAreNotPaired) {
  // base-link1, link1-link2, link2-link3 are parent-child; tip is fixed to link3.
  std::vector<std::pair<std::string, std::string>> names;
  for (const BodyPair& p : world.linkLinkPairs())
    names.emplace_back(world.body(p.a).name, world.body(p.b).name);
  std::vector<std::pair<std::string, std::string>> expected = {{"base_link", "link2"},
                                                               {"base_link", "link3"},
                                                               {"base_link", "tip"},
                                                               {"link1", "link3"},
                                                               {"link1", "tip"}};
  EXPECT_EQ(names, expected);
  EXPECT_EQ(world.linkObjectPairs().size(), 5u * 3u);
  world.allowContact("tip", "ball");
  EXPECT_EQ(world.linkObjectPairs().size(), 5u * 3u - 1u);
}

TEST_F(PlanarWorld, ClosePairsUseTheMargin) {
  auto close = world.closePairs(0.14);
  ASSERT_EQ(close.size(), 1u);
  EXPECT_EQ(world.body(close[0].first.a).name, "tip");
  EXPECT_EQ(world.body(close[0].first.b).name, "ball");
  EXPECT_EQ(world.closePairs(0.16).size(), 2u);  // link3's end face is 0.15 from the ball
}

TEST(CollisionWorld, ArmWithHandIsFreeAtStart) {
  Scene scene = Scene::fromFile(kScenes + "table_scene.yaml");
  Kinematics kin(*scene.robot, scene.robot_base);
  CollisionWorld world(*scene.robot, {});
  kin.update(Eigen::VectorXd::Zero(scene.robot->dof()));
  world.update(kin);
  EXPECT_FALSE(world.anyCollision());
  for (const auto& [pair, p] : world.closePairs(0.005))
    ADD_FAILURE() << world.body(pair.a).name << " - " << world.body(pair.b).name << " "
                  << p.distance;
  // Every finger is adjacent to the palm (the knuckle plate has no shape), but two fingers
  // are checked against each other.
  bool fingers_paired = false;
  for (const BodyPair& p : world.linkLinkPairs()) {
    EXPECT_FALSE(world.body(p.a).name == "palm" && world.body(p.b).name == "finger1_proximal");
    if (world.body(p.a).name == "finger1_distal" && world.body(p.b).name == "finger3_distal")
      fingers_paired = true;
  }
  EXPECT_TRUE(fingers_paired);
}

// The cull's bound may skip a pair only if the pair is really that far apart.
TEST(CollisionWorld, BoundNeverExceedsTheDistance) {
  Scene scene = Scene::fromFile(kScenes + "table_scene.yaml");
  Kinematics kin(*scene.robot, scene.robot_base);
  CollisionWorld world(*scene.robot, scene.objects);
  world.setDistanceTolerance(1e-9);
  util::Rng rng(4);
  int tight = 0;
  for (int trial = 0; trial < 20; ++trial) {
    Eigen::VectorXd q(scene.robot->dof());
    for (int i = 0; i < q.size(); ++i)
      q[i] = rng.uniform(scene.robot->dofJoint(i).lower, scene.robot->dofJoint(i).upper);
    kin.update(q);
    world.update(kin);
    for (const auto* pairs : {&world.linkObjectPairs(), &world.linkLinkPairs()}) {
      for (const BodyPair& pair : *pairs) {
        const double d = world.distance(pair).distance;
        const double bound = world.boundDistance(pair);
        if (d > 0) {
          EXPECT_LE(bound, d + 1e-7) << world.body(pair.a).name << " - " << world.body(pair.b).name;
        }
        if (d > 0 && bound > d - 0.01)
          ++tight;
      }
    }
  }
  EXPECT_GT(tight, 100);  // and it is often within a centimetre
}

// anyCollision() culls pairs and gives FCL its poses only when a query needs them: its verdict
// must be FCL's on every pair, where the arm is thrown about the table and its objects (about
// half of the configurations collide) and where it is only nudged between queries.
TEST(CollisionWorld, AnyCollisionIsTheVerdictOfEveryPair) {
  Scene scene = Scene::fromFile(kScenes + "table_scene.yaml");
  Kinematics kin(*scene.robot, scene.robot_base);
  CollisionWorld world(*scene.robot, scene.objects);
  util::Rng rng(11);
  int colliding = 0, free = 0;
  Eigen::VectorXd q = Eigen::VectorXd::Zero(scene.robot->dof());
  for (int trial = 0; trial < 400; ++trial) {
    for (int i = 0; i < q.size(); ++i) {
      const Joint& j = scene.robot->dofJoint(i);
      q[i] = trial % 2 ? std::clamp(q[i] + rng.uniform(-0.05, 0.05), j.lower, j.upper)
                       : rng.uniform(j.lower, j.upper);
    }
    kin.update(q);
    world.update(kin);
    if (trial % 3 == 0)
      world.boundDistance(world.linkObjectPairs().front());  // a query that poses one body
    bool any = false;
    for (const auto* pairs : {&world.linkObjectPairs(), &world.linkLinkPairs()})
      for (const BodyPair& pair : *pairs)
        any = any || world.inCollision(pair);
    ASSERT_EQ(world.anyCollision(), any) << "configuration " << trial;
    ++(any ? colliding : free);
  }
  EXPECT_GT(colliding, 40);
  EXPECT_GT(free, 40);
}

}  // namespace
}  // namespace nidplan::motion
