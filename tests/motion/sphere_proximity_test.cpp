// The sphere-covered robot against the exact one (FCL, tolerance 1e-9) at random
// configurations of the arm and hand among the table scene's objects: every pair's distance is
// within the covers' bounds of FCL's (outer covers against objects, inner ones between links);
// every link-object pair FCL finds close is found; and the world's choice of geometry reaches
// the proximity task map.

#include "nidplan/motion/sphere_proximity.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <string>

#include "nidplan/motion/kinematic_world.h"
#include "nidplan/motion/proximity_task.h"
#include "nidplan/motion/scene.h"
#include "nidplan/util/random.h"
#include "support/random_configuration.h"

namespace nidplan::motion {
namespace {

const std::string kScenes = std::string(NIDPLAN_TEST_DATA) + "/scenes/";

using testing::randomConfiguration;

struct ArmScene : ::testing::Test {
  Scene scene = Scene::fromFile(kScenes + "table_scene.yaml");
};

TEST_F(ArmScene, CoverDistanceIsWithinTheExcessBelowFcl) {
  KinematicWorld world(scene);
  world.collisions().setDistanceTolerance(1e-9);
  const double error = 0.003;
  SphereProximity spheres(world.collisions(), error);
  util::Rng rng(21);
  int compared = 0;
  double largest_gap = 0.0;
  for (int trial = 0; trial < 60; ++trial) {
    world.setConfiguration(randomConfiguration(*scene.robot, rng, 0.7));
    const CollisionWorld& cw = world.collisions();
    for (const auto* pairs : {&cw.linkObjectPairs(), &cw.linkLinkPairs()}) {
      for (const BodyPair& pair : *pairs) {
        const Proximity exact = cw.distance(pair);
        if (exact.distance <= 1e-4 || exact.distance > 0.3)
          continue;  // FCL's penetration depth is a contact's, not a signed distance
        const Proximity fast = spheres.distance(world.kinematics(), pair);
        // against objects the outer cover: at most its excess nearer; between links the
        // inner covers: at most both shortfalls farther
        const bool link_link = cw.body(pair.b).link >= 0;
        const double below = link_link ? 0.0 : spheres.excess(pair.a);
        const double above =
            link_link ? spheres.shortfall(pair.a) + spheres.shortfall(pair.b) : 0.0;
        ASSERT_LE(fast.distance, exact.distance + above + 1e-6)
            << cw.body(pair.a).name << " - " << cw.body(pair.b).name;
        ASSERT_GE(fast.distance, exact.distance - below - 1e-6)
            << cw.body(pair.a).name << " - " << cw.body(pair.b).name;
        EXPECT_NEAR(fast.normal.norm(), 1.0, 1e-9);
        EXPECT_NEAR((fast.point_a - fast.point_b).norm(), std::abs(fast.distance), 1e-9);
        largest_gap = std::max(largest_gap, std::abs(exact.distance - fast.distance));
        ++compared;
      }
    }
  }
  EXPECT_GT(compared, 1000);
  EXPECT_GT(largest_gap, 0.0);  // the cover is not the exact shape
}

TEST_F(ArmScene, EveryPairFclFindsCloseIsFound) {
  KinematicWorld world(scene);
  world.collisions().setDistanceTolerance(1e-9);
  world.setProximitySpheres(0.003);
  util::Rng rng(22);
  const double margin = 0.05;
  int found = 0;
  std::vector<std::pair<BodyPair, Proximity>> close;
  for (int trial = 0; trial < 200; ++trial) {
    world.setConfiguration(randomConfiguration(*scene.robot, rng, 0.7));
    world.closePairs(margin, close);
    for (const auto& fcl_close : world.collisions().closePairs(margin)) {
      const BodyPair& pair = fcl_close.first;  // a lambda cannot capture a structured binding
      if (world.body(pair.b).link >= 0)
        continue;  // between links the inner covers may be farther
      const bool listed = std::any_of(close.begin(), close.end(), [&](const auto& c) {
        return c.first.a == pair.a && c.first.b == pair.b;
      });
      EXPECT_TRUE(listed) << world.body(pair.a).name << " - " << world.body(pair.b).name;
      ++found;
    }
    for (const auto& [pair, p] : close)
      EXPECT_LT(p.distance, margin);
  }
  EXPECT_GT(found, 50);
}

TEST_F(ArmScene, TheWorldsGeometryReachesTheProximityTask) {
  KinematicWorld world(scene);
  util::Rng rng(23);
  ProximityTask task(0.1);
  Eigen::VectorXd exact, fast;
  Eigen::MatrixXd J;
  int differing = 0;
  for (int trial = 0; trial < 50; ++trial) {
    world.setConfiguration(randomConfiguration(*scene.robot, rng, 0.7));
    world.setProximitySpheres(0.0);
    task.evaluate(world, exact, J);
    world.setProximitySpheres(0.005);
    task.evaluate(world, fast, J);
    differing += std::abs(fast[0] - exact[0]) > 1e-6;
  }
  EXPECT_GT(differing, 0);
  EXPECT_THROW(world.setProximitySpheres(-1.0), std::invalid_argument);
}

}  // namespace
}  // namespace nidplan::motion
